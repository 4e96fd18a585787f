"""Tests of the candidate arcs: the error rule's filter over every pair or the k-d tree's, their
CSR layout, the shortest-path and breadth-first bounds (numpy's or scipy's, the same to the
bit), and the reachability message."""

import math

import numpy as np
import pytest
from scipy.sparse.csgraph import dijkstra

from uavplan.model import Kind, Parameters, leg_lengths, load, reachability_issue
from uavplan.model import arcs as arcs_module
from uavplan.model.arcs import CandidateArcs
from uavplan.model.zones import Cylinder, Sphere

from helpers import E, S, V, make_instance, random_instance


def expected_arcs(inst):
    """Every ordered pair ``(i, j)``, ``i`` not B and ``j`` not A, whose leg alone fits j's
    limits: ``delta * d`` at most both limits of a correction point, below theta at B."""
    n, prm = inst.n, inst.params
    i, j = np.meshgrid(np.arange(n), np.arange(n), indexing="ij")
    i, j = i.ravel(), j.ravel()
    e = prm.delta * leg_lengths(inst.coords[i], inst.coords[j])
    fits = np.zeros(e.size, dtype=bool)
    for kind in (Kind.VERTICAL, Kind.HORIZONTAL, Kind.END):
        lv, lh = prm.limits(kind)
        at = inst.kinds[j] == kind
        fits[at] = (
            (e[at] < lv) & (e[at] < lh) if kind is Kind.END else (e[at] <= lv) & (e[at] <= lh)
        )
    keep = (i != j) & (i != inst.end) & fits
    return set(zip(i[keep].tolist(), j[keep].tolist()))


@pytest.mark.parametrize("small", [True, False], ids=["all-pairs", "k-d-tree"])
@pytest.mark.parametrize("seed", [1, 2, 3])
def test_arcs_equal_a_brute_force_scan(seed, small, monkeypatch):
    """Both routes (every pair measured, or the k-d tree's neighbours) find exactly the pairs a
    full scan keeps, with leg_lengths' lengths."""
    monkeypatch.setattr(arcs_module, "SMALL", 1024 if small else 0)
    inst = random_instance(seed, n=60)
    arcs = CandidateArcs.build(inst)
    found = set(zip(arcs.tails.tolist(), arcs.heads.tolist()))
    assert found == expected_arcs(inst)
    np.testing.assert_array_equal(
        arcs.lengths, leg_lengths(inst.coords[arcs.tails], inst.coords[arcs.heads])
    )
    assert np.all(np.diff(arcs.tails) >= 0)


def test_distance_to_end_is_a_lower_bound(dataset1):
    """The backward bound is a shortest path over the arcs, never below the straight line."""
    arcs = dataset1.arcs
    straight = leg_lengths(dataset1.coords, dataset1.coords[dataset1.end])
    lb = arcs.distance_to_end
    finite = np.isfinite(lb)
    assert np.all(lb[finite] >= straight[finite] - 1e-6)
    np.testing.assert_allclose(lb, dijkstra(arcs.matrix.T, indices=arcs.end))
    assert lb[dataset1.end] == 0.0 and np.isfinite(lb[dataset1.start])


def test_the_hand_worked_arcs_and_their_csr_layout(five):
    """The five-point instance has the nine arcs worked out by hand, laid out by tail."""
    arcs = five.arcs
    assert arcs.count == 9 and (arcs.start, arcs.end) == (0, 4)
    assert arcs.indptr.tolist() == [0, 2, 4, 7, 9, 9]
    assert arcs.tails.tolist() == [0, 0, 1, 1, 2, 2, 2, 3, 3]
    assert arcs.heads.tolist() == [1, 3, 2, 4, 1, 3, 4, 2, 4]
    assert arcs.lengths.tolist() == [3.0, 4.0, 4.0, 5.0, 4.0, 3.0, 3.0, 3.0, 6.0]
    assert arcs.heads[arcs.out(2)].tolist() == [1, 3, 4] and arcs.out(4) == slice(9, 9)
    assert arcs.matrix.toarray()[2].tolist() == [0.0, 4.0, 0.0, 3.0, 3.0]
    for name in ("indptr", "heads", "lengths", "tails"):
        assert not getattr(arcs, name).flags.writeable, name


def test_the_hand_worked_bounds(five):
    """Distances and fewest corrections from A and to B are those worked out by hand."""
    arcs = five.arcs
    assert arcs.distance_to_end.tolist() == [8.0, 5.0, 3.0, 6.0, 0.0]
    assert arcs.distance_from_start.tolist() == [0.0, 3.0, 7.0, 4.0, 8.0]
    assert arcs.corrections_from_start.tolist() == [0.0, 1.0, 2.0, 1.0, 2.0]
    assert arcs.corrections_to_end.tolist() == [1.0, 0.0, 0.0, 0.0, 0.0]


