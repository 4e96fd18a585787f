"""The user's install: the wheel, installed with its runtime dependencies alone into a fresh
venv, solves data set 1 as the package of the test process does, installs nothing but what it
depends on (no test, docs or development tool, no extra), and each feature whose extra it
lacks says which extra to install."""

from __future__ import annotations

import json
import os
import re
import subprocess
import sys
from pathlib import Path

import pytest
from processes import Processes

import uavplan

from wheels import built_wheel

pytestmark = pytest.mark.slow  # a venv and pip's install of numpy, SciPy, pandas, HiGHS


DEPENDED_ON = r"""
import importlib.metadata as md, json, re, sys
def norm(name):
    return re.sub(r"[-_.]+", "-", name).lower()
def needed(name, seen):
    if norm(name) in seen:
        return
    seen.add(norm(name))
    for line in md.distribution(name).requires or []:
        req, _, marker = line.partition(";")
        if "extra" in marker:
            continue
        if marker.strip() and not eval_marker(marker):
            continue
        needed(re.split(r"[\s<>=!~\[(]", req.strip(), maxsplit=1)[0], seen)
def eval_marker(marker):
    from pip._vendor.packaging.markers import Marker
    return Marker(marker.strip()).evaluate()
seen = set()
needed("uavplan", seen)
installed = sorted(norm(d.metadata["Name"]) for d in md.distributions())
print(json.dumps({"needed": sorted(seen), "installed": installed}))
"""
"""Run in the venv: the distributions uavplan depends on (no extra), and those installed."""


class Venv:
    """A fresh venv with the wheel installed, and the distributions it held before."""

    def __init__(self, root: Path, before: set[str]) -> None:
        self.root, self.before = root, before
        self.python = root / "bin" / "python"
        self.uavplan = root / "bin" / "uavplan"


def _names(processes: Processes, python: Path) -> set[str]:
    out = processes.run(
        [str(python), "-m", "pip", "list", "--format=json", "--disable-pip-version-check"],
        capture_output=True,
        text=True,
        check=True,
    )
    return {re.sub(r"[-_.]+", "-", d["name"]).lower() for d in json.loads(out.stdout)}


def _install(tmp: Path, processes: Processes) -> Venv:
    """The wheel built from a copy of the clone, installed with its dependencies (from pip's
    cache or the registry) into a fresh venv under ``tmp``."""
    root = tmp / "venv"
    wheel = built_wheel(tmp, processes)
    processes.run([sys.executable, "-m", "venv", str(root)], check=True, capture_output=True)
    python = root / "bin" / "python"
    before = _names(processes, python)
    install = [str(python), "-m", "pip", "install", "--quiet", "--disable-pip-version-check"]
    done = processes.run([*install, str(wheel)], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    return Venv(root, before)


def _run(processes: Processes, venv: Venv, *args: str, cwd: Path) -> subprocess.CompletedProcess:
    """The venv's ``uavplan ARGS`` in ``cwd``, outside the clone, with no PYTHONPATH."""
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "VIRTUAL_ENV")}
    return processes.run(
        [str(venv.uavplan), *args], capture_output=True, text=True, cwd=cwd, env=env
    )


def test_the_wheel_installs_alone_into_a_fresh_venv_and_solves(tmp_path, processes):
    """The wheel in a fresh venv solves data set 1 as this process does, adds only its runtime
    dependencies, holds its data and names each missing extra (one test: one install, however
    the test workers share the suite)."""
    venv = _install(tmp_path / "install", processes)
    work = tmp_path / "work"
    work.mkdir()
    _solves_dataset1_as_the_package_does(venv, work, processes)
    _installs_its_runtime_dependencies_alone(venv, processes)
    _holds_what_a_solve_reads(venv, work, processes)
    for args, extra in MISSING:
        _a_feature_of_a_missing_extra_names_it(
            venv, tmp_path / f"no-{extra}", processes, args, extra
        )


