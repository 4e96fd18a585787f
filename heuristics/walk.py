"""The error walk the heuristics score candidate paths with (Problem 1's rules, fast).

A heuristic scores thousands of partial and broken sequences, so it needs more than the
checker's yes or no: how far each arrival exceeds its limits. :class:`ErrorWalk` follows the
model of :mod:`uavplan.model.checker` on plain Python lists (both errors grow by δ per metre;
at a vertical point ``v <= α1`` and ``h <= α2`` then ``v := 0``; at a horizontal point
``v <= β1`` and ``h <= β2`` then ``h := 0``; at B ``v < θ`` and ``h < θ``) and adds up the
relative excess of every broken limit. It is a scoring aid only: every path a heuristic returns
still goes through the independent checker.

With a :class:`~uavplan.model.turning.Turning` (Problem 2) each leg is flown by the turning
model's one-leg function from the heading the previous leg left (:meth:`ErrorWalk.fly`), so
the length and the errors are those flown; a leg the paper's model cannot fly counts as one
broken limit with excess 1.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..model import Instance, Kind, Turning
from ..model.turning import LEG_FUNCTIONS

Heading = tuple[float, float, float] | None

#: Excess charged for an error that equals θ at B (the limit there is strict).
STRICT_EXCESS = 1e-9


@dataclass(frozen=True)
class Walk:
    """A sequence scored by :meth:`ErrorWalk.score`.

    Attributes
    ----------
    length
        Metres flown from A through the sequence to B.
    corrections
        Correction points in the sequence.
    excess
        Sum over broken limits of ``(error - limit) / limit``; 0 for a feasible path.
    violations
        Number of broken limits.
    """

    length: float
    corrections: int
    excess: float
    violations: int

    @property
    def feasible(self) -> bool:
        """Whether no limit is broken."""
        return self.violations == 0


class ErrorWalk:
    """Problem 1's error dynamics on one instance, for scoring row sequences.

    Parameters
    ----------
    instance
        The instance.
    turning
        Problem 2's turning settings, or ``None`` for straight legs.
    """

    def __init__(self, instance: Instance, turning: Turning | None = None) -> None:
        p = instance.params
        self.instance = instance
        self.turning = turning
        self._fly = None if turning is None else LEG_FUNCTIONS[turning.model]
        self.start_heading: Heading = None if turning is None else turning.heading
        self.delta = p.delta
        self.xyz: list[list[float]] = instance.coords.tolist()
        self.start, self.end = instance.start, instance.end
        kinds = instance.kinds
        self.vertical: list[bool] = (kinds == Kind.VERTICAL).tolist()
        self.horizontal: list[bool] = (kinds == Kind.HORIZONTAL).tolist()
        v_lim = np.full(instance.n, math.inf)
        h_lim = np.full(instance.n, math.inf)
        v_lim[kinds == Kind.VERTICAL], h_lim[kinds == Kind.VERTICAL] = p.alpha1, p.alpha2
        v_lim[kinds == Kind.HORIZONTAL], h_lim[kinds == Kind.HORIZONTAL] = p.beta1, p.beta2
        v_lim[instance.end] = h_lim[instance.end] = p.theta
        self.v_limit: list[float] = v_lim.tolist()
        self.h_limit: list[float] = h_lim.tolist()

    def leg(self, a: int, b: int) -> float:
        """Length (m) of the leg from row ``a`` to row ``b`` (the checker's operation order)."""
        pa, pb = self.xyz[a], self.xyz[b]
        dx, dy, dz = pb[0] - pa[0], pb[1] - pa[1], pb[2] - pa[2]
        return math.sqrt(dx * dx + dy * dy + dz * dz)

    def fly(self, a: int, b: int, heading: Heading) -> tuple[float, Heading, bool]:
        """Fly the leg from row ``a`` to row ``b`` starting on ``heading``: the flown length,
        the heading on arrival, and whether the leg can be flown (straight legs: always)."""
        if self._fly is None or self.turning is None:
            return self.leg(a, b), None, True
        leg = self._fly(self.xyz[a], heading, self.xyz[b], self.turning.radius)
        return leg.length, leg.heading, leg.flyable

    def arrive(self, row: int, v: float, h: float) -> tuple[bool, float, float]:
        """Whether errors ``(v, h)`` on arrival at ``row`` are allowed, and the errors after."""
        if row == self.end:
            return v < self.v_limit[row] and h < self.h_limit[row], v, h
        ok = v <= self.v_limit[row] and h <= self.h_limit[row]
        if self.vertical[row]:
            return ok, 0.0, h
        return ok, v, 0.0

    def excess(self, row: int, v: float, h: float) -> tuple[float, int]:
        """Relative excess of errors ``(v, h)`` on arrival at ``row``, and the limits broken."""
        total, broken = 0.0, 0
        strict = row == self.end
        for err, lim in ((v, self.v_limit[row]), (h, self.h_limit[row])):
            if err > lim or (strict and err >= lim):
                total += max((err - lim) / lim, STRICT_EXCESS)
                broken += 1
        return total, broken

    def score(self, sequence: tuple[int, ...] | list[int]) -> Walk:
        """Score the path A, ``sequence`` (correction-point rows), B."""
        delta = self.delta
        v = h = length = excess = 0.0
        broken = 0
        prev, heading = self.start, self.start_heading
        for row in (*sequence, self.end):
            d, heading, flyable = self.fly(prev, row, heading)
            if not flyable:
                excess += 1.0
                broken += 1
            length += d
            v += delta * d
            h += delta * d
            e, b = self.excess(row, v, h)
            excess += e
            broken += b
            if self.vertical[row]:
                v = 0.0
            elif self.horizontal[row]:
                h = 0.0
            prev = row
        return Walk(length, len(sequence), excess, broken)
