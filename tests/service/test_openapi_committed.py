"""The front end's committed OpenAPI schema (web/openapi.json, from which web/src/model/generated/openapi.d.ts is
generated) is the service's own: regenerate both when an endpoint changes."""
import json
from pathlib import Path

import orjson

from quadlab.service.openapi import GENERATED, schema

ROOT = Path(__file__).resolve().parents[2]


def test_web_openapi_json_is_the_services_schema():
    text = (ROOT / "web" / "openapi.json").read_text()
    assert text.splitlines()[1] == f'  "x-generated": "{GENERATED}",', "the file says it is generated, first"
    committed = json.loads(text)
    assert committed.pop("x-generated") == GENERATED
    assert orjson.loads(orjson.dumps(schema())) == committed, (
        "web/openapi.json is stale: run `python -m quadlab.service.openapi > web/openapi.json` "
        "and `npm run gen:api` in web/")
