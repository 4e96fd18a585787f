r"""No-fly zones under turning (Problem 2): the relaxation the exact routes rest on, and the
test of each flown leg.

What is flown
    A leg of Problem 2 is blocked when what is flown enters a zone, decided by
    :meth:`~uavplan.model.zones.ZoneSet.first_blocking_flown` from the heading before the leg,
    the call the checker makes. Under the geometric turning model that is the turning arc and
    then the straight part: it may enter a zone its chord misses, and skirt one its chord
    enters. Under the paper's model, which has no geometry of its own, and on a leg flown from
    a free heading (the first leg when the heading at A is not given), it is the chord.

The relaxation (:func:`relaxation_of`)
    The exact routes bound Problem 2 by Problem 1 on some instance, which must keep every
    sequence that flies under turning and make each no longer. A flown leg is at least its
    chord and its errors at least the chord's (:mod:`uavplan.model.flown_leg`), so the same
    points with *no* zones would do; but a sequence that flies clear of the zones may have
    chords through them, so the zones themselves cannot be kept. What can be kept, under the
    geometric model, is each zone's *core*: the zone shrunk by :math:`s = 2R + m` (a sphere's
    or a cylinder's radius less s, a cylinder's ends and a box's faces moved s inward; a zone
    too small for that has no core), with m a margin far above any rounding. A leg whose
    chord enters a core enters the zone however it is flown: its straight part runs from the
    end T of the turning arc to Q, and the arc lies on a circle of radius R through P, so
    :math:`|T - P| \le 2R`; the point :math:`(1 - t)T + tQ` of the straight part is within
    :math:`(1 - t)|T - P| \le 2R < s` of the chord's point :math:`(1 - t)P + tQ`, which lies in
    the core, so it lies in the zone (a free heading flies the chord itself). So every
    sequence that flies is one of Problem 1 on the instance with the cores for zones, and
    every Problem 1 front, bound, cost to go and MILP of the relaxation is computed there, over
    its candidate arcs (every chord that misses the cores, those through the zones included),
    and every leg the search flies over them is tested by :class:`FlownZones`. The same
    argument at each t leaves out more (:func:`blocked_however_flown`, the *tapered cores*):
    a chord whose point at t is deeper than :math:`(1 - t)\,2R + m` inside a zone, which near
    Q holds for zones far smaller than 2R, and, from a free heading at A, a first leg whose
    chord enters a zone. Both routes rest on this relaxation alike. Under the
    paper's model what is tested is the chord, the very test that leaves an arc out of
    :attr:`~uavplan.model.instance.Instance.arcs`, so a sequence that flies is one of Problem
    1 *with* the zones: the instance is its own relaxation, and no leg over its arcs enters a
    zone. Without zones the instance is its own relaxation under either model and nothing
    here runs.

The test (:class:`FlownZones`)
    A flight of at most ``reach`` metres from P to Q can only enter the zones
    :meth:`~uavplan.model.zones.ZoneSet.candidates` names for it (every point X of it has
    :math:`|PX| + |XQ| \le` reach), and the pairs it names only grow with ``reach``. A leg
    that passes the error rule at its head is at most about
    :meth:`~uavplan.model.parameters.Parameters.max_leg` of the head's kind long, so the
    arcs with no candidate zone at that reach (widened) are marked free once, for every
    heading. A leg on any other arc, or flown longer than that reach, is matched to the
    candidates at its own flown length (widened); a leg with none is free, and each of the
    rest is decided by :meth:`~uavplan.model.zones.ZoneSet.first_blocking_flown` itself, with
    the heading the arrays carry (the checker's heading, bit for bit: a zero row is the free
    heading, ``None`` there). That call tests the candidates at the leg's flown length, a
    subset of those matched, so every leg is decided as the checker decides it.
"""

from __future__ import annotations

import math
import weakref

import numpy as np

from ...model import Instance, Kind, Turning
from ...model.arcs import CandidateArcs
from ...model.zones import Box, Cylinder, Sphere, Zone

_WIDEN = 1e-9
"""Relative widening of a reach: a larger reach only names more candidates."""

_Key = tuple[float, object]
_relaxed: weakref.WeakKeyDictionary[Instance, dict[_Key, Instance]] = weakref.WeakKeyDictionary()


def relaxation_of(instance: Instance, turning: Turning) -> Instance:
    """The instance whose Problem 1 relaxes Problem 2 under ``turning`` (module docstring):
    ``instance`` itself without zones or under the paper's model, else the same points with
    the zones' cores for zones and, for candidate arcs, those of the cores less every arc
    that each flight of it enters (:func:`blocked_however_flown`), built once per instance,
    radius and heading at A.

    The arcs are set on the new instance in place of the ones it would build from its zones
    (:attr:`~uavplan.model.instance.Instance.arcs` is a cached property), so it equals, by
    ``==``, the points with the cores while having fewer arcs: it is used only where it is
    made, never as a key."""
    if not instance.zones or turning.model == "paper":
        return instance
    built = _relaxed.setdefault(instance, {})
    key = (turning.radius, turning.heading)
    if key not in built:
        scale = float(abs(instance.coords).max()) + turning.radius
        margin = 1e-6 * scale
        cores = [core(zone, 2.0 * turning.radius + margin) for zone in instance.zones]
        relaxed = instance.with_zones([c for c in cores if c is not None])
        arcs = relaxed.arcs
        gone = blocked_however_flown(instance, turning, arcs, margin)
        vars(relaxed)["arcs"] = _without(arcs, gone)
        built[key] = relaxed
    return built[key]


