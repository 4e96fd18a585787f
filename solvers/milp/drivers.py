r"""Exact Problem 1 by MILP on any backend: the ε-constraint front, lexicographic, weighted.

Drivers
    * ``pareto`` -- the ε-constraint method: :math:`k_{min}` = fewest corrections,
      :math:`L^*` = shortest length at any count, then for :math:`k = k_{min}, k_{min}+1, \dots`
      the shortest path with at most k corrections, until it reaches :math:`L^*`; a k whose
      length is not strictly shorter than the last front point's (by more than the length
      tolerance, :mod:`uavplan.solvers.front_order`) is not a front point. With
      :data:`SHORTEST_FIRST` off (the default), :math:`L^*` waits for the sweep's first
      stall, a k whose length is no such improvement:
      the shortest-length solve then starts from the sweep's incumbents, and against the last
      front point as a cutoff its arc elimination leaves few arcs (200 km instance, arc-pair:
      37 of 128 749 arcs, against 2 787 with the greedy path's cutoff). If it finds a shorter
      path, the sweep goes on to it. Either order gives the same front: each point is the
      proved shortest at its k, and the sweep stops only at a proved :math:`L^*`.
      Where the model bounds the corrections from below (the lower end of its (ε) row,
      :mod:`uavplan.model.formulation`) and an incumbent meets that bound, the bound proves
      :math:`k_{min}` and the fewest-corrections solve is skipped; with arc-pair, whose bound
      is tight on the data sets, the sweep starts at the bound (a probe), and only if no path
      meets it does the fewest-corrections solve run.
    * ``min-corrections`` and ``min-length`` -- the two lexicographic orders: fewest
      corrections then shortest, and shortest then fewest corrections (a second stage under an
      ε bound or a length cap set to the first stage's optimum).
    * ``weighted`` -- the paper's Eq. 14 (:mod:`uavplan.solvers.milp.eq14`), one scalarised solve
      with preference :math:`\alpha \in (0, 1)`; it reaches the supported points only.

Each solve is one :meth:`~uavplan.solvers.milp.run.MilpRun.minimise` of a run that keeps the
incumbents (warm starts, bounds) and has the checker confirm every solution. Every returned
path goes through :func:`~uavplan.solvers.gate.certified_point`; a point the time limit left
unproved has status ``feasible``.

Progress
    ``pareto`` calls ``on_step`` with a :class:`~uavplan.solvers.step.Step` as each budget's
    solve starts, as the solver reports a new incumbent or bound and at each heartbeat, and as
    the solve ends, with the points proved so far. The sweep visits at most the budgets from
    its first to the number of correction points, and once the shortest path is known, to
    that path's corrections (the sweep reaches its length there at the latest).
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Sequence

from ...model import CheckReport, Instance
from ...model.formulation import loosen
from ..gate import certified_point
from ..pipeline.task import Task
from ..result import FrontPoint, Result
from ..status import Status, point_status
from ..step import OnStep, Step
from ..tolerance import same_length, strictly_shorter
from .eq14 import eq14_weights
from .run import CORRECTIONS, LENGTH, MilpRun

SHORTEST_FIRST = False
"""Whether ``pareto`` solves the shortest length before the sweep (the order before) rather
than at the sweep's first stall (module docstring); a benchmark may set it to compare."""


