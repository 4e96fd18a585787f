"""The exact leg-zone predicate (model/zones/predicates.py): legs on, from and along each shape's
surface, legs just inside, legs of every scale, and the float filter against the rationals."""

from __future__ import annotations

import math
import warnings
from fractions import Fraction

import numpy as np
import pytest

from uavplan.model.zones import Box, Cylinder, Sphere, ZoneSet
from uavplan.model.zones.index import zone_row
from uavplan.model.zones.predicates import (
    box_exact,
    cylinder_exact,
    point_in_zone,
    segments_boxes,
    segments_cylinders,
    segments_spheres,
    sphere_exact,
)

QUADRUPLES = [(1, 2, 2, 3), (2, 3, 6, 7), (1, 4, 8, 9), (4, 4, 7, 9), (2, 6, 9, 11),
              (528, 792, 594, 1122), (6, 6, 7, 11), (2, 10, 11, 15)]  # fmt: skip
"""Integer (a, b, c, r) with a² + b² + c² = r²: points exactly on a sphere."""

TRIPLES = [(3, 4, 5), (5, 12, 13), (8, 15, 17), (7, 24, 25), (20, 21, 29), (12, 35, 37)]
"""Integer (a, b, r) with a² + b² = r²: points exactly on a column's side."""

SCALES = [2.0**-10, 1.0, 2.0**6, 2.0**16]
"""Powers of two: a scaled triple stays exact."""

TESTS = {"sphere": segments_spheres, "cylinder": segments_cylinders, "box": segments_boxes}
EXACT = {"sphere": sphere_exact, "cylinder": cylinder_exact, "box": box_exact}


def enters(zone, p, q) -> bool:
    """The predicate on one leg, alone and among many (the array path), each checked against
    the exact one."""
    row = np.array([zone_row(zone)] * 9, float)
    many = TESTS[zone.shape](np.array([p] * 9, float), np.array([q] * 9, float), row)
    got = bool(TESTS[zone.shape](np.array([p], float), np.array([q], float), row[:1])[0])
    assert many.tolist() == [got] * 9
    assert got == EXACT[zone.shape](list(map(float, p)), list(map(float, q)), list(zone_row(zone)))
    assert got == bool(ZoneSet((zone,)).blocked(np.array(p, float), np.array(q, float))[0])
    return got


def outward(rng, normal, tangent_only: bool = False) -> np.ndarray:
    """A random float offset o with o . normal > 0 exactly (= 0 when ``tangent_only``)."""
    n = np.asarray(normal, float)
    while True:
        o = rng.normal(size=n.size) * rng.choice([1e-3, 1.0, 1e3, 1e5])
        if tangent_only:  # an integer vector orthogonal to the integer normal: exactly tangent
            a = rng.integers(-9, 10, size=n.size).astype(float)
            o = np.cross(n, a) if n.size == 3 else np.array([-n[1], n[0]]) * a[0]
        dot = sum(Fraction(float(x)) * Fraction(float(y)) for x, y in zip(o, n))
        if (dot == 0) if tangent_only else (dot > 0):
            if np.any(o != 0.0):
                return o


def just_inside(s: np.ndarray, n: np.ndarray, axis: int) -> np.ndarray:
    """``s`` moved one ulp against the outward normal ``n`` along ``axis``."""
    t = s.copy()
    t[axis] = np.nextafter(s[axis], -math.copysign(math.inf, n[axis]))
    return t


def sphere_cases(seed: int):
    """Spheres from Pythagorean quadruples (scaled, moved), a point S exactly on each, its
    outward normal n = S - c (integer), with the signs of n permuted at random."""
    rng = np.random.default_rng(seed)
    a, b, c, r = QUADRUPLES[seed % len(QUADRUPLES)]
    scale = SCALES[seed % len(SCALES)]
    n = np.array([a, b, c], float) * rng.choice([-1.0, 1.0], size=3)
    n = n[rng.permutation(3)]
    centre = np.round(rng.uniform(-1e4, 1e4, size=3)) * scale
    zone = Sphere(*centre, radius=r * scale)
    return rng, zone, centre, centre + n * scale, n