def _solves_dataset1_as_the_package_does(venv: Venv, cwd: Path, processes: Processes) -> None:
    """``uavplan solve dataset1`` from the venv exits 0 and prints the front the package
    computes in this process: each point's corrections, length and path."""
    done = _run(processes, venv, "solve", "dataset1", cwd=cwd)
    assert done.returncode == 0, done.stderr
    expected = uavplan.solve(uavplan.load("dataset1"))
    rows = re.findall(
        r"^\s*(\d+)\s+(\d+\.\d{4})\s+\S+\s+optimal\s+label\s+(\S+)$", done.stdout, re.M
    )
    assert rows == [
        (str(p.corrections), f"{p.length:.4f}", "-".join(map(str, p.path))) for p in expected.front
    ]
    assert [p.corrections for p in expected.front] == [8, 9]  # what two exact methods agree on
    as_json = _run(processes, venv, "solve", "dataset1", "--json", cwd=cwd)
    front = json.loads(as_json.stdout)["front"]
    assert [(p["corrections"], p["length"], p["path"]) for p in front] == [
        (p.corrections, p.length, list(p.path)) for p in expected.front
    ]


def _installs_its_runtime_dependencies_alone(venv: Venv, processes: Processes) -> None:
    """Every distribution the install added is one uavplan depends on without an extra: no
    test, docs or development tool, and no extra's library."""
    out = processes.run([str(venv.python), "-c", DEPENDED_ON], capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    found = json.loads(out.stdout)
    added = set(found["installed"]) - venv.before
    assert "uavplan" in added and added <= set(found["needed"])
    for tool in ("pytest", "hypothesis", "sphinx", "ruff", "mypy", "ipykernel", "playwright",
                 "matplotlib", "plotly", "ortools", "cvxpy", "dask", "pyarrow"):  # fmt: skip
        assert tool not in added, tool


def _holds_what_a_solve_reads(venv: Venv, cwd: Path, processes: Processes) -> None:
    """The bundled data, the library's definitions and fronts, the certificate's schema and
    py.typed are installed: a certificate is written and verified, the library listed."""
    cert = cwd / "c.json"
    for args in (
        ["solve", "dataset2", "--certificate", str(cert)],
        ["verify", str(cert)],
        ["library", "list"],
    ):
        done = _run(processes, venv, *args, cwd=cwd)
        assert done.returncode == 0, (args, done.stderr)
    where = "import uavplan, os; print(os.path.dirname(uavplan.__file__))"
    site = Path(
        processes.run(
            [str(venv.python), "-c", where], capture_output=True, text=True, cwd=cwd, check=True
        ).stdout.strip()
    )
    assert site.is_relative_to(venv.root)
    for part in (
        "py.typed",
        "data/dataset1.csv",
        "data/dataset2.csv",
        "library/instances.toml",
        "library/fronts.csv",
        "solvers/certificates/certificate.schema.json",
    ):
        assert (site / part).is_file(), part


MISSING = [
    (["solve", "dataset1", "--plot", "front.png"], "plot"),
    (["report", "dataset1", "-o", "report.html"], "report"),
    (["solve", "dataset1", "--method", "milp", "--backend", "ortools-cpsat"], "ortools"),
    (["solve", "dataset1", "--method", "milp", "--backend", "cvxpy"], "cvxpy"),
]
"""A command of each extra the user's install lacks, and the extra."""


def _a_feature_of_a_missing_extra_names_it(
    venv: Venv, cwd: Path, processes: Processes, args: list[str], extra: str
) -> None:
    """Without its extra a feature exits 2 with one line naming the extra, writing nothing."""
    cwd.mkdir()
    done = _run(processes, venv, *args, cwd=cwd)
    assert done.returncode == 2, done.stderr
    assert done.stderr.count("\n") == 1 and f"pip install 'uavplan[{extra}]'" in done.stderr
    assert list(cwd.iterdir()) == []
