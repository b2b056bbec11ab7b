"""Request and response bodies of the JSON API (pydantic v2); the OpenAPI schema is built from them."""
from __future__ import annotations

from datetime import datetime
from typing import Annotated, Any, Literal

from pydantic import BaseModel, ConfigDict, Field, GetCoreSchemaHandler, WithJsonSchema, model_serializer
from pydantic_core import core_schema

from quadlab.assessment.grading import DEFAULT_REL_TOL, REL_TOL_LABEL, REL_TOL_RANGE
from quadlab.engine.fields import input_json_schema
from quadlab.engine.result import SCHEMA_VERSION
from quadlab.service.budgets import BoundedJson
from quadlab.service.openapi import RESULT_REF

INPUT_DOCUMENT_REF = {"$ref": "#/components/schemas/InputDocument"}


class InputDocumentJSON(dict):
    """A SPEC §2.1 input document, passed through as given (the engine validates it, SPEC §2.12).

    In OpenAPI it is the component ``InputDocument``: the JSON Schema the engine's field table
    derives (:func:`quadlab.engine.fields.input_json_schema`), with every field's range and default.
    """

    @classmethod
    def __get_pydantic_core_schema__(cls, source: Any, handler: GetCoreSchemaHandler) -> core_schema.CoreSchema:
        return core_schema.dict_schema(
            ref="InputDocument", metadata={"pydantic_js_functions": [lambda _s, _h: input_json_schema()]})


class _Body(BaseModel):
    model_config = ConfigDict(extra="forbid")


class ApiErrorItem(BaseModel):
    code: str
    field: str = ""
    message: str = Field(description="zh-CN")
    message_en: str


class ApiErrors(BaseModel):
    errors: list[ApiErrorItem]


class InvalidInput(BaseModel):
    schema_version: str = SCHEMA_VERSION
    status: Literal["invalid_input"] = "invalid_input"
    errors: list[ApiErrorItem]


class Health(BaseModel):
    status: Literal["ok"] = "ok"


# --- records kept as JSON (an attempt's return_to, a gradebook row's last run) ------------------------

def _no_defaults(schema: dict[str, Any]) -> None:
    for prop in schema.get("properties", {}).values():
        prop.pop("default", None)


class _Given(BaseModel):
    """A JSON record as it was written: optional keys it lacks stay absent (no null added), keys not
    named here pass through; in OpenAPI the optional keys are optional (no default)."""
    model_config = ConfigDict(extra="allow", json_schema_extra=_no_defaults)

    @model_serializer(mode="wrap")
    def _only_given(self, handler):  # noqa: ANN001, ANN202 (pydantic's wrap serializer)
        out = handler(self)
        return {k: v for k, v in out.items() if k in self.model_fields_set or k in (self.model_extra or {})}


class HintAdvice(_Given):
    """One piece of advice of a hint (assessment/hints.py)."""
    code: str
    step: int | None = Field(description="the design step that owns the input (null: the teacher's)")
    text_zh: str
    text_en: str


class RunHint(_Given):
    """The hint after a fall or an unreachable plan (assessment/hints.py)."""
    kind: Literal["fell", "unreachable"]
    t_s: float = Field(description="time of the event")
    shown_t_s: float | None = Field(description="time of the written sample shown for it")
    phase_label: str
    phase_zh: str | None = None
    phase_en: str | None = None
    reason: str
    text_zh: str
    text_en: str
    advice: list[HintAdvice]
    edge_feet: list[int] | None = Field(default=None, description="fell: legs [A, B] of the crossed edge")
    edge_zh: str | None = None
    edge_en: str | None = None
    margin_mm: float | None = None
    leg: int | None = Field(default=None, description="unreachable: the leg")
    hip_foot_distance_mm: float | None = None


class ReturnTo(_Given):
    """Where a failed run or a changed design sent the student, and why (service/services.py)."""
    step: int
    reason: Literal["fell", "unreachable", "design_changed"]
    steps: list[int] | None = Field(default=None, description="the steps whose inputs may change it")
    run_id: int | None = None
    changed_step: int | None = Field(default=None, description="design_changed: the step saved")
    first_exit: dict[str, Any] | None = Field(default=None, description="fell: `summary.first_exit` (SPEC §6.2)")
    unreachable: dict[str, Any] | None = Field(default=None, description="`summary.unreachable` (SPEC §6.2)")
    hint: RunHint | None = None


class LastRun(_Given):
    """A gradebook row's last run: completed; fell (phase, stage, t_s, reason); unreachable (leg, reason, phase, t_s)."""
    status: Literal["completed", "fell", "unreachable"]
    phase: str | None = None
    stage: int | None = None
    t_s: float | None = None
    leg: int | None = None
    reason: str | None = None


