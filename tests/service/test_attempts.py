"""Attempts: tokens and sessions, the step-order rule, runs (fall → step 4, unreachable → 2), questions, grade."""
from __future__ import annotations

import uuid

import orjson
import pytest

import people
from conftest import example
from quiz_reference import STABILITY_POINTS_ROUNDED, answer
from student import Student

from quadlab.service.schemas import HintAdvice, ReturnTo, RunHint

EX2 = "example2_centre_column"


def _learner(app, number: str = "2024001", **class_body) -> Student:
    """A logged-in student in a practice class (release after each question) of a new teacher."""
    body = {"release_policy": "after_each_question", **class_body}
    t = people.teacher(app, f"t{number}")
    cls = people.new_class(t, **body)
    return Student(people.enrolled(app, cls, number=number), class_code=cls["code"])


def _answer_all(s: Student, step: int, right: bool | None = True) -> int:
    """Answer every question of a step: right or wrong for Example 2, a guess (right None) for other designs."""
    expected_points = 0
    for q in s.questions():
        if q["step_number"] != step or q["submitted"]:
            continue
        if right is None:
            r = s.answer(q["id"], 1.0 if q["kind"] == "numeric" else "A")
            assert r.status_code == 200, r.text
            expected_points += r.json()["points"] or 0  # None for a guest before finishing
            continue
        if q["kind"] == "numeric":
            value = answer(q) if right else answer(q) * 1.5 + 7.0
        else:
            value = _correct_letter(s, q) if right else _wrong_letter(s, q)
        r = s.answer(q["id"], value)
        assert r.status_code == 200, r.text
        out = r.json()
        assert out["points"] == (5 if right else 0) and out["correct"] is right
        assert out["reference"]["formula"] and out["answer"] is not None
        expected_points += out["points"]
    return expected_points


def _correct_letter(s: Student, q: dict) -> str:
    from quadlab.assessment import BY_ID

    formula = BY_ID[q["id"]].formula  # the bank's correct option, located in the student's shuffled list
    return next(o["id"] for o in q["options"] if o["latex"] == formula)


def _wrong_letter(s: Student, q: dict) -> str:
    return next(o["id"] for o in q["options"] if o["id"] != _correct_letter(s, q))


def _to_walk(s: Student, doc: dict, right: bool = True) -> int:
    s.ok(1)
    s.design_steps(doc)
    pts = _answer_all(s, 7, right)
    s.ok(7)
    pts += _answer_all(s, 8, right)
    s.ok(8)
    return pts


# --- tokens and existence --------------------------------------------------------------------------

def test_create_attempt_and_tokens(client):
    s = Student(client)
    c = s.created
    assert c["next_step"] == 1 and c["status"] == "in_progress" and c["questions_total"] == 12
    assert len(c["steps"]) == 13 and [st["name"] for st in c["steps"]][:3] == ["intro", "environment", "frame"]
    assert client.get(s.url()).status_code == 403
    assert client.get(s.url(), headers={"X-Attempt-Token": "wrong"}).status_code == 403
    other = Student(client, name="李四", number="2024002")
    assert client.get(s.url(), headers=other.headers).status_code == 403, "another student's token"
    assert client.put(s.url("/steps/1"), json={"inputs": {}}, headers=other.headers).status_code == 403
    assert client.post(s.url("/runs"), headers=other.headers).status_code == 403
    r = client.post(s.url("/questions/m_body/answer"), json={"answer": 1}, headers=other.headers)
    assert r.status_code == 403 and r.json()["errors"][0]["code"] == "E_FORBIDDEN"
    assert s.state()["student_name"] == "张三"


def test_attempt_that_does_not_exist(client):
    s = Student(client)
    missing = f"/api/attempts/{uuid.uuid4()}"
    for r in (client.get(missing, headers=s.headers),
              client.put(missing + "/steps/1", json={"inputs": {}}, headers=s.headers),
              client.post(missing + "/runs", headers=s.headers),
              client.get(missing + "/questions", headers=s.headers),
              client.post(missing + "/finish", headers=s.headers),
              client.get("/api/attempts/not-a-uuid", headers=s.headers)):
        assert r.status_code == 404 and r.json()["errors"][0]["code"] == "E_NOT_FOUND"


