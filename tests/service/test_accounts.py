"""Accounts and sessions (issue 6): login, cookie, CSRF, logout, expiry, throttle, CLI, admin, enrolment, roster."""
from __future__ import annotations

from datetime import timedelta

import pytest
from sqlalchemy import select

import people
from people import PASSWORD, Browser
from quadlab.service.models import LoginFailure, User, UserSession


def test_login_session_logout(app):
    people.add_account(app, "wang", "teacher")
    b = Browser(app)
    assert b.get("/api/session").status_code == 401
    r = b.client.post("/api/session", json={"username": "wang", "password": PASSWORD})
    assert r.status_code == 200, r.text
    cookie = r.headers["set-cookie"]
    assert "quadlab_session=" in cookie and "HttpOnly" in cookie and "SameSite=lax" in cookie.replace("Lax", "lax")
    assert "Secure" not in cookie, "plain HTTP: no Secure flag"
    view = r.json()
    assert view["user"]["username"] == "wang" and view["user"]["role"] == "teacher" and view["class"] is None
    b.csrf = view["csrf_token"]
    again = b.get("/api/session").json()
    assert again["csrf_token"] == view["csrf_token"] and again["user"]["id"] == view["user"]["id"]
    session_id = b.client.cookies.get("quadlab_session")
    with app.state.sessionmaker() as db:  # only a digest of the id is stored
        hashes = db.scalars(select(UserSession.id_hash)).all()
        assert session_id not in hashes and len(hashes) == 1 and len(hashes[0]) == 64
    # logout needs the CSRF header too, and revokes the session in the database
    assert b.client.delete("/api/session").status_code == 403
    assert b.delete("/api/session").status_code == 204
    stolen = Browser(app)
    stolen.client.cookies.set("quadlab_session", session_id)
    assert stolen.get("/api/session").status_code == 401, "a revoked session is dead even with its cookie"


def test_wrong_pair_and_unknown_user_get_the_same_answer(app):
    people.add_account(app, "wang", "teacher")
    b = Browser(app)
    wrong = b.client.post("/api/session", json={"username": "wang", "password": "not-the-password"})
    unknown = b.client.post("/api/session", json={"username": "nobody", "password": "not-the-password"})
    assert wrong.status_code == unknown.status_code == 401
    assert wrong.json() == unknown.json() and wrong.json()["errors"][0]["code"] == "E_LOGIN"


def test_secure_cookie_over_https_and_behind_a_trusted_proxy(database_url, static_dir):
    from fastapi.testclient import TestClient

    from quadlab.service.accounts import AuthConfig
    from quadlab.service.app import create_app

    for trust, base, headers, secure in ((False, "https://lab.example", {}, True),
                                         (False, "http://lab.example", {"X-Forwarded-Proto": "https"}, False),
                                         (True, "http://lab.example", {"X-Forwarded-Proto": "https"}, True)):
        app = create_app(database_url, static_dir=static_dir, auth=AuthConfig(trust_proxy=trust))
        try:
            if trust is False and base.startswith("https"):
                people.add_account(app, "wang", "teacher")
            r = TestClient(app, base_url=base).post("/api/session", headers=headers,
                                                    json={"username": "wang", "password": PASSWORD})
            assert r.status_code == 200 and ("Secure" in r.headers["set-cookie"]) is secure, (trust, base, headers)
        finally:
            app.state.engine.dispose()


def test_csrf_is_required_on_cookie_writes(app):
    t = people.teacher(app)
    no_header = t.client.post("/api/classes", json={"name": "c"})
    wrong = t.client.post("/api/classes", json={"name": "c"}, headers={"X-CSRF-Token": "x" * 43})
    assert no_header.status_code == wrong.status_code == 403
    assert no_header.json()["errors"][0]["code"] == "E_CSRF"
    assert t.post("/api/classes", json={"name": "c"}).status_code == 201
    assert t.client.get("/api/classes").status_code == 200, "reads need no CSRF header"


def test_guest_token_writes_are_not_cookie_authenticated(app):
    """A guest attempt's writes carry X-Attempt-Token (a header), not a cookie: no CSRF header needed."""
    t = people.teacher(app)
    r = t.client.post("/api/attempts", json={}, headers={"X-CSRF-Token": t.csrf})
    token = r.json()["attempt_token"]
    assert r.status_code == 201 and token
    put = t.client.put(f"/api/attempts/{r.json()['attempt_id']}/steps/1", json={"inputs": {}},
                       headers={"X-Attempt-Token": token})
    assert put.status_code == 200


def _shift(app, model, column: str, delta: timedelta) -> None:
    """Move a datetime column of every row by ``delta`` (in Python: SQLite has no interval arithmetic)."""
    with app.state.sessionmaker() as db:
        for row in db.scalars(select(model)):
            setattr(row, column, getattr(row, column) + delta)
        db.commit()


