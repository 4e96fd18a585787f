"""No-fly zones in Problems 1 and 3: every exact method gives the brute-force front of the
zoned instance (every simple path the checker accepts), grazing a zone is allowed, the exact
methods agree with each other on generated instances with zones, and every path any method
returns, the heuristics' included, passes the checker."""

from __future__ import annotations

import functools
from itertools import product

import numpy as np
import pytest

from uavplan.model import Instance, Reliability, check, load
from uavplan.model.formulation import FORMULATIONS
from uavplan.model.generator import generate
from uavplan.model.zones import Box, Cylinder, Sphere
from uavplan.solvers import BACKENDS, Status, solve
from uavplan.solvers.tolerance import same_length

import oracle
from helpers import E, S, make_instance, random_instance
from milp_checks import installed

REL = Reliability(0.8, 5.0)
SEEDS = (1, 2, 6, 7)
"""Seeds of the small zoned instances whose front is not empty."""
EMPTY = (4, 9)
"""Seeds of small zoned instances that the zones leave with no feasible path."""


def corner_box(inst: Instance, path, w: float = 2500.0) -> Box:
    """A box with one corner exactly at a middle point j of ``path``, in an octant of j that
    neither leg at j points into: both legs touch it at j only (allowed), and any box pushed
    a hair towards j would hold j and block both."""
    rows = [inst.row_of(p) for p in path]
    k = len(rows) // 2
    before, j, after = rows[k - 1], rows[k], rows[k + 1]
    c = inst.coords
    used = {tuple(np.sign(c[x] - c[j]).astype(int)) for x in (before, after)}
    s = next(s for s in product((1, -1), repeat=3) if s not in used)
    far = c[j] + np.array(s) * w
    return Box(*np.minimum(c[j], far), *np.maximum(c[j], far), name="corner")


def scattered(inst: Instance, seed: int, count: int) -> list:
    """``count`` zones of every shape near the line AB, none holding A or B."""
    rng = np.random.default_rng([seed, 17])
    a, b = inst.coords[inst.start], inst.coords[inst.end]
    out: list = []
    while len(out) < count:
        cx, cy = rng.uniform(5000, 35000), 20000 + rng.uniform(-6000, 6000)
        cz, r = rng.uniform(0, 10000), rng.uniform(1000, 3000)
        zone = (
            Sphere(cx, cy, cz, r),
            Cylinder(cx, cy, r),
            Box(cx - r, cy - r, cz - r, cx + r, cy + r, cz + r),
        )[int(rng.integers(3))]
        if not zone.contains(a) and not zone.contains(b):
            out.append(zone)
    return out


@functools.cache
def base(seed: int) -> Instance:
    """A small instance (10 correction points, half unreliable) without zones."""
    return random_instance(seed, n=10, size=40_000.0, width=0.3, unreliable=0.5)


@functools.cache
def zoned(seed: int) -> Instance:
    """``base(seed)`` with a box touching its shortest path at one point and four zones
    scattered near AB."""
    shortest = solve(base(seed), "label").front[-1].path
    return base(seed).with_zones(
        [corner_box(base(seed), shortest), *scattered(base(seed), seed, 4)]
    )


@functools.cache
def expected_front(seed: int) -> list[tuple[int, float]]:
    """The brute-force Problem 1 front of ``zoned(seed)``."""
    return oracle.front(zoned(seed))


@functools.cache
def base_front(seed: int) -> list[tuple[int, float]]:
    """The brute-force Problem 1 front of ``base(seed)``, without zones."""
    return oracle.front(base(seed))


@functools.cache
def expected_outcomes(seed: int):
    """The brute-force (probability, corrections, length) of every path of ``zoned(seed)``."""
    return oracle.outcomes(zoned(seed), REL)


def assert_front(result, expected, inst: Instance) -> None:
    """The result is ``expected`` (corrections, lengths to the tolerance), proved, and every
    path on it passes the checker."""
    got = [(p.corrections, p.length) for p in result.front]
    assert [k for k, _ in got] == [k for k, _ in expected]
    assert all(same_length(a, b) for (_, a), (_, b) in zip(got, expected))
    assert result.status is (Status.OPTIMAL if expected else Status.INFEASIBLE)
    for p in result.front:
        assert check(inst, list(p.path)).feasible


