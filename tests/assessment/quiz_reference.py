"""Independent reference answers of the numeric bank questions, from what the student SEES.

:func:`answer` takes a question's view (``assessment.present``: the printed ``parameters`` and the
``givens`` — the student's own values listed beside the question) and computes the answer with
SPEC's formulas written out by hand here (math only; nothing here calls quadlab). That is what a
student with a calculator does, so it checks at once that the engine's key is right and that the
question stands on its own (issue #9): if a question needed a value it does not show, this file
could not compute it.

:func:`example2_givens` are the values of SPEC §7.2 (Example 2) from outside the engine — its
printed inputs, hand calculations and the test vector examples/example2_centre_column.expected.json —
against which the givens themselves are checked.
"""
from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Callable

import numpy as np

EXAMPLES = Path(__file__).resolve().parents[2].parent / "shared" / "spec" / "examples"
NAME = "example2_centre_column"

# Example 2 inputs (SPEC §7.2): aluminium 900 × 600 × 5 mm plate, titanium 30 × 40 legs, L1 380, L2 420,
# θ = 10°, the Moon, arm (20 kg) cell 2, antenna (15 kg) cell 5, panel (12 kg) cell 8, H = 380 mm, μ = 0.1
RHO1, RHO2, L, W, D = 2700.0, 4730.0, 0.9, 0.6, 0.005
A_S, L1, L2, THETA, G, MU, H = 30e-3 * 40e-3, 0.38, 0.42, math.radians(10.0), 1.62, 0.1, 0.38
M_INSTR = 20.0 + 15.0 + 12.0
STABILITY_POINTS_ROUNDED = 32.9  # SPEC §7.2: P_stab = 32.908, rounded 32.9


def example2_input() -> dict:
    return json.loads((EXAMPLES / f"{NAME}.input.json").read_text())


def _expected() -> dict:
    return json.loads((EXAMPLES / f"{NAME}.expected.json").read_text())["summary"]


def example2_givens() -> dict[str, float]:
    """Symbol → value of Example 2's design values that questions list as givens (SPEC units)."""
    m_body = RHO1 * L * W * D
    m1, m2 = RHO2 * A_S * L1, RHO2 * A_S * L2
    exp = _expected()
    out = {r"\rho_1": RHO1, "l": 900.0, "w": 600.0, "d": 5.0, r"\rho_2": RHO2, "L_1": 380.0, "L_2": 420.0,
           "A_s": 1200.0, r"\theta": 10.0, r"\phi": 10.0, "g": G, "m_1": m1, "m_2": m2,
           "m_G": m_body + M_INSTR, "M_{tot}": m_body + M_INSTR + 4 * (m1 + m2),
           "k_f": (MU * math.cos(THETA) - math.sin(THETA)) / (math.cos(THETA) + MU * math.sin(THETA)),
           "T_{su}": 10.0, r"\Delta t": 0.01}
    for i, foot in enumerate(exp["initial"]["foot_mm"], start=1):
        out[f"x_{{P{i}}}(0)"], out[f"y_{{P{i}}}(0)"] = foot[0], foot[1]
    out["x_{OD,1}"] = 295.33  # SPEC §7.1/§7.2 x_OD of stage 1 (printed to 0.01 mm)
    return out


# --- reading a view ------------------------------------------------------------------------------

class View:
    """A question view's parameters (by name) and givens (by symbol)."""

    def __init__(self, view: dict) -> None:
        self.p = {p["name"]: p["value"] for p in view["parameters"]}
        self.g = {g["symbol"]: g["value"] for g in view["givens"]}

    def __getitem__(self, name: str):
        return self.p[name]


def _quintic(tau: float) -> float:
    tau = min(max(tau, 0.0), 1.0)
    return 10 * tau ** 3 - 15 * tau ** 4 + 6 * tau ** 5


def _rad(deg: float) -> float:
    return math.radians(deg)


# --- step 7 ----------------------------------------------------------------------------------------

def _m_body_resized(v: View) -> float:  # SPEC §4.1 m_body = ρ1 l w d
    g = v.g
    return g[r"\rho_1"] * (g["l"] + v["dl"]) / 1000 * (g["w"] + v["dw"]) / 1000 * g["d"] / 1000


def _m_shank_section(v: View) -> float:  # SPEC §4.1 m2 = ρ2 A_s L2, A_s = ab (§2.5)
    return v.g[r"\rho_2"] * (v["a"] * v["b"] * 1e-6) * (v.g["L_2"] + v["dL"]) / 1000


