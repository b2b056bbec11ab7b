"""Accounts, server-side sessions, the login throttle and the audit record (issue 6).

Everything that matters lives in the database (users, ``user_sessions`` keyed by the SHA-256 of
the cookie's id, ``login_failures``), so any number of service instances on one database serve the
same users. Each write function here is one transaction unless it says it only adds rows.
"""
from __future__ import annotations

import math
import os
import re
import secrets
from dataclasses import dataclass
from datetime import datetime, timedelta, timezone
from typing import Any

from fastapi import Request, Response
from sqlalchemy import delete, func, select, update
from sqlalchemy.orm import Session

from quadlab.service.errors import ApiError
from quadlab.service.models import AuditEvent, LoginFailure, SchoolClass, User, UserSession, utcnow
from quadlab.service.security import csrf_for, digest, hash_password, verify_password

COOKIE = "quadlab_session"
CSRF_HEADER = "X-CSRF-Token"
ROLES = ("admin", "teacher", "student")
THROTTLE_FAILURES = 10  # the 11th failure within THROTTLE_WINDOW is refused
THROTTLE_WINDOW = timedelta(seconds=60)


@dataclass(frozen=True)
class AuthConfig:
    """Session lifetime and proxy trust (from the environment: ``QUADLAB_SESSION_IDLE_MINUTES``,
    ``QUADLAB_SESSION_MAX_HOURS``, ``QUADLAB_TRUST_PROXY``)."""

    idle: timedelta = timedelta(minutes=480)
    max_age: timedelta = timedelta(hours=168)
    trust_proxy: bool = False

    @classmethod
    def from_env(cls) -> AuthConfig:
        def number(name: str, default: float) -> float:
            raw = os.environ.get(name)
            try:
                value = float(raw) if raw else default
            except ValueError:
                raise ValueError(f"{name} must be a number, got {raw!r}") from None
            if not value > 0:
                raise ValueError(f"{name} must be > 0, got {raw!r}")
            return value

        return cls(idle=timedelta(minutes=number("QUADLAB_SESSION_IDLE_MINUTES", 480)),
                   max_age=timedelta(hours=number("QUADLAB_SESSION_MAX_HOURS", 168)),
                   trust_proxy=os.environ.get("QUADLAB_TRUST_PROXY", "") in ("1", "true", "yes"))


@dataclass
class Principal:
    """The user of a request authenticated by the session cookie."""

    user: User
    row: UserSession
    session_id: str

    @property
    def role(self) -> str:
        return self.user.role


def aware(dt: datetime | None) -> datetime | None:
    """``dt`` with UTC attached (SQLite returns naive UTC datetimes)."""
    if dt is not None and dt.tzinfo is None:
        return dt.replace(tzinfo=timezone.utc)
    return dt


# --- validation of account fields -----------------------------------------------------------------

USERNAME_RE = re.compile(r"^[a-z][a-z0-9_.-]{2,31}$")
STUDENT_NUMBER_RE = re.compile(r"^[A-Za-z]{0,4}[0-9]{4,16}$")
_NAME_MARKS = set(" ·.-'’")


def _shown(value: Any) -> str:
    text = value if isinstance(value, str) else repr(value)
    return text[:20] + ("…" if len(text) > 20 else "")


def check_username(value: Any, field: str = "username") -> str:
    if not isinstance(value, str) or not USERNAME_RE.match(value):
        raise ApiError(422, "E_USERNAME",
                       f"字段 {field} = “{_shown(value)}”：用户名须为 3–32 个字符，小写字母开头，"
                       "只含小写字母、数字、_ . -。",
                       f"field {field} = {_shown(value)!r}: a username is 3–32 characters, starts with a "
                       "lower-case letter and has only a–z, 0–9, _ . -.", field=field)
    return value


def check_password(value: Any, field: str = "password") -> str:
    if not isinstance(value, str) or not 8 <= len(value) <= 128:
        n = len(value) if isinstance(value, str) else 0
        raise ApiError(422, "E_PASSWORD", f"字段 {field}：密码须为 8–128 个字符（给出 {n} 个）。",
                       f"field {field}: a password is 8–128 characters ({n} given).", field=field)
    return value


def check_student_number(value: Any, field: str = "student_number") -> str:
    text = value.strip() if isinstance(value, str) else value
    if not isinstance(text, str) or not STUDENT_NUMBER_RE.match(text):
        raise ApiError(422, "E_STUDENT_NUMBER",
                       f"字段 {field} = “{_shown(value)}”：学号须为 4–16 位数字，前面可有至多 4 个拉丁字母"
                       "（如 2024001、SA21001001）。",
                       f"field {field} = {_shown(value)!r}: a student number is 4–16 digits, optionally after up "
                       "to 4 Latin letters (e.g. 2024001, SA21001001).", field=field)
    return text


