"""Tests of the one solve pipeline: strict calls, the unreachable, incumbents, heuristic starts."""

import re

import pytest

import uavplan
from uavplan.model import Parameters, Reliability, Turning, check, load, write_instance
from uavplan.model.option_error import OptionError
from uavplan.solvers import Status, solve
from uavplan.solvers.pipeline.registry import methods

from helpers import E, H, S, V, make_instance, random_instance

# A line A - V - H - B of 10 m legs at delta 1: with these limits only A-V-H-B flies.
LINE = [(S, 0, 0, 0), (V, 10, 0, 0), (H, 20, 0, 0), (E, 30, 0, 0)]
PARAMS = Parameters(alpha1=20, alpha2=20, beta1=20, beta2=20, theta=25, delta=1.0)


def test_the_issues_silently_ignored_calls_are_refused(dataset2):
    """The calls that used to run while ignoring options are each an OptionError."""
    calls = [
        dict(problem=3, objective="prob1", backend="cvxpy", formulation="arc-flow"),
        dict(problem=2, warm="hint"),
        dict(time_limit=-1),
        dict(method="label", backend="cvxpy"),
    ]
    for call in calls:
        with pytest.raises(OptionError):
            solve(dataset2, **call)


@pytest.mark.parametrize("problem", [1, 2, 3])
def test_an_unreachable_instance_is_infeasible_for_every_method(problem):
    """When no chain of legs joins A to B, every method answers infeasible with the reason."""
    inst = make_instance(LINE, Parameters(1, 1, 1, 1, 1, 1.0))
    for method in methods(problem):
        result = solve(inst, method, problem=problem)
        assert result.status is Status.INFEASIBLE and result.front == []
        assert "impossible under these thresholds" in result.reason
        assert result.method == method and result.problem == problem


@pytest.mark.parametrize("problem", [1, 2, 3])
def test_a_loaded_instance_cut_by_its_limits_is_infeasible_not_bad_input(problem, tmp_path):
    """A file whose limits cut A from B loads; every method answers infeasible with the
    reason, and the checker still checks a path on it."""
    path = tmp_path / "cut.csv"
    write_instance(make_instance(LINE, PARAMS, name="cut"), path)
    inst = load(path, delta=100.0)
    for method in methods(problem):
        result = solve(inst, method, problem=problem)
        assert result.status is Status.INFEASIBLE and result.front == [], method
        assert result.reason.startswith("A -> B is impossible under these thresholds"), method
    report = check(inst, [0, 1, 2, 3], problem=problem)
    assert not report.feasible and len(report.legs) == 3
    assert report.first_violation.startswith("vertical error 1000.000000 on arrival at vertical")


def test_problem_settings_are_reported_with_every_answer(dataset2):
    """A Problem 2 answer carries its turning, a Problem 3 answer its correction model."""
    p2 = solve(dataset2, problem=2, turning=Turning(radius=300.0))
    assert p2.turning == Turning(radius=300.0) and p2.reliability is None
    p3 = solve(dataset2, problem=3, reliability=Reliability(0.9, 4.0))
    assert p3.reliability == Reliability(0.9, 4.0) and p3.turning is None


@pytest.mark.parametrize(
    ("bad", "words"), [([0, 2, 3], "infeasible"), ([0, 1, 99, 3], "no such points [99]")]
)
@pytest.mark.parametrize("problem", [1, 2])
def test_given_incumbents_must_exist_and_pass_the_checker(bad, words, problem):
    """An incumbent with an unknown point, or one the checker rejects, is bad input."""
    inst = make_instance(LINE, PARAMS)
    assert check(inst, [0, 1, 2, 3]).feasible
    with pytest.raises(OptionError, match=f"incumbents: .*{re.escape(words)}"):
        solve(inst, "label", problem=problem, incumbents=[bad])


