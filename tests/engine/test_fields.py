"""The declarative field table (issue 8): it states SPEC §2's ranges and defaults, and the validator,
the pydantic model and the JSON Schema follow it."""
import copy
import math

import jsonschema
import pytest

from quadlab.engine.fields import (
    BY_PATH,
    DERIVED,
    ERROR_CODES,
    FIELDS,
    RELATIVE,
    REQUIRED,
    default_document,
    echoed_json_schema,
    input_json_schema,
    relative_span,
)
from quadlab.engine.inputs import InputDocument, example_input, validate

# SPEC §2.4–§2.11, copied by hand from the SPEC's tables: path -> (lo, hi, lo_open, hi_open, default)
SPEC = {
    "frame.length_mm": (600, 1200, False, False, 900),
    "frame.width_mm": (400, 800, False, False, 600),
    "legs.section.a_mm": (5, 80, False, False, 30),
    "legs.section.b_mm": (5, 80, False, False, 40),
    "legs.section.a1_mm": (5, 80, False, False, 30),
    "legs.section.b1_mm": (5, 80, False, False, 40),
    "legs.section.a2_mm": (1, 79, False, False, 24),
    "legs.section.b2_mm": (1, 79, False, False, 34),
    "legs.section.D_mm": (5, 80, False, False, 40),
    "legs.section.D1_mm": (5, 80, False, False, 40),
    "legs.section.D2_mm": (1, 79, False, False, 32),
    "legs.L1_mm": (320, 420, False, False, 380),
    "legs.L2_mm": (360, 480, False, False, 420),
    "slope_deg": (0, 30, False, False, 10),
    "gravity.g_mps2": (0.1, 20, False, False, None),
    "gait.T_su_s": (1, 60, False, False, 10),
    "gait.T_sw_s": (1, 60, False, False, 10),
    "gait.a1": (0, 1, True, True, 0.5),
    "gait.a2": (0, 1, True, True, 0.25),
    "gait.k_S": (0, 1, True, False, 0.4),
    "gait.mu": (0, 2, False, False, 0.1),
    "dt_s": (0.001, 0.1, False, False, 0.01),
    "s_ref": (0, 2, True, False, 1.0),
}
RANGED = [f for f in FIELDS if f.kind == "number" and f.lo is not None]


def test_the_table_states_the_spec_ranges_and_defaults():
    got = {f.path: (f.lo, f.hi, f.lo_open, f.hi_open, None if f.default is DERIVED else f.default) for f in RANGED}
    assert got == SPEC
    assert BY_PATH["frame.material"].default is REQUIRED and BY_PATH["layout"].default is REQUIRED
    assert [f.path for f in FIELDS if f.nullable] == ["gait.T_s", "gait.H_mm", "gait.h_max_mm"]


def test_every_field_has_labels_in_both_languages_and_a_spec_section():
    for f in FIELDS:
        assert f.zh and f.en and f.spec.startswith("§2.")
        assert any("\u4e00" <= ch <= "\u9fff" for ch in f.zh), f.path


def _doc_with(path: str, value: float) -> dict:
    doc = example_input(2)
    doc["swing_trajectory"] = "ellipse"  # a1 + a2 < 1 applies to rectangles only
    f = BY_PATH[path]
    if f.section:  # the section of that parameter: outer sizes at their maximum, inner ones at their minimum
        sec = {"type": f.section}
        for g in FIELDS:
            if g.section == f.section:
                sec[g.key] = g.lo if g.inner_of else g.hi
        doc["legs"]["section"] = sec
    if path == "gravity.g_mps2":
        doc["gravity"] = {"environment": "custom"}
    parent = doc
    for part in path.split(".")[:-1]:
        parent = parent.setdefault(part, {})
    parent[f.key] = value
    return doc


def _inside(f, at_lo: bool) -> float:
    x, is_open = (f.lo, f.lo_open) if at_lo else (f.hi, f.hi_open)
    step = 1e-6 if at_lo else -1e-6
    return x + step if is_open else x


