"""The JSON API under /api: handlers validate, call a service, return a schema."""
from __future__ import annotations

from typing import Any

import orjson
from fastapi import APIRouter, Request, Response
from fastapi.concurrency import run_in_threadpool

import quadlab
from quadlab.service import schemas, services
from quadlab.service.deps import OwnedAttempt, SessionDep, TeacherToken
from quadlab.service.errors import ApiError

router = APIRouter(prefix="/api")

JSON = "application/json"
ERRORS = {"model": schemas.ApiErrors}
RESULT_DOC = {"content": {JSON: {"schema": {"type": "object", "description": "SPEC §6 result document"}}}}


def _json(document: Any, status: int = 200) -> Response:
    return Response(content=quadlab.dumps(document), status_code=status, media_type=JSON)


def _parse_document(raw: bytes) -> Any:
    """The request body parsed with the engine's duplicate-aware parser; unparsable JSON is a 422."""
    from quadlab.engine.inputs import parse_json

    try:
        return parse_json(raw)
    except ValueError as exc:
        raise ApiError(422, "E_JSON", f"请求体不是有效的 JSON：{exc}", f"the request body is not valid JSON: {exc}",
                       field="") from None


@router.get("/health", response_model=schemas.Health, tags=["service"])
def health() -> dict[str, str]:
    return {"status": "ok"}


@router.post("/simulations", tags=["simulation"],
             responses={200: RESULT_DOC, 422: {"model": schemas.InvalidInput}},
             openapi_extra={"requestBody": {"required": True, "content": {JSON: {"schema": {
                 "type": "object", "description": "SPEC §2.1 input document"}}}}})
async def create_simulation(request: Request) -> Response:
    """SPEC §2 input document → SPEC §6 result document (422 with SPEC §2.12 errors if invalid)."""
    raw = await request.body()
    try:
        doc = _parse_document(raw)
    except ApiError as exc:
        return _json({"schema_version": "1.1", "status": "invalid_input",
                      "errors": [{k: exc.error[k] for k in ("code", "field", "message", "message_en")}]}, 422)
    result = await run_in_threadpool(quadlab.simulate, doc)
    return _json(result, 422 if result.get("status") == "invalid_input" else 200)


@router.post("/replays", tags=["simulation"],
             responses={200: {"content": {JSON: {"schema": {"type": "object", "description":
                 "{schema_version, status, replay}: the replay section of docs/result.schema.json"}}}},
                 422: {"model": schemas.InvalidInput}})
async def create_replay(body: schemas.ReplayRequest) -> Response:
    """The physics check: the planned gait of an input document replayed in MuJoCo (issue 11).

    Never part of the grade. The cost is bounded by the replay's physics-step budget (E_BUDGET);
    an unreachable plan has ``replay = null``.
    """
    result = await run_in_threadpool(quadlab.replay, body.input, **body.options)
    if result.get("status") == "invalid_input":
        return _json(result, 422)
    return _json({"schema_version": result["schema_version"], "status": result["status"],
                  "replay": result["replay"]})


# --- classes -------------------------------------------------------------------------------------

@router.post("/classes", status_code=201, response_model=schemas.ClassCreated, tags=["teachers"],
             responses={422: ERRORS})
def create_class(body: schemas.ClassCreate, session: SessionDep) -> dict[str, Any]:
    settings = body.settings.model_dump(exclude_none=True)
    cls, token = services.create_class(session, body.name, body.teacher_name, settings)
    return {"code": cls.code, "name": cls.name, "teacher_token": token}


@router.get("/classes/{code}/results", response_model=schemas.ClassResults, tags=["teachers"],
            responses={403: ERRORS, 404: ERRORS})
def class_results(code: str, session: SessionDep, x_teacher_token: TeacherToken = None) -> dict[str, Any]:
    return services.class_results(session, code, x_teacher_token)


# --- attempts ------------------------------------------------------------------------------------

@router.post("/attempts", status_code=201, response_model=schemas.AttemptCreated, tags=["attempts"],
             responses={404: ERRORS, 422: ERRORS})
def create_attempt(body: schemas.AttemptCreate, session: SessionDep) -> dict[str, Any]:
    attempt, token = services.create_attempt(session, body.student_name.strip(), body.student_number.strip(),
                                             body.class_code)
    return {**services.attempt_state(attempt), "attempt_token": token}


@router.get("/attempts/{attempt_id}", response_model=schemas.AttemptState, tags=["attempts"],
            responses={403: ERRORS, 404: ERRORS})
def get_attempt(attempt: OwnedAttempt) -> dict[str, Any]:
    return services.attempt_state(attempt)


@router.get("/attempts/{attempt_id}/events", response_model=list[schemas.StepEventView], tags=["attempts"],
            responses={403: ERRORS, 404: ERRORS})
