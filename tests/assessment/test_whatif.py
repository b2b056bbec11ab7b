"""Issue #6: no numeric key is a number of one simulation of the student's design with ONE input
changed to a value the question prints, nor a number a screen shows before submission.

The enumeration (tests/assessment/whatif.py) runs every such what-if for every numeric question on
a sample of designs. A number that falls within the grading tolerance of the key for ONE attempt's
parameters can be a coincidence (the summary holds ~300 numbers); a way to read the key is a
recipe — which input to change, to which printed value, which output to read — that works for
every attempt. Each hit is therefore re-run with the parameters of two other attempts: a recipe
that hits again at the same output is an attack and fails the test; and the unchanged design (what
the screens show) must have no hit at all. The counts are printed (pytest -s) for the report.
"""
from __future__ import annotations

import pytest

import quadlab
from designs import DESIGNS
from quadlab.assessment import BANK, present, reference_value
from whatif import hits, recheck

NUMERIC = [q for q in BANK if q.kind == "numeric"]
SAMPLE = ("example2_completes", "example3_level_earth", "example1_falls_30s", "random_1")
FIRST, AGAIN = 11, (12, 13)


@pytest.mark.parametrize("name", SAMPLE)
def test_no_key_is_read_off_a_one_field_what_if(name):
    doc = DESIGNS[name]
    result = quadlab.simulate(doc)
    runs = coincidences = 0
    attacks, shown = [], []
    for q in NUMERIC:
        if q.needs == "completed" and result["status"] != "completed":
            continue
        view, key = present(q, FIRST, doc), reference_value(q, FIRST, doc, result)
        n, found = hits(doc, view, key)
        runs += n
        for field, param, form, path in found:
            if field == "design":
                shown.append((q.id, path))
                continue
            coincidences += 1
            again = [recheck(doc, present(q, s, doc), reference_value(q, s, doc, result), (field, param, form), path)
                     for s in AGAIN]
            if all(again):
                attacks.append((q.id, field, param, form, path))
    print(f"\n{name}: {runs} what-ifs, {coincidences} one-attempt coincidences, {len(attacks)} attacks")
    assert not shown, f"keys a screen shows: {shown}"
    assert not attacks, attacks
