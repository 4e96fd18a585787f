"""Tests of export_model: MPS and LP files that HiGHS reads back and solves to the package's
optimum, whose names give back the path, and which hold exactly the model the package solves."""

import highspy
import numpy as np
import pytest
import scipy.sparse as sp

import uavplan
from uavplan.model import Instance
from uavplan.model.files import OutputError
from uavplan.model.formulation import FORMULATIONS, build_milp
from uavplan.model.formulation.names import column_names, row_names
from uavplan.model.option_error import OptionError
from uavplan.solvers.milp import export as model_export
from uavplan.solvers.milp.eq14 import eq14_weights, weighted_choice
from uavplan.solvers.milp.export import export_model
from uavplan.solvers.tolerance import same_length

from helpers import random_instance
from known import KNOWN_FRONTS
from milp_checks import path_from_columns, solve_model_file


@pytest.fixture(scope="module")
def small():
    """A generated 40 km instance (100 points) whose front has two points, 2 and 3
    corrections, and whose probability-1 front has two as well."""
    return uavplan.generate(area_km=40, seed=2)


@pytest.fixture(scope="module")
def small_front(small):
    """The small instance's front, by both exact methods (they must agree)."""
    return uavplan.solve(small, method="certify").front


def at_budget(front, budget):
    """The front point at ``budget``: the shortest path with at most that many corrections."""
    return [p for p in front if budget is None or p.corrections <= budget][-1]


def solved_path(instance, path, problem=1):
    """Solve the file at ``path``; return its objective and the checked path its names give."""
    status, objective, values = solve_model_file(path)
    assert status == "Optimal"
    ids, left_out = path_from_columns(values, int(instance.ids[instance.start]))
    assert left_out == 0 and ids[-1] == int(instance.ids[instance.end])
    report = uavplan.check(instance, ids, problem=problem)
    assert report.feasible, report.first_violation
    return objective, report


@pytest.mark.parametrize("suffix", [".mps", ".lp"])
@pytest.mark.parametrize("formulation", FORMULATIONS)
def test_dataset2_files_solve_to_the_known_optimum(tmp_path, dataset2, formulation, suffix):
    """Data set 2's file, 12 corrections at most, read back and solved by HiGHS: the known
    optimum (label-setting and the MILP agree on it), and its names give back a checked
    path of that length."""
    k, length, _ = KNOWN_FRONTS["dataset2"][0]
    written = export_model(dataset2, tmp_path / f"d2{suffix}", formulation=formulation, budget=k)
    assert (written.rows, written.columns) == build_milp(dataset2, formulation).shape
    objective, report = solved_path(dataset2, tmp_path / f"d2{suffix}")
    assert same_length(objective, length) and same_length(report.length, length)
    assert report.corrections == k


@pytest.mark.parametrize("suffix", [".mps", ".lp"])
@pytest.mark.parametrize("formulation", FORMULATIONS)
@pytest.mark.parametrize("budget", [2, None])
def test_a_generated_instances_file_gives_the_front_point_at_its_budget(
    tmp_path, small, small_front, formulation, suffix, budget
):
    """At the fewest corrections and with no budget (the shortest path) the file's optimum is
    the package's front point there, and its path is that long and within the budget."""
    path = tmp_path / f"g{suffix}"
    export_model(small, path, formulation=formulation, budget=budget)
    objective, report = solved_path(small, path)
    want = at_budget(small_front, budget)
    assert same_length(objective, want.length) and same_length(report.length, want.length)
    assert budget is None or report.corrections <= budget


def test_a_budget_below_the_fewest_corrections_is_infeasible(tmp_path, small, small_front):
    """With a budget one below the fewest corrections the file has no solution."""
    budget = small_front[0].corrections - 1
    export_model(small, tmp_path / "g.mps", budget=budget)
    status, _, _ = solve_model_file(tmp_path / "g.mps")
    assert status == "Infeasible"


@pytest.mark.parametrize("formulation", FORMULATIONS)
def test_min_corrections_gives_the_fewest_corrections(tmp_path, small, small_front, formulation):
    """The min-corrections file's optimum is the front's fewest corrections."""
    path = tmp_path / "g.lp"
    export_model(small, path, formulation=formulation, objective="min-corrections")
    objective, report = solved_path(small, path)
    assert objective == pytest.approx(small_front[0].corrections, abs=1e-6)
    assert report.corrections == small_front[0].corrections


