"""Tests of Problem 2 with no-fly zones: the relaxation, the flown-leg test, both exact routes
against the brute force, both routes against each other, and the heuristics under turning."""

import math

import numpy as np
import pytest

from uavplan.heuristics.run import run_heuristic
from uavplan.model import Instance, Kind, Parameters, Turning, check, generate, reachability_issue
from uavplan.model.flown_leg import turn_leg
from uavplan.model.zones import Box, Cylinder, Sphere
from uavplan.solvers import Status, read_certificate, solve, turning_front, verify
from uavplan.solvers.turning.milp import _flown_prefix
from uavplan.solvers.turning.zones import blocked_however_flown, core, relaxation_of

import oracle
from helpers import make_instance, random_instance
from turnings import assert_same_front, pairs

FREE = Turning(radius=3000.0)
SET = Turning(radius=3000.0, heading=(0.0, -1.0, 0.0))
PAPER = Turning(radius=200.0, model="paper")


def small(seed: int) -> Instance:
    """A 15-point instance in a narrow band: several paths, few enough for the oracle."""
    return random_instance(seed, n=13, size=40_000.0, width=0.3)


def legs_of(inst: Instance, rows: list[int], turning: Turning):
    """(P, heading before, Q, flown leg) of each leg of ``rows`` under ``turning``."""
    heading, out = turning.heading, []
    for a, b in zip(rows, rows[1:]):
        p, q = inst.coords[a], inst.coords[b]
        leg = turn_leg(tuple(p), heading, tuple(q), turning.radius)
        out.append((p, heading, q, leg))
        heading = leg.heading
    return out


def arc_points(p, u, leg, radius: float, n: int = 4001) -> np.ndarray:
    """Points of the turning arc of ``leg`` (just P when it does not turn)."""
    if leg.centre is None or leg.arc == 0.0:
        return p[None, :]
    e2 = (np.asarray(leg.centre) - p) / radius
    s = np.linspace(0.0, leg.angle, n)[:, None]
    return p + np.sin(s) * radius * np.asarray(u) + (1.0 - np.cos(s)) * radius * e2


def to_segment(c, a, b) -> float:
    """Distance from point ``c`` to the segment from ``a`` to ``b``."""
    d = b - a
    t = min(max(float((c - a) @ d) / float(d @ d), 0.0), 1.0)
    return float(np.linalg.norm(c - (a + t * d)))


def to_flown(c, p, u, q, leg, radius: float) -> float:
    """A lower bound on the distance from ``c`` to the flown leg (arc sampled finely)."""
    arc = arc_points(p, u, leg, radius)
    step = leg.arc / max(arc.shape[0] - 1, 1)
    on_arc = float(np.linalg.norm(arc - c, axis=1).min()) - step
    return min(on_arc, to_segment(c, arc[-1], q))


def shape(kind: str, c, size: float):
    """A zone of ``kind`` holding the ball of radius ``size / 2`` around ``c``, inside the
    ball of radius ``size``."""
    x, y, z = (float(v) for v in c)
    if kind == "sphere":
        return Sphere(x, y, z, size)
    if kind == "cylinder":
        return Cylinder(x, y, 0.7 * size, z - 0.7 * size, z + 0.7 * size)
    h = 0.5 * size
    return Box(x - h, y - h, z - h, x + h, y + h, z + h)


def turned_leg(inst: Instance, turning: Turning):
    """The leg with the longest arc on the shortest zone-free Problem 2 path."""
    rows = min(turning_front(inst, turning).points, key=lambda p: p.length).rows
    legs = legs_of(inst, rows, turning)
    return max(legs, key=lambda leg: leg[3].arc)


def arc_zone(inst: Instance, turning: Turning, kind: str):
    """A zone on the turning arc of a leg of the optimum, clear of its chord."""
    p, u, q, leg = turned_leg(inst, turning)
    assert leg.arc > 0.0
    c = arc_points(p, u, leg, turning.radius)[2000]
    return shape(kind, c, 0.4 * to_segment(c, p, q)), (p, u, q)


def chord_zone(inst: Instance, turning: Turning, kind: str):
    """A zone on the chord of a leg of the optimum, clear of what is flown."""
    p, u, q, leg = turned_leg(inst, turning)
    best = max(
        (p + t * (q - p) for t in np.linspace(0.02, 0.98, 97)),
        key=lambda c: to_flown(c, p, u, q, leg, turning.radius),
    )
    gap = to_flown(best, p, u, q, leg, turning.radius)
    assert gap > 1.0
    return shape(kind, best, 0.4 * gap), (p, u, q)