def test_sessions_expire_idle_and_absolute(database_url, static_dir):
    from quadlab.service.accounts import AuthConfig
    from quadlab.service.app import create_app

    app = create_app(database_url, static_dir=static_dir,
                     auth=AuthConfig(idle=timedelta(minutes=30), max_age=timedelta(hours=2)))
    try:
        t = people.teacher(app)
        assert t.get("/api/session").status_code == 200
        _shift(app, UserSession, "expires_at", -timedelta(minutes=31))  # idle for 31 minutes
        assert t.get("/api/session").status_code == 401
        t2 = Browser(app).login("wang")
        _shift(app, UserSession, "created_at", -timedelta(hours=3))  # active, but logged in 3 hours ago
        assert t2.get("/api/session").status_code == 401
        t3 = Browser(app).login("wang")
        first = t3.get("/api/session").json()["expires_at"]
        _shift(app, UserSession, "expires_at", -timedelta(minutes=10))  # sliding: a request pushes it on
        assert t3.get("/api/session").json()["expires_at"] >= first
    finally:
        app.state.engine.dispose()


def test_eleventh_failed_login_within_a_minute_is_429(app):
    """Regression (issue 6): failed logins are throttled per account and per address."""
    people.add_account(app, "wang", "teacher")
    b = Browser(app)
    for i in range(10):
        r = b.client.post("/api/session", json={"username": "wang", "password": f"wrong-{i:04d}"})
        assert r.status_code == 401, i
    r = b.client.post("/api/session", json={"username": "wang", "password": PASSWORD})
    assert r.status_code == 429 and r.json()["errors"][0]["code"] == "E_THROTTLED"
    assert 1 <= int(r.headers["Retry-After"]) <= 60
    # per address too: another account from the same address is refused
    people.add_account(app, "zhao", "teacher")
    assert b.client.post("/api/session", json={"username": "zhao", "password": PASSWORD}).status_code == 429
    # state in the database: a second instance on the same database refuses as well
    with app.state.sessionmaker() as db:
        assert db.scalar(select(LoginFailure.id).limit(1)) is not None
    # a minute later the account works again
    _shift(app, LoginFailure, "at", -timedelta(seconds=61))
    assert b.client.post("/api/session", json={"username": "wang", "password": PASSWORD}).status_code == 200


def test_throttle_is_shared_by_two_instances(database_url, static_dir):
    from fastapi.testclient import TestClient

    from quadlab.service.app import create_app

    one = create_app(database_url, static_dir=static_dir)
    two = create_app(database_url, static_dir=static_dir, migrate=False)
    try:
        people.add_account(one, "wang", "teacher")
        for i in range(10):
            app = (one, two)[i % 2]
            assert TestClient(app).post("/api/session", json={"username": "wang", "password": "x" * 9}).status_code == 401
        assert TestClient(two).post("/api/session", json={"username": "wang", "password": PASSWORD}).status_code == 429
    finally:
        one.state.engine.dispose()
        two.state.engine.dispose()


def test_a_session_made_by_one_instance_is_valid_on_another(database_url, static_dir):
    from quadlab.service.app import create_app

    one = create_app(database_url, static_dir=static_dir)
    two = create_app(database_url, static_dir=static_dir, migrate=False)
    try:
        t = people.teacher(one)
        other = Browser(two)
        other.client.cookies.set("quadlab_session", t.client.cookies.get("quadlab_session"))
        other.csrf = t.csrf
        assert other.get("/api/session").json()["user"]["username"] == "wang"
        assert other.post("/api/classes", json={"name": "c"}).status_code == 201
    finally:
        one.state.engine.dispose()
        two.state.engine.dispose()


def test_cli_user_add(database_url, monkeypatch, capsys):
    from quadlab.cli import main
    from quadlab.service.app import create_app

    monkeypatch.setenv("QUADLAB_PASSWORD", "admin-pass-1")
    assert main(["user", "add", "--role", "admin", "root", "--database", database_url]) == 0
    assert "created admin root" in capsys.readouterr().out
    assert main(["user", "add", "--role", "admin", "root", "--database", database_url]) == 2, "taken"
    assert "taken" in capsys.readouterr().err
    monkeypatch.setenv("QUADLAB_PASSWORD", "short")
    assert main(["user", "add", "--role", "teacher", "wang", "--database", database_url]) == 2
    assert "8–128" in capsys.readouterr().err
    monkeypatch.delenv("QUADLAB_PASSWORD")
    answers = iter(["teacher-pass-1", "teacher-pass-1"])
    monkeypatch.setattr("getpass.getpass", lambda prompt="": next(answers))
    assert main(["user", "add", "--role", "teacher", "wang", "--database", database_url]) == 0
    app = create_app(database_url, migrate=False)
    try:
        root = Browser(app)
        root.logged_in(root.client.post("/api/session", json={"username": "root", "password": "admin-pass-1"}))
        assert root.session["user"]["role"] == "admin"
        names = [u["username"] for u in root.get("/api/admin/teachers").json()]
        assert names == ["root", "wang"]
        audit = root.get("/api/audit").json()
        assert [e["action"] for e in audit] == ["user.add", "user.add"] and audit[0]["role"] == "cli"
        with app.state.sessionmaker() as db:
            stored = db.scalar(select(User.password_hash).where(User.username == "wang"))
        assert stored.startswith("$argon2id$") and "teacher-pass-1" not in stored
    finally:
        app.state.engine.dispose()


