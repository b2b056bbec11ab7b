"""Dependency aliases, the session look-up with its CSRF check, and the one ownership check of the API."""
from __future__ import annotations

import asyncio
import hmac
import uuid
import weakref
from collections.abc import AsyncIterator
from dataclasses import dataclass
from typing import Annotated

from fastapi import Depends, Header, Request
from sqlalchemy.orm import Session

from quadlab.service import accounts, db
from quadlab.service.accounts import AuthConfig, Principal
from quadlab.service.errors import ApiError, forbidden, not_found
from quadlab.service.models import Attempt, SchoolClass
from quadlab.service.security import csrf_for, token_matches

WRITES = frozenset({"POST", "PUT", "PATCH", "DELETE"})


_GATES: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()


def _gate(request: Request) -> asyncio.Semaphore | None:
    """The event loop's semaphore of the app's sessions, as many as its pool has connections."""
    capacity = db.pool_capacity(request.app.state.engine)
    if capacity is None:
        return None
    gates = _GATES.setdefault(asyncio.get_running_loop(), {})
    key = id(request.app.state.engine)
    if key not in gates:
        gates[key] = asyncio.Semaphore(capacity)
    return gates[key]


async def get_session(request: Request) -> AsyncIterator[Session]:
    """One session per request; a write commits once (services), anything unfinished is rolled back.

    At most as many requests hold a session as the pool has connections; the others wait here, on
    the event loop, holding neither a thread nor a connection. Without this gate a burst deadlocks
    (issue 7's load test: 97 × 500 ``QueuePool limit … timed out``): a request keeps its connection
    from the handler until its session is closed, and in between awaits a thread of the request
    thread pool (response validation, the dependency's exit) while every thread waits in the pool
    for a connection. The session is closed on the event loop (returning a connection: no I/O wait).
    """
    gate = _gate(request)
    if gate is not None:
        await gate.acquire()
    session = request.app.state.sessionmaker()
    try:
        yield session
    finally:
        try:
            session.rollback()
            session.close()
        finally:
            if gate is not None:
                gate.release()


SessionDep = Annotated[Session, Depends(get_session)]


def auth_config(request: Request) -> AuthConfig:
    return request.app.state.auth


AuthConfigDep = Annotated[AuthConfig, Depends(auth_config)]


def auth_required() -> ApiError:
    return ApiError(401, "E_AUTH", "请先登录。", "log in first.", field="session")


def role_forbidden() -> ApiError:
    return ApiError(403, "E_FORBIDDEN", "当前账号无权进行此操作。", "this account may not do that.", field="session")


def principal_of(request: Request, db: Session) -> Principal | None:
    """The user of the session cookie (None without a live one). A write authorised by the cookie
    must carry ``X-CSRF-Token`` equal to the session's token, else 403 ``E_CSRF``."""
    principal = accounts.resolve_session(db, request.cookies.get(accounts.COOKIE), request.app.state.auth)
    if principal is not None and request.method in WRITES:
        sent = request.headers.get(accounts.CSRF_HEADER, "")
        if not hmac.compare_digest(sent.encode(), csrf_for(principal.session_id).encode()):
            raise ApiError(403, "E_CSRF", f"缺少或错误的 CSRF 令牌（请求头 {accounts.CSRF_HEADER}）。",
                           f"missing or wrong CSRF token (header {accounts.CSRF_HEADER}).",
                           field=accounts.CSRF_HEADER)
    return principal


def optional_principal(request: Request, session: SessionDep) -> Principal | None:
    return principal_of(request, session)


def current_principal(request: Request, session: SessionDep) -> Principal:
    principal = principal_of(request, session)
    if principal is None:
        raise auth_required()
    return principal


def admin_principal(principal: Annotated[Principal, Depends(current_principal)]) -> Principal:
    if principal.role != "admin":
        raise role_forbidden()
    return principal


def staff_principal(principal: Annotated[Principal, Depends(current_principal)]) -> Principal:
    if principal.role not in ("teacher", "admin"):
        raise role_forbidden()
    return principal


