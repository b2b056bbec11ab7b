"""A plain, per-sample Python implementation of the textbook pipeline (SPEC §4.1–§4.25).

Written from SPEC.md only, with :mod:`math` and lists — no numpy and nothing from
``quadlab``. It serves two purposes:

* the slow baseline of ``benchmarks/bench_engine.py``;
* an independent cross-check of ``quadlab.simulate`` (``tests/engine/test_against_plain.py``).

It assumes a *valid* input document (SPEC §2) and fills the §2 defaults. Internally everything
is SI (m, kg, s, rad, N); the returned dict uses the §6 output units (mm, deg, N, N·m, mm/s²).

Entry point: :func:`run`.
"""
from __future__ import annotations

import math
from typing import Any

# SPEC §2.2 densities [kg/m³]
DENSITY = {"steel": 7980.0, "aluminium_alloy": 2700.0, "titanium_alloy": 4730.0, "plastic": 1300.0}
# SPEC §2.3 instrument masses [kg]
INSTRUMENT_MASS = {"camera": 3.0, "mass_spectrometer": 5.0, "robotic_arm": 20.0,
                   "solar_panel": 12.0, "radio_antenna": 15.0}
# SPEC §2.10 gravity [m/s²]
GRAVITY = {"moon": 1.62, "mars": 3.721, "earth": 9.80665}
# SPEC §2.5 section defaults [mm]
SECTION_DEFAULTS = {
    "rect_solid": {"a_mm": 30.0, "b_mm": 40.0},
    "rect_hollow": {"a1_mm": 30.0, "b1_mm": 40.0, "a2_mm": 24.0, "b2_mm": 34.0},
    "circ_solid": {"D_mm": 40.0},
    "circ_hollow": {"D1_mm": 40.0, "D2_mm": 32.0},
}
FRAME_THICKNESS = 0.005  # SPEC §2.4 [m]
# SPEC §3.4 — (name, swing leg, support legs in polygon order); legs are 1-based.
STAGES = (("BL", 2, (1, 4, 3)), ("BR", 4, (1, 2, 3)), ("FL", 1, (2, 4, 3)), ("FR", 3, (1, 2, 4)))
QUAD = (1, 2, 4, 3)  # SPEC §3.5 cyclic order of the support quadrilateral
LABELS = ("INIT", "SU1", "BL", "SU2", "BR", "SU3", "FL", "SU4", "FR")


# ----------------------------------------------------------------------------- small helpers
def rot_y(g: float) -> list[list[float]]:
    """Rot(Y, g) of SPEC §3.2 as a 3×3 nested list."""
    c, s = math.cos(g), math.sin(g)
    return [[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]]


def mat_vec(m: list[list[float]], v: list[float]) -> list[float]:
    return [m[0][0] * v[0] + m[0][1] * v[1] + m[0][2] * v[2],
            m[1][0] * v[0] + m[1][1] * v[1] + m[1][2] * v[2],
            m[2][0] * v[0] + m[2][1] * v[1] + m[2][2] * v[2]]


def mat_t_vec(m: list[list[float]], v: list[float]) -> list[float]:
    return [m[0][0] * v[0] + m[1][0] * v[1] + m[2][0] * v[2],
            m[0][1] * v[0] + m[1][1] * v[1] + m[2][1] * v[2],
            m[0][2] * v[0] + m[1][2] * v[1] + m[2][2] * v[2]]


def add(a: list[float], b: list[float]) -> list[float]:
    return [a[0] + b[0], a[1] + b[1], a[2] + b[2]]


def sub(a: list[float], b: list[float]) -> list[float]:
    return [a[0] - b[0], a[1] - b[1], a[2] - b[2]]


def scale(a: list[float], s: float) -> list[float]:
    return [a[0] * s, a[1] * s, a[2] * s]


