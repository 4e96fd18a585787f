"""What the MILP tests share: every backend x formulation (skipped only if not installed), a
backend's front checked against label-setting's, and model files solved and read back."""

from __future__ import annotations

import importlib.util
import json
import re
import sys
from itertools import product

import pytest
from numpy.testing import assert_allclose
from processes import Processes

from uavplan.model.formulation import FORMULATIONS
from uavplan.solvers import BACKENDS, label_front

NEEDS = {
    "highs": "highspy",
    "ortools-scip": "ortools",
    "ortools-cpsat": "ortools",
    "cvxpy": "cvxpy",
}


def installed(backend: str):
    """A mark that skips ``backend`` only if its package is not installed."""
    missing = importlib.util.find_spec(NEEDS[backend]) is None
    return pytest.mark.skipif(missing, reason=f"{NEEDS[backend]} is not installed")


def combos(backend: str | None = None) -> list:
    """Every backend x formulation (or ``backend``'s formulations) as pytest params."""
    names = BACKENDS if backend is None else [backend]
    return [
        pytest.param(b, f, marks=installed(b), id=f"{b}-{f}")
        for b, f in product(names, FORMULATIONS)
    ]


def assert_label_front(result, inst) -> None:
    """``result`` is proved and has label-setting's front (or both have none)."""
    raw = label_front(inst)
    ks, ls = [k for k, _, _ in raw.points], [L for _, L, _ in raw.points]
    assert result.status.value == ("optimal" if ks else "infeasible")
    assert [p.corrections for p in result.front] == ks
    assert_allclose([p.length for p in result.front], ls, rtol=1e-9)


X_NAME = re.compile(r"^x_(n?[0-9]+)_(n?[0-9]+)$")
"""A leg's column in a model file (uavplan.model.formulation.names), parsed here on its own."""


def _point(text: str) -> int:
    return -int(text[1:]) if text.startswith("n") else int(text)


_SOLVE_FILE = """
import json, sys
import highspy
h = highspy.Highs()
h.setOptionValue("output_flag", False)
h.setOptionValue("mip_rel_gap", 1e-9)
assert h.readModel(sys.argv[1]) == highspy.HighsStatus.kOk
h.run()
status = h.modelStatusToString(h.getModelStatus())
out = {"status": status, "objective": None, "values": {}}
if status == "Optimal":
    out["objective"] = h.getInfo().objective_function_value
    out["values"] = dict(zip(h.getLp().col_names_, h.getSolution().col_value))
json.dump(out, sys.stdout)
"""


def solve_model_file(path) -> tuple[str, float, dict[str, float]]:
    """Read a model file with highspy and solve it to the package's gaps, in a process of its
    own (a third party's solve: nothing of the test process's HiGHS, whose one scheduler per
    process earlier solves may have set up otherwise, enters it); return the status, the
    objective and every column's value by its name in the file. The process is ended
    whatever happens (:class:`processes.Processes`)."""
    own = Processes()
    try:
        done = own.run([sys.executable, "-c", _SOLVE_FILE, str(path)], capture_output=True)
    finally:
        own.end_all()
    assert done.returncode == 0, done.stderr
    out = json.loads(done.stdout)
    if out["status"] != "Optimal":
        return out["status"], float("inf"), {}
    return out["status"], out["objective"], out["values"]


def path_from_columns(values: dict[str, float], start: int) -> tuple[list[int], int]:
    """The path from point ``start`` that the legs ``x_I_J`` at 1 make, and how many legs at 1
    it leaves out."""
    legs = {}
    for name, value in values.items():
        match = X_NAME.match(name)
        if match is not None and value > 0.5:
            legs[_point(match.group(1))] = _point(match.group(2))
    path = [start]
    while path[-1] in legs:  # each leg is taken once, so a cycle ends the walk
        path.append(legs.pop(path[-1]))
    return path, len(legs)
