"""The MJCF model of a design: plate, instruments, eight links, eight hinges, four feet (issue 11).

Everything is written in ΣB (SPEC §3.2): the world frame of MuJoCo *is* ΣB, the slope is the
inclined plane z = x tanθ (moved down by the foot radius, so that a foot sphere centred on the
planned foot point P_i touches it), gravity is (0, 0, −g). Pure numpy and string formatting; no
``mujoco`` import here.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from quadlab.engine.design import Design
from quadlab.engine.frames import cell_centres, hip_offsets, slope_axes
from quadlab.engine.gait import BETA_0
from quadlab.engine.mass import MassProperties

LEG_NAMES = ("FL", "BL", "FR", "BR")  # legs 1..4 (SPEC §3.3)
# Exact Coulomb cones, and a few no-slip iterations: without them MuJoCo's soft friction lets a
# loaded foot creep (≈ 0.1 m per cycle on the 10° slope even with μ = 0.6 ≫ tan θ).
CONE = "elliptic"
NOSLIP_ITERATIONS = 4


@dataclass(frozen=True)
class Inertias:
    """Rigid-body data of the MJCF bodies, in each body's own frame (SI).

    Attributes
    ----------
    frame_mass : float
        m_G = plate + placed instruments [kg] (SPEC §4.1).
    frame_com : ndarray, shape (3,)
        ^F p_G [m] (SPEC §4.2).
    frame_inertia : ndarray, shape (3, 3)
        Inertia of the loaded frame about ^F p_G, axes of ΣF [kg·m²]: the plate as a uniform box
        l × w × d plus each instrument as a point mass at its cell centre.
    thigh_inertia, shank_inertia : ndarray, shape (3,)
        Principal moments (I_xx, I_yy, I_zz) of a link about its midpoint [kg·m²]; z along the
        rod, y the hinge axis (lateral, Y_F), x normal to the rod in the leg plane.
    """

    frame_mass: float
    frame_com: np.ndarray
    frame_inertia: np.ndarray
    thigh_inertia: np.ndarray
    shank_inertia: np.ndarray


def section_moments(section: dict) -> tuple[float, float, float]:
    """Area and second moments of the leg section (SPEC §2.5), input in mm, output in m², m⁴.

    For the rectangles, ``a`` (截面宽, width) lies along the hinge axis Y_F and ``b`` (截面高,
    height) in the leg plane, normal to the rod.

    Returns
    -------
    A, J_x, J_y : float
        A_s [m²], ∫x² dA (x in the leg plane) and ∫y² dA (y lateral) [m⁴].
    """
    s = {k: v * 1e-3 for k, v in section.items() if k.endswith("_mm")}
    kind = section["type"]
    if kind == "rect_solid":
        a, b = s["a_mm"], s["b_mm"]
        return a * b, a * b ** 3 / 12.0, b * a ** 3 / 12.0
    if kind == "rect_hollow":
        a1, b1, a2, b2 = s["a1_mm"], s["b1_mm"], s["a2_mm"], s["b2_mm"]
        return a1 * b1 - a2 * b2, (a1 * b1 ** 3 - a2 * b2 ** 3) / 12.0, (b1 * a1 ** 3 - b2 * a2 ** 3) / 12.0
    D1 = s["D_mm"] if kind == "circ_solid" else s["D1_mm"]
    D2 = 0.0 if kind == "circ_solid" else s["D2_mm"]
    J = math.pi * (D1 ** 4 - D2 ** 4) / 64.0
    return math.pi / 4.0 * (D1 ** 2 - D2 ** 2), J, J


def link_inertia(m: float, L: float, A: float, J_x: float, J_y: float) -> np.ndarray:
    """(I_xx, I_yy, I_zz) of a prismatic rod of mass m, length L along z, about its midpoint.

    I_yy = m (L²/12 + J_x/A) (the hinge axis), I_xx = m (L²/12 + J_y/A), I_zz = m (J_x + J_y)/A.
    The textbook rod of SPEC §4.22 is the limit J → 0 (I_c = mL²/12).
    """
    return np.array([m * (L * L / 12.0 + J_y / A), m * (L * L / 12.0 + J_x / A), m * (J_x + J_y) / A])


def inertias(d: Design, mp: MassProperties) -> Inertias:
    """The rigid-body data of the model from the design and its SPEC §4.1–§4.2 mass properties."""
    r = cell_centres(d.l, d.w) - mp.p_G_F  # instrument positions about p_G
    box = mp.m_body / 12.0 * np.diag([d.w ** 2 + d.d ** 2, d.l ** 2 + d.d ** 2, d.l ** 2 + d.w ** 2])
    r_plate = -mp.p_G_F
    inertia = box + mp.m_body * (r_plate @ r_plate * np.eye(3) - np.outer(r_plate, r_plate))
    inertia += float(np.einsum("j,jk,jk->", d.cell_mass, r, r)) * np.eye(3) - np.einsum("j,jk,jl->kl", d.cell_mass, r, r)
    A, J_x, J_y = section_moments(d.input["legs"]["section"])
    return Inertias(mp.m_G, mp.p_G_F.copy(), inertia, link_inertia(mp.m1, d.L1, A, J_x, J_y),
                    link_inertia(mp.m2, d.L2, A, J_x, J_y))


def servo_gains(d: Design, mp: MassProperties, inr: Inertias, hz: float, zeta: float) -> np.ndarray:
    """Position-servo gains and motor armature for the hip and the knee, shape (2, 3).

    Row 0 the hip, row 1 the knee; columns kp [N·m/rad], kv [N·m·s/rad], armature [kg·m²].
    Each joint is tuned as a second-order system I q̈ = kp (q_ref − q) + kv (q̇_ref − q̇) with
    natural frequency ω = 2π·hz and damping ratio ζ: kp = I ω², kv = 2 ζ I ω. I is the inertia the
    joint moves in stance, at the initial pose (α_0 = 45°, β_0 = −90°): its own links plus a third
    of the loaded frame m_G (three feet carry it in a swing) pivoting about the planted foot:

    * knee: links I_yy,2 + m2 (L2/2)², body (m_G/3) L2²;
    * hip: links I_yy,1 + m1 (L1/2)² + I_yy,2 + m2 |QC_2|², body (m_G/3) |QP|², with C_2 the shank
      midpoint, |QC_2|² = L1² + L2²/4 + L1 L2 cos β_0 and |QP|² = L1² + L2² + 2 L1 L2 cos β_0.

    The body term is also the joint's armature (the reflected rotor inertia of a geared motor):
    without it a light leg carrying a heavy plate meets the ground with the inertia of the leg
    alone, MuJoCo's soft contact is then soft against the plate, and the robot bounces (§7.3 on
    Earth hops with a 10 Hz servo). With it the swing leg still tracks at ω (kp and I scale alike).
    """
    cb = math.cos(BETA_0)
    share = mp.m_G / 3.0
    qc2_sq = d.L1 ** 2 + (d.L2 / 2.0) ** 2 + d.L1 * d.L2 * cb
    qp_sq = d.L1 ** 2 + d.L2 ** 2 + 2.0 * d.L1 * d.L2 * cb
    links = np.array([inr.thigh_inertia[1] + mp.m1 * (d.L1 / 2.0) ** 2 + inr.shank_inertia[1] + mp.m2 * qc2_sq,
                      inr.shank_inertia[1] + mp.m2 * (d.L2 / 2.0) ** 2])
    body = share * np.array([qp_sq, d.L2 ** 2])
    I = links + body
    w = 2.0 * math.pi * hz
    return np.stack([I * w * w, 2.0 * zeta * I * w, body], axis=-1)


def _f(x) -> str:
    return " ".join(repr(float(v)) for v in np.atleast_1d(x))


def _quat_y(angle: float) -> str:
    """MuJoCo quaternion (w x y z) of Rot(Y, angle)."""
    return _f([math.cos(angle / 2.0), 0.0, math.sin(angle / 2.0), 0.0])


def mjcf(d: Design, mp: MassProperties, *, mu: float, g: float, O0: np.ndarray, physics_dt: float,
         gains: np.ndarray, foot_radius: float, torque_limit: float | None = None) -> str:
    """The MJCF text of the design standing in its initial pose (SPEC §4.3).

    Parameters
    ----------
    mu : float
        Foot–ground friction coefficient [-] (sliding friction of a condim-3 point contact).
    g : float
        Gravity [m/s²].
    O0 : ndarray, shape (3,)
        Initial body centre in ΣB [m]; the plate is pitched φ = θ (Rot(Y, −θ)).
    physics_dt : float
        MuJoCo time step [s].
    gains : ndarray, shape (2, 2)
        (kp [N·m/rad], kv [N·m·s/rad]) of the hip (row 0) and the knee (row 1).
    foot_radius : float
        Radius of the foot spheres [m].
    torque_limit : float or None
        |τ| bound of every motor [N·m]; None for unlimited.
    """
    inr = inertias(d, mp)
    _, _, n_hat = slope_axes(d.theta)
    OQ = hip_offsets(d.l, d.w)
    I = inr.frame_inertia
    full = _f([I[0, 0], I[1, 1], I[2, 2], I[0, 1], I[0, 2], I[1, 2]])
    rad = max(0.5 * math.sqrt(d.A_s / math.pi), 0.002)  # drawing only: the links do not collide
    limit = "" if torque_limit is None else f' forcelimited="true" forcerange="{-torque_limit!r} {torque_limit!r}"'
    legs, acts, sens = [], [], []
    for i, name in enumerate(LEG_NAMES, start=1):
        legs.append(f"""
      <body name="thigh{i}" pos="{_f(OQ[i - 1])}">
        <joint name="hip{i}" type="hinge" axis="0 1 0" armature="{float(gains[0, 2])!r}"/>
        <inertial pos="0 0 {-d.L1 / 2.0!r}" mass="{mp.m1!r}" diaginertia="{_f(inr.thigh_inertia)}"/>
        <geom name="thigh{i}" type="capsule" fromto="0 0 0 0 0 {-d.L1!r}" size="{rad!r}" mass="0" contype="0" conaffinity="0" rgba="0.55 0.6 0.7 1"/>
        <site name="hip{i}"/>
        <body name="shank{i}" pos="0 0 {-d.L1!r}">
          <joint name="knee{i}" type="hinge" axis="0 1 0" armature="{float(gains[1, 2])!r}"/>
          <inertial pos="0 0 {-d.L2 / 2.0!r}" mass="{mp.m2!r}" diaginertia="{_f(inr.shank_inertia)}"/>
          <geom name="shank{i}" type="capsule" fromto="0 0 0 0 0 {-d.L2!r}" size="{rad!r}" mass="0" contype="0" conaffinity="0" rgba="0.5 0.55 0.65 1"/>
          <geom name="foot{i}" type="sphere" pos="0 0 {-d.L2!r}" size="{foot_radius!r}" mass="0" contype="1" conaffinity="0" condim="3" friction="{mu!r} 0 0" rgba="0.2 0.2 0.2 1"/>
          <site name="knee{i}"/>
          <site name="foot{i}" pos="0 0 {-d.L2!r}"/>
        </body>
      </body>""")
        for j, joint in enumerate(("hip", "knee")):
            acts.append(f'    <position name="{joint}{i}" joint="{joint}{i}" kp="{float(gains[j, 0])!r}" kv="{float(gains[j, 1])!r}"{limit}/>')
    for kind in ("hip", "knee", "foot"):
        sens += [f'    <framepos objtype="site" objname="{kind}{i}"/>' for i in range(1, 5)]
    sens += [f'    <contact geom1="ground" geom2="foot{i}" num="1" data="found force" reduce="netforce"/>'
             for i in range(1, 5)]
    sens.append('    <contact geom1="ground" geom2="plate" num="1" data="found" reduce="netforce"/>')
    sens += [f'    <actuatorfrc actuator="{j}{i}"/>' for i in range(1, 5) for j in ("hip", "knee")]
    sens += [f'    <jointpos joint="{j}{i}"/>' for i in range(1, 5) for j in ("hip", "knee")]
    ground = -foot_radius * n_hat
    return f"""<mujoco model="quadlab">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="{physics_dt!r}" gravity="0 0 {-g!r}" integrator="implicitfast" cone="{CONE}" noslip_iterations="{NOSLIP_ITERATIONS}"/>
  <size memory="4M"/>
  <worldbody>
    <light name="sun" directional="true" pos="0 0 5" dir="0.3 0.2 -1" diffuse="0.9 0.9 0.9"/>
    <geom name="ground" type="plane" size="0 0 1" pos="{_f(ground)}" quat="{_quat_y(-d.theta)}" contype="0" conaffinity="1" condim="3" friction="{mu!r} 0 0" rgba="0.8 0.78 0.72 1"/>
    <body name="frame" pos="{_f(O0)}" quat="{_quat_y(-d.theta)}">
      <freejoint name="frame"/>
      <inertial pos="{_f(inr.frame_com)}" mass="{inr.frame_mass!r}" fullinertia="{full}"/>
      <geom name="plate" type="box" size="{d.l / 2.0!r} {d.w / 2.0!r} {d.d / 2.0!r}" mass="0" contype="1" conaffinity="0" condim="3" rgba="0.75 0.75 0.8 1"/>
      <site name="frame"/>{"".join(legs)}
    </body>
  </worldbody>
  <actuator>
{chr(10).join(acts)}
  </actuator>
  <sensor>
    <framepos objtype="site" objname="frame"/>
    <framequat objtype="site" objname="frame"/>
{chr(10).join(sens)}
  </sensor>
</mujoco>
"""

