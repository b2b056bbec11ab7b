"""SQLAlchemy 2 models of the service (database rows, kept apart from the API schemas)."""
from __future__ import annotations

from datetime import datetime, timezone
from typing import Any

from sqlalchemy import JSON, BigInteger, Boolean, DateTime, Float, ForeignKey, Index, Integer, String, UniqueConstraint
from sqlalchemy.orm import DeclarativeBase, Mapped, mapped_column, relationship


def utcnow() -> datetime:
    return datetime.now(timezone.utc)


class Base(DeclarativeBase):
    type_annotation_map = {dict[str, Any]: JSON, datetime: DateTime(timezone=True)}


class User(Base):
    """An account: ``admin``, ``teacher`` or ``student`` (a student belongs to one class).

    A student's ``username`` is ``<student_number>@<CLASS_CODE>``. A roster row not yet claimed has
    no ``password_hash`` and a ``claim_code_hash`` (SHA-256 of the one-time code).
    """

    __tablename__ = "users"
    __table_args__ = (UniqueConstraint("class_id", "student_number", name="uq_users_class_student_number"),)

    id: Mapped[int] = mapped_column(Integer, primary_key=True)
    username: Mapped[str] = mapped_column(String(120), unique=True, index=True)
    role: Mapped[str] = mapped_column(String(16))
    display_name: Mapped[str] = mapped_column(String(200))
    password_hash: Mapped[str | None] = mapped_column(String(200), nullable=True)
    disabled: Mapped[bool] = mapped_column(Boolean, default=False)
    class_id: Mapped[int | None] = mapped_column(
        ForeignKey("classes.id", use_alter=True, name="fk_users_class_id"), index=True, nullable=True)
    student_number: Mapped[str | None] = mapped_column(String(64), nullable=True)
    claim_code_hash: Mapped[str | None] = mapped_column(String(64), nullable=True)
    created_at: Mapped[datetime] = mapped_column(default=utcnow)

    school_class: Mapped["SchoolClass | None"] = relationship(foreign_keys=[class_id])


class UserSession(Base):
    """A server-side login session; only the SHA-256 of the cookie's id is stored."""

    __tablename__ = "user_sessions"

    id_hash: Mapped[str] = mapped_column(String(64), primary_key=True)
    user_id: Mapped[int] = mapped_column(ForeignKey("users.id", ondelete="CASCADE"), index=True)
    created_at: Mapped[datetime] = mapped_column(default=utcnow)
    last_seen_at: Mapped[datetime] = mapped_column(default=utcnow)
    expires_at: Mapped[datetime] = mapped_column()
    revoked_at: Mapped[datetime | None] = mapped_column(nullable=True)

    user: Mapped[User] = relationship()


class LoginFailure(Base):
    """A failed login (or claim), by the name tried and the client address: the throttle's record."""

    __tablename__ = "login_failures"
    __table_args__ = (Index("ix_login_failures_username_at", "username", "at"),
                      Index("ix_login_failures_address_at", "address", "at"))

    id: Mapped[int] = mapped_column(Integer, primary_key=True)
    username: Mapped[str] = mapped_column(String(120))
    address: Mapped[str] = mapped_column(String(64))
    at: Mapped[datetime] = mapped_column(default=utcnow)


class AuditEvent(Base):
    """A teacher's or admin's action (settings changed, release, password reset, export, …)."""

    __tablename__ = "audit_events"

    id: Mapped[int] = mapped_column(Integer, primary_key=True)
    at: Mapped[datetime] = mapped_column(default=utcnow)
    actor_id: Mapped[int | None] = mapped_column(ForeignKey("users.id"), nullable=True)
    actor: Mapped[str] = mapped_column(String(120))
    role: Mapped[str] = mapped_column(String(16))
    action: Mapped[str] = mapped_column(String(40))
    class_id: Mapped[int | None] = mapped_column(ForeignKey("classes.id"), index=True, nullable=True)
    target: Mapped[str] = mapped_column(String(200), default="")
    details: Mapped[dict[str, Any]] = mapped_column(JSON, default=dict)


class SchoolClass(Base):
    """A teacher's class: students enrol with ``join_code``; its policies decide release and attempts."""

    __tablename__ = "classes"

    id: Mapped[int] = mapped_column(Integer, primary_key=True)
    code: Mapped[str] = mapped_column(String(16), unique=True, index=True)
    name: Mapped[str] = mapped_column(String(200))
    owner_id: Mapped[int] = mapped_column(ForeignKey("users.id"), index=True)
    join_code: Mapped[str] = mapped_column(String(16), unique=True, index=True)
    enrolment_open: Mapped[bool] = mapped_column(Boolean, default=True)
    settings: Mapped[dict[str, Any]] = mapped_column(JSON, default=dict)
    release_policy: Mapped[str] = mapped_column(String(24), default="after_release")
    released_at: Mapped[datetime | None] = mapped_column(nullable=True)
    opens_at: Mapped[datetime | None] = mapped_column(nullable=True)
    closes_at: Mapped[datetime | None] = mapped_column(nullable=True)
    max_attempts: Mapped[int | None] = mapped_column(Integer, nullable=True)
    counting: Mapped[str] = mapped_column(String(16), default="best")
    created_at: Mapped[datetime] = mapped_column(default=utcnow)

    owner: Mapped[User] = relationship(foreign_keys=[owner_id])
    attempts: Mapped[list["Attempt"]] = relationship(back_populates="school_class")


