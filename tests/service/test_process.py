"""Issue 7: the process model. After ``kill -9`` of ``quadlab serve`` no worker keeps serving or holds
the port (on main the uvicorn workers lived on with parent 1), and the next start succeeds."""
from __future__ import annotations

import os
import signal
import time

import httpx
import pytest
from conftest import example
from servers import alive, descendants, port_is_free, start_server, stop

pytestmark = pytest.mark.skipif(not os.path.isdir("/proc"), reason="needs Linux /proc")


def test_kill_9_of_the_server_leaves_no_orphan(tmp_path):
    db = f"sqlite:///{tmp_path / 'kill.db'}"
    proc, url = start_server(db, tmp_path, QUADLAB_SIM_WORKERS="1")
    port = int(url.rsplit(":", 1)[1])
    try:
        r = httpx.post(f"{url}/api/simulations", json={**example("example2_centre_column"), "timeseries_stride": 100},
                       timeout=60)
        assert r.status_code == 200
        kids = descendants(proc.pid)
        assert len(kids) >= 2, kids  # a web worker and its simulation process (at least)
        os.kill(proc.pid, signal.SIGKILL)
        proc.wait(timeout=10)
        deadline = time.monotonic() + 20
        while time.monotonic() < deadline and (any(alive(k) for k in kids) or not port_is_free(port)):
            time.sleep(0.1)
        assert not [k for k in kids if alive(k)], "orphans still running"
        assert port_is_free(port)
        with pytest.raises(httpx.TransportError):
            httpx.get(f"{url}/api/health", timeout=2)
    finally:
        for k in descendants(proc.pid):
            os.kill(k, signal.SIGKILL)
        stop(proc)
    again, url2 = start_server(db, tmp_path, port=port, QUADLAB_SIM_WORKERS="1")  # the next start succeeds
    try:
        assert httpx.get(f"{url2}/api/health", timeout=5).json() == {"status": "ok"}
    finally:
        stop(again)
