"""The teacher's gradebook: one row per student, computed by SQL (a window function picks each
student's counted attempt); sorted, filtered and paginated on the server; CSV and XLSX export."""
from __future__ import annotations

import csv
import io
from typing import Any, Literal

from sqlalchemy import case, func, select
from sqlalchemy.orm import Session

from quadlab import assessment
from quadlab.service.accounts import aware
from quadlab.service.models import Attempt, AttemptQuestion, Run, SchoolClass, User

SortKey = Literal["student_number", "name", "attempts", "grade", "quiz_points", "s_bar", "stability_points",
                  "time_used_s", "status"]
StatusFilter = Literal["completed", "fell", "unreachable", "no_run", "not_started"]
XLSX = "application/vnd.openxmlformats-officedocument.spreadsheetml.sheet"
QUESTIONS = assessment.QUESTIONS_PER_ATTEMPT


def _ranked(cls: SchoolClass):
    """Attempts of the class's students with ``rn`` = 1 for each student's counted attempt and ``n``
    = the student's number of attempts (finished ones first, then by the class's counting rule)."""
    unfinished = case((Attempt.status == "finished", 0), else_=1)
    grade = Attempt.quiz_points + Attempt.stability_points
    if cls.counting == "first_completed":
        order = (unfinished, Attempt.finished_at.asc(), Attempt.created_at.desc())
    elif cls.counting == "last":
        order = (unfinished, Attempt.finished_at.desc(), Attempt.created_at.desc())
    else:  # best: the highest grade (an attempt without a graded run below any grade), then the earliest
        order = (unfinished, func.coalesce(grade, -1.0).desc(), Attempt.finished_at.asc(), Attempt.created_at.desc())
    return (select(Attempt.id, Attempt.user_id, Attempt.status, Attempt.quiz_points, Attempt.stability_points,
                   Attempt.s_bar, Attempt.last_run_id, Attempt.created_at, Attempt.finished_at,
                   Attempt.last_activity_at,
                   func.row_number().over(partition_by=Attempt.user_id, order_by=order).label("rn"),
                   func.count().over(partition_by=Attempt.user_id).label("n"))
            .where(Attempt.class_id == cls.id, Attempt.user_id.is_not(None))
            .subquery())


def _last_run(status: str | None, first_exit: dict | None, unreachable: dict | None, t_end: Any) -> dict | None:
    if status is None:
        return None
    if status == "fell" and first_exit:
        return {"status": "fell", "phase": first_exit.get("phase"), "stage": first_exit.get("stage"),
                "t_s": first_exit.get("t_s"), "reason": first_exit.get("reason")}
    if status == "unreachable" and unreachable:
        return {"status": "unreachable", "leg": unreachable.get("leg"), "reason": unreachable.get("reason"),
                "phase": unreachable.get("phase"), "t_s": unreachable.get("t_s")}
    return {"status": status}


def rows(db: Session, cls: SchoolClass) -> list[dict[str, Any]]:
    """Every student's row without the per-question points: two SQL queries (the students; each one's
    counted attempt, ranked by a window function, with its last run)."""
    r = _ranked(cls)
    counted = select(r).where(r.c.rn == 1).subquery()
    attempts = {row.user_id: row for row in db.execute(
        select(counted, Run.status.label("run_status"), Run.first_exit, Run.unreachable)
        .outerjoin(Run, Run.id == counted.c.last_run_id))}
    out = []
    for uid, number, name, username, claimed in db.execute(
            select(User.id, User.student_number, User.display_name, User.username, User.password_hash.is_not(None))
            .where(User.class_id == cls.id, User.role == "student")):
        a = attempts.get(uid)
        row = {"student_number": number, "name": name, "username": username, "claimed": bool(claimed),
               "attempts": 0, "counted_attempt_id": None, "grade": None, "quiz_points": None, "question_points": [],
               "s_bar": None, "stability_points": None, "last_run": None, "time_used_s": None}
        if a is not None:
            end = a.finished_at or a.last_activity_at
            row.update({"attempts": a.n, "counted_attempt_id": a.id, "quiz_points": a.quiz_points,
                        "grade": round(a.quiz_points + a.stability_points, 1)
                        if a.status == "finished" and a.stability_points is not None else None,
                        "s_bar": a.s_bar, "stability_points": a.stability_points,
                        "last_run": _last_run(a.run_status, a.first_exit, a.unreachable, None),
                        "time_used_s": (aware(end) - aware(a.created_at)).total_seconds() if end else None})
        out.append(row)
    return out


def _status_of(row: dict[str, Any]) -> str:
    if row["counted_attempt_id"] is None:
        return "not_started"
    return row["last_run"]["status"] if row["last_run"] else "no_run"


