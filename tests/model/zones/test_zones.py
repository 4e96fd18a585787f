"""No-fly zones (model/zones/): the geometry of a blocked leg, the index, validation, the own
format and the generator."""

from __future__ import annotations

import math

import numpy as np
import pytest

from uavplan.model import InstanceError, ParameterError, load
from uavplan.model.flown_leg import turn_leg
from uavplan.model.generator import ZONE_RADIUS, generate
from uavplan.model.own_format import own_text, parse_own
from uavplan.model.zones import (
    Box,
    Cylinder,
    Sphere,
    ZoneSet,
    arc_blocked,
    zone_from_dict,
    zone_to_dict,
)
from uavplan.model.zones.arcs import arc_point
from uavplan.model.zones.index import SEGMENT_TESTS, zone_row

from helpers import E, H, S, V, make_instance

BALL = Sphere(0.0, 0.0, 0.0, 1.0)
COLUMN = Cylinder(0.0, 0.0, 1.0)
DRUM = Cylinder(0.0, 0.0, 1.0, bottom=0.0, top=2.0)
CUBE = Box(0.0, 0.0, 0.0, 1.0, 1.0, 1.0)


def blocked(zone, p, q) -> bool:
    """Whether the straight leg p -> q enters ``zone`` (through a one-zone ZoneSet)."""
    return bool(ZoneSet((zone,)).blocked(np.array(p, float), np.array(q, float))[0])


# ---------------------------------------------------------------------------------------------
# Straight legs, shape by shape: (zone, P, Q, blocked)

STRAIGHT = {
    # sphere
    "sphere: through the centre": (BALL, (-2, 0, 0), (2, 0, 0), True),
    "sphere: a chord off the centre": (BALL, (-2, 0.5, 0.5), (2, 0.5, 0.5), True),
    "sphere: exactly tangent": (BALL, (-2, 1, 0), (2, 1, 0), False),
    "sphere: tangent from above": (BALL, (-3, 0, 1), (3, 0, 1), False),
    "sphere: passes by": (BALL, (-2, 1.5, 0), (2, 1.5, 0), False),
    "sphere: ends on the surface": (BALL, (3, 0, 0), (1, 0, 0), False),
    "sphere: starts on the surface, flies away": (BALL, (0, 0, 1), (0, 0, 5), False),
    "sphere: ends inside": (BALL, (3, 0, 0), (0.5, 0, 0), True),
    "sphere: wholly inside": (BALL, (-0.1, 0, 0), (0.1, 0, 0), True),
    "sphere: stops short": (BALL, (5, 0, 0), (1.5, 0, 0), False),
    "sphere: vertical through": (BALL, (0, 0, -3), (0, 0, 3), True),
    "sphere: vertical tangent": (BALL, (1, 0, -3), (1, 0, 3), False),
    "sphere: surface to surface through": (BALL, (-1, 0, 0), (1, 0, 0), True),
    "sphere: zero-length leg inside": (BALL, (0.2, 0, 0), (0.2, 0, 0), True),
    "sphere: zero-length leg on the surface": (BALL, (1, 0, 0), (1, 0, 0), False),
    "sphere: zero-length leg outside": (BALL, (2, 0, 0), (2, 0, 0), False),
    # unbounded cylinder
    "column: horizontal through": (COLUMN, (-2, 0, 50), (2, 0, 50), True),
    "column: horizontal tangent": (COLUMN, (-2, 1, 50), (2, 1, 50), False),
    "column: slanted through": (COLUMN, (-2, 0, -1e6), (2, 0.5, 1e6), True),
    "column: vertical inside": (COLUMN, (0.5, 0, -1e9), (0.5, 0, 1e9), True),
    "column: vertical on the side": (COLUMN, (1, 0, -5), (1, 0, 5), False),
    "column: vertical outside": (COLUMN, (1.5, 0, -5), (1.5, 0, 5), False),
    "column: ends on the side": (COLUMN, (3, 0, 7), (1, 0, 7), False),
    "column: ends inside": (COLUMN, (3, 0, 7), (0.9, 0, 7), True),
    # finite cylinder, z in (0, 2)
    "drum: through the side": (DRUM, (-2, 0, 1), (2, 0, 1), True),
    "drum: along the top": (DRUM, (-2, 0, 2), (2, 0, 2), False),
    "drum: along the bottom": (DRUM, (-2, 0, 0), (2, 0, 0), False),
    "drum: above": (DRUM, (-2, 0, 3), (2, 0, 3), False),
    "drum: down through the top": (DRUM, (0, 0, 5), (0, 0, 1), True),
    "drum: down onto the top": (DRUM, (0, 0, 5), (0, 0, 2), False),
    "drum: vertical through both ends": (DRUM, (0.5, 0.5, -5), (0.5, 0.5, 5), True),
    "drum: vertical on the side": (DRUM, (1, 0, -5), (1, 0, 5), False),
    "drum: slanted, out through the top": (DRUM, (-2, 0, 1), (2, 0, 3), True),
    "drum: slanted, misses the top": (DRUM, (-2, 0, 2.5), (2, 0, 4), False),
    "drum: tangent to the side": (DRUM, (-2, 1, 1), (2, 1, 1), False),
    # box (0, 1)^3
    "box: through": (CUBE, (-1, 0.5, 0.5), (2, 0.5, 0.5), True),
    "box: diagonal through": (CUBE, (-1, -1, -1), (2, 2, 2), True),
    "box: along a face": (CUBE, (-1, 1, 0.5), (2, 1, 0.5), False),
    "box: along an edge": (CUBE, (-1, 1, 1), (2, 1, 1), False),
    "box: in a face's plane, diagonally": (CUBE, (-1, -1, 0), (2, 2, 0), False),
    "box: through an edge only": (CUBE, (2, 0, 0.5), (0, 2, 0.5), False),
    "box: ends on a face": (CUBE, (-1, 0.5, 0.5), (0, 0.5, 0.5), False),
    "box: ends inside": (CUBE, (-1, 0.5, 0.5), (0.01, 0.5, 0.5), True),
    "box: vertical through": (CUBE, (0.5, 0.5, -3), (0.5, 0.5, 3), True),
    "box: vertical along a face": (CUBE, (0, 0.5, -3), (0, 0.5, 3), False),
    "box: horizontal over the top": (CUBE, (-1, 0.5, 1), (2, 0.5, 1), False),
    "box: misses": (CUBE, (-1, 2, 0.5), (2, 2, 0.5), False),
    "box: zero-length leg inside": (CUBE, (0.5, 0.5, 0.5), (0.5, 0.5, 0.5), True),
    "box: zero-length leg on a face": (CUBE, (0, 0.5, 0.5), (0, 0.5, 0.5), False),
}