def student_principal(principal: Annotated[Principal, Depends(current_principal)]) -> Principal:
    if principal.role != "student":
        raise role_forbidden()
    return principal


MaybeUser = Annotated[Principal | None, Depends(optional_principal)]
CurrentUser = Annotated[Principal, Depends(current_principal)]
AdminUser = Annotated[Principal, Depends(admin_principal)]
StaffUser = Annotated[Principal, Depends(staff_principal)]
StudentUser = Annotated[Principal, Depends(student_principal)]


# --- classes ---------------------------------------------------------------------------------------

def class_by_code(db: Session, code: str) -> SchoolClass:
    from sqlalchemy import select

    cls = db.scalar(select(SchoolClass).where(SchoolClass.code == code.strip().upper()))
    if cls is None:
        raise not_found("班级代码", "class code", code, field="class_code")
    return cls


def class_for_reading(code: str, session: SessionDep, principal: StaffUser) -> SchoolClass:
    """The class of the path for its teacher or an admin (404 unknown, 403 another teacher's)."""
    cls = class_by_code(session, code)
    if principal.role != "admin" and cls.owner_id != principal.user.id:
        raise role_forbidden()
    return cls


def class_for_writing(code: str, session: SessionDep, principal: StaffUser) -> SchoolClass:
    """The class of the path for its own teacher only (admins read, never write)."""
    cls = class_by_code(session, code)
    if cls.owner_id != principal.user.id:
        raise role_forbidden()
    return cls


ReadClass = Annotated[SchoolClass, Depends(class_for_reading)]
OwnClass = Annotated[SchoolClass, Depends(class_for_writing)]


# --- attempts --------------------------------------------------------------------------------------

@dataclass
class AttemptAccess:
    """An attempt and who reaches it: ``owner`` (its student or its guest token), ``teacher``, ``admin``."""

    attempt: Attempt
    who: str
    principal: Principal | None


def attempt_access(request: Request, attempt_id: str, db: Session, token: str | None) -> AttemptAccess:
    """404 for an unknown attempt; the guest token if one is sent; else the session (401 without)."""
    try:
        uuid.UUID(attempt_id)
    except ValueError:
        raise not_found("实验记录", "attempt", attempt_id, field="attempt_id") from None
    attempt = db.get(Attempt, attempt_id)
    if attempt is None:
        raise not_found("实验记录", "attempt", attempt_id, field="attempt_id")
    if token is not None:
        if attempt.token_hash is None or not token_matches(token, attempt.token_hash):
            raise forbidden("实验令牌", "attempt token", "X-Attempt-Token")
        return AttemptAccess(attempt, "owner", None)
    principal = principal_of(request, db)
    if principal is None:
        if attempt.user_id is None:
            raise forbidden("实验令牌", "attempt token", "X-Attempt-Token")
        raise auth_required()
    user = principal.user
    if attempt.user_id is not None and attempt.user_id == user.id:
        return AttemptAccess(attempt, "owner", principal)
    if user.role == "admin":
        return AttemptAccess(attempt, "admin", principal)
    if user.role == "teacher" and attempt.school_class is not None and attempt.school_class.owner_id == user.id:
        return AttemptAccess(attempt, "teacher", principal)
    raise role_forbidden()


AttemptTokenHeader = Annotated[str | None, Header(description="a guest attempt's token (X-Attempt-Token)")]


def readable_attempt(request: Request, attempt_id: str, session: SessionDep,
                     x_attempt_token: AttemptTokenHeader = None) -> AttemptAccess:
    return attempt_access(request, attempt_id, session, x_attempt_token)


def owned_attempt(access: Annotated[AttemptAccess, Depends(readable_attempt)]) -> Attempt:
    """The attempt, for its own student or guest only (teachers and admins read, never write)."""
    if access.who != "owner":
        raise role_forbidden()
    return access.attempt


ReadAttempt = Annotated[AttemptAccess, Depends(readable_attempt)]
OwnedAttempt = Annotated[Attempt, Depends(owned_attempt)]
