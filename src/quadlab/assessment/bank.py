"""The question bank (SPEC §4.26, issue #3): formula choice and numeric fill-in.

Every numeric question asks a quantity that no response and no screen shows before that question
is submitted (docs/decisions.md item 19): a what-if on the student's own design or a quantity at
inputs printed in the prompt. Its reference value is computed by the ENGINE (``quadlab.simulate``
on a modified copy, ``mass_properties``, ``gait.plan``/``initial_pose``, ``inverse_kinematics``,
``stability.zmp``/``support_margin``/``incircle_radius``/``s_bar``, ``dynamics.contact_forces``/
``jacobian_torques``/``swing_torques``) from the student's design; nothing is re-derived here.
Choice questions list the correct formula first; the order shown to a student is shuffled by
:func:`quadlab.assessment.selection.option_order`. Distractors are the guide's misprints of the
SPEC errata wherever one exists.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Callable

import numpy as np

KNOWLEDGE_POINTS = {
    "transforms": ("坐标变换", "coordinate transforms"),
    "com": ("质心", "centre of mass"),
    "velocity_acceleration": ("速度与加速度", "velocity and acceleration"),
    "zmp": ("零力矩点与稳定裕度", "ZMP and stability margin"),
    "kinetic_energy": ("动能定理", "kinetic-energy theorem"),
    "virtual_work": ("虚功原理", "virtual work"),
    "lagrange": ("拉格朗日方程", "Lagrange equations"),
}

# experiment step name -> number of the step in the student's flow (issue #3)
QUESTION_STEPS = {"masses": 7, "kinematics": 8, "stability": 10, "dynamics": 11}


class KeyUnavailable(LookupError):
    """The result document does not contain the quantity (the run stopped before it)."""


@dataclass(frozen=True)
class Question:
    """One bank entry.

    ``quantity`` maps the engine result document to the reference value in ``unit``
    (numeric questions); ``options`` are LaTeX formulas with the correct one first (choice).
    ``needs`` is ``"plan"`` when the value exists for every valid design, ``"run"`` when it
    needs evaluated samples (a run that did not stop early).
    """

    id: str
    knowledge_point: str
    step: str
    kind: str
    prompt_zh: str
    prompt_en: str
    formula: str
    unit: str | None = None
    options: tuple[str, ...] = ()
    quantity: Callable[[dict], float] | None = field(default=None, compare=False)
    needs: str = "plan"
    recommended: int | None = None  # SPEC §4.26 recommended item number


# --- reading the engine's document -------------------------------------------------------------

def _num(x: Any) -> float:
    if x is None:
        raise KeyUnavailable("the quantity is null in this run")
    v = float(x)
    if not np.isfinite(v):
        raise KeyUnavailable("the quantity is not finite in this run")
    return v


def _summary(doc: dict) -> dict:
    return doc["summary"]


def _sample(doc: dict, key: str, j: int) -> np.ndarray:
    """Value of ``timeseries[key]`` at sample index j (stride-independent)."""
    ts = doc.get("timeseries") or {}
    if key not in ts or "sample_index" not in ts:
        raise KeyUnavailable(f"timeseries.{key} is not in this run")
    idx = np.flatnonzero(np.asarray(ts["sample_index"]) == j)
    if idx.size == 0:
        raise KeyUnavailable(f"sample {j} was not evaluated in this run")
    value = ts[key][int(idx[0])]
    if value is None:
        raise KeyUnavailable(f"timeseries.{key} is null at sample {j}")
    return np.asarray(value, dtype=float)


def _n(doc: dict, key: str) -> int:
    """Samples per phase, n = T/Δt as a rounded integer (SPEC §3.7)."""
    inp = doc["input"]
    return int(round(inp["gait"][key] / inp["dt_s"]))


# --- what-ifs on the student's design, computed by the engine -----------------------------------
# Every numeric question asks a quantity that is in no response and on no screen before its
# submission (docs/decisions.md item 19): a what-if on the student's design, or a quantity at
# inputs printed in the question. The values come from the engine's own functions.

MM = 1000.0


def _design(doc: dict):
    """The student's validated design (SI) from the result document's normalised input."""
    from quadlab.engine.inputs import validate

    design = validate(doc["input"])
    if isinstance(design, list):
        raise KeyUnavailable("the design of this result is not valid")
    return design


def _mass(doc: dict, **changes):
    """Engine mass properties of the student's design with ``changes`` (SI) applied."""
    from dataclasses import replace

    from quadlab.engine.mass import mass_properties

    return mass_properties(replace(_design(doc), **changes))


def _doubled_instruments(doc: dict):
    d = _design(doc)
    return _mass(doc, cell_mass=2.0 * d.cell_mass)


def _com_z_level(doc: dict) -> float:
    """z_c(0) [mm] of the student's robot standing on level ground (θ = 0), by quadlab.simulate."""
    import quadlab

    inp = dict(doc["input"], slope_deg=0.0, timeseries_stride=1)
    res = quadlab.simulate(inp)
    if res["status"] == "invalid_input":
        raise KeyUnavailable("the level-ground copy of the design is not valid")
    return _num(res["summary"]["initial"]["com_mm"][2])


def _initial_pose_2theta(doc: dict):
    """O(0), P_i(0) [m] of the student's robot on a slope of twice its angle (engine, SPEC §4.3)."""
    from quadlab.engine.gait import initial_pose

    d = _design(doc)
    return initial_pose(d.l, d.w, d.L1, d.L2, 2.0 * d.theta)


def _plan_lower_H(doc: dict):
    """The engine's plan with the body height H lowered by 50 mm."""
    from quadlab.engine.gait import plan

    d = _design(doc)
    return plan(d.l, d.w, d.L1, d.L2, d.theta, d.H - 0.05, d.k_S)


