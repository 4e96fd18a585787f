"""The MILP solved with SCIP through OR-Tools MathOpt (backend ``ortools-scip``).

The model is handed to MathOpt as a ``ModelProto`` built from the sparse matrix in one go
(no per-entry Python calls), then each solve updates the objective, the ε and length row
bounds and the eliminated arcs' upper bounds on the :class:`mathopt.Model` and calls
``mathopt.solve(..., SolverType.GSCIP)``. SCIP's feasibility tolerance is tightened to 1e-9
(``numerics/feastol``) and the gaps to 1e-9 relative, 1e-6 absolute; one thread, seed 0.

Cutoff: a row ``objective <= cutoff`` added for the solve and deleted after it. (MathOpt's own
``cutoff_limit`` cannot be used: when SCIP stops on it, OR-Tools 9.15's Python layer fails to
parse the termination, ``ValueError: 12 is not a valid Limit``.) MIP start: a MathOpt
``SolutionHint`` with every column. Progress: SCIP's log lines through ``msg_cb``.

Interrupts: ``mathopt.solve`` goes through :func:`~uavplan.solvers.interrupt.run_stoppable`, so
SIGINT or SIGTERM raises in the caller at once; SCIP itself is not stopped. MathOpt's
``SolveInterrupter`` would stop it, but with OR-Tools 9.15 merely passing one makes every solve
print two error lines from gSCIP's event handler ("SCIPcatchEvent does not support variable or
row change events") on the C-level standard error. So an interrupted SCIP solve runs on in its
thread to its end or its time limit (:func:`~uavplan.solvers.interrupt.abandoned`), and the
command line, which exits next, ends the process at once. SCIP's own Ctrl-C handler is
switched off (``misc/catchctrlc``): it would take SIGINT from Python, end the solve as if by a
limit, and the command would go on to its next solve.
"""

from __future__ import annotations

import datetime
import math
import time

import numpy as np
from ortools.math_opt import model_pb2
from ortools.math_opt.python import mathopt
from ortools.math_opt.solvers.gscip import gscip_pb2

from ....model import Instance
from ....model.formulation import MilpData
from ...interrupt import run_stoppable
from ...status import Status
from .base import Backend, MilpSolve, Progress, SolveRequest, relative_gap


def model_proto(data: MilpData) -> model_pb2.ModelProto:
    """The model as a MathOpt ``ModelProto`` (variable ``j`` is column ``j``, row ``i`` row i)."""
    proto = model_pb2.ModelProto(name="uavplan")
    n_rows, n_cols = data.shape
    v = proto.variables
    v.ids.extend(range(n_cols))
    v.lower_bounds.extend(data.col_lower.tolist())
    v.upper_bounds.extend(data.col_upper.tolist())
    v.integers.extend(data.integrality.tolist())
    c = proto.linear_constraints
    c.ids.extend(range(n_rows))
    c.lower_bounds.extend(data.row_lower.tolist())
    c.upper_bounds.extend(data.row_upper.tolist())
    coo = data.matrix.tocoo()
    order = np.lexsort((coo.col, coo.row))
    keep = coo.data[order] != 0.0
    mat = proto.linear_constraint_matrix
    mat.row_ids.extend(coo.row[order][keep].tolist())
    mat.column_ids.extend(coo.col[order][keep].tolist())
    mat.coefficients.extend(coo.data[order][keep].tolist())
    return proto


