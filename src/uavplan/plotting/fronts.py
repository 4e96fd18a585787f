"""Fronts: the (corrections, length) Pareto front in 2-D, and Problem 3's (probability,
corrections, length) front in 3-D.

A point is anything with ``corrections`` and ``length`` attributes (a
:class:`~uavplan.solvers.FrontPoint`, a heuristic's point) or a ``(corrections, length)``
pair; Problem 3 points also carry ``probability``.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure

from .style import EXACT, SERIES, new_axes, styled


def _kl(point: Any) -> tuple[int, float]:
    if isinstance(point, tuple | list):
        return int(point[0]), float(point[1])
    return int(point.corrections), float(point.length)


@styled
def pareto_front(
    series: Mapping[str, Sequence[Any]] | Sequence[Any],
    *,
    supported: Sequence[bool] | None = None,
    title: str | None = None,
    ax: Axes | None = None,
) -> Figure:
    """Draw a (corrections, length) front, and other methods' points beside it.

    Parameters
    ----------
    series
        A front, or a mapping from a label to points. The first entry is drawn as the front:
        its points joined by the staircase that bounds the region they dominate. The others
        are drawn as markers (heuristic runs, another problem's front).
    supported
        Optional, one flag per point of the first entry: whether some weighted sum (Eq. 14)
        reaches it (:func:`uavplan.solvers.milp.eq14.weighted_ranges`). Supported points are joined
        by the lower convex hull; unsupported ones are drawn hollow.
    title
        Axes title.
    ax
        Axes to draw into; by default a new figure of size ``SIZES["front"]``.

    Raises
    ------
    ValueError
        If ``supported`` does not give one flag per point of the front.

    Examples
    --------
    >>> import uavplan
    >>> from uavplan import plotting
    >>> exact = uavplan.solve(uavplan.load("dataset1"))
    >>> fig = plotting.pareto_front(exact.front, supported=[True, True])
    >>> [p.corrections for p in exact.front]
    [8, 9]
    """
    items = list(series.items()) if isinstance(series, Mapping) else [("exact front", series)]
    if supported is not None and (not items or len(supported) != len(items[0][1])):
        front_size = len(items[0][1]) if items else 0
        raise ValueError(f"supported: {len(supported)} flags for a front of {front_size} points")
    fig, ax = new_axes("front", ax)
    for i, (label, points) in enumerate(items):
        flags_in = supported if i == 0 and supported is not None else [True] * len(points)
        rows = sorted((*_kl(p), bool(f)) for p, f in zip(points, flags_in))
        if not rows:
            continue
        k = np.array([r[0] for r in rows])
        length = np.array([r[1] for r in rows]) / 1000.0
        if i == 0:
            _front(ax, k, length, np.array([r[2] for r in rows]), label, supported is not None)
        else:
            colour = SERIES[(i - 1) % len(SERIES)]
            jitter = (i - (len(items) - 1) / 2) * 0.06
            ax.scatter(k + jitter, length, s=22, marker="x", color=colour, label=label, zorder=2)
    ax.set_xlabel("corrections")
    ax.set_ylabel("length (km)")
    ks = [_kl(p)[0] for _, points in items for p in points]
    if ks:
        ax.set_xlim(min(ks) - 0.4, max(ks) + 0.7)
        step = max(1, (max(ks) - min(ks)) // 10 + 1)
        ax.set_xticks(range(min(ks), max(ks) + 1, step))
    ax.set_title(title if title is not None else "Pareto front")
    ax.legend(fontsize=7)
    return fig


def _front(
    ax: Axes, k: np.ndarray, length: np.ndarray, flags: np.ndarray, label: str, hull: bool
) -> None:
    """The front: its staircase, its points, and with ``hull`` the supported points joined
    and the unsupported ones hollow."""
    ax.step(np.append(k, k[-1] + 0.6), np.append(length, length[-1]), where="post",
            color=EXACT, lw=1.0, alpha=0.5)  # fmt: skip
    ax.scatter(k[flags], length[flags], s=40, c=EXACT, zorder=3, label=label)
    if not hull:
        return
    ax.plot(k[flags], length[flags], "--", color=EXACT, lw=0.9,
            label="supported points (reached by Eq. 14)")  # fmt: skip
    if (~flags).any():
        ax.scatter(k[~flags], length[~flags], s=40, facecolors="white", edgecolors=EXACT,
                   zorder=3, label="unsupported (no weight reaches it)")  # fmt: skip


@styled
def probability_front(points: Sequence[Any], *, title: str | None = None, ax: Any = None) -> Figure:
    """Draw Problem 3's (probability, corrections, length) front in 3-D.

    Each point stands on a stem from the floor, coloured by its probability, and is labelled
    with it: what certainty costs reads as the climb in corrections and length towards P = 1.

    Parameters
    ----------
    points
        Front points with ``corrections``, ``length`` and ``probability``.
    title
        Axes title.
    ax
        A 3-D axes to draw into; by default a new figure of size ``SIZES["front3d"]``.

    Examples
    --------
    >>> import uavplan
    >>> from uavplan import plotting
    >>> inst = uavplan.load("dataset1")
    >>> tradeoff = uavplan.solve(inst, problem=3, objective="tradeoff", budget=9)
    >>> fig = plotting.probability_front(tradeoff.front)
    >>> sorted(p.probability for p in tradeoff.front)
    [0.512, 0.64, 0.8, 1.0]
    """
    fig, ax = new_axes("front3d", ax, projection="3d")
    k = np.array([p.corrections for p in points], dtype=float)
    length = np.array([p.length for p in points]) / 1000.0
    prob = np.array([p.probability for p in points], dtype=float)
    floor = float(prob.min()) * 0.9 if len(prob) else 0.0
    for a, b, c in zip(k, length, prob):
        ax.plot([a, a], [b, b], [floor, c], color="#999999", lw=0.8)
    art = ax.scatter(k, length, prob, c=prob, cmap="viridis", vmin=0.0, vmax=1.0, s=40,
                     depthshade=False)  # fmt: skip
    for a, b, c in zip(k, length, prob):
        ax.text(a, b, c, f" {c:.3g}", fontsize=7)
    ax.figure.colorbar(art, ax=ax, shrink=0.6, pad=0.1, label="probability of reaching B")
    if len(k):
        ax.set_xticks(range(int(k.min()), int(k.max()) + 1))
    ax.set_xlabel("corrections")
    ax.set_ylabel("length (km)")
    ax.set_zlabel("probability")
    ax.set_title(title if title is not None else "probability-corrections-length front")
    return fig
