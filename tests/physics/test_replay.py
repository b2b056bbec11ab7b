"""The MuJoCo replay of the planned gait (issue 11): model, statics, the five rows, determinism."""
from __future__ import annotations

import math
import subprocess
import sys

import mujoco
import numpy as np
import pytest

from quadlab.engine.inputs import validate
from quadlab.engine.mass import mass_properties
from quadlab.physics import replay as rp
from quadlab.physics.model import inertias, mjcf, section_moments, servo_gains
from spec_examples import example_input

EX1, EX2, EX3 = "example1_layout1_falls", "example2_centre_column", "example3_level_earth_ellipse"
FAST = {"gait.T_su_s": 1.5, "gait.T_sw_s": 1.5}


def _compiled(doc: dict, **opts):
    d = validate(doc)
    motion = rp.planned_motion(d)
    model, data, state0, control, n_settle, ratio = rp.build(d, motion, {**rp.defaults(), **opts})
    return d, motion, model, data


# -- the model ---------------------------------------------------------------------------------

@pytest.mark.parametrize("name", [EX1, EX2, EX3])
def test_mjcf_total_mass_and_com_equal_spec(name):
    """Σ body masses = M_tot (§4.1); frame CoM = O + R ^F p_G (§4.2); whole CoM = p_c(0) (§4.14)."""
    doc = example_input(name)
    d, motion, model, data = _compiled(doc)
    mp = mass_properties(d)
    assert abs(model.body_mass.sum() - mp.M_tot) <= 1e-9 * mp.M_tot
    frame = model.body("frame").id
    assert abs(model.body_mass[frame] - mp.m_G) <= 1e-9 * mp.m_G
    c, s = math.cos(d.theta), math.sin(d.theta)
    R = np.array([[c, 0, -s], [0, 1, 0], [s, 0, c]])  # Rot(Y, −θ), SPEC §3.2
    np.testing.assert_allclose(data.xipos[frame], motion.O[0] + R @ mp.p_G_F, rtol=0, atol=1e-9)
    # the whole-body CoM of MuJoCo's own kinematics against the engine's §4.14 p_c(0)
    from quadlab import simulate
    p_c0 = np.array(simulate(doc)["summary"]["initial"]["com_mm"]) / 1e3
    np.testing.assert_allclose(data.subtree_com[frame], p_c0, rtol=0, atol=1e-9)
    # and the joints start at α0 = 45°, β0 = −90°: the MuJoCo feet sit on the planned P_i(0)
    for i in range(4):
        np.testing.assert_allclose(data.site(f"foot{i + 1}").xpos, motion.feet[0, i], atol=1e-9)


def test_section_moments_by_hand():
    """30 × 40 mm rectangle: A = 1200 mm², ∫x² = 30·40³/12, ∫y² = 40·30³/12; Ø40/32 tube: π(40⁴−32⁴)/64."""
    A, Jx, Jy = section_moments({"type": "rect_solid", "a_mm": 30.0, "b_mm": 40.0})
    assert A == pytest.approx(1200e-6, rel=1e-12)
    assert Jx == pytest.approx(160000e-12, rel=1e-12)
    assert Jy == pytest.approx(90000e-12, rel=1e-12)
    A, Jx, Jy = section_moments({"type": "circ_hollow", "D1_mm": 40.0, "D2_mm": 32.0})
    assert A == pytest.approx(math.pi / 4 * (1600 - 1024) * 1e-6, rel=1e-12)
    assert Jx == Jy == pytest.approx(math.pi * (40 ** 4 - 32 ** 4) / 64 * 1e-12, rel=1e-12)


def test_link_and_frame_inertia():
    """Thigh of §7.1: I_yy = m1 (L1² + b²)/12 with m1 = 2.1569 kg (SPEC table); frame inertia about O
    by the parallel-axis theorem equals the plate box plus the instruments summed about O."""
    d = validate(example_input(EX1))
    mp = mass_properties(d)
    inr = inertias(d, mp)
    assert inr.thigh_inertia[1] == pytest.approx(2.1569 * (0.38 ** 2 + 0.04 ** 2) / 12, rel=5e-5)
    assert inr.thigh_inertia[0] == pytest.approx(2.1569 * (0.38 ** 2 + 0.03 ** 2) / 12, rel=5e-5)
    p = mp.p_G_F
    about_O = inr.frame_inertia + mp.m_G * (p @ p * np.eye(3) - np.outer(p, p))
    l, w, t = d.l, d.w, d.d
    expect = mp.m_body / 12 * np.diag([w * w + t * t, l * l + t * t, l * l + w * w])
    from quadlab.engine.frames import cell_centres
    for m, c in zip(d.cell_mass, cell_centres(l, w)):
        expect += m * (c @ c * np.eye(3) - np.outer(c, c))
    np.testing.assert_allclose(about_O, expect, rtol=1e-12, atol=1e-12)
    # MuJoCo's compiled frame body has the same principal moments
    _, _, model, _ = _compiled(example_input(EX1))
    np.testing.assert_allclose(np.sort(model.body_inertia[model.body("frame").id]),
                               np.sort(np.linalg.eigvalsh(inr.frame_inertia)), rtol=1e-9)