def grazing_zone(inst: Instance, turning: Turning, kind: str):
    """A column (``kind`` cylinder) or a sphere (any other) grazing, from outside, the
    straight part of a leg of the optimum at its midpoint: a micrometre off it, since the
    zone test is exact and the rounding of this construction would put an exact tangent a
    hair either side."""
    p, u, q, leg = turned_leg(inst, turning)
    t = arc_points(p, u, leg, turning.radius)[-1]
    m, d = 0.5 * (t + q), q - t
    n = np.array([-d[1], d[0], 0.0]) / math.hypot(d[0], d[1])
    r = 100.0
    c = m + (r + 1e-6) * n
    if kind != "cylinder":
        return Sphere(float(c[0]), float(c[1]), float(c[2]), r), (p, u, q)
    return Cylinder(float(c[0]), float(c[1]), r, float(c[2]) - r, float(c[2]) + r), (p, u, q)


def blocked(inst: Instance, zone, leg, turning: Turning) -> tuple[bool, bool]:
    """Whether the chord and the flown leg enter ``zone``."""
    zs = inst.with_zones([zone]).zone_set
    p, u, q = leg
    chord = bool(zs.first_blocking(p, q)[0] >= 0)
    flown = zs.first_blocking_flown(p, u, q, turning.radius, turning.model) >= 0
    return chord, flown


def assert_routes_equal_brute_force(
    inst: Instance, turning: Turning, methods: tuple[str, ...] = ("label", "milp")
) -> None:
    """The label route and the MILP route both end with the oracle's front."""
    expected = oracle.front(inst, turning)
    for method in methods:
        res = solve(inst, method, problem=2, turning=turning)
        assert res.status is (Status.OPTIMAL if expected else Status.INFEASIBLE), method
        assert_same_front(pairs(res.front), expected)
        for p in res.front:
            assert check(inst, p.path, problem=2, turning=turning).feasible


# (seed, turning, zone shape) per kind of zone. A zone can leave the band between the Problem 1
# and Problem 2 optima so wide that the MILP route, one solve per sequence, takes minutes
# (a set heading on seeds 2 to 6, or on seed 11 with a sphere, with a zone on the arc); these
# cases keep it to seconds.
ON_ARC = [(2, FREE, "box"), (3, FREE, "sphere"), (4, FREE, "cylinder"), (11, FREE, "box"),
          (11, SET, "box")]  # fmt: skip
ON_CHORD = [(2, FREE, "sphere"), (3, FREE, "box"), (5, SET, "sphere"), (6, SET, "cylinder"),
            (11, FREE, "box"), (11, SET, "sphere")]  # fmt: skip
GRAZING = [(2, FREE, "cylinder"), (3, FREE, "sphere"), (5, SET, "cylinder"), (6, SET, "sphere"),
           (11, FREE, "sphere"), (11, SET, "cylinder")]  # fmt: skip


def ids(cases) -> list[str]:
    """Test ids: seed, free or set heading, zone shape."""
    return [f"{s}-{'free' if t.heading is None else 'set'}-{k}" for s, t, k in cases]


@pytest.mark.parametrize(("seed", "turning", "kind"), ON_ARC, ids=ids(ON_ARC))
def test_zone_on_the_arc_clear_of_the_chord(seed, turning, kind):
    """A zone the turning arc enters and the chord misses: both routes drop the leg, as the
    brute force over every path does."""
    inst = small(seed)
    zone, leg = arc_zone(inst, turning, kind)
    assert blocked(inst, zone, leg, turning) == (False, True)
    zoned = inst.with_zones([zone])
    assert_routes_equal_brute_force(zoned, turning)
    assert oracle.front(zoned, turning) != oracle.front(inst, turning)


@pytest.mark.parametrize(("seed", "turning", "kind"), ON_CHORD, ids=ids(ON_CHORD))
def test_zone_on_the_chord_clear_of_the_flight(seed, turning, kind):
    """A zone the chord enters and the flown leg skirts: both routes keep the leg (the
    zone-filtered arcs would lose it), as the brute force does."""
    inst = small(seed)
    zone, leg = chord_zone(inst, turning, kind)
    assert blocked(inst, zone, leg, turning) == (True, False)
    zoned = inst.with_zones([zone])
    assert_routes_equal_brute_force(zoned, turning)
    assert oracle.front(zoned, turning) == oracle.front(inst, turning)


