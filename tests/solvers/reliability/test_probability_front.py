"""Tests of Problem 3 by outcome-label, bnb and enumerate through solve: prob1, max-probability
and tradeoff against the brute-force oracle and on boundary instances, budgets, the data sets
and limits."""

from fractions import Fraction

import numpy as np
import pytest

from uavplan.model import Parameters, Reliability, default_reliability
from uavplan.solvers import Status, same_length, solve

import oracle
from boundary import boundary_instance
from helpers import E, H, S, V, make_instance
from unreliable import CASES, REL, assert_same, case, outcomes

SEARCHES = ("outcome-label", "bnb", "enumerate")
CERTAIN = ("bnb", "outcome-label")


def triples(result):
    return [(p.report.exact_probability, p.corrections, p.length) for p in result.front]


def test_brute_force_cases_are_not_trivial():
    """The cases include no path, no certain path, and fronts where corrections buy probability."""
    counts = [outcomes(family, seed) for family, seed in CASES]
    assert sum(not c for c in counts) == 1  # one instance with no path at all
    counts = [c for c in counts if c]
    certain = [sum(p == 1 for p, _, _ in c) for c in counts]
    assert 0 in certain and sum(c > 0 for c in certain) >= 6
    assert min(sum(0 < p < 1 for p, _, _ in c) for c in counts) >= 5
    fronts = [oracle.tradeoff(c, max(k for _, k, _ in c)) for c in counts]
    # fronts where more corrections buy probability, up to three points
    assert sum(len({k for _, k, _ in f}) >= 2 and f[0][0] < f[-1][0] for f in fronts) >= 3
    assert max(len(f) for f in fronts) == 3


@pytest.mark.parametrize("method", CERTAIN)
@pytest.mark.parametrize(("family", "seed"), CASES)
def test_probability_one_front_by_bnb_equals_brute_force(family, seed, method):
    """Each search with floor 1 gives the oracle's probability-1 front, or none."""
    inst, rel = case(family, seed)
    values = outcomes(family, seed)
    expected = oracle.certain_front(inst, rel)
    res = solve(inst, method, "prob1", problem=3, reliability=rel)
    got = [(p.corrections, p.length) for p in res.front]
    assert [k for k, _ in got] == [k for k, _ in expected]
    assert all(same_length(a[1], b[1]) for a, b in zip(got, expected))
    if expected:
        assert res.status is Status.OPTIMAL and all(p.probability == 1.0 for p in res.front)
    else:
        assert res.status is Status.INFEASIBLE
        assert ("probability 1" if values else "impossible") in res.reason


@pytest.mark.parametrize(("family", "seed"), CASES)
def test_maximum_probability_equals_brute_force(family, seed):
    """At every budget both searches give the oracle's likeliest, then fewest, then shortest."""
    inst, rel = case(family, seed)
    values = outcomes(family, seed)
    if not values:
        for method in SEARCHES:
            res = solve(inst, method, "max-probability", problem=3, reliability=rel)
            assert res.status is Status.INFEASIBLE and not res.front
        return
    ks = sorted({k for _, k, _ in values})
    for budget in range(ks[0], ks[-1] + 1):
        expected = oracle.most_probable(values, budget)
        for method in SEARCHES:
            res = solve(inst, method, "max-probability", problem=3, reliability=rel, budget=budget)
            assert res.status is Status.OPTIMAL and res.stats["budget"] == budget
            assert_same(triples(res), [expected])


