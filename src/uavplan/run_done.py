"""One run of a campaign of runs done: what ``compare`` and ``library score`` report per run."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass


@dataclass(frozen=True)
class RunDone:
    """The ``index``-th of ``total`` runs has ended.

    Attributes
    ----------
    index
        Runs done so far, this one included (from 1).
    total
        Runs to do in all.
    label
        What ran: the instance, the method, the seed.
    seconds
        How long it took.
    """

    index: int
    total: int
    label: str
    seconds: float


OnRun = Callable[[RunDone], None]
"""Receives each :class:`RunDone`."""

__all__ = ["OnRun", "RunDone"]
