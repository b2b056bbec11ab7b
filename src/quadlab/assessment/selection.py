"""Which 12 questions a student is asked, their per-attempt parameters, and what is shown before an answer.

Everything here is deterministic in the attempt's secret seed: the selection, the option order of
a choice question and the parameters of a numeric question (per (seed, question id), drawn over
the design the question is asked on).
"""
from __future__ import annotations

import random
import string
from typing import Any, Mapping

import numpy as np

from quadlab.assessment.bank import BANK, BY_ID, KNOWLEDGE_POINTS, QUESTION_STEPS, Params, Question
from quadlab.assessment.context import Context, KeyUnavailable, context
from quadlab.assessment.grading import QUESTIONS_PER_ATTEMPT, tolerance
from quadlab.assessment.variants import fill, rng_for, symbolic

PER_STEP = QUESTIONS_PER_ATTEMPT // len(QUESTION_STEPS)  # 3 questions in each question step
MIN_NUMERIC = 5
MIN_CHOICE = 3
REDRAWS = 40  # a draw whose key a screen shows is drawn again (from the same seeded generator)
SHOWN_MARGIN = 2.0  # … when it is within this many grading tolerances of a shown number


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


# --- numeric parameters ---------------------------------------------------------------------------

def _numbers(x: Any, out: list[float]) -> None:
    if isinstance(x, bool) or x is None or isinstance(x, str):
        return
    if isinstance(x, (int, float)):
        out.append(float(x))
    elif isinstance(x, dict):
        for v in x.values():
            _numbers(v, out)
    elif isinstance(x, (list, tuple)):
        for v in x:
            _numbers(v, out)
    elif isinstance(x, np.ndarray):
        if x.dtype.kind in "fiu":
            out.extend(float(v) for v in x.ravel())
        elif x.dtype == object:
            _numbers(x.tolist(), out)


def shown_numbers(ctx: Context, instants: list[int]) -> np.ndarray:
    """Every number the student's screens show of this design before an answer: the summary (live
    preview: masses, CoM, area; plan; run) and every time-series value at the given samples."""
    cached = ctx.__dict__.get("_summary_numbers")
    if cached is None:
        cached = []
        _numbers(ctx.result["summary"], cached)
        _numbers((ctx.result.get("extensions") or {}).get("summary"), cached)
        ctx.__dict__["_summary_numbers"] = cached
    out: list[float] = list(cached)
    for j in instants:
        for key in ("body_center_mm", "pitch_deg", "hip_mm", "knee_mm", "foot_mm", "alpha_deg", "beta_deg",
                    "com_mm", "com_acc_mm_s2", "zmp_mm", "margin_mm", "joint_torque_Nm", "contact_force_B_N",
                    "contact_force_F_N"):
            try:
                out.extend(np.atleast_1d(ctx.sample(key, j)).ravel().tolist())
            except KeyUnavailable:
                pass
    values = np.asarray(out, dtype=float)
    return values[np.isfinite(values)]


def _instants(ctx: Context, params: Params) -> list[int]:
    return [int(round(p.value / ctx.design.dt)) for name, p in params.items() if name == "t"]


def _shown_clash(key: float, shown: np.ndarray) -> bool:
    return bool(np.any(np.abs(shown - key) <= SHOWN_MARGIN * tolerance(key)))


def parameters(question: Question, seed: int, ctx: Context) -> Params:
    """This attempt's parameters of a numeric question on this design (deterministic).

    A draw whose key lies within ``SHOWN_MARGIN`` grading tolerances of a number the screens show
    is drawn again (up to ``REDRAWS`` times) from the same seeded generator.
    """
    if question.kind != "numeric" or question.draw is None:
        raise ValueError(f"question {question.id!r} is not numeric")
    rng = rng_for(seed, question.id)
    params = question.draw(rng, ctx)
    for _ in range(REDRAWS):
        if not _shown_clash(question.key(ctx, params), shown_numbers(ctx, _instants(ctx, params))):
            break
        params = question.draw(rng, ctx)
    return params


def _ready(question: Question, ctx: Context) -> None:
    if question.needs == "completed" and ctx.status != "completed":
        raise KeyUnavailable(f"{question.id} needs a completed walk (the run {ctx.status})")


def reference_value(question: Question, seed: int, design: Mapping[str, Any], result: dict) -> float:
    """The numeric reference value, in ``question.unit``, of this attempt's variant on this design.

    Parameters
    ----------
    question : Question
    seed : int
        The attempt's secret seed.
    design : dict
        The attempt's input document (SPEC §2.1, mm) the question was issued on.
    result : dict
        ``quadlab.simulate(design)`` (any stride).

    Raises
    ------
    KeyUnavailable
        If the design is not valid, or the question needs a completed walk and the run did not complete.
    """
    if question.kind != "numeric" or question.key is None:
        raise ValueError(f"question {question.id!r} is not numeric")
    ctx = context(design, result)
    _ready(question, ctx)
    try:
        return float(question.key(ctx, parameters(question, seed, ctx)))
    except (KeyError, IndexError, TypeError) as exc:  # a missing branch of the document
        raise KeyUnavailable(f"{question.id}: {exc!r}") from exc


def present(question: Question, seed: int, design: Mapping[str, Any] | None) -> dict:
    """What the student sees before submitting: no key, tolerance, reference value or formula.

    ``design`` is the attempt's input document (mm) the question is asked on. A numeric question
    shows its drawn ``parameters`` in the prompt and lists ``givens``: values of the student's own
    design and run that the step's screen shows and the question needs. While the design is not
    yet valid (``ready`` false) the prompt names the parameters by their symbols.
    """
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
        "parameters": [],
        "givens": [],
        "ready": True,
    }
    if question.kind == "choice":
        view["options"] = [{"id": string.ascii_uppercase[i], "latex": question.options[k]}
                           for i, k in enumerate(option_order(seed, question.id))]
        return view
    try:
        ctx = context(design or {}, None)
        _ready(question, ctx)
        params = parameters(question, seed, ctx)
        givens = question.givens(ctx, params)
    except KeyUnavailable:
        view.update(prompt_zh=symbolic(question.prompt_zh, question.symbols),
                    prompt_en=symbolic(question.prompt_en, question.symbols), ready=False)
        return view
    view.update(prompt_zh=fill(question.prompt_zh, params), prompt_en=fill(question.prompt_en, params),
                parameters=[{"name": name, "symbol": p.symbol, "value": p.value if p.unit != "choice" else p.text,
                             "unit": "" if p.unit == "choice" else p.unit} for name, p in params.items()],
                givens=[g.view() for g in givens])
    return view
