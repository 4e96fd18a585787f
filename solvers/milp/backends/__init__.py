"""MILP backends: one small interface (:class:`Backend`), one file per solver.

=================  ==========================================  ==========================
``--backend``      solver and API                              MIP start
=================  ==========================================  ==========================
``highs``          HiGHS through ``highspy``                   ``setSolution`` (presolve off)
``ortools-scip``   SCIP through OR-Tools MathOpt               solution hint
``ortools-cpsat``  CP-SAT, on an exactly handled integer model  ``add_hint``
``cvxpy``          HiGHS through cvxpy (the teaching model)    not honoured (see its module)
=================  ==========================================  ==========================

Every backend's solver call goes through :func:`~uavplan.solvers.interrupt.run_stoppable`:
SIGINT and SIGTERM raise in the caller at once, whatever the solver is doing, and the solver
is asked to stop -- HiGHS (also under cvxpy) at its next LP iteration or MIP check, CP-SAT at
once, SCIP not at all (it runs on in its thread; see :mod:`.scip`). Each module says how.

Backends are imported on first use, so ``import uavplan`` does not load OR-Tools or cvxpy;
both are extras of the package (:mod:`uavplan.model.extras`), HiGHS is not.
"""

from __future__ import annotations

import importlib

from ....model import Instance
from ....model.extras import needs
from ....model.formulation import MilpData
from .base import Backend, MilpSolve, Progress, SolveRequest

BACKENDS = {
    "highs": ("highs", "HighsBackend"),
    "ortools-scip": ("scip", "ScipBackend"),
    "ortools-cpsat": ("cpsat", "CpSatBackend"),
    "cvxpy": ("cvxpy_model", "CvxpyBackend"),
}
"""``--backend`` name -> (module in this package, class)."""


def backend_class(name: str) -> type[Backend]:
    """Return the backend class called ``name``.

    Raises
    ------
    ValueError
        For an unknown name.
    ~uavplan.model.extras.MissingExtra
        For a backend whose library (an extra of the package) is not installed.
    """
    if name not in BACKENDS:
        raise ValueError(f"unknown backend {name!r} (expected one of {', '.join(BACKENDS)})")
    module, cls = BACKENDS[name]
    with needs(f"backend {name}"):
        return getattr(importlib.import_module(f"{__name__}.{module}"), cls)


def make_backend(
    name: str, instance: Instance, data: MilpData, progress: Progress | None = None
) -> Backend:
    """Load ``data`` into the backend called ``name``."""
    return backend_class(name)(instance, data, progress)


__all__ = [
    "BACKENDS",
    "Backend",
    "MilpSolve",
    "Progress",
    "SolveRequest",
    "backend_class",
    "make_backend",
]
