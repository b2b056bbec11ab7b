"""Health, OpenAPI, POST /api/simulations, shared designs and the front end (SPA fallback)."""
from __future__ import annotations

import json
import subprocess
import sys

import pytest

import quadlab
from conftest import example, expected


def test_health(client):
    r = client.get("/api/health")
    assert r.status_code == 200 and r.json() == {"status": "ok"}


def test_openapi_served_and_printed(client):
    spec = client.get("/api/openapi.json").json()
    paths = set(spec["paths"])
    assert {"/api/health", "/api/simulations", "/api/attempts", "/api/attempts/{attempt_id}/steps/{number}",
            "/api/attempts/{attempt_id}/runs", "/api/attempts/{attempt_id}/questions/{question_id}/answer",
            "/api/classes", "/api/classes/{code}/gradebook", "/api/session", "/api/enrolments", "/api/designs", "/api/designs/{code}"} <= paths
    out = subprocess.run([sys.executable, "-m", "quadlab.service.openapi"], capture_output=True, check=True,
                         env={"PYTHONPATH": ":".join(sys.path)})
    printed = json.loads(out.stdout)
    assert set(printed["paths"]) == paths


def test_simulation_is_the_engines_document(client):
    doc = {**example("example2_centre_column"), "timeseries_stride": 10}
    r = client.post("/api/simulations", content=json.dumps(doc), headers={"Content-Type": "application/json"})
    assert r.status_code == 200 and r.headers["content-type"].startswith("application/json")
    body = r.json()
    exp = expected("example2_centre_column")["summary"]
    assert body["status"] == "completed"
    assert body["summary"]["s_bar"] == pytest.approx(exp["s_bar"], rel=1e-9)
    assert body["summary"]["score"]["stability_points"] == pytest.approx(exp["score"]["stability_points"], rel=1e-9)
    # nothing computed in the service: the body is quadlab.dumps(quadlab.simulate(doc))
    assert r.content == quadlab.dumps(quadlab.simulate(doc))
    assert body["timeseries"]["sample_index"][:3] == [0, 10, 20]


def test_simulation_fell(client):
    r = client.post("/api/simulations", content=json.dumps({**example("example1_layout1_falls"),
                                                            "timeseries_stride": 100}))
    assert r.status_code == 200
    exit_ = r.json()["summary"]["first_exit"]
    assert exit_["sample_index"] == 3001 and exit_["reason"] == "zmp_outside"


@pytest.mark.parametrize("body,code,field", [
    (None, "E_RANGE", "frame.length_mm"),
    (b'{"frame": {"material": "steel"', "E_JSON", ""),
    (b'[1, 2]', "E_TYPE", ""),
    (b'{"frame":{"material":"steel"},"legs":{"material":"steel"},'
     b'"layout":{"1":"camera","1":"robotic_arm","2":"solar_panel","3":"radio_antenna"}}', "E_LAYOUT_CELL", "layout.1"),
])
def test_simulation_invalid_input(client, body, code, field):
    if body is None:
        doc = example("example2_centre_column")
        doc["frame"]["length_mm"] = 2000
        body = json.dumps(doc).encode()
    r = client.post("/api/simulations", content=body)
    assert r.status_code == 422
    out = r.json()
    assert out["schema_version"] == "1.1" and out["status"] == "invalid_input"
    assert any(e["code"] == code and e["field"] == field for e in out["errors"]), out
    for e in out["errors"]:
        assert e["message"] and e["message_en"]


def test_share_design_round_trip(client):
    doc = example("example3_level_earth_ellipse")
    r = client.post("/api/designs", content=json.dumps(doc))
    assert r.status_code == 201, r.text
    code = r.json()["code"]
    assert 6 <= len(code) <= 10
    got = client.get(f"/api/designs/{code}")
    assert got.status_code == 200 and got.json()["document"] == doc
    assert client.get(f"/api/designs/{code.lower()}").json()["document"] == doc


def test_share_design_errors(client):
    assert client.get("/api/designs/NOSUCHCODE").status_code == 404
    bad = example("example2_centre_column")
    bad["layout"] = {"1": "camera"}
    r = client.post("/api/designs", content=json.dumps(bad))
    assert r.status_code == 422 and r.json()["errors"][0]["code"] == "E_LAYOUT_COUNT"
    assert client.post("/api/designs", content=b"{nope").status_code == 422


def test_front_end_and_spa_fallback(client):
    assert "quadlab-test-index" in client.get("/").text
    assert "quadlab-test-index" in client.get("/experiment/step/4").text, "SPA fallback to index.html"
    assert client.get("/assets/app.js").text == "console.log('quadlab')"
    assert "quadlab-test-index" in client.get("/assets/../../../etc/passwd").text
    r = client.get("/api/no-such-endpoint")
    assert r.status_code == 404 and r.json()["errors"][0]["code"] == "E_NOT_FOUND"


def test_request_validation_errors_are_bilingual(client):
    r = client.post("/api/attempts", json={"student_name": "", "student_number": "1"})
    assert r.status_code == 422
    err = r.json()["errors"][0]
    assert err["field"] == "student_name" and err["message"] and err["message_en"]


def test_replay_endpoint_slides_then_walks_with_mu(client):
    """POST /api/replays: §7.2 slides with μ = 0.1 and walks with the what-if μ = 0.6; bad options are 422."""
    doc = example("example2_centre_column")
    r = client.post("/api/replays", json={"input": doc, "options": {"out_dt_s": 1.0}})
    assert r.status_code == 200
    body = r.json()
    assert body["status"] == "completed" and body["replay"]["summary"]["verdict"] == "slides"
    assert len(body["replay"]["timeseries"]["t_s"]) == 81
    r = client.post("/api/replays", json={"input": doc, "options": {"mu": 0.6, "out_dt_s": 1.0}})
    assert r.status_code == 200 and r.json()["replay"]["summary"]["verdict"] == "walks"
    r = client.post("/api/replays", json={"input": doc, "options": {"mu": 7}})
    assert r.status_code == 422 and r.json()["errors"][0]["field"] == "replay.mu"
    r = client.post("/api/replays", json={"input": {**doc, "slope_deg": 99}})
    assert r.status_code == 422 and r.json()["errors"][0]["field"] == "slope_deg"


def test_class_setting_physics_check_is_a_boolean_echoed_to_attempts(app):
    """The teacher hides the physics-check panel with settings.physics_check = false (issue 11)."""
    import people

    t = people.teacher(app)
    cls = people.new_class(t, settings={"physics_check": False})
    student = people.enrolled(app, cls)
    r = student.post("/api/attempts", json={"class_code": cls["code"]})
    assert r.status_code == 201, r.text
    assert r.json()["teacher_settings"]["physics_check"] is False
    bad = t.post("/api/classes", json={"name": "c", "settings": {"physics_check": "x"}})
    assert bad.status_code == 422
