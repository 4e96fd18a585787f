"""Tests of the Problem 1 baseline of every Problem 3 answer: the front with its exact
probabilities, the length bound at a budget, and the tradeoff's default budget, against the
oracle and on data set 1."""

from fractions import Fraction

import pytest
from numpy.testing import assert_allclose

from uavplan.model import Parameters, enumerate_outcomes
from uavplan.solvers.reliability.problem1_baseline import Problem1Baseline

import oracle
from helpers import E, H, S, V, make_instance
from known import KNOWN_FRONTS
from unreliable import REL, case


def test_dataset1_baseline(dataset1):
    """Data set 1: the known front, flown with probability 0.64 and 0.512, certainty at 9."""
    base = Problem1Baseline(dataset1, REL)
    known = KNOWN_FRONTS["dataset1"]
    assert [(e["corrections"], e["path"]) for e in base.optima] == [(k, p) for k, _, p in known]
    assert_allclose([e["length"] for e in base.optima], [L for _, L, _ in known], rtol=1e-12)
    assert [(e["probability"], e["probability_fraction"]) for e in base.optima] == [
        (0.64, "16/25"),
        (0.512, "64/125"),
    ]
    assert [(f.probability, f.corrections) for f in base.found()] == [
        (Fraction(16, 25), 8),
        (Fraction(64, 125), 9),
    ]
    assert base.fewest == 8 and base.bound(7) == float("inf")
    assert base.bound(8) == base.optima[0]["length"] and base.bound(20) == base.optima[1]["length"]
    assert base.tradeoff_budget() == (9, "the cheapest probability-1 budget")


@pytest.mark.parametrize(
    ("family", "seed"), [("loose", 1), ("loose", 3), ("tight", 2), ("tight", 7)]
)
def test_the_baseline_is_the_oracles(family, seed):
    """Front, probabilities and default tradeoff budget are what the oracle says they are."""
    inst, rel = case(family, seed)
    base = Problem1Baseline(inst, rel)
    expected = oracle.front(inst)
    assert [k for k, _, _ in base.points] == [k for k, _ in expected]
    assert_allclose([L for _, L, _ in base.points], [L for _, L in expected], rtol=1e-12)
    for e, f in zip(base.optima, base.found()):
        assert enumerate_outcomes(inst, e["path"], rel) == f.probability
        assert f.rows == tuple(inst.row_of(i) for i in e["path"])
    certain = oracle.certain_front(inst, rel)
    budget, rule = base.tradeoff_budget()
    if certain:
        assert (budget, rule) == (certain[0][0], "the cheapest probability-1 budget")
    else:
        assert budget == expected[-1][0] and rule.startswith("no path is certain")


def test_no_problem1_path():
    """With no elementary path (only a cycle through V1 pays off) the baseline is empty."""
    cycle = [(S, 0, 0, 0), (V, 10, 0, 0), (H, 10, 8, 0), (E, 15, 0, 0)]
    params = Parameters(alpha1=20, alpha2=12, beta1=10, beta2=20, theta=14, delta=1)
    base = Problem1Baseline(make_instance(cycle, params), REL)
    assert base.fewest is None and base.optima == [] and base.found() == []
    assert base.bound(5) == float("inf")
