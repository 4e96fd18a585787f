"""The index of an instance's zones for leg queries (:class:`ZoneSet`).

:class:`ZoneSet` keeps the zones with a :class:`scipy.spatial.cKDTree` over their horizontal
centres, so that a leg is only tested against the zones whose horizontal extent comes within
reach of it: thousands of zones cost little. Its reach is conservative (widened beyond every
rounding of the values it compares), so it never drops a zone a leg enters; each candidate pair
is then decided exactly (:mod:`.predicates`), and a turning leg's arc by :mod:`.arcs`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cached_property
from typing import TYPE_CHECKING

import numpy as np

from .arcs import arc_blocked, arc_point
from .predicates import segments_boxes, segments_cylinders, segments_spheres
from .shapes import SHAPES, Cylinder, Point, Sphere, Zone

if TYPE_CHECKING:
    from scipy.spatial import cKDTree

# Straight legs, many at once: P (m, 3), Q (m, 3), each tested against the zone of its pair,
# exactly (:mod:`.predicates`).

SEGMENT_TESTS = {
    "sphere": segments_spheres,
    "cylinder": segments_cylinders,
    "box": segments_boxes,
}


def zone_row(zone: Zone) -> tuple[float, ...]:
    """The numbers the array tests read, per shape."""
    if isinstance(zone, Sphere):
        return zone.x, zone.y, zone.z, zone.radius
    if isinstance(zone, Cylinder):
        return zone.x, zone.y, zone.radius, zone.bottom, zone.top
    return (*zone.lo, *zone.hi)


_CHUNK = 1 << 16
"""Pairs (leg, zone) tested at once: arrays that stay in cache, never one the size of all."""

_ALL_PAIRS = 8
"""Up to this many zones every leg is paired with every zone, without the tree."""


@dataclass(frozen=True, eq=False)
class ZoneSet:
    """The no-fly zones of an instance, indexed for leg queries.

    Zones are numbered from 0 in the order given; every query answers with the lowest number
    of a zone that blocks the leg (``-1``: none), so that every caller names the same zone.
    """

    zones: tuple[Zone, ...]

    def __len__(self) -> int:
        return len(self.zones)

    @cached_property
    def _extents(self) -> np.ndarray:
        """(k, 5): horizontal centre x, y, horizontal radius, lowest z, highest z."""
        if not self.zones:
            return np.empty((0, 5))
        return np.array([z.extent for z in self.zones], dtype=float)

    @cached_property
    def _tree(self) -> cKDTree:
        from scipy.spatial import cKDTree

        return cKDTree(self._extents[:, :2])

    @cached_property
    def _by_shape(self) -> dict[str, tuple[np.ndarray, np.ndarray]]:
        """Per shape: the zone numbers and their rows of numbers."""
        out = {}
        for shape in SHAPES:
            idx = [i for i, z in enumerate(self.zones) if z.shape == shape]
            rows = np.array([zone_row(self.zones[i]) for i in idx], dtype=float)
            out[shape] = (np.array(idx, dtype=np.int64), rows)
        return out

    def candidates(
        self, p: np.ndarray, q: np.ndarray, reach: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray]:
        """Pairs (leg, zone) that a flight of at most ``reach`` metres from ``p`` to ``q`` might
        enter: every other pair certainly does not.

        Each point X of such a flight has ``|P - X| + |X - Q| <= reach``, so lies within
        ``cap = max(sqrt(reach^2 - d^2) / 2, reach - d)`` of the segment PQ (``d = |PQ|``; the
        first term where X projects onto the segment, the second beyond an end): a pair is
        kept iff the zone's horizontal disc comes within ``cap`` of the segment's horizontal
        projection and its heights within ``cap`` of the segment's, both widened against
        rounding: every value compared below (a zone's extent, the parameter of the nearest
        point, its distance, the heights, the tree's distances) is within about ``20 u span``
        of its exact value (``u = 2**-53``, ``span`` the largest magnitude of every number
        involved), and ``cap`` is widened by ``1e-7 (1 + span)``, above that by eight orders
        of magnitude, so no pair the exact test would find blocked is dropped.
        Straight legs (``reach = d``) have ``cap`` about 0. The pairs to test are
        found with the k-d tree, queried from points along each leg's projection: pieces
        short enough that each piece's ball holds about one zone centre (one piece per leg
        when the zones are sparse), found tree against tree
        (:meth:`scipy.spatial.cKDTree.sparse_distance_matrix`).
        """
        p, q = np.atleast_2d(np.asarray(p, dtype=float)), np.atleast_2d(np.asarray(q, dtype=float))
        n = p.shape[0]
        reach = np.broadcast_to(np.asarray(reach, dtype=float), (n,))
        none = np.empty(0, dtype=np.int64)
        if not self.zones or n == 0:
            return none, none
        ext = self._extents
        d = q - p
        chord = np.sqrt((d[:, 0] * d[:, 0] + d[:, 1] * d[:, 1]) + d[:, 2] * d[:, 2])
        wide = np.maximum(reach * (1.0 + 1e-9) + 1e-9, chord)
        cap = np.maximum(0.5 * np.sqrt(wide * wide - chord * chord), wide - chord)
        finite = np.abs(np.where(np.isfinite(ext), ext, 0.0))
        span = float(finite.max()) + np.abs(p).max() + np.abs(q).max() + float(wide.max())
        cap = cap + 1e-7 * (1.0 + span)  # far above the rounding of the distances below
        legs, zones = self._near(p, d, cap)
        out_l, out_z = [none], [none]
        for a in range(0, legs.size, _CHUNK):
            lg, zn = legs[a : a + _CHUNK], zones[a : a + _CHUNK]
            dx, dy = d[lg, 0], d[lg, 1]
            wx, wy = ext[zn, 0] - p[lg, 0], ext[zn, 1] - p[lg, 1]
            ll = dx * dx + dy * dy
            with np.errstate(divide="ignore", invalid="ignore"):
                t = np.where(ll > 0.0, (wx * dx + wy * dy) / ll, 0.0)
            t = np.clip(t, 0.0, 1.0)
            c = cap[lg]
            keep = np.hypot(wx - t * dx, wy - t * dy) <= c + ext[zn, 2]
            keep &= np.minimum(p[lg, 2], q[lg, 2]) - c <= ext[zn, 4]
            keep &= np.maximum(p[lg, 2], q[lg, 2]) + c >= ext[zn, 3]
            out_l.append(lg[keep])
            out_z.append(zn[keep])
        return np.concatenate(out_l), np.concatenate(out_z)

    def _near(self, p: np.ndarray, d: np.ndarray, cap: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Pairs (leg, zone), sorted, among which are all those whose zone's horizontal disc
        comes within ``cap`` of the leg's horizontal projection ``p + t d``."""
        ext = self._extents
        n, k = p.shape[0], len(self.zones)
        if k <= _ALL_PAIRS or (n == 1 and k <= 8 * _ALL_PAIRS):
            return np.repeat(np.arange(n), k), np.tile(np.arange(k), n)
        from scipy.spatial import cKDTree

        rho = float(ext[:, 2].max())
        lh = np.hypot(d[:, 0], d[:, 1])
        lo, hi = ext[:, :2].min(axis=0) - rho, ext[:, :2].max(axis=0) + rho
        density = k / max(float(np.prod(hi - lo)), 1.0)
        # a piece's ball holds about one zone centre: pi (l/2 + reach)^2 density = 1
        fill = 2.0 / math.sqrt(math.pi * density)
        step = max(fill, 2.0 * (rho + float(cap.max())), float(lh.max()) / 256.0, 1e-3)
        pieces = np.maximum(np.ceil(lh / step).astype(np.int64), 1)
        leg_of = np.repeat(np.arange(n), pieces)
        first = np.cumsum(pieces) - pieces
        f = (np.arange(leg_of.size) - first[leg_of] + 0.5) / pieces[leg_of]
        mids = p[leg_of, :2] + f[:, None] * d[leg_of, :2]
        ball = 0.5 * float((lh / pieces).max()) + float(cap.max()) + rho
        found = cKDTree(mids).sparse_distance_matrix(
            self._tree, ball * (1.0 + 1e-9) + 1e-6, output_type="ndarray"
        )
        key = np.sort(leg_of[found["i"]] * k + found["j"].astype(np.int64))
        if pieces.max() > 1:  # a zone near two pieces of a leg: once (np.unique is slower)
            fresh = np.ones(key.size, dtype=bool)
            fresh[1:] = key[1:] != key[:-1]
            key = key[fresh]
        return key // k, key % k

    def first_blocking(self, p: np.ndarray, q: np.ndarray) -> np.ndarray:
        """For straight legs from rows of ``p`` to rows of ``q``: the lowest number of a zone
        each enters, ``-1`` where none."""
        p, q = np.atleast_2d(np.asarray(p, dtype=float)), np.atleast_2d(np.asarray(q, dtype=float))
        out = np.full(p.shape[0], -1, dtype=np.int64)
        if not self.zones:
            return out
        d = q - p
        length = np.sqrt((d[:, 0] * d[:, 0] + d[:, 1] * d[:, 1]) + d[:, 2] * d[:, 2])
        legs, zones = self.candidates(p, q, length)
        if legs.size == 0:
            return out
        first = np.full(p.shape[0], len(self.zones), dtype=np.int64)
        shape_of = self._shape_of
        for a in range(0, legs.size, _CHUNK):
            lg, zn = legs[a : a + _CHUNK], zones[a : a + _CHUNK]
            for s, shape in enumerate(SHAPES):
                pick = shape_of[zn] == s
                if not pick.any():
                    continue
                numbers, rows = self._by_shape[shape]
                slot = np.searchsorted(numbers, zn[pick])
                hit = SEGMENT_TESTS[shape](p[lg[pick]], q[lg[pick]], rows[slot])
                np.minimum.at(first, lg[pick][hit], zn[pick][hit])
        out[first < len(self.zones)] = first[first < len(self.zones)]
        return out

    @cached_property
    def _shape_of(self) -> np.ndarray:
        """The shape number (in :data:`SHAPES`) of every zone."""
        return np.array([SHAPES.index(z.shape) for z in self.zones], dtype=np.int64)

    def blocked(self, p: np.ndarray, q: np.ndarray) -> np.ndarray:
        """Whether each straight leg from a row of ``p`` to a row of ``q`` enters a zone."""
        return self.first_blocking(p, q) >= 0

    def first_blocking_flown(
        self,
        p: Point,
        u: Point | None,
        q: Point,
        radius: float,
        model: str,
    ) -> int:
        """The lowest number of a zone the leg flown from ``p`` with heading ``u`` to ``q``
        enters under a turning model (``"geometric"``: arc then straight; ``"paper"``: the
        chord), ``-1`` if none."""
        from ..flown_leg import turn_leg

        pv, qv = np.asarray(p, dtype=float), np.asarray(q, dtype=float)
        if model != "geometric" or u is None:
            return int(self.first_blocking(pv, qv)[0])
        heading = (float(u[0]), float(u[1]), float(u[2]))
        leg = turn_leg((pv[0], pv[1], pv[2]), heading, (qv[0], qv[1], qv[2]), radius)
        reach = max(leg.length, leg.chord)
        _, near = self.candidates(pv, qv, np.array([reach]))
        if near.size == 0:
            return -1
        if leg.centre is None or leg.arc == 0.0:
            tangent = pv
            e2 = None
        else:
            e2 = (np.asarray(leg.centre) - pv) / radius
            uv = np.asarray(u, dtype=float)
            tangent = arc_point(pv, radius * uv, radius * e2, leg.angle)
        for k in sorted(int(z) for z in near):
            zone = self.zones[k]
            if e2 is not None and arc_blocked(zone, pv, u, e2, radius, leg.angle):
                return k
            shape = zone.shape
            rows = np.array([zone_row(zone)], dtype=float)
            if SEGMENT_TESTS[shape](tangent[None, :], qv[None, :], rows)[0]:
                return k
        return -1

    def containing(self, point: Point) -> int:
        """The lowest number of a zone whose interior holds ``point``, ``-1`` if none."""
        for k, zone in enumerate(self.zones):
            if zone.contains(point):
                return k
        return -1
