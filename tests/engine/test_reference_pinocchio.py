"""Whole-body CoM and FK of ``quadlab.simulate`` against a floating-base Pinocchio model.

The model (``benchmarks/pinocchio_model.py``) is built from the input document alone — SPEC §2
tables, §3.2/§3.3 conventions — with a free-flyer root at O (plate + instruments), and per leg a
revolute-Y hip at Q_i and a revolute-Y knee, thigh and shank as uniform rods. Its conventions are
first pinned to the numbers SPEC §7 prints; then ``pinocchio.centerOfMass`` and its joint / frame
placements must equal simulate's ``com_mm``, ``hip_mm``, ``knee_mm`` and ``foot_mm`` at sampled
poses (q from simulate's ``body_center_mm``, ``pitch_deg``, ``alpha_deg``, ``beta_deg``).
"""
from __future__ import annotations

import copy
import json
import math
import random
import sys
from decimal import Decimal
from pathlib import Path

import numpy as np
import pytest

pin = pytest.importorskip("pinocchio")

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "benchmarks"))
import pinocchio_model  # noqa: E402
from spec_examples import EXAMPLES  # noqa: E402

NAMES = ["example1_layout1_falls", "example2_centre_column", "example3_level_earth_ellipse",
         "edge_unstable_initial_pose", "edge_unreachable_plan"]


def load_input(name: str) -> dict:
    return json.loads((EXAMPLES / f"{name}.input.json").read_text())


def printed(value: float, text: str) -> bool:
    """True iff ``value`` rounds to the printed decimal ``text``."""
    d = Decimal(text)
    tol = Decimal(5) * Decimal(10) ** (d.as_tuple().exponent - 1)
    return abs(Decimal(repr(float(value))) - d) <= tol * Decimal("1.000001")


def pose_points(model, ids, q):
    """CoM, hips, knees, feet of configuration q [mm]: (3,), (4, 3), (4, 3), (4, 3)."""
    data = model.createData()
    com = pin.centerOfMass(model, data, q) * 1e3
    pin.forwardKinematics(model, data, q)
    pin.updateFramePlacements(model, data)
    hip = np.array([data.oMi[ids["hip_joint"][i]].translation for i in (1, 2, 3, 4)]) * 1e3
    knee = np.array([data.oMi[ids["knee_joint"][i]].translation for i in (1, 2, 3, 4)]) * 1e3
    foot = np.array([data.oMf[ids["foot_frame"][i]].translation for i in (1, 2, 3, 4)]) * 1e3
    return com, hip, knee, foot


def initial_q(doc: dict, O0_mm) -> np.ndarray:
    theta = math.radians(doc.get("slope_deg", 10.0))
    return pinocchio_model.configuration(np.asarray(O0_mm) * 1e-3, theta,
                                         np.full(4, math.radians(45.0)), np.full(4, math.radians(-90.0)))


# ------------------------------------------------------------------ the model itself (no quadlab)
def test_model_conventions_reproduce_spec_7_1_initial_pose():
    doc = load_input("example1_layout1_falls")
    model, ids = pinocchio_model.build(doc)
    com, hip, knee, foot = pose_points(model, ids, initial_q(doc, [-98.230, 0.0, 557.09]))
    # SPEC §7.1, initial pose (printed to 5 significant figures; O(0) fed in rounded, so compare
    # to the printed digits with the input rounding added: 0.01 mm)
    def near(v, txt):
        return abs(v - float(txt)) <= 0.5 * 10 ** Decimal(txt).as_tuple().exponent + 0.01
    assert near(hip[0, 0], "344.93") and near(hip[0, 2], "635.23")
    assert near(hip[1, 0], "-541.39") and near(hip[1, 2], "478.95")
    assert near(knee[0, 0], "126.97") and near(knee[0, 2], "323.96")
    assert near(knee[1, 0], "-759.35") and near(knee[1, 2], "167.67")
    assert near(foot[0, 0], "471.02") and near(foot[0, 2], "83.053")
    assert near(foot[1, 0], "-415.31") and near(foot[1, 2], "-73.230")
    assert near(com[0], "-170.44") and near(com[1], "-29.831") and near(com[2], "479.52")
    assert math.isclose(pin.computeTotalMass(model), 80.4532, rel_tol=1e-12)


def test_model_conventions_reproduce_spec_7_2_and_7_3_initial_com():
    doc = load_input("example2_centre_column")
    model, ids = pinocchio_model.build(doc)
    # exact O(0) = Rot(Y, -θ)(0, 0, h0), h0 = (L1 + L2)/√2 (SPEC §4.3)
    h0 = (380 + 420) / math.sqrt(2)
    th = math.radians(10)
    com, *_ = pose_points(model, ids, initial_q(doc, [-h0 * math.sin(th), 0, h0 * math.cos(th)]))
    assert printed(com[0], "-84.631") and abs(com[1]) < 1e-9 and printed(com[2], "487.49")
    doc3 = load_input("example3_level_earth_ellipse")
    model3, ids3 = pinocchio_model.build(doc3)
    h0 = (350 + 400) / math.sqrt(2)
    com, hip, knee, foot = pose_points(model3, ids3, initial_q(doc3, [0.0, 0.0, h0]))
    assert printed(com[0], "-29.097") and printed(com[1], "-7.7494") and printed(com[2], "514.19")
    assert printed(knee[0, 0], "252.51") and printed(knee[0, 1], "350") and printed(knee[0, 2], "282.84")
    assert printed(foot[0, 0], "535.36") and printed(foot[1, 0], "-464.64") and abs(foot[:, 2]).max() < 1e-9