@pytest.mark.parametrize("case", list(STRAIGHT), ids=list(STRAIGHT))
def test_straight_leg(case: str) -> None:
    """A straight leg is blocked iff some point of it lies strictly inside; touching the
    surface (a tangent, a face, an end point on it) is allowed."""
    zone, p, q, expected = STRAIGHT[case]
    assert blocked(zone, p, q) is expected
    assert blocked(zone, q, p) is expected  # the leg backwards is the same set of points


@pytest.mark.parametrize("case", list(STRAIGHT), ids=list(STRAIGHT))
def test_straight_leg_against_sampling(case: str) -> None:
    """Every case agrees with a dense sampling of the leg where a sample lands strictly
    inside, and no sample of an allowed leg is inside."""
    zone, p, q, expected = STRAIGHT[case]
    t = np.linspace(0.0, 1.0, 4001)
    points = np.asarray(p, float) + t[:, None] * (np.asarray(q, float) - np.asarray(p, float))
    inside = any(zone.contains(x) for x in points)
    if inside:
        assert expected
    if not expected:
        assert not inside


def test_leg_order_and_lowest_zone() -> None:
    """Several legs at once are each answered alone, and a leg through several zones is named
    by the lowest-numbered one."""
    zones = ZoneSet((Sphere(10, 0, 0, 1), CUBE, BALL))
    p = np.array([[-2, 0.5, 0.5], [5, 5, 5], [8, 0, 0], [-2, 3, 0]], float)
    q = np.array([[2, 0.5, 0.5], [6, 6, 6], [12, 0, 0], [2, 3, 0]], float)
    np.testing.assert_array_equal(zones.first_blocking(p, q), [1, -1, 0, -1])
    np.testing.assert_array_equal(zones.blocked(p, q), [True, False, True, False])
    assert ZoneSet(()).first_blocking(p, q).tolist() == [-1] * 4


