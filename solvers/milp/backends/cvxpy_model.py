r"""The MILP in cvxpy, solved with HiGHS through cvxpy (backend ``cvxpy``).

With ``--formulation big-m`` this backend builds :func:`eq13`, the *teaching formulation*: the
model written out constraint by constraint in the paper's symbols, to be read next to its
Eq. 13. With ``--formulation arc-flow``, and for Problem 3's all-fail MILP (whose binaries
beyond the arcs Eq. 13 does not have), it states the matrix model of
:mod:`uavplan.model.formulation` in cvxpy (``A_x @ eta + A_z @ z``, with those binaries).
Both are checked against the matrix model on HiGHS in ``tests/test_backends.py``.

Symbols (the paper's, as this package reads them)
    :math:`\eta_{ij} \in \{0, 1\}` -- leg i → j is flown (one per candidate arc);
    :math:`h_{ij}` -- the leg's length (m);
    :math:`\lambda_i \in \{0, 1\}` -- 1 if i is a vertical correction point (data, the files'
    column 5); :math:`\bar\lambda_i` -- 1 if i is a horizontal one (A and B are neither);
    :math:`a_j, b_j` -- vertical and horizontal error on arrival at j (:math:`a_A = b_A = 0`).

Eq. 13, as solved (one scalarised objective per solve; the front is found by the drivers)
    .. math::

        \min\ w_L \sum_{E} h_{ij}\eta_{ij} + w_K \sum_{E,\,j \ne B} \eta_{ij}

    subject to, in order,

    (13.1) :math:`\sum_j \eta_{Aj} = 1` -- leave A once;
    (13.2) :math:`\sum_i \eta_{iB} = 1` -- reach B once;
    (13.3) :math:`\sum_i \eta_{ij} = \sum_k \eta_{jk}` -- fly on from every point reached;
    (13.4) :math:`\sum_i \eta_{ij} \le 1` -- visit each point at most once;
    (13.5) :math:`a_A = b_A = 0` -- errors start at zero;
    (13.6) :math:`a_j \ge \bar\lambda_i a_i + \delta h_{ij} - M^a_{ij}(1 - \eta_{ij})` -- the
    vertical error grows along a leg, carried on from i unless i corrected it,
    :math:`M^a_{ij} = \beta_1\bar\lambda_i + \delta h_{ij}`;
    (13.7) :math:`b_j \ge \lambda_i b_i + \delta h_{ij} - M^b_{ij}(1 - \eta_{ij})`, likewise,
    :math:`M^b_{ij} = \alpha_2\lambda_i + \delta h_{ij}`;
    (13.8) :math:`a_j \le \alpha_1, b_j \le \alpha_2` at vertical points (:math:`\lambda_j = 1`);
    (13.9) :math:`a_j \le \beta_1, b_j \le \beta_2` at horizontal points;
    (13.10) :math:`a_B, b_B < \theta` (as ``<= theta + ε``, below);
    (13.11) :math:`\sum_{E,\,j \ne B} \eta_{ij} \le \varepsilon` -- the ε bound, and
    :math:`\sum_E h_{ij}\eta_{ij} \le \bar L` -- the length cap (both set per solve);
    plus :math:`\eta_{ij} \le u_{ij}` (arcs eliminated by bounds) and the objective cutoff,
    set per solve as cvxpy ``Parameter`` values, so the problem is built once. Every limit is
    modelled loosened by the error rule's MILP margin ε (:mod:`uavplan.model.error_rule`), the
    strict one at B as ``<= theta + ε``: a relaxation whose solutions the drivers check, cutting
    off (a no-good row, which rebuilds the cvxpy problem) any the checker rejects.

Warm starts
    cvxpy's HiGHS interface only reuses its *own* previous solution (``warm_start=True`` calls
    ``setSolution`` with it); it takes no user start. With HiGHS 1.16 that path runs into the
    presolve defect described in :mod:`uavplan.solvers.milp.backends.highs`, so this backend passes
    ``warm_start=False``: it uses the cutoff and arc elimination, not the start.

Progress: cvxpy's HiGHS log goes to the C-level stdout, so this backend reports only the
per-solve lines of the drivers.

Interrupts: ``Problem.solve`` goes through :func:`~uavplan.solvers.interrupt.run_stoppable`
(SIGINT or SIGTERM raises in the caller at once). cvxpy makes its ``highspy.Highs`` inside its
solve and offers no hook into it, so while the solve runs ``highspy.Highs`` is replaced by a
function that makes one with the interrupt callbacks of :class:`~.highs.StopFlag` attached:
HiGHS then stops as it does for the ``highs`` backend (at its next LP iteration or MIP check).
cvxpy's own work before and after (canonicalisation, a few hundred ms on data set 1) checks
nothing; the caller does not wait for it beyond :data:`~uavplan.solvers.interrupt.GRACE`.
"""

