"""Reading an objective's answer off a complete (corrections, length) front.

Methods that compute the whole front (label-setting, Problem 2's enumerations) answer the
lexicographic and weighted objectives from it: ``min-corrections`` is its first point,
``min-length`` its last, and ``weighted`` the minimiser of Eq. 14
(:mod:`uavplan.solvers.milp.eq14`).
"""

from __future__ import annotations

from typing import TypeVar

from ...model import Instance
from ..milp.eq14 import Scored, weighted_choice

P = TypeVar("P", bound=Scored)


def choose(instance: Instance, front: list[P], objective: str, preference: float | None) -> list[P]:
    """The points of a complete front that answer ``objective``."""
    if not front or objective == "pareto":
        return front
    if objective == "min-corrections":
        return front[:1]
    if objective == "min-length":
        return front[-1:]
    if objective == "weighted":
        assert preference is not None
        return [weighted_choice(instance, front, preference)]
    raise ValueError(f"no answer to the {objective} objective on a front")
