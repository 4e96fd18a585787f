"""What every Problem 3 answer is measured against: the Problem 1 front and its probabilities.

:class:`Problem1Baseline` holds, for an instance and its correction model, the exact Problem 1
front (label-setting), the exact probability of each of its paths (reported with every
Problem 3 answer as ``stats["problem1_optima"]``: what ignoring failures would fly), the
Problem 1 optimum with at most k corrections (a lower bound on any path's length, reported as
``lower_bound``: what certainty costs in metres), and the default budgets of the objectives.
"""

from __future__ import annotations

import math
from fractions import Fraction
from functools import cached_property
from typing import Any

from ...model import Instance, Reliability
from ..gate import certified_point
from ..labels.setting import label_front
from ..status import Status
from .goal import Found


class Problem1Baseline:
    """The Problem 1 front of ``instance`` seen under ``reliability`` (module docstring)."""

    def __init__(self, instance: Instance, reliability: Reliability) -> None:
        self.instance, self.reliability = instance, reliability
        self.points = label_front(instance).points

    @cached_property
    def optima(self) -> list[dict[str, Any]]:
        """Each Problem 1 front point with its path's exact probability (checked)."""
        out = []
        for _, length, rows in self.points:
            ids = self.instance.ids_of(rows)
            point = certified_point(
                self.instance, ids, Status.OPTIMAL, length, "label", reliability=self.reliability
            )
            out.append(
                {
                    "corrections": point.corrections,
                    "length": point.length,
                    "probability": point.probability,
                    "probability_fraction": str(point.report.exact_probability),
                    "path": list(point.path),
                }
            )
        return out

    @property
    def fewest(self) -> int | None:
        """The fewest corrections of any path (``None``: Problem 1 is infeasible)."""
        return self.points[0][0] if self.points else None

    def found(self) -> list[Found]:
        """The front's paths as arrivals with their exact probabilities (search incumbents)."""
        return [
            Found(Fraction(e["probability_fraction"]), e["corrections"], e["length"], tuple(rows))
            for e, (_, _, rows) in zip(self.optima, self.points)
        ]

    def bound(self, k: int) -> float:
        """The Problem 1 optimum with at most ``k`` corrections: a bound on any path's length."""
        return min((L for kk, L, _ in self.points if kk <= k), default=math.inf)

    def tradeoff_budget(self) -> tuple[int, str]:
        """The tradeoff objective's default budget, and the rule that gave it."""
        certain = label_front(self.instance, failure_cap=self.reliability.failure_cap).points
        if certain:
            return certain[0][0], "the cheapest probability-1 budget"
        return self.points[-1][0], "no path is certain: the largest budget of the Problem 1 front"