# --- accounts and sessions ------------------------------------------------------------------------

class LoginBody(_Body):
    username: str = Field(max_length=200)
    password: str = Field(max_length=1000)


class UserView(BaseModel):
    id: int
    username: str
    role: Literal["admin", "teacher", "student"]
    display_name: str
    student_number: str | None
    class_code: str | None
    disabled: bool
    created_at: str


class ClassBrief(BaseModel):
    code: str
    name: str
    release_policy: Literal["after_each_question", "after_finish", "after_release"]
    opens_at: str | None
    closes_at: str | None
    max_attempts: int | None
    counting: Literal["first_completed", "best", "last"]
    released: bool


class SessionView(BaseModel):
    user: UserView
    csrf_token: str = Field(description="send it as X-CSRF-Token with every cookie-authenticated write")
    expires_at: str
    class_: ClassBrief | None = Field(alias="class", serialization_alias="class")

    model_config = ConfigDict(populate_by_name=True)


class TeacherCreate(_Body):
    username: str = Field(max_length=64)
    display_name: str = Field(default="", max_length=200)
    password: str = Field(max_length=1000)


class TeacherUpdate(_Body):
    disabled: bool | None = None
    display_name: str | None = Field(default=None, max_length=200)


class PasswordBody(_Body):
    password: str = Field(max_length=1000)


class EnrolBody(_Body):
    join_code: str = Field(max_length=32)
    student_number: str = Field(max_length=200)
    name: str = Field(max_length=500)
    password: str = Field(max_length=1000)


class ClaimBody(_Body):
    join_code: str = Field(max_length=32)
    student_number: str = Field(max_length=200)
    claim_code: str = Field(max_length=64)
    password: str = Field(max_length=1000)


# --- classes -------------------------------------------------------------------------------------

class TeacherSettings(_Body):
    """Teacher settings of SPEC §2.11 applied to every attempt of the class, the quiz tolerance and
    the graded Δt."""

    gait: dict[str, Any] | None = None
    dt_s: float | None = Field(default=None, description="locks every run's Δt; must equal graded_dt_s")
    s_ref: float | None = None
    rel_tol: float | None = Field(
        default=None, description=f"{REL_TOL_LABEL[1]} (default {DEFAULT_REL_TOL})",
        **{"gt" if REL_TOL_RANGE.lo_open else "ge": REL_TOL_RANGE.lo, "lt" if REL_TOL_RANGE.hi_open else "le": REL_TOL_RANGE.hi})
    graded_dt_s: float | None = Field(default=None, description="Δt of the runs that count (default 0.01 s)")
    physics_check: bool | None = Field(default=None, description="show the physics-check (MuJoCo replay) panel "
                                       "after the walk; null or true shows it, false hides it")


ReleasePolicy = Literal["after_each_question", "after_finish", "after_release"]
Counting = Literal["first_completed", "best", "last"]


class ClassCreate(_Body):
    name: str = Field(min_length=1, max_length=200)
    settings: TeacherSettings = Field(default_factory=TeacherSettings)
    release_policy: ReleasePolicy = "after_release"
    opens_at: datetime | None = None
    closes_at: datetime | None = None
    max_attempts: int | None = Field(default=None, ge=1, le=100)
    counting: Counting = "best"
    enrolment_open: bool = True


class ClassUpdate(_Body):
    name: str | None = Field(default=None, min_length=1, max_length=200)
    settings: TeacherSettings | None = None
    release_policy: ReleasePolicy | None = None
    opens_at: datetime | None = None
    closes_at: datetime | None = None
    max_attempts: int | None = Field(default=None, ge=1, le=100)
    counting: Counting | None = None
    enrolment_open: bool | None = None


class EffectiveSettings(BaseModel):
    s_ref: float
    rel_tol: float
    graded_dt_s: float
    locked: list[str]


class ClassView(BaseModel):
    code: str
    name: str
    teacher: str
    teacher_name: str
    join_code: str
    enrolment_open: bool
    settings: dict[str, Any]
    effective_settings: EffectiveSettings
    release_policy: ReleasePolicy
    released_at: str | None
    released: bool
    opens_at: str | None
    closes_at: str | None
    max_attempts: int | None
    counting: Counting
    students: int
    created_at: str


class StudentRow(BaseModel):
    student_number: str
    name: str
    username: str
    claimed: bool
    disabled: bool
    attempts: int
    created_at: str


