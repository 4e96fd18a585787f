r"""Exact Problem 2 (turning radius) by label enumeration over the Problem 1 relaxation.

The relaxation
    Under any turning model of :mod:`uavplan.model.turning` every flown leg is at least its
    chord, so a sequence feasible under turning is feasible in Problem 1 with a Problem 1
    length no larger. For a correction budget k, the Problem 1 optimum :math:`L_1^*(k)` is
    therefore a lower bound on the Problem 2 optimum :math:`L_2^*(k)`, and any path feasible
    under turning is an upper bound. What is left is to evaluate, exactly under turning, every
    sequence that could beat the upper bound.

The enumeration (layered like :mod:`uavplan.solvers.labels.layers`)
    A label is a partial sequence from A to a point m, with its flown length L *under
    turning*, its errors after the correction at m, its exit heading and its visited points.
    Labels are created layer by layer in the number of corrections k, as numpy arrays: every
    label of layer k is extended along every candidate arc at once, each leg flown by the array
    implementation of the turning model (:mod:`uavplan.model.turning_flight`, the checker's
    arithmetic bit for bit) and decided by the error rule. An extension is kept iff

    * the head is not yet on the sequence (the sequences are elementary by construction);
    * the arrival meets the head's limits with the errors grown over the flown length (and, in
      the paper's model, the leg can be flown at all);
    * it survives the bounds. Let :math:`\ell(m)` be the shortest chord length from m to B (a
      backward Dijkstra over the candidate arcs, errors ignored), :math:`c(m)` the fewest
      correction points from m to B (breadth-first), and, sharper, :math:`G(m, r)` and
      :math:`C(m, r)` the shortest length and the fewest corrections of a Problem 1
      completion from m that stays within the limits from the label's residual error r
      (:mod:`.cost_to_go`; infinite when there is none, and then the label is dropped). With
      :math:`q = \max(k + 1 + C(m, r), k_1)` -- :math:`k_1` the fewest corrections of any
      Problem 1 path -- the label is dropped when
      :math:`L + \max(\ell(m), G(m, r)) \ge U(q) + \text{tol}`, where :math:`U(q)` is the
      shortest known path feasible under turning with at most q corrections. Sharper
      still, the label is dropped unless some completion budget :math:`c \ge C(m, r)` could
      pay: :math:`L + G_c(m, r) < U(\max(k + 1 + c, k_1)) + \text{tol}`, with :math:`G_c`
      the shortest Problem 1 completion with at most c corrections
      (:mod:`.budget_cost_to_go`, which proves it exact: a completion with c corrections
      flies at least :math:`G_c` and makes a path with :math:`k + 1 + c` corrections). (A
      cheaper test with :math:`\ell` and :math:`c` runs first, before the leg is flown.)
      In the paper's model every leg flown from a set heading adds at least
      :math:`(\pi - 2)R` to its chord (it needs :math:`r_j \ge R`), and at least
      :math:`C(m, r) + 1` legs are left, so the bound gains :math:`(C(m, r) + 1)(\pi - 2)R`
      there (:func:`~uavplan.model.turning.least_excess`).

    There is no dominance between labels: the future of a label depends on its heading, and two
    labels at one point with different headings are not comparable. The bound does the work.
    Each label of layer k that has an arc to B is flown on to B: those are the *sequences
    examined*, and the feasible arrivals are front candidates.

Exactness
    Take a front point: the shortest length :math:`L^*` under turning with at most
    :math:`k^*` corrections, attained by a path P. Every prefix of P is elementary and meets
    every limit (its arrival errors are P's), so the search generates it unless a bound drops
    it. If the prefix ending at m with k corrections and residual r is dropped: the rest of
    P flies legs at least as long as their chords, with errors at least those of the chords,
    so it is a Problem 1 completion from (m, r) and makes at least :math:`C(m, r)`
    corrections over at least :math:`\max(\ell(m), G(m, r))` metres; P is feasible in
    Problem 1, so :math:`k^* \ge k_1`. Hence :math:`k^* \ge q` and
    :math:`L^* \ge L + \max(\ell(m), G(m, r)) \ge U(q)` (up to the tolerance that absorbs
    summation order), and a known path with at most :math:`q \le k^*` corrections is as
    short as P. (G leaves out the suffixes that cannot lead below :math:`U(k_1)`, the value
    when it was built; if P's rest is one of them, :math:`L^* \ge U(k_1)` and the known path
    behind that value, with at most :math:`k_1 \le k^*` corrections, is as short as P.)
    Otherwise P itself arrives at B. Either way the Pareto filter of the arrivals and the
    known paths has every front value. The bounds use only that legs are at least their
    chords (plus the paper's least excess in its model), so the argument holds for any
    turning model with that property.

Upper bounds
    Before the exact search: the Problem 1 front's paths, flown under turning (each one whose
    errors stay within the limits is feasible); the Problem 1 fronts with every limit lowered
    by each of :data:`MARGINS` (paths that keep clear of the limits, so that the turns' excess
    seldom breaks them), flown likewise; a beam search -- the same layers keeping only
    :data:`BEAM_WIDTH` labels per layer, fewest corrections still needed first, then least
    :math:`L + \ell(m)`; and the caller's paths. They only feed :math:`U`.

No-fly zones
    The relaxation is Problem 1 on :func:`~uavplan.solvers.turning.zones.relaxation_of`:
    under the geometric model the points with only the zones' cores for zones, whose
    candidate arcs keep the legs with chords through a zone (a flown leg may curve around
    such a zone) and leave out only those that every flight enters (through a core or a
    tapered core, or a first leg from a free heading through a zone), under the paper's
    model the instance itself. Every bound above (:math:`\ell`, c, G, C,
    :math:`G_c`, :math:`L_1^*`) is computed there, so each stays a bound: a path that flies
    clear of the zones is a sequence of that relaxation, no shorter flown than its chords,
    whose prefixes and completions are the relaxation's too, and the proof above goes through
    word for word. The enumeration goes over the relaxation's arcs and drops every leg whose
    flight enters a zone (:class:`~uavplan.solvers.turning.zones.FlownZones`, the checker's
    decision), which removes exactly the sequences that are not feasible under turning. The
    upper bounds also fly the Problem 1 fronts with the zones (:func:`_around_zones`), whose
    chords keep clear of them.

Limits
    With ``time_limit`` or ``max_labels`` reached the front holds the best paths known, each
    with status ``feasible`` and the Problem 1 optimum at its budget as its proved bound.
"""

