"""Multi-design studies through Dask: a LocalCluster of two workers gives the local path's result."""
from __future__ import annotations

import pytest

from quadlab.study import SCHEDULER_ENV, design_summary, study
from spec_examples import example_input, load_example

GRID = {"slope_deg": [0, 20], "gravity.g_mps2": [1.62, 9.80665]}


def test_study_local_path_is_explore_per_design(monkeypatch):
    monkeypatch.delenv(SCHEDULER_ENV, raising=False)
    doc = load_example("example2_centre_column")[0]
    out = study(doc, GRID, top=3)
    assert [r["changes"] for r in out] == [{"slope_deg": s, "gravity.g_mps2": g} for s in (0, 20) for g in (1.62, 9.80665)]
    for r in out:
        assert r["layouts"] == 35280 and r["distinct"] == 18024
        assert r["completed"] + r["fell"] + r["unreachable"] == 35280
        assert len(r["best"]) == 3
    # the custom g = 1.62 m/s² design is the Moon design at that slope
    moon0 = design_summary(example_input("example2_centre_column", slope_deg=0), {}, top=3)
    assert out[0]["best"] == moon0["best"] and out[0]["own"] == moon0["own"]


def test_study_on_a_local_dask_cluster_of_two_workers_equals_the_local_path(monkeypatch):
    distributed = pytest.importorskip("distributed")
    monkeypatch.delenv(SCHEDULER_ENV, raising=False)
    doc = load_example("example1_layout1_falls")[0]
    local = study(doc, GRID, top=4)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=False,
                                  dashboard_address=None) as cluster:
        monkeypatch.setenv(SCHEDULER_ENV, cluster.scheduler_address)
        remote = study(doc, GRID, top=4)
        with distributed.Client(cluster.scheduler_address) as client:
            assert len(client.scheduler_info()["workers"]) == 2
    assert remote == local
