r"""The MILP solved with OR-Tools CP-SAT (backend ``ortools-cpsat``), which is integer-only.

How the real-valued model becomes an integer one, and why the answer stays exact
    * Binary arc columns stay binary. Every continuous column is an error quantity (units) and
      enters every row with coefficient ±1 (both formulations; checked at load): it becomes an
      integer :math:`Z = S_e z` with :math:`S_e = 10^6` per unit, its bounds rounded outward.
    * A row with continuous columns is multiplied by :math:`S_e`; the arc coefficients
      :math:`S_e a` are rounded *in the relaxing direction*: up, with the lower bound rounded
      down, for the ``>=`` side; down, with the upper bound rounded up, for the ``<=`` side
      (all arc values are 0 or 1, so each rounded row holds wherever the exact one does). Rows
      with only arcs and integer data (flow, ε) are kept as they are; the length row is scaled
      like the objective and rounded the same relaxing way.
    * So the integer model is a *relaxation*: every feasible path is feasible in it. Like every
      backend's solution, the path it returns goes through the checker in the drivers
      (:mod:`uavplan.solvers.milp.run`); if the checker rejects it (only a path within about
      :math:`10^{-6}` units of a limit can be in that gap), a no-good cut
      :math:`\sum_{(i,j) \in P} x_{ij} \le |P| - 1` (:meth:`CpSatBackend.add_no_good`)
      removes it and CP-SAT is called again.
    * The objective is scaled by :math:`S_c = 10^{12} / \max |c|` and rounded to nearest. With
      :math:`A` the most arcs a path can have (:math:`\varepsilon + 1`, else the number of
      points), every path's scaled objective is within :math:`A / 2` of :math:`S_c` times its
      true value, so the reported bound is CP-SAT's bound less :math:`A / (2 S_c)` -- a valid
      bound on the true optimum -- and the returned path is within :math:`A / S_c` of optimal
      (on data set 1, where :math:`S_c` is about :math:`4 \cdot 10^7` per metre, at most
      :math:`2.5 \cdot 10^{-7}` m with an ε bound of 9 and :math:`1.5 \cdot 10^{-5}` m with none,
      against the package's length tolerance of 1e-9 relative, 1e-4 m there).
      The corrections objective is integral and is kept exactly.

Cutoff: a row ``objective <= cutoff`` (rounded the relaxing way). MIP start: ``add_hint`` on
every column. Two workers (the machine's cores), seed 0. Progress: the search-progress lines
of CP-SAT's log (new solutions and bounds) through ``log_callback``.

Interrupts: ``CpSolver.solve`` goes through :func:`~uavplan.solvers.interrupt.run_stoppable`
(SIGINT or SIGTERM raises in the caller at once), and the signal calls ``stop_search``, which
CP-SAT's workers honour at their next check, within milliseconds. CP-SAT's own SIGINT handler is
switched off (``catch_sigint_signal``): it would take the signal from Python and end the solve as
if a time limit were reached, and the command would go on to its next solve.
"""

from __future__ import annotations

import math
import time

import numpy as np
from ortools.sat.python import cp_model

from ....model import Instance
from ....model.formulation import MilpData
from ...interrupt import run_stoppable
from ...status import Status
from .base import Backend, MilpSolve, Progress, SolveRequest, relative_gap

ERROR_SCALE = 1e6
"""Integer steps per unit of error."""

OBJECTIVE_RANGE = 1e12
"""The largest scaled objective coefficient."""


