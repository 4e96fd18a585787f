"""The arc-pair bounds and the other ideas tried for the MILP front, each on and off, as
ratios to arc-flow (the default before arc-pair), measured in one run.

Claim: with the arc-pair relaxation's bounds (``--formulation arc-pair``, the default) the MILP
half of ``make demo`` (data set 1, certify) takes at most 5 s, and the MILP front of the
generated 200 km instance (seed 7, 2 446 points) is certified in at most 120 s; arc-flow
(before) took 25 s and did not finish in 600 s.

Each row runs in a fresh process: build the model, get the greedy incumbents, run the
ε-constraint sweep (HiGHS, ``greedy:cutoff``), compare the front with label-setting's. A row
switches one idea on or off against arc-pair with all its parts:

* ``arc-flow (before)``: the default before, its shortest-length solve before the sweep
  (the baseline of the ratios);
* ``arc-flow, new sweep``: the same model, the shortest-length solve at the sweep's first
  stall and the fewest-corrections solve skipped when an incumbent meets the model's bound
  (:mod:`uavplan.solvers.milp.drivers`);
* ``arc-pair``: the new default, arc-flow with all three parts of the arc-pair bounds
  (``fix``, ``rows``, ``eliminate``; :mod:`uavplan.model.formulation`), the new sweep;
* ``arc-pair, shortest first``: the old order of the solves;
* ``arc-pair -fix`` / ``-rows`` / ``-eliminate``: one part off;
* ``arc-pair, ipm``: the MIP's LPs by the interior-point method (arc-flow's choice) instead of
  HiGHS's default dual simplex;
* ``big-m``: the paper's formulation, for scale (bundled data sets only).

The candidate arcs are built before the clock starts (label-setting shares them). A ratio
against a baseline stopped by the time limit is a lower bound.

Measured: one full run (this 2-core machine shared with other jobs, load average about 5, so
every time is inflated) and a second, quieter run (load about 2) of the rows that matter.
``first s`` is the first MILP solve: the fewest corrections for arc-flow and big-m, the
shortest path at the bound's count for arc-pair. Every finished front equals label-setting's.
``-fix`` costs nothing because elimination removes the same arcs (their bounds are infinite);
it matters for the model as exported and for its LP relaxation.

    .venv/bin/python benchmarks/milp_bounds.py --no-lp          (load about 5)

    instance   configuration               status      total s  first s  nodes  vs arc-flow
    dataset1   arc-flow (before)           optimal       84.54    62.52      3         1.00
    dataset1   arc-flow, new sweep         optimal      142.03    98.03      4         0.60
    dataset1   arc-pair                    optimal        3.27     0.92      2        25.82
    dataset1   arc-pair, shortest first    optimal        4.61     0.22      2        18.35
    dataset1   arc-pair -fix               optimal        6.41     2.05      2        13.19
    dataset1   arc-pair -rows              optimal        6.38     0.28      2        13.26
    dataset1   arc-pair -eliminate         optimal       51.39    34.90      4         1.65
    dataset1   arc-pair, ipm               optimal        4.44     1.00      2        19.03
    dataset1   big-m                       time limit   300.12   285.25   1213         0.28
    dataset1   certify (label + arc-pair)  optimal        7.30
    gen:200:7  arc-flow (before)           time limit   302.80   300.60      0         1.00
    gen:200:7  arc-flow, new sweep         time limit   301.19   298.50      0         1.01
    gen:200:7  arc-pair                    optimal       18.55     1.35      2      >=16.32
    gen:200:7  arc-pair, shortest first    optimal      107.27     9.80    132       >=2.82
    gen:200:7  arc-pair -fix               optimal       14.65     1.25      2      >=20.68
    gen:200:7  arc-pair -rows              optimal       32.42     0.87      4       >=9.34
    gen:200:7  arc-pair -eliminate         time limit   300.86   297.02      0         1.01
    gen:200:7  arc-pair, ipm               optimal       17.64     1.87      3      >=17.17
    gen:200:7  certify (label + arc-pair)  optimal       17.20

    .venv/bin/python benchmarks/milp_bounds.py --no-lp --time-limit 120 \
        --configs "arc-flow (before)" arc-pair                  (load about 2)

    instance   configuration               status      total s  first s  nodes  vs arc-flow
    dataset1   arc-flow (before)           optimal       30.40    22.72      3         1.00
    dataset1   arc-pair                    optimal        1.15     0.31      2        26.45
    dataset1   certify (label + arc-pair)  optimal        1.89
    gen:200:7  arc-flow (before)           time limit   120.68   120.21      0         1.00
    gen:200:7  arc-pair                    optimal       13.75     1.30      2       >=8.78
    gen:200:7  certify (label + arc-pair)  optimal       12.25

    .venv/bin/python benchmarks/milp_bounds.py --no-milp        (limit 60 s per LP)

    LP (dataset1)  method   variant  length s  length              corr. s  corrections
    big-m          simplex  full         2.33  101806 (611 it.)       2.13  5 (624 it.)
    arc-flow       simplex  full        60.07  limit (16735 it.)     60.04  limit (5837 it.)
    arc-flow       ipm      full        43.55  103196 (20783 it.)    60.05  limit (21 it.)
    arc-flow       simplex  free        10.96  103196 (8322 it.)     60.06  limit (19340 it.)
    arc-pair       simplex  full        60.08  limit (15826 it.)     47.33  8 (8412 it.)
    arc-pair       simplex  posed        0.39  103465 (555 it.)

Why the arc-flow LP relaxation is slow (the LP rows): not its size (43 942 x 58 890 against
big-M's 60 142 x 30 682) but its degeneracy. big-M's rows are slack at a fractional x, so its
LP is nearly the shortest-path LP (101 806 m against Dijkstra's 101 718 m), 611 dual simplex
iterations from the slack basis. arc-flow ties each arc's residual to its x (capacity and
residual rows: a flow with gains) and its LP optimum (103 196 m) lies far from that basis:
8 000 to 35 000 degenerate iterations. Its two dense rows whose lower bounds are parallel to an
objective (corrections >= c_A, length >= l_A) cost the length LP most of its time (11 s left
free against over 60 s); the all-ones corrections objective stays degenerate either way. IPM
(IPX, conjugate gradients) takes over a second an iteration here, and crossover 20 000 more
iterations. The fix in the default is to never solve that LP: arc-pair poses every solve after
its arc elimination, and the first solve's LP takes 0.39 s (555 iterations).

The LP rows solve the LP relaxation of data set 1 (integrality dropped) for each objective in
a fresh HiGHS object: the whole model with no budget (``full``), the same with the
corrections and length rows left free (``free``: their lower bounds are parallel to an
objective), and (``posed``) the length LP as the sweep poses its first solve, at most the
model's bound on the corrections with the arcs that bound eliminates.

    .venv/bin/python benchmarks/milp_bounds.py [--instances dataset1 gen:200:7]
        [--time-limit 300] [--lp-time-limit 60] [--configs ROW ...]
        [--no-lp | --no-milp] [--csv FILE]
"""

