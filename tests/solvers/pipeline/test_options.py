"""Tests of the options table: every option's validator refuses what it should, in words."""

import math

import pytest

from uavplan.model import Reliability, Turning
from uavplan.solvers.pipeline.options import OPTIONS

GOOD = {
    "time_limit": 0.5,
    "progress": print,
    "on_step": print,
    "backend": "ortools-scip",
    "formulation": "big-m",
    "start": "ga",
    "warm": "hint",
    "preference": 0.25,
    "incumbents": [[0, 3, 5]],
    "turning": Turning(),
    "reliability": Reliability(),
    "budget": 0,
    "seed": 7,
    "generations": 1,
    "population": 3,
    "on_generation": print,
    "weights": (0.0, 1.0, 2.5),
    "max_labels": 1,
    "max_sequences": 1,
    "max_nodes": 1,
}

BAD = [
    ("time_limit", -1, "positive number of seconds"),
    ("time_limit", 0, "positive number of seconds"),
    ("time_limit", math.inf, "positive number of seconds"),
    ("time_limit", math.nan, "positive number of seconds"),
    ("time_limit", True, "positive number of seconds"),
    ("backend", "gurobi", "expected one of highs"),
    ("formulation", "tight", "expected one of big-m, arc-flow"),
    ("start", "label-setting", "expected one of none"),
    ("warm", "cold", "expected one of cutoff"),
    ("preference", 0.0, "strictly between 0 and 1"),
    ("preference", 1.0, "strictly between 0 and 1"),
    ("preference", "0.5", "strictly between 0 and 1"),
    ("incumbents", [0, 3, 5], "list of paths"),
    ("incumbents", [[0, 1.5]], "must be integers"),
    ("turning", (200.0, None), "expected a Turning object"),
    ("reliability", 0.8, "expected a Reliability object"),
    ("budget", -1, "a number of corrections >= 0"),
    ("budget", 2.0, "a number of corrections >= 0"),
    ("seed", -1, "an integer >= 0"),
    ("generations", 0, "an integer >= 1"),
    ("population", 2, "an integer >= 3"),
    ("weights", (1.0, 2.0), "three numbers >= 0"),
    ("weights", (1.0, -2.0, 1.0), "three numbers >= 0"),
    ("weights", (1.0, math.inf, 1.0), "three numbers >= 0"),
    ("max_labels", 0, "an integer >= 1"),
    ("progress", 3, "a function"),
    ("on_step", "steps", "a function"),
]


def test_every_option_has_a_good_example():
    """The table of good values covers every option, and each is accepted."""
    assert set(GOOD) == set(OPTIONS)
    for name, value in GOOD.items():
        assert OPTIONS[name].refuse(value) is None, name


@pytest.mark.parametrize(("name", "value", "words"), BAD)
def test_bad_values_are_refused_with_a_reason(name, value, words):
    """Each bad value is refused, and the reason says what is expected."""
    why = OPTIONS[name].refuse(value)
    assert why is not None and words in why


def test_choices_defaults_and_flags_are_consistent():
    """A choice's default is one of its choices, and no two options share a flag."""
    for o in OPTIONS.values():
        if o.choices and o.default is not None:
            assert o.default in o.choices
    flags = [o.flag for o in OPTIONS.values() if o.flag]
    assert len(flags) == len(set(flags)) and all(f.startswith("--") for f in flags)


def _ranged_calls():
    """(option, problem, method, objective) for each ranged option and each method taking it."""
    from uavplan.solvers.pipeline import registry
    from uavplan.solvers.pipeline.options import Interval

    calls = []
    for name, option in OPTIONS.items():
        if not isinstance(option.check, Interval):
            continue
        for m in registry.METHODS:
            if name in m.options or name in registry.COMMON:
                objectives = registry.objectives_of(m.problem, m.name) or (None,)
                needing = [
                    o for o in objectives if o is not None and name in registry.OBJECTIVES[o].needs
                ]
                calls.append((name, m.problem, m.name, (needing or objectives)[0]))
    return calls


@pytest.mark.parametrize(("name", "problem", "method", "objective"), _ranged_calls())
def test_the_registry_refuses_each_ranged_option_past_its_ends(name, problem, method, objective):
    """For every method that takes a ranged option, ``make_task`` refuses a value past either
    end of the option's interval, naming the option."""
    from uavplan.model.option_error import OptionError
    from uavplan.solvers.pipeline.task import make_task

    check = OPTIONS[name].check
    step = 1 if check.integer else 1e-9
    past = []
    if check.low is not None:
        past.append(check.low if check.open_low else check.low - step)
    if check.high is not None:
        past.append(check.high if check.open_high else check.high + step)
    past += [math.nan, math.inf] if not check.integer else [1.5]
    extra = {"preference": 0.5} if name != "preference" and objective == "weighted" else {}
    for value in past:
        if check.integer and isinstance(value, float) and value.is_integer():
            value = int(value)
        with pytest.raises(OptionError) as refused:
            make_task(problem, method, objective, **extra, **{name: value})
        assert refused.value.option == name, (value, refused.value)
