"""What the API does, on a SQLAlchemy session: each write function is one transaction (one commit).

Handlers validate and call these; the engine is reached only through ``quadlab.simulate`` and the
assessment package (which reads the engine's result document).
"""
from __future__ import annotations

import math
import uuid
from collections import OrderedDict
from datetime import datetime, timezone
from threading import Lock
from typing import Any

import orjson
from sqlalchemy import select, update
from sqlalchemy.exc import IntegrityError
from sqlalchemy.orm import Session

import quadlab
from quadlab import assessment
from quadlab.assessment import BY_ID, KeyUnavailable
from quadlab.assessment.grading import DEFAULT_REL_TOL
from quadlab.engine.inputs import validate
from quadlab.service import steps as S
from quadlab.service.errors import ApiError, field_errors, forbidden, not_found
from quadlab.service.models import Attempt, AttemptQuestion, Design, Run, SchoolClass, Step, StepEvent, utcnow
from quadlab.service.security import digest, new_code, new_seed, new_token, token_matches

GRADED_DT_S = 0.01  # SPEC §4.18: only runs with Δt = 0.01 s count for the grade


def iso(dt: datetime | None) -> str | None:
    if dt is None:
        return None
    if dt.tzinfo is None:  # SQLite returns naive UTC
        dt = dt.replace(tzinfo=timezone.utc)
    return dt.isoformat()


# --- simulation of an attempt's design for answer keys ------------------------------------------

class _ResultCache:
    """A small LRU of engine results keyed by the canonical design JSON (keys need stride 1)."""

    def __init__(self, size: int = 16) -> None:
        self.simulate = quadlab.simulate  # the service sets the pool's (simulation.simulate_full)
        self._size = size
        self._items: OrderedDict[bytes, dict] = OrderedDict()
        self._lock = Lock()

    def get(self, design: dict) -> dict:
        key = orjson.dumps(design, option=orjson.OPT_SORT_KEYS)
        with self._lock:
            if key in self._items:
                self._items.move_to_end(key)
                return self._items[key]
        result = self.simulate({**design, "timeseries_stride": 1})
        with self._lock:
            self._items[key] = result
            while len(self._items) > self._size:
                self._items.popitem(last=False)
        return result


RESULTS = _ResultCache(size=4)


def invalid_design(errors: list[dict]) -> ApiError:
    """422 whose ``errors`` are the SPEC §2.12 errors of the design (field, code, zh-CN and English)."""
    return field_errors(errors)


# --- classes ------------------------------------------------------------------------------------

# The extreme leg designs of SPEC §2.6: H and h_max depend on L1, L2, so a teacher's value is
# accepted when it is valid for at least one student design (SPEC §2.11's ranges, by the engine).
_LEG_EXTREMES = ((320.0, 360.0), (420.0, 480.0))


def check_teacher_settings(settings: dict[str, Any]) -> None:
    """Validate a class's settings with the engine's own rules (SPEC §2.11); 422 with field errors."""
    keep = ("gait.", "dt_s", "s_ref")
    errors_by_legs = []
    for L1, L2 in _LEG_EXTREMES:
        doc = S.assemble({3: {"frame": {"material": "aluminium_alloy"}},
                          4: {"layout": {"2": "robotic_arm", "5": "radio_antenna", "8": "solar_panel"}},
                          5: {"legs": {"material": "titanium_alloy", "L1_mm": L1, "L2_mm": L2}}},
                         {k: v for k, v in settings.items() if k in ("gait", "dt_s", "s_ref")})
        result = validate(doc)
        errors_by_legs.append([e for e in result if e["field"].startswith(keep)] if isinstance(result, list) else [])
    if all(errors_by_legs):
        raise field_errors(errors_by_legs[0])


def create_class(session: Session, name: str, teacher_name: str, settings: dict[str, Any]) -> tuple[SchoolClass, str]:
    check_teacher_settings(settings)
    token = new_token()
    for _ in range(20):
        cls = SchoolClass(code=new_code(6), name=name, teacher_name=teacher_name,
                          teacher_token_hash=digest(token), settings=settings)
        session.add(cls)
        try:
            session.commit()
            return cls, token
        except IntegrityError:  # pragma: no cover - code collision
            session.rollback()
    raise RuntimeError("could not allocate a class code")  # pragma: no cover


def class_by_code(session: Session, code: str) -> SchoolClass:
    cls = session.scalar(select(SchoolClass).where(SchoolClass.code == code.strip().upper()))
    if cls is None:
        raise not_found("班级代码", "class code", code, field="class_code")
    return cls


