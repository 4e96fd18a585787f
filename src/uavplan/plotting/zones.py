"""No-fly zones drawn: each zone as a triangulated surface, shared by both kinds of figure.

:func:`zone_mesh` turns a zone (:mod:`uavplan.model.zones`) into vertices and triangles: a
sphere's latitude-longitude net, a cylinder's side (and its finite ends as discs), a box's
six faces. A cylinder unbounded below or above is clipped to the figure's height range
(:func:`z_range`: the instance's points and the zones' finite ends), and is drawn without a
disc at a clipped end, so that it reads as a column that goes on. The 3-D figures of
:mod:`.paths` draw the meshes as translucent :class:`~mpl_toolkits.mplot3d.art3d.Poly3DCollection`
surfaces (:func:`draw_zones`); the interactive ones (:mod:`.interactive`) as plotly ``Mesh3d``
traces of the same triangles.

Zones are numbered from 0 in the instance's order, as the checker names them
(:func:`zone_label`).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np

from ..model import Instance
from ..model.zones import Box, Cylinder, Sphere, Zone

ZONE_COLOUR = "#7f7f7f"
"""The colour every zone is drawn in: a neutral grey, at least 25 in ΔE00 from every path colour
(:data:`~uavplan.plotting.palette.SERIES`)."""

ZONE_ALPHA = 0.18
"""The opacity of a zone's surface in the matplotlib figures (plotly's: ``ZONE_OPACITY``)."""

ZONE_OPACITY = 0.3
"""The opacity of a zone's ``Mesh3d`` trace in the interactive figures."""

ZONE_GID = "no-fly zone"
"""The ``gid`` of each zone's surface in a matplotlib figure, the ``meta`` of its trace in a
plotly one: what a page or a test looks for."""

LEGIBLE = 12
"""Figures of at most this many zones write each zone's number (and name) beside it, and the
interactive ones give each zone its own legend entry; more share one entry, unlabelled."""

FINE, COARSE = 24, 12
"""Segments around a sphere or a cylinder: ``FINE`` for a few zones, ``COARSE`` beyond 50."""


def zone_label(k: int, zone: Zone) -> str:
    """The zone's name in figures: ``no-fly zone k`` and its own name, if it has one."""
    return f"no-fly zone {k}" + (f" {zone.name!r}" if zone.name else "")


def z_range(instance: Instance, zones: Sequence[Zone]) -> tuple[float, float]:
    """The heights (m) a figure of ``instance`` spans: its points', widened to every zone's
    finite lowest and highest point; an unbounded cylinder is clipped to it."""
    z = instance.coords[:, 2].astype(float)
    lo, hi = float(z.min()), float(z.max())
    for zone in zones:
        bottom, top = zone.extent[3], zone.extent[4]
        if math.isfinite(bottom):
            lo = min(lo, bottom)
        if math.isfinite(top):
            hi = max(hi, top)
    if lo == hi:
        lo, hi = lo - 1.0, hi + 1.0
    return lo, hi


def _net(rows: np.ndarray, columns: int) -> np.ndarray:
    """The triangles of a grid of ``len(rows)`` rings of ``columns`` vertices each, the rings
    closed around; ``rows`` are the rings' first vertex numbers."""
    tris = []
    for a, b in zip(rows, rows[1:]):
        for j in range(columns):
            j1 = (j + 1) % columns
            tris += [(a + j, b + j, b + j1), (a + j, b + j1, a + j1)]
    return np.array(tris, dtype=np.int64).reshape(-1, 3)


def _disc(vertices: list[np.ndarray], ring: int, columns: int, centre: np.ndarray) -> np.ndarray:
    """Triangles closing the ring starting at vertex ``ring`` with a fan around ``centre``."""
    vertices.append(centre[None, :])
    c = sum(len(v) for v in vertices) - 1
    return np.array(
        [(c, ring + j, ring + (j + 1) % columns) for j in range(columns)], dtype=np.int64
    )


