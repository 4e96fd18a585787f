r"""No-fly zones: spheres, vertical cylinders and axis-aligned boxes a flown leg may not enter.

The rule
    A zone is an *open* set: a sphere :math:`|X - c| < r`, a vertical cylinder
    :math:`(x - c_x)^2 + (y - c_y)^2 < r^2` with ``bottom < z < top`` (either end may be
    infinite), or a box ``xmin < x < xmax``, ``ymin < y < ymax``, ``zmin < z < zmax``. A leg is
    *blocked* when some point of what is flown lies inside a zone; a leg that only touches a
    zone's surface (a tangent, a leg along a face, an end point on the surface) is allowed.
    In Problems 1 and 3 what is flown is the straight leg; in Problem 2 under the geometric
    turning model it is the turning arc and then the straight part
    (:mod:`uavplan.model.flown_leg`); under the paper's turning model, which has no geometry
    of its own, it is the chord.

Arithmetic
    This module's arithmetic is the definition of a blocked leg, as
    :mod:`uavplan.model.flown_leg`'s is of a flown length: the checker and every solver call
    these functions, so they decide every leg alike, to the bit. A straight leg
    :math:`P + t(Q - P)`, :math:`t \in [0, 1]`, is decided exactly on the input doubles by
    :mod:`uavplan.model.zone_predicates` (a float filter with a proved error bound, and
    rational arithmetic in the band it leaves open), and so is a point's being inside
    (:meth:`Sphere.contains` and its siblings). A turning arc :math:`X(s) = P + R\sin s\,u +
    R(1 - \cos s)\,e_2`, :math:`s \in [0, \varphi]`, is cut at every angle where one of the
    zone's conditions can change (the roots of a sinusoid for a sphere or a plane, of a
    degree-2 trigonometric polynomial for a cylinder's side, found as polynomial roots on the
    unit circle); it is blocked iff the midpoint of some piece lies inside the zone. The arc's
    verdict is a floating-point one (trigonometry cannot be decided rationally); the straight
    part after it is the exact segment test from the arc's own end point.
    Every number of a zone lies within the accepted coordinates
    (:data:`~uavplan.model.accepted_input.MAX_COORDINATE`), where the filter's bound holds and
    no square overflows.

The index
    :class:`ZoneSet` keeps the zones of an instance with a :class:`scipy.spatial.cKDTree` over
    their horizontal centres, so that a leg is only tested against the zones whose horizontal
    extent comes within reach of it: thousands of zones cost little.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence
from dataclasses import MISSING, dataclass, field, fields
from functools import cached_property
from typing import TYPE_CHECKING

import numpy as np

from .accepted_input import MAX_COORDINATE, name_issue
from .quoting import quote
from .zone_predicates import in_ball, segments_boxes, segments_cylinders, segments_spheres

if TYPE_CHECKING:
    from scipy.spatial import cKDTree

__all__ = [
    "SHAPES",
    "Box",
    "Cylinder",
    "Sphere",
    "Zone",
    "ZoneSet",
    "zone_from_dict",
]

Point = Sequence[float] | np.ndarray
"""A point or a vector: three numbers."""

SHAPES = ("sphere", "cylinder", "box")
"""The zone shapes, as the own format names them."""


def _finite(name: str, value: object) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating)):
        raise ValueError(f"field '{name}': expected a number, got {quote(value)}")
    x = float(value)
    if not math.isfinite(x):
        raise ValueError(f"field '{name}': must be finite, got {x!r}")
    return _in_range(name, x)


def _in_range(name: str, x: float) -> float:
    """``x`` if within the accepted coordinates: the range every predicate decides exactly
    and no square of which overflows (:mod:`uavplan.model.zone_predicates`)."""
    if abs(x) > MAX_COORDINATE:
        raise ValueError(
            f"field '{name}': outside the accepted coordinates, -{MAX_COORDINATE:g} to "
            f"{MAX_COORDINATE:g} m, got {x!r}"
        )
    return x


def _positive(name: str, value: object) -> float:
    x = _finite(name, value)
    if not x > 0.0:
        raise ValueError(f"field '{name}': must be positive, got {x!r}")
    return x


def _end(name: str, value: object, infinite: float) -> float:
    """A cylinder's bottom or top: finite, or the infinity on its own side."""
    if isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating)):
        raise ValueError(f"field '{name}': expected a number, got {quote(value)}")
    x = float(value)
    if math.isnan(x) or (math.isinf(x) and x != infinite):
        raise ValueError(f"field '{name}': must be finite or {infinite!r}, got {x!r}")
    return x if math.isinf(x) else _in_range(name, x)


