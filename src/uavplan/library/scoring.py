"""Scores against the library: each method's gap to the stored certified front, per instance.

A method is one of the heuristics (:data:`uavplan.heuristics.HEURISTICS`), run here, or a
*user method*: the paths another program found, given as run files (:func:`read_run`). Every
path goes through the checker of its problem (:func:`uavplan.check`) and is measured against
the stored front (:func:`uavplan.library.front`), so nothing is solved again.

The gap of a path with k corrections and length L is ``L / L*(k) - 1``, with ``L*(k)`` the
certified shortest length with at most k corrections; a path is *at the optimum* when L equals
``L*(k)`` to the exact methods' tolerance (:func:`~uavplan.solvers.same_length`). A run's gap
is the mean gap of its feasible paths (a heuristic's run has one), and a run is at the optimum
when it found a path and every path of it is. A feasible path with fewer corrections than the
front's fewest, or shorter than ``L*(k)`` beyond the tolerance, contradicts the proof:
:class:`~uavplan.solvers.CertificationError`.

A run file is one JSON object (strict JSON, UTF-8)::

    {
      "format": "uavplan.library-run",      // required, this text
      "version": 1,                         // required
      "method": "my-solver",                // required: the name the scores show
      "instance": "p1-0100km-d061-v50-u25-z000-s1",   // required: a library name
      "problem": 1,                         // optional: 1 (default) or 2
      "seed": 0,                            // optional: a non-negative integer, or null
      "runtime_s": 0.42,                    // required: seconds, a number >= 0
      "paths": [[0, 503, 294, 91, 607, 540, 250, 340, 277, 612]]   // required: point numbers
    }

``paths`` holds every path the run found, A to B (an empty list: it found none). Any other
key, a missing one or a value of the wrong kind is a :class:`LibraryError` naming the file and
the field (``paths[0][3]``). A path the checker rejects is not an input error: its row has
status ``infeasible`` and the checker's reason.
"""

from __future__ import annotations

import json
import math
import time
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

from ..heuristics import HEURISTICS, run_heuristic
from ..model import Instance, check
from ..model.files import OutputError, atomic_path, read_input
from ..model.nesting import NestingError
from ..model.quoting import quote
from ..model.strict_json import loads as strict_loads
from ..model.turning import default_turning
from ..run_done import OnRun, RunDone
from ..solvers import CertificationError, same_length
from ..solvers.pipeline.options import COMMAND_OPTIONS, OPTIONS
from ..solvers.pipeline.registry import options_of
from ..solvers.tolerance import strictly_shorter
from .catalogue import LibraryError, definition, definitions
from .fronts import StoredFront, front

if TYPE_CHECKING:
    import pandas as pd

RUN_FORMAT = "uavplan.library-run"
"""The ``format`` of a run file."""

RUN_KEYS = ("format", "version", "method", "instance", "problem", "seed", "runtime_s", "paths")
"""The keys of a run file; ``problem`` and ``seed`` are optional."""

SCORE_PROBLEMS = (1, 2)
"""The problems a method can be scored on (the stored Problem 3 front has no heuristics)."""

ROW_COLUMNS = (
    "instance",
    "points",
    "problem",
    "method",
    "seed",
    "status",
    "point",
    "corrections",
    "length",
    "exact_length",
    "gap",
    "at_optimum",
    "runtime_s",
    "reason",
    "path",
)
"""The columns of the per-path table :func:`score` returns."""


@dataclass(frozen=True)
class UserRun:
    """The paths one run of a user method found on one library instance.

    Attributes
    ----------
    method
        The user method's name.
    instance
        The library instance's name.
    problem
        The problem it was run on (1, 2 or 3).
    seed
        The run's seed, or ``None``.
    runtime_s
        The run's time (s), as the run file gives it.
    paths
        Every path the run found, each point numbers from A to B (empty: none found).
    source
        The run file it was read from.
    """

    method: str
    instance: str
    problem: int
    seed: int | None
    runtime_s: float
    paths: tuple[tuple[int, ...], ...]
    source: str


