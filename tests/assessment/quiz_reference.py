"""Independent reference answers of every numeric bank question for SPEC §7.2 (Example 2).

Each value comes from outside the engine: the test vector examples/example2_centre_column.expected.json,
a number printed in SPEC §7.1/§7.2, or a hand calculation written out here with numpy/math on the
SPEC's printed inputs. Nothing here calls quadlab. Every question is a what-if on the design or a
quantity at inputs printed in its prompt (docs/decisions.md item 19).
"""
from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np

EXAMPLES = Path(__file__).resolve().parents[2].parent / "shared" / "spec" / "examples"
NAME = "example2_centre_column"

# Example 2 inputs (SPEC §7.2): aluminium 900 × 600 × 5 mm plate, titanium 30 × 40 legs, L1 380, L2 420,
# θ = 10°, the Moon, arm (20 kg) cell 2, antenna (15 kg) cell 5, panel (12 kg) cell 8, H = 380 mm, μ = 0.1
RHO1, RHO2, L, W, D = 2700.0, 4730.0, 0.9, 0.6, 0.005
A_S, L1, L2, THETA, G, MU, H = 30e-3 * 40e-3, 0.38, 0.42, math.radians(10.0), 1.62, 0.1, 0.38
M_INSTR = 20.0 + 15.0 + 12.0


def example2_input() -> dict:
    return json.loads((EXAMPLES / f"{NAME}.input.json").read_text())


def _expected() -> dict:
    return json.loads((EXAMPLES / f"{NAME}.expected.json").read_text())["summary"]


def _masses() -> dict[str, float]:
    m_body = RHO1 * L * W * D
    m1, m2 = RHO2 * A_S * L1, RHO2 * A_S * L2
    xG = _expected()["frame_com_F_mm"][0]  # 44.207 mm, SPEC §7.2
    mG = m_body + M_INSTR
    return {
        "m_body_wider": RHO1 * L * (W + 0.1) * D,
        "m_thigh_longer": RHO2 * A_S * (L1 + 0.037),
        "M_tot_denser_legs": mG + 4 * 2 * (m1 + m2),
        # Σ m_j x_j = x_G m_G, doubled; the plate stays at ^F O
        "p_G_x_doubled": 2 * xG * mG / (m_body + 2 * M_INSTR),
        "m_G_doubled": m_body + 2 * M_INSTR,
        "com_z_level": _hand_com_z_level(m_body, m1, m2),
    }


def _hand_com_z_level(m_body: float, m1: float, m2: float) -> float:
    """z_c(0) on level ground: plate and instruments at h0, thigh midpoints at h0 − (L1/2)cos45°,
    shank midpoints at h0 − L1 cos45° − (L2/2)cos(−45°) (SPEC §4.3, §4.14), in mm."""
    c = math.cos(math.radians(45))
    h0 = (L1 + L2) * c
    mG, M = m_body + M_INSTR, m_body + M_INSTR + 4 * (m1 + m2)
    return 1000 * (mG * h0 + 4 * m1 * (h0 - L1 * c / 2) + 4 * m2 * (h0 - L1 * c - L2 * c / 2)) / M


def _kinematics() -> dict[str, float]:
    h0 = (L1 + L2) / math.sqrt(2)
    t2 = 2 * THETA
    x_foot_level = L / 2 - L1 * math.sin(math.radians(45)) - L2 * math.sin(math.radians(-45))
    # plan with H − 50 mm: the stage-1 target x is the incentre of the support triangle (geometric,
    # independent of H: SPEC §7.1 x_OD = 295.33), z_OD = x_OD tanθ + H'/cosθ (SPEC §4.5)
    st1 = _expected()["stages"][0]
    x_od = st1["body_target_mm"][0] / 1000
    z_od = x_od * math.tan(THETA) + (H - 0.05) / math.cos(THETA)
    # S_max of leg 2 at that target: ^F QP = Rᵀ(P2 − O_D) − ^F OQ_2, S_max = √((L1+L2)² − z²) − x
    R = np.array([[math.cos(THETA), 0, -math.sin(THETA)], [0, 1, 0], [math.sin(THETA), 0, math.cos(THETA)]])
    P2 = np.array(st1["swing_foot_start_mm"]) / 1000
    O_D = np.array([x_od, 0.0, z_od])
    OQ2 = np.array([-L / 2, W / 2, 0.0])
    x_f, _, z_f = R.T @ (P2 - O_D) - OQ2
    s_max = math.sqrt((L1 + L2) ** 2 - z_f ** 2) - x_f
    # IK at ^F QP = (0.1, 0, −0.7)(L1 + L2)
    x, z = 0.1 * (L1 + L2), -0.7 * (L1 + L2)
    beta = -math.acos((x * x + z * z - L1 * L1 - L2 * L2) / (2 * L1 * L2))
    alpha = math.atan2(-x, -z) - math.atan2(L2 * math.sin(beta), L1 + L2 * math.cos(beta))
    # and FK(α, β) gives the vector back (x = −L1 sinα − L2 sin(α+β), z = −L1 cosα − L2 cos(α+β))
    assert abs(-L1 * math.sin(alpha) - L2 * math.sin(alpha + beta) - x) < 1e-12
    assert abs(-L1 * math.cos(alpha) - L2 * math.cos(alpha + beta) - z) < 1e-12
    # body in SU1: x_O = x_O(0) + Δx q(t/T_su), q' (1/2) = 30/16 (SPEC §4.7)
    dx = (st1["body_target_mm"][0] - st1["body_start_mm"][0])
    return {
        "O0_x_2theta": -1000 * h0 * math.sin(t2),
        "O0_z_2theta": 1000 * h0 * math.cos(t2),
        "foot1_z_2theta": 1000 * x_foot_level * math.sin(t2),
        "z_OD1_lower": 1000 * z_od,
        "S_max1_lower": 1000 * s_max,
        "ik_beta_given": math.degrees(beta),
        "ik_alpha_given": math.degrees(alpha),
        "body_vel_x_mid": dx * (30 / 16) / 10.0,
        # q''(1/4) = 60/4 − 180/16 + 120/64 = 5.625
        "_body_acc_x_quarter": dx * 5.625 / 100.0,
    }


