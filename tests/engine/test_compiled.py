"""The compiled engine against its oracle, the numpy engine (issue 10).

Both engines run the same document; the result documents must have the same keys in the same
order, the same types, shapes, dtypes and nulls, equal strings, integers and flags, and numbers
equal to

* 1e-12 relative for the kinematics (§4.7–§4.14: body, feet, joints, CoM, the plan, the pose),
* 1e-9 relative for everything after the second differences (ZMP, margins, forces, torques, E1–E5),
* 1e-6 N (and 1e-6 N·m for the torques they make) for the QP forces of E1,

"relative" meaning relative to the largest magnitude of that series (a series that crosses zero
is compared at its own scale). Cases: the SPEC §7 vectors, targeted designs for every exit
(completed, fell by the ZMP, fell by lift-off, unreachable) and the QP-heavy case μ just above
tan θ, and a seeded generator of random valid designs whose coverage is asserted.
"""
from __future__ import annotations

import collections
import copy

import numpy as np
import pytest

import quadlab
from quadlab.engine import extensions
from quadlab.engine.inputs import example_input
from spec_examples import EXAMPLE_NAMES, load_example

KINEMATIC = {"body_center_mm", "pitch_deg", "hip_mm", "knee_mm", "foot_mm", "alpha_deg", "beta_deg",
             "com_mm", "initial", "masses_kg", "frame_com_F_mm", "input", "t_s"}
QP = {"qp_contact_force_B_N", "actuator_torque_Nm", "peak_abs_actuator_torque_Nm"}
STAGE_PLAN = {"body_start_mm", "body_target_mm", "body_target_segment_mm", "body_target_unclipped_x_mm",
              "body_target_objective_mm", "swing_hip_foot_F_mm", "s_max_mm", "s_max_all_mm",
              "step_length_mm", "swing_foot_start_mm", "swing_foot_end_mm", "incircle_radius_mm"}


def tolerance(path: tuple[str, ...]) -> tuple[float, float]:
    """(relative, absolute) tolerance of the number at ``path``."""
    if QP & set(path):
        return 1e-9, 1e-6
    if KINEMATIC & set(path) or (path[-1] in STAGE_PLAN and "stages" in path):
        return 1e-12, 0.0
    return 1e-9, 0.0


def _floats(x) -> np.ndarray:
    """A numeric leaf (number, list, array, object array with None rows) as floats, NaN for null."""
    if isinstance(x, np.ndarray) and x.dtype == object:
        return np.array([np.nan if r is None else r for r in x.tolist()], dtype=object)
    return np.asarray(x, dtype=float)


def assert_same(a, b, path: tuple[str, ...] = ()) -> None:
    """Recursive comparison of two result documents (see the module docstring)."""
    where = ".".join(path)
    if isinstance(a, dict):
        assert isinstance(b, dict), where
        assert list(a) == list(b), (where, list(a), list(b))
        for key in a:
            assert_same(a[key], b[key], path + (key,))
        return
    if isinstance(a, np.ndarray):
        assert isinstance(b, np.ndarray), (where, type(b))
        assert a.shape == b.shape and a.dtype == b.dtype, (where, a.shape, b.shape, a.dtype, b.dtype)
        if a.dtype == object:  # a nullable series: the same rows null, the others compared
            null_a = np.array([r is None for r in a])
            assert (null_a == np.array([r is None for r in b])).all(), where
            if (~null_a).any():
                assert_same(np.array(a[~null_a].tolist()), np.array(b[~null_a].tolist()), path)
            return
        if a.dtype.kind != "f":
            assert (a == b).all(), where
            return
        _close(a, b, path)
        return
    if isinstance(a, list):
        assert isinstance(b, list) and len(a) == len(b), where
        if a and all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in a + b):
            _close(np.array(a, dtype=float), np.array(b, dtype=float), path)
            return
        for i, (x, y) in enumerate(zip(a, b)):
            assert_same(x, y, path + (str(i),))
        return
    if isinstance(a, float) and not isinstance(a, bool):
        assert isinstance(b, float), (where, a, b)
        _close(np.array([a]), np.array([b]), path)
        return
    assert type(a) is type(b) and a == b, (where, a, b)