def solve(a: list[list[float]], b: list[float]) -> list[float]:
    """Solve a·x = b by Gaussian elimination with partial pivoting (small dense systems)."""
    n = len(b)
    m = [list(a[r]) + [b[r]] for r in range(n)]
    for col in range(n):
        piv = max(range(col, n), key=lambda r: abs(m[r][col]))
        if m[piv][col] == 0.0:
            raise ZeroDivisionError("singular system")
        m[col], m[piv] = m[piv], m[col]
        p = m[col][col]
        for r in range(col + 1, n):
            f = m[r][col] / p
            if f != 0.0:
                row_r, row_c = m[r], m[col]
                for c in range(col, n + 1):
                    row_r[c] -= f * row_c[c]
    x = [0.0] * n
    for r in range(n - 1, -1, -1):
        s = m[r][n]
        for c in range(r + 1, n):
            s -= m[r][c] * x[c]
        x[r] = s / m[r][r]
    return x


def quintic(u: float) -> float:
    """SPEC §4.7 blend q(u) = 10u³ − 15u⁴ + 6u⁵, clamped to [0, 1] outside."""
    if u <= 0.0:
        return 0.0
    if u >= 1.0:
        return 1.0
    return u * u * u * (10.0 + u * (-15.0 + 6.0 * u))


def ccw(points: list[tuple[float, float]]) -> list[int]:
    """Indices of 2-D points sorted counter-clockwise about their centroid (SPEC §3.5)."""
    cx = sum(p[0] for p in points) / len(points)
    cy = sum(p[1] for p in points) / len(points)
    return sorted(range(len(points)), key=lambda i: math.atan2(points[i][1] - cy, points[i][0] - cx))


def signed_margin(poly: list[tuple[float, float]], x: float, y: float) -> float:
    """SPEC §4.17: min over CCW edges (A, B) of the signed distance of (x, y)."""
    n = len(poly)
    best = math.inf
    for e in range(n):
        ax, ay = poly[e]
        bx, by = poly[(e + 1) % n]
        d = ((bx - ax) * (y - ay) - (x - ax) * (by - ay)) / math.hypot(bx - ax, by - ay)
        best = min(best, d)
    return best


def incircle(tri: list[tuple[float, float]]) -> float:
    """SPEC §4.19 incircle radius (Heron / semi-perimeter)."""
    a = math.dist(tri[0], tri[1])
    b = math.dist(tri[1], tri[2])
    c = math.dist(tri[2], tri[0])
    p = (a + b + c) / 2.0
    return math.sqrt(max(p * (p - a) * (p - b) * (p - c), 0.0)) / p


# ----------------------------------------------------------------------------- inputs
def normalise(doc: dict[str, Any]) -> dict[str, Any]:
    """Fill the §2 defaults and convert to SI. Assumes the document is valid."""
    frame = doc.get("frame", {})
    legs = doc.get("legs", {})
    sec = legs.get("section") or {"type": "rect_solid"}
    stype = sec["type"]
    params = {k: float(sec.get(k, v)) for k, v in SECTION_DEFAULTS[stype].items()}
    mm = 1e-3
    if stype == "rect_solid":
        A_s = params["a_mm"] * params["b_mm"]
    elif stype == "rect_hollow":
        A_s = params["a1_mm"] * params["b1_mm"] - params["a2_mm"] * params["b2_mm"]
    elif stype == "circ_solid":
        A_s = math.pi / 4.0 * params["D_mm"] ** 2
    else:
        A_s = math.pi / 4.0 * (params["D1_mm"] ** 2 - params["D2_mm"] ** 2)
    A_s *= mm * mm
    L1 = float(legs.get("L1_mm", 380.0)) * mm
    L2 = float(legs.get("L2_mm", 420.0)) * mm
    grav = doc.get("gravity", {}) or {}
    env = grav.get("environment", "moon")
    g = float(grav["g_mps2"]) if env == "custom" else GRAVITY[env]
    gait = doc.get("gait", {}) or {}
    H = gait.get("H_mm")
    h_max = gait.get("h_max_mm")
    return {
        "rho1": DENSITY[frame["material"]], "rho2": DENSITY[legs["material"]],
        "l": float(frame.get("length_mm", 900.0)) * mm, "w": float(frame.get("width_mm", 600.0)) * mm,
        "A_s": A_s, "L1": L1, "L2": L2,
        "theta": math.radians(float(doc.get("slope_deg", 10.0))),
        "layout": {int(k): v for k, v in doc["layout"].items()},
        "traj": doc.get("swing_trajectory", "rectangle"), "g": g,
        "T_su": float(gait.get("T_su_s", 10.0)), "T_sw": float(gait.get("T_sw_s", 10.0)),
        "H": L1 if H is None else float(H) * mm,
        "h_max": L2 / 4.0 if h_max is None else float(h_max) * mm,
        "a1": float(gait.get("a1", 0.5)), "a2": float(gait.get("a2", 0.25)),
        "k_S": float(gait.get("k_S", 0.4)), "mu": float(gait.get("mu", 0.1)),
        "dt": float(doc.get("dt_s", 0.01)), "s_ref": float(doc.get("s_ref", 1.0)),
    }


