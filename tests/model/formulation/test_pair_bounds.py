"""The arc-pair relaxation's bounds: never above a feasible path's, checked by brute force."""

from __future__ import annotations

from functools import cache

import numpy as np
import pytest

from uavplan.model.formulation import build_milp
from uavplan.model.formulation.pair_bounds import pair_bounds
from uavplan.solvers import label_front

from helpers import random_instance
from oracle import every_path

SMALL = [random_instance(seed, n=11, size=50_000.0, width=0.25) for seed in range(12)]
"""Small enough for the brute force, feasible about two times in three."""

MEDIUM = [random_instance(seed, n=40) for seed in range(6)]
"""Too many paths for the brute force: checked against label-setting's front."""


@cache
def _paths(k: int) -> list:
    """The brute force's feasible paths of ``SMALL[k]``."""
    return every_path(SMALL[k])


def _through(inst, report) -> np.ndarray:
    """The arc columns of a checked path."""
    data = build_milp(inst, "arc-flow")
    return data.arc_columns(inst, [inst.row_of(p) for p in report.path])


@pytest.mark.parametrize("k", range(len(SMALL)), ids=[i.name for i in SMALL])
def test_no_feasible_path_beats_the_pair_bounds(k):
    """Every path the checker accepts makes at least the bounds' corrections and length, on
    each of its arcs and over all, so no arc it flies is ruled out."""
    inst = SMALL[k]
    bounds = pair_bounds(inst)
    paths = _paths(k)
    for report in paths:
        cols = _through(inst, report)
        assert np.all(bounds.corrections[cols] <= report.corrections)
        assert np.all(bounds.length[cols] <= report.length * (1 + 1e-12))
        assert bounds.fewest <= report.corrections
        assert bounds.shortest <= report.length * (1 + 1e-12)
    if not paths:
        assert bounds.fewest >= 0


@pytest.mark.parametrize("inst", MEDIUM, ids=[i.name for i in MEDIUM])
def test_no_front_path_beats_the_pair_bounds(inst):
    """Label-setting's front paths, the ones an over-strong bound would lose first, keep
    every arc and are never beaten by the bounds."""
    bounds = pair_bounds(inst)
    points = label_front(inst).points
    for k, length, rows in points:
        cols = build_milp(inst, "arc-flow").arc_columns(inst, list(rows))
        assert np.all(bounds.corrections[cols] <= k)
        assert np.all(bounds.length[cols] <= length * (1 + 1e-12))
    if points:
        assert bounds.fewest <= points[0][0]
        assert bounds.shortest <= points[-1][1] * (1 + 1e-12)


def test_the_pair_bounds_are_tight_somewhere_and_cut_arcs():
    """On the small instances the bounds reach the fewest corrections of the brute force at
    least once and rule out arcs the node bounds keep: the property above is not vacuous."""
    tight = cut = 0
    for k, inst in enumerate(SMALL):
        bounds = pair_bounds(inst)
        paths = _paths(k)
        if paths:
            tight += bounds.fewest == min(r.corrections for r in paths)
        node = build_milp(inst, "arc-flow").arc_bounds(inst)[1]
        cut += int(np.sum(np.isinf(bounds.corrections) & np.isfinite(node)))
    assert tight > 0
    assert cut > 0


def test_the_pair_bounds_on_the_data_sets(dataset1, dataset2):
    """On both data sets the bounds are at most label-setting's fewest corrections and
    shortest length, and at least the node bounds (breadth-first search, Dijkstra)."""
    for inst in (dataset1, dataset2):
        bounds = pair_bounds(inst)
        front = label_front(inst).points
        assert bounds.fewest <= front[0][0]
        assert bounds.shortest <= front[-1][1] * (1 + 1e-12)
        assert bounds.fewest >= inst.arcs.corrections_to_end[inst.start]
        assert bounds.shortest >= inst.arcs.distance_to_end[inst.start] * (1 - 1e-12)