def test_legs_far_from_every_zone() -> None:
    """Legs near no zone get no candidates and -1, with few zones and with many (through the
    tree), one leg and many."""
    for count in (3, 50):
        zones = ZoneSet(tuple(Sphere(1e5 + 10.0 * k, 0.0, 0.0, 1.0) for k in range(count)))
        p, q = np.array([[0.0, 0.0, 0.0], [5.0, 5.0, 5.0]]), np.array([[9.0, 0.0, 0.0], [0, 0, 0]])
        for rows in (slice(0, 1), slice(0, 2)):
            legs, near = zones.candidates(p[rows], q[rows], np.array([9.0, 9.0])[rows])
            assert legs.size == near.size == 0
            assert zones.first_blocking(p[rows], q[rows]).tolist() == [-1] * len(p[rows])
        assert zones.first_blocking_flown(p[0], (0.0, 1.0, 0.0), q[0], 100.0, "geometric") == -1


# ---------------------------------------------------------------------------------------------
# The index never changes an answer


def random_zones(rng: np.random.Generator, count: int, size: float) -> tuple:
    """``count`` zones of every shape, radii from tiny to large, in a ``size`` cube."""
    out = []
    for _ in range(count):
        shape = int(rng.integers(3))
        c = rng.uniform(0.0, size, 3)
        r = float(np.exp(rng.uniform(np.log(size / 1000), np.log(size / 10))))
        if shape == 0:
            out.append(Sphere(*c, r))
        elif shape == 1:
            if rng.random() < 0.5:
                out.append(Cylinder(c[0], c[1], r))
            else:
                lo = float(c[2] - r * rng.uniform(0.1, 3))
                out.append(Cylinder(c[0], c[1], r, bottom=lo, top=float(c[2] + r)))
        else:
            half = rng.uniform(0.1, 1.0, 3) * r
            out.append(Box(*(c - half), *(c + half)))
    return tuple(out)


def first_by_loop(zones: tuple, p: np.ndarray, q: np.ndarray) -> np.ndarray:
    """The lowest zone each leg enters, every zone tested against every leg (no index)."""
    out = np.full(p.shape[0], -1, dtype=np.int64)
    for k in range(len(zones) - 1, -1, -1):
        z = zones[k]
        rows = np.broadcast_to(np.array([zone_row(z)], float), (p.shape[0], len(zone_row(z))))
        hit = SEGMENT_TESTS[z.shape](p, q, rows)
        out[hit] = k
    return out