# the hip–foot vector of the IK questions, as fractions of L1 + L2 (printed in the prompts)
IK_VECTOR = (0.1, -0.7)


def _ik_given(doc: dict) -> tuple[float, float]:
    """(α, β) [deg] by the engine's IK at ^F QP = (0.1, 0, −0.7)(L1 + L2)."""
    from quadlab.engine.kinematics import inverse_kinematics

    d = _design(doc)
    reach = d.L1 + d.L2
    a, b = inverse_kinematics(np.asarray(IK_VECTOR[0] * reach), np.asarray(IK_VECTOR[1] * reach), d.L1, d.L2)
    return float(np.degrees(a)), float(np.degrees(b))


def _second_difference(doc: dict, key: str, j: int, comp: int, order: int) -> float:
    """First (order 1) or second (order 2) central difference of ``timeseries[key]`` at sample j."""
    from quadlab.engine.gait import central_differences

    x = np.array([_sample(doc, key, k)[comp] for k in (j - 1, j, j + 1)])
    dt = float(doc["input"]["dt_s"])
    v, a = central_differences(x, dt)
    return float((v if order == 1 else a)[0])


def _zmp_x_2g(doc: dict) -> float:
    """x_z [mm] at sample ⌊n_su/4⌋ with the student's p_c, p̈_c and twice the gravity (engine §4.15)."""
    from quadlab.engine.stability import zmp

    j = _n(doc, "T_su_s") // 4
    p_c = _sample(doc, "com_mm", j) / MM
    p_dd = _sample(doc, "com_acc_mm_s2", j) / MM
    p_z, _ = zmp(p_c[None], p_dd[None], 2.0 * float(doc["summary"]["gravity_mps2"]))
    return float(p_z[0, 0] * MM)


def _initial_feet(doc: dict) -> np.ndarray:
    return np.asarray(doc["summary"]["initial"]["foot_mm"], dtype=float) / MM


def _incircle_front_mid(doc: dict) -> float:
    """Incircle radius [mm] of the triangle P1(0), P3(0), midpoint of P2(0)P4(0) (engine §4.5)."""
    from quadlab.engine.stability import incircle_radius

    P = _initial_feet(doc)[:, :2]
    return float(incircle_radius(np.stack([P[0], P[2], 0.5 * (P[1] + P[3])])) * MM)


def _margin_lift3(doc: dict) -> float:
    """σ(0) [mm] of p_c(0) if leg 3 were lifted at t = 0 (triangle P1 P2 P4), engine §4.17."""
    from quadlab.engine.stability import support_margin

    pc = np.asarray(doc["summary"]["initial"]["com_mm"], dtype=float)[:2] / MM
    return float(support_margin(_initial_feet(doc)[None, :, :2], np.array([3]), pc[None])[0] * MM)


def _s_bar_r_plus_50(doc: dict) -> float:
    """s̄ with every incircle radius r_k 50 mm larger (engine §4.19, the student's phase means)."""
    from quadlab.engine.stability import s_bar

    if _summary(doc)["s_bar"] is None:
        raise KeyUnavailable("the walk did not complete")
    st = _summary(doc)["stages"]
    return float(s_bar(np.array([_num(s["mean_margin_support_mm"]) for s in st]),
                       np.array([_num(s["mean_margin_swing_mm"]) for s in st]),
                       np.array([s["incircle_radius_mm"] + 50.0 for s in st])))


def _three_foot_t0(doc: dict):
    """Contact forces ^B f_i [N], shape (4, 3), at t = 0 if leg 3 were lifted (engine §4.24)."""
    from quadlab.engine.dynamics import contact_forces, friction_ratio

    d = _design(doc)
    M = _mass(doc).M_tot
    pc = np.asarray(doc["summary"]["initial"]["com_mm"], dtype=float) / MM
    f = contact_forces(_initial_feet(doc)[None], np.array([3]), pc[None], M, d.g, friction_ratio(d.mu, d.theta))
    return f[0]


def _tau_hip1_three_foot(doc: dict) -> float:
    """Leg-1 hip torque [N·m] = (J^T ^F f_1)_1 for the forces of :func:`_three_foot_t0` (engine §4.25)."""
    from quadlab.engine.dynamics import force_in_F, jacobian_torques

    d = _design(doc)
    f_F = force_in_F(_three_foot_t0(doc)[None], np.array([d.theta]))[0]
    a, b = (np.radians(np.asarray(doc["summary"]["initial"][k][0], dtype=float)) for k in ("alpha_deg", "beta_deg"))
    return float(jacobian_torques(a, b, f_F[0], d.L1, d.L2)[0])


# the swing-leg state of the Lagrange and kinetic-energy questions (printed in the prompts)
SWING_STATE = dict(alpha=np.radians(30.0), beta=np.radians(-60.0), alpha_d=0.5, beta_d=0.0)
KE_STATE = dict(beta=np.radians(-90.0), alpha_d=1.0, beta_d=-1.0)


def _swing_tau(doc: dict, k: int) -> float:
    from quadlab.engine.dynamics import swing_torques

    d, mp = _design(doc), _mass(doc)
    s = SWING_STATE
    tau = swing_torques(s["alpha"], s["beta"], s["alpha_d"], s["beta_d"], 0.0, 0.0, mp.m1, mp.m2, d.L1, d.L2, d.g)
    return float(np.asarray(tau)[..., k])


