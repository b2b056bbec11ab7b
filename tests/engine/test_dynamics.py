"""Tests of SPEC §4.22–§4.25 (quadlab.engine.dynamics).

Every expected value comes from outside the code under test: Pinocchio's RNEA, sympy's
Euler–Lagrange equations, finite differences, explicit rotation matrices, the balance equations
themselves, hand calculations and the printed numbers of SPEC §7.
"""
from __future__ import annotations

import math

import numpy as np
import pytest
import sympy as sp

from quadlab.engine import dynamics as dyn
from spec_examples import EXAMPLES, assert_printed

RNG = np.random.default_rng(20240611)

# Example 1/2 leg data (SPEC §7.1): titanium rect 30×40 mm, L1 = 380, L2 = 420 mm.
M1, M2, L1, L2, G_MOON = 2.1569, 2.3839, 0.380, 0.420, 1.62


# --------------------------------------------------------------------------- helpers (test-only)
def quintic(u):
    """q(u) = 10u³ − 15u⁴ + 6u⁵ and its first two u-derivatives (SPEC §4.7, written here)."""
    q = 10 * u**3 - 15 * u**4 + 6 * u**5
    dq = 30 * u**2 - 60 * u**3 + 30 * u**4
    ddq = 60 * u - 180 * u**2 + 120 * u**3
    return q, dq, ddq


def fk_qp(alpha, beta, L1, L2):
    """^F QP from the joint-angle definitions of SPEC §3.3 (independent of dyn.leg_jacobian)."""
    return np.array([-L1 * np.sin(alpha) - L2 * np.sin(alpha + beta), 0.0,
                     -L1 * np.cos(alpha) - L2 * np.cos(alpha + beta)])


def rot_y(gamma):
    c, s = math.cos(gamma), math.sin(gamma)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def random_stance(n, theta, *, rng=RNG):
    """Random uncrossed feet on the slope z = x tan(theta), a CoM above them, (n,4,3) and (n,3)."""
    w = rng.uniform(0.3, 0.8, n)
    xf = rng.uniform(0.1, 0.6, (n, 2))        # front feet x (legs 1, 3)
    xr = -rng.uniform(0.1, 0.6, (n, 2))       # rear feet x (legs 2, 4)
    x = np.stack([xf[:, 0], xr[:, 0], xf[:, 1], xr[:, 1]], axis=1)
    y = np.stack([w / 2, w / 2, -w / 2, -w / 2], axis=1)
    feet = np.stack([x, y, x * math.tan(theta)], axis=-1)
    p_c = np.stack([rng.uniform(-0.1, 0.1, n), rng.uniform(-0.1, 0.1, n),
                    rng.uniform(0.3, 0.6, n)], axis=1)
    return feet, p_c


# --------------------------------------------------------------------------- §4.23 k_f
def test_friction_ratio_k_f():
    # SPEC §8 item 10 / §7.1: mu = 0.1, theta = 10 deg -> -0.075004
    assert dyn.friction_ratio(0.1, math.radians(10.0)) == pytest.approx(-0.075004, abs=5e-7)
    for mu, th in RNG.uniform([0.0, 0.0], [1.0, 0.6], (50, 2)):
        assert dyn.friction_ratio(mu, th) == pytest.approx(math.tan(math.atan(mu) - th), rel=1e-12, abs=1e-15)
    assert dyn.friction_ratio(0.1, 0.0) == pytest.approx(0.1, rel=1e-15)


# --------------------------------------------------------------------------- §4.22 vs Pinocchio
def _pinocchio_leg(m1, m2, L1, L2):
    pin = pytest.importorskip("pinocchio")
    model = pin.Model()
    rod = lambda m, L: pin.Inertia(m, np.array([0.0, 0.0, -L / 2]),
                                   np.diag([m * L**2 / 12, m * L**2 / 12, 0.0]))
    hip = model.addJoint(0, pin.JointModelRY(), pin.SE3.Identity(), "hip")
    model.appendBodyToJoint(hip, rod(m1, L1), pin.SE3.Identity())
    knee = model.addJoint(hip, pin.JointModelRY(),
                          pin.SE3(np.eye(3), np.array([0.0, 0.0, -L1])), "knee")
    model.appendBodyToJoint(knee, rod(m2, L2), pin.SE3.Identity())
    return pin, model


