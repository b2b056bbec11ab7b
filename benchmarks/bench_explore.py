"""Explorer benchmark (issue 10): ``quadlab.explore_layouts`` on SPEC §7.2 against N calls to ``simulate``.

Usage::

    PYTHONPATH=src python3 benchmarks/bench_explore.py [--runs 7] [--sample 40]

Measures, in one process, on one core (the machine is shared: read the ratio, not the times):

* the first ``explore_layouts`` call (it also enumerates the 35,280 layouts, cached afterwards);
* the median of ``--runs`` further calls (all 35,280 layouts, 18,024 distinct, ranked);
* the median of ``simulate`` on ``--sample`` random layouts of the design, × 35,280 (the
  extrapolated time of ranking by calling ``simulate`` on every layout), and × 18,024 (on every
  distinct one);
* ``quadlab.sweep`` of the page's default sweeps (28 simulate calls).

Prints the figures; never asserts a time.
"""
from __future__ import annotations

import argparse
import os
import random
import statistics
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "src"))

import quadlab  # noqa: E402
from quadlab.engine.explore import layout_set  # noqa: E402
from quadlab.engine.inputs import example_input  # noqa: E402


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--runs", type=int, default=7)
    ap.add_argument("--sample", type=int, default=40)
    args = ap.parse_args()
    if hasattr(os, "sched_setaffinity"):
        os.sched_setaffinity(0, {min(os.sched_getaffinity(0))})  # one core
    doc = example_input(2)
    t = time.perf_counter()
    rows = quadlab.explore_layouts(doc)
    first = time.perf_counter() - t
    times, cpu = [], []
    for _ in range(args.runs):
        t, c = time.perf_counter(), time.process_time()
        quadlab.explore_layouts(doc)
        times.append(time.perf_counter() - t)
        cpu.append(time.process_time() - c)
    explore = statistics.median(times)
    ls = layout_set()
    rng = random.Random(1)
    sim, sim_cpu = [], []
    for i in rng.sample(range(len(ls.dicts)), args.sample):
        d = {**doc, "layout": ls.dicts[i]}
        t, c = time.perf_counter(), time.process_time()
        quadlab.simulate(d)
        sim.append(time.perf_counter() - t)
        sim_cpu.append(time.process_time() - c)
    one = statistics.median(sim)
    from quadlab.service.explorer import SWEEPS

    t = time.perf_counter()
    quadlab.sweep(doc, SWEEPS)
    sweep = time.perf_counter() - t
    n, distinct = sum(r["count"] for r in rows), len(rows)
    print(f"explore_layouts on SPEC §7.2: {n} layouts, {distinct} distinct")
    print(f"  first call (with the enumeration): {first * 1e3:.0f} ms")
    print(f"  median of {args.runs}: {explore * 1e3:.0f} ms wall ({min(times) * 1e3:.0f}–{max(times) * 1e3:.0f}), "
          f"{statistics.median(cpu) * 1e3:.0f} ms CPU")
    print(f"simulate, median of {args.sample} layouts: {one * 1e3:.1f} ms wall, {statistics.median(sim_cpu) * 1e3:.1f} ms CPU")
    print(f"  CPU: explore = {statistics.median(cpu) / statistics.median(sim_cpu):.1f} simulate calls; "
          f"× {len(ls.dicts)} calls: {statistics.median(sim_cpu) * len(ls.dicts) / statistics.median(cpu):.0f}× faster")
    print(f"  × {n} = {one * n:.0f} s ({one * n / 60:.1f} min): explore is {one * n / explore:.0f}× faster")
    print(f"  × {distinct} = {one * distinct:.0f} s: explore is {one * distinct / explore:.0f}× faster")
    print(f"sweep of the explorer page ({sum(len(v) for v in SWEEPS.values())} simulate calls): {sweep * 1e3:.0f} ms")


if __name__ == "__main__":
    main()