class Attempt(Base):
    """One student's experiment. ``next_step`` is the first step not yet done (1…14)."""

    __tablename__ = "attempts"

    id: Mapped[str] = mapped_column(String(36), primary_key=True)
    token_hash: Mapped[str | None] = mapped_column(String(64), nullable=True)  # guests only
    user_id: Mapped[int | None] = mapped_column(ForeignKey("users.id"), index=True, nullable=True)
    student_name: Mapped[str] = mapped_column(String(200))
    student_number: Mapped[str] = mapped_column(String(64), index=True)
    class_id: Mapped[int | None] = mapped_column(ForeignKey("classes.id"), index=True, nullable=True)
    seed: Mapped[int] = mapped_column(BigInteger)
    status: Mapped[str] = mapped_column(String(16), default="in_progress")
    next_step: Mapped[int] = mapped_column(Integer, default=1)
    return_to: Mapped[dict[str, Any] | None] = mapped_column(JSON, nullable=True)
    graded_run_id: Mapped[int | None] = mapped_column(Integer, nullable=True)
    stability_points: Mapped[float | None] = mapped_column(Float, nullable=True)
    s_bar: Mapped[float | None] = mapped_column(Float, nullable=True)  # of the graded run
    quiz_points: Mapped[int] = mapped_column(Integer, default=0)  # kept with each submission (gradebook)
    last_run_id: Mapped[int | None] = mapped_column(Integer, nullable=True)
    created_at: Mapped[datetime] = mapped_column(default=utcnow)
    last_activity_at: Mapped[datetime] = mapped_column(default=utcnow)
    finished_at: Mapped[datetime | None] = mapped_column(nullable=True)

    school_class: Mapped[SchoolClass | None] = relationship(back_populates="attempts")
    steps: Mapped[list["Step"]] = relationship(back_populates="attempt", order_by="Step.number")
    runs: Mapped[list["Run"]] = relationship(back_populates="attempt", order_by="Run.id")
    questions: Mapped[list["AttemptQuestion"]] = relationship(back_populates="attempt",
                                                              order_by="AttemptQuestion.position")


class Step(Base):
    """The latest state of one step of an attempt, with how often it was saved."""

    __tablename__ = "steps"
    __table_args__ = (UniqueConstraint("attempt_id", "number", name="uq_steps_attempt_number"),)

    id: Mapped[int] = mapped_column(Integer, primary_key=True)
    attempt_id: Mapped[str] = mapped_column(ForeignKey("attempts.id", ondelete="CASCADE"), index=True)
    number: Mapped[int] = mapped_column(Integer)
    name: Mapped[str] = mapped_column(String(32))
    inputs: Mapped[dict[str, Any]] = mapped_column(JSON, default=dict)
    result: Mapped[dict[str, Any] | None] = mapped_column(JSON, nullable=True)  # the server's record
    client_result: Mapped[dict[str, Any] | None] = mapped_column(JSON, nullable=True)  # the client's, apart
    repeat_count: Mapped[int] = mapped_column(Integer, default=0)
    opened_at: Mapped[datetime | None] = mapped_column(nullable=True)
    started_at: Mapped[datetime | None] = mapped_column(nullable=True)
    ended_at: Mapped[datetime | None] = mapped_column(nullable=True)

    attempt: Mapped[Attempt] = relationship(back_populates="steps")


class StepEvent(Base):
    """Every save of a step (the ilab-x record: inputs, result, start and end time)."""

    __tablename__ = "step_events"

    id: Mapped[int] = mapped_column(Integer, primary_key=True)
    attempt_id: Mapped[str] = mapped_column(ForeignKey("attempts.id", ondelete="CASCADE"), index=True)
    number: Mapped[int] = mapped_column(Integer)
    repeat: Mapped[int] = mapped_column(Integer)
    inputs: Mapped[dict[str, Any]] = mapped_column(JSON, default=dict)
    result: Mapped[dict[str, Any] | None] = mapped_column(JSON, nullable=True)
    client_result: Mapped[dict[str, Any] | None] = mapped_column(JSON, nullable=True)
    started_at: Mapped[datetime] = mapped_column()
    ended_at: Mapped[datetime] = mapped_column()


