"""Tests of the backend interface (solvers/milp/backends/base.py) on every backend and formulation:
the known optima, warm starts, cutoffs, time limits, no-good rows and the relative gap."""

import math

import numpy as np
import pytest

from uavplan.model.formulation import build_milp
from uavplan.solvers import BACKENDS, SolveRequest, make_backend, milp_front
from uavplan.solvers.milp.backends.base import relative_gap
from uavplan.solvers.status import Status

from helpers import random_instance
from known import KNOWN_FRONTS
from milp_checks import assert_label_front, combos, installed


@pytest.mark.parametrize("backend,formulation", combos())
def test_dataset2_known_front_on_every_backend(dataset2, backend, formulation):
    """Each backend x formulation proves data set 2's known front."""
    r = milp_front(dataset2, "pareto", backend=backend, formulation=formulation)
    ((k, length, path),) = KNOWN_FRONTS["dataset2"]
    assert r.status is Status.OPTIMAL
    assert [(p.corrections, list(p.path)) for p in r.front] == [(k, path)]
    assert r.front[0].length == pytest.approx(length, rel=1e-12)


@pytest.mark.parametrize("backend,formulation", combos())
@pytest.mark.parametrize("seed", [1, 4, 9])
def test_seeded_small_fronts_on_every_backend(backend, formulation, seed):
    """On seeded 40-point instances every backend x formulation equals label-setting, cold."""
    inst = random_instance(seed)
    r = milp_front(
        inst, "pareto", backend=backend, formulation=formulation, start="none", warm="off"
    )
    assert_label_front(r, inst)


@pytest.mark.parametrize("backend,formulation", combos())
def test_warm_start_from_the_optimum_returns_it(backend, formulation):
    """Given label-setting's front as incumbents (MIP start mode), the optimum comes back."""
    inst = random_instance(9)
    r = milp_front(
        inst, "pareto", backend=backend, formulation=formulation, start="label", warm="hint"
    )
    assert_label_front(r, inst)


@pytest.mark.parametrize("backend", [pytest.param(b, marks=installed(b)) for b in BACKENDS])
def test_time_limit_gives_time_limit_and_a_valid_bound(dataset1, backend):
    """A tiny time limit stops every backend with status time_limit and a bound below optimum,
    and the driver's unproved points are feasible."""
    data = build_milp(dataset1, "big-m")
    s = make_backend(backend, dataset1, data).solve(
        SolveRequest(weights=(1.0, 0.0), max_corrections=8, time_limit=0.5)
    )
    assert s.status is Status.TIME_LIMIT
    assert s.bound <= KNOWN_FRONTS["dataset1"][0][1] * (1 + 1e-9)
    # arc-flow: arc-pair, the default, can prove the front within the limit
    r = milp_front(dataset1, "pareto", backend=backend, formulation="arc-flow", time_limit=1.0)
    assert r.status is Status.TIME_LIMIT
    assert all(p.bound <= p.length and p.status is Status.FEASIBLE for p in r.front)


@pytest.mark.parametrize("backend", [pytest.param(b, marks=installed(b)) for b in BACKENDS])
def test_a_no_good_row_removes_exactly_its_path(backend):
    """After the cut of the shortest path, the next solve returns another path, no shorter."""
    inst = random_instance(2, n=14)
    data = build_milp(inst, "arc-flow")
    b = make_backend(backend, inst, data)
    assert b.takes_no_good
    first = b.solve(SolveRequest(weights=(1.0, 0.0)))
    rows = data.path_rows(first.x, inst.start)
    b.add_no_good(data.arc_columns(inst, rows))
    second = b.solve(SolveRequest(weights=(1.0, 0.0)))
    assert data.path_rows(second.x, inst.start) != rows
    assert second.objective >= first.objective - 1e-6


@pytest.mark.parametrize("backend", [pytest.param(b, marks=installed(b)) for b in BACKENDS])
def test_a_cutoff_below_the_optimum_finds_nothing_better(backend):
    """Asking for a solution better than the optimum gives either infeasible (the cutoff as
    bound) or, as the interface allows, a solution no better than the optimum."""
    inst = random_instance(2, n=14)
    data = build_milp(inst, "arc-flow")
    b = make_backend(backend, inst, data)
    best = b.solve(SolveRequest(weights=(1.0, 0.0))).objective
    s = b.solve(SolveRequest(weights=(1.0, 0.0), cutoff=best - 1.0))
    if s.status is Status.INFEASIBLE:
        assert s.x is None and s.bound == best - 1.0
    else:
        assert s.objective >= best - 1e-6 and s.bound >= best - 1.0 - 1e-6


def test_relative_gap_is_python_mips():
    """(objective - bound) / |objective|; 0 when both agree; inf without an incumbent."""
    assert relative_gap(100.0, 90.0) == pytest.approx(0.1)
    assert relative_gap(100.0, 100.0 - 1e-8) == 0.0
    assert relative_gap(math.inf, 3.0) == math.inf
    assert np.isfinite(relative_gap(1e-20, 0.0))