def class_results(session: Session, code: str, teacher_token: str | None) -> dict[str, Any]:
    cls = class_by_code(session, code)
    if not token_matches(teacher_token, cls.teacher_token_hash):
        raise forbidden("教师令牌", "teacher token", "X-Teacher-Token")
    attempts = session.scalars(select(Attempt).where(Attempt.class_id == cls.id).order_by(Attempt.created_at)).all()
    return {"code": cls.code, "name": cls.name, "teacher_name": cls.teacher_name,
            "attempts": [attempt_summary(a) for a in attempts]}


# --- attempts -----------------------------------------------------------------------------------

def create_attempt(session: Session, student_name: str, student_number: str,
                   class_code: str | None) -> tuple[Attempt, str]:
    cls = class_by_code(session, class_code) if class_code else None
    token = new_token()
    attempt = Attempt(id=str(uuid.uuid4()), token_hash=digest(token), student_name=student_name,
                      student_number=student_number, class_id=cls.id if cls else None, seed=new_seed(),
                      status="in_progress", next_step=1)
    session.add(attempt)
    for pos, q in enumerate(assessment.select_questions(attempt.seed), start=1):
        session.add(AttemptQuestion(attempt_id=attempt.id, position=pos, question_id=q.id,
                                    step_number=assessment.QUESTION_STEPS[q.step]))
    session.commit()
    return attempt, token


def owned_attempt(session: Session, attempt_id: str, token: str | None) -> Attempt:
    """The attempt, if ``token`` is its attempt token: 404 if it does not exist, 403 if the token is wrong."""
    try:
        uuid.UUID(attempt_id)
    except ValueError:
        raise not_found("实验记录", "attempt", attempt_id, field="attempt_id") from None
    attempt = session.get(Attempt, attempt_id)
    if attempt is None:
        raise not_found("实验记录", "attempt", attempt_id, field="attempt_id")
    if not token_matches(token, attempt.token_hash):
        raise forbidden("实验令牌", "attempt token", "X-Attempt-Token")
    return attempt


def _settings(attempt: Attempt) -> dict[str, Any]:
    return dict(attempt.school_class.settings or {}) if attempt.school_class else {}


def design_of(attempt: Attempt) -> dict[str, Any]:
    """The attempt's current SPEC §2.1 input document (design steps 2–6 + the class's settings)."""
    return S.assemble({s.number: s.inputs for s in attempt.steps}, _settings(attempt))


def _require_open(attempt: Attempt, allow_report: bool = False) -> None:
    if attempt.status == "finished" and not allow_report:
        raise ApiError(409, "E_FINISHED", "该实验已提交结束，不能再修改。", "the attempt is finished and can no longer change.")


def _require_reached(attempt: Attempt, number: int) -> None:
    if number > attempt.next_step:
        missing = attempt.next_step
        raise ApiError(409, "E_STEP_ORDER",
                       f"请先完成第 {missing} 步（{S.STEPS[missing - 1][2]}），才能进行第 {number} 步。",
                       f"finish step {missing} ({S.STEPS[missing - 1][3]}) before step {number}.",
                       field="step", next_step=missing)


def _step_number(number: int) -> int:
    if not 1 <= number <= S.LAST:
        raise ApiError(404, "E_NOT_FOUND", f"步骤 {number} 不存在（允许 1 – {S.LAST}）。",
                       f"step {number} does not exist (allowed 1 – {S.LAST}).", field="step")
    return number


def _step_row(session: Session, attempt: Attempt, number: int) -> Step:
    for s in attempt.steps:
        if s.number == number:
            return s
    row = Step(attempt_id=attempt.id, number=number, name=S.NAMES[number], inputs={}, repeat_count=0)
    session.add(row)
    attempt.steps.append(row)
    return row


def open_step(session: Session, attempt: Attempt, number: int) -> Step:
    """Record that the student opened step ``number`` (its start time)."""
    _step_number(number)
    _require_open(attempt, allow_report=number == S.REPORT_STEP)
    _require_reached(attempt, number)
    row = _step_row(session, attempt, number)
    row.opened_at = utcnow()
    session.commit()
    return row


