"""Sample designs of the bank's tests: SPEC §7's examples, its edge cases, a fall at ~2 s and random valid designs."""
from __future__ import annotations

import json
import random

import quadlab
from quiz_reference import EXAMPLES

SECTIONS = ({"type": "rect_solid", "a_mm": 25, "b_mm": 35}, {"type": "circ_solid", "D_mm": 36},
            {"type": "circ_hollow", "D1_mm": 44, "D2_mm": 30}, {"type": "rect_hollow", "a1_mm": 40, "b1_mm": 40,
                                                                 "a2_mm": 30, "b2_mm": 30})
INSTRUMENTS = ("camera", "mass_spectrometer", "robotic_arm", "solar_panel", "radio_antenna")


def spec_example(name: str) -> dict:
    return json.loads((EXAMPLES / f"{name}.input.json").read_text())


def falls_at_two_seconds() -> dict:
    """Example 2 with the back row loaded, 2 s phases, on Earth: the ZMP leaves at t = 2.01 s."""
    doc = spec_example("example2_centre_column")
    doc.update(layout={"7": "robotic_arm", "8": "radio_antenna", "9": "solar_panel"},
               gait={"T_su_s": 2, "T_sw_s": 2}, gravity={"environment": "earth"})
    return doc


def unreachable_fixed() -> dict:
    """SPEC §7.4's unreachable plan on a 10° slope instead of 30° (reachable)."""
    doc = spec_example("edge_unreachable_plan")
    doc["slope_deg"] = 10
    return doc


def random_design(seed: int) -> dict:
    """A valid design drawn over SPEC §2's ranges (redrawn until the engine accepts it)."""
    rng = random.Random(seed)
    while True:
        cells = rng.sample(range(1, 10), rng.randint(3, 5))
        kinds = rng.sample(INSTRUMENTS, len(cells))
        doc = {"frame": {"material": rng.choice(("steel", "aluminium_alloy", "titanium_alloy", "plastic")),
                         "length_mm": rng.randint(600, 1200), "width_mm": rng.randint(400, 800)},
               "legs": {"material": rng.choice(("steel", "aluminium_alloy", "titanium_alloy", "plastic")),
                        "section": rng.choice(SECTIONS), "L1_mm": rng.randint(320, 420), "L2_mm": rng.randint(360, 480)},
               "slope_deg": rng.choice((0, rng.randint(1, 20))),
               "layout": {str(c): k for c, k in zip(cells, kinds)},
               "swing_trajectory": rng.choice(("rectangle", "triangle", "ellipse")),
               "gravity": {"environment": rng.choice(("moon", "mars", "earth"))}}
        if quadlab.simulate(doc)["status"] != "invalid_input":
            return doc


DESIGNS = {
    "example1_falls_30s": spec_example("example1_layout1_falls"),
    "example2_completes": spec_example("example2_centre_column"),
    "example3_level_earth": spec_example("example3_level_earth_ellipse"),
    "unreachable": spec_example("edge_unreachable_plan"),
    "unreachable_fixed": unreachable_fixed(),
    "falls_at_t0": spec_example("edge_unstable_initial_pose"),
    "falls_at_2s": falls_at_two_seconds(),
    "random_1": random_design(1),
    "random_2": random_design(2),
}
