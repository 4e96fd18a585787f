"""Interactive figures (plotly): the front's paths in rotatable 3-D, the front, the error sawtooth.

Why plotly beside matplotlib: a plotly figure is a JSON document drawn by plotly.js in the
browser, so one static HTML file with the library inlined (``include_plotlyjs=True``, no CDN)
gives a 3-D view that turns, zooms and hovers under WebGL, offline and with no server or
kernel behind it; and a notebook shows the very same figure objects inline. matplotlib's 3-D
axes are a fixed projection once saved, which is what the PNG/SVG/PDF figures of
:mod:`uavplan.plotting` are for. :mod:`uavplan.html_report` puts these figures in one page.

Coordinates are drawn in km, lengths in km along the flown path, errors in the instance's
units. Colours are the package's (:mod:`.style`).

Every string a figure shows is text, never markup. plotly.js draws a subset of HTML in legend
entries, hover labels, titles, axis titles, dropdown labels and annotations (``<a href>``,
``<b>``, ``<br>``, ``<span style>``, ...) and fills ``%{...}`` in hover templates, so a zone
named ``<a href="...">x</a>`` would be a link in the legend. Each builder passes every string
it writes (the instance's and zones' names, the labels and titles it is given) through
:func:`plotly_text`, which writes plotly's markup characters as character references that
plotly shows as the characters themselves; the only markup left is the builders' own
``<extra>`` in hover templates.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np
import plotly.graph_objects as go

from ..model import CheckReport, Instance, Kind, Parameters
from ..model.zones import Zone
from .flown import flown_polyline, path_label, sawtooth
from .palette import EXACT, HORIZONTAL, KIND_COLOURS, KIND_LABELS, SERIES, UNRELIABLE, VERTICAL
from .zones import (
    LEGIBLE,
    ZONE_COLOUR,
    ZONE_GID,
    ZONE_OPACITY,
    segments_for,
    z_range,
    zone_label,
    zone_mesh,
)

PATH_META = "front point"
"""The ``meta`` of each path's trace in :func:`trajectories_3d` and :func:`sawtooth_figure`,
so that a page or a test can tell the paths from the points and the limits."""

FONT = "system-ui, -apple-system, 'Segoe UI', Roboto, Helvetica, Arial, sans-serif"
"""The fonts the figures ask for: the system's own, so that nothing is fetched."""


TICKS = 5
"""At most this many ticks on each 3-D axis: plotly.js triangulates every tick label of a
3-D scene on the CPU (``vectorize-text``), about a third of the time a scene takes to draw."""

DRAWN_POINTS = 1500
"""The correction points :func:`trajectories_3d` draws at most, beside every point of a path."""


def colour_of(index: int) -> str:
    """The colour of the ``index``-th path of a front (the first in the exact method's)."""
    return EXACT if index == 0 else SERIES[(index - 1) % len(SERIES)]


_MARKUP = str.maketrans({c: f"&#{ord(c)};" for c in "&<>\"'%{}"})
"""plotly's markup characters, each as its decimal character reference: plotly.js decodes
every numeric reference but knows only a few named ones (``&quot;`` would show as written)."""


def plotly_text(text: object) -> str:
    """``text`` as a string plotly.js shows as written: never as markup, nor as a template.

    ``&``, ``<``, ``>``, the quotes, ``%``, ``{`` and ``}`` become decimal character
    references (``&#60;`` ...), which plotly.js decodes for display after it has read its
    tags and filled its ``%{...}`` fields: a legend entry, hover label, title or dropdown label
    holding ``<a href="...">x</a>`` shows those characters and links nowhere. Every name,
    label and title the figures of this module write passes through here, once.
    """
    return str(text).translate(_MARKUP)


def _layout(fig: go.Figure, title: str, **more: Any) -> go.Figure:
    fig.update_layout(
        title=plotly_text(title),
        template="plotly_white",
        font={"family": FONT, "size": 12},
        margin={"l": 10, "r": 10, "t": 50, "b": 10},
        legend={"itemsizing": "constant"},
        **more,
    )
    return fig


