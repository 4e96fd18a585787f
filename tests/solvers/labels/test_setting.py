"""Tests of label-setting: cases solved on paper, elementarity, the known fronts, brute force,
bounds, objectives and time limits."""

import itertools
import math

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from numpy.testing import assert_allclose

from uavplan.model import Parameters, check, generate
from uavplan.solvers import CheckerRejected, Status, enumerate_paths, label_front, solve
from uavplan.solvers.labels.setting import beam_paths

import oracle
from helpers import E, H, S, V, make_instance, random_instance
from known import KNOWN_FRONTS

EQUAL = Parameters(alpha1=10, alpha2=10, beta1=10, beta2=10, theta=10, delta=1)


def test_two_corrections_on_a_line():
    """A -> V(5) -> H(10) -> B(14): one correction cannot clear both errors, two can.

    On paper: direct A -> B has errors 14; A -> V -> B reaches B with h = 14; the decoy H2 is
    too far for v at H2 (5.83 + 5 > 10). A -> V -> H -> B arrives with (9, 4): length 14.
    """
    inst = make_instance(
        [(S, 0, 0, 0), (V, 5, 0, 0), (H, 10, 0, 0), (H, 10, 3, 0), (E, 14, 0, 0)], EQUAL
    )
    front = label_front(inst)
    assert front.complete
    assert [(k, L, rows) for k, L, rows in front.points] == [(2, 14.0, [0, 1, 2, 4])]


# A point may pay off twice in the relaxation: A -> V1 -> H1 -> V1 -> B is 31 long and
# meets every limit, but repeats V1. The elementary optimum detours through V2 instead.
CYCLE = [(S, 0, 0, 0), (V, 10, 0, 0), (H, 10, 8, 0), (V, 16.6, 6.56, 0), (E, 15, 0, 0)]
CYCLE_PARAMS = Parameters(alpha1=20, alpha2=12, beta1=10, beta2=20, theta=14, delta=1)


def test_decremental_relaxation_removes_a_profitable_cycle():
    """The relaxation's cycle through V1 is found, V1 made critical, and V2 used instead."""
    inst = make_instance(CYCLE, CYCLE_PARAMS)
    assert check(inst, [0, 1, 2, 1, 4]).violations == ("point 1 is visited more than once",)
    front = label_front(inst)
    expected = 10 + 8 + math.dist((10, 8), (16.6, 6.56)) + math.dist((16.6, 6.56), (15, 0))
    assert [(k, rows) for k, _, rows in front.points] == [(3, [0, 1, 2, 3, 4])]
    assert front.points[0][1] == pytest.approx(expected, rel=1e-12)
    assert front.stats.rounds == 2 and front.stats.critical == [1]
    certified = solve(inst, method="certify").front
    assert [(p.corrections, p.path) for p in certified] == [(3, (0, 1, 2, 3, 4))]


def test_elementary_infeasibility_is_reported():
    """Without V2 only the cycle reaches B, so the instance is infeasible, with a reason."""
    inst = make_instance(CYCLE[:3] + CYCLE[4:], CYCLE_PARAMS)
    assert label_front(inst).points == []
    result = solve(inst, method="certify")
    assert result.status is Status.INFEASIBLE and "no path satisfies" in result.reason


@pytest.mark.parametrize("name", ["dataset1", "dataset2"])
def test_known_fronts_and_paths(name, request):
    """Label-setting gives the data sets' known fronts and their (unique) optimal paths."""
    inst = request.getfixturevalue(name)
    result = solve(inst, "label")
    assert result.status is Status.OPTIMAL and result.method == "label"
    expected = KNOWN_FRONTS[name]
    assert [(p.corrections, list(p.path)) for p in result.front] == [(k, p) for k, _, p in expected]
    assert_allclose([p.length for p in result.front], [L for _, L, _ in expected], rtol=1e-12)
    assert all(p.status is Status.OPTIMAL and p.bound == p.length for p in result.front)


BRUTE_SEEDS = range(10)


@pytest.mark.parametrize("seed", BRUTE_SEEDS)
def test_label_front_equals_brute_force(seed):
    """On 12-point instances the front equals the oracle's exhaustive checked enumeration."""
    inst = random_instance(seed, n=12, size=50_000.0, width=0.3)
    expected = oracle.front(inst)
    got = [(k, L) for k, L, _ in label_front(inst).points]
    assert [k for k, _ in got] == [k for k, _ in expected]
    assert [L for _, L in got] == pytest.approx([L for _, L in expected], rel=1e-12)


def test_brute_force_cases_are_not_trivial():
    """The brute-force instances include infeasible ones and fronts needing 3+ corrections."""
    fronts = [
        label_front(random_instance(s, n=12, size=50_000.0, width=0.3)).points for s in BRUTE_SEEDS
    ]
    assert any(len(f) == 0 for f in fronts)
    assert any(f and f[0][0] >= 3 for f in fronts)


def test_first_only_and_max_corrections(dataset1):
    """Stopping early gives the first front point, and a cap truncates the front."""
    full = label_front(dataset1).points
    assert label_front(dataset1, first_only=True).points == full[:1]
    assert label_front(dataset1, max_corrections=full[0][0]).points == full[:1]
    assert label_front(dataset1, max_corrections=full[0][0] - 1).points == []