class _Drive:
    """A run and what every driver needs to report on it."""

    def __init__(
        self,
        instance: Instance,
        run: MilpRun,
        objective: str,
        began: float,
        on_step: OnStep | None = None,
    ) -> None:
        self.instance, self.run, self.objective, self.began = instance, run, objective, began
        self.chain = float(instance.arcs.distance_to_end[instance.start])
        self.on_step = on_step
        self.points: list[FrontPoint] = []
        """The sweep's front so far (``pareto``)."""
        self.first: int | None = None
        self.budget = 0
        self.last = max(instance.n - 2, 0)
        """The last budget the sweep may visit (module docstring)."""

    def start_budget(self, k: int) -> None:
        """Report the sweep's solve at ``k`` corrections as started, and watch it."""
        if self.on_step is None:
            return
        if self.first is None:
            self.first = k
        self.budget = k
        self.run.watch = lambda incumbent, bound: self._emit(incumbent, bound, False, False)
        self._emit(*self.run.live, ended=False, exact=False)

    def end_budget(self, incumbent: float, bound: float) -> None:
        """Report the sweep's solve at the budget in hand as ended."""
        if self.on_step is None or self.first is None:
            return
        self.run.watch = None
        self._emit(incumbent, bound, ended=True, exact=False)

    def _emit(self, incumbent: float, bound: float, ended: bool, exact: bool) -> None:
        assert self.on_step is not None and self.first is not None
        index = self.budget - self.first + 1
        total = index if exact else max(self.last - self.first + 1, index)
        elapsed = time.perf_counter() - self.began
        self.on_step(
            Step("milp", index, total, exact, self.budget, incumbent, bound, elapsed,
                 tuple(self.points), ended)
        )  # fmt: skip

    def point(self, p: CheckReport, proved: bool, bound: float) -> FrontPoint:
        status = point_status(proved)
        return certified_point(self.instance, list(p.path), status, max(bound, self.chain), "milp")

    def done(self, points: list[FrontPoint], status: Status, reason: str | None = None) -> Result:
        run = self.run
        if self.on_step is not None and self.first is not None:
            self.run.watch = None
            self.points = list(points)
            last = points[-1] if points else None
            length = math.inf if last is None else last.length
            self._emit(length, -math.inf if last is None else last.bound, True, True)
        stats = {
            "backend": run.backend_name,
            "formulation": run.formulation,
            "start": run.start,
            "warm": run.warm,
            "build_s": run.build_seconds,
            "start_s": run.start_seconds,
            "solves": run.solves,
            "cuts": run.cuts,
            "rows": run.data.shape[0],
            "columns": run.data.shape[1],
        }
        return Result(
            self.instance.name,
            "milp",
            self.objective,
            points,
            status,
            time.perf_counter() - self.began,
            reason=reason,
            stats=stats,
        )

    def infeasible(self) -> Result:
        return self.done(
            [],
            Status.INFEASIBLE,
            f"{self.run.backend_name} proved that no path satisfies the error limits",
        )


def milp_front(
    instance: Instance,
    objective: str,
    *,
    backend: str = "highs",
    formulation: str = "arc-pair",
    start: str = "greedy",
    warm: str = "cutoff",
    preference: float | None = None,
    time_limit: float | None = None,
    progress: Callable[[str], None] | None = None,
    incumbents: Sequence[Sequence[int]] = (),
    failure_cap: float | None = None,
    on_step: OnStep | None = None,
) -> Result:
    """Solve Problem 1 by MILP and return the front (see the module docstring).

    ``objective`` is ``"pareto"``, ``"min-corrections"``, ``"min-length"`` or ``"weighted"``
    (with ``preference`` α in (0, 1)); ``incumbents`` are feasible paths (point numbers) known
    in advance, used like ``start``'s. With ``failure_cap`` the front is that of Problem 3's
    probability-1 paths (the all-fail flight; see :class:`~uavplan.solvers.milp.run.MilpRun`).
    ``on_step`` receives the ``pareto`` sweep's steps (module docstring).
    """
    began = time.perf_counter()
    deadline = math.inf if time_limit is None else began + time_limit
    say = progress or (lambda _msg: None)
    run = MilpRun(
        instance, backend, formulation, start, warm, deadline, say, progress, incumbents,
        failure_cap, live=on_step is not None,
    )  # fmt: skip
    drive = _Drive(instance, run, objective, began, on_step if objective == "pareto" else None)
    if objective == "weighted":
        assert preference is not None
        return _weighted(drive, preference)
    if objective == "pareto" and not SHORTEST_FIRST:
        return _sweep(drive)
    first, _, status = run.minimise("corrections", CORRECTIONS)
    if status is Status.INFEASIBLE:
        return drive.infeasible()
    if status is not Status.OPTIMAL:
        return drive.done(
            [drive.point(first, False, drive.chain)] if first is not None else [],
            Status.TIME_LIMIT,
            "time limit reached before the fewest corrections were proved",
        )
    assert first is not None
    if objective == "min-corrections":
        return _min_corrections(drive, first.corrections)
    shortest, short_bound, status = run.minimise("length", LENGTH)
    assert shortest is not None
    if status is not Status.OPTIMAL:
        return drive.done(
            [drive.point(shortest, False, short_bound)],
            Status.TIME_LIMIT,
            "time limit reached before the shortest length was proved",
        )
    if objective == "min-length":
        return _min_length(drive, shortest, short_bound)
    return _pareto(drive, first.corrections, shortest)