from __future__ import annotations

import contextlib
import math
import time
import warnings
from collections.abc import Iterator
from typing import Any

import cvxpy as cp
import highspy
import numpy as np
import scipy.sparse as sp

from ....model import Instance, Kind
from ....model.formulation import MilpData
from ...interrupt import run_stoppable
from ...status import Status
from .base import Backend, MilpSolve, Progress, SolveRequest, relative_gap
from .highs import OPTIONS, StopFlag, quiet_stdout

BIG = 1e15
"""Stands in for an infinite parameter value (cvxpy parameters must be finite)."""


class _Parameters:
    """The per-solve parameters both cvxpy models share (set by :class:`CvxpyBackend`)."""

    def __init__(self, m: int) -> None:
        self.eps = cp.Parameter(name="epsilon", value=BIG)  # ε bound on corrections
        self.L_bar = cp.Parameter(name="L_bar", value=BIG)  # length cap
        self.u = cp.Parameter(m, name="u", value=np.ones(m))  # 0 for eliminated arcs
        self.w_L = cp.Parameter(nonneg=True, name="w_L", value=1.0)
        self.w_K = cp.Parameter(nonneg=True, name="w_K", value=0.0)
        self.cutoff = cp.Parameter(name="cutoff", value=BIG)
        self.eta: cp.Variable
        self.objective: Any
        self.constraints: list[Any] = []
        self.problem: cp.Problem

    def add_no_good(self, columns: np.ndarray) -> None:
        """Add ``sum(eta[columns]) <= len(columns) - 1`` and rebuild the problem (cvxpy
        problems are immutable; the parameters carry over)."""
        cols = np.asarray(columns, dtype=np.int64)
        self.constraints.append(cp.sum(self.eta[cols]) <= cols.size - 1)
        self.problem = cp.Problem(cp.Minimize(self.objective), self.constraints)


