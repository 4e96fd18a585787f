"""The one small interface every MILP backend implements.

A backend loads a :class:`~uavplan.model.formulation.MilpData` once and then answers
:class:`SolveRequest` objects: an objective vector, the ε bound on corrections, a length cap, an
objective cutoff, arcs fixed to zero, an optional MIP start, and a time limit. The
ε-constraint, weighted and lexicographic drivers in :mod:`uavplan.solvers.milp.drivers` only
speak this interface, so adding a solver is a new file here plus a line in
:data:`uavplan.solvers.milp.backends.BACKENDS`.
What a backend can do beyond solving is declared as class attributes
(:attr:`Backend.takes_start`, :attr:`Backend.takes_no_good`), which the drivers and the
registry read -- never its name.

Cutoff semantics
    ``cutoff`` says only solutions with objective value at most ``cutoff`` are of interest. A
    backend may pass it to its solver as a cutoff (HiGHS ``objective_bound``, SCIP's cutoff
    limit) or add it as a row. Either way a ``"infeasible"`` answer to a request with a finite
    cutoff means *no solution with objective at most the cutoff exists*, which is how the
    driver proves an incumbent optimal; a backend may still return a solution above the cutoff,
    and the driver keeps the better of it and the incumbent.
"""

from __future__ import annotations

import math
from abc import ABC, abstractmethod
from collections.abc import Callable
from dataclasses import dataclass
from typing import ClassVar

import numpy as np

from ....model import Instance
from ....model.formulation import MilpData
from ...status import Status

Progress = Callable[[str], None]
"""Receives one-line progress messages from a solver's log or callback."""

Bounds = Callable[[float, float], None]
"""Receives the incumbent's objective value and the dual bound as a solver reports them."""


@dataclass(frozen=True)
class SolveRequest:
    """One solve of the loaded model.

    Attributes
    ----------
    weights
        ``(w_length, w_corrections)``: the objective minimised is
        ``w_length * length + w_corrections * corrections`` (length in m).
    max_corrections
        Upper bound of the ε row.
    max_length
        Upper bound of the length row (m): the length cap of a lexicographic stage.
    cutoff
        Objective cutoff (see the module docstring).
    fixed_zero
        Boolean mask over the arc columns: arcs fixed to 0 (eliminated by bounds).
    start
        A full column vector of a feasible solution: a MIP start.
    time_limit
        Seconds for this solve (``None``: no limit).
    """

    weights: tuple[float, float]
    max_corrections: float = math.inf
    max_length: float = math.inf
    cutoff: float = math.inf
    fixed_zero: np.ndarray | None = None
    start: np.ndarray | None = None
    time_limit: float | None = None

    def cost(self, data: MilpData) -> np.ndarray:
        """The objective vector over all columns of ``data``."""
        w_length, w_corrections = self.weights
        return w_length * data.length + w_corrections * data.corrections

    @property
    def integral(self) -> bool:
        """Whether every feasible objective value is an integer (corrections only)."""
        w_length, w_corrections = self.weights
        return w_length == 0.0 and float(w_corrections).is_integer()


@dataclass(frozen=True)
class MilpSolve:
    """Outcome of one solve.

    ``status`` is :attr:`Status.OPTIMAL`, :attr:`Status.TIME_LIMIT` or
    :attr:`Status.INFEASIBLE` (under the request's cutoff, if any); ``objective`` is the
    incumbent's value (``inf`` without one), ``bound`` the proved dual bound (valid for every
    solution of the request, whatever the cutoff); ``x`` the column values of the incumbent, or
    ``None``.
    """

    status: Status
    objective: float
    bound: float
    gap: float
    nodes: int
    runtime: float
    x: np.ndarray | None


class Backend(ABC):
    """A MILP solver holding one loaded model.

    Parameters
    ----------
    instance
        The instance the model was built from.
    data
        The solver-neutral model.
    progress
        Receives progress lines on long solves (``None``: silent).
    """

    name: ClassVar[str]
    """The ``--backend`` name."""

    takes_start: ClassVar[bool] = True
    """Whether :attr:`SolveRequest.start` reaches the solver (a MIP start)."""

    takes_no_good: ClassVar[bool] = False
    """Whether :meth:`add_no_good` adds rows to the loaded model."""

    def __init__(self, instance: Instance, data: MilpData, progress: Progress | None = None):
        self.instance = instance
        self.data = data
        self.progress = progress
        self.on_bounds: Bounds | None = None
        """Receives the incumbent and the bound during a solve, where the solver reports
        them (HiGHS's callbacks, which run only when ``progress`` is given)."""

    @abstractmethod
    def solve(self, request: SolveRequest) -> MilpSolve:
        """Solve the loaded model under ``request``."""

    def add_no_good(self, columns: np.ndarray) -> None:
        """Add the row ``sum(x[columns]) <= len(columns) - 1`` to the model for good.

        ``columns`` are arc columns of one path; the row removes that path (and any solution
        using all its arcs) from every later solve. Used to cut off a solution the checker
        rejects, and to enumerate paths (Problem 2).

        Raises
        ------
        NotImplementedError
            If this backend cannot add rows to its loaded model.
        """
        raise NotImplementedError(f"the {self.name} backend does not take no-good cuts")

    def say(self, message: str) -> None:
        """Forward a progress line, if anyone listens."""
        if self.progress is not None:
            self.progress(message)

    def report(self, incumbent: float, bound: float) -> None:
        """Forward the incumbent's value and the dual bound, if anyone listens."""
        if self.on_bounds is not None:
            self.on_bounds(incumbent, bound)


def relative_gap(objective: float, bound: float) -> float:
    """``(objective - bound) / |objective|``, 0 when both agree, ``inf`` without an incumbent."""
    if not math.isfinite(objective):
        return math.inf
    if abs(objective - bound) <= 1e-9 * max(1.0, abs(objective)):
        return 0.0
    return (objective - bound) / max(abs(objective), 1e-12)
