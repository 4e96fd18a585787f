"""Tests of the layered enumeration under turning: the flight of a row sequence is the
checker's, the bare enumeration (no seeded bounds, no cost to go) is the oracle's front, a beam
only returns checked paths, and the correction, label and time limits stop it as they say."""

import math
from itertools import permutations

import numpy as np
import pytest

from uavplan.model import check
from uavplan.solvers.labels.known_paths import KnownPaths, pareto_points
from uavplan.solvers.status import Stop
from uavplan.solvers.turning.front import Relaxation, TurningStats
from uavplan.solvers.turning.layers import Enumeration, Flight, Layer, Limits

import oracle
from turnings import TURNINGS, assert_same_front, small, turning_id

# Seeds whose 40 km instance has a path under every turning of TURNINGS.
SEEDS = (3, 8)


def instance(seed):
    return small(seed, size=40_000.0)


def enumeration(inst, turning, limits):
    """A bare enumeration: nothing known, the oracle's Problem 1 front as the relaxation."""
    relaxed = Relaxation(oracle.front(inst))
    return Enumeration(Flight(inst, turning), KnownPaths(), relaxed, limits, TurningStats())


def unlimited(max_corrections=None, beam=None):
    return Limits(max_corrections, beam, math.inf, math.inf)


@pytest.mark.parametrize("turning", TURNINGS, ids=turning_id)
def test_a_flown_row_sequence_is_the_checkers(turning):
    """Flight.rows gives the checker's verdict, and on a feasible path its length to the bit."""
    inst = instance(3)
    flight = Flight(inst, turning)
    feasible = oracle.every_path(inst, turning)
    assert feasible
    for report in feasible:
        rows = [inst.row_of(i) for i in report.path]
        assert flight.rows(rows) == (True, report.length)
    middle = [r for r in range(inst.n) if r not in (inst.start, inst.end)]
    tried = 0
    for inner in permutations(middle[:6], 3):
        rows = [inst.start, *inner, inst.end]
        report = check(inst, inst.ids_of(rows), 2, turning)
        ok, length = flight.rows(rows)
        assert ok == report.feasible
        if ok:
            assert length == report.length
        tried += 1
    assert tried == 120


@pytest.mark.parametrize("seed", SEEDS)
@pytest.mark.parametrize("turning", TURNINGS, ids=turning_id)
def test_the_bare_enumeration_is_the_oracles_front(seed, turning):
    """Without seeded bounds or cost to go, the enumeration ends with the oracle's front."""
    inst = instance(seed)
    run = enumeration(inst, turning, unlimited())
    assert run.run() == (Stop.COMPLETE, None)
    front = pareto_points(run.arrivals)
    expected = oracle.front(inst, turning)
    assert expected
    assert_same_front([(k, L) for k, L, _ in front], expected)
    for k, length, rows in front:
        report = check(inst, inst.ids_of(rows), 2, turning)
        assert report.feasible and (report.corrections, report.length) == (k, length)
    assert run.stats.layers > 0 and sum(run.stats.sequences) > 0


@pytest.mark.parametrize("turning", TURNINGS, ids=turning_id)
def test_a_beam_returns_checked_paths_and_counts_nothing(turning):
    """A beam of one label per layer finds checked paths, no shorter than the front allows,
    and leaves the exact search's counts alone."""
    inst = instance(8)
    run = enumeration(inst, turning, unlimited(beam=1))
    assert run.run()[0] is Stop.COMPLETE
    best = dict(oracle.front(inst, turning))
    for k, length, rows in run.arrivals:
        report = check(inst, inst.ids_of(rows), 2, turning)
        assert report.feasible and report.length == length
        assert length >= min(L for q, L in best.items() if q <= k)
    stats = run.stats
    assert (stats.layers, stats.labels, stats.sequences) == (0, 0, [])


def test_a_correction_cap_keeps_every_arrival_within_it():
    """With at most k_1 corrections every arrival has k_1, and it is the oracle's k_1 point."""
    inst, turning = instance(3), TURNINGS[0]
    expected = oracle.front(inst, turning)
    fewest = expected[0][0]
    run = enumeration(inst, turning, unlimited(max_corrections=fewest))
    assert run.run() == (Stop.COMPLETE, None)
    assert {k for k, _, _ in run.arrivals} <= {fewest}
    assert_same_front([(k, L) for k, L, _ in pareto_points(run.arrivals)], expected[:1])


def test_the_label_and_time_limits_stop_it():
    """More labels than allowed is a work limit; a deadline passed is a time limit."""
    inst, turning = instance(3), TURNINGS[0]
    run = enumeration(inst, turning, Limits(None, None, math.inf, 1))
    assert run.run() == (Stop.WORK_LIMIT, "more than 1 labels")
    run = enumeration(inst, turning, Limits(None, None, 0.0, math.inf))
    assert run.run() == (Stop.TIME_LIMIT, "time limit reached")
    assert run.arrivals == []


def test_a_layer_takes_its_labels_by_index():
    """Layer.take keeps the chosen labels' every column, in the order given."""
    layer = Layer(
        np.array([4, 5, 6]), np.array([1.0, 2.0, 3.0]), np.zeros(3), np.ones(3),
        np.eye(3), np.array([[0, 4], [0, 5], [0, 6]]),
    )  # fmt: skip
    kept = layer.take(np.array([2, 0]))
    assert kept.node.tolist() == [6, 4] and kept.L.tolist() == [3.0, 1.0]
    assert kept.heading.tolist() == [[0.0, 0.0, 1.0], [1.0, 0.0, 0.0]]
    assert kept.path.tolist() == [[0, 6], [0, 4]]
