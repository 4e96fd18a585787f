"""Tests of the CP-SAT backend: its integer model is a relaxation, and its bounds are valid."""

import math

import numpy as np
import pytest

from uavplan.model.formulation import build_milp
from uavplan.solvers import SolveRequest, label_front, make_backend
from uavplan.solvers.status import Status

from helpers import random_instance

pytest.importorskip("ortools")


@pytest.mark.parametrize("seed", [1, 4])
def test_the_scaled_model_keeps_every_feasible_path(seed):
    """The true solution of every front path satisfies the scaled integer model: solving with
    that path's arcs fixed on returns it."""
    inst = random_instance(seed)
    data = build_milp(inst, "big-m")
    backend = make_backend("ortools-cpsat", inst, data)
    for _, _, rows in label_front(inst).points:
        mask = np.ones(data.n_arcs, dtype=bool)
        mask[data.arc_columns(inst, rows)] = False
        s = backend.solve(SolveRequest(weights=(1.0, 0.0), fixed_zero=mask))
        assert s.status is Status.OPTIMAL
        assert data.path_rows(s.x, inst.start) == rows


def test_the_reported_bound_is_below_the_true_optimum():
    """CP-SAT's bound, less the rounding of the scaled objective, never exceeds the optimum."""
    inst = random_instance(9)
    data = build_milp(inst, "arc-flow")
    best = label_front(inst).points[-1][1]
    s = make_backend("ortools-cpsat", inst, data).solve(SolveRequest(weights=(1.0, 0.0)))
    assert s.bound <= best + 1e-9 * best
    assert math.isclose(s.objective, best, rel_tol=1e-9)
