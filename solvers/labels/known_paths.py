"""Known feasible paths as upper bounds: U(q), the shortest with at most q corrections.

Every exact search prunes against the paths it already knows (found by itself, by a beam
search, or given); :class:`KnownPaths` answers ``U(q)`` for arrays of ``q`` at once, and
:func:`pareto_points` keeps the front of a set of ``(corrections, length, rows)`` points.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from ..front_order import front_of

Point = tuple[int, float, list[int]]
"""``(corrections, length, rows)``: a path and its two objectives."""


class KnownPaths:
    """The shortest known feasible length with at most ``q`` corrections, ``U(q)``."""

    def __init__(self) -> None:
        self.points: list[Point] = []
        self._k = np.empty(0, dtype=np.int64)
        self._L = np.empty(0)

    def add(self, k: int, length: float, rows: list[int]) -> None:
        """Know one more feasible path: ``k`` corrections, ``length`` metres."""
        self.points.append((k, length, rows))
        ks = np.array([p[0] for p in self.points])
        order = np.argsort(ks, kind="stable")
        self._k = ks[order]
        self._L = np.minimum.accumulate(np.array([p[1] for p in self.points])[order])

    def __call__(self, q: np.ndarray | int) -> np.ndarray:
        """``U(q)`` for each ``q`` (``inf`` where no known path has so few corrections)."""
        idx = np.searchsorted(self._k, q, side="right") - 1
        if not self._k.size:
            return np.full(np.shape(idx), np.inf)
        return np.where(idx >= 0, self._L[np.maximum(idx, 0)], np.inf)

    def corrections(self) -> np.ndarray:
        """The corrections of the known paths, each once, in increasing order."""
        return np.unique(self._k)

    def max_corrections(self) -> int | None:
        """The most corrections of a known path (``None``: none known)."""
        return int(self._k[-1]) if self._k.size else None

    def min_corrections(self) -> int | None:
        """The fewest corrections of a known path (``None``: none known)."""
        return int(self._k[0]) if self._k.size else None


def pareto_points(points: Sequence[Point]) -> list[Point]:
    """The front of ``points``: each strictly shorter, by more than the package's length
    tolerance, than every point with fewer corrections (:mod:`.front_order`)."""
    return front_of(points, lambda p: (p[0], p[1], None))
