"""The question bank (SPEC §4.26, issue #3): formula choice and numeric fill-in.

Every numeric reference value is read from the ENGINE's result document of the student's own
design (``quadlab.simulate``) or computed by an engine function; nothing is re-derived here.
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


def _stage1(doc: dict) -> dict:
    return doc["summary"]["stages"][0]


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


def _ik_beta_stage1_deg(doc: dict) -> float:
    """β of the stage-1 swing leg at the body target, by the engine's IK (SPEC §4.11)."""
    from quadlab.engine.kinematics import inverse_kinematics

    x, _, z = (float(c) / 1000.0 for c in _stage1(doc)["swing_hip_foot_F_mm"])
    legs = doc["input"]["legs"]
    _, beta = inverse_kinematics(np.asarray(x), np.asarray(z), legs["L1_mm"] / 1000.0, legs["L2_mm"] / 1000.0)
    return float(np.degrees(beta))


# --- the bank ----------------------------------------------------------------------------------

def _numeric(id, kp, step, zh, en, unit, formula, quantity, needs="plan", recommended=None):
    return Question(id=id, knowledge_point=kp, step=step, kind="numeric", prompt_zh=zh, prompt_en=en,
                    unit=unit, formula=formula, quantity=quantity, needs=needs, recommended=recommended)


def _choice(id, kp, step, zh, en, options, recommended=None):
    return Question(id=id, knowledge_point=kp, step=step, kind="choice", prompt_zh=zh, prompt_en=en,
                    formula=options[0], options=tuple(options), recommended=recommended)