class Eq13(_Parameters):
    """The teaching formulation (module docstring), with its per-solve parameters."""

    def __init__(self, instance: Instance) -> None:
        arcs, prm, kinds = instance.arcs, instance.params, instance.kinds
        n, m = instance.n, arcs.count
        i, j, h = arcs.tails, arcs.heads, arcs.lengths
        A, B, delta = instance.start, instance.end, prm.delta
        lam = (kinds == Kind.VERTICAL).astype(float)  # λ
        lam_bar = (kinds == Kind.HORIZONTAL).astype(float)  # λ̄
        corr = np.flatnonzero((lam + lam_bar) > 0)
        ones, ids = np.ones(m), np.arange(m)
        into = sp.csr_matrix((ones, (j, ids)), shape=(n, m))  # into[j] @ eta: legs into j
        out = sp.csr_matrix((ones, (i, ids)), shape=(n, m))  # out[i] @ eta: legs out of i

        self.eta = cp.Variable(m, boolean=True, name="eta")
        self.a = cp.Variable(n, name="a")
        self.b = cp.Variable(n, name="b")
        _Parameters.__init__(self, m)
        eta, a, b = self.eta, self.a, self.b
        not_B = (j != B).astype(float)
        length = h @ eta
        corrections = not_B @ eta
        self.objective = self.w_L * length + self.w_K * corrections
        # every limit as the MILP models it: loosened by the error rule's margin (a relaxation;
        # the drivers check every solution and cut off one the checker rejects)
        eps = instance.rule.milp_margin
        alpha1, alpha2, beta1, beta2 = (
            x + eps for x in (prm.alpha1, prm.alpha2, prm.beta1, prm.beta2)
        )
        M_a = beta1 * lam_bar[i] + delta * h
        M_b = alpha2 * lam[i] + delta * h
        V, H = lam > 0, lam_bar > 0
        end_limit = prm.theta + eps
        self.constraints = [
            cp.sum(eta[i == A]) == 1,  # (13.1)
            cp.sum(eta[j == B]) == 1,  # (13.2)
            into[corr] @ eta == out[corr] @ eta,  # (13.3)
            into[corr] @ eta <= 1,  # (13.4)
            a[A] == 0,  # (13.5)
            b[A] == 0,
            a[j] >= cp.multiply(lam_bar[i], a[i]) + delta * h - cp.multiply(M_a, 1 - eta),  # (13.6)
            b[j] >= cp.multiply(lam[i], b[i]) + delta * h - cp.multiply(M_b, 1 - eta),  # (13.7)
            a[V] <= alpha1,  # (13.8)
            b[V] <= alpha2,
            a[H] <= beta1,  # (13.9)
            b[H] <= beta2,
            a[B] <= end_limit,  # (13.10)
            b[B] <= end_limit,
            corrections <= self.eps,  # (13.11)
            length <= self.L_bar,
            eta <= self.u,
            self.objective <= self.cutoff,
            a >= 0,
            b >= 0,
        ]
        self.problem = cp.Problem(cp.Minimize(self.objective), self.constraints)

    def columns(self, data: MilpData) -> np.ndarray:
        """The solution as a column vector of the big-M matrix model ``data``."""
        x = np.zeros(data.shape[1])
        x[: data.n_arcs] = self.eta.value
        rows = np.flatnonzero(data.p_col >= 0)
        a, b = np.asarray(self.a.value), np.asarray(self.b.value)
        x[data.p_col[rows]] = a[rows]
        x[data.q_col[rows]] = b[rows]
        return x


class MatrixModel(_Parameters):
    """The matrix model ``data`` stated in cvxpy, with the same per-solve parameters."""

    def __init__(self, data: MilpData) -> None:
        m = data.n_arcs
        self.eta = cp.Variable(m, boolean=True, name="eta")
        # the columns beyond the arcs: continuous z, and the binaries y of the all-fail MILP
        self.z_cols = m + np.flatnonzero(~data.integrality[m:])
        self.y_cols = m + np.flatnonzero(data.integrality[m:])
        self.z = cp.Variable(self.z_cols.size, name="z")
        self.y = cp.Variable(self.y_cols.size, boolean=True, name="y") if self.y_cols.size else None
        _Parameters.__init__(self, m)
        A = data.matrix.tocsr()
        fixed = np.setdiff1d(np.arange(A.shape[0]), [data.eps_row, data.length_row])
        Ax, Az = A[fixed][:, :m], A[fixed][:, self.z_cols]
        lo, hi = data.row_lower[fixed], data.row_upper[fixed]
        expr = Ax @ self.eta + Az @ self.z
        if self.y is not None:
            expr = expr + A[fixed][:, self.y_cols] @ self.y
        length = data.length[:m] @ self.eta
        corrections = data.corrections[:m] @ self.eta
        self.objective = self.w_L * length + self.w_K * corrections
        eq = np.flatnonzero(lo == hi)
        ge = np.flatnonzero(np.isfinite(lo) & (lo != hi))
        le = np.flatnonzero(np.isfinite(hi) & (lo != hi))
        self.constraints = [
            expr[eq] == lo[eq],
            expr[ge] >= lo[ge],
            expr[le] <= hi[le],
            self.z >= data.col_lower[self.z_cols],
            self.z <= data.col_upper[self.z_cols],
            self.eta <= self.u,
            self.eta <= data.col_upper[:m],
            corrections <= self.eps,
            length <= self.L_bar,
            self.objective <= self.cutoff,
        ]
        lo_eps = data.row_lower[data.eps_row]
        if math.isfinite(lo_eps):
            self.constraints.append(corrections >= lo_eps)
        lo_len = data.row_lower[data.length_row]
        if math.isfinite(lo_len):
            self.constraints.append(length >= lo_len)
        self.problem = cp.Problem(cp.Minimize(self.objective), self.constraints)

    def columns(self, data: MilpData) -> np.ndarray:
        """The solution as a column vector of ``data``."""
        x = np.zeros(data.shape[1])
        x[: data.n_arcs] = self.eta.value
        x[self.z_cols] = self.z.value
        if self.y is not None:
            x[self.y_cols] = self.y.value
        return x