def _signed_distances(tri: np.ndarray, p: np.ndarray) -> list[float]:
    """Distances of p to the edges of a triangle, positive inside (vertices made counter-clockwise)."""
    a, b, c = tri
    if (b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1]) < 0:
        tri = tri[[0, 2, 1]]
    out = []
    for A, B in zip(tri, np.roll(tri, -1, axis=0)):
        out.append(((B[0] - A[0]) * (p[1] - A[1]) - (p[0] - A[0]) * (B[1] - A[1])) / np.linalg.norm(B - A))
    return out


def _stability() -> dict[str, float]:
    exp = _expected()
    feet = np.array(exp["initial"]["foot_mm"])[:, :2]
    pc = np.array([-84.631, 0.0])  # SPEC §7.2 p_c(0)
    # Heron on P1, P3 and the midpoint of P2P4
    tri = np.stack([feet[0], feet[2], 0.5 * (feet[1] + feet[3])])
    a, b, c = (np.linalg.norm(tri[i] - tri[(i + 1) % 3]) for i in range(3))
    p = (a + b + c) / 2
    r = math.sqrt(p * (p - a) * (p - b) * (p - c)) / p
    # ZMP at t = 2.50 s with 2g from SPEC §7.2's p_c = (−50.544, 0, 479.07) mm, p̈_c = (19.029, 0, −4.0942) mm/s²
    x_z = -50.544 - 479.07 * 19.029e-3 / (-4.0942e-3 + 2 * G)
    s_bar = sum((s["mean_margin_support_mm"] + s["mean_margin_swing_mm"]) / (s["incircle_radius_mm"] + 50)
                for s in exp["stages"]) / 8
    return {
        "zmp_x_2g": x_z,
        "incircle_front_mid": r,
        "margin_lift3": min(_signed_distances(feet[[0, 1, 3]], pc)),
        "s_bar_r_plus50": s_bar,
    }


def _dynamics() -> dict[str, float]:
    exp = _expected()
    feet = np.array(exp["initial"]["foot_mm"]) / 1000.0
    M = exp["masses_kg"]["total"]
    m1, m2 = RHO2 * A_S * L1, RHO2 * A_S * L2
    xc, yc = -84.631e-3, 0.0
    k_f = (MU * math.cos(THETA) - math.sin(THETA)) / (math.cos(THETA) + MU * math.sin(THETA))
    # three feet 1, 2, 4 (SPEC §4.24): Σf = Mg, Σ y f = y_c Mg, Σ (x − k_f z) f = x_c Mg
    S = [0, 1, 3]
    A = np.vstack([np.ones(3), feet[S, 1], feet[S, 0] - k_f * feet[S, 2]])
    f = np.linalg.solve(A, M * G * np.array([1.0, yc, xc]))
    # leg-1 hip torque τ_α = J^T ^F f at α = 45°, β = −90°
    al, be = math.radians(45), math.radians(-90)
    fx_B, fz_B = k_f * f[0], f[0]
    fx_F = fx_B * math.cos(THETA) + fz_B * math.sin(THETA)
    fz_F = -fx_B * math.sin(THETA) + fz_B * math.cos(THETA)
    tau_hip = -(L1 * math.cos(al) + L2 * math.cos(al + be)) * fx_F + (L1 * math.sin(al) + L2 * math.sin(al + be)) * fz_F
    # swing leg at α = 30°, β = −60°, α̇ = 0.5, the rest 0 (SPEC §4.22 τ formulas)
    a, b, ad = math.radians(30), math.radians(-60), 0.5
    tau2 = 0.5 * m2 * L1 * L2 * math.sin(b) * ad ** 2 + 0.5 * m2 * G * L2 * math.sin(a + b)
    tau1 = (0.5 * m1 + m2) * G * L1 * math.sin(a) + 0.5 * m2 * G * L2 * math.sin(a + b)
    # kinetic energy at β = −90°, α̇ = 1, β̇ = −1
    b, ad, bd = math.radians(-90), 1.0, -1.0
    K = m1 * L1 ** 2 * ad ** 2 / 6 + 0.5 * m2 * ((L1 ** 2 + L2 ** 2 / 3 + L1 * L2 * math.cos(b)) * ad ** 2
                                                 + L2 ** 2 / 3 * bd ** 2 + (2 * L2 ** 2 / 3 + L1 * L2 * math.cos(b)) * ad * bd)
    return {"f_z1_lift3": float(f[0]), "tau_hip1_lift3": tau_hip, "tau2_given": tau2, "tau1_given": tau1,
            "K_swing_given": K}


def reference_answers() -> dict[str, float]:
    """Question id → independent reference value in the question's unit (Example 2)."""
    kin = _kinematics()
    acc = kin.pop("_body_acc_x_quarter")
    return {**_masses(), **kin, **_stability(), "body_acc_x_quarter": acc, **_dynamics()}


STABILITY_POINTS_ROUNDED = 32.9  # SPEC §7.2: P_stab = 32.908, rounded 32.9
