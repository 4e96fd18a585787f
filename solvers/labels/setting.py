r"""Exact label-setting for the Problem 1 Pareto front (corrections, length).

The problem is a resource-constrained elementary shortest path over the candidate arcs of
:mod:`uavplan.model.arcs`. This module computes the complete Pareto front -- for every number of
corrections ``k`` that starts a new trade-off, the shortest feasible path with at most ``k``
corrections -- and a path for each point.

State
    A label is a partial path from A to a point ``j`` (the correction at ``j`` made) and carries
    its length ``L``, its number of corrections ``k``, and the errors ``(v, h)`` *after* the
    correction at ``j``. The error ``j`` corrects is zero, so the state is ``L`` and the other
    error, the *residual* ``r`` (``h`` at a vertical point, ``v`` at a horizontal one, 0 at A).
    The future of a label depends only on ``(j, r)`` and on which points it has visited.

Extension
    Along a candidate arc ``(j, m)`` of length ``d``: ``v' = v + delta d``, ``h' = h + delta d``
    (the error rule of :mod:`uavplan.model.error_rule`: the checker's arithmetic, in the same
    order, so both compute the same doubles). The extension is allowed iff the limits of ``m``
    hold (inclusive at corrections, strict at B);
    then the corrected error is set to 0 and ``k`` grows by one (B is not a correction).

Layers
    Labels are created layer by layer in ``k`` (:mod:`uavplan.solvers.labels.layers`): layer
    ``k + 1`` is made by extending every label of layer ``k`` at once, as numpy arrays over the
    CSR arcs. The arrivals at B from layer ``k`` give the shortest path with exactly ``k``
    corrections among the labels kept.

Dominance (safe)
    Label X dominates label Y at the same point if ``k_X <= k_Y``, ``L_X <= L_Y``,
    ``r_X <= r_Y`` and X's visited critical points are those of Y (the relaxation below):
    every completion of Y is then one of X, no longer and with no more corrections, so
    dropping Y loses no front point (:mod:`uavplan.solvers.labels.dominance`: an exact filter, no
    tolerance).

Bounds (safe)
    ``lb(m)`` is the shortest length from ``m`` to B over candidate arcs ignoring errors (a
    backward Dijkstra; it is never below the straight-line distance to B) and ``c(m)`` the
    fewest correction points between ``m`` and B (a backward breadth-first search). Every
    completion of a label ``(k, L)`` at ``m`` has at least ``k + c(m)`` corrections and length
    at least ``L + lb(m)`` up to rounding, which ``tol`` = :data:`BOUND_TOL` (1e-6 m) absorbs.
    Let ``U(q)`` be the shortest *known* feasible path with at most ``q`` corrections (front
    points found so far, and the upper-bound paths below). The label is dropped when
    ``L + lb(m) >= U(k + c(m)) + tol``: each completion, with ``q >= k + c(m)`` corrections,
    is then no shorter than a known path with no more corrections. With a cap ``K`` on the
    corrections, a label with ``k + c(m) > K`` is dropped too.

Upper bounds
    Before the exact search, a beam search -- the same layers, keeping in each layer only the
    :data:`BEAM_WIDTH` labels with fewest corrections still needed ``c(m)``, then smallest
    ``L + lb(m)`` -- finds feasible paths at a fraction of the cost; the caller may add its own
    (a heuristic's). Each goes through the checker and must be elementary. They only feed
    ``U``; the front is the Pareto filter of the exact search's arrivals and these paths.

Exactness
    Take a front point ``(k*, L*)``, the shortest length with at most ``k*`` corrections, and a
    path P attaining it. Follow P's prefixes, one leg at a time, to the first one whose label
    the search does not expand. If there is none, the search arrives at B along P. If that
    label was dropped by a bound, a known path has at most ``k*`` corrections and length at
    most ``L*``, so it attains the front value. If it was dominated, some expanded label X at
    the same point dominates it (the dominating label, or, if that one was dominated in turn,
    the label that dominated it: dominance is transitive, and the last label of such a chain
    survives its layer and is expanded). X followed by P's remaining legs is a path P' with
    no more corrections and no greater length, so it attains the front value too, and its
    first unexpanded prefix lies at least one leg further along P's legs. Repeating, after at
    most as many steps as P has legs, either the search arrives at B with at most ``k*``
    corrections and length at most ``L*``, or a known path does. The final Pareto filter of
    arrivals and known paths therefore has every front value, and it reports nothing better
    than the front, since every path it reports is feasible (the checker confirms it).

Elementarity (decremental state-space relaxation)
    Paths must not repeat a point. Tracking every visited point would make dominance useless,
    so only a set C of *critical* points is tracked (Righini & Salani, 2008): a label may not
    revisit a point of C, and other repetitions are allowed. This relaxation's front is a
    pointwise lower bound on the elementary front. If every front path it returns is elementary,
    each is feasible for the true problem and so optimal for it; otherwise the repeated points
    join C and the relaxation is solved again. C only grows, so this terminates; C starts empty.
    Elementary arrivals of a round are feasible and become upper-bound paths of the next.

Speed
    The work is in numpy's C loops over whole arrays: on a 1000 km x 1000 km instance (61 102
    points, 3.4 million arcs, 107 layers) the whole search makes about 40 000 Python-level
    function calls. Compiling the extension step with numba (``benchmarks/numba_kernel.py``
    swaps it for a numba loop computing the same candidates) makes the whole search 1.5-1.7
    times faster at 400-1000 km. numba is still not a dependency: the continental target
    (60 s) is met about nine times over without it, and its first-use compilation (0.8 s)
    is a hundred times data set 1's whole solve.

"""

