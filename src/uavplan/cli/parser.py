"""The argument parser of ``uavplan``, its solve options drawn from the registry.

``solve``'s choices (problems, methods, objectives, backends, formulations, starts, warm
modes) and the help of every option come from :mod:`uavplan.solvers.pipeline.registry` and
:mod:`uavplan.solvers.pipeline.options`, so the command line cannot drift from what the package
solves.
"""

from __future__ import annotations

import argparse
import os
import re
import textwrap
from pathlib import Path

from .. import __version__
from ..model import DATASET_PARAMETERS, TURN_MODELS
from ..model.formulation.names import COLUMN_STEMS, ROW_STEMS
from ..model.generator import CONTEST_DENSITY, CONTEST_UNRELIABLE_SHARE
from ..model.io import REQUIRED_PARAMETERS
from ..model.parameters import parameter_issue
from ..solvers.milp.export import EXPORT_OBJECTIVES, EXPORT_PROBLEMS
from ..solvers.pipeline import registry
from ..solvers.pipeline.accepts import Rule
from ..solvers.pipeline.options import (
    COMMAND_OPTIONS,
    GA_GENERATIONS,
    GA_POPULATION,
    GA_PREFERENCE,
    OPTIONS,
    Option,
)
from .failures import NOT_PROVED
from .usage import Parser, UsageError

LIST_FLAGS = ("--path", "--heading-at-a", "--weights")
"""Flags whose value is a comma-separated list, which may start with a minus sign."""

_NEGATIVE = re.compile(r"^-[0-9.]")


def joined_values(argv: list[str]) -> list[str]:
    """``argv`` with ``FLAG -41,781`` written ``FLAG=-41,781`` for the :data:`LIST_FLAGS`,
    which argparse would otherwise take for an unknown option."""
    out: list[str] = []
    for token in argv:
        if out and out[-1] in LIST_FLAGS and _NEGATIVE.match(token):
            out[-1] = f"{out[-1]}={token}"
        else:
            out.append(token)
    return out


def _reads(action: argparse.Action, what: str, folder: str | None = None) -> None:
    """Declare ``action``'s value an input file (``what`` names it in a refusal); with
    ``folder``, a folder given there is read as its files matching that pattern."""
    action.reads = what  # type: ignore[attr-defined]
    action.folder = folder  # type: ignore[attr-defined]


def _writes(action: argparse.Action) -> None:
    """Declare ``action``'s value an output file (``-``, where accepted, is standard output)."""
    action.writes = True  # type: ignore[attr-defined]


def chosen_actions(
    parser: argparse.ArgumentParser, args: argparse.Namespace
) -> list[argparse.Action]:
    """The actions of ``parser`` and of the subcommands ``args`` chose."""
    out: list[argparse.Action] = []
    for action in parser._actions:
        out.append(action)
        if isinstance(action, argparse._SubParsersAction):
            chosen = getattr(args, action.dest, None)
            if chosen in action.choices:
                out += chosen_actions(action.choices[chosen], args)
    return out


def flag_name(action: argparse.Action) -> str:
    """How a refusal names an argument: its flags (``-o/--output``) or its metavar."""
    return "/".join(action.option_strings) or str(action.metavar or action.dest)


def declared_files(
    parser: argparse.ArgumentParser, args: argparse.Namespace
) -> tuple[list[tuple[str, str]], list[tuple[str, str]]]:
    """The input and output files of the command ``args`` holds, as declared in the parser.

    Returns
    -------
    inputs
        ``(what, path)`` of each input file that exists (a bundled name or ``-`` is none; a
        folder stands for its files of the declared pattern).
    outputs
        ``(flag, path)`` of each output file given (``-`` for standard output is none).
    """
    inputs: list[tuple[str, str]] = []
    outputs: list[tuple[str, str]] = []
    for action in chosen_actions(parser, args):
        value = getattr(args, action.dest, None)
        values = value if isinstance(value, list) else [value]
        for v in values:
            if not isinstance(v, str) or v in ("", "-"):
                continue
            if getattr(action, "writes", False):
                outputs.append((flag_name(action), v))
            what = getattr(action, "reads", None)
            if what is None:
                continue
            folder = getattr(action, "folder", None)
            try:
                if folder is not None and os.path.isdir(v):
                    inputs += [(what, str(f)) for f in sorted(Path(v).glob(folder))]
                elif os.path.lexists(v):
                    inputs.append((what, v))
            except (OSError, ValueError):  # a name no file can have: its reader says so
                continue
    return inputs, outputs


