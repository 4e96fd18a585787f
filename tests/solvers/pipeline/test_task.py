"""Tests of one validated call: every refusal names its option, and defaults are filled."""

import pytest

from uavplan.model import Reliability, Turning
from uavplan.model.option_error import OptionError
from uavplan.solvers.pipeline.task import make_task

# (call, option named, words of the reason): every kind of refusal.
REFUSED = [
    (dict(problem=4), "problem", "expected 1, 2 or 3"),
    (dict(method="gaa"), "method", "unknown method 'gaa'"),
    (dict(method="bnb"), "method", "bnb solves Problem 3 only"),
    (dict(problem=3, method="ga"), "method", "ga solves Problem 1 and Problem 2 only"),
    (dict(objective="fastest"), "objective", "unknown objective"),
    (dict(objective="tradeoff"), "objective", "objective of Problem 3 only"),
    (dict(problem=3, objective="pareto"), "objective", "objective of Problems 1 and 2 only"),
    (dict(problem=3, objective="tradeoff", method="milp"), "method", "does not solve"),
    (dict(method="ga", objective="pareto"), "objective", "heuristics have their own cost"),
    (dict(objective="weighted"), "preference", "the weighted objective needs it"),
    (dict(preference=0.5), "preference", "only used with the weighted objective"),
    (dict(method="astar", preference=0.5), "preference", "only used with the weighted"),
    (dict(time_limit=-1), "time_limit", "positive number of seconds"),
    (dict(method="label", backend="highs"), "backend", "not used by method label"),
    (dict(problem=3, backend="cvxpy"), "backend", "not used by method label"),
    (
        dict(problem=3, objective="prob1", backend="cvxpy", formulation="arc-flow"),
        "backend",
        "not used by method label",
    ),
    (dict(problem=3, method="milp", formulation="arc-flow"), "formulation", "Problem 3"),
    (dict(turning=Turning()), "turning", "only used by Problem 2"),
    (dict(problem=3, turning=Turning()), "turning", "only used by Problem 2"),
    (dict(reliability=Reliability()), "reliability", "only used by Problem 3"),
    (dict(budget=3), "budget", "only used by Problem 3"),
    (dict(problem=2, warm="hint"), "warm", "only used by Problem 1"),
    (dict(problem=2, start="label"), "start", "method label of Problem 2 takes greedy"),
    (dict(problem=2, start="none"), "start", "takes greedy, astar, ga"),
    (dict(method="certify", start="label"), "start", "method certify of Problem 1 takes"),
    (dict(seed=3), "seed", "only used by method ga or ga-traditional"),
    (dict(method="astar", seed=3), "seed", "only used by method ga or ga-traditional"),
    (dict(method="ga", weights=(1, 1, 1)), "weights", "only used by method astar"),
    (dict(method="ga", generations=0), "generations", "an integer >= 1"),
    (dict(max_nodes=10), "max_nodes", "only used by Problem 3"),
    (dict(problem=3, max_nodes=10), "max_nodes", "not used by method label (used by bnb)"),
    (dict(problem=3, objective="max-probability", budget=-1), "budget", ">= 0"),
    (dict(problem=2, method="milp", max_labels=5), "max_labels", "not used by method milp"),
    (dict(nonsense=1), "nonsense", "no such option"),
]


@pytest.mark.parametrize(("call", "option", "words"), REFUSED)
def test_a_call_that_does_not_apply_is_refused(call, option, words):
    """Every option that does not apply, and every bad value, is an OptionError naming it."""
    with pytest.raises(OptionError) as err:
        make_task(**call)
    assert err.value.option == option
    assert words in err.value.reason
    assert str(err.value) == f"{option}: {err.value.reason}"


def test_defaults_are_filled_for_the_options_a_method_takes():
    """A bare call gets label-setting of the Pareto front, with the label options' defaults."""
    t = make_task()
    assert (t.problem, t.method, t.objective) == (1, "label", "pareto")
    assert t["start"] == "greedy" and list(t["incumbents"]) == [] and t["backend"] is None
    milp = make_task(method="milp")
    assert (milp["backend"], milp["formulation"], milp["warm"]) == ("highs", "arc-pair", "cutoff")
    ga = make_task(method="ga")
    assert (ga.objective, ga["preference"], ga["generations"], ga["seed"]) == (
        "weighted",
        0.5,
        200,
        0,
    )


@pytest.mark.parametrize(
    ("problem", "objective", "method"),
    [
        (1, None, "label"),
        (2, None, "label"),
        (3, None, "label"),
        (3, "prob1", "label"),
        (3, "max-probability", "outcome-label"),
        (3, "tradeoff", "outcome-label"),
    ],
)
def test_the_default_method_is_the_objectives_first(problem, objective, method):
    """Without a method, each objective gets its first exact method."""
    assert make_task(problem, objective=objective).method == method


def test_a_certify_task_splits_into_its_methods_tasks():
    """for_method keeps what the method takes (and the time limit), with its own defaults."""
    t = make_task(method="certify", backend="ortools-scip", time_limit=5.0)
    label, milp = t.for_method("label"), t.for_method("milp")
    assert label.method == "label" and label["backend"] is None and label.time_limit == 5.0
    assert milp["backend"] == "ortools-scip" and milp["warm"] == "cutoff"
