"""Tests of ``uavplan library list|get|score`` and of library entries in ``uavplan bench``:
their output, files and exit codes."""

import json

import pandas as pd
import pytest

from uavplan import library
from uavplan.model import load
from uavplan.solvers.certificates.certificate import instance_digest

SMALL = "p1-0050km-d061-v50-u25-z003-s1"
D100 = "p1-0100km-d061-v50-u25-z000-s1"


def run_file(path, paths, **fields):
    doc = {
        "format": "uavplan.library-run",
        "version": 1,
        "method": "mine",
        "instance": D100,
        "runtime_s": 1.0,
        "paths": paths,
        **fields,
    }
    path.write_text(json.dumps(doc), encoding="utf-8")


def test_list_names_every_instance_with_its_fronts(run_cli):
    """One line per instance under a header: size, points, zones, front sizes, provers."""
    ran = run_cli("library", "list")
    assert ran.code == 0 and ran.err == ""
    lines = ran.out.splitlines()
    assert lines[0].split()[:5] == ["name", "size", "points", "params", "zones"]
    assert [line.split()[0] for line in lines[1:]] == library.names()
    row = next(line for line in lines if line.startswith(D100)).split()
    assert row[1:5] == ["100", "km", "613", "dataset1"]
    assert "label+milp" in row[-5:]


def test_list_json_is_strict_json_with_every_field(run_cli):
    """--json: one object, one record per instance."""
    ran = run_cli("library", "list", "--json")
    records = ran.json()["instances"]
    assert [r["name"] for r in records] == library.names()
    first = records[0]
    assert first["p1_front"] == len(library.front(first["name"], 1).points)
    assert first["p3_proved_by"] == "label+outcome-label"


def test_get_writes_the_instance_in_the_own_format(run_cli, tmp_path):
    """get NAME -o FILE.csv: the file loads to the library instance, to the bit."""
    ran = run_cli("library", "get", SMALL, "-o", "x.csv")
    assert ran.code == 0, ran.err
    back = load(tmp_path / "x.csv")
    assert instance_digest(back) == library.front(SMALL, 1).sha256
    assert len(back.zones) == 3


def test_get_an_unknown_name_is_one_line_exit_2_nothing_written(run_cli):
    """An unknown name: exit 2, one line naming it, no file."""
    ran = run_cli("library", "get", "p9-nope", "-o", "x.csv")
    assert ran.code == 2 and ran.out == ""
    assert ran.err.count("\n") == 1 and "'p9-nope'" in ran.err
    assert ran.written() == []


def test_score_runs_the_heuristics_and_writes_the_rows(run_cli, tmp_path):
    """score: the summary on stdout, one row per path in -o, exit 0."""
    ran = run_cli(
        "library", "score", "--instances", SMALL, "--methods", "astar", "astar-basic",
        "-o", "rows.csv", "--quiet",
    )  # fmt: skip
    assert ran.code == 0, ran.err
    assert "astar-basic" in ran.out and "rows written" not in ran.out  # --quiet
    rows = pd.read_csv(tmp_path / "rows.csv")
    assert set(rows["method"]) == {"astar", "astar-basic"} and (rows["gap"] >= 0).all()


def test_score_a_run_file_json(run_cli, tmp_path):
    """A user's run file scored alone (--methods with no heuristic), --json."""
    best = [list(p.path) for p in library.front(D100, 1).points]
    run_file(tmp_path / "mine.json", best)
    ran = run_cli("library", "score", "--methods", "--runs", "mine.json", "--json", "--quiet")
    assert ran.code == 0, ran.err
    summary = ran.json()["summary"]
    assert [(s["method"], s["at_optimum"], s["gap_%"]) for s in summary] == [("mine", 1, 0.0)]


def test_score_an_infeasible_run_file_path_exits_1_with_the_table(run_cli, tmp_path):
    """A path the checker rejects: the table is written, exit 1."""
    run_file(tmp_path / "bad.json", [[0, 612]])
    ran = run_cli("library", "score", "--methods", "--runs", "bad.json", "-o", "r.csv", "--quiet")
    assert ran.code == 1
    rows = pd.read_csv(tmp_path / "r.csv")
    assert list(rows["status"]) == ["infeasible"]


def test_score_a_bad_run_file_is_one_line_exit_2(run_cli, tmp_path):
    """A run file with a bad field: one line naming the file and field, exit 2, no table."""
    run_file(tmp_path / "bad.json", [[0, "x", 612]])
    ran = run_cli("library", "score", "--methods", "--runs", "bad.json", "-o", "r.csv")
    assert ran.code == 2 and ran.out == ""
    assert ran.err.count("\n") == 1 and "bad.json: paths[0][1]" in ran.err
    assert ran.written() == ["bad.json"]


def test_score_an_unknown_instance_is_exit_2(run_cli):
    """--instances with a name not in the library: exit 2, one line."""
    ran = run_cli("library", "score", "--instances", "nope")
    assert ran.code == 2 and ran.err.count("\n") == 1 and "'nope'" in ran.err


@pytest.mark.parametrize("flag", ["--generations", "--population"])
def test_score_refuses_ga_settings_without_a_ga(run_cli, flag):
    """A GA setting with only the A* variants chosen would be ignored: exit 2, one line, and
    nothing run or written."""
    ran = run_cli("library", "score", "--methods", "astar", flag, "5", "-o", "s.csv")
    assert (ran.code, ran.out) == (2, "")
    assert ran.err == f"uavplan: error: {flag[2:]}: applies only to the GAs, and none is run\n"
    assert ran.written() == []


def test_bench_measures_library_instances_against_the_stored_front(run_cli, tmp_path):
    """A grid's library entry: the gaps are to the stored front's lengths."""
    grid = f"methods = ['astar-basic']\n[[instances]]\nlibrary = '{D100}'\n"
    (tmp_path / "grid.toml").write_text(grid, encoding="utf-8")
    ran = run_cli("bench", "grid.toml", "-o", "out.csv", "--quiet", "--workers", "1")
    assert ran.code == 0, ran.err
    table = pd.read_csv(tmp_path / "out.csv")
    stored = {p.corrections: p.length for p in library.front(D100, 1).points}
    row = table.iloc[0]
    assert row["instance"] == D100 and row["exact_length"] == stored[int(row["corrections"])]


def test_bench_an_unknown_library_name_is_exit_2(run_cli, tmp_path):
    """library = 'nope': one line naming the grid and the key, exit 2."""
    (tmp_path / "grid.toml").write_text(
        "methods = ['astar']\n[[instances]]\nlibrary = 'nope'\n", encoding="utf-8"
    )
    ran = run_cli("bench", "grid.toml", "-o", "out.csv", "--quiet")
    assert ran.code == 2 and "instances[1].library" in ran.err and ran.err.count("\n") == 1


def test_score_shows_a_bar_over_its_runs_on_a_terminal(run_cli, terminal):
    """On a terminal score's bar counts each run (instance, method, seed) to the last."""
    ran = run_cli(
        "library", "score", "--instances", SMALL, "--methods", "astar", "ga", "--seeds", "2",
        "--generations", "3",
    )  # fmt: skip
    assert ran.code == 0, ran.err
    assert "library score: 100%" in ran.err and "3/3 [" in ran.err
    assert f"{SMALL}: ga seed 1" in ran.err


def test_score_draws_nothing_under_quiet_even_on_a_terminal(run_cli, terminal):
    """--quiet silences the bar and the lines even on a terminal."""
    ran = run_cli("library", "score", "--instances", SMALL, "--methods", "astar", "--quiet")
    assert ran.code == 0 and ran.err == ""