from __future__ import annotations

import math
import time
from collections.abc import Sequence
from dataclasses import replace

import numpy as np

from ...model import Instance, Parameters, Turning
from ..labels.budget_cost_to_go import BudgetCostToGo
from ..labels.cost_to_go import CostToGo
from ..labels.known_paths import KnownPaths, Point, pareto_points
from ..labels.setting import label_front
from ..pipeline.task import Task
from ..result import Result
from ..status import Stop
from ..tolerance import BOUND_TOL
from .front import (
    Relaxation,
    TurningFront,
    TurningPoint,
    TurningStats,
    checked_incumbents,
    no_straight_path,
    turning_result,
)
from .layers import Enumeration, Flight, Limits
from .zones import relaxation_of

BEAM_WIDTH = 64
"""Labels kept per layer by the upper-bound beam search."""

MAX_LABELS = 2_000_000
"""Default cap on the labels the exact enumeration creates before it stops unfinished."""

BUDGET_LAYERS = 2
"""The budget table's layers, as a multiple of the most corrections of a known path."""

MARGINS = (0.03,)
"""Error margins of the Problem 1 fronts flown as upper bounds (:func:`_margin_paths`)."""


def turning_front(
    instance: Instance,
    turning: Turning,
    *,
    max_corrections: int | None = None,
    time_limit: float | None = None,
    max_labels: int = MAX_LABELS,
    upper_bounds: Sequence[Sequence[int]] = (),
    beam_width: int | None = BEAM_WIDTH,
    cost_to_go: bool = True,
    budgets: bool = True,
    margins: Sequence[float] = MARGINS,
) -> TurningFront:
    """Compute the exact Problem 2 Pareto front (corrections, flown length) by enumeration.

    Parameters
    ----------
    instance
        The instance.
    turning
        Turning radius, heading at A and turning model.
    max_corrections
        Only paths with at most this many corrections.
    time_limit
        Wall-clock limit in seconds (the Problem 1 relaxation included).
    max_labels
        Labels the exact enumeration may create before it stops unfinished.
    upper_bounds
        Paths (rows, A to B) feasible under ``turning``, e.g. from a heuristic.
    beam_width
        Labels per layer of the upper-bound beam search; ``None`` skips it.
    cost_to_go
        Bound labels by the exact Problem 1 cost to go of :mod:`.cost_to_go` as well as by the
        chord bound (off: the chord bound alone, for testing and measuring).
    budgets
        Bound labels by the cost to go per correction budget of :mod:`.budget_cost_to_go`
        too (off: the route as it was, the baseline).
    margins
        Error margins of the Problem 1 fronts whose paths are flown as upper bounds (empty:
        none).

    Returns
    -------
    TurningFront
        The front, whether it is proved complete, and the counters.

    Raises
    ------
    CheckerRejected
        If a path in ``upper_bounds`` fails the Problem 2 checker.
    """
    began = time.perf_counter()
    deadline = began + (math.inf if time_limit is None else time_limit)
    stats = TurningStats()
    relax_instance = relaxation_of(instance, turning)
    relaxation, early = _relaxation(relax_instance, max_corrections, time_limit, stats, began)
    if early is not None:
        return early
    relaxed = Relaxation([(k, length) for k, length, _ in relaxation])
    flight = Flight(instance, turning)
    beam = None if beam_width is None else Limits(max_corrections, beam_width, deadline, math.inf)
    known = _upper_bounds(
        instance, turning, flight, relaxation, relaxed, upper_bounds, margins,
        max_corrections, beam, stats,
    )  # fmt: skip
    if cost_to_go:
        _bounds(relax_instance, flight, known, relaxed.fewest, budgets, stats)
    return _search(
        flight, known, relaxed, Limits(max_corrections, None, deadline, max_labels), stats
    )