def test_class_code_without_a_student_session(client):
    """A class attempt needs the session of a student of that class (the old class-code-only path is gone)."""
    r = client.post("/api/attempts", json={"student_name": "a", "student_number": "1", "class_code": "ZZZZZZ"})
    assert r.status_code == 401 and r.json()["errors"][0]["code"] == "E_AUTH"


# --- step order ------------------------------------------------------------------------------------

def test_step_order_rule(client):
    s = Student(client)
    r = s.put(3, {"frame": {"material": "steel"}})
    assert r.status_code == 409
    err = r.json()["errors"][0]
    assert err["code"] == "E_STEP_ORDER" and err["next_step"] == 1 and "步" in err["message"]
    assert s.put(14).status_code == 404 and s.put(0).status_code == 404
    s.ok(1)
    st = s.ok(1, result={"viewed": True})  # a repeat
    assert st["steps"][0]["repeat_count"] == 2 and st["next_step"] == 2
    assert st["steps"][0]["client_result"] == {"viewed": True} and st["steps"][0]["result"] is None
    assert st["steps"][0]["started_at"] and st["steps"][0]["ended_at"]
    s.ok(2, {"slope_deg": 10, "gravity": {"environment": "moon"}})
    assert s.put(4, {"layout": {}}).status_code == 409, "step 3 first"
    st = s.ok(1)  # returning to an earlier step is allowed and keeps the progress
    assert st["next_step"] == 3 and st["steps"][0]["repeat_count"] == 3


def test_open_step_records_the_start(client):
    s = Student(client)
    assert client.post(s.url("/steps/2/open"), headers=s.headers).status_code == 409
    assert client.post(s.url("/steps/1/open"), headers=s.headers).status_code == 200
    st = s.ok(1)
    assert st["steps"][0]["started_at"] <= st["steps"][0]["ended_at"]


def test_design_steps_are_validated_as_typed(client):
    s = Student(client)
    s.ok(1)
    r = s.put(2, {"slope_deg": 45, "gravity": {"environment": "moon"}})
    assert r.status_code == 422
    errs = r.json()["errors"]
    assert [(e["code"], e["field"]) for e in errs] == [("E_RANGE", "slope_deg")]
    assert errs[0]["message"] and errs[0]["message_en"]
    s.ok(2, {"slope_deg": 10, "gravity": {"environment": "moon"}})
    r = s.put(3, {"frame": {"material": "steel", "length_mm": 100}})
    assert r.status_code == 422 and r.json()["errors"][0]["field"] == "frame.length_mm"
    r = s.put(3, {"frame": {"material": "steel"}, "layout": {}})
    assert r.status_code == 422 and r.json()["errors"][0]["code"] == "E_FIELD"
    s.ok(3, {"frame": {"material": "steel"}})
    r = s.put(4, {"layout": {"1": "camera", "2": "camera"}})
    assert r.status_code == 422
    assert {e["code"] for e in r.json()["errors"]} >= {"E_LAYOUT_DUPLICATE"}


# --- questions -------------------------------------------------------------------------------------

def _scan_for(values, text: str) -> list:
    """Which of the values appear in text, in the forms a JSON writer would use."""
    found = []
    for v in values:
        forms = {orjson.dumps(v).decode(), repr(v), f"{v:.6g}", f"{v:.4f}", f"{v:.3f}"}
        forms = {f for f in forms if len(f.strip("-0.")) >= 3}  # skip forms too short to be meaningful
        if any(f in text for f in forms):
            found.append(v)
    return found


def test_no_answer_key_before_submission(app, client):
    from quadlab.assessment import BY_ID

    s = _learner(app)
    client = s.client
    s.ok(1)
    s.design_steps(example(EX2))
    qs = s.questions()
    numeric_keys = [answer(q) for q in qs if q["kind"] == "numeric" and q["ready"]]
    for body in (client.get(s.url("/questions"), headers=s.headers).text,
                 client.get(s.url(), headers=s.headers).text):
        assert _scan_for([k for k in numeric_keys if k not in (0.0,)], body) == []
        for q in qs:
            assert q["submitted"] is False and q["reference"] is None and q["points"] is None
            assert BY_ID[q["id"]].formula not in body or BY_ID[q["id"]].kind == "choice"
        assert "tolerance" not in body and '"key"' not in body
    # after submitting ONE question, its reference appears, the others stay hidden
    first = next(q for q in qs if q["step_number"] == 7)
    s.answer(first["id"], 0.123 if first["kind"] == "numeric" else "A")
    again = {q["id"]: q for q in s.questions()}
    assert again[first["id"]]["reference"] is not None
    assert all(q["reference"] is None for qid, q in again.items() if qid != first["id"])