@pytest.mark.parametrize("preference", [0.3, 0.9])
def test_weighted_gives_the_eq14_minimiser(tmp_path, small, small_front, preference):
    """The weighted file's optimum is Eq. 14's minimum over the front, at the package's
    weighted answer."""
    path = tmp_path / "g.mps"
    export_model(small, path, objective="weighted", preference=preference)
    objective, report = solved_path(small, path)
    w_length, w_corrections = eq14_weights(small, preference)
    best = weighted_choice(small, small_front, preference)
    value = w_length * best.length + w_corrections * best.corrections
    assert objective == pytest.approx(value, rel=1e-9)
    answer = uavplan.solve(small, objective="weighted", preference=preference).front[0]
    assert same_length(report.length, answer.length)


@pytest.mark.parametrize("budget", [2, None])
def test_problem_3_gives_the_paths_certain_to_arrive(tmp_path, small, budget):
    """With problem 3 (big-m, the failure cap) the optimum is the probability-1 front's
    point at the budget, and its path arrives with probability 1."""
    path = tmp_path / "g3.mps"
    written = export_model(small, path, problem=3, budget=budget)
    assert written.formulation == "big-m" and written.failure_cap == small.params.failure_cap
    objective, report = solved_path(small, path, problem=3)
    front = uavplan.solve(small, problem=3, objective="prob1").front
    want = at_budget(front, budget)
    assert same_length(objective, want.length) and report.probability == 1


def test_problem_3_without_failures_is_problem_1(tmp_path, small, small_front):
    """With success 1 no correction fails: problem 3's file is Problem 1's model."""
    reliability = uavplan.Reliability(success=1.0)
    written = export_model(small, tmp_path / "g.mps", problem=3, reliability=reliability)
    assert written.failure_cap is None and written.formulation == "arc-flow"
    objective, _ = solved_path(small, tmp_path / "g.mps")
    assert same_length(objective, small_front[-1].length)


def test_the_mps_file_holds_the_solved_model_exactly(tmp_path, dataset2):
    """Read back, the MPS file has the package's columns and rows in order, under their
    names, with the same bounds, integrality, objective and matrix, bit for bit; the budget is
    the ε row's upper bound."""
    export_model(dataset2, tmp_path / "d2.mps", budget=12)
    h = highspy.Highs()
    h.setOptionValue("output_flag", False)
    assert h.readModel(str(tmp_path / "d2.mps")) == highspy.HighsStatus.kOk
    lp = h.getLp()
    data = build_milp(dataset2, "arc-flow")
    assert list(lp.col_names_) == column_names(dataset2, data)
    assert list(lp.row_names_) == row_names(dataset2, data)
    np.testing.assert_array_equal(lp.col_cost_, data.length)
    np.testing.assert_array_equal(lp.col_lower_, data.col_lower)
    np.testing.assert_array_equal(lp.col_upper_, data.col_upper)
    np.testing.assert_array_equal(np.asarray(lp.integrality_, dtype=int) == 1, data.integrality)
    upper = data.row_upper.copy()
    upper[data.eps_row] = 12.0
    np.testing.assert_array_equal(np.asarray(lp.row_lower_), data.row_lower)
    np.testing.assert_array_equal(np.asarray(lp.row_upper_), upper)
    m = lp.a_matrix_
    read = sp.csc_matrix((m.value_, m.index_, m.start_), shape=data.shape)
    assert (read != data.matrix).nnz == 0


def test_the_file_opens_with_comments_that_say_what_it_is(tmp_path, small):
    """The first lines are comments (``*`` in MPS, ``\\`` in LP) naming the model, the
    margin it is loosened by, the names and the check."""
    for suffix, mark in ((".mps", "* "), (".lp", "\\ ")):
        written = export_model(small, tmp_path / f"g{suffix}", budget=3)
        head = (tmp_path / f"g{suffix}").read_text().splitlines()[:4]
        assert all(line.startswith(mark) for line in head)
        assert written.describe() in head[0] and f"{small.rule.milp_margin:.3g}" in head[1]
        assert "x_I_J" in head[2] and "uavplan check" in head[3]


