"""Tests of Problem 3's prob1 objective by label-setting and by the all-fail MILP: the
brute-force oracle, boundary instances, every outcome flown by hand, budgets, the data sets and
every backend."""

from itertools import product

import numpy as np
import pytest

from uavplan.model import Kind, Parameters, Reliability, default_reliability
from uavplan.solvers import BACKENDS, Status, same_length, solve

import oracle
from boundary import boundary_instance, fly
from helpers import E, H, S, V, make_instance
from unreliable import CASES, REL, case, outcomes

METHODS = ("label", "milp")


def certain(values, budget=None):
    """The oracle's probability-1 front within ``budget``."""
    return oracle.pareto(
        [(k, L) for p, k, L in values if p == 1 and (budget is None or k <= budget)]
    )


def problem1_bound(values, k):
    """The Problem 1 optimum with at most ``k`` corrections, from the oracle's paths."""
    return min(L for _, kk, L in values if kk <= k)


def pairs(points):
    return [(p.corrections, p.length) for p in points]


def assert_same_front(got, expected):
    assert [k for k, _ in got] == [k for k, _ in expected]
    assert all(same_length(a[1], b[1]) for a, b in zip(got, expected))


@pytest.mark.parametrize(("family", "seed"), CASES)
def test_probability_one_front_equals_brute_force(family, seed):
    """label and milp give the oracle's probability-1 front, or both say there is none."""
    inst, rel = case(family, seed)
    values = outcomes(family, seed)
    expected = certain(values)
    for method in METHODS:
        res = solve(inst, method, "prob1", problem=3, reliability=rel)
        assert_same_front(pairs(res.front), expected)
        if not expected:
            assert res.status is Status.INFEASIBLE
            assert ("probability 1" if values else "impossible") in res.reason
            continue
        assert res.status is Status.OPTIMAL and res.reliability == rel
        for p in res.front:
            assert p.probability == 1.0 and res.proved_by(p) == [method]
            # What certainty costs: the Problem 1 optimum at the same budget.
            assert same_length(p.lower_bound, problem1_bound(values, p.corrections))


@pytest.mark.parametrize(("family", "seed"), [("loose", 1), ("loose", 7), ("tight", 7)])
def test_a_budget_truncates_the_certain_front(family, seed):
    """With at most K corrections the front is the oracle's within K; below it, none, with why."""
    inst, rel = case(family, seed)
    values = outcomes(family, seed)
    fewest = certain(values)[0][0]
    for method in METHODS:
        for budget in (fewest, fewest + 1):
            res = solve(inst, method, "prob1", problem=3, reliability=rel, budget=budget)
            assert_same_front(pairs(res.front), certain(values, budget))
        res = solve(inst, method, "prob1", problem=3, reliability=rel, budget=fewest - 1)
        assert res.status is Status.INFEASIBLE and not res.front
        assert res.reason.endswith(f"(with at most {fewest - 1} corrections)")


def test_success_one_is_problem_1():
    """With corrections that never fail, the probability-1 front is the Problem 1 front."""
    inst, _ = case("loose", 2)
    expected = oracle.front(inst)
    assert expected
    for method in METHODS:
        res = solve(inst, method, "prob1", problem=3, reliability=Reliability(1.0, 5.0))
        assert_same_front(pairs(res.front), expected)


def every_outcome_arrives(inst, path, cap):
    """Whether ``path`` arrives under each combination of outcomes, flown by hand (the
    flight of tests/support/boundary.py, failing exactly the chosen unreliable points)."""
    rows = [inst.row_of(p) for p in path]
    chancy = [r for r in rows[1:-1] if inst.unreliable[r]]
    prm, coords = inst.params, inst.coords.tolist()
    limits = {Kind.VERTICAL: (prm.alpha1, prm.alpha2), Kind.HORIZONTAL: (prm.beta1, prm.beta2)}
    for failing in product((False, True), repeat=len(chancy)):
        flags = np.zeros(inst.n, dtype=bool)
        flags[[r for r, f in zip(chancy, failing) if f]] = True
        for b, v, h, _ in fly(coords, inst.kinds, flags, rows, prm.delta, cap=cap):
            kind = Kind(int(inst.kinds[b]))
            if kind == Kind.END:
                arrives = v < prm.theta and h < prm.theta
            else:
                arrives = v <= limits[kind][0] and h <= limits[kind][1]
            if not arrives:
                return False
    return True


def test_probability_one_paths_arrive_under_every_outcome():
    """Each probability-1 path, flown by hand under each combination of outcomes, arrives."""
    flown = 0
    for family, seed in CASES:
        inst, rel = case(family, seed)
        for point in solve(inst, "label", "prob1", problem=3, reliability=rel).front:
            assert every_outcome_arrives(inst, point.path, rel.cap)
            flown += 1
    assert flown


def line(kinds, unreliable, gaps):
    """Points on the x axis: A, the given kinds at the given gaps, then B (limits 10)."""
    xs = np.cumsum([0.0, *gaps]).tolist()
    points = [(k, x, 0.0, 0.0) for k, x in zip([S, *kinds, E], xs)]
    params = Parameters(alpha1=10, alpha2=10, beta1=10, beta2=10, theta=10, delta=1.0)
    return make_instance(points, params, [False, *unreliable, False])


