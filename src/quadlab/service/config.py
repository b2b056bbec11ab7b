"""Operating limits of one service instance, read from the environment (docs/deploy.md lists them all).

Every limit has a default fit for one department server; an unparsable value stops the start with
a message naming the variable (never a silent default).
"""
from __future__ import annotations

import os
from dataclasses import dataclass, field


def _int(name: str, default: int, lo: int = 0) -> int:
    raw = os.environ.get(name)
    if raw is None or raw.strip() == "":
        return default
    try:
        value = int(raw)
    except ValueError:
        raise SystemExit(f"quadlab: {name} must be an integer, got {raw[:40]!r}") from None
    if value < lo:
        raise SystemExit(f"quadlab: {name} must be at least {lo}, got {value}")
    return value


def _float(name: str, default: float, lo: float = 0.0) -> float:
    raw = os.environ.get(name)
    if raw is None or raw.strip() == "":
        return default
    try:
        value = float(raw)
    except ValueError:
        raise SystemExit(f"quadlab: {name} must be a number, got {raw[:40]!r}") from None
    if not value > lo:
        raise SystemExit(f"quadlab: {name} must be greater than {lo}, got {value}")
    return value


def _str(name: str, default: str) -> str:
    raw = os.environ.get(name)
    return default if raw is None or raw.strip() == "" else raw.strip()


def _flag(name: str, default: bool) -> bool:
    raw = os.environ.get(name)
    if raw is None or raw.strip() == "":
        return default
    return raw.strip().lower() in ("1", "true", "yes", "on")


def default_sim_workers() -> int:
    """Simulation processes of one web process: the cores this process may use (the engine is
    CPU-bound numpy), shared among the ``QUADLAB_WEB_WORKERS`` web processes of ``quadlab serve``."""
    try:
        cores = len(os.sched_getaffinity(0))
    except AttributeError:  # pragma: no cover - not Linux
        cores = os.cpu_count() or 1
    return max(1, cores // _int("QUADLAB_WEB_WORKERS", 1, lo=1))


@dataclass(frozen=True)
class OpsConfig:
    """Budgets, queue, rate limits and HTTP headers of one instance (units in the names)."""

    max_body_bytes: int = 1 << 20
    sample_budget: int = 200_000
    max_response_bytes: int = 20_000_000
    max_json_depth: int = 32
    max_step_json_bytes: int = 64 * 1024
    sim_workers: int = field(default_factory=default_sim_workers)
    sim_queue: int = 0  # 0: 8 × sim_workers
    sim_timeout_s: float = 30.0
    rate_limit: bool = True
    rate_limit_storage: str = "memory://"
    rate_simulations: str = "600/minute"
    rate_designs: str = "120/minute"
    rate_attempts: str = "300/minute"
    rate_logins: str = "60/minute"
    frame_ancestors: str = "'self'"
    api_docs: bool = False

    @property
    def queue_capacity(self) -> int:
        """Simulations waiting (not running) before a new one is refused with 503."""
        return self.sim_queue or 8 * self.sim_workers

    @classmethod
    def from_environment(cls) -> OpsConfig:
        return cls(
            max_body_bytes=_int("QUADLAB_MAX_BODY_BYTES", 1 << 20, lo=1024),
            sample_budget=_int("QUADLAB_SAMPLE_BUDGET", 200_000, lo=1),
            max_response_bytes=_int("QUADLAB_MAX_RESPONSE_BYTES", 20_000_000, lo=100_000),
            max_json_depth=_int("QUADLAB_MAX_JSON_DEPTH", 32, lo=2),
            max_step_json_bytes=_int("QUADLAB_MAX_STEP_JSON_BYTES", 64 * 1024, lo=1024),
            sim_workers=_int("QUADLAB_SIM_WORKERS", default_sim_workers(), lo=1),
            sim_queue=_int("QUADLAB_SIM_QUEUE", 0, lo=0),
            sim_timeout_s=_float("QUADLAB_SIM_TIMEOUT_S", 30.0),
            rate_limit=_flag("QUADLAB_RATE_LIMIT", True),
            rate_limit_storage=_str("QUADLAB_RATE_LIMIT_STORAGE", "memory://"),
            rate_simulations=_str("QUADLAB_RATE_SIMULATIONS", "600/minute"),
            rate_designs=_str("QUADLAB_RATE_DESIGNS", "120/minute"),
            rate_attempts=_str("QUADLAB_RATE_ATTEMPTS", "300/minute"),
            rate_logins=_str("QUADLAB_RATE_LOGINS", "60/minute"),
            frame_ancestors=_str("QUADLAB_FRAME_ANCESTORS", "'self'"),
            api_docs=_flag("QUADLAB_API_DOCS", False),
        )
