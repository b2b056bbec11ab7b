"""The input document and its validation (SPEC §2, §3.1, §3.6, §6.1).

Every field's facts — path, unit, default, range, error code, SPEC section, zh-CN and English
label — are stated once, in the field table :data:`quadlab.engine.fields.FIELDS`. From it:

* :class:`InputDocument` — a pydantic v2 model of the *normalised* input (SPEC §6.1). Its classes
  give the nesting and the types; each field's default, description and range text come from the
  table (``_f``). The ranges are schema annotations because SPEC §2.11 compares bounds with a
  tolerance that pydantic's ``ge``/``le`` cannot express.
* :func:`validate` — the rules of SPEC §2.12 exactly: one pass over the field table reads and
  checks each field (its own range, choices, type), then the cross-field rules run; it collects
  *all* errors as ``{code, field, message, message_en}`` in the table's order, each message naming
  the field's label, the value given and the range allowed; or it returns the frozen
  :class:`~quadlab.engine.design.Design` in SI units. It never raises.
* The JSON Schema of the request body is :func:`quadlab.engine.fields.input_json_schema`.

Decisions taken here where SPEC §2 is silent (mirrored in ``docs/decisions.md``):

* NaN is ``E_TYPE`` (it is not a number a JSON document can hold); ±Infinity and integers too large
  for a double are numbers outside every range, so they get the field's range code (``E_RANGE``,
  or ``E_GRAVITY`` for ``gravity.g_mps2``).
* A string-valued field (material, section type, trajectory, environment) holding a non-string,
  ``null`` included, is ``E_TYPE``, as §2.8 states for layout values.
* A section object (``legs`` …) that is not a JSON object is ``E_TYPE`` at its own path; its
  children are then not inspected (so no ``E_MATERIAL`` for ``frame.material`` when ``frame`` is
  ``3``). A document that is not an object is one ``E_TYPE`` with field ``""``. A ``layout`` that is
  not an object is ``E_TYPE`` at ``layout`` (without ``E_LAYOUT_COUNT``).
* A parent path sorts before its children: ``legs.section`` (``E_SECTION_AREA``) before
  ``legs.section.type``, and ``layout`` (``E_LAYOUT_COUNT``) before ``layout.<cell>``.
* ``gait.T_s`` or ``gait.H_mm``/``gait.h_max_mm`` equal to ``null`` mean "not given".
* A layout cell value is checked whatever the cell id (so ``{"01": 5}`` gives ``E_TYPE`` and
  ``E_LAYOUT_CELL``); a duplicated cell keeps the last value (JSON semantics) for that check.
* A duplicated key that §2 does not define is ignored like any unknown key. A duplicated key that
  §2 defines is ``E_TYPE`` and the value is not inspected further.
* ``timeseries_stride`` must be at most 2**53, the largest integer a JSON number (an IEEE double)
  carries exactly (``E_RANGE`` beyond); the ``E_SECTION_AREA`` rule uses the open bound 0 mm² with
  the §2.11 tolerance.
"""
from __future__ import annotations

import json
import math
import re
from types import MappingProxyType
from typing import Annotated, Any, Literal, Union

import numpy as np
from pydantic import BaseModel, ConfigDict, Field

from quadlab.engine.catalog import FRAME_THICKNESS_M, GRAVITY, INSTRUMENTS, MATERIALS, TRAJECTORIES
from quadlab.engine.design import Design
from quadlab.engine.fields import (
    BY_PATH,
    CHOICE_NAMES,
    DERIVED,
    ENVIRONMENTS,
    FIELDS,
    INNER_OUTER,
    MAX_STRIDE,
    RELATIVE,
    REQUIRED,
    SECTION_PARAMS,
    TOL,
    interval,
    number_text,
)

__all__ = [
    "TOL",
    "InputDocument",
    "JSONObject",
    "parse_json",
    "validate",
    "example_input",
    "EXAMPLE_INPUTS",
    "section_area_error",
]

_CELL_RE = re.compile(r"[1-9]")  # SPEC §2.8: ^[1-9]$, matched with fullmatch (no trailing "\n").

# ------------------------------------------------------------------------------------------------
# The pydantic model of the normalised document (SPEC §2.1, §6.1)
# ------------------------------------------------------------------------------------------------

_Material = Literal[tuple(MATERIALS)]  # type: ignore[valid-type]
_Instrument = Literal[tuple(INSTRUMENTS)]  # type: ignore[valid-type]
_Cell = Literal[tuple(str(j) for j in range(1, 10))]  # type: ignore[valid-type]


def _f(path: str, default: Any = ...) -> Any:
    """The pydantic field of ``path``: default, description and range from the field table.

    Ranges are schema annotations (``x-allowed``) and not ``ge``/``le`` constraints, because
    SPEC §2.11 compares bounds with a tolerance that pydantic cannot express; :func:`validate`
    enforces them.
    """
    f = BY_PATH[path]
    if default is ... and f.default is not REQUIRED and f.default is not DERIVED:
        default = f.default
    unit = f" [{f.unit}]" if f.unit else ""
    extra = {"x-label-zh": f.zh, "x-spec": f.spec}
    if f.allowed:
        extra["x-allowed"] = f.allowed
    return Field(default, description=f"{f.en}{unit} (SPEC {f.spec})", json_schema_extra=extra)