def _name(value: object) -> str:
    """A zone's name, under the one rule for names (:func:`~.accepted_input.name_issue`)."""
    issue = name_issue(value)
    if issue is not None:
        raise ValueError(f"field 'name': {issue}")
    return str(value)


@dataclass(frozen=True)
class Sphere:
    """A ball of the given centre and radius (m); its interior is a no-fly zone."""

    x: float
    y: float
    z: float
    radius: float
    name: str = ""
    shape: str = field(default="sphere", init=False, repr=False)

    def __post_init__(self) -> None:
        for key in ("x", "y", "z"):
            object.__setattr__(self, key, _finite(key, getattr(self, key)))
        object.__setattr__(self, "radius", _positive("radius", self.radius))
        object.__setattr__(self, "name", _name(self.name))

    def contains(self, p: Point) -> bool:
        """Whether point ``p`` lies inside (not on the surface), exactly."""
        x, y, z = float(p[0]), float(p[1]), float(p[2])
        centre = (self.x, self.y, self.z)
        return in_ball(x - self.x, y - self.y, z - self.z, self.radius, (x, y, z), centre)

    @property
    def extent(self) -> tuple[float, float, float, float, float]:
        """Horizontal centre, horizontal radius, lowest and highest z of the zone."""
        return self.x, self.y, self.radius, self.z - self.radius, self.z + self.radius

    def describe(self) -> str:
        """A short description for messages."""
        return f"sphere at ({self.x:g}, {self.y:g}, {self.z:g}) of radius {self.radius:g} m"


@dataclass(frozen=True)
class Cylinder:
    """A vertical cylinder: axis at ``(x, y)``, radius, from ``bottom`` to ``top`` (m).

    ``bottom`` may be ``-inf`` and ``top`` ``inf`` (the default: a column of unbounded height).
    """

    x: float
    y: float
    radius: float
    bottom: float = -math.inf
    top: float = math.inf
    name: str = ""
    shape: str = field(default="cylinder", init=False, repr=False)

    def __post_init__(self) -> None:
        for key in ("x", "y"):
            object.__setattr__(self, key, _finite(key, getattr(self, key)))
        object.__setattr__(self, "radius", _positive("radius", self.radius))
        object.__setattr__(self, "bottom", _end("bottom", self.bottom, -math.inf))
        object.__setattr__(self, "top", _end("top", self.top, math.inf))
        if not self.bottom < self.top:
            raise ValueError(
                f"field 'top': must be above the bottom {self.bottom!r}, got {self.top!r}"
            )
        object.__setattr__(self, "name", _name(self.name))

    def contains(self, p: Point) -> bool:
        """Whether point ``p`` lies inside (not on the surface), exactly."""
        x, y, z = float(p[0]), float(p[1]), float(p[2])
        if not self.bottom < z < self.top:
            return False
        return in_ball(x - self.x, y - self.y, 0.0, self.radius, (x, y), (self.x, self.y))

    @property
    def extent(self) -> tuple[float, float, float, float, float]:
        """Horizontal centre, horizontal radius, lowest and highest z of the zone."""
        return self.x, self.y, self.radius, self.bottom, self.top

    def describe(self) -> str:
        """A short description for messages."""
        height = ""
        if math.isfinite(self.bottom) or math.isfinite(self.top):
            height = f", z from {self.bottom:g} to {self.top:g} m"
        return f"cylinder at ({self.x:g}, {self.y:g}) of radius {self.radius:g} m{height}"


@dataclass(frozen=True)
class Box:
    """An axis-aligned box from ``(xmin, ymin, zmin)`` to ``(xmax, ymax, zmax)`` (m)."""

    xmin: float
    ymin: float
    zmin: float
    xmax: float
    ymax: float
    zmax: float
    name: str = ""
    shape: str = field(default="box", init=False, repr=False)

    def __post_init__(self) -> None:
        for key in ("xmin", "ymin", "zmin", "xmax", "ymax", "zmax"):
            object.__setattr__(self, key, _finite(key, getattr(self, key)))
        for axis in "xyz":
            lo, hi = getattr(self, f"{axis}min"), getattr(self, f"{axis}max")
            if not lo < hi:
                raise ValueError(
                    f"field '{axis}max': must be above {axis}min {lo!r}, got {hi!r} "
                    "(an inverted or empty box)"
                )
        object.__setattr__(self, "name", _name(self.name))

    @property
    def lo(self) -> tuple[float, float, float]:
        return self.xmin, self.ymin, self.zmin

    @property
    def hi(self) -> tuple[float, float, float]:
        return self.xmax, self.ymax, self.zmax

    def contains(self, p: Point) -> bool:
        """Whether point ``p`` lies inside (not on the surface)."""
        return all(lo < float(c) < hi for lo, c, hi in zip(self.lo, p, self.hi))

    @property
    def extent(self) -> tuple[float, float, float, float, float]:
        """Horizontal centre, horizontal radius, lowest and highest z of the zone."""
        cx, cy = 0.5 * (self.xmin + self.xmax), 0.5 * (self.ymin + self.ymax)
        rho = 0.5 * math.hypot(self.xmax - self.xmin, self.ymax - self.ymin)
        return cx, cy, rho, self.zmin, self.zmax

    def describe(self) -> str:
        """A short description for messages."""
        return (
            f"box from ({self.xmin:g}, {self.ymin:g}, {self.zmin:g}) "
            f"to ({self.xmax:g}, {self.ymax:g}, {self.zmax:g})"
        )


