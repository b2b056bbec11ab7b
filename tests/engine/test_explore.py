"""The design explorer against ``simulate``: every layout ranked in one batched pass (issue 10)."""
from __future__ import annotations

import math
import random

import pytest

import quadlab
from quadlab.engine.catalog import INSTRUMENTS
from quadlab.engine.explore import InvalidDesign, explore_layouts, layout_index, layout_set
from quadlab.engine.inputs import validate
from spec_examples import example_input, load_example

TEST_LAYOUT_DOC = "example2_centre_column"  # SPEC §7.2


def _agree(doc: dict, row: dict, layout: dict | None = None) -> None:
    """``simulate`` on a row's layout gives the row's status, s̄ and first exit."""
    out = quadlab.simulate({**doc, "layout": layout or row["layout"]})
    s = out["summary"]
    assert out["status"] == row["status"], (row["layout"], out["status"], row["status"])
    if row["status"] == "completed":
        assert abs(s["s_bar"] - row["s_bar"]) <= 1e-12, (s["s_bar"], row["s_bar"])
        assert s["score"]["stability_points"] == pytest.approx(row["stability_points"], abs=1e-10)
    elif row["status"] == "fell":
        fe, mine = s["first_exit"], row["first_exit"]
        for key in ("t_s", "sample_index", "stage", "phase", "phase_label", "reason"):
            assert fe[key] == mine[key], (key, fe, mine)
        if fe["margin_mm"] is None:
            assert mine["margin_mm"] is None
        else:  # recomputed by the engine's own §4.14–§4.17 functions at the exit sample: 1e-12 m
            assert abs(fe["margin_mm"] - mine["margin_mm"]) <= 1e-9, (fe, mine)
    else:
        assert s["unreachable"] == row["unreachable"]


@pytest.fixture(scope="module")
def spec72():
    doc = load_example(TEST_LAYOUT_DOC)[0]
    return doc, explore_layouts(doc)


def test_layout_count_follows_the_instrument_rules():
    """SPEC §2.8: 3–5 distinct instruments of §2.3 on distinct cells: Σ_k C(5,k)·P(9,k)."""
    n = sum(math.comb(5, k) * math.perm(9, k) for k in (3, 4, 5))
    assert n == 10 * 504 + 5 * 3024 + 15120 == 35280
    ls = layout_set()
    assert ls.instrument.shape == (n, 9)
    assert len({tuple(r) for r in ls.instrument.tolist()}) == n  # all different
    placed = (ls.instrument >= 0).sum(axis=1)
    assert placed.min() == 3 and placed.max() == 5
    for row in ls.instrument:  # no instrument twice
        used = row[row >= 0]
        assert len(set(used.tolist())) == len(used)
    rng = random.Random(7)
    for i in rng.sample(range(n), 200):  # every enumerated layout is a valid input (§2.8)
        doc = example_input(TEST_LAYOUT_DOC, layout=ls.dicts[i])
        assert not isinstance(validate(doc), list)
        assert layout_index(ls.dicts[i]) == i