def trajectories_3d(
    instance: Instance,
    reports: Sequence[CheckReport] = (),
    *,
    labels: Sequence[str] | None = None,
    title: str | None = None,
    unreliable: bool | None = None,
    zones: Sequence[Zone] | None = None,
    drawn: int | None = DRAWN_POINTS,
) -> go.Figure:
    """Draw the correction points by kind and each checked path as flown, in rotatable 3-D.

    Parameters
    ----------
    instance
        The instance; its points are drawn by kind (vertical, horizontal, A, B).
    reports
        Checked paths (:func:`uavplan.check`), one trace each (``meta`` :data:`PATH_META`);
        Problem 2 geometric reports are drawn with their turning arcs.
    labels
        Legend entries, one per report (default: :func:`~uavplan.plotting.path_label`).
    title
        Figure title (default: the instance's name).
    unreliable
        Mark the unreliable points (default: when a report is of Problem 3).
    zones
        No-fly zones to draw as translucent surfaces, one ``Mesh3d`` trace each (``meta``
        :data:`~uavplan.plotting.zones.ZONE_GID`), whose hover names the zone as the checker
        does and describes it (default: the instance's ``zones``; ``()`` draws none). At most
        :data:`~uavplan.plotting.zones.LEGIBLE` zones have a legend entry each; more share
        one. A cylinder unbounded below or above is cut off at the figure's height range.
    drawn
        Draw at most this many correction points (:func:`drawn_rows`: every point of each
        path among them, the rest a fixed sample), each kind's legend entry saying how many of
        how many; ``None`` draws them all. Only the drawing is thinned: the paths, their
        lengths and errors are the checked reports', whole.

    Returns
    -------
    plotly.graph_objects.Figure

    Raises
    ------
    ValueError
        If ``labels`` does not give one entry per report.
    """
    if labels is not None and len(labels) != len(reports):
        raise ValueError(f"labels: {len(labels)} given for {len(reports)} paths")
    if unreliable is None:
        unreliable = any(r.problem == 3 for r in reports)
    fig = go.Figure()
    for trace in zone_traces(instance, instance.zones if zones is None else tuple(zones)):
        fig.add_trace(trace)
    _points_3d(fig, instance, unreliable, drawn_rows(instance, reports, drawn))
    for i, report in enumerate(reports):
        label = plotly_text(labels[i] if labels is not None else path_label(report))
        pts = _km(flown_polyline(instance, report))
        fig.add_trace(go.Scatter3d(
            x=pts[:, 0], y=pts[:, 1], z=pts[:, 2], mode="lines", name=label, meta=PATH_META,
            legendgroup=f"path-{i}", line={"color": colour_of(i), "width": 5},
            hoverinfo="name",
        ))  # fmt: skip
        rows = [instance.row_of(p) for p in report.path[1:-1]]
        visited = _km(instance.coords[rows])
        fig.add_trace(go.Scatter3d(
            x=visited[:, 0], y=visited[:, 1], z=visited[:, 2], mode="markers",
            name=f"{label}: its corrections", legendgroup=f"path-{i}", showlegend=False,
            marker={"size": 4, "color": colour_of(i)}, customdata=list(report.path[1:-1]),
            hovertemplate="point %{customdata}<extra>" + label + "</extra>",
        ))  # fmt: skip
    _layout(fig, title if title is not None else instance.name, height=640)
    fig.update_layout(scene={
        "xaxis": {"title": {"text": "x (km)"}, "nticks": TICKS},
        "yaxis": {"title": {"text": "y (km)"}, "nticks": TICKS},
        "zaxis": {"title": {"text": "z (km)"}, "nticks": TICKS},
        "aspectmode": "manual", "aspectratio": {"x": 1.0, "y": 1.0, "z": 0.5},
    })  # fmt: skip
    return fig


def _km(coords: Any) -> Any:
    """Coordinates in metres as km in single precision (6 cm at 1000 km), which plotly writes
    as 4-byte binary arrays: for drawing only."""
    return (np.asarray(coords, dtype=float) / 1000.0).astype(np.float32)


