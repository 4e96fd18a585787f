"""Tests of ``uavplan solve``: JSON shape, human report, figures, the options reaching each
method, heuristics measured against the exact front, and the GA's progress bar."""

import importlib
import re
from functools import partial

import pytest
from tqdm import tqdm

from uavplan.cli.parser import build_parser
from uavplan.model import Turning

from helpers import FIXTURES
from known import KNOWN_FRONTS

# The module, not the function of the same name that uavplan.cli re-exports over it.
solve_command = importlib.import_module("uavplan.cli.solve_command")

D2_LENGTH = KNOWN_FRONTS["dataset2"][0][1]
D2_TURNING_LENGTH = 109467.71202755353
"""Data set 2's Problem 2 optimum (12 corrections), as label enumeration and the MILP agree."""


def test_json_has_the_promised_keys_and_the_front(run_cli):
    """--json prints one object with the promised keys, the front sorted by corrections."""
    ran = run_cli("solve", "dataset1", "--json")
    assert ran.code == 0, ran.err
    data = ran.json()
    assert {
        "instance",
        "problem",
        "method",
        "objective",
        "status",
        "front",
        "runtime_s",
        "stats",
    } <= set(data)
    assert (data["instance"], data["problem"], data["method"]) == ("dataset1", 1, "label")
    assert (data["objective"], data["status"]) == ("pareto", "optimal")
    got = [(p["corrections"], p["length"], p["path"]) for p in data["front"]]
    assert got == [
        (k, pytest.approx(length, rel=1e-12), path) for k, length, path in KNOWN_FRONTS["dataset1"]
    ]
    for p in data["front"]:
        assert p["status"] == "optimal" and p["proved_by"] == ["label"]
    assert ran.written() == []


@pytest.mark.parametrize(("objective", "k"), [("min-corrections", 8), ("min-length", 9)])
def test_a_lexicographic_objective_gives_one_point(run_cli, objective, k):
    """min-corrections and min-length print a front of exactly their one point."""
    ran = run_cli("solve", "--objective", objective, "--json")
    assert [p["corrections"] for p in ran.json()["front"]] == [k]


@pytest.mark.parametrize(("preference", "k"), [("0.99", 9), ("0.01", 8)])
def test_the_weighted_objective_takes_the_preference(run_cli, preference, k):
    """--objective weighted with α near 1 weighs the length, near 0 the corrections."""
    ran = run_cli("solve", "--objective", "weighted", "--preference", preference, "--json")
    assert ran.code == 0, ran.err
    assert [p["corrections"] for p in ran.json()["front"]] == [k]


def test_the_human_report_shows_the_front_and_the_proof(run_cli):
    """Without --json: the table, the proof and the hint to cross-check, nothing on stderr."""
    ran = run_cli("solve", "dataset2", "--quiet")
    assert ran.code == 0 and ran.err == ""
    assert "109342.2806" in ran.out and "proved optimal by label" in ran.out
    assert "--method certify cross-checks" in ran.out


def test_certify_reports_both_methods_and_their_stats(run_cli):
    """certify's human report says both agree; its JSON keeps each method's stats by name."""
    ran = run_cli("solve", "dataset2", "--method", "certify", "--quiet")
    assert "certified: label and milp agree on every point" in ran.out
    data = run_cli("solve", "dataset2", "--method", "certify", "--json", "--quiet").json()
    assert data["front"][0]["proved_by"] == ["label", "milp"]
    assert data["stats"]["milp"]["backend"] == "highs"
    assert {"label", "milp"} <= set(data["stats"]) and "backend" not in data["stats"]


@pytest.mark.parametrize("suffix", ["png", "svg", "pdf"])
def test_plot_writes_the_figure_by_its_suffix(run_cli, suffix):
    """--plot f.png writes a PNG, f.svg an SVG, f.pdf a PDF, and nothing else is written."""
    ran = run_cli("solve", "dataset2", "--plot", f"f.{suffix}", "--quiet")
    assert ran.code == 0, ran.err
    assert f"figure written to f.{suffix}" in ran.out
    data = (ran.folder / f"f.{suffix}").read_bytes()
    if suffix == "png":
        assert data[:8] == b"\x89PNG\r\n\x1a\n"
    elif suffix == "pdf":
        assert data.startswith(b"%PDF-") and data.rstrip().endswith(b"%%EOF")
    else:
        assert data.lstrip().startswith(b"<?xml") and b"<svg" in data[:1000]
    assert ran.written() == [f"f.{suffix}"]