def attempt_events(attempt: OwnedAttempt, session: SessionDep) -> list[dict[str, Any]]:
    """Every save of every step with its inputs, result, start and end time (the ilab-x record)."""
    return services.step_events(session, attempt)


@router.post("/attempts/{attempt_id}/steps/{number}/open", response_model=schemas.AttemptState, tags=["attempts"],
             responses={403: ERRORS, 404: ERRORS, 409: ERRORS})
def open_step(number: int, attempt: OwnedAttempt, session: SessionDep) -> dict[str, Any]:
    """Record the start time of a step (optional; otherwise the save's own time or ``started_at``)."""
    services.open_step(session, attempt, number)
    return services.attempt_state(attempt)


@router.put("/attempts/{attempt_id}/steps/{number}", response_model=schemas.AttemptState, tags=["attempts"],
            responses={403: ERRORS, 404: ERRORS, 409: ERRORS, 422: ERRORS})
def save_step(number: int, body: schemas.StepSave, attempt: OwnedAttempt, session: SessionDep) -> dict[str, Any]:
    """Save a step's inputs (and result); refused if an earlier step is not done (see docs/api.md)."""
    services.save_step(session, attempt, number, body.inputs, body.result, body.started_at)
    return services.attempt_state(attempt)


@router.post("/attempts/{attempt_id}/runs", tags=["attempts"],
             responses={200: {"model": schemas.RunResponse}, 403: ERRORS, 404: ERRORS, 409: ERRORS, 422: ERRORS})
def run_attempt(attempt: OwnedAttempt, session: SessionDep, body: schemas.RunRequest | None = None) -> Response:
    """Simulate the attempt's current design; a fall sends it back to step 4, unreachable to step 3."""
    run, result = services.run_attempt(session, attempt, (body or schemas.RunRequest()).timeseries_stride)
    head = orjson.dumps({"run": services.run_view(run), "return_to": attempt.return_to})
    return Response(content=head[:-1] + b',"result":' + quadlab.dumps(result) + b"}", media_type=JSON)


@router.get("/attempts/{attempt_id}/questions", response_model=list[schemas.QuestionView], tags=["questions"],
            responses={403: ERRORS, 404: ERRORS})
def list_questions(attempt: OwnedAttempt) -> list[dict[str, Any]]:
    """The attempt's 12 questions; key, formula and points appear only once a question is submitted."""
    return [services.question_view(attempt, q) for q in attempt.questions]


@router.post("/attempts/{attempt_id}/questions/{question_id}/answer", response_model=schemas.AnswerResult,
             tags=["questions"], responses={403: ERRORS, 404: ERRORS, 409: ERRORS, 422: ERRORS})
def submit_answer(question_id: str, body: schemas.AnswerSubmit, attempt: OwnedAttempt,
                  session: SessionDep) -> dict[str, Any]:
    """Grade one answer on the server; the first submission counts, a second is refused with 409."""
    return services.submit_answer(session, attempt, question_id, body.answer)


@router.post("/attempts/{attempt_id}/finish", response_model=schemas.AttemptState, tags=["attempts"],
             responses={403: ERRORS, 404: ERRORS, 409: ERRORS})
def finish_attempt(attempt: OwnedAttempt, session: SessionDep) -> dict[str, Any]:
    services.finish(session, attempt)
    return services.attempt_state(attempt)


# --- designs -------------------------------------------------------------------------------------

@router.post("/designs", status_code=201, response_model=schemas.DesignShared, tags=["designs"],
             responses={422: {"model": schemas.InvalidInput}},
             openapi_extra={"requestBody": {"required": True, "content": {JSON: {"schema": {
                 "type": "object", "description": "SPEC §2.1 input document"}}}}})
async def share_design(request: Request, session: SessionDep) -> Any:
    """Store a valid input document under a short code."""
    from quadlab.engine.inputs import validate

    raw = await request.body()
    try:
        doc = _parse_document(raw)
    except ApiError as exc:
        return _json({"schema_version": "1.1", "status": "invalid_input",
                      "errors": [{k: exc.error[k] for k in ("code", "field", "message", "message_en")}]}, 422)
    outcome = validate(doc)
    if isinstance(outcome, list):
        return _json({"schema_version": "1.1", "status": "invalid_input", "errors": outcome}, 422)
    plain = orjson.loads(orjson.dumps(doc))
    row = await run_in_threadpool(services.share_design, session, plain)
    return {"code": row.code, "document": row.document, "created_at": services.iso(row.created_at)}


@router.get("/designs/{code}", response_model=schemas.DesignShared, tags=["designs"], responses={404: ERRORS})
def get_design(code: str, session: SessionDep) -> dict[str, Any]:
    row = services.get_design(session, code)
    return {"code": row.code, "document": row.document, "created_at": services.iso(row.created_at)}
