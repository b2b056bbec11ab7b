"""Fixtures: a throw-away database (SQLite under tmp_path; PostgreSQL when QUADLAB_TEST_POSTGRES_URL is set)."""
from __future__ import annotations

import json
import os
import sys
from pathlib import Path

import pytest
from sqlalchemy import create_engine, text

EXAMPLES = Path(__file__).resolve().parents[2].parent / "shared" / "spec" / "examples"
POSTGRES_URL = os.environ.get("QUADLAB_TEST_POSTGRES_URL")
sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "assessment"))  # quiz_reference


def pytest_configure(config):
    """Argon2id with cheap parameters in the tests (production keeps RFC 9106's low-memory profile)."""
    from quadlab.service import security

    security.use_password_parameters(time_cost=1, memory_kib=1024)


def example(name: str) -> dict:
    """A SPEC §7 input document (examples/NAME.input.json)."""
    return json.loads((EXAMPLES / f"{name}.input.json").read_text())


def expected(name: str) -> dict:
    """The independent expected values of a SPEC §7 vector (examples/NAME.expected.json)."""
    return json.loads((EXAMPLES / f"{name}.expected.json").read_text())


def _reset_postgres(url: str) -> None:
    engine = create_engine(url)
    with engine.begin() as conn:
        conn.execute(text("DROP SCHEMA IF EXISTS public CASCADE"))
        conn.execute(text("CREATE SCHEMA public"))
    engine.dispose()


@pytest.fixture(params=["sqlite", "postgresql"])
def database_url(request, tmp_path) -> str:
    if request.param == "sqlite":
        return f"sqlite:///{tmp_path / 'data' / 'quadlab.db'}"
    if not POSTGRES_URL:
        pytest.skip("QUADLAB_TEST_POSTGRES_URL is not set")
    _reset_postgres(POSTGRES_URL)
    return POSTGRES_URL


@pytest.fixture
def static_dir(tmp_path) -> Path:
    dist = tmp_path / "dist"
    (dist / "assets").mkdir(parents=True)
    (dist / "index.html").write_text("<!doctype html><title>quadlab-test-index</title>")
    (dist / "assets" / "app.js").write_text("console.log('quadlab')")
    return dist


@pytest.fixture
def app(database_url, static_dir):
    from quadlab.service.app import create_app

    application = create_app(database_url, static_dir=static_dir)
    yield application
    application.state.engine.dispose()


@pytest.fixture
def client(app):
    from fastapi.testclient import TestClient

    with TestClient(app) as c:
        yield c


@pytest.fixture(autouse=True)
def _fresh_result_cache():
    """Each test starts with an empty simulation cache: the cache is per process, and the tests of
    one process build many apps (a document cached by one test must not answer another's)."""
    from quadlab.service import simulation

    simulation.RESULTS.clear()
    yield
