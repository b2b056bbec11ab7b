"""Gradebook benchmark (issue 6: ≤ 300 ms for 500 students × 5 attempts on SQLite).

Seeds a throw-away SQLite file with one class of 500 students, 5 attempts each (12 questions and one
run per attempt), then times ``GET /api/classes/{code}/gradebook`` through the app (TestClient,
first page of 50, sorted by grade) and the page function alone, against a baseline in the same
process: the same rows built by loading every student's attempts through the ORM (per-row Python
loads). Prints medians of wall-clock and CPU time, and the CSV/XLSX export times. No test asserts
a time.

    PYTHONPATH=src .venv/bin/python benchmarks/bench_gradebook.py [--students 500] [--attempts 5] [--runs 15]
"""
from __future__ import annotations

import argparse
import tempfile
import time
from datetime import datetime, timedelta, timezone
from pathlib import Path

from _timing import timed  # benchmarks/_timing.py (run as python benchmarks/<file>.py)


def seed(app, students: int, attempts: int) -> tuple[str, str]:
    """One teacher, one class; ``students`` × ``attempts`` attempts with 12 questions and a run each."""
    from sqlalchemy import insert

    from quadlab.service import accounts, classes
    from quadlab.service.models import Attempt, AttemptQuestion, Run, User
    from quadlab.service.security import use_password_parameters

    use_password_parameters(1, 1024)
    t0 = datetime(2026, 12, 1, tzinfo=timezone.utc)
    with app.state.sessionmaker() as db:
        teacher = accounts.add_user(db, "bench", "teacher", "", "bench-password")
        db.commit()
        cls = classes.create_class(db, teacher, "bench", {}, {})
        users = [{"username": f"{2024000 + i}@{cls.code}", "role": "student", "display_name": f"学生{i}",
                  "password_hash": "x", "disabled": False, "class_id": cls.id, "student_number": str(2024000 + i),
                  "created_at": t0} for i in range(students)]
        db.execute(insert(User), users)
        ids = [u.id for u in db.query(User.id).filter(User.class_id == cls.id).order_by(User.id)]
        rows, questions, runs = [], [], []
        run_id = 0
        for n, uid in enumerate(ids):
            for k in range(attempts):
                aid = f"00000000-0000-4000-8000-{uid:06d}{k:06d}"
                finished = k < attempts - 1
                quiz = (n * 7 + k * 11) % 61 // 5 * 5
                stab = None if (n + k) % 4 == 0 else float((n * 3 + k) % 40)
                run_id += 1
                rows.append({"id": aid, "token_hash": None, "user_id": uid, "student_name": f"学生{n}",
                             "student_number": str(2024000 + n), "class_id": cls.id, "seed": n * 10 + k,
                             "status": "finished" if finished else "in_progress", "next_step": 13,
                             "quiz_points": quiz, "stability_points": stab, "s_bar": None if stab is None else stab / 40,
                             "last_run_id": run_id, "graded_run_id": None, "return_to": None,
                             "created_at": t0 + timedelta(hours=k), "last_activity_at": t0 + timedelta(hours=k, minutes=30),
                             "finished_at": t0 + timedelta(hours=k, minutes=30) if finished else None})
                questions += [{"attempt_id": aid, "position": p, "question_id": f"q{(p + k) % 24:02d}", "step_number": 7,
                               "points": 5 if (p + n + k) % 3 else 0, "answer": {"value": p}, "key": {"value": p}}
                              for p in range(1, 13)]
                runs.append({"id": run_id, "attempt_id": aid, "design": {}, "status": ("completed", "fell", "unreachable")[(n + k) % 3],
                             "dt_s": 0.01, "s_bar": 0.5, "stability_points": 10.0, "stability_points_rounded": 10.0,
                             "counts_for_grade": True, "first_exit": {"phase": "swing", "stage": 2, "t_s": 3.0},
                             "unreachable": {"leg": 2, "reason": "too_far", "t_s": 1.0}, "created_at": t0})
        db.execute(insert(Attempt), rows)
        db.execute(insert(AttemptQuestion), questions)
        db.execute(insert(Run), runs)
        db.commit()
        return cls.code, "bench"


def baseline(db, cls) -> list[dict]:
    """The rows by per-row Python loads: every student's attempts and their questions via the ORM."""
    from quadlab.service.models import User

    out = []
    for u in db.query(User).filter(User.class_id == cls.id).order_by(User.student_number):
        from quadlab.service.models import Attempt

        mine = db.query(Attempt).filter(Attempt.user_id == u.id).all()
        done = [a for a in mine if a.status == "finished"]
        best = max(done, key=lambda a: (a.quiz_points + (a.stability_points or -1e9)), default=None)
        counted = best or (mine[-1] if mine else None)
        points = [q.points for q in counted.questions] if counted else []
        last = counted.runs[-1].status if counted and counted.runs else None
        out.append({"student_number": u.student_number, "attempts": len(mine), "points": points, "last": last})
    return out




def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--students", type=int, default=500)
    ap.add_argument("--attempts", type=int, default=5)
    ap.add_argument("--runs", type=int, default=15)
    args = ap.parse_args()

    from fastapi.testclient import TestClient

    from quadlab.service import gradebook
    from quadlab.service.app import create_app
    from quadlab.service.models import SchoolClass

    with tempfile.TemporaryDirectory() as tmp:
        app = create_app(f"sqlite:///{Path(tmp) / 'bench.db'}")
        t = time.perf_counter()
        code, user = seed(app, args.students, args.attempts)
        print(f"seeded {args.students} students × {args.attempts} attempts in {time.perf_counter() - t:.1f} s")
        client = TestClient(app)
        csrf = client.post("/api/session", json={"username": user, "password": "bench-password"}).json()["csrf_token"]
        url = f"/api/classes/{code}/gradebook?sort=grade&order=desc&page_size=50"
        assert client.get(url).status_code == 200 and csrf
        http = timed(lambda: client.get(url), args.runs)
        all_rows = timed(lambda: client.get(url.replace("page_size=50", "page_size=500")), args.runs)
        with app.state.sessionmaker() as db:
            cls = db.query(SchoolClass).filter_by(code=code).one()
            direct = timed(lambda: gradebook.page(db, cls, "grade", "desc", None, None, 1, 50), args.runs)
            base = timed(lambda: (baseline(db, cls), db.expire_all()), max(3, args.runs // 3))
        csv_t = timed(lambda: client.get(url + "&format=csv"), 3)
        xlsx_t = timed(lambda: client.get(url + "&format=xlsx"), 3)
        app.state.engine.dispose()
    print(f"GET gradebook (HTTP, page of 50, sort=grade): median {http[0] * 1e3:.1f} ms wall, {http[1] * 1e3:.1f} ms CPU")
    print(f"GET gradebook (HTTP, all 500 rows):           median {all_rows[0] * 1e3:.1f} ms wall, {all_rows[1] * 1e3:.1f} ms CPU")
    print(f"gradebook.page (no HTTP):                     median {direct[0] * 1e3:.1f} ms wall, {direct[1] * 1e3:.1f} ms CPU")
    print(f"baseline, per-row ORM loads:                  median {base[0] * 1e3:.1f} ms wall, {base[1] * 1e3:.1f} ms CPU")
    print(f"ratio baseline / page (CPU): {base[1] / direct[1]:.1f}×; target ≤ 300 ms: "
          f"{'met' if http[0] <= 0.3 else 'MISSED'}")
    print(f"export CSV: {csv_t[0] * 1e3:.0f} ms; XLSX: {xlsx_t[0] * 1e3:.0f} ms (wall, median of 3)")


if __name__ == "__main__":
    main()