def _parameter(name: str) -> Option:
    words = f"the range of {name} (model.parameters.RANGES)"
    check = Rule("float", words, lambda value: parameter_issue(name, value))
    return Option(name, f"the parameter {name}", check)


NUMBERS: dict[str, Option] = {
    **{name: _parameter(name) for name in REQUIRED_PARAMETERS},
    **COMMAND_OPTIONS,
    **OPTIONS,
}
"""The accepted values of every numeric flag, by its ``dest``: the options of
:func:`uavplan.solve`, the commands' own (:data:`~uavplan.solvers.pipeline.options.COMMAND_OPTIONS`)
and the instance parameters. :func:`build_parser` gives each numeric flag its entry."""


def _declare_numbers(parser: argparse.ArgumentParser) -> None:
    """Give every numeric flag of ``parser`` and its subcommands its :data:`NUMBERS` entry
    (a flag with choices is checked by them)."""
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            for sub in action.choices.values():
                _declare_numbers(sub)
        elif action.type in (int, float) and not action.choices:
            action.accepts = NUMBERS[action.dest]  # type: ignore[attr-defined]


def refuse_out_of_range(parser: argparse.ArgumentParser, args: argparse.Namespace) -> None:
    """Refuse, before the command runs, a numeric flag's value out of its declared range.

    Raises
    ------
    UsageError
        Naming the flag and the accepted values.
    """
    for action in chosen_actions(parser, args):
        accepts: Option | None = getattr(action, "accepts", None)
        value = getattr(args, action.dest, None)
        if accepts is None or value is None or value == action.default:
            continue
        for v in value if isinstance(value, list) else [value]:
            why = accepts.refuse(v)
            if why is not None:
                raise UsageError(f"{action.option_strings[-1]}: {why}")


DESCRIPTION = (
    "Plan UAV trajectories under positioning-error correction constraints, and prove them optimal."
)


def _add_instance_args(p: argparse.ArgumentParser) -> None:
    instance = p.add_argument(
        "instance",
        nargs="?",
        default="dataset1",
        help="bundled name (dataset1, dataset2) or a contest CSV/XLSX or own CSV file, or - "
        "for standard input (default: dataset1)",
    )
    _reads(instance, "instance file")
    g = p.add_argument_group("parameters (for contest files, or to override a file's)")
    g.add_argument(
        "--params", choices=sorted(DATASET_PARAMETERS), help="parameter set of a reference data set"
    )
    for name in REQUIRED_PARAMETERS:
        g.add_argument(f"--{name}", type=float, metavar="X")


def _add_problem_args(p: argparse.ArgumentParser, what: str, problems: tuple[int, ...]) -> None:
    g = p.add_argument_group("problem")
    third = "; 3: unreliable corrections (straight legs)" if 3 in problems else ""
    g.add_argument(
        "--problem",
        type=int,
        choices=problems,
        default=1,
        help=f"1: straight legs; 2: {what} under a minimum turning radius{third} (default: 1)",
    )
    g.add_argument(
        "--radius",
        type=float,
        metavar="M",
        help="Problem 2: minimum turning radius in metres (default: the instance's, 200)",
    )
    g.add_argument(
        "--heading-at-a",
        metavar="free|X,Y,Z",
        help="Problem 2: the heading at A, free (the first leg is straight) or a direction "
        "vector X,Y,Z (default: free)",
    )
    g.add_argument(
        "--turn-model",
        choices=TURN_MODELS,
        help="Problem 2: geometric (turn on the circle, then straight) or paper (its Eqs. "
        "23-26) (default: geometric)",
    )
    if 3 in problems:
        g.add_argument(
            "--success",
            type=float,
            metavar="P",
            help="Problem 3: probability in (0, 1] that a correction at an unreliable point "
            "succeeds (default: the instance's, 0.8)",
        )
        g.add_argument(
            "--cap",
            type=float,
            metavar="E",
            help="Problem 3: a failed correction leaves min(error, E) (default: the instance's, 5)",
        )


def _option(
    g: argparse._ActionsContainer, name: str, kind: type, metavar: str | None = None
) -> None:
    """A solve option's flag, with its choices and help from the options table."""
    o = OPTIONS[name]
    default = "" if o.default is None else f" (default: {o.default})"
    g.add_argument(
        str(o.flag),
        dest=name,
        type=kind,
        choices=o.choices or None,
        metavar=metavar,
        help=f"{o.summary}{default}",
    )


