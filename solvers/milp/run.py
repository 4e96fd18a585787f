r"""One MILP run: the model loaded on a backend, its incumbents, and solves the checker confirms.

Incumbents (warm starts and bounds)
    Feasible paths known before a solve -- from ``start`` (``greedy``: a width-1 beam search;
    ``label``: label-setting's front), from the caller's ``incumbents`` (e.g. the paper's
    heuristics, :func:`uavplan.heuristics.warm.warm_paths`) and from every earlier solve of the
    same run -- are checked by the checker and kept. For each solve the best incumbent within
    its constraints is used according to ``warm``:

    * ``cutoff`` -- ask only for strictly better solutions: objective cutoff just below the
      incumbent (by half of 1e-9 relative + 1e-6 m, or by one correction), and arcs eliminated
      by the bounds of :meth:`MilpData.removable` against it; with no incumbent within a
      solve's ε bound or length cap, against those alone. An ``infeasible`` answer proves
      the incumbent optimal. No MIP start is passed (it would violate the cutoff).
    * ``hint`` -- the incumbent as a MIP start (where the backend takes one,
      :attr:`~uavplan.solvers.milp.backends.base.Backend.takes_start`) with a cutoff just above its
      value, and the same elimination.
    * ``off`` -- nothing: every solve starts cold (the big-M baseline of the benchmarks).

The checker decides (:meth:`MilpRun.solve`)
    The model loosens every limit by the error rule's MILP margin
    (:mod:`uavplan.model.error_rule`), so it is a relaxation: every path the checker accepts
    is feasible in it, with room to spare for the solver's tolerances. Each solution's path
    goes through the checker. A path the checker rejects lies within that margin of a limit:
    a no-good row :math:`\sum_{(i,j) \in P} x_{ij} \le |P| - 1` cuts off exactly that path
    (no path the checker accepts uses all its arcs) and the solve goes on, so the answer is
    the checker's exact one. A rejected path further than twice the margin from every limit
    is a bug in the model or the backend: :class:`~uavplan.solvers.gate.CheckerRejected`.
"""

from __future__ import annotations

import dataclasses
import math
import time
from collections.abc import Callable, Sequence
from typing import Any

import numpy as np

from ...model import CheckReport, Instance, leg_lengths
from ...model.formulation import build_milp, loosen, removable_by
from ...model.option_error import OptionError
from ..gate import CheckerRejected, certain_report
from ..heartbeat import Heartbeat
from ..labels.setting import beam_paths, label_front
from ..status import Status
from .backends import MilpSolve, SolveRequest, make_backend

LENGTH = (1.0, 0.0)
"""Weights of the length objective."""

CORRECTIONS = (0.0, 1.0)
"""Weights of the corrections objective."""


def within_margin(
    instance: Instance, rows: Sequence[int], margin: float, failure_cap: float | None = None
) -> bool:
    """Whether ``rows`` is an elementary A-B path that breaks no limit by more than ``margin``.

    The flight is the error rule's (every unreliable correction failing with ``failure_cap``):
    the test that tells a solution cut off at a tolerance boundary from a bug.
    """
    rule = instance.rule
    if len(set(rows)) != len(rows) or rows[0] != instance.start or rows[-1] != instance.end:
        return False
    coords = instance.coords
    v = h = 0.0
    for a, b in zip(rows, rows[1:]):
        d = float(leg_lengths(coords[a], coords[b]))
        v, h = rule.grow(v, d), rule.grow(h, d)
        if not (v <= rule.v_limit[b] + margin and h <= rule.h_limit[b] + margin):
            return False
        if failure_cap is not None and bool(instance.unreliable[b]) and rule.is_correction(b):
            if rule.vertical[b]:
                v = rule.fail(v, failure_cap)
            else:
                h = rule.fail(h, failure_cap)
        else:
            v, h = rule.correct_one(b, v, h)
    return True