def test_admin_creates_disables_and_resets_teachers(app):
    root = people.admin(app)
    r = root.post("/api/admin/teachers", json={"username": "wang", "display_name": "王老师", "password": PASSWORD})
    assert r.status_code == 201 and r.json()["role"] == "teacher"
    assert root.post("/api/admin/teachers", json={"username": "wang", "password": PASSWORD}).status_code == 409
    bad = root.post("/api/admin/teachers", json={"username": "Wang Li", "password": PASSWORD})
    assert bad.status_code == 422 and bad.json()["errors"][0]["code"] == "E_USERNAME"
    t = Browser(app).login("wang")
    assert root.patch("/api/admin/teachers/wang", json={"disabled": True}).json()["disabled"] is True
    assert t.get("/api/session").status_code == 401, "disabling revokes the sessions"
    assert Browser(app).client.post("/api/session", json={"username": "wang", "password": PASSWORD}).status_code == 401
    root.patch("/api/admin/teachers/wang", json={"disabled": False})
    assert root.post("/api/admin/teachers/wang/password", json={"password": "new-password-2"}).status_code == 200
    assert Browser(app).client.post("/api/session", json={"username": "wang", "password": PASSWORD}).status_code == 401
    Browser(app).login("wang", "new-password-2")
    actions = [e["action"] for e in root.get("/api/audit").json()]
    assert actions[:4] == ["teacher.password_reset", "teacher.update", "teacher.update", "teacher.create"]
    assert t.get("/api/admin/teachers").status_code == 401
    assert Browser(app).login("wang", "new-password-2").get("/api/admin/teachers").status_code == 403


# --- enrolment, roster, claims ---------------------------------------------------------------------

def test_enrolment_logs_in_and_validates(app):
    t = people.teacher(app)
    cls = people.new_class(t)
    b = Browser(app)
    body = {"join_code": cls["join_code"], "student_number": "2024001", "name": "张三", "password": PASSWORD}
    r = b.post("/api/enrolments", json=body)
    assert r.status_code == 201 and "quadlab_session=" in r.headers["set-cookie"]
    view = r.json()
    assert view["user"]["username"] == f"2024001@{cls['code']}" and view["user"]["role"] == "student"
    assert view["class"]["code"] == cls["code"] and view["class"]["release_policy"] == "after_release"
    assert b.get("/api/session").json()["user"]["student_number"] == "2024001"
    again = Browser(app).post("/api/enrolments", json={**body, "name": "冒名"})
    assert again.status_code == 409 and again.json()["errors"][0]["field"] == "student_number"
    for field, value, code in (("student_number", "abc", "E_STUDENT_NUMBER"), ("student_number", "12", "E_STUDENT_NUMBER"),
                               ("name", "  ", "E_NAME"), ("name", "<script>", "E_NAME"), ("name", "1234", "E_NAME"),
                               ("password", "short", "E_PASSWORD")):
        r = Browser(app).post("/api/enrolments", json={**body, "student_number": "2024009", field: value})
        err = r.json()["errors"][0]
        assert r.status_code == 422 and err["code"] == code and err["field"] == field, (field, value, err)
        assert err["message"] and err["message_en"]
        if field != "password":
            assert value.strip()[:5] in err["message_en"] and value.strip()[:5] in err["message"]
    ok = Browser(app).post("/api/enrolments", json={**body, "student_number": "SA21001001", "name": "Anna-Lena O'Neil"})
    assert ok.status_code == 201
    assert Browser(app).login(f"2024001@{cls['code'].lower()}").session["user"]["display_name"] == "张三"
    # closed enrolment, unknown join code
    t.patch(f"/api/classes/{cls['code']}", json={"enrolment_open": False})
    closed = Browser(app).post("/api/enrolments", json={**body, "student_number": "2024010"})
    assert closed.status_code == 403 and closed.json()["errors"][0]["code"] == "E_ENROLMENT_CLOSED"
    unknown = Browser(app).post("/api/enrolments", json={**body, "join_code": "NOPE1234"})
    assert unknown.status_code == 404 and unknown.json()["errors"][0]["field"] == "join_code"


