"""Heuristic paths as incumbents for the exact solvers (warm starts and upper bounds)."""

from __future__ import annotations

from ..model import Instance, Turning
from ..solvers.pipeline.options import HEURISTIC_STARTS
from .astar import WEIGHT_ROWS, astar
from .ga import genetic_algorithm

#: Incumbent sources offered to the exact solvers (the ``start`` values that run a heuristic).
WARM_SOURCES = HEURISTIC_STARTS


def warm_paths(
    instance: Instance, source: str, seed: int = 0, *, turning: Turning | None = None
) -> list[list[int]]:
    """Feasible paths (point numbers, A to B) from a heuristic, each through the checker.

    They are meant as ``incumbents`` of :func:`uavplan.solve`: MILP incumbents and
    label-setting upper bounds.

    ``astar`` runs the improved sparse A* with every weight row of
    :data:`~uavplan.heuristics.astar.WEIGHT_ROWS`; ``ga`` runs the improved adaptive GA with
    its defaults and ``seed``. A run that finds nothing contributes nothing. With ``turning``
    the heuristics fly Problem 2 and their paths are feasible under it.
    """
    if source == "astar":
        runs = [astar(instance, weights=w, turning=turning) for w in WEIGHT_ROWS.values()]
    elif source == "ga":
        runs = [genetic_algorithm(instance, seed=seed, turning=turning)]
    else:
        raise ValueError(f"unknown source {source!r} (expected one of {', '.join(WARM_SOURCES)})")
    paths: list[list[int]] = []
    for run in runs:
        if run.point is not None and list(run.point.path) not in paths:
            paths.append(list(run.point.path))
    return paths
