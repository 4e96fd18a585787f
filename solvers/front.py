"""One entry point for Problem 1: the front by label-setting, by MILP, or certified by both.

Objectives
    ``pareto``: the whole (corrections, length) front, sorted by corrections;
    ``min-corrections``: fewest corrections, then shortest (one point);
    ``min-length``: shortest, then fewest corrections (one point).

The MILP front is found by the ε-constraint method: ``k_min`` = fewest corrections, ``L*`` =
shortest length at any count, then for ``k = k_min, k_min + 1, ...`` the shortest path with at
most ``k`` corrections, until it reaches ``L*``; a ``k`` whose length does not beat ``k - 1`` is
not a front point.
No MIP start is passed: with HiGHS 1.16 a MIP start combined with presolve can end a solve
at the start's value, reported as optimal, while a shorter path exists (seen on a 42-point
instance). The certification path must not depend on it.

Every path any method returns goes through :func:`uavplan.solvers.result.certified_point`, that
is through the independent checker, before it is reported.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from typing import Any

from ..model import Instance, reachability_issue
from .highs import HighsMilp, MilpSolve
from .labeling import label_front
from .result import FrontPoint, Result, Status, certified_point

OBJECTIVES = ("pareto", "min-corrections", "min-length")
METHODS = ("label", "milp", "certify")


class CertificationError(RuntimeError):
    """The two exact methods disagree: one of them has a bug."""


def same_length(a: float, b: float) -> bool:
    """Whether two lengths (m) agree to the exact methods' tolerance (1e-9 relative, 1e-6 m)."""
    return abs(a - b) <= 1e-9 * max(abs(a), abs(b)) + 1e-6


def solve(
    instance: Instance,
    method: str = "label",
    objective: str = "pareto",
    time_limit: float | None = None,
    progress: Callable[[str], None] | None = None,
) -> Result:
    """Solve Problem 1 exactly and return the front.

    Parameters
    ----------
    instance
        The instance.
    method
        ``"label"`` (label-setting), ``"milp"`` (big-M MILP on HiGHS, ε-constraint) or
        ``"certify"`` (both; every point must agree, else :class:`CertificationError`).
    objective
        ``"pareto"``, ``"min-corrections"`` or ``"min-length"``.
    time_limit
        Wall-clock limit in seconds for the whole call.
    progress
        Called with a one-line message as work advances (the CLI prints it to stderr).
    """
    if method not in METHODS:
        raise ValueError(f"unknown method {method!r} (expected one of {', '.join(METHODS)})")
    if objective not in OBJECTIVES:
        raise ValueError(
            f"unknown objective {objective!r} (expected one of {', '.join(OBJECTIVES)})"
        )
    began = time.perf_counter()
    issue = reachability_issue(instance)
    if issue is not None:
        return Result(
            instance.name,
            method,
            objective,
            [],
            Status.INFEASIBLE,
            time.perf_counter() - began,
            reason=issue,
        )
    say = progress or (lambda _msg: None)
    if method == "label":
        return _label(instance, objective, time_limit, began)
    if method == "milp":
        return _milp(instance, objective, time_limit, began, say)
    say("label-setting ...")
    label = _label(instance, objective, time_limit, began)
    say(f"label-setting done in {label.runtime:.2f} s; MILP on HiGHS ...")
    left = None if time_limit is None else time_limit - label.runtime
    milp = _milp(instance, objective, left, time.perf_counter(), say)
    return _certify(instance, objective, label, milp, began)