def _check_design_step(attempt: Attempt, number: int, inputs: dict[str, Any]) -> None:
    """Validate the design as far as it is known: errors of the fields owned by steps 2…number."""
    from quadlab.engine.inputs import validate

    unknown = sorted(set(inputs) - set(S.DESIGN_KEYS[number]))
    if unknown:
        raise ApiError(422, "E_FIELD", f"第 {number} 步不接受字段 {', '.join(unknown)}（允许：{', '.join(S.DESIGN_KEYS[number])}）。",
                       f"step {number} does not take {', '.join(unknown)} (allowed: {', '.join(S.DESIGN_KEYS[number])}).",
                       field=unknown[0])
    saved = {s.number: s.inputs for s in attempt.steps if s.repeat_count}
    saved[number] = inputs
    doc = S.assemble(saved, _settings(attempt))
    known = {n for n in S.DESIGN_KEYS if n in saved and n <= number}
    outcome = validate(doc)
    if isinstance(outcome, list):
        errors = [e for e in outcome if S.owner(e["field"]) in known]
        if errors:
            raise invalid_design(errors)


def save_step(session: Session, attempt: Attempt, number: int, inputs: dict[str, Any],
              result: dict[str, Any] | None, started_at: datetime | None) -> Step:
    """Save one step (one transaction): the order rule, the design check, the step's own rule."""
    _step_number(number)
    _require_open(attempt, allow_report=number == S.REPORT_STEP)
    _require_reached(attempt, number)
    if number in S.DESIGN_KEYS:
        _check_design_step(attempt, number, inputs)
    if number in assessment.QUESTION_STEPS.values():
        open_q = [q.question_id for q in attempt.questions if q.step_number == number and q.submitted_at is None]
        if open_q:
            raise ApiError(409, "E_QUESTIONS_OPEN", f"请先提交本步的全部题目：{', '.join(open_q)}。",
                           f"submit every question of this step first: {', '.join(open_q)}.",
                           field="questions", questions=open_q)
        answered = [q for q in attempt.questions if q.step_number == number]
        result = {**(result or {}), "questions": [{"id": q.question_id, "points": q.points} for q in answered],
                  "points": sum(q.points or 0 for q in answered)}
    if number == S.WALK_STEP:
        last = attempt.runs[-1] if attempt.runs else None
        if last is None or last.status != "completed" or last.design != design_of(attempt):
            raise ApiError(409, "E_RUN_REQUIRED", "请先用当前设计完成一次完整的行走仿真。",
                           "run the walk with the current design first; it must complete.", field="run")
        result = {**(result or {}), "run_id": last.id, "status": last.status, "s_bar": last.s_bar}
    if number == S.RESULT_STEP:
        result = {**(result or {}), **grade_summary(attempt)}
    now = utcnow()
    row = _step_row(session, attempt, number)
    start = started_at or row.opened_at or now
    row.inputs = inputs
    row.result = result
    row.repeat_count = (row.repeat_count or 0) + 1
    row.started_at = start
    row.ended_at = now
    row.opened_at = None
    session.add(StepEvent(attempt_id=attempt.id, number=number, repeat=row.repeat_count, inputs=inputs,
                          result=result, started_at=start, ended_at=now))
    if number == attempt.next_step:
        attempt.next_step = number + 1
    session.commit()
    return row


# --- runs ---------------------------------------------------------------------------------------

def run_attempt(session: Session, attempt: Attempt, stride: int,
                simulate=quadlab.simulate) -> tuple[Run, dict[str, Any]]:
    """Simulate the attempt's design (one transaction): record the run, send the student back on failure.

    ``simulate`` maps an input document to its result document (the service passes the pool's).
    """
    _require_open(attempt)
    _require_reached(attempt, S.WALK_STEP)
    design = design_of(attempt)
    result = simulate({**design, "timeseries_stride": stride})
    if result["status"] == "invalid_input":
        raise invalid_design(result["errors"])
    summary = result["summary"]
    score = summary["score"]
    dt = float(result["input"]["dt_s"])
    completed = result["status"] == "completed"
    run = Run(attempt_id=attempt.id, design=design, status=result["status"], dt_s=dt, s_bar=summary["s_bar"],
              stability_points=float(score["stability_points"]),
              stability_points_rounded=float(score["stability_points_rounded"]),
              counts_for_grade=completed and math.isclose(dt, GRADED_DT_S, rel_tol=0, abs_tol=1e-12),
              first_exit=_plain(summary["first_exit"]), unreachable=_plain(summary["unreachable"]))
    session.add(run)
    attempt.runs.append(run)
    session.flush()
    if result["status"] == "fell":
        attempt.next_step = min(attempt.next_step, S.INSTRUMENT_STEP)
        attempt.return_to = {"step": S.INSTRUMENT_STEP, "reason": "fell", "run_id": run.id,
                             "first_exit": run.first_exit}
    elif result["status"] == "unreachable":
        attempt.next_step = min(attempt.next_step, S.GEOMETRY_STEP)
        attempt.return_to = {"step": S.GEOMETRY_STEP, "steps": [3, 4, 5, 6], "reason": "unreachable",
                             "run_id": run.id, "unreachable": run.unreachable}
    else:
        attempt.return_to = None
    if run.counts_for_grade and attempt.graded_run_id is None:
        attempt.graded_run_id = run.id
        attempt.stability_points = run.stability_points_rounded
    session.commit()
    return run, result


