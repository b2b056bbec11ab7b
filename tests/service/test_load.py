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


def test_an_idle_connection_outlives_the_clients_keep_alive(tmp_path):
    """A connection idle 6 s (past httpx's 5-s keep-alive and uvicorn's default 5 s) is still served:
    the client, not the server, closes idle connections, so a reuse never races the server's close."""
    import socket
    import time

    from servers import start_server, stop

    proc, url = start_server(f"sqlite:///{tmp_path / 'k.db'}", tmp_path)
    try:
        host, port = url.removeprefix("http://").split(":")
        request = f"GET /api/health HTTP/1.1\r\nHost: {host}\r\n\r\n".encode()

        def answer(sock) -> bytes:
            data = b""
            while not data.endswith(b'{"status":"ok"}'):
                chunk = sock.recv(4096)
                if not chunk:
                    return data  # closed by the server
                data += chunk
            return data

        with socket.create_connection((host, int(port)), timeout=10) as sock:
            sock.sendall(request)
            assert answer(sock).startswith(b"HTTP/1.1 200")
            time.sleep(6.0)
            try:
                sock.sendall(request)
                second = answer(sock)
            except OSError:
                second = b""
            assert second.startswith(b"HTTP/1.1 200"), "the server closed the idle connection"
    finally:
        stop(proc)
