"""``uavplan generate``: a seeded contest-like instance, written in the project's own CSV."""

from __future__ import annotations

import argparse
import dataclasses

from ..model import DATASET_PARAMETERS, ParameterError, generate
from ..model.io import REQUIRED_PARAMETERS
from .usage import DASH, UsageError, writable, write_own


def run(args: argparse.Namespace) -> int:
    """Run ``uavplan generate``: a seeded contest-like instance (``-o -``: on standard output)."""
    if args.output != DASH:
        writable(args.output, ".csv")
    if len(args.area_km) > 2:
        raise UsageError("--area-km: give one side, or the x and y extent")
    area = args.area_km[0] if len(args.area_km) == 1 else (args.area_km[0], args.area_km[1])
    overrides = {k: getattr(args, k) for k in REQUIRED_PARAMETERS if getattr(args, k) is not None}
    try:
        params = dataclasses.replace(DATASET_PARAMETERS[args.params], **overrides)
        instance = generate(
            area,
            seed=args.seed,
            density=args.density,
            vertical_share=args.vertical_share,
            unreliable_share=args.unreliable_share,
            params=params,
            name=args.name,
            zones=args.zones,
            zone_radius=None if args.zone_radius is None else tuple(args.zone_radius),
        )
    except ParameterError as exc:
        raise UsageError(f"--{exc.field.replace('_', '-')}: {exc.reason}") from None
    write_own(instance, args.output, args.quiet)
    return 0
