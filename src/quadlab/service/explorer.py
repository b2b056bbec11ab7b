"""The design explorer in the service (issue 10): where a layout ranks among all layouts of its design.

``GET /api/attempts/{attempt_id}/explorer`` (whoever may read the attempt: its student or guest
only once the attempt is finished, the class's teacher and admins at any time) and ``POST
/api/classes/{code}/explorer`` (the class's teacher or an admin, any time, for a design of the
class: the class settings apply as they do to its attempts).
"""
from __future__ import annotations

from functools import lru_cache
from typing import Any

import numpy as np
import orjson
from fastapi import APIRouter, Request, Response
from fastapi.concurrency import run_in_threadpool

import quadlab
from quadlab.assessment import steps as S
from quadlab.engine.explore import InvalidDesign
from quadlab.engine.inputs import parse_json
from quadlab.service import schemas, services
from quadlab.service.deps import ReadAttempt, ReadClass
from quadlab.service.errors import ApiError, field_errors

router = APIRouter(prefix="/api")

TOP = 12  # best layouts drawn on the grid
SWEEPS = {"slope_deg": [0, 5, 10, 15, 20, 25, 30],
          "gravity.g_mps2": [0.5, 1.62, 3.721, 6.0, 9.80665, 15.0, 20.0],
          "gait.T_su_s": [2, 4, 6, 8, 10, 15, 20],
          "gait.T_sw_s": [2, 4, 6, 8, 10, 15, 20]}
VIEW_DOC = {"model": schemas.ExplorerView}


def explorer_view(design: dict[str, Any]) -> dict[str, Any]:
    """Ranking, best layouts, the s̄ distribution and the sensitivity sweeps of one valid design."""
    key = orjson.dumps(design, option=orjson.OPT_SORT_KEYS)
    return _cached_view(key)


@lru_cache(maxsize=64)
def _cached_view(key: bytes) -> dict[str, Any]:
    design = orjson.loads(key)
    rows = quadlab.explore_layouts(design)
    own = next((r for r in rows if design.get("layout") in r["layouts"]), None)
    counts = {k: sum(r["count"] for r in rows if r["status"] == k) for k in ("completed", "fell", "unreachable")}
    s = np.array([r["s_bar"] for r in rows if r["status"] == "completed"], dtype=float)
    w = np.array([r["count"] for r in rows if r["status"] == "completed"], dtype=float)
    distribution = None
    if s.size:
        hist, edges = np.histogram(s, bins=40, weights=w)
        distribution = {"edges": edges.tolist(), "counts": hist.astype(int).tolist()}
    better = sum(r["count"] for r in rows[:own["rank"] - 1]) if own else None
    return {
        "design": design,
        "layouts": sum(r["count"] for r in rows),
        "distinct": len(rows),
        "counts": counts,
        "own": None if own is None else {**{k: v for k, v in own.items() if k != "layouts"},
                                         "layouts_better": better},
        "best": [{k: v for k, v in r.items() if k != "layouts"} for r in rows[:TOP]],
        "distribution": distribution,
        "sweeps": quadlab.sweep(design, SWEEPS),
    }


def _response(view: dict[str, Any]) -> Response:
    return Response(content=quadlab.dumps(view), media_type="application/json")


@router.get("/attempts/{attempt_id}/explorer", tags=["explorer"],
            responses={200: VIEW_DOC, 401: {}, 403: {}, 404: {}, 409: {}})
async def attempt_explorer(access: ReadAttempt) -> Response:
    """Where the attempt's layout ranks among all layouts of its design; for its student 409 until it
    is finished (the class's teacher and admins at any time)."""
    attempt = access.attempt
    if access.who == "owner" and attempt.status != "finished":
        raise ApiError(409, "E_NOT_FINISHED", "实验提交结束后才能查看布局排名。",
                       "the layout ranking opens once the attempt is finished.", field="attempt_id")
    design = services.design_of(attempt)
    return _response(await run_in_threadpool(_view_or_422, design))


@router.post("/classes/{code}/explorer", tags=["explorer"],
             responses={200: VIEW_DOC, 401: {}, 403: {}, 404: {}, 422: {}},
             openapi_extra={"requestBody": {"required": True, "content": {"application/json": {"schema": {
                 **schemas.INPUT_DOCUMENT_REF, "description": "SPEC §2.1 input document (the class settings apply)"}}}}})
async def class_explorer(request: Request, cls: ReadClass) -> Response:
    """The explorer for a design of the class (its teacher or an admin), at any time."""
    try:
        doc = parse_json(await request.body())
    except ValueError as exc:
        raise ApiError(422, "E_JSON", f"请求体不是有效的 JSON：{exc}", f"the request body is not valid JSON: {exc}",
                       field="") from None
    if not isinstance(doc, dict):
        raise ApiError(422, "E_TYPE", "请求体必须是 JSON 对象。", "the request body must be a JSON object.", field="")
    design = S.assemble({n: doc for n in S.DESIGN_KEYS}, dict(cls.settings or {}))
    return _response(await run_in_threadpool(_view_or_422, design))


def _view_or_422(design: dict[str, Any]) -> dict[str, Any]:
    try:
        return explorer_view(orjson.loads(orjson.dumps(design)))
    except InvalidDesign as exc:
        raise field_errors(exc.errors) from None