from __future__ import annotations

import argparse
import time
from typing import Any

import pandas as pd
from common import in_fresh_process, report

ALL = ("fix", "rows", "eliminate")
CONFIGS: list[tuple[str, str, tuple[str, ...], str | None, bool]] = [
    # (row, formulation, arc-pair parts, HiGHS mip_lp_solver (None: its default), shortest first)
    ("arc-flow (before)", "arc-flow", (), "ipm", True),
    ("arc-flow, new sweep", "arc-flow", (), "ipm", False),
    ("arc-pair", "arc-pair", ALL, None, False),
    ("arc-pair, shortest first", "arc-pair", ALL, None, True),
    ("arc-pair -fix", "arc-pair", ("rows", "eliminate"), None, False),
    ("arc-pair -rows", "arc-pair", ("fix", "eliminate"), None, False),
    ("arc-pair -eliminate", "arc-pair", ("fix", "rows"), None, False),
    ("arc-pair, ipm", "arc-pair", ALL, "ipm", False),
    ("big-m", "big-m", (), None, False),
]
FOR_SCALE = {"big-m"}
"""Rows run on the bundled data sets only (on the 200 km instance they take the whole limit)."""


def _instance(name: str):
    """A bundled name, or ``gen:KM:SEED`` for a generated instance of that size."""
    import uavplan

    if name.startswith("gen:"):
        _, km, seed = name.split(":")
        return uavplan.generate(float(km), seed=int(seed))
    return uavplan.load(name)