Zone = Sphere | Cylinder | Box
"""Any no-fly zone."""

_CLASSES: dict[str, type] = {"sphere": Sphere, "cylinder": Cylinder, "box": Box}


def zone_from_dict(record: dict[str, object]) -> Zone:
    """The zone a mapping describes: ``shape`` and the shape's fields (its own format line).

    Raises
    ------
    ValueError
        For an unknown shape, a missing or unknown field or a bad value; the message names
        the field.
    """
    if not isinstance(record, dict):
        raise ValueError(f"field 'zone': expected a table of fields, got {quote(record)}")
    shape = record.get("shape")
    if shape not in _CLASSES:
        raise ValueError(f"field 'shape': expected one of {', '.join(SHAPES)}, got {quote(shape)}")
    cls = _CLASSES[str(shape)]
    names = [f.name for f in fields(cls) if f.init]
    unknown = [k for k in record if k != "shape" and k not in names]
    if unknown:
        raise ValueError(f"field '{unknown[0]}': unknown for a {shape}")
    required = [f.name for f in fields(cls) if f.init and f.default is MISSING]
    missing = [k for k in required if k not in record]
    if missing:
        raise ValueError(f"field '{missing[0]}': missing for a {shape}")
    return cls(**{k: v for k, v in record.items() if k != "shape"})  # type: ignore[no-any-return]


def zone_to_dict(zone: Zone) -> dict[str, object]:
    """The mapping :func:`zone_from_dict` reads back as ``zone`` (defaults left out)."""
    out: dict[str, object] = {"shape": zone.shape}
    for f in fields(zone):
        if not f.init:
            continue
        value = getattr(zone, f.name)
        if f.default is not MISSING and value == f.default:
            continue
        out[f.name] = value
    return out


# ---------------------------------------------------------------------------------------------
# Straight legs, many at once: P (m, 3), Q (m, 3), each tested against the zone of its pair,
# exactly (:mod:`uavplan.model.zone_predicates`).

_SEGMENT_TESTS = {
    "sphere": segments_spheres,
    "cylinder": segments_cylinders,
    "box": segments_boxes,
}


def _row(zone: Zone) -> tuple[float, ...]:
    """The numbers the array tests read, per shape."""
    if isinstance(zone, Sphere):
        return zone.x, zone.y, zone.z, zone.radius
    if isinstance(zone, Cylinder):
        return zone.x, zone.y, zone.radius, zone.bottom, zone.top
    return (*zone.lo, *zone.hi)


# ---------------------------------------------------------------------------------------------
# Turning arcs, one at a time.

_TWO_PI = 2.0 * math.pi
_ON_CIRCLE = 1e-6
"""How far from the unit circle a polynomial root may be and still give a cut angle; an extra
cut only splits a piece in two, so a generous tolerance costs nothing."""


def _sinusoid_roots(alpha: float, beta: float, gamma: float) -> list[float]:
    """The angles s in [0, 2 pi) where ``alpha sin s + beta cos s == gamma``."""
    amp = math.hypot(alpha, beta)
    if amp == 0.0 or abs(gamma) > amp:
        return []
    psi = math.atan2(alpha, beta)
    spread = math.acos(max(-1.0, min(1.0, gamma / amp)))
    return [(psi + spread) % _TWO_PI, (psi - spread) % _TWO_PI]


def _trig2_roots(k: float, a1: float, b1: float, a2: float, b2: float) -> list[float]:
    """The angles where ``k + a1 sin s + b1 cos s + a2 sin 2s + b2 cos 2s == 0``."""
    coeffs = np.array(
        [(b2 - 1j * a2) / 2, (b1 - 1j * a1) / 2, k, (b1 + 1j * a1) / 2, (b2 + 1j * a2) / 2]
    )
    nonzero = np.flatnonzero(np.abs(coeffs) > 0.0)
    if nonzero.size < 2:
        return []
    roots = np.roots(coeffs[nonzero[0] : nonzero[-1] + 1])
    return [float(np.angle(z)) % _TWO_PI for z in roots if abs(abs(z) - 1.0) < _ON_CIRCLE]