class Run(Base):
    """One simulation run of an attempt's design."""

    __tablename__ = "runs"

    id: Mapped[int] = mapped_column(Integer, primary_key=True)
    attempt_id: Mapped[str] = mapped_column(ForeignKey("attempts.id", ondelete="CASCADE"), index=True)
    design: Mapped[dict[str, Any]] = mapped_column(JSON)
    status: Mapped[str] = mapped_column(String(16))
    dt_s: Mapped[float] = mapped_column(Float)
    s_bar: Mapped[float | None] = mapped_column(Float, nullable=True)
    stability_points: Mapped[float] = mapped_column(Float)
    stability_points_rounded: Mapped[float] = mapped_column(Float)
    counts_for_grade: Mapped[bool] = mapped_column(Boolean)
    first_exit: Mapped[dict[str, Any] | None] = mapped_column(JSON, nullable=True)
    unreachable: Mapped[dict[str, Any] | None] = mapped_column(JSON, nullable=True)
    created_at: Mapped[datetime] = mapped_column(default=utcnow)

    attempt: Mapped[Attempt] = relationship(back_populates="runs")


class AttemptQuestion(Base):
    """A question of an attempt: its hidden key is set when it is issued (from the design of that
    moment, ``issued_design``); answer and points are set once, at submission."""

    __tablename__ = "attempt_questions"
    __table_args__ = (UniqueConstraint("attempt_id", "question_id", name="uq_attempt_questions"),)

    id: Mapped[int] = mapped_column(Integer, primary_key=True)
    attempt_id: Mapped[str] = mapped_column(ForeignKey("attempts.id", ondelete="CASCADE"), index=True)
    position: Mapped[int] = mapped_column(Integer)
    question_id: Mapped[str] = mapped_column(String(64))
    step_number: Mapped[int] = mapped_column(Integer)
    issued_at: Mapped[datetime | None] = mapped_column(nullable=True)
    issued_design: Mapped[dict[str, Any] | None] = mapped_column(JSON, nullable=True)
    answer: Mapped[dict[str, Any] | None] = mapped_column(JSON, nullable=True)
    key: Mapped[dict[str, Any] | None] = mapped_column(JSON, nullable=True)
    points: Mapped[int | None] = mapped_column(Integer, nullable=True)
    correct: Mapped[bool | None] = mapped_column(Boolean, nullable=True)
    submitted_at: Mapped[datetime | None] = mapped_column(nullable=True)

    attempt: Mapped[Attempt] = relationship(back_populates="questions")


class Design(Base):
    """A shared input document under a short code."""

    __tablename__ = "designs"

    code: Mapped[str] = mapped_column(String(16), primary_key=True)
    document: Mapped[dict[str, Any]] = mapped_column(JSON)
    created_at: Mapped[datetime] = mapped_column(default=utcnow)


class IlabAccount(Base):
    """An ilab-x user (``un``) and the platform's access token of their last login.

    The token is stored because the outbox worker (any process, any instance) uploads with it;
    ``login_token`` is the token the login gave (the one refreshed, at most twice). The project's
    SECRET is never stored (environment only).
    """

    __tablename__ = "ilab_accounts"

    un: Mapped[str] = mapped_column(String(120), primary_key=True)
    display_name: Mapped[str] = mapped_column(String(200))
    login_token: Mapped[str] = mapped_column(String(1024))
    access_token: Mapped[str] = mapped_column(String(1024))
    expires_at: Mapped[datetime | None] = mapped_column(nullable=True)
    refreshes: Mapped[int] = mapped_column(Integer, default=0)
    logged_in_at: Mapped[datetime] = mapped_column(default=utcnow)


class IlabOutbox(Base):
    """A finished attempt's result waiting to be uploaded to ilab-x (written in the finish's transaction).

    ``state``: ``pending`` (data not yet accepted) → ``data_sent`` (``code: 0`` for the data, the
    report still to send) → ``done``. ``record`` holds the times in ms since the epoch and durations
    in seconds; the unit the platform wants is applied at upload. A worker holds a row while
    ``lease_until`` is in the future.
    """

    __tablename__ = "ilab_outbox"
    __table_args__ = (Index("ix_ilab_outbox_state_next_try_at", "state", "next_try_at"),)

    id: Mapped[int] = mapped_column(Integer, primary_key=True)
    attempt_id: Mapped[str] = mapped_column(ForeignKey("attempts.id", ondelete="CASCADE"), unique=True)
    origin_id: Mapped[str] = mapped_column(String(36), unique=True)
    un: Mapped[str] = mapped_column(String(120), index=True)
    record: Mapped[dict[str, Any]] = mapped_column(JSON)
    state: Mapped[str] = mapped_column(String(16), default="pending")
    tries: Mapped[int] = mapped_column(Integer, default=0)
    next_try_at: Mapped[datetime] = mapped_column(default=utcnow)
    last_error: Mapped[str | None] = mapped_column(String(500), nullable=True)
    lease_owner: Mapped[str | None] = mapped_column(String(64), nullable=True)
    lease_until: Mapped[datetime | None] = mapped_column(nullable=True)
    created_at: Mapped[datetime] = mapped_column(default=utcnow)
    data_sent_at: Mapped[datetime | None] = mapped_column(nullable=True)
    report_sent_at: Mapped[datetime | None] = mapped_column(nullable=True)