class _Model(BaseModel):
    model_config = ConfigDict(extra="ignore", strict=True, frozen=True)


class FrameInput(_Model):
    """Frame plate (SPEC §2.2, §2.4); the thickness d = 5 mm is not an input."""

    material: _Material = _f("frame.material")
    length_mm: float = _f("frame.length_mm")
    width_mm: float = _f("frame.width_mm")


class RectSolid(_Model):
    """矩形实心 — A_s = a b (SPEC §2.5)."""

    type: Literal["rect_solid"]
    a_mm: float = _f("legs.section.a_mm")
    b_mm: float = _f("legs.section.b_mm")


class RectHollow(_Model):
    """矩形空心 — A_s = a1 b1 - a2 b2, a2 < a1, b2 < b1 (SPEC §2.5)."""

    type: Literal["rect_hollow"]
    a1_mm: float = _f("legs.section.a1_mm")
    b1_mm: float = _f("legs.section.b1_mm")
    a2_mm: float = _f("legs.section.a2_mm")
    b2_mm: float = _f("legs.section.b2_mm")


class CircSolid(_Model):
    """圆柱实心 — A_s = pi D² / 4 (SPEC §2.5)."""

    type: Literal["circ_solid"]
    D_mm: float = _f("legs.section.D_mm")


class CircHollow(_Model):
    """圆柱空心 — A_s = pi (D1² - D2²) / 4, D2 < D1 (SPEC §2.5)."""

    type: Literal["circ_hollow"]
    D1_mm: float = _f("legs.section.D1_mm")
    D2_mm: float = _f("legs.section.D2_mm")


Section = Annotated[Union[RectSolid, RectHollow, CircSolid, CircHollow], Field(discriminator="type")]


class LegsInput(_Model):
    """Legs (SPEC §2.5, §2.6): one section for every thigh and shank."""

    material: _Material = _f("legs.material")
    section: Section = Field(default_factory=lambda: RectSolid(type="rect_solid"))
    L1_mm: float = _f("legs.L1_mm")
    L2_mm: float = _f("legs.L2_mm")


class GravityInput(_Model):
    """Gravity environment (SPEC §2.10); g_mps2 is resolved in the normalised document."""

    environment: Literal[ENVIRONMENTS] = _f("gravity.environment")  # type: ignore[valid-type]
    g_mps2: float = _f("gravity.g_mps2")


class GaitInput(_Model):
    """Teacher settings of SPEC §2.11 (T_s, H_mm and h_max_mm resolved)."""

    T_su_s: float = _f("gait.T_su_s")
    T_sw_s: float = _f("gait.T_sw_s")
    T_s: float = _f("gait.T_s")
    H_mm: float = _f("gait.H_mm")
    h_max_mm: float = _f("gait.h_max_mm")
    a1: float = _f("gait.a1")
    a2: float = _f("gait.a2")
    k_S: float = _f("gait.k_S")
    mu: float = _f("gait.mu")


class InputDocument(_Model):
    """The normalised input document of SPEC §6.1 (input units; key order of §2.1)."""

    frame: FrameInput
    legs: LegsInput
    slope_deg: float = _f("slope_deg")
    layout: dict[_Cell, _Instrument] = _f("layout")
    swing_trajectory: Literal[TRAJECTORIES] = _f("swing_trajectory")  # type: ignore[valid-type]
    gravity: GravityInput
    gait: GaitInput
    dt_s: float = _f("dt_s")
    s_ref: float = _f("s_ref")
    timeseries_stride: int = Field(BY_PATH["timeseries_stride"].default, ge=1, le=MAX_STRIDE,
                                   description="time-series stride (SPEC §2.11)")


# ------------------------------------------------------------------------------------------------
# Duplicate-aware JSON parsing (SPEC §2.8, §2.12)
# ------------------------------------------------------------------------------------------------


class JSONObject(dict):
    """A parsed JSON object that remembers its repeated keys.

    ``duplicate_keys`` is the frozenset of keys that appeared more than once; the dict keeps the
    last value of each, like :func:`json.loads`.
    """

    duplicate_keys: frozenset = frozenset()


def _object_pairs(pairs: list[tuple[str, Any]]) -> JSONObject:
    obj = JSONObject()
    dups = set()
    for key, value in pairs:
        if key in obj:
            dups.add(key)
        obj[key] = value
    if dups:
        obj.duplicate_keys = frozenset(dups)
    return obj


def _parse_int(text: str) -> int | float:
    # Python refuses to convert integers of more than 4300 digits; such a number is still valid
    # JSON, so it becomes +-inf and is reported as out of range by validate.
    if len(text) > 400:
        return float("-inf") if text.startswith("-") else float("inf")
    return int(text)


def parse_json(text: str | bytes) -> object:
    """Parse JSON text, keeping track of duplicate keys for :func:`validate`.

    Parameters
    ----------
    text : str or bytes
        JSON text (bytes are decoded as UTF-8/16/32, as :func:`json.loads` does).

    Returns
    -------
    object
        The parsed value; every JSON object is a :class:`JSONObject`.

    Raises
    ------
    ValueError
        If ``text`` is not valid JSON, with a one-line message naming line and column.
    """
    try:
        return json.loads(text, object_pairs_hook=_object_pairs, parse_int=_parse_int)
    except json.JSONDecodeError as exc:
        raise ValueError(f"invalid JSON at line {exc.lineno} column {exc.colno}: {exc.msg}") from None
    except RecursionError:
        raise ValueError("invalid JSON: nested too deeply") from None
    except UnicodeDecodeError as exc:
        raise ValueError(f"invalid JSON: not UTF-8 text ({exc.reason})") from None
    except (TypeError, ValueError) as exc:
        raise ValueError(f"invalid JSON: {exc}") from None


