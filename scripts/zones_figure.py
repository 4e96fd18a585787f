"""Draw the no-fly zones page's figure: data set 1 with notebook 7's three zones, the old and
the new fronts' paths, in 3-D and from above.

    .venv/bin/python scripts/zones_figure.py [--out docs/figures]

The zones are notebook 7's: a sphere of radius 1.5 km at the middle of the 8-correction path's
leg 540 -> 250, a column of radius 1.2 km at the middle of the 9-correction path's leg
369 -> 214 and a 2 x 3 x 2 km box at the middle of the 8-correction path's leg 340 -> 277.
The new front is certified (label-setting and the MILP agree) before it is drawn.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
from matplotlib.figure import Figure

import uavplan
from uavplan import plotting


def notebook_zones(inst: uavplan.Instance, front: list[uavplan.FrontPoint]) -> list:
    """Notebook 7's three zones, placed on the legs of data set 1's front."""
    eight, nine = front

    def midpoint(point: uavplan.FrontPoint, a: int, b: int) -> np.ndarray:
        i = point.path.index(a)
        assert point.path[i + 1] == b, (a, b)
        return np.round((inst.coords[inst.row_of(a)] + inst.coords[inst.row_of(b)]) / 2)

    s, c, b = midpoint(eight, 540, 250), midpoint(nine, 369, 214), midpoint(eight, 340, 277)
    half = np.array([1000.0, 1500.0, 1000.0])
    return [
        uavplan.Sphere(*s, radius=1500.0, name="sphere"),
        uavplan.Cylinder(c[0], c[1], radius=1200.0, name="column"),
        uavplan.Box(*(b - half), *(b + half), name="box"),
    ]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="docs/figures", help="folder of the PNG file")
    args = parser.parse_args()
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)

    inst = uavplan.load("dataset1")
    before = uavplan.solve(inst, "certify")
    zoned = inst.with_zones(notebook_zones(inst, list(before.front)))
    after = uavplan.solve(zoned, "certify")
    assert before.status is after.status is uavplan.Status.OPTIMAL
    old = [uavplan.check(zoned, p.path) for p in before.front]
    assert not any(r.feasible for r in old)
    reports = [*old, *(p.report for p in after.front)]
    labels = [f"before: {r.corrections} corrections" for r in old] + [
        f"after: {p.corrections} corrections" for p in after.front
    ]

    fig = Figure(figsize=(14, 5.6), layout="constrained")
    left, right = fig.subfigures(1, 2, width_ratios=(1.0, 1.1))
    plotting.trajectory(
        zoned,
        reports,
        labels=labels,
        title="dataset1 with three no-fly zones: the old paths enter them",
        ax=left.add_subplot(1, 1, 1, projection="3d"),
    )
    ax = right.add_subplot(1, 1, 1)
    plotting.plan_view(zoned, reports, labels=labels, title="from above, x 40-90 km", ax=ax)
    ax.set_xlim(40, 90)
    ax.set_ylim(48, 68)
    handles = [(h, t) for h, t in zip(*ax.get_legend_handles_labels()) if t in labels]
    ax.legend(*zip(*handles), loc="lower left", fontsize=7)
    print(plotting.save(fig, out / "zones-dataset1.png"))


if __name__ == "__main__":
    main()