class ScipBackend(Backend):
    """The MILP as a MathOpt model, solved by SCIP."""

    name = "ortools-scip"
    takes_no_good = True

    def __init__(
        self, instance: Instance, data: MilpData, progress: Progress | None = None
    ) -> None:
        super().__init__(instance, data, progress)
        self.model = mathopt.Model.from_model_proto(model_proto(data))
        self.vars = [self.model.get_variable(j) for j in range(data.shape[1])]
        self.eps_row = self.model.get_linear_constraint(data.eps_row)
        self.length_row = self.model.get_linear_constraint(data.length_row)
        self._fixed = np.zeros(data.n_arcs, dtype=bool)
        self._cuts = 0
        self._stopping = False

    def add_no_good(self, columns: np.ndarray) -> None:
        """Add ``sum(x[columns]) <= len(columns) - 1`` to the MathOpt model."""
        cols = np.asarray(columns).tolist()
        self._cuts += 1  # MathOpt refuses two rows of one name
        self.model.add_linear_constraint(
            mathopt.LinearSum(self.vars[j] for j in cols) <= len(cols) - 1,
            name=f"no-good-{self._cuts}",
        )

    def solve(self, request: SolveRequest) -> MilpSolve:
        """Solve under ``request`` (see
        :class:`~uavplan.solvers.milp.backends.base.SolveRequest`)."""
        model = self.model
        cost = request.cost(self.data)
        objective = mathopt.LinearSum(
            float(cost[j]) * self.vars[j] for j in np.flatnonzero(cost).tolist()
        )
        model.minimize(objective)
        cut = None
        if math.isfinite(request.cutoff):
            cut = model.add_linear_constraint(objective <= float(request.cutoff), name="cutoff")
        self._set_bounds(request)
        self._stopping = False
        params, hint = _parameters(request), self._hint(request)
        log = self._log if self.progress is not None else None
        began = time.perf_counter()
        result = run_stoppable(
            lambda: mathopt.solve(
                model, mathopt.SolverType.GSCIP, params=params, model_params=hint, msg_cb=log
            ),
            self.stop,
        )
        runtime = time.perf_counter() - began
        if cut is not None:
            model.delete_linear_constraint(cut)
        return self._outcome(result, request, cost, runtime)

    def stop(self) -> None:
        """Silence the interrupted solve's progress (SCIP runs on: module docstring)."""
        self._stopping = True

    def _set_bounds(self, request: SolveRequest) -> None:
        """The ε and length rows' bounds and the eliminated arcs of this solve."""
        data = self.data
        self.eps_row.upper_bound = request.max_corrections
        self.length_row.upper_bound = request.max_length
        fixed = (
            np.zeros(data.n_arcs, dtype=bool) if request.fixed_zero is None else request.fixed_zero
        )
        for j in np.flatnonzero(fixed != self._fixed).tolist():
            self.vars[j].upper_bound = 0.0 if fixed[j] else float(data.col_upper[j])
        self._fixed = fixed.copy()

    def _hint(self, request: SolveRequest) -> mathopt.ModelSolveParameters | None:
        if request.start is None:
            return None
        values = {var: float(val) for var, val in zip(self.vars, request.start)}
        return mathopt.ModelSolveParameters(
            solution_hints=[mathopt.SolutionHint(variable_values=values)]
        )

    def _log(self, lines: list[str]) -> None:
        if self._stopping:
            return  # interrupted: the command's last line has been printed
        for line in lines:
            if line.strip():
                self.say(f"SCIP {line.rstrip()}")

    def _outcome(
        self, result: mathopt.SolveResult, request: SolveRequest, cost: np.ndarray, runtime: float
    ) -> MilpSolve:
        reason, limit = result.termination.reason, result.termination.limit
        R = mathopt.TerminationReason
        if reason == R.OPTIMAL:
            tag = Status.OPTIMAL
        elif reason == R.INFEASIBLE:
            tag = Status.INFEASIBLE
        elif limit == mathopt.Limit.TIME:
            tag = Status.TIME_LIMIT
        else:
            raise RuntimeError(f"SCIP stopped: {result.termination}")
        x, obj = None, math.inf
        if result.has_primal_feasible_solution():
            values = result.variable_values()
            x = np.array([values[var] for var in self.vars])
            obj = float(cost @ x)
        if tag is Status.INFEASIBLE:
            bound = request.cutoff if math.isfinite(request.cutoff) else math.inf
        else:
            bound = float(result.termination.objective_bounds.dual_bound)
        nodes = int(result.solve_stats.node_count)
        return MilpSolve(tag, obj, bound, relative_gap(obj, bound), nodes, runtime, x)


def _parameters(request: SolveRequest) -> mathopt.SolveParameters:
    """SCIP's settings: tight feasibility, tight gaps, one thread, seed 0, the time limit."""
    gscip = gscip_pb2.GScipParameters()
    gscip.real_params["numerics/feastol"] = 1e-9
    gscip.bool_params["misc/catchctrlc"] = False  # SIGINT is Python's (module docstring)
    params = mathopt.SolveParameters(
        threads=1,
        random_seed=0,
        relative_gap_tolerance=1e-9,
        absolute_gap_tolerance=1e-6,
        gscip=gscip,
    )
    if request.time_limit is not None:
        params.time_limit = datetime.timedelta(seconds=max(request.time_limit, 0.01))
    return params
