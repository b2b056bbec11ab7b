"""The ilab-x adapter against a stand-in platform: signature, outbox, upload body, back-off, refresh, leases."""
from __future__ import annotations

import dataclasses
import threading
import time
from datetime import datetime, timedelta, timezone

from urllib.parse import quote

import pytest
from sqlalchemy import select

from ilab_standin import APPID, SECRET, Platform
from people import Browser, add_account, new_class, teacher
from quiz_reference import STABILITY_POINTS_ROUNDED
from student import Student
from walk import finish_whole

from quadlab.service import ilab, services
from quadlab.service.models import Attempt, IlabAccount, IlabOutbox, User

TITLES = ["实验介绍", "环境", "机架", "仪器", "腿", "步态", "质量与质心", "运动学", "行走", "稳定性", "动力学", "成绩",
          "实验报告"]
POINTS = {7: 15, 8: 15, 9: STABILITY_POINTS_ROUNDED, 10: 15, 11: 5}  # finish_whole's answers, SPEC §7.2's P_stab
MAXIMA = {7: 15, 8: 15, 9: 40, 10: 15, 11: 15}


def _ms(iso: str) -> int:
    return int(round(datetime.fromisoformat(iso).timestamp() * 1000))


def _config(url: str, **kw) -> ilab.IlabConfig:
    return ilab.IlabConfig(base_url=url, appid=APPID, secret=SECRET, **kw)


def finished_attempt(client) -> Student:
    s = Student(client)
    finish_whole(s)
    return s


class Clock:
    def __init__(self) -> None:
        self.now = datetime.now(timezone.utc) + timedelta(seconds=1)

    def __call__(self) -> datetime:
        return self.now

    def advance(self, seconds: float) -> None:
        self.now += timedelta(seconds=seconds)


def _login(platform: Platform, client: ilab.IlabClient, sessions, un: str = "stu01", dis: str = "王小明") -> None:
    platform.tickets[f"T-{un}"] = (un, dis)
    answer = client.exchange(f"T-{un}")
    with sessions() as session:
        ilab.record_login(session, answer)
        session.commit()


def _enqueue(sessions, attempt_id: str, un: str = "stu01") -> str:
    with sessions() as session:
        row = ilab.enqueue(session, session.get(Attempt, attempt_id), un)
        session.commit()
        return row.origin_id


def _row(sessions, origin_id: str) -> IlabOutbox:
    with sessions() as session:
        return session.scalar(select(IlabOutbox).where(IlabOutbox.origin_id == origin_id))


# --- configuration and signature -----------------------------------------------------------------

def test_off_unless_all_three_keys_are_set(client):
    full = {"QUADLAB_ILAB_BASE_URL": "https://ilab.example/", "QUADLAB_ILAB_APPID": "a", "QUADLAB_ILAB_SECRET": "zq-secret-9"}
    for missing in full:
        assert ilab.IlabConfig.from_env({k: v for k, v in full.items() if k != missing}) is None
    config = ilab.IlabConfig.from_env(full)
    assert config.base_url == "https://ilab.example" and config.time_unit == "s"
    assert config.secret == "zq-secret-9" and "zq-secret-9" not in repr(config) + str(config)
    with pytest.raises(ValueError, match="QUADLAB_ILAB_TIME_UNIT"):
        ilab.IlabConfig.from_env({**full, "QUADLAB_ILAB_TIME_UNIT": "h"})
    r = client.get("/ilab?ticket=abc", follow_redirects=False)  # the test app has no ilab-x environment
    assert r.status_code == 404 and r.json()["errors"][0]["code"] == "E_ILAB_OFF"
    assert "QUADLAB_ILAB_SECRET" in r.json()["errors"][0]["message_en"]


def test_signature_is_upper_case_md5_of_value_appid_secret():
    # RFC 1321 test vectors: MD5("abc"), MD5("message digest")
    assert ilab.IlabConfig("x", appid="b", secret="c").signature("a") == "900150983CD24FB0D6963F7D28E17F72"
    assert ilab.IlabConfig("x", appid=" dig", secret="est").signature("message") == \
        "F96B697D7CB7938D525A2F31AAF161D0"


