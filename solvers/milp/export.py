r"""The MILP the package solves, written as an MPS or LP file for any other solver.

:func:`export_model` builds the model exactly as a MILP solve does -- :func:`~uavplan.model.
formulation.build_milp`, loaded into HiGHS by the ``highs`` backend
(:class:`~uavplan.solvers.milp.backends.highs.HighsBackend`), its objective and budget set by the
backend's own :meth:`~uavplan.solvers.milp.backends.highs.HighsBackend.pose` -- names its columns
and rows, and has HiGHS's writer (``Highs.writeModel``) write it: MPS or LP by the file's
suffix. Gurobi, CPLEX, SCIP or HiGHS from the command line can then solve the same model and
confirm the package's optimum.

What the file holds
    One solve of the MILP drivers (:mod:`uavplan.solvers.milp.drivers`), with no incumbent,
    cutoff or eliminated arc:

    * ``min-length``: minimise the length :math:`\sum d_{ij} x_{ij}` (m), with ``budget`` K
      at most K corrections: the ε-constraint solve of the front point at K (without a
      budget, the shortest path at any count). Equal lengths are not told apart by their
      corrections; the package's lexicographic ``min-length`` does that in a second solve.
    * ``min-corrections``: minimise the corrections. Equally few are not told apart by their
      length; the shortest of them is the ``min-length`` file with that budget.
    * ``weighted``: the paper's Eq. 14 with preference α (:mod:`uavplan.solvers.milp.eq14`),
      its coefficients :math:`\alpha d_{ij} / |AB|` and :math:`(1 - \alpha) / c_A` written
      to 17 digits; with a budget too.

    Problem 1, or with ``problem=3`` Problem 3's paths certain to arrive: the all-fail flight
    of big-m with the failure cap (:mod:`uavplan.model.formulation.big_m`), the model of
    ``uavplan solve --problem 3 --objective prob1 --method milp``. Problem 2's flown length is
    not linear in the arc variables, so it has no model file.

A relaxation
    The model loosens every limit, B's strict one included, by the error rule's MILP margin
    (10⁻⁷ times the largest limit, :attr:`~uavplan.model.error_rule.ErrorRule.milp_margin`)
    so that every path the checker accepts lies inside it whatever a solver's tolerances.
    The package checks each solution with the checker and cuts off one it rejects (it can
    only lie within the margin of a limit) by a no-good row (:mod:`uavplan.solvers.milp.run`);
    the file holds no such row. A third party's optimum is the package's unless its path is
    within that margin of a limit, so its path must be checked: ``uavplan check INSTANCE
    --path ...``, the path read off the ``x_I_J`` at 1 from A. Solve with a relative gap of
    10⁻⁹ (the package's; HiGHS's default of 10⁻⁴ accepts a path 0.01 % longer than the
    optimum).

Names
    ``x_I_J`` for the leg from point I to point J, ``p_J``, ``y_I_J``, ``flow_J`` ...: point
    numbers joined by ``_``, -N written ``nN``, because HiGHS's LP writer (like the CPLEX
    and Gurobi LP formats) allows no brackets, signs or colons in a name; the full table is
    :mod:`uavplan.model.formulation.names`. A few comment lines at the top (``*`` in MPS,
    ``\`` in LP) say what the file is.
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from ...model import Instance, Reliability
from ...model.files import atomic_path, check_target
from ...model.formulation import build_milp
from ...model.formulation.names import column_names, row_names
from ...model.option_error import OptionError
from ...model.quoting import quote
from ...model.reliability import default_reliability
from ..pipeline.options import FORMULATION_NAMES, OPTIONS
from .backends.base import SolveRequest
from .eq14 import eq14_weights
from .run import CORRECTIONS, LENGTH

MODEL_SUFFIXES = (".mps", ".lp")
"""The file suffixes HiGHS's writer knows: free MPS and the LP format."""

EXPORT_OBJECTIVES = ("min-length", "min-corrections", "weighted")
"""What a model file can minimise (module docstring)."""

