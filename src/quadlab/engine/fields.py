"""Every field of the input document, once (SPEC §2.1–§2.11): the declarative field table.

One row per field, in the order of SPEC §2.1 (which is also the order of the error list of
§2.12): its dotted path, kind, unit, default, range, SPEC section and its labels in zh-CN and
English. :mod:`quadlab.engine.inputs` derives from it the validation order, the messages' labels
and ranges, the pydantic model's defaults and descriptions and the JSON Schema of the request
body (:func:`input_json_schema`); ``python -m quadlab.service.contract`` writes it for the front end
(``web/src/model/generated/fields.ts``, with the owning step of each field from the step table of
:mod:`quadlab.assessment.steps`). Nothing restates a range or a default.

Units are the input units of SPEC §2 (mm, deg, s, m/s²); ``""`` is dimensionless.
"""
from __future__ import annotations

from dataclasses import dataclass
from types import MappingProxyType
from typing import Any, Literal

from quadlab.engine.catalog import (
    ENVIRONMENTS as _ENVS,
    GRAVITY,
    INSTRUMENTS,
    MATERIALS,
    SECTION_TYPES,
    SECTIONS,
    TRAJECTORIES,
    TRAJECTORY_NAMES,
)

__all__ = ["Field", "Relative", "FIELDS", "RELATIVE", "BY_PATH", "REQUIRED", "DERIVED", "SECTION_PARAMS", "INNER_OUTER",
           "MAX_STRIDE", "TOL", "ENVIRONMENTS", "CHOICE_NAMES", "interval", "number_text", "relative_span", "default_document",
           "ERROR_CODES", "input_json_schema", "echoed_json_schema"]

TOL = 1e-9  # SPEC §2.11 Decision (range boundaries): tolerance in input units.
# SPEC §2.12 error codes (the ``code`` of an invalid-input document's errors)
ERROR_CODES = ("E_MATERIAL", "E_RANGE", "E_SECTION_TYPE", "E_SECTION_INNER", "E_SECTION_AREA",
               "E_LAYOUT_CELL", "E_LAYOUT_DUPLICATE", "E_LAYOUT_COUNT", "E_INSTRUMENT", "E_TRAJECTORY",
               "E_GRAVITY", "E_TIMING", "E_TYPE")
MAX_STRIDE = 2**53  # largest integer an IEEE double (a JSON number) holds exactly.
ENVIRONMENTS = (*GRAVITY, "custom")
# every choice value -> (zh, en) name shown beside it in a message
CHOICE_NAMES = MappingProxyType({
    **{k: (n.zh, n.en) for table in (MATERIALS, INSTRUMENTS, SECTIONS, TRAJECTORY_NAMES, _ENVS)
       for k, n in table.items()},
    "custom": ("自定义", "custom"),
})


class _Marker:
    __slots__ = ("name",)

    def __init__(self, name: str) -> None:
        self.name = name

    def __repr__(self) -> str:
        return self.name


REQUIRED = _Marker("REQUIRED")  # no default: a missing value is an error (SPEC §2.1)
DERIVED = _Marker("DERIVED")  # the default is computed from other fields (H = L1, h_max = L2/4, T)

Kind = Literal["object", "number", "integer", "choice", "layout"]


@dataclass(frozen=True)
class Relative:
    """A range proportional to other fields: ``[lo·Σ, hi·Σ]`` with Σ the sum of the fields ``of``.

    ``lo``/``hi`` are dimensionless factors, ``lo_open``/``hi_open`` mark open ends (compared with
    :data:`TOL` like a field's own range). SPEC §2.11: ``gait.H_mm`` is
    ``Relative(("legs.L1_mm", "legs.L2_mm"), 0.25, 0.90)`` (0.25 (L1+L2) – 0.90 (L1+L2)),
    ``gait.h_max_mm`` is ``Relative(("legs.L2_mm",), 0.0, 0.5, lo_open=True)`` ((0, L2/2]) and
    ``gait.T_s`` is ``Relative(("gait.T_su_s", "gait.T_sw_s"), 4.0, 4.0)`` — one point, so a
    consistency rule (4 (T_su + T_sw); ``E_TIMING`` when a given value differs).
    """

    of: tuple[str, ...]
    lo: float
    hi: float
    lo_open: bool = False
    hi_open: bool = False

    def bounds(self, values: tuple[float, ...] | list[float]) -> tuple[float, float]:
        """(lo·Σ, hi·Σ) in the field's unit for the values of ``of`` (same order, their units)."""
        total = sum(values)
        return self.lo * total, self.hi * total