@pytest.mark.parametrize(("family", "seed"), CASES)
def test_tradeoff_front_equals_brute_force(family, seed):
    """At the default and the largest budget both searches give the oracle's tradeoff front."""
    inst, rel = case(family, seed)
    values = outcomes(family, seed)
    if not values:
        res = solve(inst, "bnb", "tradeoff", problem=3, reliability=rel)
        assert res.status is Status.INFEASIBLE and not res.front
        return
    largest = max(k for _, k, _ in values)
    for budget in (None, largest):
        for method in SEARCHES:
            res = solve(inst, method, "tradeoff", problem=3, reliability=rel, budget=budget)
            used = res.stats["budget"]
            assert res.status is Status.OPTIMAL
            assert_same(triples(res), oracle.tradeoff(values, used))
        if budget is not None:
            assert used == largest
        elif any(p == 1 for p, _, _ in values):
            # The default runs from the fewest corrections to the cheapest certainty.
            assert used == min(k for p, k, _ in values if p == 1)
            assert res.stats["budget_rule"] == "the cheapest probability-1 budget"
            assert any(t[0] == 1 for t in triples(res))
        else:
            assert used == oracle.front(inst)[-1][0]
            assert res.stats["budget_rule"].startswith("no path is certain")


@pytest.mark.parametrize("seed", [1, 2, 6])
def test_other_success_probability_and_cap(seed):
    """The answers follow the model's two numbers: p = 0.5 with cap 8."""
    inst, _ = case("loose", seed)
    rel = Reliability(0.5, 8.0)
    values = oracle.outcomes(inst, rel)
    largest = max(k for _, k, _ in values)
    for method in ("bnb", "outcome-label"):
        res = solve(inst, method, "tradeoff", problem=3, reliability=rel, budget=largest)
        assert_same(triples(res), oracle.tradeoff(values, largest))
        assert res.reliability == rel


def test_success_one_is_problem_1():
    """With corrections that never fail, the probability-1 front is the Problem 1 front."""
    inst, _ = case("loose", 2)
    expected = oracle.front(inst)
    for method in CERTAIN:
        res = solve(inst, method, "prob1", problem=3, reliability=Reliability(1.0, 5.0))
        assert [k for k, _ in expected] == [p.corrections for p in res.front]
        assert all(same_length(L, p.length) for (_, L), p in zip(expected, res.front))


@pytest.mark.parametrize("method", SEARCHES)
def test_budget_below_the_fewest_corrections_is_infeasible(method):
    """A budget below the fewest corrections of any path is infeasible, with the fewest."""
    inst, _ = case("loose", 6)
    res = solve(inst, method, "max-probability", problem=3, reliability=REL, budget=1)
    assert res.status is Status.INFEASIBLE and not res.front
    assert "fewest possible is 2" in res.reason


def test_the_likeliest_path_without_certain_paths():
    """A -6-> V (unreliable) -3-> H -3-> B: no certain path, and the likeliest is 4/5."""
    prm = Parameters(alpha1=10, alpha2=10, beta1=10, beta2=10, theta=10, delta=1.0)
    points = [(S, 0, 0, 0), (V, 6, 0, 0), (H, 9, 0, 0), (E, 12, 0, 0)]
    inst = make_instance(points, prm, np.array([False, True, False, False]))
    for method in SEARCHES:
        best = solve(inst, method, "max-probability", problem=3, reliability=REL)
        assert triples(best) == [(Fraction(4, 5), 2, 12.0)]


BOUNDARY_SEEDS = range(30)


@pytest.mark.parametrize("seed", BOUNDARY_SEEDS)
def test_boundary_instances(seed):
    """On boundary instances the searches' prob1 and max-probability match the oracle."""
    # The all-fail flight of the drawn path meets a limit or the cap to the ulp.
    inst = boundary_instance(seed, unreliable=0.6).instance
    rel = default_reliability(inst)
    certain = oracle.certain_front(inst, rel)
    for method in CERTAIN:
        res = solve(inst, method, "prob1", problem=3)
        assert res.status is (Status.OPTIMAL if certain else Status.INFEASIBLE)
        assert_same(triples(res), [(Fraction(1), k, L) for k, L in certain])
    values = oracle.outcomes(inst, rel)
    ks = sorted({k for _, k, _ in values})
    for budget in range(ks[0], ks[-1] + 1) if ks else [inst.n]:
        expected = oracle.most_probable(values, budget)
        for method in SEARCHES:
            res = solve(inst, method, "max-probability", problem=3, budget=budget)
            assert res.status is (Status.OPTIMAL if expected else Status.INFEASIBLE)
            assert_same(triples(res), [expected] if expected else [])


