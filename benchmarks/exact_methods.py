"""Runtime of the exact Problem 1 methods on the bundled data sets, measured in one run.

Each method computes the whole Pareto front; label-setting is repeated (``--repeat``) and its
median kept, the MILP runs once. Every front is checked against the other method's.

    .venv/bin/python benchmarks/exact_methods.py [--repeat 5] [--csv FILE]
"""

from __future__ import annotations

import argparse
import os
import platform
import statistics
import time
from importlib.metadata import version

import pandas as pd

import uavplan
from uavplan.solvers import same_length


def timed(instance: uavplan.Instance, method: str) -> tuple[float, uavplan.Result]:
    began = time.perf_counter()
    result = uavplan.solve(instance, method=method)
    return time.perf_counter() - began, result


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=5, help="label-setting repetitions")
    parser.add_argument("--csv", help="also write the table to this CSV file")
    parser.add_argument("--instances", nargs="+", default=uavplan.bundled_names())
    args = parser.parse_args()
    rows = []
    for name in args.instances:
        # Loading builds the candidate arcs and the backward bound, shared by both methods;
        # a fresh instance per run keeps every run alike.
        label_times = []
        for _ in range(args.repeat):
            t, label = timed(uavplan.load(name), "label")
            label_times.append(t)
        t_milp, milp = timed(uavplan.load(name), "milp")
        fa = [(p.corrections, p.length) for p in label.front]
        fb = [(p.corrections, p.length) for p in milp.front]
        agree = len(fa) == len(fb) and all(
            ka == kb and same_length(la, lb) for (ka, la), (kb, lb) in zip(fa, fb)
        )
        t_label = statistics.median(label_times)
        front = ", ".join(f"{k}: {L:.3f}" for k, L in fa)
        rows.append(
            {
                "instance": name,
                "front (corrections: m)": front,
                "agree": agree,
                "label_s": t_label,
                "milp_s": t_milp,
                "milp/label": t_milp / t_label,
                "milp_solves": len(milp.stats["solves"]),
            }
        )
    table = pd.DataFrame(rows)
    print(
        f"machine: {platform.machine()}, {os.cpu_count()} cores, {platform.platform()}, "
        f"Python {platform.python_version()}"
    )
    print(
        "versions: "
        + ", ".join(f"{p} {version(p)}" for p in ("uavplan", "highspy", "numpy", "scipy", "pandas"))
    )
    print(table.to_string(index=False, float_format=lambda x: f"{x:.3f}"))
    if args.csv:
        table.to_csv(args.csv, index=False)


if __name__ == "__main__":
    main()
