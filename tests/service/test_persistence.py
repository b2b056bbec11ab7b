"""A server killed with SIGKILL loses nothing that was answered (each write is one committed transaction)."""
from __future__ import annotations

import os
import signal
import socket
import subprocess
import sys
import time

import httpx
import pytest

from conftest import example

SERVE = "from quadlab.service.server import serve; import sys; serve('127.0.0.1', int(sys.argv[1]))"


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _start(cwd, port: int, env: dict) -> subprocess.Popen:
    proc = subprocess.Popen([sys.executable, "-c", SERVE, str(port)], cwd=cwd, env=env,
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    for _ in range(300):
        if proc.poll() is not None:
            pytest.fail(f"server exited: {proc.stderr.read().decode()[-2000:]}")
        try:
            if httpx.get(f"http://127.0.0.1:{port}/api/health", timeout=1).status_code == 200:
                return proc
        except httpx.TransportError:
            time.sleep(0.1)
    proc.kill()
    pytest.fail("server did not start")


def test_kill_9_loses_nothing(tmp_path):
    env = {k: v for k, v in os.environ.items() if k != "DATABASE_URL"}
    env["PYTHONPATH"] = os.pathsep.join(sys.path)
    port = _free_port()
    proc = _start(tmp_path, port, env)
    base = f"http://127.0.0.1:{port}/api"
    try:
        assert (tmp_path / "data" / "quadlab.db").is_file(), "default database under ./data"
        a = httpx.post(f"{base}/attempts", json={"student_name": "王五", "student_number": "7"}).json()
        h = {"X-Attempt-Token": a["attempt_token"]}
        url = f"{base}/attempts/{a['attempt_id']}"
        doc = example("example2_centre_column")
        parts = {1: {}, 2: {"slope_deg": doc["slope_deg"], "gravity": doc["gravity"]}, 3: {"frame": doc["frame"]},
                 4: {"layout": doc["layout"]}, 5: {"legs": doc["legs"]}, 6: {"swing_trajectory": "rectangle"}}
        for n, inputs in parts.items():
            assert httpx.put(f"{url}/steps/{n}", json={"inputs": inputs}, headers=h).status_code == 200
        q = next(q for q in httpx.get(f"{url}/questions", headers=h).json() if q["step_number"] == 7)
        answered = httpx.post(f"{url}/questions/{q['id']}/answer", headers=h,
                              json={"answer": 1.0 if q["kind"] == "numeric" else "A"}).json()
    finally:
        proc.send_signal(signal.SIGKILL)
        proc.wait()
    proc = _start(tmp_path, port, env)
    try:
        state = httpx.get(url, headers=h).json()
        assert state["next_step"] == 7 and state["questions_answered"] == 1
        assert [s["repeat_count"] for s in state["steps"][:6]] == [1] * 6
        again = {x["id"]: x for x in httpx.get(f"{url}/questions", headers=h).json()}[q["id"]]
        assert again["answer"] == answered["answer"] and again["points"] == answered["points"]
        r = httpx.post(f"{url}/questions/{q['id']}/answer", headers=h, json={"answer": 2.0})
        assert r.status_code == 409
    finally:
        proc.terminate()
        proc.wait(timeout=30)