def drawn_rows(
    instance: Instance, reports: Sequence[CheckReport] = (), limit: int | None = DRAWN_POINTS
) -> np.ndarray:
    """The rows of ``instance``'s points a 3-D view draws, in increasing order.

    A, B and every point of each report's path are always drawn. The other correction points
    are all drawn while there are at most ``limit`` correction points in all (or when
    ``limit`` is None); past it, a fixed sample of them (NumPy's generator, seed 0) fills up
    to ``limit``. The same instance, paths and limit give the same rows.
    """
    n = instance.n
    keep = np.zeros(n, dtype=bool)
    keep[(instance.kinds == Kind.START) | (instance.kinds == Kind.END)] = True
    for report in reports:
        keep[[instance.row_of(p) for p in report.path]] = True
    correction = (instance.kinds == Kind.VERTICAL) | (instance.kinds == Kind.HORIZONTAL)
    if limit is None or int(correction.sum()) <= limit:
        return np.flatnonzero(keep | correction)
    others = np.flatnonzero(correction & ~keep)
    room = max(limit - int((keep & correction).sum()), 0)
    sample = np.random.default_rng(0).choice(others, size=min(room, len(others)), replace=False)
    keep[sample] = True
    return np.flatnonzero(keep)


def zone_traces(instance: Instance, zones: Sequence[Zone]) -> list[go.Mesh3d]:
    """One translucent ``Mesh3d`` per zone (km), hover naming the zone and describing it."""
    heights = z_range(instance, zones)
    segments = segments_for(len(zones))
    each = len(zones) <= LEGIBLE
    traces = []
    for k, zone in enumerate(zones):
        vertices, tris = zone_mesh(zone, heights, segments)
        x, y, z = _km(vertices).T
        name = plotly_text(zone_label(k, zone))
        traces.append(go.Mesh3d(
            x=x, y=y, z=z, i=tris[:, 0], j=tris[:, 1], k=tris[:, 2], color=ZONE_COLOUR,
            opacity=ZONE_OPACITY, flatshading=True, meta=ZONE_GID,
            name=name if each else f"no-fly zones ({len(zones)})",
            legendgroup=f"zone-{k}" if each else "no-fly zones", showlegend=each or k == 0,
            hovertemplate=f"{name}: {plotly_text(zone.describe())}<extra></extra>",
        ))  # fmt: skip
    return traces


def _points_3d(fig: go.Figure, instance: Instance, unreliable: bool, rows: np.ndarray) -> None:
    """The instance's points by kind (those of ``rows``), A and B larger, the unreliable ones
    ringed; a kind thinned says how many of its points are drawn."""
    xyz = _km(instance.coords)
    small = instance.n <= 40
    shown = np.zeros(instance.n, dtype=bool)
    shown[rows] = True
    for kind in (Kind.VERTICAL, Kind.HORIZONTAL):
        every = instance.kinds == kind
        sel = every & shown
        name = KIND_LABELS[kind]
        if sel.sum() < every.sum():
            name += f" ({int(sel.sum()):,} of {int(every.sum()):,} drawn)"
        fig.add_trace(go.Scatter3d(
            x=xyz[sel, 0], y=xyz[sel, 1], z=xyz[sel, 2], mode="markers",
            name=name, meta=kind.name.lower(), customdata=instance.ids[sel],
            marker={"size": 4 if small else 2, "color": KIND_COLOURS[kind], "opacity": 0.6},
            hovertemplate="point %{customdata}<extra>" + KIND_LABELS[kind] + "</extra>",
        ))  # fmt: skip
    if unreliable and instance.unreliable.any():
        every = instance.unreliable
        sel = every & shown
        name = "unreliable correction"
        if sel.sum() < every.sum():
            name += f" ({int(sel.sum()):,} of {int(every.sum()):,} drawn)"
        fig.add_trace(go.Scatter3d(
            x=xyz[sel, 0], y=xyz[sel, 1], z=xyz[sel, 2], mode="markers",
            name=name, meta="unreliable", customdata=instance.ids[sel],
            marker={"size": 6, "color": UNRELIABLE, "symbol": "circle-open"},
            hovertemplate="point %{customdata}<extra>unreliable</extra>",
        ))  # fmt: skip
    for kind, symbol in ((Kind.START, "diamond"), (Kind.END, "square")):
        sel = instance.kinds == kind
        fig.add_trace(go.Scatter3d(
            x=xyz[sel, 0], y=xyz[sel, 1], z=xyz[sel, 2], mode="markers+text",
            name=KIND_LABELS[kind], meta=kind.name.lower(), text=[KIND_LABELS[kind]],
            marker={"size": 7, "color": KIND_COLOURS[kind], "symbol": symbol},
        ))  # fmt: skip


