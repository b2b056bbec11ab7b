"""Cross-check of ``quadlab.simulate`` against the plain per-sample pipeline of ``benchmarks/``.

1. The plain pipeline (math + lists, written from SPEC.md only) reproduces every value of
   ``../shared/spec/examples/*.expected.json`` to 1e-9 relative and the values SPEC §7 prints
   (to the printed digits): this validates it as an independent reference.
2. ``quadlab.simulate``'s time series and summary equal the plain pipeline's at every sample, to
   1e-9 relative + 1e-9 absolute, for the five example inputs and the triangle / ellipse variants
   of example 2 (SPEC §7.2).
"""
from __future__ import annotations

import copy
import json
import math
import sys
from decimal import Decimal
from functools import lru_cache
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "benchmarks"))
import plain_pipeline  # noqa: E402
import quadlab  # noqa: E402
from spec_examples import EXAMPLES  # noqa: E402

NAMES = ["example1_layout1_falls", "example2_centre_column", "example3_level_earth_ellipse",
         "edge_unstable_initial_pose", "edge_unreachable_plan"]
REL = 1e-9


def load_input(name: str) -> dict:
    return json.loads((EXAMPLES / f"{name}.input.json").read_text())


@lru_cache(maxsize=None)
def plain(name: str, variant: str = "") -> dict:
    doc = load_input(name)
    if variant:
        doc["swing_trajectory"] = variant
    return plain_pipeline.run(doc)


def compare_tree(got, want, path: str, bad: list, rel: float = REL, abs_: float | None = None) -> None:
    """Collect every leaf of ``want`` that ``got`` misses by more than rel (abs where want is 0)."""
    if isinstance(want, dict):
        for k, v in want.items():
            if not isinstance(got, dict) or k not in got:
                bad.append((f"{path}.{k}", "missing"))
            else:
                compare_tree(got[k], v, f"{path}.{k}", bad, rel, abs_)
    elif isinstance(want, (list, tuple)):
        got = list(got) if isinstance(got, (list, tuple, np.ndarray)) else got
        if not isinstance(got, list) or len(got) != len(want):
            bad.append((path, got, want))
            return
        for i, (a, b) in enumerate(zip(got, want)):
            compare_tree(a, b, f"{path}[{i}]", bad, rel, abs_)
    elif isinstance(want, float):
        tol = rel * abs(want) if want != 0.0 else (abs_ if abs_ is not None else rel)
        if abs_ is not None:
            tol = rel * abs(want) + abs_
        if got is None or isinstance(got, (str, bool)) or not abs(float(got) - want) <= tol:
            bad.append((path, got, want))
    else:
        if got != want:
            bad.append((path, got, want))


# --------------------------------------------------------------------------- 1. plain vs spec
@pytest.mark.parametrize("name", NAMES)
def test_plain_reproduces_expected_json(name):
    want = json.loads((EXAMPLES / f"{name}.expected.json").read_text())
    res = plain(name)
    assert res["status"] == want["status"]
    got = dict(res["summary"])
    got["score"] = {"stability_points": res["summary"]["stability_points"], "s_ref": 1.0}
    summary = dict(want["summary"])
    summary["score"] = {k: summary["score"][k] for k in ("stability_points", "s_ref")}
    bad: list = []
    # zero reference values (e.g. y = 0) are compared with an absolute 1e-9 mm
    compare_tree(got, summary, "summary", bad)
    assert not bad, bad[:10]


def printed(value: float, text: str) -> bool:
    """True iff ``value`` rounds to the printed decimal ``text`` (half a unit of its last digit)."""
    d = Decimal(text)
    tol = Decimal(5) * Decimal(10) ** (d.as_tuple().exponent - 1)
    return abs(Decimal(repr(float(value))) - d) <= tol * Decimal("1.000001")


