r"""Exact Problem 1 by MILP on any backend: the ε-constraint front, lexicographic, weighted.

Drivers
    * ``pareto`` -- the ε-constraint method: :math:`k_{min}` = fewest corrections,
      :math:`L^*` = shortest length at any count, then for :math:`k = k_{min}, k_{min}+1, \dots`
      the shortest path with at most k corrections, until it reaches :math:`L^*`; a k whose
      length does not beat k - 1 is not a front point.
    * ``min-corrections`` and ``min-length`` -- the two lexicographic orders: fewest
      corrections then shortest, and shortest then fewest corrections (a second stage under an
      ε bound or a length cap set to the first stage's optimum).
    * ``weighted`` -- the paper's Eq. 14, one scalarised solve with preference
      :math:`\alpha \in (0, 1)`:

      .. math:: F_\alpha = \alpha \frac{L}{|AB|} + (1 - \alpha) \frac{K}{c_A}

      with :math:`|AB|` the straight distance from A to B and :math:`c_A \ge 1` the fewest
      correction points of any arc path from A to B (breadth-first, errors ignored), so both
      terms are about 1 on a good path. The normalisation only rescales α; which front points
      a weighted sum can reach does not depend on it. A minimiser of :math:`F_\alpha` with
      :math:`0 < \alpha < 1` is always a front point: a path with no more corrections and a
      shorter length would have a smaller :math:`F_\alpha`. It is a *supported* point -- on the
      lower convex hull of the front. A front point strictly above the segment joining two
      others is *unsupported*: no α reaches it, and only the ε-constraint (or lexicographic)
      drivers find it. :func:`weighted_ranges` gives each front point's α interval.

Incumbents (warm starts and bounds)
    Feasible paths known before a solve -- from ``start`` (``greedy``: a width-1 beam search;
    ``label``: label-setting's front), from the caller's ``incumbents`` (e.g. the paper's
    heuristics, :func:`uavplan.heuristics.warm.warm_paths`) and from every earlier solve of the
    same run -- are checked by the checker and kept. For each solve the best incumbent within
    its constraints is used according to ``warm``:

    * ``cutoff`` -- ask only for strictly better solutions: objective cutoff just below the
      incumbent (by half of 1e-9 relative + 1e-6 m, or by one correction), and arcs eliminated
      by the bounds of :meth:`MilpData.removable` against it. An ``infeasible`` answer proves
      the incumbent optimal. No MIP start is passed (it would violate the cutoff).
    * ``hint`` -- the incumbent as a MIP start (where the backend honours it) with a cutoff just
      above its value, and the same elimination.
    * ``off`` -- nothing: every solve starts cold (the big-M baseline of the benchmarks).

Every returned path goes through :func:`~uavplan.solvers.result.certified_point`.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from ..model import CheckReport, Instance
from ..model.formulation import build_milp, loosen, removable_by
from .backends import MilpSolve, SolveRequest, make_backend
from .labeling import beam_paths, label_front
from .result import (
    CheckerRejected,
    FrontPoint,
    Result,
    Status,
    certain_report,
    certified_point,
    same_length,
)

STARTS = ("none", "greedy", "label")
WARM = ("cutoff", "hint", "off")


def eq14_weights(instance: Instance, alpha: float) -> tuple[float, float]:
    """``(w_length, w_corrections)`` of :math:`F_\\alpha` (module docstring)."""
    ab = float(np.linalg.norm(instance.coords[instance.end] - instance.coords[instance.start]))
    c_a = max(1.0, float(instance.arcs.corrections_to_end[instance.start]))
    return alpha / max(ab, 1e-12), (1.0 - alpha) / c_a


def weighted_ranges(
    instance: Instance, front: list[tuple[int, float]]
) -> list[tuple[float, float] | None]:
    """For each front point ``(corrections, length)``, the α interval on which it minimises
    :math:`F_\\alpha`, or ``None`` if it is unsupported (no α in (0, 1) reaches it)."""
    out: list[tuple[float, float] | None] = []
    wl, wk = eq14_weights(instance, 1.0)[0], eq14_weights(instance, 0.0)[1]
    for k, L in front:
        lo, hi = 0.0, 1.0
        for k2, L2 in front:
            if (k2, L2) == (k, L):
                continue
            dl, dk = wl * (L - L2), wk * (k - k2)
            # alpha*dl + (1-alpha)*dk <= 0  <=>  alpha*(dl - dk) <= -dk
            coef, rhs = dl - dk, -dk
            if coef > 0:
                hi = min(hi, rhs / coef)
            elif coef < 0:
                lo = max(lo, rhs / coef)
            elif rhs < 0:
                hi = -1.0
        out.append((lo, hi) if lo < hi else None)
    return out


@dataclass(frozen=True)
class _Known:
    report: CheckReport

    @property
    def corrections(self) -> int:
        return self.report.corrections

    @property
    def length(self) -> float:
        return self.report.length


class MilpRun:
    """One MILP run: the model on a backend, the incumbents, and the log of solves.

    Parameters
    ----------
    instance
        The instance.
    backend, formulation
        See :mod:`uavplan.solvers.backends` and :mod:`uavplan.model.formulation`.
    start
        Source of the first incumbents: ``"none"``, ``"greedy"`` or ``"label"``.
    incumbents
        Further feasible paths (point numbers, A to B) known in advance.
    warm
        How incumbents are used: ``"cutoff"``, ``"hint"`` or ``"off"`` (module docstring).
    deadline
        ``time.perf_counter()`` value at which every solve stops.
    say
        Receives one progress line per solve.
    solver_log
        Receives the solver's own progress lines (``None``: the solver stays silent, and runs
        without callbacks).
    failure_cap
        Solve Problem 3's all-fail flight instead (big-m; no label start, no MIP start):
        every path kept must be certain to arrive
        (:func:`~uavplan.solvers.result.certain_report`).
    """

    def __init__(
        self,
        instance: Instance,
        backend: str,
        formulation: str,
        start: str,
        warm: str,
        deadline: float,
        say: Callable[[str], None],
        solver_log: Callable[[str], None] | None = None,
        incumbents: Sequence[Sequence[int]] = (),
        failure_cap: float | None = None,
    ) -> None:
        if failure_cap is not None and (start == "label" or warm == "hint"):
            raise ValueError("the all-fail MILP takes no label start and no MIP start")
        if start not in STARTS:
            raise ValueError(f"unknown start {start!r} (expected one of {', '.join(STARTS)})")
        if warm not in WARM:
            raise ValueError(f"unknown warm mode {warm!r} (expected one of {', '.join(WARM)})")
        self.instance, self.warm, self.deadline, self.say = instance, warm, deadline, say
        self.backend_name, self.formulation = backend, formulation
        self.failure_cap = failure_cap
        began = time.perf_counter()
        self.data = build_milp(instance, formulation, failure_cap)
        self.backend = make_backend(backend, instance, self.data, solver_log)
        self.bounds = self.data.arc_bounds(instance)
        self.build_seconds = time.perf_counter() - began
        self.known: list[_Known] = []
        self.solves: list[dict[str, Any]] = []
        began = time.perf_counter()
        if start == "greedy":
            # width 1; the all-fail flight widens it until it finds a path (width 1 finds none
            # on the data sets)
            for width in (1,) if failure_cap is None else (1, 4, 16, 64):
                found = beam_paths(instance, width, failure_cap=failure_cap)
                for _, _, rows in found:
                    self.add(instance.ids_of(rows), "the greedy")
                if found:
                    break
        elif start == "label":
            for _, _, rows in label_front(instance).points:
                self.add(instance.ids_of(rows), "label-setting")
        for path in incumbents:
            self.add([int(p) for p in path], "a given incumbent")
        self.start_seconds = time.perf_counter() - began

    def add(self, path: list[int], source: str) -> None:
        """Keep a feasible path (point numbers) found by ``source`` as an incumbent.

        Raises
        ------
        CheckerRejected
            If the checker rejects the path: ``source`` has a bug.
        """
        report = certain_report(self.instance, path, self.failure_cap)
        if not report.feasible:
            raise CheckerRejected(
                f"{source} returned path {path} that the checker rejects: {report.first_violation}"
            )
        self.known.append(_Known(report))

    def best(
        self, weights: tuple[float, float], max_corrections: float, max_length: float
    ) -> _Known | None:
        """The incumbent with the least objective within the bounds (fewer corrections on ties)."""
        ok = [p for p in self.known if p.corrections <= max_corrections and p.length <= max_length]
        if not ok:
            return None
        return min(ok, key=lambda p: (_value(weights, p), p.corrections, p.length))

    def minimise(
        self,
        what: str,
        weights: tuple[float, float],
        max_corrections: float = math.inf,
        max_length: float = math.inf,
    ) -> tuple[_Known | None, float, str]:
        """Minimise ``weights`` · (length, corrections) within the bounds.

        Returns the best path known afterwards (``None`` if none), a proved lower bound on the
        objective, and ``"optimal"``, ``"infeasible"`` or ``"time_limit"``.
        """
        integral = weights[0] == 0.0
        inc = self.best(weights, max_corrections, max_length)
        cutoff, start, fixed = math.inf, None, None
        if inc is not None and self.warm != "off":
            value = _value(weights, inc)
            if self.warm == "cutoff":
                # half the package's tolerance below the incumbent: an "infeasible" answer
                # then proves it optimal to within that tolerance
                cutoff = value - 0.5 if integral else value - 0.5 * _tol(value, weights)
            else:
                cutoff = value + 0.5 if integral else loosen(value)
                if self.backend.honours_start:
                    start = self.data.solution(self.instance, inc.report.path)
            fixed = self._eliminate(weights, cutoff, max_corrections, max_length)
        left = self.deadline - time.perf_counter()
        request = SolveRequest(
            weights=weights,
            max_corrections=max_corrections,
            max_length=max_length,
            cutoff=cutoff,
            fixed_zero=fixed,
            start=start,
            time_limit=None if math.isinf(left) else max(left, 0.0),
        )
        s = self.backend.solve(request)
        self._log(what, max_corrections, max_length, inc, fixed, s)
        if s.x is not None:
            rows = self.data.path_rows(s.x, self.instance.start)
            self.add(self.instance.ids_of(rows), f"the MILP on {self.backend_name}")
        best = self.best(weights, max_corrections, max_length)
        if s.status == "infeasible" and best is None:
            return None, math.inf, "infeasible"
        bound = s.bound if s.status != "infeasible" else cutoff
        if s.status == "time_limit" and not bound < math.inf:
            bound = -math.inf  # no dual bound yet
        if inc is not None and self.warm != "off":
            bound = min(bound, _value(weights, inc))
        if integral and math.isfinite(bound):
            bound = math.ceil(bound - 1e-9)
        assert best is not None or s.status == "time_limit"
        if best is None:
            return None, bound, "time_limit"
        value = _value(weights, best)
        proved = s.status in ("optimal", "infeasible") or value - bound <= _tol(value, weights)
        return best, bound, "optimal" if proved else "time_limit"

    def _eliminate(
        self,
        weights: tuple[float, float],
        cutoff: float,
        max_corrections: float,
        max_length: float,
    ) -> np.ndarray:
        length_lb, corr_lb = self.bounds
        value_lb = np.zeros(self.data.n_arcs)
        for w, lb in zip(weights, (length_lb, corr_lb)):
            if w:  # an unreachable arc has an infinite bound, and 0 * inf is not 0
                value_lb = value_lb + w * lb
        slack = 0.25 if weights[0] == 0.0 else 1e-9 * abs(cutoff) + 1e-6 * weights[0]
        out = value_lb > cutoff + slack
        out |= removable_by(self.bounds, max_length, max_corrections)
        return out

    def _log(
        self,
        what: str,
        max_corrections: float,
        max_length: float,
        inc: _Known | None,
        fixed: np.ndarray | None,
        s: MilpSolve,
    ) -> None:
        entry = {
            "objective": what,
            "max_corrections": None if math.isinf(max_corrections) else max_corrections,
            "max_length": None if math.isinf(max_length) else max_length,
            "incumbent": None if inc is None else [inc.corrections, inc.length],
            "eliminated_arcs": 0 if fixed is None else int(fixed.sum()),
            "status": s.status,
            "value": s.objective,
            "bound": s.bound,
            "gap": s.gap,
            "nodes": s.nodes,
            "runtime_s": s.runtime,
        }
        self.solves.append(entry)
        cap = "" if math.isinf(max_corrections) else f" <= {max_corrections:g} corrections"
        if s.status == "infeasible" and inc is not None and self.warm != "off":
            outcome = f"nothing beats the incumbent {_value_text(what, inc)}, which is optimal"
        else:
            outcome = f"{s.status}, {s.objective:.6g} (bound {s.bound:.6g})"
        self.say(
            f"  {self.backend_name} ({self.formulation}) min {what}{cap}: {outcome} "
            f"in {s.runtime:.1f} s"
        )


def _value_text(what: str, p: _Known) -> str:
    if what == "corrections":
        return f"({p.corrections} corrections)"
    return f"({p.corrections} corrections, {p.length:.6g} m)"


def _value(weights: tuple[float, float], p: _Known) -> float:
    return weights[0] * p.length + weights[1] * p.corrections


def _tol(value: float, weights: tuple[float, float]) -> float:
    return 0.5 if weights[0] == 0.0 else 1e-9 * abs(value) + 1e-6 * weights[0]


LENGTH = (1.0, 0.0)
CORRECTIONS = (0.0, 1.0)


def milp_front(
    instance: Instance,
    objective: str,
    *,
    backend: str = "highs",
    formulation: str = "arc-flow",
    start: str = "greedy",
    warm: str = "cutoff",
    preference: float | None = None,
    time_limit: float | None = None,
    progress: Callable[[str], None] | None = None,
    incumbents: Sequence[Sequence[int]] = (),
    failure_cap: float | None = None,
) -> Result:
    """Solve Problem 1 by MILP and return the front (see the module docstring).

    ``objective`` is ``"pareto"``, ``"min-corrections"``, ``"min-length"`` or ``"weighted"``
    (with ``preference`` α in (0, 1)); ``incumbents`` are feasible paths (point numbers) known
    in advance, used like ``start``'s. With ``failure_cap`` the front is that of Problem 3's
    probability-1 paths (the all-fail flight; see :class:`MilpRun`).
    """
    began = time.perf_counter()
    deadline = math.inf if time_limit is None else began + time_limit
    say = progress or (lambda _msg: None)
    run = MilpRun(
        instance,
        backend,
        formulation,
        start,
        warm,
        deadline,
        say,
        progress,
        incumbents,
        failure_cap,
    )
    chain = float(instance.arcs.distance_to_end[instance.start])
    method = "milp"

    def point(p: _Known, proved: bool, bound: float) -> FrontPoint:
        status = Status.OPTIMAL if proved else Status.TIME_LIMIT
        return certified_point(instance, list(p.report.path), status, max(bound, chain), method)

    def done(points: list[FrontPoint], status: Status, reason: str | None = None) -> Result:
        stats = {
            "backend": backend,
            "formulation": formulation,
            "start": start,
            "warm": warm,
            "build_s": run.build_seconds,
            "start_s": run.start_seconds,
            "solves": run.solves,
            "rows": run.data.shape[0],
            "columns": run.data.shape[1],
        }
        return Result(
            instance.name,
            method,
            objective,
            points,
            status,
            time.perf_counter() - began,
            reason=reason,
            stats=stats,
        )

    if objective == "weighted":
        if preference is None or not 0.0 < preference < 1.0:
            raise ValueError("the weighted objective needs a preference alpha in (0, 1)")
        w = eq14_weights(instance, preference)
        p, bound, status = run.minimise("weighted", w)
        if status == "infeasible":
            return done(
                [], Status.INFEASIBLE, f"{backend} proved that no path satisfies the error limits"
            )
        if p is None:
            return done([], Status.TIME_LIMIT, "time limit reached before any path was found")
        proved = status == "optimal"
        pt = point(p, proved, p.length if proved else chain)
        return done(
            [pt],
            Status.OPTIMAL if proved else Status.TIME_LIMIT,
            None if proved else "time limit reached before the weighted optimum was proved",
        )

    first, _, status = run.minimise("corrections", CORRECTIONS)
    if status == "infeasible":
        return done(
            [], Status.INFEASIBLE, f"{backend} proved that no path satisfies the error limits"
        )
    if status != "optimal":
        return done(
            [point(first, False, chain)] if first is not None else [],
            Status.TIME_LIMIT,
            "time limit reached before the fewest corrections were proved",
        )
    assert first is not None
    k_min = first.corrections
    if objective == "min-corrections":
        p, bound, status = run.minimise("length", LENGTH, max_corrections=k_min)
        assert p is not None
        if status == "optimal":
            return done([point(p, True, bound)], Status.OPTIMAL)
        return done(
            [point(p, False, bound)],
            Status.TIME_LIMIT,
            f"time limit reached before the shortest path with {k_min} corrections was proved",
        )
    shortest, short_bound, status = run.minimise("length", LENGTH)
    assert shortest is not None
    if status != "optimal":
        return done(
            [point(shortest, False, short_bound)],
            Status.TIME_LIMIT,
            "time limit reached before the shortest length was proved",
        )
    if objective == "min-length":
        lex, _, status = run.minimise(
            "corrections", CORRECTIONS, max_length=loosen(shortest.length)
        )
        if status == "optimal" and lex is not None:
            p, bound, status = run.minimise("length", LENGTH, max_corrections=lex.corrections)
            if status == "optimal" and p is not None:
                return done([point(p, True, bound)], Status.OPTIMAL)
        return done(
            [point(lex or shortest, False, short_bound)],
            Status.TIME_LIMIT,
            "time limit reached before the fewest corrections at the shortest length were proved",
        )
    points: list[FrontPoint] = []
    k = k_min
    while True:
        p, bound, status = run.minimise("length", LENGTH, max_corrections=k)
        assert p is not None
        if status != "optimal":
            fp = point(p, False, bound)
            if not points or fp.length < points[-1].length:
                points.append(fp)
            return done(
                points,
                Status.TIME_LIMIT,
                f"time limit reached in the ε-constraint sweep at {k} corrections; the points "
                "before it are proved",
            )
        fp = point(p, True, bound)
        if not points or (
            fp.length < points[-1].length and not same_length(fp.length, points[-1].length)
        ):
            points.append(fp)
        if same_length(fp.length, shortest.length):
            return done(points, Status.OPTIMAL)
        k += 1