def _M_tot_density(v: View) -> float:  # SPEC §4.1 M_tot = m_G + 4ρ2 A_s (L1 + L2)
    g = v.g
    return g["m_G"] + v["mp"] + 4 * v["rho"] * g["A_s"] * 1e-6 * (g["L_1"] + g["L_2"]) / 1000


def _p_G_replaced(v: View) -> float:  # SPEC §4.2 weighted mean of the placed instruments
    c = v["comp"]
    j = int(v["cell"])
    mG, cG = v.g["m_G"], v.g[f"{{}}^F{c}_G"]
    mj, cj = v.g[f"m_{{{j}}}"], v.g[f"{{}}^F{c}_{{{j}}}"]
    return (mG * cG - mj * cj + v["m"] * cj) / (mG - mj + v["m"])


def _com_z_pose(v: View) -> float:  # SPEC §4.13–§4.14 on level ground, feet at z = 0
    g = v.g
    a, b = _rad(v["alpha"]), _rad(v["beta"])
    L1_, L2_ = g["L_1"], g["L_2"]
    h = L1_ * math.cos(a) + L2_ * math.cos(a + b)
    z_thigh = h - L1_ * math.cos(a) / 2
    z_shank = h - L1_ * math.cos(a) - L2_ * math.cos(a + b) / 2
    return (g["m_G"] * h + 4 * g["m_1"] * z_thigh + 4 * g["m_2"] * z_shank) / g["M_{tot}"]


# --- step 8 ----------------------------------------------------------------------------------------

def _O0_pose(v: View) -> float:  # SPEC §4.3 with α0', β0': h0' = L1 cos α0' + L2 cos(α0' + β0')
    g = v.g
    h = g["L_1"] * math.cos(_rad(v["alpha"])) + g["L_2"] * math.cos(_rad(v["alpha"] + v["beta"]))
    th = _rad(g[r"\theta"])
    return -h * math.sin(th) if v["comp"] == "x" else h * math.cos(th)


def _z_OD_given(v: View) -> float:  # SPEC §4.5 z_OD = x_OD tanθ + H/cosθ
    k = int(v["k"])
    th = _rad(v["theta"])
    return v.g[f"x_{{OD,{k}}}"] * math.tan(th) + v["H"] / math.cos(th)


def _S_max_shifted(v: View) -> float:  # SPEC §4.6 S_max = √((L1+L2)² − z_F²) − x_F
    k = int(v["k"])
    x = v.g[f"{{}}^Fx_{{QP,{k}}}"] - v["dx"]
    z = v.g[f"{{}}^Fz_{{QP,{k}}}"] - v["dz"]
    return math.sqrt((v.g["L_1"] + v.g["L_2"]) ** 2 - z * z) - x


def _ik(v: View) -> tuple[float, float]:  # SPEC §4.11
    x, z, L1_, L2_ = v["x"], v["z"], v.g["L_1"], v.g["L_2"]
    beta = -math.acos((x * x + z * z - L1_ * L1_ - L2_ * L2_) / (2 * L1_ * L2_))
    alpha = math.atan2(-x, -z) - math.atan2(L2_ * math.sin(beta), L1_ + L2_ * math.cos(beta))
    # FK(α, β) gives the vector back (x = −L1 sinα − L2 sin(α+β), z = −L1 cosα − L2 cos(α+β))
    assert abs(-L1_ * math.sin(alpha) - L2_ * math.sin(alpha + beta) - x) < 1e-9
    assert abs(-L1_ * math.cos(alpha) - L2_ * math.cos(alpha + beta) - z) < 1e-9
    return math.degrees(alpha), math.degrees(beta)


_HIP_SIGN = {1: (1, 1), 2: (-1, 1), 3: (1, -1), 4: (-1, -1)}  # SPEC §3.3 legs FL, BL, FR, BR


def _knee_pose(v: View) -> float:  # SPEC §4.12: K = O + Rot(Y,−φ)(^F OQ_i + ^F QK), ^F QK = (−L1 sinα, 0, −L1 cosα)
    t = _t_text_of(v)
    g = v.g
    sx, _ = _HIP_SIGN[int(v["leg"])]
    a = _rad(v["alpha"])
    fx = sx * g["l"] / 2 - g["L_1"] * math.sin(a)
    fz = -g["L_1"] * math.cos(a)
    c, s = math.cos(_rad(g[r"\phi"])), math.sin(_rad(g[r"\phi"]))
    if v["comp"] == "x":
        return g[f"x_O({t})"] + c * fx - s * fz
    return g[f"z_O({t})"] + s * fx + c * fz


