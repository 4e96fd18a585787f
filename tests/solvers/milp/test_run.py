"""Tests of one MILP run: the checker decides every solution, and a solution it rejects within
the model's margin is cut off while the solve goes on."""

import math

import pytest

from uavplan.solvers import Status, solve
from uavplan.solvers.gate import CheckerRejected
from uavplan.solvers.milp.run import LENGTH, MilpRun, within_margin

import oracle
from boundary import boundary_instance
from helpers import random_instance


def _run(inst, backend="highs", formulation="arc-flow", warm="off", start="none"):
    return MilpRun(inst, backend, formulation, start, warm, math.inf, lambda _m: None)


def test_within_margin_tells_a_rounding_from_a_bug():
    """A path within the margin of a limit passes; a path far beyond, or not from A to B, does
    not."""
    b = boundary_instance(11)
    inst, rows = b.instance, list(b.path)
    rule = inst.rule
    assert within_margin(inst, rows, 2 * rule.milp_margin)
    assert not within_margin(inst, rows[::-1], 2 * rule.milp_margin)
    tight = inst.with_params(
        type(inst.params)(**{**inst.params.as_dict(), "delta": inst.params.delta * 1.5})
    )
    assert not within_margin(tight, rows, 2 * rule.milp_margin)


def _cut_case():
    """A boundary instance on which the MILP's first answer sits just past a limit."""
    for seed in range(200):
        b = boundary_instance(seed)
        if b.side != -1:
            continue
        run = _run(b.instance)
        run.minimise("length", LENGTH)
        if run.cuts:
            return b, run
    raise AssertionError("no boundary instance made the MILP cut a path off")


def test_a_path_the_checker_rejects_at_a_limit_is_cut_off():
    """On an instance whose best relaxed path breaks a limit by one ulp, the run cuts it off
    and ends with the checker's exact answer (the oracle's)."""
    b, run = _cut_case()
    best = min((r.length for r in oracle.every_path(b.instance)), default=math.inf)
    found = run.best(LENGTH, math.inf, math.inf)
    assert (found.length if found else math.inf) == pytest.approx(best, rel=1e-12)
    assert all(r.feasible for r in run.known)


def test_an_incumbent_the_checker_rejects_is_a_bug():
    """A path handed to the run that the checker rejects (not at a margin) raises."""
    inst = random_instance(2, n=14)
    run = _run(inst)
    with pytest.raises(CheckerRejected, match="the checker rejects"):
        run.add([int(inst.ids[inst.start]), int(inst.ids[inst.end])], "a test")


@pytest.mark.parametrize("warm", ["cutoff", "hint", "off"])
def test_every_warm_mode_gives_the_same_front(warm):
    """cutoff, hint and off all give label-setting's front."""
    inst = random_instance(4)
    label = solve(inst, "label")
    milp = solve(inst, "milp", warm=warm)
    assert milp.status is Status.OPTIMAL
    assert [(p.corrections, p.path) for p in milp.front] == [
        (p.corrections, p.path) for p in label.front
    ]


def test_each_solve_says_when_it_starts_and_how_big_the_model_is():
    """Every solve's first line, before the solver runs, names the objective and the model's
    columns and rows; its last line gives the outcome."""
    inst = random_instance(4)
    said = []
    run = MilpRun(inst, "highs", "arc-flow", "greedy", "cutoff", math.inf, said.append)
    run.minimise("length", LENGTH)
    rows, cols = run.data.shape
    assert said[0].startswith(
        f"  highs (arc-flow) min length: started, {cols} columns, {rows} rows"
    )
    assert said[-1].startswith("  highs (arc-flow) min length: ") and " in " in said[-1]
