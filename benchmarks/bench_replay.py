"""Replay benchmark (issue 11): one cycle of SPEC §7.2 (80 s at a 1 ms physics step) in MuJoCo.

Usage::

    PYTHONPATH=src python3 benchmarks/bench_replay.py [--runs 5] [--json OUT]

Measures, in one process, medians of ``--runs``:

* ``quadlab.replay`` on SPEC §7.2 example 2 (μ = 0.1 and μ = 0.6): the whole document, textbook
  run, MJCF build, physics and analysis included;
* its physics alone (``mujoco.rollout`` of the 80 500 steps, settling included);
* baseline: a bare Python ``mj_step`` loop of the same compiled model for the same number of steps
  with the same controls written each step (``data.ctrl[:] = row``), no sensors read.

Target (issue 11): the whole replay ≤ 2 s on one core. Prints wall and process CPU times and the
ratio replay / baseline; never asserts a time.
"""
from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "src"))

import mujoco  # noqa: E402
from mujoco import rollout  # noqa: E402

from quadlab.engine.inputs import validate  # noqa: E402
from quadlab.physics import replay as rp  # noqa: E402

from _timing import timed  # benchmarks/_timing.py (run as python benchmarks/<file>.py)

EXAMPLE = ROOT.parent / "shared" / "spec" / "examples" / "example2_centre_column.input.json"




def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--json", metavar="OUT")
    args = ap.parse_args()
    doc = json.loads(EXAMPLE.read_text())
    doc06 = json.loads(EXAMPLE.read_text())
    doc06.setdefault("gait", {})["mu"] = 0.6
    d = validate(doc06)
    motion = rp.planned_motion(d)
    model, data, state0, control, _, _ = rp.build(d, motion, rp.defaults())
    n = len(control)

    def physics() -> None:
        rollout.rollout(model, data, state0, control[None])

    def bare() -> None:
        mujoco.mj_setState(model, data, state0, mujoco.mjtState.mjSTATE_FULLPHYSICS)
        ctrl = data.ctrl
        for row in control:
            ctrl[:] = row
            mujoco.mj_step(model, data)

    figures = {"steps": n, "runs": args.runs}
    for name, fn in (("replay_mu01", lambda: rp.replay(doc)), ("replay_mu06", lambda: rp.replay(doc06)),
                     ("physics_rollout", physics), ("baseline_mj_step_loop", bare)):
        fn()  # warm-up
        wall, cpu = timed(fn, args.runs)
        figures[name] = {"wall_s": wall, "cpu_s": cpu}
        print(f"{name:24s} median wall {wall:6.3f} s   cpu {cpu:6.3f} s   ({cpu / n * 1e6:5.1f} µs/step)")
    base = figures["baseline_mj_step_loop"]["cpu_s"]
    for name in ("replay_mu01", "replay_mu06", "physics_rollout"):
        ratio = figures[name]["cpu_s"] / base
        figures[name]["ratio_to_baseline"] = ratio
        print(f"{name:24s} / bare mj_step loop = {ratio:.2f}")
    worst = max(figures["replay_mu01"]["cpu_s"], figures["replay_mu06"]["cpu_s"])
    print(f"target: whole replay ≤ 2 s on one core — {'met' if worst <= 2.0 else 'MISSED'} ({worst:.2f} s CPU)")
    if args.json:
        Path(args.json).write_text(json.dumps(figures, indent=1))


if __name__ == "__main__":
    main()