EXPORT_PROBLEMS = (1, 3)
"""Problem 1, and Problem 3's paths certain to arrive (the all-fail flight)."""


@dataclass(frozen=True)
class ModelFile:
    """What :func:`export_model` wrote.

    Attributes
    ----------
    path
        The file.
    instance, problem, formulation, objective
        What the model is of.
    budget
        At most ``budget`` corrections (``None``: any number).
    preference
        α of Eq. 14 (the ``weighted`` objective; else ``None``).
    failure_cap
        Problem 3's cap of the all-fail flight (``None``: Problem 1's model).
    margin
        The MILP margin every limit is loosened by.
    rows, columns, integers
        The model's size: rows, columns, and how many of them are integral.
    """

    path: str
    instance: str
    problem: int
    formulation: str
    objective: str
    budget: int | None
    preference: float | None
    failure_cap: float | None
    margin: float
    rows: int
    columns: int
    integers: int

    def describe(self) -> str:
        """The model in a few words: objective, budget, problem and formulation."""
        what = self.objective
        if self.preference is not None:
            what += f" with preference {self.preference:g}"
        if self.budget is not None:
            what += f", at most {self.budget} corrections"
        problem = f"Problem {self.problem}"
        if self.failure_cap is not None:
            problem += f", every unreliable correction failing (cap {self.failure_cap:g})"
        return f"{self.instance}, {problem}, {self.formulation}, {what}"

    def summary(self) -> str:
        """One line for humans."""
        return (
            f"{self.describe()}: {self.rows} rows, {self.columns} columns "
            f"({self.integers} integer) written to {self.path}"
        )


def export_model(
    instance: Instance,
    path: str | os.PathLike[str],
    *,
    formulation: str | None = None,
    objective: str = "min-length",
    budget: int | None = None,
    preference: float | None = None,
    problem: int = 1,
    reliability: Reliability | None = None,
) -> ModelFile:
    """Write the MILP the package solves for ``instance`` to ``path`` (module docstring).

    Parameters
    ----------
    instance
        The instance.
    path
        The file, ending in ``.mps`` or ``.lp`` (its format); written whole or not at all.
    formulation
        ``"big-m"``, ``"arc-flow"`` or ``"arc-pair"`` (default: arc-flow, the model without
        the arc-pair bounds; big-m, the only one, for Problem 3).
    objective
        ``"min-length"``, ``"min-corrections"`` or ``"weighted"``.
    budget
        At most this many corrections (``min-length`` and ``weighted``; default: any number).
    preference
        α in (0, 1) of Eq. 14, the weight of the length (``weighted`` only, and needed).
    problem
        1, or 3 for the paths certain to arrive under ``reliability``.
    reliability
        Problem 3's success probability and failure cap (default: the instance's). With
        success 1 no correction fails and the model is Problem 1's.

    Returns
    -------
    ModelFile
        What was written.

    Raises
    ------
    OutputError
        Before any work, if ``path`` has another suffix or cannot be written.
    OptionError
        If an option is refused (a ``ValueError`` naming the keyword).
    """
    from .backends.highs import HighsBackend  # on first use: a solve by labels needs none

    check_target(path, *MODEL_SUFFIXES)
    failure_cap = _failure_cap(instance, problem, reliability)
    formulation = _formulation(formulation, failure_cap)
    weights = _weights(instance, objective, budget, preference)
    data = build_milp(instance, formulation, failure_cap)
    backend = HighsBackend(instance, data)
    max_corrections = math.inf if budget is None else float(budget)
    backend.pose(SolveRequest(weights=weights, max_corrections=max_corrections))
    h = backend.highs
    for k, name in enumerate(column_names(instance, data)):
        h.passColName(k, name)
    for k, name in enumerate(row_names(instance, data)):
        h.passRowName(k, name)
    written = ModelFile(
        path=str(path),
        instance=instance.name,
        problem=problem,
        formulation=formulation,
        objective=objective,
        budget=budget,
        preference=preference if objective == "weighted" else None,
        failure_cap=failure_cap,
        margin=instance.rule.milp_margin,
        rows=data.shape[0],
        columns=data.shape[1],
        integers=int(data.integrality.sum()),
    )
    _write(h, written)
    return written


