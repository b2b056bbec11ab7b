"""Issue 7: the service keeps no state that matters in a process. Two ``quadlab serve`` instances on
one PostgreSQL serve the same student: every request of one attempt alternates between them.

Runs when QUADLAB_TEST_POSTGRES_URL is set (CI starts PostgreSQL, `.ci/run`), skipped otherwise.
"""
from __future__ import annotations

import copy
import itertools

import httpx
import pytest
from conftest import POSTGRES_URL, _reset_postgres, example
from servers import start_server, stop
from student import DESIGN_PARTS

pytestmark = pytest.mark.skipif(not POSTGRES_URL, reason="QUADLAB_TEST_POSTGRES_URL is not set")


def sign_in(client: httpx.Client) -> None:
    """Sign the student in on one instance. A guest needs nothing; with accounts this is the one
    step that logs in (the session cookie then travels with ``client.cookies`` to the other instance)."""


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
    sign_in(a)
    b.cookies = a.cookies  # the browser's cookies go wherever the load balancer sends it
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
