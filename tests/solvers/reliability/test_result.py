"""Tests of the solve-level Problem 3 result: every point through the checker's exact
probability, its bounds, the one status rule, and the answer when Problem 1 is infeasible."""

import importlib
from fractions import Fraction
from itertools import product

import pytest

from uavplan.model import Parameters, Reliability
from uavplan.solvers import CheckerRejected, Status, Stop, solve
from uavplan.solvers.pipeline.task import make_task
from uavplan.solvers.reliability.goal import Found
from uavplan.solvers.reliability.result import Answer
from uavplan.solvers.status import solve_status

from helpers import E, H, S, V, make_instance, random_instance

REL = Reliability(0.8, 5.0)
LIMITS = Parameters(alpha1=10, alpha2=10, beta1=10, beta2=10, theta=10, delta=1.0)
# A -6-> V (unreliable) -3-> H -3-> B is the only path: a failure at V leaves v = 5 and B sees
# 11, so it arrives with probability 4/5. A -> H -> B (9 + 3) breaks v at H.
LINE = [(S, 0, 0, 0), (V, 6, 0, 0), (H, 9, 0, 0), (E, 12, 0, 0)]
THE_PATH = Found(Fraction(4, 5), 2, 12.0, (0, 1, 2, 3))


def line():
    return make_instance(LINE, LIMITS, [False, True, False, False])


def answer(inst, method="bnb", objective="tradeoff"):
    """A run of ``method`` just begun on ``inst`` under REL."""
    return Answer.start(inst, make_task(3, method, objective, reliability=REL))


def test_a_run_begins_with_the_model_and_the_problem1_optima():
    """A run holds the task's correction model and reports the Problem 1 optima from the start."""
    run = answer(line())
    assert run.reliability == REL and run.baseline.fewest == 2
    assert [
        (e["corrections"], e["probability_fraction"]) for e in run.stats["problem1_optima"]
    ] == [(2, "4/5")]
    assert run.no_problem1_path() is None


def test_a_proved_point_carries_its_length_as_bound():
    """Proved: OPTIMAL, bound its length, the given probability bound, no lower bound."""
    p = answer(line()).point(THE_PATH, True, probability_bound=Fraction(4, 5))
    assert (p.status, p.bound, p.length, p.lower_bound) == (Status.OPTIMAL, 12.0, 12.0, None)
    assert p.report.exact_probability == Fraction(4, 5) and p.probability_bound == 0.8


def test_an_unproved_point_carries_the_problem1_bound():
    """Unproved: FEASIBLE, bound the Problem 1 optimum at its budget, below its length."""
    # Certainty costs here: 48952.3 m with 3 corrections against 41989.3 m for Problem 1.
    inst = random_instance(7, n=10, size=40_000.0, width=0.3, unreliable=0.5)
    run = answer(inst, "label", "prob1")
    longer = solve(inst, "label", "prob1", problem=3, reliability=REL).front[0]
    found = Found(longer.report.exact_probability, longer.corrections, longer.length,
                  tuple(inst.row_of(i) for i in longer.path))  # fmt: skip
    p = run.point(found, False, probability_bound=Fraction(1), lower_bound=True)
    assert p.status is Status.FEASIBLE and p.probability_bound == 1.0
    assert p.bound == p.lower_bound == run.baseline.bound(p.corrections) < p.length


def test_a_probability_the_checker_does_not_confirm_is_a_bug():
    """A point whose method gives another probability than the checker's is CheckerRejected."""
    wrong = Found(Fraction(1), 2, 12.0, (0, 1, 2, 3))
    with pytest.raises(CheckerRejected, match="probability 1, the checker 4/5"):
        answer(line()).point(wrong, True, probability_bound=Fraction(1))


def test_a_method_whose_probability_disagrees_with_the_checker_is_a_bug(monkeypatch):
    """The branch and bound's arrivals, skewed by 5/4, are refused by the checker's exact one."""
    # The package re-exports the function under the module's name: fetch the module itself.
    outcome_search = importlib.import_module("uavplan.solvers.reliability.outcome_search")
    real = outcome_search.Found

    class Skewed(real):
        def __init__(self, p, k, L, rows):
            super().__init__(min(Fraction(1), p * Fraction(5, 4)), k, L, rows)

    inst = random_instance(6, n=11, size=30_000.0, width=0.4, unreliable=0.7)
    inst = inst.with_params(Parameters(20, 10, 15, 20, 20, 0.001))
    monkeypatch.setattr(outcome_search, "Found", Skewed)
    with pytest.raises(
        CheckerRejected, match=r"^bnb gives path .* the probability .*, the checker"
    ):
        solve(inst, "bnb", "max-probability", problem=3, reliability=Reliability(0.8, 8.0),
              budget=5)  # fmt: skip


# The table itself is test_status.py's; here, that the result takes its status from it.
@pytest.mark.parametrize(("stop", "found"), list(product(Stop, (True, False))))
def test_a_search_end_maps_to_its_status_by_the_one_rule(stop, found):
    """How the search ended and whether it found a path give the status by solve_status."""
    status = solve_status(stop, found)
    run = answer(line())
    front = [run.point(THE_PATH, stop.complete, probability_bound=Fraction(4, 5))] * found
    res = run.result(front, stop, "why")
    assert (res.status, res.problem, res.reliability, res.reason) == (status, 3, REL, "why")
    assert (res.method, res.objective, len(res.front)) == ("bnb", "tradeoff", int(found))


# V1 pays off twice: A -> V1 -> H1 -> V1 -> B meets every limit but repeats V1, and no
# elementary path does. The leg lengths join A to B, so the question reaches the methods.
CYCLE = [(S, 0, 0, 0), (V, 10, 0, 0), (H, 10, 8, 0), (E, 15, 0, 0)]
CYCLE_PARAMS = Parameters(alpha1=20, alpha2=12, beta1=10, beta2=20, theta=14, delta=1)


@pytest.mark.parametrize(
    ("method", "objective"),
    [("label", "prob1"), ("milp", "prob1"), ("bnb", "prob1"), ("bnb", "tradeoff"),
     ("enumerate", "max-probability")],
)  # fmt: skip
def test_every_method_says_why_when_problem1_is_infeasible(method, objective):
    """With no path even when every correction succeeds, each method says so, no optima."""
    inst = make_instance(CYCLE, CYCLE_PARAMS, [False, True, False, False])
    res = solve(inst, method, objective, problem=3)
    assert res.status is Status.INFEASIBLE and not res.front
    assert "Problem 1 is infeasible" in res.reason and res.stats["problem1_optima"] == []
    early = answer(inst, method, objective).no_problem1_path()
    assert early is not None and early.status is Status.INFEASIBLE and early.reason == res.reason