from __future__ import annotations

import math
import time
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

from ...model import Instance
from ..gate import CheckerRejected, certain_report, certified_point
from ..pipeline.objectives import choose
from ..pipeline.task import Task
from ..result import Result
from ..status import Status, Stop, point_status, solve_status
from .known_paths import KnownPaths, Point, pareto_points
from .layers import LabelStats, Search, search

MAX_CRITICAL = 64
"""Most critical points the elementarity relaxation tracks (one bit each)."""

BEAM_WIDTH = 64
"""Labels kept per layer by the upper-bound beam search."""


@dataclass
class LabelFront:
    """Raw front: ``(corrections, length, rows)`` per point, sorted by corrections.

    ``complete`` is False if the time limit stopped the search; then only the points in
    ``proved`` (rows) are exact -- those with no more corrections than the last layer the
    search finished -- and the others are known feasible paths (a beam's, or a caller's)
    that nothing proved.
    """

    points: list[Point]
    complete: bool
    stats: LabelStats
    proved: set[tuple[int, ...]] = field(default_factory=set)

    def is_proved(self, rows: list[int]) -> bool:
        """Whether the point with these rows is proved optimal."""
        return self.complete or tuple(rows) in self.proved


def label_front(
    instance: Instance,
    *,
    max_corrections: int | None = None,
    first_only: bool = False,
    time_limit: float | None = None,
    upper_bounds: Sequence[Sequence[int]] = (),
    prune: bool = True,
    beam_width: int | None = BEAM_WIDTH,
    failure_cap: float | None = None,
) -> LabelFront:
    """Compute the exact Pareto front of Problem 1 by label-setting.

    With ``failure_cap`` it is the front of the flight in which every correction at an
    unreliable point fails and leaves ``min(error, failure_cap)`` (Problem 3's probability-1
    paths, :mod:`uavplan.solvers.reliability.certain_front`): a label then carries that leftover as
    a second residual, and dominance compares ``(k, L, r, s)`` -- still safe, since the limits are
    monotone in both errors and ``min(., cap)`` is monotone.

    Parameters
    ----------
    instance
        The instance.
    max_corrections
        Only paths with at most this many corrections (the front is then complete up to it).
    first_only
        Only the first front point: the fewest corrections, and the shortest path among
        those (the lexicographic "min-corrections" answer).
    time_limit
        Wall-clock limit in seconds; the front points it proved before stopping stay exact
        (:attr:`LabelFront.proved`).
    upper_bounds
        Feasible paths (rows, A to B) known in advance, e.g. from a heuristic; each must pass
        the checker. They prune the search and may appear in the front.
    prune
        Use the bounds of the module docstring (off: dominance only, for testing).
    beam_width
        Labels per layer of the upper-bound beam search run first; ``None`` skips it. Only
        used with ``prune``.
    failure_cap
        Solve the all-fail flight with this cap (``None``: Problem 1).

    Returns
    -------
    LabelFront
        Points ``(corrections, length, rows)``; ``complete`` is False if the time limit hit.

    Raises
    ------
    CheckerRejected
        If a path in ``upper_bounds`` fails the checker: its source has a bug.
    """
    deadline = time.perf_counter() + (math.inf if time_limit is None else time_limit)
    stats = LabelStats()
    known = _given(instance, upper_bounds, failure_cap)
    if prune and beam_width is not None:
        began = time.perf_counter()
        ask = Search([], max_corrections, beam=beam_width, deadline=deadline, cap=failure_cap)
        search(instance, ask, known, LabelStats())
        stats.beam_seconds = time.perf_counter() - began
    stats.upper_bound_paths = len(known.points)
    rounds = _Rounds(instance, known, stats, prune, first_only)
    while True:
        cap = max_corrections
        fewest = known.min_corrections()
        if first_only and fewest is not None:
            # Nothing with more corrections than a known path can be the first front point.
            cap = fewest if cap is None else min(cap, fewest)
        ask = Search(rounds.critical, cap, first_only, prune, None, deadline, failure_cap)
        done = rounds.round(ask)
        if done is not None:
            return done


