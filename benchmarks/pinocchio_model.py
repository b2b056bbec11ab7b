"""A floating-base Pinocchio model of the quadruped, built from an input document (SPEC §3, §4.1).

Independent of ``quadlab``: masses come from the SPEC §2 tables via ``plain_pipeline.normalise``.
Used by ``tests/engine/test_reference_pinocchio.py`` (CoM and FK reference) and by
``benchmarks/bench_engine.py`` (the per-sample Pinocchio baseline).

Model
-----
* root: a free-flyer at O carrying the plate (uniform box l × w × d, mass m_body) and the
  instruments (point masses at the cell centres of SPEC §3.6) as one body, CoM ^F p_G;
* per leg i (1 FL, 2 BL, 3 FR, 4 BR): a revolute-Y hip at ^F OQ_i (angle α_i), a thigh (uniform
  rod of mass m1 from the hip along −Z to the knee), a revolute-Y knee at (0, 0, −L1) (angle β_i)
  and a shank (uniform rod m2 to the foot at (0, 0, −L2)).

A positive rotation about +Y maps (0, 0, −L1) to (−L1 sin α, 0, −L1 cos α): the knee moves toward
−X, as SPEC §3.3 requires. The root orientation is ^B_F R = Rot(Y, −φ) (nose-up φ, SPEC §3.2).

Configuration layout: q = [O (3, m), quaternion (x, y, z, w), α1, β1, α2, β2, α3, β3, α4, β4].
"""
from __future__ import annotations

import math
import sys
from pathlib import Path

import numpy as np
import pinocchio as pin

sys.path.insert(0, str(Path(__file__).resolve().parent))
import plain_pipeline  # noqa: E402


def build(doc: dict) -> tuple[pin.Model, dict]:
    """Build the floating-base model of a valid input document.

    Returns
    -------
    model : pinocchio.Model
    ids : dict
        ``hip_joint``, ``knee_joint`` (joint ids per leg 1..4) and ``foot_frame`` (frame ids),
        and ``masses`` (m_body, m_G, m1, m2, M) [kg].
    """
    p = plain_pipeline.normalise(doc)
    l, w, L1, L2 = p["l"], p["w"], p["L1"], p["L2"]
    d = plain_pipeline.FRAME_THICKNESS
    m_body = p["rho1"] * l * w * d
    m1 = p["rho2"] * p["A_s"] * L1
    m2 = p["rho2"] * p["A_s"] * L2

    model = pin.Model()
    root = model.addJoint(0, pin.JointModelFreeFlyer(), pin.SE3.Identity(), "root")
    body = pin.Inertia.FromBox(m_body, l, w, d)
    m_G = m_body
    for cell, key in p["layout"].items():
        m = plain_pipeline.INSTRUMENT_MASS[key]
        r, c = (cell - 1) // 3, (cell - 1) % 3
        pos = np.array([(1 - r) * l / 3.0, (1 - c) * w / 3.0, 0.0])
        body = body + pin.Inertia(m, pos, np.zeros((3, 3)))
        m_G += m
    model.appendBodyToJoint(root, body, pin.SE3.Identity())

    def rod(m: float, L: float) -> pin.Inertia:
        i = m * L * L / 12.0
        return pin.Inertia(m, np.array([0.0, 0.0, -L / 2.0]), np.diag([i, i, 1e-12 * m]))

    hips = {1: (l / 2, w / 2), 2: (-l / 2, w / 2), 3: (l / 2, -w / 2), 4: (-l / 2, -w / 2)}
    ids: dict = {"hip_joint": {}, "knee_joint": {}, "foot_frame": {}}
    for i in (1, 2, 3, 4):
        x, y = hips[i]
        hip = model.addJoint(root, pin.JointModelRY(), pin.SE3(np.eye(3), np.array([x, y, 0.0])),
                             f"hip_{i}")
        model.appendBodyToJoint(hip, rod(m1, L1), pin.SE3.Identity())
        knee = model.addJoint(hip, pin.JointModelRY(), pin.SE3(np.eye(3), np.array([0.0, 0.0, -L1])),
                              f"knee_{i}")
        model.appendBodyToJoint(knee, rod(m2, L2), pin.SE3.Identity())
        frame = pin.Frame(f"foot_{i}", knee, 0, pin.SE3(np.eye(3), np.array([0.0, 0.0, -L2])),
                          pin.FrameType.OP_FRAME)
        ids["hip_joint"][i], ids["knee_joint"][i] = hip, knee
        ids["foot_frame"][i] = model.addFrame(frame)
    model.gravity = pin.Motion(np.array([0.0, 0.0, -p["g"]]), np.zeros(3))
    ids["masses"] = {"m_body": m_body, "m_G": m_G, "m1": m1, "m2": m2, "M": m_G + 4 * (m1 + m2)}
    return model, ids


def configuration(body_center_m: np.ndarray, pitch_rad: float, alpha_rad: np.ndarray,
                  beta_rad: np.ndarray) -> np.ndarray:
    """q of one pose: O [m], pitch φ [rad] (root Rot(Y, −φ)), α, β per leg [rad], shape (15,)."""
    h = -pitch_rad / 2.0
    q = np.empty(15)
    q[:3] = body_center_m
    q[3:7] = (0.0, math.sin(h), 0.0, math.cos(h))
    q[7::2] = alpha_rad
    q[8::2] = beta_rad
    return q


def configurations(ts: dict) -> np.ndarray:
    """All q of a SPEC §6.3 time series (mm, deg), shape (n, 15)."""
    O = np.asarray(ts["body_center_mm"], dtype=float) * 1e-3
    phi = np.radians(np.asarray(ts["pitch_deg"], dtype=float))
    al = np.radians(np.asarray(ts["alpha_deg"], dtype=float))
    be = np.radians(np.asarray(ts["beta_deg"], dtype=float))
    return np.stack([configuration(O[j], phi[j], al[j], be[j]) for j in range(len(O))])


def velocities(ts: dict, dt: float) -> tuple[np.ndarray, np.ndarray]:
    """Generalised velocities and accelerations (n, 14) by central differences of the series.

    The free-flyer velocity is expressed in the root frame: v_lin = R^T Ȯ, ω_y = −φ̇.
    """
    O = np.asarray(ts["body_center_mm"], dtype=float) * 1e-3
    phi = np.radians(np.asarray(ts["pitch_deg"], dtype=float))
    joints = np.empty((len(O), 8))
    joints[:, 0::2] = np.radians(np.asarray(ts["alpha_deg"], dtype=float))
    joints[:, 1::2] = np.radians(np.asarray(ts["beta_deg"], dtype=float))

    def d1(x):
        xp = np.concatenate([x[:1], x, x[-1:]])
        return (xp[2:] - xp[:-2]) / (2 * dt)

    def d2(x):
        xp = np.concatenate([x[:1], x, x[-1:]])
        return (xp[2:] - 2 * xp[1:-1] + xp[:-2]) / (dt * dt)

    c, s = np.cos(phi), np.sin(phi)
    Od, Odd = d1(O), d2(O)
    # R = Rot(Y, -φ); R^T v = (c vx - s vz, vy, s vx + c vz)
    def rt(v):
        return np.stack([c * v[:, 0] - s * v[:, 2], v[:, 1], s * v[:, 0] + c * v[:, 2]], axis=1)

    v = np.zeros((len(O), 14))
    a = np.zeros((len(O), 14))
    v[:, :3], a[:, :3] = rt(Od), rt(Odd)
    v[:, 4], a[:, 4] = -d1(phi), -d2(phi)
    v[:, 6:], a[:, 6:] = d1(joints), d2(joints)
    return v, a
