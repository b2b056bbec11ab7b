"""SPEC §7 and §8.12: the worked examples, vector by vector, and the values printed in §7.

`examples/*.expected.json` come from an independent reference implementation; they must agree
to 1e-9 relative (absolute where the reference is 0). The printed §7 values are checked to half a
unit of their last printed digit.
"""
from decimal import Decimal

import numpy as np
import pytest

import quadlab
from spec_examples import EXAMPLE_NAMES, example_input, load_example


@pytest.fixture(scope="module")
def results():
    cache = {}

    def get(name: str, **changes):
        key = (name, tuple(sorted(changes.items())))
        if key not in cache:
            cache[key] = quadlab.simulate(example_input(name, **changes))
        return cache[key]
    return get


def assert_matches(actual, expected, path="", rel=1e-9):
    if isinstance(expected, dict):
        for key, value in expected.items():
            assert key in actual, f"{path}.{key} missing"
            assert_matches(actual[key], value, f"{path}.{key}", rel)
    elif isinstance(expected, list):
        assert len(actual) == len(expected), path
        for i, (a, e) in enumerate(zip(actual, expected)):
            assert_matches(a, e, f"{path}[{i}]", rel)
    elif isinstance(expected, bool) or expected is None or isinstance(expected, str):
        assert actual == expected, f"{path}: {actual!r} != {expected!r}"
    else:
        tol = rel * abs(expected) if expected != 0 else 1e-9
        assert abs(actual - expected) <= tol, f"{path}: {actual!r} != {expected!r}"


@pytest.mark.parametrize("name", EXAMPLE_NAMES)
def test_example_vector(name, results):
    """§8.12: every value of `examples/` to 1e-9 relative."""
    assert_matches(results(name), load_example(name)[1], name)


def printed(actual, text: str):
    """`actual` rounds to the printed `text` (half a unit of the last printed digit)."""
    value = Decimal(text.replace("−", "-"))
    half = Decimal(1).scaleb(value.as_tuple().exponent) / 2
    assert abs(Decimal(repr(float(actual))) - value) <= half * Decimal("1.000001"), f"{actual} vs {text}"


def printed_vec(actual, texts: str):
    parts = texts.split(",")
    assert len(parts) == len(actual)
    for a, t in zip(actual, parts):
        printed(a, t.strip())


def at(doc, t):
    """Row of the time series at time t [s]."""
    return int(np.argmin(np.abs(doc["timeseries"]["t_s"] - t)))


def test_example1_printed(results):
    """§7.1: initial pose, stage 1 details, first exit, forces at the exit, peaks."""
    doc = results("example1_layout1_falls")
    s, ts = doc["summary"], doc["timeseries"]
    printed(s["masses_kg"]["total"] * s["gravity_mps2"], "130.33")
    printed(s["friction_ratio_k_f"], "-0.075004")
    init = s["initial"]
    printed_vec(init["hip_mm"][0], "344.93, 300, 635.23")
    printed_vec(init["hip_mm"][1], "-541.39, 300, 478.95")
    printed_vec(init["knee_mm"][0], "126.97, 300, 323.96")
    printed_vec(init["knee_mm"][1], "-759.35, 300, 167.67")
    printed_vec(init["com_mm"], "-170.44, -29.831, 479.52")
    printed(ts["margin_mm"][0], "244.85")
    st1 = s["stages"][0]
    printed_vec(st1["body_target_segment_mm"], "27.855, 471.02")
    printed(st1["body_target_unclipped_x_mm"], "295.33")
    printed(st1["body_target_objective_mm"], "196.55")
    printed_vec(st1["swing_hip_foot_F_mm"], "-338.60, 0, -380.00")
    printed(st1["incircle_radius_mm"], "208.01")
    printed(st1["mean_margin_support_mm"], "265.16")
    printed(st1["mean_margin_swing_mm"], "112.59")
    printed(s["stages"][1]["mean_margin_support_mm"], "249.01")
    assert s["stages"][1]["mean_margin_swing_mm"] is None  # the BR swing was not completed
    assert s["stages"][1]["zmp_inside_swing"] is False and s["stages"][1]["zmp_inside_support"] is True
    assert s["stages"][2]["zmp_inside_support"] is None and s["stages"][2]["peak_abs_joint_torque_Nm"] is None
    fe = s["first_exit"]
    assert (fe["sample_index"], fe["stage"], fe["phase"], fe["phase_label"], fe["reason"]) == \
        (3001, 2, "swing", "BR", "zmp_outside")
    printed(fe["margin_mm"], "-6.6899")
    printed_vec(fe["zmp_mm"], "248.32, -29.831, 0")
    assert len(ts["t_s"]) == 3002 and ts["t_s"][-1] == pytest.approx(30.01)
    printed_vec(ts["contact_force_B_N"][-1][[0, 1, 2], 2], "-3.2277, 61.915, 71.647")
    assert list(ts["contact_force_B_N"][-1][3]) == [0, 0, 0]
    peaks = s["peak_abs_joint_torque_Nm"]
    for leg, text in enumerate(["17.603, 6.7091", "5.4874, 23.521", "26.020, 8.3919", "12.876, 16.377"]):
        printed_vec(peaks[leg], text)
    before_exit = np.abs(ts["joint_torque_Nm"][:-1]).max(axis=0)
    printed(before_exit[1, 1], "14.265")
    printed(before_exit[2, 0], "18.891")
    com = ts["com_mm"][-1] - ts["body_center_mm"][-1]  # "29.8 mm right of and 109 mm behind O"
    assert com[1] == pytest.approx(-29.8, abs=0.05) and com[0] == pytest.approx(-109, abs=0.5)
    assert doc["status"] == "fell" and s["s_bar"] is None and s["score"]["stability_points"] == 0


