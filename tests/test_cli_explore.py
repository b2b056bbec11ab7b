"""``quadlab explore`` and ``quadlab sweep`` (issue 10): text in zh/en, CSV, errors and exit codes."""
from __future__ import annotations

import csv
import io
import json
from pathlib import Path

import quadlab
from quadlab import cli

EXAMPLES = Path(__file__).resolve().parents[1].parent / "shared" / "spec" / "examples"
SPEC72 = EXAMPLES / "example2_centre_column.input.json"


def run(argv, capsys):
    code = cli.main([str(a) for a in argv])
    out, err = capsys.readouterr()
    return code, out, err


def test_explore_text_top_rows_and_own_rank(capsys):
    code, out, _ = run(["explore", SPEC72, "--top", "3"], capsys)
    assert code == 0
    assert "布局: 35280; 物理上不同（仪器总质量与一阶矩不同）: 18024" in out
    table = out.split("显示前 3 / 18024\n")[1].split("\n\n")[0].splitlines()
    assert len(table) == 4 and table[1].startswith("1 ") and table[3].startswith("3 ")
    assert "本设计的布局: 2:机械臂 5:无线电天线 8:太阳能电池板 — 名次" in out
    code, out, _ = run(["explore", SPEC72, "--top", "2", "--lang", "en"], capsys)
    assert code == 0 and "this design's layout: 2:robotic arm 5:radio antenna 8:solar panel — rank" in out
    assert "0.82270" in out  # SPEC §7.2 prints s̄ = 0.82270


def test_explore_csv_lists_every_layout_and_row_one_is_simulate(capsys):
    code, out, _ = run(["explore", SPEC72, "--csv"], capsys)
    assert code == 0
    rows = list(csv.DictReader(io.StringIO(out)))
    assert len(rows) == 18024
    assert sum(int(r["count"]) for r in rows) == 35280
    assert sum(len(r["layouts"].split(";")) for r in rows) == 35280
    first = rows[0]
    layout = dict(item.split("=") for item in first["layout"].split())
    doc = json.loads(SPEC72.read_text())
    s_bar = quadlab.simulate({**doc, "layout": layout})["summary"]["s_bar"]
    assert abs(float(first["s_bar"]) - s_bar) <= 1e-12
    fell = next(r for r in rows if r["status"] == "fell")
    assert fell["s_bar"] == "" and fell["exit_reason"] in ("zmp_outside", "lift_off")


def test_explore_invalid_input_and_bad_options(tmp_path, capsys):
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps({**json.loads(SPEC72.read_text()), "slope_deg": 45}))
    code, out, err = run(["explore", bad], capsys)
    assert code == 2 and out == ""
    assert err.startswith("E_RANGE slope_deg:") and "0 – 30" in err
    code, _, err = run(["explore", SPEC72, "--top", "0"], capsys)
    assert code == 2 and "--top must be at least 1, got 0" in err
    code, _, err = run(["explore", tmp_path / "missing.json"], capsys)
    assert code == 2 and "cannot read" in err


def test_sweep_text_json_and_errors(capsys):
    code, out, _ = run(["sweep", SPEC72, "--over", "slope_deg=0,10", "--over", "gait.T_su_s=1", "--lang", "en"], capsys)
    assert code == 0
    assert "slope_deg" in out and "gait.T_su_s" in out
    assert "  10     0.82270" in out  # the base design, SPEC §7.2
    assert "fell at t = 0.06 s SU1 (ZMP outside the support polygon)" in out
    code, out, _ = run(["sweep", SPEC72, "--over", "gravity.g_mps2=1.62", "--json"], capsys)
    point = json.loads(out)["gravity.g_mps2"][0]
    assert code == 0 and point["value"] == 1.62 and point["status"] == "completed"
    assert abs(point["s_bar"] - 0.82270) < 5e-6
    code, _, err = run(["sweep", SPEC72, "--over", "layout=1"], capsys)
    assert code == 2 and "cannot sweep input 'layout'" in err
    code, _, err = run(["sweep", SPEC72, "--over", "slope_deg=a,b"], capsys)
    assert code == 2 and "--over wants KEY=V1,V2,…" in err