def _relaxation(
    relax_instance: Instance,
    max_corrections: int | None,
    time_limit: float | None,
    stats: TurningStats,
    began: float,
) -> tuple[list[Point], TurningFront | None]:
    """The Problem 1 front of the relaxation, and the answer when it already decides one (a
    time limit reached in it, or no path even flown straight)."""
    front = label_front(relax_instance, max_corrections=max_corrections, time_limit=time_limit)
    stats.relaxation_seconds = time.perf_counter() - began
    relax = [(k, length) for k, length, _ in front.points]
    if not front.complete:
        why = "time limit reached in the relaxation"
        return front.points, TurningFront([], Stop.TIME_LIMIT, relax, stats, why)
    if not relax:
        why = no_straight_path(max_corrections)
        return front.points, TurningFront([], Stop.COMPLETE, relax, stats, why)
    return front.points, None


def _upper_bounds(
    instance: Instance,
    turning: Turning,
    flight: Flight,
    relaxation: list[Point],
    relaxed: Relaxation,
    upper_bounds: Sequence[Sequence[int]],
    margins: Sequence[float],
    max_corrections: int | None,
    beam: Limits | None,
    stats: TurningStats,
) -> KnownPaths:
    """The paths known before the exact search (module docstring, *Upper bounds*): the given
    ones, the relaxation's front flown, the margin fronts flown, and the beam search's
    (``beam``: its limits, ``None`` to skip it)."""
    known = _seed(instance, turning, flight, upper_bounds, relaxation)
    relax_instance = relaxation_of(instance, turning)
    if margins:
        t0 = time.perf_counter()
        _margin_paths(relax_instance, flight, known, margins, relaxation)
        if relax_instance is not instance:
            _around_zones(instance, flight, known, margins, max_corrections)
        stats.margin_seconds = time.perf_counter() - t0
    if beam is not None:
        t0 = time.perf_counter()
        Enumeration(flight, known, relaxed, beam, TurningStats()).run()
        stats.beam_seconds = time.perf_counter() - t0
    stats.upper_bound_paths = len(known.points)
    return known


def _bounds(
    relax_instance: Instance,
    flight: Flight,
    known: KnownPaths,
    fewest: int,
    budgets: bool,
    stats: TurningStats,
) -> None:
    """Give the flight its cost-to-go bounds: per correction budget if ``budgets``, and G and
    C from the plain cost to go when the budget table did not give them."""
    if budgets:
        _budget_cost_to_go(relax_instance, flight, known, fewest, stats)
    if flight.cost_to_go is None:
        _cost_to_go(relax_instance, flight, float(known(fewest)), stats)


def _search(
    flight: Flight, known: KnownPaths, relaxed: Relaxation, limits: Limits, stats: TurningStats
) -> TurningFront:
    """The exact enumeration, and the front of its arrivals and the known paths."""
    t0 = time.perf_counter()
    run = Enumeration(flight, known, relaxed, limits, stats)
    stop, why = run.run()
    stats.search_seconds = time.perf_counter() - t0
    points = [
        TurningPoint(k, length, rows, relaxed(k), stats.sequences_upto(k))
        for k, length, rows in pareto_points(run.arrivals + known.points)
    ]
    return TurningFront(points, stop, relaxed.front, stats, why)


def _cost_to_go(instance: Instance, flight: Flight, cutoff: float, stats: TurningStats) -> None:
    """Give the flight the exact Problem 1 cost to go, in metres and in corrections.

    No path with fewer than k_1 corrections exists, so ``cutoff`` = U(k_1) bounds every U(q)
    the bounds use.
    """
    t0 = time.perf_counter()
    length, corrections = CostToGo(instance, cutoff), CostToGo(instance, corrections=True)
    flight.cost_to_go, flight.corrections_to_go = length, corrections
    stats.cost_to_go_suffixes = length.size + corrections.size
    stats.cost_to_go_seconds = time.perf_counter() - t0


