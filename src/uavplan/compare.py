"""Heuristics against the exact front: gaps per run, and the methods x seeds table.

Gaps of a heuristic point (k corrections, length L) against the exact front
    * ``gap`` -- to the exact optimum with the same budget: ``(L - L*(k)) / L*(k)``, with
      ``L*(k)`` the shortest feasible length with at most k corrections (the front point with
      the most corrections not above k);
    * ``extra_corrections`` -- ``k - k_min``, corrections above the fewest possible;
    * ``weighted_gap`` -- ``(F - F*) / F*`` for the Eq. 14 value F at the preference α, F* the
      smallest F over the front (every minimiser of F is a front point).

With ``turning`` (Problem 2) the heuristics fly their legs under it and are measured against
the certified Problem 2 front (label enumeration); lengths are flown lengths.

A heuristic with fewer corrections than the front's fewest, or shorter than ``L*(k)`` beyond
the exact methods' tolerance, would contradict the proved front: :func:`gaps` raises
:class:`~uavplan.solvers.CertificationError` (one of the methods has a bug).
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from .heuristics import WEIGHT_ROWS, HeuristicResult, run_heuristic
from .model import Instance, Turning
from .model.option_error import OptionError
from .model.quoting import quote
from .run_done import OnRun, RunDone
from .solvers import CertificationError, FrontPoint, Result, eq14_weights, same_length, solve
from .solvers.pipeline.options import (
    COMMAND_OPTIONS,
    GA_GENERATIONS,
    GA_POPULATION,
    GA_PREFERENCE,
    OPTIONS,
)
from .solvers.pipeline.registry import METHODS, options_of
from .solvers.tolerance import strictly_shorter

if TYPE_CHECKING:
    import pandas as pd


@dataclass(frozen=True)
class Gaps:
    """Gaps of one heuristic point to the exact front (see the module docstring)."""

    exact_length: float
    gap: float
    extra_corrections: int
    weighted_gap: float


def gaps(
    instance: Instance, point: FrontPoint, front: Sequence[FrontPoint], preference: float
) -> Gaps:
    """Measure ``point`` against the exact ``front`` (sorted by corrections).

    Raises
    ------
    CertificationError
        If the point beats the exact front: a bug in the heuristic or in the exact method.
    """
    if not front:
        raise CertificationError(
            "a heuristic found a feasible path where the exact method proved there is none"
        )
    within = [p for p in front if p.corrections <= point.corrections]
    if not within:
        raise CertificationError(
            f"a heuristic path with {point.corrections} corrections beats the exact fewest, "
            f"{front[0].corrections}"
        )
    exact = min(p.length for p in within)
    if strictly_shorter(point.length, exact):
        raise CertificationError(
            f"a heuristic path of {point.length} m with {point.corrections} corrections is "
            f"shorter than the exact optimum {exact} m"
        )
    wl, wk = eq14_weights(instance, preference)
    best = min(wl * p.length + wk * p.corrections for p in front)
    value = wl * point.length + wk * point.corrections
    return Gaps(
        exact,
        max(point.length - exact, 0.0) / exact,
        point.corrections - front[0].corrections,
        max(value - best, 0.0) / best,
    )


@dataclass(frozen=True)
class Entry:
    """One method of a comparison: a label for the table and how to run it."""

    label: str
    method: str
    weights: tuple[float, float, float] = WEIGHT_ROWS["length"]


def default_entries() -> list[Entry]:
    """Every heuristic of the registry, the improved A* once with each weight row of
    :data:`WEIGHT_ROWS` (both GAs, the improved A* by row, the basic A*)."""
    entries = []
    for m in METHODS:
        if m.problem != 1 or m.exact:
            continue
        if "weights" in m.options:
            entries += [Entry(f"{m.name} ({row})", m.name, w) for row, w in WEIGHT_ROWS.items()]
        else:
            entries.append(Entry(m.name, m.name))
    return entries


def compare(
    instance: Instance,
    *,
    seeds: int = 10,
    entries: Sequence[Entry] | None = None,
    preference: float = GA_PREFERENCE,
    generations: int = GA_GENERATIONS,
    population: int = GA_POPULATION,
    exact: Result | None = None,
    progress: Callable[[str], None] | None = None,
    turning: Turning | None = None,
    on_run: OnRun | None = None,
) -> tuple[pd.DataFrame, Result]:
    """Run every entry (randomised ones once per seed 0..seeds-1) and measure the gaps.

    With ``turning`` everything is Problem 2, flown under it. ``on_run`` receives a
    :class:`~uavplan.run_done.RunDone` as each run ends.

    Returns
    -------
    runs, exact
        One row per run (``method, seed, found, corrections, length, exact_length, gap,
        extra_corrections, weighted_gap, at_optimum, runtime_s, iterations, path``) and the
        exact front (label-setting, or label enumeration for Problem 2) it is measured
        against.

    Examples
    --------
    >>> import uavplan
    >>> runs, exact = uavplan.compare(uavplan.load("dataset2"), seeds=2, generations=20)
    >>> sorted(set(runs["method"]))
    ['astar (corrections)', 'astar (length)', 'astar-basic', 'ga', 'ga-traditional']
    >>> bool((runs["gap"] >= 0).all()), exact.front[0].corrections
    (True, 12)
    """
    entries = list(entries or default_entries())
    _refuse(seeds, entries, preference, generations, population, turning)
    say = progress or (lambda _msg: None)
    problem = 1 if turning is None else 2
    exact = exact or solve(instance, "label", problem=problem, turning=turning)
    rows: list[dict[str, Any]] = []
    plan = [
        (entry, seed)
        for entry in entries
        for seed in (range(seeds) if "seed" in options_of(problem, entry.method, None) else [None])
    ]
    for done, (entry, seed) in enumerate(plan, 1):
        began = time.perf_counter()
        res = run_heuristic(
            instance,
            entry.method,
            seed=seed or 0,
            preference=preference,
            generations=generations,
            population=population,
            weights=entry.weights,
            turning=turning,
        )
        run = entry.label if seed is None else f"{entry.label} seed {seed}"
        took = time.perf_counter() - began
        say(f"{run}: {_said(res)} in {took:.2f} s")
        rows.append(_row(instance, entry.label, seed, res, exact, preference))
        if on_run is not None:
            on_run(RunDone(done, len(plan), run, took))
    import pandas as pd  # imported on first use: a plain solve needs none

    return pd.DataFrame(rows), exact


def _refuse(
    seeds: Any,
    entries: list[Entry],
    preference: Any,
    generations: Any,
    population: Any,
    turning: Any,
) -> None:
    """Refuse what :func:`compare` cannot run, with the registry's words (OptionError)."""
    why = COMMAND_OPTIONS["seeds"].refuse(seeds)
    if why is not None:
        raise OptionError("seeds", why)
    heuristics = [m.name for m in METHODS if m.problem == 1 and not m.exact]
    for entry in entries:
        if entry.method not in heuristics:
            raise OptionError("entries", f"unknown heuristic {quote(entry.method)}")
    for name, value in (
        ("preference", preference),
        ("generations", generations),
        ("population", population),
        ("turning", turning),
    ):
        why = None if value is None else OPTIONS[name].refuse(value)
        if why is not None:
            raise OptionError(name, why)


