"""Tests of the argument parser: its choices, defaults and help are the registry's."""

import argparse
import re

import pytest

import uavplan
from uavplan.cli import COMMANDS
from uavplan.cli.parser import build_parser
from uavplan.cli.usage import UsageError
from uavplan.model import DATASET_PARAMETERS, TURN_MODELS
from uavplan.model.io import REQUIRED_PARAMETERS
from uavplan.solvers.pipeline import registry
from uavplan.solvers.pipeline.options import GA_GENERATIONS, GA_POPULATION, GA_PREFERENCE, OPTIONS

FLAGGED = [name for name, o in OPTIONS.items() if o.flag is not None]
"""The solve options the command line sets by a flag of their own."""


@pytest.fixture(scope="module")
def parser():
    """The parser of ``uavplan``, built once."""
    return build_parser()


def subparser(parser, command):
    """The parser of one subcommand."""
    (sub,) = [a for a in parser._actions if a.dest == "command"]
    return sub.choices[command]


def action(parser, command, flag):
    """The argparse action of ``flag`` in ``command``."""
    return subparser(parser, command)._option_string_actions[flag]


def test_the_subcommands_are_the_commands_main_runs(parser):
    """Every subcommand the parser offers has a runner in COMMANDS, and no runner is hidden."""
    (sub,) = [a for a in parser._actions if a.dest == "command"]
    assert list(sub.choices) == list(COMMANDS)


def test_method_choices_are_the_registrys(parser):
    """solve --method offers exactly registry.all_methods(), in its order."""
    assert action(parser, "solve", "--method").choices == registry.all_methods()


def test_objective_choices_are_the_registrys(parser):
    """solve --objective offers exactly the registry's objectives."""
    assert action(parser, "solve", "--objective").choices == list(registry.OBJECTIVES)


@pytest.mark.parametrize(
    ("command", "problems"),
    [("solve", registry.PROBLEMS), ("check", registry.PROBLEMS), ("compare", (1, 2))],
)
def test_problem_choices(parser, command, problems):
    """solve and check take every problem of the registry; compare the two with heuristics."""
    assert tuple(action(parser, command, "--problem").choices) == tuple(problems)
    assert action(parser, command, "--problem").default == 1


@pytest.mark.parametrize("name", FLAGGED)
def test_each_flagged_option_is_built_from_the_options_table(parser, name):
    """A solve option's flag stores under its keyword, with the table's choices and help."""
    o = OPTIONS[name]
    act = action(parser, "solve", o.flag)
    assert act.dest == name
    assert tuple(act.choices or ()) == o.choices
    assert o.summary in act.help
    if o.default is not None:
        assert f"(default: {o.default})" in act.help


@pytest.mark.parametrize("name", FLAGGED)
def test_an_option_not_given_reaches_the_registry_as_none(parser, name):
    """No solve option has an argparse default, so the registry alone decides what applies."""
    args = subparser(parser, "solve").parse_args([])
    assert getattr(args, name) is None


def test_method_help_lists_every_problems_methods(parser):
    """--method's help names each problem's methods as the registry lists them."""
    text = action(parser, "solve", "--method").help
    for problem in registry.PROBLEMS:
        assert f"Problem {problem}: {', '.join(registry.methods(problem))}" in text


def test_objective_help_lists_every_objective(parser):
    """--objective's help gives each objective's summary from the registry."""
    text = action(parser, "solve", "--objective").help
    for o in registry.OBJECTIVES.values():
        assert f"{o.name}: {o.summary}" in text


def test_compare_defaults_are_the_gas(parser):
    """compare's GA settings default to the values solve's GA uses."""
    args = subparser(parser, "compare").parse_args([])
    assert (args.generations, args.population, args.preference) == (
        GA_GENERATIONS,
        GA_POPULATION,
        GA_PREFERENCE,
    )
    assert OPTIONS["generations"].default == GA_GENERATIONS
    assert OPTIONS["population"].default == GA_POPULATION


@pytest.mark.parametrize("command", ["solve", "compare", "check", "convert", "generate"])
def test_every_command_reading_an_instance_takes_the_six_parameters(parser, command):
    """Each of the six thresholds is a float flag, and --params names a reference set."""
    for name in REQUIRED_PARAMETERS:
        assert action(parser, command, f"--{name}").type is float
    assert action(parser, command, "--params").choices == sorted(DATASET_PARAMETERS)


def test_turn_model_choices_are_the_models(parser):
    """--turn-model offers exactly the turning models the checker knows."""
    for command in ("solve", "compare", "check"):
        assert tuple(action(parser, command, "--turn-model").choices) == tuple(TURN_MODELS)


def test_reliability_flags_only_where_problem_3_is(parser):
    """--success and --cap exist for solve and check, not for compare (no Problem 3)."""
    for command in ("solve", "check"):
        assert {"--success", "--cap"} <= set(subparser(parser, command)._option_string_actions)
    assert "--success" not in subparser(parser, "compare")._option_string_actions


@pytest.mark.parametrize(
    ("argv", "words"),
    [
        (["solve", "--method", "sa"], "argument --method: invalid choice: 'sa'"),
        (["solve", "--backend", "gurobi"], "argument --backend: invalid choice: 'gurobi'"),
        (["compare", "--problem", "3"], "argument --problem: invalid choice: 3"),
        (["check"], "the following arguments are required: --path"),
        (["solve", "--seed", "x"], "argument --seed: invalid int value: 'x'"),
        (["frobnicate"], "argument command: invalid choice: 'frobnicate'"),
        ([], "the following arguments are required: command"),
    ],
)
def test_a_parse_error_is_a_usage_error(parser, argv, words):
    """argparse's errors raise UsageError (one line, exit 2), never SystemExit."""
    with pytest.raises(UsageError, match=re.escape(words)):
        parser.parse_args(argv)


def test_solve_help_shows_the_registry(capsys):
    """`uavplan solve --help` exits 0 and shows every method and backend."""
    with pytest.raises(SystemExit) as exc:
        build_parser().parse_args(["solve", "--help"])
    assert exc.value.code == 0
    text = " ".join(capsys.readouterr().out.split())
    for name in (*registry.all_methods(), *OPTIONS["backend"].choices):
        assert name in text


def test_version_prints_the_packages_version(run_cli):
    """uavplan --version prints 'uavplan X.Y.Z' (the package's __version__) and exits 0."""
    ran = run_cli("--version")
    assert (ran.code, ran.out, ran.err) == (0, f"uavplan {uavplan.__version__}\n", "")


def leaf_parsers(parser, command):
    """The parsers that end a command line of ``command``: its own, or each of its
    subcommands' (``library list``, ``library get``, ...)."""
    own = subparser(parser, command)
    nested = [a for a in own._actions if isinstance(a, argparse._SubParsersAction)]
    return list(nested[0].choices.values()) if nested else [own]


@pytest.mark.parametrize("command", list(COMMANDS))
def test_every_command_takes_quiet(parser, command):
    """--quiet is a flag of each command (of each subcommand of one that has them), off by
    default, so scripts can pass it to any."""
    for leaf in leaf_parsers(parser, command):
        flag = leaf._option_string_actions["--quiet"]
        assert flag.default is False and flag.nargs == 0
