"""The JSON API of accounts, sessions, classes, enrolment, the gradebook and the audit (issue 6)."""
from __future__ import annotations

from typing import Any, Literal

from fastapi import APIRouter, Query, Request, Response
from sqlalchemy import select

from quadlab.service import accounts, classes, gradebook, schemas
from quadlab.service.deps import (AdminUser, AuthConfigDep, CurrentUser, OwnClass, ReadClass, SessionDep, StaffUser,
                                  class_by_code, role_forbidden)
from quadlab.service.errors import ApiError, not_found
from quadlab.service.models import AuditEvent, SchoolClass, User
from quadlab.service.ratelimit import rate_limit

router = APIRouter(prefix="/api")
ERRORS = {"model": schemas.ApiErrors}
E401, E403, E404, E409, E422, E429 = ({"model": schemas.ApiErrors},) * 6


# --- sessions --------------------------------------------------------------------------------------

def _logged_in(db, user: User, request: Request, response: Response, config: accounts.AuthConfig) -> dict[str, Any]:
    session_id = accounts.start_session(db, user, config)
    accounts.set_cookie(response, session_id, request, config)
    return accounts.session_view(accounts.resolve_session(db, session_id, config))


@router.post("/session", response_model=schemas.SessionView, tags=["accounts"], dependencies=[rate_limit("logins")],
             responses={401: E401, 422: E422, 429: E429})
def login(body: schemas.LoginBody, request: Request, response: Response, session: SessionDep,
          config: AuthConfigDep) -> dict[str, Any]:
    """Log in: sets the HttpOnly session cookie; the answer's ``csrf_token`` goes in X-CSRF-Token."""
    principal = accounts.login(session, body.username, body.password, accounts.client_address(request, config), config)
    accounts.set_cookie(response, principal.session_id, request, config)
    return accounts.session_view(principal)


@router.get("/session", response_model=schemas.SessionView, tags=["accounts"], responses={401: E401})
def current_session(principal: CurrentUser) -> dict[str, Any]:
    return accounts.session_view(principal)


@router.delete("/session", status_code=204, tags=["accounts"], responses={401: E401, 403: E403})
def logout(request: Request, principal: CurrentUser, session: SessionDep, config: AuthConfigDep) -> Response:
    """Log out: the session is revoked in the database and the cookie cleared."""
    accounts.logout(session, principal)
    response = Response(status_code=204)
    accounts.clear_cookie(response, request, config)
    return response


# --- admin: teachers -------------------------------------------------------------------------------

def _teacher(db, username: str) -> User:
    user = db.scalar(select(User).where(User.username == username.strip().lower(), User.role.in_(("teacher", "admin"))))
    if user is None:
        raise not_found("教师账号", "teacher account", username, field="username")
    return user


@router.post("/admin/teachers", status_code=201, response_model=schemas.UserView, tags=["admin"],
             responses={401: E401, 403: E403, 409: E409, 422: E422})
def create_teacher(body: schemas.TeacherCreate, principal: AdminUser, session: SessionDep) -> dict[str, Any]:
    user = accounts.add_user(session, body.username, "teacher", body.display_name, body.password)
    accounts.audit(session, principal.user, "teacher.create", None, user.username)
    session.commit()
    return accounts.user_view(user)


@router.get("/admin/teachers", response_model=list[schemas.UserView], tags=["admin"], responses={401: E401, 403: E403})
def list_teachers(principal: AdminUser, session: SessionDep) -> list[dict[str, Any]]:
    rows = session.scalars(select(User).where(User.role.in_(("teacher", "admin"))).order_by(User.username)).all()
    return [accounts.user_view(u) for u in rows]


@router.patch("/admin/teachers/{username}", response_model=schemas.UserView, tags=["admin"],
              responses={401: E401, 403: E403, 404: E404, 422: E422})
def update_teacher(username: str, body: schemas.TeacherUpdate, principal: AdminUser,
                   session: SessionDep) -> dict[str, Any]:
    """Disable or enable a teacher (disabling revokes their sessions), or rename them."""
    user = _teacher(session, username)
    changes: dict[str, Any] = {}
    if body.disabled is not None and body.disabled != user.disabled:
        if user.id == principal.user.id:
            raise ApiError(422, "E_FIELD", "不能停用自己的账号。", "you cannot disable your own account.", field="disabled")
        user.disabled = body.disabled
        changes["disabled"] = body.disabled
        if body.disabled:
            accounts.revoke_sessions(session, user.id)
    if body.display_name is not None:
        user.display_name = accounts.check_name(body.display_name, "display_name")
        changes["display_name"] = user.display_name
    accounts.audit(session, principal.user, "teacher.update", None, user.username, changes)
    session.commit()
    return accounts.user_view(user)


@router.post("/admin/teachers/{username}/password", response_model=schemas.UserView, tags=["admin"],
             responses={401: E401, 403: E403, 404: E404, 422: E422})