# ------------------------------------------------------------------------------------------------
# Field order, labels and messages (SPEC §2.12)
# ------------------------------------------------------------------------------------------------

_FIELD_ORDER = tuple(f.path for f in FIELDS)  # SPEC §2.12: the order of §2.1, from the field table
_POSITION = MappingProxyType({f: i for i, f in enumerate(_FIELD_ORDER)})


def _label(field: str) -> tuple[str, str]:
    if field.startswith("layout."):
        cell = field[len("layout."):]
        return f"布局格 {cell}", f"layout cell {cell}"
    f = BY_PATH.get(field)
    return (f.zh, f.en) if f else (field, field)


def _sort_key(err: dict) -> tuple:
    field = err["field"]
    if field.startswith("layout."):
        return (_POSITION["layout"], 1, field[len("layout."):], err["code"])
    return (_POSITION.get(field, len(_FIELD_ORDER)), 0, "", err["code"])


_num = number_text


def _show(v: Any) -> tuple[str, str]:
    """The value given, as (Chinese, English) text, bounded in length, never recursing."""
    if v is _MISSING:
        return "缺失", "missing"
    if v is None:
        return "null", "null"
    if isinstance(v, bool):
        return ("true", "true") if v else ("false", "false")
    if isinstance(v, int):
        if v.bit_length() > 160:
            digits = int(v.bit_length() * math.log10(2)) + 1
            return f"约 {digits} 位的整数", f"an integer of about {digits} digits"
        return str(v), str(v)
    if isinstance(v, float):
        if math.isnan(v):
            return "NaN", "NaN"
        if math.isinf(v):
            return ("Infinity", "Infinity") if v > 0 else ("-Infinity", "-Infinity")
        return _num(v), _num(v)
    if isinstance(v, str):
        s = json.dumps(v[:40] + ("…" if len(v) > 40 else ""), ensure_ascii=False)
        return s, s
    if isinstance(v, dict):
        return "一个对象", "an object"
    if isinstance(v, (list, tuple)):
        return "一个数组", "an array"
    return f"{type(v).__name__} 类型的值", f"a value of type {type(v).__name__}"


class _Missing:
    __slots__ = ()

    def __repr__(self) -> str:
        return "<missing>"


_MISSING = _Missing()
_FAILED = object()  # a field whose own check failed (cross-field rules skip it)


def _in_range(x: float, lo: float, hi: float, lo_open: bool = False, hi_open: bool = False) -> bool:
    """SPEC §2.11: closed bounds accept 1e-9 beyond, open bounds reject within 1e-9."""
    ok_lo = x > lo + TOL if lo_open else x >= lo - TOL
    ok_hi = x < hi - TOL if hi_open else x <= hi + TOL
    return ok_lo and ok_hi


# ------------------------------------------------------------------------------------------------
# The checker: one pass over the document, collecting every error
# ------------------------------------------------------------------------------------------------


