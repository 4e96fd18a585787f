"""Tests of Problem 2's MILP enumeration: the brute-force oracle, boundary instances, every
backend, and the sequence limit (the no-good cut itself is a backend test)."""

import pytest

from uavplan.model import Turning
from uavplan.solvers import BACKENDS, Status, Stop, milp_turning_front, solve

import oracle
from boundary import boundary_instance
from turnings import CASES, assert_same_front, case_id, pairs, small

# A set heading and the paper's model widen the band between the Problem 1 and Problem 2
# optima, so the enumeration examines many more sequences; on seed 3, the one instance with a
# Problem 1 path, that takes a minute or two (one MILP solve per sequence): those run as slow.
MILP_CASES = [
    pytest.param(*c, marks=pytest.mark.slow, id=case_id(c))
    if c[0] == 3 and (c[1].heading or c[1].model == "paper")
    else pytest.param(*c, id=case_id(c))
    for c in CASES
]


@pytest.mark.parametrize(("seed", "turning"), MILP_CASES)
def test_milp_enumeration_equals_brute_force(seed, turning):
    """On 12-point instances the no-good MILP route ends with the oracle's Problem 2 front."""
    inst = small(seed)
    raw = milp_turning_front(inst, turning)
    assert raw.stop is Stop.COMPLETE and raw.complete
    assert_same_front(pairs(raw.points), oracle.front(inst, turning))


@pytest.mark.parametrize("seed", range(30))
def test_milp_route_on_boundary_instances(seed):
    """Where the drawn path meets a limit to the ulp, the MILP route gives the oracle's front."""
    turning = Turning()
    inst = boundary_instance(seed, turning=turning).instance
    expected = oracle.front(inst, turning)
    res = solve(inst, "milp", problem=2, turning=turning)
    assert res.status is (Status.OPTIMAL if expected else Status.INFEASIBLE)
    assert_same_front(pairs(res.front), expected)


@pytest.mark.parametrize("backend", BACKENDS)
def test_every_backend_gives_the_oracle_front(backend):
    """The MILP route runs on each backend (all take no-good cuts) to the oracle's front."""
    inst, turning = small(3), Turning(radius=3000.0)
    expected = oracle.front(inst, turning)
    assert expected  # a front to find, not an infeasibility every backend agrees on
    res = solve(inst, "milp", problem=2, turning=turning, backend=backend)
    assert res.status is Status.OPTIMAL and res.stats["milp_solves"] >= 1
    assert_same_front(pairs(res.front), expected)


def test_a_sequence_limit_gives_feasible_points_bounded_by_the_relaxation(dataset2):
    """Stopped by max_sequences, the MILP route reports a FEASIBLE point, not an optimum."""
    raw = milp_turning_front(dataset2, Turning(), max_sequences=1)
    assert raw.stop is Stop.WORK_LIMIT and not raw.complete
    res = solve(dataset2, "milp", problem=2, max_sequences=1)
    assert res.status is Status.FEASIBLE and "more than 1 sequences" in res.reason
    (p,) = res.front
    assert p.status is Status.FEASIBLE and res.proved_by(p) == []
    assert p.bound == p.lower_bound < p.length


def test_the_sweep_reports_each_budget_with_the_points_proved(dataset1):
    """Each budget of the MILP route's sweep is reported as it starts and ends: k of at most
    n (exact at the end), the flown incumbent over the Problem 1 optimum as its bound while it
    runs, the flown optimum once it ends; the points proved so far, each checked under
    turning, are the front's first ones."""
    steps = []
    result = solve(dataset1, problem=2, method="milp", on_step=steps.append)
    assert result.status is Status.OPTIMAL and len(result.front) == 2
    final = steps[-1]
    assert final.exact and final.total == final.index == 2
    front = [(p.corrections, p.length, p.path) for p in result.front]
    for s in steps:
        assert s.budget == result.front[0].corrections + s.index - 1
        assert s.total >= final.index and s.bound <= s.incumbent
        assert [(p.corrections, p.length, p.path) for p in s.points] == front[: len(s.points)]
        assert all(p.report.feasible and p.report.problem == 2 for p in s.points)
    ended = [s for s in steps if s.ended]
    assert [len(s.points) for s in ended] == sorted(len(s.points) for s in ended)
    assert all(s.gap == 0.0 for s in ended) and len(final.points) == 2
    assert any(not s.ended and s.gap > 0 for s in steps)
