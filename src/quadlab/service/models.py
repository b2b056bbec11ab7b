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


class SchoolClass(Base):
    """A teacher's class: students join with ``code``; results need the teacher token."""

    __tablename__ = "classes"

    id: Mapped[int] = mapped_column(Integer, primary_key=True)
    code: Mapped[str] = mapped_column(String(16), unique=True, index=True)
    name: Mapped[str] = mapped_column(String(200))
    teacher_name: Mapped[str] = mapped_column(String(200))
    teacher_token_hash: Mapped[str] = mapped_column(String(64))
    settings: Mapped[dict[str, Any]] = mapped_column(JSON, default=dict)
    created_at: Mapped[datetime] = mapped_column(default=utcnow)

    attempts: Mapped[list["Attempt"]] = relationship(back_populates="school_class")


class Attempt(Base):
    """One student's experiment. ``next_step`` is the first step not yet done (1…14)."""

    __tablename__ = "attempts"

    id: Mapped[str] = mapped_column(String(36), primary_key=True)
    token_hash: Mapped[str] = mapped_column(String(64))
    student_name: Mapped[str] = mapped_column(String(200))
    student_number: Mapped[str] = mapped_column(String(64), index=True)
    class_id: Mapped[int | None] = mapped_column(ForeignKey("classes.id"), index=True, nullable=True)
    seed: Mapped[int] = mapped_column(BigInteger)
    status: Mapped[str] = mapped_column(String(16), default="in_progress")
    next_step: Mapped[int] = mapped_column(Integer, default=1)
    return_to: Mapped[dict[str, Any] | None] = mapped_column(JSON, nullable=True)
    graded_run_id: Mapped[int | None] = mapped_column(Integer, nullable=True)
    stability_points: Mapped[float | None] = mapped_column(Float, nullable=True)
    created_at: Mapped[datetime] = mapped_column(default=utcnow)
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
    result: Mapped[dict[str, Any] | None] = mapped_column(JSON, nullable=True)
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
    """A question asked in an attempt; answer, key and points are set once, at submission."""

    __tablename__ = "attempt_questions"
    __table_args__ = (UniqueConstraint("attempt_id", "question_id", name="uq_attempt_questions"),)

    id: Mapped[int] = mapped_column(Integer, primary_key=True)
    attempt_id: Mapped[str] = mapped_column(ForeignKey("attempts.id", ondelete="CASCADE"), index=True)
    position: Mapped[int] = mapped_column(Integer)
    question_id: Mapped[str] = mapped_column(String(64))
    step_number: Mapped[int] = mapped_column(Integer)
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
