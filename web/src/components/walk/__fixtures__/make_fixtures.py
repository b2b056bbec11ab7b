"""Regenerate the walk-panel fixtures from the engine (run from the repository root):

    PYTHONPATH=src python3 web/src/components/walk/__fixtures__/make_fixtures.py

Each fixture is `quadlab.simulate` of a SPEC §7 example input with `timeseries_stride` 10, written
by `quadlab.dumps`; `extensions.timeseries` is dropped and floats are rounded to 6 significant
digits to keep the files small (the walk panel reads neither).
"""
import json
import pathlib
import sys

import quadlab

HERE = pathlib.Path(__file__).resolve().parent
EXAMPLES = pathlib.Path(__file__).resolve().parents[5].parent / "shared" / "spec" / "examples" if len(sys.argv) < 2 else pathlib.Path(sys.argv[1])
CASES = {
    "example2": "example2_centre_column",
    "example1_falls": "example1_layout1_falls",
    "unreachable": "edge_unreachable_plan",
}


def _round(x):
    if isinstance(x, float):
        return float(f"{x:.6g}")
    if isinstance(x, list):
        return [_round(v) for v in x]
    if isinstance(x, dict):
        return {k: _round(v) for k, v in x.items()}
    return x


for name, stem in CASES.items():
    doc = json.loads((EXAMPLES / f"{stem}.input.json").read_text())
    doc["timeseries_stride"] = 10
    result = json.loads(quadlab.dumps(quadlab.simulate(doc)))
    result.setdefault("extensions", {})["timeseries"] = {}
    out = HERE / f"{name}.json"
    out.write_text(json.dumps(_round(result), separators=(",", ":"), ensure_ascii=False))
    print(out.name, result["status"], len(result["timeseries"]["t_s"]), out.stat().st_size, "bytes")