def enters_zone(instance: Instance, rows: Sequence[int]) -> bool:
    """Whether a straight leg of the path ``rows`` enters a no-fly zone of ``instance``."""
    if not instance.zones or len(rows) < 2:
        return False
    at = np.asarray(rows, dtype=np.int64)
    coords = instance.coords
    return bool(instance.zone_set.blocked(coords[at[:-1]], coords[at[1:]]).any())


class MilpRun:
    """One MILP run: the model on a backend, the incumbents, and the log of solves.

    Parameters
    ----------
    instance
        The instance.
    backend, formulation
        See :mod:`uavplan.solvers.milp.backends` and :mod:`uavplan.model.formulation`.
    start
        Source of the first incumbents: ``"none"``, ``"greedy"`` or ``"label"``.
    warm
        How incumbents are used: ``"cutoff"``, ``"hint"`` or ``"off"`` (module docstring).
    deadline
        ``time.perf_counter()`` value at which every solve stops.
    say
        Receives progress lines: one as each solve starts, one as it ends, and one whenever
        :data:`~uavplan.solvers.heartbeat.HEARTBEAT_SECONDS` pass in between without a line
        (:class:`~uavplan.solvers.heartbeat.Heartbeat`).
    solver_log
        Receives the solver's own progress lines (``None``: the solver stays silent, and runs
        without callbacks unless ``live``).
    incumbents
        Further feasible paths (point numbers, A to B) known in advance.
    failure_cap
        Solve Problem 3's all-fail flight instead (big-m; no label start, no MIP start):
        every path kept must be certain to arrive
        (:func:`~uavplan.solvers.gate.certain_report`).
    live
        Whether someone watches the solves (:attr:`watch`): the solver then runs with its
        callbacks even without ``solver_log``.

    Attributes
    ----------
    watch
        Called with the incumbent's value and the proved bound of the solve in hand as they
        change (where the backend reports them) and at each heartbeat; ``None``: nobody
        watches.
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
        live: bool = False,
    ) -> None:
        self.heartbeat = Heartbeat(say)
        self.watch: Callable[[float, float], None] | None = None
        self.live = (math.inf, -math.inf)
        """The incumbent's value and the bound of the solve in hand, as last reported."""
        self.instance, self.warm, self.deadline = instance, warm, deadline
        self.say = self.heartbeat.say
        self.backend_name, self.formulation, self.start = backend, formulation, start
        self.failure_cap = failure_cap
        began = time.perf_counter()
        self.data = build_milp(instance, formulation, failure_cap)
        log = None if solver_log is None else self.heartbeat.relay(solver_log)
        if log is None and live:
            log = _silent
        self.backend = make_backend(backend, instance, self.data, log)
        self.backend.on_bounds = self._bounds
        self.bounds = self.data.arc_bounds(instance)
        self.build_seconds = time.perf_counter() - began
        self.known: list[CheckReport] = []
        self.solves: list[dict[str, Any]] = []
        self.cuts = 0
        began = time.perf_counter()
        if start == "greedy":
            self._greedy()
        elif start == "label":
            for _, _, rows in label_front(instance).points:
                self.add(instance.ids_of(rows), "label-setting")
        for path in incumbents:
            self.add([int(p) for p in path], "a given incumbent")
        self.start_seconds = time.perf_counter() - began

    def _greedy(self) -> None:
        # width 1; the all-fail flight widens it until it finds a path (width 1 finds none on
        # the data sets)
        for width in (1,) if self.failure_cap is None else (1, 4, 16, 64):
            found = beam_paths(self.instance, width, failure_cap=self.failure_cap)
            for _, _, rows in found:
                self.add(self.instance.ids_of(rows), "the greedy")
            if found:
                return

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
        self.known.append(report)

    def best(
        self, weights: tuple[float, float], max_corrections: float, max_length: float
    ) -> CheckReport | None:
        """The incumbent with the least objective within the bounds (fewer corrections on ties)."""
        ok = [p for p in self.known if p.corrections <= max_corrections and p.length <= max_length]
        if not ok:
            return None
        return min(ok, key=lambda p: (value_of(weights, p), p.corrections, p.length))

    def solve(self, request: SolveRequest) -> MilpSolve:
        """Solve ``request``; keep the solution's path if the checker accepts it, else cut it
        off and solve again (module docstring), until a solve ends without a rejected path."""
        while True:
            s = self.backend.solve(request)
            if s.x is None:
                return s
            rows = self.data.path_rows(s.x, self.instance.start)
            ids = self.instance.ids_of(rows)
            report = certain_report(self.instance, ids, self.failure_cap)
            if report.feasible:
                self.known.append(report)
                return s
            margin = 2.0 * self.instance.rule.milp_margin
            # A leg into a no-fly zone is no margin case: the zones leave the arc set itself.
            if enters_zone(self.instance, rows) or not within_margin(
                self.instance, rows, margin, self.failure_cap
            ):
                raise CheckerRejected(
                    f"the MILP on {self.backend_name} returned path {ids} that the checker "
                    f"rejects: {report.first_violation}"
                )
            if not self.backend.takes_no_good:
                raise OptionError(
                    "backend",
                    f"{self.backend_name} cannot add the no-good row that cuts off {ids}, a "
                    f"solution within the model's margin of a limit: {report.first_violation}",
                )
            self.backend.add_no_good(self.data.arc_columns(self.instance, rows))
            self.cuts += 1
            self.say(
                f"  cut off path {ids}, within the model's margin of a limit: "
                f"{report.first_violation}"
            )
            left = self.deadline - time.perf_counter()
            if left <= 0:
                return dataclasses.replace(s, status=Status.TIME_LIMIT, objective=math.inf, x=None)
            if request.time_limit is not None:
                request = dataclasses.replace(request, time_limit=left)

    def minimise(
        self,
        what: str,
        weights: tuple[float, float],
        max_corrections: float = math.inf,
        max_length: float = math.inf,
    ) -> tuple[CheckReport | None, float, Status]:
        """Minimise ``weights`` · (length, corrections) within the bounds.

        Returns the best path known afterwards (``None`` if none), a proved lower bound on the
        objective, and :attr:`Status.OPTIMAL`, :attr:`Status.INFEASIBLE` or
        :attr:`Status.TIME_LIMIT`.
        """
        integral = weights[0] == 0.0
        inc = self.best(weights, max_corrections, max_length)
        cutoff, start, fixed = math.inf, None, None
        if inc is not None and self.warm != "off":
            value = value_of(weights, inc)
            if self.warm == "cutoff":
                # half the package's tolerance below the incumbent: an "infeasible" answer
                # then proves it optimal to within that tolerance
                cutoff = value - 0.5 if integral else value - 0.5 * tolerance(value, weights)
            else:
                cutoff = value + 0.5 if integral else loosen(value)
                if self.backend.takes_start:
                    start = self.data.solution(self.instance, inc.path)
            fixed = self._eliminate(weights, cutoff, max_corrections, max_length)
        elif self.warm != "off" and (math.isfinite(max_corrections) or math.isfinite(max_length)):
            # no incumbent within the bounds, but the bounds alone still rule arcs out
            fixed = removable_by(self.bounds, max_length, max_corrections)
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
        head = self._head(what, max_corrections)
        rows, cols = self.data.shape
        arcs = "" if fixed is None else f", {int(fixed.sum())} arcs fixed to 0"
        self.say(f"{head}: started, {cols} columns, {rows} rows{arcs}")
        self.live = (math.inf if inc is None else value_of(weights, inc), -math.inf)
        with self.heartbeat.beating(lambda seconds: self._beat(head, seconds)):
            s = self.solve(request)
        self._log(what, max_corrections, max_length, inc, fixed, s)
        return self._outcome(s, weights, inc, cutoff, max_corrections, max_length)

    def _bounds(self, incumbent: float, bound: float) -> None:
        """A backend's report during a solve: the best value known (the run's incumbent's, if
        better: a cutoff hides it from the solver) and the solver's bound."""
        known, _ = self.live
        self.live = (min(known, incumbent), bound)
        if self.watch is not None:
            self.watch(*self.live)

    def _beat(self, head: str, seconds: float) -> str:
        """The heartbeat's line: how long the solve has run, and its numbers if known."""
        if self.watch is not None:
            self.watch(*self.live)
        incumbent, bound = self.live
        numbers = "".join(
            f", {name} {value:.6g}"
            for name, value in (("incumbent", incumbent), ("bound", bound))
            if math.isfinite(value)
        )
        return f"{head}: still solving, {seconds:.0f} s{numbers}"

    def _head(self, what: str, max_corrections: float) -> str:
        """The start of each progress line of a solve: backend, formulation, objective."""
        cap = "" if math.isinf(max_corrections) else f" <= {max_corrections:g} corrections"
        return f"  {self.backend_name} ({self.formulation}) min {what}{cap}"

    def _outcome(
        self,
        s: MilpSolve,
        weights: tuple[float, float],
        inc: CheckReport | None,
        cutoff: float,
        max_corrections: float,
        max_length: float,
    ) -> tuple[CheckReport | None, float, Status]:
        best = self.best(weights, max_corrections, max_length)
        if s.status is Status.INFEASIBLE and best is None:
            return None, math.inf, Status.INFEASIBLE
        bound = s.bound if s.status is not Status.INFEASIBLE else cutoff
        if s.status is Status.TIME_LIMIT and not bound < math.inf:
            bound = -math.inf  # no dual bound yet
        if inc is not None and self.warm != "off":
            bound = min(bound, value_of(weights, inc))
        if weights[0] == 0.0 and math.isfinite(bound):
            bound = math.ceil(bound - 1e-9)
        if best is None:
            return None, bound, Status.TIME_LIMIT
        value = value_of(weights, best)
        proved = s.status is not Status.TIME_LIMIT or value - bound <= tolerance(value, weights)
        return best, bound, Status.OPTIMAL if proved else Status.TIME_LIMIT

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
        inc: CheckReport | None,
        fixed: np.ndarray | None,
        s: MilpSolve,
    ) -> None:
        entry = {
            "objective": what,
            "max_corrections": None if math.isinf(max_corrections) else max_corrections,
            "max_length": None if math.isinf(max_length) else max_length,
            "incumbent": None if inc is None else [inc.corrections, inc.length],
            "eliminated_arcs": 0 if fixed is None else int(fixed.sum()),
            "status": s.status.value,
            "value": s.objective,
            "bound": s.bound,
            "gap": s.gap,
            "nodes": s.nodes,
            "runtime_s": s.runtime,
        }
        self.solves.append(entry)
        if s.status is Status.INFEASIBLE and inc is not None and self.warm != "off":
            outcome = f"nothing beats the incumbent {_value_text(what, inc)}, which is optimal"
        else:
            outcome = f"{s.status.value}, {s.objective:.6g} (bound {s.bound:.6g})"
        self.say(f"{self._head(what, max_corrections)}: {outcome} in {s.runtime:.1f} s")


def _silent(_line: str) -> None:
    pass


def _value_text(what: str, p: CheckReport) -> str:
    if what == "corrections":
        return f"({p.corrections} corrections)"
    return f"({p.corrections} corrections, {p.length:.6g} m)"


def value_of(weights: tuple[float, float], p: CheckReport) -> float:
    """``weights`` · (length, corrections) of a checked path."""
    return weights[0] * p.length + weights[1] * p.corrections


def tolerance(value: float, weights: tuple[float, float]) -> float:
    """The package's tolerance on an objective value: half a correction, or 1e-9 relative
    plus 1e-6 m (scaled by the length weight)."""
    return 0.5 if weights[0] == 0.0 else 1e-9 * abs(value) + 1e-6 * weights[0]