def test_a_contest_file_solves_with_a_named_set_or_six_values(run_cli):
    """A contest file solves with --params, or with all six values given by flag."""
    src = FIXTURES / "dataset2_contest.csv"
    named = run_cli("solve", src, "--params", "dataset2", "--json").json()["front"]
    six = [
        "--alpha1",
        "20",
        "--alpha2",
        "10",
        "--beta1",
        "15",
        "--beta2",
        "20",
        "--theta",
        "20",
        "--delta",
        "0.001",
    ]
    flags = run_cli("solve", src, *six, "--json").json()["front"]
    assert named == flags and named[0]["corrections"] == 12


def test_no_path_exits_1_with_the_reason(run_cli):
    """Thresholds under which no path exists are reported as infeasible, with the reason."""
    ran = run_cli("solve", "dataset1", "--alpha2", "9", "--beta1", "9", "--json")
    assert ran.code == 1
    data = ran.json()
    assert data["status"] == "infeasible" and data["front"] == [] and data["reason"]


def test_a_time_limited_milp_prints_strict_json(run_cli):
    """A MILP stopped by its time limit prints standard JSON (null for a missing value).
    (arc-flow: arc-pair may prove the whole front within the limit.)"""
    ran = run_cli(
        "solve", "--method", "milp", "--formulation", "arc-flow", "--time-limit", "1", "--json",
        "--quiet",
    )  # fmt: skip
    data = ran.json()
    assert data["status"] == "time_limit" and "time limit" in data["reason"]
    assert ran.code == (0 if data["front"] else 1)


@pytest.mark.parametrize("backend", ["highs", "ortools-scip", "ortools-cpsat", "cvxpy"])
def test_milp_flags_reach_the_backend(run_cli, backend):
    """--backend and --formulation select the MILP that proves data set 2's front."""
    ran = run_cli(
        "solve",
        "dataset2",
        "--method",
        "milp",
        "--backend",
        backend,
        "--formulation",
        "big-m",
        "--json",
        "--quiet",
    )
    assert ran.code == 0, ran.err
    data = ran.json()
    assert (data["stats"]["backend"], data["stats"]["formulation"]) == (backend, "big-m")
    assert [p["corrections"] for p in data["front"]] == [12]
    assert data["front"][0]["length"] == pytest.approx(D2_LENGTH, rel=1e-9)


@pytest.mark.slow
def test_the_problem_2_milp_runs_on_cvxpy(run_cli):
    """cvxpy takes no-good rows, so Problem 2's MILP enumeration runs on it to the optimum."""
    ran = run_cli(
        "solve",
        "dataset2",
        "--problem",
        "2",
        "--method",
        "milp",
        "--backend",
        "cvxpy",
        "--json",
        "--quiet",
    )
    assert ran.code == 0, ran.err
    (point,) = ran.json()["front"]
    assert point["length"] == pytest.approx(D2_TURNING_LENGTH, rel=1e-9)


@pytest.mark.parametrize("start", ["astar", "ga"])
def test_a_heuristic_start_feeds_certify(run_cli, start):
    """--start astar|ga gives certify its first incumbents; the front is still proved."""
    ran = run_cli("solve", "dataset2", "--method", "certify", "--start", start, "--json")
    assert ran.code == 0, ran.err
    front = ran.json()["front"]
    assert [(p["corrections"], p["status"]) for p in front] == [(12, "optimal")]
    assert f"{start} heuristic for the first incumbents" in ran.err


def test_a_ga_reports_one_checked_point_and_its_gaps(run_cli):
    """--method ga prints one checked point, its counters and gaps; same seed, same path."""
    ran = run_cli("solve", "dataset2", "--method", "ga", "--seed", "4", "--json", "--quiet")
    assert ran.code == 0, ran.err
    data = ran.json()
    assert (data["method"], data["status"], data["objective"]) == ("ga", "feasible", "weighted")
    (point,) = data["front"]
    assert point["status"] == "feasible" and point["proved_by"] == [] and point["bound"] is None
    stats = data["stats"]
    assert stats["seed"] == 4 and stats["iterations"] == 200
    assert stats["history"]["generation"] == list(range(1, 201))
    assert len(stats["history"]["best_fitness"]) == len(stats["history"]["mean_fitness"]) == 200
    assert stats["exact"]["exact_length"] == pytest.approx(D2_LENGTH, rel=1e-12)
    assert stats["exact"]["gap"] == pytest.approx(point["length"] / D2_LENGTH - 1)
    again = run_cli("solve", "dataset2", "--method", "ga", "--seed", "4", "--json", "--quiet")
    assert again.json()["front"][0]["path"] == point["path"]


def test_a_heuristic_report_says_it_proves_nothing(run_cli):
    """The human report of a heuristic gives its gap to the exact front and no proof."""
    ran = run_cli("solve", "dataset2", "--method", "astar-basic", "--quiet")
    assert ran.code == 0, ran.err
    assert "found by the astar-basic heuristic, which proves nothing" in ran.out
    assert "above the shortest with at most" in ran.out and "proved optimal" not in ran.out