def column_cases(seed: int):
    """Columns (unbounded and bounded) from Pythagorean triples, S exactly on the side."""
    rng = np.random.default_rng(seed)
    a, b, r = TRIPLES[seed % len(TRIPLES)]
    scale = SCALES[seed % len(SCALES)]
    n2 = np.array([a, b], float) * rng.choice([-1.0, 1.0], size=2)
    n2 = n2[rng.permutation(2)]
    centre = np.round(rng.uniform(-1e4, 1e4, size=3)) * scale
    if seed % 2:
        zone = Cylinder(centre[0], centre[1], r * scale)
    else:
        zone = Cylinder(
            centre[0], centre[1], r * scale, bottom=centre[2] - 1e4, top=centre[2] + 1e4
        )
    s = np.array([centre[0] + n2[0] * scale, centre[1] + n2[1] * scale, centre[2]])
    return rng, zone, centre, s, np.array([n2[0], n2[1], 0.0])


CASES = {"sphere": sphere_cases, "cylinder": column_cases}
SEEDS = range(100)


@pytest.mark.parametrize("shape", CASES)
def test_a_leg_ending_on_the_surface_from_outside_is_clear(shape: str) -> None:
    """A leg from anywhere in the outer half-space to a point exactly on the surface is clear,
    and the same leg ending one ulp inside enters."""
    for seed in SEEDS:
        rng, zone, centre, s, n = CASES[shape](seed)
        p = s + outward(rng, n)
        assert not enters(zone, p, s), (seed, p, s)
        assert not enters(zone, s, p), (seed, s, p)  # from the surface, flying away
        axis = int(np.flatnonzero(n)[0])
        assert enters(zone, p, just_inside(s, n, axis)), seed
        assert enters(zone, just_inside(s, n, axis), p), seed


@pytest.mark.parametrize("shape", CASES)
def test_a_tangent_leg_is_clear_and_one_ulp_in_it_enters(shape: str) -> None:
    """A leg through a surface point along an exact tangent is clear; moved one ulp toward
    the centre at both ends it enters."""
    for seed in SEEDS:
        rng, zone, centre, s, n = CASES[shape](seed)
        o = outward(rng, n if shape == "sphere" else n[:2], tangent_only=True)
        if o.size == 2:
            o = np.array([o[0], o[1], 0.0])
        p, q = s - o, s + o
        assert not enters(zone, p, q), (seed, p, q)
        assert not enters(zone, s, q), seed  # from the tangent point along the tangent
        axis = int(np.flatnonzero(n)[0])
        inner_p, inner_q = just_inside(p, n, axis), just_inside(q, n, axis)
        assert enters(zone, inner_p, inner_q), (seed, inner_p, inner_q)


def test_the_reported_sphere_case_is_the_direct_path() -> None:
    """The leg from A to B on a sphere of radius 1122 = |(528, 792, 594)| does not enter it."""
    a = (14716.741110468914, -4688.121005667606, -6076.222442523971)
    b = (5038.0, 8591.0, -129.0)
    zone = Sphere(4510.0, 9383.0, -723.0, 1122.0)
    assert not zone.contains(b)
    assert not enters(zone, a, b)
    assert enters(zone, a, (5038.0, 8591.0, math.nextafter(-129.0, -723.0)))


@pytest.mark.parametrize("level", ["bottom", "top"])
def test_a_bounded_column_at_its_ends(level: str) -> None:
    """A leg ending on a bounded column's end disc from outside is clear, one ulp in enters;
    a leg along the end plane across the disc is clear; one ending on the rim is clear."""
    zone = Cylinder(10.0, -20.0, 5.0, bottom=100.0, top=300.0)
    z = getattr(zone, level)
    away = -50.0 if level == "bottom" else 50.0
    inner = math.nextafter(z, 200.0)
    for x, y in [(10.0, -20.0), (12.0, -18.0), (7.0, -22.5)]:  # inside the disc
        assert not enters(zone, (x + 3.0, y + 1.0, z + away), (x, y, z))
        assert enters(zone, (x + 3.0, y + 1.0, z + away), (x, y, inner))
    assert not enters(zone, (16.0, -15.0, z + away), (13.0, -16.0, inner))  # on the side
    assert not enters(zone, (0.0, -20.0, z), (20.0, -20.0, z))  # along the end plane
    assert not enters(zone, (-30.0, -20.0, 200.0 + away * 4), (13.0, -16.0, z))  # on the rim
    assert enters(zone, (0.0, -20.0, inner), (20.0, -20.0, inner))