BANK: tuple[Question, ...] = (
    # ---- step 7: masses and centre of mass --------------------------------------------------
    _numeric("m_body", "com", "masses",
             "计算你的机架板质量 $m_{body}$（单位 kg）。",
             "Compute the mass $m_{body}$ of your frame plate (in kg).",
             "kg", r"m_{body}=\rho_1\,l\,w\,d",
             lambda d: _num(_summary(d)["masses_kg"]["frame_plate"]), recommended=1),
    _numeric("A_s", "com", "masses",
             "计算你所选腿截面的面积 $A_s$（单位 mm²）。",
             "Compute the area $A_s$ of your leg cross-section (in mm²).",
             "mm²", r"A_s\ \text{(SPEC §2.5, e.g. } ab \text{ or } \tfrac{\pi}{4}(D_1^2-D_2^2))",
             lambda d: _num(_summary(d)["leg_section_area_mm2"]), recommended=2),
    _numeric("m_thigh", "com", "masses",
             "计算一根大腿连杆的质量 $m_1$（单位 kg）。",
             "Compute the mass $m_1$ of one thigh link (in kg).",
             "kg", r"m_1=\rho_2 A_s L_1",
             lambda d: _num(_summary(d)["masses_kg"]["thigh"]), recommended=2),
    _numeric("m_shank", "com", "masses",
             "计算一根小腿连杆的质量 $m_2$（单位 kg）。",
             "Compute the mass $m_2$ of one shank link (in kg).",
             "kg", r"m_2=\rho_2 A_s L_2",
             lambda d: _num(_summary(d)["masses_kg"]["shank"])),
    _numeric("p_G_x", "com", "masses",
             "计算装载仪器后机架质心在 ΣF 中的坐标 ${}^Fx_G$（单位 mm）。",
             "Compute the x coordinate ${}^Fx_G$ of the loaded frame's centre of mass in ΣF (in mm).",
             "mm", r"{}^F\mathbf p_G=\frac{\sum_j m_j\,{}^F\mathbf p_j}{m_G}",
             lambda d: _num(_summary(d)["frame_com_F_mm"][0]), recommended=3),
    _numeric("p_G_y", "com", "masses",
             "计算装载仪器后机架质心在 ΣF 中的坐标 ${}^Fy_G$（单位 mm）。",
             "Compute the y coordinate ${}^Fy_G$ of the loaded frame's centre of mass in ΣF (in mm).",
             "mm", r"{}^F\mathbf p_G=\frac{\sum_j m_j\,{}^F\mathbf p_j}{m_G}",
             lambda d: _num(_summary(d)["frame_com_F_mm"][1])),
    _numeric("M_tot", "com", "masses",
             "计算机器人的总质量 $M_{tot}$（单位 kg）。",
             "Compute the total mass $M_{tot}$ of the robot (in kg).",
             "kg", r"M_{tot}=m_G+4(m_1+m_2)",
             lambda d: _num(_summary(d)["masses_kg"]["total"]), recommended=4),
    _numeric("com_z_0", "com", "masses",
             "计算初始位姿下整机质心的高度 $z_c(0)$（ΣB，单位 mm）。",
             "Compute the height $z_c(0)$ of the whole-body centre of mass in the initial pose (ΣB, in mm).",
             "mm", r"\mathbf p_c=\frac{m_G\mathbf p_G+m_1\sum_i\mathbf p_{L1,i}+m_2\sum_i\mathbf p_{L2,i}}{M_{tot}}",
             lambda d: _num(_summary(d)["initial"]["com_mm"][2])),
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
    _numeric("O0_x", "transforms", "kinematics",
             "计算斜坡上初始位姿的机身中心 $\\mathbf O(0)$ 的 $x$ 坐标（ΣB，单位 mm）。",
             "Compute the x coordinate of the initial body centre $\\mathbf O(0)$ on the slope (ΣB, in mm).",
             "mm", r"\mathbf O(0)=\mathrm{Rot}(Y,-\theta)[0,0,h_0]^T=(-h_0\sin\theta,0,h_0\cos\theta)",
             lambda d: _num(_summary(d)["initial"]["body_center_mm"][0]), recommended=6),
    _numeric("O0_z", "transforms", "kinematics",
             "计算斜坡上初始位姿的机身中心 $\\mathbf O(0)$ 的 $z$ 坐标（ΣB，单位 mm）。",
             "Compute the z coordinate of the initial body centre $\\mathbf O(0)$ on the slope (ΣB, in mm).",
             "mm", r"\mathbf O(0)=(-h_0\sin\theta,0,h_0\cos\theta),\ h_0=\tfrac{L_1+L_2}{\sqrt2}",
             lambda d: _num(_summary(d)["initial"]["body_center_mm"][2]), recommended=6),
    _numeric("knee1_z_0", "transforms", "kinematics",
             "由正运动学计算初始位姿下左前腿膝关节 $K_1$ 的 $z$ 坐标（ΣB，单位 mm）。",
             "By forward kinematics, compute the z coordinate of the front-left knee $K_1$ in the initial pose "
             "(ΣB, in mm).",
             "mm", r"\mathbf K_i=\mathbf Q_i+\mathbf R\,(-L_1\sin\alpha_i,0,-L_1\cos\alpha_i)^T",
             lambda d: _num(_summary(d)["initial"]["knee_mm"][0][2])),
    _numeric("z_OD1", "transforms", "kinematics",
             "计算第 1 阶段（BL）支撑相机身目标点的高度 $z_{OD}$（ΣB，单位 mm）。",
             "Compute the height $z_{OD}$ of the body target of stage 1 (BL) (ΣB, in mm).",
             "mm", r"z_{OD}=x_{OD}\tan\theta+\frac{H}{\cos\theta}",
             lambda d: _num(_stage1(d)["body_target_mm"][2]), recommended=7),
    _numeric("S_max1", "transforms", "kinematics",
             "计算第 1 阶段摆动腿（左后腿）的最大步长 $S_{max}$（单位 mm）。",
             "Compute the maximum step length $S_{max}$ of the stage-1 swing leg (back left) (in mm).",
             "mm", r"S_{max}=\sqrt{(L_1+L_2)^2-z_F^2}-x_F",
             lambda d: _num(_stage1(d)["s_max_mm"]), recommended=8),
    _numeric("ik_beta1", "transforms", "kinematics",
             "机身位于第 1 阶段目标点时，用逆运动学计算左后腿的膝关节角 $\\beta_2$（单位 °）。",
             "With the body at the stage-1 target, compute the knee angle $\\beta_2$ of the back-left leg by "
             "inverse kinematics (in °).",
             "°", r"\beta=-\arccos\frac{x^2+z^2-L_1^2-L_2^2}{2L_1L_2}",
             _ik_beta_stage1_deg, recommended=9),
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
    _numeric("zmp_x_0", "zmp", "stability",
             "计算初始时刻 $t=0$ 的零力矩点坐标 $x_z$（ΣB，单位 mm）。",
             "Compute the ZMP coordinate $x_z$ at $t=0$ (ΣB, in mm).",
             "mm", r"x_z=x_c-\frac{z_c\,\ddot x_c}{\ddot z_c+g}",
             lambda d: _num(_sample(d, "zmp_mm", 0)[0]), needs="run", recommended=10),
    _numeric("margin_0", "zmp", "stability",
             "计算初始时刻 $t=0$ 的稳定裕度 $\\sigma$（单位 mm）。",
             "Compute the stability margin $\\sigma$ at $t=0$ (in mm).",
             "mm", r"\sigma=\min_{\text{edges}}\frac{(B_x-A_x)(y_z-A_y)-(x_z-A_x)(B_y-A_y)}{\lVert B-A\rVert}",
             lambda d: _num(_sample(d, "margin_mm", 0)), needs="run"),
    _numeric("r_1", "zmp", "stability",
             "计算第 1 阶段支撑三角形的内切圆半径 $r_1$（单位 mm）。",
             "Compute the incircle radius $r_1$ of the stage-1 support triangle (in mm).",
             "mm", r"r=\frac{\sqrt{p(p-a)(p-b)(p-c)}}{p},\ p=\tfrac{a+b+c}{2}",
             lambda d: _num(_stage1(d)["incircle_radius_mm"]), recommended=11),
    _numeric("s_bar", "zmp", "stability",
             "由你的各相平均稳定裕度计算相对平均稳定裕度 $\\bar s$。",
             "From your phase-mean margins, compute the relative average stability margin $\\bar s$.",
             "", r"\bar s=\frac18\sum_{k=1}^{4}\frac{\bar\sigma_{su,k}+\bar\sigma_{sw,k}}{r_k}",
             lambda d: _num(_summary(d)["s_bar"]), needs="run"),
    _numeric("com_acc_x", "velocity_acceleration", "stability",
             "计算第 $j=\\lfloor n_{su}/4\\rfloor$ 个采样点（默认设置下 $t=2.50$ s）整机质心的加速度 $\\ddot x_c$（中心差分，单位 mm/s²）。",
             "Compute the centre-of-mass acceleration $\\ddot x_c$ at sample $j=\\lfloor n_{su}/4\\rfloor$ "
             "($t=2.50$ s with the default settings; central difference, in mm/s²).",
             "mm/s²", r"\ddot{\mathbf p}_c(t_j)=\frac{\mathbf p_c(t_{j+1})-2\mathbf p_c(t_j)+\mathbf p_c(t_{j-1})}{\Delta t^2}",
             lambda d: _num(_sample(d, "com_acc_mm_s2", _n(d, "T_su_s") // 4)[0]), needs="run"),
    _choice("zmp_formula", "zmp", "stability",
            "质点模型下零力矩点（支撑面 $z_z=0$）的 $x$ 坐标为：",
            "For the point-mass model, the ZMP x coordinate (support plane $z_z=0$) is:",
            (r"x_z=x_c-\frac{z_c\,\ddot x_c}{\ddot z_c+g}",
             r"x_z=x_c+\frac{z_c\,\ddot x_c}{\ddot z_c+g}",
             r"x_z=x_c-\frac{z_c\,\ddot x_c}{\ddot z_c+{}^B\mathbf g}",
             r"x_z=x_c-\frac{\ddot x_c}{g}")),
    _choice("s_bar_formula", "zmp", "stability",
            "相对平均稳定裕度 $\\bar s$ 的定义为：",
            "The relative average stability margin $\\bar s$ is:",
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
    _numeric("k_f", "virtual_work", "dynamics",
             "计算支撑足摩擦约束的系数 $k_f$（${}^Bf_x=k_f\\,{}^Bf_z$）。",
             "Compute the friction ratio $k_f$ of the support feet (${}^Bf_x=k_f\\,{}^Bf_z$).",
             "", r"k_f=\frac{\mu\cos\theta-\sin\theta}{\cos\theta+\mu\sin\theta}=\tan(\arctan\mu-\theta)",
             lambda d: _num(_summary(d)["friction_ratio_k_f"])),
    _numeric("f_z1_0", "virtual_work", "dynamics",
             "计算 $t=0$ 时左前足的竖直支反力 ${}^Bf_{1z}$（四足支撑，单位 N）。",
             "Compute the vertical contact force ${}^Bf_{1z}$ of the front-left foot at $t=0$ (four-foot support, in N).",
             "N", r"\min\,\mathbf f^T\Lambda\mathbf f\ \text{s.t.}\ A\mathbf f=M_{tot}g\,(1,y_c,x_c)^T",
             lambda d: _num(_sample(d, "contact_force_B_N", 0)[0][2]), needs="run"),
    _numeric("tau_hip1_0", "virtual_work", "dynamics",
             "由虚功原理计算 $t=0$ 时左前腿髋关节力矩 $\\tau_\\alpha=(J^T\\,{}^F\\mathbf f)_1$（单位 N·m）。",
             "By virtual work, compute the front-left hip torque $\\tau_\\alpha=(J^T\\,{}^F\\mathbf f)_1$ at $t=0$ (in N·m).",
             "N·m", r"\boldsymbol\tau=J^T\,{}^F\mathbf f",
             lambda d: _num(_sample(d, "joint_torque_Nm", 0)[0][0]), needs="run", recommended=12),
    _numeric("tau2_swing", "lagrange", "dynamics",
             "由拉格朗日方程计算第 1 阶段摆动相中点时左后腿（摆动腿）的膝关节力矩 $\\tau_2$（单位 N·m）。",
             "By the Lagrange equations, compute the knee torque $\\tau_2$ of the back-left swing leg at the middle "
             "of the stage-1 swing (in N·m).",
             "N·m", r"\tau_2=\big(\tfrac13m_2L_2^2+\tfrac12m_2L_1L_2\cos\beta\big)\ddot\alpha+\tfrac13m_2L_2^2\ddot\beta"
                    r"+\tfrac12m_2L_1L_2\sin\beta\,\dot\alpha^2+\tfrac12m_2gL_2\sin(\alpha+\beta)",
             lambda d: _num(_sample(d, "joint_torque_Nm", _n(d, "T_su_s") + _n(d, "T_sw_s") // 2)[1][1]),
             needs="run", recommended=12),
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
            (r"\sum_i \mathbf F_i\cdot\delta\mathbf r_i=0\ \text{for every virtual displacement}",
             r"\sum_i \mathbf F_i\cdot\mathbf v_i=\frac{\mathrm dT}{\mathrm dt}",
             r"\sum_i \mathbf F_i=\mathbf 0\ \text{only}",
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
            (r"\mathrm dT=\sum_i \delta W_i\ \ (\text{all forces, internal included})",
             r"\mathrm dT=\sum_i \delta W_i^{(e)}\ \ (\text{external forces only, always})",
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
