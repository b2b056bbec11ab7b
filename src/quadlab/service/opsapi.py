"""Operational endpoints: the simulation queue (ilab-x 在线排队提示服务) and a bandwidth test."""
from __future__ import annotations

import os

from fastapi import APIRouter, Query, Request, Response
from pydantic import BaseModel, Field

from quadlab.service import simulation

router = APIRouter(prefix="/api", tags=["service"])

MAX_BANDWIDTH_BYTES = 4 * 1024 * 1024
_NOISE = os.urandom(64 * 1024)  # incompressible, so a proxy's gzip cannot flatter the figure


class QueueStatus(BaseModel):
    workers: int = Field(description="simulation processes of this instance")
    running: int
    waiting: int
    capacity: int = Field(description="simulations that may wait before a new one is refused (503)")
    ticket_state: str = Field(description="none | waiting | running: the request carrying this X-Queue-Ticket")
    place: int | None = Field(description="1 = next to run; 0 = running; null = unknown ticket or none given")
    expected_wait_s: float = Field(description="expected seconds before the ticket's (or a new) simulation starts")
    seconds_per_sample: float = Field(description="moving average of measured simulation time per sample [s]")


@router.get("/queue", response_model=QueueStatus)
def queue_status(request: Request, ticket: str | None = Query(default=None, max_length=64)) -> dict:
    """The simulation queue of this instance; with ``ticket`` (the ``X-Queue-Ticket`` a waiting
    simulation request sent) its place and expected wait."""
    return simulation.pool_of(request.app.state.ops).status(ticket)


@router.get("/bandwidth", responses={200: {"content": {"application/octet-stream": {}}}})
def bandwidth(bytes: int = Query(default=1024 * 1024, ge=1, le=MAX_BANDWIDTH_BYTES,
                                 description="payload size [B], at most 4 MiB")) -> Response:
    """``bytes`` of incompressible data, never cached: the client times the download."""
    reps, rest = divmod(bytes, len(_NOISE))
    return Response(_NOISE * reps + _NOISE[:rest], media_type="application/octet-stream",
                    headers={"Cache-Control": "no-store"})
