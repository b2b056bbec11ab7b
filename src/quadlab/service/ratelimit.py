"""Rate limits per client address (the ``limits`` library): anonymous simulations, design saves,
attempt creation, logins. 429 with ``Retry-After`` once a window's allowance is spent.

Storage is ``QUADLAB_RATE_LIMIT_STORAGE`` (a ``limits`` storage URI): ``memory://`` by default, one
counter per process, so N instances allow N times the rate unless they share ``redis://…``
(docs/decisions.md, docs/deploy.md). The client address is the peer of the connection, or the
``X-Forwarded-For`` of a trusted proxy (uvicorn's ``forwarded_allow_ips``, ``QUADLAB_FORWARDED_ALLOW_IPS``).
"""
from __future__ import annotations

import math
import time
from collections.abc import Callable

from fastapi import Depends, Request
from limits import parse, storage, strategies

from quadlab.service.config import OpsConfig
from quadlab.service.errors import ApiError

KINDS = {
    "simulations": ("匿名仿真", "simulations"),
    "designs": ("设计分享", "design saves"),
    "attempts": ("新建实验", "new attempts"),
    "logins": ("登录", "logins"),
}


class RateLimiter:
    """One moving-window limit per kind, keyed by client address."""

    def __init__(self, config: OpsConfig) -> None:
        self.enabled = config.rate_limit
        self.storage = storage.storage_from_string(config.rate_limit_storage)
        self.strategy = strategies.MovingWindowRateLimiter(self.storage)
        self.rules = {"simulations": parse(config.rate_simulations), "designs": parse(config.rate_designs),
                      "attempts": parse(config.rate_attempts), "logins": parse(config.rate_logins)}

    def hit(self, kind: str, address: str) -> None:
        """Count one request of ``kind`` from ``address``; 429 ``E_RATE_LIMIT`` when over the limit."""
        if not self.enabled:
            return
        rule = self.rules[kind]
        if self.strategy.hit(rule, "quadlab", kind, address):
            return
        reset, _ = self.strategy.get_window_stats(rule, "quadlab", kind, address)
        retry = max(1, math.ceil(reset - time.time()))
        zh, en = KINDS[kind]
        err = ApiError(429, "E_RATE_LIMIT",
                       f"来自你的网络地址的{zh}请求过多（上限 {rule.amount} 次 / {rule.multiples} {rule.GRANULARITY.name}），"
                       f"请 {retry} 秒后再试。",
                       f"too many {en} from your network address (limit {rule.amount} per {rule.multiples} "
                       f"{rule.GRANULARITY.name}); try again in {retry} s.", retry_after=retry)
        raise err


def client_address(request: Request) -> str:
    return request.client.host if request.client else "unknown"


def rate_limit(kind: str) -> Callable[[Request], None]:
    """A FastAPI dependency counting one ``kind`` request (``dependencies=[rate_limit("logins")]``)."""

    def dependency(request: Request) -> None:
        request.app.state.rate_limiter.hit(kind, client_address(request))

    dependency.__name__ = f"rate_limit_{kind}"
    return Depends(dependency)
