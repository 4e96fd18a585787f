"""Tests of the SCIP backend through OR-Tools MathOpt: its model proto, and hints."""

import numpy as np
import pytest

from uavplan.model.formulation import build_milp
from uavplan.solvers import SolveRequest, label_front, make_backend
from uavplan.solvers.status import Status

from helpers import random_instance

pytest.importorskip("ortools")


def test_the_model_proto_is_the_matrix():
    """The MathOpt proto has the matrix's columns, rows, bounds and coefficients."""
    from uavplan.solvers.milp.backends.scip import model_proto

    inst = random_instance(4)
    data = build_milp(inst, "arc-flow")
    proto = model_proto(data)
    assert len(proto.variables.ids) == data.shape[1]
    assert len(proto.linear_constraints.ids) == data.shape[0]
    assert list(proto.variables.integers) == data.integrality.tolist()
    assert len(proto.linear_constraint_matrix.coefficients) == int(
        np.count_nonzero(data.matrix.data)
    )


def test_a_hint_from_the_optimum_is_kept():
    """With the optimum as a hint and a cutoff just above it, SCIP returns that optimum."""
    inst = random_instance(9)
    data = build_milp(inst, "big-m")
    k, length, rows = label_front(inst).points[-1]
    start = data.solution(inst, inst.ids_of(rows))
    s = make_backend("ortools-scip", inst, data).solve(
        SolveRequest(weights=(1.0, 0.0), start=start, cutoff=length + 1.0)
    )
    assert s.status is Status.OPTIMAL and s.objective == pytest.approx(length, rel=1e-9)


def test_many_no_good_rows_can_be_added():
    """Each no-good row gets a name of its own (MathOpt refuses two rows of one name)."""
    inst = random_instance(2, n=14)
    data = build_milp(inst, "arc-flow")
    b = make_backend("ortools-scip", inst, data)
    seen = []
    for _ in range(3):
        s = b.solve(SolveRequest(weights=(1.0, 0.0)))
        rows = data.path_rows(s.x, inst.start)
        assert rows not in seen
        seen.append(rows)
        b.add_no_good(data.arc_columns(inst, rows))
