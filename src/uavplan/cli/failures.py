"""How every command ends: its exit code and, on failure, one line on stderr.

===== =================================================== =========================================
exit  meaning                                             how
===== =================================================== =========================================
0     success (``check``: a feasible path)                the command returns 0
0     standard output closed by its reader (``| head``)   :class:`StdoutClosed`, silent
1     no path, or an infeasible path (``check``)          the command returns 1, never an exception
2     bad input or usage; nothing written                 :data:`BAD_INPUT` (and out of memory)
3     a bug                                               :data:`BUGS`, or any other exception
4     a path, not proved optimal (``--require-optimal``)  ``solve`` returns :data:`NOT_PROVED`
130   interrupted by SIGINT (Ctrl-C)                      :class:`Signals`
143   terminated by SIGTERM                               :class:`Signals`
===== =================================================== =========================================

A reader that closes standard output early (``uavplan solve | head -1``) has taken what it
asked for: the command stops there, silently, with 0 (not 141, which shells and ``set -o
pipefail`` would report as a failure of the pipeline).

Exit 1 only ever means what it says: an exception can never end in 1. A bug's line says so and
names the exception; ``--debug`` (or ``UAVPLAN_DEBUG=1`` in the environment) adds the traceback.
Every output goes through :func:`uavplan.model.files.atomic_path`, which removes its temporary
file on any exception: SIGINT and SIGTERM are exceptions here (:class:`Interrupted`), so an
interrupted command leaves each output as it was or whole.
"""

from __future__ import annotations

import errno
import os
import signal
import sys
import threading
import traceback
from collections.abc import Iterator
from contextlib import contextmanager
from types import FrameType
from typing import Any, TextIO

from ..model import InstanceError, ParameterError
from ..model.extras import MissingExtra
from ..model.files import OutputError
from ..model.option_error import OptionError
from ..model.quoting import cut
from ..solvers import CertificationError, CheckerRejected
from ..solvers.certificates.certificate import CertificateError
from .usage import UsageError

DEBUG_ENV = "UAVPLAN_DEBUG"
"""Environment variable that, set to anything but ``""`` or ``0``, prints a bug's traceback."""

BAD_INPUT: tuple[type[BaseException], ...] = (
    UsageError,
    InstanceError,
    OptionError,
    OutputError,
    ParameterError,
    CertificateError,
    MissingExtra,
)
"""Exceptions that are bad input or usage: exit 2, their message as the line (a feature whose
extra is not installed, :class:`~uavplan.model.extras.MissingExtra`, is a usage error: it names
the extra to install)."""

NOT_PROVED = 4
"""``solve --require-optimal``: a path was found, but not every front point is proved
optimal. Only that flag gives it, so that 0 can mean "proved" to a script that asks."""

BUGS: tuple[type[BaseException], ...] = (CheckerRejected, CertificationError)
"""Exceptions the package raises when one of its methods is wrong: exit 3."""

STDOUT = "standard output"
"""The name :class:`~uavplan.model.files.OutputError` gives standard output."""

SIGNALS = (signal.SIGINT, signal.SIGTERM)
"""The signals that end a command with 128 + their number, outputs whole or as they were."""


class Interrupted(BaseException):
    """SIGINT or SIGTERM, raised where the program was, so that cleanups run.

    A command that has something whole to show for the work done (``solve``: the front
    points proved so far) puts it in :attr:`output`; :func:`uavplan.cli.program.run` prints
    it on standard output, with the signals held, before the command's last line.
    """

    def __init__(self, signum: int) -> None:
        self.signum = signum
        self.output: str | None = None
        super().__init__(signal.Signals(signum).name)


class StdoutClosed(Exception):
    """Standard output's reader went away (a closed pipe)."""


class _Stdout:
    """Standard output, its write errors turned into :class:`StdoutClosed` or
    :class:`~uavplan.model.files.OutputError` (a full disk, ``/dev/full``)."""

    def __init__(self, stream: TextIO) -> None:
        self._stream = stream

    def _guard(self, call: Any, *args: Any) -> Any:
        try:
            return call(*args)
        except BrokenPipeError:
            raise StdoutClosed from None
        except OSError as exc:
            if exc.errno == errno.EPIPE:
                raise StdoutClosed from None
            raise OutputError(STDOUT, f"could not be written ({exc.strerror or exc})") from None

    def write(self, text: str) -> int:
        return int(self._guard(self._stream.write, text))

    def flush(self) -> None:
        self._guard(self._stream.flush)

    def __getattr__(self, name: str) -> Any:
        return getattr(self._stream, name)