def _swing_trajectory(n=201, T=10.0):
    """A whole quintic swing from (112°, −114°) to (80°, −100°) with analytic rates."""
    t = np.linspace(0.0, T, n)
    q, dq, ddq = quintic(t / T)
    a0, a1 = math.radians(112.4), math.radians(80.0)
    b0, b1 = math.radians(-114.1), math.radians(-100.0)
    # add a sinusoid so that velocities and accelerations are not proportional
    s, ds, dds = np.sin(np.pi * t / T), np.pi / T * np.cos(np.pi * t / T), -(np.pi / T) ** 2 * np.sin(np.pi * t / T)
    alpha = a0 + (a1 - a0) * q + 0.3 * s
    beta = b0 + (b1 - b0) * q - 0.5 * s
    alpha_d = (a1 - a0) * dq / T + 0.3 * ds
    beta_d = (b1 - b0) * dq / T - 0.5 * ds
    alpha_dd = (a1 - a0) * ddq / T**2 + 0.3 * dds
    beta_dd = (b1 - b0) * ddq / T**2 - 0.5 * dds
    return alpha, beta, alpha_d, beta_d, alpha_dd, beta_dd


@pytest.mark.parametrize("m1,m2,L1,L2,g,phi", [
    (M1, M2, L1, L2, G_MOON, 0.0),
    (0.42751, 0.48858, 0.35, 0.40, 9.80665, 0.0),
    (M1, M2, L1, L2, G_MOON, math.radians(10.0)),     # E2: gravity tilted by the pitch
    (1.3, 0.7, 0.25, 0.55, 3.721, math.radians(-17.0)),
])
def test_swing_torques_equal_pinocchio_rnea(m1, m2, L1, L2, g, phi):
    pin, model = _pinocchio_leg(m1, m2, L1, L2)
    # gravity in the hip frame: ^H g = (^B_F R)^T ^B g with ^B_F R = Rot(Y, -phi)
    model.gravity.linear = rot_y(-phi).T @ np.array([0.0, 0.0, -g])
    data = model.createData()
    a, b, ad, bd, add, bdd = _swing_trajectory()
    ours = dyn.swing_torques(a, b, ad, bd, add, bdd, m1, m2, L1, L2, g, phi)
    ref = np.array([pin.rnea(model, data, np.array([a[j], b[j]]), np.array([ad[j], bd[j]]),
                             np.array([add[j], bdd[j]])) for j in range(a.size)])
    assert ours.shape == (a.size, 2)
    np.testing.assert_allclose(ours, ref, rtol=0, atol=1e-10 * max(1.0, np.abs(ref).max()))


def test_swing_torques_at_rest_are_gravity_terms():
    # SPEC §8 item 8: with q_dot = q_ddot = 0 they reduce to the gravity terms
    a, b = RNG.uniform(-2, 2, 30), RNG.uniform(-2.5, 0.5, 30)
    z = np.zeros(30)
    tau = dyn.swing_torques(a, b, z, z, z, z, M1, M2, L1, L2, G_MOON)
    G1 = 0.5 * M1 * G_MOON * L1 * np.sin(a) + M2 * G_MOON * (L1 * np.sin(a) + 0.5 * L2 * np.sin(a + b))
    G2 = 0.5 * M2 * G_MOON * L2 * np.sin(a + b)
    np.testing.assert_allclose(tau, np.stack([G1, G2], -1), rtol=1e-13, atol=1e-13)
    np.testing.assert_allclose(dyn.gravity_torques(a, b, M1, M2, L1, L2, G_MOON), tau, rtol=1e-13, atol=1e-13)


