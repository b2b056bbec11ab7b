"""Issue 7: the service keeps no state that matters in a process. Two ``quadlab serve`` instances on
one PostgreSQL serve the same users: every request of a guest's attempt, and of a teacher's and an
enrolled student's sessions, alternates between them.

Runs when QUADLAB_TEST_POSTGRES_URL is set (CI starts PostgreSQL, `.ci/run`), skipped otherwise.
"""
from __future__ import annotations

import copy
import itertools
import os
import subprocess
import sys

import httpx
import pytest
from conftest import POSTGRES_URL, _reset_postgres, example
from servers import ROOT, start_server, stop
from student import DESIGN_PARTS

pytestmark = pytest.mark.skipif(not POSTGRES_URL, reason="QUADLAB_TEST_POSTGRES_URL is not set")


@pytest.fixture
def two_instances(tmp_path):
    _reset_postgres(POSTGRES_URL)
    env = {"QUADLAB_SIM_WORKERS": "1", "QUADLAB_RATE_LIMIT": "0"}
    first = start_server(POSTGRES_URL, tmp_path, **env)  # migrates
    second = start_server(POSTGRES_URL, tmp_path, **env)
    yield first[1], second[1]
    stop(first[0])
    stop(second[0])


def test_one_attempt_moves_between_two_instances(two_instances):
    a, b = (httpx.Client(base_url=u, timeout=120) for u in two_instances)
    turn = itertools.cycle((a, b))
    created = next(turn).post("/api/attempts", json={"student_name": "张三", "student_number": "2024001"})
    assert created.status_code == 201, created.text
    aid, headers = created.json()["attempt_id"], {"X-Attempt-Token": created.json()["attempt_token"]}

    def put(n: int, inputs: dict) -> dict:
        r = next(turn).put(f"/api/attempts/{aid}/steps/{n}", json={"inputs": inputs}, headers=headers)
        assert r.status_code == 200, (n, r.text)
        return r.json()

    doc = example("example2_centre_column")
    put(1, {})
    for n, keys in DESIGN_PARTS.items():
        put(n, {k: copy.deepcopy(doc[k]) for k in keys if k in doc})
    for step in (7, 8):
        questions = next(turn).get(f"/api/attempts/{aid}/questions", headers=headers).json()
        for q in (q for q in questions if q["step_number"] == step):
            r = next(turn).post(f"/api/attempts/{aid}/questions/{q['id']}/answer", headers=headers,
                                json={"answer": 1.0 if q["kind"] == "numeric" else "A"})
            assert r.status_code == 200, r.text
        put(step, {})
    run = next(turn).post(f"/api/attempts/{aid}/runs", json={"timeseries_stride": 50}, headers=headers)
    assert run.status_code == 200, run.text[:300]
    assert run.json()["run"]["status"] == "completed"
    for client in (a, b):  # both instances see the same attempt
        state = client.get(f"/api/attempts/{aid}", headers=headers).json()
        assert state["next_step"] == 9 and state["runs"] == 1 and state["questions_answered"] >= 4
        events = client.get(f"/api/attempts/{aid}/events", headers=headers).json()
        assert [e["number"] for e in events] == [1, 2, 3, 4, 5, 6, 7, 8]
    shared = a.post("/api/designs", json=doc).json()["code"]
    assert b.get(f"/api/designs/{shared}").json()["document"]["frame"] == a.get(f"/api/designs/{shared}").json()["document"]["frame"]


def _add_teacher(username: str, password: str) -> None:
    """``quadlab user add --role teacher`` on the shared PostgreSQL, as an administrator would."""
    env = {**os.environ, "PYTHONPATH": str(ROOT / "src"), "QUADLAB_PASSWORD": password}
    subprocess.run([sys.executable, "-m", "quadlab.cli", "user", "add", "--role", "teacher", username,
                    "--database", POSTGRES_URL], env=env, check=True, capture_output=True)


def test_sessions_move_between_two_instances(two_instances):
    """A teacher logs in on one instance and works on the other; a student enrols on one and does
    the design steps alternating; the teacher's gradebook on either instance lists the student."""
    password = "correct horse 42"
    _add_teacher("wang", password)
    a, b = (httpx.Client(base_url=u, timeout=120) for u in two_instances)
    login = a.post("/api/session", json={"username": "wang", "password": password})
    assert login.status_code == 200, login.text
    b.cookies = a.cookies
    teacher_csrf = {"X-CSRF-Token": login.json()["csrf_token"]}
    assert b.get("/api/session").json()["user"]["username"] == "wang"  # the session of A, read on B
    cls = b.post("/api/classes", json={"name": "理论力学 1 班", "release_policy": "after_each_question"},
                 headers=teacher_csrf)
    assert cls.status_code == 201, cls.text
    code, join = cls.json()["code"], cls.json()["join_code"]

    sa, sb = (httpx.Client(base_url=u, timeout=120) for u in two_instances)
    enrol = sb.post("/api/enrolments", json={"join_code": join, "student_number": "2024001", "name": "张三",
                                             "password": password})
    assert enrol.status_code == 201, enrol.text
    sa.cookies = sb.cookies
    csrf = {"X-CSRF-Token": enrol.json()["csrf_token"]}
    turn = itertools.cycle((sa, sb))
    created = next(turn).post("/api/attempts", json={"class_code": code}, headers=csrf)
    assert created.status_code == 201, created.text
    aid = created.json()["attempt_id"]
    assert created.json().get("attempt_token") is None  # the session authorises it, no token
    doc = example("example2_centre_column")
    r = next(turn).put(f"/api/attempts/{aid}/steps/1", json={"inputs": {}}, headers=csrf)
    assert r.status_code == 200, r.text
    for n, keys in DESIGN_PARTS.items():
        r = next(turn).put(f"/api/attempts/{aid}/steps/{n}", json={"inputs": {k: copy.deepcopy(doc[k])
                                                                              for k in keys if k in doc}},
                           headers=csrf)
        assert r.status_code == 200, (n, r.text)
    for client in (sa, sb):
        assert client.get(f"/api/attempts/{aid}").json()["next_step"] == 7
    # a write without the CSRF token is refused on either instance
    assert next(turn).put(f"/api/attempts/{aid}/steps/7", json={"inputs": {}}).status_code == 403
    # the teacher's gradebook, on both instances
    for client in (a, b):
        book = client.get(f"/api/classes/{code}/gradebook")
        assert book.status_code == 200, book.text
        assert [row["student_number"] for row in book.json()["rows"]] == ["2024001"]
    # logging out on one instance ends the session on the other
    assert a.delete("/api/session", headers=teacher_csrf).status_code == 204
    assert b.get("/api/session").status_code == 401
