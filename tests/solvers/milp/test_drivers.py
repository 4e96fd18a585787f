"""Tests of the MILP drivers: the known fronts, agreement with label-setting, objectives,
time limits."""

import pytest
from numpy.testing import assert_allclose

from uavplan.model import check, load
from uavplan.solvers import Status, solve

from helpers import random_instance
from known import KNOWN_FRONTS


@pytest.mark.parametrize("name", ["dataset2", pytest.param("dataset1", marks=pytest.mark.slow)])
def test_known_front(name, request):
    """The MILP proves the data sets' known fronts, every point optimal to the solver's gap."""
    inst = request.getfixturevalue(name)
    result = solve(inst, method="milp")
    assert result.status is Status.OPTIMAL and result.method == "milp"
    expected = KNOWN_FRONTS[name]
    assert [p.corrections for p in result.front] == [k for k, _, _ in expected]
    assert_allclose([p.length for p in result.front], [L for _, L, _ in expected], rtol=1e-9)
    for point in result.front:
        assert point.status is Status.OPTIMAL and check(inst, point.path).feasible
        # proved to the solvers' gap: 1e-9 relative (HiGHS measures it on its own objective)
        assert 0 <= point.length - point.bound <= 2e-9 * point.length + 1e-6


# (seed, correction points, side in m): contest-like density and sparse, infeasible ones.
RANDOM_CASES = (
    [(s, 40, 40_000.0) for s in range(10)]
    + [(100 + s, 80, 60_000.0) for s in range(10)]
    + [(s, 12, 60_000.0) for s in (200, 203, 205)]
)


@pytest.mark.parametrize(("seed", "n", "size"), RANDOM_CASES)
def test_label_equals_milp_on_random_instances(seed, n, size):
    """Label-setting and the MILP give the same front (or both none) on seeded instances."""
    inst = random_instance(seed, n=n, size=size)
    label = solve(inst, method="label")
    milp = solve(inst, method="milp")
    assert label.status is milp.status
    assert [p.corrections for p in label.front] == [p.corrections for p in milp.front]
    assert_allclose([p.length for p in label.front], [p.length for p in milp.front], rtol=1e-9)


def test_random_instances_are_not_trivial():
    """The random cases include two-point fronts, infeasible instances and 5+ corrections."""
    fronts = [solve(random_instance(s, n=n, size=size)).front for s, n, size in RANDOM_CASES]
    assert sum(len(f) >= 2 for f in fronts) >= 3
    assert any(not f for f in fronts)
    assert any(f and f[0].corrections >= 5 for f in fronts)


# The data sets under tighter thresholds: long fronts, an infeasible case, and a front that
# skips a count (data set 1 here: 15 and 17 corrections, 16 buys nothing).
VARIANTS = [
    ("dataset2", dict(alpha2=8, beta1=11, theta=12)),
    ("dataset2", dict(alpha2=8, beta1=11, theta=20)),
    ("dataset2", dict(alpha2=7, beta1=10, theta=15)),
    ("dataset1", dict(alpha2=10, beta1=10, theta=15)),
]


@pytest.mark.parametrize(("name", "overrides"), VARIANTS)
def test_label_equals_milp_under_other_thresholds(name, overrides):
    """Both methods agree on the data sets with tightened limits (15-20 corrections or none)."""
    inst = load(name, **overrides)
    label, milp = solve(inst, method="label"), solve(inst, method="milp")
    assert label.status is milp.status
    assert [p.corrections for p in label.front] == [p.corrections for p in milp.front]
    assert_allclose([p.length for p in label.front], [p.length for p in milp.front], rtol=1e-9)
    if name == "dataset1":
        assert [p.corrections for p in label.front] == [15, 17]


