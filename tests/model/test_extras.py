"""Tests of the optional libraries: a feature whose extra is missing says which extra to install,
in one line and with exit 2 from the command line, before any work; everything else is
untouched."""

import sys
from pathlib import Path

import pytest

from uavplan.model.extras import EXTRAS, MissingExtra, needs, require

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover
    import tomli as tomllib

ROOT = Path(__file__).resolve().parents[2]
PROJECT = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))["project"]


def blocked(*modules: str) -> str:
    """Python that makes ``modules`` impossible to import (as if not installed), then runs the
    command line on ``sys.argv[1:]``."""
    return (
        "import sys\n"
        f"for name in {list(modules)!r}:\n"
        "    sys.modules[name] = None\n"
        "from uavplan.cli import main\n"
        "sys.exit(main(sys.argv[1:]))\n"
    )


def test_every_extra_of_the_table_is_declared_and_none_is_a_dependency():
    """Each library of EXTRAS is in its extra in pyproject, and no extra's library is a
    runtime dependency."""
    extras = PROJECT["optional-dependencies"]
    runtime = " ".join(PROJECT["dependencies"])
    for module, extra in EXTRAS.items():
        assert any(module in req for req in extras[extra]), module
        assert module not in runtime, module
    assert set(EXTRAS.values()) | {"test", "docs", "dev", "all"} == set(extras)


def test_needs_names_the_extra_and_leaves_other_import_errors_alone():
    """A missing optional library becomes MissingExtra naming its extra; a missing library that
    is no extra stays a ModuleNotFoundError."""
    with pytest.raises(MissingExtra) as caught, needs("--plot"):
        raise ModuleNotFoundError("No module named 'matplotlib.pyplot'", name="matplotlib.pyplot")
    assert str(caught.value) == (
        "--plot: needs matplotlib, which is not installed (pip install 'uavplan[plot]')"
    )
    assert caught.value.extra == "plot" and isinstance(caught.value, ImportError)
    with pytest.raises(ModuleNotFoundError, match="PIL"), needs("--plot"):
        raise ModuleNotFoundError("No module named 'PIL'", name="PIL")
    require("--plot", "matplotlib")  # installed here: nothing raised


@pytest.mark.parametrize(
    ("modules", "argv", "extra"),
    [
        (["matplotlib"], ["solve", "dataset1", "--plot", "{tmp}/front.png"], "plot"),
        (["plotly"], ["report", "dataset1", "-o", "{tmp}/report.html"], "report"),
        (["ortools"], ["solve", "dataset1", "--method", "milp", "--backend", "ortools-scip",
                       "--certificate", "{tmp}/c.json"], "ortools"),
        (["ortools"], ["solve", "dataset1", "--method", "milp", "--backend", "ortools-cpsat"],
         "ortools"),
        (["cvxpy"], ["solve", "dataset1", "--method", "milp", "--backend", "cvxpy"], "cvxpy"),
        (["cvxpy"], ["solve", "dataset1", "--method", "certify", "--backend", "cvxpy"], "cvxpy"),
    ],
)  # fmt: skip
def test_a_missing_extra_is_one_line_and_exit_2(modules, argv, extra, tmp_path, processes):
    """Without its extra a feature ends with exit 2 and one line naming the extra, before any
    work (no progress line, not even certify's label-setting half): nothing is written and no
    traceback is printed."""
    argv = [a.replace("{tmp}", str(tmp_path)) for a in argv]
    done = processes.run(
        [sys.executable, "-c", blocked(*modules), *argv],
        capture_output=True,
        text=True,
        cwd=tmp_path,
    )
    assert done.returncode == 2, done.stderr
    lines = done.stderr.splitlines()
    assert len(lines) == 1 and lines[0].startswith("uavplan: error: "), done.stderr
    assert f"pip install 'uavplan[{extra}]'" in lines[0]
    assert list(tmp_path.iterdir()) == []


def test_the_core_solve_needs_no_extra(tmp_path, processes):
    """Label-setting, the MILP on HiGHS, certify, a certificate and its verification run with
    every optional library blocked."""
    code = blocked(*EXTRAS)
    cert = str(tmp_path / "c.json")
    solve = ["solve", "dataset1", "--method", "certify", "--certificate", cert]
    outputs = []
    for argv in (solve, ["verify", cert]):
        done = processes.run(
            [sys.executable, "-c", code, *argv], capture_output=True, text=True, cwd=tmp_path
        )
        assert done.returncode == 0, done.stderr
        outputs.append(done.stdout)
    assert "certified: label and milp agree on every point" in outputs[0]
    assert "certificate: every checked claim holds" in outputs[1]


def test_the_python_api_names_the_missing_extra(processes):
    """``uavplan.solve`` with a backend whose library is missing raises MissingExtra (an
    ImportError), and so do a figure's function without matplotlib and the report without
    plotly."""
    code = (
        "import sys\n"
        "sys.modules['cvxpy'] = sys.modules['matplotlib'] = sys.modules['plotly'] = None\n"
        "import uavplan\n"
        "from uavplan.model.extras import MissingExtra\n"
        "inst = uavplan.load('dataset1')\n"
        "for call in (lambda: uavplan.solve(inst, method='certify', backend='cvxpy'),\n"
        "             lambda: __import__('uavplan.plotting').plotting.plot_paths,\n"
        "             lambda: uavplan.report(inst, uavplan.solve(inst), 'r.html')):\n"
        "    try:\n"
        "        call()\n"
        "    except MissingExtra as exc:\n"
        "        print(exc.extra, exc)\n"
    )
    out = processes.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    assert out.stdout.splitlines() == [
        "cvxpy backend cvxpy: needs cvxpy, which is not installed (pip install 'uavplan[cvxpy]')",
        "plot uavplan.plotting.plot_paths: needs matplotlib, which is not installed "
        "(pip install 'uavplan[plot]')",
        "report uavplan.report: needs plotly, which is not installed "
        "(pip install 'uavplan[report]')",
    ]
