"""Load test of ``POST /api/simulations`` (issue #3): latency and simulations per second.

Usage::

    PYTHONPATH=src python3 benchmarks/load_api.py [--levels 1,5,20] [--requests 60] [--seconds 20]
                                                  [--url http://127.0.0.1:PORT] [--json OUT]

Starts the platform itself (``python -m quadlab.cli serve`` on 127.0.0.1, a free port, a
throw-away SQLite database) unless ``--url`` names a server already running on this machine,
sends SPEC §7.2's example (Example 2, the centre column) with ``timeseries_stride`` 10 from 1, 5
and 20 concurrent clients (httpx + asyncio) and prints a table of latency p50/p95, simulations
per second and errors. Every level is bounded in request count (``--requests`` per client level,
at least the number of clients) and in time (``--seconds``); the server is stopped at the end.

Targets (issue #3): p95 ≤ 100 ms with one client; ≥ 30 simulations/s and no error at 20 clients.
Then it splits one request's time into ``quadlab.simulate``, ``quadlab.dumps`` and the rest
(framework, validation, transport), measured in this process, so a missed target says where the
time goes. Prints the figures; never asserts a time (exit code 0 unless the server cannot start).
"""
from __future__ import annotations

import argparse
import asyncio
import json
import os
import socket
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import httpx

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
sys.path.insert(0, str(ROOT / "src"))

import quadlab  # noqa: E402
from quadlab.engine.inputs import example_input  # noqa: E402

TARGET_P95_ONE_MS = 100.0
TARGET_RATE_20 = 30.0
STRIDE = 10


def request_document() -> dict:
    """SPEC §7.2's input document with the stride the front end asks for."""
    doc = example_input(2)
    doc["timeseries_stride"] = STRIDE
    return doc


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def start_server(tmp: str) -> tuple[subprocess.Popen, str]:
    """The platform on 127.0.0.1 with a throw-away database; waits for /api/health (≤ 60 s)."""
    port = free_port()
    venv = ROOT / ".venv" / "bin" / "quadlab"
    db = f"sqlite:///{Path(tmp) / 'load.db'}"
    if venv.exists():
        cmd = [str(venv), "serve", "--host", "127.0.0.1", "--port", str(port), "--database", db]
    else:
        cmd = [sys.executable, "-m", "quadlab.cli", "serve", "--host", "127.0.0.1", "--port", str(port), "--database", db]
    env = {**os.environ, "PYTHONPATH": str(ROOT / "src")}
    log = open(Path(tmp) / "server.log", "wb")
    proc = subprocess.Popen(cmd, cwd=tmp, env=env, stdout=log, stderr=subprocess.STDOUT)
    url = f"http://127.0.0.1:{port}"
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline:
        if proc.poll() is not None:
            raise SystemExit(f"the server exited with {proc.returncode}; see {Path(tmp) / 'server.log'}")
        try:
            if httpx.get(f"{url}/api/health", timeout=1.0).status_code == 200:
                return proc, url
        except httpx.HTTPError:
            pass
        time.sleep(0.2)
    proc.terminate()
    raise SystemExit("the server did not answer /api/health within 60 s")


def stop_server(proc: subprocess.Popen) -> None:
    proc.terminate()
    try:
        proc.wait(timeout=15)
    except subprocess.TimeoutExpired:
        proc.kill()
        proc.wait()


def percentile(values: list[float], q: float) -> float:
    """Linear-interpolated percentile (q in 0..100) of a non-empty list."""
    xs = sorted(values)
    if len(xs) == 1:
        return xs[0]
    pos = (len(xs) - 1) * q / 100.0
    lo = int(pos)
    hi = min(lo + 1, len(xs) - 1)
    return xs[lo] + (xs[hi] - xs[lo]) * (pos - lo)


async def run_level(url: str, body: bytes, clients: int, total: int, seconds: float) -> dict:
    """`clients` concurrent clients share `total` requests, stopping after `seconds` at most."""
    latencies: list[float] = []
    errors: dict[str, int] = {}
    sent = 0
    deadline = time.monotonic() + seconds
    limits = httpx.Limits(max_connections=clients, max_keepalive_connections=clients)
    async with httpx.AsyncClient(base_url=url, timeout=60.0, limits=limits) as client:

        async def worker() -> None:
            nonlocal sent
            while sent < total and time.monotonic() < deadline:
                sent += 1
                t0 = time.perf_counter()
                try:
                    r = await client.post("/api/simulations", content=body, headers={"content-type": "application/json"})
                    dt = time.perf_counter() - t0
                    if r.status_code != 200:
                        errors[f"HTTP {r.status_code}"] = errors.get(f"HTTP {r.status_code}", 0) + 1
                    elif not r.content.startswith(b"{") or b'"status":"completed"' not in r.content.replace(b" ", b""):
                        errors["bad body"] = errors.get("bad body", 0) + 1
                    else:
                        latencies.append(dt)
                except httpx.HTTPError as e:
                    errors[type(e).__name__] = errors.get(type(e).__name__, 0) + 1

        t_start = time.perf_counter()
        await asyncio.gather(*(worker() for _ in range(clients)))
        wall = time.perf_counter() - t_start
    ok = len(latencies)
    return {
        "clients": clients,
        "requests": sent,
        "ok": ok,
        "errors": sum(errors.values()),
        "error_kinds": errors,
        "wall_s": wall,
        "p50_ms": percentile(latencies, 50) * 1000 if ok else float("nan"),
        "p95_ms": percentile(latencies, 95) * 1000 if ok else float("nan"),
        "max_ms": max(latencies) * 1000 if ok else float("nan"),
        "sim_per_s": ok / wall if wall > 0 else float("nan"),
    }


