"""grade(): SPEC §4.26's tolerance |a − a_ref| ≤ max(0.005|a_ref|, 0.01), 5 points or 0."""
from __future__ import annotations

import math

import pytest
from hypothesis import given
from hypothesis import strategies as st

from quadlab.assessment import BY_ID, grade, tolerance

NUM = BY_ID["m_body_resized"]
CHOICE = BY_ID["zmp_shift_sign"]


@pytest.mark.parametrize("key,answer,points", [
    (100.0, 100.5, 5),     # tolerance 0.5 (hand: 0.005 × 100)
    (100.0, 99.5, 5),
    (100.0, 100.51, 0),
    (-200.0, -201.0, 5),   # 0.005 × 200 = 1
    (-200.0, -201.01, 0),
    (1.0, 1.01, 5),        # 0.005 × 1 = 0.005 < 0.01, the absolute floor applies
    (1.0, 1.011, 0),
    (0.0, 0.01, 5),
    (0.0, -0.011, 0),
])
def test_numeric_tolerance_by_hand(key, answer, points):
    assert grade(NUM, answer, key) == points


def test_tolerance_values():
    assert tolerance(100.0) == pytest.approx(0.5)
    assert tolerance(1.0) == 0.01
    assert tolerance(-1000.0, rel_tol=0.01) == pytest.approx(10.0)


@pytest.mark.parametrize("bad", [math.nan, math.inf, None, True, "12", [1.0]])
def test_numeric_non_numbers_get_nothing(bad):
    assert grade(NUM, bad, 12.0) == 0


def test_choice():
    assert grade(CHOICE, "B", "B") == 5
    assert grade(CHOICE, " b ", "B") == 5
    assert grade(CHOICE, "C", "B") == 0
    assert grade(CHOICE, 2, "B") == 0


@given(key=st.floats(-1e5, 1e5, allow_nan=False), frac=st.floats(0.0, 0.999))
def test_inside_the_tolerance_always_scores(key, frac):
    tol = max(0.005 * abs(key), 0.01)
    assert grade(NUM, key + frac * tol, key) == 5
    assert grade(NUM, key - frac * tol, key) == 5


@given(key=st.floats(-1e5, 1e5, allow_nan=False), extra=st.floats(1.001, 100.0))
def test_outside_the_tolerance_never_scores(key, extra):
    tol = max(0.005 * abs(key), 0.01)
    assert grade(NUM, key + extra * tol, key) == 0
