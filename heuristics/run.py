"""One entry point for the heuristics: ``run_heuristic(instance, method, ...)``."""

from __future__ import annotations

import time
from collections.abc import Callable

from ..model import Instance, Turning, reachability_issue
from ..solvers.pipeline.registry import METHODS, options_of
from ..solvers.pipeline.task import Task
from ..solvers.result import Result
from ..solvers.turning.zones import relaxation_of
from .astar import WEIGHT_ROWS, astar
from .ga import GENERATIONS, POPULATION, PREFERENCE, Generation, genetic_algorithm
from .result import HeuristicResult

#: The heuristics, by method name.
HEURISTICS = tuple(m.name for m in METHODS if m.problem == 1 and not m.exact)
#: Methods whose runs depend on the seed.
RANDOMISED = tuple(m for m in HEURISTICS if "seed" in options_of(1, m, None))


def run_heuristic(
    instance: Instance,
    method: str,
    *,
    seed: int = 0,
    preference: float = PREFERENCE,
    population: int = POPULATION,
    generations: int = GENERATIONS,
    weights: tuple[float, float, float] = WEIGHT_ROWS["length"],
    time_limit: float | None = None,
    on_generation: Callable[[Generation], None] | None = None,
    turning: Turning | None = None,
) -> HeuristicResult:
    """Run one heuristic on ``instance``.

    Parameters
    ----------
    method
        ``ga`` (improved adaptive GA), ``ga-traditional``, ``astar`` (improved sparse A*) or
        ``astar-basic``.
    seed, preference, population, generations, on_generation
        GA options (see :func:`~uavplan.heuristics.ga.genetic_algorithm`).
    weights
        (q1, q2, q3) of the improved sparse A*.
    time_limit
        Seconds.
    turning
        Problem 2's turning settings (``None``: Problem 1).

    Returns
    -------
    HeuristicResult
        The checked path (or the reason there is none).
    """
    if method not in HEURISTICS:
        raise ValueError(f"unknown heuristic {method!r} (expected one of {', '.join(HEURISTICS)})")
    began = time.perf_counter()
    legs = instance if turning is None else relaxation_of(instance, turning)
    issue = reachability_issue(legs, cores=legs is not instance)
    if issue is not None:
        took = time.perf_counter() - began
        return HeuristicResult(
            method, None, took, 0, reason=issue, infeasible=True, turning=turning
        )
    if method in RANDOMISED:
        return genetic_algorithm(
            instance,
            adaptive=method == "ga",
            preference=preference,
            population=population,
            generations=generations,
            seed=seed,
            time_limit=time_limit,
            on_generation=on_generation,
            turning=turning,
        )
    return astar(
        instance,
        improved=method == "astar",
        weights=weights,
        time_limit=time_limit,
        turning=turning,
    )


def run(instance: Instance, task: Task) -> Result:
    """A heuristic as a method of :func:`uavplan.solve` (Problems 1 and 2): its one path."""
    weights = task["weights"] if task["weights"] is not None else WEIGHT_ROWS["length"]
    heuristic = run_heuristic(
        instance,
        task.method,
        seed=task["seed"] or 0,
        preference=task["preference"] if task["preference"] is not None else PREFERENCE,
        population=task["population"] or POPULATION,
        generations=task["generations"] or GENERATIONS,
        weights=tuple(weights),  # type: ignore[arg-type]
        time_limit=task.time_limit,
        on_generation=task["on_generation"],
        turning=task.turning_for(instance),
    )
    return heuristic.to_result(instance, task.objective)