@dataclass(frozen=True)
class Field:
    """One input field.

    ``lo``/``hi`` (with ``lo_open``/``hi_open``) are the field's own range, compared with the
    tolerance :data:`TOL`. A range that depends on other fields is ``relative`` (a
    :class:`Relative`: factors of the sum of other fields, checked by the cross-field rules of
    SPEC §2.12 once those fields passed their own checks); then ``lo``/``hi`` are None and
    ``bounds`` is its text in SPEC §2.11's notation, which the messages quote. ``bounds`` is also
    the text of the layout's count rule ("3 – 5"). ``code`` is the error code of a value outside the
    range or the choices. ``section`` names the section type a ``legs.section.*`` parameter belongs
    to; ``inner_of`` the outer parameter an inner one must stay below. ``ui_default`` is what an
    input screen starts with when SPEC gives no default.
    """

    path: str
    kind: Kind
    zh: str
    en: str
    spec: str
    unit: str = ""
    default: Any = REQUIRED
    lo: float | None = None
    hi: float | None = None
    lo_open: bool = False
    hi_open: bool = False
    bounds: str | None = None
    relative: Relative | None = None
    choices: tuple[str, ...] = ()
    code: str = "E_RANGE"
    nullable: bool = False
    section: str | None = None
    inner_of: str | None = None
    teacher: bool = False
    ui_default: Any = None

    @property
    def key(self) -> str:
        """The last part of the path (``length_mm`` of ``frame.length_mm``)."""
        return self.path.rsplit(".", 1)[-1]

    @property
    def parent(self) -> str:
        """The path of the enclosing object ("" for a top-level field)."""
        return self.path.rsplit(".", 1)[0] if "." in self.path else ""

    @property
    def allowed(self) -> str | None:
        """The allowed range as text ("600 – 1200", "(0, 1]"), or None for a choice/object."""
        if self.lo is not None:
            return interval(self.lo, self.hi, self.lo_open, self.hi_open)
        return self.bounds


def number_text(x: float) -> str:
    """A bound or value as short text: 600 rather than 600.0, repr otherwise."""
    if isinstance(x, float) and x.is_integer() and abs(x) <= 2**53:
        return str(int(x))
    return repr(x)


def interval(lo: float, hi: float, lo_open: bool = False, hi_open: bool = False) -> str:
    """A range as text: "600 – 1200" when closed, "(0, 1]" with an open end (SPEC §2.11)."""
    if not lo_open and not hi_open:
        return f"{number_text(lo)} – {number_text(hi)}"
    return f"{'(' if lo_open else '['}{number_text(lo)}, {number_text(hi)}{')' if hi_open else ']'}"


def _mm(path: str, zh: str, en: str, spec: str, default: float, lo: float, hi: float, **kw: Any) -> Field:
    return Field(path, "number", zh, en, spec, unit="mm", default=default, lo=lo, hi=hi, **kw)


def _object_field(path: str, zh: str, en: str, spec: str, **kw: Any) -> Field:
    return Field(path, "object", zh, en, spec, code="E_TYPE", **kw)


_OUTER = (5.0, 80.0)  # SPEC §2.5 Decision (ranges): outer parameters 5 – 80 mm, inner 1 – 79 mm
_INNER = (1.0, 79.0)

