"""Candidate arcs: every ordered pair of points whose straight leg could ever be flown.

On arrival at a point both errors are at least ``delta`` times the last leg, so a leg into a
point ``j`` is kept iff ``delta * d`` passes ``j``'s limits, decided by the error rule exactly
as the checker decides them (:meth:`~uavplan.model.error_rule.ErrorRule.leg_allowed`). All
such ordered pairs ``(i, j)`` with ``i != j``, ``j`` not the start and ``i`` not the end are
candidate arcs. Above :data:`SMALL` points they are found with a k-d tree (no dense n x n
matrix is formed), whose search radius, :meth:`Parameters.max_leg` widened by a relative
1e-9, only finds candidates; up to it every pair is measured. Either way the rule decides.
They are stored in compressed sparse row form, sorted by tail then head.

No-fly zones (:mod:`uavplan.model.zones`) remove every arc whose straight leg enters one, so
that Problems 1 and 3 and every method that reads the arcs honour them; ``through_zones=True``
keeps those arcs (:attr:`~uavplan.model.instance.Instance.open_arcs`), for Problem 2, whose
flown legs curve away from their chords and are tested against the zones leg by leg.

Leg lengths are computed by :func:`leg_lengths` with one fixed operation order, so every part of
the package that measures a leg gets the same floating-point number.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property
from typing import TYPE_CHECKING

import numpy as np

from .kinds import Kind

if TYPE_CHECKING:
    import scipy.sparse as sp

    from .instance import Instance


def leg_lengths(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Return the Euclidean lengths (m) of the legs from rows of ``a`` to rows of ``b``."""
    d = np.asarray(b, dtype=float) - np.asarray(a, dtype=float)
    d0, d1, d2 = d[..., 0], d[..., 1], d[..., 2]
    return np.sqrt(d0 * d0 + d1 * d1 + d2 * d2)


SMALL = 1024
"""Instances with at most this many points find their arcs and bounds with numpy alone: every
ordered pair is measured (a million at most) and the shortest lengths and fewest corrections
are relaxed to their fixed point (:func:`_relaxed`). scipy's k-d tree and graph searches give
the same arrays, but importing them took longer (about 0.3 s) than the whole solve of data set
1 (0.03 s)."""


def _all_pairs(n: int) -> tuple[np.ndarray, np.ndarray]:
    """Every ordered pair ``(i, j)``, ``i != j``, sorted by ``i`` then ``j``."""
    tails, heads = np.divmod(np.arange(n * n, dtype=np.int64), n)
    other = tails != heads
    return tails[other], heads[other]