def _configure(
    formulation: str, parts: tuple[str, ...], lp_solver: str | None, shortest_first: bool
) -> None:
    """Set the arc-pair parts, HiGHS's LP method and the sweep's order in this (fresh)
    process."""
    import uavplan.model.formulation as formulation_module
    from uavplan.solvers.milp import drivers as milp_drivers
    from uavplan.solvers.milp.backends import highs

    formulation_module.ARC_PAIR_PARTS = frozenset(parts)
    milp_drivers.SHORTEST_FIRST = shortest_first
    if lp_solver is None:
        highs.MIP_LP_SOLVER.pop(formulation, None)
    else:
        highs.MIP_LP_SOLVER[formulation] = lp_solver


def job(
    name: str,
    formulation: str,
    parts: tuple[str, ...],
    lp_solver: str | None,
    shortest_first: bool,
    limit: float,
) -> dict[str, Any]:
    from uavplan.solvers import milp_front

    inst = _instance(name)
    inst.arcs  # noqa: B018  (the candidate arcs are the instance's, not the MILP's)
    _configure(formulation, parts, lp_solver, shortest_first)
    began = time.perf_counter()
    result = milp_front(inst, "pareto", formulation=formulation, time_limit=limit)
    solves = result.stats["solves"]
    first = solves[0]["runtime_s"] if solves else float("nan")
    return {
        "status": result.status.value,
        "front": [(p.corrections, p.length) for p in result.front],
        "runtime_s": time.perf_counter() - began,
        "build_s": result.stats["build_s"],
        "first_solve_s": first,
        "solves": len(solves),
        "nodes": sum(s["nodes"] for s in solves),
    }


def certify_job(name: str) -> dict[str, Any]:
    import uavplan

    inst = _instance(name)
    began = time.perf_counter()
    result = uavplan.solve(inst, method="certify")
    return {"status": result.status.value, "runtime_s": time.perf_counter() - began}


def label_job(name: str) -> dict[str, Any]:
    import uavplan

    result = uavplan.solve(_instance(name), method="label")
    return {"front": [(p.corrections, p.length) for p in result.front]}


def lp_job(formulation: str, method: str, variant: str, limit: float) -> dict[str, Any]:
    """The LP relaxation of data set 1 for each objective, each in a new HiGHS object.

    ``variant``: ``full`` (the whole model, no budget), ``free`` (the same with the
    corrections and length rows left free: their lower bounds are parallel to an objective)
    or ``posed`` (length only, as the sweep poses its first solve: at most the model's bound
    on the corrections, arcs eliminated by the bounds at that budget).
    """
    import highspy
    import numpy as np

    import uavplan
    from uavplan.model.formulation import build_milp
    from uavplan.solvers.milp.backends.base import SolveRequest
    from uavplan.solvers.milp.backends.highs import HighsBackend

    inst = uavplan.load("dataset1")
    data = build_milp(inst, formulation)
    out: dict[str, Any] = {"shape": data.shape}
    objectives = (("length", (1.0, 0.0)), ("corrections", (0.0, 1.0)))
    for what, weights in objectives[:1] if variant == "posed" else objectives:
        backend = HighsBackend(inst, data)
        h = backend.highs
        n = data.shape[1]
        h.changeColsIntegrality(
            n, np.arange(n, dtype=np.int32), np.full(n, highspy.HighsVarType.kContinuous)
        )
        h.setOptionValue("solver", method)
        h.setOptionValue("time_limit", limit)
        request = SolveRequest(weights=weights)
        if variant == "posed":
            k = float(data.row_lower[data.eps_row])
            request = SolveRequest(
                weights, max_corrections=k, fixed_zero=data.removable(inst, max_corrections=k)
            )
        backend.pose(request)
        if variant == "free":
            for row in (data.eps_row, data.length_row):
                h.changeRowBounds(row, -highspy.kHighsInf, highspy.kHighsInf)
        began = time.perf_counter()
        h.run()
        info = h.getInfo()
        out[what] = {
            "s": time.perf_counter() - began,
            "status": h.modelStatusToString(h.getModelStatus()),
            "value": info.objective_function_value,
            "iterations": max(info.simplex_iteration_count, 0)
            + max(info.ipm_iteration_count, 0)
            + max(info.crossover_iteration_count, 0),
        }
    return out