def test_example2_plan_and_margins_printed(results):
    """§7.2 plan and margin tables."""
    s = results("example2_centre_column")["summary"]
    plan = [("295.33, 0, 437.94", "27.855, 471.02", "-338.60", "1042.6", "417.04", "-4.6082, 300, -0.81256", "208.01"),
            ("357.71, 0, 448.94", "233.20, 471.02", "-401.95", "1105.9", "442.38", "20.347, -300, 3.5877", "154.99"),
            ("115.96, 0, 406.31", "7.8692, 233.20", "-156.47", "860.46", "344.18", "809.97, 300, 142.82", "148.83"),
            ("176.15, 0, 416.92", "7.8692, 415.16", "-217.58", "921.57", "368.63", "834.05, -300, 147.06", "203.07")]
    margins = [("274.88", "206.13", "133.60", "131.00", "1.9638"), ("169.44", "140.67", "78.370", "74.691", "1.5989"),
               ("156.86", "119.45", "79.132", "70.981", "1.5856"), ("157.40", "132.03", "133.65", "127.63", "1.4333")]
    for st, (O_D, seg, xqp, smax, sx, land, r), (msu, minsu, msw, minsw, ratio) in zip(s["stages"], plan, margins):
        printed_vec(st["body_target_mm"], O_D)
        printed_vec(st["body_target_segment_mm"], seg)
        printed(st["swing_hip_foot_F_mm"][0], xqp)
        printed(st["swing_hip_foot_F_mm"][2], "-380.00")
        printed(st["s_max_mm"], smax)
        printed(st["step_length_mm"], sx)
        printed_vec(st["swing_foot_end_mm"], land)
        printed(st["incircle_radius_mm"], r)
        assert st["body_target_segment_mm"][0] < st["body_target_unclipped_x_mm"] < st["body_target_segment_mm"][1]
        printed(st["mean_margin_support_mm"], msu)
        printed(st["min_margin_support_mm"], minsu)
        printed(st["mean_margin_swing_mm"], msw)
        printed(st["min_margin_swing_mm"], minsw)
        printed((st["mean_margin_support_mm"] + st["mean_margin_swing_mm"]) / st["incircle_radius_mm"], ratio)
        assert st["zmp_inside_support"] is True and st["zmp_inside_swing"] is True
    printed(s["masses_kg"]["total"] * s["gravity_mps2"], "117.37")
    printed_vec(s["initial"]["com_mm"], "-84.631, 0, 487.49")
    printed(s["s_bar"], "0.82270")
    printed(s["score"]["stability_points"], "32.908")
    assert s["score"]["stability_points_rounded"] == 32.9
    for leg, text in enumerate(["17.603, 11.412", "17.484, 24.714", "21.313, 8.7651", "15.389, 24.710"]):
        printed_vec(s["peak_abs_joint_torque_Nm"][leg], text)