# SPEC §7.2 time-series table: sample index -> {(key, *index): printed text}
SPEC_7_2_SAMPLES = {
    250: {("body_center_mm", 0): "-57.491", ("body_center_mm", 2): "544.76",
          ("foot_mm", 1, 0): "-415.31", ("foot_mm", 1, 2): "-73.230",
          ("alpha_deg", 0): "51.067", ("beta_deg", 0): "-93.967",
          ("alpha_deg", 1): "51.067", ("beta_deg", 1): "-93.967",
          ("knee_mm", 0, 0): "136.03", ("knee_mm", 0, 2): "336.40",
          ("com_mm", 0): "-50.544", ("com_mm", 2): "479.07",
          ("com_acc_mm_s2", 0): "19.029", ("com_acc_mm_s2", 2): "-4.0942",
          ("zmp_mm", 0): "-56.185", ("margin_mm",): "300.00",
          ("contact_force_B_N", 0, 2): "24.196", ("contact_force_B_N", 1, 2): "34.491",
          ("contact_force_B_N", 2, 2): "24.196", ("contact_force_B_N", 3, 2): "34.491",
          ("contact_force_B_N", 0, 0): "-1.8148",
          ("joint_torque_Nm", 0, 0): "-1.0853", ("joint_torque_Nm", 0, 1): "-7.6456",
          ("joint_torque_Nm", 1, 0): "-1.5471", ("joint_torque_Nm", 1, 1): "-10.899"},
    1500: {("body_center_mm", 0): "295.33", ("body_center_mm", 2): "437.94",
           ("foot_mm", 1, 0): "-433.54", ("foot_mm", 1, 2): "30.175",
           ("alpha_deg", 0): "95.760", ("beta_deg", 0): "-101.15",
           ("alpha_deg", 1): "112.40", ("beta_deg", 1): "-114.14",
           ("knee_mm", 0, 0): "359.53", ("knee_mm", 0, 2): "487.99",
           ("com_mm", 0): "262.79", ("com_mm", 2): "416.81",
           ("com_acc_mm_s2", 0): "0.042013", ("com_acc_mm_s2", 2): "0.00072",
           ("zmp_mm", 0): "262.78", ("margin_mm",): "131.70",
           ("contact_force_B_N", 0, 2): "58.687", ("contact_force_B_N", 1, 2): "0",
           ("contact_force_B_N", 2, 2): "30.658", ("contact_force_B_N", 3, 2): "28.029",
           ("contact_force_B_N", 0, 0): "-4.4018",
           ("joint_torque_Nm", 0, 0): "17.603", ("joint_torque_Nm", 0, 1): "-4.7605",
           ("joint_torque_Nm", 1, 0): "1.9455", ("joint_torque_Nm", 1, 1): "-0.025444",
           ("joint_torque_Nm", 2, 0): "9.1959", ("joint_torque_Nm", 2, 1): "-2.4869",
           ("joint_torque_Nm", 3, 0): "8.4074", ("joint_torque_Nm", 3, 1): "-2.2736"},
    1625: {("foot_mm", 1, 0): "-228.19", ("foot_mm", 1, 2): "66.383",
           ("alpha_deg", 1): "100.13", ("beta_deg", 1): "-135.65",
           ("com_mm", 0): "265.89", ("com_mm", 2): "414.88",
           ("com_acc_mm_s2", 0): "5.5362", ("com_acc_mm_s2", 2): "-15.018",
           ("zmp_mm", 0): "264.46", ("margin_mm",): "132.64",
           ("contact_force_B_N", 2, 2): "31.063", ("contact_force_B_N", 3, 2): "27.624",
           ("joint_torque_Nm", 1, 0): "1.3157", ("joint_torque_Nm", 1, 1): "-0.43473",
           ("joint_torque_Nm", 2, 0): "9.3174", ("joint_torque_Nm", 2, 1): "-2.5197",
           ("joint_torque_Nm", 3, 0): "8.2858", ("joint_torque_Nm", 3, 1): "-2.2408"},
}


def _at(series, j, key):
    v = series[key[0]][j]
    for i in key[1:]:
        v = v[i]
    return v


@pytest.mark.parametrize("j", sorted(SPEC_7_2_SAMPLES))
def test_plain_reproduces_spec_7_2_time_series(j):
    series = plain("example2_centre_column")["series"]
    bad = [(k, _at(series, j, k), txt) for k, txt in SPEC_7_2_SAMPLES[j].items()
           if not printed(_at(series, j, k), txt)]
    assert not bad, bad