def _said(res: HeuristicResult) -> str:
    p = res.point
    return "no path" if p is None else f"{p.corrections} corrections, {p.length:.1f} m"


def _row(
    instance: Instance,
    label: str,
    seed: int | None,
    res: HeuristicResult,
    exact: Result,
    preference: float,
) -> dict[str, Any]:
    row: dict[str, Any] = {
        "method": label,
        "seed": "" if seed is None else seed,
        "found": res.point is not None,
        "corrections": math.nan,
        "length": math.nan,
        "exact_length": math.nan,
        "gap": math.nan,
        "extra_corrections": math.nan,
        "weighted_gap": math.nan,
        "at_optimum": False,
        "runtime_s": res.runtime,
        "iterations": res.iterations,
        "path": "",
    }
    if res.point is not None and exact.front:
        g = gaps(instance, res.point, exact.front, preference)
        row.update(
            corrections=res.point.corrections,
            length=res.point.length,
            exact_length=g.exact_length,
            gap=g.gap,
            extra_corrections=g.extra_corrections,
            weighted_gap=g.weighted_gap,
            at_optimum=same_length(res.point.length, g.exact_length),
            path="-".join(map(str, res.point.path)),
        )
    return row


RUN_COUNTS = ("corrections", "extra_corrections", "iterations")
"""Columns of the runs that count something: integers, or ``None`` where no path was found."""