def _close(a: np.ndarray, b: np.ndarray, path: tuple[str, ...]) -> None:
    where = ".".join(path)
    assert (np.isnan(a) == np.isnan(b)).all(), (where, "null/NaN pattern differs")
    ok = ~np.isnan(a)
    if not ok.any():
        return
    assert (np.isinf(a[ok]) == np.isinf(b[ok])).all(), where
    fin = ok & np.isfinite(a)
    assert (a[ok & ~fin] == b[ok & ~fin]).all(), where
    if not fin.any():
        return
    rel, atol = tolerance(path)
    scale = np.abs(a[fin]).max()
    err = np.abs(a[fin] - b[fin]).max()
    assert err <= rel * scale + atol, (where, err, scale, rel, atol)


def both(doc: dict) -> tuple[dict, dict, int, int]:
    """(numpy document, compiled document, QP samples numpy solved, QP samples compiled solved)."""
    counts = collections.Counter()
    orig = extensions._solve_qps

    def spy(A_eq, *args, **kw):
        counts["n"] += A_eq.shape[0]
        return orig(A_eq, *args, **kw)

    extensions._solve_qps = spy
    try:
        ref = quadlab.simulate(copy.deepcopy(doc), engine="numpy")
        qp_ref, counts["n"] = counts["n"], 0
        out = quadlab.simulate(copy.deepcopy(doc), engine="compiled")
        qp_out = counts["n"]
    finally:
        extensions._solve_qps = orig
    return ref, out, qp_ref, qp_out


def check(doc: dict) -> tuple[dict, int]:
    ref, out, qp_ref, qp_out = both(doc)
    assert out["status"] == ref["status"]
    assert qp_out == qp_ref
    assert_same(ref, out)
    assert_same(orjson_round_trip(ref), orjson_round_trip(out))
    return ref, qp_ref


def orjson_round_trip(doc: dict):
    import orjson

    return orjson.loads(quadlab.dumps(doc))


def test_default_engine_is_compiled_and_numpy_is_selectable():
    doc = example_input(2)
    assert quadlab.simulate(doc)["summary"] == quadlab.simulate(doc, engine="compiled")["summary"]
    with pytest.raises(ValueError, match="engine must be one of"):
        quadlab.simulate(doc, engine="fortran")


@pytest.mark.parametrize("name", EXAMPLE_NAMES)
def test_spec_vectors(name):
    check(load_example(name)[0])


def _design(g: float, slope: float, T: float, mu: float, **more) -> dict:
    doc = example_input(2)
    doc["gravity"] = {"environment": "custom", "g_mps2": g}
    doc["slope_deg"] = slope
    doc["gait"] = {"T_su_s": T, "T_sw_s": T, "mu": mu}
    doc["dt_s"] = 0.05
    doc.update(more)
    return doc


def test_every_exit_and_the_qp_path():
    ref, _ = check(_design(0.3, 0.0, 1.0, 0.05))
    assert ref["status"] == "fell" and ref["summary"]["first_exit"]["reason"] == "lift_off"
    ref, _ = check(_design(0.1, 15.0, 2.0, 0.5))
    assert ref["status"] == "fell" and ref["summary"]["first_exit"]["reason"] == "zmp_outside"
    ref, qp = check(_design(1.62, 15.0, 2.0, float(np.tan(np.radians(15.0))) * 1.02))
    assert ref["status"] == "completed" and qp > 50  # QP-heavy: μ just above tan θ
    ref, _ = check(_design(1.62, 0.0, 2.0, 0.5, timeseries_stride=7))
    assert ref["status"] == "completed"
    ref, _ = check(load_example("edge_unreachable_plan")[0])
    assert ref["status"] == "unreachable"


