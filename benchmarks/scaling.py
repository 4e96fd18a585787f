"""How the exact methods' cost grows: a series of generated instances, 100 to 1000 km a side.

For each side length (contest density, data set 1 parameters, one seed) label-setting computes
the whole Problem 1 front in a fresh process: runtime (candidate arcs, bounds, search, checker)
and peak memory. The big-M MILP on HiGHS gets the same instances with a time limit per front
(``--milp-limit``, default 600 s); once a size does not finish within it, larger sizes are not
attempted. Where the MILP finishes, its front must equal label-setting's.

Growth exponents are least-squares slopes of log runtime against log points: for
label-setting over the sizes of at least 100 km (the smaller ones mostly time start-up), for
the MILP over every size it finished (the 25 km and 50 km sizes are there so that it finishes
more than one).

    .venv/bin/python benchmarks/scaling.py [--areas 25 50 100 200 400 700 1000] [--seed 7]
        [--milp-limit 600] [--csv FILE]
"""

from __future__ import annotations

import argparse
import math
import time
from typing import Any

import pandas as pd
from common import baseline_mib, growth_exponent, in_fresh_process, report

OPTIONS = {"milp": {"formulation": "big-m", "start": "none", "warm": "off"}}
"""The MILP this table was measured with: big-M, cold (``milp.py`` compares the others)."""


def solve_job(area: float, seed: int, method: str, limit: float | None) -> dict[str, Any]:
    import uavplan

    inst = uavplan.generate(area, seed=seed)
    began = time.perf_counter()
    result = uavplan.solve(inst, method=method, time_limit=limit, **OPTIONS.get(method, {}))
    front = result.front
    return {
        "runtime_s": time.perf_counter() - began,
        "points": inst.n,
        "arcs": inst.arcs.count,
        "status": result.status.value,
        "front": [(p.corrections, p.length) for p in front],
        "gap": max((p.gap for p in front), default=math.inf),
    }


def main() -> None:
    from uavplan.solvers import same_length

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument(
        "--areas", type=float, nargs="+", default=[25, 50, 100, 200, 400, 700, 1000]
    )
    parser.add_argument("--seed", type=int, default=7)
    parser.add_argument("--milp-limit", type=float, default=600.0, metavar="S")
    parser.add_argument("--csv", help="also write the table to this CSV file")
    args = parser.parse_args()
    base = baseline_mib()
    rows, milp_open = [], True
    for area in args.areas:
        label = in_fresh_process(solve_job, area, args.seed, "label", None)
        row: dict[str, Any] = {
            "area_km": area,
            "points": label["points"],
            "arcs": label["arcs"],
            "front": f"{label['front'][0][0]}-{label['front'][-1][0]}" if label["front"] else "",
            "label_s": label["runtime_s"],
            "label_MiB": label["peak_mib"],
            "milp_status": "not attempted",
            "milp_s": math.nan,
            "milp_MiB": math.nan,
            "milp/label": math.nan,
            "agree": "",
        }
        if milp_open:
            milp = in_fresh_process(solve_job, area, args.seed, "milp", args.milp_limit)
            row.update(milp_status=milp["status"], milp_s=milp["runtime_s"])
            row.update(milp_MiB=milp["peak_mib"])
            if milp["status"] == "optimal":
                fa, fb = label["front"], milp["front"]
                row["agree"] = len(fa) == len(fb) and all(
                    ka == kb and same_length(la, lb) for (ka, la), (kb, lb) in zip(fa, fb)
                )
                row["milp/label"] = milp["runtime_s"] / label["runtime_s"]
            else:
                row["milp_status"] += f" (gap {milp['gap']:.2%})"
                milp_open = False
        rows.append(row)
    table = pd.DataFrame(rows)
    done = table[table["milp_status"] == "optimal"]
    large = table[table["area_km"] >= 100]
    print(f"baseline (interpreter + imports): {base:.0f} MiB")
    print(f"MILP time limit per front: {args.milp_limit:g} s")
    report(table, args.csv)
    print(
        "growth exponent (runtime ~ points^b): label-setting "
        f"b = {growth_exponent(list(large['points']), list(large['label_s'])):.2f} "
        f"(over {len(large)} sizes of at least 100 km); "
        f"MILP b = {growth_exponent(list(done['points']), list(done['milp_s'])):.2f} "
        f"(over {len(done)} size(s) that finished)"
    )


if __name__ == "__main__":
    main()
