"""The options of :func:`uavplan.solve`: keyword, summary, accepted values, default and flag.

The registry (:mod:`uavplan.solvers.pipeline.registry`) says which method takes which option; this
table says what each option is and which values it accepts. The CLI builds its flags from it,
and the docs (the methods page, :func:`uavplan.solve`'s Parameters section) are written from it.

Each option's accepted values are a declaration of :mod:`.accepts` (scikit-learn's
``_parameter_constraints`` do the same): a numeric option's an :class:`Interval`, a choice's a
:class:`~.accepts.OneOf`, ...; the one object refuses a value, says in words what it accepts,
and tells a test where a range ends. :data:`COMMAND_OPTIONS` declares, the same way, the
numbers the commands take that are no option of :func:`uavplan.solve` (``compare --seeds``,
``bench --workers``, ``check --simulate``); the command line checks every numeric flag against
one of the two tables before it runs anything (:func:`uavplan.cli.parser.refuse_out_of_range`).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from ...model.accepted_input import MAX_RADIUS
from ...model.generator import MAX_SIDE_KM, MAX_ZONES
from ...model.reliability import MAX_FLIGHTS
from .accepts import Accepts, Callback, InstanceOf, Interval, Numbers, OneOf, Paths

__all__ = ["COMMAND_OPTIONS", "OPTIONS", "Interval", "Option"]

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


def _at_least(least: int, noun: str | None, most: int | None = None) -> Interval:
    return Interval(True, least, most, noun=noun)


_positive_seconds = Interval(False, 0.0, open_low=True, what="must be a positive number of seconds")
_open_unit = Interval(
    False, 0.0, 1.0, open_low=True, open_high=True, what="α must lie strictly between 0 and 1"
)
_weights = Numbers(
    ("q1", "q2", "q3"), Interval(False, 0.0), "expected three numbers >= 0 as Q1,Q2,Q3"
)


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
        What it accepts (:mod:`.accepts`): called with a value, it returns why the value is
        refused, or ``None``; its ``values()`` say the same for the docs.
    default
        Its value when not given (``None``: computed by the method, as ``summary`` says).
    flag
        Its command-line flag; ``None`` if the CLI builds it from flags of its own (turning,
        reliability) or it is Python only.
    """

    name: str
    summary: str
    check: Accepts
    default: Any = None
    flag: str | None = None

    @property
    def choices(self) -> tuple[str, ...]:
        """The names it can take, if it is a choice (methods may allow fewer); else ``()``."""
        return self.check.choices if isinstance(self.check, OneOf) else ()

    def refuse(self, value: Any) -> str | None:
        """Why ``value`` is refused, or ``None`` if it is valid."""
        return self.check(value)


OPTIONS: dict[str, Option] = {
    o.name: o
    for o in (
        Option("time_limit", "wall-clock seconds for the whole call", _positive_seconds,
               flag="--time-limit"),
        Option("progress", "called with one-line progress messages",
               Callback("message", "str")),
        Option("on_step", "called with each step of an ε-constraint sweep (k of n, incumbent, "
               "bound, gap, the points proved so far)",
               Callback("step", "Step")),
        Option("backend", "MILP solver", OneOf(BACKEND_NAMES), default="highs",
               flag="--backend"),
        Option("formulation", "MILP formulation: big-m (the paper's), arc-flow "
               "(strengthened) or arc-pair (arc-flow with the arc-pair relaxation's bounds)",
               OneOf(FORMULATION_NAMES), default="arc-pair",
               flag="--formulation"),
        Option("start", "first incumbents: none, greedy (the method's own beam search), label "
               "(label-setting's front), astar or ga (a heuristic's paths)", OneOf(STARTS),
               default="greedy", flag="--start"),
        Option("warm", "how a MILP uses incumbents: cutoff, hint (MIP start) or off",
               OneOf(WARM), default="cutoff", flag="--warm"),
        Option("preference", "preference α in (0, 1) of Eq. 14, the weight of the length",
               _open_unit, flag="--preference"),
        Option("incumbents", "feasible paths (point numbers, A to B) known in advance",
               Paths(), default=()),
        Option("turning", "Problem 2's turning radius, heading at A and model (default: the "
               "instance's radius, free heading, geometric)", InstanceOf("Turning")),
        Option("reliability", "Problem 3's success probability and failure cap (default: the "
               "instance's)", InstanceOf("Reliability")),
        Option("budget", "at most K corrections (default: the fewest possible for "
               "max-probability, the cheapest probability-1 budget for tradeoff, none for "
               "prob1)", _at_least(0, "a number of corrections"), flag="--budget"),
        Option("seed", "random seed of a GA", _at_least(0, "an integer"), default=0,
               flag="--seed"),
        Option("generations", "GA generations", _at_least(1, "an integer", MAX_GENERATIONS),
               default=GA_GENERATIONS, flag="--generations"),
        Option("population", "GA population size", _at_least(3, "an integer", MAX_POPULATION),
               default=GA_POPULATION, flag="--population"),
        Option("on_generation", "GA: called with each generation's statistics",
               Callback("generation", "Generation")),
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