def blocked_however_flown(
    instance: Instance, turning: Turning, arcs: CandidateArcs, margin: float
) -> np.ndarray:
    r"""Which of ``arcs`` every flight under ``turning`` (geometric model) enters a zone on.

    Tapered cores. The straight part of a leg from P to Q runs from the end T of its turning
    arc to Q, with :math:`|T - P| \le 2R`, so its point :math:`(1 - t)T + tQ` lies within
    :math:`(1 - t)\,2R` of the chord's point :math:`X(t) = (1 - t)P + tQ`, for every
    :math:`t \in [0, 1]`. If for some t the ball of radius :math:`\rho(t) = (1 - t)\,2R + m`
    around X(t) lies inside a zone, every flight of the leg enters that zone: the core of
    :func:`relaxation_of` is the case t = 0, and near Q far smaller zones than 2R qualify.
    For each shape, "the ball lies inside" is :math:`g(t) < 0` with g convex in t (a norm
    of an affine function, or a maximum of affine ones, plus the affine :math:`\rho`), so a
    golden-section search finds a good t; the arc is marked only when g is negative at the t
    found, a witness, so a poor t can only keep an arc. The margin m (far above the rounding
    of g) makes the ball's test strict.

    The first leg from a free heading at A is the chord itself (:mod:`uavplan.model.
    flown_leg`): such an arc is marked when the checker's own test says its chord enters a
    zone.
    """
    coords, radius = instance.coords, turning.radius
    p, q = coords[arcs.tails], coords[arcs.heads]
    out = np.zeros(arcs.count, dtype=bool)
    legs, zones = instance.zone_set.candidates(p, q, arcs.lengths)
    for shape, test in _INSIDE.items():
        sel = np.array([instance.zones[z].shape == shape for z in zones.tolist()], dtype=bool)
        if not sel.any():
            continue
        leg = legs[sel]
        rows = np.array([_numbers(instance.zones[z]) for z in zones[sel].tolist()])
        a, d = p[leg], q[leg] - p[leg]

        def g(t: np.ndarray, a=a, d=d, rows=rows, test=test) -> np.ndarray:
            return test(a + t[:, None] * d, (1.0 - t) * (2.0 * radius) + margin, rows)

        lo, hi = np.zeros(leg.size), np.ones(leg.size)
        for _ in range(_GOLDEN_STEPS):
            x1, x2 = hi - _PHI * (hi - lo), lo + _PHI * (hi - lo)
            left = g(x1) < g(x2)
            hi, lo = np.where(left, x2, hi), np.where(left, lo, x1)
        out[leg[g(0.5 * (lo + hi)) < 0.0]] = True
    if turning.heading is None:
        zs = instance.zone_set
        for j in np.flatnonzero(arcs.tails == instance.start).tolist():
            a, b = coords[arcs.tails[j]], coords[arcs.heads[j]]
            out[j] |= zs.first_blocking_flown(a, None, b, radius, turning.model) >= 0
    return out


_PHI = (math.sqrt(5.0) - 1.0) / 2.0
_GOLDEN_STEPS = 48
"""Golden-section steps: the interval shrinks to about 1e-10 of [0, 1]."""


def _numbers(zone: Zone) -> tuple[float, ...]:
    if isinstance(zone, Sphere):
        return (zone.x, zone.y, zone.z, zone.radius, 0.0, 0.0)
    if isinstance(zone, Cylinder):
        return (zone.x, zone.y, zone.radius, zone.bottom, zone.top, 0.0)
    return (*zone.lo, *zone.hi)


def _sphere_holds(x: np.ndarray, rho: np.ndarray, z: np.ndarray) -> np.ndarray:
    """Negative where the ball (x, rho) lies inside the sphere."""
    return np.sqrt(((x - z[:, :3]) ** 2).sum(axis=1)) + rho - z[:, 3]


def _cylinder_holds(x: np.ndarray, rho: np.ndarray, z: np.ndarray) -> np.ndarray:
    """Negative where the ball (x, rho) lies inside the cylinder."""
    side = np.sqrt(((x[:, :2] - z[:, :2]) ** 2).sum(axis=1)) + rho - z[:, 2]
    return np.maximum(side, np.maximum(z[:, 3] - x[:, 2], x[:, 2] - z[:, 4]) + rho)


