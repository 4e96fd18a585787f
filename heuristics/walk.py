"""The error walk the heuristics score candidate paths with (Problem 1's rules, fast).

A heuristic scores thousands of partial and broken sequences, so it needs more than the
checker's yes or no: how far each arrival exceeds its limits. :class:`ErrorWalk` applies the
error rule the solvers share (:mod:`uavplan.model.error_rule`: both errors grow by δ per
metre; at a vertical point ``v <= α1`` and ``h <= α2`` then ``v := 0``; at a horizontal point
``v <= β1`` and ``h <= β2`` then ``h := 0``; at B ``v < θ`` and ``h < θ``) on plain Python
floats and adds up the relative excess of every broken limit. It is a scoring aid only: every
path a heuristic returns still goes through the independent checker.

With a :class:`~uavplan.model.turning.Turning` (Problem 2) each leg is flown by the turning
model's one-leg function from the heading the previous leg left (:meth:`ErrorWalk.fly`), so
the length and the errors are those flown; a leg the paper's model cannot fly counts as one
broken limit with excess 1.

A leg that enters a no-fly zone (:mod:`uavplan.model.zones`, the test the checker makes: the
straight leg, or under turning the leg flown) cannot be flown either, and counts the same.
The heuristics' operators (mutation, crossover, the sparse sphere) build legs that are not
candidate arcs, so the walk tests each one; straight legs are tested once per ordered pair.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..model import Instance, Turning
from ..model.flown_leg import LEG_FUNCTIONS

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
        self.instance = instance
        self.rule = instance.rule
        self.turning = turning
        self._fly = None if turning is None else LEG_FUNCTIONS[turning.model]
        self.start_heading: Heading = None if turning is None else turning.heading
        self.delta = instance.params.delta
        self.xyz: list[tuple[float, float, float]] = [tuple(c) for c in instance.coords.tolist()]
        self.start, self.end = instance.start, instance.end
        self.v_limit: list[float] = self.rule.v_limit.tolist()
        self.h_limit: list[float] = self.rule.h_limit.tolist()
        self.widen = self.rule.bound_slack / self.delta
        self.zones = instance.zone_set if instance.zones else None
        self._blocked: dict[tuple[int, int], bool] = {}

    def blocked(self, a: int, b: int, heading: Heading = None) -> bool:
        """Whether the leg from row ``a`` to row ``b`` enters a no-fly zone: the straight leg,
        or under turning the leg flown from ``heading`` (the checker's test)."""
        zones = self.zones
        if zones is None:
            return False
        pa, pb = self.instance.coords[a], self.instance.coords[b]
        if self.turning is not None:
            t = self.turning
            return zones.first_blocking_flown(pa, heading, pb, t.radius, t.model) >= 0
        hit = self._blocked.get((a, b))
        if hit is None:
            hit = self._blocked[(a, b)] = bool(zones.first_blocking(pa, pb)[0] >= 0)
        return hit

    def leg(self, a: int, b: int) -> float:
        """Length (m) of the leg from row ``a`` to row ``b`` (the checker's operation order)."""
        pa, pb = self.xyz[a], self.xyz[b]
        dx, dy, dz = pb[0] - pa[0], pb[1] - pa[1], pb[2] - pa[2]
        return math.sqrt(dx * dx + dy * dy + dz * dz)

    def open_legs(self, a: int, heads: list[int]) -> list[bool]:
        """Whether each straight leg from row ``a`` to a row of ``heads`` enters no no-fly
        zone (:meth:`blocked` for many legs at once)."""
        if self.zones is None:
            return [True] * len(heads)
        coords = self.instance.coords
        rows = np.asarray(heads, dtype=np.int64)
        hit = self.zones.blocked(np.broadcast_to(coords[a], (rows.size, 3)), coords[rows])
        for b, h in zip(heads, hit.tolist()):
            self._blocked[(a, b)] = h
        return [not h for h in hit.tolist()]

    def fly(self, a: int, b: int, heading: Heading) -> tuple[float, Heading, bool]:
        """Fly the leg from row ``a`` to row ``b`` starting on ``heading``: the flown length,
        the heading on arrival, and whether the leg can be flown (straight legs: unless it
        enters a no-fly zone)."""
        if self._fly is None or self.turning is None:
            return self.leg(a, b), None, not self.blocked(a, b)
        leg = self._fly(self.xyz[a], heading, self.xyz[b], self.turning.radius)
        return leg.length, leg.heading, leg.flyable and not self.blocked(a, b, heading)

    def arrive(self, row: int, v: float, h: float) -> tuple[bool, float, float]:
        """Whether errors ``(v, h)`` on arrival at ``row`` are allowed, and the errors after."""
        return (self.rule.allows_one(row, v, h), *self.rule.correct_one(row, v, h))

    def grow(self, error: float, d: float) -> float:
        """The error after a leg of ``d`` metres (the rule's arithmetic)."""
        return self.rule.grow(error, d)

    def reach(self, v: float, h: float) -> float:
        """Radius (m) of the sphere around a point left with errors ``(v, h)`` outside which no
        arrival can be allowed.

        A vertical point lies within ``min(α1 - v, α2 - h) / δ``, a horizontal one within
        ``min(β1 - v, β2 - h) / δ``, B within ``(θ - max(v, h)) / δ``; the largest, widened
        against the rounding of this arithmetic (relatively, and by the rule's
        ``bound_slack``). It only finds candidates: it may take in a point whose arrival the
        rule refuses, never leave out one it allows, and the rule still decides each arrival.
        """
        p, delta = self.instance.params, self.delta
        reach_v = min(p.alpha1 - v, p.alpha2 - h) / delta
        reach_h = min(p.beta1 - v, p.beta2 - h) / delta
        reach_b = (p.theta - max(v, h)) / delta
        return max(reach_v, reach_h, reach_b) * (1.0 + 1e-9) + self.widen

    def excess(self, row: int, v: float, h: float) -> tuple[float, int]:
        """Relative excess of errors ``(v, h)`` on arrival at ``row``, and the limits broken.

        Each error is judged alone by the rule (the other set to 0), so a limit counts as
        broken exactly when the checker would break it.
        """
        total, broken = 0.0, 0
        rule = self.rule
        for err, lim, ok in (
            (v, self.v_limit[row], rule.allows_one(row, v, 0.0)),
            (h, self.h_limit[row], rule.allows_one(row, 0.0, h)),
        ):
            if not ok:
                total += max((err - lim) / lim, STRICT_EXCESS)
                broken += 1
        return total, broken

    def score(self, sequence: tuple[int, ...] | list[int]) -> Walk:
        """Score the path A, ``sequence`` (correction-point rows), B."""
        v = h = length = excess = 0.0
        broken = 0
        prev, heading = self.start, self.start_heading
        rule = self.rule
        for row in (*sequence, self.end):
            d, heading, flyable = self.fly(prev, row, heading)
            if not flyable:
                excess += 1.0
                broken += 1
            length += d
            v, h = rule.grow(v, d), rule.grow(h, d)
            e, b = self.excess(row, v, h)
            excess += e
            broken += b
            v, h = rule.correct_one(row, v, h)
            prev = row
        return Walk(length, len(sequence), excess, broken)
