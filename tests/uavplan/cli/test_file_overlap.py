"""No output of any command may replace one of its inputs: every output option of the parser
against every input of the same command, through links too, refused before anything runs."""

from __future__ import annotations

import argparse
import os
from pathlib import Path

import pytest
from commands import COMMANDS

from uavplan.cli.parser import flag_name


def _pairs() -> list[tuple[tuple[str, ...], argparse.Action, argparse.Action, list]]:
    out = []
    for words, sub in COMMANDS:
        actions = sub._actions
        for output in (a for a in actions if getattr(a, "writes", False)):
            for source in (a for a in actions if getattr(a, "reads", None)):
                out.append((words, output, source, actions))
    return out


PAIRS = _pairs()
LINKS = ("same name", "symbolic link", "hard link", "resolves to it")


def _argv(words, actions, values: dict[argparse.Action, str]) -> list[str]:
    """The command line giving each action in ``values`` its value, and every other required
    argument a harmless one."""
    positional, options = [], []
    for action in actions:
        value = values.get(action)
        if value is None and action.required and action.option_strings:
            assert getattr(action, "writes", False), f"no test value for {flag_name(action)}"
            value = "elsewhere.out"
        if value is None and action.required and not action.option_strings:
            value = "name"  # a positional that is no file (library get's name)
        if value is None:
            continue
        if action.option_strings:
            options += [action.option_strings[-1], value]
        else:
            positional.append(value)
    return [*words, *positional, *options]


def _output_name(folder: Path, link: str) -> str:
    if link == "same name":
        return "in.dat"
    if link == "symbolic link":
        os.symlink("in.dat", folder / "sym.dat")
        return "sym.dat"
    if link == "hard link":
        os.link(folder / "in.dat", folder / "hard.dat")
        return "hard.dat"
    return "missing/../in.dat"


@pytest.mark.parametrize("link", LINKS)
@pytest.mark.parametrize(
    ("words", "output", "source", "actions"),
    PAIRS,
    ids=[f"{' '.join(w)} {flag_name(o)}={flag_name(s)}" for w, o, s, _ in PAIRS],
)
def test_an_output_that_is_an_input_is_refused(
    run_cli, tmp_path, words, output, source, actions, link
):
    """Exit 2, one line naming the output option and the input, the input untouched and
    nothing else written."""
    (tmp_path / "in.dat").write_bytes(b"keep\n")
    target = _output_name(tmp_path, link)
    before = sorted(p.name for p in tmp_path.iterdir())
    got = run_cli(*_argv(words, actions, {output: target, source: "in.dat"}))
    assert got.code == 2, got.err
    assert got.err.count("\n") == 1, got.err
    assert flag_name(output) in got.err and "never replaces an input" in got.err, got.err
    assert (tmp_path / "in.dat").read_bytes() == b"keep\n"
    assert sorted(p.name for p in tmp_path.iterdir()) == before


def test_every_command_with_an_input_and_an_output_is_covered():
    """The pairs above reach every command that both reads and writes a file."""
    covered = {words for words, *_ in PAIRS}
    assert {
        ("solve",), ("compare",), ("convert",), ("export-model",), ("bench",),
        ("library", "score"), ("report",),
    } <= covered  # fmt: skip


@pytest.mark.parametrize(("words", "sub"), COMMANDS, ids=[" ".join(w) for w, _ in COMMANDS])
def test_every_file_argument_is_declared(words, sub):
    """Each argument that names a file (a FILE metavar, an output, a grid, run files) is
    declared an input or an output, so the check above covers it."""
    for action in sub._actions:
        metavar = str(action.metavar or "")
        names_a_file = "FILE" in metavar or action.dest in (
            "output",
            "csv",
            "plot",
            "certificate",
            "grid",
            "runs",
            "instance",
        )
        declared = getattr(action, "writes", False) or getattr(action, "reads", None)
        assert declared or not names_a_file, f"{' '.join(words)} {flag_name(action)}"


def test_two_outputs_on_one_file_are_refused(run_cli):
    """``solve --plot x --certificate x``: one file cannot be both outputs."""
    got = run_cli("solve", "dataset1", "--plot", "x.json", "--certificate", "x.json")
    assert got.code == 2
    assert "--certificate is the file --plot writes too" in got.err
    assert got.written() == []


def test_a_runs_folder_stands_for_its_run_files(run_cli, tmp_path):
    """``library score --runs d -o d/r.json``: a run file of the folder is an input; a file of
    the folder that is not read is no input."""
    (tmp_path / "d").mkdir()
    (tmp_path / "d" / "r.json").write_text("{}\n")
    got = run_cli("library", "score", "--methods", "--runs", "d", "-o", "d/r.json")
    assert got.code == 2 and "is the run file d/r.json" in got.err, got.err
    assert (tmp_path / "d" / "r.json").read_text() == "{}\n"
