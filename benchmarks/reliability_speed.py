"""Problem 3 before and after the label-setting over outcome distributions: three rows, old and
new measured in one run, each in a fresh process, with their ratio and whether the fronts agree.

The old code is the package at ``--baseline`` (a git revision, default the last one before
these changes), unpacked with ``git archive`` into a temporary directory and imported from
there (``PYTHONPATH``, ahead of the editable install); the new code is the working tree. Rows:

* ``tradeoff``: data set 2's complete trade-off front (default budget, 21 corrections) by the
  default method -- old the branch and bound, new ``outcome-label``;
* ``certify``: the same by ``--method certify`` -- old bnb then enumerate (the listing
  stops at its path limit there, so the old certify does not finish), new outcome-label then
  bnb;
* ``bnb``: the same front by the branch and bound, before and after its dominance rule;
* ``prob1``: data set 2's probability-1 front by certify's second method -- old bnb, new
  outcome-label;
* ``continental``: the probability-1 front of ``uavplan generate --area-km 1000 --seed 7``
  (61 102 points) by the default method, label-setting on the all-fail flight.

``runtime_s`` is the solve alone (loading and imports excluded; the arcs, bounds, Problem 1
baseline and the checker on every returned path included). ``same`` compares corrections,
exact probability and length (to the package's tolerance) of every point with the old run's.

    .venv/bin/python benchmarks/reliability_speed.py [--rows tradeoff certify prob1 continental]
        [--baseline REV] [--time-limit 1800] [--csv FILE]

Measured in one run (``--csv``) on the shared 2-core machine, under a load of 4-6 from other
work (quiet, the old tradeoff row is about 277 s, the old prob1 row 110 s, the old continental
row 47 s, so every time here is about 1.5-2 times its quiet value):

| row | old | status | old (s) | new | status | new (s) | old/new | points | same |
| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |
| tradeoff | bnb | optimal | 536.1 | outcome-label | optimal | 2.65 | 202 | 23 | yes |
| certify | bnb+enumerate | feasible | 569.1 | outcome-label+bnb | optimal | 10.7 | 53 | 23 | yes |
| bnb | bnb | optimal | 536.1 | bnb | optimal | 9.30 | 58 | 23 | yes |
| prob1 | bnb | optimal | 196.6 | outcome-label | optimal | 0.65 | 303 | 1 | yes |
| continental | label | optimal | 80.4 | label | optimal | 28.8 | 2.8 | 16 | yes |

The old certify is ``feasible``: its listing stops at its 200 000-path limit, so only the
branch and bound proves its answer.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path
from typing import Any

import pandas as pd
from common import package_at, report

BASELINE = "bbc5988"
"""The last revision before the outcome-distribution label-setting and the all-fail corners."""

CHILD = r"""
import json, sys, time
import uavplan
from uavplan.model import generate
name, method, objective, limit = sys.argv[1:5]
if name.startswith("generated:"):
    inst = generate(area_km=float(name.split(":")[1]), seed=int(name.split(":")[2]))
else:
    inst = uavplan.load(name)
began, cpu = time.perf_counter(), time.process_time()
res = uavplan.solve(inst, method, objective, problem=3, time_limit=float(limit))
took, cpu = time.perf_counter() - began, time.process_time() - cpu
points = [(p.corrections, str(p.report.exact_probability), p.length) for p in res.front]
print(json.dumps({"runtime_s": took, "cpu_s": cpu, "status": res.status.value, "points": points,
                  "where": uavplan.__file__}))
"""

ROWS = {
    "tradeoff": ("dataset2", "tradeoff", ("bnb", "outcome-label")),
    "certify": ("dataset2", "tradeoff", ("certify", "certify")),
    "bnb": ("dataset2", "tradeoff", ("bnb", "bnb")),
    "prob1": ("dataset2", "prob1", ("bnb", "outcome-label")),
    "continental": ("generated:1000:7", "prob1", ("label", "label")),
}


def _run(pythonpath: Path | None, name: str, method: str, objective: str, limit: float) -> dict:
    env = dict(os.environ)
    if pythonpath is not None:
        env["PYTHONPATH"] = str(pythonpath)
    out = subprocess.run(
        [sys.executable, "-c", CHILD, name, method, objective, str(limit)],
        env=env, capture_output=True, text=True, check=True,
    )  # fmt: skip
    return json.loads(out.stdout.strip().splitlines()[-1])


def _same(a: list, b: list) -> bool:
    from uavplan.solvers import same_length

    return len(a) == len(b) and all(
        ka == kb and pa == pb and same_length(la, lb) for (ka, pa, la), (kb, pb, lb) in zip(a, b)
    )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rows", nargs="+", default=list(ROWS), choices=list(ROWS))
    parser.add_argument("--baseline", default=BASELINE, help="git revision of the old code")
    parser.add_argument("--time-limit", type=float, default=1800.0, help="per run (s)")
    parser.add_argument("--csv", help="also write the table to this CSV file")
    args = parser.parse_args()
    rows: list[dict[str, Any]] = []
    olds: dict[tuple[str, str, str], dict] = {}  # an old run two rows share is made once
    with tempfile.TemporaryDirectory() as tmp:
        old_pkg = package_at(args.baseline, Path(tmp))
        for row in args.rows:
            name, objective, (old_method, new_method) = ROWS[row]
            key = (name, old_method, objective)
            if key not in olds:
                olds[key] = _run(old_pkg, name, old_method, objective, args.time_limit)
            old = olds[key]
            assert old["where"].startswith(tmp), old["where"]
            new = _run(None, name, new_method, objective, args.time_limit)
            rows.append(
                {
                    "row": row,
                    "instance": name.replace("generated:1000:7", "1000 km, seed 7"),
                    "objective": objective,
                    "old method": old_method,
                    "old status": old["status"],
                    "old_s": old["runtime_s"],
                    "old_cpu_s": old["cpu_s"],
                    "new method": new_method,
                    "new status": new["status"],
                    "new_s": new["runtime_s"],
                    "new_cpu_s": new["cpu_s"],
                    "old/new": old["runtime_s"] / new["runtime_s"],
                    "old/new cpu": old["cpu_s"] / new["cpu_s"],
                    "load": os.getloadavg()[0],
                    "points": len(new["points"]),
                    "same front": _same(old["points"], new["points"]),
                }
            )
            print(rows[-1], flush=True)
    table = pd.DataFrame(rows)
    report(table, args.csv, floats="{:.2f}")
    finished = table[table["old status"] == "optimal"]
    if not finished["same front"].all():
        raise SystemExit("an old and a new front differ (see same front)")


if __name__ == "__main__":
    main()