# ----------------------------------------------------------------------------- the pipeline
def run(doc: dict[str, Any], want_series: bool = True) -> dict[str, Any]:
    """Run one cycle of the textbook pipeline on a valid input document.

    Parameters
    ----------
    doc : dict
        An input document of SPEC §2.1 (assumed valid; defaults are filled).
    want_series : bool
        Also return the per-sample lists (``series``).

    Returns
    -------
    dict
        ``status``, ``summary`` (masses, initial pose, stages, s̄, first exit, unreachable,
        peaks) and ``series``: per-sample lists over the evaluated samples in §6 units —
        ``com_mm`` [3], ``com_acc_mm_s2`` [3], ``zmp_mm`` [3] or None, ``margin_mm`` or None,
        ``alpha_deg`` [4], ``beta_deg`` [4], ``body_center_mm`` [3], ``foot_mm`` [4][3],
        ``knee_mm`` [4][3], ``hip_mm`` [4][3], ``contact_force_B_N`` [4][3],
        ``contact_force_F_N`` [4][3], ``joint_torque_Nm`` [4][2].
    """
    p = normalise(doc)
    l, w, L1, L2, th, g = p["l"], p["w"], p["L1"], p["L2"], p["theta"], p["g"]
    H, h_max, k_S, mu, dt = p["H"], p["h_max"], p["k_S"], p["mu"], p["dt"]
    T_su, T_sw, a1, a2, traj = p["T_su"], p["T_sw"], p["a1"], p["a2"], p["traj"]
    L_sum = L1 + L2

    # §4.1 masses
    m_body = p["rho1"] * l * w * FRAME_THICKNESS
    cell_mass = {j: INSTRUMENT_MASS[k] for j, k in p["layout"].items()}
    m_instr = sum(cell_mass.values())
    m_G = m_body + m_instr
    m1 = p["rho2"] * p["A_s"] * L1
    m2 = p["rho2"] * p["A_s"] * L2
    M = m_G + 4.0 * (m1 + m2)
    # §3.6 / §4.2 frame CoM in ΣF
    pG_F = [0.0, 0.0, 0.0]
    for j, m in cell_mass.items():
        r, c = (j - 1) // 3, (j - 1) % 3
        pG_F[0] += m * (1 - r) * l / 3.0
        pG_F[1] += m * (1 - c) * w / 3.0
    pG_F = [pG_F[0] / m_G, pG_F[1] / m_G, 0.0]
    k_f = (mu * math.cos(th) - math.sin(th)) / (math.cos(th) + mu * math.sin(th))

    OQ = {1: [l / 2, w / 2, 0.0], 2: [-l / 2, w / 2, 0.0], 3: [l / 2, -w / 2, 0.0], 4: [-l / 2, -w / 2, 0.0]}
    R_th = rot_y(-th)  # §3.2: the slope / body rotation (φ ≡ θ, §4.5)

    # §4.3 initial pose
    a0, b0 = math.radians(45.0), math.radians(-90.0)
    h0 = L1 * math.cos(a0) + L2 * math.cos(a0 + b0)
    x_qp0 = -L1 * math.sin(a0) - L2 * math.sin(a0 + b0)
    O0 = mat_vec(R_th, [0.0, 0.0, h0])
    feet0 = {i: mat_vec(R_th, [OQ[i][0] + x_qp0, OQ[i][1], 0.0]) for i in (1, 2, 3, 4)}

    # §4.4–§4.6 plan
    stages = []
    O_s = O0
    feet = dict(feet0)
    for k, (name, s, sup) in enumerate(STAGES, start=1):
        verts = [(feet[i][0], feet[i][1]) for i in sup]
        order = ccw(verts)
        V = [verts[o] for o in order]
        y0 = O_s[1]
        ab = []
        for e in range(3):
            A, B = V[e], V[(e + 1) % 3]
            nrm = math.hypot(B[0] - A[0], B[1] - A[1])
            ae = -(B[1] - A[1]) / nrm
            be = ((B[0] - A[0]) * (y0 - A[1]) + A[0] * (B[1] - A[1])) / nrm
            ab.append((ae, be))
        x_lo = max(-be / ae for ae, be in ab if ae > 0)
        x_hi = min(-be / ae for ae, be in ab if ae < 0)
        num = den = 0.0
        for e, e2 in ((0, 1), (1, 2), (2, 0)):
            da, db = ab[e][0] - ab[e2][0], ab[e][1] - ab[e2][1]
            num += da * db
            den += da * da
        x_star = -num / den
        x_OD = min(max(x_star, x_lo), x_hi)
        psi2 = 0.0
        for e, e2 in ((0, 1), (1, 2), (2, 0)):
            psi2 += ((ab[e][0] - ab[e2][0]) * x_OD + (ab[e][1] - ab[e2][1])) ** 2
        O_D = [x_OD, y0, x_OD * math.tan(th) + H / math.cos(th)]
        s_max_all = {}
        qp_F = {}
        for i in (1, 2, 3, 4):
            v = sub(mat_t_vec(R_th, sub(feet[i], O_D)), OQ[i])
            qp_F[i] = v
            s_max_all[i] = math.sqrt(L_sum ** 2 - v[2] ** 2) - v[0]
        S_max = s_max_all[s]
        S_x = k_S * S_max
        start = feet[s]
        end = add(start, mat_vec(R_th, [S_x, 0.0, 0.0]))
        tri = [(feet[i][0], feet[i][1]) for i in sup]
        stages.append({
            "index": k, "name": name, "swing_leg": s, "support_legs": list(sup),
            "body_start": O_s, "body_target": O_D, "segment": [x_lo, x_hi], "x_star": x_star,
            "objective": math.sqrt(psi2), "swing_hip_foot_F": qp_F[s], "s_max": S_max,
            "s_max_all": [s_max_all[i] for i in (1, 2, 3, 4)], "S_x": S_x,
            "foot_start": start, "foot_end": end, "incircle": incircle(tri),
            "feet": dict(feet),
        })
        feet = dict(feet)
        feet[s] = end
        O_s = O_D

    # §3.7 sampling
    n_su = round(T_su / dt)
    n_sw = round(T_sw / dt)
    n_st = n_su + n_sw
    N = 4 * n_st

    def phase_of(j: int) -> tuple[int, str, int, float]:
        """(stage, 'initial'|'support'|'swing', local sample index, local time) of sample j."""
        if j <= 0:
            return 0, "initial", 0, 0.0
        k = -(-j // n_st)
        i = j - (k - 1) * n_st
        if i <= n_su:
            return k, "support", i, i * dt
        return k, "swing", i - n_su, (i - n_su) * dt

    def swing_offset(tau: float, S: float) -> tuple[float, float]:
        """§4.9 swing path (x_L, z_L) at local swing time tau."""
        h = h_max
        if traj == "rectangle":
            if tau <= a1 * T_sw:
                return 0.0, h * quintic(tau / (a1 * T_sw))
            if tau <= (1 - a2) * T_sw:
                return S * quintic((tau - a1 * T_sw) / ((1 - a1 - a2) * T_sw)), h
            return S, h * (1.0 - quintic((tau - (1 - a2) * T_sw) / (a2 * T_sw)))
        if traj == "triangle":
            if tau <= a1 * T_sw:
                u1 = quintic(tau / (a1 * T_sw))
                return S / 2 * u1, h * u1
            u2 = quintic((tau - a1 * T_sw) / ((1 - a1) * T_sw))
            return S / 2 + S / 2 * u2, h * (1.0 - u2)
        u = quintic(tau / T_sw)
        return S / 2 * (1.0 - math.cos(math.pi * u)), h * math.sin(math.pi * u)

    def pose(j: int) -> tuple[list[float], dict[int, list[float]]]:
        """Body centre O and feet P_i at sample j (hold rule outside [0, N], §3.7)."""
        j = min(max(j, 0), N)
        k, ph, _, tau = phase_of(j)
        if ph == "initial":
            return O0, feet0
        st = stages[k - 1]
        if ph == "support":
            q = quintic(tau / T_su)
            O = add(st["body_start"], scale(sub(st["body_target"], st["body_start"]), q))
            return O, st["feet"]
        s = st["swing_leg"]
        xL, zL = swing_offset(tau, st["S_x"])
        ft = dict(st["feet"])
        ft[s] = add(st["foot_start"], mat_vec(R_th, [xL, 0.0, zL]))
        return st["body_target"], ft

    def kin(j: int) -> dict[str, Any]:
        """§4.10–§4.14 at sample j: hip-foot vectors, IK, FK, link CoMs, whole-body CoM."""
        O, ft = pose(j)
        R = R_th  # φ ≡ θ
        out = {"O": O, "P": ft, "ell": {}, "alpha": {}, "beta": {}, "Q": {}, "K": {}, "PFK": {}}
        num = add(O, mat_vec(R, pG_F))
        num = scale(num, m_G)
        for i in (1, 2, 3, 4):
            x, _, z = sub(mat_t_vec(R, sub(ft[i], O)), OQ[i])
            ell = math.sqrt(x * x + z * z)
            out["ell"][i] = ell
            c_b = max(-1.0, min(1.0, (ell * ell - L1 * L1 - L2 * L2) / (2 * L1 * L2)))
            beta = -math.acos(c_b)
            c_a = max(-1.0, min(1.0, (ell * ell + L1 * L1 - L2 * L2) / (2 * L1 * ell))) if ell > 0 else 1.0
            alpha = math.atan2(-x, -z) + math.acos(c_a)
            out["alpha"][i], out["beta"][i] = alpha, beta
            Q = add(O, mat_vec(R, OQ[i]))
            K = add(Q, mat_vec(R, [-L1 * math.sin(alpha), 0.0, -L1 * math.cos(alpha)]))
            PF = add(Q, mat_vec(R, [-L1 * math.sin(alpha) - L2 * math.sin(alpha + beta), 0.0,
                                    -L1 * math.cos(alpha) - L2 * math.cos(alpha + beta)]))
            out["Q"][i], out["K"][i], out["PFK"][i] = Q, K, PF
            num = add(num, scale(add(Q, K), m1 / 2.0))
            num = add(num, scale(add(K, PF), m2 / 2.0))
        out["pc"] = scale(num, 1.0 / M)
        return out

    # pass 2 — kinematics j = -1 .. N+1 (index j+1), reachability j = 0..N (§4.11, §4.21)
    K_ = [kin(j) for j in range(-1, N + 2)]
    r_near = max(abs(L1 - L2), 0.01)
    unreachable = None
    for j in range(0, N + 1):
        kj = K_[j + 1]
        hit = None
        for i in (1, 2, 3, 4):
            if kj["ell"][i] > L_sum + 1e-12:
                hit = (i, "too_far")
                break
        if hit is None:
            for i in (1, 2, 3, 4):
                if kj["ell"][i] < r_near:
                    hit = (i, "too_near")
                    break
        if hit is None:
            P = kj["P"]
            if P[2][0] >= P[1][0]:
                hit = (2, "feet_crossed")
            elif P[4][0] >= P[3][0]:
                hit = (4, "feet_crossed")
        if hit is not None:
            k, ph, _, _ = phase_of(j)
            unreachable = {"t_s": j * dt, "sample_index": j, "stage": k, "phase": ph,
                           "phase_label": label_of(k, ph), "leg": hit[0], "reason": hit[1],
                           "hip_foot_distance_mm": kj["ell"][hit[0]] * 1e3}
            break

    summary: dict[str, Any] = {
        "gravity_mps2": g,
        "masses_kg": {"frame_plate": m_body, "instruments": m_instr, "frame_loaded": m_G,
                      "thigh": m1, "shank": m2, "total": M},
        "leg_section_area_mm2": p["A_s"] * 1e6,
        "frame_com_F_mm": [v * 1e3 for v in pG_F],
        "friction_ratio_k_f": k_f,
        "initial": {
            "body_center_mm": mm3(O0), "pitch_deg": math.degrees(th),
            "foot_mm": [mm3(feet0[i]) for i in (1, 2, 3, 4)],
            "knee_mm": [mm3(K_[1]["K"][i]) for i in (1, 2, 3, 4)],
            "hip_mm": [mm3(K_[1]["Q"][i]) for i in (1, 2, 3, 4)],
            "alpha_deg": [math.degrees(K_[1]["alpha"][i]) for i in (1, 2, 3, 4)],
            "beta_deg": [math.degrees(K_[1]["beta"][i]) for i in (1, 2, 3, 4)],
            "com_mm": mm3(K_[1]["pc"]),
        },
        "unreachable": unreachable,
    }
    st_out = []
    for st in stages:
        st_out.append({
            "index": st["index"], "name": st["name"], "swing_leg": st["swing_leg"],
            "support_legs": st["support_legs"],
            "body_start_mm": mm3(st["body_start"]), "body_target_mm": mm3(st["body_target"]),
            "body_target_segment_mm": [st["segment"][0] * 1e3, st["segment"][1] * 1e3],
            "body_target_unclipped_x_mm": st["x_star"] * 1e3,
            "body_target_objective_mm": st["objective"] * 1e3,
            "swing_hip_foot_F_mm": mm3(st["swing_hip_foot_F"]),
            "s_max_mm": st["s_max"] * 1e3, "s_max_all_mm": [v * 1e3 for v in st["s_max_all"]],
            "step_length_mm": st["S_x"] * 1e3,
            "swing_foot_start_mm": mm3(st["foot_start"]), "swing_foot_end_mm": mm3(st["foot_end"]),
            "incircle_radius_mm": st["incircle"] * 1e3,
            "mean_margin_support_mm": None, "mean_margin_swing_mm": None,
            "min_margin_support_mm": None, "min_margin_swing_mm": None,
            "peak_abs_joint_torque_Nm": None,
        })
    summary["stages"] = st_out

    series: dict[str, list] = {key: [] for key in (
        "sample_index", "t_s", "stage", "phase", "body_center_mm", "foot_mm", "knee_mm", "hip_mm",
        "alpha_deg", "beta_deg", "com_mm", "com_acc_mm_s2", "zmp_mm", "margin_mm",
        "contact_force_B_N", "contact_force_F_N", "joint_torque_Nm")}

    if unreachable is not None:
        if want_series:
            for j in range(0, unreachable["sample_index"]):
                _kin_series(series, K_[j + 1], j, dt, phase_of(j))
        summary.update({"fell": False, "first_exit": None, "s_bar": None,
                        "peak_abs_joint_torque_Nm": None, "stability_points": 0.0})
        return {"status": "unreachable", "summary": summary, "series": series if want_series else None}

    # pass 3 — evaluation j = 0..N (§4.15–§4.25)
    lam = [[2.0, -1.0, 0.0, -1.0], [-1.0, 2.0, -1.0, 0.0], [0.0, -1.0, 2.0, -1.0], [-1.0, 0.0, -1.0, 2.0]]
    sums = {}   # (stage, phase) -> [sum σ, count, min σ]
    peaks = {}  # stage -> [[hip, knee] x4]
    first_exit = None
    cphi, sphi = math.cos(th), math.sin(th)
    for j in range(0, N + 1):
        k, ph, _, _ = phase_of(j)
        kj = K_[j + 1]
        pc, pm, pp = kj["pc"], K_[j]["pc"], K_[j + 2]["pc"]
        acc = [(pp[c] - 2.0 * pc[c] + pm[c]) / (dt * dt) for c in range(3)]
        P = kj["P"]
        if ph == "swing":
            s = stages[k - 1]["swing_leg"]
            legs_poly = list(stages[k - 1]["support_legs"])
        else:
            s = 0
            legs_poly = list(QUAD)
        # §4.15 ZMP (z_z = 0) and lift-off
        den = acc[2] + g
        zmp = None
        sigma = None
        if den > 0.0:
            xz = pc[0] - pc[2] * acc[0] / den
            yz = pc[1] - pc[2] * acc[1] / den
            zmp = [xz, yz, 0.0]
            pts = [(P[i][0], P[i][1]) for i in legs_poly]
            poly = [pts[o] for o in ccw(pts)]
            sigma = signed_margin(poly, xz, yz)
        # §4.23 / §4.24 vertical forces
        fz = {1: 0.0, 2: 0.0, 3: 0.0, 4: 0.0}
        Mg = M * g
        if s:
            sup = list(stages[k - 1]["support_legs"])
            A = [[1.0, 1.0, 1.0], [P[i][1] for i in sup], [P[i][0] - k_f * P[i][2] for i in sup]]
            f3 = solve(A, [Mg, pc[1] * Mg, pc[0] * Mg])
            for i, f in zip(sup, f3):
                fz[i] = f
        else:
            A = [[1.0] * 4, [P[i][1] for i in (1, 2, 3, 4)], [P[i][0] - k_f * P[i][2] for i in (1, 2, 3, 4)]]
            kkt = [[2.0 * lam[r][c] for c in range(4)] + [A[0][r], A[1][r], A[2][r]] for r in range(4)]
            kkt += [A[r] + [0.0, 0.0, 0.0] for r in range(3)]
            sol = solve(kkt, [0.0, 0.0, 0.0, 0.0, Mg, pc[1] * Mg, pc[0] * Mg])
            for i in (1, 2, 3, 4):
                fz[i] = sol[i - 1]
        fB = {i: [k_f * fz[i], 0.0, fz[i]] for i in (1, 2, 3, 4)}
        fF = {i: [fB[i][0] * cphi + fB[i][2] * sphi, 0.0, -fB[i][0] * sphi + fB[i][2] * cphi]
              for i in (1, 2, 3, 4)}
        # §4.25 Jacobian torques; §4.22 swing torques
        tau = {}
        for i in (1, 2, 3, 4):
            al, be = kj["alpha"][i], kj["beta"][i]
            if i == s:
                a_m, a_p = K_[j]["alpha"][i], K_[j + 2]["alpha"][i]
                b_m, b_p = K_[j]["beta"][i], K_[j + 2]["beta"][i]
                ad = (a_p - a_m) / (2 * dt)
                bd = (b_p - b_m) / (2 * dt)
                add_ = (a_p - 2 * al + a_m) / (dt * dt)
                bdd = (b_p - 2 * be + b_m) / (dt * dt)
                cb, sb = math.cos(be), math.sin(be)
                t1 = ((m1 * L1 ** 2 / 3 + m2 * L1 ** 2 + m2 * L1 * L2 * cb + m2 * L2 ** 2 / 3) * add_
                      + (m2 * L1 * L2 * cb / 2 + m2 * L2 ** 2 / 3) * bdd
                      - m2 * L1 * L2 * sb * ad * bd - m2 * L1 * L2 * sb * bd ** 2 / 2
                      + m1 * g * L1 * math.sin(al) / 2
                      + m2 * g * (L1 * math.sin(al) + L2 * math.sin(al + be) / 2))
                t2 = ((m2 * L2 ** 2 / 3 + m2 * L1 * L2 * cb / 2) * add_ + m2 * L2 ** 2 / 3 * bdd
                      + m2 * L1 * L2 * sb * ad ** 2 / 2 + m2 * g * L2 * math.sin(al + be) / 2)
                tau[i] = [t1, t2]
            else:
                c1 = L1 * math.cos(al) + L2 * math.cos(al + be)
                s1 = L1 * math.sin(al) + L2 * math.sin(al + be)
                fx, fzF = fF[i][0], fF[i][2]
                tau[i] = [-c1 * fx + s1 * fzF,
                          -L2 * math.cos(al + be) * fx + L2 * math.sin(al + be) * fzF]
        pk = peaks.setdefault(k, [[0.0, 0.0] for _ in range(4)])
        for i in (1, 2, 3, 4):
            pk[i - 1][0] = max(pk[i - 1][0], abs(tau[i][0]))
            pk[i - 1][1] = max(pk[i - 1][1], abs(tau[i][1]))
        if sigma is not None and k > 0:
            acc_s = sums.setdefault((k, ph), [0.0, 0, math.inf])
            acc_s[0] += sigma
            acc_s[1] += 1
            acc_s[2] = min(acc_s[2], sigma)
        if want_series:
            _kin_series(series, kj, j, dt, (k, ph, 0, 0.0))
            series["com_acc_mm_s2"].append(mm3(acc))
            series["zmp_mm"].append(None if zmp is None else mm3(zmp))
            series["margin_mm"].append(None if sigma is None else sigma * 1e3)
            series["contact_force_B_N"].append([fB[i] for i in (1, 2, 3, 4)])
            series["contact_force_F_N"].append([fF[i] for i in (1, 2, 3, 4)])
            series["joint_torque_Nm"].append([tau[i] for i in (1, 2, 3, 4)])
        if sigma is None or sigma <= 0.0:
            first_exit = {"t_s": j * dt, "sample_index": j, "stage": k, "phase": ph,
                          "phase_label": label_of(k, ph),
                          "reason": "lift_off" if sigma is None else "zmp_outside",
                          "margin_mm": None if sigma is None else sigma * 1e3,
                          "zmp_mm": None if zmp is None else mm3(zmp)}
            break

    # §4.18–§4.20 means, s̄; peaks
    for st in st_out:
        k = st["index"]
        for ph, n, key in (("support", n_su, "support"), ("swing", n_sw, "swing")):
            if (k, ph) in sums:
                tot, cnt, mn = sums[(k, ph)]
                st["min_margin_%s_mm" % key] = mn * 1e3
                if cnt == n and not (first_exit and first_exit["stage"] == k and first_exit["phase"] == ph):
                    st["mean_margin_%s_mm" % key] = tot / n * 1e3
        st["peak_abs_joint_torque_Nm"] = peaks.get(k)
    overall = [[0.0, 0.0] for _ in range(4)]
    for pk in peaks.values():
        for i in range(4):
            overall[i][0] = max(overall[i][0], pk[i][0])
            overall[i][1] = max(overall[i][1], pk[i][1])
    summary["peak_abs_joint_torque_Nm"] = overall
    summary["first_exit"] = first_exit
    summary["fell"] = first_exit is not None
    if first_exit is None:
        s_bar = sum((st["mean_margin_support_mm"] + st["mean_margin_swing_mm"]) / st["incircle_radius_mm"]
                    for st in st_out) / 8.0
        summary["s_bar"] = s_bar
        summary["stability_points"] = 40.0 * min(1.0, max(0.0, s_bar / p["s_ref"]))
        status = "completed"
    else:
        summary["s_bar"] = None
        summary["stability_points"] = 0.0
        status = "fell"
    return {"status": status, "summary": summary, "series": series if want_series else None}


def label_of(k: int, ph: str) -> str:
    """SPEC §6.3 phase label of (stage, phase)."""
    if k == 0:
        return "INIT"
    return "SU%d" % k if ph == "support" else STAGES[k - 1][0]


def mm3(v: list[float]) -> list[float]:
    return [v[0] * 1e3, v[1] * 1e3, v[2] * 1e3]


def _kin_series(series: dict[str, list], kj: dict[str, Any], j: int, dt: float, ph: tuple) -> None:
    series["sample_index"].append(j)
    series["t_s"].append(j * dt)
    series["stage"].append(ph[0])
    series["phase"].append(ph[1])
    series["body_center_mm"].append(mm3(kj["O"]))
    series["foot_mm"].append([mm3(kj["PFK"][i]) for i in (1, 2, 3, 4)])
    series["knee_mm"].append([mm3(kj["K"][i]) for i in (1, 2, 3, 4)])
    series["hip_mm"].append([mm3(kj["Q"][i]) for i in (1, 2, 3, 4)])
    series["alpha_deg"].append([math.degrees(kj["alpha"][i]) for i in (1, 2, 3, 4)])
    series["beta_deg"].append([math.degrees(kj["beta"][i]) for i in (1, 2, 3, 4)])
    series["com_mm"].append(mm3(kj["pc"]))


if __name__ == "__main__":  # pragma: no cover - manual use
    import json
    import sys

    res = run(json.load(open(sys.argv[1])), want_series=False)
    print(json.dumps({"status": res["status"], "summary": res["summary"]}, indent=1))
