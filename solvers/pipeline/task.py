"""One validated call of :func:`uavplan.solve`: the registry's table applied to given options.

:func:`make_task` checks a call against :mod:`uavplan.solvers.pipeline.registry` and fills the
defaults of every option the method takes; a :class:`Task` is what a method's runner receives.
Validation is strict: an option that does not apply to the chosen problem, method and objective, or
a value out of range, is an :class:`~uavplan.model.option_error.OptionError` naming the option,
in the words the CLI repeats after its flag.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Any

from ...model import Instance, Reliability, Turning
from ...model.option_error import OptionError, only_for_problem
from ...model.quoting import quote
from ...model.reliability import default_reliability
from ...model.turning import default_turning
from .accepts import did_you_mean
from .options import GA_PREFERENCE, OPTIONS
from .registry import (
    CERTIFY,
    COMMON,
    GA_METHODS,
    METHODS,
    OBJECTIVES,
    P3_OBJECTIVES,
    P12_OBJECTIVES,
    PROBLEMS,
    default_method,
    find,
    methods,
    objectives_of,
    options_of,
    users,
)


@dataclass(frozen=True)
class Task:
    """One validated call of :func:`uavplan.solve`.

    ``options`` holds every option the method takes: the given values, and the defaults of
    those not given (``None`` where the method computes its own).
    """

    problem: int
    method: str
    objective: str
    options: Mapping[str, Any]
    time_limit: float | None = None

    def __getitem__(self, name: str) -> Any:
        return self.options.get(name)

    def with_options(self, **changes: Any) -> Task:
        """The same task with some options changed."""
        return dataclasses.replace(self, options={**self.options, **changes})

    def for_method(self, method: str) -> Task:
        """The task one of ``certify``'s methods runs: its own options, with its defaults."""
        takes = options_of(self.problem, method, self.objective)
        given = {k: v for k, v in self.options.items() if k in takes or k in COMMON}
        return make_task(self.problem, method, self.objective, **given, time_limit=self.time_limit)

    def turning_for(self, instance: Instance) -> Turning | None:
        """Problem 2's turning settings (the instance's default if none was given)."""
        if self.problem != 2:
            return None
        given = self.options.get("turning")
        return given if given is not None else default_turning(instance)

    def reliability_for(self, instance: Instance) -> Reliability | None:
        """Problem 3's correction model (the instance's if none was given)."""
        if self.problem != 3:
            return None
        given = self.options.get("reliability")
        return given if given is not None else default_reliability(instance)

    @property
    def say(self) -> Callable[[str], None]:
        """The progress callable (a silent one if none was given)."""
        progress = self.options.get("progress")
        return progress if progress is not None else _silent


def _silent(_message: str) -> None:
    pass


def make_task(
    problem: int = 1, method: str | None = None, objective: str | None = None, **given: Any
) -> Task:
    """Validate a call of :func:`uavplan.solve` against the table and fill its defaults.

    ``given`` holds the options passed (an option whose value is ``None`` counts as not
    given), ``time_limit`` among them.

    Raises
    ------
    OptionError
        For an unknown problem, method or objective, an option the method does not take, a
        value out of range, or a missing option the objective needs.
    """
    if problem not in PROBLEMS:
        raise OptionError("problem", f"expected 1, 2 or 3, got {quote(problem)}")
    given = {k: v for k, v in given.items() if v is not None}
    unknown = [k for k in given if k not in OPTIONS]
    if unknown:
        raise OptionError(unknown[0], "no such option" + did_you_mean(unknown[0], [*OPTIONS]))
    objective = _objective(problem, method, objective)
    method = default_method(problem, objective) if method is None else method
    if method != CERTIFY:
        find(problem, method)
    if objective is None:
        objective = _default_objective(problem, method)
    takes = options_of(problem, method, objective)
    for name, value in given.items():
        _accept(problem, method, objective, takes, name, value)
    exact = method == CERTIFY or find(problem, method).exact
    for name in OBJECTIVES[objective].needs if exact and objective else ():
        if name not in given:
            raise OptionError(name, f"the {objective} objective needs it: {OPTIONS[name].summary}")
    options = {
        name: given.get(name, OPTIONS[name].default)
        for name in takes
        if name in given or OPTIONS[name].default is not None
    }
    if "preference" in takes and "preference" not in given and method in GA_METHODS:
        options["preference"] = GA_PREFERENCE
    options["progress"] = given.get("progress")
    options["on_step"] = given.get("on_step")
    return Task(problem, method, objective or "", options, given.get("time_limit"))


def _objective(problem: int, method: str | None, objective: str | None) -> str | None:
    if objective is None:
        return None
    if objective not in OBJECTIVES:
        raise OptionError(
            "objective",
            f"unknown objective {quote(objective)}" + did_you_mean(objective, [*OBJECTIVES]),
        )
    allowed = P3_OBJECTIVES if problem == 3 else P12_OBJECTIVES
    if objective not in allowed:
        where = "Problem 3" if objective in P3_OBJECTIVES else "Problems 1 and 2"
        raise OptionError(
            "objective",
            f"{objective} is an objective of {where} only (Problem {problem} takes "
            f"{', '.join(allowed)})",
        )
    if method is not None and method != CERTIFY and not find(problem, method).exact:
        raise OptionError("objective", "the heuristics have their own cost; give no objective")
    if method is not None and objective not in objectives_of(problem, method):
        raise OptionError(
            "method",
            f"{method} does not solve the {objective} objective (use "
            f"{', '.join(m for m in methods(problem) if objective in objectives_of(problem, m))})",
        )
    return objective


def _default_objective(problem: int, method: str) -> str | None:
    if method != CERTIFY and not find(problem, method).exact:
        return find(problem, method).reports
    return objectives_of(problem, method)[0]


def _accept(
    problem: int,
    method: str,
    objective: str | None,
    takes: Mapping[str, tuple[Any, ...] | None],
    name: str,
    value: Any,
) -> None:
    """Refuse an option the method does not take, or a value it does not accept."""
    if name not in takes and name not in COMMON:
        raise OptionError(name, _not_taken(problem, method, name))
    why = OPTIONS[name].refuse(value)
    allowed = takes.get(name)
    if why is None and allowed is not None and value not in allowed:
        why = (
            f"method {method} of Problem {problem} takes {', '.join(map(str, allowed))}, "
            f"got {quote(value)}"
        )
    if why is not None:
        raise OptionError(name, why)


def _not_taken(problem: int, method: str, name: str) -> str:
    """Why ``method`` of ``problem`` does not take option ``name``: the usage error's words."""
    where = users(name)
    if problem not in where:
        if len(where) == 1:
            return only_for_problem(where[0])
        return f"not used by Problem {problem}'s methods"
    mine = [m for m in METHODS if m.problem == problem]
    heuristics = [m.name for m in mine if not m.exact and name in m.options]
    needing = [o.name for o in OBJECTIVES.values() if name in o.needs]
    by = f"method {' or '.join(heuristics)}" if heuristics else ""
    if needing:
        objective = f"the {' or '.join(needing)} objective"
        return f"only used with {objective}" + (f" or by {by}" if by else "")
    if heuristics and not any(name in m.options for m in mine if m.exact):
        return f"only used by {by}"
    takers = [m.name for m in mine if name in m.options]
    return f"not used by method {method} (used by {', '.join(takers)})"