def _whole(value: Any) -> bool:
    return isinstance(value, int) and not isinstance(value, bool)


def read_run(path: str | Path) -> UserRun:
    """Read one run file (the module docstring's format).

    Raises
    ------
    LibraryError
        If the file cannot be read or is not such a run; the message names the file and field.
    """
    where = str(path)
    try:
        text = read_input(path).decode("utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise LibraryError(
            f"{where}: cannot read ({getattr(exc, 'strerror', None) or exc})"
        ) from None
    try:
        doc = strict_loads(text)
    except json.JSONDecodeError as exc:
        raise LibraryError(f"{where}: line {exc.lineno}: not valid JSON ({exc.msg})") from None
    except NestingError as exc:
        raise LibraryError(f"{where}: not a run file ({exc})") from None
    except ValueError as exc:
        raise LibraryError(f"{where}: not strict JSON ({exc})") from None
    return _run_of(doc, where)


def _run_of(doc: Any, where: str) -> UserRun:
    """The run a parsed run file holds, by the module docstring's rules (``where`` names it)."""

    def bad(field: str, what: str) -> LibraryError:
        return LibraryError(f"{where}: {field}: {what}")

    if not isinstance(doc, dict):
        raise LibraryError(f"{where}: expected one JSON object")
    for key in doc:
        if key not in RUN_KEYS:
            raise bad(key, f"unknown key (known: {', '.join(RUN_KEYS)})")
    for key in ("format", "version", "method", "instance", "runtime_s", "paths"):
        if key not in doc:
            raise bad(key, "missing")
    if doc["format"] != RUN_FORMAT:
        raise bad("format", f"expected {quote(RUN_FORMAT)}, got {quote(doc['format'])}")
    if doc["version"] != 1 or not _whole(doc["version"]):
        raise bad("version", f"expected 1, got {quote(doc['version'])}")
    if not isinstance(doc["method"], str) or not doc["method"].strip():
        raise bad("method", f"expected a non-empty name, got {quote(doc['method'])}")
    if not isinstance(doc["instance"], str):
        raise bad("instance", f"expected a library name, got {quote(doc['instance'])}")
    try:
        definition(doc["instance"])
    except LibraryError as exc:
        raise bad("instance", str(exc)) from None
    problem = doc.get("problem", 1)
    if not _whole(problem) or problem not in SCORE_PROBLEMS:
        raise bad("problem", f"expected 1 or 2, got {quote(problem)}")
    seed = doc.get("seed")
    if seed is not None and not (_whole(seed) and seed >= 0):
        raise bad("seed", f"expected a non-negative integer or null, got {quote(seed)}")
    runtime = doc["runtime_s"]
    if isinstance(runtime, bool) or not isinstance(runtime, (int, float)) or not runtime >= 0:
        raise bad("runtime_s", f"expected a number of seconds >= 0, got {quote(runtime)}")
    paths = doc["paths"]
    if not isinstance(paths, list):
        raise bad("paths", f"expected a list of paths, got {quote(paths)}")
    for i, p in enumerate(paths):
        if not isinstance(p, list) or len(p) < 2:
            raise bad(f"paths[{i}]", "expected a list of at least two point numbers (A ... B)")
        for j, v in enumerate(p):
            if not _whole(v):
                raise bad(f"paths[{i}][{j}]", f"expected a point number, got {quote(v)}")
    return UserRun(
        doc["method"],
        doc["instance"],
        problem,
        seed,
        float(runtime),
        tuple(tuple(p) for p in paths),
        where,
    )


