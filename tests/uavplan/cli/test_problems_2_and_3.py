"""Tests of the command line on Problems 2 and 3: solve, check and compare with their JSON, the
usage errors of the Problem 3 flags, an infeasible budget, and a certification failure."""

import math
from fractions import Fraction

import pytest

from uavplan.solvers.turning import milp as turning_milp

D1_SHORTEST = "0,503,294,91,607,540,250,340,277,612"
D2_SHORTEST = "0,163,114,8,309,305,123,45,160,92,93,61,292,326"


def test_solve_problem2_json(run_cli):
    """solve --problem 2 --json: the turning settings, the flown optimum, its chord bound."""
    ran = run_cli("solve", "dataset2", "--problem", "2", "--json", "--quiet", "--plot", "p2.png")
    assert ran.code == 0, ran.err
    data = ran.json()
    assert data["problem"] == 2 and data["status"] == "optimal"
    assert data["turning"] == {"radius": 200.0, "heading_at_a": None, "model": "geometric"}
    (point,) = data["front"]
    assert point["corrections"] == 12 and math.isclose(point["length"], 109467.71202755353)
    assert math.isclose(point["lower_bound"], 109342.28060273975)
    assert point["sequences"] >= 1 and point["status"] == "optimal"
    assert ran.written() == ["p2.png"] and (ran.folder / "p2.png").stat().st_size > 10_000


def test_check_problem2_and_heading(run_cli):
    """check --problem 2 reports the manoeuvres; a heading at A set away adds an arc."""
    free = run_cli("check", "dataset2", "--problem", "2", "--path", D2_SHORTEST, "--json").json()
    assert free["feasible"] and free["legs"][0]["manoeuvre"] == "straight"
    assert math.isclose(free["length"], 109467.71202755353)
    given = run_cli(
        "check", "dataset2", "--problem", "2", "--heading-at-a=-1,0,0", "--path", D2_SHORTEST,
        "--json",
    ).json()  # fmt: skip
    assert given["legs"][0]["arc"] > 0 and given["length"] > free["length"]


def test_compare_problem2(run_cli):
    """compare --problem 2 measures the heuristics against the Problem 2 front, no gap below 0."""
    ran = run_cli(
        "compare", "dataset2", "--problem", "2", "--seeds", "1", "--generations", "10",
        "--quiet", "--json",
    )  # fmt: skip
    assert ran.code == 0, ran.err
    data = ran.json()
    assert data["problem"] == 2 and data["exact"]["problem"] == 2
    found = [r for r in data["runs"] if r["found"]]
    assert found and all(r["gap"] >= 0 for r in found)


def test_routes_that_disagree_exit_3(run_cli, monkeypatch):
    """When Problem 2's two routes disagree, certify's CertificationError is exit code 3."""
    real = turning_milp.milp_turning_front

    def shifted(*args, **kwargs):
        raw = real(*args, **kwargs)
        raw.points = raw.points[1:]  # drop the first point: the fronts now differ
        return raw

    monkeypatch.setattr(turning_milp, "milp_turning_front", shifted)
    ran = run_cli("solve", "dataset2", "--problem", "2", "--method", "certify", "--quiet")
    assert ran.code == 3 and ran.out == ""
    assert "internal error" in ran.err and "differs from the milp answer" in ran.err


@pytest.mark.parametrize(("objective", "count"), [("prob1", 2), ("max-probability", 1),
                                                  ("tradeoff", 4)])  # fmt: skip
def test_solve_problem3_json(run_cli, objective, count):
    """solve --problem 3 --json: the correction model, exact probabilities, Problem 1's optima."""
    ran = run_cli("solve", "--problem", "3", "--objective", objective, "--json", "--quiet")
    assert ran.code == 0, ran.err
    data = ran.json()
    assert data["problem"] == 3 and data["objective"] == objective
    assert data["reliability"] == {"success": 0.8, "cap": 5.0}
    assert len(data["front"]) == count
    for entry in data["front"]:
        assert 0.0 < entry["probability"] <= 1.0 and entry["status"] == "optimal"
        assert float(Fraction(entry["probability_fraction"])) == entry["probability"]
    assert [e["probability"] for e in data["stats"]["problem1_optima"]] == [0.64, 0.512]


def test_check_problem3_with_simulation(run_cli):
    """check --problem 3: 0.64 exactly, inside the simulation's interval; 1/4 at p = 0.5."""
    ran = run_cli("check", "--problem", "3", "--path", D1_SHORTEST, "--simulate", "20000",
                  "--json")  # fmt: skip
    assert ran.code == 0, ran.err
    data = ran.json()
    assert data["probability"] == 0.64 and data["simulation"]["contains_exact"]
    assert data["simulation"]["flights"] == 20000
    text = run_cli("check", "--problem", "3", "--path", D1_SHORTEST, "--success", "0.5")
    assert "probability of reaching B 0.25 (= 1/4)" in text.out


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["solve", "--problem", "3", "--success", "1.5"], "--success: must be a probability"),
        (["solve", "--problem", "3", "--cap", "-1"], "--cap: must be an error >= 0"),
        (["solve", "--budget", "9"], "--budget: only used by Problem 3"),
        (["solve", "--problem", "2", "--budget", "9"], "--budget: only used by Problem 3"),
        (["solve", "--success", "0.5"], "--success: only used by Problem 3"),
        (
            ["solve", "--problem", "3", "--objective", "tradeoff", "--method", "milp"],
            "--method: milp does not solve the tradeoff objective "
            "(use outcome-label, bnb, enumerate, certify)",
        ),
        (
            ["solve", "--problem", "3", "--objective", "pareto"],
            "--objective: pareto is an objective of Problems 1 and 2 only (Problem 3 takes",
        ),
        (
            ["solve", "--problem", "3", "--method", "ga"],
            "--method: ga solves Problem 1 and Problem 2 only (Problem 3 takes",
        ),
        (
            ["solve", "--problem", "3", "--backend", "highs"],
            "--backend: not used by method label (used by milp)",
        ),
        (
            ["solve", "--problem", "2", "--method", "label", "--backend", "highs"],
            "--backend: not used by method label (used by milp)",
        ),
        (["solve", "--problem", "3", "--seed", "2"], "--seed: not used by Problem 3's methods"),
        (["solve", "--seed", "2"], "--seed: only used by method ga or ga-traditional"),
        (
            ["solve", "--objective", "tradeoff"],
            "--objective: tradeoff is an objective of Problem 3 only",
        ),
        (["check", "--path", "0,612", "--simulate", "10"], "--simulate: only used by Problem 3"),
        (["check", "--problem", "3", "--path", "0,612", "--seed", "1"], "--seed: only used"),
        (["compare", "--problem", "3"], "--problem: invalid choice: 3"),
    ],
)
def test_problem3_usage_errors(run_cli, args, message):
    """A flag that does not apply is one line naming it, exit code 2, and no file written."""
    ran = run_cli(*args)
    assert ran.code == 2 and ran.out == ""
    err = ran.err.strip()
    assert err.startswith("uavplan: error: ") and message in err
    assert len(err.splitlines()) == 1 and ran.written() == []


def test_budget_below_the_fewest_is_infeasible(run_cli):
    """max-probability within 5 corrections on data set 1 is infeasible (exit 1), with why."""
    ran = run_cli("solve", "--problem", "3", "--objective", "max-probability", "--budget", "5",
                  "--quiet")  # fmt: skip
    assert ran.code == 1 and "fewest possible is 8" in ran.out