def test_plain_reproduces_spec_7_2_margin_table_and_variants():
    st = plain("example2_centre_column")["summary"]["stages"]
    table = [("274.88", "206.13", "133.60", "131.00", "1.9638"),
             ("169.44", "140.67", "78.370", "74.691", "1.5989"),
             ("156.86", "119.45", "79.132", "70.981", "1.5856"),
             ("157.40", "132.03", "133.65", "127.63", "1.4333")]
    for s, (m_su, n_su, m_sw, n_sw, ratio) in zip(st, table):
        assert printed(s["mean_margin_support_mm"], m_su)
        assert printed(s["min_margin_support_mm"], n_su)
        assert printed(s["mean_margin_swing_mm"], m_sw)
        assert printed(s["min_margin_swing_mm"], n_sw)
        assert printed((s["mean_margin_support_mm"] + s["mean_margin_swing_mm"])
                       / s["incircle_radius_mm"], ratio)
    assert printed(plain("example2_centre_column", "triangle")["summary"]["s_bar"], "0.82272")
    assert printed(plain("example2_centre_column", "ellipse")["summary"]["s_bar"], "0.82249")


def test_plain_reproduces_spec_7_2_dt_dependence():
    for dt, txt in ((0.02, "0.82266"), (0.005, "0.82272")):
        doc = load_input("example2_centre_column")
        doc["dt_s"] = dt
        assert printed(plain_pipeline.run(doc, want_series=False)["summary"]["s_bar"], txt)


def test_plain_reproduces_spec_7_1_exit_forces_and_7_3_samples():
    s1 = plain("example1_layout1_falls")["series"]
    assert s1["sample_index"][-1] == 3001
    fz = [f[2] for f in s1["contact_force_B_N"][-1]]
    assert printed(fz[0], "-3.2277") and printed(fz[1], "61.915") and printed(fz[2], "71.647")
    assert fz[3] == 0.0  # leg 4 swings
    assert printed(s1["zmp_mm"][-1][0], "248.32") and printed(s1["zmp_mm"][-1][1], "-29.831")
    # peaks without the exit sample (SPEC §7.1): leg-2 knee 14.265, leg-3 hip 18.891
    tq = np.abs(np.asarray(s1["joint_torque_Nm"][:-1]))
    assert printed(tq[:, 1, 1].max(), "14.265") and printed(tq[:, 2, 0].max(), "18.891")
    s3 = plain("example3_level_earth_ellipse")["series"]
    j = 250
    assert printed(s3["com_acc_mm_s2"][j][0], "18.216") and printed(s3["com_acc_mm_s2"][j][2], "-9.4258")
    assert printed(s3["zmp_mm"][j][0], "3.2621") and printed(s3["margin_mm"][j], "342.25")
    assert [printed(s3["contact_force_B_N"][j][i][2], t)
            for i, t in enumerate(("135.17", "153.57", "141.70", "160.11"))] == [True] * 4
    assert printed(s3["joint_torque_Nm"][j][0][0], "-7.0170")
    assert printed(s3["joint_torque_Nm"][j][0][1], "-40.888")
    j = 1500
    assert printed(s3["foot_mm"][j][1][0], "-272.19") and printed(s3["foot_mm"][j][1][2], "100.00")
    assert printed(s3["alpha_deg"][j][1], "102.06") and printed(s3["beta_deg"][j][1], "-138.18")
    assert printed(s3["margin_mm"][j], "156.73")
    assert printed(s3["joint_torque_Nm"][j][1][0], "1.7778")
    assert printed(s3["joint_torque_Nm"][j][1][1], "-0.56136")
    assert printed(s3["joint_torque_Nm"][j][0][0], "76.216")
    assert printed(s3["joint_torque_Nm"][j][0][1], "-25.283")


def test_plain_unreachable_edge_case_keeps_only_earlier_samples():
    res = plain("edge_unreachable_plan")
    assert res["status"] == "unreachable"
    assert res["series"]["sample_index"] == list(range(867))
    assert res["series"]["zmp_mm"] == []


# --------------------------------------------------------------------------- 2. simulate vs plain
CASES = [(n, "") for n in NAMES] + [("example2_centre_column", "triangle"),
                                    ("example2_centre_column", "ellipse")]
KINEMATIC = ["body_center_mm", "hip_mm", "knee_mm", "foot_mm", "alpha_deg", "beta_deg", "com_mm"]
EVALUATED = ["com_acc_mm_s2", "zmp_mm", "margin_mm", "contact_force_B_N", "contact_force_F_N",
             "joint_torque_Nm"]


@lru_cache(maxsize=None)
def simulated(name: str, variant: str) -> dict:
    doc = load_input(name)
    if variant:
        doc["swing_trajectory"] = variant
    return quadlab.simulate(copy.deepcopy(doc))