def read_runs(sources: Iterable[str | Path]) -> list[UserRun]:
    """Read run files: each source a file, or a folder whose ``*.json`` files are read in
    name order.

    Raises
    ------
    LibraryError
        If a source does not exist, a file is not a valid run, or two runs have the same
        method, instance, problem and seed.
    """
    out: list[UserRun] = []
    for source in sources:
        p = Path(source)
        if p.is_dir():
            out += [read_run(f) for f in sorted(p.glob("*.json"))]
        elif p.exists():
            out.append(read_run(p))
        else:
            raise LibraryError(f"{p}: no such file or folder")
    seen: dict[tuple[str, str, int, int | None], str] = {}
    for r in out:
        key = (r.method, r.instance, r.problem, r.seed)
        if key in seen:
            raise LibraryError(
                f"{r.source}: method, instance, problem, seed: the same run as {seen[key]}"
            )
        seen[key] = r.source
    return out


def write_run(
    path: str | Path,
    *,
    method: str,
    instance: str,
    paths: Iterable[Sequence[int]],
    runtime_s: float,
    problem: int = 1,
    seed: int | None = None,
) -> UserRun:
    """Write one run file (the module docstring's format) and return the run it holds.

    The document is checked by :func:`read_run`'s rules before anything is written, and the
    file is written whole or not at all (a temporary file beside it, renamed); an existing file
    is replaced. ``paths`` are the point numbers from A to B of every path the run found.

    Raises
    ------
    LibraryError
        If a field is not what a run file holds (the message names it), or the file cannot
        be written.
    """
    doc = {
        "format": RUN_FORMAT,
        "version": 1,
        "method": method,
        "instance": instance,
        "problem": problem,
        "seed": seed,
        "runtime_s": runtime_s,
        "paths": [[v.item() if hasattr(v, "item") else v for v in p] for p in paths],
    }
    try:
        text = json.dumps(doc, allow_nan=False) + "\n"
    except (TypeError, ValueError) as exc:
        raise LibraryError(f"{path}: not a run ({exc})") from None
    run = _run_of(json.loads(text), str(path))
    try:
        with atomic_path(path) as tmp:
            Path(tmp).write_text(text, encoding="utf-8")
    except OutputError as exc:
        raise LibraryError(str(exc)) from None
    return run


def measure(
    instance: Instance, stored: StoredFront, path: Sequence[int], problem: int
) -> dict[str, Any]:
    """The checked path's row values against the stored front (see the module docstring).

    Raises
    ------
    CertificationError
        If a feasible path beats the certified front.
    """
    turning = default_turning(instance) if problem == 2 else None
    report = check(instance, list(path), problem=problem, turning=turning)
    row: dict[str, Any] = {
        "corrections": report.corrections,
        "length": report.length,
        "path": "-".join(map(str, path)),
    }
    if not report.feasible:
        reason = report.violations[0] if report.violations else "infeasible"
        return {**row, "status": "infeasible", "reason": reason}
    best = stored.best(report.corrections)
    if best is None:
        raise CertificationError(
            f"{stored.instance}: Problem {problem}: a path with {report.corrections} corrections "
            f"is feasible, but the certified front's fewest is "
            f"{stored.points[0].corrections if stored.points else 'none (infeasible)'}"
        )
    if strictly_shorter(report.length, best):
        raise CertificationError(
            f"{stored.instance}: Problem {problem}: a path of {report.length} m with "
            f"{report.corrections} corrections is shorter than the certified {best} m"
        )
    return {
        **row,
        "status": "feasible",
        "exact_length": best,
        "gap": max(report.length - best, 0.0) / best,
        "at_optimum": same_length(report.length, best),
    }


def _rows(
    name: str,
    instance: Instance,
    problem: int,
    method: str,
    seed: int | None,
    paths: Sequence[Sequence[int]],
    runtime: float,
    reason: str,
) -> list[dict[str, Any]]:
    stored = front(name, problem)
    base = {
        "instance": name,
        "points": instance.n,
        "problem": problem,
        "method": method,
        "seed": "" if seed is None else str(seed),
        "status": "not_found",
        "point": math.nan,
        "corrections": math.nan,
        "length": math.nan,
        "exact_length": math.nan,
        "gap": math.nan,
        "at_optimum": False,
        "runtime_s": runtime,
        "reason": reason,
        "path": "",
    }
    if not paths:
        return [base]
    return [
        {**base, "point": i, "reason": "", **measure(instance, stored, p, problem)}
        for i, p in enumerate(paths)
    ]