def _box_holds(x: np.ndarray, rho: np.ndarray, z: np.ndarray) -> np.ndarray:
    """Negative where the ball (x, rho) lies inside the box."""
    return np.maximum((z[:, :3] - x).max(axis=1), (x - z[:, 3:]).max(axis=1)) + rho


_INSIDE = {"sphere": _sphere_holds, "cylinder": _cylinder_holds, "box": _box_holds}


def _without(arcs: CandidateArcs, gone: np.ndarray) -> CandidateArcs:
    """``arcs`` less those marked in ``gone``, in the same order."""
    keep = ~gone
    tails, heads, lengths = arcs.tails[keep], arcs.heads[keep], arcs.lengths[keep]
    indptr = np.zeros(arcs.indptr.size, dtype=np.int64)
    np.add.at(indptr, tails + 1, 1)
    np.cumsum(indptr, out=indptr)
    for a in (indptr, heads, lengths, tails):
        a.setflags(write=False)
    return CandidateArcs(indptr, heads, lengths, tails, start=arcs.start, end=arcs.end)


def core(zone: Zone, shrink: float) -> Zone | None:
    """``zone`` shrunk by ``shrink`` metres on every side (``None``: nothing is left): every
    point within ``shrink`` of a point of the core lies in the zone."""
    if isinstance(zone, Sphere):
        if not zone.radius > shrink:
            return None
        return Sphere(zone.x, zone.y, zone.z, zone.radius - shrink, zone.name)
    if isinstance(zone, Cylinder):
        bottom, top = zone.bottom + shrink, zone.top - shrink
        if not (zone.radius > shrink and bottom < top):
            return None
        return Cylinder(zone.x, zone.y, zone.radius - shrink, bottom, top, zone.name)
    (x0, y0, z0), (x1, y1, z1) = zone.lo, zone.hi
    if not (x0 + shrink < x1 - shrink and y0 + shrink < y1 - shrink and z0 + shrink < z1 - shrink):
        return None
    return Box(
        x0 + shrink, y0 + shrink, z0 + shrink, x1 - shrink, y1 - shrink, z1 - shrink, zone.name
    )


def zone_test(instance: Instance, turning: Turning, arcs: CandidateArcs) -> FlownZones | None:
    """The test of legs flown over ``arcs`` (those of :func:`relaxation_of`), or ``None``
    when no leg over them can enter a zone (no zones, or the paper's model)."""
    if not instance.zones or turning.model == "paper":
        return None
    return FlownZones(instance, turning, arcs)


class FlownZones:
    """Which legs flown under ``turning`` over ``arcs`` enter a zone (module docstring)."""

    def __init__(self, instance: Instance, turning: Turning, arcs: CandidateArcs) -> None:
        self.zones, self.coords, self.turning = instance.zone_set, instance.coords, turning
        cap = np.zeros(instance.n)
        for kind in (Kind.VERTICAL, Kind.HORIZONTAL, Kind.END):
            cap[instance.kinds == kind] = instance.params.max_leg(kind)
        self.reach = cap[arcs.heads] * (1.0 + _WIDEN)
        legs, _ = self.zones.candidates(
            self.coords[arcs.tails], self.coords[arcs.heads], self.reach
        )
        self.near = np.zeros(arcs.count, dtype=bool)
        self.near[legs] = True

    def blocked(
        self,
        arc: np.ndarray,
        tails: np.ndarray,
        heading: np.ndarray,
        heads: np.ndarray,
        flown: np.ndarray,
    ) -> np.ndarray:
        """Whether each leg, flown over arc ``arc`` from row ``tails`` on ``heading`` (rows;
        zero: free) to row ``heads`` with flown length ``flown``, enters a zone."""
        out = np.zeros(arc.size, dtype=bool)
        maybe = np.flatnonzero(self.near[arc] | ~(flown <= self.reach[arc]))
        if not maybe.size:
            return out
        p, q = self.coords[tails[maybe]], self.coords[heads[maybe]]
        legs, _ = self.zones.candidates(p, q, flown[maybe] * (1.0 + _WIDEN) + 1e-6)
        radius, model = self.turning.radius, self.turning.model
        for i in np.unique(legs).tolist():
            j = int(maybe[i])
            u = heading[j]
            given = None if not u.any() else (float(u[0]), float(u[1]), float(u[2]))
            out[j] = self.zones.first_blocking_flown(p[i], given, q[i], radius, model) >= 0
        return out

    def leg_blocked(self, tail: int, heading: np.ndarray, head: int) -> bool:
        """Whether the one leg from row ``tail`` on ``heading`` (zero: free) to row ``head``
        enters a zone (the checker's call, no prefilter)."""
        given = None if not heading.any() else tuple(float(c) for c in heading)
        t = self.turning
        k = self.zones.first_blocking_flown(
            self.coords[tail], given, self.coords[head], t.radius, t.model
        )
        return k >= 0
