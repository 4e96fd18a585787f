r"""The error rule as every solver applies it: growth, limits, corrections and the failure cap.

The checker (:mod:`uavplan.model.checker`) is the definition of feasibility. It is written on its
own, so that it can catch the solvers' bugs; the solvers -- the arc filter, label-setting, the
Problem 2 and 3 searches, the bounds, the heuristics' walk and the MILP's data -- all take the
rule from this one module instead of writing it out again. The rule is stated in the form the
checker decides it, operation for operation, so that a solver and the checker reach the same
verdict on every double:

* a leg of length ``d`` (the chord of :func:`~uavplan.model.arcs.leg_lengths`, or the flown
  length of :mod:`uavplan.model.turning_flight`) adds ``delta * d`` to each error, the sum formed
  as ``error + (delta * d)`` (:meth:`ErrorRule.grow`);
* on arrival at a vertical point ``v <= alpha1`` and ``h <= alpha2`` are required, at a
  horizontal point ``v <= beta1`` and ``h <= beta2`` (inclusive), at B ``v < theta`` and
  ``h < theta`` (strict) (:meth:`ErrorRule.allows`);
* a vertical correction sets ``v = 0.0``, a horizontal one ``h = 0.0``
  (:meth:`ErrorRule.correct`); a failed correction (Problem 3) leaves ``min(error, cap)``
  (:meth:`ErrorRule.fail`).

The candidate-arc filter
    Errors are never negative and IEEE addition is monotone, so whatever a flight carries into
    a leg it arrives with both errors at least ``delta * d``, as rounded. A leg is therefore
    kept iff ``delta * d`` itself passes the head's limits (:meth:`ErrorRule.leg_allowed`): the
    checker accepts no flight along a leg this drops, and this keeps every leg it may accept.
    (``d <= limit / delta`` is not the same test: the division rounds on its own, and at an
    exact boundary the two disagree.)

Bounds and relaxations
    A lower bound may err only on the side of allowing too much. Where a bound compares an
    error computed in another order (a tolerance carried backwards by subtraction, a MILP's
    real arithmetic) it uses :attr:`ErrorRule.bound_slack`: far above any rounding of those
    orders, far below anything that changes an optimum's value. The MILP models every limit
    loosened by :attr:`ErrorRule.milp_margin` (the strict limit at B included), so that every
    path the checker accepts lies strictly inside the model whatever the solver's tolerances;
    a solution the checker then rejects lies within that margin of a limit, and the MILP
    drivers cut it off and solve on (:mod:`uavplan.solvers.milp.run`).
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import numpy as np

from .kinds import Kind

if TYPE_CHECKING:
    from .instance import Instance

BOUND_SLACK = 1e-9
"""Relative slack (of the largest limit) on error comparisons inside bounds."""

MILP_MARGIN = 1e-7
"""Relative margin (of the largest limit) by which the MILP loosens every limit."""


class ErrorRule:
    """The error rule of one instance, as arrays over its points (module docstring).

    Attributes
    ----------
    delta, theta
        Growth per metre and the limit at B.
    vertical, horizontal
        Masks of the vertical and the horizontal correction points.
    v_limit, h_limit
        Limits on the vertical and horizontal error on arrival at each point (``-inf`` at A,
        where nothing arrives).
    strict
        True at B, whose limits are strict.
    own_limit, other_limit
        At a correction point, the limit on the error it corrects and on the error it keeps
        (``-inf`` at A and B).
    bound_slack, milp_margin
        :data:`BOUND_SLACK` and :data:`MILP_MARGIN` times the largest limit (at least 1).
    """

    def __init__(self, instance: Instance) -> None:
        prm, kinds = instance.params, instance.kinds
        n = instance.n
        self.delta, self.theta = prm.delta, prm.theta
        self.end, self.start = instance.end, instance.start
        self.vertical = np.asarray(kinds == Kind.VERTICAL)
        self.horizontal = np.asarray(kinds == Kind.HORIZONTAL)
        self.v_limit, self.h_limit = np.full(n, -np.inf), np.full(n, -np.inf)
        self.v_limit[self.vertical], self.h_limit[self.vertical] = prm.alpha1, prm.alpha2
        self.v_limit[self.horizontal], self.h_limit[self.horizontal] = prm.beta1, prm.beta2
        self.v_limit[self.end] = self.h_limit[self.end] = prm.theta
        self.strict = np.zeros(n, dtype=bool)
        self.strict[self.end] = True
        self.own_limit = np.where(self.vertical, self.v_limit, self.h_limit)
        self.other_limit = np.where(self.vertical, self.h_limit, self.v_limit)
        self.own_limit[~(self.vertical | self.horizontal)] = -np.inf
        self.other_limit[~(self.vertical | self.horizontal)] = -np.inf
        scale = max(1.0, prm.alpha1, prm.alpha2, prm.beta1, prm.beta2, prm.theta)
        self.bound_slack = BOUND_SLACK * scale
        self.milp_margin = MILP_MARGIN * scale
        for a in (self.vertical, self.horizontal, self.v_limit, self.h_limit, self.strict):
            a.setflags(write=False)
        self.own_limit.setflags(write=False)
        self.other_limit.setflags(write=False)
        # Plain lists for the Python loops (heuristics, listings): no numpy scalar per access.
        self._v: list[float] = self.v_limit.tolist()
        self._h: list[float] = self.h_limit.tolist()
        self._vertical: list[bool] = self.vertical.tolist()
        self._horizontal: list[bool] = self.horizontal.tolist()

    def grow(self, error: Any, d: Any) -> Any:
        """The error after a leg of length ``d``: ``error + delta * d``, the checker's order."""
        return error + self.delta * d

    @staticmethod
    def at_correction(v: Any, h: Any, v_limit: Any, h_limit: Any) -> Any:
        """Whether errors ``(v, h)`` on arrival at correction points with these limits are
        allowed: inclusive limits (arrays or floats)."""
        return (v <= v_limit) & (h <= h_limit)

    def at_end(self, v: Any, h: Any) -> Any:
        """Whether errors ``(v, h)`` on arrival at B are allowed: strictly below theta."""
        return (v < self.theta) & (h < self.theta)

    def allows(self, point: np.ndarray, v: np.ndarray, h: np.ndarray) -> np.ndarray:
        """Whether errors ``(v, h)`` on arrival at ``point`` (arrays, broadcast) are allowed."""
        inclusive = self.at_correction(v, h, self.v_limit[point], self.h_limit[point])
        return np.where(self.strict[point], self.at_end(v, h), inclusive)

    def allows_one(self, point: int, v: float, h: float) -> bool:
        """:meth:`allows` for one arrival, on Python floats."""
        if point == self.end:
            return bool(self.at_end(v, h))
        return bool(self.at_correction(v, h, self._v[point], self._h[point]))

    def leg_allowed(self, heads: np.ndarray, d: np.ndarray) -> np.ndarray:
        """Whether a leg of length ``d`` into ``heads`` can ever be flown (module docstring)."""
        e = self.delta * d
        return self.allows(heads, e, e)

    def correct(
        self, point: np.ndarray, v: np.ndarray, h: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray]:
        """Errors after the (successful) correction at ``point``; B corrects nothing."""
        vertical, horizontal = self.vertical[point], self.horizontal[point]
        return np.where(vertical, 0.0, v), np.where(horizontal, 0.0, h)

    def correct_one(self, point: int, v: float, h: float) -> tuple[float, float]:
        """:meth:`correct` for one arrival, on Python floats."""
        if self._vertical[point]:
            return 0.0, h
        if self._horizontal[point]:
            return v, 0.0
        return v, h

    @staticmethod
    def fail(error: Any, cap: float) -> Any:
        """The error a failed correction leaves: ``min(error, cap)``."""
        return np.minimum(error, cap)

    def residual(self, point: np.ndarray, v: np.ndarray, h: np.ndarray) -> np.ndarray:
        """The error a correction at ``point`` keeps: ``h`` at a vertical point, else ``v``."""
        return np.where(self.vertical[point], h, v)

    def corrected(self, point: np.ndarray, v: np.ndarray, h: np.ndarray) -> np.ndarray:
        """The error a correction at ``point`` zeroes: ``v`` at a vertical point, else ``h``."""
        return np.where(self.vertical[point], v, h)

    def is_correction(self, point: int) -> bool:
        """Whether ``point`` is a correction point."""
        return self._vertical[point] or self._horizontal[point]