def score(
    methods: Sequence[str] = HEURISTICS,
    names: Sequence[str] | None = None,
    *,
    problem: int = 1,
    seeds: int = 3,
    runs: Sequence[UserRun] = (),
    generations: int | None = None,
    population: int | None = None,
    progress: bool | Callable[[str], None] | None = None,
    on_run: OnRun | None = None,
) -> tuple[pd.DataFrame, pd.DataFrame]:
    """Score methods on library instances against the stored certified fronts.

    Parameters
    ----------
    methods
        Heuristics to run (default: all four; the GAs once per seed ``0 .. seeds-1``).
    names
        Library instances (default: all). User runs on other instances are left out.
    problem
        1 or 2 (Problem 2: the heuristics fly their legs under the instance's turning).
    seeds
        Seeds of the GAs.
    runs
        User runs (:func:`read_runs`), each scored on its own problem.
    generations, population
        GA options (default: the GA's).
    progress
        ``True``: a progress bar over the runs (tqdm's, on standard error, or drawn in the
        notebook), the run last done beside it; a callable: receives one line per run instead.
    on_run
        Receives a :class:`~uavplan.run_done.RunDone` as each heuristic's run ends (user
        runs are scored, not run, and not counted).

    Returns
    -------
    rows, summary
        One row per path found (:data:`ROW_COLUMNS`; a run that found none has one row with
        status ``not_found``), and one row per (problem, method): ``runs``, ``found``,
        ``at_optimum``, ``infeasible`` (paths the checker rejected), ``gap_%`` (mean of the
        runs' gaps), ``gap_%_max``, ``runtime_s`` (mean per run) and ``runtime_s_total``.

    Raises
    ------
    LibraryError
        For an unknown name, method or problem, or a GA option with no GA among the methods.
    CertificationError
        If a path beats a certified front.
    """
    options = _score_options(methods, problem, seeds, generations, population)
    if not (progress is None or isinstance(progress, bool) or callable(progress)):
        raise LibraryError(f"progress: expected True, False or a callable, got {quote(progress)}")
    chosen = list(definitions()) if names is None else list(names)
    for name in chosen:
        definition(name)
    plan = [(m, seed) for m in methods for seed in _seeds(m, seeds)]
    total = len(plan) * len(chosen)
    if progress is True:
        from tqdm.auto import tqdm

        with tqdm(total=total, desc="library score", unit="run") as bar:

            def tick(run: RunDone) -> None:
                bar.set_postfix_str(f"{run.label} ({run.seconds:.2f} s)", refresh=False)
                bar.update(run.index - bar.n)
                if on_run is not None:
                    on_run(run)

            return _score(methods, chosen, plan, total, problem, runs, options, None, tick)
    say = progress if callable(progress) else None
    return _score(methods, chosen, plan, total, problem, runs, options, say, on_run)