def test_servo_gains_from_link_and_carried_inertia():
    """kp = I ω², kv = 2ζ I ω with I = links + (m_G/3)·r² (r joint–foot at α0 = 45°, β0 = −90°);
    the carried part is the joint armature. Hand-written rod inertias (about an end: mL²/3)."""
    d = validate(example_input(EX2))
    mp = mass_properties(d)
    g = servo_gains(d, mp, inertias(d, mp), 10.0, 1.0)
    w = 2 * math.pi * 10.0
    b2 = 0.04 ** 2 / 12  # in-plane section term of the 30 × 40 mm rectangle, per kg
    I_knee = mp.m2 * (d.L2 ** 2 / 3 + b2) + mp.m_G / 3 * d.L2 ** 2
    assert g[1, 0] == pytest.approx(I_knee * w * w, rel=1e-12)
    assert g[1, 1] == pytest.approx(2 * I_knee * w, rel=1e-12)
    assert g[1, 2] == pytest.approx(mp.m_G / 3 * d.L2 ** 2, rel=1e-12)
    # hip: thigh about its end, shank about its midpoint plus m2·|QC2|², |QC2|² = L1² + (L2/2)² at β0 = −90°
    I_hip = mp.m1 * (d.L1 ** 2 / 3 + b2) + mp.m2 * (d.L2 ** 2 / 12 + b2) \
        + mp.m2 * (d.L1 ** 2 + d.L2 ** 2 / 4) + mp.m_G / 3 * (d.L1 ** 2 + d.L2 ** 2)
    assert g[0, 0] == pytest.approx(I_hip * w * w, rel=1e-12)
    _, _, model, _ = _compiled(example_input(EX2), servo_hz=10.0)
    assert model.dof_armature[6 + 1] == pytest.approx(g[1, 2], rel=1e-12)  # knee of leg 1
    assert model.actuator_gainprm[1, 0] == pytest.approx(g[1, 0], rel=1e-12)


def test_standing_on_level_ground_normals_sum_to_weight():
    """§7.3 (level, Earth): after settling in the initial pose, Σ f_n = M_tot g and Σ friction ≈ 0.

    Its light hollow legs carry a 57 kg plate under 9.81 m/s²: the case that bounced before the
    servo armature (see ``servo_gains``)."""
    doc = example_input(EX3)
    out = rp.replay(doc)
    s = out["replay"]["summary"]
    mg = out["summary"]["masses_kg"]["total"] * 9.80665
    assert s["weight_N"] == pytest.approx(mg, rel=1e-12)
    assert sum(s["normal_force_at_t0_N"]) == pytest.approx(mg, rel=1e-3)
    ts = out["replay"]["timeseries"]
    assert np.abs(ts["upslope_force_N"][0]).max() < 1e-2 * mg
    # at rest the moments balance too: the centre of pressure of the normals is under p_c(0)
    f = np.array(s["normal_force_at_t0_N"])
    cop = f @ ts["foot_mm"][0][:, :2] / f.sum()
    np.testing.assert_allclose(cop, out["summary"]["initial"]["com_mm"][:2], atol=0.5)


# -- the five rows of the table ---------------------------------------------------------

@pytest.fixture(scope="module")
def rows():
    docs = {
        "ex2_mu01": example_input(EX2),
        "ex2_mu06": example_input(EX2, **{"gait.mu": 0.6}),
        "ex1_mu06": example_input(EX1, **{"gait.mu": 0.6}),
        "fast_moon": example_input(EX2, **{"gait.mu": 0.6, **FAST}),
        "fast_earth": example_input(EX2, **{"gait.mu": 0.6, **FAST, "gravity.environment": "earth"}),
    }
    return {k: rp.replay(v)["replay"]["summary"] for k, v in docs.items()}


