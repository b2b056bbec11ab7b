"""SPEC §4.15–§4.20: ZMP, inside test, signed margins, incircle radius, s̄."""
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from quadlab.engine import stability

# A trapezoid support like the robot's: left feet y = +0.3, right feet y = −0.3.
FEET = np.array([[0.45, 0.3], [-0.40, 0.3], [0.50, -0.3], [-0.35, -0.3]])


def test_zmp_point_mass_formula_and_lift_off():
    """§4.15: x_z = x_c − z_c ẍ_c/(z̈_c + g) with scalar g (Erratum: not the vector ^B g)."""
    p_c = np.array([[0.1, 0.02, 0.5], [0.0, 0.0, 0.5]])
    acc = np.array([[0.2, -0.1, 0.3], [0.0, 0.0, -1.62]])
    p_z, lift = stability.zmp(p_c, acc, 1.62)
    assert p_z[0] == pytest.approx([0.1 - 0.5 * 0.2 / 1.92, 0.02 + 0.5 * 0.1 / 1.92, 0.0])
    assert list(lift) == [False, True] and np.isnan(p_z[1]).all()


def _guide_margin(p, vertices):
    """min over the edges of the signed distance, one sample, plain Python."""
    out = []
    for m in range(len(vertices)):
        (ax, ay), (bx, by) = vertices[m], vertices[(m + 1) % len(vertices)]
        out.append(((bx - ax) * (p[1] - ay) - (p[0] - ax) * (by - ay)) / np.hypot(bx - ax, by - ay))
    return min(out)


POLYGONS = {0: [0, 1, 3, 2], 2: [0, 3, 2], 4: [0, 1, 2], 1: [1, 3, 2], 3: [0, 1, 3]}  # §4.17 table


@settings(max_examples=300, deadline=None)
@given(x=st.floats(-0.8, 0.8), y=st.floats(-0.5, 0.5), swing=st.sampled_from([0, 1, 2, 3, 4]))
def test_margin_sign_agrees_with_cross_product_test(x, y, swing):
    """§8.9: σ > 0 ⇔ the inside test of §4.16; σ is the §4.17 edge table's minimum."""
    p = np.array([[x, y]])
    sigma = stability.support_margin(FEET[None], np.array([swing]), p)[0]
    inside = stability.inside_by_cross_products(FEET[None], np.array([swing]), p)[0]
    assert sigma == pytest.approx(_guide_margin((x, y), FEET[POLYGONS[swing]]), abs=1e-15)
    if abs(sigma) > 1e-12:
        assert (sigma > 0) == inside


def _edge_distance(p, A, B):
    """Signed distance of p from the directed edge A→B, positive on its left (§4.17)."""
    return ((B[0] - A[0]) * (p[1] - A[1]) - (p[0] - A[0]) * (B[1] - A[1])) / np.hypot(B[0] - A[0], B[1] - A[1])


def test_support_margin_includes_rear_edge():
    """Erratum G§6.2.2.1.2: the support margin includes S_m4, the rear edge P2P4."""
    p = np.array([[-0.43, 0.0]])  # just behind the rear edge, far from the other three
    sigma = stability.support_margin(FEET[None], np.array([0]), p)[0]
    assert sigma < 0
    assert sigma == pytest.approx(_edge_distance(p[0], FEET[1], FEET[3]))
    guide_three = [_edge_distance(p[0], FEET[a], FEET[b]) for a, b in [(0, 1), (2, 0), (3, 2)]]
    assert min(guide_three) > 0  # S_m1, S_m2, S_m3 alone would call it stable


def test_bl_triangle_uses_cyclic_1_4_3():
    """Erratum G§6.2.2.2.1: with leg 2 in the air the test uses P1×P4, P4×P3, P3×P1, not P1×P2."""
    p = np.array([[0.201, -0.161]])  # inside the triangle 1-4-3
    v = FEET - p[0]
    cross = lambda a, b: v[a, 0] * v[b, 1] - v[a, 1] * v[b, 0]
    correct = [cross(0, 3), cross(3, 2), cross(2, 0)]
    guide = [cross(0, 1), cross(2, 3), cross(3, 0)]  # the guide's a, b, c (legs 1×2, 3×4, 4×1)
    assert all(c > 0 for c in correct)
    assert stability.inside_by_cross_products(FEET[None], np.array([2]), p)[0]
    assert stability.support_margin(FEET[None], np.array([2]), p)[0] > 0
    assert not (all(c > 0 for c in guide) or all(c < 0 for c in guide))  # the guide would say outside


def test_margin_outside_is_most_negative_distance():
    """Decision (sign): outside, σ is the most negative signed distance, not −min|d|."""
    p = np.array([[0.7, 0.5]])  # beyond the front and the left edge
    sigma = stability.support_margin(FEET[None], np.array([0]), p)[0]
    d = [_edge_distance(p[0], FEET[a], FEET[b]) for a, b in [(0, 1), (1, 3), (3, 2), (2, 0)]]
    assert sigma == pytest.approx(min(d))
    assert sigma < -min(abs(x) for x in d)


def test_incircle_radius_right_triangle():
    """§8.9: a right triangle's incircle radius is (a + b − c)/2; stage 1 of §7.1 gives 208.01 mm."""
    tri = np.array([[0.0, 0.0], [0.6, 0.0], [0.0, 0.8]])
    assert stability.incircle_radius(tri) == pytest.approx((0.6 + 0.8 - 1.0) / 2)
    # §7.1 stage 1: a right triangle with legs 600 mm and 886.33 mm (its incircle is printed as 208.01 mm)
    stage1 = np.array([[0.0, 0.0], [0.600, 0.0], [0.0, 0.88633]])
    assert stability.incircle_radius(stage1) * 1e3 == pytest.approx(208.01, abs=0.01)


def test_s_bar_formula():
    su, sw, r = np.array([2.0, 1.0, 1.0, 1.0]), np.array([1.0, 1.0, 0.5, 0.5]), np.array([1.5, 1.0, 1.0, 2.0])
    assert stability.s_bar(su, sw, r) == pytest.approx((3 / 1.5 + 2 + 1.5 + 0.75) / 8)


def test_first_exit_counts_boundary_and_lift_off():
    """§4.21: σ = 0 is a fall; a lift-off sample is an exit even with a positive σ before."""
    assert stability.first_exit(np.array([0.1, 0.0, -1.0]), np.zeros(3, bool)) == 1
    assert stability.first_exit(np.array([0.1, np.nan, 0.2]), np.array([False, True, False])) == 1
    assert stability.first_exit(np.array([0.1, 0.2]), np.zeros(2, bool)) is None


def test_margin_vectorised_equals_scalar():
    rng = np.random.default_rng(3)
    feet = FEET[None] + rng.normal(scale=0.02, size=(50, 4, 2))
    swing = rng.integers(0, 5, 50)
    p = rng.uniform(-0.5, 0.5, (50, 2))
    batch = stability.support_margin(feet, swing, p)
    for j in range(50):
        assert stability.support_margin(feet[j:j + 1], swing[j:j + 1], p[j:j + 1])[0] == batch[j]