def test_example2_time_series_printed(results):
    """§7.2 time-series samples at t = 2.50 (SU1), 15.00 (end of lift), 16.25 (mid-forward)."""
    doc = results("example2_centre_column")
    ts = doc["timeseries"]
    rows = {
        2.50: dict(O="-57.491, 0, 544.76", P2="-415.31, 300, -73.230", ab1="51.067, -93.967", ab2="51.067, -93.967",
                   K1="136.03, 300, 336.40", pc="-50.544, 0, 479.07", acc="19.029, 0, -4.0942", zmp="-56.185, 0, 0",
                   sigma="300.00", fz="24.196, 34.491, 24.196, 34.491", fx1="-1.8148",
                   tau=["-1.0853, -7.6456", "-1.5471, -10.899", "-1.0853, -7.6456", "-1.5471, -10.899"]),
        15.00: dict(O="295.33, 0, 437.94", P2="-433.54, 300, 30.175", ab1="95.760, -101.15", ab2="112.40, -114.14",
                    K1="359.53, 300, 487.99", pc="262.79, 0, 416.81", acc="0.042013, 0, 0.00072", zmp="262.78, 0, 0",
                    sigma="131.70", fz="58.687, 0, 30.658, 28.029", fx1="-4.4018",
                    tau=["17.603, -4.7605", "1.9455, -0.025444", "9.1959, -2.4869", "8.4074, -2.2736"]),
        16.25: dict(O="295.33, 0, 437.94", P2="-228.19, 300, 66.383", ab1="95.760, -101.15", ab2="100.13, -135.65",
                    K1="359.53, 300, 487.99", pc="265.89, 0, 414.88", acc="5.5362, 0, -15.018", zmp="264.46, 0, 0",
                    sigma="132.64", fz="58.687, 0, 31.063, 27.624", fx1="-4.4018",
                    tau=["17.603, -4.7605", "1.3157, -0.43473", "9.3174, -2.5197", "8.2858, -2.2408"]),
    }
    for t, r in rows.items():
        j = at(doc, t)
        printed_vec(ts["body_center_mm"][j], r["O"])
        printed(ts["pitch_deg"][j], "10.000")
        printed_vec(ts["foot_mm"][j][1], r["P2"])
        printed_vec([ts["alpha_deg"][j][0], ts["beta_deg"][j][0]], r["ab1"])
        printed_vec([ts["alpha_deg"][j][1], ts["beta_deg"][j][1]], r["ab2"])
        printed_vec(ts["knee_mm"][j][0], r["K1"])
        printed_vec(ts["com_mm"][j], r["pc"])
        acc = ts["com_acc_mm_s2"][j]
        printed(acc[0], r["acc"].split(",")[0])
        printed(acc[2], r["acc"].split(",")[2].strip())
        printed_vec(ts["zmp_mm"][j], r["zmp"])
        printed(ts["margin_mm"][j], r["sigma"])
        printed_vec(ts["contact_force_B_N"][j][:, 2], r["fz"])
        printed(ts["contact_force_B_N"][j][0, 0], r["fx1"])
        for leg, text in enumerate(r["tau"]):
            printed_vec(ts["joint_torque_Nm"][j][leg], text)


@pytest.mark.parametrize("changes,s_bar", [
    ({"swing_trajectory": "triangle"}, "0.82272"),
    ({"swing_trajectory": "ellipse"}, "0.82249"),
    ({"dt_s": 0.02}, "0.82266"),
    ({"dt_s": 0.005}, "0.82272"),
])
def test_example2_variants(results, changes, s_bar):
    """§7.2: only the swing-leg motion or Δt differ; s̄ moves in the fifth digit."""
    doc = results("example2_centre_column", **changes)
    printed(doc["summary"]["s_bar"], s_bar)
    assert doc["summary"]["score"]["dt_s"] == changes.get("dt_s", 0.01)


