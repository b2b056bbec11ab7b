"""The question bank: coverage, texts, and reference values against independent numbers."""
from __future__ import annotations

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
    # SPEC §4.26's twelve recommended items are all in the bank
    assert {q.recommended for q in BANK if q.recommended} == set(range(1, 13))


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
        else:
            with pytest.raises(KeyUnavailable):
                reference_value(q, result)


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
