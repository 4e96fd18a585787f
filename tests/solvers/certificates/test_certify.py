"""Tests of the one certify: agreement, disagreement, and partial answers by one rule."""

import dataclasses
from fractions import Fraction

import pytest

from uavplan.model import Parameters
from uavplan.solvers import Status, solve
from uavplan.solvers.certificates.certify import CertificationError, agree, combine, finished
from uavplan.solvers.gate import certified_point
from uavplan.solvers.pipeline.task import make_task
from uavplan.solvers.result import Result

from helpers import E, H, S, V, make_instance

LINE = [(S, 0, 0, 0), (V, 10, 0, 0), (H, 20, 0, 0), (E, 30, 0, 0)]
PARAMS = Parameters(alpha1=20, alpha2=20, beta1=20, beta2=20, theta=25, delta=1.0)


def _result(method, status, points=0, length_shift=0.0, corrections_shift=0):
    """A result with ``points`` copies of the one feasible path, its values shifted."""
    inst = make_instance(LINE, PARAMS)
    front = []
    for _ in range(points):
        p = certified_point(inst, [0, 1, 2, 3], Status.OPTIMAL, 0.0, method)
        front.append(
            dataclasses.replace(
                p, length=p.length + length_shift, corrections=p.corrections + corrections_shift
            )
        )
    return Result("line", method, "pareto", front, status, 1.0, reason=f"{method} reason")


JOB = make_task(1, "certify")


def test_two_finished_answers_that_agree_are_certified():
    """Both finished and equal: method certify, proved by both, the first's stats lifted."""
    a = _result("label", Status.OPTIMAL, 1)
    b = _result("milp", Status.OPTIMAL, 1, length_shift=1e-7)
    a.stats, b.stats = {"candidate_arcs": 5, "labels": 3}, {"candidate_arcs": 5, "rows": 9}
    out = combine(JOB, a, b, 2.0)
    assert (out.method, out.status, out.provers) == ("certify", Status.OPTIMAL, ("label", "milp"))
    assert out.stats["candidate_arcs"] == 5 and out.stats["label"]["labels"] == 3
    assert out.proved_by(out.front[0]) == ["label", "milp"]


@pytest.mark.parametrize(
    ("a", "b"),
    [
        (("label", Status.OPTIMAL, 1), ("milp", Status.OPTIMAL, 1, 0.0, 1)),
        (("label", Status.OPTIMAL, 1), ("milp", Status.OPTIMAL, 1, 1.0)),
        (("label", Status.OPTIMAL, 1), ("milp", Status.INFEASIBLE, 0)),
        (("label", Status.OPTIMAL, 1), ("milp", Status.OPTIMAL, 2)),
    ],
)
def test_two_finished_answers_that_differ_are_a_bug(a, b):
    """Different points, or one infeasible and one not: CertificationError naming both."""
    with pytest.raises(CertificationError, match="label answer .* differs from the milp"):
        combine(JOB, _result(*a), _result(*b), 2.0)


def test_a_length_beyond_the_tolerance_disagrees():
    """Lengths 1e-5 m apart on a 20 m path differ beyond 1e-9 relative + 1e-6 m."""
    a = _result("label", Status.OPTIMAL, 1)
    assert not agree(a, _result("milp", Status.OPTIMAL, 1, length_shift=1e-5))
    assert agree(a, _result("milp", Status.OPTIMAL, 1, length_shift=5e-7))


@pytest.mark.parametrize(
    ("other", "status"),
    [(Status.TIME_LIMIT, Status.TIME_LIMIT), (Status.FEASIBLE, Status.FEASIBLE)],
)
def test_one_finished_answer_is_reported_under_its_own_name(other, status):
    """One finished: its front, proved by it alone; the status says why the other stopped."""
    a = _result("label", Status.OPTIMAL, 1)
    out = combine(JOB, a, _result("milp", other, 0), 2.0)
    assert (out.method, out.status, out.provers) == ("label", status, ("label",))
    assert "milp: milp reason" in out.reason and "proved by label alone" in out.reason


def test_neither_finished_reports_the_first_answer_with_points():
    """Neither finished: the answer with points, the time limit's status if one timed out."""
    a = _result("label", Status.TIME_LIMIT, 0)
    b = _result("milp", Status.FEASIBLE, 1)
    out = combine(JOB, a, b, 2.0)
    assert (out.method, out.status, len(out.front)) == ("milp", Status.TIME_LIMIT, 1)
    assert not finished(a) and not finished(b)


def test_probabilities_must_agree_exactly_in_problem_3():
    """Problem 3 answers with the same corrections and length but another probability differ."""
    from uavplan.model import Reliability

    inst = make_instance(LINE, PARAMS, unreliable=[False, True, False, False])
    answers = []
    for success in (0.8, 0.9):
        rel = Reliability(success, 50.0)
        p = certified_point(inst, [0, 1, 2, 3], Status.OPTIMAL, 0.0, "bnb", reliability=rel)
        answers.append(
            Result("line", "bnb", "tradeoff", [p], Status.OPTIMAL, 1.0, problem=3, reliability=rel)
        )
    assert answers[0].front[0].report.exact_probability == Fraction(4, 5)
    assert agree(answers[0], answers[0]) and not agree(answers[0], answers[1])


def test_certify_runs_the_registered_pair(dataset2):
    """certify of each problem names its two methods and agrees on data set 2."""
    for problem, pair in ((1, ["label", "milp"]), (2, ["label", "milp"])):
        out = solve(dataset2, "certify", problem=problem)
        assert out.status is Status.OPTIMAL and out.proved_by(out.front[0]) == pair
    tradeoff = solve(dataset2, "certify", "tradeoff", problem=3, budget=13)
    assert tradeoff.proved_by(tradeoff.front[0]) == ["outcome-label", "bnb"]
    assert tradeoff.stats["budget"] == 13 and "problem1_optima" in tradeoff.stats