def _given(
    instance: Instance, upper_bounds: Sequence[Sequence[int]], failure_cap: float | None
) -> KnownPaths:
    """The caller's upper-bound paths, each through the checker."""
    known = KnownPaths()
    for rows in upper_bounds:
        report = certain_report(instance, instance.ids_of(list(rows)), failure_cap)
        if not report.feasible:
            raise CheckerRejected(
                f"a given incumbent {list(report.path)} (an upper-bound path) is infeasible: "
                f"{report.violations[0]}"
            )
        known.add(report.corrections, report.length, list(rows))
    return known


class _Rounds:
    """The rounds of the elementarity relaxation: its critical points and what they proved."""

    def __init__(
        self, instance: Instance, known: KnownPaths, stats: LabelStats, prune: bool, first: bool
    ) -> None:
        self.instance, self.known, self.stats = instance, known, stats
        self.prune, self.first = prune, first
        self.critical: list[int] = []
        self.proved: set[tuple[int, ...]] = set()

    def round(self, ask: Search) -> LabelFront | None:
        """One round; the front if its paths are elementary, else ``None`` (the repeated
        points become critical for the next round)."""
        self.stats.rounds += 1
        known = self.known if self.prune else KnownPaths()
        found = search(self.instance, ask, known, self.stats)
        front = pareto_points(found.arrivals + (self.known.points if self.prune else []))
        if self.first:
            front = front[:1]
        # What a finished layer proves: every elementary point of this round's front with at
        # most that many corrections (the exactness argument, restricted to those layers).
        self.proved |= {
            tuple(rows)
            for k, _, rows in front
            if k <= found.last_layer and len(set(rows)) == len(rows)
        }
        repeated = sorted({r for _, _, rows in front for r in rows if rows.count(r) > 1})
        if not repeated:
            self.stats.critical = self.instance.ids_of(self.critical)
            return LabelFront(front, found.complete, self.stats, self.proved)
        self.critical = self.critical + [r for r in repeated if r not in self.critical]
        if len(self.critical) > MAX_CRITICAL:
            raise RuntimeError(f"more than {MAX_CRITICAL} critical points needed for elementarity")
        return None


def beam_paths(
    instance: Instance,
    width: int = BEAM_WIDTH,
    *,
    time_limit: float | None = None,
    failure_cap: float | None = None,
) -> list[tuple[int, float, list[int]]]:
    """Return feasible paths found by a beam search: a fast heuristic, not exact.

    The layered search of :func:`label_front` keeps only ``width`` labels per layer, ranked by
    the corrections still needed (breadth-first bound to B), then by length plus the length
    bound to B. Returned are the elementary arrivals ``(corrections, length, rows)`` that are
    not dominated among themselves, sorted by corrections (empty if the beam finds none).
    With ``failure_cap``, of the all-fail flight (paths certain to arrive).
    """
    if width < 1:
        raise ValueError(f"beam width must be at least 1, got {width}")
    deadline = time.perf_counter() + (math.inf if time_limit is None else time_limit)
    known = KnownPaths()
    ask = Search([], beam=width, deadline=deadline, cap=failure_cap)
    search(instance, ask, known, LabelStats())
    return pareto_points(known.points)


def run(instance: Instance, task: Task) -> Result:
    """Label-setting as a method of :func:`uavplan.solve` (Problem 1)."""
    began = time.perf_counter()
    raw = label_front(
        instance,
        first_only=task.objective == "min-corrections",
        time_limit=task.time_limit,
        upper_bounds=[[instance.row_of(p) for p in path] for path in task["incumbents"]],
        beam_width=None if task["start"] == "none" else BEAM_WIDTH,
    )
    chain = float(instance.arcs.distance_to_end[instance.start])
    points = [
        certified_point(
            instance,
            instance.ids_of(rows),
            point_status(raw.is_proved(rows)),
            length if raw.is_proved(rows) else chain,
            "label",
        )
        for _, length, rows in raw.points
    ]
    if raw.complete:
        points = choose(instance, points, task.objective, task["preference"])
    status = solve_status(Stop.COMPLETE if raw.complete else Stop.TIME_LIMIT, bool(points))
    reason = None
    if status is Status.TIME_LIMIT:
        reason = "time limit reached; the points with status optimal are exact"
    elif status is Status.INFEASIBLE:
        reason = (
            "no path satisfies the error limits (label-setting exhausted every feasible "
            f"partial path, {raw.stats.layers} layers)"
        )
    return Result(
        instance.name, "label", task.objective, points, status, time.perf_counter() - began,
        reason=reason, stats=_stats(instance, raw),
    )  # fmt: skip


def _stats(instance: Instance, raw: LabelFront) -> dict[str, Any]:
    return {
        "labels": raw.stats.labels,
        "dominated": raw.stats.dominated,
        "bound_pruned": raw.stats.bound_pruned,
        "layers": raw.stats.layers,
        "dssr_rounds": raw.stats.rounds,
        "upper_bound_paths": raw.stats.upper_bound_paths,
        "beam_seconds": raw.stats.beam_seconds,
        "critical_points": raw.stats.critical,
        "candidate_arcs": instance.arcs.count,
    }
