"""``quadlab serve``: migrate the database, then run the app with uvicorn."""
from __future__ import annotations

import os
from pathlib import Path

from quadlab.engine.compiled import warm_up
from quadlab.service import db
from quadlab.service.app import create_app, resolve_database_url

_ENV_URL, _ENV_STATIC = "QUADLAB_SERVE_DATABASE_URL", "QUADLAB_SERVE_STATIC_DIR"


def serve(host: str = "127.0.0.1", port: int = 8000, database_url: str | None = None,
          static_dir: Path | None = None, workers: int = 1) -> None:
    """Run ``alembic upgrade head`` on the database (default ``sqlite:///data/quadlab.db`` relative to the
    current directory, ``DATABASE_URL`` overrides), then serve the API and the front end.

    With ``workers`` > 1, uvicorn starts that many processes (the simulation is CPU-bound numpy; one
    process uses one core); each builds the app from :func:`app_from_environment`.
    """
    import uvicorn

    url = resolve_database_url(database_url)
    db.upgrade(url)  # once, before any worker starts
    warm_up()  # load the compiled engine's kernels (and fill their disk cache for the workers)
    if workers == 1:
        uvicorn.run(create_app(url, static_dir=static_dir, migrate=False), host=host, port=port,
                    log_level="info")
        return
    os.environ[_ENV_URL] = url
    if static_dir is not None:
        os.environ[_ENV_STATIC] = str(static_dir)
    uvicorn.run("quadlab.service.server:app_from_environment", factory=True, host=host, port=port,
                workers=workers, log_level="info")


def app_from_environment():
    """The app of one worker process of :func:`serve` (database already migrated)."""
    static = os.environ.get(_ENV_STATIC)
    warm_up()
    return create_app(os.environ[_ENV_URL], static_dir=Path(static) if static else None, migrate=False)