def _write(h: Any, written: ModelFile) -> None:
    """Have HiGHS write its model to ``written.path`` (whole or not at all), the header first."""
    import highspy

    from .backends.highs import quiet_stdout

    with atomic_path(written.path) as tmp:
        with quiet_stdout():
            status = h.writeModel(tmp)
        if status == highspy.HighsStatus.kError:
            raise OSError(f"HiGHS could not write {tmp}")
        if status != highspy.HighsStatus.kOk:
            # HiGHS warns when it replaces names it cannot write: the names are then wrong
            raise RuntimeError(f"HiGHS's writer changed the model's names ({status})")
        _prepend(Path(tmp), _header(written))


def _failure_cap(instance: Instance, problem: int, reliability: Reliability | None) -> float | None:
    if problem not in EXPORT_PROBLEMS:
        raise OptionError(
            "problem",
            f"expected 1 or 3, got {quote(problem)} (Problem 2's flown length is not linear, so it "
            "has no model file)",
        )
    if problem == 1:
        if reliability is not None:
            raise OptionError("reliability", "used by problem 3 only")
        return None
    why = None if reliability is None else OPTIONS["reliability"].refuse(reliability)
    if why is not None:
        raise OptionError("reliability", why)
    return (reliability or default_reliability(instance)).failure_cap


def _formulation(formulation: str | None, failure_cap: float | None) -> str:
    if formulation is None:
        return "arc-flow" if failure_cap is None else "big-m"
    if formulation not in FORMULATION_NAMES:
        raise OptionError("formulation", OPTIONS["formulation"].refuse(formulation) or "")
    if failure_cap is not None and formulation != "big-m":
        raise OptionError(
            "formulation", "Problem 3's all-fail flight (a failure cap) is modelled by big-m only"
        )
    return formulation


def _weights(
    instance: Instance, objective: str, budget: int | None, preference: float | None
) -> tuple[float, float]:
    if objective not in EXPORT_OBJECTIVES:
        raise OptionError(
            "objective", f"expected one of {', '.join(EXPORT_OBJECTIVES)}, got {quote(objective)}"
        )
    if budget is not None:
        if objective == "min-corrections":
            raise OptionError("budget", "not used by objective min-corrections")
        why = OPTIONS["budget"].refuse(budget)
        if why is not None:
            raise OptionError("budget", why)
    if objective != "weighted":
        if preference is not None:
            raise OptionError("preference", f"not used by objective {objective} (only weighted)")
        return LENGTH if objective == "min-length" else CORRECTIONS
    if preference is None:
        raise OptionError("preference", "needed by objective weighted: α in (0, 1)")
    why = OPTIONS["preference"].refuse(preference)
    if why is not None:
        raise OptionError("preference", why)
    return eq14_weights(instance, preference)


def _header(written: ModelFile) -> list[str]:
    """The comment lines that say what the file is."""
    problem = " --problem 3" if written.problem == 3 else ""
    return [
        f"uavplan export-model: {written.describe()}",
        f"a relaxation: every limit loosened by {written.margin:.3g} (the MILP margin); uavplan "
        "checks each solution and cuts off any the checker rejects",
        "names: x_I_J = 1 if the leg from point I to point J is flown, nN for point -N; all of "
        "them in uavplan.model.formulation.names",
        "solve to a relative gap of 1e-9, then check the path the x_I_J at 1 make: "
        f"uavplan check INSTANCE{problem} --path A,...,B",
    ]


def _prepend(path: Path, lines: list[str]) -> None:
    """Put ``lines`` as comments before what HiGHS wrote."""
    mark = "*" if path.suffix.lower() == ".mps" else "\\"
    head = "".join(f"{mark} {line}\n" for line in lines)
    path.write_bytes(head.encode("utf-8") + path.read_bytes())