D2_TRADEOFF_14 = [
    ("1048576/9765625", 12),
    ("262144/1953125", 13),
    ("6291456/48828125", 13),
    ("256/625", 14),
    ("16384/78125", 14),
    ("65536/390625", 14),
    ("1572864/9765625", 14),
]


@pytest.mark.parametrize(
    ("name", "budget", "expected"),
    [
        ("dataset1", None, (Fraction(16, 25), 8, 104861.06498202526)),
        ("dataset2", None, (Fraction(1048576, 9765625), 12, 109342.28060273975)),
        ("dataset2", 14, (Fraction(256, 625), 14, 126755.78639071887)),
    ],
)
def test_dataset_maximum_probability_by_both_methods(name, budget, expected, request):
    """The data sets' likeliest paths, certified by outcome-label and bnb, and by enumerate."""
    # At the fewest corrections the shortest path is the likeliest (data set 1: 0.64; data
    # set 2: 0.107); with 14 corrections data set 2 reaches 0.4096.
    inst = request.getfixturevalue(name)
    res = solve(inst, "certify", "max-probability", problem=3, budget=budget)
    assert res.status is Status.OPTIMAL
    assert res.proved_by(res.front[0]) == ["outcome-label", "bnb"]
    assert_same(triples(res), [expected])
    listed = solve(inst, "enumerate", "max-probability", problem=3, budget=budget)
    assert listed.status is Status.OPTIMAL and triples(listed) == triples(res)
    assert res.stats["budget"] == expected[1]


def test_dataset2_tradeoff_within_14_corrections_by_both_methods(dataset2):
    """Data set 2 within 14 corrections: seven non-dominated (probability, corrections) values,
    by all three searches."""
    res = solve(dataset2, "certify", "tradeoff", problem=3, budget=14)
    assert res.status is Status.OPTIMAL
    assert res.proved_by(res.front[0]) == ["outcome-label", "bnb"]
    assert [(str(p), k) for p, k, _ in triples(res)] == D2_TRADEOFF_14
    listed = solve(dataset2, "enumerate", "tradeoff", problem=3, budget=14)
    assert listed.status is Status.OPTIMAL
    assert_same(triples(listed), triples(res))


def test_dataset1_tradeoff_front(dataset1):
    """Data set 1's tradeoff front up to its cheapest certain budget, 9 corrections."""
    # The shortest path (0.64, 8), and at 9 corrections certainty (104864.4 m), 0.8
    # (104065.9 m) or the shortest, 0.512 (103516.9 m).
    res = solve(dataset1, "bnb", "tradeoff", problem=3)
    assert res.stats["budget"] == 9 and res.status is Status.OPTIMAL
    assert [(str(p), k, round(L, 3)) for p, k, L in triples(res)] == [
        ("16/25", 8, 104861.065),
        ("1", 9, 104864.384),
        ("4/5", 9, 104065.882),
        ("64/125", 9, 103516.886),
    ]


def test_a_time_limit_gives_feasible_points_and_their_bound(dataset2):
    """Stopped by a time limit, the points are FEASIBLE and unproved, with valid bounds."""
    # Data set 2's tradeoff within 21 corrections takes minutes; this stops it after 2 s.
    res = solve(dataset2, "bnb", "tradeoff", problem=3, time_limit=2.0)
    assert res.status is Status.TIME_LIMIT and "time limit" in res.reason
    assert res.stats["budget"] == 21 and not res.stats["complete"]
    assert res.front and all(p.status is Status.FEASIBLE for p in res.front)
    assert all(p.probability <= p.probability_bound <= 1.0 for p in res.front)
    assert all(res.proved_by(p) == [] for p in res.front)
    assert res.front[0].bound <= res.front[0].length  # the Problem 1 optimum at its budget
