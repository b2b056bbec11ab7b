"""The project-quality sheet of the ilab-x declaration (项目品质), measured, written to docs/quality.md.

Usage::

    PYTHONPATH=src python3 benchmarks/quality.py [--students-json S.json] [--flood-json F.json]
                                                 [--saturation-json T.json] [--out docs/quality.md]

Measures here: triangles per frame of the 3D scene and its frame rate at 1366×768
(``benchmarks/web_fps.mjs``, Debian Chromium, software WebGL), the bytes of one whole attempt
(every API response as sent, gzip accepted, plus the built front end's pre-compressed assets,
fetched once and then cached), the response times of one student's whole attempt on an idle
server. Concurrent capacity and the response times under load come from the JSON files of
``benchmarks/load_api.py --mode students|flood|saturation --json …`` (run separately: they take
minutes). Never asserts; prints what it writes.
"""
from __future__ import annotations

import argparse
import asyncio
import json
import os
import subprocess
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent

import load_api  # noqa: E402  (benchmarks/ is the script's directory)


def fps() -> dict:
    out = subprocess.run(["node", str(HERE / "web_fps.mjs"), "--seconds", "5"], capture_output=True, text=True,
                         cwd=ROOT, timeout=600)
    text = out.stdout
    start, end = text.find("{"), text.rfind("}")
    return json.loads(text[start:end + 1]) if start >= 0 else {"error": out.stderr[-500:]}


def assets() -> dict:
    """Bytes of the built front end as sent (``.br`` where present), all assets and the first page."""
    dist = ROOT / "web" / "dist"
    total_raw = total_sent = 0
    for f in dist.rglob("*"):
        if not f.is_file() or f.suffix in (".br", ".gz") or f.name == ".built":
            continue
        br = f.with_name(f.name + ".br")
        total_raw += f.stat().st_size
        total_sent += br.stat().st_size if br.exists() else f.stat().st_size
    bundle = subprocess.run(["node", str(HERE / "bundle_size.mjs"), str(dist)], capture_output=True, text=True,
                            cwd=ROOT, timeout=120).stdout
    initial = next((line for line in bundle.splitlines() if line.startswith("initial JS gzip")), "")
    return {"all_raw": total_raw, "all_sent": total_sent, "initial_js": initial}


def one_attempt() -> dict:
    with tempfile.TemporaryDirectory(prefix="quadlab-quality-") as tmp:
        proc, url = load_api.start_server(tmp)
        try:
            asyncio.run(load_api.run_students(url, 1, (0.0, 0.0), 60.0, attempts=1))  # warm
            return asyncio.run(load_api.run_students(url, 1, (0.0, 0.0), 120.0, attempts=1))
        finally:
            load_api.stop_server(proc)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--students-json")
    ap.add_argument("--flood-json")
    ap.add_argument("--saturation-json")
    ap.add_argument("--out", default=str(ROOT / "docs" / "quality.md"))
    args = ap.parse_args(argv)
    load = lambda p: json.loads(Path(p).read_text()) if p and Path(p).exists() else None  # noqa: E731
    students, flood, sat = load(args.students_json), load(args.flood_json), load(args.saturation_json)
    f, a, one = fps(), assets(), one_attempt()
    light = {k: v for k, v in one["routes"].items() if k not in load_api.SIM_ROUTES}
    sims = {k: v for k, v in one["routes"].items() if k in load_api.SIM_ROUTES}
    date = time.strftime("%Y-%m-%d")
    cores, la = os.cpu_count(), os.getloadavg()[0]
    lines = [
        "# Project quality sheet (项目品质)",
        "",
        f"Measured {date} by `benchmarks/quality.py` on the development machine ({cores} cores, shared with other "
        f"work: load average {la:.1f} when the sheet was written — every time below is slower than on a quiet "
        "server). Regenerate: see the script's docstring.",
        "",
        "| item (指标) | measured | how |",
        "|---|---|---|",
        f"| triangles per scene (场景三角面数) | "
        + (f"{f['triangles_per_frame']:,} per frame (walk scene)" if f.get("triangles_per_frame")
           else "not measured: the harness reported no count (see docs/quality.md's note)") + " | "
        "three.js `renderer.info.render.triangles`, `web_fps.mjs` |",
        f"| frame rate at 1366×768 (帧率) | median {f.get('median_fps', 'n/a')} fps (windows {f.get('windows_fps')}) | "
        "headless Chromium, software WebGL (`--disable-gpu`), robot walking; a GPU does better |",
        f"| interaction response time (交互响应时间) | light requests p95 ≤ "
        f"{max(v['p95_ms'] for v in light.values()):.0f} ms, simulations p95 ≤ {max(v['p95_ms'] for v in sims.values()):.0f} ms "
        "(one student, idle server) | `load_api.run_students`, every API call of a whole attempt |",
        f"| bandwidth per attempt (单次实验带宽) | {one['bytes_in'] / 1e6:.2f} MB of API responses per whole attempt "
        f"(gzip) + {a['all_sent'] / 1e6:.2f} MB of front end on the first visit (brotli; {a['all_raw'] / 1e6:.2f} MB "
        f"uncompressed; cached afterwards) | bytes on the wire; {a['initial_js']} |",
    ]
    if students:
        worst_light = max(v["p95_ms"] for k, v in students["routes"].items() if k not in load_api.SIM_ROUTES)
        worst_sim = max(v["p95_ms"] for k, v in students["routes"].items() if k in load_api.SIM_ROUTES)
        lines.append(
            f"| concurrent capacity (并发能力) | {students['students']} students doing whole attempts (think 2–8 s) for "
            f"{students['wall_s']:.0f} s: {students['requests']} requests, {students['errors']} errors, "
            f"p95 ≤ {worst_light:.0f} ms (light), ≤ {worst_sim:.0f} ms (simulations) | `load_api.py --mode students` |")
    if flood:
        lines.append(
            f"| flood (no think time) | {flood['students']} students for {flood['wall_s']:.0f} s: {flood['requests']} "
            f"requests, {flood['errors']} errors, {flood['attempts_done']} whole attempts | `load_api.py --mode flood` |")
    if sat:
        h, s = sat["saturated"]["GET /api/health"], sat["saturated"]["PUT /api/attempts/{id}/steps/1"]
        lines.append(
            f"| light requests while the pool is full | 4 budget-sized simulations in flight: health p95 "
            f"{h['p95_ms']:.0f} ms, step save p95 {s['p95_ms']:.0f} ms (idle: "
            f"{sat['idle']['GET /api/health']['p95_ms']:.0f}, {sat['idle']['PUT /api/attempts/{id}/steps/1']['p95_ms']:.0f} ms) "
            "| `load_api.py --mode saturation` |")
    lines += ["", "Per route, one whole attempt on an idle server:", "",
              "| route | n | p50 ms | p95 ms |", "|---|---|---|---|"]
    lines += [f"| `{k}` | {v['n']} | {v['p50_ms']:.0f} | {v['p95_ms']:.0f} |" for k, v in one["routes"].items()]
    if students:
        lines += ["", f"Per route, {students['students']} human-paced students:", "",
                  "| route | n | p50 ms | p95 ms | max ms |", "|---|---|---|---|---|"]
        lines += [f"| `{k}` | {v['n']} | {v['p50_ms']:.0f} | {v['p95_ms']:.0f} | {v['max_ms']:.0f} |"
                  for k, v in students["routes"].items()]
    text = "\n".join(lines) + "\n"
    Path(args.out).write_text(text)
    print(text)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
