"""The compact plot view ``application/vnd.quadlab.columns`` (issue 10 "Plots in binary"; docs/api.md).

Layout of one message (all integers little-endian):

    bytes 0–3   ASCII ``QLC1``
    bytes 4–7   uint32 H: length of the JSON head in bytes (spaces pad it so that 8 + H is a multiple of 8)
    8 … 8+H     the head, UTF-8 JSON (below)
    8+H …       the data: one buffer per column, each starting at a multiple of 8 from the data start,
                values in C (row-major) order, little-endian

The head is ``{"format": "quadlab.columns", "version": 1, "timeseries_at": [...], "rows": n,
"columns": [{"key", "dtype", "shape", "offset", "null_rows"}], "body": {...}}``. ``body`` is the
JSON response itself (the SPEC §6 document, or the run response around it) with the numeric
arrays of the time series found at the path ``timeseries_at`` taken out (the string arrays
``phase`` and ``phase_label`` stay in it), and ``extensions.timeseries`` dropped. ``dtype`` is
``float32`` for measured values, ``float64`` for ``t_s`` (times stay exact) and ``int32`` for the
integer series (``sample_index``, ``stage``, ``swing_leg``). NaN in a buffer is JSON's null; a
sample listed in ``null_rows`` is null as a whole (the lift-off sample of ``zmp_mm`` and
``margin_mm``, SPEC §4.15). The graded numbers are in ``summary`` (JSON, full precision): the
compact view is for plotting only; the JSON document stays the canonical form.
"""
from __future__ import annotations

import struct
from typing import Any

import numpy as np
import orjson

from quadlab.engine.result import dumps

MEDIA_TYPE = "application/vnd.quadlab.columns"
MAGIC = b"QLC1"
ALIGN = 8
EXACT = frozenset({"t_s"})  # float series kept in float64


def accepts(accept_header: str | None) -> bool:
    """True if an ``Accept`` header lists the compact media type with a non-zero quality."""
    for part in (accept_header or "").split(","):
        media, *params = (p.strip() for p in part.split(";"))
        if media.lower() != MEDIA_TYPE:
            continue
        q = 1.0
        for p in params:
            name, _, value = p.partition("=")
            if name.strip().lower() == "q":
                try:
                    q = float(value)
                except ValueError:
                    q = 0.0
        return q > 0.0
    return False


def _column(values: Any) -> tuple[np.ndarray, list[int]]:
    """A time-series entry as a dense numeric array, and the samples that are null as a whole."""
    if isinstance(values, np.ndarray) and values.dtype != object:
        return values, []
    null_rows = [i for i, v in enumerate(values) if v is None]
    sample = next((np.asarray(v, dtype=float) for v in values if v is not None), np.zeros(0))
    dense = np.full((len(values), *sample.shape), np.nan)
    for i, v in enumerate(values):
        if v is not None:
            dense[i] = v
    return dense, null_rows


def encode(body: dict[str, Any], timeseries_at: tuple[str, ...]) -> bytes:
    """One compact message for a JSON response ``body`` whose time series is at ``timeseries_at``.

    ``body`` is not modified. Raises KeyError if the path does not lead to a dict.
    """
    head_body = dict(body)
    parent = head_body
    for key in timeseries_at[:-1]:  # copy the dicts along the path
        parent[key] = dict(parent[key])
        parent = parent[key]
    series = parent[timeseries_at[-1]]
    doc = parent
    if isinstance(doc.get("extensions"), dict):
        doc["extensions"] = {k: v for k, v in doc["extensions"].items() if k != "timeseries"}
    kept: dict[str, Any] = {}
    columns, buffers, offset, rows = [], [], 0, 0
    for key, values in series.items():
        arr = values if isinstance(values, np.ndarray) else np.asarray(values, dtype=object)
        if arr.dtype.kind in "US":  # phase, phase_label: strings stay JSON
            kept[key] = arr.tolist()
            continue
        dense, null_rows = _column(arr)
        if dense.dtype.kind in "iub":
            dtype = "int32"
        else:
            dtype = "float64" if key in EXACT else "float32"
        data = np.ascontiguousarray(dense, dtype=np.dtype(dtype).newbyteorder("<")).tobytes()
        columns.append({"key": key, "dtype": dtype, "shape": list(dense.shape), "offset": offset,
                        "null_rows": null_rows})
        buffers.append(data + b"\0" * (-len(data) % ALIGN))
        offset += len(buffers[-1])
        rows = max(rows, len(dense))
    parent[timeseries_at[-1]] = kept
    head = {"format": "quadlab.columns", "version": 1, "timeseries_at": list(timeseries_at), "rows": rows,
            "columns": columns, "body": head_body}
    text = dumps(head)
    text += b" " * (-(8 + len(text)) % ALIGN)
    return MAGIC + struct.pack("<I", len(text)) + text + b"".join(buffers)


def wrap(message: bytes, outer: dict[str, Any], key: str) -> bytes:
    """The compact message of ``{**outer, key: <message's body>}``: the head rewritten, the data
    buffers (offsets from the data start) unchanged. ``outer`` holds plain JSON values."""
    (n,) = struct.unpack("<I", message[4:8])
    head = orjson.loads(message[8:8 + n])
    head["body"] = {**outer, key: head["body"]}
    head["timeseries_at"] = [key, *head["timeseries_at"]]
    text = dumps(head)
    text += b" " * (-(8 + len(text)) % ALIGN)
    return MAGIC + struct.pack("<I", len(text)) + text + message[8 + n:]


def decode(message: bytes) -> dict[str, Any]:
    """The inverse of :func:`encode` (for tests and scripts): the body with its time series as
    nested lists, float32 values widened to float, NaN and ``null_rows`` as None."""
    if message[:4] != MAGIC:
        raise ValueError(f"not a {MEDIA_TYPE} message (magic {message[:4]!r})")
    (n,) = struct.unpack("<I", message[4:8])
    head = orjson.loads(message[8:8 + n])
    data = memoryview(message)[8 + n:]
    body = head["body"]
    parent = body
    for key in head["timeseries_at"][:-1]:
        parent = parent[key]
    series = parent[head["timeseries_at"][-1]]
    for col in head["columns"]:
        dt = np.dtype(col["dtype"]).newbyteorder("<")
        count = int(np.prod(col["shape"]))
        arr = np.frombuffer(data, dtype=dt, count=count, offset=col["offset"]).reshape(col["shape"])
        values = arr.astype(float).tolist() if dt.kind == "f" else arr.tolist()
        if dt.kind == "f":
            values = _nan_to_none(values)
        for i in col["null_rows"]:
            values[i] = None
        series[col["key"]] = values
    return body


def _nan_to_none(values: Any) -> Any:
    if isinstance(values, list):
        return [_nan_to_none(v) for v in values]
    return None if values != values else values