def _t_text_of(v: View) -> str:
    return v.p["t_text"]


def _body_x(v: View, t: float) -> float:
    """x_O(t) in support phase k with the target δ further along the slope (SPEC §4.7–§4.8)."""
    k = int(v["k"])
    g = v.g
    x_s, x_d = g[f"x_{{O,s,{k}}}"], g[f"x_{{OD,{k}}}"] + v["delta"] * math.cos(_rad(g[r"\theta"]))
    return x_s + (x_d - x_s) * _quintic((t - g[f"t_{{su,{k}}}"]) / g["T_{su}"])


def _body_vel(v: View) -> float:  # central difference, SPEC §4.14
    t, dt = v["t"], v.g[r"\Delta t"]
    return (_body_x(v, t + dt) - _body_x(v, t - dt)) / (2 * dt)


def _body_acc(v: View) -> float:
    t, dt = v["t"], v.g[r"\Delta t"]
    return (_body_x(v, t + dt) - 2 * _body_x(v, t) + _body_x(v, t - dt)) / (dt * dt)


# --- step 10 ---------------------------------------------------------------------------------------

def _zmp(v: View) -> float:  # SPEC §4.15 point mass, g in mm/s²
    t = _t_text_of(v)
    x_c, z_c = v.g[f"x_c({t})"], v.g[f"z_c({t})"]
    return x_c - z_c * v["ax"] / (v["az"] + 1000 * v.g["g"])


def _feet0(v: View) -> np.ndarray:
    return np.array([[v.g[f"x_{{P{i}}}(0)"], v.g[f"y_{{P{i}}}(0)"]] for i in (1, 2, 3, 4)])


def _incircle(v: View) -> float:  # SPEC §4.19 Heron
    P = _feet0(v)
    tri = [P[0], P[2], np.array([v["x"], v["y"]])]
    a, b, c = (math.dist(tri[i], tri[(i + 1) % 3]) for i in range(3))
    p = (a + b + c) / 2
    return math.sqrt(p * (p - a) * (p - b) * (p - c)) / p


def _margin(v: View) -> float:  # SPEC §4.17, triangle made counter-clockwise
    P = _feet0(v)
    tri = P[[i - 1 for i in (1, 2, 3, 4) if i != int(v["leg"])]]
    a, b, c = tri
    if (b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1]) < 0:
        tri = tri[[0, 2, 1]]
    x, y = v["x"], v["y"]
    return min(((B[0] - A[0]) * (y - A[1]) - (x - A[0]) * (B[1] - A[1])) / math.dist(A, B)
               for A, B in zip(tri, np.roll(tri, -1, axis=0)))


def _s_bar(v: View) -> float:  # SPEC §4.20 with σ̄_sw,k − Δσ and r_k + Δr
    g = v.g
    return sum((g[rf"\bar\sigma_{{su,{k}}}"] + g[rf"\bar\sigma_{{sw,{k}}}"] - v["ds"]) / (g[f"r_{{{k}}}"] + v["dr"])
               for k in (1, 2, 3, 4)) / 8


# --- step 11 ---------------------------------------------------------------------------------------

def _f_z_lifted(v: View) -> float:  # SPEC §4.23, three feet: Σf = Mg, Σ y f = y_c Mg, Σ (x − k_f z) f = x_c Mg
    g = v.g
    legs = [i for i in (1, 2, 3, 4) if i != int(v["lifted"])]
    pick = lambda i, c: g[f"{c}_{{P{i}}}"]  # noqa: E731
    A = np.array([[1.0] * 3, [pick(i, "y") for i in legs], [pick(i, "x") - g["k_f"] * pick(i, "z") for i in legs]])
    Mg = g["M_{tot}"] * g["g"]
    f = np.linalg.solve(A, Mg * np.array([1.0, g["y_{c}"], g["x_{c}"]]))
    return float(f[legs.index(int(v["leg"]))])


def _tau_support(v: View) -> float:  # SPEC §4.25 τ = J^T ^F f, ^F f = R^T ^B f
    t = _t_text_of(v)
    i = int(v["leg"])
    g = v.g
    a, b = _rad(g[f"\\alpha_{i}({t})"]), _rad(g[f"\\beta_{i}({t})"])
    ph = _rad(g[r"\phi"])
    L1_, L2_ = g["L_1"] / 1000, g["L_2"] / 1000
    fx = v["fx"] * math.cos(ph) + v["fz"] * math.sin(ph)
    fz = -v["fx"] * math.sin(ph) + v["fz"] * math.cos(ph)
    if v["comp"] == r"\alpha":
        return -(L1_ * math.cos(a) + L2_ * math.cos(a + b)) * fx + (L1_ * math.sin(a) + L2_ * math.sin(a + b)) * fz
    return -L2_ * math.cos(a + b) * fx + L2_ * math.sin(a + b) * fz


