"""The question bank: coverage, texts, and reference values against independent numbers."""
from __future__ import annotations

import json
import re

import pytest

import quadlab
from quadlab.assessment import BANK, BY_ID, KNOWLEDGE_POINTS, QUESTION_STEPS, KeyUnavailable, grade, reference_value
from quiz_reference import example2_input, reference_answers

CJK = re.compile(r"[\u4e00-\u9fff]")


@pytest.fixture(scope="module")
def example2_result() -> dict:
    return quadlab.simulate(example2_input())


def test_bank_size_and_coverage():
    assert len(BANK) >= 24
    assert len(BY_ID) == len(BANK), "question ids are unique"
    assert {q.knowledge_point for q in BANK} == set(KNOWLEDGE_POINTS)
    assert {q.step for q in BANK} == set(QUESTION_STEPS)
    assert {q.kind for q in BANK} == {"numeric", "choice"}
    # SPEC §4.26's twelve recommended items are all in the bank (as what-ifs where numeric)
    assert {q.recommended for q in BANK if q.recommended} == set(range(1, 13))
    assert sum(q.kind == "numeric" for q in BANK) >= 12


@pytest.mark.parametrize("q", BANK, ids=lambda q: q.id)
def test_question_texts(q):
    assert CJK.search(q.prompt_zh), "the zh-CN prompt is Chinese"
    assert q.prompt_en and not CJK.search(q.prompt_en), "the English prompt has no Chinese"
    assert q.formula
    if q.kind == "numeric":
        assert q.quantity is not None and q.unit is not None and not q.options
    else:
        assert len(q.options) == 4 and len(set(q.options)) == 4, "four distinct LaTeX options"
        assert q.formula == q.options[0]
        assert q.quantity is None


def test_every_numeric_question_has_an_independent_reference():
    numeric = {q.id for q in BANK if q.kind == "numeric"}
    assert numeric == set(reference_answers())


@pytest.mark.parametrize("qid,value", sorted(reference_answers().items()))
def test_reference_values_match_independent_numbers(example2_result, qid, value):
    """The key read from the engine's document is accepted by the grader against the independent value."""
    q = BY_ID[qid]
    key = reference_value(q, example2_result)
    assert grade(q, value, key) == 5, (qid, key, value)
    # and a clearly wrong value is refused: 2 % off (or 1 unit when the value is near 0)
    wrong = value * 1.02 if abs(value) > 1 else value + 1.0
    assert grade(q, wrong, key) == 0


def test_plan_quantities_exist_for_an_unreachable_design():
    """Questions marked "plan" have keys even when the run is unreachable (SPEC §6.2: plan present)."""
    doc = example2_input()
    doc["frame"].update(length_mm=1200, width_mm=400)
    doc["legs"].update(L1_mm=320, L2_mm=360)
    doc["slope_deg"] = 30
    result = quadlab.simulate(doc)
    assert result["status"] == "unreachable"
    for q in BANK:
        if q.kind != "numeric":
            continue
        if q.needs == "plan":
            assert isinstance(reference_value(q, result), float), q.id
        else:  # the samples up to the unreachable instant may or may not hold it: a key or a clear refusal
            try:
                assert isinstance(reference_value(q, result), float), q.id
            except KeyUnavailable:
                pass
    with pytest.raises(KeyUnavailable):
        reference_value(BY_ID["s_bar_r_plus50"], result)


def _numbers(x, path="$"):
    """Every number of a JSON-like document with its path."""
    if isinstance(x, bool) or x is None:
        return
    if isinstance(x, (int, float)):
        yield path, float(x)
    elif isinstance(x, dict):
        for k, v in x.items():
            yield from _numbers(v, f"{path}.{k}")
    elif isinstance(x, (list, tuple)):
        for i, v in enumerate(x):
            yield from _numbers(v, f"{path}[{i}]")
    elif hasattr(x, "tolist"):
        yield from _numbers(x.tolist(), path)


DESIGNS = {
    "example2": {},
    "hollow_steel_mars": {"frame": {"material": "steel", "length_mm": 1000, "width_mm": 500},
                          "legs": {"material": "aluminium_alloy", "L1_mm": 400, "L2_mm": 450,
                                   "section": {"type": "circ_hollow", "D1_mm": 40, "D2_mm": 32}},
                          "slope_deg": 15, "gravity": {"environment": "mars"},
                          "layout": {"1": "camera", "4": "robotic_arm", "9": "solar_panel", "6": "mass_spectrometer"}},
}