FIELDS: tuple[Field, ...] = (
    _object_field("", "输入文档", "input document", "§2.1"),
    # SPEC §2.2, §2.4 — the frame
    _object_field("frame", "机架", "frame", "§2.4"),
    Field("frame.material", "choice", "机架材料", "frame material", "§2.2", choices=tuple(MATERIALS),
          code="E_MATERIAL", ui_default="aluminium_alloy"),
    _mm("frame.length_mm", "机架长度 l", "frame length l", "§2.4", 900.0, 600.0, 1200.0),
    _mm("frame.width_mm", "机架宽度 w", "frame width w", "§2.4", 600.0, 400.0, 800.0),
    # SPEC §2.2, §2.5, §2.6 — the legs
    _object_field("legs", "腿", "legs", "§2.5"),
    Field("legs.material", "choice", "腿材料", "leg material", "§2.2", choices=tuple(MATERIALS),
          code="E_MATERIAL", ui_default="titanium_alloy"),
    # a missing legs.section is this type with its parameters' defaults (SPEC §2.1)
    _object_field("legs.section", "腿截面", "leg cross-section", "§2.5", default="rect_solid"),
    Field("legs.section.type", "choice", "截面类型", "cross-section type", "§2.5", choices=SECTION_TYPES,
          code="E_SECTION_TYPE", ui_default="rect_solid"),
    _mm("legs.section.a_mm", "截面宽 a", "section width a", "§2.5", 30.0, *_OUTER, section="rect_solid"),
    _mm("legs.section.b_mm", "截面高 b", "section height b", "§2.5", 40.0, *_OUTER, section="rect_solid"),
    _mm("legs.section.a1_mm", "外宽 a1", "outer width a1", "§2.5", 30.0, *_OUTER, section="rect_hollow"),
    _mm("legs.section.b1_mm", "外高 b1", "outer height b1", "§2.5", 40.0, *_OUTER, section="rect_hollow"),
    _mm("legs.section.a2_mm", "内宽 a2", "inner width a2", "§2.5", 24.0, *_INNER, section="rect_hollow",
        inner_of="a1_mm"),
    _mm("legs.section.b2_mm", "内高 b2", "inner height b2", "§2.5", 34.0, *_INNER, section="rect_hollow",
        inner_of="b1_mm"),
    _mm("legs.section.D_mm", "直径 D", "diameter D", "§2.5", 40.0, *_OUTER, section="circ_solid"),
    _mm("legs.section.D1_mm", "外径 D1", "outer diameter D1", "§2.5", 40.0, *_OUTER, section="circ_hollow"),
    _mm("legs.section.D2_mm", "内径 D2", "inner diameter D2", "§2.5", 32.0, *_INNER, section="circ_hollow",
        inner_of="D1_mm"),
    _mm("legs.L1_mm", "大腿长度 L1", "thigh length L1", "§2.6", 380.0, 320.0, 420.0),
    _mm("legs.L2_mm", "小腿长度 L2", "shank length L2", "§2.6", 420.0, 360.0, 480.0),
    # SPEC §2.7 – §2.10
    Field("slope_deg", "number", "坡度角 θ", "slope angle θ", "§2.7", unit="deg", default=10.0, lo=0.0, hi=30.0),
    Field("layout", "layout", "仪器布局", "instrument layout", "§2.8", choices=tuple(INSTRUMENTS),
          bounds="3 – 5", code="E_LAYOUT_COUNT"),
    Field("swing_trajectory", "choice", "摆动轨迹", "swing trajectory", "§2.9", default="rectangle",
          choices=TRAJECTORIES, code="E_TRAJECTORY"),
    _object_field("gravity", "重力环境", "gravity", "§2.10"),
    Field("gravity.environment", "choice", "重力环境", "gravity environment", "§2.10", default="moon",
          choices=ENVIRONMENTS, code="E_GRAVITY"),
    Field("gravity.g_mps2", "number", "自定义重力加速度 g", "custom gravity g", "§2.10", unit="m/s²",
          default=DERIVED, lo=0.1, hi=20.0, code="E_GRAVITY"),
    # SPEC §2.11 — teacher settings
    _object_field("gait", "步态参数", "gait parameters", "§2.11", teacher=True),
    Field("gait.T_su_s", "number", "支撑相时长 T_su", "support-phase duration T_su", "§2.11", unit="s",
          default=10.0, lo=1.0, hi=60.0, teacher=True),
    Field("gait.T_sw_s", "number", "摆动相时长 T_sw", "swing-phase duration T_sw", "§2.11", unit="s",
          default=10.0, lo=1.0, hi=60.0, teacher=True),
    Field("gait.T_s", "number", "完整周期 T", "cycle duration T", "§2.11", unit="s", default=DERIVED,
          relative=Relative(("gait.T_su_s", "gait.T_sw_s"), 4.0, 4.0), bounds="4 (T_su + T_sw)",
          nullable=True, teacher=True),
    Field("gait.H_mm", "number", "期望机身高度 H", "body height H", "§2.11", unit="mm", default=DERIVED,
          relative=Relative(("legs.L1_mm", "legs.L2_mm"), 0.25, 0.90), bounds="0.25 (L1+L2) – 0.90 (L1+L2)",
          nullable=True, teacher=True),
    Field("gait.h_max_mm", "number", "抬腿高度 h_max", "foot lift height h_max", "§2.11", unit="mm",
          default=DERIVED, relative=Relative(("legs.L2_mm",), 0.0, 0.5, lo_open=True), bounds="(0, L2/2]",
          nullable=True, teacher=True),
    Field("gait.a1", "number", "抬腿阶段时间系数 a1", "lift-stage fraction a1", "§2.11", default=0.5,
          lo=0.0, hi=1.0, lo_open=True, hi_open=True, teacher=True),
    Field("gait.a2", "number", "落腿阶段时间系数 a2", "lowering-stage fraction a2", "§2.11", default=0.25,
          lo=0.0, hi=1.0, lo_open=True, hi_open=True, teacher=True),
    Field("gait.k_S", "number", "步长系数 k_S", "step-length coefficient k_S", "§2.11", default=0.4,
          lo=0.0, hi=1.0, lo_open=True, teacher=True),
    Field("gait.mu", "number", "静摩擦系数 μ", "friction coefficient μ", "§2.11", default=0.1,
          lo=0.0, hi=2.0, teacher=True),
    Field("dt_s", "number", "采样步长 Δt", "sampling step Δt", "§2.11", unit="s", default=0.01,
          lo=0.001, hi=0.1, teacher=True),
    Field("s_ref", "number", "满分稳定性参考值 s_ref", "reference stability s_ref", "§2.11", default=1.0,
          lo=0.0, hi=2.0, lo_open=True, teacher=True),
    Field("timeseries_stride", "integer", "时间序列抽样间隔", "time-series stride", "§2.11", default=1,
          lo=1.0, hi=float(MAX_STRIDE)),
)
BY_PATH = MappingProxyType({f.path: f for f in FIELDS})
# the fields whose range is relative to other fields, in table order (cross-field rules, SPEC §2.12)
RELATIVE: tuple[Field, ...] = tuple(f for f in FIELDS if f.relative is not None)
# SPEC §2.5: section type -> its parameter fields in the order of §2.5
SECTION_PARAMS = MappingProxyType({
    kind: tuple(f for f in FIELDS if f.section == kind) for kind in SECTION_TYPES
})
# hollow section type -> (inner key, outer key) pairs
INNER_OUTER = MappingProxyType({
    kind: tuple((f.key, f.inner_of) for f in params if f.inner_of)
    for kind, params in SECTION_PARAMS.items() if any(f.inner_of for f in params)
})