def _method_help() -> str:
    lines = []
    for problem in registry.PROBLEMS:
        names = ", ".join(registry.methods(problem))
        lines.append(f"Problem {problem}: {names}")
    return (
        "certify runs two exact methods that must agree; ga / ga-traditional: the improved "
        "adaptive / traditional GA; astar / astar-basic: the improved sparse / basic A*. "
        + "; ".join(lines)
        + " (default: the objective's first exact method, label)"
    )


def _objective_help() -> str:
    return "; ".join(f"{o.name}: {o.summary}" for o in registry.OBJECTIVES.values()) + (
        " (default: pareto; Problem 3: prob1; the heuristics take none)"
    )


def _add_solve_options(s: argparse.ArgumentParser) -> None:
    """The options of ``uavplan.solve`` (method, objective and the registry's flags), shared
    by ``solve`` and ``report``."""
    s.add_argument("--method", choices=registry.all_methods(), help=_method_help())
    s.add_argument("--objective", choices=list(registry.OBJECTIVES), help=_objective_help())
    _option(s, "budget", int, "K")
    _option(s, "preference", float, "ALPHA")
    heur = s.add_argument_group("heuristic options")
    _option(heur, "seed", int, "N")
    _option(heur, "generations", int, "N")
    _option(heur, "population", int, "N")
    _option(heur, "weights", str, "Q1,Q2,Q3")
    mip = s.add_argument_group("MILP options")
    for name in ("backend", "formulation", "start", "warm"):
        _option(mip, name, str)
    stop = s.add_argument_group("stopping criteria")
    _option(stop, "time_limit", float, "S")


def _add_solve(sub: argparse._SubParsersAction) -> None:
    s = sub.add_parser(
        "solve", help="the exact front (label-setting, MILP or both) or a heuristic's path"
    )
    _add_instance_args(s)
    _add_problem_args(s, "every leg flown", registry.PROBLEMS)
    _add_solve_options(s)
    s.add_argument("--json", action="store_true", help="print one JSON object on stdout")
    plot = s.add_argument(
        "--plot",
        metavar="FILE.png|FILE.svg|FILE.pdf",
        help="write a figure of the front's paths: 3-D trajectory and error profiles",
    )
    _writes(plot)
    s.add_argument(
        "--quiet", action="store_true", help="no progress lines and no progress bar on stderr"
    )
    s.add_argument(
        "--progress",
        action="store_true",
        help="draw the ε-constraint sweep's progress bar (step k of n, incumbent, bound, gap, "
        "elapsed) even when stderr is not a terminal (default: on a terminal only). Ctrl-C "
        "or SIGTERM during a front solve prints the points proved so far with status "
        "interrupted (text or --json), then exits 130 or 143",
    )
    cert = s.add_argument_group("certificates")
    certificate = cert.add_argument(
        "--certificate",
        metavar="FILE.json",
        help="write the answer as a certificate: the instance's SHA-256 and parameters, the "
        "versions, the options and every point's checked waypoints (uavplan verify re-checks it)",
    )
    _writes(certificate)
    cert.add_argument(
        "--require-optimal",
        action="store_true",
        help=f"exit {NOT_PROVED} unless every front point is proved optimal (a heuristic's path, "
        "a time limit or a search limit then fails the command); exit 1 still means no path",
    )


def _add_compare(sub: argparse._SubParsersAction) -> None:
    m = sub.add_parser(
        "compare", help="the heuristics against the exact front: methods x seeds, one table"
    )
    _add_instance_args(m)
    _add_problem_args(m, "every leg flown", (1, 2))
    m.add_argument(
        "--seeds", type=int, default=10, metavar="N", help="seeds 0..N-1 of the GAs (default: 10)"
    )
    m.add_argument(
        "--generations",
        type=int,
        default=GA_GENERATIONS,
        metavar="N",
        help="(default: %(default)s)",
    )
    m.add_argument(
        "--population", type=int, default=GA_POPULATION, metavar="N", help="(default: %(default)s)"
    )
    m.add_argument(
        "--preference",
        type=float,
        default=GA_PREFERENCE,
        metavar="ALPHA",
        help="α of Eq. 14 (default: %(default)s)",
    )
    _writes(m.add_argument("--csv", metavar="FILE.csv", help="also write one row per run"))
    m.add_argument("--json", action="store_true", help="print one JSON object on stdout")
    m.add_argument(
        "--quiet", action="store_true", help="no progress lines and no progress bar on stderr"
    )
    m.add_argument("--progress", action="store_true", help=RUNS_BAR)


