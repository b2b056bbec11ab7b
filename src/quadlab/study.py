"""Multi-design studies of the explorer (issue 10 "Beyond one machine").

A study is the cartesian product of input values (e.g. 7 slopes × 3 gravities) applied to one base
design; for each resulting design every layout is ranked (``explore_layouts``). One design is one
task. With a Dask scheduler address (the argument, or the environment variable
``QUADLAB_DASK_SCHEDULER``, e.g. ``tcp://10.0.0.5:8786``) the tasks run on that cluster through
``distributed`` (the optional extra ``quadlab[cluster]``); without one they run here, one after the
other, on the local batched path. Both give the same result, in the order of the product.
"""
from __future__ import annotations

import itertools
import os
from typing import Any

from quadlab.engine.explore import check_sweep_keys, explore_layouts, with_changes

SCHEDULER_ENV = "QUADLAB_DASK_SCHEDULER"


def design_summary(doc: dict, changes: dict[str, Any], top: int = 5) -> dict[str, Any]:
    """Rank every layout of ``doc`` with ``changes`` applied, reduced to what a class overview shows.

    Returns
    -------
    dict
        ``changes``; ``layouts`` (35,280) and ``distinct`` (rows); ``completed``, ``fell``,
        ``unreachable`` (layouts, counted with multiplicity); ``best`` (the first ``top`` rows
        without their ``layouts`` lists); ``own`` (rank, status and s̄ of the document's own layout).
    """
    design = with_changes(doc, changes)
    rows = explore_layouts(design)
    counts = {k: sum(r["count"] for r in rows if r["status"] == k) for k in ("completed", "fell", "unreachable")}
    own = next((r for r in rows if design.get("layout") in r["layouts"]), None)
    return {
        "changes": dict(changes),
        "layouts": sum(r["count"] for r in rows),
        "distinct": len(rows),
        **counts,
        "best": [{k: v for k, v in r.items() if k != "layouts"} for r in rows[:top]],
        "own": None if own is None else {"rank": own["rank"], "status": own["status"], "s_bar": own["s_bar"]},
    }


def study(doc: dict, grid: dict[str, list], top: int = 5, scheduler: str | None = None) -> list[dict[str, Any]]:
    """Every layout × every combination of ``grid`` values, one design per task.

    Parameters
    ----------
    doc : dict
        The base input document (SPEC §2).
    grid : dict
        Dotted input path (``explore.SWEEP_KEYS``) → values; the designs are their cartesian product.
    top : int
        Best rows kept per design.
    scheduler : str, optional
        Dask scheduler address; default ``$QUADLAB_DASK_SCHEDULER``; none → the local path.

    Returns
    -------
    list of dict
        One ``design_summary`` per design, in the order of ``itertools.product`` over ``grid``.

    Raises
    ------
    InvalidDesign
        If a design of the product is not valid (raised by the first such task).
    """
    check_sweep_keys(grid)
    keys = list(grid)
    combos = [dict(zip(keys, values)) for values in itertools.product(*(grid[k] for k in keys))]
    address = scheduler or os.environ.get(SCHEDULER_ENV) or None
    if address is None:
        return [design_summary(doc, c, top) for c in combos]
    try:
        from distributed import Client
    except ImportError as exc:  # pragma: no cover - the extra is part of the test environment
        raise RuntimeError(f"{SCHEDULER_ENV} is set but dask.distributed is not installed "
                           f"(pip install 'quadlab[cluster]'): {exc}") from None
    with Client(address, set_as_default=False) as client:
        futures = client.map(design_summary, [doc] * len(combos), combos, [top] * len(combos), pure=False)
        return client.gather(futures)
