"""``uavplan verify``: re-check a certificate with the independent checker
(:func:`uavplan.solvers.certificates.verify.verify`)."""

from __future__ import annotations

import argparse

from ..solvers.certificates.certificate import read_certificate
from ..solvers.certificates.verify import verify
from .usage import UsageError, as_json


def run(args: argparse.Namespace) -> int:
    """Run ``uavplan verify``; return the exit code (0: every checked claim holds, the verdict
    naming any claim not checked; 1: one fails)."""
    if args.time_limit is not None and not args.resolve:
        raise UsageError("--time-limit: only used with --resolve")
    if args.time_limit is not None and not args.time_limit > 0:
        raise UsageError(
            f"--time-limit: must be a positive number of seconds, got {args.time_limit}"
        )
    document = read_certificate(args.certificate)
    verdict = verify(document, args.instance, resolve=args.resolve, time_limit=args.time_limit)
    if args.json:
        print(
            as_json(
                {
                    "certificate": args.certificate,
                    "holds": verdict.holds,
                    "complete": verdict.complete,
                    "failures": verdict.failures,
                    "checked": verdict.checked,
                    "unchecked": verdict.unchecked,
                    "notes": verdict.notes,
                }
            )
        )
    elif args.quiet:
        print(verdict.summary().splitlines()[-1])
        for failure in verdict.failures:
            print(f"FAILED: {failure}")
    else:
        print(verdict.summary())
    return 0 if verdict.holds else 1
