"""``uavplan report``: solve as ``solve`` does, then write the interactive HTML report.

The solve is :func:`uavplan.solve` with ``solve``'s own options (the same flags, validated by
the same registry); the page is :func:`uavplan.html_report.report`'s, its provenance the
certificate of that solve (:func:`~uavplan.solvers.certificates.certificate.certificate_of`, with
the solve's task and times). The output is checked before the solve and written whole or not at all.
"""

from __future__ import annotations

import argparse

from ..html_report import SUFFIX, report
from ..model.extras import require
from ..model.option_error import OptionError
from ..solvers import solve
from ..solvers.certificates.certificate import certificate_of, now
from ..solvers.pipeline.task import make_task
from .solve_command import flag_options
from .usage import DASH, as_usage, instance_of, progress_printer, writable


def run(args: argparse.Namespace) -> int:
    """Run ``uavplan report``; return the exit code (0: a path, 1: none; the page is written
    either way)."""
    try:
        # Usage first, before the instance is read: the registry decides what applies.
        make_task(args.problem, args.method, args.objective, **flag_options(args, None))
    except OptionError as exc:
        raise as_usage(exc, args) from None
    writable(args.output, SUFFIX)
    require("uavplan report", "plotly")  # the page's figures: an extra, refused before the solve
    instance = instance_of(args)
    options = flag_options(args, instance)
    try:
        task = make_task(args.problem, args.method, args.objective, **options)
        started = now()
        result = solve(
            instance, args.method, args.objective, problem=args.problem,
            progress=progress_printer(args.quiet), **options,
        )  # fmt: skip
        finished = now()
    except OptionError as exc:
        raise as_usage(exc, args) from None
    source = None if args.instance == DASH else str(args.instance)
    document = certificate_of(
        instance, result, task, started=started, finished=finished, source=source
    )
    report(instance, result, args.output, certificate=document)
    if not args.quiet:
        print(result.summary())
        print(f"report written to {args.output}")
    return 0 if result.front else 1
