"""Data set fronts: label-setting against the big-M MILP on HiGHS, measured in one run.

Claim: the exact Pareto front of data set 1 by label-setting is at least 300 times faster than
by the big-M MILP on HiGHS. Each method runs in a fresh process and computes the whole Problem 1
front from the loaded instance (candidate arcs and bounds included); label-setting is repeated
``--repeat`` times in its process and the median kept, the MILP runs once. Every front is
checked against the other method's.

    .venv/bin/python benchmarks/exact_methods.py [--repeat 5] [--csv FILE]
"""

from __future__ import annotations

import argparse
import statistics
import time
from typing import Any

import pandas as pd
from common import baseline_mib, in_fresh_process, report

TARGET = 300.0

OPTIONS = {"milp": {"formulation": "big-m", "start": "none", "warm": "off"}}
"""The MILP this table is about: big-M, cold, no incumbents (``milp.py`` has the rest)."""


def front_job(name: str, method: str, repeat: int) -> dict[str, Any]:
    import uavplan

    times, result = [], None
    for _ in range(repeat):
        inst = uavplan.load(name)  # a fresh instance: arcs and bounds are rebuilt every time
        began = time.perf_counter()
        result = uavplan.solve(inst, method=method, **OPTIONS.get(method, {}))
        times.append(time.perf_counter() - began)
    assert result is not None
    return {
        "runtime_s": statistics.median(times),
        "front": [(p.corrections, p.length) for p in result.front],
        "solves": len(result.stats.get("solves", [])),
    }


def main() -> None:
    import uavplan
    from uavplan.solvers import same_length

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=5, help="label-setting repetitions")
    parser.add_argument("--csv", help="also write the table to this CSV file")
    parser.add_argument("--instances", nargs="+", default=uavplan.bundled_names())
    args = parser.parse_args()
    base = baseline_mib()
    rows = []
    for name in args.instances:
        label = in_fresh_process(front_job, name, "label", args.repeat)
        milp = in_fresh_process(front_job, name, "milp", 1)
        fa, fb = label["front"], milp["front"]
        agree = len(fa) == len(fb) and all(
            ka == kb and same_length(la, lb) for (ka, la), (kb, lb) in zip(fa, fb)
        )
        ratio = milp["runtime_s"] / label["runtime_s"]
        rows.append(
            {
                "instance": name,
                "front (corrections: m)": ", ".join(f"{k}: {L:.3f}" for k, L in fa),
                "agree": agree,
                "label_s": label["runtime_s"],
                "milp_s": milp["runtime_s"],
                "milp/label": ratio,
                "milp_solves": milp["solves"],
                "label_peak_MiB": label["peak_mib"],
                "milp_peak_MiB": milp["peak_mib"],
                f">= {TARGET:g}x": ratio >= TARGET,
            }
        )
    print(f"baseline (interpreter + imports): {base:.0f} MiB")
    report(pd.DataFrame(rows), args.csv)


if __name__ == "__main__":
    main()
