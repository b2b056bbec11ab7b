"""Accounts for the service tests: an admin made as the CLI makes it, teachers, classes, students,
each in their own TestClient (their own cookie jar), sending X-CSRF-Token on every write."""
from __future__ import annotations

from fastapi.testclient import TestClient

PASSWORD = "correct-horse-9"


class Browser:
    """A TestClient with its own cookies that adds the session's X-CSRF-Token to writes."""

    def __init__(self, app) -> None:
        self.client = TestClient(app)
        self.csrf: str | None = None
        self.session: dict | None = None

    def _headers(self, kw: dict) -> dict:
        headers = dict(kw.pop("headers", None) or {})
        if self.csrf and "X-CSRF-Token" not in headers:
            headers["X-CSRF-Token"] = self.csrf
        return headers

    def get(self, url, **kw):
        return self.client.get(url, **kw)

    def post(self, url, **kw):
        return self.client.post(url, headers=self._headers(kw), **kw)

    def put(self, url, **kw):
        return self.client.put(url, headers=self._headers(kw), **kw)

    def patch(self, url, **kw):
        return self.client.patch(url, headers=self._headers(kw), **kw)

    def delete(self, url, **kw):
        return self.client.delete(url, headers=self._headers(kw), **kw)

    def request(self, method, url, **kw):
        return self.client.request(method, url, headers=self._headers(kw), **kw)

    def logged_in(self, answer) -> Browser:
        assert answer.status_code in (200, 201), answer.text
        self.session = answer.json()
        self.csrf = self.session["csrf_token"]
        return self

    def login(self, username: str, password: str = PASSWORD) -> Browser:
        return self.logged_in(self.client.post("/api/session", json={"username": username, "password": password}))


def add_account(app, username: str, role: str, password: str = PASSWORD) -> None:
    """An admin or teacher in the database, as ``quadlab user add`` makes it."""
    from quadlab.service import accounts

    with app.state.sessionmaker() as db:
        accounts.add_user(db, username, role, "", password)
        db.commit()


def admin(app, username: str = "root") -> Browser:
    add_account(app, username, "admin")
    return Browser(app).login(username)


def teacher(app, username: str = "wang") -> Browser:
    add_account(app, username, "teacher")
    return Browser(app).login(username)


def new_class(t: Browser, **body) -> dict:
    r = t.post("/api/classes", json={"name": "理论力学 1 班", **body})
    assert r.status_code == 201, r.text
    return r.json()


def enrolled(app, cls: dict, number: str = "2024001", name: str = "张三") -> Browser:
    b = Browser(app)
    return b.logged_in(b.post("/api/enrolments", json={"join_code": cls["join_code"], "student_number": number,
                                                       "name": name, "password": PASSWORD}))
