"""A continental instance: the exact Pareto front at 1000 km x 1000 km, contest density.

Claim: on this 2-core machine, label-setting gives the exact Problem 1 front of a generated
1000 km x 1000 km instance (about 61 000 points) in at most 60 s with at most 4 GiB peak
memory. Each seed runs in a fresh process; the time covers everything after the instance is
in memory: candidate arcs (k-d tree), the backward bounds, the search, and the checker on every
front path.

    .venv/bin/python benchmarks/continental.py [--area-km 1000] [--seeds 7 8 9] [--csv FILE]
"""

from __future__ import annotations

import argparse
import time
from typing import Any

import pandas as pd
from common import baseline_mib, in_fresh_process, report

TARGET_S, TARGET_MIB = 60.0, 4096.0


def label_job(area: float, seed: int) -> dict[str, Any]:
    import uavplan

    inst = uavplan.generate(area, seed=seed)
    began = time.perf_counter()
    arcs = inst.arcs
    arcs.distance_to_end, arcs.corrections_to_end  # noqa: B018  (built here to time them)
    arcs_s = time.perf_counter() - began
    result = uavplan.solve(inst, method="label")
    total = time.perf_counter() - began
    front = result.front
    return {
        "runtime_s": total,
        "points": inst.n,
        "arcs": arcs.count,
        "arcs_s": arcs_s,
        "search_s": total - arcs_s,
        "status": result.status.value,
        "front_points": len(front),
        "corrections": f"{front[0].corrections}-{front[-1].corrections}" if front else "",
        "shortest_m": front[-1].length if front else float("nan"),
        "labels": result.stats.get("labels"),
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--area-km", type=float, default=1000.0)
    parser.add_argument("--seeds", type=int, nargs="+", default=[7, 8, 9])
    parser.add_argument("--csv", help="also write the table to this CSV file")
    args = parser.parse_args()
    base = baseline_mib()
    rows = []
    for seed in args.seeds:
        out = in_fresh_process(label_job, args.area_km, seed)
        ok = out["runtime_s"] <= TARGET_S and out["peak_mib"] <= TARGET_MIB
        rows.append({"area_km": args.area_km, "seed": seed, **out, "target met": ok})
    print(f"baseline (interpreter + imports): {base:.0f} MiB")
    print(f"target: front in <= {TARGET_S:g} s with <= {TARGET_MIB:g} MiB peak")
    report(pd.DataFrame(rows), args.csv)


if __name__ == "__main__":
    main()
