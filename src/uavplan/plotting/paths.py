"""Paths: the 3-D trajectory and the error sawtooth along it.

A Problem 2 path (a report of ``check(..., problem=2)``) is drawn as flown: each leg's turning
arc, then its straight part (:func:`flown_pieces`). The paper's turning model has no
geometry -- only a length -- so its legs are drawn as chords. An instance's no-fly zones are
drawn as translucent surfaces (:mod:`.zones`).
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure

from ..model import CheckReport, Instance, Kind
from ..model.flown_leg import FlownLeg, arc_points, turn_leg
from ..model.zones import Zone
from .flown import flown_pieces, flown_polyline, path_label, sawtooth
from .style import (
    EXACT,
    HORIZONTAL,
    KIND_COLOURS,
    KIND_LABELS,
    SERIES,
    UNRELIABLE,
    VERTICAL,
    new_axes,
    styled,
)
from .zones import draw_zones

FEW_POINTS = 40
"""Instances with at most this many points are drawn with larger markers and point numbers."""


@styled
def trajectory(
    instance: Instance,
    reports: Sequence[CheckReport] = (),
    *,
    labels: Sequence[str] | None = None,
    title: str | None = None,
    unreliable: bool | None = None,
    zones: Sequence[Zone] | None = None,
    ax: Any = None,
) -> Figure:
    """Draw the points by kind, the no-fly zones and each checked path as flown, in 3-D (km).

    Parameters
    ----------
    instance
        The instance. Small instances (at most ``FEW_POINTS`` points) show every point's
        number.
    reports
        Checked paths (:func:`uavplan.check`); Problem 2 geometric reports show their arcs.
    labels
        Legend entries, one per report (default: :func:`path_label`).
    title
        Axes title (default: the instance's name).
    unreliable
        Ring the unreliable points (default: when a report is of Problem 3).
    zones
        No-fly zones to draw as translucent surfaces, numbered (and named) beside them when
        there are at most :data:`~uavplan.plotting.zones.LEGIBLE` (default: the instance's
        ``zones``; ``()`` draws none). A cylinder unbounded below or above is cut off at the
        figure's height range (:func:`~uavplan.plotting.zones.z_range`).
    ax
        A 3-D axes to draw into; by default a new figure of size ``SIZES["trajectory"]``.

    Returns
    -------
    Figure
        The figure drawn into.

    Raises
    ------
    ValueError
        If ``labels`` does not give one entry per report.

    Examples
    --------
    >>> import uavplan
    >>> from uavplan import plotting
    >>> inst = uavplan.load("dataset2")
    >>> report = uavplan.check(inst, uavplan.solve(inst).front[0].path)
    >>> fig = plotting.trajectory(inst, [report], labels=["12 corrections"])
    >>> fig.axes[0].name
    '3d'
    """
    if labels is not None and len(labels) != len(reports):
        raise ValueError(f"labels: {len(labels)} given for {len(reports)} paths")
    fig, ax = new_axes("trajectory", ax, projection="3d")
    if unreliable is None:
        unreliable = any(r.problem == 3 for r in reports)
    _points(ax, instance, unreliable)
    draw_zones(ax, instance, instance.zones if zones is None else tuple(zones))
    arcs_labelled = False
    for i, report in enumerate(reports):
        colour = EXACT if i == 0 else SERIES[(i - 1) % len(SERIES)]
        label = labels[i] if labels is not None else path_label(report)
        arcs_labelled = _path(ax, instance, report, colour, label, arcs_labelled)
    ax.set_xlabel("x (km)")
    ax.set_ylabel("y (km)")
    ax.set_zlabel("z (km)")
    ax.set_title(title if title is not None else instance.name)
    ax.legend(loc="upper left", fontsize=7)
    return fig


def _points(ax: Any, instance: Instance, unreliable: bool) -> None:
    """The instance's points by kind (numbered on small instances), the unreliable ringed."""
    xyz = instance.coords / 1000.0
    small = instance.n <= FEW_POINTS
    for kind in (Kind.VERTICAL, Kind.HORIZONTAL):
        sel = instance.kinds == kind
        ax.scatter(*xyz[sel].T, s=18 if small else 3, c=KIND_COLOURS[kind],
                   label=KIND_LABELS[kind], depthshade=False, alpha=0.6)  # fmt: skip
    if small:
        for number, (x, y, z) in zip(instance.ids, xyz):
            ax.text(x, y, z, f" {number}", fontsize=7)
    if unreliable and instance.unreliable.any():
        sel = instance.unreliable
        ax.scatter(*xyz[sel].T, s=22, facecolors="none", edgecolors=UNRELIABLE, linewidths=0.8,
                   label="unreliable correction", depthshade=False)  # fmt: skip
    for kind, marker in ((Kind.START, "^"), (Kind.END, "s")):
        sel = instance.kinds == kind
        ax.scatter(*xyz[sel].T, s=60, c=KIND_COLOURS[kind], marker=marker,
                   label=KIND_LABELS[kind], depthshade=False)  # fmt: skip


def _path(
    ax: Any, instance: Instance, report: CheckReport, colour: str, label: str, arcs_labelled: bool
) -> bool:
    """One path as flown, its turning arcs in red; return whether the arcs are labelled."""
    pts = flown_polyline(instance, report) / 1000.0
    ax.plot(*pts.T, color=colour, lw=1.6, label=label)
    visited = instance.coords[[instance.row_of(p) for p in report.path[1:-1]]] / 1000.0
    ax.scatter(*visited.T, s=14, c=colour, depthshade=False)
    for piece, arc in flown_pieces(instance, report):
        if piece == "arc":
            ax.plot(*(arc / 1000.0).T, color="#e31a1c", lw=3.0, alpha=0.8,
                    label=None if arcs_labelled else "turning arcs")  # fmt: skip
            arcs_labelled = True
    return arcs_labelled


@styled
def error_profile(
    report: CheckReport, *, title: str | None = None, ax: Axes | None = None
) -> Figure:
    """Draw the vertical and horizontal error along a checked path, with the limits.

    Each arrival shows the two limits it must meet as short bars (α1/α2 at a vertical point,
    β1/β2 at a horizontal one, θ at B); the error lines meet or pass under them on a feasible
    path. In a Problem 3 report, unreliable corrections are marked by a dotted line: the drop
    drawn there is the successful correction.

    Parameters
    ----------
    report
        A checked path (:func:`uavplan.check`), of any problem.
    title
        Axes title (default: :func:`path_label`).
    ax
        Axes to draw into; by default a new figure of size ``SIZES["errors"]``.

    Examples
    --------
    >>> import uavplan
    >>> from uavplan import plotting
    >>> inst = uavplan.load("dataset2")
    >>> report = uavplan.check(inst, uavplan.solve(inst).front[0].path)
    >>> fig = plotting.error_profile(report, title="data set 2")
    >>> fig.axes[0].get_title()
    'data set 2'
    """
    fig, ax = new_axes("errors", ax)
    s, v, h = sawtooth(report)
    ax.plot(s / 1000, v, color=VERTICAL, lw=1.3, label="vertical error v")
    ax.plot(s / 1000, h, color=HORIZONTAL, lw=1.3, label="horizontal error h")
    dist, width = 0.0, max(s[-1] / 1000 * 0.012, 1e-6)
    unreliable_labelled = False
    for leg in report.legs:
        dist += leg.length
        x = dist / 1000
        for lim, colour in ((leg.v_limit, VERTICAL), (leg.h_limit, HORIZONTAL)):
            ax.hlines(lim, x - width, x + width, colors=colour, lw=2.5, alpha=0.55)
        if leg.unreliable and report.problem == 3:
            ax.axvline(x, color=UNRELIABLE, ls=":", lw=1.0,
                       label=None if unreliable_labelled else "unreliable correction")  # fmt: skip
            unreliable_labelled = True
    ax.set_xlabel("distance flown (km)")
    ax.set_ylabel("error (units)")
    ax.set_xlim(0, s[-1] / 1000 * 1.02 if s[-1] > 0 else 1)
    ax.set_ylim(bottom=0)
    ax.set_title(title if title is not None else f"{path_label(report)} (bars: limits)")
    ax.legend(loc="upper left", fontsize=7)
    return fig


@styled
def turn_geometry(
    p: Sequence[float],
    heading: Sequence[float],
    q: Sequence[float],
    radius: float,
    *,
    title: str | None = None,
    ax: Axes | None = None,
) -> Figure:
    """Draw one geometric leg in the plane of the heading and the target (m).

    The leg (:func:`uavplan.model.flown_leg.turn_leg`) turns on the circle of radius R tangent
    to the heading at P, in the plane spanned by the heading and Q - P, then flies straight
    along the tangent through Q. The drawing is exact in that plane: its axes are the heading
    and the unit normal to it towards the circle's centre.

    Parameters
    ----------
    p, q
        Start and target of the leg (m).
    heading
        Unit heading at ``p``.
    radius
        Turning radius R (m).
    title
        Axes title (default: the arc, straight and chord lengths).
    ax
        Axes to draw into; by default a new figure of size ``SIZES["turn"]``.

    Examples
    --------
    >>> from uavplan import plotting
    >>> fig = plotting.turn_geometry((0, 0, 0), (1, 0, 0), (500, 800, 100), radius=200)
    >>> len(fig.axes)
    1
    """
    fig, ax = new_axes("turn", ax)
    P, Q, U = (np.asarray(x, dtype=float) for x in (p, q, heading))
    leg = turn_leg(tuple(P), tuple(U), tuple(Q), radius)
    e2 = _across(P, Q, U, leg)

    def plane(x: np.ndarray) -> np.ndarray:
        return np.column_stack([(x - P) @ U, (x - P) @ e2])

    q2 = plane(Q[None])[0]
    ax.annotate("", xy=(0.35 * radius, 0), xytext=(0, 0),
                arrowprops=dict(arrowstyle="->", color=EXACT, lw=1.5))  # fmt: skip
    ax.plot([], [], color=EXACT, lw=1.5, label="heading at P")
    ax.plot([0, q2[0]], [0, q2[1]], ":", color="#999999", label=f"chord {leg.chord:.1f} m")
    exit_point = np.zeros(2)
    if leg.centre is not None and leg.arc > 0:
        exit_point = _arc(ax, plane, P, U, leg, radius)
    ax.plot([exit_point[0], q2[0]], [exit_point[1], q2[1]], color=SERIES[0], lw=2.0,
            label=f"straight {leg.straight:.1f} m")  # fmt: skip
    ax.scatter([0, q2[0]], [0, q2[1]], s=40, c=[KIND_COLOURS[Kind.START], KIND_COLOURS[Kind.END]],
               zorder=3)  # fmt: skip
    ax.annotate("P", (0, 0), textcoords="offset points", xytext=(-10, -10))
    ax.annotate("Q", tuple(q2), textcoords="offset points", xytext=(5, 5))
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("along the heading (m)")
    ax.set_ylabel("towards the centre (m)")
    ax.set_title(
        title
        if title is not None
        else f"{leg.manoeuvre}: flown {leg.length:.1f} m = arc + straight, "
        f"turn {np.degrees(leg.angle):.1f}°"
    )
    ax.legend(fontsize=7, loc="best")
    return fig


def _across(P: np.ndarray, Q: np.ndarray, U: np.ndarray, leg: FlownLeg) -> np.ndarray:
    """The drawing's second axis: the unit normal to the heading towards the circle's centre
    (towards Q for a straight leg)."""
    if leg.centre is not None:
        e2 = np.asarray(leg.centre) - P
        return e2 / np.linalg.norm(e2)
    across = (Q - P) - np.dot(Q - P, U) * U
    n = np.linalg.norm(across)
    return across / n if n > 0 else np.array([-U[1], U[0], 0.0]) / max(np.hypot(*U[:2]), 1e-12)


def _arc(
    ax: Axes, plane: Any, P: np.ndarray, U: np.ndarray, leg: FlownLeg, radius: float
) -> np.ndarray:
    """The turning circle and the arc flown on it; return where the arc ends (in the plane)."""
    assert leg.centre is not None
    c2 = plane(np.asarray(leg.centre)[None])[0]
    t = np.linspace(0, 2 * np.pi, 200)
    ax.plot(c2[0] + radius * np.cos(t), c2[1] + radius * np.sin(t), color="#cccccc", lw=0.8,
            label=f"turning circle, R = {radius:g} m")  # fmt: skip
    arc = plane(arc_points(tuple(P), tuple(U), leg, 60))
    ax.plot(arc[:, 0], arc[:, 1], color="#e31a1c", lw=2.5, label=f"arc {leg.arc:.1f} m")
    ax.scatter([c2[0]], [c2[1]], s=12, c="#999999")
    return arc[-1]
