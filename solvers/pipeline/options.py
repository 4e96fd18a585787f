"""The options of :func:`uavplan.solve`: keyword, summary, validator, choices and default.

The registry (:mod:`uavplan.solvers.pipeline.registry`) says which method takes which option; this
table says what each option is and which values it accepts. The CLI builds its flags from it.

A numeric option's accepted values are an :class:`Interval` (scikit-learn's
``_parameter_constraints`` do the same), which both refuses a value and tells a test where the
range ends. :data:`COMMAND_OPTIONS` declares, the same way, the numbers the commands take that
are no option of :func:`uavplan.solve` (``compare --seeds``, ``bench --workers``, ``check
--simulate``); the command line checks every numeric flag against one of the two tables before
it runs anything (:func:`uavplan.cli.parser.refuse_out_of_range`).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

from ...model.accepted_input import MAX_RADIUS
from ...model.generator import MAX_SIDE_KM, MAX_ZONES
from ...model.quoting import quote
from ...model.reliability import MAX_FLIGHTS

BACKEND_NAMES = ("highs", "ortools-scip", "ortools-cpsat", "cvxpy")
"""MILP backends (:mod:`uavplan.solvers.milp.backends`)."""

FORMULATION_NAMES = ("big-m", "arc-flow", "arc-pair")
"""MILP formulations (:mod:`uavplan.model.formulation`)."""

STARTS = ("none", "greedy", "label", "astar", "ga")
"""Sources of first incumbents: none, the method's own greedy, label-setting's front, or a
heuristic's paths."""

HEURISTIC_STARTS = ("astar", "ga")
"""Starts that run a heuristic for incumbents (:func:`uavplan.heuristics.warm.warm_paths`)."""

WARM = ("cutoff", "hint", "off")
"""How a MILP uses its incumbents (:mod:`uavplan.solvers.milp.run`)."""

ASTAR_WEIGHTS = (0.5, 1.0, 1.0)
"""(q1, q2, q3) of the improved sparse A* when none are given (its ``length`` row)."""

GA_PREFERENCE, GA_POPULATION, GA_GENERATIONS = 0.5, 60, 200
"""The GAs' preference α, population size and number of generations when none are given."""

MAX_POPULATION, MAX_GENERATIONS, MAX_SEEDS = 1_000_000, 1_000_000_000, 100_000
"""The largest GA population (its paths are held in memory at once), number of generations,
and number of seeds a command runs: beyond them a run could only exhaust the machine."""


# ----------------------------------------------------------------------------- validators


def _number(value: Any) -> bool:
    return not isinstance(value, bool) and isinstance(value, (int, float))


def _integer(value: Any) -> bool:
    return not isinstance(value, bool) and isinstance(value, int)


@dataclass(frozen=True)
class Interval:
    """The numbers from ``low`` to ``high`` (``None``: unbounded that way), as a check.

    Attributes
    ----------
    integer
        Whether only integers are accepted (else any finite number; never a boolean).
    low, high
        The ends; each belongs to the interval unless ``open_low`` / ``open_high``.
    noun
        What a value must be, in a refusal that names the end it passed: ``must be an
        integer >= 3, got 0``; ``None``: ``must be at least 1, got 0``.
    what
        The whole refusal instead, e.g. ``must be a positive number of seconds``.
    """

    integer: bool
    low: float | None = None
    high: float | None = None
    open_low: bool = False
    open_high: bool = False
    noun: str | None = None
    what: str | None = None

    def __call__(self, value: Any) -> str | None:
        """Why ``value`` is refused, or ``None``."""
        if self.integer:
            ok = _integer(value) or (hasattr(value, "__index__") and not isinstance(value, bool))
        else:
            ok = _number(value) and math.isfinite(value)
        if not ok:
            return f"{self.words()}, got {quote(value)}"
        if self.low is not None and not (value > self.low if self.open_low else value >= self.low):
            return f"{self.words(high=False)}, got {quote(value)}"
        if self.high is not None and not (
            value < self.high if self.open_high else value <= self.high
        ):
            return f"{self.words(low=False)}, got {quote(value)}"
        return None

    def words(self, *, low: bool = True, high: bool = True) -> str:
        """What the interval accepts, as a refusal says it: the ``low`` end, the ``high``
        end, or both (the default)."""
        if self.what is not None:
            return self.what
        ends = []
        if low and self.low is not None:
            ends.append(
                (
                    ">" if self.open_low else ">=",
                    "more than" if self.open_low else "at least",
                    self.low,
                )
            )
        if high and self.high is not None:
            ends.append(
                (
                    "<" if self.open_high else "<=",
                    "less than" if self.open_high else "at most",
                    self.high,
                )
            )
        if self.noun is None:
            return "must be " + " and ".join(f"{word} {_shown(end)}" for _, word, end in ends)
        return f"must be {self.noun} " + " and ".join(f"{op} {_shown(end)}" for op, _, end in ends)


