"""Tests of Problem 2's label enumeration: the brute-force oracle, boundary instances, data set 1,
the label limit and the cost-to-go bounds."""

import pytest

from uavplan.model import Turning
from uavplan.solvers import Status, Stop, solve, turning_front

import oracle
from boundary import boundary_instance
from helpers import random_instance
from turnings import CASES, TURNINGS, assert_same_front, case_id, pairs, small

IDS = [case_id(c) for c in CASES]

# Data set 1's Problem 2 front under the default turning (radius 200 m, free heading): what
# label and milp agree on (test_turning_front.py certifies it).
DATASET1_FLOWN = [(8, 104876.18202827507), (9, 103563.18628337327)]


@pytest.mark.parametrize(("seed", "turning"), CASES, ids=IDS)
def test_label_enumeration_equals_brute_force(seed, turning):
    """On 12-point instances the label route runs to its end with the oracle's Problem 2 front."""
    inst = small(seed)
    raw = turning_front(inst, turning)
    assert raw.stop is Stop.COMPLETE and raw.complete
    assert_same_front(pairs(raw.points), oracle.front(inst, turning))


# Most of the 12-point instances above have no path at all; on these denser ones every seed
# has a Problem 1 front, and all but one (seed 1 in the paper's model) a Problem 2 front.
DENSE = [(seed, turning) for seed in (1, 3, 8) for turning in TURNINGS]


def dense(seed):
    """A 12-point instance in a narrow band of a smaller square: paths are plentiful."""
    return random_instance(seed, n=10, size=40_000.0, width=0.3)


@pytest.mark.parametrize(("seed", "turning"), DENSE, ids=[case_id(c) for c in DENSE])
def test_label_enumeration_equals_brute_force_on_denser_instances(seed, turning):
    """On 12-point instances with many paths the label route gives the oracle's front."""
    inst = dense(seed)
    expected = oracle.front(inst, turning)
    raw = turning_front(inst, turning)
    assert raw.complete and (expected or (seed, turning.model) == (1, "paper"))
    assert_same_front(pairs(raw.points), expected)


def test_brute_force_cases_are_not_trivial():
    """Turning changes some front, empties a feasible one and leaves one needing 3+ corrections."""
    changed = emptied = deep = False
    straight = {seed: oracle.front(small(seed)) for seed in {s for s, _ in CASES}}
    for seed, turning in CASES:
        turned = oracle.front(small(seed), turning)
        changed |= [k for k, _ in straight[seed]] != [k for k, _ in turned]
        emptied |= bool(straight[seed]) and not turned
        deep |= bool(turned) and turned[0][0] >= 3
    assert changed and emptied and deep


BOUNDARY_SEEDS = range(30)


@pytest.mark.parametrize("seed", BOUNDARY_SEEDS)
def test_label_route_on_boundary_instances(seed):
    """Where the drawn path meets a limit to the ulp, the label route gives the oracle's front."""
    turning = Turning()
    inst = boundary_instance(seed, turning=turning).instance
    expected = oracle.front(inst, turning)
    res = solve(inst, "label", problem=2, turning=turning)
    assert res.status is (Status.OPTIMAL if expected else Status.INFEASIBLE)
    assert_same_front(pairs(res.front), expected)


def test_boundary_cases_are_not_trivial():
    """The boundary seeds move limits both ways and give both empty and non-empty fronts."""
    turning = Turning()
    drawn = [boundary_instance(seed, turning=turning) for seed in BOUNDARY_SEEDS]
    assert {b.side for b in drawn} == {-1, 0, 1}
    fronts = [oracle.front(b.instance, turning) for b in drawn]
    assert any(fronts) and not all(fronts)
    # A limit moved one ulp away from the drawn path keeps it feasible: its front is not empty.
    assert all(f for b, f in zip(drawn, fronts) if b.side >= 0)


def test_label_route_on_dataset1(dataset1):
    """The label route gives data set 1's flown front, sequences counted cumulatively."""
    res = solve(dataset1, "label", problem=2)
    assert res.status is Status.OPTIMAL and res.method == "label"
    assert_same_front(pairs(res.front), DATASET1_FLOWN)
    counts = [p.sequences for p in res.front]
    assert counts == sorted(counts) and counts[0] >= 1


def test_a_label_limit_gives_feasible_points_bounded_by_the_relaxation(dataset1):
    """Stopped by max_labels, the known paths come back FEASIBLE, each bounded by Problem 1."""
    raw = turning_front(dataset1, Turning(), max_labels=10)
    assert raw.stop is Stop.WORK_LIMIT and not raw.complete
    res = solve(dataset1, "label", problem=2, max_labels=10)
    assert res.status is Status.FEASIBLE and "more than 10 labels" in res.reason
    assert res.front
    for p in res.front:
        assert p.status is Status.FEASIBLE and res.proved_by(p) == []
        assert p.bound == p.lower_bound and p.gap > 0


@pytest.mark.parametrize(("seed", "turning"), CASES[::3], ids=IDS[::3])
def test_cost_to_go_changes_the_work_not_the_front(seed, turning):
    """With the cost-to-go bounds off, the front is the same and no fewer labels are needed."""
    inst = small(seed)
    on, off = turning_front(inst, turning), turning_front(inst, turning, cost_to_go=False)
    assert on.complete and off.complete
    assert_same_front(pairs(on.points), pairs(off.points))
    assert on.stats.labels <= off.stats.labels


def test_cost_to_go_saves_labels_on_dataset2(dataset2):
    """On data set 2 the cost-to-go bounds cut labels the chord bound alone keeps."""
    turning = Turning()
    on = turning_front(dataset2, turning)
    off = turning_front(dataset2, turning, cost_to_go=False)
    assert_same_front(pairs(on.points), pairs(off.points))
    assert on.stats.cost_to_go_suffixes > 0 and off.stats.cost_to_go_suffixes == 0
    assert on.stats.labels < off.stats.labels