def _same(front: list, exact: list) -> bool:
    from uavplan.solvers import same_length

    return len(front) == len(exact) and all(
        ka == kb and same_length(la, lb) for (ka, la), (kb, lb) in zip(front, exact)
    )


def milp_rows(names: list[str], limit: float, only: list[str] | None) -> list[dict[str, Any]]:
    rows = []
    for name in names:
        exact = in_fresh_process(label_job, name)["front"]
        base = None
        for label, formulation, parts, lp_solver, first in CONFIGS:
            if (label in FOR_SCALE and name.startswith("gen:")) or (only and label not in only):
                continue
            r = in_fresh_process(job, name, formulation, parts, lp_solver, first, limit)
            base = base or r
            proved = r["status"] == "optimal"
            ratio = base["runtime_s"] / r["runtime_s"]
            rows.append(
                {
                    "instance": name,
                    "configuration": label,
                    "status": r["status"],
                    "front = label": _same(r["front"], exact) if proved else False,
                    "total s": r["runtime_s"],
                    "build s": r["build_s"],
                    "first solve s": r["first_solve_s"],
                    "solves": r["solves"],
                    "nodes": r["nodes"],
                    # against an unfinished baseline the ratio is a lower bound
                    "vs arc-flow": ratio,
                    "baseline finished": base["status"] == "optimal",
                }
            )
            print(rows[-1], flush=True)
        c = in_fresh_process(certify_job, name)
        rows.append(
            {
                "instance": name,
                "configuration": "certify (label + arc-pair)",
                "status": c["status"],
                "front = label": c["status"] == "optimal",
                "total s": c["runtime_s"],
            }
        )
        print(rows[-1], flush=True)
    return rows


LP_CONFIGS = [
    ("big-m", "simplex", "full"),
    ("arc-flow", "simplex", "full"),
    ("arc-flow", "ipm", "full"),
    ("arc-flow", "simplex", "free"),
    ("arc-pair", "simplex", "full"),
    ("arc-pair", "simplex", "posed"),
]


def lp_rows(limit: float) -> list[dict[str, Any]]:
    rows = []
    for formulation, method, variant in LP_CONFIGS:
        r = in_fresh_process(lp_job, formulation, method, variant, limit)
        row = {
            "LP relaxation (dataset1)": formulation,
            "method": method,
            "variant": variant,
            "rows x columns": "{} x {}".format(*r["shape"]),
        }
        for what in ("length", "corrections"):
            got = r.get(what)
            row[f"{what} s"] = got["s"] if got else float("nan")
            row[what] = f"{got['value']:.6g} ({got['status']})" if got else ""
            row[f"{what} iterations"] = got["iterations"] if got else ""
        rows.append(row)
        print(rows[-1], flush=True)
    return rows


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--instances", nargs="+", default=["dataset1", "gen:200:7"])
    parser.add_argument("--time-limit", type=float, default=300.0, help="per MILP front (s)")
    parser.add_argument("--lp-time-limit", type=float, default=60.0, help="per LP solve (s)")
    parser.add_argument(
        "--configs", nargs="+", help="only these rows (default: all), e.g. arc-pair"
    )
    parser.add_argument("--no-lp", action="store_true", help="skip the LP-relaxation rows")
    parser.add_argument("--no-milp", action="store_true", help="the LP-relaxation rows only")
    parser.add_argument("--csv", help="also write the MILP table to this CSV file")
    args = parser.parse_args()
    if not args.no_milp:
        table = pd.DataFrame(milp_rows(args.instances, args.time_limit, args.configs))
        report(table, args.csv, floats="{:.2f}")
        print()
    if not args.no_lp:
        lp = pd.DataFrame(lp_rows(args.lp_time_limit))
        print(lp.to_string(index=False, float_format=lambda x: f"{x:.2f}"))


if __name__ == "__main__":
    main()