class RosterRow(BaseModel):
    student_number: str
    name: str
    status: Literal["created", "exists"]
    claim_code: str | None = Field(description="one-time; shown only in this answer")


class RosterResult(BaseModel):
    students: list[RosterRow]


class ClaimCode(BaseModel):
    student_number: str
    claim_code: str


class QuestionPoints(BaseModel):
    position: int
    question_id: str
    points: int | None


class GradebookRow(BaseModel):
    student_number: str
    name: str
    username: str
    claimed: bool
    attempts: int
    counted_attempt_id: str | None
    grade: float | None
    quiz_points: int | None
    question_points: list[QuestionPoints]
    s_bar: float | None
    stability_points: float | None
    last_run: LastRun | None
    time_used_s: float | None


class Gradebook(BaseModel):
    code: str
    counting: Counting
    total: int
    page: int
    page_size: int
    questions: int
    rows: list[GradebookRow]


class AuditEventView(BaseModel):
    id: int
    at: str
    actor: str
    role: str
    action: str
    class_code: str | None
    target: str
    details: dict[str, Any]


class GradeSummary(BaseModel):
    quiz_points: int | None = Field(description="null until released (release policy)")
    quiz_max: int
    stability_points: float | None
    stability_max: int
    graded_run_id: int | None
    grade: float | None = Field(description="null until released, or without a graded run")


class AttemptSummary(GradeSummary):
    attempt_id: str
    student_name: str
    student_number: str
    status: Literal["in_progress", "finished", "abandoned"]
    next_step: int
    runs: int
    created_at: str
    finished_at: str | None
    released: bool


# --- attempts ------------------------------------------------------------------------------------

class AttemptCreate(_Body):
    """A class attempt needs a student session; without ``class_code`` (and no student session) a guest's."""

    student_name: str | None = Field(default=None, min_length=1, max_length=200, description="guests only")
    student_number: str | None = Field(default=None, min_length=1, max_length=64, description="guests only")
    class_code: str | None = Field(default=None, max_length=16)


class StepState(BaseModel):
    number: int
    name: str
    title_zh: str
    title_en: str
    done: bool
    repeat_count: int
    inputs: dict[str, Any] | None
    result: dict[str, Any] | None = Field(description="the server's record of the step")
    client_result: dict[str, Any] | None = Field(description="the client's own result object, as sent")
    started_at: str | None
    ended_at: str | None


class StepEventView(BaseModel):
    number: int
    name: str
    repeat: int
    inputs: dict[str, Any]
    result: dict[str, Any] | None
    client_result: dict[str, Any] | None
    started_at: str
    ended_at: str


class RunView(BaseModel):
    id: int
    status: Literal["completed", "fell", "unreachable"]
    dt_s: float
    s_bar: float | None
    stability_points: float
    stability_points_rounded: float
    counts_for_grade: bool
    first_exit: dict[str, Any] | None
    unreachable: dict[str, Any] | None
    created_at: str


class AttemptState(AttemptSummary):
    model_config = ConfigDict(populate_by_name=True)

    class_code: str | None
    class_: ClassBrief | None = Field(alias="class", serialization_alias="class")
    teacher_settings: dict[str, Any]
    effective_settings: EffectiveSettings
    return_to: ReturnTo | None
    design: InputDocumentJSON = Field(description="the SPEC §2.1 document assembled from steps 2–6")
    steps: list[StepState]
    runs_list: list[RunView]
    questions_answered: int
    questions_total: int


class AttemptCreated(AttemptState):
    attempt_token: str | None = Field(description="guests only, secret: send it as X-Attempt-Token with every "
                                                  "request on this attempt; null for a student's attempt")


class StepSave(_Body):
    inputs: BoundedJson = Field(default_factory=dict)
    result: BoundedJson | None = Field(default=None, description="the client's result; kept as client_result")
    started_at: datetime | None = None


class ReplayRequest(_Body):
    input: InputDocumentJSON = Field(description="SPEC §2.1 input document")
    options: dict[str, Any] = Field(default_factory=dict, description="options of quadlab.replay (docs/model.md)")


class RunRequest(_Body):
    timeseries_stride: int = Field(default=1, ge=1, le=100_000)


class RunResponse(BaseModel):
    run: RunView
    return_to: ReturnTo | None
    result: Annotated[dict[str, Any], WithJsonSchema({"allOf": [{"$ref": RESULT_REF}]})] = Field(
        description="the SPEC §6 result document")


