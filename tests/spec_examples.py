"""The SPEC §7 test vectors beside the repository (../shared/spec/examples), for tests."""
from __future__ import annotations

import json
import math
from pathlib import Path

EXAMPLES = Path(__file__).resolve().parents[1].parent / "shared" / "spec" / "examples"
EXAMPLE_NAMES = sorted(p.name.removesuffix(".input.json") for p in EXAMPLES.glob("*.input.json"))


def load_example(name: str) -> tuple[dict, dict]:
    """(input document, expected subset) of one test vector."""
    return (json.loads((EXAMPLES / f"{name}.input.json").read_text()),
            json.loads((EXAMPLES / f"{name}.expected.json").read_text()))


def example_input(name: str, **changes) -> dict:
    """The input of a vector with dotted-path changes, e.g. ``example_input(n, **{"gait.k_S": 0.6})``."""
    doc = load_example(name)[0]
    for path, value in changes.items():
        *parents, leaf = path.split(".")
        node = doc
        for p in parents:
            node = node.setdefault(p, {})
        node[leaf] = value
    return doc


def assert_printed(value, printed, sig=5):
    """``value`` rounds to ``printed`` at ``sig`` significant figures (SPEC §7 prints 5)."""
    if printed == 0:
        assert abs(value) < 1e-9
        return
    half_ulp = 0.5 * 10 ** (math.floor(math.log10(abs(printed))) - sig + 1)
    assert abs(value - printed) <= half_ulp * (1 + 1e-9), (value, printed)