# --------------------------------------------------------------------------- §4.22 / §5.2 by sympy
def _euler_lagrange(V1_override=None, with_phi=False):
    """τ = d/dt ∂L/∂q̇ − ∂L/∂q for the double pendulum built from link CoMs and rod inertias."""
    t = sp.symbols("t")
    m1, m2, L1, L2, g, phi = sp.symbols("m1 m2 L1 L2 g phi", positive=True)
    a, b = sp.Function("alpha")(t), sp.Function("beta")(t)
    # CoMs in the hip frame (SPEC §3.3 angle definitions), then in ΣB through Rot(Y, -phi)
    R = sp.Matrix([[sp.cos(phi), 0, -sp.sin(phi)], [0, 1, 0], [sp.sin(phi), 0, sp.cos(phi)]])
    if not with_phi:
        R = sp.eye(3)
    c1 = R * sp.Matrix([-L1 / 2 * sp.sin(a), 0, -L1 / 2 * sp.cos(a)])
    k = sp.Matrix([-L1 * sp.sin(a), 0, -L1 * sp.cos(a)])
    c2 = R * (k + sp.Matrix([-L2 / 2 * sp.sin(a + b), 0, -L2 / 2 * sp.cos(a + b)]))
    v1, v2 = c1.diff(t), c2.diff(t)
    K = (sp.Rational(1, 2) * m1 * v1.dot(v1) + sp.Rational(1, 2) * m1 * L1**2 / 12 * a.diff(t) ** 2
         + sp.Rational(1, 2) * m2 * v2.dot(v2) + sp.Rational(1, 2) * m2 * L2**2 / 12 * (a + b).diff(t) ** 2)
    V1 = m1 * g * c1[2] if V1_override is None else V1_override(m1, g, L1, a)
    V = V1 + m2 * g * c2[2]
    Lag = K - V
    taus = []
    for q in (a, b):
        taus.append(sp.simplify(sp.diff(sp.diff(Lag, q.diff(t)), t) - sp.diff(Lag, q)))
    ad, bd, add, bdd = sp.symbols("ad bd add bdd")
    A, B = sp.symbols("A B")
    subs = [(a.diff(t, 2), add), (b.diff(t, 2), bdd), (a.diff(t), ad), (b.diff(t), bd), (a, A), (b, B)]
    taus = [sp.expand(tau.subs(subs)) for tau in taus]
    return taus, (A, B, ad, bd, add, bdd, m1, m2, L1, L2, g, phi)


def _printed_closed_forms(sym):
    """The closed forms of SPEC §4.22 (with the E2 gravity of §5.2), typed in from the spec."""
    A, B, ad, bd, add, bdd, m1, m2, L1, L2, g, phi = sym
    tau1 = ((m1 * L1**2 / 3 + m2 * L1**2 + m2 * L1 * L2 * sp.cos(B) + m2 * L2**2 / 3) * add
            + (m2 * L1 * L2 * sp.cos(B) / 2 + m2 * L2**2 / 3) * bdd
            - m2 * L1 * L2 * sp.sin(B) * ad * bd - m2 * L1 * L2 * sp.sin(B) * bd**2 / 2
            + m1 * g * L1 * sp.sin(A - phi) / 2 + m2 * g * (L1 * sp.sin(A - phi) + L2 * sp.sin(A + B - phi) / 2))
    tau2 = ((m2 * L2**2 / 3 + m2 * L1 * L2 * sp.cos(B) / 2) * add + m2 * L2**2 / 3 * bdd
            + m2 * L1 * L2 * sp.sin(B) * ad**2 / 2 + m2 * g * L2 * sp.sin(A + B - phi) / 2)
    return tau1, tau2


@pytest.fixture(scope="module")
def el_level():
    return _euler_lagrange(with_phi=False)


@pytest.fixture(scope="module")
def el_pitched():
    return _euler_lagrange(with_phi=True)


def _check_code_against(taus, sym, phi_value):
    f = sp.lambdify(sym, taus, "numpy")
    for _ in range(20):
        A, B = RNG.uniform(-2.5, 2.5, 2)
        ad, bd, add, bdd = RNG.normal(0, 1.5, 4)
        m1, m2 = RNG.uniform(0.2, 3.0, 2)
        l1, l2 = RNG.uniform(0.2, 0.6, 2)
        g = RNG.uniform(0.1, 20.0)
        ref = np.array(f(A, B, ad, bd, add, bdd, m1, m2, l1, l2, g, phi_value), dtype=float)
        ours = dyn.swing_torques(A, B, ad, bd, add, bdd, m1, m2, l1, l2, g, phi_value)
        np.testing.assert_allclose(ours, ref, rtol=1e-12, atol=1e-12)


def test_euler_lagrange_equals_printed_closed_forms(el_level):
    taus, sym = el_level
    printed = _printed_closed_forms(sym)
    phi = sym[-1]
    for tau, pr in zip(taus, printed):
        assert sp.simplify(tau - pr.subs(phi, 0)) == 0
    _check_code_against(taus, sym, 0.0)


def test_e2_euler_lagrange_on_pitched_body(el_pitched):
    # SPEC §5.2: gravity along ΣB's −Z with the hip frame pitched by phi
    taus, sym = el_pitched
    printed = _printed_closed_forms(sym)
    for tau, pr in zip(taus, printed):
        assert sp.simplify(sp.expand_trig(tau - pr)) == 0
    _check_code_against(taus, sym, float(RNG.uniform(-0.5, 0.5)))