def _label(instance: Instance, objective: str, time_limit: float | None, began: float) -> Result:
    raw = label_front(instance, first_only=objective == "min-corrections", time_limit=time_limit)
    points = [
        certified_point(instance, instance.ids_of(rows), Status.OPTIMAL, length, "label")
        for _, length, rows in raw.points
    ]
    if objective == "min-length" and raw.complete:
        points = points[-1:]
    stats = {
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
    runtime = time.perf_counter() - began
    if not raw.complete:
        return Result(
            instance.name,
            "label",
            objective,
            points,
            Status.TIME_LIMIT,
            runtime,
            reason="time limit reached; the points listed are exact",
            stats=stats,
        )
    if not points:
        return Result(
            instance.name,
            "label",
            objective,
            [],
            Status.INFEASIBLE,
            runtime,
            reason="no path satisfies the error limits (label-setting exhausted every "
            f"feasible partial path, {raw.stats.layers} layers)",
            stats=stats,
        )
    return Result(instance.name, "label", objective, points, Status.OPTIMAL, runtime, stats=stats)


def _milp(
    instance: Instance,
    objective: str,
    time_limit: float | None,
    began: float,
    say: Callable[[str], None],
) -> Result:
    deadline = math.inf if time_limit is None else began + time_limit
    model = HighsMilp(instance)
    solves: list[dict] = []
    chain_bound = float(instance.arcs.distance_to_end[instance.start])

    def rows_of(s: MilpSolve) -> list[int]:
        return model.data.path_rows(s.x, instance.start)

    def run(what: str, **kw: Any) -> MilpSolve:
        left = deadline - time.perf_counter()
        s = model.solve(what, time_limit=None if math.isinf(left) else left, **kw)
        solves.append(
            {
                "objective": what,
                **kw,
                "status": s.status,
                "value": s.objective,
                "bound": s.bound,
                "gap": s.gap,
                "nodes": s.nodes,
                "runtime_s": s.runtime,
            }
        )
        say(
            f"  HiGHS min {what} {kw.get('max_corrections', '')}: {s.status}, "
            f"{s.objective:.4f} in {s.runtime:.1f} s"
        )
        return s

    def point(s: MilpSolve, proved: bool, bound: float) -> FrontPoint:
        """The incumbent of ``s`` as a front point; ``bound`` is a proved length bound for it."""
        status = Status.OPTIMAL if proved else Status.TIME_LIMIT
        rows = instance.ids_of(rows_of(s))
        return certified_point(instance, rows, status, max(bound, chain_bound), "milp")

    def shorter(*points: FrontPoint) -> FrontPoint:
        return min(points, key=lambda p: p.length)

    def done(points: list[FrontPoint], status: Status, reason: str | None = None) -> Result:
        return Result(
            instance.name,
            "milp",
            objective,
            points,
            status,
            time.perf_counter() - began,
            reason=reason,
            stats={"solves": solves, "rows": model.data.shape[0], "columns": model.data.shape[1]},
        )

    first = run("corrections")
    if first.status == "infeasible":
        return done([], Status.INFEASIBLE, "HiGHS proved that no path satisfies the error limits")
    if first.status != "optimal":
        return done(
            [point(first, False, chain_bound)] if first.x is not None else [],
            Status.TIME_LIMIT,
            "time limit reached before the fewest corrections were proved",
        )
    k_min = round(first.objective)
    if objective == "min-corrections":
        s = run("length", max_corrections=k_min)
        if s.status == "optimal":
            return done([point(s, True, s.bound)], Status.OPTIMAL)
        found = [point(x, False, s.bound) for x in (s, first) if x.x is not None]
        return done(
            [shorter(*found)],
            Status.TIME_LIMIT,
            f"time limit reached before the shortest path with {k_min} corrections was proved",
        )
    shortest = run("length")
    if shortest.status != "optimal":
        found = [point(x, False, shortest.bound) for x in (shortest, first) if x.x is not None]
        return done(
            [shorter(*found)],
            Status.TIME_LIMIT,
            "time limit reached before the shortest length was proved",
        )
    if objective == "min-length":
        lex = run("corrections", max_length=shortest.objective * (1 + 1e-9) + 1e-6)
        if lex.status == "optimal":
            s = run("length", max_corrections=round(lex.objective))
            if s.status == "optimal":
                return done([point(s, True, s.bound)], Status.OPTIMAL)
        best = lex if lex.x is not None else shortest
        return done(
            [point(best, False, shortest.bound)],
            Status.TIME_LIMIT,
            "time limit reached before the fewest corrections at the shortest length were proved",
        )
    points: list[FrontPoint] = []
    k = k_min
    while True:
        s = run("length", max_corrections=k)
        if s.status != "optimal":
            if s.x is not None:
                p = point(s, False, s.bound)
            elif not points:
                p = point(first, False, s.bound)  # first has k_min = k corrections
            else:
                p = None
            if p is not None and (not points or p.length < points[-1].length):
                points.append(p)
            return done(
                points,
                Status.TIME_LIMIT,
                f"time limit reached in the ε-constraint sweep at {k} corrections; the points "
                "before it are proved",
            )
        p = point(s, True, s.bound)
        if not points or (
            p.length < points[-1].length and not same_length(p.length, points[-1].length)
        ):
            points.append(p)
        if same_length(p.length, shortest.objective):
            return done(points, Status.OPTIMAL)
        k += 1


def _certify(
    instance: Instance, objective: str, label: Result, milp: Result, began: float
) -> Result:
    stats = {
        "label_runtime_s": label.runtime,
        "milp_runtime_s": milp.runtime,
        "label": label.stats,
        "milp": milp.stats,
    }
    runtime = time.perf_counter() - began
    if Status.TIME_LIMIT in (label.status, milp.status):
        return Result(
            instance.name,
            "certify",
            objective,
            label.front or milp.front,
            Status.TIME_LIMIT,
            runtime,
            reason="time limit reached before both methods finished",
            stats=stats,
        )
    if label.status is Status.INFEASIBLE or milp.status is Status.INFEASIBLE:
        if label.status is not milp.status:
            raise CertificationError(
                f"label-setting says {label.status.value}, the MILP says {milp.status.value}"
            )
        return Result(
            instance.name,
            "certify",
            objective,
            [],
            Status.INFEASIBLE,
            runtime,
            reason=f"{label.reason}; {milp.reason}",
            stats=stats,
        )
    a = [(p.corrections, p.length) for p in label.front]
    b = [(p.corrections, p.length) for p in milp.front]
    if len(a) != len(b) or any(
        ka != kb or not same_length(la, lb) for (ka, la), (kb, lb) in zip(a, b)
    ):
        raise CertificationError(f"label-setting front {a} differs from the MILP front {b}")
    return Result(
        instance.name, "certify", objective, label.front, Status.OPTIMAL, runtime, stats=stats
    )
