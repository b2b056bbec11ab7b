"""Per-attempt parameters of the numeric questions (issue #6) and the values they print (issue #9).

Every numeric question draws its parameters (an amount, an instant, a leg, a state …) from a
generator seeded by the attempt's secret seed and the question id. Each parameter is drawn on a
printed grid (whole millimetres, half degrees, 0.05 rad/s …) so that the number the student reads
is exactly the number the key is computed from.
"""
from __future__ import annotations

import math
import random
from dataclasses import dataclass
from typing import Callable, Iterable


@dataclass(frozen=True)
class Param:
    """One drawn, printed parameter.

    Attributes
    ----------
    value : float
        The value, in ``unit`` (exactly the printed number).
    text : str
        How the prompt prints it.
    unit : str
        Display unit ("" for a pure number, a leg or a stage).
    symbol : str
        LaTeX symbol of the parameter.
    """

    value: float
    text: str
    unit: str
    symbol: str


@dataclass(frozen=True)
class Given:
    """A value of the student's own design or run that a question needs (shown beside it)."""

    symbol: str
    label_zh: str
    label_en: str
    value: float
    unit: str

    def view(self) -> dict:
        return {"symbol": self.symbol, "label_zh": self.label_zh, "label_en": self.label_en,
                "value": float(self.value), "unit": self.unit}


def rng_for(seed: int, question_id: str, attempt: int = 0) -> random.Random:
    """The generator of one question's parameters in one attempt (independent of the option shuffle)."""
    return random.Random(f"variant:{int(seed)}:{question_id}:{attempt}")


def _decimals(step: float) -> int:
    text = f"{step:.10f}".rstrip("0")
    return len(text.split(".")[1]) if "." in text else 0


def fmt(value: float, step: float, signed: bool = False) -> str:
    """``value`` printed with the decimals of ``step`` (a minus sign as in LaTeX, + when ``signed``)."""
    places = _decimals(step)
    return f"{value:+.{places}f}" if signed else f"{value:.{places}f}"


def on_grid(rng: random.Random, lo: float, hi: float, step: float,
            keep: Callable[[float], bool] = lambda v: True) -> float:
    """A multiple of ``step`` in [lo, hi] with ``keep(v)`` (rejection; ValueError if none exists)."""
    k0, k1 = math.ceil(lo / step - 1e-9), math.floor(hi / step + 1e-9)
    candidates = [round(k * step, 10) for k in range(k0, k1 + 1)]
    candidates = [v for v in candidates if keep(v)]
    if not candidates:
        raise ValueError(f"no value on the grid {step} in [{lo}, {hi}]")
    return rng.choice(candidates)


def param(value: float, step: float, unit: str, symbol: str, signed: bool = False) -> Param:
    value = round(float(value), _decimals(step))
    return Param(value, fmt(value, step, signed), unit, symbol)


def integer(value: int, symbol: str) -> Param:
    return Param(float(value), str(int(value)), "", symbol)


def fill(template: str, params: dict[str, Param]) -> str:
    """Replace «name» by the parameter's printed text."""
    out = template
    for name, p in params.items():
        out = out.replace(f"«{name}»", p.text)
    return out


def symbolic(template: str, params: Iterable[tuple[str, str]]) -> str:
    """Replace «name» by the parameter's symbol (a view before the design exists)."""
    out = template
    for name, sym in params:
        out = out.replace(f"«{name}»", sym)
    return out