def test_negative_point_numbers_are_written_n_and_read_back(tmp_path):
    """On an instance whose point numbers are negative the names carry nN, and the path
    read back from them is the package's shortest path, in its own point numbers."""
    base = random_instance(3)
    inst = Instance(base.ids - 20, base.coords, base.kinds, base.unreliable, base.params, "neg")
    export_model(inst, tmp_path / "neg.lp", formulation="big-m")
    assert "x_n20_" in (tmp_path / "neg.lp").read_text()
    objective, report = solved_path(inst, tmp_path / "neg.lp")
    assert report.path[0] == -20
    assert same_length(objective, uavplan.solve(inst).front[-1].length)


@pytest.mark.parametrize(
    ("options", "option"),
    [
        ({"formulation": "simplex"}, "formulation"),
        ({"objective": "pareto"}, "objective"),
        ({"objective": "weighted"}, "preference"),
        ({"objective": "weighted", "preference": 1.0}, "preference"),
        ({"preference": 0.5}, "preference"),
        ({"budget": -1}, "budget"),
        ({"budget": 2.5}, "budget"),
        ({"objective": "min-corrections", "budget": 3}, "budget"),
        ({"problem": 2}, "problem"),
        ({"problem": 3, "formulation": "arc-flow"}, "formulation"),
        ({"reliability": uavplan.Reliability()}, "reliability"),
        ({"problem": 3, "reliability": 0.8}, "reliability"),
    ],
)
def test_a_refused_option_names_itself_and_writes_nothing(tmp_path, small, options, option):
    """Each refused option is an OptionError naming its keyword, and no file is left."""
    with pytest.raises(OptionError) as caught:
        export_model(small, tmp_path / "g.mps", **options)
    assert caught.value.option == option
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("name", ["g.txt", "g.mps.gz", "missing/g.mps", "folder.mps"])
def test_a_target_that_cannot_be_written_is_refused_before_any_work(
    tmp_path, small, monkeypatch, name
):
    """Another suffix, a missing folder or a directory is an OutputError before the model is
    built, and nothing is written."""
    (tmp_path / "folder.mps").mkdir()

    def no_build(*args, **kwargs):
        raise AssertionError("the model was built")

    monkeypatch.setattr(model_export, "build_milp", no_build)
    with pytest.raises(OutputError):
        export_model(small, tmp_path / name)
    assert [p.name for p in tmp_path.iterdir()] == ["folder.mps"]


def test_an_interrupted_write_leaves_the_old_file(tmp_path, small, monkeypatch):
    """An interrupt while the file is written leaves the previous file byte for byte, and no
    temporary file beside it."""
    target = tmp_path / "g.mps"
    target.write_bytes(b"previous")

    def interrupted(*args):
        raise KeyboardInterrupt

    monkeypatch.setattr(model_export, "_prepend", interrupted)
    with pytest.raises(KeyboardInterrupt):
        export_model(small, target)
    assert target.read_bytes() == b"previous" and list(tmp_path.iterdir()) == [target]


def test_the_summary_says_what_was_written(tmp_path, small):
    """summary() names the instance, the model, its size and the file."""
    written = export_model(small, tmp_path / "g.lp", objective="weighted", preference=0.5, budget=3)
    line = written.summary()
    assert line.startswith(f"{small.name}, Problem 1, arc-flow, weighted with preference 0.5")
    assert "at most 3 corrections" in line and line.endswith(f"written to {tmp_path / 'g.lp'}")
    assert f"{written.rows} rows, {written.columns} columns" in line


def test_scip_reads_the_mps_file_with_another_parser_to_the_same_optimum(
    tmp_path, small, small_front
):
    """OR-Tools' own MPS reader (not HiGHS's) and SCIP solve the file to the package's
    shortest length, and the names SCIP reports give back a checked path of that length."""
    model_builder = pytest.importorskip("ortools.linear_solver.python.model_builder")
    export_model(small, tmp_path / "g.mps")
    model = model_builder.Model()
    assert model.import_from_mps_file(str(tmp_path / "g.mps"))
    scip = model_builder.Solver("scip")
    if not scip.solver_is_supported():
        pytest.skip("this OR-Tools has no SCIP")
    scip.set_solver_specific_parameters("limits/gap = 1e-9\n")
    assert scip.solve(model) == model_builder.SolveStatus.OPTIMAL
    variables = model.get_variables()
    values = dict(zip((v.name for v in variables), scip.values(variables)))
    ids, left_out = path_from_columns(values, int(small.ids[small.start]))
    report = uavplan.check(small, ids)
    assert left_out == 0 and report.feasible
    assert same_length(scip.objective_value, small_front[-1].length)
    assert same_length(report.length, small_front[-1].length)
