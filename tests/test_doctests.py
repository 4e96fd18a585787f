"""The Examples sections of the main entry points run as written (numpydoc ``Examples``)."""

from __future__ import annotations

import doctest
import importlib

import matplotlib
import pytest

matplotlib.use("Agg")

# Modules by name: ``uavplan.compare`` the function hides ``uavplan.compare`` the module.
ENTRY_POINTS = {
    "uavplan.model.io": ["load"],
    "uavplan.solvers.pipeline.solve": ["solve"],
    "uavplan.model.checker": ["check"],
    "uavplan.compare": ["compare"],
    "uavplan.plotting.paths": ["trajectory", "error_profile", "turn_geometry"],
    "uavplan.plotting.plan": ["plan_view"],
    "uavplan.plotting.fronts": ["pareto_front", "probability_front"],
    "uavplan.plotting.convergence": ["convergence"],
    "uavplan.plotting.style": ["save"],
}
CASES = [(module, name) for module, names in ENTRY_POINTS.items() for name in names]


@pytest.mark.parametrize("module, name", CASES, ids=[n for _, n in CASES])
def test_examples_run(module, name):
    """The function's Examples exist and each of them gives the output it shows."""
    func = getattr(importlib.import_module(module), name)
    func = getattr(func, "__wrapped__", func)
    tests = doctest.DocTestFinder(recurse=False).find(func, name, globs={})
    examples = [t for t in tests if t.examples]
    assert examples, f"{module}.{name} has no Examples"
    runner = doctest.DocTestRunner(optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE)
    for test in examples:
        runner.run(test)
    assert runner.failures == 0, f"{module}.{name}: {runner.failures} example(s) failed"