def test_example3_printed(results):
    """§7.3: level ground, Earth gravity, ellipse, hollow round legs."""
    doc = results("example3_level_earth_ellipse")
    s, ts = doc["summary"], doc["timeseries"]
    printed(s["masses_kg"]["total"] * s["gravity_mps2"], "590.55")
    printed(s["friction_ratio_k_f"], "0.1")
    printed_vec(s["initial"]["knee_mm"][0], "252.51, 350, 282.84")
    printed_vec(s["initial"]["com_mm"], "-29.097, -7.7494, 514.19")
    table = [("334.32, 0, 350.00", "35.355, 535.36", "962.29", "384.91", "-79.730, 350, 0", "239.67", "312.83", "156.80"),
             ("391.71, 0, 350.00", "227.81, 535.36", "1019.7", "407.87", "-56.771, -350, 0", "191.62", "208.41", "91.167"),
             ("70.753, 0, 350.00", "-68.250, 227.81", "698.72", "279.49", "814.84, 350, 0", "186.34", "192.27", "114.61"),
             ("120.49, 0, 350.00", "-68.250, 379.04", "748.46", "299.38", "834.74, -350, 0", "230.83", "139.87", "164.83")]
    for st, (O_D, seg, smax, sx, land, r, msu, msw) in zip(s["stages"], table):
        printed_vec(st["body_target_mm"], O_D)
        printed_vec(st["body_target_segment_mm"], seg)
        printed(st["s_max_mm"], smax)
        printed(st["step_length_mm"], sx)
        printed_vec(st["swing_foot_end_mm"], land)
        printed(st["incircle_radius_mm"], r)
        printed(st["mean_margin_support_mm"], msu)
        printed(st["mean_margin_swing_mm"], msw)
    printed(s["s_bar"], "0.81122")
    printed(s["score"]["stability_points"], "32.449")
    j = at(doc, 2.5)
    printed_vec(ts["body_center_mm"][j], "34.607, 0, 511.66")
    for leg in range(4):
        printed(ts["alpha_deg"][j][leg], "51.142")
        printed(ts["beta_deg"][j][leg], "-94.240")
    printed_vec(ts["com_mm"][j], "4.1856, -7.7494, 496.68")
    printed_vec(ts["com_acc_mm_s2"][j], "18.216, 0, -9.4258")
    printed_vec(ts["zmp_mm"][j], "3.2621, -7.7494, 0")
    printed(ts["margin_mm"][j], "342.25")
    printed_vec(ts["contact_force_B_N"][j][:, 2], "135.17, 153.57, 141.70, 160.11")
    np.testing.assert_allclose(ts["contact_force_B_N"][j][:, 0], 0.1 * ts["contact_force_B_N"][j][:, 2])
    printed_vec(ts["joint_torque_Nm"][j][0], "-7.0170, -40.888")
    j = at(doc, 15.0)
    printed_vec(ts["foot_mm"][j][1], "-272.19, 350, 100.00")
    printed(ts["foot_mm"][j][1][0] - s["stages"][0]["swing_foot_start_mm"][0], "192.46")
    printed(ts["alpha_deg"][j][1], "102.06")
    printed(ts["beta_deg"][j][1], "-138.18")
    printed_vec(ts["com_mm"][j], "297.59, -7.7494, 346.36")
    printed_vec(ts["com_acc_mm_s2"][j], "0.032875, 0, -1.0313")
    printed(ts["margin_mm"][j], "156.73")
    printed_vec(ts["contact_force_B_N"][j][[0, 2, 3], 2], "288.74, 161.40, 140.41")
    printed_vec(ts["joint_torque_Nm"][j][1], "1.7778, -0.56136")
    printed_vec(ts["joint_torque_Nm"][j][0], "76.216, -25.283")


def test_edge_cases_printed(results):
    """§7.4: unstable initial pose and the unreachable plan."""
    doc = results("edge_unstable_initial_pose")
    s = doc["summary"]
    assert doc["status"] == "fell" and s["first_exit"]["sample_index"] == 0
    assert s["first_exit"]["phase"] == "initial" and s["first_exit"]["phase_label"] == "INIT"
    printed(s["first_exit"]["margin_mm"], "-81.429")
    printed_vec(s["initial"]["body_center_mm"], "-282.84, 0, 489.90")
    printed_vec(s["initial"]["com_mm"], "-243.25, 0, 426.04")
    printed(s["initial"]["foot_mm"][1][0], "-161.83")
    assert len(doc["timeseries"]["t_s"]) == 1
    assert all(st["peak_abs_joint_torque_Nm"] is None for st in s["stages"])
    assert s["peak_abs_joint_torque_Nm"] is not None  # j = 0 was evaluated

    doc = results("edge_unreachable_plan")
    s = doc["summary"]
    printed_vec(s["stages"][0]["body_target_mm"], "393.29, 0, 596.57")
    u = s["unreachable"]
    assert (doc["status"], u["sample_index"], u["leg"], u["reason"], u["phase_label"]) == \
        ("unreachable", 867, 1, "too_far", "SU1")
    printed(u["t_s"], "8.67")
    printed(u["hip_foot_distance_mm"], "680.05")
    assert s["fell"] is False and s["first_exit"] is None and s["s_bar"] is None
    assert s["peak_abs_joint_torque_Nm"] is None
    assert all(st[k] is None for st in s["stages"] for k in ("mean_margin_support_mm", "zmp_inside_swing"))
    ts = doc["timeseries"]
    assert len(ts["t_s"]) == 867 and "com_acc_mm_s2" not in ts and "zmp_mm" not in ts
    assert doc["extensions"]["timeseries"] == {}