def _plain(x: Any) -> Any:
    return orjson.loads(quadlab.dumps(x)) if x is not None else None


def run_view(run: Run) -> dict[str, Any]:
    return {"id": run.id, "status": run.status, "dt_s": run.dt_s, "s_bar": run.s_bar,
            "stability_points": run.stability_points, "stability_points_rounded": run.stability_points_rounded,
            "counts_for_grade": run.counts_for_grade, "first_exit": run.first_exit,
            "unreachable": run.unreachable, "created_at": iso(run.created_at)}


# --- questions ----------------------------------------------------------------------------------

def _rel_tol(attempt: Attempt) -> float:
    return float(_settings(attempt).get("rel_tol", DEFAULT_REL_TOL))


def question_view(attempt: Attempt, row: AttemptQuestion) -> dict[str, Any]:
    q = BY_ID[row.question_id]
    view = assessment.present(q, attempt.seed)
    view["position"] = row.position
    view["submitted"] = row.submitted_at is not None
    if row.submitted_at is not None:  # only now: the key, the formula and the points
        view.update(_submitted_part(q, row))
    return view


def _submitted_part(q, row: AttemptQuestion) -> dict[str, Any]:
    reference = {"formula": q.formula, "unit": q.unit, **(row.key or {})}
    if q.kind == "numeric":
        reference["tolerance"] = row.key.get("tolerance") if row.key else None
    return {"answer": (row.answer or {}).get("value"), "points": row.points, "correct": row.correct,
            "reference": reference, "submitted_at": iso(row.submitted_at)}


def _parse_answer(q, answer: Any) -> float | str:
    if q.kind == "numeric":
        if isinstance(answer, str):
            try:
                answer = float(answer.strip())
            except ValueError:
                answer = None
        if isinstance(answer, bool) or not isinstance(answer, (int, float)) or not math.isfinite(answer):
            raise ApiError(422, "E_ANSWER", f"答案必须是一个有限的数（单位 {q.unit or '无量纲'}）。",
                           f"the answer must be a finite number (unit {q.unit or 'dimensionless'}).", field="answer")
        return float(answer)
    letters = [chr(ord("A") + i) for i in range(len(q.options))]
    if not isinstance(answer, str) or answer.strip().upper() not in letters:
        raise ApiError(422, "E_ANSWER", f"答案必须是选项之一：{', '.join(letters)}。",
                       f"the answer must be one of the options {', '.join(letters)}.", field="answer")
    return answer.strip().upper()


def submit_answer(session: Session, attempt: Attempt, question_id: str, answer: Any) -> dict[str, Any]:
    """Grade one answer on the server (one transaction). The first submission counts; a second is 409."""
    _require_open(attempt)
    row = next((r for r in attempt.questions if r.question_id == question_id), None)
    if row is None:
        raise not_found("本次实验的题目", "question of this attempt", question_id, field="question_id")
    if row.submitted_at is not None:
        raise ApiError(409, "E_ALREADY_ANSWERED", "这道题已经提交过，以第一次提交为准。",
                       "this question was already submitted; the first submission counts.", field="question_id")
    _require_reached(attempt, row.step_number)
    q = BY_ID[question_id]
    value = _parse_answer(q, answer)
    rel_tol = _rel_tol(attempt)
    if q.kind == "numeric":
        design = design_of(attempt)
        result = RESULTS.get(design)
        if result["status"] == "invalid_input":
            raise invalid_design(result["errors"])
        try:
            ref = assessment.reference_value(q, result)
        except KeyUnavailable:
            raise ApiError(409, "E_KEY_UNAVAILABLE", "你当前的设计在仿真中未到达此题所需的时刻，请先修改设计使行走完成。",
                           "your current design stops before the instant this question needs; "
                           "change the design so that the walk completes.", field="question_id") from None
        key = {"value": ref, "tolerance": assessment.tolerance(ref, rel_tol)}
        points = assessment.grade(q, value, ref, rel_tol)
    else:
        letter = assessment.choice_key(attempt.seed, question_id)
        key = {"option": letter}
        points = assessment.grade(q, value, letter, rel_tol)
    now = utcnow()
    done = session.execute(
        update(AttemptQuestion)
        .where(AttemptQuestion.id == row.id, AttemptQuestion.submitted_at.is_(None))
        .values(answer={"value": value}, key=key, points=points, correct=points > 0, submitted_at=now)
    )
    if done.rowcount != 1:  # a concurrent first submission won
        session.rollback()
        raise ApiError(409, "E_ALREADY_ANSWERED", "这道题已经提交过，以第一次提交为准。",
                       "this question was already submitted; the first submission counts.", field="question_id")
    session.commit()
    session.refresh(row)
    view = question_view(attempt, row)
    view["quiz_points"] = quiz_points(attempt)
    return view