def test_lagrangian_thigh_potential_is_half_length(el_level):
    # Erratum G§7.3.3: the printed L uses −m1 g L1 (1 − cos α); the thigh CoM is at L1/2.
    guide_taus, sym = _euler_lagrange(V1_override=lambda m1, g, L1, a: m1 * g * L1 * (1 - sp.cos(a)))
    A, m1, g, L1 = sym[0], sym[6], sym[10], sym[8]
    correct = el_level[0]
    assert sp.simplify(guide_taus[0] - correct[0] - m1 * g * L1 * sp.sin(A) / 2) == 0
    assert sp.simplify(guide_taus[1] - correct[1]) == 0
    # The code carries the half-length term: thigh alone (m2 = 0) at rest gives ½ m1 g L1 sin α.
    alpha = 0.7
    tau = dyn.swing_torques(alpha, -0.4, 0.0, 0.0, 0.0, 0.0, M1, 0.0, L1, L2, G_MOON)
    assert tau[0] == pytest.approx(0.5 * M1 * G_MOON * L1 * math.sin(alpha), rel=1e-14)
    assert tau[0] != pytest.approx(M1 * G_MOON * L1 * math.sin(alpha), rel=1e-3)


def test_tau1_beta_dot_squared_term_has_m2(el_level):
    # Erratum G§7.3.4: the β̇² term of τ1 is −½ m2 L1 L2 sin β (the guide drops m2).
    taus, sym = el_level
    A, B, ad, bd, add, bdd, m1, m2, L1s, L2s, g, phi = sym
    coeff = sp.expand(taus[0]).coeff(bd, 2)
    assert sp.simplify(coeff + m2 * L1s * L2s * sp.sin(B) / 2) == 0
    # numerically: the part of τ1 quadratic in β̇ alone scales with m2
    beta, bdot = -1.1, 0.8
    for m2v in (0.0, 1.0, 2.5):
        t_b = dyn.swing_torques(0.3, beta, 0.0, bdot, 0.0, 0.0, M1, m2v, L1, L2, G_MOON)[0]
        t_0 = dyn.swing_torques(0.3, beta, 0.0, 0.0, 0.0, 0.0, M1, m2v, L1, L2, G_MOON)[0]
        assert (t_b - t_0) / bdot**2 == pytest.approx(-0.5 * m2v * L1 * L2 * math.sin(beta), abs=1e-14)


def test_swing_torques_finite_difference_euler_lagrange():
    # SPEC §4.22: finite-difference Euler–Lagrange of the spec's L along a trajectory, to 2e-7 N·m
    m1, m2, l1, l2, g = M1, M2, L1, L2, G_MOON

    def lag(q, qd):
        a, b = q
        ad, bd = qd
        K1 = m1 * l1**2 * ad**2 / 6
        K2 = 0.5 * m2 * ((l1**2 + l2**2 / 3 + l1 * l2 * math.cos(b)) * ad**2 + l2**2 / 3 * bd**2
                         + (2 * l2**2 / 3 + l1 * l2 * math.cos(b)) * ad * bd)
        V1 = m1 * g * l1 / 2 * (1 - math.cos(a))
        V2 = m2 * g * (l1 * (1 - math.cos(a)) + l2 / 2 * (1 - math.cos(a + b)))
        return K1 + K2 - V1 - V2

    a, b, ad, bd, add, bdd = _swing_trajectory(n=11)
    h = 1e-5
    for j in range(a.size):
        q, qd, qdd = np.array([a[j], b[j]]), np.array([ad[j], bd[j]]), np.array([add[j], bdd[j]])
        tau_ref = np.zeros(2)
        for k in range(2):
            e = np.eye(2)[k] * h
            dLdq = (lag(q + e, qd) - lag(q - e, qd)) / (2 * h)
            # d/dt ∂L/∂q̇_k along (q, q̇, q̈): directional derivative of p_k(q, q̇)
            p = lambda qq, vv: (lag(qq, vv + e) - lag(qq, vv - e)) / (2 * h)
            dt = 1e-4
            dpdt = (p(q + qd * dt + 0.5 * qdd * dt**2, qd + qdd * dt)
                    - p(q - qd * dt + 0.5 * qdd * dt**2, qd - qdd * dt)) / (2 * dt)
            tau_ref[k] = dpdt - dLdq
        ours = dyn.swing_torques(*(x[j] for x in (a, b, ad, bd, add, bdd)), m1, m2, l1, l2, g)
        np.testing.assert_allclose(ours, tau_ref, atol=2e-7)


