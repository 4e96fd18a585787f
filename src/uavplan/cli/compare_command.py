"""``uavplan compare``: every heuristic against the exact front, methods x seeds, one table."""

from __future__ import annotations

import argparse

from ..compare import compare, run_records, summary_table
from ..model.files import atomic_path
from ..model.option_error import OptionError
from .runs_bar import RunsBar
from .usage import as_json, as_usage, instance_of, turning_of, writable

FORMATS = {
    **{c: "{:.2f}".format for c in ("corrections", "corrections_sd")},
    **{c: "{:.1f}".format for c in ("length", "length_sd")},
    **{c: "{:.3f}".format for c in ("gap_%", "gap_%_sd", "gap_%_max")},
    **{c: "{:.4f}".format for c in ("runtime_s", "runtime_s_sd")},
}
"""Column formats of the summary table."""


def run(args: argparse.Namespace) -> int:
    """Run ``uavplan compare``; return the exit code."""
    if args.csv:
        writable(args.csv, ".csv")
    instance = instance_of(args)
    turning = turning_of(args, instance)
    try:
        with RunsBar("compare", args.quiet, args.progress) as bar:
            runs, exact = compare(
                instance,
                turning=turning,
                seeds=args.seeds,
                preference=args.preference,
                generations=args.generations,
                population=args.population,
                progress=bar.say,
                on_run=bar.done,
            )
    except OptionError as exc:
        raise as_usage(exc, args) from None
    table = summary_table(runs, exact)
    if args.csv:
        with atomic_path(args.csv) as tmp:
            runs.to_csv(tmp, index=False)
    if args.json:
        print(
            as_json(
                {
                    "instance": instance.name,
                    "problem": args.problem,
                    "exact": exact.as_dict(),
                    "summary": table.to_dict(orient="records"),
                    "runs": run_records(runs),
                }
            )
        )
        return 0
    print(
        f"{instance.name}: Problem {args.problem}, heuristics against the exact front "
        f"({args.seeds} seeds for the GAs, α = {args.preference:g}); gap = (L - L*(k)) / "
        "L*(k), L*(k) the exact shortest with at most k corrections"
    )
    if turning is not None:
        print(f"{turning.describe()}; lengths are flown lengths")
    print(table.to_string(index=False, formatters=FORMATS))
    if args.csv:
        print(f"runs written to {args.csv}")
    return 0