@pytest.mark.parametrize("f", RANGED, ids=lambda f: f.path)
def test_the_validator_takes_its_bounds_from_the_table(f):
    for at_lo in (True, False):
        ok = validate(_doc_with(f.path, _inside(f, at_lo)))
        assert not isinstance(ok, list), (f.path, ok)
        beyond = (f.lo - 1e-6) if at_lo else (f.hi + 1e-6)
        errors = validate(_doc_with(f.path, beyond))
        assert isinstance(errors, list)
        mine = [e for e in errors if e["field"] == f.path]
        assert [e["code"] for e in mine] == [f.code], (f.path, errors)
        # the message names the field by its label, gives the value and the allowed range
        assert f.zh in mine[0]["message"] and f.en in mine[0]["message_en"]
        assert f.allowed in mine[0]["message"] and f.allowed in mine[0]["message_en"]


def test_error_order_is_the_table_order():
    doc = example_input(2)
    bad = {p: 1e9 for p in ("frame.length_mm", "legs.L1_mm", "slope_deg", "gait.mu", "dt_s", "s_ref")}
    for path, value in bad.items():
        parent = doc
        for part in path.split(".")[:-1]:
            parent = parent.setdefault(part, {})
        parent[path.rsplit(".", 1)[-1]] = value
    order = [f.path for f in FIELDS]
    fields = [e["field"] for e in validate(doc)]
    assert set(fields) == set(bad) and fields == sorted(fields, key=order.index)


def test_pydantic_model_defaults_come_from_the_table():
    schema = InputDocument.model_json_schema()
    assert schema["$defs"]["FrameInput"]["properties"]["length_mm"]["default"] == 900.0
    assert schema["$defs"]["GaitInput"]["properties"]["mu"]["x-allowed"] == "0 – 2"
    assert schema["properties"]["slope_deg"]["x-label-zh"] == "坡度角 θ"


def test_json_schema_accepts_the_spec_examples_and_refuses_what_the_validator_refuses():
    schema = input_json_schema()
    jsonschema.Draft202012Validator.check_schema(schema)
    v = jsonschema.Draft202012Validator(schema)
    for n in (1, 2, 3):
        assert not list(v.iter_errors(example_input(n))), n
    for path, value in (("frame.length_mm", 1300), ("slope_deg", -1), ("gait.a1", 1.0), ("gait.k_S", 0)):
        doc = _doc_with(path, value)
        assert isinstance(validate(doc), list)
        assert list(v.iter_errors(doc)), path
    doc = copy.deepcopy(example_input(2))
    doc["layout"] = {"1": "camera", "2": "robotic_arm"}  # two instruments: E_LAYOUT_COUNT
    assert list(v.iter_errors(doc)) and isinstance(validate(doc), list)
    doc["layout"] = {"01": "camera", "2": "robotic_arm", "3": "solar_panel"}  # "01": E_LAYOUT_CELL
    assert list(v.iter_errors(doc)) and isinstance(validate(doc), list)
    assert schema["properties"]["frame"]["properties"]["length_mm"]["maximum"] == 1200
    assert math.isclose(schema["properties"]["gait"]["properties"]["a1"]["exclusiveMaximum"], 1.0)
    assert schema["required"] == ["frame", "legs", "layout"]


# ---------------------------------------------------------------------------------------------
# Ranges relative to other fields (SPEC §2.11): data in the table, checked by the validator
# ---------------------------------------------------------------------------------------------

