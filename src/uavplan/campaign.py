"""Campaigns: a grid of instances x methods x seeds, run in parallel, written as one tidy table.

A grid is a TOML file::

    methods = ["label", "ga"]       # any Problem 1 method: exact, certify, heuristics
    objective = "pareto"            # optional: pareto | min-corrections | min-length
    time_limit = 120                # optional: seconds per run
    seeds = [0, 1, 2]               # optional: seeds of randomised methods (default [0])

    [[instances]]
    name = "dataset1"               # a bundled name, or a file (relative to the grid file)

    [[instances]]
    generate = { area_km = 50, density = 0.1 }   # uavplan.model.generate's keywords;
    seeds = [1, 2, 3]               # one generated instance per seed; params = "dataset2"
                                    # or params = { delta = 0.002 } (over data set 1's)

    [[instances]]
    library = "all"                 # every library instance (or one name): gaps against
                                    # the stored certified fronts (uavplan.library)

Every key and the values it takes (:mod:`uavplan.campaign_grid` declares them once):

- ``methods`` (required): a non-empty list of distinct Problem 1 methods (:data:`METHODS`);
- ``objective``: one of :data:`OBJECTIVES`; ``time_limit``: a positive number of seconds;
- ``seeds``: a non-empty list of distinct non-negative integers;
- ``[[instances]]`` (required, one or more), each with exactly one of ``name`` (a bundled name
  or an instance file), ``library`` (a name of the benchmark library, :mod:`uavplan.library`,
  or ``"all"`` for every one) and ``generate``, a table of ``area_km`` (a positive number of km, or
  two of them ``[x, y]``), ``density`` (a number >= 0 per km²), ``vertical_share`` and
  ``unreliable_share`` (numbers in [0, 1]), ``params`` (a parameter set's name, or a table of
  :class:`~uavplan.model.Parameters` values over data set 1's), ``zones`` (a count of no-fly
  zones) and ``zone_radius`` (``[low, high]`` in m, only with ``zones``) and ``name``; a
  ``generate``
  entry's ``seeds`` (as above, default ``[0]``) give one instance each.

Numbers must be finite, and TOML's ``true`` and ``false`` are not numbers. Anything else is a
:class:`GridError` naming the grid file and the key (``instances[2].generate.area_km``,
entries counted from 1), as is a value the generator or the loader refuses. An instance file
whose thresholds let no chain of legs join A to B is not refused: its runs are rows with
status ``infeasible``.

Each run is one (instance, method, seed). Exact methods are deterministic, so they run once per
instance with an empty seed, and so do the A* heuristics; the GAs run once per seed. Every run
also gets the exact front by label-setting (not timed with the run) so that each point's gap to
the exact front is in the table; a library instance's gaps are measured against its stored
certified front instead, and nothing is solved for them.

The table has one row per front point of a run (one row with empty point columns when the run
found none): ``instance, points, method, seed, objective, status, point, corrections, length,
exact_length, gap, runtime_s, reason, path``. ``gap`` is ``length / exact_length - 1`` where
``exact_length`` is the exact shortest length with at most that many corrections. The table is
rewritten atomically after every finished run, so it is always whole; running the campaign
again with the same output skips the runs already in it (resume). An existing output that is
not such a table (:mod:`uavplan.campaign_table` says what is) is refused before any run, and
left as it was.

Runs go to local worker processes (with one worker, to this process), or to a Dask distributed
cluster given its scheduler address; the tables are the same (runtimes aside).

Local workers ignore SIGINT (a Ctrl-C reaches the terminal's whole process group): the parent
alone answers a signal. On SIGINT, SIGTERM or any other exception it cancels the runs not
started and terminates its workers at once, so the command ends within a second with the
table of the runs finished (a run cut short is in no table, and the next call makes it again).
"""

from __future__ import annotations

import math
import os
import signal
import sys
import time
from collections.abc import Generator
from concurrent.futures import ProcessPoolExecutor, as_completed
from pathlib import Path
from typing import Any

import pandas as pd

from .campaign_grid import (
    GRID_KEYS,
    INSTANCE_KEYS,
    METHODS,
    OBJECTIVES,
    GridError,
    Run,
    exact,
    randomised,
    read_grid,
)
from .campaign_table import COLUMNS, KEY, read_table, tidy, write_table
from .model import Instance, generate, load
from .model.quoting import quote
from .solvers import Result, solve
from .solvers.interrupt import deferred_signals