def _swing_kinetic_energy(doc: dict) -> float:
    """K = ½ q̇ᵀ M(q) q̇ [J] with M(q) the engine's Lagrange mass matrix (unit accelerations, g = 0)."""
    from quadlab.engine.dynamics import swing_torques

    d, mp = _design(doc), _mass(doc)
    b = KE_STATE["beta"]
    M = np.column_stack([np.asarray(swing_torques(0.0, b, 0.0, 0.0, *acc, mp.m1, mp.m2, d.L1, d.L2, 0.0), dtype=float)
                         for acc in ((1.0, 0.0), (0.0, 1.0))])
    qd = np.array([KE_STATE["alpha_d"], KE_STATE["beta_d"]])
    return float(0.5 * qd @ M @ qd)


# --- the bank ----------------------------------------------------------------------------------

def _numeric(id, kp, step, zh, en, unit, formula, quantity, needs="plan", recommended=None):
    return Question(id=id, knowledge_point=kp, step=step, kind="numeric", prompt_zh=zh, prompt_en=en,
                    unit=unit, formula=formula, quantity=quantity, needs=needs, recommended=recommended)


def _choice(id, kp, step, zh, en, options, recommended=None):
    return Question(id=id, knowledge_point=kp, step=step, kind="choice", prompt_zh=zh, prompt_en=en,
                    formula=options[0], options=tuple(options), recommended=recommended)