def breakdown(runs: int = 15) -> dict:
    """Median in-process time of quadlab.simulate and quadlab.dumps for the same request."""
    doc = request_document()
    sims, dumps = [], []
    size = 0
    for _ in range(runs):
        t0 = time.perf_counter()
        result = quadlab.simulate(doc)
        t1 = time.perf_counter()
        text = quadlab.dumps(result)
        t2 = time.perf_counter()
        sims.append(t1 - t0)
        dumps.append(t2 - t1)
        size = len(text.encode() if isinstance(text, str) else text)
    return {"simulate_ms": statistics.median(sims) * 1000, "dumps_ms": statistics.median(dumps) * 1000, "body_bytes": size}


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--levels", default="1,5,20", help="concurrent clients per level, comma-separated")
    ap.add_argument("--requests", type=int, default=60, help="requests per level (at least the clients)")
    ap.add_argument("--seconds", type=float, default=20.0, help="time bound per level [s]")
    ap.add_argument("--warmup", type=int, default=3, help="requests before the first level")
    ap.add_argument("--url", default=None, help="an already running server on this machine (127.0.0.1)")
    ap.add_argument("--json", default=None, help="also write the figures to this file")
    args = ap.parse_args(argv)
    levels = [int(x) for x in args.levels.split(",") if x.strip()]
    if args.url and not httpx.URL(args.url).host in ("127.0.0.1", "localhost", "::1"):
        raise SystemExit("--url must be a server on this machine (127.0.0.1, localhost or ::1)")

    body = json.dumps(request_document()).encode()
    with tempfile.TemporaryDirectory(prefix="quadlab-load-") as tmp:
        proc = None
        url = args.url
        if url is None:
            proc, url = start_server(tmp)
        try:
            for _ in range(args.warmup):
                httpx.post(f"{url}/api/simulations", content=body, headers={"content-type": "application/json"}, timeout=60.0)
            rows = [asyncio.run(run_level(url, body, c, max(args.requests, c), args.seconds)) for c in levels]
        finally:
            if proc is not None:
                stop_server(proc)
    parts = breakdown()

    load = os.getloadavg()[0] if hasattr(os, "getloadavg") else float("nan")
    print(f"POST /api/simulations, SPEC §7.2 example, timeseries_stride {STRIDE}; {os.cpu_count()} cores, "
          f"load average {load:.1f} (other work on the machine slows every figure); "
          f"response {parts['body_bytes'] / 1024:.0f} KiB")
    print(f"{'clients':>7} {'requests':>8} {'ok':>5} {'errors':>6} {'p50 ms':>8} {'p95 ms':>8} {'max ms':>8} {'sim/s':>7}")
    for r in rows:
        print(f"{r['clients']:>7} {r['requests']:>8} {r['ok']:>5} {r['errors']:>6} {r['p50_ms']:>8.1f} {r['p95_ms']:>8.1f} "
              f"{r['max_ms']:>8.1f} {r['sim_per_s']:>7.1f}" + (f"  {r['error_kinds']}" if r["errors"] else ""))
    one = next((r for r in rows if r["clients"] == 1), None)
    twenty = next((r for r in rows if r["clients"] == 20), None)
    verdicts = []
    if one:
        verdicts.append(f"p95 at 1 client {one['p95_ms']:.1f} ms (target ≤ {TARGET_P95_ONE_MS:.0f}): "
                        + ("met" if one["p95_ms"] <= TARGET_P95_ONE_MS else "MISSED"))
    if twenty:
        met = twenty["sim_per_s"] >= TARGET_RATE_20 and twenty["errors"] == 0
        verdicts.append(f"at 20 clients {twenty['sim_per_s']:.1f} sim/s, {twenty['errors']} errors "
                        f"(target ≥ {TARGET_RATE_20:.0f}, none): " + ("met" if met else "MISSED"))
    for v in verdicts:
        print(v)
    rest = (one["p50_ms"] - parts["simulate_ms"] - parts["dumps_ms"]) if one else float("nan")
    print(f"where one request's time goes (medians, this process): simulate {parts['simulate_ms']:.1f} ms, "
          f"dumps {parts['dumps_ms']:.1f} ms, framework + validation + transport ≈ {rest:.1f} ms of p50 "
          f"{one['p50_ms']:.1f} ms" if one else "")
    if args.json:
        Path(args.json).write_text(json.dumps({"levels": rows, "breakdown": parts, "framework_ms": rest}, indent=2))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
