"""Tests of the cvxpy backend: the teaching model (Eq. 13) equals the matrix model."""

import math

import pytest
from numpy.testing import assert_allclose

from uavplan.model.formulation import build_milp
from uavplan.solvers import SolveRequest, make_backend

from helpers import random_instance

cp = pytest.importorskip("cvxpy")


@pytest.mark.parametrize("seed", [1, 4, 9])
def test_teaching_model_equals_the_matrix_model(seed):
    """The Eq. 13 cvxpy model and the big-M matrix model (cvxpy and HiGHS) share each optimum."""
    from uavplan.solvers.milp.backends.cvxpy_model import Eq13, MatrixModel

    inst = random_instance(seed)
    data = build_milp(inst, "big-m")
    teach, matrix = Eq13(inst), MatrixModel(data)
    highs = make_backend("highs", inst, data)
    for weights, eps in (((1.0, 0.0), math.inf), ((0.0, 1.0), math.inf), ((1.0, 0.0), 4)):
        values = []
        for model in (teach, matrix):
            model.w_L.value, model.w_K.value = weights
            model.eps.value = 1e15 if math.isinf(eps) else eps
            model.problem.solve(solver=cp.HIGHS)
            values.append(model.problem.value if model.problem.status == "optimal" else math.inf)
        s = highs.solve(SolveRequest(weights=weights, max_corrections=eps))
        values.append(s.objective if s.status.value == "optimal" else math.inf)
        assert_allclose(values, values[0], rtol=1e-9)


def test_a_cut_rebuilds_the_problem_and_keeps_its_parameters():
    """add_no_good adds one constraint to the teaching model and the parameters carry over."""
    from uavplan.solvers.milp.backends.cvxpy_model import Eq13

    inst = random_instance(2, n=14)
    model = Eq13(inst)
    before = len(model.problem.constraints)
    model.add_no_good([0, 1])
    assert len(model.problem.constraints) == before + 1
    assert model.w_L in model.problem.parameters()
