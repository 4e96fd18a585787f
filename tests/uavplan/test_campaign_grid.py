"""Tests of a campaign's grid: expansion into runs, what it may name, and every refusal."""

import pytest

from uavplan.campaign_grid import (
    METHODS,
    OBJECTIVES,
    GridError,
    exact,
    randomised,
    read_grid,
)
from uavplan.model import DATASET_PARAMETERS, generate, write_instance
from uavplan.solvers.pipeline import registry

from grids import write_grid

KNOWN_METHODS = ", ".join(METHODS)
ONE = "methods = ['label']\n[[instances]]\n"
"""A grid's head up to its one entry, whose keys each case adds."""


def test_grid_expands_to_instances_times_methods(tmp_path):
    """Five instances and two exact methods give ten runs, each exact method seedless."""
    runs = read_grid(write_grid(tmp_path))
    assert len(runs) == 10
    assert {r.instance for r in runs} == {"dataset2"} | {f"gen-16x8km-s{s}" for s in range(4)}
    assert all(r.seed is None and r.time_limit == 120 for r in runs)
    assert {r.objective for r in runs} == {"pareto"}


def test_a_campaign_runs_what_the_registry_offers_for_problem_1():
    """A grid takes Problem 1's methods and the objectives that need no preference."""
    assert METHODS == registry.methods(1) and "certify" in METHODS
    assert [m for m in METHODS if randomised(m)] == ["ga", "ga-traditional"]
    assert [m for m in METHODS if not exact(m)] == [
        m.name for m in registry.METHODS if m.problem == 1 and not m.exact
    ]
    assert OBJECTIVES == ["pareto", "min-corrections", "min-length"]


def test_every_generate_key_reaches_the_generator(tmp_path):
    """A generate table's keys are passed on as given, a parameter set by its name."""
    text = ONE + (
        "generate = { area_km = [4, 2.5], density = 0.5, vertical_share = 0.25,"
        " unreliable_share = 0, params = 'dataset2', name = 'small' }\nseeds = [3]"
    )
    (run,) = read_grid(write_grid(tmp_path, text))
    assert run.instance == "small" and run.source is None
    assert dict(run.generate or ()) == {
        "area_km": (4, 2.5),
        "density": 0.5,
        "vertical_share": 0.25,
        "unreliable_share": 0,
        "params": DATASET_PARAMETERS["dataset2"],
        "name": "small",
        "seed": 3,
    }


def test_a_generate_table_draws_no_fly_zones(tmp_path):
    """``zones`` and ``zone_radius`` reach the generator (the radii as a pair); a radius range
    without zones is the generator's refusal, naming the entry's key."""
    text = ONE + "generate = { area_km = 20, zones = 4, zone_radius = [500, 900] }"
    (run,) = read_grid(write_grid(tmp_path, text))
    assert dict(run.generate or ())["zone_radius"] == (500, 900)
    inst = generate(**dict(run.generate or ()))
    assert len(inst.zones) == 4 and inst.name.endswith("-z4")
    with pytest.raises(GridError, match=r"instances\[1\]\.generate\.zone_radius"):
        read_grid(write_grid(tmp_path, ONE + "generate = { area_km = 20, zone_radius = [5, 9] }"))


@pytest.mark.parametrize(
    ("text", "needle"),
    [
        (ONE + "name='nope.csv'", r"instances\[1\]\.name: nope\.csv: "),
        ("methods = ['label'\n", "not valid TOML"),
    ],
)  # fmt: skip
def test_a_bad_grid_names_the_file_and_the_entry(tmp_path, text, needle):
    """An unloadable instance or a TOML syntax error is a GridError naming the file and why."""
    grid = write_grid(tmp_path, text)
    with pytest.raises(GridError, match=needle) as refused:
        read_grid(grid)
    assert str(refused.value).startswith(str(grid))


def test_a_missing_grid_is_a_grid_error(tmp_path):
    """A grid file that cannot be read is a GridError, not an OSError."""
    with pytest.raises(GridError, match="cannot read"):
        read_grid(tmp_path / "none.toml")


