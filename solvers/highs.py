"""The Problem 1 MILP of :mod:`uavplan.model.formulation` solved with HiGHS (``highspy``).

The model is passed once (column-wise, ``Highs.passModel``); each solve changes only the
objective and the bound of the ε row. Tolerances are tightened so that a reported optimum is
one in fact: relative MIP gap 1e-9, absolute 1e-6 m, feasibility 1e-9.
"""

from __future__ import annotations

import contextlib
import math
import os
import sys
import time
from collections.abc import Iterator
from dataclasses import dataclass

import highspy
import numpy as np

from ..model import Instance
from ..model.formulation import MilpData, build_milp

OPTIONS = {
    "output_flag": False,
    "mip_rel_gap": 1e-9,
    "mip_abs_gap": 1e-6,
    "mip_feasibility_tolerance": 1e-9,
    "primal_feasibility_tolerance": 1e-9,
    "random_seed": 0,
    "threads": 1,
}


@contextlib.contextmanager
def _quiet_stdout() -> Iterator[None]:
    """Silence the C-level stdout while HiGHS prints its banner (it would spoil ``--json``)."""
    sys.stdout.flush()
    try:
        fd = sys.stdout.fileno()
    except (AttributeError, OSError, ValueError):
        yield
        return
    saved = os.dup(fd)
    try:
        with open(os.devnull, "w") as null:
            os.dup2(null.fileno(), fd)
        yield
    finally:
        os.dup2(saved, fd)
        os.close(saved)


@dataclass(frozen=True)
class MilpSolve:
    """Outcome of one MILP solve.

    ``objective_name`` is ``"length"`` or ``"corrections"``; ``status`` is ``"optimal"``,
    ``"time_limit"`` or ``"infeasible"``; ``objective`` is the incumbent's value (``inf``
    without one), ``bound`` the proved dual bound.
    """

    objective_name: str
    status: str
    objective: float
    bound: float
    gap: float
    nodes: int
    runtime: float
    x: np.ndarray | None


class HighsMilp:
    """The Problem 1 MILP loaded into one :class:`highspy.Highs` object.

    Parameters
    ----------
    instance
        The instance; its candidate arcs define the columns.
    data
        A prebuilt formulation (built from ``instance`` if omitted).
    """

    name = "highs"

    def __init__(self, instance: Instance, data: MilpData | None = None) -> None:
        self.instance = instance
        self.data = data if data is not None else build_milp(instance)
        with _quiet_stdout():
            self.highs = highspy.Highs()
        for key, value in OPTIONS.items():
            self.highs.setOptionValue(key, value)
        self._cap_row: int | None = None  # row "length <= cap", added on first use
        self._pass_model()

    def _pass_model(self) -> None:
        data = self.data
        csc = data.matrix.tocsc()
        lp = highspy.HighsLp()
        lp.num_col_, lp.num_row_ = data.shape[1], data.shape[0]
        lp.col_cost_ = data.length
        lp.col_lower_, lp.col_upper_ = data.col_lower, data.col_upper
        inf = highspy.kHighsInf
        lp.row_lower_ = np.where(np.isfinite(data.row_lower), data.row_lower, -inf)
        lp.row_upper_ = np.where(np.isfinite(data.row_upper), data.row_upper, inf)
        lp.a_matrix_.format_ = highspy.MatrixFormat.kColwise
        lp.a_matrix_.start_ = csc.indptr
        lp.a_matrix_.index_ = csc.indices
        lp.a_matrix_.value_ = csc.data
        lp.integrality_ = [
            highspy.HighsVarType.kInteger if b else highspy.HighsVarType.kContinuous
            for b in data.integrality
        ]
        self.highs.passModel(lp)

    def solve(
        self,
        objective: str,
        max_corrections: float = math.inf,
        max_length: float = math.inf,
        time_limit: float | None = None,
    ) -> MilpSolve:
        """Minimise ``"length"`` or ``"corrections"`` under the ε bound ``max_corrections``.

        ``max_length`` adds the objective cutoff for the corrections objective (length at most
        that, m).
        """
        h, data = self.highs, self.data
        cost = data.length if objective == "length" else data.corrections
        h.changeColsCost(cost.size, np.arange(cost.size, dtype=np.int32), cost)
        upper = highspy.kHighsInf if math.isinf(max_corrections) else float(max_corrections)
        h.changeRowBounds(data.eps_row, -highspy.kHighsInf, upper)
        self._set_length_cap(max_length)
        h.setOptionValue("time_limit", math.inf if time_limit is None else max(time_limit, 0.01))
        began = time.perf_counter()
        h.run()
        runtime = time.perf_counter() - began
        status = h.getModelStatus()
        info = h.getInfo()
        found = info.primal_solution_status == highspy.kSolutionStatusFeasible
        x = np.asarray(h.getSolution().col_value) if found else None
        if status == highspy.HighsModelStatus.kOptimal:
            tag = "optimal"
        elif status == highspy.HighsModelStatus.kInfeasible:
            tag = "infeasible"
        elif status == highspy.HighsModelStatus.kTimeLimit:
            tag = "time_limit"
        else:
            raise RuntimeError(f"HiGHS stopped with status {h.modelStatusToString(status)}")
        obj = float(info.objective_function_value) if found else math.inf
        bound = float(info.mip_dual_bound) if tag != "infeasible" else math.inf
        gap = float(info.mip_gap) if found else math.inf
        return MilpSolve(objective, tag, obj, bound, gap, int(info.mip_node_count), runtime, x)

    def _set_length_cap(self, max_length: float) -> None:
        """Keep one extra row ``length <= max_length``, added on first use."""
        h, data = self.highs, self.data
        if self._cap_row is None:
            if math.isinf(max_length):
                return
            idx = np.flatnonzero(data.length).astype(np.int32)
            h.addRow(-highspy.kHighsInf, highspy.kHighsInf, idx.size, idx, data.length[idx])
            self._cap_row = data.shape[0]
        upper = highspy.kHighsInf if math.isinf(max_length) else float(max_length)
        h.changeRowBounds(self._cap_row, -highspy.kHighsInf, upper)