def front_figure(front: Sequence[Any], *, title: str | None = None) -> go.Figure:
    """Draw a (corrections, length) front: its points, and the staircase they dominate.

    Parameters
    ----------
    front
        Front points (:class:`~uavplan.solvers.FrontPoint`, or anything with ``corrections``,
        ``length`` and optionally ``probability``), in any order.
    title
        Figure title (default: "Pareto front").
    """
    points = sorted(front, key=lambda p: (p.corrections, p.length))
    k = [int(p.corrections) for p in points]
    length = [float(p.length) / 1000.0 for p in points]
    probability = [getattr(p, "probability", None) for p in points]
    text = [
        f"{c} corrections, {km:.3f} km" + ("" if q is None else f", P = {q:.4g}")
        for c, km, q in zip(k, length, probability)
    ]
    fig = go.Figure()
    if k:
        fig.add_trace(go.Scatter(
            x=[*k, k[-1] + 0.6], y=[*length, length[-1]], mode="lines",
            line={"shape": "hv", "color": EXACT, "width": 1}, opacity=0.5,
            name="dominated region's edge", hoverinfo="skip",
        ))  # fmt: skip
    fig.add_trace(go.Scatter(
        x=k, y=length, mode="markers", name="front", meta=PATH_META, text=text,
        marker={"size": 11, "color": [colour_of(i) for i in range(len(k))]},
        hovertemplate="%{text}<extra></extra>",
    ))  # fmt: skip
    _layout(fig, title if title is not None else "Pareto front", height=380)
    fig.update_xaxes(title="corrections", dtick=1)
    fig.update_yaxes(title="length (km)")
    return fig


LIMITS = (
    ("alpha1", "α1", "v at a vertical correction", VERTICAL, "dash"),
    ("alpha2", "α2", "h at a vertical correction", HORIZONTAL, "dash"),
    ("beta1", "β1", "v at a horizontal correction", VERTICAL, "dot"),
    ("beta2", "β2", "h at a horizontal correction", HORIZONTAL, "dot"),
    ("theta", "θ", "v and h at B (strict)", "#d62728", "dashdot"),
)
"""The five limits the sawtooth is drawn against: parameter, symbol, what it bounds, colour
and line style."""


def sawtooth_figure(
    reports: Sequence[CheckReport],
    params: Parameters,
    *,
    selected: int = 0,
    labels: Sequence[str] | None = None,
    title: str | None = None,
    menu: bool = True,
) -> go.Figure:
    """Draw the vertical and horizontal error along each path, one path shown at a time.

    A dropdown picks the path (with ``menu``; the figure's ``layout.meta["owners"]`` gives,
    trace by trace, the index of the path it belongs to, -1 for the limits, for a page that
    picks the path itself); the limits α1, α2, β1, β2 and θ are horizontal lines. Each
    arrival is a marker whose hover gives its point, its errors and the two limits it must
    meet. In a Problem 3 report, each unreliable correction is a dotted vertical line (the
    drop drawn there is the successful correction).

    Parameters
    ----------
    reports
        Checked paths, in front order.
    params
        The instance's parameters (the limits).
    selected
        The path shown first.
    labels
        Dropdown entries, one per report (default: :func:`~uavplan.plotting.path_label`).
    title
        Figure title (default: "error along the flown path").
    menu
        Draw the dropdown (with more than one path).

    Raises
    ------
    ValueError
        If ``selected`` is not the index of a report, or ``labels`` does not give one entry
        per report.
    """
    if reports and not 0 <= selected < len(reports):
        raise ValueError(f"selected: {selected} is not one of the {len(reports)} paths")
    if labels is not None and len(labels) != len(reports):
        raise ValueError(f"labels: {len(labels)} given for {len(reports)} paths")
    given = labels if labels is not None else [path_label(r) for r in reports]
    labels = [plotly_text(label) for label in given]
    fig = go.Figure()
    owners: list[int] = []
    for i, report in enumerate(reports):
        for trace in _error_traces(report, labels[i], i == selected):
            fig.add_trace(trace)
            owners.append(i)
    longest = max((r.length for r in reports), default=0.0) / 1000.0 or 1.0
    for field, symbol, what, colour, dash in LIMITS:
        value = float(getattr(params, field))
        fig.add_trace(go.Scatter(
            x=[0.0, longest * 1.02], y=[value, value], mode="lines", meta="limit",
            name=f"{symbol} = {value:g}: {what}",
            line={"color": colour, "dash": dash, "width": 1.2},
            hovertemplate=f"{symbol} = {value:g}<extra>{what}</extra>",
        ))  # fmt: skip
        owners.append(-1)
    buttons = [
        {"label": label, "method": "restyle",
         "args": [{"visible": [o in (-1, i) for o in owners]}]}
        for i, label in enumerate(labels)
    ]  # fmt: skip
    _layout(fig, title if title is not None else "error along the flown path", height=440)
    fig.update_layout(meta={"owners": owners}, updatemenus=[{
        "buttons": buttons, "active": selected if reports else 0, "direction": "down",
        "x": 1.0, "xanchor": "right", "y": 1.16, "yanchor": "top", "showactive": True,
    }] if menu and len(reports) > 1 else [])  # fmt: skip
    fig.update_xaxes(title="distance flown (km)", rangemode="tozero")
    fig.update_yaxes(title="error (units)", rangemode="tozero")
    return fig