def test_equal_classes_are_physically_equal():
    """Two layouts of one class have the same instrument mass and first moment (cell by cell sum)."""
    ls = layout_set()
    mass = {k: v[1] for k, v in INSTRUMENTS.items()}
    assert len(ls.rep) == 18024 and ls.count.sum() == 35280
    rng = random.Random(3)
    for c in rng.sample([c for c in range(len(ls.rep)) if ls.count[c] > 1], 100):
        moments = set()
        for i in ls.members[c]:
            lay = ls.dicts[i]
            m = sum(mass[v] for v in lay.values())
            mx = sum(mass[v] * (1 - (int(k) - 1) // 3) for k, v in lay.items())
            my = sum(mass[v] * (1 - (int(k) - 1) % 3) for k, v in lay.items())
            moments.add((m, mx, my))
        assert len(moments) == 1


def test_spec72_lists_every_layout_and_the_first_row_is_simulate(spec72):
    doc, rows = spec72
    assert len(rows) == 18024
    assert sum(r["count"] for r in rows) == 35280
    assert sum(len(r["layouts"]) for r in rows) == 35280
    assert [r["rank"] for r in rows] == list(range(1, len(rows) + 1))
    _agree(doc, rows[0])
    for lay in rows[0]["layouts"]:  # every equal layout gives the same s̄
        _agree(doc, rows[0], lay)
    completed = [r["s_bar"] for r in rows if r["status"] == "completed"]
    assert completed == sorted(completed, reverse=True)
    statuses = [r["status"] for r in rows]
    assert statuses == sorted(statuses, key=["completed", "fell", "unreachable"].index)


def test_spec72_sample_of_layouts_equals_simulate(spec72):
    """~50 random rows, the worst completed one, the first and last that fell, and the design's own layout."""
    doc, rows = spec72
    rng = random.Random(11)
    picks = rng.sample(range(len(rows)), 50)
    completed = [i for i, r in enumerate(rows) if r["status"] == "completed"]
    fell = [i for i, r in enumerate(rows) if r["status"] == "fell"]
    assert completed and fell
    picks += [completed[-1], fell[0], fell[-1], *rng.sample(fell, 10)]
    for i in picks:
        _agree(doc, rows[i])
    own = next(r for r in rows if doc["layout"] in r["layouts"])
    _agree(doc, own, doc["layout"])
    assert own["s_bar"] == pytest.approx(load_example(TEST_LAYOUT_DOC)[1]["summary"]["s_bar"], abs=1e-9)


@pytest.mark.parametrize("name", ["example1_layout1_falls", "example3_level_earth_ellipse",
                                  "edge_unstable_initial_pose"])
def test_other_designs_sample(name):
    doc = load_example(name)[0]
    rows = explore_layouts(doc)
    assert sum(r["count"] for r in rows) == 35280
    rng = random.Random(5)
    for i in [0, len(rows) - 1, *rng.sample(range(len(rows)), 15)]:
        _agree(doc, rows[i])


def test_unreachable_design_makes_every_layout_unreachable():
    doc = load_example("edge_unreachable_plan")[0]
    rows = explore_layouts(doc)
    assert {r["status"] for r in rows} == {"unreachable"}
    _agree(doc, rows[0])
    _agree(doc, rows[-1])


def test_lift_off_layouts_equal_simulate():
    """The lift-off design of the engine tests: the first exit is a lift-off, margin null (§4.15)."""
    doc = {"frame": {"material": "aluminium_alloy", "length_mm": 600.0, "width_mm": 400.0},
           "legs": {"material": "steel", "L1_mm": 320.0, "L2_mm": 360.0,
                    "section": {"type": "rect_solid", "a_mm": 20.0, "b_mm": 69.0}},
           "slope_deg": 0.0, "layout": {"1": "camera", "2": "mass_spectrometer", "3": "robotic_arm"},
           "gravity": {"environment": "moon"}, "dt_s": 0.1,
           "gait": {"T_su_s": 1.0, "T_sw_s": 1.0, "a1": 0.75, "a2": 0.0625, "k_S": 0.5, "mu": 0.0}}
    rows = explore_layouts(doc)
    lifted = [r for r in rows if r["first_exit"] and r["first_exit"]["reason"] == "lift_off"]
    assert lifted
    rng = random.Random(2)
    for r in rng.sample(lifted, min(10, len(lifted))) + rng.sample(rows, 10):
        _agree(doc, r)


def test_invalid_design_raises_the_engine_errors():
    doc = example_input(TEST_LAYOUT_DOC, slope_deg=45)
    with pytest.raises(InvalidDesign) as err:
        explore_layouts(doc)
    assert err.value.errors == quadlab.simulate(doc)["errors"]
    assert "slope_deg" in str(err.value)


def test_sweep_one_input_at_a_time():
    doc = load_example(TEST_LAYOUT_DOC)[0]
    out = quadlab.sweep(doc, {"slope_deg": [0, 10, 30], "gravity.g_mps2": [1.62, 9.80665],
                              "gait.T_su_s": [1, 10], "gait.mu": [3]})
    base = quadlab.simulate(doc)["summary"]["s_bar"]
    # SPEC §7.2 is slope 10°, the Moon: those points are the base design itself
    assert out["slope_deg"][1]["s_bar"] == base
    assert out["gravity.g_mps2"][0]["s_bar"] == base  # custom 1.62 m/s² is the Moon's g
    earth = quadlab.simulate(example_input(TEST_LAYOUT_DOC, **{"gravity.environment": "earth"}))
    assert out["gravity.g_mps2"][1]["s_bar"] == earth["summary"]["s_bar"]
    level = quadlab.simulate(example_input(TEST_LAYOUT_DOC, slope_deg=0))["summary"]["s_bar"]
    assert out["slope_deg"][0]["s_bar"] == level != base
    fast = quadlab.simulate(example_input(TEST_LAYOUT_DOC, **{"gait.T_su_s": 1}))["summary"]
    assert out["gait.T_su_s"][0]["status"] == "fell"
    assert out["gait.T_su_s"][0]["first_exit"]["sample_index"] == fast["first_exit"]["sample_index"]
    assert out["gait.mu"][0]["status"] == "invalid_input"
    assert out["gait.mu"][0]["errors"][0]["field"] == "gait.mu"
    assert [p["value"] for p in out["slope_deg"]] == [0, 10, 30]


def test_sweep_refuses_an_unknown_key():
    doc = load_example(TEST_LAYOUT_DOC)[0]
    with pytest.raises(ValueError, match="cannot sweep input 'layout'"):
        quadlab.sweep(doc, {"layout": [1]})
