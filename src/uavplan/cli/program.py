"""The ``uavplan`` command line: solve, compare, check, convert, generate, export-model, bench,
library, verify, report.

``--problem 2`` (solve, compare, check) flies every leg under a turning radius: ``--radius``,
``--heading-at-a`` and ``--turn-model`` say how (see :mod:`uavplan.model.turning`).
``--problem 3`` (solve, check) makes corrections at unreliable points fail with probability
1 - ``--success``, leaving min(error, ``--cap``) (see :mod:`uavplan.model.reliability`).
``solve``'s choices and usage errors come from the registry (:mod:`uavplan.solvers.registry`).

Exit codes (:mod:`uavplan.cli.failures`): 0 success (``check``: feasible); 1 no path
(``solve``: infeasible, none found within the time limit, or none found by a heuristic) or an
infeasible path (``check``), and nothing else; 2 bad input or usage (one line on stderr,
nothing written); 3 a bug (a method returned a path the checker rejects, the two exact methods
disagree, a heuristic claims to beat the exact front, or any unexpected exception); 130 and 143
interrupted by SIGINT or SIGTERM (every output as it was, or whole). Standard output closed by
its reader (``| head``) ends the command silently with 0.
"""

from __future__ import annotations

import contextlib
import sys

from ..model.files import OutputError
from . import (
    bench_command,
    check_command,
    compare_command,
    convert_command,
    export_command,
    generate_command,
    library_command,
    report_command,
    solve_command,
    verify_command,
)
from .failures import (
    STDOUT,
    Signals,
    StdoutClosed,
    debugging,
    exit_code,
    guarded_stdout,
    report,
    silence_stdout,
)
from .parser import build_parser, joined_values
from .usage import UsageError

COMMANDS = {
    "solve": solve_command.run,
    "compare": compare_command.run,
    "check": check_command.run,
    "convert": convert_command.run,
    "generate": generate_command.run,
    "export-model": export_command.run,
    "bench": bench_command.run,
    "library": library_command.run,
    "verify": verify_command.run,
    "report": report_command.run,
}
"""Subcommand -> the function that runs it and returns the exit code."""


def main(argv: list[str] | None = None) -> int:
    """Run the command line; return the exit code (see :mod:`uavplan.cli.failures`)."""
    argv = sys.argv[1:] if argv is None else list(argv)
    with Signals() as signals:
        try:
            with guarded_stdout():
                args = build_parser().parse_args(joined_values(argv))
                code = COMMANDS[args.command](args)
                sys.stdout.flush()
            return code
        except SystemExit as done:  # --help, --version: argparse's own exit
            with contextlib.suppress(Exception):
                sys.stdout.flush()
            return done.code if isinstance(done.code, int) else 0
        except BaseException as exc:  # noqa: BLE001 - every failure gets its exit code
            code, line = exit_code(exc, signals.received)
            if isinstance(exc, StdoutClosed) or (
                isinstance(exc, OutputError) and exc.path == STDOUT
            ):
                silence_stdout()
            report(code, line, exc, debugging(argv))
            return code


__all__ = ["COMMANDS", "UsageError", "build_parser", "main"]


if __name__ == "__main__":
    sys.exit(main())