def test_question_answered_twice(client):
    s = Student(client)
    s.ok(1)
    s.design_steps(example(EX2))
    q = next(q for q in s.questions() if q["step_number"] == 7)
    first = s.answer(q["id"], 1.0 if q["kind"] == "numeric" else "A")
    assert first.status_code == 200
    second = s.answer(q["id"], 2.0 if q["kind"] == "numeric" else "B")
    assert second.status_code == 409 and second.json()["errors"][0]["code"] == "E_ALREADY_ANSWERED"
    kept = {x["id"]: x for x in s.questions()}[q["id"]]
    assert kept["answer"] == first.json()["answer"] and kept["points"] == first.json()["points"]


def _question_ids(app, s: Student) -> list[tuple[str, int]]:
    """(question id, step) of the attempt, read from the database (a student lists only reached steps)."""
    from quadlab.service.models import Attempt

    with app.state.sessionmaker() as db:
        return [(q.question_id, q.step_number) for q in db.get(Attempt, s.id).questions]


def test_questions_are_listed_step_by_step(app, client):
    s = Student(client)
    s.ok(1)
    assert s.questions() == [], "no question before step 7 is reached"
    s.design_steps(example(EX2))
    listed = s.questions()
    assert {q["step_number"] for q in listed} == {7} and all(q["issued_at"] for q in listed)
    assert sorted(q["id"] for q in listed) == sorted(i for i, n in _question_ids(app, s) if n == 7)


def _seed_with_both_kinds_at_step_7() -> int:
    """The first seed whose step-7 questions include a numeric and a choice question."""
    from quadlab.assessment import select_questions

    return next(x for x in range(1000)
                if {q.kind for q in select_questions(x) if q.step == "masses"} == {"numeric", "choice"})


def test_question_errors(app, client, monkeypatch):
    from quadlab.service import services

    monkeypatch.setattr(services, "new_seed", _seed_with_both_kinds_at_step_7)  # both kinds are checked
    s = Student(client)
    s.ok(1)
    q7 = next({"id": i} for i, n in _question_ids(app, s) if n == 7)
    r = s.answer(q7["id"], 1.0)
    assert r.status_code == 409 and r.json()["errors"][0]["code"] == "E_STEP_ORDER", "step 7 not reached"
    assert s.answer("no_such_question", 1).status_code == 404
    s.design_steps(example(EX2))
    qs = s.questions()
    num = next(q for q in qs if q["step_number"] == 7 and q["kind"] == "numeric")
    for bad in ("twelve", "1.5", True, None, [1]):  # numbers only (issue 6: `true` is 422)
        r = s.answer(num["id"], bad)
        assert r.status_code == 422 and r.json()["errors"][0]["code"] == "E_ANSWER", bad
    ch = next(q for q in qs if q["step_number"] == 7 and q["kind"] == "choice")
    r = s.answer(ch["id"], "Z")
    assert r.status_code == 422 and r.json()["errors"][0]["code"] == "E_ANSWER"
    r = s.put(7)
    assert r.status_code == 409 and r.json()["errors"][0]["code"] == "E_QUESTIONS_OPEN"


def test_question_step_of_a_later_stage_is_refused(app, client):
    s = Student(client)
    s.ok(1)
    s.design_steps(example(EX2))
    q10 = next(i for i, n in _question_ids(app, s) if n == 10)
    r = s.answer(q10, 1.0)
    assert r.status_code == 409 and r.json()["errors"][0]["next_step"] == 7


# --- the whole experiment, fall and unreachable ------------------------------------------------------

