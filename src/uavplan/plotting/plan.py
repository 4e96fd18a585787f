"""The plan view: points, no-fly zones and paths seen from above (x, y in km).

A detour round a zone is often a few metres on a flight of 100 km: invisible in 3-D, plain in
a plan view zoomed onto the zone (``ax.set_xlim``, ``ax.set_ylim``: a 2-D axes clips what lies
outside it). Each zone is drawn as its horizontal outline: a sphere's and a cylinder's circle
(their widest), a box's rectangle, whatever its heights; so a path drawn across an outline may
still pass above or below the zone, which the 3-D view (:func:`.trajectory`) and the checker
tell.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from matplotlib.figure import Figure
from matplotlib.patches import Circle, Rectangle

from ..model import CheckReport, Instance, Kind
from ..model.zones import Box, Zone
from .flown import flown_polyline, path_label
from .style import EXACT, KIND_COLOURS, KIND_LABELS, SERIES, new_axes, styled
from .zones import LEGIBLE, ZONE_ALPHA, ZONE_COLOUR, ZONE_GID


@styled
def plan_view(
    instance: Instance,
    reports: Sequence[CheckReport] = (),
    *,
    labels: Sequence[str] | None = None,
    title: str | None = None,
    zones: Sequence[Zone] | None = None,
    ax: Any = None,
) -> Figure:
    """Draw the points by kind, the no-fly zones' outlines and each checked path as flown,
    from above (km).

    Parameters
    ----------
    instance
        The instance.
    reports
        Checked paths (:func:`uavplan.check`); Problem 2 geometric reports show their arcs.
    labels
        Legend entries, one per report (default: :func:`path_label`).
    title
        Axes title (default: the instance's name, "from above").
    zones
        No-fly zones to outline (default: the instance's ``zones``; ``()`` draws none), each
        numbered (and named) beside it when there are at most
        :data:`~uavplan.plotting.zones.LEGIBLE`.
    ax
        Axes to draw into; by default a new figure of size ``SIZES["plan"]``.

    Raises
    ------
    ValueError
        If ``labels`` does not give one entry per report.

    Examples
    --------
    >>> import uavplan
    >>> from uavplan import plotting
    >>> inst = uavplan.load("dataset1").with_zones([uavplan.Sphere(54866, 54809, 8552, 1500)])
    >>> fig = plotting.plan_view(inst, [uavplan.check(inst, uavplan.solve(inst).front[0].path)])
    >>> [p.get_gid() for p in fig.axes[0].patches]
    ['no-fly zone 0']
    """
    if labels is not None and len(labels) != len(reports):
        raise ValueError(f"labels: {len(labels)} given for {len(reports)} paths")
    fig, ax = new_axes("plan", ax)
    zones = instance.zones if zones is None else tuple(zones)
    xy = instance.coords[:, :2] / 1000.0
    for kind in (Kind.VERTICAL, Kind.HORIZONTAL):
        sel = instance.kinds == kind
        ax.scatter(*xy[sel].T, s=4, c=KIND_COLOURS[kind], label=KIND_LABELS[kind], alpha=0.6)
    for k, zone in enumerate(zones):
        ax.add_patch(_outline(zone, "no-fly zones" if k == 0 else "_nolegend_", k))
        if len(zones) <= LEGIBLE:
            cx, cy, *_ = zone.extent
            text = f"{k}" + (f" {zone.name}" if zone.name else "")
            ax.annotate(text, (cx / 1000.0, cy / 1000.0), fontsize=7, ha="center",
                        va="center", color="#252525", gid=f"{ZONE_GID} label {k}")  # fmt: skip
    for i, report in enumerate(reports):
        colour = EXACT if i == 0 else SERIES[(i - 1) % len(SERIES)]
        pts = flown_polyline(instance, report) / 1000.0
        label = labels[i] if labels is not None else path_label(report)
        ax.plot(pts[:, 0], pts[:, 1], color=colour, lw=1.4, label=label)
        visited = instance.coords[[instance.row_of(p) for p in report.path[1:-1]], :2] / 1000.0
        ax.scatter(*visited.T, s=14, c=colour, zorder=3)
    for kind, marker in ((Kind.START, "^"), (Kind.END, "s")):
        sel = instance.kinds == kind
        ax.scatter(*xy[sel].T, s=50, c=KIND_COLOURS[kind], marker=marker,
                   label=KIND_LABELS[kind], zorder=4)  # fmt: skip
    ax.set_aspect("equal", adjustable="box")  # zooming by set_xlim and set_ylim keeps it
    ax.set_xlabel("x (km)")
    ax.set_ylabel("y (km)")
    ax.set_title(title if title is not None else f"{instance.name}, from above")
    ax.legend(loc="upper left", fontsize=7)
    return fig


def _outline(zone: Zone, label: str, k: int) -> Circle | Rectangle:
    """A zone's horizontal outline (km), translucent."""
    style: dict[str, Any] = {
        "facecolor": ZONE_COLOUR,
        "edgecolor": ZONE_COLOUR,
        "alpha": ZONE_ALPHA + 0.1,
        "label": label,
        "gid": f"{ZONE_GID} {k}",
    }
    if isinstance(zone, Box):
        return Rectangle(
            (zone.xmin / 1000.0, zone.ymin / 1000.0),
            (zone.xmax - zone.xmin) / 1000.0,
            (zone.ymax - zone.ymin) / 1000.0,
            **style,
        )
    return Circle((zone.x / 1000.0, zone.y / 1000.0), zone.radius / 1000.0, **style)


__all__ = ["plan_view"]
