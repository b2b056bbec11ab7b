"""``quadlab serve``: migrate the database, then run the app under uvicorn's process supervisor.

Process model (issue 7): the supervisor (this process) binds the port and keeps ``workers`` web
processes; each answers HTTP on an event loop and hands simulations to its own pool of
simulation processes (``service/pool.py``). Every child dies with its parent (``PR_SET_PDEATHSIG``):
after ``kill -9`` of the supervisor no worker keeps the port. A web worker that stops answering
the supervisor's health ping for ``QUADLAB_WORKER_HEALTHCHECK_S`` seconds is killed and replaced
(the other workers go on serving); a simulation over ``QUADLAB_SIM_TIMEOUT_S`` is stopped and its
simulation process replaced, without touching the web process.
"""
from __future__ import annotations

import os
from pathlib import Path

from quadlab.engine.compiled import warm_up
from quadlab.service import db
from quadlab.service.app import create_app, resolve_database_url
from quadlab.service.procs import die_with_parent

_ENV_URL, _ENV_STATIC = "QUADLAB_SERVE_DATABASE_URL", "QUADLAB_SERVE_STATIC_DIR"
ENV_WEB_WORKERS = "QUADLAB_WEB_WORKERS"
# An idle connection stays open this long. Longer than a client keeps one idle (httpx 5 s, browsers,
# proxies' upstream pools): the client closes first. With uvicorn's 5 s a client reusing a connection
# idle ~5 s (a student's think time) raced the server's close: ReadError (issue 7's load test).
ENV_KEEP_ALIVE, KEEP_ALIVE_S = "QUADLAB_KEEP_ALIVE_S", 75


def serve(host: str = "127.0.0.1", port: int = 8000, database_url: str | None = None,
          static_dir: Path | None = None, workers: int = 1) -> None:
    """Run ``alembic upgrade head`` on the database (default ``sqlite:///data/quadlab.db`` relative to the
    current directory, ``DATABASE_URL`` overrides), then serve the API and the front end with
    ``workers`` web processes (each builds the app from :func:`app_from_environment`)."""
    import uvicorn
    from uvicorn.supervisors import Multiprocess

    url = resolve_database_url(database_url)
    db.upgrade(url)  # once, before any worker starts
    warm_up()  # compile or load the compiled engine's kernels once (fills their disk cache for the workers)
    os.environ[_ENV_URL] = url
    os.environ[ENV_WEB_WORKERS] = str(workers)
    if static_dir is not None:
        os.environ[_ENV_STATIC] = str(static_dir)
    config = uvicorn.Config(
        "quadlab.service.server:app_from_environment", factory=True, host=host, port=port, workers=workers,
        log_level=os.environ.get("QUADLAB_LOG_LEVEL", "info"),
        proxy_headers=True, forwarded_allow_ips=os.environ.get("QUADLAB_FORWARDED_ALLOW_IPS", "127.0.0.1,::1"),
        timeout_worker_healthcheck=int(os.environ.get("QUADLAB_WORKER_HEALTHCHECK_S", "10")),
        timeout_keep_alive=int(os.environ.get(ENV_KEEP_ALIVE, str(KEEP_ALIVE_S))))
    sock = config.bind_socket()
    Multiprocess(config, sockets=[sock]).run()  # the supervisor even for one worker: it replaces a hung one


def app_from_environment():
    """The app of one worker process of :func:`serve` (database already migrated)."""
    from quadlab.service import simulation

    die_with_parent()
    static = os.environ.get(_ENV_STATIC)
    warm_up()  # the web process computes answer keys with the engine too
    app = create_app(os.environ[_ENV_URL], static_dir=Path(static) if static else None, migrate=False)
    simulation.pool_of(app.state.ops)  # start the simulation processes now, not at the first request
    return app