class Signals:
    """While active (main thread only), SIGINT and SIGTERM raise :class:`Interrupted`.

    ``received`` keeps the first signal, so that an interrupt which a solver's C code turned
    into an error of its own (HiGHS reports "Solve error") still ends as an interrupt.
    :meth:`hold` starts the exit path: from then on both signals are ignored, so that nothing
    cuts the command's last line short or turns its exit code into a traceback's 1. With
    ``keep_held`` (the process's own command line, which ends next) they stay ignored after the
    block; otherwise the previous handlers are restored.
    """

    def __init__(self, keep_held: bool = False) -> None:
        self.received: int | None = None
        self.keep_held = keep_held
        self._previous: dict[int, Any] = {}
        self._held = False

    def hold(self) -> None:
        """Ignore SIGINT and SIGTERM from now on (the exit path has started)."""
        self._held = True
        for s in self._previous:
            signal.signal(s, signal.SIG_IGN)

    def _handle(self, signum: int, frame: FrameType | None) -> None:
        if self.received is None:
            self.received = signum
        raise Interrupted(signum)

    def __enter__(self) -> Signals:
        if threading.current_thread() is threading.main_thread():
            for s in SIGNALS:
                if signal.getsignal(s) is not signal.SIG_IGN:  # ignored by the parent: stays
                    self._previous[s] = signal.signal(s, self._handle)
        return self

    def __exit__(self, *exc: object) -> None:
        if self._held and self.keep_held:
            return
        for s, handler in self._previous.items():
            signal.signal(s, handler)


class _Stderr:
    """Standard error, noting whether the last text written left a line open: a signal can cut
    a progress line between its text and its newline (``print`` writes them apart)."""

    def __init__(self, stream: TextIO) -> None:
        self._stream = stream
        self.line_open = False

    def write(self, text: str) -> int:
        if not text:
            return 0
        self.line_open = True  # until the text is out: a signal may come in between
        written = self._stream.write(text)
        self.line_open = not text.endswith("\n")
        return int(written)

    def __getattr__(self, name: str) -> Any:
        return getattr(self._stream, name)


@contextmanager
def tracked_stderr() -> Iterator[_Stderr]:
    """Route standard error through :class:`_Stderr` for the command's duration."""
    real = sys.stderr
    tracked = _Stderr(real)
    sys.stderr = tracked  # type: ignore[assignment]
    try:
        yield tracked
    finally:
        sys.stderr = real


def debugging(argv: list[str]) -> bool:
    """Whether to print a bug's traceback: ``--debug`` given or :data:`DEBUG_ENV` set."""
    return "--debug" in argv or os.environ.get(DEBUG_ENV, "") not in ("", "0")


def exit_code(exc: BaseException, received: int | None) -> tuple[int, str | None]:
    """The exit code of a command that raised ``exc``, and its line (``None``: silent)."""
    signum = exc.signum if isinstance(exc, Interrupted) else received
    if signum is None and isinstance(exc, KeyboardInterrupt):
        signum = signal.SIGINT
    if signum is not None:
        return 128 + signum, f"uavplan: interrupted by {signal.Signals(signum).name}"
    if isinstance(exc, StdoutClosed):
        return 0, None
    if isinstance(exc, BAD_INPUT):
        return 2, f"uavplan: error: {_one_line(exc)}"
    if isinstance(exc, MemoryError):
        return 2, "uavplan: error: out of memory: the input is too large for this machine"
    if isinstance(exc, BUGS):
        return 3, f"uavplan: internal error (a bug, please report it): {_one_line(exc)}"
    what = f"{type(exc).__name__}: {_one_line(exc)}" if str(exc) else type(exc).__name__
    return 3, (
        f"uavplan: internal error (a bug, please report it): {what} "
        f"(--debug or {DEBUG_ENV}=1 shows the traceback)"
    )


MAX_LINE = 1000
"""The most characters of an exception's message on the stderr line. Messages quote input
through :func:`~uavplan.model.quoting.quote`, a few dozen characters at each place; this bounds
what other code (a schema validator, a library) puts in its message."""


def _one_line(exc: BaseException) -> str:
    return cut(" ".join(str(exc).split()), MAX_LINE)


@contextmanager
def guarded_stdout() -> Iterator[None]:
    """Route standard output through :class:`_Stdout` for the command's duration."""
    real = sys.stdout
    sys.stdout = _Stdout(real)  # type: ignore[assignment]
    try:
        yield
    finally:
        sys.stdout = real


def silence_stdout() -> None:
    """After standard output failed, point it at ``/dev/null`` so that the exit flush of
    Python's own buffer does not fail again (only for the process's real standard output)."""
    if sys.stdout is not sys.__stdout__ or sys.stdout is None:
        return
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        os.close(devnull)
    except (OSError, ValueError):
        pass


def report(
    code: int, line: str | None, exc: BaseException, debug: bool, line_open: bool = False
) -> None:
    """Print the command's line on stderr, with the traceback of a bug when ``debug``; on a
    line of its own when a progress line was left open (``line_open``)."""
    if line is not None:
        sys.stderr.write(("\n" if line_open else "") + line + "\n")
        sys.stderr.flush()
    if debug and code == 3:
        traceback.print_exception(type(exc), exc, exc.__traceback__, file=sys.stderr)


__all__ = [
    "BAD_INPUT",
    "BUGS",
    "NOT_PROVED",
    "DEBUG_ENV",
    "STDOUT",
    "Interrupted",
    "Signals",
    "StdoutClosed",
    "debugging",
    "exit_code",
    "tracked_stderr",
]
