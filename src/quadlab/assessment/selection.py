"""Which 12 questions a student is asked, and in which option order (deterministic from a seed)."""
from __future__ import annotations

import random
import string

from quadlab.assessment.bank import BANK, BY_ID, KNOWLEDGE_POINTS, QUESTION_STEPS, Question
from quadlab.assessment.grading import QUESTIONS_PER_ATTEMPT

PER_STEP = QUESTIONS_PER_ATTEMPT // len(QUESTION_STEPS)  # 3 questions in each question step
MIN_NUMERIC = 5
MIN_CHOICE = 3


def _acceptable(chosen: list[Question]) -> bool:
    kps = {q.knowledge_point for q in chosen}
    numeric = sum(q.kind == "numeric" for q in chosen)
    return kps == set(KNOWLEDGE_POINTS) and numeric >= MIN_NUMERIC and len(chosen) - numeric >= MIN_CHOICE


def select_questions(seed: int, bank: tuple[Question, ...] = BANK) -> list[Question]:
    """12 distinct questions, 3 per question step, covering every knowledge point.

    Deterministic in ``seed``; ordered by experiment step, then by bank order. Draws are repeated
    with the same generator until the coverage rules hold (they hold for a large fraction of draws).
    """
    rng = random.Random(int(seed))
    pools = {step: [q for q in bank if q.step == step] for step in QUESTION_STEPS}
    for _ in range(10_000):
        chosen = [q for step in QUESTION_STEPS for q in rng.sample(pools[step], PER_STEP)]
        if _acceptable(chosen):
            order = {q.id: i for i, q in enumerate(bank)}
            return sorted(chosen, key=lambda q: (QUESTION_STEPS[q.step], order[q.id]))
    raise RuntimeError("the question bank cannot cover every knowledge point")  # pragma: no cover


def option_order(seed: int, question_id: str) -> list[int]:
    """Permutation of a choice question's options shown to this student (bank index per letter)."""
    q = BY_ID[question_id]
    order = list(range(len(q.options)))
    random.Random(f"{int(seed)}:{question_id}").shuffle(order)
    return order


def choice_key(seed: int, question_id: str) -> str:
    """Letter (A, B, …) under which this student sees the correct option (bank index 0)."""
    return string.ascii_uppercase[option_order(seed, question_id).index(0)]


def present(question: Question, seed: int) -> dict:
    """What the student sees before submitting: no key, tolerance, reference value or formula."""
    view = {
        "id": question.id,
        "kind": question.kind,
        "step": question.step,
        "step_number": QUESTION_STEPS[question.step],
        "knowledge_point": question.knowledge_point,
        "knowledge_point_zh": KNOWLEDGE_POINTS[question.knowledge_point][0],
        "knowledge_point_en": KNOWLEDGE_POINTS[question.knowledge_point][1],
        "prompt_zh": question.prompt_zh,
        "prompt_en": question.prompt_en,
        "unit": question.unit,
        "options": [],
    }
    if question.kind == "choice":
        view["options"] = [{"id": string.ascii_uppercase[i], "latex": question.options[k]}
                           for i, k in enumerate(option_order(seed, question.id))]
    return view