def _error_traces(report: CheckReport, label: str, visible: bool) -> list[go.Scatter]:
    """One path's two error lines, its arrivals (hover: errors and limits) and its unreliable
    corrections."""
    s, v, h = sawtooth(report)
    km = s / 1000.0
    traces = [
        go.Scatter(x=km, y=v, mode="lines", name=f"vertical error v ({label})", meta=PATH_META,
                   line={"color": VERTICAL, "width": 1.6}, visible=visible,
                   hovertemplate="%{x:.3f} km: v = %{y:.4f}<extra></extra>"),
        go.Scatter(x=km, y=h, mode="lines", name=f"horizontal error h ({label})",
                   meta=PATH_META, line={"color": HORIZONTAL, "width": 1.6}, visible=visible,
                   hovertemplate="%{x:.3f} km: h = %{y:.4f}<extra></extra>"),
    ]  # fmt: skip
    at, ys, text, dist = [], [], [], 0.0
    unreliable: list[float | None] = []
    for leg in report.legs:
        dist += leg.length
        at.append(dist / 1000.0)
        ys.append(max(leg.v, leg.h))
        text.append(
            f"point {leg.target} ({leg.kind}): v = {leg.v:.4f} (limit {leg.v_limit:g}), "
            f"h = {leg.h:.4f} (limit {leg.h_limit:g})"
        )
        if leg.unreliable and report.problem == 3:
            unreliable += [dist / 1000.0, dist / 1000.0, None]
    traces.append(go.Scatter(
        x=at, y=ys, mode="markers", name=f"arrivals ({label})", text=text, visible=visible,
        marker={"size": 6, "color": EXACT, "symbol": "line-ns-open"}, showlegend=False,
        hovertemplate="%{text}<extra></extra>",
    ))  # fmt: skip
    if unreliable:
        top = max([*ys, 0.0])
        y = [0.0 if x is not None and i % 3 == 0 else top if x is not None else None
             for i, x in enumerate(unreliable)]  # fmt: skip
        traces.append(go.Scatter(
            x=unreliable, y=y, mode="lines", name=f"unreliable correction ({label})",
            line={"color": UNRELIABLE, "dash": "dot", "width": 1}, visible=visible,
            hoverinfo="skip",
        ))  # fmt: skip
    return traces


__all__ = [
    "DRAWN_POINTS",
    "FONT",
    "LIMITS",
    "PATH_META",
    "TICKS",
    "colour_of",
    "drawn_rows",
    "front_figure",
    "plotly_text",
    "sawtooth_figure",
    "trajectories_3d",
    "zone_traces",
]