BANK: tuple[Question, ...] = (
    # ---- step 7: masses and centre of mass --------------------------------------------------
    _numeric("m_body_wider", "com", "masses",
             "若机架板的材料、长度和厚度不变，宽度增加 100 mm，其质量 $m_{body}'$ 是多少（单位 kg）？",
             "If your frame plate kept its material, length and thickness but were 100 mm wider, what would its "
             "mass $m_{body}'$ be (in kg)?",
             "kg", r"m_{body}'=\rho_1\,l\,(w+0.1\ \text{m})\,d",
             lambda d: _mass(d, w=_design(d).w + 0.1).m_body, recommended=1),
    _numeric("m_thigh_longer", "com", "masses",
             "若你的大腿连杆（截面与材料不变）长 $L_1+37$ mm，其质量 $m_1'$ 是多少（单位 kg）？",
             "If your thigh link (same section and material) were $L_1+37$ mm long, what would its mass $m_1'$ be (in kg)?",
             "kg", r"m_1'=\rho_2 A_s (L_1+0.037\ \text{m})",
             lambda d: _mass(d, L1=_design(d).L1 + 0.037).m1, recommended=2),
    _numeric("M_tot_denser_legs", "com", "masses",
             "若你的腿（截面、长度不变）用密度为现材料两倍的材料制成，机器人的总质量 $M_{tot}'$ 是多少（单位 kg）？",
             "If your legs (same section and lengths) were made of a material twice as dense as yours, what would "
             "the robot's total mass $M_{tot}'$ be (in kg)?",
             "kg", r"M_{tot}'=m_G+4\cdot2\rho_2A_s(L_1+L_2)",
             lambda d: _mass(d, rho2=2.0 * _design(d).rho2).M_tot, recommended=4),
    _numeric("p_G_x_doubled", "com", "masses",
             "若你放置的每台仪器质量都加倍（位置不变），装载机架质心 ${}^Fx_G'$ 是多少（ΣF，单位 mm）？",
             "If every instrument you placed were twice as heavy (same cells), what would the loaded frame's "
             "${}^Fx_G'$ be (ΣF, in mm)?",
             "mm", r"{}^Fx_G'=\frac{\sum_j 2m_j\,{}^Fx_j}{m_{body}+\sum_j 2m_j}",
             lambda d: float(_doubled_instruments(d).p_G_F[0] * MM), recommended=3),
    _numeric("m_G_doubled", "com", "masses",
             "若你放置的每台仪器质量都加倍，装载机架的质量 $m_G'$ 是多少（单位 kg）？",
             "If every instrument you placed were twice as heavy, what would the loaded frame's mass $m_G'$ be (in kg)?",
             "kg", r"m_G'=m_{body}+\sum_j 2m_j",
             lambda d: _doubled_instruments(d).m_G),
    _numeric("com_z_level", "com", "masses",
             "若你的机器人以初始位姿（$\\alpha=45^\\circ$，$\\beta=-90^\\circ$）站在水平地面上（$\\theta=0$），"
             "整机质心高度 $z_c(0)$ 是多少（单位 mm）？",
             "If your robot stood in the initial pose ($\\alpha=45^\\circ$, $\\beta=-90^\\circ$) on level ground "
             "($\\theta=0$), what would the height $z_c(0)$ of its centre of mass be (in mm)?",
             "mm", r"\mathbf p_c=\frac{m_G\mathbf p_G+m_1\sum_i\mathbf p_{L1,i}+m_2\sum_i\mathbf p_{L2,i}}{M_{tot}}",
             _com_z_level),
    _choice("m_G_formula", "com", "masses",
            "装载仪器后机架的质量 $m_G$ 为：",
            "The mass $m_G$ of the loaded frame is:",
            (r"m_G=m_{body}+\sum_{\text{placed}} m_j",
             r"m_G=m_{body}+(m_1+m_2+m_3+m_4+m_5)",
             r"m_G=m_{body}+4(m_1+m_2)",
             r"m_G=\rho_1\,l\,w")),
    _choice("p_G_formula", "com", "masses",
            "机架（含仪器）质心在 ΣF 中的位置为：",
            "The centre of mass of the loaded frame in ΣF is:",
            (r"{}^F\mathbf p_G=\frac{\sum_j m_j\,{}^F\mathbf p_j}{m_{body}+\sum_j m_j}",
             r"{}^F\mathbf p_G=\frac{\sum_j m_j\,{}^F\mathbf p_j}{\sum_j m_j}",
             r"{}^F\mathbf p_G=\frac1{9}\sum_{j=1}^{9}{}^F\mathbf p_j",
             r"{}^F\mathbf p_G=\frac{\sum_j m_j\,{}^F\mathbf p_j}{M_{tot}}")),

    # ---- step 8: kinematics ------------------------------------------------------------------
    _numeric("O0_x_2theta", "transforms", "kinematics",
             "若坡角是你所选坡角的两倍（$2\\theta$），初始位姿的机身中心 $\\mathbf O(0)$ 的 $x$ 坐标是多少（ΣB，单位 mm）？",
             "On a slope of twice your angle ($2\\theta$), what would the x coordinate of the initial body centre "
             "$\\mathbf O(0)$ be (ΣB, in mm)?",
             "mm", r"\mathbf O(0)=\mathrm{Rot}(Y,-2\theta)[0,0,h_0]^T=(-h_0\sin2\theta,0,h_0\cos2\theta)",
             lambda d: float(_initial_pose_2theta(d)[0][0] * MM), recommended=6),
    _numeric("O0_z_2theta", "transforms", "kinematics",
             "若坡角是你所选坡角的两倍（$2\\theta$），初始位姿的机身中心 $\\mathbf O(0)$ 的 $z$ 坐标是多少（ΣB，单位 mm）？",
             "On a slope of twice your angle ($2\\theta$), what would the z coordinate of the initial body centre "
             "$\\mathbf O(0)$ be (ΣB, in mm)?",
             "mm", r"\mathbf O(0)=(-h_0\sin2\theta,0,h_0\cos2\theta),\ h_0=\tfrac{L_1+L_2}{\sqrt2}",
             lambda d: float(_initial_pose_2theta(d)[0][2] * MM), recommended=6),
    _numeric("foot1_z_2theta", "transforms", "kinematics",
             "若坡角为 $2\\theta$，初始位姿下左前足 $P_1(0)$ 的 $z$ 坐标是多少（ΣB，单位 mm）？",
             "On a slope of angle $2\\theta$, what would the z coordinate of the front-left foot $P_1(0)$ in the "
             "initial pose be (ΣB, in mm)?",
             "mm", r"\mathbf P_1(0)=\mathrm{Rot}(Y,-2\theta)\big(\tfrac l2-L_1\sin\alpha_0-L_2\sin(\alpha_0+\beta_0),\tfrac w2,0\big)^T",
             lambda d: float(_initial_pose_2theta(d)[1][0, 2] * MM)),
    _numeric("z_OD1_lower", "transforms", "kinematics",
             "若机身高度 $H$ 降低 50 mm，第 1 阶段（BL）机身目标点的高度 $z_{OD}$ 是多少（ΣB，单位 mm）？",
             "If the body height $H$ were 50 mm lower, what would the height $z_{OD}$ of the stage-1 (BL) body "
             "target be (ΣB, in mm)?",
             "mm", r"z_{OD}=x_{OD}\tan\theta+\frac{H-0.05\ \text{m}}{\cos\theta}",
             lambda d: float(_plan_lower_H(d).O_D[0, 2] * MM), recommended=7),
    _numeric("S_max1_lower", "transforms", "kinematics",
             "若机身高度 $H$ 降低 50 mm，第 1 阶段摆动腿（左后腿）的最大步长 $S_{max}$ 是多少（单位 mm）？",
             "If the body height $H$ were 50 mm lower, what would the maximum step length $S_{max}$ of the stage-1 "
             "swing leg (back left) be (in mm)?",
             "mm", r"S_{max}=\sqrt{(L_1+L_2)^2-z_F^2}-x_F",
             lambda d: float(_plan_lower_H(d).s_max[0] * MM), recommended=8),
    _numeric("ik_beta_given", "transforms", "kinematics",
             "对你的腿，髋–足向量 ${}^F\\mathbf{QP}=(0.1(L_1+L_2),\\,0,\\,-0.7(L_1+L_2))$ 时，逆运动学给出的膝关节角 $\\beta$ 是多少（单位 °）？",
             "For your legs, what knee angle $\\beta$ does inverse kinematics give for the hip-to-foot vector "
             "${}^F\\mathbf{QP}=(0.1(L_1+L_2),\\,0,\\,-0.7(L_1+L_2))$ (in °)?",
             "°", r"\beta=-\arccos\frac{x^2+z^2-L_1^2-L_2^2}{2L_1L_2}",
             lambda d: _ik_given(d)[1], recommended=9),
    _numeric("ik_alpha_given", "transforms", "kinematics",
             "对你的腿，髋–足向量 ${}^F\\mathbf{QP}=(0.1(L_1+L_2),\\,0,\\,-0.7(L_1+L_2))$ 时，髋关节角 $\\alpha$ 是多少（单位 °）？",
             "For your legs, what hip angle $\\alpha$ goes with the hip-to-foot vector "
             "${}^F\\mathbf{QP}=(0.1(L_1+L_2),\\,0,\\,-0.7(L_1+L_2))$ (in °)?",
             "°", r"\alpha=\operatorname{atan2}(-x,-z)-\operatorname{atan2}(L_2\sin\beta,\,L_1+L_2\cos\beta)",
             lambda d: _ik_given(d)[0]),
    _numeric("body_vel_x_mid", "velocity_acceleration", "kinematics",
             "计算第 1 个支撑相中点（第 $j=n_{su}/2$ 个采样点，默认设置下 $t=5.00$ s）机身中心的速度 $\\dot x_O$（ΣB，单位 mm/s）。",
             "Compute the velocity $\\dot x_O$ of the body centre at the middle of the first support phase "
             "(sample $j=n_{su}/2$, $t=5.00$ s with the default settings; ΣB, in mm/s).",
             "mm/s", r"\dot x_O=\frac{x_{OD}-x_{O}(0)}{T_{su}}\,q'(\tfrac12)=\frac{15}{8}\,\frac{x_{OD}-x_O(0)}{T_{su}}",
             lambda d: _second_difference(d, "body_center_mm", _n(d, "T_su_s") // 2, 0, 1), needs="run"),
    _choice("blend_coefficients", "velocity_acceleration", "kinematics",
            "支撑相五次多项式 $s(t)=at^5+bt^4+ct^3$（$T=T_{su}$）满足起止点速度、加速度为零，其系数为：",
            "The support-phase quintic $s(t)=at^5+bt^4+ct^3$ with $T=T_{su}$ starts and ends at rest "
            "with zero acceleration. Its coefficients are:",
            (r"a=\frac{6}{T^5},\; b=-\frac{15}{T^4},\; c=\frac{10}{T^3}",
             r"a=\frac{10}{T^5},\; b=-\frac{15}{T^4},\; c=\frac{6}{T^3}",
             r"a=\frac{6}{T^5},\; b=\frac{15}{T^4},\; c=-\frac{10}{T^3}",
             r"a=\frac{3}{T^5},\; b=-\frac{2}{T^4},\; c=0"), recommended=5),
    _choice("blend_velocity", "velocity_acceleration", "kinematics",
            "五次混合函数 $q(\\tau)=10\\tau^3-15\\tau^4+6\\tau^5$ 的速度 $q'(\\tau)$ 为：",
            "The velocity $q'(\\tau)$ of the quintic blend $q(\\tau)=10\\tau^3-15\\tau^4+6\\tau^5$ is:",
            (r"q'(\tau)=30\tau^2(1-\tau)^2",
             r"q'(\tau)=60\tau(1-\tau)(1-2\tau)",
             r"q'(\tau)=30\tau^2(1-\tau)",
             r"q'(\tau)=10\tau^2-15\tau^3+6\tau^4")),
    _choice("ellipse_path", "velocity_acceleration", "kinematics",
            "椭圆形摆动轨迹（$u=q(\\tau/T_{sw})$，步长 $S$）的前进分量为：",
            "The forward component of the ellipse swing path ($u=q(\\tau/T_{sw})$, step length $S$) is:",
            (r"x_L=\frac{S}{2}\big[1-\cos(\pi u)\big]",
             r"x_L=S\big[1-\cos(\pi u)\big]",
             r"x_L=\frac{S}{2}\sin(\pi u)",
             r"x_L=S\,u^2")),
    _choice("ik_beta_formula", "transforms", "kinematics",
            "由髋–足向量 ${}^F\\mathbf{QP}=(x,0,z)$ 求膝关节角 $\\beta$ 的正确公式是：",
            "The knee angle $\\beta$ from the hip-to-foot vector ${}^F\\mathbf{QP}=(x,0,z)$ is:",
            (r"\beta=-\arccos\frac{x^2+z^2-L_1^2-L_2^2}{2L_1L_2}",
             r"\beta=-\arccos\frac{x^2+z^2-L_2^2}{2L_1L_2}",
             r"\beta=\arccos\frac{x^2+z^2+L_1^2-L_2^2}{2L_1\sqrt{x^2+z^2}}",
             r"\beta=-\arcsin\frac{x^2+z^2-L_1^2-L_2^2}{2L_1L_2}")),
    _choice("knee_fk_formula", "transforms", "kinematics",
            "膝关节在 ΣH 中的 $z$ 坐标为：",
            "The z coordinate of the knee in ΣH is:",
            (r"{}^Fz_{K_i}=-L_1\cos\alpha_i",
             r"{}^Fz_{K_i}=-L_1\cos\beta_i",
             r"{}^Fz_{K_i}=-L_1\cos(\alpha_i+\beta_i)",
             r"{}^Fz_{K_i}=-L_1\sin\alpha_i")),
    _choice("slope_rotation", "transforms", "kinematics",
            "斜坡沿 $+X_B$ 上升、坡角为 $\\theta$ 时，机身姿态矩阵 ${}^B_F\\mathbf R$ 为：",
            "On a slope rising in $+X_B$ with angle $\\theta$, the body attitude ${}^B_F\\mathbf R$ is:",
            (r"\mathrm{Rot}(Y,-\theta)=\begin{bmatrix}\cos\theta&0&-\sin\theta\\0&1&0\\\sin\theta&0&\cos\theta\end{bmatrix}",
             r"\mathrm{Rot}(Y,\theta)=\begin{bmatrix}\cos\theta&0&\sin\theta\\0&1&0\\-\sin\theta&0&\cos\theta\end{bmatrix}",
             r"\mathrm{Rot}(X,\theta)=\begin{bmatrix}1&0&0\\0&\cos\theta&-\sin\theta\\0&\sin\theta&\cos\theta\end{bmatrix}",
             r"\mathrm{Rot}(Z,-\theta)=\begin{bmatrix}\cos\theta&\sin\theta&0\\-\sin\theta&\cos\theta&0\\0&0&1\end{bmatrix}")),
    _choice("s_max_formula", "transforms", "kinematics",
            "足端沿坡面前移直到腿伸直，最大步长为：",
            "The foot advances along the slope until the leg is straight. The maximum step length is:",
            (r"S_{max}=\sqrt{(L_1+L_2)^2-z_F^2}-x_F",
             r"S_{max}=\sqrt{(L_1+L_2)^2-z_F^2-x_F}",
             r"S_{max}=\sqrt{(L_1+L_2)^2-x_F^2}-z_F",
             r"S_{max}=(L_1+L_2)-\sqrt{x_F^2+z_F^2}")),

    # ---- step 10: stability ------------------------------------------------------------------
    _numeric("zmp_x_2g", "zmp", "stability",
             "在第 $j=\\lfloor n_{su}/4\\rfloor$ 个采样点（默认 $t=2.50$ s），用你的 $\\mathbf p_c$、$\\ddot{\\mathbf p}_c$，"
             "若重力加速度是你所选的两倍（$2g$），零力矩点的 $x_z$ 是多少（ΣB，单位 mm）？",
             "At sample $j=\\lfloor n_{su}/4\\rfloor$ ($t=2.50$ s by default), with your $\\mathbf p_c$ and "
             "$\\ddot{\\mathbf p}_c$, what would the ZMP $x_z$ be if gravity were twice yours ($2g$) (ΣB, in mm)?",
             "mm", r"x_z=x_c-\frac{z_c\,\ddot x_c}{\ddot z_c+2g}",
             _zmp_x_2g, needs="run", recommended=10),
    _numeric("incircle_front_mid", "zmp", "stability",
             "计算初始位姿下由前足 $P_1$、$P_3$ 与后足连线 $P_2P_4$ 的中点构成的三角形（水平投影）的内切圆半径（单位 mm）。",
             "Compute the incircle radius of the triangle formed by the front feet $P_1$, $P_3$ and the midpoint of "
             "the back feet $P_2P_4$ in the initial pose (horizontal projection, in mm).",
             "mm", r"r=\frac{\sqrt{p(p-a)(p-b)(p-c)}}{p},\ p=\tfrac{a+b+c}{2}",
             _incircle_front_mid, recommended=11),
    _numeric("margin_lift3", "zmp", "stability",
             "若在 $t=0$ 时抬起右前腿（3 号），质心投影 $\\mathbf p_c(0)$ 相对支撑三角形 $P_1P_2P_4$ 的稳定裕度 $\\sigma$ 是多少（单位 mm）？",
             "If the front-right leg (3) were lifted at $t=0$, what would the margin $\\sigma$ of the CoM projection "
             "$\\mathbf p_c(0)$ in the support triangle $P_1P_2P_4$ be (in mm)?",
             "mm", r"\sigma=\min_{AB}\frac{(x_B-x_A)(y-y_A)-(x-x_A)(y_B-y_A)}{\lVert B-A\rVert}",
             _margin_lift3),
    _numeric("s_bar_r_plus50", "zmp", "stability",
             "用你各阶段的平均稳定裕度，若每个内切圆半径 $r_k$ 都增大 50 mm，相对平均稳定裕度 $\\bar s'$ 是多少？",
             "With your phase-mean margins, what would the relative average stability margin $\\bar s'$ be if every "
             "incircle radius $r_k$ were 50 mm larger?",
             "", r"\bar s'=\frac18\sum_{k=1}^{4}\frac{\bar\sigma_{su,k}+\bar\sigma_{sw,k}}{r_k+50\ \text{mm}}",
             _s_bar_r_plus_50, needs="run"),
    _numeric("body_acc_x_quarter", "velocity_acceleration", "stability",
             "计算第 $j=\\lfloor n_{su}/4\\rfloor$ 个采样点（默认 $t=2.50$ s）机身中心的加速度 $\\ddot x_O$（中心差分，ΣB，单位 mm/s²）。",
             "Compute the acceleration $\\ddot x_O$ of the body centre at sample $j=\\lfloor n_{su}/4\\rfloor$ "
             "($t=2.50$ s by default; central difference, ΣB, in mm/s²).",
             "mm/s²", r"\ddot x_O(t_j)=\frac{x_O(t_{j+1})-2x_O(t_j)+x_O(t_{j-1})}{\Delta t^2}",
             lambda d: _second_difference(d, "body_center_mm", _n(d, "T_su_s") // 4, 0, 2), needs="run"),
    _choice("zmp_formula", "zmp", "stability",
            "质点模型下零力矩点（支撑面 $z_z=0$）的 $x$ 坐标为：",
            "For the point-mass model, the ZMP x coordinate (support plane $z_z=0$) is:",
            (r"x_z=x_c-\frac{z_c\,\ddot x_c}{\ddot z_c+g}",
             r"x_z=x_c+\frac{z_c\,\ddot x_c}{\ddot z_c+g}",
             r"x_z=x_c-\frac{z_c\,\ddot x_c}{\ddot z_c+{}^B\mathbf g}",
             r"x_z=x_c-\frac{\ddot x_c}{g}")),
    _choice("s_bar_formula", "zmp", "kinematics",
            "（第 10 步将显示你的 $\\bar s$。）相对平均稳定裕度 $\\bar s$ 的定义为：",
            "(Step 10 will show your $\\bar s$.) The relative average stability margin $\\bar s$ is:",
            (r"\bar s=\frac18\sum_{k=1}^{4}\frac{\bar\sigma_{su,k}+\bar\sigma_{sw,k}}{r_k}",
             r"\bar s=\frac14\sum_{k=1}^{4}\frac{\bar\sigma_{su,k}+\bar\sigma_{sw,k}}{r_k}",
             r"\bar s=\frac18\sum_{k=1}^{4}\big(\bar\sigma_{su,k}+\bar\sigma_{sw,k}\big)r_k",
             r"\bar s=\min_k\frac{\bar\sigma_{sw,k}}{r_k}")),
    _choice("margin_edges", "zmp", "stability",
            "四足支撑相的稳定裕度 $\\sigma$ 取零力矩点到哪些边的带符号距离的最小值？",
            "In a four-foot support phase, $\\sigma$ is the minimum signed distance from the ZMP to which edges?",
            (r"P_1P_2,\;P_2P_4,\;P_4P_3,\;P_3P_1",
             r"P_1P_2,\;P_1P_3,\;P_3P_4",
             r"P_1P_4,\;P_2P_3",
             r"P_1P_2,\;P_3P_4")),

    # ---- step 11: dynamics -------------------------------------------------------------------
    _numeric("f_z1_lift3", "virtual_work", "dynamics",
             "若在 $t=0$ 时抬起右前腿（3 号），三足支撑下左前足的竖直支反力 ${}^Bf_{1z}$ 是多少（单位 N）？",
             "If the front-right leg (3) were lifted at $t=0$, what would the vertical contact force ${}^Bf_{1z}$ of "
             "the front-left foot be with three feet on the ground (in N)?",
             "N", r"\sum f_i=M_{tot}g,\ \sum y_if_i=y_cM_{tot}g,\ \sum(x_i-k_fz_i)f_i=x_cM_{tot}g",
             lambda d: float(_three_foot_t0(d)[0, 2])),
    _numeric("tau_hip1_lift3", "virtual_work", "dynamics",
             "同上（$t=0$ 抬起 3 号腿），由虚功原理计算左前腿髋关节力矩 $\\tau_\\alpha=(J^T\\,{}^F\\mathbf f_1)_1$（单位 N·m）。",
             "As above (leg 3 lifted at $t=0$), compute the front-left hip torque $\\tau_\\alpha=(J^T\\,{}^F\\mathbf f_1)_1$ "
             "by virtual work (in N·m).",
             "N·m", r"\boldsymbol\tau=J^T\,{}^F\mathbf f",
             _tau_hip1_three_foot, recommended=12),
    _numeric("tau2_given", "lagrange", "dynamics",
             "你的摆动腿在 $\\alpha=30^\\circ$、$\\beta=-60^\\circ$、$\\dot\\alpha=0.5$ rad/s、$\\dot\\beta=\\ddot\\alpha=\\ddot\\beta=0$ 时，"
             "由拉格朗日方程计算膝关节力矩 $\\tau_2$（单位 N·m）。",
             "For your swing leg at $\\alpha=30^\\circ$, $\\beta=-60^\\circ$, $\\dot\\alpha=0.5$ rad/s, "
             "$\\dot\\beta=\\ddot\\alpha=\\ddot\\beta=0$, compute the knee torque $\\tau_2$ by the Lagrange equations (in N·m).",
             "N·m", r"\tau_2=\big(\tfrac13m_2L_2^2+\tfrac12m_2L_1L_2\cos\beta\big)\ddot\alpha+\tfrac13m_2L_2^2\ddot\beta"
                    r"+\tfrac12m_2L_1L_2\sin\beta\,\dot\alpha^2+\tfrac12m_2gL_2\sin(\alpha+\beta)",
             lambda d: _swing_tau(d, 1), recommended=12),
    _numeric("tau1_given", "lagrange", "dynamics",
             "同一状态（$\\alpha=30^\\circ$、$\\beta=-60^\\circ$、$\\dot\\alpha=0.5$ rad/s，其余为零），计算髋关节力矩 $\\tau_1$（单位 N·m）。",
             "In the same state ($\\alpha=30^\\circ$, $\\beta=-60^\\circ$, $\\dot\\alpha=0.5$ rad/s, the rest zero), compute the "
             "hip torque $\\tau_1$ (in N·m).",
             "N·m", r"\tau_1=\big(\tfrac12m_1+m_2\big)gL_1\sin\alpha+\tfrac12m_2gL_2\sin(\alpha+\beta)"
                    r"\ \ (\dot\beta=\ddot\alpha=\ddot\beta=0)",
             lambda d: _swing_tau(d, 0)),
    _numeric("K_swing_given", "kinetic_energy", "dynamics",
             "你的摆动腿在 $\\beta=-90^\\circ$、$\\dot\\alpha=1$ rad/s、$\\dot\\beta=-1$ rad/s 时的动能 $\\mathcal K_1+\\mathcal K_2$ 是多少（单位 J）？",
             "What is the kinetic energy $\\mathcal K_1+\\mathcal K_2$ of your swing leg at $\\beta=-90^\\circ$, "
             "$\\dot\\alpha=1$ rad/s, $\\dot\\beta=-1$ rad/s (in J)?",
             "J", r"\mathcal K=\tfrac16m_1L_1^2\dot\alpha^2+\tfrac12m_2\Big[\big(L_1^2+\tfrac{L_2^2}{3}+L_1L_2\cos\beta\big)\dot\alpha^2"
                  r"+\tfrac{L_2^2}{3}\dot\beta^2+\big(\tfrac23L_2^2+L_1L_2\cos\beta\big)\dot\alpha\dot\beta\Big]",
             _swing_kinetic_energy),
    _choice("jacobian_torque", "virtual_work", "dynamics",
            "支撑腿关节力矩与足端接触力的关系（虚功原理）为：",
            "By virtual work, the support-leg joint torques and the foot contact force are related by:",
            (r"\boldsymbol\tau=J^T\,{}^F\mathbf f",
             r"\boldsymbol\tau=J\,{}^F\mathbf f",
             r"\boldsymbol\tau=J^{-1}\,{}^F\mathbf f",
             r"\boldsymbol\tau=J^T\mathbf F\,\mathbf f_i\,\mathbf J")),
    _choice("virtual_work_principle", "virtual_work", "dynamics",
            "理想约束下静力平衡的虚功原理为：",
            "For ideal constraints, the principle of virtual work for static equilibrium states:",
            (r"\sum_i \mathbf F_i\cdot\delta\mathbf r_i=0,\quad \forall\,\delta\mathbf r_i",
             r"\sum_i \mathbf F_i\cdot\mathbf v_i=\frac{\mathrm dT}{\mathrm dt}",
             r"\sum_i \mathbf F_i=\mathbf 0",
             r"\sum_i \delta\mathbf F_i\cdot\mathbf r_i=0")),
    _choice("thigh_kinetic_energy", "kinetic_energy", "dynamics",
            "绕髋关节转动的均质大腿杆（质量 $m_1$、长 $L_1$）的动能为：",
            "The kinetic energy of the uniform thigh rod (mass $m_1$, length $L_1$) turning about the hip is:",
            (r"\mathcal K_1=\tfrac16m_1L_1^2\dot\alpha^2",
             r"\mathcal K_1=\tfrac12m_1L_1^2\dot\alpha^2",
             r"\mathcal K_1=\tfrac1{24}m_1L_1^2\dot\alpha^2",
             r"\mathcal K_1=\tfrac13m_1L_1\dot\alpha^2")),
    _choice("kinetic_energy_theorem", "kinetic_energy", "dynamics",
            "质点系动能定理（微分形式）为：",
            "The kinetic-energy theorem of a system of particles (differential form) is:",
            (r"\mathrm dT=\sum_i \delta W_i^{(e)}+\sum_i \delta W_i^{(i)}",
             r"\mathrm dT=\sum_i \delta W_i^{(e)}",
             r"T=\sum_i \mathbf F_i\cdot\mathbf r_i",
             r"\mathrm dT=\mathrm dV")),
    _choice("shank_kinetic_energy", "kinetic_energy", "dynamics",
            "小腿杆（质量 $m_2$、长 $L_2$）的动能 $\\mathcal K_2$ 为：",
            "The kinetic energy $\\mathcal K_2$ of the shank rod (mass $m_2$, length $L_2$) is:",
            (r"\tfrac12m_2\Big[\big(L_1^2+\tfrac{L_2^2}{3}+L_1L_2\cos\beta\big)\dot\alpha^2+\tfrac{L_2^2}{3}\dot\beta^2"
             r"+\big(\tfrac23L_2^2+L_1L_2\cos\beta\big)\dot\alpha\dot\beta\Big]",
             r"\tfrac12m_2\Big[\big(L_1^2+\tfrac{L_2^2}{3}\big)\dot\alpha^2+\tfrac{L_2^2}{3}\dot\beta^2\Big]",
             r"\tfrac12m_2\Big[\big(L_1^2+L_2^2+2L_1L_2\cos\beta\big)\dot\alpha^2+L_2^2\dot\beta^2\Big]",
             r"\tfrac16m_2L_2^2(\dot\alpha+\dot\beta)^2")),
    _choice("thigh_potential", "lagrange", "dynamics",
            "拉格朗日函数中大腿的势能 $\\mathcal V_1$ 为：",
            "In the Lagrangian, the potential energy $\\mathcal V_1$ of the thigh is:",
            (r"\mathcal V_1=m_1g\tfrac{L_1}{2}(1-\cos\alpha)",
             r"\mathcal V_1=m_1gL_1(1-\cos\alpha)",
             r"\mathcal V_1=m_1g\tfrac{L_1}{2}\cos\alpha",
             r"\mathcal V_1=m_1g\tfrac{L_1}{2}(1-\sin\alpha)")),
    _choice("tau1_velocity_term", "lagrange", "dynamics",
            "摆动腿髋关节力矩 $\\tau_1$ 中含 $\\dot\\beta^2$ 的项为：",
            "The term of the swing hip torque $\\tau_1$ that contains $\\dot\\beta^2$ is:",
            (r"-\tfrac12m_2L_1L_2\sin\beta\,\dot\beta^2",
             r"-\tfrac12L_1L_2\sin\beta\,\dot\beta^2",
             r"+\tfrac12m_2L_1L_2\cos\beta\,\dot\beta^2",
             r"-m_2L_1L_2\sin\beta\,\dot\beta^2")),
    _choice("lagrange_equation", "lagrange", "dynamics",
            "第二类拉格朗日方程为：",
            "Lagrange's equations of the second kind read:",
            (r"\frac{\mathrm d}{\mathrm dt}\frac{\partial\mathcal L}{\partial\dot q_k}-\frac{\partial\mathcal L}{\partial q_k}=Q_k",
             r"\frac{\mathrm d}{\mathrm dt}\frac{\partial\mathcal L}{\partial q_k}-\frac{\partial\mathcal L}{\partial\dot q_k}=Q_k",
             r"\frac{\partial\mathcal L}{\partial\dot q_k}+\frac{\partial\mathcal L}{\partial q_k}=Q_k",
             r"\frac{\mathrm d\mathcal L}{\mathrm dt}=\sum_k Q_k\dot q_k")),
)

BY_ID: dict[str, Question] = {q.id: q for q in BANK}


def reference_value(question: Question, result: dict) -> float:
    """The numeric reference value, in ``question.unit``, from the engine's result document.

    Raises
    ------
    KeyUnavailable
        If the run stopped before the quantity was evaluated.
    """
    if question.kind != "numeric" or question.quantity is None:
        raise ValueError(f"question {question.id!r} is not numeric")
    try:
        return question.quantity(result)
    except (KeyError, IndexError, TypeError) as exc:  # a missing branch of the document
        raise KeyUnavailable(f"{question.id}: {exc!r}") from exc
