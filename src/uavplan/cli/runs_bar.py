"""The command line's progress over many runs (``compare``, ``library score``): a tqdm bar.

:class:`RunsBar` counts the :class:`~uavplan.run_done.RunDone` events of a campaign, one tick
a run, with the run last done beside the bar. Like the sweep's bar
(:mod:`uavplan.cli.sweep_display`) it is drawn when standard error is a terminal, never under
``--quiet``, and always under ``--progress``; the per-run progress lines go above it.
"""

from __future__ import annotations

import sys

from tqdm import tqdm

from ..run_done import RunDone
from .sweep_display import BarAndLines


class RunsBar(BarAndLines):
    """A bar over a campaign's runs, and its progress lines.

    Parameters
    ----------
    what
        The bar's name (the command).
    quiet, forced
        As for :class:`~uavplan.cli.sweep_display.BarAndLines`.
    """

    def __init__(self, what: str, quiet: bool = False, forced: bool = False) -> None:
        super().__init__(quiet, forced)
        self.what = what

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


__all__ = ["RunsBar"]
