"""Problem 3, unreliable corrections: each objective by each of its exact methods.

Each row solves one objective with one method in a fresh process, from the loaded instance
(the Problem 1 front, the backward bounds and the checker on every returned path included),
and the median of ``--repeat`` runs is kept for runs under a second. ``vs_first`` is the
runtime against the objective's first method on the same instance and budget; ``agrees``
says whether the answer (corrections, exact probability, length of every point) equals the
first method's. Rows:

* ``prob1``: the probability-1 front, by label-setting with a second residual, by the
  label-setting over outcome distributions and the branch and bound with probability floor 1
  (no budget) and by the all-fail big-M MILP on HiGHS (``--prob1-methods`` chooses);
* ``max-probability``: at the Problem 1 minimum budget, by the label-setting over outcome
  distributions, the branch and bound and by listing every path within the budget; then by
  the branch and bound alone at every budget up to the cheapest probability-1 budget
  (``--per-budget``);
* ``tradeoff``: the complete (probability, corrections, length) front within the cheapest
  probability-1 budget, by the label-setting over outcome distributions and the branch and
  bound (and by the listing where ``--enumerate-tradeoff`` asks for it; it stops at its path
  limit on these data sets).

``benchmarks/reliability_speed.py`` measures these methods against the code before the
label-setting over outcome distributions and the branch and bound's dominance.

    .venv/bin/python benchmarks/reliability.py [--instances dataset1 dataset2]
        [--prob1-methods label outcome-label bnb milp] [--objectives prob1 max-probability tradeoff]
        [--repeat 3] [--per-budget] [--time-limit 1800] [--csv FILE]
"""

from __future__ import annotations

import argparse
import statistics
import time
from fractions import Fraction
from typing import Any

import pandas as pd
from common import in_fresh_process, report


def job(
    name: str, objective: str, method: str, budget: int | None, repeat: int, limit: float
) -> dict[str, Any]:
    import uavplan

    times, result = [], None
    for _ in range(repeat):
        inst = uavplan.load(name)
        began = time.perf_counter()
        result = uavplan.solve(inst, method, objective, problem=3, budget=budget, time_limit=limit)
        times.append(time.perf_counter() - began)
        if times[-1] > 1.0:
            break
    assert result is not None
    stats = result.stats.get(method, result.stats)  # certify nests each method's stats
    return {
        "runtime_s": statistics.median(times),
        "status": result.status.value,
        "budget": result.stats.get("budget", budget),
        "points": [
            (p.corrections, str(p.report.exact_probability), p.length) for p in result.front
        ],
        "work": stats.get("nodes", stats.get("labels", "")),
        "problem1": result.stats.get("problem1_optima", []),
    }


def _text(points: list[tuple[int, str, float]], limit: int = 6) -> str:
    def one(k: int, p: str, L: float) -> str:
        return f"{k}: {float(Fraction(p)):.6g} @ {L:.1f}"

    shown = [one(*p) for p in points[:limit]]
    more = f" (+{len(points) - limit} more)" if len(points) > limit else ""
    return "; ".join(shown) + more or "none"


def _same(a: list[tuple[int, str, float]], b: list[tuple[int, str, float]]) -> bool:
    from uavplan.solvers import same_length

    return len(a) == len(b) and all(
        ka == kb and pa == pb and same_length(la, lb) for (ka, pa, la), (kb, pb, lb) in zip(a, b)
    )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--instances", nargs="+", default=["dataset1", "dataset2"])
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument(
        "--per-budget", action="store_true", help="max-probability at every budget up to certainty"
    )
    parser.add_argument("--enumerate-tradeoff", action="store_true")
    parser.add_argument(
        "--prob1-methods", nargs="+", default=["label", "outcome-label", "bnb", "milp"]
    )
    parser.add_argument("--objectives", nargs="+", default=["prob1", "max-probability", "tradeoff"])
    parser.add_argument("--time-limit", type=float, default=1800.0, help="per run (s)")
    parser.add_argument("--csv", help="also write the table to this CSV file")
    args = parser.parse_args()
    rows: list[dict[str, Any]] = []

    def add(name: str, objective: str, method: str, out: dict, first: dict | None) -> None:
        rows.append(
            {
                "instance": name,
                "objective": objective,
                "budget": out["budget"] if out["budget"] is not None else "-",
                "method": method,
                "status": out["status"],
                "answer (k: probability @ m)": _text(out["points"]),
                "points": len(out["points"]),
                "nodes / labels": out["work"],
                "runtime_s": out["runtime_s"],
                "vs_first": out["runtime_s"] / first["runtime_s"] if first else float("nan"),
                "agrees": _same(out["points"], first["points"]) if first else True,
                "peak_mib": out["peak_mib"],
            }
        )
        print(rows[-1], flush=True)

    for name in args.instances:
        plan = [
            ("prob1", args.prob1_methods),
            ("max-probability", ["outcome-label", "bnb", "enumerate"]),
            (
                "tradeoff",
                ["outcome-label", "bnb", "enumerate"]
                if args.enumerate_tradeoff
                else ["outcome-label", "bnb"],
            ),
        ]
        plan = [(objective, methods) for objective, methods in plan if objective in args.objectives]
        outs: dict[tuple[str, str], dict[str, Any]] = {}
        for objective, methods in plan:
            for method in methods:
                out = in_fresh_process(
                    job, name, objective, method, None, args.repeat, args.time_limit
                )
                outs[objective, method] = out
                add(name, objective, method, out, outs[objective, methods[0]])
        certain = outs.get(("prob1", "label"), {}).get("points")
        if args.per_budget and certain and ("max-probability", "bnb") in outs:
            fewest = outs["max-probability", "bnb"]["budget"]
            for budget in range(fewest + 1, certain[0][0] + 1):
                out = in_fresh_process(
                    job, name, "max-probability", "bnb", budget, args.repeat, args.time_limit
                )
                add(name, "max-probability", "bnb", out, None)
        for e in next(iter(outs.values()))["problem1"]:
            print(
                f"{name}: Problem 1 optimum with {e['corrections']} corrections "
                f"({e['length']:.4f} m) reaches B with probability {e['probability']:.6g} "
                f"(= {e['probability_fraction']})"
            )
    table = pd.DataFrame(rows)
    report(table, args.csv)
    proved = table[table["status"] == "optimal"]
    if not proved["agrees"].all():
        raise SystemExit("two exact methods gave different answers (see agrees)")


if __name__ == "__main__":
    main()