def check_name(value: Any, field: str = "name") -> str:
    text = value.strip() if isinstance(value, str) else value
    ok = (isinstance(text, str) and 1 <= len(text) <= 50 and any(c.isalpha() for c in text)
          and all(c.isalpha() or c in _NAME_MARKS for c in text))
    if not ok:
        raise ApiError(422, "E_NAME",
                       f"字段 {field} = “{_shown(value)}”：姓名须为 1–50 个字符，由任意文字的字母组成，"
                       "可含空格和 · . - '。",
                       f"field {field} = {_shown(value)!r}: a name is 1–50 characters of letters (any script), "
                       "spaces and · . - ' allowed.", field=field)
    return text


def student_username(student_number: str, class_code: str) -> str:
    return f"{student_number}@{class_code.upper()}"


def normalise_username(username: str) -> str:
    """Teachers' names as typed (lower case); a student's ``number@CODE`` with the code upper-cased."""
    username = username.strip()
    if "@" in username:
        number, _, code = username.partition("@")
        return f"{number}@{code.upper()}"
    return username.lower()


# --- users ----------------------------------------------------------------------------------------

def add_user(db: Session, username: str, role: str, display_name: str, password: str | None) -> User:
    """Create a teacher or admin (adds the row; the caller commits). 409 if the name is taken."""
    if role not in ("admin", "teacher"):
        raise ApiError(422, "E_FIELD", f"角色须为 admin 或 teacher（给出 {role!r}）。",
                       f"the role must be admin or teacher ({role!r} given).", field="role")
    check_username(username)
    display_name = check_name(display_name, "display_name") if display_name else username
    if password is not None:
        check_password(password)
    if db.scalar(select(User.id).where(User.username == username)) is not None:
        raise ApiError(409, "E_EXISTS", f"用户名“{username}”已被使用。", f"the username {username!r} is taken.",
                       field="username")
    user = User(username=username, role=role, display_name=display_name,
                password_hash=hash_password(password) if password is not None else None, disabled=False)
    db.add(user)
    db.flush()
    return user


def user_view(user: User) -> dict[str, Any]:
    cls = user.school_class
    return {"id": user.id, "username": user.username, "role": user.role, "display_name": user.display_name,
            "student_number": user.student_number, "class_code": cls.code if cls else None,
            "disabled": user.disabled, "created_at": iso(user.created_at)}


def iso(dt: datetime | None) -> str | None:
    return aware(dt).isoformat() if dt is not None else None


# --- sessions -------------------------------------------------------------------------------------

def start_session(db: Session, user: User, config: AuthConfig) -> str:
    """A new session of ``user`` (committed); returns its secret id, for the cookie only."""
    session_id = secrets.token_urlsafe(32)
    now = utcnow()
    db.add(UserSession(id_hash=digest(session_id), user_id=user.id, created_at=now, last_seen_at=now,
                       expires_at=now + config.idle))
    db.commit()
    return session_id


def resolve_session(db: Session, session_id: str | None, config: AuthConfig) -> Principal | None:
    """The live session of the cookie, its idle deadline pushed on (sliding, capped by ``max_age``)."""
    if not session_id or len(session_id) > 200:
        return None
    row = db.get(UserSession, digest(session_id))
    if row is None or row.revoked_at is not None:
        return None
    now = utcnow()
    created = aware(row.created_at)
    if aware(row.expires_at) <= now or created + config.max_age <= now:
        return None
    user = row.user
    if user.disabled or user.password_hash is None:
        return None
    deadline = min(now + config.idle, created + config.max_age)
    if deadline - aware(row.expires_at) > timedelta(seconds=60):  # at most one write a minute per session
        row.expires_at = deadline
        row.last_seen_at = now
        db.commit()
    return Principal(user=user, row=row, session_id=session_id)


def revoke_sessions(db: Session, user_id: int) -> None:
    """Revoke every session of a user (adds the update; the caller commits)."""
    db.execute(update(UserSession).where(UserSession.user_id == user_id, UserSession.revoked_at.is_(None))
               .values(revoked_at=utcnow()))


def logout(db: Session, principal: Principal) -> None:
    principal.row.revoked_at = utcnow()
    db.commit()


def session_view(principal: Principal) -> dict[str, Any]:
    user = principal.user
    cls = user.school_class
    return {"user": user_view(user), "csrf_token": csrf_for(principal.session_id),
            "expires_at": iso(principal.row.expires_at), "class": class_brief(cls) if cls else None}