@pytest.mark.parametrize(
    ("seed", "changed"), [(1, True), (2, True), (4, True), (6, True), (7, False), (9, True)]
)
def test_the_small_instances_are_shaped_by_their_zones(seed: int, changed: bool) -> None:
    """The zones leave arcs out and (but for one instance) change the brute-force front,
    leaving some instances with no path at all, so that the tests below tell zones honoured
    from zones ignored."""
    assert zoned(seed).arcs.count < base(seed).arcs.count
    assert (expected_front(seed) != base_front(seed)) is changed
    assert bool(expected_front(seed)) is (seed in SEEDS)


@pytest.mark.parametrize("seed", SEEDS + EMPTY)
def test_label_setting_is_the_brute_force_front(seed: int) -> None:
    """Label-setting gives the brute-force front of the zoned instance (empty: infeasible)."""
    assert_front(solve(zoned(seed), "label"), expected_front(seed), zoned(seed))


@pytest.mark.parametrize("formulation", FORMULATIONS)
@pytest.mark.parametrize("seed", SEEDS + EMPTY)
def test_milp_on_highs_is_the_brute_force_front(seed: int, formulation: str) -> None:
    """The MILP in each formulation on HiGHS gives the brute-force front of the zoned
    instance (empty: infeasible)."""
    result = solve(zoned(seed), "milp", backend="highs", formulation=formulation)
    assert_front(result, expected_front(seed), zoned(seed))


@pytest.mark.parametrize(
    ("backend", "formulation"),
    [
        pytest.param(b, f, marks=installed(b), id=f"{b}-{f}")
        for b, f in product(BACKENDS, FORMULATIONS)
    ],
)
@pytest.mark.parametrize("seed", (1, 6))
def test_every_backend_is_the_brute_force_front(seed: int, backend: str, formulation: str):
    """The MILP on every backend in every formulation gives the brute-force front of the
    zoned instance: the zones are honoured by the arc set every model is built on."""
    result = solve(zoned(seed), "milp", backend=backend, formulation=formulation)
    assert_front(result, expected_front(seed), zoned(seed))