def _add_check(sub: argparse._SubParsersAction) -> None:
    c = sub.add_parser("check", help="check a path with the independent checker")
    _add_instance_args(c)
    _add_problem_args(c, "the path flown", registry.PROBLEMS)
    c.add_argument("--path", required=True, help="point numbers, comma-separated: 0,503,...,612")
    c.add_argument(
        "--simulate",
        type=int,
        metavar="N",
        help="Problem 3: also fly N seeded random flights and compare with the exact probability",
    )
    c.add_argument("--seed", type=int, metavar="S", help="seed of --simulate (default: 0)")
    c.add_argument("--json", action="store_true")
    c.add_argument(
        "--quiet",
        action="store_true",
        help="accepted, as by every command (check prints no progress)",
    )


RUNS_BAR = (
    "draw the progress bar over the runs even when stderr is not a terminal (default: on a "
    "terminal only)"
)

EXPORT_DESCRIPTION = (
    "Write the MILP of uavplan solve --method milp, built by the same code and written by "
    "HiGHS's own writer (MPS or LP by the suffix of -o), so that Gurobi, CPLEX, SCIP or HiGHS "
    "can solve it and confirm the optimum. The file is a relaxation: every limit, B's strict "
    "one included, is loosened by the MILP margin (1e-7 times the largest limit), and it holds "
    "none of the no-good rows with which uavplan cuts off a solution the checker rejects. So "
    "check a solution's path with uavplan check, and solve to a relative gap of 1e-9 (HiGHS's "
    "default, 1e-4, accepts a path 0.01% longer than the optimum)."
)


def _export_epilog() -> str:
    """The names of the model file and an example, from the names module's tables."""
    lines = ["names (point numbers; a negative one, -N, is written nN):"]
    for stem in (*COLUMN_STEMS.values(), *ROW_STEMS.values()):
        name, what = stem.split(": ", 1)
        lines.append(f"  {name:<12} {what}")
    lines += [
        "",
        "a third party's optimum, confirmed (the x_I_J at 1 make the path from A):",
        "  uavplan export-model dataset2 --budget 12 -o d2.mps",
        "  highs --model_file d2.mps --options_file gap.txt --solution_file d2.sol",
        "      (gap.txt: mip_rel_gap = 1e-9; Gurobi: MIPGap=1e-9; SCIP: set limits gap 1e-9;",
        "      CPLEX: set mip tolerances mipgap 1e-9)",
        "  uavplan check dataset2 --path 0,163,114,8,309,305,123,45,160,92,93,61,292,326",
    ]
    return "\n".join(lines)


