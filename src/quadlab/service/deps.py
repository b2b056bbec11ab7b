"""Dependency aliases and the one ownership check of the API."""
from __future__ import annotations

from collections.abc import Iterator
from typing import Annotated

from fastapi import Depends, Header, Request
from sqlalchemy.orm import Session

from quadlab.service import services
from quadlab.service.models import Attempt


def get_session(request: Request) -> Iterator[Session]:
    """One session per request; a write commits once (services), anything unfinished is rolled back."""
    session = request.app.state.sessionmaker()
    try:
        yield session
    finally:
        session.rollback()
        session.close()


SessionDep = Annotated[Session, Depends(get_session)]


def owned_attempt(attempt_id: str, session: SessionDep,
                  x_attempt_token: Annotated[str | None, Header(description="the attempt token")] = None) -> Attempt:
    """The attempt of the path, if the request carries its token (404 unknown, 403 wrong token)."""
    return services.owned_attempt(session, attempt_id, x_attempt_token)


OwnedAttempt = Annotated[Attempt, Depends(owned_attempt)]
TeacherToken = Annotated[str | None, Header(alias="X-Teacher-Token", description="the class's teacher token")]