def _near_pairs(instance: Instance, cap: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The ordered pairs that the k-d tree finds within the longest leg a head admits (a
    superset of the arcs: the error rule decides), sorted by tail then head."""
    from scipy.spatial import cKDTree  # on first use: checking a path needs no arcs

    params, coords, n, end = instance.params, instance.coords, instance.n, instance.end
    tree = cKDTree(coords)
    # The tree's own distances are only used to find pairs; lengths are recomputed after.
    slack = 1.0 + 1e-9
    radius = float(cap.max()) * slack
    corr_cap = max(params.max_leg(Kind.VERTICAL), params.max_leg(Kind.HORIZONTAL))
    pairs = tree.query_pairs(min(corr_cap, radius) * slack, output_type="ndarray")
    tails = np.concatenate([pairs[:, 0], pairs[:, 1]])
    heads = np.concatenate([pairs[:, 1], pairs[:, 0]])
    if params.max_leg(Kind.END) > corr_cap:
        near_end = np.asarray(tree.query_ball_point(coords[end], radius), dtype=np.int64)
        near_end = near_end[near_end != end]
        tails = np.concatenate([tails, near_end])
        heads = np.concatenate([heads, np.full(near_end.size, end, dtype=np.int64)])
    pair = np.sort(tails.astype(np.int64) * n + heads.astype(np.int64))
    first = np.ones(pair.size, dtype=bool)  # np.unique, which is slower here
    first[1:] = pair[1:] != pair[:-1]
    pair = pair[first]
    return pair // n, pair % n


def _relaxed(ptr: np.ndarray, other: np.ndarray, weights: np.ndarray, source: int) -> np.ndarray:
    """Shortest sums of ``weights`` from ``source`` to every row (``inf``: none), where the
    arcs of row ``i`` are ``other[ptr[i]:ptr[i + 1]]`` with ``weights[ptr[i]:ptr[i + 1]]``,
    all ``>= 0``: each row's value is relaxed, ``d[i] = min(d[i], w + d[other])``, until
    nothing changes.

    This is the same array as scipy's Dijkstra: both are, for every row, the least over all
    paths of the sum added up from ``source`` outwards (each value is the settled value of its
    neighbour plus the weight, and rounding is monotone, so the least path is found either
    way, to the last bit).
    """
    rows = np.flatnonzero(ptr[1:] > ptr[:-1])
    dist = np.full(ptr.size - 1, np.inf)
    dist[source] = 0.0
    if not rows.size:
        return dist
    while True:
        best = np.minimum.reduceat(weights + dist[other], ptr[rows])
        lower = best < dist[rows]
        if not lower.any():
            return dist
        dist[rows[lower]] = best[lower]


@dataclass(frozen=True, eq=False)
class CandidateArcs:
    """Sparse candidate arcs of an instance in CSR form.

    Attributes
    ----------
    indptr, heads, lengths
        Arcs leaving row ``i`` are ``heads[indptr[i]:indptr[i + 1]]`` with leg lengths (m)
        ``lengths[indptr[i]:indptr[i + 1]]``.
    tails
        Tail row of every arc (the expanded ``indptr``), aligned with ``heads``.
    start, end
        Rows of A and B.
    """

    indptr: np.ndarray
    heads: np.ndarray
    lengths: np.ndarray
    tails: np.ndarray
    start: int
    end: int

    @classmethod
    def build(cls, instance: Instance, through_zones: bool = False) -> CandidateArcs:
        """Find the candidate arcs of ``instance``: the pairs the error rule admits among all
        pairs (up to :data:`SMALL` points) or among those :class:`scipy.spatial.cKDTree` finds
        near each other; arcs whose straight leg enters a no-fly zone are left out unless
        ``through_zones``."""
        params, coords, kinds = instance.params, instance.coords, instance.kinds
        n = instance.n
        cap = np.empty(n)
        for kind in (Kind.VERTICAL, Kind.HORIZONTAL, Kind.END):
            cap[kinds == kind] = params.max_leg(kind)
        cap[kinds == Kind.START] = -1.0  # nothing flies into A
        if n <= SMALL:
            tails, heads = _all_pairs(n)
        else:
            tails, heads = _near_pairs(instance, cap)
        keep = (heads != instance.start) & (tails != instance.end)
        tails, heads = tails[keep], heads[keep]
        lengths = leg_lengths(coords[tails], coords[heads])
        keep = instance.rule.leg_allowed(heads, lengths)
        tails, heads, lengths = tails[keep], heads[keep], lengths[keep]
        if instance.zones and not through_zones:
            keep = ~instance.zone_set.blocked(coords[tails], coords[heads])
            tails, heads, lengths = tails[keep], heads[keep], lengths[keep]
        indptr = np.zeros(n + 1, dtype=np.int64)
        np.add.at(indptr, tails + 1, 1)
        np.cumsum(indptr, out=indptr)
        heads, tails = heads.astype(np.int64), tails.astype(np.int64)
        for a in (indptr, heads, lengths, tails):
            a.setflags(write=False)
        return cls(indptr, heads, lengths, tails, start=instance.start, end=instance.end)

    @property
    def small(self) -> bool:
        """Whether the instance has at most :data:`SMALL` points (its shortest lengths and
        fewest corrections are then found without scipy, :func:`_relaxed`)."""
        return self.indptr.size - 1 <= SMALL

    @property
    def count(self) -> int:
        """Number of candidate arcs."""
        return int(self.heads.size)

    def out(self, i: int) -> slice:
        """Slice of the arcs leaving row ``i``."""
        return slice(int(self.indptr[i]), int(self.indptr[i + 1]))

    @cached_property
    def into(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The arcs grouped by head, each group in CSR order: ``(ptr, tails, lengths)``, the
        arcs into row ``j`` being ``tails[ptr[j]:ptr[j + 1]]`` with leg lengths
        ``lengths[ptr[j]:ptr[j + 1]]`` (what the backward searches read)."""
        order = np.argsort(self.heads, kind="stable")
        ptr = np.searchsorted(self.heads[order], np.arange(self.indptr.size))
        tails, lengths = self.tails[order], self.lengths[order]
        for a in (ptr, tails, lengths):
            a.setflags(write=False)
        return ptr, tails, lengths

    @cached_property
    def matrix(self) -> sp.csr_matrix:
        """The arcs as a sparse matrix of leg lengths (explicit entries only)."""
        import scipy.sparse as sp

        n = self.indptr.size - 1
        return sp.csr_matrix((self.lengths, self.heads, self.indptr), shape=(n, n))

    @cached_property
    def distance_to_end(self) -> np.ndarray:
        """Shortest length (m) from each row to B over candidate arcs; ``inf`` if none.

        Errors are ignored, so this is a lower bound on the length still to fly from any row,
        never smaller than the straight distance to B.
        """
        if self.small:
            dist = _relaxed(self.indptr, self.heads, self.lengths, self.end)
        else:
            from scipy.sparse.csgraph import dijkstra

            dist = dijkstra(self.matrix.T.tocsr(), directed=True, indices=self.end)
        dist.setflags(write=False)
        return dist

    @cached_property
    def distance_from_start(self) -> np.ndarray:
        """Shortest length (m) from A to each row over candidate arcs; ``inf`` if none.

        Errors are ignored, so this is a lower bound on the length flown before any row.
        """
        if self.small:
            ptr, tails, lengths = self.into
            dist = _relaxed(ptr, tails, lengths, self.start)
        else:
            from scipy.sparse.csgraph import dijkstra

            dist = dijkstra(self.matrix, directed=True, indices=self.start)
        dist.setflags(write=False)
        return dist

    @cached_property
    def corrections_from_start(self) -> np.ndarray:
        """Fewest corrections made up to and including each row on any arc path from A.

        A path from A to a correction point over ``m`` arcs makes ``m`` corrections, the last at
        that point (a breadth-first search from A, errors ignored); A has 0. For B this counts
        B as well, so it is one more than the fewest corrections of a path.
        """
        if self.small:
            ptr, tails, _ = self.into
            hops = _relaxed(ptr, tails, np.ones(tails.size), self.start)
        else:
            from scipy.sparse.csgraph import shortest_path

            hops = shortest_path(self.matrix, directed=True, unweighted=True, indices=self.start)
        hops.setflags(write=False)
        return hops

    @cached_property
    def corrections_to_end(self) -> np.ndarray:
        """Fewest correction points between each row and B on any arc path; ``inf`` if none.

        A path from row ``i`` to B over ``m`` arcs passes ``m - 1`` points strictly between, and
        each of them is a correction, so this (a breadth-first search from B, errors ignored) is
        a lower bound on the corrections still to make after ``i``. B itself has 0.
        """
        if self.small:
            hops = _relaxed(self.indptr, self.heads, np.ones(self.heads.size), self.end)
        else:
            from scipy.sparse.csgraph import shortest_path

            hops = shortest_path(
                self.matrix.T.tocsr(), directed=True, unweighted=True, indices=self.end
            )
        needed = np.maximum(hops - 1.0, 0.0)
        needed.setflags(write=False)
        return needed


def reachability_issue(instance: Instance, cores: bool = False) -> str | None:
    """Return why no path from A to B can exist under the leg-length limits, or ``None``.

    ``cores`` says that ``instance`` is a Problem 2 relaxation whose zones are the cores of
    the real ones (:func:`~uavplan.solvers.turning.zones.relaxation_of`), so that the reason
    names them as such.

    Only candidate arcs can ever be flown (a leg whose ``delta * d`` alone breaks its head's
    limits is dropped by the error rule); if no chain of them joins A to B, every path is
    infeasible whatever the corrections, and this says so, quoting
    :meth:`Parameters.max_leg` per kind as the longest leg. A ``None`` answer does not promise
    a feasible path: the accumulated errors may still rule every chain out, which only the
    solvers can tell.
    """
    arcs = instance.arcs
    if np.isfinite(arcs.distance_to_end[instance.start]):
        return None
    p = instance.params
    zones = ", none entering a no-fly zone," if instance.zones else ""
    if instance.zones and cores:
        zones = (
            ", none entering the core of a no-fly zone (the zone shrunk by twice the turning "
            "radius, which every flight of such a leg enters),"
        )
    return (
        "A -> B is impossible under these thresholds: legs into vertical points are at most "
        f"{p.max_leg(Kind.VERTICAL):g} m, into horizontal points at most "
        f"{p.max_leg(Kind.HORIZONTAL):g} m and into B at most {p.max_leg(Kind.END):g} m, "
        f"and no chain of such legs{zones} joins A to B"
    )
