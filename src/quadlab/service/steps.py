"""The 13 steps of the student's experiment and the step-order rule (issue #3, SPEC §4.21, §4.26).

Rule: an attempt keeps ``next_step`` p, the first step not yet done. Step n may be saved only if
n ≤ p (every earlier step is done); saving step p makes p = p + 1, saving an earlier step is a
repeat (its count rises, p stays). A fall sets p = 4 (instruments), an unreachable plan p = 3
(geometry, steps 3–6): the later steps must be done again; answers keep their points. Re-saving a
design step n with a changed design sets p = min(p, n + 1) in the same way.
"""
from __future__ import annotations

from typing import Any

STEPS: tuple[tuple[int, str, str, str], ...] = (
    (1, "intro", "实验介绍", "introduction"),
    (2, "environment", "环境", "environment"),
    (3, "frame", "机架", "frame"),
    (4, "instruments", "仪器", "instruments"),
    (5, "legs", "腿", "legs"),
    (6, "gait", "步态", "gait"),
    (7, "masses", "质量与质心", "masses and CoM"),
    (8, "kinematics", "运动学", "kinematics"),
    (9, "walk", "行走", "the walk"),
    (10, "stability", "稳定性", "stability"),
    (11, "dynamics", "动力学", "dynamics"),
    (12, "result", "成绩", "result"),
    (13, "report", "实验报告", "report"),
)
NAMES = {n: name for n, name, _, _ in STEPS}
LAST = len(STEPS)
INSTRUMENT_STEP = 4  # a fall sends the student back here (SPEC §4.21)
GEOMETRY_STEP = 3  # an unreachable plan sends the student back to steps 3–6 (SPEC §4.21)
WALK_STEP = 9
RESULT_STEP = 12
REPORT_STEP = 13

# design steps -> top-level keys of the SPEC §2.1 document each one owns
DESIGN_KEYS: dict[int, tuple[str, ...]] = {
    2: ("slope_deg", "gravity"),
    3: ("frame",),
    4: ("layout",),
    5: ("legs",),
    6: ("swing_trajectory", "gait", "dt_s"),  # never s_ref or rel_tol: they are the class's (issue 6)
}
TEACHER_KEYS = ("gait", "dt_s", "s_ref")  # SPEC §2.11: teacher settings


def owner(field: str) -> int | None:
    """The design step that owns an error's ``field`` (dotted path of SPEC §2.12)."""
    top = field.split(".", 1)[0]
    for n, keys in DESIGN_KEYS.items():
        if top in keys:
            return n
    return None


def assemble(step_inputs: dict[int, dict[str, Any]], settings: dict[str, Any] | None = None) -> dict[str, Any]:
    """The SPEC §2.1 input document from the saved design steps (2–6) and the class's teacher settings.

    Each design step contributes only the keys it owns; a class's settings replace the teacher
    keys of the students' input one by one (``dt_s``, ``s_ref``, and each key of ``gait``: a teacher
    who sets only μ keeps the student's other gait values).
    """
    doc: dict[str, Any] = {}
    for n, keys in DESIGN_KEYS.items():
        inputs = step_inputs.get(n) or {}
        for k in keys:
            if k in inputs:
                doc[k] = inputs[k]
    for k in TEACHER_KEYS:
        if settings and k in settings:
            own = doc.get(k)
            doc[k] = {**own, **settings[k]} if isinstance(own, dict) and isinstance(settings[k], dict) else settings[k]
    return doc
