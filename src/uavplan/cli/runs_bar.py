"""The command line's progress over many runs (``compare``, ``library score``): a tqdm bar.

:class:`RunsBar` counts the :class:`~uavplan.run_done.RunDone` events of a campaign, one tick
a run, with the run last done beside the bar. Like the sweep's bar
(:mod:`uavplan.cli.sweep_display`) it is drawn when standard error is a terminal, never under
``--quiet``, and always under ``--progress``; the per-run progress lines go above it.
"""

from __future__ import annotations

import sys
import threading

from tqdm import tqdm

from ..run_done import RunDone
from .sweep_display import shown


class RunsBar:
    """A bar over a campaign's runs, and its progress lines.

    Parameters
    ----------
    what
        The bar's name (the command).
    quiet
        ``--quiet``: no bar and no lines.
    forced
        ``--progress``: the bar even when standard error is not a terminal.
    """

    def __init__(self, what: str, quiet: bool = False, forced: bool = False) -> None:
        self.what, self.quiet = what, quiet
        self.enabled = shown(quiet, forced)
        self._bar: tqdm | None = None  # type: ignore[type-arg]
        self._lock = threading.Lock()
        self._closed = False

    def done(self, run: RunDone) -> None:
        """Count one run (the ``on_run`` callable)."""
        with self._lock:
            if not self.enabled or self._closed:
                return
            if self._bar is None:
                self._bar = tqdm(
                    total=run.total, desc=self.what, unit="run", file=sys.stderr, leave=True,
                    dynamic_ncols=True, disable=False,
                )  # fmt: skip
            self._bar.set_postfix_str(f"{run.label} ({run.seconds:.2f} s)", refresh=False)
            self._bar.update(run.index - self._bar.n)
            self._bar.refresh()

    def say(self, line: str) -> None:
        """Print a progress line, above the bar if there is one."""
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

    def __enter__(self) -> RunsBar:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


__all__ = ["RunsBar"]
