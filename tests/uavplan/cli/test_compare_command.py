"""Tests of ``uavplan compare``: the table, the runs file, JSON, Problem 2 and refusals."""

import re

import pandas as pd
import pytest

from uavplan.compare import compare, default_entries
from uavplan.model.option_error import OptionError

from known import KNOWN_FRONTS

D2_LENGTH = KNOWN_FRONTS["dataset2"][0][1]
FEW = ("--seeds", "2", "--generations", "20")
"""Enough to run every entry, GAs twice."""


def test_the_table_lists_the_exact_front_and_every_method(run_cli):
    """compare prints the exact front first, then every entry, and --csv one row per run."""
    ran = run_cli("compare", "dataset2", *FEW, "--csv", "runs.csv", "--quiet")
    assert ran.code == 0, ran.err
    assert ran.err == "" and "runs written to runs.csv" in ran.out
    lines = ran.out.splitlines()
    assert lines[0].startswith("dataset2: Problem 1, heuristics against the exact front")
    assert lines[2].split()[:2] == ["exact", "(label)"]
    for entry in default_entries():
        assert entry.label in ran.out
    runs = pd.read_csv(ran.folder / "runs.csv")
    randomised = sum(e.method.startswith("ga") for e in default_entries())
    assert len(runs) == 2 * randomised + (len(default_entries()) - randomised)
    assert (runs["gap"].dropna() >= 0).all()
    assert (runs["exact_length"] - D2_LENGTH).abs().max() < 1e-6
    assert ran.written() == ["runs.csv"]


def test_progress_is_one_line_per_run_on_stderr(run_cli):
    """Without --quiet each run says what it found on stderr; stdout keeps the table only."""
    ran = run_cli("compare", "dataset2", "--seeds", "1", "--generations", "3")
    assert ran.code == 0
    lines = ran.err.splitlines()
    assert len(lines) == len(default_entries())
    assert re.fullmatch(r"ga seed 0: \d+ corrections, [\d.]+ m in [\d.]+ s", lines[0])
    assert "seed 0:" not in ran.out


def test_json_holds_the_exact_front_the_summary_and_the_runs(run_cli):
    """--json prints one object: the exact result, the summary rows and every run's row."""
    ran = run_cli("compare", "dataset2", "--seeds", "1", "--generations", "5", "--json", "--quiet")
    data = ran.json()
    assert (data["instance"], data["problem"]) == ("dataset2", 1)
    assert data["exact"]["method"] == "label" and data["exact"]["status"] == "optimal"
    assert [r["method"] for r in data["summary"]] == ["exact (label)"] + [
        e.label for e in default_entries()
    ]
    assert len(data["runs"]) == len(default_entries())
    assert all(r["iterations"] == 5 for r in data["runs"] if r["method"].startswith("ga"))


def test_problem_2_measures_flown_lengths_against_the_problem_2_front(run_cli):
    """--problem 2 says how the legs are flown and measures against the flown optimum."""
    ran = run_cli(
        "compare",
        "dataset2",
        "--problem",
        "2",
        "--seeds",
        "1",
        "--generations",
        "5",
        "--json",
        "--quiet",
    )
    data = ran.json()
    assert data["problem"] == 2 and data["exact"]["problem"] == 2
    assert data["exact"]["front"][0]["length"] > D2_LENGTH
    human = run_cli(
        "compare", "dataset2", "--problem", "2", "--seeds", "1", "--generations", "5", "--quiet"
    ).out
    assert "geometric turning model, R = 200 m" in human and "flown lengths" in human


@pytest.mark.parametrize(
    ("flags", "keyword", "flag"),
    [
        (["--seeds", "0"], dict(seeds=0), "--seeds"),
        (["--generations", "0"], dict(generations=0), "--generations"),
        (["--population", "2"], dict(population=2), "--population"),
        (["--preference", "1"], dict(preference=1.0), "--preference"),
    ],
)
def test_what_compare_refuses_is_one_usage_line(run_cli, dataset2, flags, keyword, flag):
    """compare()'s OptionError comes out word for word after the flag, exit 2, no file."""
    with pytest.raises(OptionError) as refused:
        compare(dataset2, **keyword)
    ran = run_cli("compare", "dataset2", *flags, "--csv", "runs.csv")
    assert ran.code == 2 and ran.out == ""
    assert ran.err == f"uavplan: error: {flag}: {refused.value.reason}\n"
    assert ran.written() == []


@pytest.mark.parametrize(
    ("csv", "message"),
    [
        ("nowhere/runs.csv", "folder 'nowhere' does not exist"),
        ("runs.txt", "runs.txt: the file name must end in .csv"),
    ],
)
def test_a_bad_runs_file_is_refused_before_running(run_cli, csv, message):
    """--csv in a missing folder or without .csv is refused at once, and nothing is written."""
    ran = run_cli("compare", "dataset2", "--csv", csv)
    assert ran.code == 2 and message in ran.err and ran.written() == []


def test_json_types_are_solve_jsons(run_cli):
    """--json types each run as solve --json types a front point: seed an int or null, path a
    list of point numbers (the one solve finds for the same path), counts ints; a run without
    a path has nulls, never NaN or an empty string."""
    ran = run_cli("compare", "dataset2", "--seeds", "2", "--generations", "5", "--json", "--quiet")
    runs = ran.json()["runs"]
    for r in runs:
        assert r["seed"] is None or type(r["seed"]) is int
        assert type(r["found"]) is bool and type(r["at_optimum"]) is bool
        assert type(r["iterations"]) is int and type(r["runtime_s"]) is float
        if r["found"]:
            assert type(r["corrections"]) is int and type(r["extra_corrections"]) is int
            assert all(type(p) is int for p in r["path"]) and r["path"][0] == 0
            assert len(r["path"]) == r["corrections"] + 2 and type(r["length"]) is float
        else:
            assert r["path"] is None and r["corrections"] is None and r["length"] is None
    assert [r["seed"] for r in runs if r["method"] == "ga"] == [0, 1]
    assert all(r["seed"] is None for r in runs if r["method"].startswith("astar"))
    exact = run_cli("solve", "dataset2", "--json", "--quiet").json()["front"][0]
    best = min((r for r in runs if r["found"]), key=lambda r: r["length"])
    assert type(best["path"]) is type(exact["path"]) and best["length"] >= exact["length"]


def test_a_bar_counts_the_runs_on_a_terminal(run_cli, terminal):
    """On a terminal a bar counts the runs to the last one, the per-run lines above it."""
    ran = run_cli("compare", "dataset2", "--seeds", "1", "--generations", "3")
    total = len(default_entries())
    assert ran.code == 0 and "compare: 100%" in ran.err and f"{total}/{total} [" in ran.err
    assert "ga seed 0: " in ran.err and "run/s" not in ran.out


@pytest.mark.parametrize(
    ("flags", "bar"), [((), False), (("--progress",), True), (("--progress", "--quiet"), False)]
)
def test_the_runs_bar_off_a_terminal_only_when_asked(run_cli, flags, bar):
    """Off a terminal no bar (no carriage return) unless --progress; --quiet silences all."""
    ran = run_cli("compare", "dataset2", "--seeds", "1", "--generations", "3", *flags)
    assert ran.code == 0 and ("compare: 100%" in ran.err) is bar and ("\r" in ran.err) is bar
    assert (ran.err == "") is ("--quiet" in flags)