class CvxpyBackend(Backend):
    """:class:`Eq13` (big-m) or :class:`MatrixModel` (arc-flow), solved by HiGHS via cvxpy."""

    name = "cvxpy"
    takes_start = False
    takes_no_good = True

    def __init__(
        self, instance: Instance, data: MilpData, progress: Progress | None = None
    ) -> None:
        super().__init__(instance, data, progress)
        teaching = data.formulation == "big-m" and not data.integrality[data.n_arcs :].any()
        self.model: Eq13 | MatrixModel = Eq13(instance) if teaching else MatrixModel(data)
        self.stop_flag = StopFlag()
        """Read by the interrupt callbacks of the ``Highs`` cvxpy makes (module docstring)."""

    def add_no_good(self, columns: np.ndarray) -> None:
        """Add ``sum(x[columns]) <= len(columns) - 1`` (the cvxpy problem is rebuilt)."""
        self.model.add_no_good(columns)

    def solve(self, request: SolveRequest) -> MilpSolve:
        """Solve under ``request`` (see
        :class:`~uavplan.solvers.milp.backends.base.SolveRequest`)."""
        model, data = self.model, self.data
        model.w_L.value, model.w_K.value = request.weights
        model.eps.value = _finite(request.max_corrections)
        model.L_bar.value = _finite(request.max_length)
        model.cutoff.value = _finite(request.cutoff)
        u = np.ones(data.n_arcs)
        if request.fixed_zero is not None:
            u[request.fixed_zero] = 0.0
        model.u.value = u
        opts = {k: v for k, v in OPTIONS.items() if k != "output_flag"}
        if request.time_limit is not None:
            opts["time_limit"] = max(request.time_limit, 0.01)
        self.stop_flag.reset()
        began = time.perf_counter()
        with quiet_stdout(), warnings.catch_warnings(), _stoppable_highs(self.stop_flag):
            # a time limit is reported through the status; cvxpy also warns about it
            warnings.simplefilter("ignore", UserWarning)
            run_stoppable(
                lambda: model.problem.solve(
                    solver=cp.HIGHS, warm_start=False, verbose=False, **opts
                ),
                self.stop_flag.stop,
            )
        runtime = time.perf_counter() - began
        status = model.problem.status
        info: Any = model.problem.solver_stats.extra_stats  # highspy's HighsInfo
        has = (
            model.eta.value is not None
            and info is not None
            and info.primal_solution_status == highspy.kSolutionStatusFeasible
        )
        x = model.columns(data) if has else None
        obj = float(request.cost(data) @ x) if x is not None else math.inf
        if status == cp.OPTIMAL:
            tag = Status.OPTIMAL
        elif status in (cp.INFEASIBLE, cp.INFEASIBLE_INACCURATE):
            tag = Status.INFEASIBLE
        elif status == cp.USER_LIMIT:
            tag = Status.TIME_LIMIT
        else:
            raise RuntimeError(f"cvxpy/HiGHS stopped with status {status}")
        if tag is Status.INFEASIBLE:
            bound = request.cutoff if math.isfinite(request.cutoff) else math.inf
        else:
            bound = float(info.mip_dual_bound) if info is not None else -math.inf
        nodes = int(info.mip_node_count) if info is not None else 0
        return MilpSolve(tag, obj, bound, relative_gap(obj, bound), nodes, runtime, x)


def _finite(value: float) -> float:
    return BIG if math.isinf(value) else float(value)


@contextlib.contextmanager
def _stoppable_highs(flag: StopFlag) -> Iterator[None]:
    """While the block runs, every ``highspy.Highs()`` has ``flag``'s callbacks (module
    docstring)."""
    original = highspy.Highs
    highspy.Highs = lambda: flag.attach(original())  # type: ignore[assignment,misc]
    try:
        yield
    finally:
        highspy.Highs = original  # type: ignore[misc]