def test_row1_slides_as_a_free_block(rows):
    """μ = 0.1 < tan 10°: the robot slides; the drift matches ½ g (sin θ − μ cos θ) t² (t = 80.5 s)."""
    s = rows["ex2_mu01"]
    assert s["verdict"] == "slides" and s["verdict_t_s"] < 1.0
    a = 1.62 * (math.sin(math.radians(10)) - 0.1 * math.cos(math.radians(10)))
    assert s["slide_acceleration_mps2"] == pytest.approx(a, rel=1e-12)
    free = 0.5 * a * 80.5 ** 2 * 1e3
    assert s["free_slide_distance_mm"] == pytest.approx(free, rel=1e-12)
    assert s["final_downslope_drift_mm"] == pytest.approx(free, rel=0.02)
    assert "0.176" in s["explanation"]["en"] and "tan 10" in s["explanation"]["zh"]
    print("row 1:", s["final_downslope_drift_mm"] / 1e3, "m vs", free / 1e3, "m")


def test_row2_follows_the_plan(rows):
    s = rows["ex2_mu06"]
    assert s["verdict"] == "walks" and s["verdict_t_s"] is None
    assert s["max_body_error_mm"] < 100.0 and s["max_tilt_deg"] < 1.0
    assert max(s["slip_max_mm"]) < 20.0
    print("row 2:", s["max_body_error_mm"], "mm", s["max_tilt_deg"], "deg")


def test_row3_example1_tips_in_the_br_swing(rows):
    """§7.1 falls (ZMP exit at 30.01 s, BR swing 30–40 s): the replay tips there, towards the swing foot."""
    s = rows["ex1_mu06"]
    assert s["verdict"] == "tips"
    assert 30.0 <= s["verdict_t_s"] <= 40.0
    assert s["max_tilt_deg"] > 10.0
    print("row 3:", s["verdict_t_s"], "s", s["max_tilt_deg"], "deg")


def test_row4_fast_gait_on_the_moon(rows):
    """T_su = T_sw = 1.5 s on the Moon, μ = 0.6: E1 needs μ_req = 0.87 > 0.6 from t = 0.13 s, and the
    replay slides first (≈ 50 mm); it does not tip. With μ = 1.0 nothing slides and the robot tips
    after the textbook's ZMP exit (t = 6.21 s), as SPEC §4.21 says it falls."""
    s = rows["fast_moon"]
    assert s["verdict"] == "slides" and s["verdict_t_s"] < 1.0
    doc = example_input(EX2, **{"gait.mu": 1.0, **FAST})
    out = rp.replay(doc)
    assert out["summary"]["first_exit"]["t_s"] == pytest.approx(6.21)
    t = out["replay"]["summary"]
    assert t["verdict"] == "tips" and 6.21 <= t["verdict_t_s"] < 9.0 and t["max_tilt_deg"] > 10.0
    print("row 4:", s["first_slide_t_s"], "s", max(s["slip_max_mm"]), "mm; μ = 1:", t["verdict_t_s"], "s",
          t["max_tilt_deg"], "deg")


def test_row5_fast_gait_on_earth_walks(rows):
    s = rows["fast_earth"]
    assert s["verdict"] == "walks"
    assert s["max_tilt_deg"] < 5.0 and s["max_body_error_mm"] < 100.0
    print("row 5:", s["max_tilt_deg"], "deg", s["max_body_error_mm"], "mm")


def test_replay_torques_near_textbook_e4(rows):
    """Stance torques of the replay carry the body's weight: their peaks are within a factor 2 of E4's."""
    s = rows["ex2_mu06"]
    ours, e4 = np.array(s["peak_abs_joint_torque_Nm"]), np.array(s["peak_abs_joint_torque_e4_Nm"])
    assert np.all(ours < 2.0 * e4) and np.all(ours > 0.5 * e4)


# -- behaviour ---------------------------------------------------------------------------------

def test_deterministic():
    doc = example_input(EX2, **{"gait.mu": 0.6, **FAST, "gravity.environment": "earth"})
    a, b = rp.replay(doc)["replay"], rp.replay(doc)["replay"]
    for key, value in a["timeseries"].items():
        np.testing.assert_array_equal(value, b["timeseries"][key], err_msg=key)
    sa, sb = dict(a["summary"]), dict(b["summary"])
    sa.pop("wall_time_s"), sb.pop("wall_time_s")
    assert sa == sb


def test_what_if_mu_option_overrides_the_design():
    doc = example_input(EX2, **FAST, **{"gravity.environment": "earth"})  # design μ = 0.1
    s = rp.replay(doc, mu=0.6)["replay"]["summary"]
    assert s["mu"] == 0.6 and s["options"]["mu"] == 0.6