class AnswerSubmit(_Body):
    answer: Any = Field(description="a JSON number in the question's unit (numeric), or an option letter (choice); "
                                    "checked by the server (422 E_ANSWER)",
                        json_schema_extra={"anyOf": [{"type": "number"}, {"type": "string"}]})


class OptionView(BaseModel):
    id: str
    latex: str


class ParameterView(BaseModel):
    name: str
    symbol: str = Field(description="LaTeX symbol")
    value: float | str = Field(description="the printed value (a text for a stem choice such as x or z)")
    unit: str


class GivenView(BaseModel):
    symbol: str = Field(description="LaTeX symbol")
    label_zh: str
    label_en: str
    value: float = Field(description="a value of the student's own design or run, never the key")
    unit: str


class QuestionView(BaseModel):
    id: str
    position: int
    kind: Literal["numeric", "choice"]
    step: str
    step_number: int
    knowledge_point: str
    knowledge_point_zh: str
    knowledge_point_en: str
    prompt_zh: str
    prompt_en: str
    unit: str | None
    options: list[OptionView]
    parameters: list[ParameterView] = Field(default_factory=list, description="this attempt's drawn parameters")
    givens: list[GivenView] = Field(default_factory=list, description="the student's own values the question needs")
    ready: bool = Field(default=True, description="false while the design is not valid (prompt with symbols)")
    submitted: bool
    answer: float | str | None = None
    points: int | None = None
    correct: bool | None = None
    reference: dict[str, Any] | None = Field(default=None, description="only after submission, once released")
    submitted_at: str | None = None
    issued_at: str | None = None
    released: bool
    earlier_design: bool = Field(default=False, description="answered on an earlier design of the attempt: its "
                                 "prompt, givens and points are those of that design, not of the current one")


class AnswerResult(QuestionView):
    recorded: bool
    quiz_points: int | None


# --- the design explorer (service/explorer.py, engine/explore.py) ------------------------------------

RunStatus = Literal["completed", "fell", "unreachable"]
PhaseLabel = Literal["INIT", "SU1", "BL", "SU2", "BR", "SU3", "FL", "SU4", "FR"]
UNREACHABLE_DOC = "as `summary.unreachable` of the result document (SPEC §6.2), or null"


class _View(BaseModel):
    """A response body with exactly these keys (additionalProperties: false in OpenAPI)."""
    model_config = ConfigDict(extra="forbid")


class ExplorerExit(_View):
    """The first fall of a layout or a sweep point, as `summary.first_exit` (SPEC §6.2) without the ZMP."""
    t_s: float
    sample_index: int
    stage: int
    phase: Literal["initial", "support", "swing"]
    phase_label: PhaseLabel
    reason: Literal["zmp_outside", "lift_off"]
    margin_mm: float | None


class ExplorerRow(_View):
    """One distinct layout (equal layouts counted together), in rank order."""
    rank: int
    count: int = Field(description="layouts with the same result (mirror images, equal masses)")
    layout: dict[str, str]
    mass_instruments_kg: float
    frame_com_F_mm: list[float] = Field(description="ᶠ CoM of the loaded frame [x, y, 0], mm")
    status: RunStatus
    s_bar: float | None
    stability_points: float
    first_exit: ExplorerExit | None
    unreachable: dict[str, Any] | None = Field(description=UNREACHABLE_DOC)


class OwnRow(ExplorerRow):
    layouts_better: int = Field(description="layouts that rank above the attempt's")


class SweepPoint(_View):
    """The design with one input changed: s̄ and the first fall, or the errors of an invalid value."""
    value: float
    status: Literal["completed", "fell", "unreachable", "invalid_input"]
    s_bar: float | None = None
    stability_points: float | None = None
    first_exit: ExplorerExit | None = None
    unreachable: dict[str, Any] | None = Field(default=None, description=UNREACHABLE_DOC)
    min_margin_mm: float | None = None
    errors: list[ApiErrorItem] | None = None


class Distribution(_View):
    edges: list[float] = Field(description="41 bin edges of s̄")
    counts: list[int] = Field(description="layouts per bin")


class ExplorerCounts(_View):
    completed: int
    fell: int
    unreachable: int


class ExplorerView(_View):
    """The explorer view (docs/api.md, Design explorer)."""
    design: InputDocumentJSON
    layouts: int
    distinct: int
    counts: ExplorerCounts
    own: OwnRow | None
    best: list[ExplorerRow]
    distribution: Distribution | None
    sweeps: dict[str, list[SweepPoint]] = Field(description="dotted input path -> the sweep's points")


# --- designs -------------------------------------------------------------------------------------

class DesignShared(BaseModel):
    code: str
    document: InputDocumentJSON
    created_at: str
