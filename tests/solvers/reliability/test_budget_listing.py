"""Tests of the budget listing: it lists exactly the oracle's paths within the budget, gives the
oracle's answers for both goals, and stops on its path and time limits."""

from fractions import Fraction

import pytest

from uavplan.solvers import Stop, enumerate_budget

import oracle
from unreliable import assert_same, case, outcomes


def values_of(found):
    return [(f.probability, f.corrections, f.length) for f in found]


@pytest.mark.parametrize(
    ("family", "seed"), [("loose", 2), ("loose", 5), ("tight", 6), ("tight", 7)]
)
def test_the_listing_is_the_oracles_within_each_budget(family, seed):
    """At each budget it arrives once per oracle path within it, with the oracle's answers."""
    inst, rel = case(family, seed)
    values = outcomes(family, seed)
    ks = sorted({k for _, k, _ in values})
    for budget in range(ks[0] - 1, ks[-1] + 1):
        within = [v for v in values if v[1] <= budget]
        best = enumerate_budget(inst, rel, budget)
        assert best.stop is Stop.COMPLETE and best.complete and best.reason is None
        assert best.stats.arrivals == len(within)
        assert_same(values_of(best.points), [oracle.most_probable(values, budget)] * bool(within))
        assert best.bound == max((p for p, _, _ in within), default=Fraction(0))
        front = enumerate_budget(inst, rel, budget, goal="front")
        assert_same(values_of(front.points), oracle.tradeoff(values, budget))


def test_a_path_limit_stops_the_listing_with_bound_1():
    """After max_paths arrivals the listing stops, WORK_LIMIT, claiming only the bound 1."""
    inst, rel = case("loose", 2)
    raw = enumerate_budget(inst, rel, 8, goal="front", max_paths=3)
    assert raw.stop is Stop.WORK_LIMIT and not raw.complete
    assert raw.reason == "path limit 3 reached" and raw.stats.arrivals == 3
    assert raw.points and raw.bound == 1


def test_a_time_limit_stops_the_listing():
    """A time limit that has passed before the first path stops the listing, TIME_LIMIT."""
    inst, rel = case("loose", 2)
    raw = enumerate_budget(inst, rel, 8, time_limit=1e-9)
    assert raw.stop is Stop.TIME_LIMIT and raw.reason == "time limit reached"
    assert raw.points == [] and raw.bound == 1