def test_ticket_exchange_checks_the_signature():
    with Platform() as platform:
        platform.tickets["T1"] = ("stu01", "王小明")
        with pytest.raises(ilab.IlabError, match="code 2"):
            ilab.IlabClient(ilab.IlabConfig(platform.url, APPID, "wrong-secret")).exchange("T1")
        answer = ilab.IlabClient(_config(platform.url)).exchange("T1")
        assert answer["un"] == "stu01" and answer["dis"] == "王小明" and answer["access_token"].startswith("tok-")
        assert platform.calls_to("token")[-1]["query"]["signature"] == ilab.IlabConfig(
            "x", APPID, SECRET).signature("T1")


# --- the outbox --------------------------------------------------------------------------------

def test_upload_body_steps_backoff_no_second_upload_and_report_after_data(client, app, caplog):
    sessions = app.state.sessionmaker
    s = finished_attempt(client)
    state, events = s.state(), client.get(s.url("/events"), headers=s.headers).json()
    with Platform() as platform:
        config = _config(platform.url)
        http = ilab.IlabClient(config)
        _login(platform, http, sessions)
        origin = _enqueue(sessions, s.id)
        clock = Clock()
        worker = ilab.OutboxWorker(sessions, config, http, clock=clock, owner="w1")
        platform.fail = {"data_upload": ["code", 500], "attachment/upload": [503]}

        assert worker.run_once() == 1  # code 7 → back off 30 s
        row = _row(sessions, origin)
        assert row.state == "pending" and row.tries == 1 and "code 7" in row.last_error
        assert ilab._aware(row.next_try_at) == clock.now + timedelta(seconds=30)
        assert worker.run_once() == 0 and len(platform.calls_to("data_upload")) == 1, "not due before 30 s"
        clock.advance(30)
        assert worker.run_once() == 1  # HTTP 500 → back off 60 s
        row = _row(sessions, origin)
        assert row.tries == 2 and "HTTP 500" in row.last_error
        assert ilab._aware(row.next_try_at) == clock.now + timedelta(seconds=60)
        clock.advance(59)
        assert worker.run_once() == 0
        clock.advance(1)
        assert worker.run_once() == 1  # data accepted; the report: 503 → back off 30 s (the report's first failure)
        row = _row(sessions, origin)
        assert row.state == "data_sent" and row.data_sent_at is not None and row.tries == 1
        assert ilab._aware(row.next_try_at) == clock.now + timedelta(seconds=30)
        clock.advance(30)
        assert worker.run_once() == 1
        row = _row(sessions, origin)
        assert row.state == "done" and row.report_sent_at is not None and row.last_error is None
        clock.advance(7200)
        assert worker.run_once() == 0

        data = platform.calls_to("data_upload")
        assert [c["answer"].get("code") for c in data] == [7, None, 0], "code≠0, HTTP 500, then success"
        assert all(c["body"] == data[0]["body"] for c in data), "the same record each try"
        reports = platform.calls_to("attachment/upload")
        assert len(reports) == 2 and reports[-1]["answer"]["code"] == 0
        assert reports[0]["at"] > data[-1]["at"], "the report only after the data was accepted"
        assert all(c["query"]["access_token"].startswith("tok-") for c in data + reports)

    body = data[-1]["body"]
    # the whole record, from the attempt's state and the scores of the answers given (independent of the adapter)
    assert {k: body[k] for k in ("username", "title", "status", "appid", "originId")} == {
        "username": "stu01", "title": ilab.DEFAULT_TITLE, "status": 1, "appid": APPID, "originId": origin}
    assert body["score"] == pytest.approx(sum(POINTS.values()))
    assert body["startTime"] == _ms(state["created_at"]) and body["endTime"] == _ms(state["finished_at"])
    assert body["timeUsed"] == round((_ms(state["finished_at"]) - _ms(state["created_at"])) / 1000)
    assert [st["seq"] for st in body["steps"]] == list(range(1, 14))
    for got, want in zip(body["steps"], state["steps"]):
        n = want["number"]
        assert got["title"] == TITLES[n - 1]
        assert got["startTime"] == _ms(want["started_at"]) and got["endTime"] == _ms(want["ended_at"])
        assert got["timeUsed"] == round((_ms(want["ended_at"]) - _ms(want["started_at"])) / 1000)
        assert got["expectTime"] == ilab.EXPECT_S[n]
        assert got["repeatCount"] == want["repeat_count"] == sum(e["number"] == n for e in events)
        assert got["maxScore"] == MAXIMA.get(n, 0) and got["score"] == pytest.approx(POINTS.get(n, 0))
        assert set(got) == {"seq", "title", "startTime", "endTime", "timeUsed", "expectTime", "maxScore", "score",
                            "repeatCount", "evaluation", "scoringModel", "remarks"}
    assert body["steps"][11]["repeatCount"] == 2 and body["steps"][10]["evaluation"] == "答对 1/3 题"
    assert sum(st["maxScore"] for st in body["steps"]) == 100
    report = reports[-1]["body"]
    assert report["originId"]["content"].decode() == origin and report["appid"]["content"].decode() == APPID
    html = report["file"]["content"].decode("utf-8")
    assert report["file"]["type"] == "text/html" and origin in html
    assert f"{body['score']:g}" in html and "动力学" in html and "<script" not in html
    assert SECRET not in caplog.text and "signature" not in caplog.text


