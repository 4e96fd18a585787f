"""Tests of the solver-neutral MILP data and of the HiGHS model built from it."""

import numpy as np
import pytest

from uavplan.model import check
from uavplan.model.formulation import build_milp
from uavplan.solvers import HighsMilp

from conftest import random_instance


def solution_vector(inst, data, ids):
    """The column vector of a path: its arcs, and the checker's arrival errors."""
    x = np.zeros(data.shape[1])
    arc = {
        (t, h): c for c, (t, h) in enumerate(zip(data.arc_tail.tolist(), data.arc_head.tolist()))
    }
    rows = [inst.row_of(p) for p in ids]
    for (a, b), leg in zip(zip(rows, rows[1:]), check(inst, ids).legs):
        x[arc[(a, b)]] = 1.0
        x[data.p_col[b]], x[data.q_col[b]] = leg.v, leg.h
    return x


def satisfied(data, x, tol=1e-9):
    ax = data.matrix @ x
    return bool(
        np.all(ax >= data.row_lower - tol)
        and np.all(ax <= data.row_upper + tol)
        and np.all(x >= data.col_lower - tol)
        and np.all(x <= data.col_upper + tol)
    )


def test_a_feasible_path_satisfies_every_row(dataset1):
    """The arcs and true arrival errors of a checked path are a feasible MILP solution."""
    data = build_milp(dataset1)
    path = [0, 503, 294, 91, 607, 540, 250, 340, 277, 612]
    x = solution_vector(dataset1, data, path)
    assert satisfied(data, x)
    assert data.length @ x == pytest.approx(check(dataset1, path).length, rel=1e-12)
    assert data.corrections @ x == 8
    assert data.path_rows(x, dataset1.start) == [dataset1.row_of(p) for p in path]


def test_an_error_below_the_truth_breaks_a_row(dataset1):
    """Understating one arrival error by 1e-3 units violates its propagation row."""
    data = build_milp(dataset1)
    path = [0, 503, 294, 91, 607, 540, 250, 340, 277, 612]
    x = solution_vector(dataset1, data, path)
    x[data.q_col[dataset1.row_of(91)]] -= 1e-3
    assert not satisfied(data, x)


def test_big_m_rows_are_void_for_unused_arcs(dataset2):
    """With no arc used, any errors within their bounds satisfy every error row."""
    data = build_milp(dataset2)
    rng = np.random.default_rng(0)
    x = np.zeros(data.shape[1])
    cont = ~data.integrality
    x[cont] = data.col_upper[cont] * rng.uniform(0, 1, cont.sum())
    ax = data.matrix @ x
    error_rows = np.arange(data.eps_row - 2 * data.n_arcs, data.eps_row)
    assert np.all(ax[error_rows] >= data.row_lower[error_rows] - 1e-12)


def test_same_result_twice():
    """Solving the same model twice gives the same path and length (seeded, one thread)."""
    inst = random_instance(2)
    a = HighsMilp(inst).solve("length", max_corrections=3)
    b = HighsMilp(inst).solve("length", max_corrections=3)
    assert a.status == b.status == "optimal"
    assert a.objective == b.objective
    np.testing.assert_array_equal(
        a.x[: HighsMilp(inst).data.n_arcs] > 0.5, b.x[: HighsMilp(inst).data.n_arcs] > 0.5
    )
