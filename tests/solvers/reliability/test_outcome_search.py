"""Tests of the branch and bound over outcome distributions: its answer against the brute-force
oracle, incumbents, the node and time limits with their bounds, and the returned paths."""

from fractions import Fraction

import pytest

from uavplan.solvers import Status, Stop, branch_and_bound, solve
from uavplan.solvers.reliability.goal import Found

import oracle
from unreliable import assert_same, case, outcomes


def values_of(found):
    return [(f.probability, f.corrections, f.length) for f in found]


@pytest.mark.parametrize(
    ("family", "seed"), [("loose", 1), ("loose", 6), ("tight", 2), ("tight", 6)]
)
def test_incumbents_only_prune(family, seed):
    """Its own answers as incumbents change nothing but the work; one over the budget is ignored."""
    inst, rel = case(family, seed)
    values = outcomes(family, seed)
    budget = max(k for _, k, _ in values)
    for goal, expected in (
        ("lexicographic", [oracle.most_probable(values, budget)]),
        ("front", oracle.tradeoff(values, budget)),
    ):
        plain = branch_and_bound(inst, rel, budget, goal=goal)
        assert plain.stop is Stop.COMPLETE and plain.reason is None
        assert_same(values_of(plain.points), expected)
        assert plain.bound == max(p for p, _, _ in expected)
        over = Found(Fraction(1), budget + 1, 1.0, (inst.start, inst.end))
        warm = branch_and_bound(inst, rel, budget, goal=goal, incumbents=[*plain.points, over])
        assert values_of(warm.points) == values_of(plain.points)
        assert warm.stats.nodes <= plain.stats.nodes


def test_a_node_limit_gives_a_feasible_path_and_a_valid_bound():
    """Stopped by max_nodes the best path is FEASIBLE, its bound at least the oracle's optimum."""
    inst, rel = case("tight", 6)
    best = oracle.most_probable(oracle.outcomes(inst, rel), 5)
    assert best[0] == Fraction(24, 25)
    raw = branch_and_bound(inst, rel, 5, max_nodes=2)
    assert raw.stop is Stop.WORK_LIMIT and not raw.complete
    assert raw.reason == "node limit 2 reached" and raw.bound >= best[0]
    res = solve(inst, "bnb", "max-probability", problem=3, reliability=rel, budget=5, max_nodes=2)
    assert res.status is Status.FEASIBLE and res.front and "node limit" in res.reason
    point = res.front[0]
    assert point.status is Status.FEASIBLE and res.proved_by(point) == []
    assert point.probability <= float(best[0]) <= point.probability_bound


def test_a_time_limit_stops_with_the_bound_of_the_open_nodes():
    """Stopped by its time limit before any child, the search is TIME_LIMIT with bound 1."""
    inst, rel = case("loose", 1)
    raw = branch_and_bound(inst, rel, None, goal="front", time_limit=1e-9)
    assert raw.stop is Stop.TIME_LIMIT and raw.reason == "time limit reached"
    assert raw.points == [] and raw.bound == 1


def test_probabilities_never_rise_along_returned_paths():
    """Along each tradeoff path the mass still flying never rises, and ends at its probability."""
    inst, rel = case("loose", 6)
    res = solve(inst, "bnb", "tradeoff", problem=3, reliability=rel, budget=9)
    assert res.front
    for point in res.front:
        arriving = [leg.arriving for leg in point.report.legs]
        assert all(0 <= b <= a <= 1 for a, b in zip(arriving, arriving[1:]))
        assert 0 < point.probability <= arriving[-1]


@pytest.mark.parametrize(("family", "seed"), [("loose", 1), ("tight", 2), ("tight", 6)])
def test_with_and_without_dominance_equal_brute_force(family, seed):
    """The plain enumeration (dominance off, the baseline) and the search with dominance and
    its elementarity relaxation (revisits allowed but for critical points) give the oracle's
    front at every budget, on elementary paths."""
    inst, rel = case(family, seed)
    values = outcomes(family, seed)
    for budget in sorted({k for _, k, _ in values}):
        plain = branch_and_bound(inst, rel, budget, goal="front", dominance=False)
        fast = branch_and_bound(inst, rel, budget, goal="front")
        for raw in (plain, fast):
            assert raw.complete
            assert_same(
                sorted(values_of(raw.points), key=lambda v: (v[1], -v[0], v[2])),
                oracle.tradeoff(values, budget),
            )
            assert all(len(set(f.rows)) == len(f.rows) for f in raw.points)