def test_minutes_unit(client, app):
    sessions = app.state.sessionmaker
    s = finished_attempt(client)
    with sessions() as session:
        row = ilab.enqueue(session, session.get(Attempt, s.id), "stu01")
        session.flush()
        seconds = ilab.upload_body(_config("x"), row)
        minutes = ilab.upload_body(_config("x", time_unit="min"), row)
        session.rollback()
    assert [st["expectTime"] for st in minutes["steps"]] == [round(ilab.EXPECT_S[n] / 60, 1) for n in range(1, 14)]
    assert abs(minutes["timeUsed"] * 60 - seconds["timeUsed"]) <= 3 + 0.5  # 0.1 min = 6 s resolution


def _records(client, sessions, n: int, un: str = "stu01") -> list[str]:
    """``n`` outbox rows carrying one finished attempt's record, on ``n`` cheap guest attempts (unique per row)."""
    record = ilab.build_record(_load(sessions, finished_attempt(client).id))
    origins = []
    with sessions() as session:
        for _ in range(n):
            row = IlabOutbox(attempt_id=Student(client).id, origin_id=str(ilab.uuid.uuid4()), un=un, record=record,
                             state="pending", tries=0, next_try_at=datetime.now(timezone.utc))
            session.add(row)
            origins.append(row.origin_id)
        session.commit()
    return origins


def _load(sessions, attempt_id: str) -> Attempt:
    with sessions() as session:
        a = session.get(Attempt, attempt_id)
        _ = [a.steps, a.questions, a.runs]
        return a


def test_refresh_within_the_budget_of_two(client, app):
    sessions = app.state.sessionmaker
    origins = _records(client, sessions, 4)
    with Platform(lifetime_ms=30_000) as platform:  # every token expires within the minute: refresh each time
        config = _config(platform.url)
        http = ilab.IlabClient(config)
        _login(platform, http, sessions)
        clock = Clock()
        worker = ilab.OutboxWorker(sessions, config, http, clock=clock, owner="w1")
        states = []
        for _ in origins[:3]:  # one row per pass
            worker.run_once(limit=1)
            states.append([_row(sessions, o).state for o in origins])
        refreshes = platform.calls_to("token/refresh")
        assert [c["answer"]["code"] for c in refreshes] == [0, 0], "two refreshes, then none is asked for"
        login_token = refreshes[0]["query"]["access_token"]
        assert all(c["query"]["access_token"] == login_token for c in refreshes), "always the login's token"
        assert refreshes[0]["query"]["signature"] == config.signature(login_token)
        uploads = platform.calls_to("data_upload")
        assert [u["query"]["access_token"] for u in uploads] == [c["answer"]["access_token"] for c in refreshes]
        assert states[-1][:2] == ["done", "done"] and states[-1][2:] == ["pending", "pending"]
        third = _row(sessions, origins[2])
        assert "next login" in third.last_error and third.tries == 1
        with sessions() as session:
            assert session.get(IlabAccount, "stu01").refreshes == 2
        # a new login restores the budget: the waiting rows go out at their next try
        _login(platform, http, sessions)
        clock.advance(3600)
        assert worker.run_once() == 2
        assert [_row(sessions, o).state for o in origins] == ["done"] * 4


