"""The SPEC §6 result document, built in one place: SI dataclasses in, output units out, and its JSON.

Both engines (``simulate.run_numpy``, the oracle, and ``compiled.run_compiled``) compute the same
SI records — :class:`Kinematics` (§4.7–§4.14), :class:`Evaluation` (§4.14–§4.25),
:class:`Knowledge` (issue 9's knowledge-point series, at the written rows) and :class:`Extensions`
(§5) — and hand them to :func:`document`, which alone applies the output units (m → mm, rad → deg),
the time-series stride (§6.3, :func:`decimate`) and the nulls (§4.15, §5.3, §6.2). The series
tables (:data:`SCHEDULE_SERIES` … :data:`EXTENSION_SERIES`) name each §6.3/§6.4 key, its SI source
field, its scale and the JSON Schema of one sample; ``docs/result.schema.json`` is generated from
them and the summary tables below (:func:`schema`).
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from typing import Any

import numpy as np
import orjson

from quadlab.engine import gait
from quadlab.engine.catalog import PHASE_LABELS, STAGES
from quadlab.engine.design import Design
from quadlab.engine.fields import ERROR_CODES, echoed_json_schema
from quadlab.engine.frames import hip_offsets
from quadlab.engine.kinematics import Unreachable
from quadlab.engine.mass import MassProperties
from quadlab.engine.scoring import round_half_away, stability_points
from quadlab.engine.stability import incircle_radius, s_bar

MM = 1e3  # m → mm
DEG = 180.0 / np.pi  # rad → deg, the factor np.degrees multiplies by
PHASES = np.array(["initial", "support", "swing"])
PHASE_LABEL_ARRAY = np.array(PHASE_LABELS)


# ------------------------------------------------------------------------------ the SI records
@dataclass(frozen=True)
class Kinematics:
    """The planned motion at samples j = 0..N (SPEC §4.7–§4.14), SI; N1 = N + 1 rows.

    An unreachable run (§4.21) carries all N1 rows but only those before the first unreachable
    sample are written. The arrays are the run's own: :func:`document` scales them in place
    (the record is spent once the document is built).
    """

    O: np.ndarray      # (N1, 3) body centre in ΣB [m]
    phi: np.ndarray    # (N1,) body pitch [rad]
    Q: np.ndarray      # (N1, 4, 3) hips in ΣB [m]
    K: np.ndarray      # (N1, 4, 3) knees in ΣB [m]
    P: np.ndarray      # (N1, 4, 3) feet in ΣB [m]
    alpha: np.ndarray  # (N1, 4) hip angles [rad]
    beta: np.ndarray   # (N1, 4) knee angles [rad]
    p_c: np.ndarray    # (N1, 3) whole-body CoM in ΣB [m]


@dataclass(frozen=True)
class Evaluation:
    """The textbook evaluation of samples 0..n−1 (SPEC §4.14–§4.25), SI, up to the first exit.

    Series have at least n rows (only the first n are read). Phases p = 2 (k − 1) + (0 support,
    1 swing) for stage k = 1..4. Spent by :func:`document` like :class:`Kinematics`.
    """

    n: int                          # evaluated samples (N + 1, or the first exit + 1)
    j_exit: int | None              # first exit sample (ZMP outside or lift-off), None: completed
    p_c_dd: np.ndarray              # (n, 3) CoM acceleration [m/s²]
    p_z: np.ndarray                 # (n, 3) ZMP [m], NaN at lift-off
    sigma: np.ndarray               # (n,) support margin [m], NaN at lift-off
    lift_off: np.ndarray            # (n,) bool, z̈_c + g ≤ 0 (§4.15)
    f_B: np.ndarray                 # (n, 4, 3) contact forces in ΣB [N]
    f_F: np.ndarray                 # (n, 4, 3) contact forces in ΣF [N]
    tau: np.ndarray                 # (n, 4, 2) joint torques [N·m]
    phase_mean_margin: np.ndarray   # (8,) mean σ of each phase [m] (read only if it is complete)
    phase_min_margin: np.ndarray    # (8,) min finite σ of each phase [m], NaN or ±inf: none
    stage_peak_torque: np.ndarray   # (4, 4, 2) max |τ| of each stage [N·m] (read if it started)
    peak_torque: np.ndarray         # (4, 2) max |τ| over the run [N·m]
    exit_edge_feet: list[int] | None = None  # legs [A, B] of the edge the ZMP crossed at j_exit


@dataclass(frozen=True)
class Knowledge:
    """The knowledge-point series of issue 9 (docs/model.md §9), SI, already at the written rows.

    Computed at ``decimate(n, stride)`` only (``knowledge.series``), for speed; N_s rows each.
    The energy series are NaN outside the swing phases. Spent by :func:`document`.
    """

    body_velocity: np.ndarray         # (N_s, 3) Ȯ by central differences [m/s]
    body_acc: np.ndarray              # (N_s, 3) Ö by central differences [m/s²]
    body_velocity_blend: np.ndarray   # (N_s, 3) Ȯ of the blend, analytic [m/s]
    body_acc_blend: np.ndarray        # (N_s, 3) Ö of the blend, analytic [m/s²]
    com_velocity: np.ndarray          # (N_s, 3) ṗ_c [m/s]
    hip_foot_F: np.ndarray            # (N_s, 4, 3) ^F Q_iP_i [m]
    leg_jacobian_F: np.ndarray        # (N_s, 4, 2, 2) [[∂x/∂α, ∂x/∂β], [∂z/∂α, ∂z/∂β]] [m/rad]
    swing_kinetic_energy: np.ndarray  # (N_s,) [J]
    swing_power_joint: np.ndarray     # (N_s,) [W]
    swing_power_gravity: np.ndarray   # (N_s,) [W]
    swing_work_joint: np.ndarray      # (N_s,) [J]
    swing_work_gravity: np.ndarray    # (N_s,) [J]


@dataclass(frozen=True)
class Extensions:
    """E1–E5 over samples 0..n−1 (SPEC §5), SI; NaN where a float value is null.

    At a lift-off sample the E1/E3 entries are written null as a whole (flags included, which
    are False here); E4's per-leg NaN are written null per leg.
    """

    zmp_slope: np.ndarray                  # (n, 3) E3 slope-plane ZMP [m]
    margin_slope_plane: np.ndarray         # (n,) E3 in-plane margin [m]
    mu_required: np.ndarray                # (n,) E1 required friction [-]
    slip: np.ndarray                       # (n,) bool
    qp_feasible: np.ndarray                # (n,) bool
    qp_contact_force_B: np.ndarray         # (n, 4, 3) E1 forces [N]
    unilateral_ok: np.ndarray              # (n,) bool
    actuator_torque: np.ndarray            # (n, 4, 2) E2/E4 torques [N·m]
    vertical_force_negative: np.ndarray    # (n,) bool, E5
    horizontal_force_residual: np.ndarray  # (n,) E5 [N]
    slip_any: bool
    first_slip_t: float | None             # [s]
    mu_required_max: float                 # NaN: no sample
    min_margin_slope_plane: float          # [m], NaN: no sample
    fell_slope_zmp: bool
    vertical_force_negative_any: bool
    peak_abs_actuator_torque: np.ndarray   # (4, 2) [N·m], NaN: no sample for that joint


# ------------------------------------------------------------------------------ JSON Schema pieces
NUMBER = {"$ref": "#/$defs/number"}
VEC3 = {"$ref": "#/$defs/vec3"}
VEC3_OR_NULL = {"$ref": "#/$defs/vec3_or_null"}
LEGS_VEC3 = {"$ref": "#/$defs/legs_vec3"}
LEGS_PAIR = {"$ref": "#/$defs/legs_pair"}
LEGS_SCALAR = {"$ref": "#/$defs/legs_scalar"}
NONNEG = {"type": "number", "minimum": -1e-9}
POSITIVE = {"type": "number", "exclusiveMinimum": 0}
BOOL = {"type": "boolean"}
BOOL_OR_NULL = {"type": ["boolean", "null"]}
LEG = {"type": "integer", "minimum": 1, "maximum": 4}


def or_null(item: dict) -> dict:
    return {"anyOf": [item, {"type": "null"}]}


def tuple_of(item: dict, count: int) -> dict:
    """``count`` values of ``item`` as a tuple (``prefixItems``; TypeScript gets ``[T, T, T]``)."""
    return {"type": "array", "prefixItems": [item] * count, "items": False, "minItems": count, "maxItems": count}


def obj(fields: tuple[tuple[str, dict], ...], required: bool = True) -> dict:
    """A closed object schema from (key, schema) pairs, in document order."""
    out: dict[str, Any] = {"type": "object", "properties": dict(fields)}
    if required:
        out["required"] = [key for key, _ in fields]
    out["additionalProperties"] = False
    return out


# ------------------------------------------------------------------------------ the series tables
@dataclass(frozen=True)
class Series:
    """One §6.3/§6.4 time series: document key, SI source field, SI → output scale, one sample's schema.

    ``null``: ``""`` never null as a whole; ``"lift_off"`` null at a lift-off sample; ``"lift_off_nan"``
    also where a float sample is NaN throughout (E3's denominator ≤ 0, §5.3); ``"not_swing"`` null
    outside the swing phases.
    """

    key: str
    field: str
    scale: float
    item: dict
    null: str = ""


# The schedule columns (from gait.Schedule and the sample indices).
SCHEDULE_SERIES = (
    Series("sample_index", "", 1.0, {"type": "integer", "minimum": 0}),
    Series("t_s", "", 1.0, NONNEG),
    Series("stage", "stage", 1.0, {"$ref": "#/$defs/stage_index"}),
    Series("phase", "phase", 1.0, {"$ref": "#/$defs/phase"}),
    Series("phase_label", "phase_index", 1.0, {"$ref": "#/$defs/phase_label"}),
    Series("swing_leg", "swing_leg", 1.0, {"type": "integer", "minimum": 0, "maximum": 4}),
)
KINEMATIC_SERIES = (  # from Kinematics
    Series("body_center_mm", "O", MM, VEC3),
    Series("pitch_deg", "phi", DEG, NUMBER),
    Series("hip_mm", "Q", MM, LEGS_VEC3),
    Series("knee_mm", "K", MM, LEGS_VEC3),
    Series("foot_mm", "P", MM, LEGS_VEC3),
    Series("alpha_deg", "alpha", DEG, LEGS_SCALAR),
    Series("beta_deg", "beta", DEG, LEGS_SCALAR),
    Series("com_mm", "p_c", MM, VEC3),
)
EVALUATION_SERIES = (  # from Evaluation
    Series("com_acc_mm_s2", "p_c_dd", MM, VEC3),
    Series("zmp_mm", "p_z", MM, VEC3_OR_NULL, "lift_off"),
    Series("margin_mm", "sigma", MM, or_null(NUMBER), "lift_off"),
    Series("joint_torque_Nm", "tau", 1.0, LEGS_PAIR),
    Series("contact_force_B_N", "f_B", 1.0, LEGS_VEC3),
    Series("contact_force_F_N", "f_F", 1.0, LEGS_VEC3),
)
KNOWLEDGE_SERIES = (  # from Knowledge (issue 9), written after EVALUATION_SERIES
    Series("body_velocity_mm_s", "body_velocity", MM, VEC3),
    Series("body_acc_mm_s2", "body_acc", MM, VEC3),
    Series("body_velocity_blend_mm_s", "body_velocity_blend", MM, VEC3),
    Series("body_acc_blend_mm_s2", "body_acc_blend", MM, VEC3),
    Series("com_velocity_mm_s", "com_velocity", MM, VEC3),
    Series("hip_foot_F_mm", "hip_foot_F", MM, LEGS_VEC3),
    Series("leg_jacobian_F_mm", "leg_jacobian_F", MM, {"$ref": "#/$defs/legs_jacobian"}),
    Series("swing_kinetic_energy_J", "swing_kinetic_energy", 1.0, or_null(NUMBER), "not_swing"),
    Series("swing_power_joint_W", "swing_power_joint", 1.0, or_null(NUMBER), "not_swing"),
    Series("swing_power_gravity_W", "swing_power_gravity", 1.0, or_null(NUMBER), "not_swing"),
    Series("swing_work_joint_J", "swing_work_joint", 1.0, or_null(NUMBER), "not_swing"),
    Series("swing_work_gravity_J", "swing_work_gravity", 1.0, or_null(NUMBER), "not_swing"),
)
EXTENSION_SERIES = (  # from Extensions (§6.4)
    Series("zmp_slope_mm", "zmp_slope", MM, VEC3_OR_NULL, "lift_off_nan"),
    Series("margin_slope_plane_mm", "margin_slope_plane", MM, or_null(NUMBER), "lift_off_nan"),
    Series("mu_required", "mu_required", 1.0, or_null(NUMBER), "lift_off_nan"),
    Series("slip", "slip", 1.0, BOOL_OR_NULL, "lift_off"),
    Series("qp_feasible", "qp_feasible", 1.0, BOOL_OR_NULL, "lift_off"),
    Series("qp_contact_force_B_N", "qp_contact_force_B", 1.0, or_null(LEGS_VEC3), "lift_off_nan"),
    Series("unilateral_ok", "unilateral_ok", 1.0, BOOL_OR_NULL, "lift_off"),
    Series("actuator_torque_Nm", "actuator_torque", 1.0,  # per-leg nulls (E4 at lift-off)
           tuple_of(or_null(tuple_of({"type": ["number", "null"]}, 2)), 4)),
    Series("vertical_force_negative", "vertical_force_negative", 1.0, BOOL),
    Series("horizontal_force_residual_N", "horizontal_force_residual", 1.0, NUMBER),
)


# ------------------------------------------------------------------------------ serialisation
def dumps(document: dict[str, Any]) -> bytes:
    """Serialise a result document as JSON (orjson, numpy arrays natively; NaN/Inf never written)."""
    return orjson.dumps(document, option=orjson.OPT_SERIALIZE_NUMPY, default=_to_list)


def _to_list(obj: Any) -> Any:
    if isinstance(obj, np.ndarray):  # string and object arrays (phase labels, nullable flags)
        return obj.tolist()
    if isinstance(obj, np.generic):
        return obj.item()
    raise TypeError(f"cannot serialise {type(obj).__name__}")


SCHEMA_VERSION = "1.1"  # SPEC §6.1, the one place it is written


def invalid_input(errors: list[dict[str, str]]) -> dict[str, Any]:
    """The invalid-input document of SPEC §2.12 / §6.1."""
    return {"schema_version": SCHEMA_VERSION, "status": "invalid_input", "errors": errors}


# ------------------------------------------------------------------------------ small helpers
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


def phase_slice(sch: gait.Schedule, k: int, phase: int) -> slice:
    """Sample range of the support (phase 1) or swing (phase 2) of stage k = 1..4."""
    start = (k - 1) * (sch.n_su + sch.n_sw) + 1 + (0 if phase == 1 else sch.n_su)
    return slice(start, start + (sch.n_su if phase == 1 else sch.n_sw))


def _float_or_none(x: float) -> float | None:
    return None if np.isnan(x) else float(x)


# ------------------------------------------------------------------------------ the document
def document(d: Design, mp: MassProperties, k_f: float, pl: gait.Plan, sch: gait.Schedule,
             kin: Kinematics, ev: Evaluation | None = None, ext: Extensions | None = None,
             know: Knowledge | None = None, unreachable: Unreachable | None = None) -> dict[str, Any]:
    """The SPEC §6 document of a run: ``unreachable`` set (nothing evaluated), else ``ev``, ``ext``
    and ``know`` (``know`` None leaves the knowledge series out: a benchmark's baseline only).

    Writes the summary from the SI values first, then the series in output units at the design's
    stride (§6.3); the arrays of ``kin``, ``ev`` and ``ext`` are scaled in place where every row
    is written, so the records must not be used afterwards.
    """
    summary = _summary_head(d, mp, k_f, pl, kin)
    head = {"schema_version": SCHEMA_VERSION, "status": None, "input": d.input, "summary": summary}
    if unreachable is not None:
        u = unreachable
        summary["unreachable"] = {**_where(sch, u.j, d.dt), **unreachable_fields(u, d.L1, d.L2)}
        ts: dict[str, Any] = {}
        if u.j > 0:
            rows = decimate(u.j, d.stride)
            ts = _schedule_series(d.T_su, d.T_sw, d.dt, u.j, d.stride)
            ts.update(_series(KINEMATIC_SERIES, kin, rows, u.j))
        return {**head, "status": "unreachable", "timeseries": ts,
                "extensions": {"summary": extension_summary(None), "timeseries": {}}}
    assert ev is not None and ext is not None
    n, j_exit = ev.n, ev.j_exit
    fell = j_exit is not None
    _stage_statistics(summary["stages"], sch, ev)
    summary["fell"] = fell
    summary["first_exit"] = _first_exit(sch, ev, j_exit, d.dt) if fell else None
    summary["peak_abs_joint_torque_Nm"] = ev.peak_torque.tolist()
    summary["s_bar"] = None if fell else s_bar(
        np.array([st["mean_margin_support_mm"] for st in summary["stages"]]),
        np.array([st["mean_margin_swing_mm"] for st in summary["stages"]]),
        np.array([st["incircle_radius_mm"] for st in summary["stages"]]))
    summary["score"] = _score(summary["s_bar"], d)
    ext_summary = extension_summary(ext)

    rows = decimate(n, d.stride)
    lift = ev.lift_off[rows]
    ts = _schedule_series(d.T_su, d.T_sw, d.dt, n, d.stride)
    ts.update(_series(KINEMATIC_SERIES, kin, rows, n))
    ts.update(_series(EVALUATION_SERIES, ev, rows, n, lift))
    if know is not None:
        ts.update(_series(KNOWLEDGE_SERIES, know, None, n, sch.phase[rows] != 2))
    ext_ts = _series(EXTENSION_SERIES, ext, rows, n, lift)
    return {**head, "status": "fell" if fell else "completed", "timeseries": ts,
            "extensions": {"summary": ext_summary, "timeseries": ext_ts}}


def _column(a: np.ndarray, rows: np.ndarray | None, n: int, scale: float) -> np.ndarray:
    """``a[rows] * scale``: where every row is written the run's own ``a[:n]``, scaled in place
    (``rows`` None: ``a`` is already at the written rows, and scaled in place)."""
    if rows is None:
        if scale != 1.0:
            a *= scale
        return a
    if a.dtype.kind != "f":
        return a[rows]
    if rows.shape[0] == n:
        a = a[:n]
        if scale != 1.0:
            a *= scale
        return a
    from quadlab.engine import kernels  # numba, loaded with the engine that needs it

    b = kernels.take_rows(a.reshape(a.shape[0], -1), rows, scale)
    return b.reshape((rows.shape[0],) + a.shape[1:])


def _series(table: tuple[Series, ...], record: Any, rows: np.ndarray | None, n: int,
            null: np.ndarray | None = None) -> dict[str, np.ndarray]:
    """The table's series of ``record`` at the written rows; ``null`` marks the rows its rules use
    (lift-off samples, or the samples outside a swing for ``"not_swing"``)."""
    out = {}
    for s in table:
        values = _column(getattr(record, s.field), rows, n, s.scale)
        if s.null in ("lift_off", "not_swing"):
            values = nullable(values, null)
        elif s.null == "lift_off_nan":
            values = nullable(values, null | np.isnan(values.reshape(len(values), -1)).all(axis=1))
        out[s.key] = values
    return out


@lru_cache(maxsize=64)
def _schedule_columns(T_su: float, T_sw: float, dt: float, n: int, stride: int) -> dict[str, np.ndarray]:
    sch = gait.schedule(T_su, T_sw, dt)
    rows = decimate(n, stride)
    return {"sample_index": rows.copy(), "t_s": rows * dt, "stage": sch.stage[rows],
            "phase": PHASES[sch.phase[rows]], "phase_label": PHASE_LABEL_ARRAY[sch.phase_index[rows]],
            "swing_leg": sch.swing_leg[rows]}


def _schedule_series(T_su: float, T_sw: float, dt: float, n: int, stride: int) -> dict[str, np.ndarray]:
    """The SCHEDULE_SERIES columns of the written rows (cached; each document gets copies)."""
    return {key: value.copy() for key, value in _schedule_columns(T_su, T_sw, dt, n, stride).items()}


def _pose(kin: Kinematics, j: int) -> dict[str, Any]:
    return {
        "body_center_mm": vec(kin.O[j], MM),
        "pitch_deg": float(np.degrees(kin.phi[j])),
        "foot_mm": vec(kin.P[j], MM),
        "knee_mm": vec(kin.K[j], MM),
        "hip_mm": vec(kin.Q[j], MM),
        "alpha_deg": vec(np.degrees(kin.alpha[j])),
        "beta_deg": vec(np.degrees(kin.beta[j])),
        "com_mm": vec(kin.p_c[j], MM),
    }


def _summary_head(d: Design, mp: MassProperties, k_f: float, pl: gait.Plan, kin: Kinematics) -> dict[str, Any]:
    """The summary's plan part (masses, initial pose, stages); the evaluated keys are placeholders."""
    T_st = d.T_su + d.T_sw
    stages = []
    for k, (name, s, support) in enumerate(STAGES):
        target = pl.targets[k]
        tri = pl.feet_start[k][[i - 1 for i in support], :2]
        stages.append({
            "index": k + 1,
            "name": name,
            "swing_leg": s,
            "support_legs": list(support),
            "t_support_start_s": k * T_st,
            "t_swing_start_s": k * T_st + d.T_su,
            "t_end_s": (k + 1) * T_st,
            "body_start_mm": vec(pl.O_s[k], MM),
            "body_target_mm": vec(pl.O_D[k], MM),
            "body_target_segment_mm": [target.x_lo * MM, target.x_hi * MM],
            "body_target_unclipped_x_mm": target.x_star * MM,
            "body_target_objective_mm": target.psi * MM,
            "swing_hip_foot_F_mm": vec(pl.qp_F[k, s - 1], MM),
            "s_max_mm": float(pl.s_max[k]) * MM,
            "s_max_all_mm": vec(pl.s_max_all[k], MM),
            "step_length_mm": float(pl.S_x[k]) * MM,
            "swing_foot_start_mm": vec(pl.feet_start[k, s - 1], MM),
            "swing_foot_end_mm": vec(pl.feet_start[k + 1, s - 1], MM),
            "incircle_radius_mm": float(incircle_radius(tri)) * MM,
            "mean_margin_support_mm": None,
            "mean_margin_swing_mm": None,
            "min_margin_support_mm": None,
            "min_margin_swing_mm": None,
            "zmp_inside_support": None,
            "zmp_inside_swing": None,
            "peak_abs_joint_torque_Nm": None,
        })
    return {
        "gravity_mps2": d.g,
        "masses_kg": {"frame_plate": mp.m_body, "instruments": mp.m_instr, "frame_loaded": mp.m_G,
                      "thigh": mp.m1, "shank": mp.m2, "total": mp.M_tot},
        "leg_section_area_mm2": d.A_s * MM * MM,
        "frame_com_F_mm": vec(mp.p_G_F, MM),
        "hip_offsets_F_mm": vec(hip_offsets(d.l, d.w), MM),
        "friction_ratio_k_f": k_f,
        "k_T": d.T_su / d.T_sw,
        "k_h": d.h_max / d.L2,
        "initial": _pose(kin, 0),
        "stages": stages,
        "s_bar": None,
        "fell": False,
        "first_exit": None,
        "unreachable": None,
        "peak_abs_joint_torque_Nm": None,
        "score": _score(None, d),
    }


def _score(sbar: float | None, d: Design) -> dict[str, Any]:
    points = stability_points(sbar, d.s_ref)
    return {"stability_points": points, "s_ref": d.s_ref, "dt_s": d.dt,
            "stability_points_rounded": round_half_away(points)}


def _stage_statistics(stages: list[dict], sch: gait.Schedule, ev: Evaluation) -> None:
    """Phase means, minima, inside flags and stage peaks over the evaluated samples (§4.18, §6.2)."""
    n, j_exit = ev.n, ev.j_exit
    for k, stage in enumerate(stages, start=1):
        for phase, key in ((1, "support"), (2, "swing")):
            sl = phase_slice(sch, k, phase)
            p = 2 * (k - 1) + phase - 1
            has_exit = j_exit is not None and sl.start <= j_exit < sl.stop
            complete = sl.stop <= n and not has_exit
            low = ev.phase_min_margin[p]
            stage[f"mean_margin_{key}_mm"] = float(ev.phase_mean_margin[p]) * MM if complete else None
            stage[f"min_margin_{key}_mm"] = float(low) * MM if np.isfinite(low) else None
            stage[f"zmp_inside_{key}"] = True if complete else (False if has_exit else None)
        if (k - 1) * (sch.n_su + sch.n_sw) + 1 < n:
            stage["peak_abs_joint_torque_Nm"] = ev.stage_peak_torque[k - 1].tolist()


def _where(sch: gait.Schedule, j: int, dt: float) -> dict[str, Any]:
    return {"t_s": j * dt, "sample_index": j, "stage": int(sch.stage[j]),
            "phase": str(PHASES[sch.phase[j]]), "phase_label": PHASE_LABELS[sch.phase_index[j]]}


def _first_exit(sch: gait.Schedule, ev: Evaluation, j: int, dt: float) -> dict[str, Any]:
    lift = bool(ev.lift_off[j])
    return {**_where(sch, j, dt), "reason": "lift_off" if lift else "zmp_outside",
            "margin_mm": None if lift else float(ev.sigma[j]) * MM,
            "zmp_mm": None if lift else vec(ev.p_z[j], MM),
            "edge_feet": None if lift else ev.exit_edge_feet}


def unreachable_fields(u: Unreachable, L1: float, L2: float) -> dict[str, Any]:
    """``leg``, ``reason``, ``hip_foot_distance_mm``, ``limit_mm``, ``crossed_leg`` of SPEC §6.2 (issue 9)."""
    limit = u.limit(L1, L2)
    return {"leg": u.leg, "reason": u.reason, "hip_foot_distance_mm": u.ell * MM,
            "limit_mm": None if limit is None else limit * MM, "crossed_leg": u.crossed_leg}


def extension_summary(ext: Extensions | None) -> dict[str, Any]:
    """§6.4's summary in output units; an unreachable run (``None``) evaluates nothing."""
    if ext is None:
        return {"slip_any": False, "first_slip_t_s": None, "mu_required_max": None,
                "min_margin_slope_plane_mm": None, "fell_slope_zmp": False,
                "vertical_force_negative_any": False, "peak_abs_actuator_torque_Nm": None}
    peak = ext.peak_abs_actuator_torque
    margin = ext.min_margin_slope_plane
    return {
        "slip_any": ext.slip_any,
        "first_slip_t_s": ext.first_slip_t,
        "mu_required_max": _float_or_none(ext.mu_required_max),
        "min_margin_slope_plane_mm": None if np.isnan(margin) else float(margin) * MM,
        "fell_slope_zmp": ext.fell_slope_zmp,
        "vertical_force_negative_any": ext.vertical_force_negative_any,
        "peak_abs_actuator_torque_Nm": None if np.isnan(peak).all() else
        [[_float_or_none(v) for v in row] for row in peak],
    }


# ------------------------------------------------------------------------------ the summary tables
def _array(item: dict, count: int) -> dict:
    return {"type": "array", "items": item, "minItems": count, "maxItems": count}



WHERE_FIELDS = (  # _where: a sample's place in the schedule
    ("t_s", NONNEG),
    ("sample_index", {"type": "integer", "minimum": 0}),
    ("stage", {"$ref": "#/$defs/stage_index"}),
    ("phase", {"$ref": "#/$defs/phase"}),
    ("phase_label", {"$ref": "#/$defs/phase_label"}),
)
POSE_FIELDS = (  # _pose
    ("body_center_mm", VEC3), ("pitch_deg", NUMBER), ("foot_mm", LEGS_VEC3), ("knee_mm", LEGS_VEC3),
    ("hip_mm", LEGS_VEC3), ("alpha_deg", LEGS_SCALAR), ("beta_deg", LEGS_SCALAR), ("com_mm", VEC3),
)
STAGE_FIELDS = (  # _summary_head's stages, completed by _stage_statistics
    ("index", LEG),
    ("name", {"enum": sorted({name for name, _, _ in STAGES})}),
    ("swing_leg", LEG),
    ("support_legs", tuple_of(LEG, 3)),
    ("t_support_start_s", NONNEG),
    ("t_swing_start_s", NONNEG),
    ("t_end_s", NONNEG),
    ("body_start_mm", VEC3),
    ("body_target_mm", VEC3),
    ("body_target_segment_mm", tuple_of({"type": "number"}, 2)),
    ("body_target_unclipped_x_mm", NUMBER),
    ("body_target_objective_mm", NONNEG),
    ("swing_hip_foot_F_mm", VEC3),
    ("s_max_mm", NUMBER),
    ("s_max_all_mm", LEGS_SCALAR),
    ("step_length_mm", NUMBER),
    ("swing_foot_start_mm", VEC3),
    ("swing_foot_end_mm", VEC3),
    ("incircle_radius_mm", NONNEG),
    ("mean_margin_support_mm", or_null(NUMBER)),
    ("mean_margin_swing_mm", or_null(NUMBER)),
    ("min_margin_support_mm", or_null(NUMBER)),
    ("min_margin_swing_mm", or_null(NUMBER)),
    ("zmp_inside_support", BOOL_OR_NULL),
    ("zmp_inside_swing", BOOL_OR_NULL),
    ("peak_abs_joint_torque_Nm", or_null(LEGS_PAIR)),
)
MASS_FIELDS = tuple((key, NONNEG) for key in
                    ("frame_plate", "instruments", "frame_loaded", "thigh", "shank", "total"))
SCORE_FIELDS = (
    ("stability_points", {"type": "number", "minimum": -1e-9, "maximum": 40 + 1e-9}),
    ("s_ref", {"type": "number", "exclusiveMinimum": 0, "maximum": 2 + 1e-9}),
    ("dt_s", {"type": "number", "minimum": 0.001 - 1e-9, "maximum": 0.1 + 1e-9}),
    ("stability_points_rounded", {"type": "number", "minimum": -1e-9, "maximum": 40 + 1e-9}),
)
FIRST_EXIT_FIELDS = WHERE_FIELDS + (  # _first_exit
    ("reason", {"enum": ["zmp_outside", "lift_off"]}),
    ("margin_mm", or_null({"type": "number", "maximum": 0})),
    ("zmp_mm", VEC3_OR_NULL),
    ("edge_feet", {**or_null(tuple_of(LEG, 2)), "description": "legs [A, B] of the support-polygon edge "
                                                             "the ZMP crossed (null for lift_off)"}),
)
UNREACHABLE_FIELDS = WHERE_FIELDS + (  # document(unreachable=...)
    ("leg", LEG),
    ("reason", {"enum": ["too_far", "too_near", "feet_crossed"]}),
    ("hip_foot_distance_mm", NONNEG),
    ("limit_mm", {**or_null(POSITIVE),
                  "description": "L1+L2 (too_far), max(|L1-L2|, 10 mm) (too_near), null (feet_crossed)"}),
    ("crossed_leg", {**or_null(LEG),
                     "description": "feet_crossed: the front leg whose foot the rear foot reached; else null"}),
)
SUMMARY_FIELDS = (  # _summary_head, completed by document
    ("gravity_mps2", POSITIVE),
    ("masses_kg", obj(MASS_FIELDS)),
    ("leg_section_area_mm2", POSITIVE),
    ("frame_com_F_mm", VEC3),
    ("hip_offsets_F_mm", {**LEGS_VEC3, "description": "^F OQ_i, the translation of ^F_{H_i}T (issue 9)"}),
    ("friction_ratio_k_f", NUMBER),
    ("k_T", POSITIVE),
    ("k_h", POSITIVE),
    ("initial", obj(POSE_FIELDS)),
    ("stages", _array(obj(STAGE_FIELDS), 4)),
    ("s_bar", or_null(NUMBER)),
    ("fell", BOOL),
    ("first_exit", or_null(obj(FIRST_EXIT_FIELDS))),
    ("unreachable", or_null(obj(UNREACHABLE_FIELDS))),
    ("peak_abs_joint_torque_Nm", or_null(LEGS_PAIR)),
    ("score", obj(SCORE_FIELDS)),
)
EXTENSION_SUMMARY_FIELDS = (  # extension_summary
    ("slip_any", BOOL_OR_NULL),
    ("first_slip_t_s", or_null(NONNEG)),
    ("mu_required_max", or_null(NUMBER)),
    ("min_margin_slope_plane_mm", or_null(NUMBER)),
    ("fell_slope_zmp", BOOL_OR_NULL),
    ("vertical_force_negative_any", BOOL_OR_NULL),
    ("peak_abs_actuator_torque_Nm", or_null(LEGS_PAIR)),
)
RUN_STATUSES = ("completed", "fell", "unreachable")
DEFS = {
    "number": {"type": "number"},
    "vec3": tuple_of({"type": "number"}, 3),
    "vec3_or_null": or_null(VEC3),
    "legs_vec3": tuple_of(VEC3, 4),
    "legs_pair": tuple_of(tuple_of({"type": "number"}, 2), 4),
    "legs_scalar": tuple_of({"type": "number"}, 4),
    "stage_index": {"type": "integer", "minimum": 0, "maximum": 4},
    "phase": {"enum": PHASES.tolist()},
    "phase_label": {"enum": list(PHASE_LABELS)},
    "legs_jacobian": {"type": "array",
                      "description": "per leg the 2×2 Jacobian [[∂x/∂α, ∂x/∂β], [∂z/∂α, ∂z/∂β]] of "
                                     "^F Q_iP_i, mm/rad",
                      **tuple_of(tuple_of(tuple_of({"type": "number"}, 2), 2), 4)},
}


def _series_object(tables: tuple[tuple[Series, ...], ...], required: tuple[tuple[Series, ...], ...] = ()) -> dict:
    out = {"type": "object",
           "properties": {s.key: {"type": "array", "items": s.item} for t in tables for s in t},
           "additionalProperties": False}
    if required:
        out["required"] = _keys(*required)
    return out


def _keys(*tables: tuple[Series, ...]) -> list[str]:
    return [s.key for t in tables for s in t]


def _status_rules() -> list[dict]:
    """What each status implies (§4.21, §6.2): which series exist, which summary keys are null."""
    return [
        {"if": {"properties": {"status": {"const": "unreachable"}}},
         "then": {"properties": {
             "timeseries": {"not": {"anyOf": [
                 {"required": [k]} for k in _keys(EVALUATION_SERIES, KNOWLEDGE_SERIES)]}},
             "extensions": {"properties": {"timeseries": {"maxProperties": 0}}},
             "summary": {"properties": {"unreachable": {"type": "object"}, "first_exit": {"type": "null"},
                                        "s_bar": {"type": "null"}, "fell": {"const": False}}}}},
         "else": {"properties": {
             "timeseries": {"required": _keys(EVALUATION_SERIES, KNOWLEDGE_SERIES)},
             "extensions": {"properties": {"timeseries": {"required": _keys(EXTENSION_SERIES)}}},
             "summary": {"properties": {"unreachable": {"type": "null"}}}}}},
        {"if": {"properties": {"status": {"const": "fell"}}},
         "then": {"properties": {"summary": {"properties": {
             "fell": {"const": True}, "first_exit": {"type": "object"}, "s_bar": {"type": "null"}}}}}},
        {"if": {"properties": {"status": {"const": "completed"}}},
         "then": {"properties": {"summary": {"properties": {
             "fell": {"const": False}, "first_exit": {"type": "null"}, "s_bar": {"type": "number"}}}}}},
    ]


def schema(replay: dict | None = None) -> dict[str, Any]:
    """The JSON Schema (2020-12) of the documents :func:`document` and :func:`invalid_input` write.

    Made from the tables above; ``input`` is :func:`~quadlab.engine.fields.echoed_json_schema` (the
    field table's normalised document), ``replay`` the section ``quadlab.replay`` adds
    (``$defs/replay``; given by ``quadlab.result_schema``, which writes ``docs/result.schema.json``).
    """
    run_properties: dict[str, Any] = {
        "schema_version": {"const": SCHEMA_VERSION},
        "status": {"enum": list(RUN_STATUSES)},
        "input": echoed_json_schema(),
        "summary": obj(SUMMARY_FIELDS),
        # the schedule and kinematic series are in every run; the rest as _status_rules says
        "timeseries": _series_object((SCHEDULE_SERIES, KINEMATIC_SERIES, EVALUATION_SERIES, KNOWLEDGE_SERIES),
                                     required=(SCHEDULE_SERIES, KINEMATIC_SERIES)),
        "extensions": obj((("summary", obj(EXTENSION_SUMMARY_FIELDS)),
                           ("timeseries", _series_object((EXTENSION_SERIES,))))),
    }
    if replay is not None:
        run_properties["replay"] = {"oneOf": [{"$ref": "#/$defs/replay"}, {"type": "null"}],
                                    "description": "present only in quadlab.replay's document; "
                                                   "null for an unreachable plan"}
    run = {"type": "object", "properties": run_properties,
           "required": ["schema_version", "status", "input", "summary", "timeseries", "extensions"],
           "additionalProperties": False, "allOf": _status_rules()}
    error = obj((("code", {"enum": list(ERROR_CODES)}), ("field", {"type": "string"}),
                 ("message", {"type": "string", "minLength": 1}),
                 ("message_en", {"type": "string", "minLength": 1})))
    invalid = obj((("schema_version", {"const": SCHEMA_VERSION}), ("status", {"const": "invalid_input"}),
                   ("errors", {"type": "array", "minItems": 1, "items": error})))
    return {
        "$schema": "https://json-schema.org/draft/2020-12/schema",
        "$id": "https://quadlab.example/docs/result.schema.json",
        "title": f"quadlab result document (SPEC §6, schema_version {SCHEMA_VERSION})",
        "description": "One run of quadlab.simulate serialised by quadlab.dumps. Units are in the key "
                       "suffixes (_mm, _deg, _kg, _N, _Nm, _s, _mps2, _mm_s2, _mm2, and since issue 9 "
                       "_mm_s, _J, _W). Leg arrays are in leg order 1 FL, 2 BL, 3 FR, 4 BR. All time-series arrays have the same length "
                       "N_s (not expressible here; checked by tests/engine/test_properties.py). Closed "
                       "input ranges carry the SPEC §2.11 tolerance of 1e-9.",
        "oneOf": [run, invalid],
        "$defs": {**DEFS, **({"replay": replay} if replay is not None else {})},
    }
