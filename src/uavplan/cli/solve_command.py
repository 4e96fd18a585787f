"""``uavplan solve``: any problem, any method, through the one pipeline (:func:`uavplan.solve`)."""

from __future__ import annotations

import argparse
import dataclasses
import math
import signal
import sys
from typing import Any

from tqdm import tqdm

from ..compare import gaps
from ..heuristics import Generation
from ..model import Instance
from ..model.option_error import OptionError
from ..solvers import Result, Status, solve
from ..solvers.pipeline.options import OPTIONS
from ..solvers.pipeline.registry import CERTIFY, find, options_of
from ..solvers.pipeline.task import Task, make_task
from .failures import NOT_PROVED, Interrupted
from .sweep_display import SweepDisplay
from .usage import (
    as_json,
    as_usage,
    instance_of,
    parse_weights,
    reliability_of,
    turning_of,
    writable,
    writable_figure,
)


def flag_options(args: argparse.Namespace, instance: Instance | None) -> dict[str, Any]:
    """The solve options the flags give (``None``: not given)."""
    options = {name: getattr(args, name, None) for name, o in OPTIONS.items() if o.flag}
    if args.weights is not None:
        options["weights"] = parse_weights(args.weights)
    options["turning"] = turning_of(args, instance)
    options["reliability"] = reliability_of(args, instance)
    return options


def run(args: argparse.Namespace) -> int:
    """Run ``uavplan solve``; return the exit code (0: a path, 1: none)."""
    try:
        # Usage first, before the instance is read: the registry decides what applies.
        job = make_task(args.problem, args.method, args.objective, **flag_options(args, None))
    except OptionError as exc:
        raise as_usage(exc, args) from None
    if args.plot:
        writable_figure(args.plot)
    if args.certificate:
        writable(args.certificate, ".json")
    instance = instance_of(args)
    options = flag_options(args, instance)
    heuristic = job.method != CERTIFY and not find(job.problem, job.method).exact
    ga = heuristic and "on_generation" in options_of(job.problem, job.method, None)
    bar = _generations_bar(args, ga, options)
    display = SweepDisplay(args.quiet, args.progress)
    try:
        with bar, display:
            result = solve(
                instance, args.method, args.objective, problem=args.problem,
                progress=display.say, on_step=display.step, certificate=args.certificate,
                source=_source(args), **options,
            )  # fmt: skip
    except OptionError as exc:
        raise as_usage(exc, args) from None
    except Interrupted as exc:
        exc.output = _partial(display, instance, args, exc, job.with_options(**options))
        raise
    if heuristic and result.front:
        _measure(instance, result, args, options)
    if args.plot and result.front:
        _plot(instance, result, args, heuristic)
    if args.json:
        print(as_json(result.as_dict()))
    else:
        _print(result, args, heuristic)
    if args.certificate and not args.json:
        print(f"certificate written to {args.certificate}")
    if not result.front:
        return 1
    if args.require_optimal and not proved(result):
        unproved = [str(p.corrections) for p in result.front if p.status is not Status.OPTIMAL]
        which = (
            f"; not proved: the points with {', '.join(unproved)} corrections" if unproved else ""
        )
        print(
            f"uavplan: not proved optimal (--require-optimal): status {result.status.value}{which}",
            file=sys.stderr,
        )
        return NOT_PROVED
    return 0


def _partial(
    display: SweepDisplay,
    instance: Instance,
    args: argparse.Namespace,
    exc: Interrupted,
    job: Task,
) -> str | None:
    """What an interrupted solve prints: the points its sweep proved, status interrupted, as
    text or JSON (``None`` if no sweep reported a step)."""
    why = f"interrupted by {signal.Signals(exc.signum).name}"
    partial = display.partial(
        instance.name, job.problem, job.objective, why,
        job.turning_for(instance), job.reliability_for(instance),
    )  # fmt: skip
    if partial is None:
        return None
    if args.json:
        return as_json(partial.as_dict()) + "\n"
    return f"{partial.summary()}\n{partial.reason}\n"


def _source(args: argparse.Namespace) -> str | None:
    """The source a certificate records: the instance's name or path; none for standard
    input, which nobody can reopen (verify is then given the instance)."""
    if not args.certificate or args.instance == "-":
        return None
    return str(args.instance)


def proved(result: Result) -> bool:
    """Whether the answer is proved: the whole front found and every point optimal."""
    return result.status is Status.OPTIMAL and all(p.status is Status.OPTIMAL for p in result.front)


def _generations_bar(args: argparse.Namespace, ga: bool, options: dict[str, Any]) -> tqdm:
    """A progress bar over a GA's generations, on a terminal only (silent for other methods
    and with --quiet)."""
    total = args.generations or OPTIONS["generations"].default
    # disable=None: tqdm draws the bar only when stderr is a terminal (no \r in a log file)
    bar = tqdm(
        total=total, desc=args.method, unit="gen", file=sys.stderr,
        disable=True if args.quiet or not ga else None, leave=False,
    )  # fmt: skip

    def tick(gen: Generation) -> None:
        bar.update(1)
        if math.isfinite(gen.best_feasible_cost):
            bar.set_postfix(best=f"{gen.best_feasible_cost:.4f}", refresh=False)

    if ga:
        options["on_generation"] = tick
    return bar


def _measure(instance: Instance, result: Result, args: argparse.Namespace, options: dict) -> None:
    """A heuristic's gaps to the exact front (label-setting), into its stats."""
    exact = solve(instance, "label", problem=args.problem, turning=options["turning"])
    preference = options["preference"] if options["preference"] is not None else 0.5
    g = gaps(instance, result.front[0], exact.front, preference)
    result.stats["exact"] = {**dataclasses.asdict(g), "exact_runtime_s": exact.runtime}


def _plot(instance: Instance, result: Result, args: argparse.Namespace, heuristic: bool) -> None:
    from ..plotting import plot_paths

    what = (
        f"{result.objective} ({result.method})"
        if args.problem == 3
        else (f"{'path' if heuristic else 'front'} ({result.method})")
    )
    plot_paths(
        instance,
        [p.report for p in result.front],
        f"{instance.name}: Problem {args.problem} {what}",
        args.plot,
        front=result.front,
    )


def _print(result: Result, args: argparse.Namespace, heuristic: bool) -> None:
    """The human-readable answer: the front, the proof, the heuristic's gap."""
    print(result.summary())
    for e in result.stats.get("problem1_optima", []):
        print(
            f"Problem 1 optimum with {e['corrections']} corrections ({e['length']:.4f} m): "
            f"probability {e['probability']:.6g} (= {e['probability_fraction']})"
        )
    if heuristic and result.front:
        g = result.stats["exact"]
        print(
            f"found by the {result.method} heuristic, which proves nothing. Against the "
            f"exact front ({'label-setting' if args.problem == 1 else 'label enumeration'}): "
            f"{100 * g['gap']:.3f} % above the shortest with at "
            f"most {result.front[0].corrections} corrections ({g['exact_length']:.4f} m), "
            f"{g['extra_corrections']} corrections above the fewest, Eq. 14 value "
            f"{100 * g['weighted_gap']:.3f} % above the best"
        )
    if result.status is Status.OPTIMAL:
        provers = result.proved_by(result.front[0]) if result.front else [result.method]
        if len(provers) > 1:
            print(f"certified: {' and '.join(provers)} agree on every point")
        else:
            print(
                f"proved optimal by {''.join(provers) or result.method}; --method certify "
                "cross-checks it with the other exact method"
            )
    if args.plot and result.front:
        print(f"figure written to {args.plot}")
