"""Every numeric flag of every command declares the values it accepts, and a value outside
them is refused before anything runs: exit 2, one line naming the flag."""

from __future__ import annotations

import math

import pytest
from commands import COMMANDS

from uavplan.cli.parser import flag_name
from uavplan.solvers.pipeline.options import COMMAND_OPTIONS, OPTIONS, Interval

NUMERIC = [
    (words, action)
    for words, sub in COMMANDS
    for action in sub._actions
    if action.type in (int, float) and not action.choices
]
GENERIC = [-1, 0, math.nan, math.inf, -math.inf, 1e308, -1e308, 10**20]


def _outside(action) -> list:
    """Values the flag's declared check refuses: past each end of an interval, non-finite
    numbers, and a generic set of extremes the check refuses."""
    check = action.accepts.check
    values = list(GENERIC)
    if isinstance(check, Interval):
        step = 1 if check.integer else 1e-9
        if check.low is not None:
            values.append(
                check.low if check.open_low else check.low - max(step, abs(check.low) * 1e-9)
            )
        if check.high is not None:
            values.append(
                check.high if check.open_high else check.high + max(step, abs(check.high) * 1e-9)
            )
    if action.type is int:
        values = [v for v in values if isinstance(v, int) or (math.isfinite(v) and v == int(v))]
        values = [int(v) for v in values]
    refused = [v for v in values if action.accepts.refuse(v) is not None]
    assert refused, f"{flag_name(action)}: nothing out of range to try"
    return sorted(set(refused), key=repr)


def _argv(words, sub_actions, flag_action, value) -> list[str]:
    argv = [*words]
    for action in sub_actions:
        if action is flag_action or not action.required:
            continue
        if not action.option_strings:
            argv.append("name")
        elif getattr(action, "writes", False):
            argv += [action.option_strings[-1], "elsewhere.out"]
        elif action.dest == "path":
            argv += ["--path", "0,1"]
        else:
            raise AssertionError(f"no test value for {flag_name(action)}")
    text = repr(value) if isinstance(value, float) else str(value)
    flag = flag_action.option_strings[-1]
    if flag_action.nargs is None:
        return [*argv, f"{flag}={text}"]  # so that argparse takes -1e+308 for a value
    n = flag_action.nargs if isinstance(flag_action.nargs, int) else 1
    return [*argv, flag, *([text] * n)]


@pytest.mark.parametrize(("words", "sub"), COMMANDS, ids=[" ".join(w) for w, _ in COMMANDS])
def test_every_numeric_flag_declares_its_range(words, sub):
    """A numeric flag without choices has an entry of the options tables (a new one fails
    here until it is declared)."""
    for action in sub._actions:
        if action.type in (int, float) and not action.choices:
            assert getattr(action, "accepts", None) is not None, flag_name(action)


@pytest.mark.parametrize(
    ("words", "action"), NUMERIC, ids=[f"{' '.join(w)} {flag_name(a)}" for w, a in NUMERIC]
)
def test_a_value_out_of_range_is_refused_naming_the_flag(run_cli, words, action):
    """Every refused value of every numeric flag: exit 2, one line ``FLAG: ...``, nothing
    written (the check runs before the command)."""
    sub = dict(COMMANDS)[words]
    for value in _outside(action):
        got = run_cli(*_argv(words, sub._actions, action, value))
        flag = action.option_strings[-1]
        assert got.code == 2, (value, got.err)
        named = (f"uavplan: error: {flag}: ", f"uavplan: error: argument {flag_name(action)}: ")
        assert got.err.startswith(named), (value, got.err)
        assert got.err.count("\n") == 1 and got.written() == [], (value, got.err)


INTERVALS = [
    (name, o.check)
    for name, o in {**OPTIONS, **COMMAND_OPTIONS}.items()
    if isinstance(o.check, Interval)
]


@pytest.mark.parametrize(("name", "interval"), INTERVALS, ids=[n for n, _ in INTERVALS])
def test_each_interval_accepts_its_ends_and_refuses_past_them(name, interval):
    """A closed end is accepted, an open one refused, and a value past either refused; so is
    a boolean, and a fraction where an integer is due."""
    for end, is_open, past in (
        (interval.low, interval.open_low, -1),
        (interval.high, interval.open_high, 1),
    ):
        if end is None:
            continue
        end = int(end) if interval.integer else end
        assert (interval(end) is not None) == is_open, (name, end)
        assert interval(end + past) is not None, (name, end + past)
    assert interval(True) is not None
    if interval.integer:
        assert interval(1.5) is not None


@pytest.mark.parametrize(
    ("options", "field"),
    [
        ({"methods": ["ga"], "population": 0}, "population"),
        ({"methods": ["ga"], "generations": -1}, "generations"),
        ({"methods": ["ga"], "seeds": 0}, "seeds"),
    ],
)
def test_library_score_refuses_ga_options_out_of_range(options, field):
    """``library.score`` itself refuses them (a LibraryError naming the option), before any
    GA runs into its own assertion."""
    from uavplan.library import LibraryError
    from uavplan.library.scoring import score

    with pytest.raises(LibraryError, match=f"^{field}: must be"):
        score(**options)
