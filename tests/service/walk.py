"""A whole experiment of Example 2 driven through the API (test helper for the concurrency and ilab-x tests)."""
from __future__ import annotations

from conftest import example
from quiz_reference import answer
from student import Student

EX2 = "example2_centre_column"


def _letter(q: dict, right: bool) -> str:
    from quadlab.assessment import BY_ID

    formula = BY_ID[q["id"]].formula  # the bank's correct option, located in the student's shuffled list
    correct = next(o["id"] for o in q["options"] if o["latex"] == formula)
    return correct if right else next(o["id"] for o in q["options"] if o["id"] != correct)


def answer_step(s: Student, step: int, wrong: int = 0) -> None:
    """Answer the step's questions: all right (keys computed by hand from each view) but the last ``wrong``."""
    qs = [q for q in s.questions() if q["step_number"] == step and not q["submitted"]]
    for i, q in enumerate(qs):
        right = i < len(qs) - wrong
        value = (answer(q) if right else answer(q) * 1.5 + 7.0) if q["kind"] == "numeric" else _letter(q, right)
        r = s.answer(q["id"], value)
        assert r.status_code == 200, r.text
    s.ok(step)


def to_walk(s: Student) -> None:
    s.ok(1)
    s.design_steps(example(EX2))
    answer_step(s, 7)
    answer_step(s, 8)


def finish_whole(s: Student, finish: bool = True) -> None:
    """Example 2 to the end: right answers but two of step 11's three; step 12 saved twice; the report; finish."""
    to_walk(s)
    r = s.run(stride=200)
    assert r.status_code == 200 and r.json()["run"]["counts_for_grade"] is True, r.text
    s.ok(9)
    answer_step(s, 10)
    answer_step(s, 11, wrong=2)
    s.ok(12)
    s.ok(12)
    s.ok(13, {"printed": True})
    if not finish:
        return
    r = s.finish()
    assert r.status_code == 200 and r.json()["status"] == "finished", r.text
