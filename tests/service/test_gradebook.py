"""The gradebook: counted attempt per policy, sort, filter, pagination, CSV (BOM) and XLSX export, audit."""
from __future__ import annotations

import io
from datetime import datetime, timedelta, timezone

import pytest

import people
from quadlab.service.models import Attempt, AttemptQuestion, Run, SchoolClass, User
from quadlab.service.schemas import LastRun

T0 = datetime(2026, 12, 1, 8, 0, tzinfo=timezone.utc)


def _attempt(db, cls_id: int, user: User, k: int, status: str, quiz: int, stab: float | None,
             run: tuple[str, dict | None, dict | None] | None = None, minutes: int = 30) -> Attempt:
    a = Attempt(id=f"00000000-0000-4000-8000-{user.id:06d}{k:06d}", token_hash=None, user_id=user.id,
                student_name=user.display_name, student_number=user.student_number, class_id=cls_id, seed=k,
                status=status, next_step=13 if status == "finished" else 5, quiz_points=quiz, stability_points=stab,
                s_bar=None if stab is None else stab / 40, created_at=T0 + timedelta(days=k),
                last_activity_at=T0 + timedelta(days=k, minutes=minutes),
                finished_at=T0 + timedelta(days=k, minutes=minutes) if status == "finished" else None)
    db.add(a)
    db.flush()
    for pos in range(1, 13):
        db.add(AttemptQuestion(attempt_id=a.id, position=pos, question_id=f"q{pos:02d}", step_number=7,
                               points=5 if pos * 5 <= quiz else 0, answer={"value": pos}, key={"value": pos}))
    if run:
        r = Run(attempt_id=a.id, design={}, status=run[0], dt_s=0.01, s_bar=a.s_bar, stability_points=stab or 0,
                stability_points_rounded=stab or 0, counts_for_grade=run[0] == "completed", first_exit=run[1],
                unreachable=run[2])
        db.add(r)
        db.flush()
        a.last_run_id = r.id
    return a


@pytest.fixture
def book(app):
    t = people.teacher(app)
    cls = people.new_class(t)
    with app.state.sessionmaker() as db:
        c = db.query(SchoolClass).filter_by(code=cls["code"]).one()

        def student(number, name, claimed=True):
            u = User(username=f"{number}@{c.code}", role="student", display_name=name,
                     password_hash="x" if claimed else None, class_id=c.id, student_number=number)
            db.add(u)
            db.flush()
            return u

        a, b, cc, d = student("2024001", "张三"), student("2024002", "李四"), student("2024003", "王五"), \
            student("2024004", "赵六", claimed=False)
        fell = {"phase": "swing", "stage": 2, "t_s": 12.34, "reason": "zmp_outside"}
        _attempt(db, c.id, a, 1, "finished", 50, 30.0, ("completed", None, None), minutes=40)
        _attempt(db, c.id, a, 2, "finished", 40, 35.0, ("completed", None, None), minutes=20)
        _attempt(db, c.id, a, 3, "in_progress", 10, None, ("fell", fell, None))
        _attempt(db, c.id, b, 1, "finished", 55, None, ("fell", fell, None))
        _attempt(db, c.id, b, 2, "finished", 20, 10.0, ("completed", None, None))
        _attempt(db, c.id, cc, 1, "in_progress", 5, None,
                 ("unreachable", None, {"leg": 3, "reason": "too_far", "t_s": 8.67, "phase": "swing"}))
        db.commit()
    return t, cls


def _rows(t, cls, query="") -> list[dict]:
    r = t.get(f"/api/classes/{cls['code']}/gradebook{query}")
    assert r.status_code == 200, r.text
    return r.json()["rows"]


@pytest.mark.parametrize("counting, grades", [
    ("best", {"2024001": 80.0, "2024002": 30.0, "2024003": None, "2024004": None}),
    ("first_completed", {"2024001": 80.0, "2024002": None, "2024003": None, "2024004": None}),
    ("last", {"2024001": 75.0, "2024002": 30.0, "2024003": None, "2024004": None}),
])
def test_the_counted_attempt_follows_the_class_rule(book, counting, grades):
    t, cls = book
    t.patch(f"/api/classes/{cls['code']}", json={"counting": counting})
    rows = {r["student_number"]: r for r in _rows(t, cls)}
    assert {n: r["grade"] for n, r in rows.items()} == grades
    assert [rows[n]["attempts"] for n in sorted(rows)] == [3, 2, 1, 0]
    assert rows["2024004"]["claimed"] is False and rows["2024004"]["last_run"] is None


