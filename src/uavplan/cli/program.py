"""The command line's program: the commands' table and :func:`run`, which maps every ending to
its exit code and one line (:mod:`uavplan.cli.failures`).

Imported by :func:`uavplan.cli.main` once its start-up signal handlers are installed.
"""

from __future__ import annotations

import argparse
import contextlib
import importlib
import os
import sys
from collections.abc import Callable
from typing import NoReturn

from ..model.files import OutputError, refuse_overlap
from ..solvers.interrupt import abandoned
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


def _on_first_use(module: str) -> Callable[[argparse.Namespace], int]:
    """The ``run`` of ``uavplan.cli.<module>``, imported when its command runs: a command
    loads its own module's libraries and nobody else's."""

    def run(args: argparse.Namespace) -> int:
        command = importlib.import_module(f".{module}", __package__)
        return int(command.run(args))

    run.__name__ = run.__qualname__ = f"{module}.run"
    return run


COMMANDS = {
    "solve": _on_first_use("solve_command"),
    "compare": _on_first_use("compare_command"),
    "check": _on_first_use("check_command"),
    "convert": _on_first_use("convert_command"),
    "generate": _on_first_use("generate_command"),
    "export-model": _on_first_use("export_command"),
    "bench": _on_first_use("bench_command"),
    "library": _on_first_use("library_command"),
    "verify": _on_first_use("verify_command"),
    "report": _on_first_use("report_command"),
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
