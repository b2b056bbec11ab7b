"""Grading of one answer (SPEC §4.26): one small pure function."""
from __future__ import annotations

import math
from typing import NamedTuple

POINTS_PER_QUESTION = 5  # SPEC §4.26: 12 questions × 5 points
QUESTIONS_PER_ATTEMPT = 12


class Range(NamedTuple):
    """A setting's allowed interval: lo … hi, an end excluded when its ``*_open`` is True."""

    lo: float
    hi: float
    lo_open: bool = False
    hi_open: bool = False


DEFAULT_REL_TOL = 0.005  # SPEC §4.26, a teacher setting [-]
REL_TOL_RANGE = Range(0.0, 0.1, lo_open=True)  # 0 < rel_tol ≤ 0.1 [-] (docs/decisions.md, teacher settings)
REL_TOL_LABEL = ("数值答案相对容差", "relative tolerance of numeric answers")  # (zh-CN, en)
ABS_TOL = 0.01  # SPEC §4.26, in the displayed unit
ROUNDING_SLACK = 1e-9  # relative: an answer typed exactly at the bound (1.01 for 1.0) is accepted


def tolerance(key: float, rel_tol: float = DEFAULT_REL_TOL) -> float:
    """max(rel_tol·|a_ref|, 0.01) in the displayed unit (SPEC §4.26)."""
    return max(rel_tol * abs(key), ABS_TOL)


def grade(question, answer, key, rel_tol: float = DEFAULT_REL_TOL) -> int:
    """Points for one answer: 5 if it is accepted, otherwise 0 (a wrong answer costs only its 5 points).

    Parameters
    ----------
    question : Question
        The bank entry (only its ``kind`` is used).
    answer : float or str
        A number in the displayed unit for ``numeric`` questions, an option letter for ``choice``.
    key : float or str
        The reference value (from the engine) or the letter of the correct option.
    rel_tol : float
        Relative tolerance of numeric answers [-].
    """
    if question.kind == "numeric":
        if isinstance(answer, bool) or not isinstance(answer, (int, float)) or not math.isfinite(answer):
            return 0
        bound = tolerance(float(key), rel_tol) * (1.0 + ROUNDING_SLACK)
        return POINTS_PER_QUESTION if abs(float(answer) - float(key)) <= bound else 0
    return POINTS_PER_QUESTION if isinstance(answer, str) and answer.strip().upper() == key else 0