def _score(
    methods: Sequence[str],
    chosen: list[str],
    plan: list[tuple[str, int | None]],
    total: int,
    problem: int,
    runs: Sequence[UserRun],
    options: dict[str, Any],
    say: Callable[[str], None] | None,
    on_run: OnRun | None,
) -> tuple[pd.DataFrame, pd.DataFrame]:
    """:func:`score`'s runs, its arguments checked: ``plan`` the (method, seed) pairs run on
    each instance of ``chosen``, ``total`` the number of runs."""
    rows: list[dict[str, Any]] = []
    done = 0
    for name in chosen:
        todo = [r for r in runs if r.instance == name]
        if not methods and not todo:
            continue
        inst = definition(name).generate()
        turning = default_turning(inst) if problem == 2 else None
        for m, seed in plan:
            began = time.perf_counter()
            res = run_heuristic(inst, m, seed=seed or 0, turning=turning, **options)
            took = time.perf_counter() - began
            found = [res.point.path] if res.point is not None else []
            rows += _rows(name, inst, problem, m, seed, found, took, res.reason or "")
            label = f"{name}: {m}{'' if seed is None else f' seed {seed}'}"
            if say is not None:
                say(f"{label}: {took:.2f} s")
            done += 1
            if on_run is not None:
                on_run(RunDone(done, total, label, took))
        for r in todo:
            rows += _rows(name, inst, r.problem, r.method, r.seed, r.paths, r.runtime_s, "")
    import pandas as pd  # imported on first use

    table = pd.DataFrame(rows, columns=list(ROW_COLUMNS))
    return table, summary(table)


def _seeds(method: str, seeds: int) -> list[int | None]:
    """The seeds a method runs with: each GA seed, or one run without."""
    return list(range(seeds)) if method in ("ga", "ga-traditional") else [None]


def _score_options(
    methods: Sequence[str],
    problem: int,
    seeds: int,
    generations: int | None,
    population: int | None,
) -> dict[str, Any]:
    """Refuse what :func:`score` cannot run (a ``LibraryError`` naming the argument); return
    the GA options given."""
    if problem not in SCORE_PROBLEMS:
        raise LibraryError(f"problem: expected 1 or 2, got {quote(problem)}")
    for m in methods:
        if m not in HEURISTICS:
            raise LibraryError(
                f"method: unknown heuristic {quote(m)} (known: {', '.join(HEURISTICS)})"
            )
    why = COMMAND_OPTIONS["seeds"].refuse(seeds)
    if why is not None:
        raise LibraryError(f"seeds: {why}")
    options: dict[str, Any] = {}
    for name, value in (("generations", generations), ("population", population)):
        if value is None:
            continue
        if not any(name in options_of(1, m, None) for m in methods):
            raise LibraryError(f"{name}: applies only to the GAs, and none is run")
        why = OPTIONS[name].refuse(value)
        if why is not None:
            raise LibraryError(f"{name}: {why}")
        options[name] = value
    return options


def summary(rows: pd.DataFrame) -> pd.DataFrame:
    """One row per (problem, method) of :func:`score`'s rows (see there)."""
    import pandas as pd

    out = []
    for (problem, method), grp in rows.groupby(["problem", "method"], sort=False):
        per_run = []
        for _, run in grp.groupby(["instance", "seed"], sort=False):
            ok = run[run["status"] == "feasible"]
            per_run.append(
                {
                    "found": len(ok) > 0,
                    "gap": ok["gap"].mean() if len(ok) else math.nan,
                    "at_optimum": len(ok) > 0 and bool(ok["at_optimum"].all()),
                    "infeasible": int((run["status"] == "infeasible").sum()),
                    "runtime_s": float(run["runtime_s"].iloc[0]),
                }
            )
        r = pd.DataFrame(per_run)
        out.append(
            {
                "problem": problem,
                "method": method,
                "runs": len(r),
                "found": int(r["found"].sum()),
                "at_optimum": int(r["at_optimum"].sum()),
                "infeasible": int(r["infeasible"].sum()),
                "gap_%": 100 * r["gap"].mean(),
                "gap_%_max": 100 * r["gap"].max(),
                "runtime_s": r["runtime_s"].mean(),
                "runtime_s_total": r["runtime_s"].sum(),
            }
        )
    return pd.DataFrame(
        out,
        columns=[
            "problem",
            "method",
            "runs",
            "found",
            "at_optimum",
            "infeasible",
            "gap_%",
            "gap_%_max",
            "runtime_s",
            "runtime_s_total",
        ],
    )