def roundoff_atol(key: str, ref: dict, dt: float, g: float) -> float:
    """Absolute tolerance of a key: 1e-9, plus the round-off floor of the central difference.

    Two independent implementations evaluate p_c [mm] with a few ulps of different round-off;
    the normative second difference (SPEC §4.14) divides that by dt², so the CoM acceleration
    can only agree to ~ulp(|p_c|)·4/dt² (1e-8 mm/s² at dt = 0.01 s), and the ZMP and margin to
    that times z_c/g. The floor below is 128 ulps — still below 1e-6 mm for the ZMP.
    """
    p_max = float(np.max(np.abs(np.asarray(ref["series"]["com_mm"], dtype=float)))) if ref["series"]["com_mm"] else 1.0
    acc = 128 * np.finfo(float).eps * p_max / dt ** 2
    if key == "com_acc_mm_s2":
        return 1e-9 + acc
    if key in ("zmp_mm", "margin_mm"):
        return 1e-9 + acc * p_max / (g * 1e3)
    return 1e-9


def assert_series_close(got, want, key: str, atol: float = 1e-9) -> None:
    a = np.asarray(got, dtype=float)
    b = np.asarray(want, dtype=float)
    assert a.shape == b.shape, f"{key}: shape {a.shape} != {b.shape}"
    err = np.abs(a - b) - (REL * np.abs(b) + atol)
    if np.any(err > 0):
        idx = np.unravel_index(int(np.argmax(err)), err.shape)
        pytest.fail(f"{key}: at {idx} got {a[idx]!r}, plain {b[idx]!r}")


@pytest.mark.parametrize("name,variant", CASES)
def test_simulate_time_series_equals_plain(name, variant):
    doc = simulated(name, variant)
    ref = plain(name, variant)
    assert doc["status"] == ref["status"]
    ts = doc["timeseries"]
    rs = ref["series"]
    np.testing.assert_array_equal(np.asarray(ts["sample_index"]), np.asarray(rs["sample_index"]))
    np.testing.assert_array_equal(np.asarray(ts["stage"]), np.asarray(rs["stage"]))
    assert list(map(str, ts["phase"])) == rs["phase"]
    assert_series_close(ts["t_s"], rs["t_s"], "t_s")
    for key in KINEMATIC:
        assert_series_close(ts[key], rs[key], key)
    if ref["status"] == "unreachable":
        for key in EVALUATED:
            assert key not in ts or len(ts[key]) == 0, key
    else:
        dt = float(doc["input"]["dt_s"])
        g = float(doc["summary"]["gravity_mps2"])
        for key in EVALUATED:
            assert_series_close(ts[key], rs[key], key, roundoff_atol(key, ref, dt, g))


@pytest.mark.parametrize("name,variant", CASES)
def test_simulate_summary_equals_plain(name, variant):
    doc = simulated(name, variant)
    ref = plain(name, variant)["summary"]
    want = {k: v for k, v in ref.items() if k != "stability_points"}
    bad: list = []
    compare_tree(doc["summary"], want, "summary", bad, abs_=1e-9)
    assert not bad, bad[:10]
    assert math.isclose(doc["summary"]["score"]["stability_points"], ref["stability_points"],
                        rel_tol=REL, abs_tol=1e-12)


def test_simulate_coarse_dt_and_stride_equal_plain():
    """A coarse grid (dt = 0.1 s) with timeseries_stride 7: the kept samples equal plain's."""
    doc = load_input("example2_centre_column")
    doc.update({"dt_s": 0.1, "timeseries_stride": 7})
    out = quadlab.simulate(copy.deepcopy(doc))
    ref = plain_pipeline.run({k: v for k, v in doc.items() if k != "timeseries_stride"})
    n = len(ref["series"]["sample_index"])
    keep = sorted(set(range(0, n, 7)) | {n - 1})
    ts = out["timeseries"]
    np.testing.assert_array_equal(np.asarray(ts["sample_index"]), np.asarray(keep))
    for key in KINEMATIC + EVALUATED:
        assert_series_close(ts[key], [ref["series"][key][j] for j in keep], key,
                            roundoff_atol(key, ref, 0.1, 1.62))
    assert math.isclose(out["summary"]["s_bar"], ref["summary"]["s_bar"], rel_tol=REL)
