"""The ilab-x adapter against a stand-in platform: signature, outbox, upload body, back-off, refresh, leases."""
from __future__ import annotations

import threading
from datetime import datetime, timedelta, timezone

import pytest
from sqlalchemy import select

from conftest import example
from ilab_standin import APPID, SECRET, Platform
from quiz_reference import STABILITY_POINTS_ROUNDED, reference_answers
from student import Student
from test_attempts import EX2, _correct_letter, _to_walk, _wrong_letter

from quadlab.service import ilab
from quadlab.service.models import Attempt, IlabAccount, IlabOutbox

TITLES = ["实验介绍", "环境", "机架", "仪器", "腿", "步态", "质量与质心", "运动学", "行走", "稳定性", "动力学", "成绩",
          "实验报告"]


def _ms(iso: str) -> int:
    return int(round(datetime.fromisoformat(iso).timestamp() * 1000))


def _config(url: str, **kw) -> ilab.IlabConfig:
    return ilab.IlabConfig(base_url=url, appid=APPID, secret=SECRET, **kw)


def finished_attempt(client) -> Student:
    """Example 2 done whole: every answer right except two of step 11's three (5 of 15 there)."""
    s = Student(client)
    _to_walk(s, example(EX2), right=True)
    assert s.run(stride=200).json()["run"]["counts_for_grade"] is True
    s.ok(9)
    refs = reference_answers()
    for step in (10, 11):
        for i, q in enumerate(q for q in s.questions() if q["step_number"] == step):
            right = not (step == 11 and i > 0)
            if q["kind"] == "numeric":
                value = refs[q["id"]] if right else refs[q["id"]] * 1.5 + 7.0
            else:
                value = _correct_letter(s, q) if right else _wrong_letter(s, q)
            assert s.answer(q["id"], value).json()["points"] == (5 if right else 0)
        s.ok(step)
    s.ok(12)
    s.ok(12)  # a repeat: repeatCount 2
    s.ok(13, {"printed": True})
    assert client.post(s.url("/finish"), headers=s.headers).json()["status"] == "finished"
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
    assert body["score"] == pytest.approx(15 + 15 + STABILITY_POINTS_ROUNDED + 15 + 5)
    assert body["startTime"] == _ms(state["created_at"]) and body["endTime"] == _ms(state["finished_at"])
    assert body["timeUsed"] == round((_ms(state["finished_at"]) - _ms(state["created_at"])) / 1000)
    points = {7: 15, 8: 15, 9: STABILITY_POINTS_ROUNDED, 10: 15, 11: 5}
    maxima = {7: 15, 8: 15, 9: 40, 10: 15, 11: 15}
    assert [st["seq"] for st in body["steps"]] == list(range(1, 14))
    for got, want in zip(body["steps"], state["steps"]):
        n = want["number"]
        assert got["title"] == TITLES[n - 1]
        assert got["startTime"] == _ms(want["started_at"]) and got["endTime"] == _ms(want["ended_at"])
        assert got["timeUsed"] == round((_ms(want["ended_at"]) - _ms(want["started_at"])) / 1000)
        assert got["expectTime"] == ilab.EXPECT_S[n]
        assert got["repeatCount"] == want["repeat_count"] == sum(e["number"] == n for e in events)
        assert got["maxScore"] == maxima.get(n, 0) and got["score"] == pytest.approx(points.get(n, 0))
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
