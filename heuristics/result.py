"""What a heuristic run returns: one checked path, its counters and (for the GA) its history."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

from ..model import Instance, Turning
from ..solvers.gate import certified_point
from ..solvers.result import FrontPoint, Result
from ..solvers.status import Status

if TYPE_CHECKING:
    import pandas as pd


@dataclass
class HeuristicResult:
    """Outcome of one heuristic run.

    Attributes
    ----------
    method
        ``ga``, ``ga-traditional``, ``astar`` or ``astar-basic``.
    point
        The best path found, passed through the checker (status ``FEASIBLE``: a heuristic proves
        nothing, so its bound is ``-inf``); ``None`` if no feasible path was found.
    runtime
        Seconds, from the loaded instance to the checked path.
    iterations
        Generations (GA) or node expansions (A*).
    seed
        The GA's random seed (``None`` for A*).
    history
        GA only: one row per generation (``generation``, ``best_fitness``, ``mean_fitness``,
        ``best_cost``, ``best_feasible_cost``, ``feasible_share``, ``seconds``).
    stats
        Method-specific counters and the options used.
    reason
        Why no path was found, when ``point`` is ``None``.
    infeasible
        True when no path exists at all (the leg-length limits cut A from B), a proof that
        does not depend on the heuristic.
    turning
        Problem 2's turning settings the path was flown and checked under (``None``:
        Problem 1).
    """

    method: str
    point: FrontPoint | None
    runtime: float
    iterations: int
    seed: int | None = None
    history: pd.DataFrame | None = field(default=None, repr=False)
    stats: dict[str, Any] = field(default_factory=dict)
    reason: str | None = None
    infeasible: bool = False
    turning: Turning | None = None

    @classmethod
    def checked(
        cls,
        instance: Instance,
        method: str,
        rows: list[int] | None,
        runtime: float,
        iterations: int,
        turning: Turning | None = None,
        **extra: Any,
    ) -> HeuristicResult:
        """Build a result from a path given as rows (A to B), through the checker (the
        Problem 2 checker under ``turning`` when it is given).

        Raises
        ------
        CheckerRejected
            If the checker rejects the path: ``method`` has a bug.
        """
        point = None
        if rows is not None:
            ids = instance.ids_of(rows)
            point = certified_point(
                instance, ids, Status.FEASIBLE, -math.inf, method, turning=turning
            )
        return cls(method, point, runtime, iterations, turning=turning, **extra)

    def to_result(self, instance: Instance, objective: str) -> Result:
        """The solve-level :class:`~uavplan.solvers.result.Result` (a front of one entry).

        Its ``stats`` hold the counters and, for the GA, the history as columns of lists.
        """
        stats = {"iterations": self.iterations, "seed": self.seed, **self.stats}
        if self.history is not None:
            stats["history"] = self.history.to_dict(orient="list")
        if self.point is None:
            return Result(
                instance.name,
                self.method,
                objective,
                [],
                Status.INFEASIBLE if self.infeasible else Status.NOT_FOUND,
                self.runtime,
                reason=self.reason,
                stats=stats,
                problem=1 if self.turning is None else 2,
                turning=self.turning,
            )
        return Result(
            instance.name,
            self.method,
            objective,
            [self.point],
            Status.FEASIBLE,
            self.runtime,
            stats=stats,
            problem=1 if self.turning is None else 2,
            turning=self.turning,
        )