def test_complete_experiment_and_grade(app):
    t = people.teacher(app)
    cls = people.new_class(t, release_policy="after_each_question")
    s = Student(people.enrolled(app, cls), class_code=cls["code"])
    client = s.client
    points = _to_walk(s, example(EX2), right=True)
    assert s.put(9).status_code == 409, "the walk needs a completed run"
    r = s.run(stride=100)
    assert r.status_code == 200, r.text
    body = r.json()
    assert body["run"]["status"] == "completed" and body["run"]["counts_for_grade"] is True
    assert body["return_to"] is None and body["result"]["summary"]["s_bar"] == pytest.approx(0.8227019558064943)
    assert body["result"]["timeseries"]["sample_index"][1] == 100
    s.ok(9)
    # stability and dynamics: two right, then the rest wrong → the arithmetic shows in the grade
    wrong = 0
    for step in (10, 11):
        qs = [q for q in s.questions() if q["step_number"] == step]
        for i, q in enumerate(qs):
            right = not (step == 11 and i > 0)
            if q["kind"] == "numeric":
                value = answer(q) if right else answer(q) * 1.5 + 7.0
            else:
                value = _correct_letter(s, q) if right else _wrong_letter(s, q)
            out = s.answer(q["id"], value).json()
            assert out["points"] == (5 if right else 0), (q["id"], out)
            points += out["points"]
            wrong += not right
        s.ok(step)
    assert wrong == 2 and points == 50
    state = s.ok(12)
    assert state["steps"][11]["result"]["grade"] == pytest.approx(50 + STABILITY_POINTS_ROUNDED)
    assert state["quiz_points"] == 50 and state["stability_points"] == pytest.approx(STABILITY_POINTS_ROUNDED)
    assert state["grade"] == pytest.approx(82.9)
    assert client.post(s.url("/finish"), headers=s.headers).json()["status"] == "finished"
    assert s.put(3, {"frame": {"material": "steel"}}).json()["errors"][0]["code"] == "E_FINISHED"
    assert s.ok(13, {"printed": True})["steps"][12]["repeat_count"] == 1, "the report may still be saved"
    # every step is recorded with its repeat count
    assert all(st["repeat_count"] >= 1 for st in s.state()["steps"])
    # the teacher sees it in the gradebook; another teacher cannot
    res = t.get(f"/api/classes/{cls['code']}/gradebook")
    assert res.status_code == 200
    row = res.json()["rows"][0]
    assert row["student_number"] == "2024001" and row["grade"] == pytest.approx(82.9) and row["attempts"] == 1
    assert row["quiz_points"] == 50 and sum(p["points"] for p in row["question_points"]) == 50
    assert row["last_run"] == {"status": "completed"} and row["s_bar"] == pytest.approx(0.8227019558064943)
    other = people.teacher(app, "zhao")
    assert other.get(f"/api/classes/{cls['code']}/gradebook").status_code == 403
    assert people.Browser(app).get(f"/api/classes/{cls['code']}/gradebook").status_code == 401
    assert t.get("/api/classes/NOPE99/gradebook").status_code == 404


def _published(rt: dict) -> None:
    """A return_to is what OpenAPI's ReturnTo says: every key it has is named there (its hint's and
    the advice's too), each of the named type."""
    ReturnTo.model_validate(rt)
    assert set(rt) <= set(ReturnTo.model_fields), set(rt) - set(ReturnTo.model_fields)
    if rt.get("hint"):
        assert set(rt["hint"]) <= set(RunHint.model_fields), set(rt["hint"]) - set(RunHint.model_fields)
        for a in rt["hint"]["advice"]:
            assert set(a) == set(HintAdvice.model_fields)