def test_relative_ranges_give_the_spec_boundaries_by_hand():
    # SPEC §2.11 with the default legs L1 = 380, L2 = 420 mm (hand calculation):
    # H ∈ [0.25·800, 0.90·800] = [200, 720] mm, h_max ∈ (0, 420/2] = (0, 210] mm, T = 4·(10 + 10) = 80 s
    H, h_max, T_s = BY_PATH["gait.H_mm"].relative, BY_PATH["gait.h_max_mm"].relative, BY_PATH["gait.T_s"].relative
    assert H.bounds((380.0, 420.0)) == (200.0, 720.0) and (H.lo_open, H.hi_open) == (False, False)
    assert h_max.bounds((420.0,)) == (0.0, 210.0) and (h_max.lo_open, h_max.hi_open) == (True, False)
    assert T_s.bounds((10.0, 10.0)) == (80.0, 80.0)
    assert [f.path for f in RELATIVE] == ["gait.T_s", "gait.H_mm", "gait.h_max_mm"]
    assert all(f.lo is None and f.hi is None for f in RELATIVE)
    # the widest ranges over SPEC §2.6's legs (L1 ∈ [320, 420], L2 ∈ [360, 480]) and §2.11's T_su, T_sw ∈ [1, 60]
    assert relative_span(BY_PATH["gait.H_mm"]) == (170.0, 810.0)  # 0.25·680, 0.90·900
    assert relative_span(BY_PATH["gait.h_max_mm"]) == (0.0, 240.0)  # 0, 480/2
    assert relative_span(BY_PATH["gait.T_s"]) == (8.0, 480.0)  # 4·2, 4·120


@pytest.mark.parametrize("path, value, message_en, message", [
    ("gait.H_mm", 199, "body height H = 199 mm is outside the allowed range 0.25 (L1+L2) – 0.90 (L1+L2) = "
     "200 – 720 mm.", "期望机身高度 H = 199 mm：超出允许范围 0.25 (L1+L2) – 0.90 (L1+L2) = 200 – 720 mm。"),
    ("gait.H_mm", 721, "body height H = 721 mm is outside the allowed range 0.25 (L1+L2) – 0.90 (L1+L2) = "
     "200 – 720 mm.", "期望机身高度 H = 721 mm：超出允许范围 0.25 (L1+L2) – 0.90 (L1+L2) = 200 – 720 mm。"),
    ("gait.h_max_mm", 0, "foot lift height h_max = 0 mm is outside the allowed range (0, L2/2] = (0, 210] mm.",
     "抬腿高度 h_max = 0 mm：超出允许范围 (0, L2/2] = (0, 210] mm。"),
    ("gait.h_max_mm", 210.000001, "foot lift height h_max = 210.000001 mm is outside the allowed range "
     "(0, L2/2] = (0, 210] mm.", "抬腿高度 h_max = 210.000001 mm：超出允许范围 (0, L2/2] = (0, 210] mm。"),
    ("gait.T_s", 81, "cycle duration T = 81 s is inconsistent with 4 (T_su + T_sw) = 80 s (allowed 80 s).",
     "完整周期 T = 81 s：与 4 (T_su + T_sw) = 80 s 不一致（允许 80 s）。"),
])
def test_just_outside_a_relative_range_gives_the_messages_of_before(path, value, message_en, message):
    doc = _doc_with(path, value)  # SPEC §7.2: L1 = 380, L2 = 420 mm, T_su = T_sw = 10 s
    code = "E_TIMING" if path == "gait.T_s" else "E_RANGE"
    assert validate(doc) == [{"code": code, "field": path, "message": message, "message_en": message_en}]


@pytest.mark.parametrize("path, inside", [
    ("gait.H_mm", (200, 720, 200 - 0.5e-9, 720 + 0.5e-9)),
    ("gait.h_max_mm", (2e-9, 210, 210 + 0.5e-9)),
    ("gait.T_s", (80, 80 + 0.5e-9, 80 - 0.5e-9)),
])
def test_relative_range_edges_follow_the_tolerance(path, inside):
    for x in inside:
        assert not isinstance(validate(_doc_with(path, x)), list), (path, x)
    outside = {"gait.H_mm": (200 - 2e-9, 720 + 2e-9), "gait.h_max_mm": (0.5e-9, 210 + 2e-9),
               "gait.T_s": (80 + 2e-9, 80 - 2e-9)}[path]
    for x in outside:
        assert [e["field"] for e in validate(_doc_with(path, x))] == [path], (path, x)


