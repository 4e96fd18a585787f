r"""Problem 3 by searching outcome distributions: the branch and bound, and the budget listing.

Objectives
    ``prob1`` (``outcome-label`` and ``bnb``): the front of the paths certain to arrive, with
    probability floor 1 -- exact methods beside :mod:`uavplan.solvers.reliability.certain_front`;
    ``outcome-label`` is the one ``certify`` runs with it.

    ``max-probability``: for a budget K (default: the fewest corrections of any path), the
    largest probability of reaching B over paths with at most K corrections, then the fewest
    corrections, then the shortest length: one entry. By label-setting over outcome
    distributions (``outcome-label``, :mod:`uavplan.solvers.reliability.outcome_labels`), by the
    branch and bound over them (``bnb``, :mod:`uavplan.solvers.reliability.outcome_search`) or by
    listing every path within the budget (``enumerate``,
    :mod:`uavplan.solvers.reliability.budget_listing`, small budgets).

    ``tradeoff``: every non-dominated (probability, corrections, length) value over the paths
    with at most K corrections, a length dominated unless shorter by more than the package's
    tolerance (:mod:`uavplan.solvers.front_order`); by default K is the cheapest
    probability-1 budget, so the front runs from the fewest possible corrections to
    certainty. Same two methods.
"""

from __future__ import annotations

from fractions import Fraction
from typing import Any

from ...model import Instance
from ..front_order import front_of
from ..pipeline.task import Task
from ..result import Result
from ..status import Stop
from .budget_listing import enumerate_budget
from .certain_front import certain_reason
from .goal import Found, SearchResult
from .outcome_labels import outcome_labels
from .outcome_search import branch_and_bound
from .result import Answer


def run(instance: Instance, task: Task) -> Result:
    """``outcome-label``, ``bnb`` or ``enumerate`` as a method of :func:`uavplan.solve`
    (Problem 3)."""
    answer = Answer.start(instance, task)
    early = answer.no_problem1_path()
    if early is not None:
        return early
    if task.objective == "prob1":
        return _certain(answer)
    budget, fewest = _budget(answer), answer.baseline.fewest
    assert fewest is not None
    if budget < fewest:
        reason = f"no path has at most {budget} corrections: the fewest possible is {fewest}"
        return answer.result([], Stop.COMPLETE, reason)
    goal = "lexicographic" if task.objective == "max-probability" else "front"
    spent = (
        f"at most {budget} corrections"
        if budget < instance.n - 2
        else f"any number of corrections (the budget {budget} allows all {instance.n - 2})"
    )
    task.say(f"{task.method}: {task.objective} with {spent} ...")
    rel = answer.reliability
    if task.method == "outcome-label":
        raw = outcome_labels(
            instance, rel, budget, goal=goal, incumbents=answer.baseline.found(),
            time_limit=task.time_limit,
        )  # fmt: skip
    elif task.method == "bnb":
        raw = branch_and_bound(
            instance, rel, budget, goal=goal, incumbents=answer.baseline.found(),
            time_limit=task.time_limit, max_nodes=task["max_nodes"],
        )  # fmt: skip
    else:
        raw = enumerate_budget(instance, rel, budget, goal=goal, time_limit=task.time_limit)
    task.say(f"{task.method}: {raw.stats.nodes} nodes in {raw.stats.seconds:.2f} s")
    answer.stats.update(_search_stats(raw))
    found = _front(raw.points) if goal == "front" else raw.points
    front = [
        answer.point(
            f, raw.complete, probability_bound=f.probability if raw.complete else raw.bound
        )
        for f in found
    ]
    return answer.result(front, raw.stop, raw.reason)


def _budget(answer: Answer) -> int:
    """The budget K: given, or the objective's default (module docstring)."""
    budget = answer.task["budget"]
    if budget is None and answer.task.objective == "max-probability":
        budget = answer.baseline.fewest
    elif budget is None:
        budget, answer.stats["budget_rule"] = answer.baseline.tradeoff_budget()
    answer.stats["budget"] = budget
    assert budget is not None
    return int(budget)


def _certain(answer: Answer) -> Result:
    """``prob1`` by the branch and bound or the label-setting with probability floor 1."""
    task = answer.task
    task.say(f"{task.method}: probability-1 front ...")
    if task.method == "outcome-label":
        raw = outcome_labels(
            answer.instance, answer.reliability, task["budget"], goal="front",
            floor=Fraction(1), time_limit=task.time_limit,
        )  # fmt: skip
    else:
        raw = branch_and_bound(
            answer.instance, answer.reliability, task["budget"], goal="front",
            floor=Fraction(1), time_limit=task.time_limit, max_nodes=task["max_nodes"],
        )  # fmt: skip
    answer.stats.update(nodes=raw.stats.nodes, pruned=raw.stats.pruned, seconds=raw.stats.seconds)
    front = [
        answer.point(f, raw.complete, probability_bound=Fraction(1), lower_bound=True)
        for f in _front(raw.points)
    ]
    reason = raw.reason
    if raw.complete and not front:
        reason = certain_reason(answer.reliability, task["budget"])
    return answer.result(front, raw.stop, reason)


def _front(points: list[Found]) -> list[Found]:
    """The front of a search's points under the package's one definition
    (:mod:`.front_order`): the searches keep every exactly non-dominated point, and a point
    a few ulps shorter but with one more correction or less probability is none."""
    return front_of(points, lambda f: (f.corrections, f.length, f.probability))


def _search_stats(raw: SearchResult) -> dict[str, Any]:
    return {
        "nodes": raw.stats.nodes,
        "pruned": raw.stats.pruned,
        "arrivals": raw.stats.arrivals,
        "seconds": raw.stats.seconds,
        "complete": raw.complete,
        "probability_bound": float(raw.bound),
    }