__all__ = [
    "COLUMNS",
    "GRID_KEYS",
    "INSTANCE_KEYS",
    "KEY",
    "METHODS",
    "OBJECTIVES",
    "GridError",
    "Run",
    "check_output",
    "read_grid",
    "run_campaign",
    "run_one",
]


def _solve(run: Run, instance: Instance) -> Result:
    """One grid cell through the one pipeline (:func:`uavplan.solve`)."""
    return solve(
        instance,
        run.method,
        run.objective if exact(run.method) else None,
        run.time_limit,
        seed=run.seed if randomised(run.method) else None,
    )


def _instance(run: Run) -> Instance:
    if run.library is not None:
        from .library import load as load_library

        return load_library(run.library)
    return load(run.source) if run.source is not None else generate(**dict(run.generate or ()))


def _exact_front(run: Run, instance: Instance, result: Result) -> list[tuple[int, float]]:
    """The exact front the gaps are measured against: a library instance's stored one, the
    run's own if it is label-setting's complete front, else label-setting's."""
    if run.library is not None:
        from .library import front as stored_front

        return [(p.corrections, p.length) for p in stored_front(run.library, 1).points]
    complete = (
        run.method == "label" and run.objective == "pareto" and result.status.value == "optimal"
    )
    exact = result if complete else solve(instance, "label", "pareto")
    return [(p.corrections, p.length) for p in exact.front]


def run_one(run: Run) -> list[dict[str, Any]]:
    """Run one grid cell and return its table rows (runs in a worker process)."""
    instance = _instance(run)
    began = time.perf_counter()
    # An exception (a checker rejection among them) is a bug: it ends the campaign, whose table
    # keeps every run finished before it.
    result = _solve(run, instance)
    runtime = time.perf_counter() - began
    front = _exact_front(run, instance, result)
    reason = result.reason or ""
    if not result.front:
        return [_row(run, instance, result.status.value, None, math.nan, runtime, reason)]
    rows = []
    for i, p in enumerate(result.front):
        best = min((L for k, L in front if k <= p.corrections), default=math.nan)
        rows.append(_row(run, instance, result.status.value, (i, p), best, runtime, reason))
    return rows


def _row(
    run: Run,
    instance: Instance,
    status: str,
    point: tuple[int, Any] | None,
    best: float,
    runtime: float,
    reason: str,
) -> dict[str, Any]:
    row: dict[str, Any] = {
        "instance": run.instance,
        "points": instance.n,
        "method": run.method,
        "seed": "" if run.seed is None else str(run.seed),
        "objective": run.objective,
        "status": status,
        "point": math.nan,
        "corrections": math.nan,
        "length": math.nan,
        "exact_length": best,
        "gap": math.nan,
        "runtime_s": runtime,
        "reason": reason,
        "path": "",
    }
    if point is not None:
        i, p = point
        row.update(point=i, corrections=p.corrections, length=p.length)
        row.update(gap=p.length / best - 1.0, path="-".join(map(str, p.path)))
    return row


def check_output(path: str | os.PathLike[str]) -> Path:
    """Validate an output path (``.csv`` or ``.parquet`` in an existing folder)."""
    out = Path(path)
    if out.suffix.lower() not in (".csv", ".parquet"):
        raise GridError(f"{out}: the output must end in .csv or .parquet")
    if not out.parent.is_dir():
        raise GridError(f"{out}: folder {quote(str(out.parent))} does not exist")
    if out.is_dir():
        raise GridError(f"{out}: is a folder, not a file")
    if out.suffix.lower() == ".parquet":
        try:
            import pyarrow  # noqa: F401
        except ImportError:
            raise GridError(
                f"{out}: Parquet needs pyarrow (pip install 'uavplan[campaign]')"
            ) from None
    return out