def test_relative_bounds_text_states_the_data():
    # the SPEC notation quoted by the messages (``bounds``) evaluates, with the leg and phase
    # symbols put in, to the data's bounds (sympy reads "0.25 (L1+L2)" as a product)
    from sympy.parsing.sympy_parser import implicit_multiplication, parse_expr, standard_transformations

    values = {"L1": 380.0, "L2": 420.0, "T_su": 7.0, "T_sw": 13.0}
    paths = {"L1": "legs.L1_mm", "L2": "legs.L2_mm", "T_su": "gait.T_su_s", "T_sw": "gait.T_sw_s"}
    tr = (*standard_transformations, implicit_multiplication)
    for f in RELATIVE:
        rel, text = f.relative, f.bounds
        if ", " in text:  # interval notation "(0, L2/2]"
            lo_open, hi_open, parts = text[0] == "(", text[-1] == ")", text[1:-1].split(", ")
        else:  # "lo – hi" (closed) or one point
            lo_open, hi_open, parts = False, False, text.split(" – ") if " – " in text else [text, text]
        got = [float(parse_expr(p, local_dict={k: v for k, v in values.items()}, transformations=tr)) for p in parts]
        assert all(BY_PATH[paths[s]].en.endswith(" " + s) for s in values)  # the symbols are the fields' own
        want = rel.bounds([values[next(s for s, p in paths.items() if p == q)] for q in rel.of])
        assert got == pytest.approx(list(want), abs=1e-12), f.path
        assert (lo_open, hi_open) == (rel.lo_open, rel.hi_open), f.path


def test_default_document_is_spec_defaults_and_validates_once_instruments_are_placed():
    # SPEC §2.1–§2.11 defaults typed by hand (materials and section type: the screens' choice)
    assert default_document() == {
        "frame": {"material": "aluminium_alloy", "length_mm": 900, "width_mm": 600},
        "legs": {"material": "titanium_alloy", "section": {"type": "rect_solid", "a_mm": 30, "b_mm": 40},
                 "L1_mm": 380, "L2_mm": 420},
        "slope_deg": 10, "layout": {}, "swing_trajectory": "rectangle", "gravity": {"environment": "moon"},
        "gait": {"T_su_s": 10, "T_sw_s": 10, "H_mm": None, "h_max_mm": None, "a1": 0.5, "a2": 0.25,
                 "k_S": 0.4, "mu": 0.1},
        "dt_s": 0.01, "s_ref": 1, "timeseries_stride": 1,
    }
    assert list(default_document()) == [f.key for f in FIELDS if f.parent == "" and f.path]  # §2.1 order
    assert isinstance(validate(default_document()), list)  # no instruments yet: E_LAYOUT_COUNT
    doc = default_document()
    doc["layout"] = {"2": "robotic_arm", "5": "radio_antenna", "8": "solar_panel"}
    d = validate(doc)
    # the derived values: H = L1 = 380 mm, h_max = L2/4 = 105 mm, T = 4 (10 + 10) = 80 s, lunar g
    assert (d.input["gait"]["H_mm"], d.input["gait"]["h_max_mm"], d.input["gait"]["T_s"]) == (380, 105, 80)
    assert d.input["gravity"]["g_mps2"] == 1.62


