"""Independent reference answers of every numeric bank question for SPEC §7.2 (Example 2).

Each value comes from outside the engine: the test vector examples/example2_centre_column.expected.json,
a number printed in SPEC §7.1/§7.2, or a hand calculation written out here with numpy on the
SPEC's printed inputs. Nothing here calls quadlab.
"""
from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np

EXAMPLES = Path(__file__).resolve().parents[2].parent / "shared" / "spec" / "examples"
NAME = "example2_centre_column"


def example2_input() -> dict:
    return json.loads((EXAMPLES / f"{NAME}.input.json").read_text())


def _hand_t0() -> dict[str, float]:
    """σ(0), ^Bf_1z(0) and the leg-1 hip torque at t = 0 by hand (SPEC §4.16–§4.17, §4.24, §4.25).

    At t = 0 the pose is held for j = −1 and the body barely moves at j = 1 (q(0.001) ≈ 1e-8), so
    the ZMP is the CoM projection p_c(0) = (−84.631, 0) of SPEC §7.2 to well within the tolerance.
    """
    exp = json.loads((EXAMPLES / f"{NAME}.expected.json").read_text())["summary"]
    feet = np.array(exp["initial"]["foot_mm"]) / 1000.0  # m, legs 1..4
    xc, yc = -84.631e-3, 0.0
    M, g, theta, mu = exp["masses_kg"]["total"], 1.62, math.radians(10.0), 0.1
    k_f = (mu * math.cos(theta) - math.sin(theta)) / (math.cos(theta) + mu * math.sin(theta))
    # σ: signed distances to the edges 1-2, 2-4, 4-3, 3-1 (counter-clockwise)
    order = [0, 1, 3, 2]
    d = []
    for a, b in zip(order, order[1:] + order[:1]):
        A, B = feet[a, :2], feet[b, :2]
        d.append(((B[0] - A[0]) * (yc - A[1]) - (xc - A[0]) * (B[1] - A[1])) / np.linalg.norm(B - A))
    sigma_mm = 1000.0 * min(d)
    # four-foot forces: min f^T Λ f subject to A f = M g (1, y_c, x_c), by the KKT system
    A = np.vstack([np.ones(4), feet[:, 1], feet[:, 0] - k_f * feet[:, 2]])
    Lam = np.array([[2, -1, 0, -1], [-1, 2, -1, 0], [0, -1, 2, -1], [-1, 0, -1, 2]], dtype=float)
    K = np.block([[2 * Lam, A.T], [A, np.zeros((3, 3))]])
    f = np.linalg.solve(K, np.concatenate([np.zeros(4), M * g * np.array([1.0, yc, xc])]))[:4]
    # leg-1 hip torque τ_α = J^T ^F f at α = 45°, β = −90° (L1 = 0.38, L2 = 0.42)
    L1, L2, al, be = 0.38, 0.42, math.radians(45), math.radians(-90)
    fx_B, fz_B = k_f * f[0], f[0]
    fx_F = fx_B * math.cos(theta) + fz_B * math.sin(theta)
    fz_F = -fx_B * math.sin(theta) + fz_B * math.cos(theta)
    tau_hip = -(L1 * math.cos(al) + L2 * math.cos(al + be)) * fx_F + (L1 * math.sin(al) + L2 * math.sin(al + be)) * fz_F
    return {"margin_0": sigma_mm, "f_z1_0": float(f[0]), "tau_hip1_0": tau_hip}


def _hand_ik_beta() -> float:
    """β of leg 2 at the stage-1 target from ^F Q_2P_2 = (−338.60, 0, −380.00) mm (SPEC §7.1 table)."""
    x, z, L1, L2 = -338.60, -380.00, 380.0, 420.0
    return math.degrees(-math.acos((x * x + z * z - L1 * L1 - L2 * L2) / (2 * L1 * L2)))


def reference_answers() -> dict[str, float]:
    """Question id → independent reference value in the question's unit (Example 2)."""
    s = json.loads((EXAMPLES / f"{NAME}.expected.json").read_text())["summary"]
    st1 = s["stages"][0]
    return {
        "m_body": s["masses_kg"]["frame_plate"],
        "A_s": s["leg_section_area_mm2"],
        "m_thigh": s["masses_kg"]["thigh"],
        "m_shank": s["masses_kg"]["shank"],
        "p_G_x": s["frame_com_F_mm"][0],
        "p_G_y": s["frame_com_F_mm"][1],
        "M_tot": s["masses_kg"]["total"],
        "com_z_0": 487.49,  # SPEC §7.2, p_c(0)
        "O0_x": s["initial"]["body_center_mm"][0],
        "O0_z": s["initial"]["body_center_mm"][2],
        "knee1_z_0": 323.96,  # SPEC §7.1, K_1(0) (the initial pose is the same in §7.2)
        "z_OD1": st1["body_target_mm"][2],
        "S_max1": st1["s_max_mm"],
        "ik_beta1": _hand_ik_beta(),
        "zmp_x_0": -84.631,  # ≈ p_c(0) x of SPEC §7.2 (the body is at rest at t = 0)
        "r_1": st1["incircle_radius_mm"],
        "s_bar": s["s_bar"],
        "com_acc_x": 19.029,  # SPEC §7.2, p̈_c at t = 2.50 s = T_su/4
        "k_f": s["friction_ratio_k_f"],
        "tau2_swing": -0.025444,  # SPEC §7.2, τ_2 knee of the swing leg at t = 15.00 s
        **_hand_t0(),
    }


STABILITY_POINTS_ROUNDED = 32.9  # SPEC §7.2: P_stab = 32.908, rounded 32.9