class _Checker:
    """Collects errors; ``self.v`` maps a field path to its accepted value or ``_FAILED``."""

    def __init__(self) -> None:
        self.errors: list[dict] = []
        self.v: dict[str, Any] = {}

    # -- reporting ---------------------------------------------------------------------------
    def error(self, code: str, field: str, zh: str, en: str) -> None:
        self.errors.append({"code": code, "field": field, "message": zh, "message_en": en})

    def _head(self, field: str, value: Any) -> tuple[str, str]:
        lz, le = _label(field)
        vz, ve = _show(value)
        if lz != field:  # a labelled field is named by its label only (the path is in ``field``)
            return f"{lz} = {vz}", f"{le} = {ve}"
        path = field or "(root)"
        return f"{lz}（{path}）= {vz}", f"{le} ({path}) = {ve}"

    def type_error(self, field: str, value: Any, want_zh: str, want_en: str) -> None:
        hz, he = self._head(field, value)
        self.error("E_TYPE", field, f"{hz}：类型错误，应为{want_zh}。", f"{he}: wrong type, expected {want_en}.")

    def duplicate(self, field: str) -> None:
        lz, le = _label(field)
        self.error(
            "E_TYPE", field,
            f"{lz}：键重复出现，只允许给出一次。" if lz != field else f"{lz}（{field}）：键重复出现，只允许给出一次。",
            f"{le}: the key appears more than once; it may be given only once." if le != field
            else f"{le} ({field}): the key appears more than once; it may be given only once.",
        )

    def choice_error(self, code: str, field: str, value: Any, allowed: tuple[str, ...]) -> None:
        hz, he = self._head(field, value)
        names = "、".join(f"{k}（{CHOICE_NAMES[k][0]}）" if k in CHOICE_NAMES else k for k in allowed)
        names_en = ", ".join(k if k not in CHOICE_NAMES or CHOICE_NAMES[k][1] == k
                             else f"{k} ({CHOICE_NAMES[k][1]})" for k in allowed)
        if value is _MISSING:
            self.error(code, field, f"{hz}：必须给出，允许的值：{names}。",
                       f"{he}: required; allowed values: {names_en}.")
        else:
            self.error(code, field, f"{hz}：未知的取值，允许的值：{names}。",
                       f"{he}: unknown value; allowed values: {names_en}.")

    def range_error(self, code: str, field: str, value: Any, allowed: str, unit: str) -> None:
        hz, he = self._head(field, value)
        u = f" {unit}" if unit else ""
        self.error(code, field, f"{hz}{u}：超出允许范围 {allowed}{u}。",
                   f"{he}{u} is outside the allowed range {allowed}{u}.")

    # -- access ------------------------------------------------------------------------------
    def child(self, obj: Any, path: str, key: str) -> Any:
        """The value of ``key`` in ``obj`` (a checked container), _MISSING, or _FAILED (duplicate)."""
        if key in getattr(obj, "duplicate_keys", ()):
            self.duplicate(path)
            return _FAILED
        return obj.get(key, _MISSING)

    def container(self, parent: Any, path: str, key: str) -> Any:
        """A nested object: {} when missing, _FAILED (reported) when not an object."""
        if parent is _FAILED:
            return _FAILED
        value = self.child(parent, path, key)
        if value is _FAILED:
            return _FAILED
        if value is _MISSING:
            return {}
        if not isinstance(value, dict):
            self.type_error(path, value, "JSON 对象", "a JSON object")
            return _FAILED
        return value

    # -- typed readers -----------------------------------------------------------------------
    def number(self, parent: Any, path: str) -> Any:
        """The numeric field ``path`` of the field table: its value as float, its default when
        missing (``_MISSING`` if it has none; also for ``null`` when nullable), or _FAILED.

        A field whose range depends on other fields (``lo`` None) is range-checked later by a
        cross-field rule; its ``allowed`` text describes the range in a type error.
        """
        f = BY_PATH[path]
        key, lo, hi, lo_open, hi_open, unit, code = f.key, f.lo, f.hi, f.lo_open, f.hi_open, f.unit, f.code
        default = _default(f)
        allowed = f.allowed
        if parent is _FAILED:
            self.v[path] = _FAILED
            return _FAILED
        value = self.child(parent, path, key)
        if value is _MISSING or (f.nullable and value is None):
            self.v[path] = default
            return default
        u = f" {unit}" if unit else ""
        if value is _FAILED:
            result: Any = _FAILED
        elif isinstance(value, bool) or not isinstance(value, (int, float)):
            want = f"数字（允许 {allowed}{u}）" if allowed else "数字"
            want_en = f"a number in {allowed}{u}" if allowed else "a number"
            self.type_error(path, value, want, want_en)
            result = _FAILED
        elif isinstance(value, float) and math.isnan(value):
            self.type_error(path, value, f"有限的数字（允许 {allowed}{u}）", f"a finite number in {allowed}{u}")
            result = _FAILED
        else:
            x = _to_float(value)
            if math.isinf(x):  # ±Infinity, or an integer beyond the double range
                self.range_error(code, path, value, allowed or "finite numbers", unit)
                result = _FAILED
            elif lo is not None and not _in_range(x, lo, hi, lo_open, hi_open):
                self.range_error(code, path, value, allowed, unit)
                result = _FAILED
            else:
                result = x
        self.v[path] = result
        return result

    def choice(self, parent: Any, path: str) -> Any:
        """The string-valued enumeration ``path`` of the field table: the key, its default when
        missing (an error if it has none), or _FAILED."""
        f = BY_PATH[path]
        key, allowed, code, default = f.key, f.choices, f.code, _default(f)
        if parent is _FAILED:
            self.v[path] = _FAILED
            return _FAILED
        value = self.child(parent, path, key)
        if value is _MISSING and default is not _MISSING:
            result: Any = default
        elif value is _FAILED:
            result = _FAILED
        elif value is _MISSING:
            self.choice_error(code, path, value, allowed)
            result = _FAILED
        elif not isinstance(value, str):
            self.type_error(path, value, f"字符串（{', '.join(allowed)}）", f"a string ({', '.join(allowed)})")
            result = _FAILED
        elif value not in allowed:
            self.choice_error(code, path, value, allowed)
            result = _FAILED
        else:
            result = value
        self.v[path] = result
        return result


def _default(f: Any) -> Any:
    """A field's default in the checker: ``_MISSING`` when it has none or it is derived later."""
    return _MISSING if f.default is REQUIRED or f.default is DERIVED else f.default


def _to_float(value: int | float) -> float:
    try:
        return float(value)
    except OverflowError:
        return math.inf if value > 0 else -math.inf


def _ok(*values: Any) -> bool:
    return all(v is not _FAILED for v in values)


# -- the sections of the document (SPEC §2.2–§2.11) ----------------------------------------------

def _section_area_mm2(kind: str, p: dict[str, float]) -> float:
    """Leg section area A_s of SPEC §2.5 [mm²] from parameters in mm."""
    if kind == "rect_solid":
        return p["a_mm"] * p["b_mm"]
    if kind == "rect_hollow":
        return p["a1_mm"] * p["b1_mm"] - p["a2_mm"] * p["b2_mm"]
    if kind == "circ_solid":
        return math.pi / 4.0 * p["D_mm"] ** 2
    return math.pi / 4.0 * (p["D1_mm"] ** 2 - p["D2_mm"] ** 2)


