"""The Alembic migration equals the models; a duplicate submission racing the first one is refused."""
from __future__ import annotations

import pytest
from alembic.autogenerate import compare_metadata
from alembic.migration import MigrationContext
from sqlalchemy import inspect

from conftest import example
from quadlab.service import db, services
from quadlab.service.models import Attempt, Base
from student import Student


def _diff(engine) -> list:
    with engine.connect() as conn:
        ctx = MigrationContext.configure(conn, opts={"compare_type": True, "compare_server_default": True})
        return compare_metadata(ctx, Base.metadata)


def test_migration_produces_the_models_schema(database_url):
    engine = db.make_engine(database_url)
    try:
        assert _diff(engine) != [], "an empty database differs from the models (the comparison can fail)"
        db.upgrade(database_url)
        assert _diff(engine) == []
        tables = set(inspect(engine).get_table_names())
        assert {"classes", "attempts", "steps", "step_events", "runs", "attempt_questions", "designs",
                "alembic_version"} <= tables
        from alembic import command

        command.downgrade(db.alembic_config(database_url), "base")
        assert set(inspect(engine).get_table_names()) <= {"alembic_version"}
        db.upgrade(database_url)
        assert _diff(engine) == []
    finally:
        engine.dispose()


def test_racing_second_submission_is_refused(app, client):
    s = Student(client)
    s.ok(1)
    s.design_steps(example("example2_centre_column"))
    q = next(q for q in s.questions() if q["step_number"] == 7)
    answer = 1.0 if q["kind"] == "numeric" else "A"
    sm = app.state.sessionmaker
    with sm() as slow, sm() as fast:
        stale = slow.get(Attempt, s.id)
        assert all(r.submitted_at is None for r in stale.questions)  # loaded before the other commit
        slow.commit()  # end the read transaction; the identity map keeps the stale rows
        first = fast.get(Attempt, s.id)
        services.submit_answer(fast, first, q["id"], answer)
        stale_row = next(r for r in stale.questions if r.question_id == q["id"])
        assert stale_row.submitted_at is None, "the slow session still sees the question as open"
        with pytest.raises(services.ApiError) as err:
            services.submit_answer(slow, stale, q["id"], answer)
        assert err.value.status == 409 and err.value.error["code"] == "E_ALREADY_ANSWERED"
    assert sum(x["submitted"] for x in s.questions()) == 1


def test_database_url_resolution(monkeypatch):
    from quadlab.service.app import resolve_database_url

    monkeypatch.delenv("DATABASE_URL", raising=False)
    assert resolve_database_url() == "sqlite:///data/quadlab.db"
    monkeypatch.setenv("DATABASE_URL", "sqlite:///elsewhere.db")
    assert resolve_database_url() == "sqlite:///elsewhere.db"
    assert resolve_database_url("sqlite:///given.db") == "sqlite:///given.db"