class CpSatBackend(Backend):
    """The MILP scaled to integers (module docstring), solved by CP-SAT."""

    name = "ortools-cpsat"
    takes_no_good = True

    def __init__(
        self, instance: Instance, data: MilpData, progress: Progress | None = None
    ) -> None:
        super().__init__(instance, data, progress)
        self.base = cp_model.CpModel()
        n_cols = data.shape[1]
        cont = ~data.integrality
        self.vars: list[cp_model.IntVar] = []
        for j in range(n_cols):
            if cont[j]:
                lo = math.floor(data.col_lower[j] * ERROR_SCALE)
                hi = math.ceil(data.col_upper[j] * ERROR_SCALE)
                self.vars.append(self.base.new_int_var(lo, hi, f"z{j}"))
            else:
                self.vars.append(
                    self.base.new_int_var(int(data.col_lower[j]), int(data.col_upper[j]), f"x{j}")
                )
        csr = data.matrix.tocsr()
        for i in range(csr.shape[0]):
            if i == data.length_row:
                continue
            cols = csr.indices[csr.indptr[i] : csr.indptr[i + 1]]
            vals = csr.data[csr.indptr[i] : csr.indptr[i + 1]]
            self._add_row(cols, vals, data.row_lower[i], data.row_upper[i], cont)
        self.max_points = instance.n - 1
        self._solver: cp_model.CpSolver | None = None
        self.stopped = False
        """Whether the last solve was asked to stop by a signal."""

    def _add_row(
        self, cols: np.ndarray, vals: np.ndarray, lo: float, hi: float, cont: np.ndarray
    ) -> None:
        has_cont = bool(cont[cols].any())
        if has_cont and not np.all(np.abs(vals[cont[cols]]) == 1.0):
            raise ValueError("CP-SAT scaling needs error columns with coefficients +-1")
        scale = ERROR_SCALE if has_cont else 1.0
        exact = np.all(vals[~cont[cols]] * scale == np.round(vals[~cont[cols]] * scale))
        if not has_cont and exact and _integral(lo) and _integral(hi):
            expr = sum(int(v) * self.vars[c] for c, v in zip(cols.tolist(), vals.tolist()))
            self.base.add_linear_constraint(expr, _int(lo), _int(hi))
            return
        for side, bound in ((">=", lo), ("<=", hi)):
            if not math.isfinite(bound):
                continue
            coefs = []
            for c, v in zip(cols.tolist(), vals.tolist()):
                if cont[c]:
                    coefs.append(int(v))
                else:
                    coefs.append(math.ceil(v * scale) if side == ">=" else math.floor(v * scale))
            expr = sum(a * self.vars[c] for c, a in zip(cols.tolist(), coefs))
            if side == ">=":
                self.base.add(expr >= math.floor(bound * scale))
            else:
                self.base.add(expr <= math.ceil(bound * scale))

    def add_no_good(self, columns: np.ndarray) -> None:
        """Add ``sum(x[columns]) <= len(columns) - 1`` to the base model (exact in integers)."""
        cols = np.asarray(columns).tolist()
        self.base.add(sum(self.vars[j] for j in cols) <= len(cols) - 1)

    def stop(self) -> None:
        """Ask the running solve to end (``stop_search``, thread-safe)."""
        self.stopped = True
        if self._solver is not None:
            self._solver.stop_search()

    def _on_log(self, line: str) -> None:
        if self.stopped:  # interrupted: the command's last line has been printed
            return
        if _progress_line(line):
            self.say(f"CP-SAT {line.strip()}")

    def solve(self, request: SolveRequest) -> MilpSolve:
        """Solve under ``request`` (see
        :class:`~uavplan.solvers.milp.backends.base.SolveRequest`)."""
        data = self.data
        began = time.perf_counter()
        model = self.base.clone()
        model_vars = [model.get_int_var_from_proto_index(j) for j in range(data.shape[1])]
        self._constrain(model, model_vars[: data.n_arcs], request)
        scale, slack = self._objective(model, model_vars[: data.n_arcs], request)
        if request.start is not None:
            cont = ~data.integrality
            for j, (var, val) in enumerate(zip(model_vars, request.start)):
                model.add_hint(var, int(round(val * ERROR_SCALE)) if cont[j] else int(round(val)))
        solver = self._settings(request, began)
        self._solver, self.stopped = solver, False
        status = run_stoppable(lambda: solver.solve(model), self.stop)
        nodes, runtime = int(solver.num_branches), time.perf_counter() - began
        bound = (solver.best_objective_bound - slack) / scale
        if request.integral:
            bound = math.ceil(bound - 1e-9)
        if status == cp_model.INFEASIBLE:
            bound = request.cutoff if math.isfinite(request.cutoff) else math.inf
            return MilpSolve(Status.INFEASIBLE, math.inf, bound, math.inf, nodes, runtime, None)
        if status == cp_model.UNKNOWN:
            return MilpSolve(Status.TIME_LIMIT, math.inf, bound, math.inf, nodes, runtime, None)
        if status not in (cp_model.OPTIMAL, cp_model.FEASIBLE):
            raise RuntimeError(f"CP-SAT stopped with status {solver.status_name(status)}")
        x = np.array([solver.value(v) for v in model_vars], dtype=float)
        x[~data.integrality] /= ERROR_SCALE
        obj = float(request.cost(data)[: data.n_arcs] @ x[: data.n_arcs])
        tag = Status.OPTIMAL if status == cp_model.OPTIMAL else Status.TIME_LIMIT
        return MilpSolve(tag, obj, bound, relative_gap(obj, bound), nodes, runtime, x)

    def _constrain(self, model: cp_model.CpModel, xs: list, request: SolveRequest) -> None:
        """The request's eliminated arcs, ε bound and length cap, on the cloned model."""
        data = self.data
        if request.fixed_zero is not None:
            for j in np.flatnonzero(request.fixed_zero).tolist():
                model.add(xs[j] == 0)
        if math.isfinite(request.max_corrections):
            eps_cols = np.flatnonzero(data.corrections[: data.n_arcs]).tolist()
            model.add(sum(xs[j] for j in eps_cols) <= math.floor(request.max_corrections + 1e-9))
        if math.isfinite(request.max_length):
            ls = OBJECTIVE_RANGE / max(float(data.arc_length.max()), 1e-300)
            lw = np.floor(data.arc_length * ls).astype(np.int64)
            model.add(
                sum(int(lw[j]) * xs[j] for j in range(data.n_arcs))
                <= math.ceil(request.max_length * ls)
            )

    def _objective(
        self, model: cp_model.CpModel, xs: list, request: SolveRequest
    ) -> tuple[float, float]:
        """Set the scaled integer objective (and the cutoff row); return its scale and the
        slack its rounding may cost (module docstring)."""
        cost = request.cost(self.data)[: self.data.n_arcs]
        arcs_in_path = self.max_points
        if math.isfinite(request.max_corrections):
            arcs_in_path = min(self.max_points, int(request.max_corrections) + 1)
        if request.integral:
            scale, w, slack = 1.0, np.round(cost).astype(np.int64), 0.0
        else:
            scale = OBJECTIVE_RANGE / max(float(np.abs(cost).max()), 1e-300)
            w = np.round(cost * scale).astype(np.int64)
            slack = 0.5 * arcs_in_path
        objective = sum(int(w[j]) * xs[j] for j in np.flatnonzero(w).tolist())
        model.minimize(objective)
        if math.isfinite(request.cutoff):
            model.add(objective <= math.floor(request.cutoff * scale + slack))
        return scale, slack

    def _settings(self, request: SolveRequest, began: float) -> cp_model.CpSolver:
        """CP-SAT's settings: two workers, seed 0, no gap, the time left, progress lines."""
        solver = cp_model.CpSolver()
        solver.parameters.num_workers = 2
        solver.parameters.random_seed = 0
        solver.parameters.relative_gap_limit = 0.0
        solver.parameters.log_to_stdout = False
        solver.parameters.catch_sigint_signal = False  # SIGINT is Python's (module docstring)
        if request.time_limit is not None:
            left = began + request.time_limit - time.perf_counter()
            solver.parameters.max_time_in_seconds = max(left, 0.01)
        if self.progress is not None:
            solver.parameters.log_search_progress = True
            solver.log_callback = self._on_log
        return solver


def _progress_line(line: str) -> bool:
    """Whether a CP-SAT log line reports search progress (new solution, bound, end)."""
    return line.startswith(("#Bound", "#Done", "#Model")) or (
        line.startswith("#") and "best:" in line
    )


def _integral(value: float) -> bool:
    return not math.isfinite(value) or float(value).is_integer()


def _int(value: float) -> int:
    if math.isinf(value):
        return cp_model.INT_MIN if value < 0 else cp_model.INT_MAX
    return int(value)