@pytest.mark.parametrize("seed", [2, 5, 15])
def test_lexicographic_objectives(seed):
    """min-corrections is the front's first point and min-length its last."""
    inst = random_instance(seed)
    front = solve(inst, method="label").front
    assert len(front) >= 2
    first = solve(inst, method="milp", objective="min-corrections").front
    last = solve(inst, method="milp", objective="min-length").front
    assert [(p.corrections, p.path) for p in first] == [(front[0].corrections, front[0].path)]
    assert [p.corrections for p in last] == [front[-1].corrections]
    assert_allclose(last[0].length, front[-1].length, rtol=1e-9)


def test_a_time_limit_is_reported_and_claims_no_optimum(dataset1):
    """A MILP stopped by its time limit says so; its points are feasible and unproved.
    (arc-flow, whose fewest-corrections solve takes far longer than the limit: arc-pair may
    prove the whole front within it.)"""
    result = solve(dataset1, method="milp", formulation="arc-flow", time_limit=1.0)
    assert result.status is Status.TIME_LIMIT and "time limit" in result.reason
    assert result.front, "a greedy incumbent is always there to report"
    for p in result.front:
        assert p.status is Status.FEASIBLE and check(dataset1, p.path).feasible
        assert p.bound <= p.length


def test_stats_say_how_it_was_solved(dataset2):
    """The stats name the backend, formulation, start and warm mode, and log every solve."""
    stats = solve(dataset2, "milp", backend="ortools-scip", formulation="big-m").stats
    assert (stats["backend"], stats["formulation"], stats["start"], stats["warm"]) == (
        "ortools-scip",
        "big-m",
        "greedy",
        "cutoff",
    )
    assert stats["solves"] and all(
        s["status"] in ("optimal", "infeasible") for s in stats["solves"]
    )
    assert stats["cuts"] == 0


def _shortest_within(front, budget):
    """The shortest length of a front with at most ``budget`` corrections."""
    return min(p.length for p in front if p.corrections <= budget)


@pytest.mark.parametrize(
    ("seed", "formulation", "shortest_first"),
    [(2, "arc-pair", False), (5, "arc-pair", False), (5, "big-m", False), (5, "arc-pair", True)],
)
def test_the_sweep_reports_each_step_k_of_n(seed, formulation, shortest_first, monkeypatch):
    """Each budget of the ε-constraint sweep is reported as it starts and as it ends: k counts
    from 1 with the budget, n never falls below the steps the sweep takes (an upper bound
    until the last event, exact there), the ended step's incumbent is the shortest length
    within its budget (label-setting's), its bound at most that, and the points proved so far
    are the front's first ones."""
    from uavplan.solvers.milp import drivers

    monkeypatch.setattr(drivers, "SHORTEST_FIRST", shortest_first)
    inst = random_instance(seed, n=40, size=40_000.0)
    steps = []
    result = solve(inst, method="milp", formulation=formulation, on_step=steps.append)
    label = solve(inst, method="label").front
    assert result.status is Status.OPTIMAL and len(result.front) == 2
    final = steps[-1]
    assert final.exact and final.ended and final.total == final.index
    assert [p.path for p in final.points] == [p.path for p in result.front]
    first = steps[0].budget
    ended = [s for s in steps if s.ended and not s.exact]
    # a step may be reported ended twice: again when the shortest length tightens n
    assert sorted({s.index for s in ended}) == list(range(1, final.index + 1))
    assert [s.index for s in ended] == sorted(s.index for s in ended)
    for s in steps:
        assert s.budget == first + s.index - 1 and final.index <= s.total
        assert s.index == final.index or not s.exact
        assert s.points == final.points[: len(s.points)]
    for s in ended:
        assert_allclose(s.incumbent, _shortest_within(label, s.budget), rtol=1e-9)
        assert s.bound <= s.incumbent and s.gap <= 1e-9
        assert len(s.points) == sum(p.corrections <= s.budget for p in label)
    started = [s.index for s in steps if not s.ended]
    assert started[0] == 1 and set(started) == {s.index for s in ended}


def test_only_the_pareto_sweep_reports_steps(dataset2):
    """A lexicographic objective is one or two solves, not a sweep: no step is reported."""
    steps = []
    solve(dataset2, method="milp", objective="min-corrections", on_step=steps.append)
    assert steps == []