@pytest.mark.parametrize("seed", [1, 2, 7, pytest.param(6, marks=pytest.mark.slow)])
def test_grazing_a_zone_is_allowed(seed: int) -> None:
    """A box touching the shortest path at one point leaves that path feasible and the front
    as without it; the same box pushed a hair over the point blocks the path and changes the
    front, in label-setting and the MILP alike."""
    inst, path = base(seed), solve(base(seed), "label").front[-1].path
    box = corner_box(inst, path)
    touching = inst.with_zones([box])
    assert check(touching, list(path)).feasible
    expected = base_front(seed)
    assert oracle.front(touching) == expected
    for method in ("label", "milp"):
        assert_front(solve(touching, method), expected, touching)
    j = inst.coords[inst.row_of(path[len(path) // 2])]
    lo, hi = np.array(box.lo), np.array(box.hi)
    lo, hi = np.where(lo == j, lo - 1e-6, lo), np.where(hi == j, hi + 1e-6, hi)
    over = inst.with_zones([Box(*lo, *hi)])
    assert not check(over, list(path)).feasible
    blocked = oracle.front(over)
    assert blocked != expected
    for method in ("label", "milp"):
        assert_front(solve(over, method), blocked, over)


# ---------------------------------------------------------------------------------------------
# Problem 3 against the brute force


@pytest.mark.parametrize("seed", SEEDS)
def test_problem3_is_the_brute_force(seed: int) -> None:
    """Problem 3 on the zoned instance: the probability-1 front by every method, and the
    likeliest path within a budget by every method, are the brute force's."""
    inst, values = zoned(seed), expected_outcomes(seed)
    certain = oracle.pareto([(k, L) for p, k, L in values if p == 1])
    for method in ("label", "outcome-label", "bnb", "milp"):
        r = solve(inst, method, "prob1", problem=3, reliability=REL)
        assert_front(r, certain, inst)
    budget = min(k for _, k, _ in values)
    best = oracle.most_probable(values, budget)
    assert best is not None
    for method in ("outcome-label", "bnb", "enumerate"):
        r = solve(inst, method, "max-probability", problem=3, reliability=REL, budget=budget)
        (point,) = r.front
        assert point.report.exact_probability == best[0]
        assert point.corrections == best[1] and same_length(point.length, best[2])
        assert check(inst, list(point.path), 3, reliability=REL).feasible


# ---------------------------------------------------------------------------------------------
# Generated instances with zones: the exact methods agree


@functools.cache
def generated(seed: int) -> Instance:
    """A generated 50 km instance (about 155 points) with 25 zones."""
    return generate(50, seed=seed, zones=25, zone_radius=(2000.0, 5000.0))


def pairs(result) -> list[tuple[int, float]]:
    return [(p.corrections, p.length) for p in result.front]


def assert_same_front(a, b) -> None:
    assert [k for k, _ in pairs(a)] == [k for k, _ in pairs(b)]
    assert all(same_length(x, y) for (_, x), (_, y) in zip(pairs(a), pairs(b)))


@pytest.mark.parametrize("seed", range(4))
def test_generated_problem1_methods_agree(seed: int) -> None:
    """On a generated instance with zones every exact Problem 1 method gives label-setting's
    front (the MILP in every formulation on HiGHS, and on SCIP), every path checked."""
    inst = generated(seed)
    assert inst.arcs.count < inst.open_arcs.count
    label = solve(inst, "label")
    assert label.front
    runs = [("highs", f) for f in FORMULATIONS] + [("ortools-scip", "arc-pair")]
    for backend, formulation in runs:
        milp = solve(inst, "milp", backend=backend, formulation=formulation)
        assert milp.status is Status.OPTIMAL
        assert_same_front(milp, label)
    for p in label.front:
        assert check(inst, list(p.path)).feasible


@pytest.mark.parametrize("seed", range(4))
def test_generated_problem3_methods_agree(seed: int) -> None:
    """On a generated instance with zones: the probability-1 front by the all-fail
    label-setting, the outcome labels, the branch and bound and the MILP agree; the
    likeliest path and the trade-off front by the outcome labels and the branch and bound
    (and the enumeration) agree; every path passes the Problem 3 checker."""
    inst = generated(seed)
    kw = {"problem": 3, "reliability": REL}
    fronts = [solve(inst, m, "prob1", **kw) for m in ("label", "outcome-label", "bnb", "milp")]
    for r in fronts:
        assert r.status is Status.OPTIMAL
        assert_same_front(r, fronts[0])
    best = [solve(inst, m, "max-probability", **kw) for m in ("outcome-label", "bnb", "enumerate")]
    trade = [solve(inst, m, "tradeoff", **kw) for m in ("outcome-label", "bnb")]
    for group in (best, trade):
        for r in group:
            assert r.status is Status.OPTIMAL
            assert [(q.report.exact_probability, q.corrections) for q in r.front] == [
                (q.report.exact_probability, q.corrections) for q in group[0].front
            ]
            assert_same_front(r, group[0])
    for r in fronts + best + trade:
        for p in r.front:
            assert check(inst, list(p.path), 3, reliability=REL).feasible


# ---------------------------------------------------------------------------------------------
# Heuristics


HEURISTICS = ("ga", "ga-traditional", "astar", "astar-basic")


@pytest.mark.parametrize("seed", range(6))
def test_heuristics_return_only_feasible_paths(seed: int) -> None:
    """The GAs and both A* variants on instances crowded with zones return only paths the
    checker accepts (before the heuristics tested their own legs, most of these runs returned
    a path through a zone), and none beats the exact front."""
    inst = generate(60, seed=seed, zones=30, zone_radius=(2000.0, 6000.0))
    exact = solve(inst, "label").front
    for method in HEURISTICS:
        options = {"generations": 60} if method.startswith("ga") else {}
        result = solve(inst, method, **options)
        for p in result.front:
            assert check(inst, list(p.path)).feasible
            best = min((q.length for q in exact if q.corrections <= p.corrections), default=None)
            assert best is not None and (p.length >= best or same_length(p.length, best))


def test_the_heuristics_walk_refuses_a_leg_through_a_zone() -> None:
    """The heuristics' error walk scores a chromosome whose leg enters a zone as infeasible,
    and the same chromosome without the zone as the checker does."""
    from uavplan.heuristics.walk import ErrorWalk

    inst = base(1)
    path = solve(inst, "label").front[-1].path
    rows = [inst.row_of(p) for p in path]
    genes = tuple(rows[1:-1])
    assert ErrorWalk(inst).score(genes).feasible
    a, b = inst.coords[rows[0]], inst.coords[rows[1]]
    mid = 0.5 * (a + b)
    blocking = inst.with_zones([Sphere(*mid, 10.0)])
    assert not check(blocking, list(path)).feasible
    walk = ErrorWalk(blocking)
    assert walk.blocked(rows[0], rows[1]) and not walk.score(genes).feasible
    assert walk.open_legs(rows[0], [rows[1], rows[2]]) == [
        False,
        not walk.blocked(rows[0], rows[2]),
    ]


@pytest.mark.parametrize("seed", (1, 2))
def test_heuristic_starts_with_zones(seed: int) -> None:
    """The exact methods started from the heuristics' paths (MILP incumbents, label-setting
    bounds) on an instance crowded with zones give label-setting's front from no start."""
    inst = generate(60, seed=seed, zones=30, zone_radius=(2000.0, 6000.0))
    plain = solve(inst, "label", start="none")
    for method, start in product(("milp", "label"), ("astar", "ga")):
        result = solve(inst, method, start=start)
        assert result.status is Status.OPTIMAL
        assert_same_front(result, plain)


@pytest.mark.parametrize("formulation", FORMULATIONS)
def test_an_exported_model_honours_the_zones(tmp_path, formulation: str) -> None:
    """The MILP written to a file for a zoned instance has a column for no leg that enters a
    zone, and solved from the file gives label-setting's shortest path, which the checker
    accepts."""
    from uavplan.solvers.milp.export import export_model

    from milp_checks import X_NAME, path_from_columns, solve_model_file

    inst = zoned(6)
    path = tmp_path / "m.mps"
    export_model(inst, path, formulation=formulation)
    status, objective, values = solve_model_file(path)
    legs = [X_NAME.match(name) for name in values]
    pairs = {(int(m.group(1)), int(m.group(2))) for m in legs if m is not None}
    arcs = inst.arcs
    assert pairs == set(zip(inst.ids_of(arcs.tails.tolist()), inst.ids_of(arcs.heads.tolist())))
    assert len(pairs) < base(6).arcs.count
    shortest = solve(inst, "label", "min-length").front[0]
    found, left = path_from_columns(values, int(inst.ids[inst.start]))
    assert status == "Optimal" and left == 0 and same_length(objective, shortest.length)
    assert check(inst, found).feasible


# ---------------------------------------------------------------------------------------------
# A leg ending exactly on a surface


A_FAR = (14716.741110468914, -4688.121005667606, -6076.222442523971)
B_ON = (5038.0, 8591.0, -129.0)
ON_B = {
    # 1122² = 528² + 792² + 594²: B is on the sphere; 1105² = 663² + 884²: on the column
    "sphere": Sphere(4510.0, 9383.0, -723.0, 1122.0),
    "column": Cylinder(4375.0, 9475.0, 1105.0),
    "drum": Cylinder(4375.0, 9475.0, 1105.0, bottom=-500.0, top=500.0),
}


@pytest.mark.parametrize("zone", ON_B.values(), ids=ON_B)
def test_a_leg_ending_on_a_surface_is_flown_by_every_method(zone) -> None:
    """A zone whose surface holds B, the leg from A to B coming from outside: the checker,
    label-setting, the MILP and certify all take the direct leg; with A on the far side, so
    that the leg crosses the zone before reaching B, all four find no path."""
    params = load("dataset1").params
    inst = make_instance([(S, *A_FAR), (E, *B_ON)], params).with_zones([zone])
    assert check(inst, [0, 1]).feasible
    expected = [(0, float(np.linalg.norm(np.subtract(B_ON, A_FAR))))]
    assert round(expected[0][1], 4) == 17475.1978
    for method in ("label", "milp", "certify"):
        assert_front(solve(inst, method), expected, inst)
    c = np.array([zone.x, zone.y, getattr(zone, "z", B_ON[2])])
    beyond = tuple(2.0 * c - np.array(B_ON))  # B's mirror through the centre: across the zone
    crossing = make_instance([(S, *beyond), (E, *B_ON)], params).with_zones([zone])
    assert not check(crossing, [0, 1]).feasible
    for method in ("label", "milp", "certify"):
        assert_front(solve(crossing, method), [], crossing)
