"""Tests of the HiGHS backend: repeatable solves, and MIP starts that do not end the search."""

import sys

import numpy as np
import pytest

from uavplan.model.formulation import FORMULATIONS, build_milp
from uavplan.solvers import SolveRequest, enumerate_paths, label_front, make_backend
from uavplan.solvers.status import Status

from helpers import random_instance


def test_same_result_twice():
    """Solving the same model twice gives the same path and length (seeded, one thread)."""
    inst = random_instance(2)
    data = build_milp(inst, "big-m")
    req = SolveRequest(weights=(1.0, 0.0), max_corrections=3)
    a = make_backend("highs", inst, data).solve(req)
    b = make_backend("highs", inst, data).solve(req)
    assert a.status is b.status is Status.OPTIMAL
    assert a.objective == b.objective
    np.testing.assert_array_equal(a.x[: data.n_arcs] > 0.5, b.x[: data.n_arcs] > 0.5)


@pytest.mark.parametrize("formulation", FORMULATIONS)
@pytest.mark.parametrize("seed", [1, 4, 9])
def test_a_mip_start_does_not_end_at_the_start(formulation, seed):
    """A MIP start more than 5 % above the optimum still yields the optimum on HiGHS."""
    inst = random_instance(seed)
    data = build_milp(inst, formulation)
    best = label_front(inst).points[-1][1]
    rows, worst = max(enumerate_paths(inst, best * 1.1), key=lambda p: p[1])
    assert worst > best * 1.05  # the start is far from optimal
    start = data.solution(inst, inst.ids_of(rows))
    s = make_backend("highs", inst, data).solve(SolveRequest(weights=(1.0, 0.0), start=start))
    assert s.status is Status.OPTIMAL
    assert s.objective == pytest.approx(best, rel=1e-9)


def test_quiet_stdout_silences_the_c_level_stream(processes):
    """What the solver prints to the C-level stdout inside quiet_stdout does not show (in a
    fresh process, whose stdout is a real file descriptor)."""
    code = (
        "import os\nfrom uavplan.solvers.milp.backends.highs import quiet_stdout\n"
        "with quiet_stdout():\n    os.write(1, b'banner\\n')\nprint('after')\n"
    )
    out = processes.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert out.returncode == 0 and out.stdout == "after\n"


def test_pose_sets_the_objective_the_budget_and_the_fixed_arcs():
    """pose puts a request's objective, ε and length bounds and fixed arcs on the loaded
    model, as solve then runs it."""
    inst = random_instance(2)
    data = build_milp(inst, "arc-flow")
    backend = make_backend("highs", inst, data)
    fixed = np.zeros(data.n_arcs, dtype=bool)
    fixed[:3] = True
    backend.pose(
        SolveRequest(weights=(0.5, 2.0), max_corrections=4, max_length=9e4, fixed_zero=fixed)
    )
    lp = backend.highs.getLp()
    np.testing.assert_array_equal(lp.col_cost_, 0.5 * data.length + 2.0 * data.corrections)
    assert lp.row_upper_[data.eps_row] == 4.0 and lp.row_upper_[data.length_row] == 9e4
    assert lp.row_lower_[data.eps_row] == data.row_lower[data.eps_row]
    upper = np.asarray(lp.col_upper_)
    assert (upper[:3] == 0.0).all()
    np.testing.assert_array_equal(upper[3:], data.col_upper[3:])
