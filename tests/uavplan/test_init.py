"""Tests of the public face: uavplan's exported API, every public module importing first in a
fresh interpreter, and a built wheel that works when installed, even from the clone's root."""

import importlib
import importlib.metadata
import json
import os
import re
import sys
from pathlib import Path

import pytest

import uavplan
from uavplan.cli import main
from uavplan.compare import default_entries

from wheels import built_wheel

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover
    import tomli as tomllib

ROOT = Path(__file__).resolve().parents[2]

MODULES = [
    "uavplan",
    "uavplan.cli",
    "uavplan.compare",
    "uavplan.campaign",
    "uavplan.html_report",
    "uavplan.plotting",
    "uavplan.model",
    "uavplan.solvers",
    "uavplan.solvers.pipeline.solve",
    "uavplan.solvers.pipeline.registry",
    "uavplan.solvers.pipeline.options",
    "uavplan.solvers.pipeline.task",
    "uavplan.solvers.milp.drivers",
    "uavplan.solvers.milp.run",
    "uavplan.heuristics",
    "uavplan.heuristics.adaptive",
    "uavplan.heuristics.astar",
    "uavplan.heuristics.ga",
    "uavplan.heuristics.ga_problem",
    "uavplan.heuristics.result",
    "uavplan.heuristics.run",
    "uavplan.heuristics.walk",
    "uavplan.heuristics.warm",
]
"""Public modules; each must import first, before anything else of the package."""

TOP_LEVEL_FOLDERS = ("model", "solvers", "heuristics", "data")
"""The clone's folders that are subpackages of uavplan, never top-level modules."""


def test_every_exported_name_exists_and_star_imports_exactly_them():
    """Each name of __all__ is an attribute, and `from uavplan import *` gives those alone."""
    space: dict = {}
    exec("from uavplan import *", space)
    assert sorted(k for k in space if k != "__builtins__") == sorted(uavplan.__all__)
    assert len(set(uavplan.__all__)) == len(uavplan.__all__)


def test_exports_are_the_subpackages_own_objects():
    """uavplan re-exports its subpackages' objects themselves, never copies or wrappers."""
    homes = [
        importlib.import_module(f"uavplan.{m}")
        for m in ("model", "solvers", "heuristics", "compare", "versions", "html_report")
    ]
    for name in uavplan.__all__:
        assert any(getattr(home, name, None) is getattr(uavplan, name) for home in homes), name


def test_the_version_has_one_source():
    """pyproject reads the version from __version__ (no copy of its own), and the installed
    distribution's is the same."""
    pyproject = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))
    assert "version" not in pyproject["project"] and "version" in pyproject["project"]["dynamic"]
    dynamic = pyproject["tool"]["setuptools"]["dynamic"]["version"]
    assert dynamic == {"attr": "uavplan.__version__"}
    assert re.fullmatch(r"\d+\.\d+\.\d+", uavplan.__version__)
    assert importlib.metadata.version("uavplan") == uavplan.__version__


def test_the_license_and_the_citation():
    """LICENSE is the MIT licence pyproject declares, held by the uavplan authors;
    CITATION.cff cites the package, and as references the paper (by its DOI) and the contest's
    data, with no version of its own to drift from __version__."""
    licence = (ROOT / "LICENSE").read_text(encoding="utf-8")
    assert licence.startswith("MIT License\n\nCopyright (c) ") and "The uavplan authors" in licence
    project = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))["project"]
    assert project["license"] == "MIT" and project["license-files"] == ["LICENSE"]
    assert project["authors"] == [{"name": "The uavplan authors"}]
    assert "Typing :: Typed" in project["classifiers"]
    yaml = pytest.importorskip("yaml")
    cff = yaml.safe_load((ROOT / "CITATION.cff").read_text(encoding="utf-8"))
    assert (cff["cff-version"], cff["type"], cff["license"]) == ("1.2.0", "software", "MIT")
    assert "version" not in cff and cff["authors"] == [{"name": "The uavplan authors"}]
    paper, data = cff["references"]
    assert paper["doi"] == "10.3390/electronics9020250" and paper["journal"] == "Electronics"
    assert (paper["year"], paper["volume"], paper["issue"], paper["start"]) == (2020, 9, 2, 250)
    assert data["type"] == "data"
    assert "2019 China Postgraduate Mathematical Contest in Modeling" in data["title"]