def run_campaign(
    runs: list[Run],
    output: str | os.PathLike[str],
    *,
    workers: int | None = None,
    scheduler: str | None = None,
    progress: bool = True,
) -> pd.DataFrame:
    """Run every run not already in ``output``, in parallel; return the whole table.

    An existing ``output`` is checked before any run starts (see
    :mod:`uavplan.campaign_table`); one that is not a results table is refused and left as it
    was. The table is rewritten atomically after each finished run, so an interrupt (an
    exception from a run, ``KeyboardInterrupt``) leaves ``output`` as it was or a whole table
    of the runs finished, and the next call resumes from it.

    Parameters
    ----------
    runs
        From :func:`read_grid`.
    output
        ``.csv`` or ``.parquet`` file; rows already in it are kept and their runs skipped.

    Raises
    ------
    GridError
        If ``output`` cannot be written or is an existing file that is not a results table,
        or ``scheduler`` cannot be reached.
    workers
        Local worker processes (default: the number of cores); with 1, the runs are made in
        this process, one after another. Ignored with ``scheduler``.
    scheduler
        Address of a Dask distributed scheduler (``tcp://host:port``); runs go there.
    progress
        Show progress on stderr: a bar on a terminal, else one line per finished run (a bar's
        carriage returns would garble a log file).
    """
    from tqdm import tqdm

    out = check_output(output)
    done = read_table(out) if out.exists() else pd.DataFrame(columns=COLUMNS)
    have = set(zip(*(done[c].astype(str) for c in KEY))) if len(done) else set()
    todo = [r for r in runs if r.key not in have]
    rows = done.to_dict("records")
    terminal = progress and _is_terminal(sys.stderr)
    bar = tqdm(total=len(todo), desc="campaign", unit="run", disable=not terminal, file=sys.stderr)
    lines = progress and not terminal
    if lines:
        _say(f"campaign: {len(todo)} runs to make, {len(runs) - len(todo)} already in {out}")
    results = _execute(todo, workers, scheduler)
    try:
        for finished, new in enumerate(results, start=1):
            rows.extend(new)
            write_table(tidy(rows), out)
            bar.update(1)
            if lines:
                _say(f"campaign: {finished}/{len(todo)} runs done")
    finally:
        results.close()  # now, not when the generator is collected: it ends the workers
        bar.close()
    table = tidy(rows)
    write_table(table, out)
    return table


def _is_terminal(stream: Any) -> bool:
    isatty = getattr(stream, "isatty", None)
    return bool(isatty is not None and isatty())


def _say(line: str) -> None:
    print(line, file=sys.stderr, flush=True)


def _execute(
    todo: list[Run], workers: int | None, scheduler: str | None
) -> Generator[list[dict[str, Any]], None, None]:
    if not todo:
        return
    if scheduler is not None:
        try:
            from distributed import Client
            from distributed import as_completed as dask_completed
        except ImportError:
            raise GridError(
                "--scheduler needs Dask distributed (pip install 'uavplan[campaign]')"
            ) from None
        try:
            client = Client(scheduler, timeout="30s")
        except (OSError, TimeoutError, ValueError) as exc:
            raise GridError(f"--scheduler: cannot reach {quote(scheduler)} ({exc})") from None
        with client:
            futures = client.map(run_one, todo, pure=False)
            for future in dask_completed(futures):
                yield future.result()
        return
    if workers == 1:
        for run in todo:
            yield run_one(run)
        return
    pool = ProcessPoolExecutor(max_workers=workers or os.cpu_count() or 1, initializer=_worker)
    try:
        # the workers are forked here; a signal's exception raised in an at-fork hook would
        # be lost (see deferred_signals)
        with deferred_signals():
            submitted = [pool.submit(run_one, r) for r in todo]
        for done in as_completed(submitted):
            yield done.result()
    except BaseException:  # an interrupt, the generator closed early, a run's error
        _end_now(pool)
        raise
    pool.shutdown()


def _worker() -> None:
    """A worker leaves SIGINT to the parent, and dies of SIGTERM (the parent's terminate);
    a forked worker would otherwise run the parent's handlers."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, signal.SIG_DFL)


def _end_now(pool: ProcessPoolExecutor) -> None:
    """Cancel the runs not started and terminate the workers, without waiting for theirs."""
    # the executor's own processes: it has no public way to end them before Python 3.14
    processes = list((getattr(pool, "_processes", None) or {}).values())
    pool.shutdown(wait=False, cancel_futures=True)
    for process in processes:
        process.terminate()
    for process in processes:
        process.join(1.0)