@settings(max_examples=60, deadline=None)
@given(st.integers(0, 2**32 - 1), st.integers(8, 30), st.floats(35_000.0, 55_000.0))
def test_every_returned_path_is_feasible_and_the_front_is_consistent(seed, n, size):
    """On random instances every front path passes the checker, lengths fall strictly as
    corrections rise, and no enumerated path beats a front point with no more corrections."""
    inst = random_instance(seed, n=n, size=size, width=0.4)
    front = solve(inst).front
    assert [p.corrections for p in front] == sorted({p.corrections for p in front})
    assert all(a.length > b.length for a, b in itertools.pairwise(front))
    for p in front:
        assert check(inst, p.path).feasible
    if front:
        for rows, length in enumerate_paths(inst, front[0].length):
            k = len(rows) - 2
            best = min((p.length for p in front if p.corrections <= k), default=math.inf)
            assert length >= best - 1e-6


SEEDED = Parameters(alpha1=25, alpha2=15, beta1=20, beta2=25, theta=30, delta=0.0025)


@pytest.mark.parametrize("seed", range(50))
def test_pruned_label_setting_equals_unpruned_and_the_milp(seed):
    """With every bound and the beam on, label-setting gives the front it gives with pruning
    off (dominance only) and the front of the MILP, on 50 seeded generated instances."""
    inst = generate((12 + (seed % 5) * 4, 8), seed=seed, density=0.3, params=SEEDED)
    pruned = label_front(inst)
    plain = label_front(inst, prune=False)
    milp = solve(inst, method="milp").front
    assert pruned.complete and plain.complete
    assert [k for k, _, _ in pruned.points] == [k for k, _, _ in plain.points]
    assert [k for k, _, _ in pruned.points] == [p.corrections for p in milp]
    lengths = [L for _, L, _ in pruned.points]
    assert_allclose(lengths, [L for _, L, _ in plain.points], rtol=1e-12)
    assert_allclose(lengths, [p.length for p in milp], rtol=1e-9)
    for k, length, rows in pruned.points:
        report = check(inst, inst.ids_of(rows))
        assert report.feasible and report.corrections == k and report.length == length


def test_pruning_and_upper_bounds_cut_work_without_changing_the_front(dataset1):
    """The bounds drop labels, the beam supplies upper-bound paths, a caller's path is used,
    and a path that fails the checker is refused."""
    pruned, plain = label_front(dataset1), label_front(dataset1, prune=False)
    assert [p[:2] for p in pruned.points] == [p[:2] for p in plain.points]
    assert pruned.stats.bound_pruned > 0 and plain.stats.bound_pruned == 0
    assert pruned.stats.labels < plain.stats.labels
    assert pruned.stats.upper_bound_paths >= 1
    best = plain.points[-1][2]
    given = label_front(dataset1, upper_bounds=[best], beam_width=None)
    assert [p[:2] for p in given.points] == [p[:2] for p in plain.points]
    with pytest.raises(CheckerRejected, match="infeasible"):
        label_front(dataset1, upper_bounds=[[dataset1.start, dataset1.end]])


def test_beam_paths_are_feasible_and_never_beat_the_front(dataset1):
    """The beam's paths pass the checker and lie on or above the exact front."""
    front = label_front(dataset1).points
    beam = beam_paths(dataset1, 8)
    assert beam
    for k, length, rows in beam:
        assert check(dataset1, dataset1.ids_of(rows)).feasible
        best = min(L for kk, L, _ in front if kk <= k)
        assert length >= best - 1e-6
    with pytest.raises(ValueError, match="beam width"):
        beam_paths(dataset1, 0)


@pytest.mark.parametrize("seed", [2, 5, 15])
def test_lexicographic_and_weighted_objectives_read_off_the_front(seed):
    """min-corrections is the front's first point, min-length its last, weighted one of them."""
    inst = random_instance(seed)
    front = solve(inst, "label").front
    assert len(front) >= 2
    first = solve(inst, "label", "min-corrections").front
    last = solve(inst, "label", "min-length").front
    weighted = solve(inst, "label", "weighted", preference=0.5).front
    assert [(p.corrections, p.path) for p in first] == [(front[0].corrections, front[0].path)]
    assert [(p.corrections, p.path) for p in last] == [(front[-1].corrections, front[-1].path)]
    assert len(weighted) == 1 and weighted[0].path in [p.path for p in front]


class _Clock:
    """A clock for the layered search that passes every deadline after ``ticks`` readings."""

    def __init__(self, ticks: int) -> None:
        self.ticks = ticks

    def perf_counter(self) -> float:
        self.ticks -= 1
        return 0.0 if self.ticks >= 0 else math.inf


def test_a_time_limit_proves_only_the_points_it_finished(dataset1, monkeypatch):
    """Stopped by its time limit, label-setting reports TIME_LIMIT; each point it marks
    optimal is an exact front point, any other is feasible and unproved -- checked on a stop
    (found by stepping a fake clock) that leaves a proved point to check."""
    from uavplan.solvers.labels import layers as label_layers

    exact = {(p.corrections, p.path) for p in solve(dataset1, "label").front}
    partial = None
    for ticks in range(0, 400, 2):
        monkeypatch.setattr(label_layers, "time", _Clock(ticks))
        result = solve(dataset1, "label", time_limit=3600.0)
        if result.status is Status.TIME_LIMIT and any(
            p.status is Status.OPTIMAL for p in result.front
        ):
            partial = result
            break
    assert partial is not None, "no stop left a proved point to check"
    assert "exact" in partial.reason
    for point in partial.front:
        assert check(dataset1, point.path).feasible
        if point.status is Status.OPTIMAL:
            assert (point.corrections, point.path) in exact
        else:
            assert point.status is Status.FEASIBLE and point.bound < point.length
