"""Tests of the Problem 1 cost to go G(m, r) and C(m, r): a case solved on paper, the cutoff,
and the brute-force oracle on every point and a spread of residuals."""

import dataclasses
import math

import numpy as np
import pytest
from numpy.testing import assert_array_equal

from uavplan.model import Parameters
from uavplan.solvers.labels.cost_to_go import CostToGo

import oracle
from helpers import E, H, S, V, make_instance, random_instance

# A -10-> V -10-> H -10-> B with every limit 20 and theta 25 (delta 1): A -> B (30) and
# A -> H (20 into a horizontal point, with v = 20 allowed) are legs too.
LINE = [(S, 0, 0, 0), (V, 10, 0, 0), (H, 20, 0, 0), (E, 30, 0, 0)]
PARAMS = Parameters(alpha1=20, alpha2=20, beta1=20, beta2=20, theta=25, delta=1.0)


def at(table, node, residuals):
    return table(np.full(len(residuals), node), np.asarray(residuals, dtype=float)).tolist()


def test_a_line_solved_on_paper():
    """G and C on a line, as worked out by hand (comments), at and past each tolerance."""
    # From H (v carried) only H -> B: 10 m while v + 10 < 25. From V (h carried) V -> B, 20 m
    # while h + 20 < 25, or V -> H -> B, 20 m and one correction, while h + 10 <= 20.
    inst = make_instance(LINE, PARAMS)
    length, count = CostToGo(inst), CostToGo(inst, corrections=True)
    # The strict limit at B is read as inclusive (a bound may only err low): r = 15 serves.
    assert at(length, 2, [0.0, 15.0, 15.5]) == [10.0, 10.0, math.inf]
    assert at(count, 2, [0.0, 15.0, 15.5]) == [0.0, 0.0, math.inf]
    assert at(length, 1, [0.0, 5.0, 6.0, 10.0, 10.5]) == [20.0] * 4 + [math.inf]
    assert at(count, 1, [0.0, 5.0, 6.0, 10.0, 10.5]) == [0.0, 0.0, 1.0, 1.0, math.inf]


def test_the_cutoff_drops_suffixes_no_label_can_use():
    """A suffix whose chord distance from A plus its length reaches the cutoff is dropped."""
    inst = make_instance(LINE, PARAMS)
    # From A: 10 m to V and 20 m to H, each with a 20 m or 10 m suffix: 30 m either way.
    assert at(CostToGo(inst, cutoff=30.5), 1, [0.0]) == [20.0]
    assert at(CostToGo(inst, cutoff=30.5), 2, [0.0]) == [10.0]
    assert at(CostToGo(inst, cutoff=30.0), 1, [0.0]) == [math.inf]
    assert at(CostToGo(inst, cutoff=30.0), 2, [0.0]) == [math.inf]
    assert CostToGo(inst, cutoff=30.0).size == 0


def test_no_suffix_gives_inf_everywhere():
    """Without a feasible completion from any point, every query is inf."""
    inst = make_instance(LINE, dataclasses.replace(PARAMS, theta=5.0))
    for table in (CostToGo(inst), CostToGo(inst, corrections=True)):
        assert table.size == 0
        assert_array_equal(table(np.array([1, 2]), np.array([0.0, 3.0])), [math.inf] * 2)


def completions(inst, m, residual):
    """The oracle's completions from ``m`` carrying ``residual``: ``(length, corrections)`` of
    every feasible path of a copy of ``inst`` whose A sits ``residual / delta`` from ``m``
    (so that A -> m leaves exactly that error after the correction at m), first leg to m."""
    keep = [r for r in range(inst.n) if r != inst.start]
    a = inst.coords[m] + np.array([residual / inst.params.delta, 0.0, 0.0])
    points = [(S, *a)] + [(int(inst.kinds[r]), *inst.coords[r]) for r in keep]
    moved = make_instance(points, inst.params)
    first = 1 + keep.index(m)
    return [
        (sum(leg.length for leg in r.legs[1:]), len(r.path) - 3)
        for r in oracle.every_path(moved)
        if r.path[1] == first
    ]


# The residual is the error m does not correct, and it met m's limit on arrival: at most
# alpha2 at a vertical point, beta1 at a horizontal one. These fractions of that span it.
SPREAD = (0.1, 0.35, 0.6, 0.85, 0.99)


@pytest.mark.parametrize("seed", range(4))
def test_cost_to_go_bounds_every_completion(seed):
    """G(m, r) and C(m, r) never exceed the oracle's best completion and mostly equal it."""
    inst = random_instance(seed, n=8, size=40_000.0, width=0.3)
    p = inst.params
    length, count = CostToGo(inst), CostToGo(inst, corrections=True)
    checked = exact = finite = 0
    for m in range(inst.n):
        if m in (inst.start, inst.end):
            continue
        vertical = bool(inst.kinds[m] == V)
        reach = min(p.alpha1, p.alpha2) if vertical else min(p.beta1, p.beta2)
        for r in (f * reach for f in SPREAD):
            found = completions(inst, m, r)
            want_len = min((L for L, _ in found), default=math.inf)
            want_k = min((k for _, k in found), default=math.inf)
            got_len = at(length, m, [r])[0]
            got_k = at(count, m, [r])[0]
            assert got_len <= want_len * (1 + 1e-12) and got_k <= want_k
            if math.isinf(got_len):
                assert math.isinf(want_len) and math.isinf(want_k)
            checked += 1
            finite += math.isfinite(want_len)
            exact += got_len == pytest.approx(want_len, rel=1e-12) and got_k == want_k
    assert finite  # some completions exist, so the bounds are tested where they matter
    assert exact >= 0.9 * checked  # the relaxation allows repeats, rarely useful