def section_area_error(kind: str, params: dict[str, float]) -> dict | None:
    """The ``E_SECTION_AREA`` rule of SPEC §2.5 on its own: A_s must be > 0 (open bound, 1e-9 mm²).

    :func:`validate` applies it after the inner < outer rule, which already implies it; it is
    exposed so that the rule can be exercised directly.

    Parameters
    ----------
    kind : str
        A section type of SPEC §2.5.
    params : dict
        Its parameters in mm, keyed as in the input (``a_mm`` …).

    Returns
    -------
    dict or None
        The error ``{code, field, message, message_en}`` (field ``legs.section``), or None.
    """
    area = _section_area_mm2(kind, params)
    if area > TOL:
        return None
    given = ", ".join(f"{k} = {_num(float(v))}" for k, v in params.items())
    return {
        "code": "E_SECTION_AREA",
        "field": "legs.section",
        "message": f"腿截面（{kind}：{given}）的面积 A_s = {_num(area)} mm²，必须大于 0 mm²。",
        "message_en": f"leg cross-section ({kind}: {given}) has area A_s = {_num(area)} mm²; "
                      f"it must be greater than 0 mm².",
    }


def _check_section(c: _Checker, legs: Any) -> tuple[Any, dict[str, float]]:
    """SPEC §2.5: (type or _FAILED, accepted parameters in mm)."""
    base = "legs.section"
    if legs is _FAILED:
        return _FAILED, {}
    sec = c.child(legs, base, "section")
    if sec is _FAILED:
        return _FAILED, {}
    if sec is _MISSING:  # SPEC §2.1: the default section, with its parameters' defaults
        kind = BY_PATH[base].default
        return kind, {f.key: f.default for f in SECTION_PARAMS[kind]}
    if not isinstance(sec, dict):
        c.type_error(base, sec, "JSON 对象", "a JSON object")
        return _FAILED, {}
    kind = c.choice(sec, f"{base}.type")
    if kind is _FAILED:
        return _FAILED, {}
    fields = SECTION_PARAMS[kind]
    keys = ", ".join(f.key for f in fields)
    given = [f for f in fields if f.key in sec]
    partial = kind in INNER_OUTER and given and len(given) < len(fields)
    params: dict[str, Any] = {}
    for f in fields:
        if partial and f.key not in sec:
            c.error("E_TYPE", f.path,
                    f"{f.zh} 缺失：空心截面的参数须全部给出或全部省略（{keys}）。",
                    f"{f.en} is missing: give all parameters of a hollow section or none ({keys}).")
            params[f.key] = _FAILED
            continue
        params[f.key] = c.number(sec, f.path)
    inner_failed = False
    for inner, outer in INNER_OUTER.get(kind, ()):
        if not _ok(params[inner], params[outer]):
            continue
        if not params[inner] < params[outer] - TOL:
            inner_failed = True
            path = f"{base}.{inner}"
            hz, he = c._head(path, params[inner])
            oz, oe = _label(f"{base}.{outer}")
            o = _num(params[outer])
            c.error("E_SECTION_INNER", path,
                    f"{hz} mm：内尺寸必须小于{oz} = {o} mm（允许 < {o} mm）。",
                    f"{he} mm: the inner dimension must be smaller than the {oe} = {o} mm "
                    f"(allowed < {o} mm).")
    if _ok(*params.values()) and not inner_failed:
        err = section_area_error(kind, params)
        if err is not None:
            c.errors.append(err)
            return _FAILED, {}
    if not _ok(*params.values()) or inner_failed:
        return _FAILED, {}
    return kind, params


def _check_layout(c: _Checker, doc: dict) -> Any:
    """SPEC §2.8: the layout as {cell: key} sorted by cell, or _FAILED."""
    layout = c.child(doc, "layout", "layout")
    if layout is _FAILED:
        return _FAILED
    if layout is not _MISSING and not isinstance(layout, dict):
        c.type_error("layout", layout, "JSON 对象（格 \"1\"…\"9\" → 仪器）", 'a JSON object (cell "1"…"9" -> instrument)')
        return _FAILED
    entries = layout if isinstance(layout, dict) else {}
    dups = getattr(entries, "duplicate_keys", frozenset())
    names = tuple(INSTRUMENTS)
    valid: list[tuple[str, str]] = []
    failed = False
    for cell in sorted(entries, key=str):
        cs = str(cell)
        path = f"layout.{cs}"
        value = entries[cell]
        cell_ok = isinstance(cell, str) and _CELL_RE.fullmatch(cell) is not None and cell not in dups
        if not cell_ok:
            failed = True
            vz, ve = _show(cs)
            why_zh = "格编号重复出现" if cell in dups else "格编号无效"
            why_en = "the cell id appears more than once" if cell in dups else "invalid cell id"
            c.error("E_LAYOUT_CELL", path,
                    f"布局格（{path}）= {vz}：{why_zh}，允许单个数字 \"1\"…\"9\"，每格至多一件仪器。",
                    f"layout cell ({path}) = {ve}: {why_en}; allowed: one digit \"1\"…\"9\", "
                    f"at most one instrument per cell.")
        if not isinstance(value, str):
            failed = True
            c.type_error(path, value, f"仪器名字符串（{', '.join(names)}）", f"an instrument key string ({', '.join(names)})")
        elif value not in INSTRUMENTS:
            failed = True
            c.choice_error("E_INSTRUMENT", path, value, names)
        elif cell_ok:
            valid.append((cell, value))
    seen: set[str] = set()
    for cell, key in valid:  # already in cell-string order
        if key in seen:
            failed = True
            path = f"layout.{cell}"
            hz, he = c._head(path, key)
            c.error("E_LAYOUT_DUPLICATE", path,
                    f"{hz}：该仪器已放在编号更小的格中，每件仪器至多放置一次。",
                    f"{he}: this instrument is already placed in a lower-numbered cell; "
                    f"each instrument may be placed at most once.")
        seen.add(key)
    if len(seen) < 3:
        failed = True
        placed = ", ".join(sorted(seen)) or "无"
        placed_en = ", ".join(sorted(seen)) or "none"
        c.error("E_LAYOUT_COUNT", "layout",
                f"仪器布局有效放置了 {len(seen)} 种仪器（{placed}）：至少需要 3 种不同的仪器（允许 3 – 5）。",
                f"instrument layout places {len(seen)} distinct valid instruments ({placed_en}); "
                f"at least 3 are required (allowed 3 – 5).")
    if failed:
        return _FAILED
    return {cell: key for cell, key in valid}