def reset_teacher_password(username: str, body: schemas.PasswordBody, principal: AdminUser,
                           session: SessionDep) -> dict[str, Any]:
    """Set a teacher's new password; their sessions are revoked."""
    from quadlab.service.security import hash_password

    user = _teacher(session, username)
    user.password_hash = hash_password(accounts.check_password(body.password))
    accounts.revoke_sessions(session, user.id)
    accounts.audit(session, principal.user, "teacher.password_reset", None, user.username)
    session.commit()
    return accounts.user_view(user)


# --- enrolment and claims --------------------------------------------------------------------------

@router.post("/enrolments", status_code=201, response_model=schemas.SessionView, tags=["students"],
             responses={403: E403, 404: E404, 409: E409, 422: E422})
def enrol(body: schemas.EnrolBody, request: Request, response: Response, session: SessionDep,
          config: AuthConfigDep) -> dict[str, Any]:
    """Enrol in the class of the join code: a new student account, logged in (cookie + csrf_token)."""
    user = classes.enrol(session, body.join_code, body.student_number, body.name, body.password)
    return _logged_in(session, user, request, response, config)


@router.post("/claims", response_model=schemas.SessionView, tags=["students"],
             responses={403: E403, 404: E404, 422: E422, 429: E429})
def claim(body: schemas.ClaimBody, request: Request, response: Response, session: SessionDep,
          config: AuthConfigDep) -> dict[str, Any]:
    """Claim a roster row with its one-time code and set the password: logged in."""
    user = classes.claim(session, body.join_code, body.student_number, body.claim_code, body.password,
                         accounts.client_address(request, config))
    return _logged_in(session, user, request, response, config)


# --- classes ---------------------------------------------------------------------------------------

def _teacher_only(principal) -> None:
    if principal.role != "teacher":
        raise role_forbidden()


@router.post("/classes", status_code=201, response_model=schemas.ClassView, tags=["teachers"],
             responses={401: E401, 403: E403, 422: E422})
def create_class(body: schemas.ClassCreate, principal: StaffUser, session: SessionDep) -> dict[str, Any]:
    _teacher_only(principal)
    values = body.model_dump(exclude={"name", "settings"})
    cls = classes.create_class(session, principal.user, body.name, body.settings.model_dump(exclude_none=True), values)
    return classes.class_view(session, cls)


@router.get("/classes", response_model=list[schemas.ClassView], tags=["teachers"], responses={401: E401, 403: E403})
def list_classes(principal: StaffUser, session: SessionDep) -> list[dict[str, Any]]:
    """The teacher's own classes (an admin: every class), newest first."""
    query = select(SchoolClass).order_by(SchoolClass.created_at.desc(), SchoolClass.id.desc())
    if principal.role != "admin":
        query = query.where(SchoolClass.owner_id == principal.user.id)
    return [classes.class_view(session, c) for c in session.scalars(query)]


@router.get("/classes/{code}", response_model=schemas.ClassView, tags=["teachers"],
            responses={401: E401, 403: E403, 404: E404})
def get_class(cls: ReadClass, session: SessionDep) -> dict[str, Any]:
    return classes.class_view(session, cls)


@router.patch("/classes/{code}", response_model=schemas.ClassView, tags=["teachers"],
              responses={401: E401, 403: E403, 404: E404, 422: E422})
def update_class(body: schemas.ClassUpdate, cls: OwnClass, principal: StaffUser, session: SessionDep) -> dict[str, Any]:
    """Change settings and policies (audited with the old and new values)."""
    changes = body.model_dump(exclude_unset=True)
    if "settings" in changes:
        changes["settings"] = body.settings.model_dump(exclude_none=True) if body.settings else {}
    for key in ("name", "release_policy", "counting", "enrolment_open"):
        if key in changes and changes[key] is None:
            raise ApiError(422, "E_TYPE", f"字段 {key} 不能为 null。", f"field {key} cannot be null.", field=key)
    return classes.class_view(session, classes.update_class(session, principal.user, cls, changes))


@router.post("/classes/{code}/release", response_model=schemas.ClassView, tags=["teachers"],
             responses={401: E401, 403: E403, 404: E404})
def release_class(cls: OwnClass, principal: StaffUser, session: SessionDep) -> dict[str, Any]:
    """Release references, correct/incorrect and points to the class's students (audited)."""
    return classes.class_view(session, classes.release(session, principal.user, cls))


@router.post("/classes/{code}/join-code", response_model=schemas.ClassView, tags=["teachers"],
             responses={401: E401, 403: E403, 404: E404})
def new_join_code(cls: OwnClass, principal: StaffUser, session: SessionDep) -> dict[str, Any]:
    return classes.class_view(session, classes.new_join_code(session, principal.user, cls))


@router.get("/classes/{code}/students", response_model=list[schemas.StudentRow], tags=["teachers"],
            responses={401: E401, 403: E403, 404: E404})
