"""Solver calls that SIGINT and SIGTERM interrupt within a second, whatever the solver is doing.

Python runs a signal's handler only in the main thread, between two bytecodes. A solver that
works in C code on the main thread holds that handler back until it calls back into Python or
returns: HiGHS solving the root LP of a MILP calls nothing back for many seconds (its MIP
search checks for an interrupt only between LP solves), CP-SAT and SCIP call back, if at all,
from threads of their own. :func:`run_stoppable` therefore runs the solver call in a thread of
its own and keeps the main thread in Python, waiting for it:

* a signal's handler (the command line's, which raises
  :class:`~uavplan.cli.failures.Interrupted`, or Python's ``KeyboardInterrupt``) runs in the
  main thread at once and raises there;
* the call's ``stop`` then asks the solver to end (HiGHS's interrupt callbacks, MathOpt's
  ``SolveInterrupter``, CP-SAT's ``stop_search``) and the main thread waits up to
  :data:`GRACE` seconds for it to return;
* the exception goes on either way, so the command unwinds (every output removed or whole) and
  exits. A solver that has not returned by then is left to finish its current step in its
  thread (a daemon); :func:`abandoned` says so. The command line ends an interrupted process
  with :func:`os._exit` after its line, so that no exit handler runs beside such a thread; a
  program that catches the interrupt and goes on may call :func:`join_abandoned` first.

The solver's thread blocks SIGINT and SIGTERM, and so do the threads it starts, so the signal
always reaches a thread that can act on it. How soon each solver honours ``stop`` is its own:
each backend's module says, and ``docs/milp.md`` has the table and the measured latency.
"""

from __future__ import annotations

import contextlib
import signal
import threading
from collections.abc import Callable, Iterator
from types import FrameType
from typing import Any, TypeVar

T = TypeVar("T")

SIGNALS = (signal.SIGINT, signal.SIGTERM)
"""The signals that interrupt a solve."""

GRACE = 0.2
"""Seconds an interrupted call is given to return after its ``stop``."""

POLL = 0.05
"""Seconds between two checks of the main thread for a pending signal while it waits."""

_abandoned: list[threading.Event] = []
"""The interrupted calls not yet returned: each one's "returned" event."""


def run_stoppable(call: Callable[[], T], stop: Callable[[], None], grace: float = GRACE) -> T:
    """Return ``call()``, run so that a signal interrupts it at once (module docstring).

    Parameters
    ----------
    call
        The solver call; its exception, if any, is raised here.
    stop
        Asks the solver to end soon; called from the main thread after a signal's handler
        raised, so it must return at once (it may only set a flag the solver reads).
    grace
        Seconds to wait for ``call`` to return after ``stop``.

    Raises
    ------
    BaseException
        What ``call`` raised, or the signal handler's exception.
    """
    if threading.current_thread() is not threading.main_thread():
        return call()  # signals reach only the main thread: nothing to hand over
    outcome: list[Any] = []
    # an Event, not Thread.join: Python 3.11's join, interrupted by a signal's exception, can
    # mark a running thread as ended
    done = threading.Event()

    def target() -> None:
        signal.pthread_sigmask(signal.SIG_BLOCK, SIGNALS)
        try:
            outcome.append((True, call()))
        except BaseException as exc:  # noqa: BLE001 - handed to the caller
            outcome.append((False, exc))
        finally:
            done.set()

    try:
        threading.Thread(target=target, name="uavplan-solver", daemon=True).start()
        while not done.wait(POLL):
            pass
    except BaseException:
        stop()
        if not done.wait(grace):
            _abandoned.append(done)
        raise
    ok, value = outcome[0]
    if not ok:
        raise value
    return value  # type: ignore[no-any-return]


@contextlib.contextmanager
def deferred_signals() -> Iterator[None]:
    """Hold the Python handlers of SIGINT and SIGTERM back for the block, and run the first
    one received when it ends.

    For code where a handler's exception would be lost: Python ignores (prints and drops) an
    exception raised in an at-fork hook, and a signal's handler runs there if the signal
    arrives while the process forks (logging's lock release), so the interrupt would vanish.
    """
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    caught: list[tuple[int, FrameType | None]] = []
    previous: dict[int, Any] = {}
    for s in SIGNALS:
        if callable(signal.getsignal(s)):
            previous[s] = signal.signal(s, lambda n, f: caught.append((n, f)))
    try:
        yield
    finally:
        for number, handler in previous.items():
            signal.signal(number, handler)
        if caught:
            signum, frame = caught[0]
            previous[signum](signum, frame)


def abandoned() -> bool:
    """Whether an interrupted solver call is still running in its thread."""
    return not all(done.is_set() for done in _abandoned)


def join_abandoned(timeout: float | None = None) -> bool:
    """Wait for every interrupted solver call to return (``timeout`` seconds each at most);
    return whether all have."""
    for done in _abandoned:
        done.wait(timeout)
    _abandoned[:] = [done for done in _abandoned if not done.is_set()]
    return not _abandoned


__all__ = [
    "GRACE",
    "POLL",
    "SIGNALS",
    "abandoned",
    "deferred_signals",
    "join_abandoned",
    "run_stoppable",
]
