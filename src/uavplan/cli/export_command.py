"""``uavplan export-model``: the MILP the package solves, as an MPS or LP file.

The file is written by HiGHS's own writer from the model a MILP solve builds
(:func:`uavplan.solvers.milp.export.export_model`); its columns and rows are named after the
points and legs they stand for (:mod:`uavplan.model.formulation.names`).
"""

from __future__ import annotations

import argparse

from ..model.option_error import OptionError
from ..solvers.milp.export import MODEL_SUFFIXES, export_model
from .usage import as_usage, instance_of, reliability_of, writable


def run(args: argparse.Namespace) -> int:
    """Run ``uavplan export-model``: build the MILP and write it to ``--output``."""
    writable(args.output, *MODEL_SUFFIXES)
    instance = instance_of(args)
    reliability = reliability_of(args, instance)
    try:
        written = export_model(
            instance,
            args.output,
            formulation=args.formulation,
            objective=args.objective,
            budget=args.budget,
            preference=args.preference,
            problem=args.problem,
            reliability=reliability,
        )
    except OptionError as exc:
        raise as_usage(exc, args) from None
    if not args.quiet:
        print(written.summary())
    return 0