def test_astar_weights_reach_the_search(run_cli):
    """--weights sets the improved A*'s (q1, q2, q3), which the JSON reports back."""
    ran = run_cli("solve", "dataset1", "--method", "astar", "--weights", "2,1,1", "--json")
    assert ran.code == 0, ran.err
    data = ran.json()
    assert data["stats"]["weights"] == [2.0, 1.0, 1.0] and data["stats"]["expansions"] > 0
    assert data["front"][0]["corrections"] >= 8


def test_a_problem_2_heuristic_is_measured_against_the_problem_2_front(run_cli):
    """A Problem 2 heuristic's gap is to the flown optimum, not to Problem 1's."""
    ran = run_cli("solve", "dataset2", "--problem", "2", "--method", "astar", "--json")
    assert ran.code == 0, ran.err
    data = ran.json()
    assert data["turning"]["radius"] == 200.0
    assert data["stats"]["exact"]["exact_length"] == pytest.approx(D2_TURNING_LENGTH, rel=1e-9)


@pytest.mark.parametrize("method", ["ga", "ga-traditional"])
def test_a_ga_shows_its_progress_bar_on_stderr(run_cli, terminal, method):
    """Without --quiet a GA draws a bar of its generations on stderr (a terminal), never on
    stdout."""
    ran = run_cli("solve", "dataset2", "--method", method, "--generations", "5", "--json")
    assert ran.code == 0
    assert f"{method}:" in ran.err and "/5 [" in ran.err and "gen" in ran.err
    assert ran.json()["stats"]["iterations"] == 5


def test_every_generation_ticks_the_bar(run_cli, terminal, monkeypatch):
    """The bar counts each generation the GA reports, to the last one."""
    # tqdm redraws at most every 0.1 s, faster than five generations run: redraw each tick.
    monkeypatch.setattr(solve_command, "tqdm", partial(tqdm, mininterval=0, miniters=1))
    ran = run_cli("solve", "dataset2", "--method", "ga", "--generations", "5", "--json")
    assert "5/5 [" in ran.err and "best=" in ran.err


@pytest.mark.parametrize("method", ["ga", "milp", "certify"])
def test_quiet_writes_nothing_on_stderr(run_cli, method):
    """--quiet silences the GA's bar and the progress lines exact methods write without it."""
    generations = ["--generations", "5"] if method == "ga" else []
    ran = run_cli("solve", "dataset2", "--method", method, *generations, "--quiet")
    assert ran.code == 0 and ran.err == ""


def test_no_bar_when_stderr_is_not_a_terminal(run_cli):
    """Off a terminal (a log file, a pipe) the GA draws no bar: no carriage returns."""
    ran = run_cli("solve", "dataset2", "--method", "ga", "--generations", "5", "--json")
    assert ran.code == 0 and "\r" not in ran.err and "gen" not in ran.err


def test_the_milp_says_it_has_started_before_the_solver_runs(run_cli):
    """The MILP's first solve line, printed before HiGHS starts, names the solve and the
    model's size; HiGHS's own lines and the outcome follow. (On data set 2 the greedy path
    meets arc-pair's bound on the corrections, which a line says first, so the first solve
    is the shortest path with that many.)"""
    ran = run_cli("solve", "dataset2", "--method", "milp", "--json")
    lines = ran.err.splitlines()
    assert lines[0] == "  the incumbent's 12 corrections meet the model's lower bound: the fewest"
    assert re.fullmatch(
        r"  highs \(arc-pair\) min length <= 12 corrections: started, \d+ columns, \d+ rows"
        r"(, \d+ arcs fixed to 0)?",
        lines[1],
    )
    assert sum(": started, " in line for line in lines) == len(ran.json()["stats"]["solves"])


def test_an_exact_method_draws_no_generation_bar(run_cli):
    """Progress of an exact method is lines on stderr, without a bar of generations."""
    ran = run_cli("solve", "dataset2", "--method", "milp", "--json")
    assert ran.code == 0 and ran.err and "gen" not in ran.err


def test_flag_options_are_what_the_flags_give(dataset2):
    """Flags not given are None; --weights is parsed; turning only when Problem 2 asks."""
    args = build_parser().parse_args(["solve", "--method", "astar", "--weights", "2,1,1"])
    options = solve_command.flag_options(args, dataset2)
    assert options["weights"] == (2.0, 1.0, 1.0)
    assert options["seed"] is None and options["turning"] is None
    args = build_parser().parse_args(["solve", "--problem", "2", "--radius", "150"])
    assert solve_command.flag_options(args, dataset2)["turning"] == Turning(150.0)
