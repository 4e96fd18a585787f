r"""Problem 3's ``prob1`` objective by label-setting or the MILP: the paths certain to arrive.

By the monotonicity theorem of :mod:`uavplan.model.reliability` (p < 1) the paths that reach
B with probability 1 are exactly those feasible when every unreliable correction fails,
leaving ``min(error, cap)``: a deterministic flight. ``label`` solves it by label-setting with
a second residual (:func:`~uavplan.solvers.labels.setting.label_front` with ``failure_cap``),
``milp`` by the big-M MILP of that flight on any backend, with a leftover variable and a binary
per unreliable point for the cap (:func:`~uavplan.solvers.milp.drivers.milp_front` with
``failure_cap``). The branch and bound with probability floor 1 is the third method
(:mod:`uavplan.solvers.reliability.probability_front`). Each point reports the Problem 1 optimum at
its budget as ``lower_bound``: what certainty costs in metres.

The MILP's sweep reports its steps (``on_step``, :class:`~uavplan.solvers.step.Step`) with
the points proved so far as Problem 3 points: each through the Problem 3 checker, its exact
probability 1 confirmed.
"""

from __future__ import annotations

import dataclasses
from fractions import Fraction

from ...model import Instance, Reliability
from ..labels.setting import label_front
from ..milp.drivers import milp_front
from ..pipeline.task import Task
from ..result import FrontPoint, Result
from ..status import Status, Stop
from ..step import OnStep, Step
from .goal import Found
from .result import Answer


def certain_reason(reliability: Reliability, budget: int | None) -> str:
    """Why there is no path certain to arrive."""
    reason = (
        "no path reaches B with probability 1: none stays feasible when every unreliable "
        f"correction fails and leaves min(error, {reliability.cap:g})"
    )
    return reason if budget is None else reason + f" (with at most {budget} corrections)"


def run(instance: Instance, task: Task) -> Result:
    """``prob1`` by ``label`` or ``milp`` as a method of :func:`uavplan.solve` (Problem 3)."""
    answer = Answer.start(instance, task)
    early = answer.no_problem1_path()
    if early is not None:
        return early
    task.say(f"{task.method}: probability-1 front ...")
    by = _by_labels if task.method == "label" else _by_milp
    found, stop, reason = by(answer)
    front = [
        answer.point(f, stop.complete, probability_bound=Fraction(1), lower_bound=True)
        for f in sorted(found, key=lambda f: f.corrections)
    ]
    if stop.complete and not front:
        reason = certain_reason(answer.reliability, task["budget"])
    return answer.result(front, stop, reason)


def _by_labels(answer: Answer) -> tuple[list[Found], Stop, str | None]:
    raw = label_front(
        answer.instance,
        failure_cap=answer.reliability.failure_cap,
        max_corrections=answer.task["budget"],
        time_limit=answer.task.time_limit,
    )
    answer.stats.update(labels=raw.stats.labels, rounds=raw.stats.rounds)
    found = [Found(Fraction(1), k, L, tuple(rows)) for k, L, rows in raw.points]
    if raw.complete:
        return found, Stop.COMPLETE, None
    return found, Stop.TIME_LIMIT, "time limit reached"


def _by_milp(answer: Answer) -> tuple[list[Found], Stop, str | None]:
    instance, task, budget = answer.instance, answer.task, answer.task["budget"]
    milp = milp_front(
        instance,
        "pareto",
        backend=task["backend"],
        formulation="big-m",
        start="greedy",
        warm="cutoff",
        time_limit=task.time_limit,
        progress=task["progress"],
        failure_cap=answer.reliability.failure_cap,
        on_step=None if task["on_step"] is None else _certain_steps(answer, task["on_step"]),
    )
    answer.stats.update(backend=task["backend"], solves=len(milp.stats.get("solves", [])))
    found = [
        Found(Fraction(1), p.corrections, p.length, tuple(instance.row_of(i) for i in p.path))
        for p in milp.front
        if budget is None or p.corrections <= budget
    ]
    if milp.status in (Status.OPTIMAL, Status.INFEASIBLE):
        return found, Stop.COMPLETE, None
    return found, Stop.TIME_LIMIT, milp.reason or "time limit reached"


def _certain_steps(answer: Answer, on_step: OnStep) -> OnStep:
    """``on_step`` given the sweep's steps with their points as Problem 3 points (each
    checked once, within the budget)."""
    instance, budget = answer.instance, answer.task["budget"]
    checked: dict[tuple[int, ...], FrontPoint] = {}

    def certain(point: FrontPoint) -> FrontPoint:
        if point.path not in checked:
            rows = tuple(instance.row_of(i) for i in point.path)
            found = Found(Fraction(1), point.corrections, point.length, rows)
            checked[point.path] = answer.point(
                found, True, probability_bound=Fraction(1), lower_bound=True
            )
        return checked[point.path]

    def step(s: Step) -> None:
        kept = [certain(p) for p in s.points if budget is None or p.corrections <= budget]
        on_step(dataclasses.replace(s, points=tuple(kept)))

    return step