def _at_edges(high: bool) -> dict:
    """A valid document with every numeric field TOL beyond its accepted extreme (SPEC §2.11):
    closed bounds 1e-9 outside, open ones 2e-9 inside; H and h_max at the extremes their legs allow."""
    tol = 1e-9
    doc = example_input(3)  # ellipse: a1 + a2 < 1 does not apply
    doc["frame"].update(length_mm=1200 + tol if high else 600 - tol, width_mm=800 + tol if high else 400 - tol)
    L1, L2 = (420 + tol, 480 + tol) if high else (320 - tol, 360 - tol)
    doc["legs"].update(L1_mm=L1, L2_mm=L2)
    doc["slope_deg"] = 30 + tol if high else -tol
    doc["gravity"] = {"environment": "custom", "g_mps2": 20 + tol if high else 0.1 - tol}
    doc["gait"] = {"T_su_s": 60, "T_sw_s": 60, "H_mm": 0.9 * (L1 + L2) + tol if high else 0.25 * (L1 + L2) - tol,
                   "h_max_mm": L2 / 2 + tol if high else 2e-9, "a1": 1 - 2e-9 if high else 2e-9,
                   "a2": 1 - 2e-9 if high else 2e-9, "k_S": 1 + tol if high else 2e-9, "mu": 2 + tol if high else -tol}
    doc["dt_s"] = 0.1 if high else 0.001
    doc["s_ref"] = 2 + tol if high else 2e-9
    return doc


@pytest.mark.parametrize("high", [False, True], ids=["low", "high"])
def test_echoed_schema_holds_every_accepted_extreme(high):
    v = jsonschema.Draft202012Validator(echoed_json_schema())
    d = validate(_at_edges(high))
    assert not isinstance(d, list), d
    assert not list(v.iter_errors(d.input)), [e.message for e in v.iter_errors(d.input)]


def test_echoed_schema_is_the_normalised_document_and_refuses_what_no_run_echoes():
    schema = echoed_json_schema()
    jsonschema.Draft202012Validator.check_schema(schema)
    v = jsonschema.Draft202012Validator(schema)
    norm = validate(example_input(2)).input
    assert not list(v.iter_errors(norm))
    assert schema["required"] == list(norm) and schema["properties"]["gait"]["required"] == list(norm["gait"])
    gait = schema["properties"]["gait"]["properties"]
    # H over every valid leg pair: 0.25 (320 + 360) = 170 to 0.90 (420 + 480) = 810 mm, each end
    # widened by the tolerance of H and of both legs (0.25·2e-9 + 1e-9 below, 0.9·2e-9 + 1e-9 above)
    assert gait["H_mm"]["minimum"] == pytest.approx(170 - 1.5e-9, abs=1e-12)
    assert gait["H_mm"]["maximum"] == pytest.approx(810 + 2.8e-9, abs=1e-12)
    assert gait["h_max_mm"]["exclusiveMinimum"] == 0 and gait["h_max_mm"]["maximum"] == pytest.approx(240 + 1.5e-9, abs=1e-12)
    assert gait["T_s"]["minimum"] == pytest.approx(8 - 9e-9, abs=1e-12)  # 4 (1 + 1), 4·2e-9 + 1e-9
    for path, value in (("gait.H_mm", 810.00001), ("gait.h_max_mm", 0.0), ("frame.length_mm", 1200.00001),
                        ("gait.a1", 1.0), ("gravity.g_mps2", None), ("timeseries_stride", 1.5)):
        bad = copy.deepcopy(norm)
        parent = bad
        for part in path.split(".")[:-1]:
            parent = parent[part]
        parent[path.rsplit(".", 1)[-1]] = value
        assert list(v.iter_errors(bad)), path
    for drop in ("T_s", "H_mm"):
        bad = copy.deepcopy(norm)
        del bad["gait"][drop]
        assert list(v.iter_errors(bad)), drop
    bad = copy.deepcopy(norm)
    bad["legs"]["section"]["extra"] = 1
    assert list(v.iter_errors(bad))


def test_error_codes_list_every_code_the_validator_writes():
    import inspect
    import re

    from quadlab.engine import inputs

    written = set(re.findall(r'"(E_[A-Z_]+)"', inspect.getsource(inputs))) | {f.code for f in FIELDS}
    assert written == set(ERROR_CODES)
