"""The status vocabulary, end to end: of a front point, of a whole solve, of one MILP solve.

Every method, backend and report speaks these enums; nothing is decided by matching the text
of a message.

One rule maps how a search ended (:class:`Stop`) and whether it found paths to the status of
its answer (:func:`solve_status`):

==============  ====================  =====================
search ended    with paths            without
==============  ====================  =====================
complete        ``OPTIMAL``           ``INFEASIBLE``
time limit      ``TIME_LIMIT``        ``TIME_LIMIT``
work limit      ``FEASIBLE``          ``NOT_FOUND``
==============  ====================  =====================

A front point is ``OPTIMAL`` when its method proved it, and ``FEASIBLE`` otherwise, whatever
the problem and the method (:func:`point_status`). A heuristic's answer is ``FEASIBLE`` (or
``NOT_FOUND``): it proves nothing.

``INTERRUPTED`` is the status of a front that SIGINT or SIGTERM cut short: the points proved
before the signal, each optimal at its number of corrections, the front itself unfinished. No
method returns it; the command line gives it to what a sweep reported
(:class:`~uavplan.solvers.step.Step`) when the signal came.
"""

from __future__ import annotations

from enum import Enum


class Status(str, Enum):
    """Status of a front point, of a whole solve, or of one MILP solve."""

    OPTIMAL = "optimal"
    FEASIBLE = "feasible"
    TIME_LIMIT = "time_limit"
    INFEASIBLE = "infeasible"
    NOT_FOUND = "not_found"
    INTERRUPTED = "interrupted"


class Stop(Enum):
    """How a search ended: it ran to its end, or a time or work limit stopped it."""

    COMPLETE = "complete"
    TIME_LIMIT = "time limit reached"
    WORK_LIMIT = "work limit reached"

    @property
    def complete(self) -> bool:
        """Whether the search ran to its end (its answer is proved)."""
        return self is Stop.COMPLETE


def solve_status(stop: Stop, found: bool) -> Status:
    """The status of an answer from how its search ended and whether it found a path."""
    if stop is Stop.COMPLETE:
        return Status.OPTIMAL if found else Status.INFEASIBLE
    if stop is Stop.TIME_LIMIT:
        return Status.TIME_LIMIT
    return Status.FEASIBLE if found else Status.NOT_FOUND


def point_status(proved: bool) -> Status:
    """The status of a front point: ``OPTIMAL`` if proved by its method, else ``FEASIBLE``."""
    return Status.OPTIMAL if proved else Status.FEASIBLE
