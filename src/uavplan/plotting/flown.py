"""What the figures draw of a checked path, in numbers: the flown polyline (turning arcs
sampled), the error sawtooth and the legend entry. It imports no drawing library, so that
both the matplotlib figures (:mod:`.paths`) and the interactive ones (:mod:`.interactive`)
read it, and the HTML report needs no matplotlib."""

from __future__ import annotations

import numpy as np

from ..model import CheckReport, Instance
from ..model.flown_leg import arc_points, turn_leg


def sawtooth(report: CheckReport) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Return flown distance (m) and the vertical and horizontal errors along a checked path,
    as polylines with a vertical drop at every correction (all corrections succeeding)."""
    s, v, h = [0.0], [0.0], [0.0]
    dist = 0.0
    for leg in report.legs:
        dist += leg.length
        s.append(dist)
        v.append(leg.v)
        h.append(leg.h)
        if leg.kind in ("vertical", "horizontal"):
            s.append(dist)
            v.append(0.0 if leg.kind == "vertical" else leg.v)
            h.append(0.0 if leg.kind == "horizontal" else leg.h)
    return np.array(s), np.array(v), np.array(h)


def flown_pieces(
    instance: Instance, report: CheckReport, samples: int = 24
) -> list[tuple[str, np.ndarray]]:
    """The pieces of a checked path as flown, in order: ``("arc", points)`` for each turning
    arc (sampled) and ``("straight", points)`` for each straight part (its two ends), in m.

    For Problem 1, and for the paper's turning model, every leg is one straight piece.
    """
    rows = [instance.row_of(p) for p in report.path]
    coords = instance.coords.astype(float)
    turning = report.turning
    geometric = turning is not None and turning.model == "geometric"
    heading = turning.heading if geometric and turning is not None else None
    pieces: list[tuple[str, np.ndarray]] = []
    for a, b in zip(rows, rows[1:]):
        start, end = coords[a], coords[b]
        if geometric and turning is not None:
            leg = turn_leg(tuple(start), heading, tuple(end), turning.radius)
            if heading is not None and leg.arc > 0.0:
                arc = arc_points(tuple(start), heading, leg, samples)
                pieces.append(("arc", arc))
                start = arc[-1]
            heading = leg.heading
        pieces.append(("straight", np.vstack([start, end])))
    return pieces


def flown_polyline(instance: Instance, report: CheckReport, samples: int = 24) -> np.ndarray:
    """The points (m) along a checked path as flown, arcs sampled, as one polyline."""
    pieces = flown_pieces(instance, report, samples)
    if not pieces:
        return instance.coords[[instance.row_of(p) for p in report.path]].astype(float)
    return np.vstack([pieces[0][1][:1]] + [pts[1:] for _, pts in pieces])


def path_label(report: CheckReport) -> str:
    """A short legend entry: corrections, length and, for Problem 3, the probability."""
    text = f"{report.corrections} corrections, {report.length / 1000:.3f} km"
    if report.probability is not None:
        text += f", P = {report.probability:.4g}"
    return text


__all__ = ["flown_pieces", "flown_polyline", "path_label", "sawtooth"]
