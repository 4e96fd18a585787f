"""MILP backends x formulations x data sets: time to the certified front, as ratios to big-M
on HiGHS, measured in one run.

Claim: the arc-flow formulation on HiGHS, with its incumbent cutoffs and arc elimination,
certifies data set 1's front at least 5 times faster than the big-M formulation on HiGHS
(cold, no incumbents). Each configuration runs in a fresh process: build the model,
get the first incumbents (``start``), run the ε-constraint sweep. Every front is compared with
label-setting's. ``point s`` lists, per front point, the time of the solves that proved it
(the fewest-corrections solve is charged to the first point, the shortest-length solve to the
last).

    .venv/bin/python benchmarks/milp.py [--instances dataset1 dataset2] [--backends ...]
        [--time-limit 900] [--csv FILE]
"""

from __future__ import annotations

import argparse
import time
from typing import Any

import pandas as pd
from common import in_fresh_process, report

TARGET = 5.0
BASELINE = ("highs", "big-m", "none", "off")


def job(
    name: str, backend: str, formulation: str, start: str, warm: str, limit: float
) -> dict[str, Any]:
    import uavplan
    from uavplan.solvers import milp_front

    inst = uavplan.load(name)
    began = time.perf_counter()
    result = milp_front(
        inst,
        "pareto",
        backend=backend,
        formulation=formulation,
        start=start,
        warm=warm,
        time_limit=limit,
    )
    total = time.perf_counter() - began
    solves = result.stats["solves"]
    front = [(p.corrections, p.length) for p in result.front]
    per_point = [0.0] * len(front)
    if front:
        for s in solves:
            k = s["max_corrections"]
            if s["objective"] == "corrections" and s["max_length"] is None:
                per_point[0] += s["runtime_s"]
            elif k is None:
                per_point[-1] += s["runtime_s"]
            else:
                idx = (
                    max(i for i, (kk, _) in enumerate(front) if kk <= k)
                    if any(kk <= k for kk, _ in front)
                    else 0
                )
                per_point[idx] += s["runtime_s"]
    return {
        "status": result.status.value,
        "front": front,
        "runtime_s": total,
        "per_point": per_point,
        "prepare_s": result.stats["build_s"] + result.stats["start_s"],
        "nodes": sum(s["nodes"] for s in solves),
    }


def label_job(name: str) -> dict[str, Any]:
    import uavplan

    result = uavplan.solve(uavplan.load(name), method="label")
    return {"front": [(p.corrections, p.length) for p in result.front]}


def main() -> None:
    from uavplan.solvers import BACKENDS, same_length

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--instances", nargs="+", default=["dataset1", "dataset2"])
    parser.add_argument("--backends", nargs="+", default=list(BACKENDS))
    parser.add_argument("--formulations", nargs="+", default=["big-m", "arc-flow"])
    parser.add_argument(
        "--modes",
        nargs="+",
        default=["none:off", "greedy:cutoff"],
        help="start:warm pairs (default: none:off greedy:cutoff)",
    )
    parser.add_argument("--time-limit", type=float, default=900.0, help="per configuration (s)")
    parser.add_argument("--csv", help="also write the table to this CSV file")
    args = parser.parse_args()
    configs = [BASELINE] + [
        (b, f, *m.split(":"))
        for b in args.backends
        for f in args.formulations
        for m in args.modes
        if (b, f, *m.split(":")) != BASELINE
    ]
    rows = []
    for name in args.instances:
        exact = in_fresh_process(label_job, name)["front"]
        base = None
        for backend, formulation, start, warm in configs:
            r = in_fresh_process(job, name, backend, formulation, start, warm, args.time_limit)
            agree = (
                r["status"] == "optimal"
                and len(r["front"]) == len(exact)
                and all(
                    ka == kb and same_length(la, lb)
                    for (ka, la), (kb, lb) in zip(r["front"], exact)
                )
            )
            if base is None:
                base = r
            ratio = base["runtime_s"] / r["runtime_s"] if r["status"] == "optimal" else float("nan")
            rows.append(
                {
                    "instance": name,
                    "backend": backend,
                    "formulation": formulation,
                    "start:warm": f"{start}:{warm}",
                    "status": r["status"],
                    "front = label": agree,
                    "total s": r["runtime_s"],
                    "point s": " / ".join(f"{t:.2f}" for t in r["per_point"]),
                    "prepare s": r["prepare_s"],
                    "nodes": r["nodes"],
                    "speed-up vs big-M HiGHS": ratio,
                }
            )
            print(rows[-1], flush=True)
    table = pd.DataFrame(rows)
    report(table, args.csv, floats="{:.2f}")
    hit = table[
        (table.instance == "dataset1")
        & (table.backend == "highs")
        & (table.formulation == "arc-flow")
        & (table["start:warm"] == "greedy:cutoff")
    ]
    if not hit.empty:
        got = float(hit["speed-up vs big-M HiGHS"].iloc[0])
        verdict = "met" if got >= TARGET else "NOT met"
        print(
            f"\ntarget: arc-flow on HiGHS >= {TARGET:g}x faster than big-M on data set 1: "
            f"{got:.2f}x, {verdict}"
        )


if __name__ == "__main__":
    main()
