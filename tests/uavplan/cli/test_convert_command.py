"""Tests of ``uavplan convert``: files in the project's format that read back to the instance
they were written from."""

import dataclasses
import json
import subprocess
import sys
from pathlib import Path

import pytest
from processes import HANG_GUARD

from uavplan.model import load
from uavplan.model.own_format import own_text

from helpers import FIXTURES, same_points


def test_convert_turns_a_contest_workbook_into_the_own_format(run_cli):
    """A contest XLSX converted with --params reads back to the same instance, and solves."""
    src = FIXTURES / "dataset2.xlsx"
    ran = run_cli("convert", src, "--params", "dataset2", "-o", "d2.csv")
    assert ran.code == 0, ran.err
    assert ran.out.strip().endswith("written to d2.csv") and ran.written() == ["d2.csv"]
    got, want = load(ran.folder / "d2.csv"), load(src, params="dataset2")
    assert same_points(got, want) and got.params == want.params
    again = run_cli("solve", "d2.csv", "--json")
    assert again.json()["front"][0]["corrections"] == 12


def test_convert_keeps_a_bundled_instance_whole(run_cli, dataset1):
    """A bundled instance converted and read back has the same points, parameters, name."""
    assert run_cli("convert", "dataset1", "-o", "d1.csv").code == 0
    got = load(Path.cwd() / "d1.csv")
    assert same_points(got, dataset1)
    assert (got.params, got.name) == (dataset1.params, dataset1.name)


def test_convert_writes_the_parameter_flags_into_the_file(run_cli, dataset1):
    """A parameter flag overrides the source's value, and the file carries the new one."""
    assert run_cli("convert", "dataset1", "--delta", "0.0005", "-o", "d1.csv").code == 0
    got = load(Path.cwd() / "d1.csv")
    assert got.params == dataclasses.replace(dataset1.params, delta=0.0005)


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["convert", "dataset1", "-o", "d1.txt"], "d1.txt: the file name must end in .csv"),
        (["convert", "dataset1", "-o", "no/d1.csv"], "folder 'no' does not exist"),
    ],
)
def test_a_bad_output_or_value_is_one_line_and_writes_nothing(run_cli, args, message):
    """A bad output name or generator value: one line naming it, exit 2, no file."""
    ran = run_cli(*args)
    assert ran.code == 2 and ran.out == "" and ran.err.count("\n") == 1
    assert message in ran.err and ran.written() == []


def test_convert_to_standard_output_writes_the_instance_alone(run_cli, dataset2):
    """-o - prints the own CSV on standard output, nothing else, and writes no file."""
    ran = run_cli("convert", "dataset2", "-o", "-")
    assert (ran.code, ran.err) == (0, "")
    assert ran.out == own_text(dataset2) and ran.written() == []


def test_quiet_says_nothing_and_still_writes(run_cli, dataset2):
    """--quiet drops the 'written to' line; the file is written as without it."""
    ran = run_cli("convert", "dataset2", "-o", "d2.csv", "--quiet")
    assert (ran.code, ran.out, ran.err) == (0, "", "")
    assert (ran.folder / "d2.csv").read_text(encoding="utf-8") == own_text(dataset2)


def test_a_pipe_of_two_commands_solves_what_the_first_wrote(tmp_path, processes):
    """uavplan convert dataset2 -o - | uavplan solve - --json: the instance crosses the pipe."""
    first = processes.start(
        [sys.executable, "-m", "uavplan", "convert", "dataset2", "-o", "-"],
        stdout=subprocess.PIPE,
        cwd=tmp_path,
    )
    second = processes.run(
        [sys.executable, "-m", "uavplan", "solve", "-", "--json", "--quiet"],
        stdin=first.stdout,
        capture_output=True,
        text=True,
        cwd=tmp_path,
    )
    assert first.wait(timeout=HANG_GUARD) == 0 and second.returncode == 0, second.stderr
    answer = json.loads(second.stdout)
    assert (answer["instance"], answer["front"][0]["corrections"]) == ("dataset2", 12)
    assert list(tmp_path.iterdir()) == []
