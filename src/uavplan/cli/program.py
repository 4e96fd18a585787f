"""The command line's program: the commands' table and :func:`run`, which maps every ending to
its exit code and one line (:mod:`uavplan.cli.failures`).

Imported by :func:`uavplan.cli.main` once its start-up signal handlers are installed.
"""

from __future__ import annotations

import contextlib
import os
import sys
from typing import NoReturn

from ..model.files import OutputError, refuse_overlap
from ..solvers.interrupt import abandoned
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
    Interrupted,
    Signals,
    StdoutClosed,
    debugging,
    exit_code,
    guarded_stdout,
    report,
    silence_stdout,
    tracked_stderr,
)
from .parser import build_parser, declared_files, joined_values, refuse_out_of_range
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


def run(argv: list[str], program: bool = False) -> int:
    """Run the command line on ``argv``; return the exit code (see :mod:`uavplan.cli.failures`).

    ``program``: this is the process's own command line (:func:`uavplan.cli.main` without
    arguments), which ends when ``run`` returns: SIGINT and SIGTERM then stay ignored from the
    start of the exit path on, and an interrupted command ends the process here, once its
    line is out: an interrupted solver may still be running in its thread
    (:func:`~uavplan.solvers.interrupt.abandoned`), and the interpreter's own shutdown, which
    has nothing left to clean, would add a few hundred milliseconds on a busy machine.
    """
    with Signals(keep_held=program) as signals, tracked_stderr() as stderr:
        try:
            with guarded_stdout():
                parser = build_parser()
                args = parser.parse_args(joined_values(argv))
                # Before anything is read or written: no output may replace an input.
                refuse_overlap(*declared_files(parser, args))
                refuse_out_of_range(parser, args)
                code = COMMANDS[args.command](args)
                signals.hold()
                sys.stdout.flush()
            return code
        except SystemExit as done:  # --help, --version: argparse's own exit
            signals.hold()
            with contextlib.suppress(Exception):
                sys.stdout.flush()
            return done.code if isinstance(done.code, int) else 0
        except BaseException as exc:  # noqa: BLE001 - every failure gets its exit code
            signals.hold()  # a second signal must not cut the line short (or exit 1)
            code, line = exit_code(exc, signals.received)
            if isinstance(exc, Interrupted) and exc.output is not None:
                _print_partial(exc.output)
            if isinstance(exc, StdoutClosed) or (
                isinstance(exc, OutputError) and exc.path == STDOUT
            ):
                silence_stdout()
            report(code, line, exc, debugging(argv), stderr.line_open)
            if program and (abandoned() or signals.received is not None):
                _leave(code)
            return code


def _print_partial(output: str) -> None:
    """Print what an interrupted command has to show, whole, before its line (signals are
    held); a reader gone away or a full disk only loses it."""
    with contextlib.suppress(Exception):
        sys.stdout.write(output)
        sys.stdout.flush()


def _leave(code: int) -> NoReturn:
    """End the process now, with ``code``: every output has been removed or written whole
    while the exception unwound, and a solver's C code still running in a thread of its own
    must not meet the interpreter's exit handlers."""
    with contextlib.suppress(Exception):
        sys.stderr.flush()
    with contextlib.suppress(Exception):
        sys.stdout.flush()
    os._exit(code)


__all__ = ["COMMANDS", "UsageError", "build_parser", "run"]