def test_fall_sends_the_student_back_to_the_instruments(app):
    s = _learner(app)
    quiz = _to_walk(s, example("example1_layout1_falls"), right=None)
    r = s.run()
    assert r.status_code == 200
    body = r.json()
    assert body["run"]["status"] == "fell" and body["run"]["counts_for_grade"] is False
    back = body["return_to"]
    _published(back)
    assert back["step"] == 4 and back["reason"] == "fell"
    assert back["first_exit"]["sample_index"] == 3001 and back["first_exit"]["phase_label"] == "BR"
    # the hint is served with the run (issue 9): phase, the crossed edge (its two feet), what helps
    hint = back["hint"]
    assert hint["kind"] == "fell" and hint["phase_label"] == "BR" and hint["t_s"] == pytest.approx(30.01)
    assert hint["edge_feet"] == [2, 3] and "30.01 s" in hint["text_en"] and "30.01 s" in hint["text_zh"]
    assert hint["advice"][0]["code"] == "move_instruments" and hint["advice"][0]["step"] == 4
    assert s.state()["return_to"]["hint"] == hint, "kept for a resumed attempt"
    st = s.state()
    assert st["next_step"] == 4 and st["quiz_points"] == quiz, "quiz points kept"
    assert st["questions_answered"] == 6
    assert st["stability_points"] is None and st["grade"] is None
    assert s.put(5, {"legs": example(EX2)["legs"]}).status_code == 409, "back at the instrument step"
    # a new layout, then the steps again; the answered questions stay answered
    s.ok(4, {"layout": example(EX2)["layout"]})
    s.design_steps(example(EX2), steps=(5, 6))
    # the answers of step 7 stay, marked as answered on the earlier design (their values were that design's)
    seven = [q for q in s.questions() if q["step_number"] == 7 and q["submitted"]]
    assert seven and all(q["earlier_design"] == (q["kind"] == "numeric") for q in seven)
    s.ok(7)
    s.ok(8)
    r = s.run()
    assert r.json()["run"]["status"] == "completed" and r.json()["return_to"] is None
    assert s.state()["stability_points"] == pytest.approx(STABILITY_POINTS_ROUNDED)


def test_unreachable_sends_the_student_back_to_the_geometry(app):
    s = _learner(app)
    quiz = _to_walk(s, example("edge_unreachable_plan"), right=None)
    body = s.run().json()
    assert body["run"]["status"] == "unreachable"
    # SPEC §4.21: the geometry is frame, legs, slope and gait; the slope is on step 2 (environment)
    _published(body["return_to"])
    _published(s.state()["return_to"])
    assert body["return_to"]["step"] == 2 and body["return_to"]["steps"] == [2, 3, 5, 6]
    assert body["return_to"]["unreachable"]["reason"] == "too_far"
    hint = body["return_to"]["hint"]
    assert hint["kind"] == "unreachable" and hint["leg"] == 1 and hint["reason"] == "too_far"
    # the run's series end at the last reachable sample: the time the 3D view shows
    assert hint["t_s"] == pytest.approx(8.67) and hint["shown_t_s"] == body["result"]["timeseries"]["t_s"][-1]
    st = s.state()
    assert st["next_step"] == 2 and st["grade"] is None and st["quiz_points"] == quiz
    assert s.put(3, {"frame": example(EX2)["frame"]}).status_code == 409, "the slope (step 2) comes first"
    # a gentler slope on step 2, the other steps again: the plan is reachable now
    s.ok(2, {"slope_deg": 10, "gravity": example(EX2)["gravity"]})
    s.design_steps(example(EX2), steps=(3, 4, 5, 6))
    s.ok(7)
    s.ok(8)
    assert s.run().json()["run"]["status"] == "completed"


def test_only_dt_001_counts_and_the_first_completed_run(app):
    s = _learner(app)
    doc = example(EX2)
    doc["dt_s"] = 0.02
    _to_walk(s, doc)
    run = s.run().json()["run"]
    assert run["status"] == "completed" and run["dt_s"] == 0.02 and run["counts_for_grade"] is False
    assert s.state()["grade"] is None and s.state()["stability_points"] is None
    # back to the gait step with Δt = 0.01 s: this run counts
    st = s.ok(6, {"swing_trajectory": "rectangle", "dt_s": 0.01})
    assert st["next_step"] == 7 and st["return_to"] == {"step": 7, "reason": "design_changed", "changed_step": 6}
    _published(st["return_to"])
    s.ok(7)
    s.ok(8)  # the answered questions stay answered: the steps are saved again
    assert s.run().json()["run"]["counts_for_grade"] is True
    assert s.state()["stability_points"] == pytest.approx(STABILITY_POINTS_ROUNDED)
    # a later completed run with another shape does not replace the first counted one
    s.ok(6, {"swing_trajectory": "ellipse"})
    s.ok(7)
    s.ok(8)
    later = s.run().json()["run"]
    assert later["counts_for_grade"] is True and later["s_bar"] != pytest.approx(0.8227019558064943, rel=1e-9)
    st = s.state()
    assert st["graded_run_id"] == st["runs_list"][1]["id"]
    assert st["stability_points"] == pytest.approx(STABILITY_POINTS_ROUNDED)


