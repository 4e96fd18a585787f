"""``uavplan bench``: a campaign of instances x methods x seeds, one tidy table."""

from __future__ import annotations

import argparse
import os
from pathlib import Path

from ..model.files import refuse_overlap
from .usage import UsageError, writable


def run(args: argparse.Namespace) -> int:
    """Run ``uavplan bench``; runs already in the output table are skipped."""
    from ..campaign import GridError, read_grid, run_campaign

    if args.workers is not None and args.workers < 1:
        raise UsageError("--workers: must be at least 1")
    grid = Path(args.grid)
    output = args.output or str(grid.with_name(grid.stem + "-results.csv"))
    writable(output, ".csv", ".parquet")
    try:
        runs = read_grid(grid)
        # The grid's instance files are inputs too, known once the grid is read.
        files = sorted(
            {r.source for r in runs if r.source is not None and os.path.isfile(r.source)}
        )
        refuse_overlap([("instance file", f) for f in files], [("-o/--output", output)])
        table = run_campaign(
            runs, output, workers=args.workers, scheduler=args.scheduler, progress=not args.quiet
        )
    except GridError as exc:
        raise UsageError(str(exc)) from None
    runs_done = table.drop_duplicates(["instance", "method", "seed"]).shape[0]
    print(f"{runs_done} runs, {len(table)} rows written to {output}")
    return 0