def _check(doc: Any) -> tuple[list[dict], dict[str, Any]]:
    """Run every rule of SPEC §2; returns (errors in §2.12 order, accepted values by path)."""
    c = _Checker()
    if not isinstance(doc, dict):
        c.type_error("", doc, "JSON 对象（输入文档）", "a JSON object (the input document)")
        return c.errors, c.v
    v = c.v

    # -- every field's own rule, in the order of the field table (SPEC §2.1) ------------------
    objects: dict[str, Any] = {"": doc}
    for f in FIELDS[1:]:
        parent = objects.get(f.parent, _FAILED)
        if f.path == "legs.section":  # type and parameters together (SPEC §2.5)
            v["legs.section.type"], v["legs.section"] = _check_section(c, parent)
        elif f.section is not None or f.path == "legs.section.type":
            continue  # read by _check_section
        elif f.kind == "object":
            objects[f.path] = c.container(parent, f.path, f.key)
        elif f.kind == "choice":
            c.choice(parent, f.path)
        elif f.kind == "layout":
            v["layout"] = _check_layout(c, parent)
        elif f.kind == "integer":
            _check_stride(c, parent)
        elif f.path == "gravity.g_mps2":
            _check_custom_g(c, parent, v["gravity.environment"])
        else:
            c.number(parent, f.path)
    traj, T_su, T_sw = v["swing_trajectory"], v["gait.T_su_s"], v["gait.T_sw_s"]
    a1, a2, dt = v["gait.a1"], v["gait.a2"], v["dt_s"]

    # -- cross-field rules, only on fields that passed their own check (SPEC §2.12) -----------
    for f in RELATIVE:  # T_s = 4 (T_su + T_sw), H and h_max from L1, L2 (SPEC §2.11)
        _check_relative(c, f)
    if traj == "rectangle" and _ok(a1, a2) and not a1 + a2 < 1.0 - TOL:
        hz, he = c._head("gait.a2", a2)
        c.error("E_TIMING", "gait.a2",
                f"{hz}：矩形轨迹要求 a1 + a2 < 1，而 a1 + a2 = {_num(a1 + a2)}（允许 a2 < {_num(1.0 - a1)}）。",
                f"{he}: a rectangle trajectory needs a1 + a2 < 1, but a1 + a2 = {_num(a1 + a2)} "
                f"(allowed a2 < {_num(1.0 - a1)}).")
    if _ok(dt, T_su, T_sw):
        bad = [n for n, T in (("T_su", T_su), ("T_sw", T_sw)) if abs(T / dt - round(T / dt)) > TOL]
        if bad:
            hz, he = c._head("dt_s", dt)
            which = " 和 ".join(bad)
            which_en = " and ".join(bad)
            c.error("E_TIMING", "dt_s",
                    f"{hz} s：{which} 不是 Δt 的整数倍（T_su = {_num(T_su)} s，T_sw = {_num(T_sw)} s；"
                    f"允许 {BY_PATH['dt_s'].allowed} s 且 T_su/Δt、T_sw/Δt 为整数）。",
                    f"{he} s does not divide {which_en} (T_su = {_num(T_su)} s, T_sw = {_num(T_sw)} s; "
                    f"allowed {BY_PATH['dt_s'].allowed} s with T_su/Δt and T_sw/Δt integers).")
    c.errors.sort(key=_sort_key)
    return c.errors, v