# --------------------------------------------------------------------------- §4.23 three feet
@pytest.mark.parametrize("theta", [0.0, math.radians(10.0), math.radians(25.0)])
def test_three_foot_forces_balance(theta):
    n = 200
    feet, p_c = random_stance(n, theta)
    swing = RNG.integers(1, 5, n)
    M, g = 72.453, 1.62
    k_f = dyn.friction_ratio(0.1, theta)
    f = dyn.contact_forces(feet, swing, p_c, M, g, k_f)
    assert f.shape == (n, 4, 3)
    Mg = M * g
    fz = f[..., 2]
    assert np.all(fz[np.arange(n), swing - 1] == 0.0)
    assert np.all(f[np.arange(n), swing - 1] == 0.0)
    np.testing.assert_allclose(fz.sum(1), Mg, rtol=0, atol=1e-9 * Mg)
    # moment balances written from the guide's equations: Σ y f_z = y_c M g and
    # Σ (z_i f_ix − x_i f_iz) + x_c M g = 0
    np.testing.assert_allclose((feet[..., 1] * fz).sum(1), p_c[:, 1] * Mg, rtol=0, atol=1e-9 * Mg)
    my = (feet[..., 2] * f[..., 0] - feet[..., 0] * f[..., 2]).sum(1) + p_c[:, 0] * Mg
    np.testing.assert_allclose(my, 0.0, atol=1e-9 * Mg)
    np.testing.assert_allclose(f[..., 0], k_f * fz, rtol=1e-15, atol=0)
    assert np.all(f[..., 1] == 0.0)


def test_three_foot_forces_are_barycentric_weights():
    # SPEC §4.23 interpretation: f_i / (M g) = barycentric coordinates of (x_c, y_c) in the
    # triangle of skewed points (x_i − k_f z_i, y_i); computed here from signed areas.
    theta = math.radians(10.0)
    k_f = dyn.friction_ratio(0.1, theta)
    feet, p_c = random_stance(50, theta)
    swing = RNG.integers(1, 5, 50)
    f = dyn.contact_forces(feet, swing, p_c, 10.0, 1.62, k_f)[..., 2] / 16.2
    for j in range(50):
        legs = [i for i in range(4) if i != swing[j] - 1]
        P = np.array([[feet[j, i, 0] - k_f * feet[j, i, 2], feet[j, i, 1]] for i in legs])
        area = lambda a, b, c: (b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1])
        x = p_c[j, :2]
        tot = area(*P)
        w = [area(x, P[1], P[2]) / tot, area(P[0], x, P[2]) / tot, area(P[0], P[1], x) / tot]
        np.testing.assert_allclose(f[j, legs], w, atol=1e-12)


def test_spec_example2_forces_from_printed_inputs():
    # SPEC §7.2 at t = 2.50 (4 feet) and t = 15.00 (BL swing), from the printed (5-figure) inputs
    theta = math.radians(10.0)
    k_f = dyn.friction_ratio(0.1, theta)
    feet0 = np.array([[471.02, 300, 83.053], [-415.31, 300, -73.230],
                      [471.02, -300, 83.053], [-415.31, -300, -73.230]]) / 1e3
    feet = np.stack([feet0, feet0])
    p_c = np.array([[-50.544, 0, 479.07], [262.79, 0, 416.81]]) / 1e3
    f = dyn.contact_forces(feet, [0, 2], p_c, 72.453, 1.62, k_f)
    np.testing.assert_allclose(f[0, :, 2], [24.196, 34.491, 24.196, 34.491], rtol=2e-4)
    np.testing.assert_allclose(f[1, :, 2], [58.687, 0.0, 30.658, 28.029], rtol=2e-4)
    assert f[0, 0, 0] == pytest.approx(-1.8148, rel=2e-4)
    assert f[1, 0, 0] == pytest.approx(-4.4018, rel=2e-4)
    # E5 note: Σ f_x = k_f M g = −8.8036 N
    assert f[0, :, 0].sum() == pytest.approx(-8.8036, rel=1e-4)