@pytest.mark.parametrize("seed", range(4))
def test_index_changes_no_answer(seed: int) -> None:
    """first_blocking with its k-d tree prefilter equals the loop over every zone, on random
    legs (short, long, vertical, horizontal) among thousands of random zones."""
    rng = np.random.default_rng(seed)
    size = 100_000.0
    zones = random_zones(rng, 3000, size)
    n = 2000
    p = rng.uniform(0.0, size, (n, 3))
    q = p + rng.normal(0.0, 1.0, (n, 3)) * np.exp(rng.uniform(np.log(10), np.log(size), (n, 1)))
    q[: n // 8, :2] = p[: n // 8, :2]  # vertical legs
    q[n // 8 : n // 4, 2] = p[n // 8 : n // 4, 2]  # horizontal legs
    q[n // 4 : n // 4 + 20] = p[n // 4 : n // 4 + 20]  # zero-length legs
    expected = first_by_loop(zones, p, q)
    got = ZoneSet(zones).first_blocking(p, q)
    assert 0.05 * n < (expected >= 0).sum() < 0.95 * n  # both answers are common
    np.testing.assert_array_equal(got, expected)


def test_index_grazing_legs() -> None:
    """Legs exactly tangent to a sphere or along a box's face, among many zones, stay allowed
    through the index, and the same legs a hair inside are blocked by that zone."""
    tangent = np.array([[-2.0, 1.0, 0.0], [-2.0, 0.0, 1.0], [-2.0, 1.0 - 1e-9, 0.0]])
    on_face = np.array([[-2.0, 1.0, 0.5], [-2.0, 0.0, 0.5], [-2.0, 1.0 - 1e-9, 0.5]])
    step = np.array([4.0, 0.0, 0.0])
    rng = np.random.default_rng(7)
    far = [
        z
        for z in random_zones(rng, 400, 1000.0)
        if not ZoneSet((z,))
        .blocked(np.vstack([tangent, on_face]), np.vstack([tangent, on_face]) + step)
        .any()
    ]
    assert len(far) > 300
    for zone, p in ((BALL, tangent), (CUBE, on_face)):
        zones = (*far[:50], zone, *far[50:])
        got = ZoneSet(zones).first_blocking(p, p + step)
        assert got.tolist() == first_by_loop(zones, p, p + step).tolist() == [-1, -1, 50]


def test_candidates_cover_every_block() -> None:
    """Every (leg, zone) pair that blocks is among the prefilter's candidates."""
    rng = np.random.default_rng(11)
    zones = random_zones(rng, 800, 10_000.0)
    p = rng.uniform(0.0, 10_000.0, (600, 3))
    q = rng.uniform(0.0, 10_000.0, (600, 3))
    d = np.linalg.norm(q - p, axis=1)
    legs, near = ZoneSet(zones).candidates(p, q, d)
    pairs = set(zip(legs.tolist(), near.tolist()))
    for k, z in enumerate(zones):
        rows = np.broadcast_to(np.array([zone_row(z)], float), (p.shape[0], len(zone_row(z))))
        for leg in np.flatnonzero(SEGMENT_TESTS[z.shape](p, q, rows)).tolist():
            assert (leg, k) in pairs


def flown_by_loop(zones: tuple, p, u, q, radius: float) -> int:
    """The lowest zone the geometric turning leg enters, every zone tested (no index)."""
    leg = turn_leg(tuple(p), tuple(u), tuple(q), radius)
    if leg.centre is None or leg.arc == 0.0:
        tangent, e2 = np.asarray(p), None
    else:
        e2 = (np.asarray(leg.centre) - p) / radius
        tangent = arc_point(p, radius * u, radius * e2, leg.angle)
    for k, zone in enumerate(zones):
        if e2 is not None and arc_blocked(zone, p, u, e2, radius, leg.angle):
            return k
        rows = np.array([zone_row(zone)], float)
        if SEGMENT_TESTS[zone.shape](tangent[None, :], np.asarray(q)[None, :], rows)[0]:
            return k
    return -1


@pytest.mark.parametrize("seed", range(2))
def test_index_changes_no_flown_answer(seed: int) -> None:
    """first_blocking_flown with its prefilter equals the loop over every zone on random
    turning legs among hundreds of zones of a size comparable to the turn."""
    rng = np.random.default_rng(seed)
    zones = random_zones(rng, 400, 20_000.0)
    index = ZoneSet(zones)
    hits = 0
    for _ in range(150):
        p = rng.uniform(0.0, 20_000.0, 3)
        u = rng.normal(size=3)
        u /= np.linalg.norm(u)
        q = p + rng.normal(0.0, 1.0, 3) * rng.uniform(100.0, 8000.0)
        radius = float(rng.uniform(100.0, 2000.0))
        got = index.first_blocking_flown(p, u, q, radius, "geometric")
        assert got == flown_by_loop(zones, p, u, q, radius)
        hits += got >= 0
    assert 15 < hits < 135


# ---------------------------------------------------------------------------------------------
# Turning arcs against dense sampling


def random_arc(rng: np.random.Generator) -> tuple:
    """A random turning arc: start, unit heading, unit normal toward the centre, radius,
    angle."""
    p = rng.uniform(-500.0, 500.0, 3)
    u = rng.normal(size=3)
    u /= np.linalg.norm(u)
    e2 = rng.normal(size=3)
    e2 -= (e2 @ u) * u
    e2 /= np.linalg.norm(e2)
    return p, u, e2, float(rng.uniform(50.0, 400.0)), float(rng.uniform(0.05, 2 * math.pi))


def inside_of(zone, points: np.ndarray) -> np.ndarray:
    """Which rows of ``points`` lie strictly inside ``zone`` (its ``contains``, for many)."""
    x, y, z = points[:, 0], points[:, 1], points[:, 2]
    if isinstance(zone, Sphere):
        dx, dy, dz = x - zone.x, y - zone.y, z - zone.z
        return dx * dx + dy * dy + dz * dz < zone.radius * zone.radius
    if isinstance(zone, Cylinder):
        dx, dy = x - zone.x, y - zone.y
        return (dx * dx + dy * dy < zone.radius * zone.radius) & (zone.bottom < z) & (z < zone.top)
    return np.all((np.array(zone.lo) < points) & (points < np.array(zone.hi)), axis=1)


def arc_points(p, u, e2, radius, angle, count=6001) -> np.ndarray:
    s = np.linspace(0.0, angle, count)[:, None]
    return p + np.sin(s) * radius * u + (1.0 - np.cos(s)) * radius * e2


@pytest.mark.parametrize("seed", range(3))
def test_arc_blocked_against_sampling(seed: int) -> None:
    """A turning arc with a sampled point strictly inside a zone is blocked; an arc the test
    blocks has a point inside that a dense sampling finds (all but grazing cases)."""
    rng = np.random.default_rng(seed)
    hits = misses = 0
    for _ in range(300):
        p, u, e2, radius, angle = random_arc(rng)
        points = arc_points(p, u, e2, radius, angle)
        # a zone placed near the arc, of every shape, at a random offset and size
        anchor = points[rng.integers(points.shape[0])] + rng.normal(0.0, 60.0, 3)
        r = float(rng.uniform(5.0, 150.0))
        shape = int(rng.integers(4))
        if shape == 0:
            zone = Sphere(*anchor, r)
        elif shape == 1:
            zone = Cylinder(anchor[0], anchor[1], r)
        elif shape == 2:
            zone = Cylinder(anchor[0], anchor[1], r, bottom=anchor[2] - r, top=anchor[2] + r)
        else:
            zone = Box(*(anchor - r), *(anchor + r))
        inside = bool(inside_of(zone, points).any())
        got = arc_blocked(zone, p, u, e2, radius, angle)
        if inside:
            assert got
        hits += got
        misses += not got
        if got:
            finer = arc_points(p, u, e2, radius, angle, 200_001)
            assert inside_of(zone, finer).any()
    assert hits > 30 and misses > 30


def test_arc_grazing_a_sphere_is_allowed() -> None:
    """A half turn whose circle touches a sphere from outside, and one that sweeps round a
    sphere centred on the circle's centre, are allowed; one cutting into it is blocked."""
    p, u, e2 = np.zeros(3), np.array([1.0, 0, 0]), np.array([0, 1.0, 0])
    # the circle: centre (0, 100, 0), radius 100; its far point is (0, 200, 0)
    assert not arc_blocked(Sphere(0.0, 250.0, 0.0, 50.0), p, u, e2, 100.0, math.pi)
    assert not arc_blocked(Sphere(0.0, 100.0, 0.0, 100.0), p, u, e2, 100.0, 2.0)
    assert arc_blocked(Sphere(0.0, 250.0, 0.0, 50.5), p, u, e2, 100.0, math.pi)
    assert not arc_blocked(Sphere(0.0, 250.0, 0.0, 50.5), p, u, e2, 100.0, math.pi / 4)
    assert not arc_blocked(BALL, p, u, e2, 100.0, 0.0)


@pytest.mark.parametrize("shape", ["sphere", "column"])
def test_a_flown_leg_ending_on_a_surface_is_clear(shape: str) -> None:
    """A turning leg whose straight part ends exactly on a zone's surface, coming from
    outside, is clear under the flown test as under the segment test of its straight part;
    with the zone a hair nearer, so that the end lies inside, both say blocked. A leg from a
    free heading (flown straight) gets the chord's answer."""
    p, u, q = np.zeros(3), np.array([0.0, 1.0, 0.0]), np.array([1000.0, 5000.0, 0.0])
    if shape == "sphere":  # 110² = 20² + 60² + 90²
        touching, nearer = (
            Sphere(1020.0, 5060.0, 90.0, 110.0),
            Sphere(1020.0 - 2**-40, 5060.0, 90.0, 110.0),
        )
    else:  # 130² = 50² + 120²
        touching, nearer = Cylinder(1050.0, 5120.0, 130.0), Cylinder(1050.0 - 2**-40, 5120.0, 130.0)
    leg = turn_leg(tuple(p), tuple(u), tuple(q), 200.0)
    assert leg.manoeuvre == "turn" and leg.arc > 0.0
    e2 = (np.asarray(leg.centre) - p) / 200.0
    tangent = arc_point(p, 200.0 * u, 200.0 * e2, leg.angle)
    for zone, expected in ((touching, -1), (nearer, 0)):
        zones = ZoneSet((zone,))
        assert zones.first_blocking_flown(p, u, q, 200.0, "geometric") == expected
        assert zones.first_blocking(tangent, q)[0] == expected
        assert not arc_blocked(zone, p, u, e2, 200.0, leg.angle)
        assert zones.first_blocking_flown(p, None, q, 200.0, "geometric") == expected  # chord
        assert zones.first_blocking(p, q)[0] == expected


# ---------------------------------------------------------------------------------------------
# Validation


@pytest.mark.parametrize(
    ("make", "field"),
    [
        (lambda: Sphere(0, 0, 0, 0.0), "radius"),
        (lambda: Sphere(0, 0, 0, -1.0), "radius"),
        (lambda: Sphere(0, 0, math.nan, 1.0), "z"),
        (lambda: Cylinder(0, 0, -2.0), "radius"),
        (lambda: Cylinder(0, 0, 1.0, bottom=5.0, top=5.0), "top"),
        (lambda: Cylinder(0, 0, 1.0, bottom=6.0, top=5.0), "top"),
        (lambda: Cylinder(0, 0, 1.0, bottom=math.inf), "bottom"),
        (lambda: Box(0, 0, 0, -1, 1, 1), "xmax"),
        (lambda: Box(0, 0, 0, 1, 1, 0), "zmax"),
        (lambda: Box(0, 0, 0, 1, 0, 1), "ymax"),
        (lambda: Sphere("a", 0, 0, 1.0), "x"),
        (lambda: zone_from_dict({"shape": "cone", "x": 0}), "shape"),
        (lambda: zone_from_dict({"x": 0}), "shape"),
        (lambda: zone_from_dict({"shape": "sphere", "x": 0, "y": 0, "z": 0}), "radius"),
        (lambda: zone_from_dict({"shape": "sphere", "x": 0, "y": 0, "z": 0, "r": 1}), "r"),
        (lambda: zone_from_dict({"shape": "box", "xmin": 0}), "ymin"),
    ],
)
def test_validation_from_python(make, field: str) -> None:
    """A bad zone raises one ValueError of one line naming its field."""
    with pytest.raises(ValueError, match=f"field '{field}'") as info:
        make()
    assert "\n" not in str(info.value)


POINTS = [(S, 0, 0, 0), (V, 3, 0, 0), (H, 3, 4, 0), (E, 6, 4, 0)]


@pytest.mark.parametrize(
    ("zone", "which"),
    [
        (Sphere(0.5, 0, 0, 1.0), "start point 0"),
        (Box(5, 3, -1, 7, 5, 1), "end point 3"),
        (Cylinder(6, 4, 0.1), "end point 3"),
    ],
)
def test_zone_holding_a_or_b(zone, which: str) -> None:
    """A zone whose interior holds A or B is refused with one line naming the zone and the
    point; one only touching A is accepted."""
    inst = make_instance(POINTS)
    with pytest.raises(ValueError, match=f"zone 0: the {which} lies inside") as info:
        inst.with_zones([zone])
    assert "\n" not in str(info.value)
    assert inst.with_zones([Sphere(-1.0, 0, 0, 1.0)]).zones == (Sphere(-1.0, 0, 0, 1.0),)


def own_lines(zone_line: str) -> str:
    text = own_text(make_instance(POINTS, name="z"))
    head, _, rest = text.partition("id,")
    return f"{head}# zone = {zone_line}\nid,{rest}"


@pytest.mark.parametrize(
    ("zone_line", "field"),
    [
        ('{shape = "sphere", x = 10.0, y = 10.0, z = 0.0, radius = 0.0}', "radius"),
        (
            '{shape = "box", xmin = 1.0, ymin = 1.0, zmin = 1.0, xmax = 0.0, ymax = 2.0, zmax = 2.0}',  # noqa: E501
            "xmax",
        ),
        ('{shape = "cylinder", x = 10.0, y = 10.0, radius = 1.0, bottom = 3.0, top = 2.0}', "top"),
        ('{shape = "cone", x = 10.0}', "shape"),
        ('{shape = "sphere", x = 10.0, y = 10.0, z = 0.0, radius = 1.0, colour = "red"}', "colour"),
        ('{shape = "sphere", x = 10.0, y = 10.0, z = 0.0}', "radius"),
        ('{shape = "sphere", x = 0.0, y = 0.0, z = 0.0, radius = 1.0}', "zone"),
        ('{shape = "sphere", x = 1.0, x = 2.0, y = 10.0, z = 0.0, radius = 1.0}', "zone"),
        ('{shape = "sphere", x = 10.0,', "zone"),
        ('{shape = "sphere", x = 5e159, y = 0.0, z = 0.0, radius = 1e160}', "x"),
        ('{shape = "cylinder", x = 10.0, y = 10.0, radius = 1e10}', "radius"),
    ],
)
def test_validation_from_a_file(tmp_path, zone_line: str, field: str) -> None:
    """A bad zone line of an own-format file (a bad value, a duplicate key, bad TOML, a number
    beyond the accepted coordinates) is one InstanceError line naming the file, the zone's
    line and the field."""
    path = tmp_path / "bad.csv"
    text = own_lines(zone_line)
    path.write_text(text)
    line = 1 + text.splitlines().index(f"# zone = {zone_line}")
    with pytest.raises(InstanceError) as info:
        load(path)
    message = str(info.value)
    assert "\n" not in message
    assert message.startswith(f"{path}: row {line}: field '{field}'")
    assert info.value.row == line and info.value.field == field


# ---------------------------------------------------------------------------------------------
# Own format, equality, hash


ZONES = (
    Sphere(10.0, 20.0, 30.0, 0.1 + 1e-12, name="tower"),
    Cylinder(-5.0, 7.5, 2.0),
    Cylinder(-50.0, 7.5, 2.0, bottom=-1.0),
    Cylinder(-50.0, 70.5, 2.0, top=1e4, name='q"uote'),
    Box(100.0, 100.0, 0.0, 101.0, 102.0, 1.0 / 3.0),
)


def test_own_format_round_trip() -> None:
    """Zones survive the own format bit for bit, names and unbounded ends included."""
    inst = make_instance(POINTS, name="z").with_zones(ZONES)
    back = parse_own(own_text(inst), "z.csv", {})
    assert back == inst and back.zones == ZONES
    assert own_text(back) == own_text(inst)
    assert [zone_from_dict(zone_to_dict(z)) for z in ZONES] == list(ZONES)


def test_equality_and_hash_include_zones() -> None:
    """Two instances that differ only in a zone are unequal (and hash apart here); equal
    zones give equal instances and hashes."""
    inst = make_instance(POINTS, name="z")
    a, b = inst.with_zones(ZONES), inst.with_zones(ZONES)
    c = inst.with_zones((*ZONES[:-1], Box(100.0, 100.0, 0.0, 101.0, 102.0, 0.5)))
    assert a == b and hash(a) == hash(b)
    assert a != c and hash(a) != hash(c)
    assert a != inst and hash(a) != hash(inst)
    assert inst.with_zones(()) == inst


# ---------------------------------------------------------------------------------------------
# The generator


def test_generator_zones_are_seeded() -> None:
    """Equal seeds give equal zones, other seeds other zones; the points do not depend on the
    zones; no zone holds A or B."""
    a = generate(40, seed=3, zones=40, zone_radius=(500.0, 8000.0))
    b = generate(40, seed=3, zones=40, zone_radius=(500.0, 8000.0))
    c = generate(40, seed=4, zones=40, zone_radius=(500.0, 8000.0))
    plain = generate(40, seed=3)
    assert a == b and a.zones == b.zones and len(a.zones) == 40
    assert a.zones != c.zones
    np.testing.assert_array_equal(a.coords, plain.coords)
    assert {z.shape for z in a.zones} == {"sphere", "cylinder", "box"}
    for inst in (a, c):
        for row in (inst.start, inst.end):
            assert inst.zone_set.containing(inst.coords[row]) == -1
    assert all(500.0 <= z.radius <= 8000.0 for z in a.zones if not isinstance(z, Box))


def test_generator_crowded_zones_avoid_a_and_b() -> None:
    """Many large zones on a small area still leave A and B outside every one."""
    for seed in range(5):
        inst = generate(10, seed=seed, zones=60, zone_radius=(3000.0, 6000.0))
        for row in (inst.start, inst.end):
            assert inst.zone_set.containing(inst.coords[row]) == -1


def test_generator_refuses_a_zone_radius_without_zones() -> None:
    """A radius range given with no zones would be ignored, so it is refused; the default
    range is :data:`ZONE_RADIUS`."""
    with pytest.raises(ParameterError, match="zone_radius") as err:
        generate(10, seed=1, zone_radius=(500.0, 800.0))
    assert err.value.field == "zone_radius"
    inst = generate(40, seed=3, zones=20)
    low, high = ZONE_RADIUS
    assert all(low <= z.radius <= high for z in inst.zones if not isinstance(z, Box))
    assert inst == generate(40, seed=3, zones=20, zone_radius=ZONE_RADIUS)