BOX = Box(-1.0, -2.0, -3.0, 1.0, 2.0, 3.0)

BOX_CASES = {
    "ends on a face": ((5.0, 0.3, 0.7), (1.0, 0.3, 0.7), False),
    "ends one ulp inside a face": ((5.0, 0.3, 0.7), (math.nextafter(1.0, 0.0), 0.3, 0.7), True),
    "along a face": ((1.0, -5.0, 0.0), (1.0, 5.0, 0.0), False),
    "along an edge": ((1.0, 2.0, -9.0), (1.0, 2.0, 9.0), False),
    "through an edge, diagonally outside": ((0.0, 3.0, 0.0), (2.0, 1.0, 0.0), False),
    "through a corner only": ((0.0, 3.0, 4.0), (2.0, 1.0, 2.0), False),
    "through an edge, inward": ((0.0, 3.0, 0.0), (2.0, 1.0 - 2**-40, 0.0), True),
    "cuts a corner": ((0.0, 3.0, 0.0), (2.0, 0.9, 0.0), True),
    "from a face outward": ((-1.0, 0.0, 0.0), (-7.0, 0.1, 0.2), False),
    "grazing an edge at a third": ((0.75, 2.375, 0.0), (1.5, 1.25, 0.0), False),
}


@pytest.mark.parametrize("case", BOX_CASES)
def test_box_surface_cases(case: str) -> None:
    """Legs on a box's faces, edges and corners are clear; just inside they enter."""
    p, q, expected = BOX_CASES[case]
    assert enters(BOX, p, q) == expected


SCALE_LENGTHS = [1e-3, 1.0, 1e3, 1e6, 2e6, 1e8, 2e8]
SCALE_RADII = [1e-3, 1.0, 100.0]


@pytest.mark.parametrize("length", SCALE_LENGTHS)
@pytest.mark.parametrize("radius", SCALE_RADII)
def test_legs_of_every_scale_against_zones_of_every_size(length: float, radius: float) -> None:
    """A leg of any length through the centre of a small zone enters it, the same leg moved
    off by the radius (tangent) does not, nor does it beyond."""
    centre = (1234.5, -678.25, 90.0)
    half = length / 2.0
    for zone in (
        Sphere(*centre, radius=radius),
        Cylinder(centre[0], centre[1], radius),
        Box(*(c - radius for c in centre), *(c + radius for c in centre)),
    ):
        through = (
            (centre[0] - half, centre[1], centre[2]),
            (centre[0] + half, centre[1], centre[2]),
        )
        assert enters(zone, *through), (zone, length)
        for off in (radius, radius * 1.5):
            y = centre[1] + off
            if y - centre[1] != off:
                continue  # not exactly representable: no exact tangent at this scale
            clear = ((centre[0] - half, y, centre[2]), (centre[0] + half, y, centre[2]))
            assert not enters(zone, *clear), (zone, length, off)


@pytest.mark.parametrize("length", [2e6, 2e8])
@pytest.mark.parametrize("radius", [1e-3, 1.0])
def test_the_index_keeps_a_tiny_zone_on_a_long_leg(length: float, radius: float) -> None:
    """Among many zones, a long leg through the centre of a tiny one is found blocked by it
    (the prefilter drops no true hit), and a parallel leg at the radius is clear."""
    xs = np.linspace(-0.4, 0.4, 41) * length
    zones = [Sphere(x, 0.0, 0.0, radius) for x in xs[::2]]
    zones += [Cylinder(x, 0.0, radius) for x in xs[1::2]]
    index = ZoneSet(tuple(zones))
    half = length / 2.0
    p = np.array([[-half, 0.0, 0.0], [-half, radius, 0.0], [0.0, -half, 0.0]])
    q = np.array([[half, 0.0, 0.0], [half, radius, 0.0], [0.0, half, 0.0]])
    assert index.first_blocking(p, q).tolist() == [0, -1, 10]