def _budget_cost_to_go(
    instance: Instance, flight: Flight, known: KnownPaths, fewest: int, stats: TurningStats
) -> None:
    """Give the flight the Problem 1 cost to go per correction budget, and, if its layers
    converge within :data:`BUDGET_LAYERS` times the most corrections of a known path, G and
    C from it. A suffix with c corrections from point i lies on paths with at least
    ``max(k_1, c_A(i) + c)`` corrections (``c_A(i)``: the fewest up to and including i), so
    U there is its cutoff."""
    widest = known.max_corrections()
    if widest is None:
        return
    t0 = time.perf_counter()
    upto = np.asarray(instance.arcs.corrections_from_start)

    def cutoff(c: np.ndarray, i: np.ndarray) -> np.ndarray:
        reach = upto[i]
        q = np.maximum(np.where(np.isfinite(reach), reach, 0.0) + c, fewest).astype(np.int64)
        # The tolerance of the bounds, so that summation order can only keep more suffixes.
        return np.where(np.isfinite(reach), known(q) + BOUND_TOL, -np.inf)

    table = BudgetCostToGo(instance, BUDGET_LAYERS * widest, cutoff)
    flight.budget_to_go = table
    if table.converged:
        flight.cost_to_go, flight.corrections_to_go = table.shortest, table.fewest
        stats.cost_to_go_suffixes = table.size
    stats.budget_suffixes = table.size
    stats.budget_seconds = time.perf_counter() - t0


def _margin_paths(
    instance: Instance,
    flight: Flight,
    known: KnownPaths,
    margins: Sequence[float],
    relaxation: list[Point],
) -> None:
    """Fly, as upper bounds, the Problem 1 front's paths with every limit lowered by each
    margin: paths that keep clear of the limits, so the turns' excess may not break them.
    Only up to the most corrections of a Problem 1 front path that does not fly (none: the
    Problem 1 front already gave a path at every budget)."""
    unflown = [k for k, _, rows in relaxation if not flight.rows(rows)[0]]
    if not unflown:
        return
    for margin in margins:
        tight = _lowered(instance.params, margin)
        if tight is None:
            continue
        front = label_front(instance.with_params(tight), max_corrections=max(unflown))
        for _, _, rows in front.points:
            ok, length = flight.rows(rows)
            if ok:
                known.add(len(rows) - 2, length, rows)


def _lowered(p: Parameters, margin: float) -> Parameters | None:
    """The parameters with every limit lowered by ``margin`` (``None``: one would not stay
    positive)."""
    tight = replace(
        p, alpha1=p.alpha1 - margin, alpha2=p.alpha2 - margin, beta1=p.beta1 - margin,
        beta2=p.beta2 - margin, theta=p.theta - margin,
    )  # fmt: skip
    if min(tight.alpha1, tight.alpha2, tight.beta1, tight.beta2, tight.theta) <= 0:
        return None
    return tight


def _around_zones(
    instance: Instance,
    flight: Flight,
    known: KnownPaths,
    margins: Sequence[float],
    max_corrections: int | None,
) -> None:
    """Fly, as upper bounds, the Problem 1 front *with* the zones (chords clear of them),
    and its fronts with every limit lowered by each margin: the relaxation's paths may cross
    a zone, these keep their chords out of every one, so their flown legs seldom enter."""
    for margin in (0.0, *margins):
        tight = _lowered(instance.params, margin)
        if tight is None:
            continue
        around = instance if margin == 0.0 else instance.with_params(tight)
        for _, _, rows in label_front(around, max_corrections=max_corrections).points:
            ok, length = flight.rows(rows)
            if ok:
                known.add(len(rows) - 2, length, rows)


def _seed(
    instance: Instance,
    turning: Turning,
    flight: Flight,
    upper_bounds: Sequence[Sequence[int]],
    relaxation: list[Point],
) -> KnownPaths:
    """The first upper bounds: the given paths, and the Problem 1 front's paths that fly."""
    known = KnownPaths()
    for rows, report in zip(upper_bounds, checked_incumbents(instance, turning, upper_bounds)):
        known.add(report.corrections, report.length, list(rows))
    for _, _, rows in relaxation:
        ok, length = flight.rows(rows)
        if ok:
            known.add(len(rows) - 2, length, rows)
    return known


def run(instance: Instance, task: Task) -> Result:
    """The label enumeration as a method of :func:`uavplan.solve` (Problem 2)."""
    began = time.perf_counter()
    turning = task.turning_for(instance)
    assert turning is not None
    task.say("Problem 2 by label enumeration ...")
    raw = turning_front(
        instance,
        turning,
        time_limit=task.time_limit,
        max_labels=task["max_labels"],
        upper_bounds=[[instance.row_of(p) for p in path] for path in task["incumbents"]],
    )
    task.say(f"label enumeration done in {time.perf_counter() - began:.2f} s")
    return turning_result(instance, task, turning, raw, began)