def relative_span(f: Field) -> tuple[float, float]:
    """The widest range a relative field can have over every valid value of the fields it follows.

    ``(lo·Σ lo_i, hi·Σ hi_i)`` with the referenced fields' own ranges (factors are ≥ 0), e.g.
    ``gait.H_mm`` over L1 ∈ [320, 420], L2 ∈ [360, 480]: (170, 810) mm; ``gait.T_s``: (8, 480) s.
    """
    rel = f.relative
    if rel is None:
        raise ValueError(f"{f.path} has no relative range")
    refs = [BY_PATH[p] for p in rel.of]
    return rel.bounds([r.lo for r in refs])[0], rel.bounds([r.hi for r in refs])[1]


def default_document() -> dict[str, Any]:
    """The input document an input screen starts with (SPEC §2 defaults, ``ui_default`` where SPEC
    has none), in the key order of §2.1; input units.

    The layout is empty (the student places 3 – 5 instruments); ``legs.section`` is the default
    type with its parameters' defaults. A derived field is ``null`` when it is nullable and not fixed
    by other fields (``gait.H_mm``, ``gait.h_max_mm``: SPEC §2.11's defaults from the student's
    legs), and left out otherwise (``gait.T_s`` = 4 (T_su + T_sw); ``gravity.g_mps2``, read only
    for a custom environment).
    """
    doc: dict[str, Any] = {}
    objects: dict[str, dict[str, Any]] = {"": doc}
    for f in FIELDS[1:]:
        if f.parent.startswith("legs.section"):
            continue  # written with legs.section
        parent = objects[f.parent]
        if f.path == "legs.section":
            kind = f.default
            parent[f.key] = {"type": kind, **{p.key: p.default for p in SECTION_PARAMS[kind]}}
        elif f.kind == "object":
            parent[f.key] = objects[f.path] = {}
        elif f.kind == "layout":
            parent[f.key] = {}
        elif f.default is DERIVED:
            fixed = f.relative is not None and f.relative.lo == f.relative.hi
            if f.nullable and not fixed:
                parent[f.key] = None
        else:
            parent[f.key] = f.ui_default if f.default is REQUIRED else f.default
    return doc


