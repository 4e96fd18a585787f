"""Heavy libraries wait for first use: importing the package and its command line loads none
of them, and neither does a label solve (the command line's common path)."""

import json
import sys

import pytest

LAZY = ("pandas", "highspy", "matplotlib", "plotly", "ortools", "cvxpy", "jsonschema")
"""What ``import uavplan, uavplan.cli`` leaves to the functions that use it."""


def _loaded(processes, code: str) -> set[str]:
    """The ``LAZY`` modules loaded after running ``code`` in a fresh interpreter."""
    probe = f"{code}\nimport json, sys\nprint(json.dumps(sorted(sys.modules)))"
    out = processes.run(
        [sys.executable, "-c", probe], check=True, capture_output=True, text=True
    ).stdout
    modules = json.loads(out.splitlines()[-1])
    return {m for m in modules if m.split(".")[0] in LAZY}


def test_importing_the_package_and_its_command_line_loads_no_heavy_library(processes):
    assert _loaded(processes, "import uavplan, uavplan.cli") == set()


def test_the_command_line_module_loads_nothing_before_its_signal_handlers(processes):
    """``import uavplan.cli`` (what the console script runs before ``main``) loads neither
    numpy nor any module of the package beyond the two it needs, so ``main`` installs its
    SIGINT and SIGTERM handlers before the heavy imports."""
    probe = "import json, sys, uavplan.cli\nprint(json.dumps(sorted(sys.modules)))"
    out = processes.run([sys.executable, "-c", probe], check=True, capture_output=True, text=True)
    modules = set(json.loads(out.stdout.splitlines()[-1]))
    assert "numpy" not in modules
    assert {m for m in modules if m.startswith("uavplan")} == {"uavplan", "uavplan.cli"}


def test_checking_a_path_from_the_command_line_loads_neither_pandas_nor_scipy(processes):
    path = "0,503,294,91,607,540,250,340,277,612"
    argv = ["check", "dataset1", "--path", path]
    code = f"import uavplan.cli\nassert uavplan.cli.main({argv!r}) == 0"
    probe = f"{code}\nimport json, sys\nprint(json.dumps(sorted(sys.modules)))"
    out = processes.run(
        [sys.executable, "-c", probe], check=True, capture_output=True, text=True
    ).stdout
    loaded = {m.split(".")[0] for m in json.loads(out.splitlines()[-1])}
    assert loaded & {*LAZY, "scipy"} == set()


def test_a_label_solve_from_the_command_line_loads_no_heavy_library(processes):
    code = "import uavplan.cli\nassert uavplan.cli.main(['solve', 'dataset1', '--quiet']) == 0"
    assert _loaded(processes, code) == set()


def test_a_label_solve_of_a_small_instance_loads_no_scipy(processes):
    """Up to ``SMALL`` points the arcs and their bounds are numpy's alone (``model.arcs``), so
    solving data set 1 from the command line imports no scipy module."""
    code = "import uavplan.cli\nassert uavplan.cli.main(['solve', 'dataset1', '--quiet']) == 0"
    probe = f"{code}\nimport json, sys\nprint(json.dumps(sorted(sys.modules)))"
    out = processes.run(
        [sys.executable, "-c", probe], check=True, capture_output=True, text=True
    ).stdout
    assert not [m for m in json.loads(out.splitlines()[-1]) if m.split(".")[0] == "scipy"]


@pytest.mark.parametrize(
    ("code", "module"),
    [
        ("uavplan.check(uavplan.load('dataset1'), [0, 503, 294, 91, 607, 540]).table()", "pandas"),
        ("uavplan.solve(uavplan.load('dataset1')).to_frame()", "pandas"),
    ],
)
def test_the_functions_that_need_a_library_still_load_it(code, module, processes):
    assert module in _loaded(processes, f"import uavplan\n{code}")


def test_a_report_loads_neither_matplotlib_nor_pandas_nor_jsonschema(processes, tmp_path):
    """``uavplan report`` draws with plotly alone, writes its leg tables without pandas, and
    checks its certificate by the schema walk: jsonschema only names what a refused one breaks."""
    argv = ["report", "dataset1", "-o", str(tmp_path / "r.html"), "--quiet"]
    loaded = _loaded(processes, f"import uavplan.cli\nassert uavplan.cli.main({argv!r}) == 0")
    assert {m.split(".")[0] for m in loaded} == {"plotly"}