def test_two_workers_share_the_outbox_and_a_stale_lease_is_taken_over(client, app):
    sessions = app.state.sessionmaker
    origins = _records(client, sessions, 6)
    with Platform() as platform:
        config = _config(platform.url)
        http = ilab.IlabClient(config)
        _login(platform, http, sessions)
        clock = Clock()
        w1, w2 = (ilab.OutboxWorker(sessions, config, ilab.IlabClient(config), clock=clock, owner=o)
                  for o in ("w1", "w2"))
        # w1 claims the first row and dies before uploading: nobody else touches it until the lease ends
        first = _row(sessions, origins[0])
        with sessions() as session:
            assert w1._claim(session, first.id)
        barrier = threading.Barrier(2)
        counts = {}

        def work(w):
            barrier.wait()
            counts[w.owner] = w.run_once()

        threads = [threading.Thread(target=work, args=(w,)) for w in (w1, w2)]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        assert counts["w1"] + counts["w2"] == 5
        uploaded = [c["body"]["originId"] for c in platform.calls_to("data_upload")]
        assert sorted(uploaded) == sorted(origins[1:]), "each record once, the leased one not at all"
        clock.advance(config.lease_s + 1)
        assert w2.run_once() == 1
        uploaded = [c["body"]["originId"] for c in platform.calls_to("data_upload")]
        assert sorted(uploaded) == sorted(origins) and len(platform.calls_to("attachment/upload")) == 6
        clock.advance(7200)
        assert w1.run_once() == 0 and w2.run_once() == 0


def test_a_guest_finish_adds_nothing_to_the_outbox(client, app):
    finished_attempt(client)
    with app.state.sessionmaker() as session:
        assert session.scalars(select(IlabOutbox)).all() == []


# --- login and the whole path, with the app's own worker -----------------------------------------

@pytest.fixture
def platform():
    with Platform() as p:
        yield p


@pytest.fixture
def ilab_app(database_url, static_dir, monkeypatch, platform):
    from quadlab.service.app import create_app

    monkeypatch.setenv("QUADLAB_ILAB_BASE_URL", platform.url)
    monkeypatch.setenv("QUADLAB_ILAB_APPID", APPID)
    monkeypatch.setenv("QUADLAB_ILAB_SECRET", SECRET)
    application = create_app(database_url, static_dir=static_dir)
    yield application
    application.state.engine.dispose()


def _wait_for(predicate, seconds: float = 30.0) -> None:
    deadline = time.monotonic() + seconds
    while not predicate():
        assert time.monotonic() < deadline, "timed out"
        time.sleep(0.1)


def test_login_by_ticket_then_the_finish_is_uploaded_by_the_apps_worker(ilab_app, platform, caplog):
    from fastapi.testclient import TestClient

    with TestClient(ilab_app):  # the lifespan: the outbox worker runs
        platform.tickets["T+1/x="] = ("stu01", "王小明")
        student = Browser(ilab_app)
        r = student.get("/ilab?ticket=" + quote(quote("T+1/x=", safe=""), safe=""), follow_redirects=False)
        assert r.status_code == 303 and r.headers["location"] == "/", r.text
        assert "quadlab_session=" in r.headers["set-cookie"] and "HttpOnly" in r.headers["set-cookie"]
        exchange = platform.calls_to("token")[-1]
        assert exchange["query"]["ticket"] == "T+1/x=" and exchange["answer"]["code"] == 0, "URL-decoded once more"
        view = student.logged_in(student.get("/api/session")).session
        assert view["user"]["username"] == "ilab:stu01" and view["user"]["display_name"] == "王小明"
        assert view["user"]["role"] == "student" and view["class"] is None
        # the same platform user logs in again (a new ticket): the same account, a fresh platform token
        platform.tickets["T2"] = ("stu01", "王小明")
        again = Browser(ilab_app)
        assert again.get("/ilab?ticket=T2", follow_redirects=False).status_code == 303
        assert again.logged_in(again.get("/api/session")).session["user"]["id"] == view["user"]["id"]
        with ilab_app.state.sessionmaker() as session:
            assert len(session.scalars(select(User).where(User.username == "ilab:stu01")).all()) == 1
            account = session.get(IlabAccount, "stu01")
            assert account.access_token == platform.calls_to("token")[-1]["answer"]["access_token"]
            assert account.refreshes == 0 and account.expires_at is not None

        s = Student(again)
        assert s.headers == {}, "a logged-in student's attempt has no token"
        finish_whole(s)
        _wait_for(lambda: len(platform.calls_to("attachment/upload")) == 1)
        data = platform.calls_to("data_upload")
        assert len(data) == 1 and data[0]["body"]["username"] == "stu01"
        assert data[0]["body"]["score"] == pytest.approx(sum(POINTS.values()))
        assert data[0]["query"]["access_token"] == account.access_token

        add_account(ilab_app, "root", "admin")
        admin = Browser(ilab_app).login("root")
        out = admin.get(s.url("/ilab"))
        assert out.status_code == 200, out.text
        _wait_for(lambda: admin.get(s.url("/ilab")).json()["state"] == "done", 10)
        out = admin.get(s.url("/ilab")).json()
        assert out["origin_id"] == data[0]["body"]["originId"] and out["un"] == "stu01"
        assert out["data_sent_at"] and out["report_sent_at"] and out["last_error"] is None
        assert again.get(s.url("/ilab")).status_code == 403, "the student does not read the outbox"
        guest = Student(admin.client.__class__(ilab_app))
        assert admin.get(guest.url("/ilab")).json()["state"] == "none"
    assert SECRET not in caplog.text