def test_feet_crossed_example():
    """§3.5: §7.2's inputs with l = w = 600, L1 = 420, L2 = 480, k_S = 0.6 cross at t = 17.97 s (BL, leg 2)."""
    doc = quadlab.simulate(example_input("example2_centre_column", **{
        "frame.length_mm": 600, "frame.width_mm": 600, "legs.L1_mm": 420, "legs.L2_mm": 480, "gait.k_S": 0.6}))
    u = doc["summary"]["unreachable"]
    assert doc["status"] == "unreachable"
    assert (u["reason"], u["leg"], u["phase_label"]) == ("feet_crossed", 2, "BL")
    printed(u["t_s"], "17.97")
    assert len(doc["summary"]["stages"]) == 4 and doc["summary"]["stages"][3]["step_length_mm"] > 0


def test_stride_keeps_every_mth_sample_and_the_last():
    """§6.3: j mod m = 0 plus the last sample once; the summary uses every sample."""
    full = quadlab.simulate(example_input("example1_layout1_falls"))
    doc = quadlab.simulate(example_input("example1_layout1_falls", timeseries_stride=7))
    idx = doc["timeseries"]["sample_index"]
    assert list(idx[:3]) == [0, 7, 14] and idx[-1] == 3001 and idx[-2] == 2996
    assert doc["summary"] == full["summary"]
    np.testing.assert_array_equal(doc["timeseries"]["margin_mm"], full["timeseries"]["margin_mm"][idx])
    assert len(doc["extensions"]["timeseries"]["slip"]) == len(idx)


def test_lift_off_sample_is_a_first_exit_with_null_zmp():
    """§4.15: z̈_c + g ≤ 0 ends the run as `lift_off`; ZMP, margin and the E1/E3 entries are null."""
    doc = {"frame": {"material": "aluminium_alloy", "length_mm": 600.0, "width_mm": 400.0},
           "legs": {"material": "steel", "L1_mm": 320.0, "L2_mm": 360.0,
                    "section": {"type": "rect_solid", "a_mm": 20.0, "b_mm": 69.0}},
           "slope_deg": 0.0, "layout": {"1": "camera", "2": "mass_spectrometer", "3": "robotic_arm"},
           "gravity": {"environment": "moon"}, "dt_s": 0.1,
           "gait": {"T_su_s": 1.0, "T_sw_s": 1.0, "a1": 0.75, "a2": 0.0625, "k_S": 0.5, "mu": 0.0}}
    out = quadlab.simulate(doc)
    fe = out["summary"]["first_exit"]
    j = fe["sample_index"]
    ts, ext = out["timeseries"], out["extensions"]["timeseries"]
    acc_z = ts["com_acc_mm_s2"][-1][2] / 1e3
    assert out["status"] == "fell" and fe["reason"] == "lift_off" and acc_z + 1.62 <= 0
    assert fe["margin_mm"] is None and fe["zmp_mm"] is None
    assert ts["sample_index"][-1] == j and ts["zmp_mm"][-1] is None and ts["margin_mm"][-1] is None
    assert all(ext[k][-1] is None for k in ("zmp_slope_mm", "slip", "qp_contact_force_B_N", "mu_required"))
    swing = ts["swing_leg"][-1]
    tau = ext["actuator_torque_Nm"][-1]
    assert all(np.isnan(tau[i]).all() != (i == swing - 1) for i in range(4))  # E4 null on support legs only
    assert np.all(np.isfinite(ts["joint_torque_Nm"][-1]))  # the textbook torques are static: still defined
