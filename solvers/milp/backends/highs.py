"""The MILP solved with HiGHS through ``highspy`` (backend ``highs``).

The model is passed once, column-wise (``Highs.passModel``). Each solve changes only the
objective, the bounds of the ε and length rows and the upper bounds of eliminated arcs.
Tolerances are tightened so that a reported optimum is one in fact: relative MIP gap 1e-9,
absolute 1e-6, feasibility 1e-9; one thread and seed 0, so a solve is repeatable.

Cutoff
    Passed as HiGHS's ``objective_bound``, which HiGHS uses for pruning and reduced-cost
    fixing; this is what makes a good incumbent pay off.

MIP start
    Passed with ``setSolution``, *with presolve switched off for that solve*. With presolve on,
    HiGHS 1.16 can end a solve at a start's value and call it optimal while a shorter path exists
    (seen on a 42-point instance: 48529.88 m reported, 46971.25 m optimal; the log says "MIP
    start solution is feasible in the reduced space" and the objective lacks the presolve
    offset). ``tests/test_backends.py`` checks that far-from-optimal starts still give the optimum.

LP solver
    For the arc-flow formulation the MIP's LPs are solved by the interior-point method
    (``mip_lp_solver = "ipm"``): on data set 1 the fewest-corrections solve, nearly all root
    LP, takes 15.8 s instead of 23.6 s with the dual simplex (whole front 23.7 s against 33.1 s,
    same run conditions). The big-M form keeps HiGHS's default, which it was measured with, and
    so does arc-pair, whose solves after its arc elimination are small: the dual simplex
    certifies data set 1's front in 3.3 s against 4.4 s with the interior-point method
    (``benchmarks/milp_bounds.py``). :data:`MIP_LP_SOLVER` holds the choice.

Progress
    ``cbMipImprovingSolution`` and ``cbMipLogging`` forward one line per new incumbent and per
    HiGHS log line (about every 5 s) to the progress callable, and the incumbent's value and
    the dual bound to :attr:`~uavplan.solvers.milp.backends.base.Backend.on_bounds`.

Interrupts
    ``Highs.run`` goes through :func:`~uavplan.solvers.interrupt.run_stoppable`, so SIGINT or
    SIGTERM raises in the caller at once, whatever HiGHS is doing. HiGHS itself is then asked to
    stop: a flag that its interrupt callbacks (``cbSimplexInterrupt``, ``cbIpmInterrupt``,
    ``cbPdlpInterrupt``, ``cbMipInterrupt``) read. HiGHS 1.16 calls them at every iteration of
    an LP solved on its own and at every check of the MIP search's limits, but not inside the
    LPs the MIP search solves (its root LP included) nor in presolve: there HiGHS stops at the
    next MIP check, after the LP in hand, and the caller does not wait for it beyond
    :data:`~uavplan.solvers.interrupt.GRACE`. :class:`StopFlag` holds the request, and the
    phase whose check ended the solve.
"""

from __future__ import annotations

import contextlib
import math
import os
import sys
import time
from collections.abc import Iterator
from typing import Any

import highspy
import numpy as np

from ....model import Instance
from ....model.formulation import MilpData
from ...interrupt import run_stoppable
from ...status import Status
from .base import Backend, MilpSolve, Progress, SolveRequest, relative_gap

OPTIONS = {
    "output_flag": False,
    "mip_rel_gap": 1e-9,
    "mip_abs_gap": 1e-6,
    "mip_feasibility_tolerance": 1e-9,
    "primal_feasibility_tolerance": 1e-9,
    "random_seed": 0,
    "threads": 1,
}

PHASES = {
    highspy.cb.HighsCallbackType.kCallbackSimplexInterrupt: "simplex",
    highspy.cb.HighsCallbackType.kCallbackIpmInterrupt: "ipm",
    highspy.cb.HighsCallbackType.kCallbackPdlpInterrupt: "pdlp",  # type: ignore[attr-defined]
    highspy.cb.HighsCallbackType.kCallbackMipInterrupt: "mip",
}
"""HiGHS's interrupt callbacks and the phase of the solve each one is called from."""


class StopFlag:
    """A request to stop, read by the interrupt callbacks of the ``Highs`` objects it is
    attached to (module docstring)."""

    def __init__(self) -> None:
        self.raised = False
        self.stopped_in: str | None = None
        """The phase (a value of :data:`PHASES`) whose check ended the solve."""

    def attach(self, highs: highspy.Highs) -> highspy.Highs:
        """Subscribe to ``highs``'s interrupt callbacks; return it."""
        for callback_type in PHASES:
            highs.callbacks[int(callback_type)].subscribe(self._check)
        return highs

    def reset(self) -> None:
        """Clear the request before a solve."""
        self.raised, self.stopped_in = False, None

    def stop(self) -> None:
        """Ask for the stop (thread-safe: HiGHS reads the flag at its next check)."""
        self.raised = True

    def _check(self, event: Any) -> None:
        if self.raised:
            self.stopped_in = PHASES[event.callback_type]
            event.interrupt()


MIP_LP_SOLVER = {"arc-flow": "ipm"}
"""HiGHS's ``mip_lp_solver`` per formulation (module docstring); the others keep its default."""


