r"""Problem 2's front under turning: what both exact routes return, and its solve-level result.

Both routes -- the label enumeration (:mod:`uavplan.solvers.turning.labels`) and the MILP
enumeration (:mod:`uavplan.solvers.turning.milp`) -- rest on the chord relaxation: every flown
leg is at least its chord (:attr:`~uavplan.model.flown_leg.FlownLeg.length`), so a sequence
feasible under turning is feasible in Problem 1 with a Problem 1 length no larger, and the
Problem 1 optimum :math:`L_1^*(k)` (:class:`Relaxation`) bounds the flown optimum with at most
k corrections. Each returns a :class:`TurningFront`; :func:`turning_result` passes its paths
through the Problem 2 checker and reads the objective off it.

With no-fly zones the relaxation is Problem 1 on
:func:`~uavplan.solvers.turning.zones.relaxation_of` (under the geometric model the zones'
cores, which every flight of a chord through them enters, in place of the zones), and both
routes reject each flown leg that enters a zone, as the checker does.

Each front point reports the flown length and path, the Problem 1 optimum at its budget as
``lower_bound``, and the number of sequences examined; a point found before a limit stopped the
enumeration has status ``feasible``, with the Problem 1 optimum as its bound (and so its gap).
"""

from __future__ import annotations

import math
import time
from collections.abc import Sequence
from dataclasses import asdict, dataclass, field
from typing import Any

from ...model import CheckReport, Instance, Turning, check
from ..gate import CheckerRejected, certified_point
from ..pipeline.objectives import choose
from ..pipeline.task import Task
from ..result import FrontPoint, Result
from ..status import Status, Stop, point_status, solve_status
from .zones import relaxation_of


@dataclass
class TurningStats:
    """Counters of one enumeration."""

    labels: int = 0
    bound_pruned: int = 0
    limit_pruned: int = 0
    sequences: list[int] = field(default_factory=list)
    layers: int = 0
    upper_bound_paths: int = 0
    relaxation_seconds: float = 0.0
    beam_seconds: float = 0.0
    search_seconds: float = 0.0
    milp_solves: int = 0
    milp_seconds: float = 0.0
    cost_to_go_suffixes: int = 0
    cost_to_go_seconds: float = 0.0
    margin_seconds: float = 0.0
    budget_suffixes: int = 0
    budget_seconds: float = 0.0
    cuts: int = 0
    zone_blocked: int = 0

    def sequences_upto(self, k: int) -> int:
        """Complete sequences with at most ``k`` corrections evaluated under turning."""
        return int(sum(self.sequences[: k + 1]))


@dataclass
class TurningPoint:
    """One front point: ``rows`` attains ``length`` with ``corrections``; ``relaxed`` is the
    Problem 1 optimum with at most that many corrections (the chord lower bound)."""

    corrections: int
    length: float
    rows: list[int]
    relaxed: float
    sequences: int


@dataclass
class TurningFront:
    """Raw Problem 2 front (sorted by corrections) and how it was obtained.

    ``stop`` says whether the enumeration ran to its end; ``relaxation`` is the Problem 1
    front ``(corrections, length)``, empty if Problem 1 is infeasible; ``reason`` says why
    there is no path, or why the enumeration stopped.
    """

    points: list[TurningPoint]
    stop: Stop
    relaxation: list[tuple[int, float]]
    stats: TurningStats
    reason: str | None = None

    @property
    def complete(self) -> bool:
        """Whether the front is proved complete."""
        return self.stop.complete


class Relaxation:
    """:math:`L_1^*(k)`: the Problem 1 optimum with at most k corrections (inf below k_1)."""

    def __init__(self, front: list[tuple[int, float]]) -> None:
        self.front = front

    def __call__(self, k: int) -> float:
        best = math.inf
        for q, length in self.front:
            if q <= k:
                best = min(best, length)
        return best

    @property
    def fewest(self) -> int:
        """:math:`k_1`, the fewest corrections of any Problem 1 path (0 if there is none)."""
        return self.front[0][0] if self.front else 0


def no_straight_path(max_corrections: int | None) -> str:
    """Why nothing flies under turning when nothing flies straight."""
    cap = "" if max_corrections is None else f" with at most {max_corrections} corrections"
    return f"no path satisfies the error limits even with straight legs (Problem 1{cap})"


def checked_incumbents(
    instance: Instance, turning: Turning, paths: Sequence[Sequence[int]]
) -> list[CheckReport]:
    """The Problem 2 checker's reports on given row sequences, all of which must fly.

    Raises
    ------
    CheckerRejected
        If one is infeasible under ``turning``: whatever produced it has a bug.
    """
    reports = []
    for rows in paths:
        report = check(instance, instance.ids_of(list(rows)), problem=2, turning=turning)
        if not report.feasible:
            raise CheckerRejected(
                f"a given incumbent {list(report.path)} is infeasible under turning: "
                f"{report.violations[0]}"
            )
        reports.append(report)
    return reports


def turning_result(
    instance: Instance,
    task: Task,
    turning: Turning,
    raw: TurningFront,
    began: float,
) -> Result:
    """The solve-level result of one route's front (module docstring)."""
    points = [_point(instance, turning, task.method, raw, p) for p in raw.points]
    if raw.complete:
        points = choose(instance, points, task.objective, task["preference"])
    status = solve_status(raw.stop, bool(points))
    reason = raw.reason
    if status is Status.INFEASIBLE:
        reason = _infeasible(raw)
    return Result(
        instance.name, task.method, task.objective, points, status, time.perf_counter() - began,
        reason=reason, stats=_stats(instance, turning, raw), problem=2, turning=turning,
    )  # fmt: skip


def _point(
    instance: Instance, turning: Turning, method: str, raw: TurningFront, p: TurningPoint
) -> FrontPoint:
    return certified_point(
        instance,
        instance.ids_of(p.rows),
        point_status(raw.complete),
        p.length if raw.complete else p.relaxed,
        f"{method} enumeration",
        turning=turning,
        lower_bound=p.relaxed,
        sequences=p.sequences,
    )


def _infeasible(raw: TurningFront) -> str:
    if raw.reason is not None:
        return f"{raw.reason}, so no path flies under turning either"
    n = sum(raw.stats.sequences)
    return (
        "no sequence that is feasible in Problem 1 stays within the limits when flown under "
        f"turning (exhaustive: {n} complete sequences examined)"
    )


def _stats(instance: Instance, turning: Turning, raw: TurningFront) -> dict[str, Any]:
    out = asdict(raw.stats)
    out["relaxation_front"] = [list(p) for p in raw.relaxation]
    out["sequences_examined"] = int(sum(raw.stats.sequences))
    out["candidate_arcs"] = relaxation_of(instance, turning).arcs.count
    return out
