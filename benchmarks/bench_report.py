"""PDF report benchmark (issue 9): what one ``GET /api/attempts/{id}/report.pdf`` costs.

A guest finishes SPEC §7.2's Example 2 through the API (TestClient, a throw-away SQLite file), then
this times, each as medians of wall-clock and CPU time of this process:

* ``typeset``: ``report.typeset`` of the gathered data in this process (Typst: layout, fonts
  subset and embedded, PDF written);
* ``endpoint, cold``: the request with the PDF cache emptied (gather through the services, the run
  re-simulated — the result cache answers —, typesetting in a pool worker, so its CPU is not ours);
* ``endpoint, cached``: the same request answered by the PDF cache;

against a baseline in the same process: ``quadlab.simulate`` of the same design at Δt = 0.01 s
(the graded run, stride 1), the engine's own cost for one walk. No test asserts a time.

    PYTHONPATH=src .venv/bin/python benchmarks/bench_report.py [--runs 15]
"""
from __future__ import annotations

import argparse
import json
import sys
import tempfile
import time
from pathlib import Path

from _timing import timed  # benchmarks/_timing.py (run as python benchmarks/<file>.py)

ROOT = Path(__file__).resolve().parents[1]
EXAMPLE = ROOT.parent / "shared" / "spec" / "examples" / "example2_centre_column.input.json"




def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--runs", type=int, default=15)
    args = ap.parse_args()
    sys.path[:0] = [str(ROOT / "tests" / "service"), str(ROOT / "tests" / "assessment"), str(ROOT / "tests")]
    from fastapi.testclient import TestClient

    import quadlab
    from quadlab.service import report
    from quadlab.service.app import create_app
    from quadlab.service.models import Attempt
    from quadlab.service.security import use_password_parameters
    from student import Student
    from walk import finish_whole

    use_password_parameters(1, 1024)
    work = Path(tempfile.mkdtemp(prefix="quadlab-bench-report-"))
    (work / "dist").mkdir()
    (work / "dist" / "index.html").write_text("bench")
    app = create_app(f"sqlite:///{work / 'bench.db'}", static_dir=work / "dist")
    with TestClient(app) as client:
        s = Student(client, name="王小明", number="2024007")
        finish_whole(s)
        url = s.url("/report.pdf")
        first = client.get(url, headers=s.headers)
        assert first.status_code == 200, first.text
        fonts = report.fonts()
        with app.state.sessionmaker() as db:
            data = report.gather(db, db.get(Attempt, s.id), True, "zh-CN", app.state.ops, fonts)
        design = json.loads(EXAMPLE.read_text())

        def cold():
            report.PDFS.clear()
            assert client.get(url, headers=s.headers).status_code == 200

        rows = {
            "baseline: quadlab.simulate (Δt = 0.01 s)": timed(lambda: quadlab.simulate(design), args.runs),
            "typeset (in this process)": timed(lambda: report.typeset(data, fonts.paths), args.runs),
            "endpoint, cold (pool typesetting)": timed(cold, args.runs),
            "endpoint, cached": timed(lambda: client.get(url, headers=s.headers), args.runs),
        }
    base_wall, base_cpu = rows["baseline: quadlab.simulate (Δt = 0.01 s)"]
    import io

    from pypdf import PdfReader

    pages = len(PdfReader(io.BytesIO(first.content)).pages)
    print(f"PDF report of Example 2: {len(first.content) / 1024:.0f} KiB, {pages} pages; runs = {args.runs}")
    print(f"{'':45s} {'wall [ms]':>10s} {'CPU [ms]':>10s} {'wall / baseline':>16s}")
    for name, (wall, cpu) in rows.items():
        print(f"{name:45s} {wall * 1e3:10.1f} {cpu * 1e3:10.1f} {wall / base_wall:16.2f}")


if __name__ == "__main__":
    main()