def test_roster_import_claim_and_password_reset(app):
    t = people.teacher(app)
    cls = people.new_class(t, enrolment_open=False)
    url = f"/api/classes/{cls['code']}/roster"
    bad = t.post(url, content="学号,姓名\n2024001,张三\nabc,李四\n2024003,\n".encode(),
                 headers={"Content-Type": "text/csv"})
    assert bad.status_code == 422
    assert [e["field"] for e in bad.json()["errors"]] == ["students[1].student_number", "students[2].name"]
    assert t.get(f"/api/classes/{cls['code']}/students").json() == [], "nothing written on a bad roster"
    r = t.post(url, content="\ufeff学号,姓名\n2024001,张三\n2024002,李四\n".encode(), headers={"Content-Type": "text/csv"})
    assert r.status_code == 200, r.text
    rows = r.json()["students"]
    assert [(x["student_number"], x["name"], x["status"]) for x in rows] == [("2024001", "张三", "created"),
                                                                              ("2024002", "李四", "created")]
    codes = {x["student_number"]: x["claim_code"] for x in rows}
    again = t.post(url, json={"students": [{"student_number": "2024001", "name": "张三"},
                                           {"student_number": "2024004", "name": "王五"}]}).json()["students"]
    assert [(x["status"], x["claim_code"] is None) for x in again] == [("exists", True), ("created", False)]
    # claiming works while enrolment is closed; the code is used up
    claim = {"join_code": cls["join_code"], "student_number": "2024001", "claim_code": codes["2024001"],
             "password": PASSWORD}
    wrong = Browser(app).post("/api/claims", json={**claim, "claim_code": codes["2024002"]})
    assert wrong.status_code == 403 and wrong.json()["errors"][0]["code"] == "E_CLAIM"
    s = Browser(app).logged_in(Browser(app).post("/api/claims", json=claim))
    assert s.session["user"]["display_name"] == "张三"
    assert Browser(app).post("/api/claims", json=claim).status_code == 403, "one-time"
    students = {x["student_number"]: x for x in t.get(f"/api/classes/{cls['code']}/students").json()}
    assert students["2024001"]["claimed"] is True and students["2024002"]["claimed"] is False
    # the teacher resets the student's password: a new claim code, the old sessions revoked
    reset = t.post(f"/api/classes/{cls['code']}/students/2024001/password-reset")
    assert reset.status_code == 200
    assert s.get("/api/session").status_code == 401
    new = Browser(app)
    new.logged_in(new.post("/api/claims", json={**claim, "claim_code": reset.json()["claim_code"],
                                                "password": "another-pass-3"}))
    assert new.get("/api/session").status_code == 200
    actions = [e["action"] for e in t.get(f"/api/audit?class_code={cls['code']}").json()]
    assert actions == ["student.password_reset", "roster.import", "roster.import", "class.create"]


def test_claims_are_throttled(app):
    t = people.teacher(app)
    cls = people.new_class(t)
    t.post(f"/api/classes/{cls['code']}/roster", json={"students": [{"student_number": "2024001", "name": "张三"}]})
    b = Browser(app)
    body = {"join_code": cls["join_code"], "student_number": "2024001", "claim_code": "WRONGCODE2", "password": PASSWORD}
    for _ in range(10):
        assert b.post("/api/claims", json=body).status_code == 403
    assert b.post("/api/claims", json=body).status_code == 429


@pytest.mark.parametrize("policy", ["after_each_question", "after_finish", "after_release"])
def test_class_policies_are_validated(app, policy):
    t = people.teacher(app)
    cls = people.new_class(t, release_policy=policy, max_attempts=2, counting="last",
                           opens_at="2026-01-01T08:00:00+08:00", closes_at="2027-01-01T08:00:00+08:00")
    assert cls["release_policy"] == policy and cls["max_attempts"] == 2 and cls["counting"] == "last"
    bad = t.patch(f"/api/classes/{cls['code']}", json={"closes_at": "2025-01-01T00:00:00Z"})
    assert bad.status_code == 422 and bad.json()["errors"][0]["field"] == "closes_at"
    assert t.patch(f"/api/classes/{cls['code']}", json={"release_policy": "never"}).status_code == 422
    assert t.patch(f"/api/classes/{cls['code']}", json={"max_attempts": 0}).status_code == 422
    changed = t.patch(f"/api/classes/{cls['code']}", json={"settings": {"s_ref": 0.8}, "max_attempts": 3})
    assert changed.status_code == 200 and changed.json()["effective_settings"]["s_ref"] == 0.8
    event = t.get("/api/audit").json()[0]
    assert event["action"] == "class.update" and event["details"]["after"] == {"settings": {"s_ref": 0.8},
                                                                              "max_attempts": 3}
    assert event["details"]["before"]["max_attempts"] == 2
