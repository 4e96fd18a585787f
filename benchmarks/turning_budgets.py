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

Measured with the defaults and with ``--instances gen:200:7 gen:200:8 gen:300:7 gen:400:9``
(x86_64, 2 cores shared with other work, so times are noisy; Python 3.11.7, numpy 2.4.6;
one run each; the old route stops at its label limit after the layer that passes it):

| instance | points | route | status | front | labels | total (s) | peak (MiB) | old/new | same |
| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |
| 400 km, seed 7 | 9 778 | old | feasible (label limit) | 38-40 | 2 262 920 | 118.5 | 764 | | |
| 400 km, seed 7 | 9 778 | new | optimal | 36-40 | 15 380 | 2.77 | 254 | 42.7 | — |
| 400 km, seed 8 | 9 778 | old | feasible (label limit) | 36-41 | 2 172 130 | 108.1 | 550 | | |
| 400 km, seed 8 | 9 778 | new | optimal | 36-41 | 335 | 2.89 | 249 | 37.3 | — |
| 700 km, seed 7 | 29 941 | old | feasible (label limit) | 63-72 | 2 170 746 | 129.6 | 827 | | |
| 700 km, seed 7 | 29 941 | new | optimal | 63-72 | 1 005 | 11.4 | 482 | 11.4 | — |
| 1000 km, seed 7 | 61 102 | old | feasible (label limit) | 95-105 | 6 920 712 | 235.9 | 1 422 | | |
| 1000 km, seed 7 | 61 102 | new | optimal | 92-105 | 9 940 | 36.1 | 842 | 6.53 | — |
| 200 km, seed 7 | 2 446 | old | optimal | 17-19 | 166 | 1.46 | 153 | | |
| 200 km, seed 7 | 2 446 | new | optimal | 17-19 | 125 | 0.72 | 165 | 2.04 | yes |
| 200 km, seed 8 | 2 446 | old | optimal | 17-20 | 981 | 1.01 | 154 | | |
| 200 km, seed 8 | 2 446 | new | optimal | 17-20 | 90 | 0.90 | 164 | 1.12 | yes |
| 300 km, seed 7 | 5 501 | old | optimal | 27-29 | 248 | 1.73 | 181 | | |
| 300 km, seed 7 | 5 501 | new | optimal | 27-29 | 86 | 1.29 | 202 | 1.34 | yes |
| 400 km, seed 9 | 9 778 | old | optimal | 36-40 | 10 106 | 3.43 | 219 | | |
| 400 km, seed 9 | 9 778 | new | optimal | 36-40 | 319 | 2.33 | 253 | 1.47 | yes |

The 1000 km instance's 36 s are the Problem 1 relaxation (13.8 s), the margin paths (12.4 s,
a second Problem 1 front on new candidate arcs), the budget tables (8.2 s) and the search
(1.3 s). Where the old route stopped, its front is that of the best paths it knew: at 400 km
seed 8 its 41-correction point (415 567.187 m) is longer than the proved one (415 529.460
m), and at 400 km seed 7 and 1000 km it has no point at 36-37 and 92-94 corrections.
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