@pytest.mark.parametrize("name", sorted(DESIGNS))
def test_no_reference_value_is_in_the_students_own_results(name):
    """Issue #3: the experiment shows its own results (live masses, CoM, plan, run); no numeric key is
    one of them. The summary (what the screens show as numbers) is checked within the grading
    tolerance, the whole document — every time series sample at stride 1 — to 7 significant digits."""
    doc = example2_input()
    doc.update(DESIGNS[name])
    result = quadlab.simulate({**doc, "timeseries_stride": 1})
    assert result["status"] == "completed"
    summary = list(_numbers({"summary": result["summary"], "extensions": result["extensions"]["summary"]}))
    clock = {"sample_index", "t_s", "stage", "phase", "swing_leg"}  # the time axis, not physics values
    everything = list(_numbers({**result, "timeseries": {k: v for k, v in result["timeseries"].items() if k not in clock}}))
    for q in BANK:
        if q.kind != "numeric":
            continue
        key = reference_value(q, result)
        # the screens print the summary to 4–5 significant digits
        hits = [p for p, v in summary if abs(v - key) <= 5e-5 * abs(key) and abs(key) > 0.05]
        assert not hits, f"{q.id} = {key} is shown as {hits[:5]}"
        same = [p for p, v in everything if abs(v - key) <= 1e-7 * max(abs(key), 1e-3)]
        assert not same, f"{q.id} = {key} is in the result at {same[:5]}"


def test_what_ifs_follow_the_design():
    """A what-if key is the student's own design changed as the prompt says: changing the design
    itself the same way gives the quantity the engine reports for it (independent route)."""
    base = example2_input()
    r0 = quadlab.simulate(base)
    wider = json.loads(json.dumps(base))
    wider["frame"]["width_mm"] += 100
    assert reference_value(BY_ID["m_body_wider"], r0) == pytest.approx(
        quadlab.simulate(wider)["summary"]["masses_kg"]["frame_plate"], rel=1e-12)
    shorter = json.loads(json.dumps(base))
    shorter["legs"]["L1_mm"] -= 37  # L1 + 37 of this design is Example 2's 380 mm
    assert reference_value(BY_ID["m_thigh_longer"], quadlab.simulate(shorter)) == pytest.approx(
        r0["summary"]["masses_kg"]["thigh"], rel=1e-12)
    assert reference_value(BY_ID["m_thigh_longer"], r0) == pytest.approx(
        r0["summary"]["masses_kg"]["thigh"] * 417 / 380, rel=1e-12)
    lower = json.loads(json.dumps(base))
    lower.setdefault("gait", {})["H_mm"] = 330
    st = quadlab.simulate(lower)["summary"]["stages"][0]
    assert reference_value(BY_ID["z_OD1_lower"], r0) == pytest.approx(st["body_target_mm"][2], rel=1e-12)
    assert reference_value(BY_ID["S_max1_lower"], r0) == pytest.approx(st["s_max_mm"], rel=1e-12)
    slope = json.loads(json.dumps(base))
    slope["slope_deg"] = 20  # twice Example 2's 10°
    init = quadlab.simulate(slope)["summary"]["initial"]
    assert reference_value(BY_ID["O0_x_2theta"], r0) == pytest.approx(init["body_center_mm"][0], rel=1e-12)
    assert reference_value(BY_ID["foot1_z_2theta"], r0) == pytest.approx(init["foot_mm"][0][2], rel=1e-12)


def test_reference_value_refuses_choice_questions():
    with pytest.raises(ValueError):
        reference_value(BY_ID["zmp_formula"], {})


def test_choice_distractors_include_the_guides_misprints():
    """SPEC §9 errata used as distractors (β drops −L1², ellipse ends at 2S, z_K with cos β, Rot(Y, +θ))."""
    assert r"\beta=-\arccos\frac{x^2+z^2-L_2^2}{2L_1L_2}" in BY_ID["ik_beta_formula"].options[1:]
    assert r"x_L=S\big[1-\cos(\pi u)\big]" in BY_ID["ellipse_path"].options[1:]
    assert r"{}^Fz_{K_i}=-L_1\cos\beta_i" in BY_ID["knee_fk_formula"].options[1:]
    assert any(o.startswith(r"\mathrm{Rot}(Y,\theta)") for o in BY_ID["slope_rotation"].options[1:])
    assert r"\mathcal V_1=m_1gL_1(1-\cos\alpha)" in BY_ID["thigh_potential"].options[1:]
    assert r"-\tfrac12L_1L_2\sin\beta\,\dot\beta^2" in BY_ID["tau1_velocity_term"].options[1:]