def test_the_filter_agrees_with_the_rationals_near_every_surface() -> None:
    """On legs built a few ulps around exact surface contacts, and on random legs, every
    vectorised answer is the exact one: the filter never decides a pair wrongly."""
    rng = np.random.default_rng(7)
    for shape, cases in CASES.items():
        ps, qs, rows = [], [], []
        for seed in range(60):
            _, zone, centre, s, n = cases(seed)
            for _ in range(5):
                p = s + outward(rng, n) * rng.choice([-1.0, 1.0])
                q = s + rng.integers(-4, 5, size=3) * np.spacing(np.abs(s) + 1.0)
                ps.append(p), qs.append(q), rows.append(zone_row(zone))
                ps.append(q), qs.append(2 * q - p), rows.append(zone_row(zone))
        p, q, z = np.array(ps), np.array(qs), np.array(rows)
        want = [EXACT[shape](a.tolist(), b.tolist(), c.tolist()) for a, b, c in zip(p, q, z)]
        assert TESTS[shape](p, q, z).tolist() == want  # all at once
        one = [TESTS[shape](p[i : i + 1], q[i : i + 1], z[i : i + 1])[0] for i in range(len(p))]
        assert one == want  # one by one, on Python floats
        assert 0 < sum(want) < len(want)
    p, q = rng.uniform(-3.0, 3.0, (2000, 3)), rng.uniform(-3.0, 3.0, (2000, 3))
    p[::3, 0] = BOX.xmax  # a third start on a face
    q[::5, 1] = BOX.ymin  # a fifth end on one
    z = np.broadcast_to(np.array(zone_row(BOX)), (2000, 6))
    want = [box_exact(a.tolist(), b.tolist(), c.tolist()) for a, b, c in zip(p, q, z)]
    assert segments_boxes(p, q, z).tolist() == want
    assert [
        segments_boxes(p[i : i + 1], q[i : i + 1], z[i : i + 1])[0] for i in range(2000)
    ] == want


def test_points_on_the_surface_are_not_inside() -> None:
    """``contains`` is exact: a surface point is outside, one ulp toward the centre inside."""
    for seed in range(40):
        for cases in CASES.values():
            _, zone, centre, s, n = cases(seed)
            assert not zone.contains(s)
            axis = int(np.flatnonzero(n)[0])
            assert zone.contains(just_inside(s, n, axis))
    assert not point_in_zone("box", [1.0, 0.0, 0.0], list(zone_row(BOX)))


def test_the_largest_accepted_numbers_give_no_warning() -> None:
    """Zones and legs at the edge of the accepted coordinates are decided exactly and without
    a numpy warning (no square overflows)."""
    big = 1e9
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        for zone, inside in (
            (Sphere(big, -big, big, big), (big, -big, big)),
            (Cylinder(-big, big, big, bottom=-big, top=big), (-big, big, 0.0)),
            (Box(-big, -big, -big, big, big, big), (0.0, 0.0, 0.0)),
        ):
            far = (-big, -big, -big), (big, big, big)
            enters(zone, *far)  # agrees with the rationals
            assert enters(zone, far[0], inside)
            assert not enters(zone, (big, big, big), (big, big, big))


@pytest.mark.parametrize(
    ("make", "field"),
    [
        (lambda: Sphere(5e159, 0.0, 0.0, 1.0), "x"),
        (lambda: Sphere(0.0, 0.0, 0.0, 1e160), "radius"),
        (lambda: Cylinder(0.0, 0.0, 1.0, bottom=-2e9), "bottom"),
        (lambda: Box(0.0, 0.0, 0.0, 1.0, 1.0, 1e10), "zmax"),
    ],
)
def test_numbers_beyond_the_accepted_coordinates_are_refused(make, field: str) -> None:
    """A zone number beyond the accepted coordinates (whose squares the filter could not
    bound) is refused, naming the field."""
    with pytest.raises(ValueError, match=f"field '{field}': outside the accepted coordinates"):
        make()
