"""What no-fly zones cost: the candidate arcs and label-setting on one generated instance with
0, 10, 100, 1 000 and 10 000 zones, measured in one run, with ratios to 0 zones.

The instance is ``uavplan generate --area-km 200 --seed 1`` (2 446 points); its zones are the
generator's (``--zones N --zone-radius LOW HIGH``, default radii 100 to 500 m, so that 10 000
zones block much of the area and still leave a path), drawn after the points, so every row has
the same points. Per row:

* ``arcs_s``: :meth:`CandidateArcs.build <uavplan.model.arcs.CandidateArcs.build>` on a fresh
  copy of the instance, the zones' k-d tree included, and ``arcs_ratio`` its ratio to the
  row without zones;
* ``label_s``: label-setting's whole Pareto front on those arcs (the search alone), and
  ``label_ratio``;
* ``tested``: the (leg, zone) pairs the prefilter passes to the exact tests; ``arcs``: the
  candidate arcs left; ``front``: its corrections and shortest length (the zones bite);
* with ``--baseline REV``: ``base_arcs_s``, the same build by the package at git revision
  ``REV`` (unpacked with ``git archive`` and imported from there in a child process, in the
  same run), and ``speedup``, its ratio to ``arcs_s``.

Each time is the least of ``--repeat`` runs, after one warm-up build and search.

Measured in one run (``--repeat 5 --baseline 1e64533``, the zones before their prefilter
tested the segment itself) on the shared 2-core machine under a load of about 2.5 from
other work:

| zones | arcs | tested | arcs_s | ratio | label_s | ratio | front | base_arcs_s | speedup |
| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |
| 0 | 129 309 | 0 | 0.024 | 1.0 | 0.039 | 1.00 | 17-19 corr., 206 693 m | 0.021 | 0.9 |
| 10 | 129 245 | 88 | 0.091 | 3.8 | 0.040 | 1.03 | 17-19 corr., 206 693 m | 0.113 | 1.2 |
| 100 | 128 321 | 1 486 | 0.111 | 4.5 | 0.049 | 1.26 | 17-19 corr., 206 693 m | 0.153 | 1.4 |
| 1 000 | 117 734 | 16 817 | 0.261 | 10.7 | 0.036 | 0.91 | 17-19 corr., 207 744 m | 0.559 | 2.1 |
| 10 000 | 52 759 | 169 204 | 0.762 | 31.3 | 0.038 | 0.98 | 19-21 corr., 214 291 m | 6.906 | 9.1 |

Label-setting does not slow down: it reads the arcs, and the zones only remove some.

Measured again in one run (``--repeat 5 --baseline fd18d10``, the floating-point zone tests
before they were exact, :mod:`uavplan.model.zones.predicates`), load about 4: the exact tests
keep the build's speed, with the same arcs and fronts (no pair of the 169 204 falls in the
filter's band):

| zones | arcs | tested | arcs_s | base_arcs_s | speedup |
| --- | --- | --- | --- | --- | --- |
| 0 | 129 309 | 0 | 0.018 | 0.019 | 1.04 |
| 10 | 129 245 | 88 | 0.077 | 0.079 | 1.03 |
| 100 | 128 321 | 1 486 | 0.094 | 0.089 | 0.95 |
| 1 000 | 117 734 | 16 817 | 0.161 | 0.182 | 1.13 |
| 10 000 | 52 759 | 169 204 | 0.512 | 0.526 | 1.03 |

    .venv/bin/python benchmarks/zones_speed.py [--zones 0 10 100 1000 10000] [--repeat 3]
        [--area-km 200] [--zone-radius 100 500] [--baseline REV] [--csv FILE]
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

import pandas as pd
from common import package_at, report


def _best(repeat: int, work) -> float:
    best = float("inf")
    for _ in range(repeat):
        began = time.perf_counter()
        work()
        best = min(best, time.perf_counter() - began)
    return best


def _instance(area_km: float, count: int, radius: tuple[float, float]):
    from uavplan.model import generate

    if not count:  # a radius range without zones is refused
        return generate(area_km, seed=1)
    return generate(area_km, seed=1, zones=count, zone_radius=radius)


def arcs_seconds(
    area_km: float, counts: list[int], radius: tuple[float, float], repeat: int
) -> dict[int, float]:
    """The least build time of the candidate arcs per zone count (the package imported)."""
    from uavplan.model import CandidateArcs

    out = {}
    for count in counts:
        inst = _instance(area_km, count, radius)
        plain = inst.with_zones(())
        CandidateArcs.build(plain)  # warm-up

        def build(plain=plain, zones=inst.zones) -> None:
            CandidateArcs.build(plain.with_zones(zones))  # a new instance: a new zone index

        out[count] = _best(repeat, build)
    return out


def measure(
    area_km: float, count: int, radius: tuple[float, float], repeat: int, arcs_s: float
) -> dict[str, Any]:
    """One row: the instance with ``count`` zones."""
    import numpy as np

    from uavplan.solvers import label_front

    inst = _instance(area_km, count, radius)
    arcs = inst.arcs
    tested = 0
    if count:
        p, q = inst.coords[inst.open_arcs.tails], inst.coords[inst.open_arcs.heads]
        legs, _ = inst.zone_set.candidates(p, q, np.sqrt(((q - p) ** 2).sum(axis=1)))
        tested = int(legs.size)
    label_front(inst)  # warm-up
    label_s = _best(repeat, lambda: label_front(inst))
    front = label_front(inst).points
    return {
        "zones": count,
        "points": inst.n,
        "arcs": arcs.count,
        "tested": tested,
        "arcs_s": arcs_s,
        "label_s": label_s,
        "front": f"{front[0][0]}-{front[-1][0]} corr., {front[-1][1]:.0f} m" if front else "none",
    }


def baseline(rev: str, args: argparse.Namespace, counts: list[int]) -> dict[int, float]:
    """``arcs_seconds`` by the package at ``rev``, in a child process."""
    with tempfile.TemporaryDirectory() as tmp:
        env = dict(os.environ, PYTHONPATH=str(package_at(rev, Path(tmp))))
        child = [
            sys.executable, __file__, "--child", "--repeat", str(args.repeat),
            "--area-km", str(args.area_km), "--zone-radius", *map(str, args.zone_radius),
            "--zones", *map(str, counts),
        ]  # fmt: skip
        ran = subprocess.run(child, env=env, capture_output=True, text=True, check=True)
    return {int(k): v for k, v in json.loads(ran.stdout).items()}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--zones", type=int, nargs="+", default=[0, 10, 100, 1000, 10000])
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--area-km", type=float, default=200.0)
    parser.add_argument("--zone-radius", type=float, nargs=2, default=[100.0, 500.0])
    parser.add_argument("--baseline", metavar="REV")
    parser.add_argument("--csv")
    parser.add_argument("--child", action="store_true", help=argparse.SUPPRESS)
    args = parser.parse_args()
    radius = (args.zone_radius[0], args.zone_radius[1])
    counts = sorted(set(args.zones) | {0})
    if args.child:
        print(json.dumps(arcs_seconds(args.area_km, counts, radius, args.repeat)))
        return
    arcs = arcs_seconds(args.area_km, counts, radius, args.repeat)
    rows = [measure(args.area_km, n, radius, args.repeat, arcs[n]) for n in counts]
    table = pd.DataFrame(rows)
    base = table.iloc[0]
    table.insert(
        table.columns.get_loc("arcs_s") + 1, "arcs_ratio", table["arcs_s"] / base["arcs_s"]
    )
    table.insert(
        table.columns.get_loc("label_s") + 1, "label_ratio", table["label_s"] / base["label_s"]
    )
    if args.baseline:
        old = baseline(args.baseline, args, counts)
        table["base_arcs_s"] = [old[n] for n in counts]
        table["speedup"] = table["base_arcs_s"] / table["arcs_s"]
    report(table, args.csv, floats="{:.3f}")


if __name__ == "__main__":
    main()
