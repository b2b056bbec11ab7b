"""SPEC §4.1–§4.2, checked against hand calculations of §7.1 and §7.3."""
import numpy as np
import pytest

from quadlab.engine.design import Design
from quadlab.engine.inputs import validate
from quadlab.engine.mass import mass_properties

from spec_examples import load_example


def design(name: str) -> Design:
    d = validate(load_example(name)[0])
    assert isinstance(d, Design), d
    return d


def test_masses_by_hand_example1():
    mp = mass_properties(design("example1_layout1_falls"))
    # ρ1 l w d = 2700 · 0.9 · 0.6 · 0.005
    assert mp.m_body == pytest.approx(2700 * 0.9 * 0.6 * 0.005, rel=1e-15) == pytest.approx(7.29)
    assert mp.m_instr == pytest.approx(5 + 3 + 12 + 15 + 20)  # layout ①, all five
    # ρ2 A_s L = 4730 · (0.03 · 0.04) · 0.38 / 0.42
    assert mp.m1 == pytest.approx(4730 * 0.03 * 0.04 * 0.38, rel=1e-14)
    assert mp.m2 == pytest.approx(4730 * 0.03 * 0.04 * 0.42, rel=1e-14)
    assert mp.M_tot == pytest.approx(7.29 + 55 + 4 * 4730 * 0.0012 * 0.8, rel=1e-14)
    # ^F p_G: cells 2 (x=l/3), 4 (y=w/3), 5 (0), 6 (y=−w/3), 8 (x=−l/3): Σ m p / m_G
    x = (5 * 0.3 + 20 * -0.3) / (7.29 + 55)
    y = (3 * 0.2 + 15 * -0.2) / (7.29 + 55)
    np.testing.assert_allclose(mp.p_G_F, [x, y, 0.0], rtol=1e-14)


def test_mG_sums_only_placed_instruments():
    """Erratum G§4.1 ①: m_G = m_body + Σ placed, not all five instruments (example 2 places 3)."""
    mp = mass_properties(design("example2_centre_column"))
    assert mp.m_instr == pytest.approx(20 + 15 + 12)
    assert mp.m_G == pytest.approx(7.29 + 47)
    assert mp.m_G != pytest.approx(7.29 + 3 + 5 + 20 + 12 + 15)


def test_hollow_round_section_example3():
    mp = mass_properties(design("example3_level_earth_ellipse"))
    A_s = np.pi / 4 * (0.040 ** 2 - 0.032 ** 2)
    assert mp.m1 == pytest.approx(2700 * A_s * 0.35, rel=1e-14)
    assert mp.m_body == pytest.approx(4730 * 1.0 * 0.7 * 0.005, rel=1e-14)
