"""SPEC §4.26: stability points and their rounding."""
import pytest

from quadlab.engine.scoring import round_half_away, stability_points


def test_stability_points_formula():
    assert stability_points(0.8227019558064943, 1.0) == pytest.approx(40 * 0.8227019558064943)
    assert stability_points(1.3, 1.0) == 40.0
    assert stability_points(0.6, 1.2) == pytest.approx(20.0)
    assert stability_points(-0.2, 1.0) == 0.0
    assert stability_points(None, 1.0) == 0.0  # fell or unreachable


def test_rounding_half_away_from_zero_on_shortest_decimal():
    assert round_half_away(0.35) == 0.4  # float 0.35 is 0.34999… (round(0.35, 1) gives 0.3); its shortest decimal is 0.35
    assert round_half_away(32.908078232259775) == 32.9
    assert round_half_away(0.25) == 0.3 and round_half_away(-0.25) == -0.3
