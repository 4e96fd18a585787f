r"""Exact Problem 2 by MILP: the Problem 1 model with a length cut and no-good cuts.

The same relaxation as :mod:`uavplan.solvers.turning` -- a sequence feasible under turning is
feasible in Problem 1 with a Problem 1 length no larger -- reached through the MILP instead of
labels, so that the two routes share no search code and can certify each other.

Enumeration
    ``enumerate(cap, limit)`` repeatedly solves the Problem 1 MILP (:mod:`uavplan.model.
    formulation`): minimise the chord length with at most ``cap`` corrections, under the length
    cut ``length <= limit`` (as the length row, the objective cutoff and the arcs eliminated by
    the bounds of :meth:`MilpData.removable`). Each solution is a sequence: it is flown under
    turning by the *checker* (:func:`uavplan.model.check` with ``problem=2``), counted as
    examined, and removed for good by the no-good cut :math:`\sum_{(i,j) \in S} x_{ij} \le
    |S| - 1` over the arcs S of its *flown prefix*: the sequence up to the head of its first
    leg that breaks a rule (enters a zone, cannot be flown, or arrives beyond a limit), the
    whole sequence when none does. S is a chain from A, and each point is left at most once,
    so a solution uses every arc of S iff its path starts with that prefix: exactly the
    sequences with that prefix go. Each leg is flown from the heading the legs before it
    leave and arrives with the errors they leave, so a prefix that breaks a rule breaks it in
    every sequence it starts, and none of them flies. A
    solution feasible under turning updates the upper bounds, which may lower ``limit``. The
    loop ends when the MILP is infeasible: every sequence within the cut has then been
    examined. (A solve stopped by the time limit still yields a sequence to examine; only the
    final infeasibility proves anything.)

Driver
    1. The Problem 1 front by :func:`~uavplan.solvers.milp.drivers.milp_front`: the lower bound
       :math:`L_1^*(k)` of every budget and the fewest corrections :math:`k_1`. Its paths are
       examined first (and cut); with zones, so are those of the Problem 1 front *with* the
       zones (chords clear of them), by the same driver: upper bounds only, each checked.
    2. For :math:`k = k_1, k_1 + 1, \dots`: ``enumerate(k, U(k))``, with :math:`U(k)` the
       shortest known flown length with at most k corrections (infinite while none is known:
       then every Problem 1 sequence with at most k corrections is examined). Afterwards
       :math:`U(k)` is the optimum with at most k corrections: a sequence shorter under turning
       is shorter in Problem 1, so it was cut, that is examined.
    3. After the first budget, ``enumerate(cap, G - tol)`` with G the shortest known flown
       length at any count (infinite while none is known), lowered as better paths are found:
       at its end G is the shortest flown length of all -- or, still infinite, proves that no
       sequence flies -- and step 2 stops at the first k with :math:`U(k) = G`.

    Tolerances are the package's (1e-9 relative + 1e-6 m): limits are loosened by it in
    step 2 and tightened by it in step 3, so ties within it count as equal, as in the label
    route.

Progress
    ``on_step`` receives a :class:`~uavplan.solvers.step.Step` as each budget of step 2 starts
    and ends: the shortest flown length known within it and, as its bound, the Problem 1
    optimum :math:`L_1^*(k)` while it runs (the flown optimum once it ends), with the points
    proved so far, each through the Problem 2 checker. The sweep visits at most the budgets up
    to the number of correction points, and once G is known, up to the corrections of G's
    path.

No-fly zones
    The MILP is that of Problem 1 on the relaxation of
    :func:`~uavplan.solvers.turning.zones.relaxation_of` (under the geometric model the points
    with the zones' cores for zones: a sequence that flies clear of the zones may have chords
    through them, never through a core), so every sequence that flies is still one of its
    solutions, no longer flown than in
    the MILP, and the argument above holds as it is. Each solution is flown by the checker on
    the instance with its zones, which rejects a flown leg that enters one; the sequence is
    examined and cut like any other that does not fly.

What this route relies on
    The relaxation (:func:`~uavplan.solvers.turning.zones.relaxation_of`, shared with the
    label route: its cores and tapered cores leave out only arcs every flight enters), the
    MILP model and its backend, and the checker. Nothing the label route computes: its
    search, bounds and cost to go are not used, and the upper bounds here are its own MILP's
    paths, each flown by the checker.

Cost
    One MILP solve per sequence examined, plus one proving solve per budget. A prefix cut
    removes every sequence that starts with the broken prefix at once, where a cut of the
    whole sequence removed one. On ``generate --area-km 35 --zones 200 --zone-radius 100 400
    --seed 839`` the enumeration went from over 300 s unfinished (175 solves) to 5 sequences
    in under a second, with the tapered cores of the relaxation. The band between
    the Problem 1 and Problem 2 optima is narrow in the geometric model (tens of metres on
    the reference data), so few sequences fall in it. The paper's turning model inflates
    every leg, the band becomes thousands of kilometres of sequences wide, and this route
    stops at ``max_sequences`` with status ``feasible``.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Sequence

import numpy as np

from ...model import CheckReport, Instance, check
from ...model.formulation import build_milp, loosen, removable_by
from ...model.option_error import OptionError
from ...model.turning import Turning
from ..gate import CheckerRejected, certified_point
from ..labels.known_paths import KnownPaths, pareto_points
from ..milp.backends import SolveRequest, make_backend
from ..milp.drivers import milp_front
from ..milp.run import LENGTH, enters_zone, within_margin
from ..pipeline.task import Task
from ..result import FrontPoint, Result
from ..status import Status, Stop
from ..step import OnStep, Step
from ..tolerance import length_tolerance, strictly_shorter
from .front import (
    Relaxation,
    TurningFront,
    TurningPoint,
    TurningStats,
    no_straight_path,
    turning_result,
)
from .zones import relaxation_of

MAX_SEQUENCES = 2000
"""Default cap on the sequences (MILP solutions) the enumeration examines."""


class _Enumeration:
    """The loaded MILP with its cuts, the known paths and the counters."""

    def __init__(
        self,
        instance: Instance,
        turning: Turning,
        backend: str,
        formulation: str,
        deadline: float,
        max_sequences: int,
        say: Callable[[str], None],
    ) -> None:
        self.instance, self.turning, self.deadline = instance, turning, deadline
        self.relaxed = relaxed = relaxation_of(instance, turning)
        self.max_sequences, self.say = max_sequences, say
        self.data = build_milp(relaxed, formulation)
        self.backend = make_backend(backend, relaxed, self.data)
        if not self.backend.takes_no_good:
            raise OptionError(
                "backend", f"{backend} cannot add no-good rows, which this enumerates with"
            )
        self.bounds = self.data.arc_bounds(relaxed)
        self.known = KnownPaths()
        self.cuts = 0
        self.examined: list[int] = []  # corrections of every sequence examined
        self.solves = 0
        self.solve_seconds = 0.0

    def examine(self, rows: list[int], source: str) -> CheckReport | None:
        """Fly ``rows`` under turning with the checker, keep it if feasible, and cut it.

        A MILP solution the checker rejects even in Problem 1 of the relaxation lies within
        the model's margin of a limit (:mod:`uavplan.solvers.milp.run`): it is cut off and not
        counted as a sequence (``None``); any other rejection is a bug. Under turning the
        checker also decides whether a flown leg enters a zone.
        """
        relaxed = self.relaxed
        ids = relaxed.ids_of(rows)
        straight = check(relaxed, ids)
        if not straight.feasible:
            margin = 2.0 * relaxed.rule.milp_margin
            # A leg into a zone of the relaxation (a core) is no margin case: those leave its arcs.
            if (
                source != "the MILP"
                or enters_zone(relaxed, rows)
                or not within_margin(relaxed, rows, margin)
            ):
                raise CheckerRejected(
                    f"{source} returned path {ids}, infeasible even in Problem 1: "
                    f"{straight.first_violation}"
                )
            self.backend.add_no_good(self.data.arc_columns(relaxed, rows))
            self.cuts += 1
            return None
        report = check(self.instance, ids, problem=2, turning=self.turning)
        self.examined.append(report.corrections)
        if report.feasible:
            self.known.add(report.corrections, report.length, rows)
        self.backend.add_no_good(self.data.arc_columns(relaxed, rows[: _flown_prefix(report)]))
        return report

    def run(self, cap: float, limit: Callable[[], float]) -> tuple[Stop, str | None]:
        """Examine every uncut sequence with at most ``cap`` corrections and chord length at
        most ``limit()``; return how it ended (``COMPLETE``: the MILP proved none is left)
        and why it stopped early."""
        while True:
            left = self.deadline - time.perf_counter()
            if left <= 0:
                return Stop.TIME_LIMIT, "time limit reached"
            if len(self.examined) >= self.max_sequences:
                return Stop.WORK_LIMIT, f"more than {self.max_sequences} sequences to examine"
            bound = limit()
            request = SolveRequest(
                weights=LENGTH,
                max_corrections=cap,
                max_length=bound,
                cutoff=bound,
                fixed_zero=removable_by(self.bounds, bound, cap),
                time_limit=None if math.isinf(left) else left,
            )
            s = self.backend.solve(request)
            self.solves += 1
            self.solve_seconds += s.runtime
            if s.status is Status.INFEASIBLE:
                return Stop.COMPLETE, None
            if s.x is None:
                return Stop.TIME_LIMIT, "time limit reached"
            self.examine(self.data.path_rows(s.x, self.relaxed.start), "the MILP")


def _flown_prefix(report: CheckReport) -> int:
    """How many points of the checked sequence the no-good cut keeps: up to the head of its
    first leg that breaks a rule (the whole sequence when none does). Each leg is flown from
    the heading the legs before it leave and arrives with the errors they leave, so a prefix
    that breaks a rule breaks it in every sequence that starts with it."""
    for j, leg in enumerate(report.legs):
        if leg.violation:
            return j + 2
    return len(report.legs) + 1


def milp_turning_front(
    instance: Instance,
    turning: Turning,
    *,
    backend: str = "highs",
    formulation: str = "arc-pair",
    max_corrections: int | None = None,
    time_limit: float | None = None,
    max_sequences: int = MAX_SEQUENCES,
    progress: Callable[[str], None] | None = None,
    incumbents: Sequence[Sequence[int]] = (),
    on_step: OnStep | None = None,
) -> TurningFront:
    """Compute the exact Problem 2 front by MILP enumeration (module docstring).

    Parameters
    ----------
    instance, turning
        The instance and how its legs are flown.
    backend, formulation
        The MILP backend (any: each takes no-good cuts) and formulation.
    max_corrections
        Only paths with at most this many corrections.
    time_limit
        Wall-clock limit in seconds, the Problem 1 front included.
    max_sequences
        Sequences the enumeration may examine before it stops unfinished.
    progress
        Receives one line per stage.
    incumbents
        Row sequences known to be feasible under ``turning`` (each is examined first).
    on_step
        Receives the sweep's steps (module docstring).
    """
    began = time.perf_counter()
    deadline = began + (math.inf if time_limit is None else time_limit)
    say = progress or (lambda _msg: None)
    stats = TurningStats()
    relax_result = milp_front(
        relaxation_of(instance, turning),
        "pareto",
        backend=backend,
        formulation=formulation,
        time_limit=time_limit,
    )
    stats.relaxation_seconds = time.perf_counter() - began
    relax = [
        (p.corrections, p.length)
        for p in relax_result.front
        if max_corrections is None or p.corrections <= max_corrections
    ]
    if relax_result.status is Status.TIME_LIMIT:
        return TurningFront(
            [], Stop.TIME_LIMIT, relax, stats, "time limit reached in the relaxation"
        )
    if not relax:
        return TurningFront([], Stop.COMPLETE, relax, stats, no_straight_path(max_corrections))
    say(f"Problem 1 front by MILP in {stats.relaxation_seconds:.2f} s: {relax}")
    cap = math.inf if max_corrections is None else float(max_corrections)
    t0 = time.perf_counter()
    run = _Enumeration(instance, turning, backend, formulation, deadline, max_sequences, say)
    for path in incumbents:
        run.examine(list(path), "a given incumbent")
    flown = [
        run.examine([instance.row_of(i) for i in p.path], "the Problem 1 MILP")
        for p in relax_result.front
        if p.corrections <= cap
    ]
    if run.relaxed is not instance and not all(r is not None and r.feasible for r in flown):
        _around_zones(run, backend, formulation, cap, deadline)
    relaxed = Relaxation(relax)
    steps = None if on_step is None else _Steps(run, relaxed, on_step, began)
    stop, why = _sweep(run, relaxed.fewest, cap, say, steps)
    stats.search_seconds = time.perf_counter() - t0
    stats.sequences = np.bincount(np.asarray(run.examined, dtype=np.int64), minlength=1).tolist()
    stats.milp_solves, stats.milp_seconds = run.solves, run.solve_seconds
    stats.upper_bound_paths = len(relax_result.front) + len(incumbents)
    stats.cuts = run.cuts
    points = [
        TurningPoint(q, length, rows, relaxed(q), stats.sequences_upto(q))
        for q, length, rows in pareto_points(run.known.points)
    ]
    return TurningFront(points, stop, relax, stats, why)


class _Steps:
    """The sweep's :class:`~uavplan.solvers.step.Step` events (module docstring)."""

    def __init__(
        self, run: _Enumeration, relaxed: Relaxation, on_step: OnStep, began: float
    ) -> None:
        self.run, self.relaxed, self.on_step, self.began = run, relaxed, on_step, began
        self.first = relaxed.fewest
        self.last = max(run.instance.n - 2, self.first)
        self.points: list[FrontPoint] = []

    def __call__(self, k: int, ended: bool, exact: bool = False) -> None:
        incumbent = float(self.run.known(k))
        if ended:
            self.points = self._proved(k)
        bound = incumbent if ended and math.isfinite(incumbent) else float(self.relaxed(k))
        index = k - self.first + 1
        total = index if exact else max(self.last - self.first + 1, index)
        elapsed = time.perf_counter() - self.began
        self.on_step(
            Step("milp", index, total, exact, k, incumbent, bound, elapsed, tuple(self.points),
                 ended)
        )  # fmt: skip

    def _proved(self, k: int) -> list[FrontPoint]:
        """The front points with at most ``k`` corrections, each budget up to ``k`` swept."""
        run, done = self.run, {p.corrections: p for p in self.points}
        points = []
        for q, length, rows in pareto_points(run.known.points):
            if q > k:
                break
            if q in done and done[q].length == length:
                points.append(done[q])
                continue
            ids = run.instance.ids_of(rows)
            examined = sum(1 for c in run.examined if c <= q)
            point = certified_point(
                run.instance, ids, Status.OPTIMAL, length, "milp enumeration",
                turning=run.turning, lower_bound=float(self.relaxed(q)), sequences=examined,
            )  # fmt: skip
            points.append(point)
        return points