def test_row_contents(book):
    t, cls = book
    rows = {r["student_number"]: r for r in _rows(t, cls)}
    a = rows["2024001"]  # best: attempt 1, 50 + 30
    assert a["quiz_points"] == 50 and a["stability_points"] == 30.0 and a["s_bar"] == pytest.approx(0.75)
    assert [p["points"] for p in a["question_points"]] == [5] * 10 + [0] * 2
    assert [p["position"] for p in a["question_points"]] == list(range(1, 13))
    assert a["time_used_s"] == pytest.approx(40 * 60) and a["last_run"] == {"status": "completed"}
    c = rows["2024003"]
    assert c["last_run"] == {"status": "unreachable", "leg": 3, "reason": "too_far", "phase": "swing", "t_s": 8.67}
    t.patch(f"/api/classes/{cls['code']}", json={"counting": "first_completed"})
    b = {r["student_number"]: r for r in _rows(t, cls)}["2024002"]
    assert b["last_run"] == {"status": "fell", "phase": "swing", "stage": 2, "t_s": 12.34, "reason": "zmp_outside"}
    for row in (a, b, c):  # OpenAPI's LastRun names every key
        assert set(row["last_run"]) <= set(LastRun.model_fields)


def test_sort_filter_and_pages(book):
    t, cls = book
    by_grade = [r["student_number"] for r in _rows(t, cls, "?sort=grade&order=desc")]
    assert by_grade == ["2024001", "2024002", "2024003", "2024004"]  # nulls last
    assert [r["student_number"] for r in _rows(t, cls, "?sort=grade&order=asc")][:2] == ["2024002", "2024001"]
    assert [r["name"] for r in _rows(t, cls, "?sort=name")] == sorted(["张三", "李四", "王五", "赵六"])
    assert [r["student_number"] for r in _rows(t, cls, "?q=李")] == ["2024002"]
    assert [r["student_number"] for r in _rows(t, cls, "?q=4003")] == ["2024003"]
    assert [r["student_number"] for r in _rows(t, cls, "?status=unreachable")] == ["2024003"]
    assert [r["student_number"] for r in _rows(t, cls, "?status=not_started")] == ["2024004"]
    page = t.get(f"/api/classes/{cls['code']}/gradebook?page=2&page_size=3").json()
    assert page["total"] == 4 and [r["student_number"] for r in page["rows"]] == ["2024004"]
    bad = t.get(f"/api/classes/{cls['code']}/gradebook?sort=secret")
    assert bad.status_code == 422 and bad.json()["errors"][0]["field"] == "sort"


def test_csv_and_xlsx_exports(book):
    from openpyxl import load_workbook

    t, cls = book
    r = t.get(f"/api/classes/{cls['code']}/gradebook?format=csv")
    assert r.status_code == 200 and r.headers["content-type"].startswith("text/csv")
    assert r.content.startswith("\ufeff".encode())
    lines = r.content.decode("utf-8-sig").splitlines()
    assert lines[0].startswith("student_number,name,attempts,grade,quiz_points,q1,")
    assert lines[1].startswith("2024001,张三,3,80.0,50,5,5,")
    assert len(lines) == 5
    x = t.get(f"/api/classes/{cls['code']}/gradebook?format=xlsx&sort=grade&order=desc")
    assert x.status_code == 200 and "attachment" in x.headers["content-disposition"]
    wb = load_workbook(io.BytesIO(x.content))
    assert wb.sheetnames[0] == "gradebook" and "q01" in wb.sheetnames and len(wb.sheetnames) == 13
    sheet = list(wb["gradebook"].iter_rows(values_only=True))
    assert sheet[1][:5] == ("2024001", "张三", 3, 80.0, 50)
    q1 = list(wb["q01"].iter_rows(values_only=True))
    assert q1[0] == ("student_number", "name", "answer", "points", "key") and len(q1) == 4  # 3 students answered
    actions = [e["action"] for e in t.get(f"/api/audit?class_code={cls['code']}").json()]
    assert actions[:2] == ["gradebook.export", "gradebook.export"]
