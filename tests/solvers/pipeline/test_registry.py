"""Tests of the registry: the table of problems, methods, objectives and certifiers."""

import importlib
import inspect

from uavplan.solvers.pipeline import registry
from uavplan.solvers.pipeline.options import OPTIONS
from uavplan.solvers.pipeline.solve import solve as pipeline_solve


def test_certify_takes_both_methods_options_with_the_values_both_accept():
    """certify's options are the union of its two methods', each choice the intersection."""
    takes = registry.options_of(1, "certify", "pareto")
    assert {"backend", "formulation", "warm", "start", "incumbents"} <= set(takes)
    assert takes["start"] == ("greedy", "none", "astar", "ga")
    assert set(registry.options_of(3, "certify", "prob1")) == {"reliability", "budget"}
    tradeoff = set(registry.options_of(3, "certify", "tradeoff"))
    assert tradeoff == {"reliability", "budget", "max_nodes"}


def test_every_objective_has_two_certifiers_that_solve_it():
    """Each (problem, objective) names two different exact methods of that problem."""
    for (problem, objective), (a, b) in registry.CERTIFIERS.items():
        assert a != b
        for name in (a, b):
            method = registry.find(problem, name)
            assert method.exact and objective in method.objectives


def test_every_runner_exists():
    """Each method's runner names an importable function of the package."""
    for m in registry.METHODS:
        module, function = m.runner.split(":")
        assert callable(getattr(importlib.import_module(f"uavplan.{module}"), function))


def test_solve_takes_exactly_the_registered_options():
    """uavplan.solve's keywords are the options table plus instance, method, objective and
    problem: a new option cannot be forgotten in one of them."""
    names = set(inspect.signature(pipeline_solve).parameters)
    outputs = {"certificate", "source"}  # what is written after the solve, not how it solves
    assert names == set(OPTIONS) | {"instance", "method", "objective", "problem"} | outputs


def test_method_lists_per_problem():
    """Each problem lists its exact methods, certify, then its heuristics."""
    assert registry.methods(1) == [
        "label", "milp", "certify", "ga", "ga-traditional", "astar", "astar-basic",
    ]  # fmt: skip
    assert registry.methods(3) == ["label", "outcome-label", "bnb", "milp", "enumerate", "certify"]
    assert registry.all_methods()[:5] == ["label", "milp", "certify", "ga", "ga-traditional"]


def test_every_exact_objective_can_be_re_proved_and_says_what_its_answer_is():
    """Each objective an exact method solves has two certifiers (so that verify --resolve
    can always re-solve it), and each names its answer's form, which verify checks."""
    from uavplan.solvers.certificates.verify import FRONTS

    for m in registry.METHODS:
        for objective in m.objectives if m.exact else ():
            assert (m.problem, objective) in registry.CERTIFIERS, (m.problem, objective)
    assert {o.answer for o in registry.OBJECTIVES.values()} == set(registry.ANSWERS)
    assert FRONTS == ("pareto", "prob1")
    assert registry.answer_of("tradeoff") == "tradeoff" and registry.answer_of("astar") == "point"
