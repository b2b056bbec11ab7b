"""Stability points (SPEC §4.26); the quiz points and the total are outside the engine."""
from __future__ import annotations

from decimal import ROUND_HALF_UP, Decimal


def stability_points(s_bar: float | None, s_ref: float) -> float:
    """P_stab = 40 · min(1, max(0, s̄ / s_ref)); 0 when the run fell or was unreachable (s̄ None)."""
    if s_bar is None:
        return 0.0
    return 40.0 * min(1.0, max(0.0, s_bar / s_ref))


def round_half_away(x: float, decimals: int = 1) -> float:
    """Round the shortest round-trip decimal of x half away from zero (0.35 → 0.4, −0.35 → −0.4)."""
    quantum = Decimal(1).scaleb(-decimals)
    return float(Decimal(repr(float(x))).quantize(quantum, rounding=ROUND_HALF_UP))
