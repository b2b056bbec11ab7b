"""Writes to one attempt are serialised (issue 7): parallel saves and runs over real HTTP, both databases."""
from __future__ import annotations

from concurrent.futures import ThreadPoolExecutor

import httpx
import pytest

from served import serve
from student import Student
from walk import to_walk

SAVES = 40
RUNS = 8


@pytest.fixture
def base_url(app):
    with serve(app) as url:
        yield url


def _parallel(base_url: str, n: int, call):
    """``call(client)`` from ``n`` threads at once, each with its own HTTP connection; the responses."""
    def one(_):
        with httpx.Client(base_url=base_url, timeout=120) as c:
            return call(c)

    with ThreadPoolExecutor(max_workers=n) as pool:
        return list(pool.map(one, range(n)))


def test_parallel_saves_of_one_step_get_distinct_repeat_numbers(base_url):
    with httpx.Client(base_url=base_url, timeout=60) as c:
        s = Student(c)
        answers = _parallel(base_url, SAVES, lambda cl: cl.put(s.url("/steps/1"), json={"inputs": {}},
                                                              headers=s.headers))
        assert [r.status_code for r in answers] == [200] * SAVES, [r.text for r in answers if r.status_code != 200]
        events = c.get(s.url("/events"), headers=s.headers).json()
        repeats = sorted(e["repeat"] for e in events if e["number"] == 1)
        assert repeats == list(range(1, SAVES + 1)), "one event per save, numbered 1…40 without a repeat"
        # each answer saw its own save: the repeat counts answered are the 40 distinct numbers too
        seen = sorted(r.json()["steps"][0]["repeat_count"] for r in answers)
        assert seen == list(range(1, SAVES + 1))
        st = s.state()
        assert st["steps"][0]["repeat_count"] == SAVES and st["next_step"] == 2


def test_parallel_runs_grade_the_first_completed(base_url):
    with httpx.Client(base_url=base_url, timeout=120) as c:
        s = Student(c)
        to_walk(s)
        answers = _parallel(base_url, RUNS, lambda cl: cl.post(s.url("/runs"), json={"timeseries_stride": 500},
                                                              headers=s.headers))
        assert [r.status_code for r in answers] == [200] * RUNS
        runs = [r.json()["run"] for r in answers]
        assert all(r["status"] == "completed" and r["counts_for_grade"] for r in runs)
        st = s.state()
        assert st["runs"] == RUNS and len({r["id"] for r in st["runs_list"]}) == RUNS
        first = min(st["runs_list"], key=lambda r: (r["created_at"], r["id"]))
        assert first["id"] == min(r["id"] for r in st["runs_list"]), "ids follow the order of recording"
        assert st["graded_run_id"] == first["id"]
        assert st["stability_points"] == first["stability_points_rounded"]
