"""What :func:`uavplan.solvers.certificates.verify.verify` checks of an answer beyond its paths: its
form (the objective's kind of answer, :data:`~uavplan.solvers.pipeline.registry.ANSWERS`), its
provers, and which of its claims only a second search can prove.

- A Pareto front (``pareto``, ``prob1``): corrections strictly increasing and each length
  shorter than the one before by more than the length tolerance (checked by
  :func:`uavplan.solvers.certificates.verify.verify` itself; :mod:`uavplan.solvers.front_order`).
- A trade-off (``tradeoff``): no point dominates another in (probability, corrections, length),
  the probabilities compared as their exact fractions and the lengths by the same order
  (a length within the tolerance of another's is no shorter).
- Every other objective, a heuristic's label among them: one point at most.
- The status is one its front allows: ``optimal`` and ``feasible`` only with a path,
  ``not_found`` only without.
- Every prover a point names is a method the solve ran: the method itself if it is exact, the
  two certifiers of ``certify``, none for a heuristic.

Then :func:`open_claims` lists what the paths cannot show: ``optimality`` (status ``optimal``:
the answer is complete and every point optimal; or the points a stopped solve proved) and
``infeasibility`` (status ``infeasible``). Without a re-solve these are *not checked*, and the
verdict says so.
"""

from __future__ import annotations

from fractions import Fraction
from typing import Any

from ..pipeline.registry import CERTIFY, answer_of, certifiers, find
from ..status import Status
from ..tolerance import strictly_shorter


def answer_failures(document: dict[str, Any]) -> list[str]:
    """Where the front is not the objective's kind of answer: a trade-off point dominated by
    another (probability by its exact fraction), a one-point objective with more."""
    front, objective = document["front"], document["solve"]["objective"]
    answer = answer_of(objective)
    if answer == "point" and len(front) > 1:
        return [f"front: {len(front)} points, yet {objective} answers with one"]
    if answer != "tradeoff":
        return []
    for a in front:
        for b in front:
            pa, pb = fraction(a), fraction(b)
            if a is b or pa is None or pb is None:
                continue
            shorter = strictly_shorter(b["length"], a["length"])
            if pa >= pb and a["corrections"] <= b["corrections"] and not shorter:
                return [
                    f"front: the point with {b['corrections']} corrections, {b['length']!r} m "
                    f"and p = {pb} is dominated by {a['corrections']}, {a['length']!r} m, "
                    f"p = {pa}"
                ]
    return []


def status_failures(document: dict[str, Any]) -> list[str]:
    """Where the status is not the one its front allows
    (:func:`~uavplan.solvers.status.solve_status`: ``optimal`` and ``feasible`` only with a
    path, ``not_found`` only without)."""
    status, front = document["status"], document["front"]
    if status in (Status.OPTIMAL.value, Status.FEASIBLE.value) and not front:
        return [f"status: {status}, yet the front holds no path"]
    if status == Status.NOT_FOUND.value and front:
        return [f"status: {status}, yet the front holds a path"]
    return []


def prover_failures(document: dict[str, Any]) -> list[str]:
    """Each point naming a prover the solve did not run (the solve runs its method if it is
    exact, both certifiers for ``certify``, no prover for a heuristic)."""
    solved = document["solve"]
    problem, method, objective = solved["problem"], solved["method"], solved["objective"]
    if method == CERTIFY:
        ran: tuple[str, ...] = certifiers(problem, objective)
    else:
        ran = (method,) if find(problem, method).exact else ()
    what = f"it ran {' and '.join(ran)}" if ran else f"{method} is a heuristic"
    fails = []
    for i, point in enumerate(document["front"], start=1):
        alien = [m for m in point["proved_by"] if m not in ran]
        if alien:
            fails.append(
                f"front point {i} ({point['corrections']} corrections): proved by "
                f"{', '.join(alien)}, which the solve did not run ({what})"
            )
    return fails


def form(document: dict[str, Any]) -> str:
    """What the front and the status were checked to be, in words."""
    front, objective = document["front"], document["solve"]["objective"]
    answer = answer_of(objective)
    if not front:
        shape = "no point"
    elif answer == "front":
        shape = (
            f"a Pareto front of {len(front)} point{'s' if len(front) > 1 else ''}, corrections "
            "strictly increasing and each length shorter than the one before by more than the "
            "length tolerance"
        )
    elif answer == "tradeoff":
        shape = f"{len(front)} points, none dominating another in probability, corrections, length"
    else:
        shape = f"one point, as {objective} answers"
    return f"{shape}; status {document['status']}, consistent with its points"


def open_claims(document: dict[str, Any]) -> list[tuple[str, str]]:
    """The claims only a second search can prove, each as (name, what it says)."""
    status, front = document["status"], document["front"]
    if status == Status.INFEASIBLE.value:
        return [("infeasibility", "no path exists")]
    if status == Status.OPTIMAL.value:
        return [("optimality", "the answer is complete and every point optimal")]
    proved = [p["corrections"] for p in front if p["status"] == Status.OPTIMAL.value]
    if proved:
        return [("optimality", f"of the points with {_counts(proved)} corrections")]
    return []


def _counts(counts: list[int]) -> str:
    return ", ".join(map(str, counts))


def fraction(point: dict[str, Any]) -> Fraction | None:
    text = point.get("probability_fraction")
    return None if text is None else Fraction(text)


__all__ = [
    "answer_failures",
    "form",
    "fraction",
    "open_claims",
    "prover_failures",
    "status_failures",
]
