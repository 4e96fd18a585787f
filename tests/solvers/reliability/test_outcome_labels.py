"""Tests of the label-setting over outcome distributions: the transport test behind its
dominance, its answers against the brute-force oracle with and without its first pass, the
limits, and data set 2's complete trade-off front."""

import random
from fractions import Fraction
from itertools import combinations

import pytest

from uavplan.model import default_reliability, enumerate_outcomes
from uavplan.solvers import Status, Stop, solve
from uavplan.solvers.reliability.outcome_labels import covers, outcome_labels

import oracle
from unreliable import CASES, assert_same, case, outcomes


def values_of(found):
    return sorted(
        ((f.probability, f.corrections, f.length) for f in found),
        key=lambda v: (v[1], -v[0], v[2]),
    )


def _below(v, h, chosen):
    return any(v <= cv and h <= ch for cv, ch, _ in chosen)


def _down_sets_hold(x, y):
    """Whether x's mass is at least y's on every down-set spanned by a subset of y's states."""
    ys = list(zip(*y))
    for size in range(1, len(ys) + 1):
        for chosen in combinations(ys, size):
            mass_y = sum(m for v, h, m in ys if _below(v, h, chosen))
            mass_x = sum(m for v, h, m in zip(*x) if _below(v, h, chosen))
            if mass_x < mass_y:
                return False
    return True


def _distribution(rng, n):
    states = sorted(
        {(rng.choice([0.0, 1.0, 2.0, 3.0]), rng.choice([0.0, 1.0, 2.0])) for _ in range(n)}
    )
    return ([s[0] for s in states], [s[1] for s in states], [rng.randint(1, 4) for _ in states])


def test_a_transport_proves_every_down_set_inequality():
    """Whenever covers finds a transport, x outweighs y on every down-set (checked by brute
    force on random small distributions), and it finds the obvious ones."""
    rng = random.Random(3)
    found = 0
    for _ in range(400):
        x, y = _distribution(rng, rng.randint(1, 4)), _distribution(rng, rng.randint(1, 4))
        if covers(x, y):
            found += 1
            assert _down_sets_hold(x, y)
        assert covers(y, y)
    assert found >= 20
    # One state above both of x's, with their mass: covered; the mass of one alone is not.
    assert covers(([0.0, 1.0], [2.0, 0.0], [1, 1]), ([1.0], [2.0], [2]))
    assert not covers(([0.0, 1.0], [2.0, 0.0], [1, 1]), ([1.0], [1.0], [2]))
    # Less mass never covers more.
    assert not covers(([0.0], [0.0], [1]), ([5.0], [5.0], [2]))


@pytest.mark.parametrize(("family", "seed"), CASES)
def test_answers_equal_brute_force_with_and_without_the_first_pass(family, seed):
    """The front at the largest budget, the likeliest at each budget and the probability-1
    front equal the oracle's, whether or not the heuristic first pass prunes."""
    inst, rel = case(family, seed)
    values = outcomes(family, seed)
    if not values:
        raw = outcome_labels(inst, rel, None, goal="front")
        assert raw.complete and raw.points == []
        return
    ks = sorted({k for _, k, _ in values})
    certain = [(Fraction(1), k, L) for k, L in oracle.certain_front(inst, rel)]
    for beam in (None, 2):
        front = outcome_labels(inst, rel, ks[-1], goal="front", beam=beam)
        assert front.complete
        assert_same(values_of(front.points), oracle.tradeoff(values, ks[-1]))
        ones = outcome_labels(inst, rel, None, goal="front", floor=Fraction(1), beam=beam)
        assert_same(values_of(ones.points), certain)
        for budget in ks:
            best = outcome_labels(inst, rel, budget, beam=beam)
            assert_same(values_of(best.points), [oracle.most_probable(values, budget)])
            assert best.bound == best.points[0].probability


def test_every_returned_path_is_elementary_and_checked():
    """Paths come back elementary, each probability that of flying every outcome apart."""
    for family, seed in CASES[:6]:
        inst, rel = case(family, seed)
        res = solve(inst, "outcome-label", "tradeoff", problem=3, reliability=rel)
        for point in res.front:
            assert len(set(point.path)) == len(point.path)
            assert point.report.exact_probability == enumerate_outcomes(inst, point.path, rel)


