"""Tests of what both Problem 2 routes return: the chord relaxation, the solve-level result and
its statuses, the certified data-set fronts, objectives, incumbents and heuristics."""

import functools
import math
import time
from itertools import product

import pytest

from uavplan.heuristics import HEURISTICS, run_heuristic
from uavplan.heuristics.warm import warm_paths
from uavplan.model import OptionError, Parameters, Turning, check
from uavplan.solvers import CheckerRejected, Status, Stop, same_length, solve
from uavplan.solvers.pipeline.task import make_task
from uavplan.solvers.status import solve_status
from uavplan.solvers.turning.front import (
    Relaxation,
    TurningFront,
    TurningPoint,
    TurningStats,
    checked_incumbents,
    turning_result,
)

import oracle
from helpers import E, S, V, make_instance, random_instance
from turnings import TURNINGS, assert_same_front, pairs, turning_id

# The certified Problem 2 fronts under the default turning (radius 200 m, free heading, the
# geometric model): what the label and MILP routes agree on.
FLOWN = {
    "dataset1": [(8, 104876.18202827507), (9, 103563.18628337327)],
    "dataset2": [(12, 109467.71202755353)],
}


# A -> B is 100 m, within theta = 110; with the heading at A pointing away, the turn of radius
# 50 m before the straight flight to B adds about 203 m and breaks theta. V is out of reach.
BACK = [(S, 0, 0, 0), (V, 50, 300, 0), (E, 100, 0, 0)]
BACK_PARAMS = Parameters(alpha1=110, alpha2=110, beta1=110, beta2=110, theta=110, delta=1)
AWAY = Turning(radius=50.0, heading=(-1.0, 0.0, 0.0))


def small(seed):
    """A 12-point instance in a narrow band, small enough for the oracle."""
    return random_instance(seed, n=10, size=40_000.0, width=0.3)


# Seeds whose small instance has a path under every turning of TURNINGS (most have none under
# the paper's model), so that the tests below check points rather than empty fronts.
FEASIBLE_SEEDS = (3, 8, 18)


@functools.cache
def straight_front(seed):
    """The oracle's Problem 1 front of ``small(seed)``, listed once for every turning."""
    return oracle.front(small(seed))


def test_the_relaxation_is_the_problem1_optimum_within_a_budget():
    """L1*(k) is inf below the fewest corrections, then the best length with at most k."""
    relaxed = Relaxation([(3, 50.0), (5, 40.0)])
    assert [relaxed(k) for k in (2, 3, 4, 5, 9)] == [math.inf, 50.0, 50.0, 40.0, 40.0]
    assert relaxed.fewest == 3 and Relaxation([]).fewest == 0
    stats = TurningStats(sequences=[0, 2, 5])
    assert [stats.sequences_upto(k) for k in (0, 1, 2, 7)] == [0, 2, 7, 7]


# The table itself is test_status.py's; here, that the result takes its status from it.
@pytest.mark.parametrize(("stop", "found"), list(product(Stop, (True, False))))
def test_a_route_end_maps_to_its_status_by_the_one_rule(stop, found):
    """A front's Stop gives the result's status by solve_status; only a complete one proves."""
    status = solve_status(stop, found)
    inst = make_instance(BACK, BACK_PARAMS)
    points = [TurningPoint(0, 100.0, [0, 2], 100.0, 1)] if found else []
    raw = TurningFront(points, stop, [(0, 100.0)], TurningStats(sequences=[1]), None)
    res = turning_result(inst, make_task(2, "label"), Turning(), raw, time.perf_counter())
    assert res.status is status and res.problem == 2 and res.turning == Turning()
    proved = Status.OPTIMAL if stop.complete else Status.FEASIBLE
    assert [p.status for p in res.front] == [proved] * found
    if status is Status.INFEASIBLE:
        assert "exhaustive: 1 complete sequences examined" in res.reason


@pytest.mark.parametrize("turning", TURNINGS, ids=turning_id)
def test_flown_front_lies_above_the_chord_front(turning):
    """Each Problem 2 point is optimal, flown as checked, and bounded by the oracle's L1*(k)."""
    checked = 0
    for seed in FEASIBLE_SEEDS:
        inst = small(seed)
        chords = Relaxation(straight_front(seed))
        for p in solve(inst, problem=2, turning=turning).front:
            assert p.status is Status.OPTIMAL and p.bound == p.length
            assert p.report.problem == 2 and p.report.turning == turning
            assert same_length(p.lower_bound, chords(p.corrections))
            assert p.length >= p.lower_bound - 1e-9
            checked += 1
    assert checked


def test_certify_agrees_on_dataset2(dataset2):
    """Both routes give data set 2's certified front, 12 corrections, 109467.712 m flown."""
    res = solve(dataset2, "certify", problem=2)
    assert res.status is Status.OPTIMAL and res.proved_by(res.front[0]) == ["label", "milp"]
    assert_same_front(pairs(res.front), FLOWN["dataset2"])
    # What both report alike is lifted; each method's own counters stay under its name.
    assert res.stats["candidate_arcs"] == dataset2.arcs.count
    assert res.stats["label"]["labels"] > 0 and res.stats["milp"]["milp_solves"] > 0