def _shown(end: float) -> str:
    return str(int(end)) if float(end).is_integer() and abs(end) < 1e15 else f"{end:g}"


def _at_least(least: int, noun: str | None, most: int | None = None) -> Interval:
    return Interval(True, least, most, noun=noun)


_positive_seconds = Interval(False, 0.0, open_low=True, what="must be a positive number of seconds")
_open_unit = Interval(
    False, 0.0, 1.0, open_low=True, open_high=True, what="α must lie strictly between 0 and 1"
)


def _weights(value: Any) -> str | None:
    ok = isinstance(value, Sequence) and len(value) == 3
    if not (ok and all(_number(q) and math.isfinite(q) and q >= 0 for q in value)):
        return f"expected three numbers >= 0 as Q1,Q2,Q3, got {quote(value)}"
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
            return f"path {quote(list(path))}: point numbers must be integers"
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
            return f"expected one of {', '.join(self.choices)}, got {quote(value)}"
        return self.check(value) if self.check is not None else None


OPTIONS: dict[str, Option] = {
    o.name: o
    for o in (
        Option("time_limit", "wall-clock seconds for the whole call", _positive_seconds,
               flag="--time-limit"),
        Option("progress", "called with one-line progress messages", _callable),
        Option("on_step", "called with each step of an ε-constraint sweep (k of n, incumbent, "
               "bound, gap, the points proved so far)", _callable),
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
        Option("generations", "GA generations", _at_least(1, "an integer", MAX_GENERATIONS),
               default=GA_GENERATIONS, flag="--generations"),
        Option("population", "GA population size", _at_least(3, "an integer", MAX_POPULATION),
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


COMMAND_OPTIONS: dict[str, Option] = {
    o.name: o
    for o in (
        Option("seeds", "GA seeds 0..N-1 a command runs", _at_least(1, None, MAX_SEEDS),
               flag="--seeds"),
        Option("workers", "local worker processes of a campaign", _at_least(1, None),
               flag="--workers"),
        Option("simulate", "Problem 3: seeded random flights to compare with the exact "
               "probability", Interval(True, 1, MAX_FLIGHTS,
                                       what=f"must be between 1 and {MAX_FLIGHTS} flights"),
               flag="--simulate"),
        Option("radius", "Problem 2: minimum turning radius in metres",
               Interval(False, 0.0, MAX_RADIUS, open_low=True,
                        what="must be a positive number of metres at most "
                        f"{MAX_RADIUS:g}"), flag="--radius"),
        Option("success", "Problem 3: the probability that a correction succeeds",
               Interval(False, 0.0, 1.0, open_low=True,
                        what="must be a probability in (0, 1]"), flag="--success"),
        Option("cap", "Problem 3: a failed correction leaves min(error, cap)",
               Interval(False, 0.0, what="must be an error >= 0"), flag="--cap"),
        Option("area_km", "generate: a side of the area in km",
               Interval(False, 0.0, MAX_SIDE_KM, open_low=True), flag="--area-km"),
        Option("density", "generate: correction points per km²", Interval(False, 0.0),
               flag="--density"),
        Option("vertical_share", "generate: the share of vertical correction points",
               Interval(False, 0.0, 1.0), flag="--vertical-share"),
        Option("unreliable_share", "generate: the share of unreliable points",
               Interval(False, 0.0, 1.0), flag="--unreliable-share"),
        Option("zones", "generate: the number of no-fly zones", Interval(True, 0, MAX_ZONES),
               flag="--zones"),
        Option("zone_radius", "generate: the range of the zones' radii (m)",
               Interval(False, 0.0, open_low=True), flag="--zone-radius"),
    )
}  # fmt: skip
"""The numeric options of the commands that are no option of :func:`uavplan.solve`, by name."""
