"""SPEC §4.10–§4.14: IK, FK, reachability, link and whole-body CoM."""
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from quadlab.engine import kinematics
from quadlab.engine.frames import body_rotation, hip_offsets

L1, L2 = 0.38, 0.42


def test_ik_beta_keeps_l1_squared():
    """Erratum G§5.5.5: β = −arccos((x²+z²−L1²−L2²)/2L1L2); the guide's drops −L1² (−63.10°)."""
    _, qp = kinematics.leg_vectors(np.radians(45.0), np.radians(-90.0), L1, L2)
    x, z = qp[0], qp[2]
    alpha, beta = kinematics.inverse_kinematics(x, z, L1, L2)
    assert np.degrees(beta) == pytest.approx(-90.0, abs=1e-12)
    assert np.degrees(alpha) == pytest.approx(45.0, abs=1e-12)
    guide = -np.degrees(np.arccos((x * x + z * z - L2 * L2) / (2 * L1 * L2)))
    assert guide == pytest.approx(-63.10, abs=5e-3)
    assert guide == pytest.approx(-np.degrees(np.arccos(L1 / (2 * L2))))


@pytest.mark.parametrize("a_deg,b_deg", [(45, -90), (30, -60), (60, -120), (10, -20), (-20, -30)])
def test_ik_spot_checks(a_deg, b_deg):
    """§8.2: FK then IK returns the angles to 1e-12 rad."""
    a, b = np.radians(a_deg), np.radians(b_deg)
    _, qp = kinematics.leg_vectors(np.array(a), np.array(b), L1, L2)
    a2, b2 = kinematics.inverse_kinematics(qp[0], qp[2], L1, L2)
    assert abs(a2 - a) < 1e-12 and abs(b2 - b) < 1e-12


@settings(max_examples=500, deadline=None)
@given(r=st.floats(0.0, 1.0), phi=st.floats(-np.pi, np.pi),
       l1=st.floats(0.32, 0.42), l2=st.floats(0.36, 0.48))
def test_fk_of_ik_is_identity(r, phi, l1, l2):
    """FK(IK(p)) = p for every reachable hip–foot vector, the straight and folded leg included."""
    lo, hi = max(abs(l1 - l2), 0.01), l1 + l2
    ell = lo + r * (hi - lo)
    x, z = ell * np.sin(phi), -ell * np.cos(phi)
    a, b = kinematics.inverse_kinematics(np.array(x), np.array(z), l1, l2)
    _, qp = kinematics.leg_vectors(a, b, l1, l2)
    assert np.hypot(qp[0] - x, qp[2] - z) < 1e-14
    assert b <= 0  # the knee branch that contains β0 = −90°


def test_knee_height_uses_alpha():
    """Erratum G§5.6.1 (2): ^F z_K = −L1 cos α (−268.7 mm at the initial pose), not −L1 cos β (0)."""
    qk, _ = kinematics.leg_vectors(np.radians(45.0), np.radians(-90.0), L1, L2)
    assert qk[2] * 1e3 == pytest.approx(-268.70, abs=5e-3)
    assert -L1 * np.cos(np.radians(-90.0)) == pytest.approx(0.0, abs=1e-15)


def test_signed_pitch_recovery():
    """Erratum G§5.6.1 (4): the rotation re-derived from P1P2 needs the signed angle (φ = +10°)."""
    phi = np.radians(10.0)
    v_F = np.array([0.9 - 0.0, 0.0, 0.0])  # a vector along X_F, as ^F P1P2 of two feet in one leg plane
    v_B = body_rotation(phi) @ v_F
    cross_y = np.cross(v_F, v_B)[1]
    psi = np.arctan2(cross_y, v_F @ v_B)
    unsigned = np.arccos(v_F @ v_B / (np.linalg.norm(v_F) * np.linalg.norm(v_B)))
    assert np.degrees(-psi) == pytest.approx(10.0)
    assert np.degrees(unsigned) == pytest.approx(10.0)  # Rot(Y, +|ψ|) would be nose-down
    R = body_rotation(-psi)
    assert np.degrees(np.arctan(R[2, 0] / R[0, 0])) == pytest.approx(10.0)  # P = atan(R31/R11)


def test_reachability_rules_in_order():
    """§4.11: too far, too near (max(|L1−L2|, 10 mm)), crossed feet (left first, rear leg named)."""
    feet = np.array([[[0.45, 0.3, 0], [-0.45, 0.3, 0], [0.45, -0.3, 0], [-0.45, -0.3, 0]]], float)
    qp = np.zeros((1, 4, 3))
    qp[..., 2] = -0.5
    assert kinematics.first_unreachable(qp, feet, L1, L2) is None
    far = qp.copy()
    far[0, 2, 2] = -(L1 + L2) - 2e-12
    u = kinematics.first_unreachable(far, feet, L1, L2)
    assert (u.reason, u.leg, u.j) == ("too_far", 3, 0)
    near = qp.copy()
    near[0, 1, 2] = -0.0399
    u = kinematics.first_unreachable(near, feet, L1, L2)
    assert (u.reason, u.leg) == ("too_near", 2)
    crossed = feet.copy()
    crossed[0, 3, 0] = 0.45  # right rear foot level with the right front foot
    u = kinematics.first_unreachable(qp, crossed, L1, L2)
    assert (u.reason, u.leg) == ("feet_crossed", 4)