def run_records(runs: pd.DataFrame) -> list[dict[str, Any]]:
    """The rows of :func:`compare`'s runs, typed as ``uavplan solve --json`` types a front.

    ``seed`` is an int, or ``None`` for a method without one; ``path`` a list of point numbers,
    or ``None`` when the run found none; the counts of :data:`RUN_COUNTS` ints or ``None``;
    ``found`` and ``at_optimum`` bools; every other number a float, ``None`` for not a number.
    (The table itself keeps the CSV's spelling: an empty seed, a path joined by ``-``.)
    """
    out = []
    for row in runs.to_dict(orient="records"):
        rec: dict[str, Any] = {}
        for key, value in row.items():
            missing = value == "" or (isinstance(value, float) and math.isnan(value))
            if missing:
                rec[key] = None
            elif key == "path":
                rec[key] = [int(p) for p in str(value).split("-")]
            elif key == "seed" or key in RUN_COUNTS:
                rec[key] = int(value)
            elif key in ("found", "at_optimum"):
                rec[key] = bool(value)
            elif isinstance(value, (int, float)) and key != "method":
                rec[key] = float(value)
            else:
                rec[key] = value
        out.append(rec)
    return out


def summary_table(runs: pd.DataFrame, exact: Result) -> pd.DataFrame:
    """Methods x (found, corrections, length, gap, runtime): mean and spread over seeds.

    ``at_optimum`` counts the runs whose path is as short as the exact optimum with at most
    as many corrections (to the exact methods' tolerance, :func:`same_length`). The exact
    front's points come first, one row each, with label-setting's runtime.
    """
    head = [
        {
            "method": f"exact ({exact.method})",
            "runs": 1,
            "found": 1,
            "at_optimum": 1,
            "corrections": p.corrections,
            "corrections_sd": 0.0,
            "length": p.length,
            "length_sd": 0.0,
            "gap_%": 0.0,
            "gap_%_sd": 0.0,
            "gap_%_max": 0.0,
            "runtime_s": exact.runtime,
            "runtime_s_sd": 0.0,
        }
        for p in exact.front
    ]
    body = []
    for method, grp in runs.groupby("method", sort=False):
        ok = grp[grp["found"]]
        body.append(
            {
                "method": method,
                "runs": len(grp),
                "found": len(ok),
                "at_optimum": int(ok["at_optimum"].sum()),
                "corrections": ok["corrections"].mean(),
                "corrections_sd": ok["corrections"].std(ddof=0),
                "length": ok["length"].mean(),
                "length_sd": ok["length"].std(ddof=0),
                "gap_%": 100 * ok["gap"].mean(),
                "gap_%_sd": 100 * ok["gap"].std(ddof=0),
                "gap_%_max": 100 * ok["gap"].max(),
                "runtime_s": grp["runtime_s"].mean(),
                "runtime_s_sd": grp["runtime_s"].std(ddof=0),
            }
        )
    import pandas as pd  # imported on first use: a plain solve needs none

    return pd.DataFrame(head + body)