# --------------------------------------------------------------------------- §4.24 four feet
@pytest.mark.parametrize("theta", [0.0, math.radians(10.0), math.radians(30.0)])
def test_four_foot_kkt_equals_nullspace(theta):
    n = 300
    feet, p_c = random_stance(n, theta)
    M, g = 60.219, 9.80665
    Mg = M * g
    k_f = dyn.friction_ratio(RNG.uniform(0, 1), theta)
    f_kkt = dyn.contact_forces(feet, np.zeros(n, int), p_c, M, g, k_f)
    f_ns = dyn.contact_forces_four_nullspace(feet, p_c, M, g, k_f)
    np.testing.assert_allclose(f_kkt, f_ns, rtol=0, atol=1e-9 * Mg)
    fz = f_kkt[..., 2]
    # the three balances hold and the objective is stationary along ker A
    A = np.stack([np.ones((n, 4)), feet[..., 1], feet[..., 0] - k_f * feet[..., 2]], axis=1)
    np.testing.assert_allclose(np.einsum("nij,nj->ni", A, fz),
                               Mg * np.stack([np.ones(n), p_c[:, 1], p_c[:, 0]], 1), atol=1e-9 * Mg)
    Lam = np.array([[2, -1, 0, -1], [-1, 2, -1, 0], [0, -1, 2, -1], [-1, 0, -1, 2]], float)
    Phi = lambda f: ((f[:, 0] - f[:, 1]) ** 2 + (f[:, 1] - f[:, 2]) ** 2
                     + (f[:, 2] - f[:, 3]) ** 2 + (f[:, 3] - f[:, 0]) ** 2)
    np.testing.assert_allclose(Phi(fz), np.einsum("ni,ij,nj->n", fz, Lam, fz), rtol=1e-12)
    for _ in range(5):  # any other solution of A f = b has a larger Phi
        nul = np.linalg.svd(A)[2][:, -1, :]
        eps = RNG.normal(0, 1.0, (n, 1))
        assert np.all(Phi(fz + eps * nul) >= Phi(fz) - 1e-9 * Mg**2)


def test_four_foot_symmetric_stance_splits_evenly():
    # hand calculation: level ground, rectangle of feet, CoM over the centre -> Mg/4 each
    feet = np.array([[[0.4, 0.3, 0], [-0.4, 0.3, 0], [0.4, -0.3, 0], [-0.4, -0.3, 0]]], float)
    f = dyn.contact_forces(feet, [0], np.array([[0.0, 0.0, 0.5]]), 10.0, 2.0, 0.1)
    np.testing.assert_allclose(f[0, :, 2], 5.0, rtol=1e-14)
    np.testing.assert_allclose(f[0, :, 0], 0.5, rtol=1e-14)


# --------------------------------------------------------------------------- §4.25
def test_force_in_F_matches_rotation_matrix():
    n = 40
    f_B = RNG.normal(0, 50, (n, 4, 3))
    phi = RNG.uniform(-0.6, 0.6, n)
    f_F = dyn.force_in_F(f_B, phi)
    for j in range(n):
        R = rot_y(-phi[j])          # ^B_F R
        np.testing.assert_allclose(f_F[j], (R.T @ f_B[j].T).T, rtol=1e-13, atol=1e-12)
    # guide's decomposition (G§7.4.1) at phi = theta
    th = 0.3
    one = dyn.force_in_F(np.array([[[2.0, 0.0, 5.0]] * 4]), np.array([th]))[0, 0]
    assert one[0] == pytest.approx(2.0 * math.cos(th) + 5.0 * math.sin(th))
    assert one[2] == pytest.approx(-2.0 * math.sin(th) + 5.0 * math.cos(th))


def test_jacobian_matches_finite_difference():
    h = 1e-6
    for _ in range(200):
        a, b = RNG.uniform(-math.pi, math.pi, 2)
        l1, l2 = RNG.uniform(0.2, 0.6, 2)
        J = dyn.leg_jacobian(a, b, l1, l2)
        Jfd = np.stack([(fk_qp(a + h, b, l1, l2) - fk_qp(a - h, b, l1, l2)) / (2 * h),
                        (fk_qp(a, b + h, l1, l2) - fk_qp(a, b - h, l1, l2)) / (2 * h)], axis=1)
        assert J.shape == (3, 2)
        np.testing.assert_allclose(J, Jfd, rtol=0, atol=1e-8)


def test_jacobian_torque_hand_check_45_minus_90():
    # SPEC §4.25: at (45°, −90°) and ^F f = (0, 0, f): τ_β = −L2 f / √2 = (r_KP × f)_y
    f = 37.0
    tau = dyn.jacobian_torques(math.radians(45), math.radians(-90), np.array([0.0, 0.0, f]), L1, L2)
    assert tau[1] == pytest.approx(-L2 * f / math.sqrt(2), rel=1e-14)
    r_KP = L2 * np.array([1 / math.sqrt(2), 0.0, -1 / math.sqrt(2)])
    assert tau[1] == pytest.approx(np.cross(r_KP, [0.0, 0.0, f])[1], rel=1e-14)
    # the hip: r_QP = knee + shank = (−L1 sin45 + L2 sin45, 0, −L1 cos45 − L2 cos45)
    r_QP = np.array([(L2 - L1) / math.sqrt(2), 0.0, -(L1 + L2) / math.sqrt(2)])
    assert tau[0] == pytest.approx(np.cross(r_QP, [0.0, 0.0, f])[1], rel=1e-14)


