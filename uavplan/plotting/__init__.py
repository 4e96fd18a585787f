"""Figures: the points and paths in 3-D, and the error sawtooth along each path.

A Problem 2 path (a report of ``check(..., problem=2)``) is drawn as flown: each leg's turning
arc, then its straight part (:func:`flown_polyline`). The paper's turning model has no
geometry -- only a length -- so its legs are drawn as chords.
"""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from ..model import CheckReport, Instance, Kind  # noqa: E402
from ..model.files import atomic_path  # noqa: E402
from ..model.turning import arc_points, turn_leg  # noqa: E402

_STYLE = {
    Kind.VERTICAL: dict(c="tab:blue", s=4, label="vertical correction"),
    Kind.HORIZONTAL: dict(c="tab:orange", s=4, label="horizontal correction"),
    Kind.START: dict(c="green", s=60, marker="^", label="A"),
    Kind.END: dict(c="red", s=60, marker="s", label="B"),
}


def sawtooth(report: CheckReport) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Return flown distance (m) and the vertical and horizontal errors along a checked path,
    as polylines with a vertical drop at every correction."""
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


def flown_polyline(instance: Instance, report: CheckReport, samples: int = 24) -> np.ndarray:
    """The points (m) along a checked path as flown: arcs sampled, straight parts as segments.

    For Problem 1, and for the paper's turning model, the polyline is the chords.
    """
    rows = [instance.row_of(p) for p in report.path]
    coords = instance.coords
    turning = report.turning
    if turning is None or turning.model != "geometric":
        return coords[rows].astype(float)
    out = [coords[rows[0]].astype(float)]
    heading = turning.heading
    for a, b in zip(rows, rows[1:]):
        p, q = tuple(coords[a]), tuple(coords[b])
        leg = turn_leg(p, heading, q, turning.radius)
        if heading is not None and leg.arc > 0.0:
            out.extend(arc_points(p, heading, leg, samples)[1:])
        out.append(coords[b].astype(float))
        heading = leg.heading
    return np.array(out)


def plot_paths(instance: Instance, reports: list[CheckReport], title: str, path: str) -> None:
    """Draw the instance, the given checked paths and their error sawtooth into a PNG file.

    The file is written atomically: it appears complete or not at all.
    """
    rows = max(len(reports), 1)
    fig = plt.figure(figsize=(14, max(5.0, 3.2 * rows)))
    ax = fig.add_subplot(1, 2, 1, projection="3d")
    xyz = instance.coords / 1000.0
    for kind, style in _STYLE.items():
        sel = instance.kinds == kind
        ax.scatter(xyz[sel, 0], xyz[sel, 1], xyz[sel, 2], depthshade=False, **style)
    for report in reports:
        pts = flown_polyline(instance, report) / 1000.0
        ax.plot(
            pts[:, 0],
            pts[:, 1],
            pts[:, 2],
            lw=1.8,
            label=f"{report.corrections} corr., {report.length / 1000:.3f} km{_chance(report)}",
        )
    ax.set_xlabel("x (km)")
    ax.set_ylabel("y (km)")
    ax.set_zlabel("z (km)")
    ax.set_title(title)
    ax.legend(loc="upper left", fontsize=7)
    for r, report in enumerate(reports):
        sub = fig.add_subplot(rows, 2, 2 * r + 2)
        s, v, h = sawtooth(report)
        sub.plot(s / 1000, v, color="tab:blue", lw=1.2, label="vertical error v")
        sub.plot(s / 1000, h, color="tab:orange", lw=1.2, label="horizontal error h")
        dist = 0.0
        for leg in report.legs:
            dist += leg.length
            for lim, color in ((leg.v_limit, "tab:blue"), (leg.h_limit, "tab:orange")):
                sub.hlines(lim, dist / 1000 - 1.5, dist / 1000, colors=color, lw=2.5, alpha=0.5)
        sub.set_xlabel("distance flown (km)")
        sub.set_ylabel("error (units)")
        sub.set_title(
            f"{report.corrections} corrections, {report.length:.1f} m{_chance(report)} "
            "(bars: limits at each arrival)",
            fontsize=9,
        )
        sub.legend(fontsize=7, loc="upper left")
    fig.tight_layout()
    try:
        with atomic_path(path) as tmp:
            fig.savefig(tmp, dpi=110, format="png")
    finally:
        plt.close(fig)


def _chance(report: CheckReport) -> str:
    """Problem 3: the path's probability of reaching B, for labels."""
    return "" if report.probability is None else f", p = {report.probability:.4g}"