INSTRUMENTS = ["camera", "mass_spectrometer", "robotic_arm", "solar_panel", "radio_antenna"]


def random_design(rng: np.random.Generator) -> dict:
    """A valid design in the hidden-case style: every input drawn, QP-heavy μ in a third."""
    L1, L2 = rng.uniform(320, 420), rng.uniform(360, 480)
    n = int(rng.integers(3, 6))
    cells = rng.permutation(np.arange(1, 10))[:n]
    instr = rng.permutation(INSTRUMENTS)[:n]
    slope = float(rng.uniform(0, 30))
    T_su, T_sw = float(rng.integers(1, 4)), float(rng.integers(1, 4))
    traj = str(rng.choice(["rectangle", "triangle", "ellipse"]))
    a1 = float(rng.uniform(0.05, 0.45))
    a2 = float(rng.uniform(0.05, 0.9 - a1)) if traj == "rectangle" else float(rng.uniform(0.05, 0.95))
    mu = float(np.tan(np.radians(slope)) * rng.uniform(1.0, 1.1)) if rng.random() < 0.35 \
        else float(rng.uniform(0, 2))
    gait = {"T_su_s": T_su, "T_sw_s": T_sw, "a1": a1, "a2": a2, "k_S": float(rng.uniform(0.05, 1.0)),
            "mu": min(mu, 2.0)}
    if rng.random() < 0.5:
        gait["H_mm"] = float(rng.uniform(0.3, 0.88)) * (L1 + L2)
    if rng.random() < 0.5:
        gait["h_max_mm"] = float(rng.uniform(0.01, 0.5)) * L2
    env = str(rng.choice(["moon", "mars", "earth", "custom"]))
    gravity = {"environment": env}
    if env == "custom":
        gravity["g_mps2"] = float(rng.choice([rng.uniform(0.1, 0.5), rng.uniform(0.1, 20)]))
    return {
        "frame": {"material": str(rng.choice(["steel", "aluminium_alloy", "titanium_alloy", "plastic"])),
                  "length_mm": float(rng.uniform(600, 1200)), "width_mm": float(rng.uniform(400, 800))},
        "legs": {"material": str(rng.choice(["steel", "aluminium_alloy", "titanium_alloy", "plastic"])),
                 "L1_mm": L1, "L2_mm": L2},
        "slope_deg": slope,
        "layout": {str(c): str(i) for c, i in zip(cells, instr)},
        "swing_trajectory": traj,
        "gravity": gravity,
        "gait": gait,
        "dt_s": float(rng.choice([0.1, 0.05, 0.04])),
        "timeseries_stride": int(rng.choice([1, 1, 2, 3, 7])),
    }


def lift_off_design(rng: np.random.Generator) -> dict:
    """Low gravity, 1-s phases, a nearly level slope: about half of these lift off."""
    doc = _design(float(rng.uniform(0.2, 0.4)), float(rng.uniform(0, 3)), 1.0, float(rng.uniform(0, 1)))
    doc["gait"]["k_S"] = float(rng.uniform(0.2, 0.6))
    doc["swing_trajectory"] = str(rng.choice(["rectangle", "triangle", "ellipse"]))
    return doc


def test_random_designs_seeded():
    rng = np.random.default_rng(20261216)
    seen = collections.Counter()
    for q in range(180):
        ref, qp = check(random_design(rng) if q % 9 else lift_off_design(rng))
        exit_ = ref["summary"].get("first_exit")
        seen[ref["status"] if exit_ is None else exit_["reason"]] += 1
        seen["qp"] += qp > 0
    # the generator reaches every exit and the QP path (hidden-case coverage)
    assert {"completed", "zmp_outside", "lift_off", "unreachable", "qp"} <= set(seen), seen