def test_an_instance_file_is_found_beside_the_grid(tmp_path, dataset2):
    """An instance name that is a file next to the grid is read from there."""
    write_instance(dataset2, tmp_path / "d2.csv")
    (run,) = read_grid(write_grid(tmp_path, "methods = ['label']\n[[instances]]\nname='d2.csv'"))
    assert run.source == str(tmp_path / "d2.csv") and run.instance == "dataset2"


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("methods = []\n[[instances]]\nname='dataset1'",
         "methods: expected a non-empty list of method names, got []"),
        ("[[instances]]\nname='dataset1'", "methods: missing (a non-empty list of method names)"),
        ("methods = ['sa']\n[[instances]]\nname='dataset1'",
         f"methods: unknown method \"sa\" (known: {KNOWN_METHODS})"),
        ("methods = ['bnb']\n[[instances]]\nname='dataset1'",
         f"methods: unknown method \"bnb\" (known: {KNOWN_METHODS})"),
        ("methods = ['label']\n", "instances: missing ([[instances]] tables)"),
        ("methods = ['label']\nwho = 1\n[[instances]]\nname='dataset1'",
         "who: unknown key (known: instances, methods, objective, seeds, time_limit)"),
        ("methods = ['label']\nobjective = 'weighted'\n[[instances]]\nname='dataset1'",
         "objective: unknown objective \"weighted\" (known: pareto, min-corrections, min-length)"),
        ("methods = ['label']\ntime_limit = 0\n[[instances]]\nname='dataset1'",
         "time_limit: expected a positive number of seconds, got 0"),
        ("methods = ['label']\nseeds = [-1]\n[[instances]]\nname='dataset1'",
         "seeds: expected non-negative integers, got -1"),
        (ONE + "name='dataset1'\ngenerate={}",
         "instances[1]: give exactly one of 'name', 'generate' and 'library'"),
        ("methods = ['label']\n[[instances]]\nname='dataset1'\n[[instances]]\nname='dataset1'",
         "instances: instance \"dataset1\" appears twice"),
        (ONE + "generate={area_km=-1}",
         "instances[1].generate.area_km: expected a positive number of km or two of them "
         "[x, y], got -1"),
        (ONE + "generate={params={gamma=1}}",
         "instances[1].generate.params.gamma: unknown key (known: alpha1, alpha2, beta1, beta2, "
         "delta, failure_cap, success_probability, theta, turning_radius)"),
        (ONE + "generate={params='dataset9'}",
         "instances[1].generate.params: unknown parameter set \"dataset9\" (known: dataset1, "
         "dataset2)"),
        ("methods = 'label'\n[[instances]]\nname='dataset1'",
         "methods: expected a non-empty list of method names, got \"label\""),
        ("methods = [1]\n[[instances]]\nname='dataset1'",
         f"methods: unknown method 1 (known: {KNOWN_METHODS})"),
        ("methods = ['label', 'label']\n[[instances]]\nname='dataset1'",
         "methods: \"label\" appears twice"),
        ("methods = ['label']\nobjective = 3\n[[instances]]\nname='dataset1'",
         "objective: unknown objective 3 (known: pareto, min-corrections, min-length)"),
        ("methods = ['label']\ntime_limit = '60'\n[[instances]]\nname='dataset1'",
         "time_limit: expected a positive number of seconds, got \"60\""),
        ("methods = ['label']\ntime_limit = true\n[[instances]]\nname='dataset1'",
         "time_limit: expected a positive number of seconds, got true"),
        ("methods = ['label']\ntime_limit = inf\n[[instances]]\nname='dataset1'",
         "time_limit: expected a positive number of seconds, got inf"),
        ("methods = ['label']\nseeds = 3\n[[instances]]\nname='dataset1'",
         "seeds: expected a non-empty list of non-negative integers, got 3"),
        ("methods = ['label']\nseeds = [true]\n[[instances]]\nname='dataset1'",
         "seeds: expected non-negative integers, got true"),
        ("methods = ['label']\nseeds = [1.0]\n[[instances]]\nname='dataset1'",
         "seeds: expected non-negative integers, got 1.0"),
        ("methods = ['label']\nseeds = [0, 0]\n[[instances]]\nname='dataset1'",
         "seeds: 0 appears twice"),
        ("methods = ['label']\ninstances = 3",
         "instances: expected a non-empty array of tables ([[instances]]), got 3"),
        ("methods = ['label']\ninstances = [3]", "instances[1]: expected a table, got 3"),
        (ONE + "name = 3", "instances[1].name: expected a bundled name or an instance file, got 3"),
        (ONE + "name = ''",
         "instances[1].name: expected a bundled name or an instance file, got \"\""),
        (ONE + "name = 'dataset1'\nseeds = [1]",
         "instances[1].seeds: only for a 'generate' entry (randomised methods take the "
         "top-level 'seeds')"),
        (ONE + "name = 'dataset1'\ncolor = 1",
         "instances[1].color: unknown key (known: generate, library, name, seeds)"),
        (ONE + "generate = 3",
         "instances[1].generate: expected a table of generate() keywords, got 3"),
        (ONE + "generate = { area_km = '20' }",
         "instances[1].generate.area_km: expected a positive number of km or two of them "
         "[x, y], got \"20\""),
        (ONE + "generate = { area_km = true }",
         "instances[1].generate.area_km: expected a positive number of km or two of them "
         "[x, y], got true"),
        (ONE + "generate = { area_km = [16] }",
         "instances[1].generate.area_km: expected a positive number of km or two of them "
         "[x, y], got [16]"),
        (ONE + "generate = { area_km = [16, '8'] }",
         "instances[1].generate.area_km: expected a positive number of km or two of them "
         "[x, y], got [16, \"8\"]"),
        (ONE + "generate = { area_km = nan }",
         "instances[1].generate.area_km: expected a positive number of km or two of them "
         "[x, y], got nan"),
        (ONE + "generate = { area_km = 0 }",
         "instances[1].generate.area_km: expected a positive number of km or two of them "
         "[x, y], got 0"),
        (ONE + "generate = { density = true }",
         "instances[1].generate.density: expected a number >= 0 (points per km²), got true"),
        (ONE + "generate = { density = '0.1' }",
         "instances[1].generate.density: expected a number >= 0 (points per km²), got \"0.1\""),
        (ONE + "generate = { vertical_share = 1.5 }",
         "instances[1].generate.vertical_share: expected a number in [0, 1], got 1.5"),
        (ONE + "generate = { unreliable_share = '0.1' }",
         "instances[1].generate.unreliable_share: expected a number in [0, 1], got \"0.1\""),
        (ONE + "generate = { name = 7 }",
         "instances[1].generate.name: expected a non-empty name, got 7"),
        (ONE + "generate = { seed = 7 }",
         "instances[1].generate.seed: not here: the entry's 'seeds' gives the seeds"),
        (ONE + "generate = { params = 3 }",
         "instances[1].generate.params: expected a parameter set's name (dataset1, dataset2) "
         "or a table of values, got 3"),
        (ONE + "generate = { params = { delta = '0.002' } }",
         "instances[1].generate.params.delta: expected a number, got \"0.002\""),
        (ONE + "generate = { params = { delta = true } }",
         "instances[1].generate.params.delta: expected a number, got true"),
        (ONE + "generate = { params = { delta = -1 } }",
         "instances[1].generate.params.delta: must be positive, got -1.0"),
        (ONE + "generate = {}\nseeds = ['1']",
         "instances[1].seeds: expected non-negative integers, got \"1\""),
        ("methods = ['label']\n[[instances]]\nname = 'dataset2'\n"
         "[[instances]]\ngenerate = { density = true }",
         "instances[2].generate.density: expected a number >= 0 (points per km²), got true"),
    ],
)  # fmt: skip
def test_every_grid_value_is_type_and_range_checked(tmp_path, text, message):
    """Each key's value of a wrong type or out of range is one GridError naming its entry."""
    grid = write_grid(tmp_path, text)
    with pytest.raises(GridError) as refused:
        read_grid(grid)
    assert str(refused.value) == f"{grid}: {message}"


def test_a_size_that_cannot_fit_is_refused_before_it_is_drawn(tmp_path):
    """A million-km side is refused by the generator's own check, naming the entry's field."""
    grid = write_grid(tmp_path, ONE + "generate = { area_km = 1e6 }")
    with pytest.raises(GridError) as refused:
        read_grid(grid)
    assert str(refused.value).startswith(f"{grid}: instances[1].generate.area_km: ")
