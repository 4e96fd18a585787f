"""The one table of what can be solved: problems, methods, objectives, options and defaults.

Everything that offers a choice reads it: :func:`uavplan.solve` validates its call against it
(:func:`uavplan.solvers.pipeline.task.make_task`), the command line draws its choices, help and
usage errors from it, campaigns check their grids with it, and the docs list it. A new method is one
module with a runner -- ``run(instance, task) -> Result`` -- and one :class:`Method` entry here.

Validation is strict: an option that does not apply to the chosen problem, method and
objective, or a value out of range, is an :class:`~uavplan.model.option_error.OptionError`
naming the option, in the words the CLI repeats after its flag.

``certify`` is no method of its own: for each (problem, objective) :data:`CERTIFIERS` names the
two independent exact methods that must agree (:mod:`uavplan.solvers.certificates.certify`); it
takes the options of both, each with the values both accept.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

from ...model.option_error import OptionError
from ...model.quoting import quote
from .accepts import did_you_mean

PROBLEMS = (1, 2, 3)
"""Problem 1: straight legs; 2: a minimum turning radius; 3: unreliable corrections."""


COMMON = ("time_limit", "progress", "on_step")
"""Options every method takes."""


ANSWERS = ("point", "front", "tradeoff")
"""What an objective's answer is: one point; a (corrections, length) Pareto front, corrections
strictly increasing and lengths strictly decreasing; or every non-dominated (probability,
corrections, length), none of them dominating another."""


@dataclass(frozen=True)
class Objective:
    """An objective: what is minimised, the options it needs, and what its answer is (one of
    :data:`ANSWERS`)."""

    name: str
    summary: str
    needs: tuple[str, ...] = ()
    answer: str = "point"


OBJECTIVES: dict[str, Objective] = {
    o.name: o
    for o in (
        Objective("pareto", "the whole (corrections, length) Pareto front (ε-constraint)",
                  answer="front"),
        Objective("min-corrections", "fewest corrections, then shortest (one point)"),
        Objective("min-length", "shortest, then fewest corrections (one point)"),
        Objective("weighted", "the minimiser of Eq. 14 with preference α (one supported point)",
                  needs=("preference",)),
        Objective("prob1", "Problem 3: the front of the paths certain to reach B",
                  answer="front"),
        Objective("max-probability", "Problem 3: the likeliest path within the budget, then "
                  "fewest corrections, then shortest"),
        Objective("tradeoff", "Problem 3: every non-dominated (probability, corrections, "
                  "length) within the budget", answer="tradeoff"),
    )
}  # fmt: skip
"""Every objective, by name."""

P12_OBJECTIVES = ("pareto", "min-corrections", "min-length", "weighted")
P3_OBJECTIVES = ("prob1", "max-probability", "tradeoff")


@dataclass(frozen=True)
class Method:
    """A method of one problem.

    Attributes
    ----------
    name, problem
        ``--method`` name, and the problem it solves.
    summary
        One line for help and docs.
    runner
        ``"module:function"`` under ``uavplan``; the function is ``run(instance, task)``.
    objectives
        Objectives it solves, the default first; empty for a heuristic (its own cost).
    options
        Options it takes beyond :data:`COMMON`, each with the values it accepts (``None``:
        any valid value).
    exact
        Whether it proves its answers (an exact method) or not (a heuristic).
    reports
        A heuristic's objective label in its result.
    """

    name: str
    problem: int
    summary: str
    runner: str
    objectives: tuple[str, ...] = ()
    options: Mapping[str, tuple[Any, ...] | None] = field(default_factory=dict)
    exact: bool = True
    reports: str | None = None


_P1_LABEL = {"start": ("greedy", "none", "astar", "ga"), "incumbents": None}
_P1_MILP = {
    "backend": None,
    "formulation": None,
    "start": ("greedy", "none", "label", "astar", "ga"),
    "warm": None,
    "incumbents": None,
}
_P2 = {"turning": None, "start": ("greedy", "astar", "ga"), "incumbents": None}
_GA = {
    "seed": None,
    "preference": None,
    "generations": None,
    "population": None,
    "on_generation": None,
}

METHODS: tuple[Method, ...] = (
    Method("label", 1, "label-setting: the exact front by Pareto labels",
           "solvers.labels.setting:run", P12_OBJECTIVES, _P1_LABEL),
    Method("milp", 1, "the MILP (Eq. 13) on a backend: ε-constraint, lexicographic or "
           "weighted", "solvers.milp.drivers:run", P12_OBJECTIVES, _P1_MILP),
    Method("label", 2, "label enumeration under turning over the Problem 1 relaxation",
           "solvers.turning.labels:run", P12_OBJECTIVES, {**_P2, "max_labels": None}),
    Method("milp", 2, "MILP enumeration under turning with no-good cuts",
           "solvers.turning.milp:run", P12_OBJECTIVES,
           {**_P2, "backend": None, "formulation": None, "max_sequences": None}),
    Method("label", 3, "label-setting on the all-fail flight (paths certain to arrive)",
           "solvers.reliability.certain_front:run", ("prob1",),
           {"reliability": None, "budget": None}),
    Method("outcome-label", 3, "label-setting over outcome distributions (dominance by "
           "transport of probability mass)", "solvers.reliability.probability_front:run",
           P3_OBJECTIVES, {"reliability": None, "budget": None}),
    Method("bnb", 3, "branch and bound over outcome distributions",
           "solvers.reliability.probability_front:run", P3_OBJECTIVES,
           {"reliability": None, "budget": None, "max_nodes": None}),
    Method("milp", 3, "the big-M MILP of the all-fail flight",
           "solvers.reliability.certain_front:run", ("prob1",),
           {"reliability": None, "budget": None, "backend": None}),
    Method("enumerate", 3, "every path within the budget, each probability by the checker",
           "solvers.reliability.probability_front:run", ("max-probability", "tradeoff"),
           {"reliability": None, "budget": None}),
    *(
        Method(name, problem, summary, "heuristics.run:run", (), options, False, reports)
        for problem in (1, 2)
        for name, summary, options, reports in (
            ("ga", "the paper's improved adaptive GA", _GA, "weighted"),
            ("ga-traditional", "the traditional GA it improves on", _GA, "weighted"),
            ("astar", "the paper's improved sparse A*", {"weights": None}, "astar"),
            ("astar-basic", "the basic A* it improves on", {}, "astar"),
        )
        for options in ([options] if problem == 1 else [{**options, "turning": None}])
    ),
)  # fmt: skip
"""Every method of every problem."""

CERTIFIERS: dict[tuple[int, str], tuple[str, str]] = {
    **{(p, o): ("label", "milp") for p in (1, 2) for o in P12_OBJECTIVES},
    (3, "prob1"): ("label", "outcome-label"),
    (3, "max-probability"): ("outcome-label", "bnb"),
    (3, "tradeoff"): ("outcome-label", "bnb"),
}
"""The two independent exact methods ``certify`` runs for each (problem, objective)."""

CERTIFY = "certify"

GA_METHODS = ("ga", "ga-traditional")
"""The methods whose preference α has a default (their cost is Eq. 14's)."""


def methods(problem: int) -> list[str]:
    """The method names of ``problem``, ``certify`` included, in the table's order."""
    names = [m.name for m in METHODS if m.problem == problem]
    exact = [n for n in names if find(problem, n).exact]
    return [*dict.fromkeys([*exact, CERTIFY, *names])]


def all_methods() -> list[str]:
    """Every method name of any problem (the CLI's ``--method`` choices)."""
    return [*dict.fromkeys(n for p in PROBLEMS for n in methods(p))]


def find(problem: int, name: str) -> Method:
    """The method ``name`` of ``problem``; :class:`OptionError` if there is none."""
    for m in METHODS:
        if m.problem == problem and m.name == name:
            return m
    raise OptionError("method", _no_such_method(problem, name))


def _no_such_method(problem: int, name: str) -> str:
    known = methods(problem)
    elsewhere = [p for p in PROBLEMS if name in methods(p)]
    if elsewhere and name not in known:
        where = " and ".join(f"Problem {p}" for p in elsewhere)
        return f"{name} solves {where} only (Problem {problem} takes {', '.join(known)})"
    return (
        f"unknown method {quote(name)} (Problem {problem} takes {', '.join(known)})"
        + did_you_mean(name, known)
    )


def default_method(problem: int, objective: str | None) -> str:
    """The method used when none is given: the first exact method of the objective."""
    for m in METHODS:
        if m.problem == problem and m.exact and (objective is None or objective in m.objectives):
            return m.name
    return methods(problem)[0]


def objectives_of(problem: int, method: str) -> tuple[str, ...]:
    """The objectives ``method`` solves in ``problem`` (``certify``: those with certifiers)."""
    if method == CERTIFY:
        return tuple(o for (p, o) in CERTIFIERS if p == problem)
    return find(problem, method).objectives


def options_of(problem: int, method: str, objective: str | None) -> dict[str, tuple | None]:
    """The options ``method`` takes for ``objective``, each with the values it accepts."""
    if method == CERTIFY:
        assert objective is not None
        a, b = (options_of(problem, m, objective) for m in CERTIFIERS[(problem, objective)])
        out: dict[str, tuple | None] = {}
        for name in (*a, *b):
            va, vb = a.get(name), b.get(name)
            if name in a and name in b and va is not None and vb is not None:
                out[name] = tuple(v for v in va if v in vb)
            else:
                out[name] = va if name in a and va is not None else vb
        return out
    m = find(problem, method)
    out = dict(m.options)
    if objective is not None and m.exact:
        out.update({name: None for name in OBJECTIVES[objective].needs})
    return out


def users(name: str) -> list[int]:
    """The problems with a method that takes option ``name`` (directly or by an objective)."""
    needing = {o.name for o in OBJECTIVES.values() if name in o.needs}
    return [
        p
        for p in PROBLEMS
        if any(m.problem == p and (name in m.options or needing & set(m.objectives))
               for m in METHODS)
    ]  # fmt: skip


def answer_of(objective: str) -> str:
    """What the answer to ``objective`` is (:data:`ANSWERS`); a heuristic's label: one point."""
    known = OBJECTIVES.get(objective)
    return "point" if known is None else known.answer


def certifiers(problem: int, objective: str) -> tuple[str, str]:
    """The two exact methods ``certify`` runs for ``objective`` of ``problem``."""
    return CERTIFIERS[(problem, objective)]
