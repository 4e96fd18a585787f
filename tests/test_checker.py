"""Tests of the independent checker: one hand-built case per rule, and properties."""

import itertools
import math
from dataclasses import replace

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from uavplan.model import Kind, Parameters, check
from uavplan.solvers import enumerate_paths

from conftest import E, H, S, V, make_instance, random_instance

# A -(4)-> H -(7)-> V -(3)-> B with delta = 1: every error is an exact integer.
LINE = [(S, 0, 0, 0), (H, 4, 0, 0), (V, 4, 7, 0), (E, 4, 10, 0)]
TIGHT = Parameters(alpha1=11, alpha2=7, beta1=4, beta2=4, theta=11, delta=1)
PATH = [0, 1, 2, 3]


def test_limits_are_inclusive_at_corrections_and_errors_reset():
    """Errors equal to a correction limit are allowed; each correction zeroes its own error."""
    report = check(make_instance(LINE, TIGHT), PATH)
    assert report.feasible, report.violations
    assert (report.length, report.corrections) == (14.0, 2)
    arrivals = [(leg.v, leg.h) for leg in report.legs]
    # h is zeroed at H (so 7 on reaching V), v is zeroed at V (so 3 on reaching B).
    assert arrivals == [(4.0, 4.0), (11.0, 7.0), (3.0, 10.0)]
    assert [leg.v_slack for leg in report.legs] == [0.0, 0.0, 8.0]


@pytest.mark.parametrize(
    ("field", "value", "message"),
    [
        ("alpha1", 10.5, "vertical error 11.000000 on arrival at vertical point 2"),
        ("alpha2", 6.5, "horizontal error 7.000000 on arrival at vertical point 2"),
        ("beta1", 3.5, "vertical error 4.000000 on arrival at horizontal point 1"),
        ("beta2", 3.5, "horizontal error 4.000000 on arrival at horizontal point 1"),
        (
            "theta",
            10.0,
            "horizontal error 10.000000 on arrival at end point 3 breaks the limit < 10",
        ),
    ],
)
def test_each_limit_is_enforced(field, value, message):
    """Lowering one limit just below the path's error breaks exactly that rule (B strictly)."""
    report = check(make_instance(LINE, replace(TIGHT, **{field: value})), PATH)
    assert not report.feasible
    assert report.violations == (report.first_violation,)
    assert report.first_violation.startswith(message)


@pytest.mark.parametrize(
    ("path", "message"),
    [
        ([1, 2, 3], "the path starts at point 1, not at the start A"),
        ([0, 1, 2], "the path ends at point 2, not at the end B"),
        ([0, 1, 1, 2, 3], "point 1 is visited more than once"),
        ([0, 9, 3], "point 9 does not exist"),
        ([0, 3, 1, 2, 3], "point 3 is visited more than once"),
        ([0], "a path needs at least the start A and the end B"),
    ],
)
def test_structural_rules(path, message):
    """Paths must run from A to B over existing points without repeating one."""
    report = check(make_instance(LINE, TIGHT), path)
    assert not report.feasible
    assert message in report.violations


def test_table_and_summary(dataset1):
    """The per-leg table has one row per leg and the summary names the verdict."""
    path = [0, 503, 294, 91, 607, 540, 250, 340, 277, 612]
    report = check(dataset1, path)
    table = report.table()
    assert list(table["target"]) == path[1:]
    assert math.isclose(table["length"].sum(), report.length)
    assert report.summary().endswith("8 corrections, feasible")


SMALL = random_instance(5, n=9, size=30_000.0)
ROWS = [r for r in range(SMALL.n) if r not in (SMALL.start, SMALL.end)]


FEASIBLE = [rows for rows, _ in enumerate_paths(SMALL, 60_000.0)]


@st.composite
def paths(draw):
    if FEASIBLE and draw(st.booleans()):
        return draw(st.sampled_from(FEASIBLE))
    k = draw(st.integers(0, len(ROWS)))
    middle = draw(st.permutations(ROWS))[:k]
    return [SMALL.start, *middle, SMALL.end]


def test_the_property_inputs_include_feasible_paths():
    """The small instance has feasible paths, so the properties below are not vacuous."""
    assert len(FEASIBLE) >= 3
    assert all(check(SMALL, SMALL.ids_of(rows)).feasible for rows in FEASIBLE)


@settings(max_examples=300, deadline=None)
@given(paths(), st.floats(1.0, 3.0))
def test_feasibility_is_monotone_in_the_limits(path, factor):
    """A feasible path stays feasible when every limit grows; its length does not change."""
    ids = SMALL.ids_of(path)
    tight = check(SMALL, ids)
    p = SMALL.params
    loose = SMALL.with_params(
        replace(
            p,
            alpha1=p.alpha1 * factor,
            alpha2=p.alpha2 * factor,
            beta1=p.beta1 * factor,
            beta2=p.beta2 * factor,
            theta=p.theta * factor,
        )
    )
    relaxed = check(loose, ids)
    assert relaxed.length == tight.length
    if tight.feasible:
        assert relaxed.feasible


@settings(max_examples=300, deadline=None)
@given(paths())
def test_feasible_legs_are_candidate_arcs(path):
    """Every leg of a feasible path is a candidate arc, and the length beats the straight line."""
    report = check(SMALL, SMALL.ids_of(path))
    straight = float(np.linalg.norm(SMALL.coords[SMALL.end] - SMALL.coords[SMALL.start]))
    assert report.length >= straight - 1e-6
    if report.feasible:
        arcs = set(zip(SMALL.arcs.tails.tolist(), SMALL.arcs.heads.tolist()))
        assert all((a, b) in arcs for a, b in itertools.pairwise(path))
        for leg in report.legs:
            assert leg.length <= SMALL.params.max_leg(Kind[leg.kind.upper()])
