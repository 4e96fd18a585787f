"""Near-collinear instances, where floating point makes a route through one more correction
a few ulps shorter: every exact method and certify return the brute force's front under the
package's one definition of it (:mod:`uavplan.solvers.front_order`), with and without zones."""

from __future__ import annotations

import math

import pytest

from uavplan import solve
from uavplan.model import Turning, default_reliability, write_instance
from uavplan.solvers.certificates.certificate import read_certificate
from uavplan.solvers.certificates.verify import verify
from uavplan.solvers.labels import known_paths
from uavplan.solvers.tolerance import same_length

import oracle
from collinear import collinear_instance

TURNING = Turning()

Case = tuple[int, int, int, int, bool]
"""``(seed, segments, points per segment, scatter, zones)`` of :func:`collinear_instance`."""

P1_CASES: list[Case] = [
    (8, 1, 1, 0, False),
    (20, 1, 1, 1, True),
    (30, 1, 2, 1, False),
    (34, 1, 2, 0, True),
    (49, 2, 2, 0, False),
    (33, 2, 2, 0, True),
    (4, 3, 1, 0, False),
    (17, 3, 1, 0, True),
]
"""Problem 1 instances whose every-path listing holds a path a few ulps shorter than a front
point through more corrections: on one leg and on chains of two and three, with and without
a zone."""

P2_CASES: list[Case] = [
    (5, 2, 1, 1, False),
    (5, 2, 1, 1, True),
    (8, 1, 1, 0, False),
    (20, 1, 1, 1, True),
    (32, 3, 1, 0, False),
    (32, 3, 1, 0, True),
]
"""The same under the default turning (Problem 2)."""

P3_CASES: list[Case] = [
    (8, 1, 1, 0, False),
    (30, 1, 2, 1, True),
    (49, 2, 2, 0, False),
    (19, 2, 2, 0, True),
    (10, 3, 1, 0, True),
    (72, 3, 1, 0, False),
]
"""The same among the paths certain to arrive, half the points unreliable (Problem 3)."""

P1_METHODS = {
    "label": {"method": "label"},
    "milp arc-pair": {"method": "milp"},
    "milp arc-flow": {"method": "milp", "formulation": "arc-flow"},
    "milp big-m": {"method": "milp", "formulation": "big-m"},
    "certify": {"method": "certify"},
}
P2_METHODS = {name: {"method": name} for name in ("label", "milp", "certify")}
PROB1_METHODS = ("label", "milp", "bnb", "outcome-label", "certify")
TRADEOFF_METHODS = ("outcome-label", "bnb", "certify")
MAX_PROBABILITY_METHODS = ("outcome-label", "bnb", "enumerate", "certify")


def instance_of(case: Case, unreliable: float = 0.0):
    seed, segments, per_segment, scatter, zones = case
    return collinear_instance(
        seed,
        segments=segments,
        per_segment=per_segment,
        scatter=scatter,
        zones=zones,
        unreliable=unreliable,
    )


def case_id(case: Case) -> str:
    seed, segments, per_segment, scatter, zones = case
    return f"s{seed}-legs{segments}x{per_segment}+{scatter}" + ("-zone" if zones else "")


def exact_order(values: list[tuple[int, float]]) -> list[tuple[int, float]]:
    """The front under an order of lengths without tolerance (every shorter double counts)."""
    front, shortest = [], math.inf
    for k, length in sorted(values):
        if length < shortest:
            front.append((k, length))
            shortest = length
    return front


def assert_tie(values: list[tuple[int, float]]) -> None:
    """The case is one it claims to be: without the tolerance, rounding adds a front point."""
    front = oracle.pareto(values)
    assert exact_order(values) != front
    assert len(exact_order(values)) > len(front)


def assert_front(result, expected: list[tuple[int, float]]) -> None:
    got = [(p.corrections, p.length) for p in result.front]
    assert [k for k, _ in got] == [k for k, _ in expected], (result.method, got, expected)
    assert all(same_length(a, b) for (_, a), (_, b) in zip(got, expected))