def test_jacobian_torques_are_moments_about_the_joints():
    # Decision §4.25: column j of J is ŷ × (P − joint_j), so J^T f = ((P − joint_j) × f)_y
    a, b = RNG.uniform(-2, 2, 50), RNG.uniform(-2.5, 0.5, 50)
    f = RNG.normal(0, 30, (50, 3))
    tau = dyn.jacobian_torques(a, b, f, L1, L2)
    for j in range(50):
        P = fk_qp(a[j], b[j], L1, L2)
        K = np.array([-L1 * math.sin(a[j]), 0.0, -L1 * math.cos(a[j])])
        np.testing.assert_allclose(tau[j], [np.cross(P, f[j])[1], np.cross(P - K, f[j])[1]],
                                   rtol=1e-12, atol=1e-12)


def test_joint_torques_select_swing_or_support():
    n = 60
    a, b = RNG.uniform(0.5, 2, (n, 4)), RNG.uniform(-2.5, -0.5, (n, 4))
    rates = [RNG.normal(0, 0.3, (n, 4)) for _ in range(4)]
    swing = RNG.integers(0, 5, n)
    f_F = RNG.normal(0, 30, (n, 4, 3))
    f_F[np.arange(n), np.maximum(swing - 1, 0)] *= (swing == 0)[:, None]   # swing foot unloaded
    tau = dyn.joint_torques(a, b, *rates, swing, f_F, M1, M2, L1, L2, G_MOON)
    assert tau.shape == (n, 4, 2)
    for j in range(n):
        for i in range(4):
            if swing[j] == i + 1:
                ref = dyn.swing_torques(a[j, i], b[j, i], *(r[j, i] for r in rates), M1, M2, L1, L2, G_MOON)
            else:
                ref = dyn.leg_jacobian(a[j, i], b[j, i], L1, L2).T @ f_F[j, i]
            np.testing.assert_allclose(tau[j, i], ref, rtol=1e-13, atol=1e-13)


# --------------------------------------------------------------------------- batched = scalar
def test_batched_equals_scalar_loop():
    n = 25
    theta = math.radians(12.0)
    k_f = dyn.friction_ratio(0.2, theta)
    feet, p_c = random_stance(n, theta)
    swing = RNG.integers(0, 5, n)
    a, b = RNG.uniform(0.5, 2, (n, 4)), RNG.uniform(-2.5, -0.5, (n, 4))
    rates = [RNG.normal(0, 0.3, (n, 4)) for _ in range(4)]
    phi = np.full(n, theta)
    f_B = dyn.contact_forces(feet, swing, p_c, 50.0, 1.62, k_f)
    f_ns = dyn.contact_forces_four_nullspace(feet, p_c, 50.0, 1.62, k_f)
    f_F = dyn.force_in_F(f_B, phi)
    tau = dyn.joint_torques(a, b, *rates, swing, f_F, M1, M2, L1, L2, G_MOON)
    G = dyn.gravity_torques(a, b, M1, M2, L1, L2, G_MOON, phi[:, None])
    S = dyn.swing_torques(a, b, *rates, M1, M2, L1, L2, G_MOON, phi[:, None])
    J = dyn.leg_jacobian(a, b, L1, L2)
    JT = dyn.jacobian_torques(a, b, f_F, L1, L2)
    for j in range(n):
        sl = slice(j, j + 1)
        np.testing.assert_array_equal(f_B[sl], dyn.contact_forces(feet[sl], swing[sl], p_c[sl], 50.0, 1.62, k_f))
        np.testing.assert_allclose(f_ns[sl], dyn.contact_forces_four_nullspace(feet[sl], p_c[sl], 50.0, 1.62, k_f),
                                   rtol=1e-14, atol=1e-12)
        np.testing.assert_array_equal(f_F[sl], dyn.force_in_F(f_B[sl], phi[sl]))
        np.testing.assert_array_equal(tau[sl], dyn.joint_torques(a[sl], b[sl], *(r[sl] for r in rates),
                                                                 swing[sl], f_F[sl], M1, M2, L1, L2, G_MOON))
        for i in range(4):
            np.testing.assert_array_equal(G[j, i], dyn.gravity_torques(a[j, i], b[j, i], M1, M2, L1, L2, G_MOON, phi[j]))
            np.testing.assert_array_equal(S[j, i], dyn.swing_torques(a[j, i], b[j, i], *(r[j, i] for r in rates),
                                                                     M1, M2, L1, L2, G_MOON, phi[j]))
            np.testing.assert_array_equal(J[j, i], dyn.leg_jacobian(a[j, i], b[j, i], L1, L2))
            np.testing.assert_allclose(JT[j, i], dyn.jacobian_torques(a[j, i], b[j, i], f_F[j, i], L1, L2),
                                       rtol=1e-15, atol=1e-15)