# ------------------------------------------------------------------------------------------------
# The JSON Schema of the input document as a client sends it (SPEC §2.1; OpenAPI 3.1 / draft 2020-12)
# ------------------------------------------------------------------------------------------------

def _annotate(f: Field, schema: dict[str, Any]) -> dict[str, Any]:
    unit = f" [{f.unit}]" if f.unit else ""
    out: dict[str, Any] = {"title": f.en, "description": f"{f.en}{unit} — {f.zh} (SPEC {f.spec})", **schema,
                           "x-label-zh": f.zh, "x-spec": f.spec}
    if f.unit:
        out["x-unit"] = f.unit
    if f.bounds and f.lo is None:
        out["x-allowed"] = f.bounds
    if f.relative is not None:
        r = f.relative
        out["x-relative"] = {"of": list(r.of), "lo": r.lo, "hi": r.hi, "loOpen": r.lo_open, "hiOpen": r.hi_open}
    if f.code != "E_RANGE" or f.kind == "number":
        out["x-error-code"] = f.code
    return out


def _leaf(f: Field) -> dict[str, Any]:
    if f.kind == "choice":
        s: dict[str, Any] = {"type": "string", "enum": list(f.choices)}
    else:
        s = {"type": "integer" if f.kind == "integer" else "number"}
        if f.lo is not None:
            s["exclusiveMinimum" if f.lo_open else "minimum"] = f.lo if f.kind == "number" else int(f.lo)
            s["exclusiveMaximum" if f.hi_open else "maximum"] = f.hi if f.kind == "number" else int(f.hi)
        if f.nullable:
            s["type"] = [s["type"], "null"]
    if f.default is not REQUIRED and f.default is not DERIVED:
        s["default"] = f.default
    return _annotate(f, s)


def _object(path: str, members: list[Field]) -> dict[str, Any]:
    props = {m.key: _schema_of(m) for m in members}
    required = [m.key for m in members if _required(m)]
    s: dict[str, Any] = {"type": "object", "properties": props}
    if required:
        s["required"] = required
    return _annotate(BY_PATH[path], s) if path else s


def _required(f: Field) -> bool:
    """A field without default; an object is required when one of its members is (SPEC §2.1)."""
    if f.kind == "object":
        return f.path != "legs.section" and any(_required(m) for m in _children(f.path))
    return f.default is REQUIRED


def _children(path: str) -> list[Field]:
    return [f for f in FIELDS if f.path and f.parent == path and f.section is None]


def _section_schema() -> dict[str, Any]:
    variants = []
    for kind, params in SECTION_PARAMS.items():
        props: dict[str, Any] = {"type": {"const": kind}}
        props.update({p.key: _leaf(p) for p in params})
        variants.append({"type": "object", "title": kind, "properties": props, "required": ["type"]})
    s = {"type": "object", "oneOf": variants, "discriminator": {"propertyName": "type"},
         "default": {"type": (kind := BY_PATH["legs.section"].default),
                     **{p.key: p.default for p in SECTION_PARAMS[kind]}}}
    return _annotate(BY_PATH["legs.section"], s)


def _schema_of(f: Field) -> dict[str, Any]:
    if f.path == "legs.section":
        return _section_schema()
    if f.kind == "object":
        return _object(f.path, _children(f.path))
    if f.kind == "layout":
        return _annotate(f, {"type": "object", "propertyNames": {"pattern": "^[1-9]$"},
                             "additionalProperties": {"type": "string", "enum": list(f.choices)},
                             "minProperties": 3, "maxProperties": len(f.choices)})
    return _leaf(f)