def _check_relative(c: _Checker, f: Any) -> None:
    """The range of ``f`` relative to other fields (:class:`~quadlab.engine.fields.Relative`).

    Checked only when ``f`` was given and it and the fields it follows passed their own checks. A
    one-point range (``gait.T_s``) is a consistency rule: ``E_TIMING`` beyond TOL; otherwise a value
    outside is ``E_RANGE``, the message quoting the SPEC notation and the bounds for this design.
    """
    rel, x = f.relative, c.v[f.path]
    refs = [c.v[p] for p in rel.of]
    if x is _MISSING or not _ok(x, *refs):
        return
    lo, hi = rel.bounds(refs)
    u = f" {f.unit}" if f.unit else ""
    if rel.lo == rel.hi:
        if abs(x - lo) > TOL:
            hz, he = c._head(f.path, x)
            c.error("E_TIMING", f.path, f"{hz}{u}：与 {f.bounds} = {_num(lo)}{u} 不一致（允许 {_num(lo)}{u}）。",
                    f"{he}{u} is inconsistent with {f.bounds} = {_num(lo)}{u} (allowed {_num(lo)}{u}).")
            c.v[f.path] = _FAILED
    elif not _in_range(x, lo, hi, rel.lo_open, rel.hi_open):
        c.range_error(f.code, f.path, x, f"{f.bounds} = {interval(lo, hi, rel.lo_open, rel.hi_open)}", f.unit)
        c.v[f.path] = _FAILED


def _check_custom_g(c: _Checker, gravity: Any, env: Any) -> None:
    """``gravity.g_mps2``: read and range-checked only for ``custom``, else the environment's g (SPEC §2.10)."""
    path = "gravity.g_mps2"
    if env != "custom":
        c.v[path] = GRAVITY[env] if _ok(env) else _FAILED
        return
    if c.number(gravity, path) is _MISSING:
        f = BY_PATH[path]
        c.error(f.code, path,
                f"{f.zh} = 缺失：重力环境为自定义（custom）时必须给出（允许 {f.allowed} {f.unit}）。",
                f"{f.en} = missing: required when the environment is custom "
                f"(allowed {f.allowed} {f.unit}).")
        c.v[path] = _FAILED


def _check_stride(c: _Checker, doc: dict) -> None:
    """``timeseries_stride``: an integer ≥ 1 (2.0 accepted, 2.5 E_RANGE), at most 2**53."""
    path = "timeseries_stride"
    f = BY_PATH[path]
    lo, hi = int(f.lo), int(f.hi)
    value = c.child(doc, path, path)
    allowed = f"integer {lo} – {hi}"
    if value is _MISSING:
        c.v[path] = f.default
        return
    c.v[path] = _FAILED
    if value is _FAILED:
        return
    if isinstance(value, bool) or not isinstance(value, (int, float)) or (isinstance(value, float) and math.isnan(value)):
        c.type_error(path, value, f"整数（允许 {lo} – {hi}）", f"an integer in {lo} – {hi}")
        return
    if isinstance(value, float) and not (math.isfinite(value) and value.is_integer()):
        hz, he = c._head(path, value)
        c.error("E_RANGE", path, f"{hz}：必须是整数（允许 {lo} – {hi} 的整数）。",
                f"{he} must be an integer (allowed {allowed}).")
        return
    n = int(value)
    if not lo <= n <= hi:
        c.range_error("E_RANGE", path, value, allowed, "")
        return
    c.v[path] = n


# ------------------------------------------------------------------------------------------------
# Normalised input (SPEC §6.1) and the Design (SI, SPEC §3.1)
# ------------------------------------------------------------------------------------------------


def _normalised(v: dict[str, Any]) -> dict[str, Any]:
    kind = v["legs.section.type"]
    L1, L2 = v["legs.L1_mm"], v["legs.L2_mm"]
    H = v["gait.H_mm"] if v["gait.H_mm"] is not _MISSING else L1  # SPEC §2.11 defaults: H = L1,
    h_max = v["gait.h_max_mm"] if v["gait.h_max_mm"] is not _MISSING else L2 / 4.0  # h_max = L2/4
    T_su, T_sw = v["gait.T_su_s"], v["gait.T_sw_s"]
    T_s = BY_PATH["gait.T_s"].relative.bounds((T_su, T_sw))[0]  # SPEC §2.11: T = 4 (T_su + T_sw)
    return {
        "frame": {
            "material": v["frame.material"],
            "length_mm": v["frame.length_mm"],
            "width_mm": v["frame.width_mm"],
        },
        "legs": {
            "material": v["legs.material"],
            "section": {"type": kind, **{k: float(x) for k, x in v["legs.section"].items()}},
            "L1_mm": L1,
            "L2_mm": L2,
        },
        "slope_deg": v["slope_deg"],
        "layout": dict(v["layout"]),
        "swing_trajectory": v["swing_trajectory"],
        "gravity": {"environment": v["gravity.environment"], "g_mps2": float(v["gravity.g_mps2"])},
        "gait": {
            "T_su_s": T_su,
            "T_sw_s": T_sw,
            "T_s": T_s,
            "H_mm": float(H),
            "h_max_mm": float(h_max),
            "a1": v["gait.a1"],
            "a2": v["gait.a2"],
            "k_S": v["gait.k_S"],
            "mu": v["gait.mu"],
        },
        "dt_s": v["dt_s"],
        "s_ref": v["s_ref"],
        "timeseries_stride": v["timeseries_stride"],
    }