def test_login_refusals(ilab_app, platform):
    b = Browser(ilab_app)
    r = b.get("/ilab", follow_redirects=False)
    assert r.status_code == 422 and r.json()["errors"][0]["code"] == "E_TICKET"
    r = b.get("/ilab?ticket=unknown", follow_redirects=False)
    assert r.status_code == 502 and r.json()["errors"][0]["code"] == "E_ILAB"
    assert "code 3" in r.json()["errors"][0]["message_en"] and "quadlab_session" not in r.headers.get("set-cookie", "")
    platform.tickets["T3"] = ("stu03", "")
    platform.fail["token"] = [500]
    r = b.get("/ilab?ticket=T3", follow_redirects=False)
    assert r.status_code == 502 and "HTTP 500" in r.json()["errors"][0]["message_en"]
    r = b.get("/ilab?ticket=T3", follow_redirects=False)
    assert r.status_code == 303
    assert b.logged_in(b.get("/api/session")).session["user"]["display_name"] == "stu03", "no dis: the un"
    assert all(SECRET not in str(c) for c in platform.calls)


def test_the_outbox_row_is_part_of_the_finish(ilab_app, platform, monkeypatch):
    """If writing the outbox fails, the finish fails with it: the attempt stays in progress."""
    platform.tickets["T4"] = ("stu04", "李四")
    b = Browser(ilab_app)
    assert b.get("/ilab?ticket=T4", follow_redirects=False).status_code == 303
    b.logged_in(b.get("/api/session"))
    s = Student(b)
    finish_whole(s, finish=False)

    def broken(_attempt):
        raise RuntimeError("outbox write failed")

    monkeypatch.setattr(ilab, "build_record", broken)
    with pytest.raises(RuntimeError, match="outbox write failed"):
        s.finish()  # the TestClient re-raises the server's exception
    with ilab_app.state.sessionmaker() as session:
        assert session.get(Attempt, s.id).status == "in_progress"
        assert session.scalars(select(IlabOutbox)).all() == []
    monkeypatch.undo()
    assert s.finish().json()["status"] == "finished"
    with ilab_app.state.sessionmaker() as session:
        assert [r.un for r in session.scalars(select(IlabOutbox))] == ["stu04"]


def test_ilab_users_join_the_configured_class_and_its_teacher_sees_the_upload(ilab_app, platform):
    b = Browser(ilab_app)
    ilab_app.state.ilab = dataclasses.replace(ilab_app.state.ilab, class_code="NOPE99")
    platform.tickets["T0"] = ("stu00", "无班")
    r = b.get("/ilab?ticket=T0", follow_redirects=False)
    assert r.status_code == 503 and r.json()["errors"][0]["code"] == "E_ILAB_CLASS" and "NOPE99" in r.text

    wang = teacher(ilab_app)
    cls = new_class(wang)
    ilab_app.state.ilab = dataclasses.replace(ilab_app.state.ilab, class_code=cls["code"])
    platform.tickets["T5"] = ("stu05", "赵五")
    assert b.get("/ilab?ticket=T5", follow_redirects=False).status_code == 303
    view = b.logged_in(b.get("/api/session")).session
    assert view["class"]["code"] == cls["code"] and view["user"]["username"] == "ilab:stu05"
    s = Student(b, class_code=cls["code"])
    finish_whole(s)
    out = wang.get(s.url("/ilab"))
    assert out.status_code == 200 and out.json()["state"] == "pending" and out.json()["un"] == "stu05", out.text
    assert teacher(ilab_app, "liwei").get(s.url("/ilab")).status_code == 403, "another teacher"
    assert b.get(s.url("/ilab")).status_code == 403, "the student"
    assert Browser(ilab_app).get(s.url("/ilab")).status_code == 401, "nobody"
