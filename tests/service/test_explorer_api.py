"""The explorer endpoints: a student sees the ranking only after finishing; a teacher any time."""
from __future__ import annotations

import pytest

import quadlab
from conftest import example
from student import Student
from test_attempts import _answer_all

from quadlab.service.schemas import ExplorerView

EX2 = "example2_centre_column"


def _finish(s: Student, doc: dict) -> None:
    """A student who walks the whole experiment (guessing the answers) and finishes it."""
    s.ok(1)
    s.design_steps(doc)
    for step in (7, 8):
        _answer_all(s, step, None)
        s.ok(step)
    assert s.run(stride=100).status_code == 200
    for step in (9, 10, 11):
        _answer_all(s, step, None)
        s.ok(step)
    s.ok(12)
    r = s.client.post(s.url("/finish"), headers=s.headers)
    assert r.status_code == 200 and r.json()["status"] == "finished", r.text


def test_student_sees_the_ranking_only_after_finishing(client):
    doc = example(EX2)
    s = Student(client)
    r = client.get(s.url("/explorer"), headers=s.headers)
    assert r.status_code == 409 and r.json()["errors"][0]["code"] == "E_NOT_FINISHED"
    assert r.json()["errors"][0]["message"] and r.json()["errors"][0]["message_en"]
    s.ok(1)
    s.design_steps(doc)
    assert client.get(s.url("/explorer"), headers=s.headers).status_code == 409, "a full design is not enough"
    other = Student(client, name="李四", number="2024002")
    assert client.get(s.url("/explorer"), headers=other.headers).status_code == 403
    assert client.get(s.url("/explorer")).status_code == 403


def test_finished_attempt_explorer_ranks_its_layout(client):
    doc = example(EX2)
    s = Student(client)
    _finish(s, doc)
    r = client.get(s.url("/explorer"), headers=s.headers)
    assert r.status_code == 200, r.text
    view = r.json()
    ExplorerView.model_validate(view)  # the body is the published schema (no key more, none missing)
    assert view["layouts"] == 35280 and view["distinct"] == 18024
    assert sum(view["counts"].values()) == 35280
    own = view["own"]
    assert own["layout"] == doc["layout"] or doc["layout"] in quadlab.explore_layouts(doc)[own["rank"] - 1]["layouts"]
    assert own["s_bar"] == pytest.approx(0.8227019558064943, abs=1e-12)  # SPEC §7.2
    assert own["layouts_better"] == sum(b["count"] for b in quadlab.explore_layouts(doc)[:own["rank"] - 1])
    best = view["best"][0]
    assert best["rank"] == 1 and best["s_bar"] >= own["s_bar"]
    assert quadlab.simulate({**doc, "layout": best["layout"]})["summary"]["s_bar"] == pytest.approx(best["s_bar"], abs=1e-12)
    assert sum(view["distribution"]["counts"]) == view["counts"]["completed"]
    slope = view["sweeps"]["slope_deg"]
    assert [p["value"] for p in slope] == [0, 5, 10, 15, 20, 25, 30]
    assert slope[2]["s_bar"] == pytest.approx(0.8227019558064943, abs=1e-12)


def test_teacher_opens_the_explorer_for_a_class_design(app, client):
    import people

    t = people.teacher(app)
    cls = people.new_class(t, settings={"gait": {"mu": 0.5}})
    url = f"/api/classes/{cls['code']}/explorer"
    doc = example(EX2)
    assert client.post(url, json=doc).status_code == 401  # no session
    assert people.teacher(app, "liu").post(url, json=doc).status_code == 403  # another teacher
    r = t.post(url, json=doc)
    assert r.status_code == 200, r.text
    view = r.json()
    ExplorerView.model_validate(view)
    assert view["design"]["gait"]["mu"] == 0.5  # the class settings apply
    assert view["own"]["s_bar"] == pytest.approx(0.8227019558064943, abs=1e-12)  # μ does not enter s̄
    bad = t.post(url, json={**doc, "slope_deg": 45})
    assert bad.status_code == 422 and bad.json()["errors"][0]["field"] == "slope_deg"
    nojson = t.post(url, content=b"{", headers={"Content-Type": "application/json"})
    assert nojson.status_code == 422 and nojson.json()["errors"][0]["code"] == "E_JSON"
