"""Tests of the cost to go per correction budget: a lower bound on every Problem 1 completion
with that many corrections, and a pruning that never changes Problem 2's front."""

import itertools
import math

import numpy as np
import pytest

from uavplan.solvers import turning_front
from uavplan.solvers.labels.budget_cost_to_go import BudgetCostToGo
from uavplan.solvers.labels.cost_to_go import CostToGo

import oracle
from helpers import random_instance
from turnings import TURNINGS, assert_same_front, case_id, pairs, small

OLD = {"budgets": False, "margins": ()}
"""The label route without the budget bound and the margin paths: the baseline."""


def _completions(inst, m, r):
    """Every elementary Problem 1 completion from point m with residual r: (corrections,
    length), by brute force over the candidate arcs."""
    arcs, rule, end = inst.arcs, inst.rule, inst.end
    out = []
    vertical = rule.vertical[m]
    start_v, start_h = (0.0, r) if vertical else (r, 0.0)

    def walk(i, v, h, length, seen, c):
        for j in range(int(arcs.indptr[i]), int(arcs.indptr[i + 1])):
            b, d = int(arcs.heads[j]), float(arcs.lengths[j])
            if b in seen or b == inst.start:
                continue
            v2, h2 = rule.grow(v, d), rule.grow(h, d)
            if b == end:
                if rule.at_end(v2, h2):
                    out.append((c, length + d))
                continue
            if rule.allows_one(b, v2, h2):
                walk(b, *rule.correct_one(b, v2, h2), length + d, seen | {b}, c + 1)

    walk(m, start_v, start_h, 0.0, {m}, 0)
    return out


@pytest.mark.parametrize("seed", range(4))
def test_each_budget_bounds_every_completion_with_that_many_corrections(seed):
    """G_c(m, r) is at most every completion from (m, r) with at most c corrections, never
    below G(m, r), and does not grow with c."""
    inst = small(seed, size=40_000.0)
    table = BudgetCostToGo(inst, 12, lambda c, i: np.full(np.shape(i), math.inf))
    plain = CostToGo(inst)
    checked = 0
    for m in range(inst.n):
        if m in (inst.start, inst.end):
            continue
        for r in (0.0, 5.0, 12.0):
            found = _completions(inst, m, r)
            values = [float(table(c, np.array([m]), np.array([r]))[0]) for c in range(13)]
            assert values == sorted(values, reverse=True)
            assert values[-1] >= float(plain(np.array([m]), np.array([r]))[0]) - 1e-9
            for c in range(13):
                best = min((L for k, L in found if k <= c), default=math.inf)
                assert values[c] <= best + 1e-9
                checked += math.isfinite(best)
    assert checked > 0


HEADINGS = [(seed, turning) for seed in range(6) for turning in TURNINGS]


@pytest.mark.parametrize(("seed", "turning"), HEADINGS, ids=[case_id(c) for c in HEADINGS])
def test_the_budget_bound_changes_the_work_not_the_front(seed, turning):
    """With and without the budget bound and the margin paths, the same front on 12-point
    instances under every turning (a 3000 m radius and a set heading make headings matter)."""
    inst = random_instance(seed, n=10, size=40_000.0, width=0.3)
    new, old = turning_front(inst, turning), turning_front(inst, turning, **OLD)
    assert new.complete and old.complete
    assert_same_front(pairs(new.points), pairs(old.points))
    assert new.stats.labels <= old.stats.labels


@pytest.mark.parametrize("seed", [1, 3, 8])
def test_the_budget_bound_keeps_the_oracles_front_when_headings_matter(seed):
    """Under a 3000 m radius on a 25 km square (turns of the size of the legs), the oracle's
    front."""
    inst = random_instance(seed, n=10, size=25_000.0, width=0.3)
    turning = TURNINGS[1]
    raw = turning_front(inst, turning)
    assert raw.complete
    assert_same_front(pairs(raw.points), oracle.front(inst, turning))


def test_the_budget_bound_keeps_the_data_sets_fronts(dataset1, dataset2):
    """On data set 1 and 2 the same fronts as without the budget bound (data set 2 in both
    turning models), and fewer labels on data set 1."""
    cases = [(dataset1, TURNINGS[0]), (dataset2, TURNINGS[0]), (dataset2, TURNINGS[3])]
    for inst, turning in cases:
        new, old = turning_front(inst, turning), turning_front(inst, turning, **OLD)
        assert new.complete and old.complete
        assert_same_front(pairs(new.points), pairs(old.points))
        assert new.stats.labels <= old.stats.labels
    new, old = turning_front(dataset1, TURNINGS[0]), turning_front(dataset1, TURNINGS[0], **OLD)
    assert [k for k, _ in pairs(new.points)] == [8, 9]
    assert new.stats.labels < old.stats.labels


def test_brute_force_completions_are_not_trivial():
    """The completions the bound is held to exist at several budgets."""
    inst = small(0, size=40_000.0)
    counts = {
        k
        for m, r in itertools.product(range(inst.n), (0.0,))
        if m not in (inst.start, inst.end)
        for k, _ in _completions(inst, m, r)
    }
    assert len(counts) >= 2
