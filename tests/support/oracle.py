"""The one brute-force oracle of the suite: every path, checked by the checker, no bounds.

Exact methods are tested against it on instances small enough to list every elementary path.
It uses nothing of the solvers but the length order every front is defined by
(:func:`~uavplan.solvers.tolerance.strictly_shorter`): a depth-first listing over every point
(not the candidate arcs), a prefix kept iff the checker accepts each of its arrivals, and the
checker's verdict, length and exact probability (by enumerating every outcome) for each
complete path.
"""

from __future__ import annotations

import math
from fractions import Fraction

from uavplan.model import CheckReport, Instance, Reliability, Turning, check, enumerate_outcomes
from uavplan.solvers.tolerance import strictly_shorter


def _arrivals_ok(report: CheckReport) -> bool:
    return all(not leg.violation for leg in report.legs)


def every_path(instance: Instance, turning: Turning | None = None) -> list[CheckReport]:
    """The checker's reports of every feasible elementary A-B path (flown under ``turning``
    when given, as Problem 2)."""
    problem = 1 if turning is None else 2
    middle = [r for r in range(instance.n) if r not in (instance.start, instance.end)]
    found, stack = [], [[instance.start]]
    while stack:
        rows = stack.pop()
        report = check(instance, instance.ids_of([*rows, instance.end]), problem, turning)
        if report.feasible:
            found.append(report)
        for j in middle:
            if j not in rows:
                prefix = check(instance, instance.ids_of([*rows, j]), problem, turning)
                if _arrivals_ok(prefix):
                    stack.append([*rows, j])
    return found


def pareto(values: list[tuple[int, float]]) -> list[tuple[int, float]]:
    """The (corrections, length) front: each point strictly shorter, by more than the
    package's length tolerance, than every point with fewer corrections."""
    front, shortest = [], math.inf
    for k, length in sorted(values):
        if strictly_shorter(length, shortest):
            front.append((k, length))
            shortest = length
    return front


def front(instance: Instance, turning: Turning | None = None) -> list[tuple[int, float]]:
    """The exact Problem 1 (or, with ``turning``, Problem 2) front."""
    return pareto([(r.corrections, r.length) for r in every_path(instance, turning)])


def outcomes(instance: Instance, reliability: Reliability) -> list[tuple[Fraction, int, float]]:
    """(exact probability, corrections, length) of every path with positive probability."""
    return [
        (enumerate_outcomes(instance, list(r.path), reliability), r.corrections, r.length)
        for r in every_path(instance)
    ]


def certain_front(instance: Instance, reliability: Reliability) -> list[tuple[int, float]]:
    """The front of the paths that reach B with probability 1."""
    return pareto([(k, L) for p, k, L in outcomes(instance, reliability) if p == 1])


def most_probable(
    values: list[tuple[Fraction, int, float]], budget: int
) -> tuple[Fraction, int, float] | None:
    """The largest probability within ``budget`` corrections, then fewest, then shortest."""
    inside = [v for v in values if v[1] <= budget]
    return max(inside, key=lambda v: (v[0], -v[1], -v[2])) if inside else None


def tradeoff(
    values: list[tuple[Fraction, int, float]], budget: int
) -> list[tuple[Fraction, int, float]]:
    """Every non-dominated (probability, corrections, length) within ``budget``: in order of
    (corrections, -probability, length), each kept iff strictly shorter, by more than the
    package's length tolerance, than every kept one of at most its corrections and at least
    its probability."""
    kept: list[tuple[Fraction, int, float]] = []
    for v in sorted(set(values), key=lambda v: (v[1], -v[0], v[2])):
        if v[1] <= budget and all(
            strictly_shorter(v[2], b[2]) for b in kept if b[0] >= v[0] and b[1] <= v[1]
        ):
            kept.append(v)
    return kept