def zone_mesh(
    zone: Zone, heights: tuple[float, float], segments: int = FINE
) -> tuple[np.ndarray, np.ndarray]:
    """The surface of ``zone`` as vertices (m), shape ``(v, 3)``, and triangles (vertex
    numbers), shape ``(t, 3)``.

    Parameters
    ----------
    zone
        A :class:`~uavplan.model.zones.Sphere`, :class:`~uavplan.model.zones.Cylinder` or
        :class:`~uavplan.model.zones.Box`.
    heights
        The figure's height range (m): where an unbounded cylinder is cut off.
    segments
        Segments around a sphere or a cylinder (a sphere has half as many from pole to pole).
    """
    if isinstance(zone, Sphere):
        lat = np.linspace(0.0, math.pi, segments // 2 + 1)
        lon = np.linspace(0.0, 2.0 * math.pi, segments, endpoint=False)
        ring = np.stack(
            [np.outer(np.sin(lat), np.cos(lon)), np.outer(np.sin(lat), np.sin(lon)),
             np.outer(np.cos(lat), np.ones_like(lon))], axis=-1,
        ).reshape(-1, 3)  # fmt: skip
        vertices = np.array([zone.x, zone.y, zone.z]) + zone.radius * ring
        return vertices, _net(np.arange(len(lat)) * segments, segments)
    if isinstance(zone, Cylinder):
        bottom = max(zone.bottom, heights[0])
        top = min(zone.top, heights[1])
        angle = np.linspace(0.0, 2.0 * math.pi, segments, endpoint=False)
        circle = np.column_stack(
            [zone.x + zone.radius * np.cos(angle), zone.y + zone.radius * np.sin(angle)]
        )
        parts = [np.column_stack([circle, np.full(segments, h)]) for h in (bottom, top)]
        tris = [_net(np.array([0, segments]), segments)]
        if math.isfinite(zone.bottom) and zone.bottom >= heights[0]:
            tris.append(_disc(parts, 0, segments, np.array([zone.x, zone.y, bottom])))
        if math.isfinite(zone.top) and zone.top <= heights[1]:
            tris.append(_disc(parts, segments, segments, np.array([zone.x, zone.y, top])))
        return np.vstack(parts), np.vstack(tris)
    assert isinstance(zone, Box)
    corners = np.array(
        [[x, y, z] for z in (zone.zmin, zone.zmax) for y in (zone.ymin, zone.ymax)
         for x in (zone.xmin, zone.xmax)], dtype=float,
    )  # fmt: skip
    # corner c has x from bit 0, y from bit 1, z from bit 2; two triangles per face
    faces = [(0, 1, 3, 2), (4, 5, 7, 6), (0, 1, 5, 4), (2, 3, 7, 6), (0, 2, 6, 4), (1, 3, 7, 5)]
    halves = [t for a, b, c, d in faces for t in ((a, b, c), (a, c, d))]
    return corners, np.array(halves, dtype=np.int64)


def zone_anchor(zone: Zone, heights: tuple[float, float]) -> np.ndarray:
    """Where a zone's label is written (m): above its horizontal centre, at its top (an
    unbounded column's: the top of the figure)."""
    cx, cy, _, _, top = zone.extent
    return np.array([cx, cy, min(top, heights[1])])


def segments_for(count: int) -> int:
    """Segments around each round zone of a figure of ``count`` zones."""
    return FINE if count <= 50 else COARSE


def draw_zones(ax: Any, instance: Instance, zones: Sequence[Zone], scale: float = 1000.0) -> None:
    """Draw ``zones`` into a 3-D matplotlib axes as translucent surfaces, coordinates divided
    by ``scale`` (km by default); one legend entry for all, and each zone's number and name
    beside it when there are at most ``LEGIBLE``."""
    if not zones:
        return
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    heights = z_range(instance, zones)
    segments = segments_for(len(zones))
    for k, zone in enumerate(zones):
        vertices, tris = zone_mesh(zone, heights, segments)
        surface = Poly3DCollection(
            vertices[tris] / scale,
            facecolors=ZONE_COLOUR,
            edgecolors="none",
            alpha=ZONE_ALPHA,
            label="no-fly zones" if k == 0 else "_nolegend_",
        )
        surface.set_gid(f"{ZONE_GID} {k}")
        ax.add_collection3d(surface)
        if len(zones) <= LEGIBLE:
            x, y, z = zone_anchor(zone, heights) / scale
            text = f"{k}" + (f" {zone.name}" if zone.name else "")
            ax.text(x, y, z, text, fontsize=7, color="#252525", ha="center", va="bottom",
                    gid=f"{ZONE_GID} label {k}")  # fmt: skip


__all__ = [
    "LEGIBLE",
    "ZONE_ALPHA",
    "ZONE_COLOUR",
    "ZONE_GID",
    "ZONE_OPACITY",
    "draw_zones",
    "segments_for",
    "z_range",
    "zone_anchor",
    "zone_label",
    "zone_mesh",
]
