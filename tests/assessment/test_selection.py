"""12 questions per attempt, chosen per student, deterministic, covering every knowledge point."""
from __future__ import annotations

import string
from collections import Counter

import orjson
import pytest

import quadlab
from quadlab.assessment import (BY_ID, KNOWLEDGE_POINTS, QUESTION_STEPS, choice_key, option_order, present,
                                reference_value, select_questions)
from quiz_reference import example2_input


@pytest.mark.parametrize("seed", range(200))
def test_selection_rules(seed):
    chosen = select_questions(seed)
    assert len(chosen) == 12 and len({q.id for q in chosen}) == 12
    assert {q.knowledge_point for q in chosen} == set(KNOWLEDGE_POINTS)
    assert Counter(q.step for q in chosen) == {s: 3 for s in QUESTION_STEPS}
    steps = [QUESTION_STEPS[q.step] for q in chosen]
    assert steps == sorted(steps), "ordered by experiment step"
    assert sum(q.kind == "numeric" for q in chosen) >= 5
    assert sum(q.kind == "choice" for q in chosen) >= 3


def test_selection_is_deterministic_and_per_student():
    assert [q.id for q in select_questions(12345)] == [q.id for q in select_questions(12345)]
    sets = {tuple(q.id for q in select_questions(s)) for s in range(50)}
    assert len(sets) > 25, "different students get different questions"


@pytest.mark.parametrize("seed", [0, 1, 2**61 + 7])
def test_option_order_and_key(seed):
    for qid, q in BY_ID.items():
        if q.kind != "choice":
            continue
        order = option_order(seed, qid)
        assert sorted(order) == list(range(len(q.options)))
        view = present(q, seed, None)
        letter = choice_key(seed, qid)
        shown = {o["id"]: o["latex"] for o in view["options"]}
        assert list(shown) == list(string.ascii_uppercase[:len(q.options)])
        assert shown[letter] == q.formula, "the key letter points at the correct formula"


def test_correct_option_position_varies():
    letters = Counter(choice_key(seed, "zmp_shift_sign") for seed in range(200))
    assert len(letters) == 4 and min(letters.values()) > 20


def test_presentation_carries_no_key():
    doc = example2_input()
    result = quadlab.simulate(doc)
    for seed in (3, 4):
        for q in select_questions(seed):
            view = present(q, seed, doc)
            assert set(view) >= {"prompt_zh", "prompt_en", "unit", "options", "parameters", "givens"}
            assert not {"formula", "key", "reference", "tolerance", "correct", "answer"} & set(view)
            text = orjson.dumps(view).decode()
            if q.kind == "numeric":
                assert q.formula not in text
                key = reference_value(q, seed, doc, result)
                assert all(abs(g["value"] - key) > 1e-9 * max(1.0, abs(key)) for g in view["givens"]), q.id