# --- grade --------------------------------------------------------------------------------------

def quiz_points(attempt: Attempt) -> int:
    return sum(q.points or 0 for q in attempt.questions)


def grade_summary(attempt: Attempt) -> dict[str, Any]:
    """Quiz points (12 × 5) + stability points of the first completed run with Δt = 0.01 s (SPEC §4.26)."""
    quiz = quiz_points(attempt)
    stab = attempt.stability_points
    return {"quiz_points": quiz, "quiz_max": assessment.QUESTIONS_PER_ATTEMPT * assessment.POINTS_PER_QUESTION,
            "stability_points": stab, "stability_max": 40, "graded_run_id": attempt.graded_run_id,
            "grade": None if stab is None else round(quiz + stab, 1)}


def finish(session: Session, attempt: Attempt) -> Attempt:
    _require_open(attempt)
    _require_reached(attempt, S.REPORT_STEP)
    attempt.status = "finished"
    attempt.finished_at = utcnow()
    session.commit()
    return attempt


def attempt_summary(attempt: Attempt) -> dict[str, Any]:
    return {"attempt_id": attempt.id, "student_name": attempt.student_name,
            "student_number": attempt.student_number, "status": attempt.status, "next_step": attempt.next_step,
            "runs": len(attempt.runs), "created_at": iso(attempt.created_at),
            "finished_at": iso(attempt.finished_at), **grade_summary(attempt)}


def attempt_state(attempt: Attempt) -> dict[str, Any]:
    rows = {s.number: s for s in attempt.steps}
    steps = []
    for n, name, zh, en in S.STEPS:
        s = rows.get(n)
        steps.append({"number": n, "name": name, "title_zh": zh, "title_en": en, "done": n < attempt.next_step,
                      "repeat_count": s.repeat_count if s else 0, "inputs": s.inputs if s else None,
                      "result": s.result if s else None, "started_at": iso(s.started_at) if s else None,
                      "ended_at": iso(s.ended_at) if s else None})
    return {**attempt_summary(attempt), "class_code": attempt.school_class.code if attempt.school_class else None,
            "teacher_settings": _settings(attempt), "return_to": attempt.return_to, "design": design_of(attempt),
            "steps": steps, "runs_list": [run_view(r) for r in attempt.runs],
            "questions_answered": sum(q.submitted_at is not None for q in attempt.questions),
            "questions_total": len(attempt.questions)}


def step_events(session: Session, attempt: Attempt) -> list[dict[str, Any]]:
    """Every save of every step, in order (the ilab-x record of the experiment)."""
    rows = session.scalars(select(StepEvent).where(StepEvent.attempt_id == attempt.id).order_by(StepEvent.id)).all()
    return [{"number": e.number, "name": S.NAMES[e.number], "repeat": e.repeat, "inputs": e.inputs,
             "result": e.result, "started_at": iso(e.started_at), "ended_at": iso(e.ended_at)} for e in rows]


# --- shared designs -----------------------------------------------------------------------------

def share_design(session: Session, document: dict[str, Any]) -> Design:
    for _ in range(20):
        row = Design(code=new_code(8), document=document)
        session.add(row)
        try:
            session.commit()
            return row
        except IntegrityError:  # pragma: no cover - code collision
            session.rollback()
    raise RuntimeError("could not allocate a design code")  # pragma: no cover


def get_design(session: Session, code: str) -> Design:
    row = session.get(Design, code.strip().upper())
    if row is None:
        raise not_found("设计代码", "design code", code, field="code")
    return row
