"""Tests of build_milp: how the shared part (objectives, ε and cap rows, bounds, integrality)
is laid out around each formulation's rows, on the five-point instance
(tests/model/conftest.py) and the data sets."""

import numpy as np
import pytest

from uavplan.model import Instance
from uavplan.model.formulation import FORMULATIONS, MilpData, build_milp

INF = np.inf
MG = 1e-7 * 9.0  # the MILP margin: 1e-7 times the largest limit, beta2 = 9
LENGTHS = [3.0, 4.0, 4.0, 5.0, 4.0, 3.0, 3.0, 3.0, 6.0]
NOT_INTO_B = [0, 1, 2, 4, 5, 7]  # the arcs that end at a correction point


def row_entries(matrix, r):
    """Row ``r`` of a sparse matrix as ``{column: value}``."""
    m = matrix.tocsr()
    cut = slice(m.indptr[r], m.indptr[r + 1])
    return dict(zip(m.indices[cut].tolist(), m.data[cut].tolist()))


def test_the_formulations():
    """The formulations build_milp knows: big-m, arc-flow and arc-pair, in that order."""
    assert FORMULATIONS == ("big-m", "arc-flow", "arc-pair")


def test_bad_arguments(five):
    """An unknown formulation names the known ones; arc-flow does not model a failure cap."""
    with pytest.raises(ValueError, match=r"unknown formulation 'dual' \(expected one of big-m"):
        build_milp(five, "dual")
    with pytest.raises(ValueError, match="modelled by big-m only"):
        build_milp(five, "arc-flow", failure_cap=5.0)


@pytest.mark.parametrize(
    ("formulation", "rows", "cols", "eps_lower", "len_lower"),
    [("big-m", 28, 17, -INF, -INF), ("arc-flow", 22, 16, 1.0, 8.0)],
)
def test_the_shared_part_by_hand(five, formulation, rows, cols, eps_lower, len_lower):
    """Flow, formulation, ε and cap rows, objectives and bounds are laid out as by hand."""
    data = build_milp(five, formulation)
    assert isinstance(data, MilpData) and data.formulation == formulation
    assert data.shape == (rows, cols) and data.n_arcs == 9
    assert (data.eps_row, data.length_row) == (rows - 2, rows - 1)
    assert row_entries(data.matrix, data.eps_row) == dict.fromkeys(NOT_INTO_B, 1.0)
    assert row_entries(data.matrix, data.length_row) == dict(enumerate(LENGTHS))
    assert (data.row_lower[data.eps_row], data.row_upper[data.eps_row]) == (eps_lower, INF)
    assert (data.row_lower[data.length_row], data.row_upper[data.length_row]) == (len_lower, INF)
    assert data.length.tolist() == LENGTHS + [0.0] * (cols - 9)
    assert data.corrections.tolist() == [float(a in NOT_INTO_B) for a in range(cols)]
    assert data.integrality.tolist() == [True] * 9 + [False] * (cols - 9)
    assert data.col_lower.tolist() == [0.0] * cols and data.col_upper[:9].tolist() == [1.0] * 9
    assert data.arc_tail.tolist() == five.arcs.tails.tolist()
    assert data.arc_head.tolist() == five.arcs.heads.tolist()
    assert data.arc_length.tolist() == LENGTHS


def test_the_limits_are_the_rules_loosened_by_the_margin(five):
    """big-m bounds each arrival error by the rule's limit plus milp_margin, theta's too."""
    # So every path the checker accepts lies strictly inside the model.
    data = build_milp(five)
    rule = five.rule
    rows = [1, 2, 3, 4]
    assert data.col_upper[data.p_col[rows]].tolist() == (rule.v_limit[rows] + MG).tolist()
    assert data.col_upper[data.q_col[rows]].tolist() == (rule.h_limit[rows] + MG).tolist()
    assert data.col_upper[data.p_col[4]] == data.col_upper[data.q_col[4]] == 6.5 + MG
    assert rule.milp_margin == MG and data.p_col[0] == data.q_col[0] == -1
    assert (data.y_col == -1).all()


def test_the_failure_cap_adds_integral_columns(five):
    """A failure cap adds a leftover column bounded by the cap and an integral binary."""
    flags = np.zeros(five.n, dtype=bool)
    flags[1] = True
    inst = Instance(five.ids, five.coords, five.kinds, flags, five.params)
    data = build_milp(inst, failure_cap=2.0)
    assert data.shape == (30, 19)
    assert data.col_upper[17:].tolist() == [2.0, 1.0]
    assert data.integrality.tolist() == [True] * 9 + [False] * 9 + [True]


def test_the_arrays_are_copies(five):
    """The arc arrays are copies, so a backend may change them without touching the arcs."""
    data = build_milp(five)
    assert data.arc_tail is not five.arcs.tails and data.arc_tail.flags.writeable


@pytest.mark.parametrize("formulation", FORMULATIONS)
def test_a_data_set_builds(dataset2, formulation):
    """On data set 2 both formulations hold the known optimum's MIP start in every row."""
    data = build_milp(dataset2, formulation)
    assert data.n_arcs == dataset2.arcs.count and data.integrality[: data.n_arcs].all()
    assert data.length_row == data.shape[0] - 1
    path = [0, 163, 114, 8, 309, 305, 123, 45, 160, 92, 93, 61, 292, 326]
    x = data.solution(dataset2, path)
    ax = data.matrix @ x
    assert (ax >= data.row_lower - 1e-9).all() and (ax <= data.row_upper + 1e-9).all()
    assert data.corrections @ x == 12.0