@pytest.mark.parametrize(("seed", "turning", "kind"), GRAZING, ids=ids(GRAZING))
def test_zone_grazing_the_flight(seed, turning, kind):
    """A zone touching the straight part of a flown leg: both routes decide it as the
    checker does, with the brute force's front."""
    inst = small(seed)
    zone, _ = grazing_zone(inst, turning, kind)
    assert_routes_equal_brute_force(inst.with_zones([zone]), turning)


# The paper's model widens the band between the optima, which the MILP route lists sequence by
# sequence: on the 15-point instances it takes minutes with or without zones, so it runs on
# 10-point ones (seconds each); the label route runs on both.
PAPER_ROUTES = [
    *((seed, ("label",), 13) for seed in (2, 6, 11)),
    *((seed, ("label", "milp"), 8) for seed in (6, 8)),
]


@pytest.mark.parametrize(("seed", "methods", "inner"), PAPER_ROUTES)
def test_paper_model_tests_the_chord(seed, methods, inner):
    """Under the paper's model a zone on a chord of the optimum blocks that leg, and one
    grazing a chord does not: each route gives the brute force's front."""
    inst = random_instance(seed, n=inner, size=40_000.0, width=0.3)
    raw = turning_front(inst, PAPER)
    if not raw.points:
        pytest.skip("nothing flies under the paper's model here")
    rows = min(raw.points, key=lambda p: p.length).rows
    a, b = rows[len(rows) // 2 - 1], rows[len(rows) // 2]
    p, q = inst.coords[a], inst.coords[b]
    m = 0.5 * (p + q)
    on_chord = Sphere(float(m[0]), float(m[1]), float(m[2]), 50.0)
    d = q - p
    n = np.array([-d[1], d[0], 0.0]) / math.hypot(d[0], d[1])
    c = m + 80.0 * n
    grazing = Cylinder(float(c[0]), float(c[1]), 80.0)
    zoned = inst.with_zones([on_chord, grazing])
    assert zoned.zone_set.first_blocking_flown(p, (1.0, 0.0, 0.0), q, 200.0, "paper") == 0
    assert relaxation_of(zoned, PAPER) is zoned
    assert_routes_equal_brute_force(zoned, PAPER, methods)


def test_core_lies_inside_the_zone_by_its_shrink():
    """A zone's core is the zone shrunk on every side, or nothing when too small."""
    assert core(Sphere(0, 0, 0, 10.0), 4.0) == Sphere(0, 0, 0, 6.0)
    assert core(Sphere(0, 0, 0, 10.0), 10.0) is None
    assert core(Cylinder(0, 0, 10.0, bottom=0.0), 4.0) == Cylinder(0, 0, 6.0, 4.0, math.inf)
    assert core(Cylinder(0, 0, 10.0, 0.0, 8.0), 4.0) is None
    assert core(Box(0, 0, 0, 10, 20, 30), 4.0) == Box(4, 4, 4, 6, 16, 26)
    assert core(Box(0, 0, 0, 10, 20, 30), 5.0) is None


def test_relaxation_keeps_the_points_and_only_the_cores():
    """Without zones, or under the paper's model, the instance is its own relaxation; under
    the geometric model it is the same points with the cores, built once."""
    inst = small(2)
    assert relaxation_of(inst, FREE) is inst
    big = Sphere(20_000.0, 20_000.0, 5000.0, 7000.0)
    small_zone = Sphere(10_000.0, 20_000.0, 5000.0, 500.0)
    zoned = inst.with_zones([big, small_zone])
    relaxed = relaxation_of(zoned, FREE)
    assert relaxed is relaxation_of(zoned, FREE)
    assert relaxed.zones == (core(big, 2 * 3000.0 + 1e-6 * (40_000.0 + 3000.0)),)
    assert np.array_equal(relaxed.coords, inst.coords) and relaxed.params == inst.params
    assert relaxation_of(zoned, PAPER) is zoned


def detour() -> tuple[Instance, Turning]:
    """A, V, B on a line, a heading north at A and a sphere on the chords A-V and A-B that
    the turns north of them pass by: both paths fly, though every chord from A enters it."""
    points = [(Kind.START, 0, 0, 0), (Kind.VERTICAL, 10_000, 0, 0), (Kind.END, 20_000, 0, 0)]
    params = Parameters(alpha1=20, alpha2=20, beta1=20, beta2=20, theta=30, delta=0.001)
    inst = make_instance(points, params).with_zones([Sphere(2000.0, -500.0, 0.0, 1000.0)])
    return inst, Turning(radius=3000.0, heading=(0.0, 1.0, 0.0))


def test_a_blocked_chord_does_not_make_problem_2_unreachable(tmp_path):
    """Every chord chain from A to B enters a zone, yet the flown path is clear: Problem 2 is
    solved (not declared unreachable) by both routes and by certify, whose certificate
    verifies; Problem 1 is unreachable."""
    inst, turning = detour()
    assert reachability_issue(inst) is not None
    assert solve(inst).status is Status.INFEASIBLE
    assert len(oracle.every_path(inst, turning)) == 2
    assert_routes_equal_brute_force(inst, turning)
    target = tmp_path / "c.json"
    res = solve(inst, "certify", problem=2, turning=turning, certificate=target)
    assert res.status is Status.OPTIMAL
    assert_same_front(pairs(res.front), oracle.front(inst, turning))
    assert verify(read_certificate(target), inst, resolve=True).holds


def test_a_blocked_flight_is_infeasible_not_unreachable():
    """A zone on the flown turn of the only path: no path, found by the search (infeasible
    with the routes' reason), not by the reachability test."""
    inst, turning = detour()
    inst = inst.with_zones([Sphere(1000.0, 2000.0, 0.0, 600.0)])
    assert oracle.every_path(inst, turning) == []
    for method in ("label", "milp"):
        res = solve(inst, method, problem=2, turning=turning)
        assert res.status is Status.INFEASIBLE
        assert "impossible under these thresholds" not in (res.reason or "")


def test_no_zones_no_change():
    """Without zones the routes run exactly as before: the zone test is never built."""
    inst = small(11)
    raw = turning_front(inst, SET)
    assert raw.stats.zone_blocked == 0
    assert_same_front(pairs(raw.points), oracle.front(inst, SET))


GENERATED = [(3, 25, 30), (5, 30, 30), (0, 40, 30), (2, 40, 30), (3, 40, 30)]
"""(seed, area in km, zones): instances whose Problem 2 front the zones change."""


@pytest.mark.slow
@pytest.mark.parametrize(("seed", "area", "zones"), GENERATED)
def test_routes_agree_on_generated_instances(seed, area, zones):
    """On generated instances with zones the label and MILP routes give one front, every
    path of which the checker accepts."""
    inst = generate(area, seed=seed, zones=zones, zone_radius=(300.0, 1500.0))
    turning = Turning(radius=inst.params.turning_radius)
    label = solve(inst, "label", problem=2, turning=turning)
    milp = solve(inst, "milp", problem=2, turning=turning)
    assert label.status is milp.status
    assert label.status in (Status.OPTIMAL, Status.INFEASIBLE)
    assert_same_front(pairs(label.front), pairs(milp.front))
    # The zones are in the way of some flown legs: the search drops them, or the relaxation
    # already left out those that every flight enters.
    relaxed = relaxation_of(inst, turning).arcs.count
    assert label.stats["zone_blocked"] > 0 or relaxed < inst.open_arcs.count
    for p in [*label.front, *milp.front]:
        assert check(inst, p.path, problem=2, turning=turning).feasible


@pytest.mark.parametrize("method", ["astar", "astar-basic", "ga", "ga-traditional"])
@pytest.mark.parametrize("turning", [FREE, SET, PAPER], ids=["free", "set", "paper"])
@pytest.mark.parametrize("seed", [2, 6, 11])
def test_heuristics_under_turning_return_only_paths_that_fly(seed, turning, method):
    """Under turning with zones across the optimum, a heuristic's path (if any) passes the
    Problem 2 checker, zones included."""
    inst = small(seed)
    kind = "sphere" if turning.model == "paper" else "cylinder"
    zone, _ = (arc_zone if turning.model == "geometric" else chord_zone_paper)(inst, turning, kind)
    zoned = inst.with_zones([zone])
    res = run_heuristic(zoned, method, turning=turning, generations=30, population=20)
    if seed == 11 and turning.model == "geometric":
        assert res.point is not None  # here every heuristic finds a path around the zone
    if res.point is not None:
        assert check(zoned, res.point.path, problem=2, turning=turning).feasible


def chord_zone_paper(inst: Instance, turning: Turning, kind: str):
    """A sphere at the midpoint of the middle chord of the paper-model optimum (or of the
    segment A-B when nothing flies)."""
    raw = turning_front(inst, turning)
    rows = min(raw.points, key=lambda p: p.length).rows if raw.points else [inst.start, inst.end]
    a, b = rows[len(rows) // 2 - 1], rows[len(rows) // 2]
    m = 0.5 * (inst.coords[a] + inst.coords[b])
    return Sphere(float(m[0]), float(m[1]), float(m[2]), 300.0), None


def small_zones(inst: Instance, turning: Turning, seed: int, count: int = 4) -> Instance:
    """``inst`` with ``count`` zones of every shape, each smaller than 2R (so without a
    core), centred on the chords of the Problem 1 optimum's legs, most of them near a leg's
    head, where the tapered cores reach."""
    rng = np.random.default_rng(seed)
    rows = min(turning_front(inst, turning).points, key=lambda p: p.length).rows
    kinds, zones = ("sphere", "cylinder", "box"), []
    for i in range(count):
        a = int(rng.integers(0, len(rows) - 1))
        p, q = inst.coords[rows[a]], inst.coords[rows[a + 1]]
        t = rng.uniform(0.55, 0.95)
        c = p + t * (q - p)
        zones.append(shape(kinds[i % 3], c, rng.uniform(0.1, 0.45) * 2 * turning.radius))
    ends = (tuple(inst.coords[inst.start]), tuple(inst.coords[inst.end]))
    return inst.with_zones([z for z in zones if not any(z.contains(e) for e in ends)])


@pytest.mark.parametrize("seed", [2, 3, 5])
@pytest.mark.parametrize("turning", [FREE, SET], ids=["free", "set"])
def test_tapered_cores_drop_only_legs_every_flight_enters(seed, turning):
    """Every arc the relaxation leaves out for the zones smaller than 2R enters a zone
    whatever the heading it is flown from (free heading: the first leg, flown straight)."""
    inst = small(seed)
    zoned = small_zones(inst, turning, seed)
    arcs = zoned.open_arcs
    gone = blocked_however_flown(zoned, turning, arcs, 1e-3)
    assert gone.any()
    assert not relaxation_of(zoned, turning).zones  # no zone has a core: only tapers remove
    assert relaxation_of(zoned, turning).arcs.count == arcs.count - int(gone.sum())
    rng = np.random.default_rng(seed)
    headings = rng.normal(size=(40, 3))
    headings /= np.linalg.norm(headings, axis=1)[:, None]
    zs, coords = zoned.zone_set, zoned.coords
    for j in np.flatnonzero(gone).tolist():
        a, b = int(arcs.tails[j]), int(arcs.heads[j])
        p, q = coords[a], coords[b]
        if a == zoned.start and turning.heading is None:
            assert zs.first_blocking_flown(p, None, q, turning.radius, "geometric") >= 0
            continue
        back = tuple(float(c) for c in (p - q) / np.linalg.norm(p - q))
        for u in [*map(tuple, headings.tolist()), back]:
            assert zs.first_blocking_flown(p, u, q, turning.radius, "geometric") >= 0


@pytest.mark.parametrize("seed", [2, 3, 5, 6])
@pytest.mark.parametrize("turning", [FREE, SET], ids=["free", "set"])
def test_zones_smaller_than_2r_both_routes_equal_brute_force(seed, turning):
    """With zones too small for a core on the optimum's chords (the tapered cores and the
    MILP route's prefix cuts at work), both routes give the brute force's front."""
    zoned = small_zones(small(seed), turning, seed)
    assert_routes_equal_brute_force(zoned, turning)


def test_prefix_cut_ends_at_the_first_broken_leg():
    """The MILP route's no-good cut keeps the sequence up to the head of its first leg that
    breaks a rule, and the whole sequence when none does."""
    inst, turning = detour()
    rows = [inst.start, 1, inst.end]
    fine = check(inst, inst.ids_of(rows), problem=2, turning=turning)
    assert fine.feasible and _flown_prefix(fine) == 3
    blocked_first = inst.with_zones([Sphere(1000.0, 2000.0, 0.0, 600.0)])
    report = check(blocked_first, blocked_first.ids_of(rows), problem=2, turning=turning)
    assert report.legs[0].violation and _flown_prefix(report) == 2
