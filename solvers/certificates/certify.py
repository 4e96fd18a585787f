"""One certify for every problem and objective: two independent exact methods must agree.

For a (problem, objective) the registry names two exact methods
(:data:`~uavplan.solvers.pipeline.registry.CERTIFIERS`); :func:`certify` runs the first, then the
second with the time that is left, and compares their answers with one rule (:func:`agree`): the
same status, and the same front under the package's one definition of a front
(:func:`~uavplan.solvers.front_order.same_front`): the same fewest corrections and, in Problem
3, the same exact probabilities, and at every point of either answer the same shortest length
to the package's tolerance (:func:`~uavplan.solvers.tolerance.same_length`). A difference
below the tolerance (a path a few ulps shorter through one more correction, which one method
keeps and the other does not) is never a disagreement.

* Both finished and agree: the answer, ``method="certify"``, proved by both.
* Both finished and disagree: :class:`CertificationError` -- one of them has a bug.
* One finished: its answer under its own name, proved by it alone; the status says why the
  other did not finish (``time_limit``; ``feasible`` or ``not_found`` for a work limit).
* Neither finished: the first answer that has points, under its method's name, with the same
  rule for the status.
"""

from __future__ import annotations

import dataclasses
import time
from collections.abc import Callable
from fractions import Fraction
from typing import Any

from ...model import Instance
from ..front_order import same_front
from ..pipeline.registry import certifiers
from ..pipeline.task import Task
from ..result import FrontPoint, Result
from ..status import Status, Stop, solve_status


class CertificationError(RuntimeError):
    """The two exact methods disagree: one of them has a bug."""


Runner = Callable[[Instance, Task], Result]


def certify(instance: Instance, task: Task, run: Runner) -> Result:
    """Run ``task``'s two certifying methods with ``run`` and combine them (module docstring).

    Raises
    ------
    CertificationError
        If both finish and their answers differ.
    """
    began = time.perf_counter()
    first_name, second_name = certifiers(task.problem, task.objective)
    say = task.say
    say(f"{first_name} ...")
    first = run(instance, task.for_method(first_name))
    say(f"{first_name} done in {first.runtime:.2f} s; {second_name} ...")
    left = None if task.time_limit is None else task.time_limit - (time.perf_counter() - began)
    if left is not None and left <= 0:
        second = _not_started(first, second_name)
    else:
        second = run(instance, _with_time(task.for_method(second_name), left))
    return combine(task, first, second, time.perf_counter() - began)


def _with_time(task: Task, left: float | None) -> Task:
    return dataclasses.replace(task, time_limit=left)


def _not_started(first: Result, method: str) -> Result:
    return Result(
        first.instance,
        method,
        first.objective,
        [],
        Status.TIME_LIMIT,
        0.0,
        reason="time limit reached before it started",
        problem=first.problem,
        turning=first.turning,
        reliability=first.reliability,
    )


def finished(result: Result) -> bool:
    """Whether a method ran to its end (its answer is proved, or proved empty)."""
    return result.status in (Status.OPTIMAL, Status.INFEASIBLE)


def values(points: list[FrontPoint]) -> list[tuple[int, float, Fraction | None]]:
    """What two answers must share: corrections, length and exact probability per point."""
    return [(p.corrections, p.length, p.report.exact_probability) for p in points]


def agree(a: Result, b: Result) -> bool:
    """Whether two finished answers are the same (module docstring)."""
    return a.status is b.status and same_values(values(a.front), values(b.front))


def same_values(
    va: list[tuple[int, float, Fraction | None]], vb: list[tuple[int, float, Fraction | None]]
) -> bool:
    """Whether two fronts' :func:`values` agree: the same front to the package's tolerance
    (:func:`~uavplan.solvers.front_order.same_front`)."""
    return same_front(va, vb)


def combine(task: Task, a: Result, b: Result, runtime: float) -> Result:
    """The certified answer from the two methods' answers (module docstring)."""
    stats = _stats(a, b)
    if finished(a) and finished(b):
        if not agree(a, b):
            raise CertificationError(
                f"{task.objective}: the {a.method} answer {_shown(a)} differs from the "
                f"{b.method} answer {_shown(b)}"
            )
        reason = None if a.status is Status.OPTIMAL else f"{a.reason}; {b.reason}"
        return _result(
            a, "certify", a.front, a.status, runtime, reason, stats, (a.method, b.method)
        )
    done = [r for r in (a, b) if finished(r)]
    shown = done[0] if done else (a if a.front or not b.front else b)
    unfinished = [r for r in (a, b) if not finished(r)]
    timed = any(r.status is Status.TIME_LIMIT for r in unfinished)
    status = solve_status(Stop.TIME_LIMIT if timed else Stop.WORK_LIMIT, bool(shown.front))
    reason = "; ".join(f"{r.method}: {r.reason}" for r in unfinished)
    if done:
        reason += f"; the answer is proved by {shown.method} alone"
    return _result(
        shown, shown.method, shown.front, status, runtime, reason, stats, (shown.method,)
    )


def _result(
    like: Result,
    method: str,
    front: list[FrontPoint],
    status: Status,
    runtime: float,
    reason: str | None,
    stats: dict[str, Any],
    provers: tuple[str, ...],
) -> Result:
    return Result(
        like.instance,
        method,
        like.objective,
        front,
        status,
        runtime,
        reason=reason,
        stats=stats,
        problem=like.problem,
        turning=like.turning,
        reliability=like.reliability,
        provers=provers,
    )


def _stats(a: Result, b: Result) -> dict[str, Any]:
    """Both methods' counters under their names; what both report alike, at the top."""
    shared = {k: v for k, v in a.stats.items() if k in b.stats and b.stats[k] == v}
    return {
        **shared,
        f"{a.method}_runtime_s": a.runtime,
        f"{b.method}_runtime_s": b.runtime,
        a.method: a.stats,
        b.method: b.stats,
    }


def _shown(result: Result) -> list[Any]:
    if result.status is Status.INFEASIBLE:
        return ["infeasible"]
    return [
        (k, round(L, 6), str(p)) if p is not None else (k, round(L, 6))
        for k, L, p in values(result.front)
    ]
