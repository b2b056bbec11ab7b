"""A scripted student driving the API (test helper): a guest (attempt token) or a logged-in student."""
from __future__ import annotations

import copy

# design step -> the keys of the SPEC §2.1 document it saves (s_ref is never the student's)
DESIGN_PARTS = {2: ("slope_deg", "gravity"), 3: ("frame",), 4: ("layout",), 5: ("legs",),
                6: ("swing_trajectory", "gait", "dt_s")}


class Student:
    """``client`` is a TestClient (a guest) or a people.Browser logged in as a student (``class_code``)."""

    def __init__(self, client, class_code: str | None = None, name: str = "张三", number: str = "2024001"):
        self.client = client
        body = {"student_name": name, "student_number": number} if class_code is None else {"class_code": class_code}
        r = client.post("/api/attempts", json=body)
        assert r.status_code == 201, r.text
        self.created = r.json()
        self.id = self.created["attempt_id"]
        token = self.created["attempt_token"]
        self.headers = {"X-Attempt-Token": token} if token else {}

    def url(self, tail: str = "") -> str:
        return f"/api/attempts/{self.id}{tail}"

    def put(self, n: int, inputs: dict | None = None, **body):
        return self.client.put(self.url(f"/steps/{n}"), json={"inputs": inputs or {}, **body}, headers=self.headers)

    def ok(self, n: int, inputs: dict | None = None, **body) -> dict:
        r = self.put(n, inputs, **body)
        assert r.status_code == 200, (n, r.text)
        return r.json()

    def state(self) -> dict:
        r = self.client.get(self.url(), headers=self.headers)
        assert r.status_code == 200, r.text
        return r.json()

    def design_steps(self, doc: dict, steps=(2, 3, 4, 5, 6)) -> None:
        for n in steps:
            part = {k: copy.deepcopy(doc[k]) for k in DESIGN_PARTS[n] if k in doc}
            self.ok(n, part)

    def questions(self) -> list[dict]:
        r = self.client.get(self.url("/questions"), headers=self.headers)
        assert r.status_code == 200, r.text
        return r.json()

    def answer(self, qid: str, value):
        return self.client.post(self.url(f"/questions/{qid}/answer"), json={"answer": value}, headers=self.headers)

    def run(self, stride: int = 50):
        return self.client.post(self.url("/runs"), json={"timeseries_stride": stride}, headers=self.headers)

    def finish(self):
        return self.client.post(self.url("/finish"), headers=self.headers)
