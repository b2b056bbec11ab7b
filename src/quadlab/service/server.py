"""``quadlab serve``: migrate the database, then run the app with uvicorn."""
from __future__ import annotations

from pathlib import Path

from quadlab.service import db
from quadlab.service.app import create_app, resolve_database_url


def serve(host: str = "127.0.0.1", port: int = 8000, database_url: str | None = None,
          static_dir: Path | None = None) -> None:
    """Run ``alembic upgrade head`` on the database (default ``sqlite:///data/quadlab.db`` relative to the
    current directory, ``DATABASE_URL`` overrides), then serve the API and the front end."""
    import uvicorn

    url = resolve_database_url(database_url)
    db.upgrade(url)
    app = create_app(url, static_dir=static_dir, migrate=False)
    uvicorn.run(app, host=host, port=port, log_level="info")