@pytest.mark.slow
def test_certify_agrees_on_dataset1(dataset1):
    """Both routes give data set 1's certified front (the MILP route takes about 35 s)."""
    res = solve(dataset1, "certify", problem=2)
    assert res.status is Status.OPTIMAL
    assert_same_front(pairs(res.front), FLOWN["dataset1"])
    label, milp = res.stats["label"], res.stats["milp"]
    assert [k for k, _ in label["relaxation_front"]] == [k for k, _ in milp["relaxation_front"]]
    assert all(
        same_length(a[1], b[1]) for a, b in zip(label["relaxation_front"], milp["relaxation_front"])
    )


def test_objectives_read_off_the_front(dataset1):
    """min-corrections, min-length and weighted pick the first, last and an Eq. 14 point."""
    front = solve(dataset1, problem=2).front
    first = solve(dataset1, problem=2, objective="min-corrections").front
    last = solve(dataset1, problem=2, objective="min-length").front
    weighted = solve(dataset1, problem=2, objective="weighted", preference=0.5).front
    assert pairs(first) == pairs(front[:1]) and pairs(last) == pairs(front[-1:])
    assert len(weighted) == 1 and pairs(weighted)[0] in pairs(front)


def test_turning_can_make_a_feasible_instance_infeasible():
    """Infeasible under turning is reported as such, with the reason, though Problem 1 is not."""
    inst = make_instance(BACK, BACK_PARAMS)
    assert solve(inst).front
    res = solve(inst, problem=2, turning=AWAY)
    assert res.status is Status.INFEASIBLE and not res.front
    assert "stays within the limits when flown under turning" in res.reason
    none = solve(make_instance(BACK, Parameters(1, 1, 1, 1, 1, 1)), problem=2)
    assert none.status is Status.INFEASIBLE and not none.front


@pytest.mark.parametrize("method", ["label", "milp"])
def test_heuristic_incumbents_leave_the_front_unchanged(dataset2, method):
    """A*'s Problem 2 paths as upper bounds change nothing in the certified front."""
    turning = Turning()
    paths = warm_paths(dataset2, "astar", turning=turning)
    assert paths
    res = solve(dataset2, method, problem=2, turning=turning, incumbents=paths)
    assert res.status is Status.OPTIMAL
    assert_same_front(pairs(res.front), FLOWN["dataset2"])


@pytest.mark.parametrize("method", ["label", "milp"])
def test_an_incumbent_that_does_not_fly_is_bad_input(method):
    """A given path infeasible under turning is an incumbents OptionError, not a bug."""
    inst = make_instance(BACK, BACK_PARAMS)
    with pytest.raises(OptionError, match=r"^incumbents: path \[0, 2\] is infeasible"):
        solve(inst, method, problem=2, turning=AWAY, incumbents=[[0, 2]])


def test_a_route_handed_a_path_that_does_not_fly_is_a_bug():
    """Past the pipeline, a row sequence that fails the Problem 2 checker is CheckerRejected."""
    inst = make_instance(BACK, BACK_PARAMS)
    assert checked_incumbents(inst, Turning(), [[0, 2]])[0].feasible
    with pytest.raises(CheckerRejected, match="infeasible under turning"):
        checked_incumbents(inst, AWAY, [[0, 2]])


# The Problem 1 case belongs with certify's tests; it stays beside Problem 2's so that neither
# is lost in the move.
@pytest.mark.parametrize("problem", [1, 2])
def test_certify_cut_short_claims_one_proof_only(dataset1, problem):
    """When the MILP runs out of time in certify, the front is label's, proved by label alone.
    (arc-flow: with arc-pair the MILP may prove either front within the limit.)"""
    res = solve(dataset1, "certify", time_limit=2.0, problem=problem, formulation="arc-flow")
    assert res.status is Status.TIME_LIMIT and res.method == "label"
    assert "proved by label alone" in res.reason
    assert res.front and all(res.proved_by(p) == ["label"] for p in res.front)


@pytest.mark.parametrize("method", HEURISTICS)
@pytest.mark.parametrize("model", ["geometric", "paper"])
def test_heuristics_fly_problem2_and_never_beat_its_front(method, model):
    """Every heuristic path passes the Problem 2 checker and is no shorter than the front."""
    turning = Turning(radius=1000.0 if model == "geometric" else 200.0, model=model)
    flown = 0
    # Denser instances: on these seeds every heuristic finds a path under each model (under
    # the paper's, the GAs on one and the A*s on the other).
    for seed in (3, 4):
        inst = random_instance(seed, n=10, size=30_000.0, width=0.3)
        front = solve(inst, problem=2, turning=turning).front
        res = run_heuristic(inst, method, generations=40, turning=turning)
        if res.point is None:
            continue
        assert check(inst, list(res.point.path), problem=2, turning=turning).feasible
        within = [p.length for p in front if p.corrections <= res.point.corrections]
        assert within and res.point.length >= min(within) - 1e-6
        flown += 1
    assert flown
