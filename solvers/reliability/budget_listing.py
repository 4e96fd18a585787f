"""The same answers as the branch and bound by listing every path within a budget.

A second exact method for Problem 3's ``max-probability`` and ``tradeoff`` objectives, written
apart from :mod:`uavplan.solvers.reliability.outcome_search`: it lists every elementary path with at
most the budget's corrections whose all-success flight meets the limits (the paths of positive
probability), and takes each path's probability from the checker's own exact propagation.
Small budgets only.
"""

from __future__ import annotations

import math
import time
from fractions import Fraction

import numpy as np

from ...model import Instance, Reliability, success_probability
from ..labels.cost_to_go import CostToGo
from ..status import Stop
from .goal import Found, Goal, SearchResult, SearchStats


def enumerate_budget(
    instance: Instance,
    reliability: Reliability,
    budget: int,
    *,
    goal: str = "lexicographic",
    time_limit: float | None = None,
    max_paths: int = 200_000,
) -> SearchResult:
    """The same answers as :func:`branch_and_bound` by listing every path (small budgets).

    A depth-first listing of every elementary path with at most ``budget`` corrections that
    is feasible when every correction succeeds (the paths of positive probability), cut only
    where the Problem 1 cost to go shows no completion within the budget. Each path's
    probability comes from the checker's exact propagation
    (:func:`uavplan.model.reliability.success_probability`); nothing of the branch and bound's
    distributions or pruning is used. Stops, incomplete, after ``max_paths`` paths.
    """
    began = time.perf_counter()
    deadline = began + (math.inf if time_limit is None else time_limit)
    arcs, rule = instance.arcs, instance.rule
    C = CostToGo(instance, corrections=True)
    target = Goal(goal, [], Fraction(0))
    stats = SearchStats()
    stack: list[tuple[list[int], float, float, float]] = [([instance.start], 0.0, 0.0, 0.0)]
    reason = None
    while stack:
        if stats.arrivals >= max_paths or time.perf_counter() > deadline:
            reason = (
                f"path limit {max_paths} reached"
                if stats.arrivals >= max_paths
                else "time limit reached"
            )
            break
        rows, L, v, h = stack.pop()
        stats.nodes += 1
        s = arcs.out(rows[-1])
        for j, d in zip(arcs.heads[s].tolist(), arcs.lengths[s].tolist()):
            v1, h1 = rule.grow(v, d), rule.grow(h, d)
            if j == instance.end:
                if rule.allows_one(j, v1, h1):
                    path = rows + [j]
                    p = success_probability(instance, instance.ids_of(path), reliability)
                    stats.arrivals += 1
                    target.offer(Found(p, len(rows) - 1, L + d, tuple(path)))
                continue
            if j in rows or len(rows) > budget or not rule.allows_one(j, v1, h1):
                continue
            residual = h1 if rule.vertical[j] else v1
            if len(rows) + C(np.array([j]), np.array([residual]))[0] > budget:
                continue
            stack.append((rows + [j], L + d, *rule.correct_one(j, v1, h1)))
    stats.seconds = time.perf_counter() - began
    best = target.best_probability()
    if reason is None:
        stop = Stop.COMPLETE
    else:
        stop = Stop.WORK_LIMIT if stats.arrivals >= max_paths else Stop.TIME_LIMIT
    return SearchResult(target.points, stop, best if reason is None else Fraction(1), stats, reason)