def test_limits_stop_with_a_valid_bound():
    """A time limit or a label limit stops the search, incomplete, with a bound at least the
    optimum; through solve the points are then unproved."""
    inst, rel = case("tight", 6)
    best = oracle.most_probable(oracle.outcomes(inst, rel), 5)
    raw = outcome_labels(inst, rel, 5, time_limit=1e-9)
    assert raw.stop is Stop.TIME_LIMIT and not raw.complete and raw.bound >= best[0]
    raw = outcome_labels(inst, rel, 5, max_labels=1, beam=None)
    assert raw.stop is Stop.WORK_LIMIT and raw.reason == "label limit reached"
    assert raw.bound >= best[0]
    res = solve(inst, "outcome-label", "max-probability", problem=3, reliability=rel, budget=5,
                time_limit=1e-9)  # fmt: skip
    assert res.status in (Status.TIME_LIMIT, Status.FEASIBLE, Status.NOT_FOUND)
    assert all(res.proved_by(p) == [] for p in res.front)


D2_TRADEOFF = [
    ("1048576/9765625", 12, 109342.3), ("262144/1953125", 13, 114066.2),
    ("6291456/48828125", 13, 113910.0), ("256/625", 14, 126755.8),
    ("16384/78125", 14, 122060.0), ("65536/390625", 14, 120359.4),
    ("1572864/9765625", 14, 118633.9), ("1536/3125", 15, 127477.4),
    ("98304/390625", 15, 126627.7), ("6291456/48828125", 15, 113174.7),
    ("64/125", 16, 135932.8), ("1572864/9765625", 16, 117898.6),
    ("37748736/244140625", 16, 117742.4), ("16/25", 17, 143717.4),
    ("384/625", 17, 136654.4), ("64/125", 17, 135581.0),
    ("98304/390625", 17, 125892.4), ("9216/15625", 18, 136647.1),
    ("4/5", 19, 154775.6), ("16/25", 19, 142513.4), ("96/125", 20, 146990.0),
    ("2304/3125", 20, 145824.1), ("1", 21, 161650.4),
]  # fmt: skip
"""Data set 2's complete trade-off front within 21 corrections, as the branch and bound gives it
(benchmarks/README.md, section Problem 3; about 280 s by bnb)."""


def test_dataset2_complete_tradeoff_front(dataset2):
    """Data set 2's 23-point trade-off front within 21 corrections (the default budget)."""
    res = solve(dataset2, "outcome-label", "tradeoff", problem=3)
    assert res.status is Status.OPTIMAL and res.stats["budget"] == 21
    got = [(str(p.report.exact_probability), p.corrections, round(p.length, 1)) for p in res.front]
    assert got == D2_TRADEOFF
    assert default_reliability(dataset2).success == 0.8


def test_a_repeated_point_becomes_critical_and_the_answer_stays_exact():
    """Tight case 6 within 5 corrections: the first round's likeliest path repeats a point,
    which the second round forbids; the answer is the oracle's and elementary."""
    inst, rel = case("tight", 6)
    raw = outcome_labels(inst, rel, 5, beam=None)
    assert raw.stats.rounds == 2 and len(raw.stats.critical) == 1
    assert_same(values_of(raw.points), [oracle.most_probable(outcomes("tight", 6), 5)])
    assert all(len(set(f.rows)) == len(f.rows) for f in raw.points)


@pytest.mark.slow
def test_dataset2_complete_tradeoff_front_certified(dataset2):
    """certify: outcome-label and bnb agree on data set 2's 23-point trade-off front."""
    res = solve(dataset2, "certify", "tradeoff", problem=3)
    assert res.status is Status.OPTIMAL
    assert all(res.proved_by(p) == ["outcome-label", "bnb"] for p in res.front)
    got = [(str(p.report.exact_probability), p.corrections, round(p.length, 1)) for p in res.front]
    assert got == D2_TRADEOFF
