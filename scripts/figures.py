"""Draw the README's two figures from the bundled data: the certified data set 1 trajectory
and the data set 1 front with the heuristics' points beside it.

    .venv/bin/python scripts/figures.py [--out docs/figures] [--seeds 10]

Every point drawn comes from a run made here: the front by ``method="certify"`` (label-setting
and the MILP agree), the heuristics' points by the GAs over ``--seeds`` seeds and both A*.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from matplotlib.figure import Figure

import uavplan
from uavplan import plotting
from uavplan.solvers.milp.eq14 import weighted_ranges


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="docs/figures", help="folder of the PNG files")
    parser.add_argument("--seeds", type=int, default=10, help="GA runs per GA")
    args = parser.parse_args()
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)

    inst = uavplan.load("dataset1")
    result = uavplan.solve(inst, "certify")
    assert result.status is uavplan.Status.OPTIMAL
    reports = [p.report for p in result.front]

    fig = Figure(figsize=(13, 5.2), layout="constrained")
    left, right = fig.subfigures(1, 2, width_ratios=(1.1, 1.0))
    plotting.trajectory(
        inst,
        reports,
        title="dataset1: the certified front's two paths",
        ax=left.add_subplot(1, 1, 1, projection="3d"),
    )
    for r, report in enumerate(reports):
        plotting.error_profile(report, ax=right.add_subplot(len(reports), 1, r + 1))
    written = [plotting.save(fig, out / "trajectory-dataset1.png")]

    heuristics: dict[str, list[uavplan.FrontPoint]] = {}
    for method, label in (("ga", "improved adaptive GA"), ("ga-traditional", "traditional GA")):
        runs = [uavplan.run_heuristic(inst, method, seed=s) for s in range(args.seeds)]
        heuristics[f"{label} ({args.seeds} seeds)"] = [r.point for r in runs if r.point]
    heuristics["A* (basic; improved, length row)"] = [
        r.point
        for r in (uavplan.run_heuristic(inst, m) for m in ("astar", "astar-basic"))
        if r.point
    ]
    ranges = weighted_ranges(inst, [(p.corrections, p.length) for p in result.front])
    fig = plotting.pareto_front(
        {"certified exact front": result.front, **heuristics},
        supported=[r is not None for r in ranges],
        title="dataset1: the exact front and the heuristics' paths",
    )
    written.append(plotting.save(fig, out / "front-dataset1.png"))
    for label, points in heuristics.items():
        hits = [
            f"{p.corrections} corrections"
            for p in points
            for q in result.front
            if p.corrections == q.corrections and uavplan.solvers.same_length(p.length, q.length)
        ]
        print(f"{label}: {len(points)} paths, at an exact front point: {', '.join(hits) or 'none'}")
    for path in written:
        print(f"wrote {path}")


if __name__ == "__main__":
    main()