def assert_values(result, expected) -> None:
    got = [(p.report.exact_probability, p.corrections, p.length) for p in result.front]
    assert [(p, k) for p, k, _ in got] == [(p, k) for p, k, _ in expected], result.method
    assert all(same_length(a[2], b[2]) for a, b in zip(got, expected))


@pytest.mark.parametrize("case", P1_CASES, ids=case_id)
def test_problem_1_fronts_keep_no_point_that_rounding_makes_shorter(case):
    """Label-setting, each MILP formulation and certify: the brute force's front."""
    inst = instance_of(case)
    values = [(r.corrections, r.length) for r in oracle.every_path(inst)]
    assert_tie(values)
    for name, options in P1_METHODS.items():
        result = solve(inst, **options)
        assert result.status.value == "optimal", name
        assert_front(result, oracle.pareto(values))


@pytest.mark.parametrize("case", P2_CASES, ids=case_id)
def test_problem_2_fronts_keep_no_point_that_rounding_makes_shorter(case):
    """Label enumeration, MILP enumeration and certify under turning: the brute force's."""
    inst = instance_of(case)
    values = [(r.corrections, r.length) for r in oracle.every_path(inst, TURNING)]
    assert_tie(values)
    for name, options in P2_METHODS.items():
        result = solve(inst, problem=2, turning=TURNING, **options)
        assert result.status.value == "optimal", name
        assert_front(result, oracle.pareto(values))


@pytest.mark.parametrize("case", P3_CASES, ids=case_id)
def test_problem_3_fronts_keep_no_point_that_rounding_makes_shorter(case):
    """prob1 by every exact method and certify; tradeoff and max-probability by theirs: the
    brute force's answers."""
    inst = instance_of(case, unreliable=0.5)
    rel = default_reliability(inst)
    outcomes = oracle.outcomes(inst, rel)
    certain = [(k, L) for p, k, L in outcomes if p == 1]
    assert_tie(certain)
    for method in PROB1_METHODS:
        result = solve(inst, method, "prob1", problem=3, reliability=rel)
        assert_front(result, oracle.pareto(certain))
    budget = max(k for _, k, _ in outcomes)
    for method in TRADEOFF_METHODS:
        result = solve(inst, method, "tradeoff", problem=3, reliability=rel, budget=budget)
        assert_values(result, oracle.tradeoff(outcomes, budget))
    for method in MAX_PROBABILITY_METHODS:
        result = solve(inst, method, "max-probability", problem=3, reliability=rel, budget=budget)
        best = oracle.most_probable(outcomes, budget)
        assert_values(result, [best] if best is not None else [])


def test_verify_refuses_a_front_point_that_rounding_alone_makes_shorter(tmp_path, monkeypatch):
    """A certificate whose front keeps a route a few ulps shorter through one more correction
    (as an order of lengths without tolerance would) fails verify's front check and its
    re-solve; the certificate of the front under the definition holds."""
    inst = instance_of(P1_CASES[0])
    source = tmp_path / "collinear.csv"
    write_instance(inst, source)
    good, bad = tmp_path / "good.json", tmp_path / "bad.json"
    solve(inst, "label", certificate=good, source=source)
    assert verify(read_certificate(good), resolve=True).holds

    def exact(points, value):
        """The front without tolerance: each shorter double is a point."""
        kept = exact_order([value(p)[:2] for p in points])
        return [next(p for p in points if value(p)[:2] == v) for v in kept]

    monkeypatch.setattr(known_paths, "front_of", exact)
    solve(inst, "label", certificate=bad, source=source)
    monkeypatch.undo()
    doc = read_certificate(bad)
    assert len(doc["front"]) > len(read_certificate(good)["front"])
    verdict = verify(doc, resolve=True)
    assert not verdict.holds
    assert any(f.startswith("front: ") for f in verdict.failures), verdict.failures
    assert any(f.startswith("re-solve by milp") for f in verdict.failures), verdict.failures