def test_unreachable_rows_have_infinite_bounds():
    """A point no arc reaches or leaves toward B has infinite distance and corrections."""
    points = [(S, 0, 0, 0), (V, 3, 0, 0), (V, 100, 0, 0), (E, 6, 0, 0)]
    arcs = make_instance(points).arcs
    assert math.isinf(arcs.distance_to_end[2]) and math.isinf(arcs.distance_from_start[2])
    assert math.isinf(arcs.corrections_to_end[2])


# delta * d and d <= limit / delta disagree at these legs (the quotient rounds on its own).
KEPT_BEYOND = (0.0013, 20.0, 15384.615384615387)  # delta * d == 20.0, d > 20 / delta
DROPPED_WITHIN = (0.003, 25.0, 8333.333333333334)  # d == 25 / delta, delta * d > 25


@pytest.mark.parametrize(("case", "kept"), [(KEPT_BEYOND, True), (DROPPED_WITHIN, False)])
def test_the_rule_not_max_leg_decides_an_arc(case, kept):
    """Where d <= max_leg and the rule disagree, the rule decides whether a leg is an arc."""
    delta, limit, d = case
    params = Parameters(alpha1=limit, alpha2=limit, beta1=1, beta2=1, theta=1, delta=delta)
    inst = make_instance([(S, 0, 0, 0), (V, d, 0, 0), (E, d, 0.5, 0)], params)
    assert (d > params.max_leg(Kind.VERTICAL)) == kept
    assert ((delta * d) <= limit) == kept
    assert ((0, 1) in set(zip(inst.arcs.tails.tolist(), inst.arcs.heads.tolist()))) == kept


def test_the_build_is_the_instances_cached_arcs(five):
    """instance.arcs is built once; building again gives the same arcs."""
    again = CandidateArcs.build(five)
    assert five.arcs is five.arcs
    np.testing.assert_array_equal(again.heads, five.arcs.heads)
    np.testing.assert_array_equal(again.indptr, five.arcs.indptr)


def test_reachability_issue(five):
    """None when a chain of arcs joins A to B; otherwise one sentence quoting max_leg per kind."""
    assert reachability_issue(five) is None
    blocked = five.with_params(Parameters(7.25, 4, 4.5, 9, theta=2.9, delta=1))
    assert reachability_issue(blocked) == (
        "A -> B is impossible under these thresholds: legs into vertical points are at most "
        "4 m, into horizontal points at most 4.5 m and into B at most 2.9 m, and no chain of "
        "such legs joins A to B"
    )


def test_leg_lengths_is_the_checkers_arithmetic():
    """leg_lengths is sqrt(dx*dx + dy*dy + dz*dz) in that order, row by row and broadcast."""
    a = np.array([[0.1, 0.2, 0.3], [1.0, 2.0, 2.0]])
    b = np.array([[0.7, -0.5, 0.9], [1.0, 2.0, 2.0]])
    dx, dy, dz = 0.7 - 0.1, -0.5 - 0.2, 0.9 - 0.3
    assert leg_lengths(a, b).tolist() == [math.sqrt(dx * dx + dy * dy + dz * dz), 0.0]
    assert leg_lengths(np.zeros(3), np.array([[3.0, 4.0, 12.0]])).tolist() == [13.0]


BOUNDS = ("distance_to_end", "distance_from_start", "corrections_from_start", "corrections_to_end")


def _zoned(seed):
    inst = random_instance(seed, n=80)
    x, y, _ = inst.coords.mean(axis=0)
    return inst.with_zones([Sphere(x, y, 0.0, 3000.0), Cylinder(x + 5000.0, y, 2000.0)])


@pytest.mark.parametrize(
    "make",
    [
        lambda: load("dataset1"),
        lambda: load("dataset2"),
        lambda: random_instance(4, n=200),
        lambda: random_instance(5, n=30, width=0.05),
        lambda: _zoned(6),
    ],
    ids=["dataset1", "dataset2", "random", "narrow", "zones"],
)
def test_the_numpy_route_gives_scipys_arcs_and_bounds_to_the_bit(make, monkeypatch):
    """Up to SMALL points, the arcs (every pair measured) and the four bounds (relaxed to their
    fixed point) are the very arrays the k-d tree and scipy's Dijkstra and breadth-first
    searches give, so every method that reads them answers as before."""
    inst = make()
    ours = CandidateArcs.build(inst)
    assert ours.small
    monkeypatch.setattr(arcs_module, "SMALL", 0)
    theirs = CandidateArcs.build(inst)
    assert not theirs.small
    for name in ("indptr", "heads", "lengths", "tails"):
        np.testing.assert_array_equal(getattr(ours, name), getattr(theirs, name), name)
    monkeypatch.setattr(arcs_module, "SMALL", 1024)
    mine = {name: getattr(ours, name) for name in BOUNDS}
    monkeypatch.setattr(arcs_module, "SMALL", 0)
    for name in BOUNDS:
        np.testing.assert_array_equal(mine[name], getattr(theirs, name), name)