def _arc_cuts(zone: Zone, centre: np.ndarray, ru: np.ndarray, re2: np.ndarray) -> list[float]:
    """The angles where the arc ``centre + sin s * ru - cos s * re2`` may cross the zone's
    surface (``ru`` = R u, ``re2`` = R e2)."""
    cuts: list[float] = []
    if isinstance(zone, Sphere):
        dv = centre - np.array([zone.x, zone.y, zone.z])
        r2 = float(ru @ ru)
        cuts += _sinusoid_roots(
            2.0 * float(dv @ ru), -2.0 * float(dv @ re2), zone.radius**2 - float(dv @ dv) - r2
        )
        return cuts
    if isinstance(zone, Cylinder):
        dh = centre[:2] - np.array([zone.x, zone.y])
        uh, eh = ru[:2], re2[:2]
        k = float(dh @ dh) + 0.5 * (float(uh @ uh) + float(eh @ eh)) - zone.radius**2
        cuts += _trig2_roots(
            k,
            2.0 * float(dh @ uh),
            -2.0 * float(dh @ eh),
            -float(uh @ eh),
            0.5 * (float(eh @ eh) - float(uh @ uh)),
        )
        for level in (zone.bottom, zone.top):
            if math.isfinite(level):
                cuts += _sinusoid_roots(float(ru[2]), -float(re2[2]), level - float(centre[2]))
        return cuts
    for axis in range(3):
        for level in (zone.lo[axis], zone.hi[axis]):
            cuts += _sinusoid_roots(float(ru[axis]), -float(re2[axis]), level - float(centre[axis]))
    return cuts


def arc_blocked(
    zone: Zone,
    p: Point,
    u: Point,
    e2: Point,
    radius: float,
    angle: float,
) -> bool:
    """Whether the turning arc from ``p`` (heading ``u``, toward unit ``e2``, radius ``radius``,
    turn ``angle``) enters ``zone``: cut at every angle where it may cross the surface, and
    blocked iff the midpoint of some piece is inside."""
    if not angle > 0.0:
        return False
    pv, uv, ev = (np.asarray(x, dtype=float) for x in (p, u, e2))
    ru, re2 = radius * uv, radius * ev
    centre = pv + re2
    cuts = sorted({0.0, angle, *(s for s in _arc_cuts(zone, centre, ru, re2) if 0.0 < s < angle)})
    for s0, s1 in zip(cuts, cuts[1:]):
        if zone.contains(_arc_point(pv, ru, re2, 0.5 * (s0 + s1))):
            return True
    return False


def _arc_point(p: np.ndarray, ru: np.ndarray, re2: np.ndarray, s: float) -> np.ndarray:
    """The point at angle ``s`` of the arc from ``p`` (``ru`` = R u, ``re2`` = R e2): the one
    formula for the pieces' midpoints and for the tangent point the straight part starts at."""
    return p + math.sin(s) * ru + (1.0 - math.cos(s)) * re2


# ---------------------------------------------------------------------------------------------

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
            rows = np.array([_row(self.zones[i]) for i in idx], dtype=float)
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
                hit = _SEGMENT_TESTS[shape](p[lg[pick]], q[lg[pick]], rows[slot])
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
        from .flown_leg import turn_leg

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
            tangent = _arc_point(pv, radius * uv, radius * e2, leg.angle)
        for k in sorted(int(z) for z in near):
            zone = self.zones[k]
            if e2 is not None and arc_blocked(zone, pv, u, e2, radius, leg.angle):
                return k
            shape = zone.shape
            rows = np.array([_row(zone)], dtype=float)
            if _SEGMENT_TESTS[shape](tangent[None, :], qv[None, :], rows)[0]:
                return k
        return -1

    def containing(self, point: Point) -> int:
        """The lowest number of a zone whose interior holds ``point``, ``-1`` if none."""
        for k, zone in enumerate(self.zones):
            if zone.contains(point):
                return k
        return -1


def as_zones(zones: Iterable[Zone | dict[str, object]]) -> tuple[Zone, ...]:
    """Zones given as zone objects or own-format mappings, as a tuple of zone objects; a bad
    one raises ``ValueError`` naming ``zone k`` (0-based) and the field."""
    out = []
    for k, zone in enumerate(zones):
        try:
            out.append(zone if isinstance(zone, (Sphere, Cylinder, Box)) else zone_from_dict(zone))
        except (TypeError, ValueError) as exc:
            raise ValueError(f"zone {k}: {exc}") from None
    return tuple(out)
