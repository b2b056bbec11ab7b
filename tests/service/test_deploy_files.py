"""deploy/compose.yaml parses and matches docs/deploy.md (docker cannot run here: syntax and content only)."""
from __future__ import annotations

import re
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[2]


def test_compose_file_parses_and_names_the_documented_layout():
    compose = yaml.safe_load((ROOT / "deploy" / "compose.yaml").read_text())
    services = compose["services"]
    assert {"db", "quadlab1", "quadlab2", "proxy", "backup"} <= set(services)
    assert services["db"]["image"].startswith("postgres:")
    for name in ("quadlab1", "quadlab2"):
        s = services[name]
        assert s["build"]["dockerfile"] == "deploy/Dockerfile"
        assert s["environment"]["DATABASE_URL"].startswith("postgresql+psycopg://")
    assert "pg_dump" in services["backup"]["command"][0]
    assert (ROOT / "deploy" / "Dockerfile").read_text().count("quadlab\", \"serve\"") == 1


def test_every_environment_variable_the_service_reads_is_documented():
    doc = (ROOT / "docs" / "deploy.md").read_text()
    read = set()
    for path in (ROOT / "src" / "quadlab" / "service").glob("*.py"):
        read |= set(re.findall(r'"(QUADLAB_[A-Z_]+)"', path.read_text()))
    read -= {"QUADLAB_SERVE_DATABASE_URL", "QUADLAB_SERVE_STATIC_DIR", "QUADLAB_WEB_WORKERS"}  # internal hand-over
    compose = yaml.safe_load((ROOT / "deploy" / "compose.yaml").read_text())
    used = set(compose["x-quadlab"]["environment"])
    missing = sorted(v for v in read | used if f"`{v}`" not in doc)
    assert not missing, f"not in docs/deploy.md: {missing}"