def test_bad_options_are_clear_errors():
    out = rp.replay(example_input(EX2), mu=-1, tilt_threshold_deg="x", colour=3)
    assert out["status"] == "invalid_input"
    fields = [e["field"] for e in out["errors"]]
    assert fields == ["replay.mu", "replay.tilt_threshold_deg", "replay.colour"]
    e = out["errors"][0]
    assert "[0, 2]" in e["message_en"] and "-1" in e["message_en"] and "摩擦系数" in e["message"]


def test_cost_bound():
    """80 s at 0.1 ms is 805 000 steps > 490 000: refused before anything runs."""
    out = rp.replay(example_input(EX2), physics_dt_s=1e-4)
    assert out["status"] == "invalid_input" and out["errors"][0]["code"] == "E_BUDGET"
    assert "805000" in out["errors"][0]["message_en"]


def test_invalid_and_unreachable_documents():
    assert rp.replay({"frame": 3})["status"] == "invalid_input"
    doc = example_input("edge_unreachable_plan")
    out = rp.replay(doc)
    assert out["status"] == "unreachable" and out["replay"] is None


def test_stance_slip_by_hand():
    """A foot that moves 3 mm along the slope and 5 mm along its normal in stance slips 3 mm."""
    n_hat = np.array([0.0, 0.0, 1.0])
    feet = np.zeros((5, 4, 3))
    feet[:, 0, 0] = [0, 1, 2, 3, 3]
    feet[:, 0, 2] = [0, 5, 5, 5, 5]
    swing = np.array([0, 0, 1, 0, 0])  # leg 1 swings at sample 2: a new stance starts at 3
    slip = rp.stance_slip(feet, swing, n_hat)
    np.testing.assert_allclose(slip[:2, 0], [0, 1])
    assert np.isnan(slip[2, 0])
    np.testing.assert_allclose(slip[3:, 0], [0, 0])
    np.testing.assert_allclose(slip[:, 1], 0)


def test_import_quadlab_does_not_import_mujoco():
    code = "import sys, quadlab; quadlab.simulate; print('mujoco' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False"


def test_cli_replay_summary_and_json(tmp_path, capsys):
    import json

    from quadlab import cli
    from spec_examples import EXAMPLES

    src = EXAMPLES / f"{EX2}.input.json"
    assert cli.main(["replay", str(src), "--lang", "en", "--mu", "0.6"]) == 0
    out = capsys.readouterr().out
    assert "verdict: walks" in out and "It really walks" in out
    assert cli.main(["replay", str(src), "--json", "--set", "out_dt_s=1"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["replay"]["summary"]["verdict"] == "slides"
    assert len(doc["replay"]["timeseries"]["t_s"]) == 81  # 0..80 s every 1 s
    assert doc["summary"]["s_bar"] == pytest.approx(0.82270, abs=5e-6)  # the grade's s̄ is untouched
    assert cli.main(["replay", str(src), "--set", "servo_hz=1000"]) == 2
    assert "replay.servo_hz" in capsys.readouterr().err


def test_apng_writer_roundtrip(tmp_path):
    """The APNG frames decompress to the pixels written (zlib, filter 0 per row)."""
    import struct
    import zlib

    from quadlab.physics.video import write_apng

    frames = [np.full((2, 3, 3), k, dtype=np.uint8) for k in (10, 200)]
    path = tmp_path / "v.png"
    write_apng(frames, path)
    b = path.read_bytes()
    assert b[:8] == b"\x89PNG\r\n\x1a\n"
    i, chunks = 8, []
    while i < len(b):
        n = struct.unpack(">I", b[i:i + 4])[0]
        chunks.append((b[i + 4:i + 8], b[i + 8:i + 8 + n]))
        i += 12 + n
    kinds = [k for k, _ in chunks]
    assert kinds == [b"IHDR", b"acTL", b"fcTL", b"IDAT", b"fcTL", b"fdAT", b"IEND"]
    second = zlib.decompress(chunks[5][1][4:])
    assert second == (b"\x00" + bytes([200] * 9)) * 2


def test_document_validates_against_the_schema():
    import json
    from pathlib import Path

    import jsonschema

    from quadlab import dumps

    schema = json.loads((Path(__file__).resolve().parents[2] / "docs" / "result.schema.json").read_text())
    validator = jsonschema.Draft202012Validator(schema)
    for doc in (example_input(EX1, **{"gait.mu": 0.6}), example_input("edge_unreachable_plan")):
        out = json.loads(dumps(rp.replay(doc, out_dt_s=1.0)))
        errors = [e.message for e in validator.iter_errors(out)]
        assert errors == []
