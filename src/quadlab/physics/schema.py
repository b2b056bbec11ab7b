"""JSON Schema of the ``replay`` section that ``quadlab.replay`` adds to a result document (issue 11).

``quadlab.result_schema`` puts it into ``docs/result.schema.json`` (``$defs/replay``); keep it beside
``replay.replay_section``, which writes these keys. Built with the result schema's pieces
(:mod:`quadlab.engine.result`), so a vector or a leg array has one form in both.
"""
from __future__ import annotations

from typing import Any

from quadlab.engine.result import (
    BOOL, LEGS_PAIR, LEGS_SCALAR, LEGS_VEC3, NUMBER, SCHEMA_VERSION, VEC3, obj, or_null, tuple_of,
)

NUMBER_OR_NULL = {"type": ["number", "null"]}
LEGS_OR_NULL = tuple_of(NUMBER_OR_NULL, 4)  # per leg, null where the model gives none
LEGS_PAIR_OR_NULL = tuple_of(tuple_of(NUMBER_OR_NULL, 2), 4)


def _said(schema: dict, description: str) -> dict:
    return {**schema, "description": description}


def _series(item: dict) -> dict:
    return {"type": "array", "items": item}


SUMMARY_FIELDS = (
    ("verdict", _said({"enum": ["walks", "slides", "tips"]},
                      "walks; slides (a stance foot moved more than slide_threshold_mm in the slope plane "
                      "since its stance began); tips (tilt from the planned plate normal beyond "
                      "tilt_threshold_deg, or the plate or a hip on the ground). tips outranks slides.")),
    ("verdict_t_s", _said(NUMBER_OR_NULL, "first time of the verdict's event; null for walks")),
    ("first_slide_t_s", NUMBER_OR_NULL),
    ("first_tip_t_s", NUMBER_OR_NULL),
    ("mu", _said(NUMBER, "friction coefficient used (the what-if option or the design's)")),
    ("tan_theta", NUMBER),
    ("gravity_mps2", NUMBER),
    ("slide_acceleration_mps2", _said(NUMBER, "g (sin θ − μ cos θ): a free block's acceleration down the "
                                              "slope (≤ 0: it holds)")),
    ("free_slide_distance_mm", _said(NUMBER, "½ max(a, 0) (T_s + settle_s)²: how far a free block would slide")),
    ("max_body_error_mm", _said(NUMBER, "max |O_replay − O_plan| over the cycle")),
    ("final_downslope_drift_mm", _said(NUMBER, "−t̂·(O_replay − O_plan) at the end of the cycle")),
    ("max_tilt_deg", NUMBER),
    ("max_abs_roll_deg", NUMBER),
    ("max_abs_pitch_error_deg", NUMBER),
    ("body_contact", BOOL),
    ("knee_below_ground", _said(BOOL, "a knee went below the slope (the links do not collide; reported, "
                                      "not judged)")),
    ("slip_max_mm", LEGS_SCALAR),
    ("peak_abs_joint_torque_Nm", LEGS_PAIR),
    ("peak_abs_joint_torque_textbook_Nm", or_null(LEGS_PAIR)),
    ("peak_abs_joint_torque_e4_Nm", or_null(LEGS_PAIR)),
    ("normal_force_at_t0_N", LEGS_SCALAR),
    ("weight_N", NUMBER),
    ("thresholds", obj((("slide_threshold_mm", NUMBER), ("tilt_threshold_deg", NUMBER)))),
    ("options", _said({"type": "object"}, "every option of quadlab.replay with the value used (null: the "
                                          "design's value / no limit)")),
    ("physics_steps", {"type": "integer"}),
    ("wall_time_s", NUMBER),
    ("explanation", obj((("zh", {"type": "string"}), ("en", {"type": "string"})))),
)
SERIES_FIELDS = tuple((key, _series(item)) for key, item in (
    ("t_s", NUMBER),
    ("body_center_mm", VEC3),
    ("body_center_plan_mm", VEC3),
    ("body_error_mm", VEC3),
    ("pitch_deg", NUMBER),
    ("roll_deg", NUMBER),
    ("tilt_deg", NUMBER),
    ("hip_mm", LEGS_VEC3),
    ("knee_mm", LEGS_VEC3),
    ("foot_mm", LEGS_VEC3),
    ("alpha_deg", LEGS_SCALAR),
    ("beta_deg", LEGS_SCALAR),
    ("slip_mm", LEGS_OR_NULL),
    ("in_contact", tuple_of(BOOL, 4)),
    ("normal_force_N", LEGS_SCALAR),
    ("friction_force_N", LEGS_SCALAR),
    ("upslope_force_N", LEGS_SCALAR),
    ("normal_force_textbook_N", LEGS_OR_NULL),
    ("upslope_force_textbook_N", LEGS_OR_NULL),
    ("normal_force_e1_N", LEGS_OR_NULL),
    ("upslope_force_e1_N", LEGS_OR_NULL),
    ("joint_torque_Nm", LEGS_PAIR),
    ("joint_torque_textbook_Nm", LEGS_PAIR_OR_NULL),
    ("joint_torque_e4_Nm", LEGS_PAIR_OR_NULL),
    ("body_contact", BOOL),
))

REPLAY_SCHEMA: dict[str, Any] = {"description": (
    "The MuJoCo replay of the planned gait (quadlab.replay, issue 11; docs/model.md 'Physics replay'). "
    "Never part of the grade. Series are sampled every out_dt_s (default 0.1 s) plus the last sample; "
    "units by suffix; forces are on the foot, normal = n̂·f, upslope = t̂·f, friction = |f − (n̂·f) n̂|; "
    "textbook/E1/E4 values are null after a textbook fall's exit sample and for a swinging foot's E1 force."),
    **obj((("schema_version", {"const": SCHEMA_VERSION}),
         ("engine", {"const": "mujoco"}),
         ("summary", obj(SUMMARY_FIELDS)),
         ("timeseries", obj(SERIES_FIELDS))))}