def _around_zones(
    run: _Enumeration, backend: str, formulation: str, cap: float, deadline: float
) -> None:
    """Examine the paths of the Problem 1 front *with* the zones, by MILP: their chords keep
    clear of every zone, so their flown legs seldom enter one, and each that flies is an upper
    bound (whatever the rest of the enumeration does, it is checked and cut like any other).
    Only when a path of the relaxation's front does not fly: otherwise each budget of that
    front already has its path."""
    left = deadline - time.perf_counter()
    if left <= 0:
        return
    around = milp_front(
        run.instance,
        "pareto",
        backend=backend,
        formulation=formulation,
        time_limit=None if math.isinf(left) else left,
    )
    for p in around.front:
        if p.corrections <= cap:
            run.examine([run.instance.row_of(i) for i in p.path], "the Problem 1 MILP")


def _sweep(
    run: _Enumeration,
    fewest: int,
    cap: float,
    say: Callable[[str], None],
    steps: _Steps | None = None,
) -> tuple[Stop, str | None]:
    """Steps 2 and 3 of the module docstring: budget after budget from the fewest, with the
    shortest flown length of all found after the first."""
    top = 10**9 if math.isinf(cap) else int(cap)
    report = steps or (lambda k, ended, exact=False: None)

    def within(q: int) -> Callable[[], float]:
        def limit() -> float:
            u = float(run.known(q))
            return loosen(u) if math.isfinite(u) else math.inf

        return limit

    def below_shortest() -> float:
        g = float(run.known(top))
        return g - length_tolerance(g) if math.isfinite(g) else math.inf

    k = fewest
    report(k, False)
    stop, why = run.run(float(k), within(k))
    if stop.complete:
        # Whatever the count: the shortest flown length G, or proof that no sequence flies.
        stop, why = run.run(cap, below_shortest)
        front = pareto_points(run.known.points)
        if steps is not None and front:
            steps.last = max(front[-1][0], k)  # G's path: the sweep ends there at the latest
    while stop.complete:
        best_k, overall = float(run.known(k)), float(run.known(top))
        say(
            f"  at most {k} corrections: "
            + ("nothing flies" if math.isinf(best_k) else f"{best_k:.4f} m")
            + f" ({len(run.examined)} sequences examined, {run.solves} MILP solves)"
        )
        report(k, True)
        if math.isinf(overall) or not strictly_shorter(overall, best_k):
            report(k, True, exact=True)
            break
        k += 1
        report(k, False)
        stop, why = run.run(float(k), within(k))
    return stop, why


def run(instance: Instance, task: Task) -> Result:
    """The MILP enumeration as a method of :func:`uavplan.solve` (Problem 2)."""
    began = time.perf_counter()
    turning = task.turning_for(instance)
    assert turning is not None
    task.say(f"Problem 2 by MILP enumeration on {task['backend']} ({task['formulation']}) ...")
    raw = milp_turning_front(
        instance,
        turning,
        backend=task["backend"],
        formulation=task["formulation"],
        time_limit=task.time_limit,
        max_sequences=task["max_sequences"],
        progress=task.say,
        incumbents=[[instance.row_of(p) for p in path] for path in task["incumbents"]],
        on_step=task["on_step"],
    )
    return turning_result(instance, task, turning, raw, began)