# --------------------------------------------------------------------------- bad shapes
def test_shape_errors_name_the_expected_shape():
    with pytest.raises(ValueError, match=r"feet_B with shape \(n, 4, 3\), got \(4, 3\)"):
        dyn.contact_forces(np.zeros((4, 3)), [0], np.zeros((1, 3)), 1.0, 1.0, 0.1)
    with pytest.raises(ValueError, match="swing_leg must lie in 0..4"):
        dyn.contact_forces(np.zeros((1, 4, 3)), [5], np.zeros((1, 3)), 1.0, 1.0, 0.1)
    with pytest.raises(ValueError, match=r"phi with shape \(2,\)"):
        dyn.force_in_F(np.zeros((2, 4, 3)), np.zeros(3))
    with pytest.raises(ValueError, match=r"beta with shape \(1, 4\)"):
        z = np.zeros((1, 4))
        dyn.joint_torques(z, np.zeros((2, 4)), z, z, z, z, [0], np.zeros((1, 4, 3)), 1, 1, 1, 1, 1)


# --------------------------------------------------------------------------- full pipeline (SPEC §7)


def _load(name):
    import json
    with open(f"{EXAMPLES}/{name}.input.json") as fh:
        inp = json.load(fh)
    with open(f"{EXAMPLES}/{name}.expected.json") as fh:
        exp = json.load(fh)
    return inp, exp


@pytest.fixture(scope="module")
def example2():
    quadlab = pytest.importorskip("quadlab")
    return quadlab.simulate(_load("example2_centre_column")[0])


def _at(doc, t):
    ts = doc["timeseries"]
    j = int(np.flatnonzero(np.isclose(np.asarray(ts["t_s"]), t, atol=1e-9))[0])
    return {k: np.asarray(v)[j] for k, v in ts.items()}


@pytest.mark.parametrize("t,f_z,f_x1,tau", [
    (2.50, [24.196, 34.491, 24.196, 34.491], -1.8148,
     [(-1.0853, -7.6456), (-1.5471, -10.899), (-1.0853, -7.6456), (-1.5471, -10.899)]),
    (15.00, [58.687, 0.0, 30.658, 28.029], -4.4018,
     [(17.603, -4.7605), (1.9455, -0.025444), (9.1959, -2.4869), (8.4074, -2.2736)]),
    (16.25, [58.687, 0.0, 31.063, 27.624], -4.4018,
     [(17.603, -4.7605), (1.3157, -0.43473), (9.3174, -2.5197), (8.2858, -2.2408)]),
])
def test_spec_7_2_time_series_samples(example2, t, f_z, f_x1, tau):
    row = _at(example2, t)
    for v, p in zip(row["contact_force_B_N"][:, 2], f_z):
        assert_printed(v, p)
    assert_printed(row["contact_force_B_N"][0, 0], f_x1)
    for i in range(4):
        for v, p in zip(row["joint_torque_Nm"][i], tau[i]):
            assert_printed(v, p)


@pytest.mark.parametrize("name", ["example1_layout1_falls", "example2_centre_column",
                                  "example3_level_earth_ellipse", "edge_unstable_initial_pose"])
def test_peak_joint_torques_equal_reference(name):
    # examples/*.expected.json: unrounded reference peaks of |tau| (SPEC §6.2), to 1e-9 relative
    quadlab = pytest.importorskip("quadlab")
    inp, exp = _load(name)
    doc = quadlab.simulate(inp)
    np.testing.assert_allclose(np.array(doc["summary"]["peak_abs_joint_torque_Nm"]),
                               np.array(exp["summary"]["peak_abs_joint_torque_Nm"]), rtol=1e-9)
