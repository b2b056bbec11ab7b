"""The question bank: coverage, texts, per-attempt variants, givens, and keys against hand formulas."""
from __future__ import annotations

import math
import re
from functools import lru_cache
from pathlib import Path

import pytest

import quadlab
from designs import DESIGNS
from quadlab.assessment import (BANK, BY_ID, KNOWLEDGE_POINTS, QUESTION_STEPS, KeyUnavailable, present,
                                reference_value, select_questions, tolerance)
from quiz_reference import HAND, answer, example2_givens

CJK = re.compile(r"[\u4e00-\u9fff]")
NUMERIC = [q for q in BANK if q.kind == "numeric"]
CHOICE = [q for q in BANK if q.kind == "choice"]
ROOT = Path(__file__).resolve().parents[2]


@lru_cache(maxsize=None)
def _result(name: str) -> dict:
    return quadlab.simulate(DESIGNS[name])


def test_bank_size_and_coverage():
    assert len(BY_ID) == len(BANK), "question ids are unique"
    assert {q.knowledge_point for q in BANK} == set(KNOWLEDGE_POINTS)
    assert {q.step for q in BANK} == set(QUESTION_STEPS)
    # SPEC §4.26's twelve recommended items are all in the bank (as variants where numeric)
    assert {q.recommended for q in BANK if q.recommended} == set(range(1, 13))
    assert len(NUMERIC) >= 20 and len(CHOICE) >= 20


@pytest.mark.parametrize("q", BANK, ids=lambda q: q.id)
def test_question_texts(q):
    assert CJK.search(q.prompt_zh), "the zh-CN prompt is Chinese"
    assert q.prompt_en and not CJK.search(q.prompt_en), "the English prompt has no Chinese"
    assert q.formula
    for text in (q.prompt_zh, q.prompt_en):
        assert not re.search(r"同上|同一状态|同一题|上一题|as above|same state|previous question", text, re.I), \
            "no question refers to another (issue #9)"
    if q.kind == "numeric":
        assert q.draw and q.key and q.givens and q.unit is not None and not q.options
        placeholders = set(re.findall(r"«(\w+)»", q.prompt_zh)) | set(re.findall(r"«(\w+)»", q.prompt_en))
        assert placeholders == {name for name, _ in q.symbols}, "every parameter is printed in both languages"
        assert set(re.findall(r"«(\w+)»", q.prompt_zh)) == set(re.findall(r"«(\w+)»", q.prompt_en))
    else:
        assert len(q.options) == 4 and len(set(q.options)) == 4, "four distinct LaTeX options"
        assert q.formula == q.options[0] and q.key is None


def test_every_numeric_question_has_a_hand_formula():
    assert {q.id for q in NUMERIC} == set(HAND)


SEEDS = range(6)


@pytest.mark.parametrize("name", sorted(DESIGNS))
def test_keys_equal_the_hand_formulas_from_what_the_student_sees(name):
    """The engine's key equals SPEC's formula computed by hand from the view alone (printed
    parameters and givens) to 1e-9 relative — not merely within the 0.5 % grading tolerance."""
    doc, result = DESIGNS[name], _result(name)
    checked = 0
    for seed in SEEDS:
        for q in NUMERIC:
            view = present(q, seed, doc)
            if q.needs == "completed" and result["status"] != "completed":
                assert view["ready"] is False
                with pytest.raises(KeyUnavailable):
                    reference_value(q, seed, doc, result)
                continue
            assert view["ready"] is True, q.id
            assert "«" not in view["prompt_zh"] + view["prompt_en"]
            key = reference_value(q, seed, doc, result)
            hand = answer(view)
            # second central differences lose ~1e-16·x/Δt² to rounding (x ~ 1 m, Δt = 0.01 s: ~1e-9 mm/s²)
            floor = 1e-6 if q.id == "body_acc_shifted" else 1e-12
            assert abs(key - hand) <= 1e-9 * abs(hand) + floor, (name, seed, q.id, key, hand)
            checked += 1
    assert checked >= len(NUMERIC) * len(SEEDS) - (len(SEEDS) if result["status"] != "completed" else 0)


def test_givens_of_example2_are_the_specs_values():
    """Givens are the student's own design and run values: for Example 2 they equal SPEC §7.2's inputs,
    hand-computed masses, the test vector's initial feet and the printed x_OD of stage 1."""
    spec = example2_givens()
    doc = DESIGNS["example2_completes"]
    seen = set()
    for seed in range(30):
        for q in NUMERIC:
            for g in present(q, seed, doc)["givens"]:
                if g["symbol"] in spec:
                    tol = 0.005 if g["symbol"] == "x_{OD,1}" else 1e-9 * max(1.0, abs(spec[g["symbol"]]))
                    assert abs(g["value"] - spec[g["symbol"]]) <= tol, (q.id, g)
                    seen.add(g["symbol"])
    assert len(seen) >= 20, sorted(seen)


