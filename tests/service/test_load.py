"""What issue 7's load test found: requests must not hold a pooled connection while they wait (both databases)."""
from __future__ import annotations

from quadlab.service import db, services
from student import Student
from walk import to_walk


def test_pool_capacity_is_size_plus_overflow(database_url):
    engine = db.make_engine(database_url, pool_size=3, max_overflow=4)
    try:
        assert db.pool_capacity(engine) == 7
    finally:
        engine.dispose()
    assert db.pool_capacity(db.make_engine("sqlite://")) is None  # one in-memory connection, no queue pool


def test_a_run_holds_no_connection_while_it_simulates(app, client):
    """The recorded run's simulation (queued and computed in the pool, seconds under load) runs with
    the request's read transaction ended: its connection is back in the pool meanwhile."""
    import quadlab
    from quadlab.service.models import Attempt

    s = Student(client)
    to_walk(s)
    session = app.state.sessionmaker()
    try:
        attempt = session.get(Attempt, s.id)
        _ = attempt.steps, attempt.runs, attempt.questions  # loaded as the request's dependencies load them
        pool = app.state.engine.pool
        seen = []

        def simulate(doc):
            seen.append(pool.checkedout())
            return quadlab.simulate(doc)

        run, result = services.run_attempt(session, attempt, 10, simulate=simulate)
        assert seen == [0], "the session gave its connection back before simulating"
        assert result["status"] == "completed" and run.id is not None
        assert session.get(Attempt, s.id).graded_run_id == run.id
    finally:
        session.close()