@contextlib.contextmanager
def quiet_stdout() -> Iterator[None]:
    """Silence the C-level stdout while a solver prints its banner (it would spoil ``--json``)."""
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


class HighsBackend(Backend):
    """The MILP loaded into one :class:`highspy.Highs` object."""

    name = "highs"
    takes_no_good = True

    def __init__(
        self, instance: Instance, data: MilpData, progress: Progress | None = None
    ) -> None:
        super().__init__(instance, data, progress)
        with quiet_stdout():
            self.highs = highspy.Highs()
        for key, value in OPTIONS.items():
            self.highs.setOptionValue(key, value)
        lp_solver = MIP_LP_SOLVER.get(data.formulation)
        if lp_solver is not None:
            self.highs.setOptionValue("mip_lp_solver", lp_solver)
        self._pass_model()
        self.stop_flag = StopFlag()
        """Read by HiGHS's interrupt callbacks; ``stop_flag.stopped_in`` names the phase."""
        self.stop_flag.attach(self.highs)
        if progress is not None:
            self.highs.cbMipImprovingSolution.subscribe(self._on_event)
            self.highs.cbMipLogging.subscribe(self._on_event)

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

    def _on_event(self, event: Any) -> None:
        if self.stop_flag.raised:  # interrupted: the command's last line has been printed
            return
        out = event.data_out
        self.report(float(out.objective_function_value), float(out.mip_dual_bound))
        self.say(
            f"HiGHS {out.running_time:7.1f} s  incumbent {out.objective_function_value:.6g}  "
            f"bound {out.mip_dual_bound:.6g}  nodes {out.mip_node_count}"
        )

    def add_no_good(self, columns: np.ndarray) -> None:
        """Add ``sum(x[columns]) <= len(columns) - 1`` (``Highs.addRow``)."""
        cols = np.asarray(columns, dtype=np.int32)
        self.highs.addRow(
            -highspy.kHighsInf, float(cols.size - 1), cols.size, cols, np.ones(cols.size)
        )

    def pose(self, request: SolveRequest) -> None:
        """Set the model part of ``request`` on the loaded model: the objective, the bounds of
        the ε and length rows and the arcs fixed to zero (what a solve of it runs, and what
        :func:`~uavplan.solvers.milp.export.export_model` writes)."""
        h, data = self.highs, self.data
        cost = request.cost(data)
        cols = np.arange(cost.size, dtype=np.int32)
        h.changeColsCost(cost.size, cols, cost)
        h.changeRowBounds(
            data.eps_row, data.row_lower[data.eps_row], _finite(request.max_corrections)
        )
        h.changeRowBounds(
            data.length_row, data.row_lower[data.length_row], _finite(request.max_length)
        )
        arcs = np.arange(data.n_arcs, dtype=np.int32)
        upper = data.col_upper[: data.n_arcs].copy()
        if request.fixed_zero is not None:
            upper[request.fixed_zero] = 0.0
        h.changeColsBounds(arcs.size, arcs, data.col_lower[: data.n_arcs], upper)

    def solve(self, request: SolveRequest) -> MilpSolve:
        """Solve under ``request`` (see
        :class:`~uavplan.solvers.milp.backends.base.SolveRequest`)."""
        h = self.highs
        inf = highspy.kHighsInf
        self.pose(request)
        h.setOptionValue("objective_bound", _finite(request.cutoff))
        h.setOptionValue(
            "time_limit", inf if request.time_limit is None else max(request.time_limit, 0.01)
        )
        h.setOptionValue("presolve", "choose" if request.start is None else "off")
        if request.start is not None:
            sol = highspy.HighsSolution()
            sol.col_value = np.asarray(request.start, dtype=float)
            sol.value_valid = True
            h.setSolution(sol)
        self.stop_flag.reset()
        began = time.perf_counter()
        run_stoppable(h.run, self.stop_flag.stop)
        runtime = time.perf_counter() - began
        status = h.getModelStatus()
        info = h.getInfo()
        found = info.primal_solution_status == highspy.kSolutionStatusFeasible
        x = np.asarray(h.getSolution().col_value) if found else None
        S = highspy.HighsModelStatus
        if status == S.kOptimal:
            tag = Status.OPTIMAL
        elif status in (S.kInfeasible, S.kObjectiveBound):
            tag = Status.INFEASIBLE
        elif status == S.kTimeLimit:
            tag = Status.TIME_LIMIT
        else:
            raise RuntimeError(f"HiGHS stopped with status {h.modelStatusToString(status)}")
        obj = float(info.objective_function_value) if found else math.inf
        bound = float(info.mip_dual_bound) if tag is not Status.INFEASIBLE else math.inf
        if tag is Status.INFEASIBLE and math.isfinite(request.cutoff):
            bound = request.cutoff
        h.clearSolver()
        return MilpSolve(
            tag, obj, bound, relative_gap(obj, bound), int(info.mip_node_count), runtime, x
        )


def _finite(value: float) -> float:
    """HiGHS's infinity for an infinite bound."""
    return highspy.kHighsInf if math.isinf(value) else float(value)
