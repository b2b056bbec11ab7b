"""Database engine, sessions and the programmatic Alembic upgrade."""
from __future__ import annotations

from pathlib import Path

from sqlalchemy import Engine, create_engine, event
from sqlalchemy.engine import make_url
from sqlalchemy.orm import Session, sessionmaker

MIGRATIONS_DIR = Path(__file__).resolve().parent / "migrations"
DEFAULT_DATABASE_URL = "sqlite:///data/quadlab.db"
SQLITE_BEGIN = "quadlab_sqlite_begin"  # execution option: "IMMEDIATE" takes SQLite's write lock at BEGIN


def _make_sqlite_dir(database_url: str) -> None:
    """Create the directory of a SQLite file database (``data/`` by default)."""
    path = make_url(database_url).database
    if path and path != ":memory:" and not path.startswith("file:"):
        Path(path).parent.mkdir(parents=True, exist_ok=True)


# Connections per web process (up to 40): a burst waits on the database, not on SQLAlchemy's
# default 5 + 10 and its 30-s pool timeout followed by a 500 (issue 7's load test).
POOL_SIZE, POOL_OVERFLOW = 20, 20


def _is_file(database_url: str) -> bool:
    """A SQLite file database (a queue pool of connections), not ``sqlite://`` in memory (one connection)."""
    path = make_url(database_url).database
    return bool(path) and path != ":memory:" and "mode=memory" not in database_url


def pool_capacity(engine: Engine) -> int | None:
    """The most connections ``engine``'s pool hands out at once (None: no bound, e.g. in-memory SQLite)."""
    size, overflow = getattr(engine.pool, "size", None), getattr(engine.pool, "_max_overflow", None)
    if not callable(size) or overflow is None or overflow < 0:
        return None
    return size() + overflow


def make_engine(database_url: str, pool_size: int = POOL_SIZE, max_overflow: int = POOL_OVERFLOW,
                pool_timeout: float = 60) -> Engine:
    """An engine for ``database_url``; SQLite gets foreign keys, a busy timeout, write-ahead logging
    and full fsync (one fsync of the log per commit: durable, and readers never wait for a writer).
    The request handlers hold at most ``pool_capacity`` sessions at once (``deps.get_session``)."""
    if database_url.startswith("sqlite"):
        _make_sqlite_dir(database_url)
        engine = create_engine(database_url, connect_args={"check_same_thread": False, "timeout": 30},
                               **({"pool_size": pool_size, "max_overflow": max_overflow, "pool_timeout": pool_timeout}
                                  if _is_file(database_url) else {}))

        @event.listens_for(engine, "connect")
        def _sqlite_pragmas(dbapi_connection, _record):  # pragma: no cover - trivial
            cur = dbapi_connection.cursor()
            cur.execute("PRAGMA foreign_keys=ON")
            cur.execute("PRAGMA journal_mode=WAL")
            cur.execute("PRAGMA synchronous=FULL")
            cur.close()

        @event.listens_for(engine, "begin")
        def _sqlite_begin(conn):
            # pysqlite begins a deferred transaction lazily, at the first write; a transaction that
            # must hold the write lock from its first read (``lock_attempt``) asks for IMMEDIATE.
            if conn.get_execution_options().get(SQLITE_BEGIN) == "IMMEDIATE":
                conn.exec_driver_sql("BEGIN IMMEDIATE")

        return engine
    return create_engine(database_url, pool_pre_ping=True, pool_size=pool_size, max_overflow=max_overflow,
                         pool_timeout=pool_timeout)


def make_sessionmaker(engine: Engine) -> sessionmaker[Session]:
    return sessionmaker(bind=engine, expire_on_commit=False)


def alembic_config(database_url: str):
    """An Alembic Config pointing at the package's migrations, for ``database_url``."""
    from alembic.config import Config

    cfg = Config()
    cfg.set_main_option("script_location", str(MIGRATIONS_DIR))
    cfg.set_main_option("sqlalchemy.url", database_url.replace("%", "%%"))
    return cfg


def upgrade(database_url: str, revision: str = "head") -> None:
    """Run ``alembic upgrade head`` on ``database_url`` (creating the SQLite directory)."""
    from alembic import command

    if database_url.startswith("sqlite"):
        _make_sqlite_dir(database_url)
    command.upgrade(alembic_config(database_url), revision)
