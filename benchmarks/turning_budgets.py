"""Problem 2's label route on generated instances: the budget bound and margin paths vs before.

Each row computes the Problem 2 front (geometric model, R = 200 m, free heading at A) of one
generated instance in a fresh process, from the loaded instance (candidate arcs, the Problem 1
relaxation, upper bounds, cost-to-go tables and search included; the checker's pass over the
front paths, which ``uavplan solve`` adds, is not). ``old`` is the route as it was
(``turning_front(..., budgets=False, margins=())``: the Problem 1 G and C, no per-budget
bound, no margin paths), ``new`` the default. ``old / new`` is the ratio of total times,
``same front`` whether both fronts are proved and equal (corrections, lengths to 1e-9
relative).

    .venv/bin/python benchmarks/turning_budgets.py [--instances gen:400:7 ...]
        [--max-labels 2000000] [--csv FILE]

Measured with ``--instances gen:400:7 gen:400:8 gen:700:7 gen:1000:7 gen:200:7 gen:200:8
gen:300:7 gen:400:9`` (x86_64, 2 cores shared with other work, so times are noisy; Python
3.11.7, numpy 2.4.6; one run; the old route stops at its label limit after the layer that
passes it):

| instance | points | route | status | front | labels | total (s) | peak (MiB) | old/new | same |
| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |
| 400 km, seed 7 | 9 778 | old | feasible (label limit) | 38-40 | 2 262 920 | 126.9 | 769 | | |
| 400 km, seed 7 | 9 778 | new | optimal | 36-40 | 15 380 | 3.40 | 254 | 37.3 | — |
| 400 km, seed 8 | 9 778 | old | feasible (label limit) | 36-41 | 2 172 130 | 103.5 | 566 | | |
| 400 km, seed 8 | 9 778 | new | optimal | 36-41 | 335 | 1.16 | 219 | 89.4 | — |
| 700 km, seed 7 | 29 941 | old | feasible (label limit) | 63-72 | 2 170 746 | 79.8 | 837 | | |
| 700 km, seed 7 | 29 941 | new | optimal | 63-72 | 1 005 | 4.59 | 401 | 17.4 | — |
| 1000 km, seed 7 | 61 102 | old | feasible (label limit) | 95-105 | 6 920 712 | 180.4 | 1 422 | | |
| 1000 km, seed 7 | 61 102 | new | optimal | 92-105 | 9 940 | 34.8 | 847 | 5.19 | — |
| 200 km, seed 7 | 2 446 | old | optimal | 17-19 | 166 | 0.92 | 153 | | |
| 200 km, seed 7 | 2 446 | new | optimal | 17-19 | 125 | 0.64 | 153 | 1.44 | yes |
| 200 km, seed 8 | 2 446 | old | optimal | 17-20 | 981 | 0.87 | 154 | | |
| 200 km, seed 8 | 2 446 | new | optimal | 17-20 | 90 | 0.59 | 154 | 1.48 | yes |
| 300 km, seed 7 | 5 501 | old | optimal | 27-29 | 248 | 1.48 | 181 | | |
| 300 km, seed 7 | 5 501 | new | optimal | 27-29 | 86 | 0.75 | 181 | 1.97 | yes |
| 400 km, seed 9 | 9 778 | old | optimal | 36-40 | 10 106 | 2.86 | 219 | | |
| 400 km, seed 9 | 9 778 | new | optimal | 36-40 | 319 | 1.22 | 219 | 2.35 | yes |

The 1000 km instance's 35 s are the Problem 1 relaxation (12.8 s), the margin paths (12.4 s:
a second Problem 1 front, on candidate arcs built again, because the Problem 1 paths at 92-94
corrections do not fly), the budget tables (8.2 s) and the search (1.0 s); elsewhere every
Problem 1 front path flies, or nearly, and the margin front costs little or nothing. Where
the old route stopped, its front is that of the best paths it knew: at 400 km seed 8 its
41-correction point (415 567.187 m) is longer than the proved one (415 529.460 m), and at
400 km seed 7 and 1000 km it has no point at 36-37 and 92-94 corrections.
"""

from __future__ import annotations

import argparse
import time
from typing import Any

import pandas as pd
from common import in_fresh_process, report

ROUTES = {"old": {"budgets": False, "margins": ()}, "new": {}}


def front_job(name: str, route: str, max_labels: int) -> dict[str, Any]:
    import uavplan
    from uavplan.model import Turning
    from uavplan.solvers import turning_front

    _, km, seed = name.split(":")
    inst = uavplan.generate(float(km), seed=int(seed))
    began = time.perf_counter()
    raw = turning_front(
        inst,
        Turning(radius=inst.params.turning_radius),
        max_labels=max_labels,
        **ROUTES[route],
    )
    s = raw.stats
    return {
        "runtime_s": time.perf_counter() - began,
        "points": inst.n,
        "complete": raw.complete,
        "status": "optimal" if raw.complete else f"feasible ({raw.reason})",
        "front": [(p.corrections, p.length) for p in raw.points],
        "labels": s.labels,
        "relaxation_s": s.relaxation_seconds,
        "margin_s": s.margin_seconds,
        "tables_s": s.cost_to_go_seconds + s.budget_seconds,
        "search_s": s.search_seconds,
    }


def _same(a: list[tuple[int, float]], b: list[tuple[int, float]]) -> bool:
    return len(a) == len(b) and all(
        k == kb and abs(x - y) <= 1e-9 * max(abs(x), 1.0) for (k, x), (kb, y) in zip(a, b)
    )


def _front_text(front: list[tuple[int, float]]) -> str:
    if not front:
        return "none"
    return f"{front[0][0]}-{front[-1][0]}: {front[0][1]:.3f} .. {front[-1][1]:.3f}"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument(
        "--instances", nargs="+", default=["gen:400:7", "gen:400:8", "gen:700:7", "gen:1000:7"]
    )
    parser.add_argument("--max-labels", type=int, default=2_000_000)
    parser.add_argument("--csv", help="also write the table to this CSV file")
    args = parser.parse_args()
    rows = []
    for name in args.instances:
        outs = {r: in_fresh_process(front_job, name, r, args.max_labels) for r in ROUTES}
        both = outs["old"]["complete"] and outs["new"]["complete"]
        same = both and _same(outs["old"]["front"], outs["new"]["front"])
        for route, out in outs.items():
            rows.append(
                {
                    "instance": name,
                    "points": out["points"],
                    "route": route,
                    "status": out["status"],
                    "front (corrections: m)": _front_text(out["front"]),
                    "labels": out["labels"],
                    "relaxation_s": out["relaxation_s"],
                    "margin_s": out["margin_s"],
                    "tables_s": out["tables_s"],
                    "search_s": out["search_s"],
                    "total_s": out["runtime_s"],
                    "peak_mib": out["peak_mib"],
                    "old_over_new": outs["old"]["runtime_s"] / outs["new"]["runtime_s"],
                    "same_front": "yes" if same else ("—" if not both else "NO"),
                }
            )
            print(rows[-1], flush=True)
    table = pd.DataFrame(rows)
    report(table, args.csv)
    if (table["same_front"] == "NO").any():
        raise SystemExit("a proved front differs between the old and the new route")


if __name__ == "__main__":
    main()