def _weighted(drive: _Drive, preference: float) -> Result:
    p, _, status = drive.run.minimise("weighted", eq14_weights(drive.instance, preference))
    if status is Status.INFEASIBLE:
        return drive.infeasible()
    if p is None:
        return drive.done([], Status.TIME_LIMIT, "time limit reached before any path was found")
    if status is Status.OPTIMAL:
        return drive.done([drive.point(p, True, p.length)], Status.OPTIMAL)
    return drive.done(
        [drive.point(p, False, drive.chain)],
        Status.TIME_LIMIT,
        "time limit reached before the weighted optimum was proved",
    )


def _min_corrections(drive: _Drive, k_min: int) -> Result:
    p, bound, status = drive.run.minimise("length", LENGTH, max_corrections=k_min)
    assert p is not None
    if status is Status.OPTIMAL:
        return drive.done([drive.point(p, True, bound)], Status.OPTIMAL)
    return drive.done(
        [drive.point(p, False, bound)],
        Status.TIME_LIMIT,
        f"time limit reached before the shortest path with {k_min} corrections was proved",
    )


def _min_length(drive: _Drive, shortest: CheckReport, short_bound: float) -> Result:
    run = drive.run
    lex, _, status = run.minimise("corrections", CORRECTIONS, max_length=loosen(shortest.length))
    if status is Status.OPTIMAL and lex is not None:
        p, bound, status = run.minimise("length", LENGTH, max_corrections=lex.corrections)
        if status is Status.OPTIMAL and p is not None:
            return drive.done([drive.point(p, True, bound)], Status.OPTIMAL)
    return drive.done(
        [drive.point(lex or shortest, False, short_bound)],
        Status.TIME_LIMIT,
        "time limit reached before the fewest corrections at the shortest length were proved",
    )


def _fewest(drive: _Drive) -> tuple[int | None, Result | None]:
    """Where the sweep starts: the model's own lower bound on the corrections when an
    incumbent meets it or (arc-pair) a probe may; else the fewest-corrections solve's optimum.
    Returns (k, None), (None, the result) when that solve ends the run, or (None, None) to
    probe at :func:`_model_fewest`."""
    run = drive.run
    lb = _model_fewest(run)
    inc = run.best(CORRECTIONS, math.inf, math.inf)
    if lb is not None and inc is not None and inc.corrections < lb:
        raise RuntimeError(
            f"the checked path {list(inc.path)} makes {inc.corrections} corrections, fewer than "
            f"the model's lower bound {lb}: the bound is wrong"
        )
    if lb is not None and inc is not None and inc.corrections == lb:
        run.say(f"  the incumbent's {lb} corrections meet the model's lower bound: the fewest")
        return lb, None
    if lb is not None and run.formulation == "arc-pair":
        return None, None
    first, _, status = run.minimise("corrections", CORRECTIONS)
    if status is Status.INFEASIBLE:
        return None, drive.infeasible()
    if status is not Status.OPTIMAL:
        return None, drive.done(
            [drive.point(first, False, drive.chain)] if first is not None else [],
            Status.TIME_LIMIT,
            "time limit reached before the fewest corrections were proved",
        )
    assert first is not None
    return first.corrections, None


def _model_fewest(run: MilpRun) -> int | None:
    """The lower end of the model's (ε) row, if it has one (arc-flow, arc-pair)."""
    lower = float(run.data.row_lower[run.data.eps_row])
    return math.ceil(lower - 1e-9) if math.isfinite(lower) and lower > 0 else None


