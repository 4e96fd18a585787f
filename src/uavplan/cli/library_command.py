"""``uavplan library``: the benchmark library's instances, their stored fronts, and scores.

``list`` prints the instances with their stored fronts; ``get NAME -o FILE.csv`` writes one
in the own format; ``score`` measures the heuristics, and the paths of run files
(:mod:`uavplan.library.scoring`), against the stored certified fronts. ``score`` exits 1 when
a run file holds a path the checker rejects (the table is written all the same), 0 otherwise.
"""

from __future__ import annotations

import argparse
from typing import Any

from ..heuristics import HEURISTICS
from ..library import LibraryError, definition, front, load, names, read_runs, score
from ..model.files import atomic_path
from .runs_bar import RunsBar
from .usage import DASH, UsageError, as_json, writable, write_own


def run(args: argparse.Namespace) -> int:
    """Run ``uavplan library list|get|score``."""
    try:
        return {"list": _list, "get": _get, "score": _score}[args.library_command](args)
    except LibraryError as exc:
        raise UsageError(str(exc)) from None


def listing() -> list[dict[str, Any]]:
    """One record per library instance: its settings, front sizes and provers."""
    out = []
    for name in names():
        d = definition(name)
        fronts = {p: front(name, p) for p in (1, 2, 3)}
        out.append(
            {
                "name": name,
                "size": d.size,
                "points": d.points,
                "params": d.params,
                "density": d.density,
                "vertical_share": d.vertical_share,
                "unreliable_share": d.unreliable_share,
                "zones": d.zones,
                "seed": d.seed,
                **{f"p{p}_front": len(f.points) for p, f in fronts.items()},
                **{f"p{p}_proved_by": "+".join(f.proved_by) for p, f in fronts.items()},
                "version": fronts[1].version,
            }
        )
    return out


def _list(args: argparse.Namespace) -> int:
    rows = listing()
    if args.json:
        print(as_json({"instances": rows}))
        return 0
    head = ["name", "size", "points", "params", "zones", "P1", "P2", "P3", "proved by P1/P2/P3"]
    table = [
        [
            r["name"],
            r["size"],
            str(r["points"]),
            r["params"],
            str(r["zones"]),
            *(str(r[f"p{p}_front"]) for p in (1, 2, 3)),
            " / ".join(r[f"p{p}_proved_by"] for p in (1, 2, 3)),
        ]
        for r in rows
    ]
    widths = [max(len(c) for c in col) for col in zip(head, *table)]
    for line in [head, *table]:
        print("  ".join(c.ljust(w) for c, w in zip(line, widths)).rstrip())
    return 0


def _get(args: argparse.Namespace) -> int:
    definition(args.name)  # an unknown name is refused before the output is touched
    if args.output != DASH:
        writable(args.output, ".csv")
    write_own(load(args.name), args.output, args.quiet)
    return 0


def _score(args: argparse.Namespace) -> int:
    if args.output is not None:
        writable(args.output, ".csv")
    if args.seeds < 1:
        raise UsageError(f"--seeds: must be at least 1, got {args.seeds}")
    methods = HEURISTICS if args.methods is None else args.methods
    runs = read_runs(args.runs or [])
    chosen = args.instances or None
    if chosen is not None:
        for name in chosen:
            definition(name)
    with RunsBar("library score", args.quiet, args.progress) as bar:
        rows, summary = score(
            methods,
            chosen,
            problem=args.problem,
            seeds=args.seeds,
            runs=runs,
            generations=args.generations,
            population=args.population,
            progress=bar.say,
            on_run=bar.done,
        )
    if args.output is not None:
        with atomic_path(args.output) as tmp:
            rows.to_csv(tmp, index=False)
    if args.json:
        print(
            as_json(
                {
                    "summary": summary.to_dict(orient="records"),
                    "rows": rows.to_dict(orient="records"),
                }
            )
        )
    else:
        print(summary.to_string(index=False, float_format=lambda x: f"{x:.3f}"))
        if args.output is not None and not args.quiet:
            print(f"{len(rows)} rows written to {args.output}")
    return 1 if (rows["status"] == "infeasible").any() else 0