def _swing(v: View) -> tuple[float, float]:  # SPEC §4.22 τ1, τ2 (errata applied)
    g = v.g
    m1, m2, L1_, L2_, gg = g["m_1"], g["m_2"], g["L_1"] / 1000, g["L_2"] / 1000, g["g"]
    a, b, ad, bd, add, bdd = _rad(v["alpha"]), _rad(v["beta"]), v["ad"], v["bd"], v["add"], v["bdd"]
    tau1 = ((m1 * L1_ ** 2 / 3 + m2 * L1_ ** 2 + m2 * L1_ * L2_ * math.cos(b) + m2 * L2_ ** 2 / 3) * add
            + (0.5 * m2 * L1_ * L2_ * math.cos(b) + m2 * L2_ ** 2 / 3) * bdd
            - m2 * L1_ * L2_ * math.sin(b) * ad * bd - 0.5 * m2 * L1_ * L2_ * math.sin(b) * bd ** 2
            + 0.5 * m1 * gg * L1_ * math.sin(a) + m2 * gg * (L1_ * math.sin(a) + 0.5 * L2_ * math.sin(a + b)))
    tau2 = ((m2 * L2_ ** 2 / 3 + 0.5 * m2 * L1_ * L2_ * math.cos(b)) * add + m2 * L2_ ** 2 / 3 * bdd
            + 0.5 * m2 * L1_ * L2_ * math.sin(b) * ad ** 2 + 0.5 * m2 * gg * L2_ * math.sin(a + b))
    return tau1, tau2


def _K(v: View, beta: float, ad: float, bd: float) -> float:  # SPEC §4.22 K1 + K2
    m1, m2, L1_, L2_ = v.g["m_1"], v.g["m_2"], v.g["L_1"] / 1000, v.g["L_2"] / 1000
    b = _rad(beta)
    return (m1 * L1_ ** 2 * ad ** 2 / 6
            + 0.5 * m2 * ((L1_ ** 2 + L2_ ** 2 / 3 + L1_ * L2_ * math.cos(b)) * ad ** 2 + L2_ ** 2 / 3 * bd ** 2
                          + (2 * L2_ ** 2 / 3 + L1_ * L2_ * math.cos(b)) * ad * bd))


HAND: dict[str, Callable[[View], float]] = {
    "m_body_resized": _m_body_resized,
    "m_shank_section": _m_shank_section,
    "M_tot_density": _M_tot_density,
    "p_G_replaced": _p_G_replaced,
    "com_z_pose": _com_z_pose,
    "O0_pose": _O0_pose,
    "z_OD_given": _z_OD_given,
    "S_max_shifted": _S_max_shifted,
    "ik_beta_given": lambda v: _ik(v)[1],
    "ik_alpha_given": lambda v: _ik(v)[0],
    "knee_pose": _knee_pose,
    "body_vel_shifted": _body_vel,
    "zmp_given_acc": _zmp,
    "incircle_point": _incircle,
    "margin_point": _margin,
    "s_bar_r_shift": _s_bar,
    "body_acc_shifted": _body_acc,
    "f_z_lifted": _f_z_lifted,
    "tau_support_given": _tau_support,
    "tau2_state": lambda v: _swing(v)[1],
    "tau1_state": lambda v: _swing(v)[0],
    "K_swing_state": lambda v: _K(v, v["beta"], v["ad"], v["bd"]),
    "work_between_states": lambda v: _K(v, v["beta2"], v["ad2"], v["bd2"]) - _K(v, v["beta1"], v["ad1"], v["bd1"]),
}


def answer(view: dict) -> float:
    """The answer of a numeric question computed by hand from its view alone (parameters, givens)."""
    v = View(view)
    for p in view["parameters"]:
        if p["name"] == "t":
            v.p["t_text"] = _printed(view, p["value"])
    return float(HAND[view["id"]](v))


def _printed(view: dict, t: float) -> str:
    """The instant as the prompt prints it (the givens' symbols carry the same text)."""
    for g in view["givens"]:
        s = g["symbol"]
        if "(" in s and not s.endswith("(0)"):
            return s[s.index("(") + 1:-1]
    return f"{t:.2f}"