# ------------------------------------------------------------------ simulate against the model
def _simulate():
    import quadlab  # the engine under test; a missing engine is a failure, not a skip

    return quadlab.simulate


def random_design(rng: random.Random) -> dict:
    """A valid input within the SPEC §2 ranges (coarse dt so the run is quick)."""
    L1 = rng.uniform(320, 420)
    L2 = rng.uniform(360, 480)
    cells = rng.sample([str(c) for c in range(1, 10)], rng.randint(3, 5))
    instr = rng.sample(["camera", "mass_spectrometer", "robotic_arm", "solar_panel", "radio_antenna"],
                       len(cells))
    return {
        "frame": {"material": rng.choice(["steel", "aluminium_alloy", "titanium_alloy", "plastic"]),
                  "length_mm": rng.uniform(600, 1200), "width_mm": rng.uniform(400, 800)},
        "legs": {"material": rng.choice(["steel", "aluminium_alloy", "titanium_alloy", "plastic"]),
                 "section": {"type": "circ_solid", "D_mm": rng.uniform(5, 80)},
                 "L1_mm": L1, "L2_mm": L2},
        "slope_deg": rng.uniform(0, 30),
        "layout": dict(zip(cells, instr)),
        "swing_trajectory": rng.choice(["rectangle", "triangle", "ellipse"]),
        "gravity": {"environment": rng.choice(["moon", "mars", "earth"])},
        "gait": {"T_su_s": float(rng.randint(1, 12)), "T_sw_s": float(rng.randint(1, 12)),
                 "H_mm": rng.uniform(0.3, 0.8) * (L1 + L2), "k_S": rng.uniform(0.05, 0.6)},
        "dt_s": 0.1,
    }


CASES = [(n, None) for n in NAMES] + [("example2_centre_column", "ellipse")] + \
        [(f"random{seed}", seed) for seed in range(8)]


def case_input(name: str, seed) -> dict:
    if name.startswith("random"):
        return random_design(random.Random(seed))
    doc = load_input(name)
    if isinstance(seed, str):
        doc["swing_trajectory"] = seed
    return doc


@pytest.mark.parametrize("name,variant", CASES)
def test_com_and_fk_equal_pinocchio(name, variant):
    doc = case_input(name, variant)
    out = _simulate()(copy.deepcopy(doc))
    assert out["status"] in ("completed", "fell", "unreachable"), out.get("errors")
    model, ids = pinocchio_model.build(doc)
    assert math.isclose(pin.computeTotalMass(model), out["summary"]["masses_kg"]["total"], rel_tol=1e-12)
    ts = out["timeseries"]
    n = len(ts["sample_index"])
    if n == 0:
        pytest.skip("no kinematic samples (unreachable at j = 0)")
    picks = sorted(set(np.linspace(0, n - 1, min(n, 60)).round().astype(int)))
    qs = pinocchio_model.configurations({k: np.asarray(ts[k])[picks] for k in
                                         ("body_center_mm", "pitch_deg", "alpha_deg", "beta_deg")})
    for q, j in zip(qs, picks):
        com, hip, knee, foot = pose_points(model, ids, q)
        for key, ref in (("com_mm", com), ("hip_mm", hip), ("knee_mm", knee), ("foot_mm", foot)):
            got = np.asarray(ts[key][j], dtype=float)
            np.testing.assert_allclose(got, ref, rtol=1e-9, atol=1e-9, err_msg=f"{key} at sample {j}")


def test_initial_summary_equals_pinocchio():
    doc = load_input("example3_level_earth_ellipse")
    out = _simulate()(copy.deepcopy(doc))
    ini = out["summary"]["initial"]
    model, ids = pinocchio_model.build(doc)
    q = pinocchio_model.configuration(np.asarray(ini["body_center_mm"]) * 1e-3, math.radians(ini["pitch_deg"]),
                                      np.radians(ini["alpha_deg"]), np.radians(ini["beta_deg"]))
    com, hip, knee, foot = pose_points(model, ids, q)
    np.testing.assert_allclose(ini["com_mm"], com, rtol=1e-9, atol=1e-9)
    np.testing.assert_allclose(ini["knee_mm"], knee, rtol=1e-9, atol=1e-9)
    np.testing.assert_allclose(ini["hip_mm"], hip, rtol=1e-9, atol=1e-9)
    np.testing.assert_allclose(ini["foot_mm"], foot, rtol=1e-9, atol=1e-9)