def test_givens_at_an_instant_are_the_runs_own_values():
    """A given at an instant is the run's time-series value at that sample (what the step's plot shows)."""
    doc, result = DESIGNS["example2_completes"], quadlab.simulate({**DESIGNS["example2_completes"], "timeseries_stride": 1})
    ts = result["timeseries"]
    for seed in range(10):
        view = present(BY_ID["zmp_given_acc"], seed, doc)
        t = next(p["value"] for p in view["parameters"] if p["name"] == "t")
        j = round(t / 0.01)
        g = {x["symbol"].split("(")[0]: x["value"] for x in view["givens"]}
        assert g["x_c"] == ts["com_mm"][j][0] and g["z_c"] == ts["com_mm"][j][2]
    # SPEC §7.2 prints p_c(2.50 s) = (−50.544, 0, 479.07) mm: the same series
    assert ts["com_mm"][250][0] == pytest.approx(-50.544, abs=5e-4)
    assert ts["com_mm"][250][2] == pytest.approx(479.07, abs=5e-3)


def _distinct(keys: list[float]) -> int:
    """How many keys are told apart by the grader (greedy clusters one tolerance wide)."""
    count, last = 0, -math.inf
    for k in sorted(keys):
        if k - last > tolerance(k):
            count, last = count + 1, k
    return count


VARIANT_DESIGNS = ("example2_completes", "example3_level_earth", "random_1", "random_2", "falls_at_2s")


@pytest.mark.parametrize("name", VARIANT_DESIGNS)
def test_twenty_attempts_on_one_design_get_ten_different_keys(name):
    """Issue #6: 20 attempts on one design give ≥ 10 keys the grader tells apart, for every numeric question."""
    doc, result = DESIGNS[name], _result(name)
    counts = {}
    for q in NUMERIC:
        if q.needs == "completed" and result["status"] != "completed":
            continue
        counts[q.id] = _distinct([reference_value(q, seed, doc, result) for seed in range(1000, 1020)])
    low = {k: v for k, v in counts.items() if v < 10}
    assert not low, low


# designs that reach each question step (a fall or an unreachable plan ends at step 9, the walk)
REACHES = {7: list(DESIGNS), 8: list(DESIGNS),
           10: [n for n in DESIGNS if n in ("example2_completes", "example3_level_earth", "unreachable_fixed")],
           11: [n for n in DESIGNS if n in ("example2_completes", "example3_level_earth", "unreachable_fixed")]}


@pytest.mark.parametrize("name", ["falls_at_t0", "falls_at_2s", "example2_completes", "unreachable", "unreachable_fixed"])
def test_every_selected_question_has_a_key_on_every_design_that_reaches_its_step(name):
    """Issue #9: no E_KEY_UNAVAILABLE for a design that reaches the step — instants are drawn within the
    evaluated samples; steps 7 and 8 have keys for any valid design (also a fall at t = 0, an unreachable plan)."""
    doc, result = DESIGNS[name], _result(name)
    assert result["status"] == {"falls_at_t0": "fell", "falls_at_2s": "fell", "unreachable": "unreachable"}.get(
        name, "completed")
    for seed in range(40):
        for q in select_questions(seed):
            if q.kind != "numeric" or name not in REACHES[QUESTION_STEPS[q.step]]:
                continue
            view = present(q, seed, doc)
            assert view["ready"] and view["givens"], (name, seed, q.id)
            assert math.isfinite(reference_value(q, seed, doc, result)), (name, seed, q.id)


def test_fallen_designs_keep_keys_of_later_steps_where_the_run_has_them():
    """Beyond the rule: on a design that fell at 2 s every numeric question but s̄ still has a key
    (instants inside the evaluated samples), so a student sent back never meets a dead end."""
    doc, result = DESIGNS["falls_at_2s"], _result("falls_at_2s")
    n = result["summary"]["first_exit"]["sample_index"]
    for seed in range(20):
        for q in NUMERIC:
            if q.needs == "completed":
                continue
            view = present(q, seed, doc)
            t = next((p["value"] for p in view["parameters"] if p["name"] == "t"), None)
            reads_run = any("(" in g["symbol"] and not g["symbol"].endswith("(0)") for g in view["givens"])
            if t is not None and reads_run:  # a value of the run at t: t is an evaluated sample
                assert round(t / 0.01) <= n, q.id
            assert math.isfinite(reference_value(q, seed, doc, result))


def test_variants_are_deterministic_per_seed_and_question():
    doc, result = DESIGNS["example2_completes"], _result("example2_completes")
    for q in NUMERIC:
        assert present(q, 5, doc) == present(q, 5, doc)
        assert reference_value(q, 5, doc, result) == reference_value(q, 5, doc, dict(result))


def test_reference_value_follows_the_design_it_is_given():
    """The key is of the design passed in: the same seed on a changed design gives another key."""
    base = DESIGNS["example2_completes"]
    wider = {**base, "frame": {**base["frame"], "width_mm": 500}}
    q = BY_ID["m_body_resized"]
    k0 = reference_value(q, 3, base, _result("example2_completes"))
    k1 = reference_value(q, 3, wider, quadlab.simulate(wider))
    assert k0 != k1
    assert answer(present(q, 3, wider)) == pytest.approx(k1, rel=1e-12)