def test_the_console_script_is_the_clis_main():
    """The installed `uavplan` script runs uavplan.cli.main."""
    (script,) = [
        e for e in importlib.metadata.entry_points(group="console_scripts") if e.name == "uavplan"
    ]
    assert script.value == "uavplan.cli:main" and script.load() is main


def test_the_docstrings_example_runs(dataset1):
    """The module docstring's example works and gives what it says (0.64 for Problem 3)."""
    inst = uavplan.load("dataset1")
    result = uavplan.solve(inst, method="label", objective="pareto")
    assert "optimal" in result.summary()
    assert uavplan.check(inst, result.front[0].path).feasible
    p3 = uavplan.solve(inst, problem=3, objective="max-probability")
    assert uavplan.check(inst, p3.front[0].path, problem=3).probability == pytest.approx(0.64)
    run = uavplan.run_heuristic(inst, "ga", seed=3)
    assert run.point is not None and run.seed == 3
    runs, exact = uavplan.compare(inst, seeds=1, generations=5)
    assert exact.front == result.front and len(runs) == len(default_entries())


@pytest.mark.parametrize("module", MODULES)
def test_module_imports_first(module, processes):
    """The module imports first, at the clone's root, loading no top-level model or solvers."""
    code = f"import sys, {module}; print([m for m in {TOP_LEVEL_FOLDERS!r} if m in sys.modules])"
    out = processes.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "[]"


def test_installed_wheel_works_outside_the_repository(tmp_path, processes):
    """An installed wheel works anywhere, and nothing in the clone's root shadows it."""
    site = tmp_path / "site"
    wheel = built_wheel(tmp_path, processes)
    pip = [sys.executable, "-m", "pip", "--disable-pip-version-check"]
    install = ["install", "--quiet", "--no-deps", "--target", str(site), str(wheel)]
    processes.run([*pip, *install], check=True, capture_output=True)
    assert {p.name for p in site.iterdir()} - {"bin"} == {"uavplan", "uavplan-0.1.0.dist-info"}
    # PEP 561: downstream type checkers read the package's annotations
    assert (site / "uavplan" / "py.typed").is_file()
    info = site / "uavplan-0.1.0.dist-info"
    assert (info / "licenses" / "LICENSE").read_text(encoding="utf-8").startswith("MIT License")
    metadata = (info / "METADATA").read_text(encoding="utf-8")
    for line in ("License-Expression: MIT", "Author: The uavplan authors", "Typing :: Typed"):
        assert f"\n{line}" in metadata or f"Classifier: {line}" in metadata, line

    env = {**os.environ, "PYTHONPATH": str(site)}
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    code = "import uavplan, sys; print(uavplan.__file__); print(uavplan.load('dataset2').n)"
    out = processes.run(
        [sys.executable, "-c", code],
        cwd=elsewhere,
        env=env,
        capture_output=True,
        text=True,
        check=True,
    )
    where, n = out.stdout.split()
    assert where.startswith(str(site)) and n == "327"
    cli = processes.run(
        [sys.executable, "-m", "uavplan", "solve", "dataset2", "--json"],
        cwd=elsewhere,
        env=env,
        capture_output=True,
        text=True,
    )
    assert json.loads(cli.stdout)["front"][0]["corrections"] == 12

    code = (
        "import json, uavplan, uavplan.heuristics, uavplan.cli; "
        "print(json.dumps([m.__file__ for m in (uavplan, uavplan.heuristics, uavplan.cli)]))"
    )
    out = processes.run(
        [sys.executable, "-c", code],
        cwd=ROOT,
        env=env,
        capture_output=True,
        text=True,
        check=True,
    )
    files = [Path(f).relative_to(site).as_posix() for f in json.loads(out.stdout)]
    assert files == [
        "uavplan/__init__.py",
        "uavplan/heuristics/__init__.py",
        "uavplan/cli/__init__.py",
    ]