def list_students(cls: ReadClass, session: SessionDep) -> list[dict[str, Any]]:
    return classes.students(session, cls)


@router.post("/classes/{code}/roster", response_model=schemas.RosterResult, tags=["teachers"],
             responses={401: E401, 403: E403, 404: E404, 422: E422},
             openapi_extra={"requestBody": {"required": True, "content": {
                 "text/csv": {"schema": {"type": "string", "description": "student number, name (UTF-8)"}},
                 "application/json": {"schema": {"type": "object", "properties": {"students": {
                     "type": "array", "items": {"type": "object", "properties": {
                         "student_number": {"type": "string"}, "name": {"type": "string"}}}}}}}}}})
async def import_roster(request: Request, cls: OwnClass, principal: StaffUser, session: SessionDep) -> dict[str, Any]:
    """Import a roster (CSV or JSON); each new row's one-time claim code is in the answer only."""
    rows = classes.parse_roster(request.headers.get("content-type", ""), await request.body())
    return {"students": classes.import_roster(session, principal.user, cls, rows)}


@router.post("/classes/{code}/students/{student_number}/password-reset", response_model=schemas.ClaimCode,
             tags=["teachers"], responses={401: E401, 403: E403, 404: E404})
def reset_student_password(student_number: str, cls: OwnClass, principal: StaffUser,
                           session: SessionDep) -> dict[str, Any]:
    """Clear a student's password and hand out a new one-time claim code (audited)."""
    code = classes.reset_student_password(session, principal.user, cls, student_number)
    return {"student_number": student_number.strip(), "claim_code": code}


@router.get("/classes/{code}/attempts", response_model=list[schemas.AttemptSummary], tags=["teachers"],
            responses={401: E401, 403: E403, 404: E404})
def class_attempts(cls: ReadClass, session: SessionDep,
                   student_number: str | None = Query(None, max_length=64)) -> list[dict[str, Any]]:
    """Every attempt of the class (abandoned ones included), newest first; open one with /api/attempts/{id}."""
    from quadlab.service import services
    from quadlab.service.models import Attempt

    query = select(Attempt).where(Attempt.class_id == cls.id).order_by(Attempt.created_at.desc())
    if student_number:
        query = query.where(Attempt.student_number == student_number.strip())
    return [services.attempt_summary(a) for a in session.scalars(query)]


# --- gradebook -------------------------------------------------------------------------------------

@router.get("/classes/{code}/gradebook", response_model=schemas.Gradebook, tags=["teachers"],
            responses={200: {"content": {"text/csv": {}, gradebook.XLSX: {}}}, 401: E401, 403: E403, 404: E404,
                       422: E422})
def get_gradebook(cls: ReadClass, principal: StaffUser, session: SessionDep,
                  sort: gradebook.SortKey = "student_number", order: Literal["asc", "desc"] = "asc",
                  q: str | None = Query(None, max_length=100), status: gradebook.StatusFilter | None = None,
                  page: int = Query(1, ge=1), page_size: int = Query(50, ge=1, le=500),
                  format: Literal["json", "csv", "xlsx"] = "json") -> Any:
    """One row per student: the counted attempt's grade, points per question, s̄, last run, time used."""
    if format == "json":
        return gradebook.page(session, cls, sort, order, q, status, page, page_size)
    body, media, ext = gradebook.export(session, cls, sort, order, q, status, format)
    accounts.audit(session, principal.user, "gradebook.export", cls, cls.code, {"format": format})
    session.commit()
    return Response(content=body, media_type=media,
                    headers={"Content-Disposition": f'attachment; filename="gradebook-{cls.code}.{ext}"'})


# --- audit -----------------------------------------------------------------------------------------

@router.get("/audit", response_model=list[schemas.AuditEventView], tags=["admin"],
            responses={401: E401, 403: E403, 404: E404})
def audit_events(principal: StaffUser, session: SessionDep, class_code: str | None = Query(None, max_length=16),
                 limit: int = Query(100, ge=1, le=500), before_id: int | None = Query(None, ge=1)) -> list[dict[str, Any]]:
    """Admin: every event; a teacher: the events of their own classes."""
    query = select(AuditEvent, SchoolClass.code).outerjoin(SchoolClass, AuditEvent.class_id == SchoolClass.id)
    if class_code:
        cls = class_by_code(session, class_code)
        if principal.role != "admin" and cls.owner_id != principal.user.id:
            raise role_forbidden()
        query = query.where(AuditEvent.class_id == cls.id)
    elif principal.role != "admin":
        query = query.where(SchoolClass.owner_id == principal.user.id)
    if before_id is not None:
        query = query.where(AuditEvent.id < before_id)
    rows = session.execute(query.order_by(AuditEvent.id.desc()).limit(limit)).all()
    return [accounts.audit_view(e, code) for e, code in rows]