def test_class_settings_are_read_only_for_students(app):
    s = _learner(app, settings={"gait": {"T_su_s": 5, "T_sw_s": 5}})
    s.ok(1)
    s.design_steps(example(EX2), steps=(2, 3, 4, 5))
    st = s.ok(6, {"swing_trajectory": "rectangle", "gait": {"T_su_s": 10, "k_S": 0.6}, "dt_s": 0.02})
    assert st["steps"][5]["inputs"]["gait"] == {"T_su_s": 10, "k_S": 0.6}, "recorded as sent"
    assert st["design"]["gait"] == {"T_su_s": 5, "T_sw_s": 5, "k_S": 0.6}, \
        "the teacher's gait keys replace the student's, key by key"
    assert st["design"]["dt_s"] == 0.02, "a key the teacher did not set stays the student's"
    assert st["teacher_settings"]["gait"]["T_su_s"] == 5
    assert st["effective_settings"]["locked"] == ["gait.T_su_s", "gait.T_sw_s"]


def test_teacher_settings_are_checked_by_the_engine_rules(app):
    """SPEC §2.11 ranges on the server: μ ∈ [0, 2], s_ref ∈ (0, 2]; H valid for some leg design (170–810 mm);
    a graded Δt the engine accepts (0.001–0.1 s, dividing T_su and T_sw); a locked Δt equal to it."""
    t = people.teacher(app)
    for settings, field, code in [({"gait": {"mu": 3}}, "settings.gait.mu", "E_RANGE"),
                                  ({"s_ref": 0}, "settings.s_ref", "E_RANGE"),
                                  ({"gait": {"H_mm": 900}}, "settings.gait.H_mm", "E_RANGE"),
                                  ({"dt_s": 0.3}, "settings.dt_s", "E_RANGE"),
                                  ({"graded_dt_s": 0.5}, "settings.graded_dt_s", "E_RANGE"),
                                  ({"graded_dt_s": 0.03}, "settings.graded_dt_s", "E_TIMING"),  # 10 s / 0.03 s
                                  ({"dt_s": 0.02}, "settings.dt_s", "E_RANGE")]:  # no run could count
        r = t.post("/api/classes", json={"name": "c", "settings": settings})
        assert r.status_code == 422, settings
        err = r.json()["errors"][0]
        assert (err["field"], err["code"]) == (field, code) and err["message"] and err["message_en"], (settings, err)
    ok = t.post("/api/classes", json={"name": "c", "settings": {"gait": {"H_mm": 800}}})
    assert ok.status_code == 201  # valid for L1 + L2 = 900 mm (0.9 · 900 = 810)
    ok = t.post("/api/classes", json={"name": "c", "settings": {"dt_s": 0.02, "graded_dt_s": 0.02}})
    assert ok.status_code == 201 and ok.json()["effective_settings"]["graded_dt_s"] == 0.02


def test_finish_needs_the_result_step(client):
    s = Student(client)
    s.ok(1)
    r = client.post(s.url("/finish"), headers=s.headers)
    assert r.status_code == 409 and r.json()["errors"][0]["code"] == "E_STEP_ORDER"