def class_brief(cls: SchoolClass) -> dict[str, Any]:
    """What a student of the class may know of it (policies, no join code)."""
    return {"code": cls.code, "name": cls.name, "release_policy": cls.release_policy,
            "opens_at": iso(cls.opens_at), "closes_at": iso(cls.closes_at), "max_attempts": cls.max_attempts,
            "counting": cls.counting, "released": class_released(cls)}


def class_released(cls: SchoolClass, now: datetime | None = None) -> bool:
    """The teacher released the class, or its deadline passed."""
    now = now or utcnow()
    return cls.released_at is not None or (cls.closes_at is not None and aware(cls.closes_at) <= now)


def is_https(request: Request, config: AuthConfig) -> bool:
    if request.url.scheme == "https":
        return True
    return config.trust_proxy and request.headers.get("x-forwarded-proto", "").split(",")[0].strip() == "https"


def client_address(request: Request, config: AuthConfig) -> str:
    """The client's address: the socket peer, or the last ``X-Forwarded-For`` hop behind a trusted proxy."""
    if config.trust_proxy:
        forwarded = [p.strip() for p in request.headers.get("x-forwarded-for", "").split(",") if p.strip()]
        if forwarded:
            return forwarded[-1][:64]
    return (request.client.host if request.client else "unknown")[:64]


def set_cookie(response: Response, session_id: str, request: Request, config: AuthConfig) -> None:
    response.set_cookie(COOKIE, session_id, max_age=int(config.max_age.total_seconds()), path="/",
                        httponly=True, samesite="lax", secure=is_https(request, config))


def clear_cookie(response: Response, request: Request, config: AuthConfig) -> None:
    response.delete_cookie(COOKIE, path="/", httponly=True, samesite="lax", secure=is_https(request, config))


# --- login and its throttle -----------------------------------------------------------------------

def check_throttle(db: Session, username: str, address: str) -> None:
    """429 ``E_THROTTLED`` with ``Retry-After`` when the name or the address has 10 recent failures."""
    now = utcnow()
    since = now - THROTTLE_WINDOW
    for column, value in ((LoginFailure.username, username), (LoginFailure.address, address)):
        count, oldest = db.execute(select(func.count(), func.min(LoginFailure.at))
                                   .where(column == value, LoginFailure.at > since)).one()
        if count >= THROTTLE_FAILURES:
            wait = max(1, math.ceil((aware(oldest) + THROTTLE_WINDOW - now).total_seconds()))
            raise ApiError(429, "E_THROTTLED", f"登录失败次数过多，请 {wait} 秒后再试。",
                           f"too many failed logins; try again in {wait} s.", field="username",
                           retry_after=wait)


def record_failure(db: Session, username: str, address: str) -> None:
    """Record a failed login (committed), and forget failures older than the window."""
    now = utcnow()
    db.add(LoginFailure(username=username[:120], address=address, at=now))
    db.execute(delete(LoginFailure).where(LoginFailure.at < now - 10 * THROTTLE_WINDOW))
    db.commit()


def login(db: Session, username: Any, password: Any, address: str, config: AuthConfig) -> Principal:
    """Check the pair (throttled); a new session. 401 ``E_LOGIN`` for a wrong pair, unknown or disabled user."""
    name = normalise_username(username) if isinstance(username, str) else ""
    check_throttle(db, name, address)
    user = db.scalar(select(User).where(User.username == name)) if name else None
    ok = verify_password(user.password_hash if user else None, password if isinstance(password, str) else "")
    if not ok or user is None or user.disabled:
        record_failure(db, name, address)
        raise ApiError(401, "E_LOGIN", "用户名或密码不正确。", "wrong username or password.", field="username")
    session_id = start_session(db, user, config)
    return resolve_session(db, session_id, config)


# --- audit ----------------------------------------------------------------------------------------

def audit(db: Session, actor: User | None, action: str, cls: SchoolClass | None = None, target: str = "",
          details: dict[str, Any] | None = None) -> None:
    """Add an audit event of ``actor`` (the caller's transaction commits it)."""
    db.add(AuditEvent(actor_id=actor.id if actor else None, actor=actor.username if actor else "cli",
                      role=actor.role if actor else "cli", action=action, class_id=cls.id if cls else None,
                      target=target[:200], details=details or {}))


def audit_view(e: AuditEvent, class_code: str | None) -> dict[str, Any]:
    return {"id": e.id, "at": iso(e.at), "actor": e.actor, "role": e.role, "action": e.action,
            "class_code": class_code, "target": e.target, "details": e.details}