def _add_export(sub: argparse._SubParsersAction) -> None:
    e = sub.add_parser(
        "export-model",
        help="write the MILP uavplan solves as an MPS or LP file, for any MILP solver",
        description=textwrap.fill(EXPORT_DESCRIPTION, 78),
        epilog=_export_epilog(),
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    _add_instance_args(e)
    g = e.add_argument_group("problem")
    g.add_argument(
        "--problem",
        type=int,
        choices=EXPORT_PROBLEMS,
        default=1,
        help="1: straight legs; 3: the paths certain to arrive, every unreliable correction "
        "failing (Problem 2's flown length is not linear) (default: 1)",
    )
    g.add_argument(
        "--success",
        type=float,
        metavar="P",
        help="Problem 3: success probability in (0, 1]; 1 gives Problem 1's model (default: the "
        "instance's, 0.8)",
    )
    g.add_argument(
        "--cap",
        type=float,
        metavar="E",
        help="Problem 3: a failed correction leaves min(error, E) (default: the instance's, 5)",
    )
    m = e.add_argument_group("the model")
    m.add_argument(
        "--formulation",
        choices=OPTIONS["formulation"].choices,
        help="big-m (the paper's) or arc-flow (strengthened) (default: arc-flow; Problem 3: "
        "big-m, its only one)",
    )
    m.add_argument(
        "--objective",
        choices=EXPORT_OBJECTIVES,
        default="min-length",
        help="min-length: the length, with --budget the front point at K; min-corrections: the "
        "corrections (ties of either are not broken: the file is one stage); weighted: Eq. 14 "
        "with --preference (default: min-length)",
    )
    m.add_argument(
        "--budget", type=int, metavar="K", help="at most K corrections (default: any number)"
    )
    m.add_argument(
        "--preference",
        type=float,
        metavar="ALPHA",
        help="weighted: α in (0, 1) of Eq. 14, the weight of the length",
    )
    _writes(e.add_argument("-o", "--output", required=True, metavar="FILE.mps|FILE.lp"))
    e.add_argument("--quiet", action="store_true", help="do not say what was written")


WRITTEN = "the own CSV file to write, or - for standard output"
WRITTEN_QUIET = "do not say where the instance was written"


def _add_files(sub: argparse._SubParsersAction) -> None:
    v = sub.add_parser("convert", help="write an instance in the project's own CSV format")
    _add_instance_args(v)
    _writes(v.add_argument("-o", "--output", required=True, metavar="FILE.csv", help=WRITTEN))
    v.add_argument("--quiet", action="store_true", help=WRITTEN_QUIET)

    g = sub.add_parser("generate", help="write a contest-like random instance")
    g.add_argument(
        "--area-km",
        type=float,
        nargs="+",
        default=[100.0],
        metavar="KM",
        help="side of the square area, or its x and y extent (default: 100)",
    )
    g.add_argument("--seed", type=int, default=0, help="random seed (default: 0)")
    g.add_argument(
        "--density",
        type=float,
        default=CONTEST_DENSITY,
        metavar="PER_KM2",
        help=f"correction points per km² (default: data set 1's, {CONTEST_DENSITY:.4f})",
    )
    g.add_argument("--vertical-share", type=float, default=0.5, metavar="F")
    g.add_argument("--unreliable-share", type=float, default=CONTEST_UNRELIABLE_SHARE, metavar="F")
    g.add_argument(
        "--params",
        choices=sorted(DATASET_PARAMETERS),
        default="dataset1",
        help="parameter set (default: dataset1)",
    )
    over = g.add_argument_group("parameter values (override the set's)")
    for name in REQUIRED_PARAMETERS:
        over.add_argument(f"--{name}", type=float, metavar="X")
    g.add_argument(
        "--zones", type=int, default=0, metavar="N", help="number of no-fly zones (default: 0)"
    )
    g.add_argument(
        "--zone-radius",
        type=float,
        nargs=2,
        metavar=("LOW", "HIGH"),
        help="range of the zones' radii in metres, only with --zones (default: 1000 5000)",
    )
    g.add_argument("--name", help="instance name (default: gen-<x>x<y>km-s<seed>[-z<N>])")
    _writes(g.add_argument("-o", "--output", required=True, metavar="FILE.csv", help=WRITTEN))
    g.add_argument("--quiet", action="store_true", help=WRITTEN_QUIET)

    _add_export(sub)


def _add_bench(sub: argparse._SubParsersAction) -> None:
    b = sub.add_parser("bench", help="run a campaign: instances x methods x seeds, one table")
    grid = b.add_argument(
        "grid", metavar="GRID.toml", help="the campaign's grid (see uavplan.campaign)"
    )
    _reads(grid, "grid")
    # The results table is read too (its runs are skipped), and rewritten by design.
    table = b.add_argument(
        "-o",
        "--output",
        metavar="FILE",
        help="results table, .csv or .parquet; runs already in it are skipped "
        "(default: GRID-results.csv beside the grid)",
    )
    _writes(table)
    b.add_argument(
        "--workers", type=int, metavar="N", help="local worker processes (default: cores)"
    )
    b.add_argument("--scheduler", metavar="ADDRESS", help="run on this Dask distributed scheduler")
    b.add_argument("--quiet", action="store_true", help="no progress bar")


def _add_library(sub: argparse._SubParsersAction) -> None:
    lib = sub.add_parser(
        "library",
        help="the benchmark library: instances with certified fronts, and heuristic scores",
        description="Generated instances whose Problem 1, 2 and 3 fronts are certified and "
        "stored (docs/library.md): list them, write one, or score methods against the stored "
        "fronts.",
    )
    cmds = lib.add_subparsers(dest="library_command", required=True, parser_class=Parser)
    ls = cmds.add_parser("list", help="the instances, their stored fronts and provers")
    ls.add_argument("--json", action="store_true", help="print one JSON object on stdout")
    ls.add_argument("--quiet", action="store_true", help="accepted, as by every command")
    get = cmds.add_parser("get", help="write a library instance in the own CSV format")
    get.add_argument("name", help="a library name (uavplan library list)")
    _writes(get.add_argument("-o", "--output", required=True, metavar="FILE.csv", help=WRITTEN))
    get.add_argument("--quiet", action="store_true", help=WRITTEN_QUIET)
    sc = cmds.add_parser(
        "score",
        help="gaps of the heuristics and of run files to the stored certified fronts",
        description="Run the heuristics on library instances, read the paths of other "
        "methods from run files (JSON, docs/library.md), check every path and measure its gap "
        "to the stored certified front. Exit 0, or 1 when a run file holds a path the checker "
        "rejects (the table is written all the same).",
    )
    sc.add_argument(
        "--methods",
        nargs="*",
        choices=[m.name for m in registry.METHODS if m.problem == 1 and not m.exact],
        metavar="METHOD",
        help="heuristics to run: ga, ga-traditional, astar, astar-basic (default: all four; "
        "none with --methods alone)",
    )
    sc.add_argument("--instances", nargs="+", metavar="NAME", help="(default: all)")
    runs = sc.add_argument(
        "--runs", nargs="+", metavar="PATH", help="run files, or folders of *.json run files"
    )
    _reads(runs, "run file", folder="*.json")
    sc.add_argument(
        "--problem", type=int, choices=(1, 2), default=1, help="of the heuristics (default: 1)"
    )
    sc.add_argument(
        "--seeds", type=int, default=3, metavar="N", help="GA seeds 0..N-1 (default: 3)"
    )
    sc.add_argument("--generations", type=int, metavar="N", help=f"(default: {GA_GENERATIONS})")
    sc.add_argument("--population", type=int, metavar="N", help=f"(default: {GA_POPULATION})")
    _writes(
        sc.add_argument("-o", "--output", metavar="FILE.csv", help="also write one row per path")
    )
    sc.add_argument("--json", action="store_true", help="print one JSON object on stdout")
    sc.add_argument(
        "--quiet", action="store_true", help="no progress lines and no progress bar on stderr"
    )
    sc.add_argument("--progress", action="store_true", help=RUNS_BAR)


def _add_verify(sub: argparse._SubParsersAction) -> None:
    v = sub.add_parser(
        "verify",
        help="re-check a certificate with the independent checker (and, with --resolve, "
        "by another exact method)",
        description="Exit 0 when every checked claim holds (the verdict names each claim it "
        "did not check: optimality and infeasibility, unless --resolve re-proves them), 1 when "
        "one fails (each named), 2 for a malformed certificate (the field named) or an "
        "instance that cannot be read.",
    )
    _reads(
        v.add_argument("certificate", metavar="FILE.json", help="a certificate of uavplan solve"),
        "certificate",
    )
    instance = v.add_argument(
        "instance",
        nargs="?",
        help="the instance it answers (default: the certificate's source), read with the "
        "certificate's parameters",
    )
    _reads(instance, "instance file")
    v.add_argument(
        "--resolve", action="store_true", help="solve again by another exact method and compare"
    )
    v.add_argument("--time-limit", type=float, metavar="S", help="seconds for --resolve")
    v.add_argument("--json", action="store_true", help="print one JSON object on stdout")
    v.add_argument("--quiet", action="store_true", help="print only the verdict")


def _add_report(sub: argparse._SubParsersAction) -> None:
    r = sub.add_parser(
        "report",
        help="solve as solve does and write one self-contained interactive HTML page: the "
        "front, its paths in 3-D, each path's errors and legs, and the certificate's provenance",
        description="Solve as uavplan solve does (the same options) and write one HTML file "
        "that works offline: plotly.js inlined, nothing loaded from the network. Exit 0 with a "
        "path, 1 with none (the page is written all the same), 2 for bad input or usage.",
    )
    _add_instance_args(r)
    _add_problem_args(r, "every leg flown", registry.PROBLEMS)
    _add_solve_options(r)
    _writes(
        r.add_argument(
            "-o", "--output", required=True, metavar="FILE.html", help="the page to write"
        )
    )
    r.add_argument("--quiet", action="store_true", help="no progress lines, no 'written' line")


def _add_debug(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "--debug",
        action="store_true",
        default=argparse.SUPPRESS,
        help="on an internal error, also print the traceback (or set UAVPLAN_DEBUG=1)",
    )


def build_parser() -> argparse.ArgumentParser:
    """The argument parser of ``uavplan``."""
    parser = Parser(prog="uavplan", description=DESCRIPTION)
    parser.add_argument("--version", action="version", version=f"uavplan {__version__}")
    _add_debug(parser)
    sub = parser.add_subparsers(dest="command", required=True, parser_class=Parser)
    for add in (
        _add_solve, _add_compare, _add_check, _add_files, _add_bench, _add_library, _add_verify,
        _add_report,
    ):  # fmt: skip
        add(sub)
    for command in sub.choices.values():
        _add_debug(command)
    _declare_numbers(parser)
    return parser
