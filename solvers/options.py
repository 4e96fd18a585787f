"""The options of :func:`uavplan.solve`: keyword, summary, validator, choices and default.

The registry (:mod:`uavplan.solvers.registry`) says which method takes which option; this table
says what each option is and which values it accepts. The CLI builds its flags from it.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

BACKEND_NAMES = ("highs", "ortools-scip", "ortools-cpsat", "cvxpy")
"""MILP backends (:mod:`uavplan.solvers.backends`)."""

FORMULATION_NAMES = ("big-m", "arc-flow", "arc-pair")
"""MILP formulations (:mod:`uavplan.model.formulation`)."""

STARTS = ("none", "greedy", "label", "astar", "ga")
"""Sources of first incumbents: none, the method's own greedy, label-setting's front, or a
heuristic's paths."""

HEURISTIC_STARTS = ("astar", "ga")
"""Starts that run a heuristic for incumbents (:func:`uavplan.heuristics.warm.warm_paths`)."""

WARM = ("cutoff", "hint", "off")
"""How a MILP uses its incumbents (:mod:`uavplan.solvers.milp_run`)."""

ASTAR_WEIGHTS = (0.5, 1.0, 1.0)
"""(q1, q2, q3) of the improved sparse A* when none are given (its ``length`` row)."""

GA_PREFERENCE, GA_POPULATION, GA_GENERATIONS = 0.5, 60, 200
"""The GAs' preference α, population size and number of generations when none are given."""


# ----------------------------------------------------------------------------- validators


def _number(value: Any) -> bool:
    return not isinstance(value, bool) and isinstance(value, (int, float))


def _integer(value: Any) -> bool:
    return not isinstance(value, bool) and isinstance(value, int)


def _positive_seconds(value: Any) -> str | None:
    if not (_number(value) and math.isfinite(value) and value > 0):
        return f"must be a positive number of seconds, got {value!r}"
    return None


def _open_unit(value: Any) -> str | None:
    if not (_number(value) and 0.0 < value < 1.0):
        return f"α must lie strictly between 0 and 1, got {value!r}"
    return None


def _at_least(least: int, what: str) -> Callable[[Any], str | None]:
    def check(value: Any) -> str | None:
        if not (_integer(value) and value >= least):
            return f"must be {what} >= {least}, got {value!r}"
        return None

    return check


def _weights(value: Any) -> str | None:
    ok = isinstance(value, Sequence) and len(value) == 3
    if not (ok and all(_number(q) and math.isfinite(q) and q >= 0 for q in value)):
        return f"expected three numbers >= 0 as Q1,Q2,Q3, got {value!r}"
    return None


def _paths(value: Any) -> str | None:
    if isinstance(value, (str, bytes)) or not isinstance(value, Sequence):
        return "expected a list of paths, each a list of point numbers"
    for path in value:
        if isinstance(path, (str, bytes)) or not isinstance(path, Sequence):
            return "expected a list of paths, each a list of point numbers"
        if not all(
            _integer(p) or (hasattr(p, "__index__") and not isinstance(p, bool)) for p in path
        ):
            return f"path {list(path)!r}: point numbers must be integers"
    return None


def _instance_of(kind: str) -> Callable[[Any], str | None]:
    def check(value: Any) -> str | None:
        if type(value).__name__ != kind:
            return f"expected a {kind} object, got {type(value).__name__}"
        return None

    return check


def _callable(value: Any) -> str | None:
    return None if callable(value) else "expected a function of one argument"


# ----------------------------------------------------------------------------- the table


@dataclass(frozen=True)
class Option:
    """One option of :func:`uavplan.solve`.

    Attributes
    ----------
    name
        Its keyword in the Python API.
    summary
        One line for help and docs.
    check
        Returns why a value is refused, or ``None``.
    choices
        The values it can take, if it is a choice (methods may allow fewer).
    default
        Its value when not given (``None``: computed by the method, as ``summary`` says).
    flag
        Its command-line flag; ``None`` if the CLI builds it from flags of its own (turning,
        reliability) or it is Python only.
    """

    name: str
    summary: str
    check: Callable[[Any], str | None] | None = None
    choices: tuple[str, ...] = ()
    default: Any = None
    flag: str | None = None

    def refuse(self, value: Any) -> str | None:
        """Why ``value`` is refused, or ``None`` if it is valid."""
        if self.choices and value not in self.choices:
            return f"expected one of {', '.join(self.choices)}, got {value!r}"
        return self.check(value) if self.check is not None else None


OPTIONS: dict[str, Option] = {
    o.name: o
    for o in (
        Option("time_limit", "wall-clock seconds for the whole call", _positive_seconds,
               flag="--time-limit"),
        Option("progress", "called with one-line progress messages", _callable),
        Option("backend", "MILP solver", choices=BACKEND_NAMES, default="highs",
               flag="--backend"),
        Option("formulation", "MILP formulation: big-m (the paper's), arc-flow "
               "(strengthened) or arc-pair (arc-flow with the arc-pair relaxation's bounds)",
               choices=FORMULATION_NAMES, default="arc-pair",
               flag="--formulation"),
        Option("start", "first incumbents: none, greedy (the method's own beam search), label "
               "(label-setting's front), astar or ga (a heuristic's paths)", choices=STARTS,
               default="greedy", flag="--start"),
        Option("warm", "how a MILP uses incumbents: cutoff, hint (MIP start) or off",
               choices=WARM, default="cutoff", flag="--warm"),
        Option("preference", "preference α in (0, 1) of Eq. 14, the weight of the length",
               _open_unit, flag="--preference"),
        Option("incumbents", "feasible paths (point numbers, A to B) known in advance",
               _paths, default=()),
        Option("turning", "Problem 2's turning radius, heading at A and model (default: the "
               "instance's radius, free heading, geometric)", _instance_of("Turning")),
        Option("reliability", "Problem 3's success probability and failure cap (default: the "
               "instance's)", _instance_of("Reliability")),
        Option("budget", "at most K corrections (default: the fewest possible for "
               "max-probability, the cheapest probability-1 budget for tradeoff, none for "
               "prob1)", _at_least(0, "a number of corrections"), flag="--budget"),
        Option("seed", "random seed of a GA", _at_least(0, "an integer"), default=0,
               flag="--seed"),
        Option("generations", "GA generations", _at_least(1, "an integer"),
               default=GA_GENERATIONS, flag="--generations"),
        Option("population", "GA population size", _at_least(3, "an integer"),
               default=GA_POPULATION, flag="--population"),
        Option("on_generation", "GA: called with each generation's statistics", _callable),
        Option("weights", "(q1, q2, q3) of the improved sparse A*'s cost q1·R + q2·S + q3·h",
               _weights, default=ASTAR_WEIGHTS, flag="--weights"),
        Option("max_labels", "labels the Problem 2 label enumeration may create",
               _at_least(1, "an integer"), default=2_000_000),
        Option("max_sequences", "sequences the Problem 2 MILP enumeration may examine",
               _at_least(1, "an integer"), default=2000),
        Option("max_nodes", "nodes the Problem 3 branch and bound may expand",
               _at_least(1, "an integer"), default=5_000_000),
    )
}  # fmt: skip
"""Every option of :func:`uavplan.solve`, by keyword."""
