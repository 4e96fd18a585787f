"""Sweep ``uavplan solve --method certify`` over near-collinear instances: no exit 3.

    .venv/bin/python scripts/collinear_sweep.py                   # 1000, 500, 500 instances
    .venv/bin/python scripts/collinear_sweep.py --p1 20 --p2 10 --p3 10

Each instance of ``tests/support/collinear.py`` has correction points on the legs of a chain
from A to B, placed so that the route through them is, in floating point, a few ulps shorter
than the leg; every other instance has a no-fly zone (across the line AB, or beside a single
leg). Each is written to a file and solved through the command line (in-process, by
:func:`uavplan.cli.main`): Problem 1's ``pareto``, Problem 2's ``pareto`` under the default
turning, and Problem 3's ``prob1``, ``tradeoff`` and ``max-probability`` with half the points
unreliable, each by ``certify``. The table counts, per problem and objective, the instances,
the exits by code, the front sizes of the solved ones and the time. Exit 3 is a bug: two exact
methods that disagree, or a crash; a disagreement by rounding alone must not occur.

Exit code 0 when no run ends in exit 3, 3 otherwise.
"""

from __future__ import annotations

import argparse
import contextlib
import io
import json
import os
import platform
import sys
import tempfile
import time
from collections import Counter
from pathlib import Path

import pandas as pd
from tqdm import tqdm

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests" / "support"))

from uavplan import __version__  # noqa: E402
from uavplan.cli import main as cli  # noqa: E402
from uavplan.model import write_instance  # noqa: E402

from collinear import collinear_instance  # noqa: E402

RUNS = {
    "1": [("pareto", [])],
    "2": [("pareto", [])],
    "3": [
        ("prob1", ["--objective", "prob1"]),
        ("tradeoff", ["--objective", "tradeoff"]),
        ("max-probability", ["--objective", "max-probability"]),
    ],
}
"""The certify runs of each problem: objective and its options."""


def run_cli(args: list[str]) -> tuple[int, str, str]:
    """``uavplan ARGS`` in-process: exit code, stdout and stderr."""
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        code = cli(args)
    return code, out.getvalue(), err.getvalue()


def sweep(problem: str, count: int, first: int, folder: str) -> tuple[list[dict], list[str]]:
    """Certify ``count`` instances (seeds from ``first``) of ``problem``; one row per
    objective, and a line per exit 3."""
    codes: dict[str, Counter] = {objective: Counter() for objective, _ in RUNS[problem]}
    sizes: dict[str, Counter] = {objective: Counter() for objective, _ in RUNS[problem]}
    seconds: Counter = Counter()
    bugs: list[str] = []
    for seed in tqdm(range(first, first + count), desc=f"problem {problem}", unit="instance"):
        instance = collinear_instance(
            seed, zones=seed % 2 == 1, unreliable=0.5 if problem == "3" else 0.0
        )
        path = os.path.join(folder, f"{instance.name}.csv")
        write_instance(instance, path)
        for objective, extra in RUNS[problem]:
            args = ["solve", path, "--problem", problem, "--method", "certify", *extra]
            began = time.perf_counter()
            code, out, err = run_cli([*args, "--json", "--quiet"])
            seconds[objective] += time.perf_counter() - began
            codes[objective][code] += 1
            if code == 0:
                sizes[objective][len(json.loads(out)["front"])] += 1
            if code == 3:
                bugs.append(f"problem {problem} {objective} seed {seed}: {err.strip()[-300:]}")
                tqdm.write(bugs[-1])
    rows = [
        {
            "problem": problem,
            "objective": objective,
            "instances": count,
            "exit 0": codes[objective][0],
            "exit 1": codes[objective][1],
            "exit 2": codes[objective][2],
            "exit 3": codes[objective][3],
            "front sizes": " ".join(f"{k}:{n}" for k, n in sorted(sizes[objective].items())),
            "seconds": round(seconds[objective], 1),
        }
        for objective, _ in RUNS[problem]
    ]
    return rows, bugs


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--p1", type=int, default=1000, help="Problem 1 instances")
    parser.add_argument("--p2", type=int, default=500, help="Problem 2 instances")
    parser.add_argument("--p3", type=int, default=500, help="Problem 3 instances")
    args = parser.parse_args(argv)
    began = time.perf_counter()
    rows: list[dict] = []
    bugs: list[str] = []
    with tempfile.TemporaryDirectory() as folder:
        first = 0
        for problem, count in (("1", args.p1), ("2", args.p2), ("3", args.p3)):
            got, found = sweep(problem, count, first, folder)
            rows += got
            bugs += found
            first += count
    print(f"uavplan {__version__}, Python {platform.python_version()}, {platform.machine()}")
    print(pd.DataFrame(rows).to_string(index=False))
    total = args.p1 + args.p2 + args.p3
    print(f"{total} instances, {time.perf_counter() - began:.0f} s; exit 3: {len(bugs)}")
    for line in bugs:
        print(line)
    return 3 if bugs else 0


if __name__ == "__main__":
    sys.exit(main())
