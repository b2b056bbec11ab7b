"""The SPEC §6 result document: SI arrays in, output units (mm, deg, N, N·m) out, and its JSON."""
from __future__ import annotations

from typing import Any

import numpy as np
import orjson

from quadlab.engine.catalog import SCHEMA_VERSION

MM = 1e3  # m → mm
PHASES = np.array(["initial", "support", "swing"])


def dumps(document: dict[str, Any]) -> bytes:
    """Serialise a result document as JSON (orjson, numpy arrays natively; NaN/Inf never written)."""
    return orjson.dumps(document, option=orjson.OPT_SERIALIZE_NUMPY, default=_to_list)


def _to_list(obj: Any) -> Any:
    if isinstance(obj, np.ndarray):  # string and object arrays (phase labels, nullable flags)
        return obj.tolist()
    if isinstance(obj, np.generic):
        return obj.item()
    raise TypeError(f"cannot serialise {type(obj).__name__}")


def invalid_input(errors: list[dict[str, str]]) -> dict[str, Any]:
    """The invalid-input document of SPEC §2.12 / §6.1."""
    return {"schema_version": SCHEMA_VERSION, "status": "invalid_input", "errors": errors}


def vec(x: np.ndarray, scale: float = 1.0) -> list:
    """A small array as nested lists of Python floats, scaled (e.g. m → mm)."""
    return (np.asarray(x, dtype=float) * scale).tolist()


def nullable(values: np.ndarray, null: np.ndarray) -> np.ndarray:
    """A series whose samples ``null`` are JSON null as a whole (``null``, not ``[null, null, null]``).

    Returns ``values`` itself unless a sample is null; then an object array of shape (n,) holding
    each sample's row (or None).
    """
    if not null.any():
        return values
    out = np.empty(values.shape[0], dtype=object)
    out[:] = list(values) if values.ndim > 1 else values
    out[null] = None
    return out


def decimate(n: int, stride: int) -> np.ndarray:
    """Sample positions written for a series of n samples: every stride-th, plus the last once (§6.3)."""
    idx = np.arange(0, n, stride)
    return idx if idx[-1] == n - 1 else np.append(idx, n - 1)