def _design(norm: dict[str, Any]) -> Design:
    """The frozen Design in SI units (SPEC §3.1) from the normalised document."""
    frame, legs, gait = norm["frame"], norm["legs"], norm["gait"]
    sec = legs["section"]
    params = {k: x for k, x in sec.items() if k != "type"}
    A_s = _section_area_mm2(sec["type"], params) * 1e-6  # mm² -> m²
    cell_mass = np.zeros(9)
    for cell, key in norm["layout"].items():  # SPEC §3.6: cell j at index j-1
        cell_mass[int(cell) - 1] = INSTRUMENTS[key].mass_kg
    cell_mass.setflags(write=False)
    return Design(
        rho1=MATERIALS[frame["material"]].density_kg_m3,
        rho2=MATERIALS[legs["material"]].density_kg_m3,
        l=frame["length_mm"] * 1e-3,
        w=frame["width_mm"] * 1e-3,
        d=FRAME_THICKNESS_M,
        section=sec["type"],
        A_s=A_s,
        L1=legs["L1_mm"] * 1e-3,
        L2=legs["L2_mm"] * 1e-3,
        theta=math.radians(norm["slope_deg"]),
        cell_mass=cell_mass,
        trajectory=norm["swing_trajectory"],
        g=norm["gravity"]["g_mps2"],
        T_su=gait["T_su_s"],
        T_sw=gait["T_sw_s"],
        H=gait["H_mm"] * 1e-3,
        h_max=gait["h_max_mm"] * 1e-3,
        a1=gait["a1"],
        a2=gait["a2"],
        k_S=gait["k_S"],
        mu=gait["mu"],
        dt=norm["dt_s"],
        s_ref=norm["s_ref"],
        stride=norm["timeseries_stride"],
        input=norm,
    )


def _validate(doc: object) -> Design | list[dict]:
    errors, values = _check(doc)
    if errors:
        return errors
    norm = _normalised(values)
    # The pydantic model is the typed schema of the normalised document; every accepted value
    # must satisfy it (a failure here is a bug in the rules above, not a user error).
    model = InputDocument.model_validate(norm)
    return _design(model.model_dump())


def validate(doc: object) -> Design | list[dict]:
    """Validate an input document (SPEC §2) and convert it to SI (SPEC §3.1).

    Parameters
    ----------
    doc : object
        The parsed input document, normally a dict from :func:`parse_json` (which also reports
        duplicate keys) or from any JSON parser. Anything else is accepted and reported.

    Returns
    -------
    Design or list of dict
        The frozen :class:`~quadlab.engine.design.Design` (m, rad, kg/m³, m², m/s², s) with the
        normalised input of SPEC §6.1 in ``Design.input``; or, for invalid input, every error as
        ``{"code", "field", "message", "message_en"}`` in the order of SPEC §2.12.

    Notes
    -----
    Never raises. NaN is ``E_TYPE``; ±Infinity is out of range (module docstring).
    """
    try:
        return _validate(doc)
    except Exception as exc:  # last resort: the contract is "never raises"
        return [{
            "code": "E_TYPE",
            "field": "",
            "message": f"无法读取输入文档（{type(exc).__name__}）。",
            "message_en": f"the input document could not be read ({type(exc).__name__}: {exc}).",
        }]


# ------------------------------------------------------------------------------------------------
# The input documents of SPEC §7's worked examples (embedded; the CLI prints them)
# ------------------------------------------------------------------------------------------------

_EX_LEGS = {
    "material": "titanium_alloy",
    "section": {"type": "rect_solid", "a_mm": 30, "b_mm": 40},
    "L1_mm": 380,
    "L2_mm": 420,
}
EXAMPLE_INPUTS = MappingProxyType({
    # SPEC §7.1 — the guide's layout ① on a 10° lunar slope (falls).
    1: json.dumps({
        "frame": {"material": "aluminium_alloy", "length_mm": 900, "width_mm": 600},
        "legs": _EX_LEGS,
        "slope_deg": 10,
        "layout": {"2": "mass_spectrometer", "4": "camera", "5": "solar_panel",
                   "6": "radio_antenna", "8": "robotic_arm"},
        "swing_trajectory": "rectangle",
        "gravity": {"environment": "moon"},
    }),
    # SPEC §7.2 — centre-column layout (completes).
    2: json.dumps({
        "frame": {"material": "aluminium_alloy", "length_mm": 900, "width_mm": 600},
        "legs": _EX_LEGS,
        "slope_deg": 10,
        "layout": {"2": "robotic_arm", "5": "radio_antenna", "8": "solar_panel"},
        "swing_trajectory": "rectangle",
        "gravity": {"environment": "moon"},
    }),
    # SPEC §7.3 — level ground, Earth gravity, ellipse, hollow round legs (completes).
    3: json.dumps({
        "frame": {"material": "titanium_alloy", "length_mm": 1000, "width_mm": 700},
        "legs": {"material": "aluminium_alloy",
                 "section": {"type": "circ_hollow", "D1_mm": 40, "D2_mm": 32},
                 "L1_mm": 350, "L2_mm": 400},
        "slope_deg": 0,
        "layout": {"1": "camera", "3": "mass_spectrometer", "5": "robotic_arm", "8": "solar_panel"},
        "swing_trajectory": "ellipse",
        "gravity": {"environment": "earth"},
    }),
})
del _EX_LEGS


def example_input(n: int) -> dict:
    """A fresh copy of the input document of SPEC §7's example ``n`` (1, 2 or 3).

    Raises
    ------
    ValueError
        If ``n`` is not 1, 2 or 3.
    """
    if n not in EXAMPLE_INPUTS:
        raise ValueError(f"example must be 1, 2 or 3, got {n!r}")
    return json.loads(EXAMPLE_INPUTS[n])