def input_json_schema() -> dict[str, Any]:
    """The JSON Schema of the SPEC §2.1 input document, derived from :data:`FIELDS`.

    Bounds are the field's own range (``minimum``/``exclusiveMinimum`` …; SPEC compares them with
    a tolerance of 1e-9, ``x-tolerance``); ranges that depend on other fields are given as text in
    ``x-allowed`` and as data in ``x-relative`` (``{of, lo, hi, loOpen, hiOpen}``: factors of the
    sum of the fields ``of``, :class:`Relative`). Each property carries its zh-CN label (``x-label-zh``), SPEC section (``x-spec``),
    unit (``x-unit``) and error code (``x-error-code``). Unknown keys are ignored (SPEC §2.1).
    """
    s = _object("", _children(""))
    return {"title": "InputDocument", "description": "SPEC §2.1 input document (input units)",
            **s, "x-tolerance": TOL}



# ------------------------------------------------------------------------------------------------
# The JSON Schema of the normalised input document as a result echoes it (SPEC §6.1 ``input``)
# ------------------------------------------------------------------------------------------------

def _bound(x: float) -> float | int:
    """A schema bound: integral values as integers (``0``, not ``0.0``)."""
    return int(x) if float(x).is_integer() else x


def _echoed_number(f: Field) -> dict[str, Any]:
    """Bounds every accepted value satisfies: closed ends widened by TOL (SPEC §2.11), open ends at
    the bound itself (an accepted value is more than TOL inside). A relative range takes the widest
    span over the referenced fields' ranges, each of those widened by TOL as well."""
    if f.kind == "integer":
        return {"type": "integer", "minimum": int(f.lo), "maximum": int(f.hi)}
    s: dict[str, Any] = {"type": "number"}
    if f.relative is not None:
        rel, refs = f.relative, [BY_PATH[p] for p in f.relative.of]
        lo = rel.bounds([r.lo - TOL for r in refs])[0]
        hi = rel.bounds([r.hi + TOL for r in refs])[1]
        lo_open, hi_open = rel.lo_open, rel.hi_open
    else:
        lo, hi, lo_open, hi_open = f.lo, f.hi, f.lo_open, f.hi_open
    if lo_open:
        s["exclusiveMinimum"] = _bound(lo)
    else:
        s["minimum"] = lo - TOL
    if hi_open:
        s["exclusiveMaximum"] = _bound(hi)
    else:
        s["maximum"] = hi + TOL
    return s


def _echoed_object(members: list[Field]) -> dict[str, Any]:
    props = {m.key: _echoed(m) for m in members}
    return {"type": "object", "properties": props, "required": list(props), "additionalProperties": False}


def _echoed(f: Field) -> dict[str, Any]:
    if f.path == "legs.section":
        return {"oneOf": [
            {"type": "object",
             "properties": {"type": {"const": kind}, **{p.key: _echoed_number(p) for p in params}},
             "required": ["type", *(p.key for p in params)], "additionalProperties": False}
            for kind, params in SECTION_PARAMS.items()]}
    if f.kind == "object":
        return _echoed_object(_children(f.path))
    if f.kind == "layout":
        return {"type": "object", "patternProperties": {"^[1-9]$": {"enum": list(f.choices)}},
                "additionalProperties": False, "minProperties": 3, "maxProperties": len(f.choices)}
    if f.kind == "choice":
        return {"enum": list(f.choices)}
    return _echoed_number(f)


def echoed_json_schema() -> dict[str, Any]:
    """The JSON Schema of the *normalised* input document (SPEC §6.1), derived from :data:`FIELDS`.

    What a result echoes in ``input``: every key present (``required``, no others), defaults
    resolved (``gravity.g_mps2`` the environment's g, ``gait.T_s``, ``gait.H_mm`` and
    ``gait.h_max_mm`` numbers), the section as one of its four shapes and the layout as cells
    "1"…"9". Bounds: see :func:`_echoed_number`. ``quadlab.result_schema`` puts it into
    ``docs/result.schema.json``; the request body's schema is :func:`input_json_schema`.
    """
    return _echoed_object(_children(""))
