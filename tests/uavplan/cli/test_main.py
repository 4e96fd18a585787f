"""Tests of the command line's entry point: the exit codes 0, 1, 2 and 3 (a bug), and the
installed ``uavplan`` script and ``python -m uavplan`` running it."""

import importlib
import sys
from pathlib import Path

import pytest

from uavplan import cli
from uavplan.solvers import CertificationError, CheckerRejected

from known import KNOWN_FRONTS

# The modules, not the functions of the same names that uavplan.cli re-exports over them.
solve_command = importlib.import_module("uavplan.cli.solve_command")
compare_command = importlib.import_module("uavplan.cli.compare_command")

UAVPLAN = str(Path(sys.executable).parent / "uavplan")
PATH = ",".join(map(str, KNOWN_FRONTS["dataset1"][0][2]))


def test_every_command_has_a_runner():
    """COMMANDS maps each subcommand to a function; main dispatches on it."""
    assert list(cli.COMMANDS) == [
        "solve",
        "compare",
        "check",
        "convert",
        "generate",
        "export-model",
        "bench",
        "library",
        "verify",
        "report",
    ]
    assert all(callable(run) for run in cli.COMMANDS.values())


def test_main_returns_the_runners_exit_code(monkeypatch):
    """main returns what the subcommand's runner returns, with the parsed arguments."""
    seen = []
    monkeypatch.setitem(cli.COMMANDS, "check", lambda args: seen.append(args.path) or 7)
    assert cli.main(["check", "--path", "0,1"]) == 7
    assert seen == ["0,1"]


@pytest.mark.parametrize(
    ("argv", "code"),
    [
        (["check", "--path", PATH], 0),
        (["check", "--path", "0,503,612"], 1),
        (["solve", "dataset1", "--alpha2", "9", "--beta1", "9"], 1),
        (["check", "--path", "0,x"], 2),
        (["solve", "dataset9"], 2),
        ([], 2),
    ],
)
def test_exit_codes(run_cli, argv, code):
    """0 success, 1 no path or an infeasible one, 2 bad usage or input."""
    assert run_cli(*argv).code == code


@pytest.mark.parametrize(
    "error",
    [
        CheckerRejected("label returned path [0, 326] that the checker rejects"),
        CertificationError("label and milp disagree at 12 corrections"),
    ],
)
def test_a_bug_exits_3_with_one_line(run_cli, monkeypatch, error):
    """A checker rejection or a certification failure exits 3 with one line saying it is a bug."""

    def broken(*args, **kwargs):
        raise error

    monkeypatch.setattr(solve_command, "solve", broken)
    ran = run_cli("solve", "dataset2", "--json")
    assert ran.code == 3 and ran.out == ""
    assert ran.err == f"uavplan: internal error (a bug, please report it): {error}\n"


def test_a_heuristic_beating_the_exact_front_exits_3(run_cli, monkeypatch):
    """compare stops with exit 3 when a heuristic would beat the proved front."""

    def beaten(*args, **kwargs):
        raise CertificationError("a heuristic path with 11 corrections beats the exact fewest")

    monkeypatch.setattr(compare_command, "compare", beaten)
    ran = run_cli("compare", "dataset2", "--csv", "runs.csv")
    assert ran.code == 3 and "internal error" in ran.err and ran.written() == []


def test_an_unexpected_exception_is_a_bug_in_one_line(monkeypatch, capsys):
    """Any other exception is exit 3 with one line naming it (never 1, never a usage error);
    the traceback only with --debug or UAVPLAN_DEBUG=1."""

    def crash(args):
        raise ZeroDivisionError("boom")

    monkeypatch.setitem(cli.COMMANDS, "check", crash)
    monkeypatch.delenv("UAVPLAN_DEBUG", raising=False)
    assert cli.main(["check", "--path", "0,1"]) == 3
    err = capsys.readouterr().err
    assert err == (
        "uavplan: internal error (a bug, please report it): ZeroDivisionError: boom "
        "(--debug or UAVPLAN_DEBUG=1 shows the traceback)\n"
    )
    assert cli.main(["check", "--path", "0,1", "--debug"]) == 3
    err = capsys.readouterr().err
    assert err.startswith("uavplan: internal error") and "Traceback" in err and "boom" in err
    monkeypatch.setenv("UAVPLAN_DEBUG", "1")
    assert cli.main(["check", "--path", "0,1"]) == 3
    assert "Traceback" in capsys.readouterr().err


def test_help_exits_0(capsys):
    """--help prints every subcommand and exits 0."""
    assert cli.main(["--help"]) == 0
    out = capsys.readouterr().out
    assert all(command in out for command in cli.COMMANDS)


@pytest.mark.parametrize("launcher", [[UAVPLAN], [sys.executable, "-m", "uavplan"]])
def test_the_script_and_python_m_exit_with_mains_code(tmp_path, launcher, processes):
    """The installed script and `python -m uavplan` run main and exit with its code."""
    ok = processes.run(
        [*launcher, "check", "--path", PATH],
        cwd=tmp_path,
        capture_output=True,
        text=True,
    )
    assert ok.returncode == 0 and "feasible" in ok.stdout
    bad = processes.run(
        [*launcher, "check", "--path", "0,x"],
        cwd=tmp_path,
        capture_output=True,
        text=True,
    )
    assert bad.returncode == 2 and bad.stdout == ""
    assert bad.stderr.startswith("uavplan: error: --path:") and bad.stderr.count("\n") == 1