def test_an_instance_without_certain_paths():
    """A -6-> V (unreliable) -3-> H -3-> B: a failure at V leaves v = 5 and B sees 11."""
    inst = line([V, H], [True, False], [6, 3, 3])
    assert not every_outcome_arrives(inst, [0, 1, 2, 3], REL.cap)
    for method in METHODS:
        res = solve(inst, method, "prob1", problem=3, reliability=REL)
        assert res.status is Status.INFEASIBLE and not res.front
        assert "every unreliable correction fails" in res.reason
    # With the cap at 3 a failure leaves v = 3 and B sees 9: certain.
    res = solve(inst, "label", "prob1", problem=3, reliability=Reliability(0.8, 3.0))
    assert [p.path for p in res.front] == [(0, 1, 2, 3)]


BOUNDARY_SEEDS = range(30)


@pytest.mark.parametrize("seed", BOUNDARY_SEEDS)
def test_certain_front_on_boundary_instances(seed):
    """Where the all-fail flight meets a limit or the cap to the ulp, both match the oracle."""
    inst = boundary_instance(seed, unreliable=0.6).instance
    rel = default_reliability(inst)
    expected = oracle.certain_front(inst, rel)
    for method in METHODS:
        res = solve(inst, method, "prob1", problem=3)
        assert res.reliability == rel
        assert res.status is (Status.OPTIMAL if expected else Status.INFEASIBLE)
        assert_same_front(pairs(res.front), expected)


def test_boundary_cases_are_not_trivial():
    """The seeds move limits both ways, have unreliable points, and certain fronts or none."""
    drawn = [boundary_instance(seed, unreliable=0.6) for seed in BOUNDARY_SEEDS]
    assert {b.side for b in drawn} == {-1, 0, 1}
    assert all(b.instance.unreliable.any() for b in drawn)
    fronts = [oracle.certain_front(b.instance, default_reliability(b.instance)) for b in drawn]
    assert any(fronts) and not all(fronts)


D1_CERTAIN = [(9, 104864.3839389873), (10, 104827.37725206312)]
D2_CERTAIN = [(21, 161650.4102163506)]


def test_dataset1_probability_one_front_by_both_methods(dataset1):
    """Data set 1: certainty needs 9 corrections (104864.384 m) or 10 (104827.377 m)."""
    res = solve(dataset1, "certify", "prob1", problem=3)
    assert res.status is Status.OPTIMAL
    assert res.proved_by(res.front[0]) == ["label", "outcome-label"]
    assert_same_front(pairs(res.front), D1_CERTAIN)
    # Both methods report the Problem 1 optima alike, so certify lifts them.
    optima = res.stats["problem1_optima"]
    assert [(e["corrections"], e["probability_fraction"]) for e in optima] == [
        (8, "16/25"),
        (9, "64/125"),
    ]


@pytest.mark.slow
def test_dataset2_probability_one_front_by_both_methods(dataset2):
    """Data set 2: certainty needs 21 corrections (161650.410 m), by label, by the label-setting
    over outcome distributions (no budget) and by bnb."""
    # Against 109342.281 m with 12 when every correction succeeds. The branch and bound takes
    # about 10 s to confirm it within 21 corrections; outcome-label about 0.5 s without a budget.
    label = solve(dataset2, "label", "prob1", problem=3)
    outcome = solve(dataset2, "outcome-label", "prob1", problem=3)
    bnb = solve(dataset2, "bnb", "prob1", problem=3, budget=21)
    for res in (label, outcome, bnb):
        assert res.status is Status.OPTIMAL
        assert_same_front(pairs(res.front), D2_CERTAIN)
    assert label.front[0].lower_bound == pytest.approx(109342.28060273975)


@pytest.mark.slow
def test_dataset2_probability_one_front_by_the_all_fail_milp(dataset2):
    """The all-fail big-M MILP on HiGHS (about 13 s) gives 21 corrections and 161650.410 m."""
    res = solve(dataset2, "milp", "prob1", problem=3)
    assert res.status is Status.OPTIMAL and res.proved_by(res.front[0]) == ["milp"]
    assert_same_front(pairs(res.front), D2_CERTAIN)
    assert res.stats["backend"] == "highs" and res.stats["solves"] >= 2


@pytest.mark.parametrize("backend", BACKENDS)
def test_the_all_fail_milp_on_every_backend(backend):
    """Every backend solves the all-fail MILP to the oracle's probability-1 front."""
    inst, rel = case("loose", 2)
    expected = certain(outcomes("loose", 2))
    assert expected
    res = solve(inst, "milp", "prob1", problem=3, reliability=rel, backend=backend)
    assert res.status is Status.OPTIMAL and res.stats["backend"] == backend
    assert_same_front(pairs(res.front), expected)


@pytest.mark.parametrize(("family", "seed"), CASES[:6])
def test_the_milp_sweep_reports_problem_3_points(family, seed):
    """The all-fail MILP's steps carry the points proved so far as Problem 3 points (each
    checked with its exact probability 1), the last step the whole front."""
    inst, rel = case(family, seed)
    steps = []
    res = solve(inst, "milp", "prob1", problem=3, reliability=rel, on_step=steps.append)
    if not res.front:
        assert all(not s.points for s in steps)
        return
    assert steps[-1].exact and steps[0].points == ()
    assert [(p.corrections, p.path) for p in steps[-1].points] == [
        (p.corrections, p.path) for p in res.front
    ]
    for s in steps:
        for p in s.points:
            assert p.report.problem == 3 and p.report.exact_probability == 1
            assert p.probability_bound == 1.0 and p.lower_bound is not None