def _sweep(drive: _Drive) -> Result:
    """The ε-constraint sweep from the fewest corrections (or, arc-pair, from a probe at the
    model's lower bound on them), the shortest-length solve postponed to the first stall
    (module docstring)."""
    run = drive.run
    k, ended = _fewest(drive)
    if ended is not None:
        return ended
    probing = k is None
    if k is None:
        k = _model_fewest(run)
        assert k is not None
    points = drive.points
    shortest: float | None = None
    while True:
        drive.start_budget(k)
        p, bound, status = run.minimise("length", LENGTH, max_corrections=k)
        if probing and status is Status.INFEASIBLE:
            # no path meets the bound: the fewest-corrections solve finds where to start
            probing, drive.first, run.watch = False, None, None
            first, _, status = run.minimise("corrections", CORRECTIONS)
            if status is Status.INFEASIBLE:
                return drive.infeasible()
            if status is not Status.OPTIMAL or first is None:
                return drive.done(
                    [drive.point(first, False, drive.chain)] if first is not None else [],
                    Status.TIME_LIMIT,
                    "time limit reached before the fewest corrections were proved",
                )
            k = first.corrections
            continue
        probing = False
        if p is None:
            return drive.done(
                points, Status.TIME_LIMIT, f"time limit reached at {k} corrections, no path"
            )
        ended, better = _step(drive, points, p, bound, status, k)
        if ended is not None:
            return ended
        drive.end_budget(points[-1].length, points[-1].bound)
        if shortest is None and not better:
            # a stall: does any path, with any number of corrections, beat the last point?
            s, _, status = run.minimise("length", LENGTH)
            if status is not Status.OPTIMAL or s is None:
                return drive.done(
                    points,
                    Status.TIME_LIMIT,
                    "time limit reached proving that no path is shorter than the last point; "
                    "the points found are proved",
                )
            shortest = s.length
            drive.last = max(s.corrections, k)
            drive.end_budget(points[-1].length, points[-1].bound)
        if shortest is not None and same_length(points[-1].length, shortest):
            return drive.done(points, Status.OPTIMAL)
        k += 1


def _step(
    drive: _Drive,
    points: list[FrontPoint],
    p: CheckReport,
    bound: float,
    status: Status,
    k: int,
) -> tuple[Result | None, bool]:
    """Take the sweep's shortest path ``p`` with at most ``k`` corrections into ``points``.

    Return the result that ends the front (the time limit stopped the solve: ``p`` is kept,
    unproved, if shorter than the last point) or ``None``, and whether a proved point was
    added (``p`` is strictly shorter than the last point, by more than the length tolerance:
    else k adds no front point, :mod:`.front_order`).
    """
    if status is not Status.OPTIMAL:
        fp = drive.point(p, False, bound)
        if not points or strictly_shorter(fp.length, points[-1].length):
            points.append(fp)
        reason = (
            f"time limit reached in the ε-constraint sweep at {k} corrections; the points "
            "before it are proved"
        )
        return drive.done(points, Status.TIME_LIMIT, reason), False
    fp = drive.point(p, True, bound)
    better = not points or strictly_shorter(fp.length, points[-1].length)
    if better:
        points.append(fp)
    return None, better


def _pareto(drive: _Drive, k_min: int, shortest: CheckReport) -> Result:
    points = drive.points
    k = k_min
    drive.last = max(shortest.corrections, k_min)
    while True:
        drive.start_budget(k)
        p, bound, status = drive.run.minimise("length", LENGTH, max_corrections=k)
        assert p is not None
        ended, _ = _step(drive, points, p, bound, status, k)
        if ended is not None:
            return ended
        drive.end_budget(points[-1].length, points[-1].bound)
        if same_length(p.length, shortest.length):
            return drive.done(points, Status.OPTIMAL)
        k += 1


def run(instance: Instance, task: Task) -> Result:
    """The MILP as a method of :func:`uavplan.solve` (Problem 1)."""
    return milp_front(
        instance,
        task.objective,
        backend=task["backend"],
        formulation=task["formulation"],
        start=task["start"],
        warm=task["warm"],
        preference=task["preference"],
        time_limit=task.time_limit,
        progress=task["progress"],
        incumbents=task["incumbents"],
        on_step=task["on_step"],
    )