def _select(all_rows: list[dict[str, Any]], sort: str, order: str, q: str | None, status: str | None):
    chosen = all_rows
    if q:
        needle = q.strip().lower()
        chosen = [r for r in chosen if needle in r["student_number"].lower() or needle in r["name"].lower()]
    if status:
        chosen = [r for r in chosen if _status_of(r) == status]
    key = _status_of if sort == "status" else (lambda r: r[sort])
    present = [r for r in chosen if key(r) is not None]
    missing = [r for r in chosen if key(r) is None]  # nulls last either way
    present.sort(key=lambda r: (key(r), r["student_number"]), reverse=order == "desc")
    return present + missing


def _question_points(db: Session, page_rows: list[dict[str, Any]]) -> None:
    ids = [r["counted_attempt_id"] for r in page_rows if r["counted_attempt_id"]]
    if not ids:
        return
    by_attempt: dict[str, list] = {}
    for attempt_id, position, question_id, points in db.execute(
            select(AttemptQuestion.attempt_id, AttemptQuestion.position, AttemptQuestion.question_id,
                   AttemptQuestion.points).where(AttemptQuestion.attempt_id.in_(ids))
            .order_by(AttemptQuestion.attempt_id, AttemptQuestion.position)):
        by_attempt.setdefault(attempt_id, []).append({"position": position, "question_id": question_id,
                                                      "points": points})
    for r in page_rows:
        r["question_points"] = by_attempt.get(r["counted_attempt_id"], [])


def page(db: Session, cls: SchoolClass, sort: str, order: str, q: str | None, status: str | None, number: int,
         size: int) -> dict[str, Any]:
    chosen = _select(rows(db, cls), sort, order, q, status)
    part = chosen[(number - 1) * size: number * size]
    _question_points(db, part)
    return {"code": cls.code, "counting": cls.counting, "total": len(chosen), "page": number, "page_size": size,
            "questions": QUESTIONS, "rows": part}


def _flat(r: dict[str, Any]) -> list[Any]:
    points = {p["position"]: p["points"] for p in r["question_points"]}
    run = r["last_run"]
    run_text = ""
    if run:
        run_text = run["status"] + "".join(f" {k}={run[k]}" for k in ("phase", "stage", "leg", "reason", "t_s")
                                           if run.get(k) is not None)
    return [r["student_number"], r["name"], r["attempts"], r["grade"], r["quiz_points"],
            *[points.get(i) for i in range(1, QUESTIONS + 1)], r["s_bar"], r["stability_points"], run_text,
            None if r["time_used_s"] is None else round(r["time_used_s"], 1)]


HEADER = ["student_number", "name", "attempts", "grade", "quiz_points", *[f"q{i}" for i in range(1, QUESTIONS + 1)],
          "s_bar", "stability_points", "last_run", "time_used_s"]


def export(db: Session, cls: SchoolClass, sort: str, order: str, q: str | None, status: str | None,
           fmt: str) -> tuple[bytes, str, str]:
    """Every (filtered) row as CSV (UTF-8 with a BOM, for Excel) or XLSX (a sheet per question)."""
    chosen = _select(rows(db, cls), sort, order, q, status)
    _question_points(db, chosen)
    if fmt == "csv":
        buf = io.StringIO()
        writer = csv.writer(buf, lineterminator="\r\n")
        writer.writerow(HEADER)
        for r in chosen:
            writer.writerow(["" if v is None else v for v in _flat(r)])
        return "\ufeff".encode() + buf.getvalue().encode("utf-8"), "text/csv; charset=utf-8", "csv"
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "gradebook"
    ws.append(HEADER)
    for r in chosen:
        ws.append(_flat(r))
    ids = {r["counted_attempt_id"]: r for r in chosen if r["counted_attempt_id"]}
    sheets: dict[str, Any] = {}
    if ids:
        answers = db.execute(select(AttemptQuestion.attempt_id, AttemptQuestion.question_id, AttemptQuestion.answer,
                                    AttemptQuestion.points, AttemptQuestion.key)
                             .where(AttemptQuestion.attempt_id.in_(list(ids)))
                             .order_by(AttemptQuestion.question_id))
        for attempt_id, question_id, answer, points, key in answers:
            sheet = sheets.get(question_id)
            if sheet is None:
                sheet = sheets[question_id] = wb.create_sheet(question_id[:31])
                sheet.append(["student_number", "name", "answer", "points", "key"])
            r = ids[attempt_id]
            key = key or {}
            sheet.append([r["student_number"], r["name"], (answer or {}).get("value"), points,
                          key.get("value", key.get("option"))])
    out = io.BytesIO()
    wb.save(out)
    return out.getvalue(), XLSX, "xlsx"