def test_a_given_incumbent_is_used_and_changes_nothing():
    """A feasible incumbent leaves the exact front as it is."""
    inst = random_instance(2, n=14)
    plain = solve(inst, "milp")
    seeded = solve(inst, "milp", start="none", incumbents=[list(plain.front[0].path)])
    assert [(p.corrections, p.path) for p in seeded.front] == [
        (p.corrections, p.path) for p in plain.front
    ]


@pytest.mark.parametrize("start", ["astar", "ga"])
def test_a_heuristic_start_gives_the_same_front(dataset2, start):
    """Starting from a heuristic's paths (label and MILP alike) changes no front point."""
    for method in ("label", "milp"):
        result = solve(dataset2, method, start=start)
        assert [p.corrections for p in result.front] == [12]
        assert result.front[0].length == pytest.approx(109342.28060273975, rel=1e-12)


def test_every_path_the_pipeline_returns_passes_the_checker(dataset2):
    """Whatever the method, each returned path is feasible by the independent checker."""
    for call in (
        dict(method="label"),
        dict(method="ga", seed=1, generations=30),
        dict(method="astar"),
        dict(method="label", problem=2),
        dict(method="bnb", problem=3, objective="max-probability"),
    ):
        result = solve(dataset2, **call)
        problem = call.get("problem", 1)
        for p in result.front:
            assert check(dataset2, list(p.path), problem).feasible


def test_the_public_solve_is_the_pipeline():
    """uavplan.solve is the pipeline's solve (one entry point)."""
    from uavplan.solvers.pipeline.solve import solve as pipeline_solve

    assert uavplan.solve is pipeline_solve


@pytest.mark.parametrize(
    ("typo", "meant"),
    [("methd", "method"), ("objectve", "objective"), ("time_limt", "time_limit"),
     ("incumbent", "incumbents"), ("max_node", "max_nodes")],
)  # fmt: skip
def test_a_misspelt_keyword_names_the_keyword_meant(dataset2, typo, meant):
    """A keyword solve does not take is a TypeError that names the closest one it does."""
    with pytest.raises(TypeError, match=rf"unexpected keyword argument '{typo}'; did you mean "
                                         rf"'{meant}'\?"):  # fmt: skip
        uavplan.solve(dataset2, **{typo: "label"})


def test_a_keyword_like_no_other_is_refused_without_a_guess(dataset2):
    """A keyword far from every one solve takes is refused, with no keyword suggested."""
    with pytest.raises(TypeError) as refused:
        uavplan.solve(dataset2, colour="red")
    assert "colour" in str(refused.value) and "did you mean" not in str(refused.value)


@pytest.mark.parametrize(
    ("call", "option", "meant"),
    [
        (dict(method="lable"), "method", "label"),
        (dict(problem=3, method="outcome-lable"), "method", "outcome-label"),
        (dict(objective="paretto"), "objective", "pareto"),
        (dict(method="milp", backend="higs"), "backend", "highs"),
        (dict(method="milp", formulation="bigm"), "formulation", "big-m"),
        (dict(method="milp", start="gredy"), "start", "greedy"),
        (dict(method="milp", warm="hnt"), "warm", "hint"),
    ],
)
def test_a_misspelt_choice_names_the_value_meant(dataset2, call, option, meant):
    """A misspelt method, objective or choice of an option is an OptionError naming the option
    and the closest accepted value."""
    with pytest.raises(OptionError) as refused:
        uavplan.solve(dataset2, **call)
    assert refused.value.option == option
    assert refused.value.reason.endswith(f"; did you mean '{meant}'?"), refused.value.reason


def test_keyword_checking_keeps_the_signature():
    """The checked solve shows its own signature and docstring (for help() and the docs)."""
    import inspect

    from uavplan.solvers.pipeline.options import OPTIONS

    keywords = inspect.signature(uavplan.solve).parameters
    assert set(OPTIONS) <= set(keywords) and "instance" in keywords
    assert uavplan.solve.__doc__.startswith("Solve ``instance``")
