"""``python -m quadlab.service.openapi``: print the OpenAPI JSON (the front end generates its client from it)."""
from __future__ import annotations

import sys

import orjson


def schema() -> dict:
    """The OpenAPI document of the app (built on a throw-away in-memory database, no migration)."""
    from quadlab.service.app import create_app

    return create_app("sqlite://", migrate=False).openapi()


def main() -> None:
    sys.stdout.buffer.write(orjson.dumps(schema(), option=orjson.OPT_INDENT_2 | orjson.OPT_SORT_KEYS) + b"\n")


if __name__ == "__main__":
    main()