def test_invalid_design_shows_the_prompt_with_symbols():
    view = present(BY_ID["m_body_resized"], 1, {})
    assert view["ready"] is False and view["parameters"] == [] and view["givens"] == []
    assert r"\Delta l" in view["prompt_en"] and "«" not in view["prompt_en"]
    with pytest.raises(KeyUnavailable):
        reference_value(BY_ID["m_body_resized"], 1, {}, {"status": "invalid_input"})


def test_reference_value_refuses_choice_questions():
    with pytest.raises(ValueError):
        reference_value(BY_ID["zmp_shift_sign"], 1, DESIGNS["example2_completes"], {})


def test_choice_distractors_include_the_guides_misprints():
    """SPEC §9 errata used as distractors (β drops −L1², ellipse ends at 2S, z_K with cos β, Rot(Y, +θ))."""
    assert r"\beta=-\arccos\frac{x^2+z^2-L_2^2}{2L_1L_2}" in BY_ID["ik_beta_formula"].options[1:]
    assert r"x_L=S\big[1-\cos(\pi u)\big]" in BY_ID["ellipse_path"].options[1:]
    assert r"{}^Fz_{K_i}=-L_1\cos\beta_i" in BY_ID["knee_fk_formula"].options[1:]
    assert any(o.startswith(r"\mathrm{Rot}(Y,\theta)") for o in BY_ID["slope_rotation"].options[1:])
    assert r"\mathcal V_1=m_1gL_1(1-\cos\alpha)" in BY_ID["thigh_potential"].options[1:]
    assert r"-\tfrac12L_1L_2\sin\beta\,\dot\beta^2" in BY_ID["tau1_velocity_term"].options[1:]


def _screen_formulas() -> list[str]:
    """The formula constants the web steps print (web/src/model/formulas.ts), as LaTeX."""
    text = (ROOT / "web" / "src" / "model" / "formulas.ts").read_text()
    consts = re.findall(r'export const \w+_LATEX\s*=\s*((?:"(?:[^"\\]|\\.)*"\s*\+?\s*)+);', text)
    out = []
    for c in consts:
        parts = re.findall(r'"((?:[^"\\]|\\.)*)"', c)
        out.append("".join(parts).encode().decode("unicode_escape"))
    return out


def _norm(tex: str) -> str:
    return re.sub(r"\\[,;:!]|\s|\\mathrm\{d\}|\\text\{[^}]*\}|\\ ", "", tex).replace(r"\mathrm d", "d").replace("_j", "_k")


def test_no_choice_answer_is_a_formula_the_screens_print():
    """Issue #6: no step shows the correct option of a choice question (τ = Jᵀf, Lagrange's equation, …)."""
    shown = [_norm(f) for f in _screen_formulas()]
    assert len(shown) >= 3, "formulas.ts still has its formula constants"
    for q in CHOICE:
        correct = _norm(q.formula)
        assert not any(correct in s or s in correct for s in shown), q.id


def test_two_input_what_ifs_equal_the_engine_run_of_the_changed_design():
    """An independent route: the design changed as the prompt says, simulated whole, reports the key."""
    doc, result = DESIGNS["example2_completes"], _result("example2_completes")
    for seed in range(5):
        p = {x["name"]: x["value"] for x in present(BY_ID["m_body_resized"], seed, doc)["parameters"]}
        changed = {**doc, "frame": {**doc["frame"], "length_mm": 900 + p["dl"], "width_mm": 600 + p["dw"]}}
        assert reference_value(BY_ID["m_body_resized"], seed, doc, result) == pytest.approx(
            quadlab.simulate(changed)["summary"]["masses_kg"]["frame_plate"], rel=1e-12)
        p = {x["name"]: x["value"] for x in present(BY_ID["m_shank_section"], seed, doc)["parameters"]}
        changed = {**doc, "legs": {**doc["legs"], "section": {"type": "rect_solid", "a_mm": p["a"], "b_mm": p["b"]},
                                   "L2_mm": 420 + p["dL"]}}
        assert reference_value(BY_ID["m_shank_section"], seed, doc, result) == pytest.approx(
            quadlab.simulate(changed)["summary"]["masses_kg"]["shank"], rel=1e-12)


def test_a_harvest_of_twenty_attempts_rarely_repeats_an_attempts_parameters():
    """Replaying keys needs the same parameters: 20 throw-away attempts on the same design repeat a
    new attempt's parameters in at most 2 of 30 new attempts, for every numeric question."""
    doc = DESIGNS["example2_completes"]

    def params(q, s):
        return tuple((p["name"], p["value"]) for p in present(q, s, doc)["parameters"])

    for q in NUMERIC:
        harvest = {params(q, s) for s in range(100, 120)}
        repeats = sum(params(q, t) in harvest for t in range(30))
        assert repeats <= 2, (q.id, repeats)
