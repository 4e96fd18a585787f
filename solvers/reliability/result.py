"""The solve-level result of a Problem 3 method: its points through the checker, one rule.

Every Problem 3 point goes through :func:`~uavplan.solvers.gate.certified_point` with the
correction model, so through the checker's own exact propagation, which must give the same
rational as the method. Every answer reports the Problem 1 optima with their probabilities
(:class:`~uavplan.solvers.reliability.problem1_baseline.Problem1Baseline`).
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from fractions import Fraction
from typing import Any

from ...model import Instance, Reliability
from ..gate import certified_point
from ..pipeline.task import Task
from ..result import FrontPoint, Result
from ..status import Stop, point_status, solve_status
from .goal import Found
from .problem1_baseline import Problem1Baseline


@dataclass
class Answer:
    """What a Problem 3 method's run shares: its task, the correction model, the Problem 1
    baseline, the stats it reports, and when it began."""

    instance: Instance
    task: Task
    reliability: Reliability
    baseline: Problem1Baseline
    stats: dict[str, Any]
    began: float

    @classmethod
    def start(cls, instance: Instance, task: Task) -> Answer:
        """Begin a run: the task's correction model and the instance's Problem 1 baseline."""
        began = time.perf_counter()
        reliability = task.reliability_for(instance)
        assert reliability is not None
        baseline = Problem1Baseline(instance, reliability)
        return cls(
            instance, task, reliability, baseline, {"problem1_optima": baseline.optima}, began
        )

    def no_problem1_path(self) -> Result | None:
        """The answer when not even the all-success flight reaches B (else ``None``)."""
        if self.baseline.fewest is not None:
            return None
        reason = "no path reaches B even when every correction succeeds (Problem 1 is infeasible)"
        return self.result([], Stop.COMPLETE, reason)

    def point(
        self, found: Found, proved: bool, *, probability_bound: Fraction, lower_bound: bool = False
    ) -> FrontPoint:
        """One arrival through the checker, proved or not, with its bounds."""
        baseline = self.baseline
        return certified_point(
            self.instance,
            self.instance.ids_of(list(found.rows)),
            point_status(proved),
            found.length if proved else baseline.bound(found.corrections),
            self.task.method,
            reliability=self.reliability,
            probability=found.probability,
            probability_bound=float(probability_bound),
            lower_bound=baseline.bound(found.corrections) if lower_bound else None,
        )

    def result(self, front: list[FrontPoint], stop: Stop, reason: str | None) -> Result:
        """The method's result: its status by the one rule of :mod:`.status`."""
        task = self.task
        return Result(
            self.instance.name,
            task.method,
            task.objective,
            front,
            solve_status(stop, bool(front)),
            time.perf_counter() - self.began,
            reason=reason,
            stats=self.stats,
            problem=3,
            reliability=self.reliability,
        )