def test_teacher_tolerance_applies_to_numeric_answers(app, monkeypatch):
    """rel_tol 0.05 of the class: an answer 3 % off a numeric key scores (default 0.5 % would not)."""
    from quadlab.assessment import select_questions
    from quadlab.service import services

    def big_step7(seed):
        return [q.id for q in select_questions(seed) if q.step == "masses" and q.kind == "numeric"
                and q.id in ("M_tot_density", "com_z_pose")]  # keys of tens of kg / hundreds of mm

    seed = next(x for x in range(1000) if big_step7(x))
    monkeypatch.setattr(services, "new_seed", lambda: seed)
    s = _learner(app, settings={"rel_tol": 0.05})
    plain = _learner(app, number="2024002")  # same seed, default tolerance
    for st in (s, plain):
        st.ok(1)
        st.design_steps(example(EX2))
    qid = big_step7(seed)[0]
    key = answer(next(q for q in s.questions() if q["id"] == qid))
    out = s.answer(qid, key * 1.03).json()
    assert out["points"] == 5 and out["reference"]["tolerance"] == pytest.approx(0.05 * abs(out["reference"]["value"]))
    assert plain.answer(qid, key * 1.03).json()["points"] == 0
    bad = people.teacher(app, "zhao").post("/api/classes", json={"name": "c", "settings": {"rel_tol": 0.5}})
    assert bad.status_code == 422 and bad.json()["errors"][0]["field"] == "settings.rel_tol"


def test_run_reports_field_errors_of_a_design_made_invalid_later(client):
    """H = 700 mm is valid for L1 + L2 = 800 mm, not after the legs shrink to 680 mm (0.9 × 680 = 612)."""
    s = Student(client)
    doc = example(EX2)
    doc["gait"] = {"H_mm": 700}
    _to_walk(s, doc, right=None)  # not Example 2's plan any more: guesses
    st = s.ok(5, {"legs": {**doc["legs"], "L1_mm": 320, "L2_mm": 360}})  # an earlier step, saved again
    assert st["next_step"] == 6, "a changed design sends the student through the following steps again"
    assert s.run().json()["errors"][0]["code"] == "E_STEP_ORDER"
    r = s.put(6, {"gait": {"H_mm": 700}})
    assert r.status_code == 422
    errs = r.json()["errors"]
    assert [(e["code"], e["field"]) for e in errs] == [("E_RANGE", "gait.H_mm")]
    assert "612" in errs[0]["message_en"] and errs[0]["message"]
    assert s.state()["runs_list"] == [], "an invalid design is not a run"


def test_question_step_result_is_the_servers_and_the_clients_is_apart(app):
    s = _learner(app)
    s.ok(1)
    s.design_steps(example(EX2))
    pts = _answer_all(s, 7, right=True)
    st = s.ok(7, result={"masses_kg": {"total": 72.4532}, "points": 60})
    res = st["steps"][6]["result"]
    assert st["steps"][6]["client_result"] == {"masses_kg": {"total": 72.4532}, "points": 60}, "kept as sent"
    assert "masses_kg" not in res and res["points"] == pts == 15, "the client's points are never the server's"
    assert sorted(q["id"] for q in res["questions"]) == sorted(q["id"] for q in s.questions() if q["step_number"] == 7)


def test_every_save_is_in_the_record(client):
    s = Student(client)
    s.ok(1, result={"viewed": True})
    s.ok(2, {"slope_deg": 5, "gravity": {"environment": "mars"}})
    s.ok(1)
    r = client.get(s.url("/events"), headers=s.headers)
    assert r.status_code == 200
    ev = r.json()
    assert [(e["number"], e["repeat"]) for e in ev] == [(1, 1), (2, 1), (1, 2)]
    assert ev[0]["client_result"] == {"viewed": True} and ev[0]["result"] is None
    assert ev[1]["inputs"]["gravity"] == {"environment": "mars"}
    assert all(e["started_at"] and e["ended_at"] for e in ev)
    assert client.get(s.url("/events")).status_code == 403


def test_rel_tol_range_is_the_grading_module_s(app):
    """SPEC §4.26's relative tolerance: 0 < rel_tol ≤ 0.1 (grading.REL_TOL_RANGE), default 0.005."""
    t = people.teacher(app)
    for value in (0, -0.01, 0.1000001, 0.2):
        r = t.post("/api/classes", json={"name": "c", "settings": {"rel_tol": value}})
        assert r.status_code == 422, value
        err = r.json()["errors"][0]
        assert err["field"].endswith("rel_tol") and err["message"] and err["message_en"], (value, err)
    for value, want in ((0.1, 0.1), (1e-6, 1e-6), (None, 0.005)):
        r = t.post("/api/classes", json={"name": "c", "settings": {} if value is None else {"rel_tol": value}})
        assert r.status_code == 201 and r.json()["effective_settings"]["rel_tol"] == want, value
