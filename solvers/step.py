"""Where a sweep is: one :class:`Step` event per change, for a progress display to render.

An ε-constraint sweep visits the correction budgets :math:`k_0, k_0 + 1, \\dots` one solve
each. A method that sweeps calls its ``on_step`` callable (an option every method takes, like
``progress``) with a :class:`Step` as each budget's solve starts, as the solver reports a new
incumbent or bound, and as the solve ends. A step carries the points proved so far: each one
went through the checker gate (:func:`~uavplan.solvers.gate.certified_point`), so a caller that
is interrupted can still report them (the command line prints them with status
``interrupted``).

How many budgets the sweep visits is known only at its end: :attr:`Step.total` is an upper
bound until then (:attr:`Step.exact` says which), the number of budgets from the first to the
corrections of the shortest path once that is known, else to the number of correction points.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

from .result import FrontPoint


@dataclass(frozen=True)
class Step:
    """One event of a sweep: its ``index``-th budget of at most ``total``.

    Attributes
    ----------
    method
        The method sweeping (``milp``).
    index
        The budget in hand, counted from 1.
    total
        How many budgets the sweep visits: exact if :attr:`exact`, else an upper bound.
    exact
        Whether :attr:`total` is exact (the sweep has ended, or knows where it ends).
    budget
        The budget in hand: at most this many corrections.
    incumbent
        The shortest length known within the budget (m; ``inf`` without one).
    bound
        The proved lower bound on it (m; ``-inf`` without one).
    elapsed
        Seconds since the method started.
    points
        The front points proved so far, fewest corrections first, each checked.
    ended
        Whether the budget's solve has ended (else it is running).
    """

    method: str
    index: int
    total: int
    exact: bool
    budget: int
    incumbent: float
    bound: float
    elapsed: float
    points: tuple[FrontPoint, ...]
    ended: bool = False

    @property
    def gap(self) -> float:
        """``(incumbent - bound) / incumbent``: 0 when they agree, ``inf`` without both."""
        if not (math.isfinite(self.incumbent) and math.isfinite(self.bound)):
            return math.inf
        if abs(self.incumbent - self.bound) <= 1e-9 * max(1.0, abs(self.incumbent)):
            return 0.0
        return max(self.incumbent - self.bound, 0.0) / max(abs(self.incumbent), 1e-12)

    def describe(self) -> str:
        """The step in words: ``step 2 of at most 9 (<= 5 corrections): incumbent ...``."""
        of = f"{self.total}" if self.exact else f"at most {self.total}"
        inc = f"{self.incumbent:.4f} m" if math.isfinite(self.incumbent) else "-"
        bound = f"{self.bound:.4f} m" if math.isfinite(self.bound) else "-"
        gap = f"{100 * self.gap:.3g} %" if math.isfinite(self.gap) else "-"
        state = "done" if self.ended else "solving"
        return (
            f"step {self.index} of {of} (<= {self.budget} corrections, {state}): incumbent "
            f"{inc}, bound {bound}, gap {gap}, {len(self.points)} points proved, "
            f"{self.elapsed:.1f} s"
        )


OnStep = Callable[[Step], None]
"""Receives each :class:`Step` of a sweep."""


__all__ = ["OnStep", "Step"]
