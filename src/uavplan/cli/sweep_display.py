"""The command line's view of a long solve: a progress bar over an ε-constraint sweep.

:class:`SweepDisplay` receives the sweep's :class:`~uavplan.solvers.step.Step` events (the
``on_step`` option of :func:`uavplan.solve`) and draws them with tqdm on standard error, one
line that shows the budget in hand as k of n (n an upper bound, said so, until the sweep
knows where it ends), the incumbent, the bound, the gap, the points proved and the elapsed
time::

    milp sweep: step 3 of at most 12 (<= 14 corrections) |###   | incumbent 104861.2 m,
    bound 104001.7 m, gap 0.82 %, 2 points proved [41.3 s]

The bar is drawn when standard error is a terminal, never under ``--quiet``, and always
under ``--progress``. Progress lines (the ``progress`` option) go above it through
``tqdm.write``, so the two never break each other's lines.

The display keeps the last step whatever it draws: on SIGINT or SIGTERM
:meth:`SweepDisplay.partial` gives the points proved so far as a :class:`Result` with status
``interrupted``, which the command prints before its last line.
"""

from __future__ import annotations

import math
import sys
import threading
import time
from typing import Any, TypeVar

from tqdm import tqdm

from ..model import Reliability, Turning
from ..solvers import Result, Status
from ..solvers.step import Step

BAR_FORMAT = "{desc} |{bar:12}| {numbers}"
"""The bar's line: the step, the bar, the step's numbers (:class:`_Bar`)."""


class _Bar(tqdm):  # type: ignore[type-arg]
    """A tqdm bar with one more field, ``{numbers}``: tqdm's own postfix comes after a comma."""

    numbers = ""

    @property
    def format_dict(self) -> dict[str, Any]:
        return {**super().format_dict, "numbers": self.numbers}


def shown(quiet: bool, forced: bool, stream: Any = None) -> bool:
    """Whether to draw the bar: never under ``quiet``, always if ``forced``, else only on a
    terminal (a log file gets no carriage returns)."""
    if quiet:
        return False
    if forced:
        return True
    stream = sys.stderr if stream is None else stream
    try:
        return bool(stream.isatty())
    except (AttributeError, ValueError, OSError):
        return False


_B = TypeVar("_B", bound="BarAndLines")


class BarAndLines:
    """A tqdm bar on standard error and the progress lines printed above it, shared by the
    sweep's display and the runs' bar: no bar and no line under ``--quiet``; the bar where
    :func:`shown` says; a bar closed once, after which nothing is drawn (a solver's thread may
    outlive it).

    Parameters
    ----------
    quiet
        ``--quiet``: no bar and no progress lines.
    forced
        ``--progress``: the bar even when standard error is not a terminal.
    """

    def __init__(self, quiet: bool = False, forced: bool = False) -> None:
        self.quiet = quiet
        self.enabled = shown(quiet, forced)
        self._bar: Any = None
        self._lock = threading.Lock()
        self._closed = False

    def say(self, line: str) -> None:
        """Print a progress line (the ``progress`` option), above the bar if there is one."""
        if self.quiet:
            return
        with self._lock:
            if self._bar is not None:
                self._bar.write(line, file=sys.stderr)
            else:
                print(line, file=sys.stderr, flush=True)

    def close(self) -> None:
        """End the bar, its last state left on its own line."""
        with self._lock:
            self._closed = True
            if self._bar is not None:
                self._bar.close()
                self._bar = None

    def __enter__(self: _B) -> _B:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


class SweepDisplay(BarAndLines):
    """Draws a sweep's steps, and keeps the last one for an interrupted front (the parameters
    of :class:`BarAndLines`)."""

    def __init__(self, quiet: bool = False, forced: bool = False) -> None:
        super().__init__(quiet, forced)
        self.last: Step | None = None
        self.began = time.perf_counter()

    def step(self, step: Step) -> None:
        """Take one step of the sweep (the ``on_step`` option)."""
        with self._lock:
            self.last = step
            if not self.enabled or self._closed:  # a solver's thread may outlive the bar
                return
            if self._bar is None:
                self._bar = _Bar(
                    total=step.total, file=sys.stderr, bar_format=BAR_FORMAT, leave=True,
                    dynamic_ncols=True, disable=False,
                )  # fmt: skip
            bar = self._bar
            bar.total = step.total
            bar.n = step.index if step.ended else step.index - 1
            of = f"{step.total}" if step.exact else f"at most {step.total}"
            bar.set_description_str(
                f"{step.method} sweep: step {step.index} of {of} (<= {step.budget} corrections)",
                refresh=False,
            )
            bar.numbers = _numbers(step)
            bar.refresh()

    def partial(
        self,
        instance: str,
        problem: int,
        objective: str,
        why: str,
        turning: Turning | None = None,
        reliability: Reliability | None = None,
    ) -> Result | None:
        """The points proved before an interrupt, as a result with status ``interrupted``
        (``None`` if no sweep reported a step); ``turning``, ``reliability``: Problem 2's or
        3's, for the table."""
        last = self.last
        if last is None:
            return None
        where = "after" if last.ended else "in"
        return Result(
            instance,
            last.method,
            objective,
            list(last.points),
            Status.INTERRUPTED,
            time.perf_counter() - self.began,
            reason=(
                f"{why} {where} step {last.index} of the sweep (at most {last.budget} "
                "corrections): the points listed are proved, the front is unfinished"
            ),
            stats={"interrupted_at": {"step": last.index, "budget": last.budget}},
            problem=problem,
            turning=turning,
            reliability=reliability,
        )


def _numbers(step: Step) -> str:
    inc = f"{step.incumbent:.1f} m" if math.isfinite(step.incumbent) else "-"
    bound = f"{step.bound:.1f} m" if math.isfinite(step.bound) else "-"
    gap = f"{100 * step.gap:.2f} %" if math.isfinite(step.gap) else "-"
    return (
        f"incumbent {inc}, bound {bound}, gap {gap}, {len(step.points)} points proved, "
        f"{step.elapsed:.1f} s"
    )


__all__ = ["SweepDisplay", "shown"]
