"""Request and response bodies of the JSON API (pydantic v2); the OpenAPI schema is built from them."""
from __future__ import annotations

from datetime import datetime
from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field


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
    schema_version: str = "1.1"
    status: Literal["invalid_input"] = "invalid_input"
    errors: list[ApiErrorItem]


class Health(BaseModel):
    status: Literal["ok"] = "ok"


# --- classes -------------------------------------------------------------------------------------

class TeacherSettings(_Body):
    """Teacher settings of SPEC §2.11 applied to every attempt of the class, and the quiz tolerance."""

    gait: dict[str, Any] | None = None
    dt_s: float | None = None
    s_ref: float | None = None
    rel_tol: float | None = Field(default=None, gt=0, le=0.1, description="relative tolerance of numeric answers")
    physics_check: bool | None = Field(default=None, description="show the physics-check (MuJoCo replay) panel "
                                       "after the walk; null or true shows it, false hides it")


class ClassCreate(_Body):
    name: str = Field(min_length=1, max_length=200)
    teacher_name: str = Field(min_length=1, max_length=200)
    settings: TeacherSettings = Field(default_factory=TeacherSettings)


class ClassCreated(BaseModel):
    code: str
    name: str
    teacher_token: str = Field(description="secret; send it as X-Teacher-Token to read the class's results")


class GradeSummary(BaseModel):
    quiz_points: int
    quiz_max: int
    stability_points: float | None
    stability_max: int
    graded_run_id: int | None
    grade: float | None


class AttemptSummary(GradeSummary):
    attempt_id: str
    student_name: str
    student_number: str
    status: Literal["in_progress", "finished"]
    next_step: int
    runs: int
    created_at: str
    finished_at: str | None


class ClassResults(BaseModel):
    code: str
    name: str
    teacher_name: str
    attempts: list[AttemptSummary]


# --- attempts ------------------------------------------------------------------------------------

class AttemptCreate(_Body):
    student_name: str = Field(min_length=1, max_length=200)
    student_number: str = Field(min_length=1, max_length=64)
    class_code: str | None = Field(default=None, max_length=16)


class StepState(BaseModel):
    number: int
    name: str
    title_zh: str
    title_en: str
    done: bool
    repeat_count: int
    inputs: dict[str, Any] | None
    result: dict[str, Any] | None
    started_at: str | None
    ended_at: str | None


class StepEventView(BaseModel):
    number: int
    name: str
    repeat: int
    inputs: dict[str, Any]
    result: dict[str, Any] | None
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
    class_code: str | None
    teacher_settings: dict[str, Any]
    return_to: dict[str, Any] | None = Field(description="where a failed run sent the student, and why")
    design: dict[str, Any] = Field(description="the SPEC §2.1 document assembled from steps 2–6")
    steps: list[StepState]
    runs_list: list[RunView]
    questions_answered: int
    questions_total: int


class AttemptCreated(AttemptState):
    attempt_token: str = Field(description="secret; send it as X-Attempt-Token with every request on this attempt")


class StepSave(_Body):
    inputs: dict[str, Any] = Field(default_factory=dict)
    result: dict[str, Any] | None = None
    started_at: datetime | None = None


class ReplayRequest(_Body):
    input: dict[str, Any] = Field(description="SPEC §2.1 input document")
    options: dict[str, Any] = Field(default_factory=dict, description="options of quadlab.replay (docs/model.md)")


class RunRequest(_Body):
    timeseries_stride: int = Field(default=1, ge=1, le=100_000)


class RunResponse(BaseModel):
    run: RunView
    return_to: dict[str, Any] | None
    result: dict[str, Any] = Field(description="the SPEC §6 result document")


class AnswerSubmit(_Body):
    answer: float | str = Field(description="a number in the question's unit, or an option letter")


class OptionView(BaseModel):
    id: str
    latex: str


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
    submitted: bool
    answer: float | str | None = None
    points: int | None = None
    correct: bool | None = None
    reference: dict[str, Any] | None = Field(default=None, description="only after submission")
    submitted_at: str | None = None


class AnswerResult(QuestionView):
    quiz_points: int


# --- designs -------------------------------------------------------------------------------------

class DesignShared(BaseModel):
    code: str
    document: dict[str, Any]
    created_at: str
