r"""What a Problem 3 search looks for, and when a part of the search can be cut.

Goals
    ``lexicographic``: the largest probability, then the fewest corrections, then the
    shortest length, among paths with at most K corrections. ``front``: every non-dominated
    (probability, corrections, length) value with at most K corrections, each with a path.
    A ``floor`` restricts either to paths of at least that probability (1 for the
    probability-1 front). A step (c, k, L) is *covered* when no path with probability at
    most c, at least k corrections and length at least L can improve the goal: for the
    lexicographic goal, (c, -k, -L) is no better lexicographically than the incumbent; for
    the front, a found point has probability at least c, at most k corrections and length at
    most L; for both, c below the floor. A node is pruned when all its steps are covered,
    since each extension lies in one of them.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from fractions import Fraction

from ..status import Stop

LENGTH_TOL = 1e-6
"""Slack (m) on length bounds: absorbs rounding between summation orders."""

SCREEN = 1e-9
"""Float screen margin: a node whose float probability bound is this far below the incumbent
cannot reach it (float rounding is many orders smaller); closer ones are decided exactly."""

GOALS = ("lexicographic", "front")


@dataclass(frozen=True)
class Found:
    """An arrival at B: exact probability, corrections, length and rows."""

    probability: Fraction
    corrections: int
    length: float
    rows: tuple[int, ...]

    def key(self) -> tuple[Fraction, int, float]:
        """Larger is better: probability, then fewer corrections, then shorter."""
        return (self.probability, -self.corrections, -self.length)


@dataclass
class SearchStats:
    """Counters of one branch and bound."""

    nodes: int = 0
    pruned: int = 0
    arrivals: int = 0
    seconds: float = 0.0


@dataclass
class SearchResult:
    """Outcome of :func:`branch_and_bound`.

    ``points`` holds the incumbent (lexicographic goal) or the front found (front goal), best
    first; ``stop`` says whether the search ran to its end, and ``bound`` is a valid upper
    bound on the best probability (equal to the incumbent's when complete).
    """

    points: list[Found]
    stop: Stop
    bound: Fraction
    stats: SearchStats = field(default_factory=SearchStats)
    reason: str | None = None

    @property
    def complete(self) -> bool:
        """Whether the search ran to its end (its answer is exact)."""
        return self.stop.complete


class Goal:
    """The incumbent(s) and the pruning rule of one goal (module docstring)."""

    def __init__(self, kind: str, found: Sequence[Found], floor: Fraction) -> None:
        if kind not in GOALS:
            raise ValueError(f"unknown goal {kind!r} (expected one of {', '.join(GOALS)})")
        self.kind = kind
        self.floor = floor
        self.points: list[Found] = []
        for f in found:
            if f.probability >= floor:
                self.offer(f)

    def best_probability(self) -> Fraction:
        return max((f.probability for f in self.points), default=Fraction(0))

    def offer(self, f: Found) -> None:
        if self.kind == "lexicographic":
            if not self.points or f.key() > self.points[0].key():
                self.points = [f]
            return
        if any(self._dominates(g, f.probability, f.corrections, f.length) for g in self.points):
            return
        self.points = [
            g for g in self.points if not self._dominates(f, g.probability, g.corrections, g.length)
        ]
        self.points.append(f)
        self.points.sort(key=lambda g: (g.corrections, -g.probability, g.length))

    @staticmethod
    def _dominates(g: Found, p: Fraction, k: int, L: float) -> bool:
        """Whether ``g`` is at least as good as ``(p, k, L)`` in all three objectives."""
        return g.probability >= p and g.corrections <= k and g.length <= L

    def screen(self) -> float:
        """A float at or below which a probability bound can beat nothing (numpy screening)."""
        least = float(self.floor) - SCREEN
        if self.kind == "lexicographic" and self.points:
            least = max(least, float(self.points[0].probability) - SCREEN)
        return max(least, 0.0)

    def prunes_all(self, stairs: Sequence[tuple[Fraction, int, float]]) -> bool:
        """Whether no extension of a node with this staircase of bounds can improve the goal."""
        return all(self.prunes(p, k, L) for p, k, L in stairs)

    def prunes(self, p: Fraction, k: int, L: float) -> bool:
        """Whether no path with probability at most ``p``, at least ``k`` corrections and
        length at least ``L`` can improve the goal (``L`` a length bound that may exceed the
        truth by rounding, hence the slack)."""
        if not p or p < self.floor:
            return True
        if self.kind == "lexicographic":
            if not self.points:
                return False
            best = self.points[0]
            if p != best.probability:
                return p < best.probability
            if k != best.corrections:
                return k > best.corrections
            return L - LENGTH_TOL >= best.length
        return any(
            g.probability >= p and g.corrections <= k and g.length <= L - LENGTH_TOL
            for g in self.points
        )