def test_whole_body_com_by_hand_initial_pose():
    """§4.14 at the level initial pose: p_c is the mass-weighted mean of the plate and rod midpoints."""
    l, w, m_G, m1, m2 = 1.0, 0.7, 50.0, 0.5, 0.6
    p_G_F = np.array([0.02, -0.01, 0.0])
    O = np.array([[0.0, 0.0, 0.5]])
    phi = np.zeros(1)
    a = np.full((1, 4), np.radians(45.0))
    b = np.full((1, 4), np.radians(-90.0))
    Q, K, P = kinematics.forward_kinematics(O, phi, a, b, hip_offsets(l, w), L1, L2)
    pc = kinematics.whole_body_com(O, phi, Q, K, P, p_G_F, m_G, m1, m2)
    s = np.sqrt(0.5)
    hip_z = 0.5
    knee_x_off, knee_z = -L1 * s, hip_z - L1 * s
    foot_x_off, foot_z = -L1 * s + L2 * s, hip_z - L1 * s - L2 * s
    x_c = (m_G * 0.02 + 4 * m1 * knee_x_off / 2 + 4 * m2 * (knee_x_off + foot_x_off) / 2) / (m_G + 4 * (m1 + m2))
    z_c = (m_G * hip_z + 4 * m1 * (hip_z + knee_z) / 2 + 4 * m2 * (knee_z + foot_z) / 2) / (m_G + 4 * (m1 + m2))
    y_c = m_G * -0.01 / (m_G + 4 * (m1 + m2))
    np.testing.assert_allclose(pc[0], [x_c, y_c, z_c], atol=1e-15)


def test_kinematics_vectorised_equals_scalar():
    rng = np.random.default_rng(7)
    a, b = rng.uniform(0, 1.5, (20, 4)), rng.uniform(-2.5, -0.2, (20, 4))
    O, phi = rng.normal(size=(20, 3)), rng.uniform(-0.5, 0.5, 20)
    OQ = hip_offsets(0.9, 0.6)
    Q, K, P = kinematics.forward_kinematics(O, phi, a, b, OQ, L1, L2)
    qp = kinematics.hip_foot_vectors(O, phi, P, OQ)
    A, B = kinematics.inverse_kinematics(qp[..., 0], qp[..., 2], L1, L2)
    for j in range(20):
        Qj, Kj, Pj = kinematics.forward_kinematics(O[j:j + 1], phi[j:j + 1], a[j:j + 1], b[j:j + 1], OQ, L1, L2)
        np.testing.assert_array_equal(Pj[0], P[j])
        np.testing.assert_array_equal(Kj[0], K[j])
        for i in range(4):
            aj, bj = kinematics.inverse_kinematics(qp[j, i, 0], qp[j, i, 2], L1, L2)
            assert (aj, bj) == (A[j, i], B[j, i])
    np.testing.assert_allclose(A, a, atol=1e-12)
    np.testing.assert_allclose(qp[..., 1], 0.0, atol=1e-15)


def test_ik_equals_the_arccos_formulas_of_the_spec():
    """The atan2 form is the spec's arccos form (SPEC §4.11), away from the boundary to 1e-13 rad."""
    rng = np.random.default_rng(11)
    ell = rng.uniform(0.05, 0.79, 1000)
    ang = rng.uniform(-1.0, 1.0, 1000)
    x, z = ell * np.sin(ang), -ell * np.cos(ang)
    a, b = kinematics.inverse_kinematics(x, z, L1, L2)
    beta = -np.arccos((x**2 + z**2 - L1**2 - L2**2) / (2 * L1 * L2))
    alpha = np.arctan2(-x, -z) + np.arccos((x**2 + z**2 + L1**2 - L2**2) / (2 * L1 * ell))
    np.testing.assert_allclose(b, beta, atol=1e-13)
    np.testing.assert_allclose(a, alpha, atol=1e-13)


def test_fk_of_ik_at_the_straight_leg():
    """k_S = 1 lands the foot where the leg is straight: ℓ = L1 + L2 (up to 1e-12 m allowed)."""
    for ell in (L1 + L2, L1 + L2 + 5e-13, abs(L1 - L2)):
        for ang in np.linspace(-1.2, 1.2, 25):
            x, z = ell * np.sin(ang), -ell * np.cos(ang)
            a, b = kinematics.inverse_kinematics(np.array(x), np.array(z), L1, L2)
            _, qp = kinematics.leg_vectors(a, b, L1, L2)
            assert np.hypot(qp[0] - x, qp[2] - z) < 1e-12
