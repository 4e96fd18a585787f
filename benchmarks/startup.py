"""How long the command line takes as a whole process, old and new in one run, and what its
imports cost.

Each command runs ``--repeat`` times as a new process, ``python -m uavplan ...``, with the
package of the working tree (new) and with the package at ``--baseline`` (old, a git revision
unpacked with ``git archive`` and put first on ``PYTHONPATH``), one after the other, after one
discarded run of each (which also writes the old tree's bytecode); the table gives the best
and the median wall time and the best CPU time (user + system) of each, and ``old / new``, the
ratio of the best wall times. ``uavplan report`` writes its page, and ``verify`` reads a
certificate that ``solve --certificate`` wrote, into a temporary folder. Then ``python -X
importtime -m uavplan solve dataset1 --quiet`` runs as many times, and the table gives the
best cumulative import time of the heaviest modules in that solve (new code), or "not
imported" for those it leaves alone:

    .venv/bin/python benchmarks/startup.py [--repeat 5] [--baseline REV] [--csv FILE]

The machine is shared: the load average is printed with the table, and only the ratios of one
run carry over.
"""

from __future__ import annotations

import argparse
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import pandas as pd
from common import package_at, report

BASELINE = "8bea2b1"
"""The last revision before the start-up, report and certificate work measured here."""

PATH = "0,503,294,91,607,540,250,340,277,612"
"""Data set 1's fewest-corrections path, for ``check``."""

COMMANDS = {
    "uavplan --version": ["--version"],
    "uavplan solve dataset1 --quiet": ["solve", "dataset1", "--quiet"],
    f"uavplan check dataset1 --path {PATH}": ["check", "dataset1", "--path", PATH],
    "uavplan solve dataset1 --certificate C --quiet": [
        "solve", "dataset1", "--certificate", "{tmp}/c.json", "--quiet",
    ],
    "uavplan verify C": ["verify", "{tmp}/c.json"],
    "uavplan report dataset1 -o R --quiet": [
        "report", "dataset1", "-o", "{tmp}/r.html", "--quiet",
    ],
}  # fmt: skip
"""What the table calls each command -> its arguments (``{tmp}``: the temporary folder)."""

MODULES = (
    "numpy",
    "scipy.sparse",
    "scipy.spatial",
    "tqdm",
    "pandas",
    "highspy",
    "matplotlib",
    "plotly",
    "ortools",
    "cvxpy",
    "jsonschema",
    "uavplan.cli.program",
    "uavplan.model",
    "uavplan.solvers",
)
"""The modules whose import the table shows (cumulative: with everything they import)."""


def _env(pythonpath: Path | None) -> dict[str, str]:
    env = {k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"}
    if pythonpath is not None:
        env["PYTHONPATH"] = str(pythonpath)
    return env


def _cpu() -> float:
    used = resource.getrusage(resource.RUSAGE_CHILDREN)
    return used.ru_utime + used.ru_stime


def _runs(argv: list[str], env: dict[str, str], repeat: int) -> tuple[list[float], list[float]]:
    """Wall and CPU times (s) of ``repeat`` runs, after one discarded run."""
    walls, cpus = [], []
    for i in range(repeat + 1):
        cpu, began = _cpu(), time.perf_counter()
        subprocess.run(argv, check=True, stdout=subprocess.DEVNULL, env=env)
        if i:
            walls.append(time.perf_counter() - began)
            cpus.append(_cpu() - cpu)
    return walls, cpus


def _import_times(repeat: int) -> dict[str, float]:
    """Each module's best cumulative import time (s) in ``repeat`` solves of data set 1."""
    best: dict[str, float] = {}
    argv = [sys.executable, "-X", "importtime", "-m", "uavplan", "solve", "dataset1", "--quiet"]
    for _ in range(repeat):
        err = subprocess.run(
            argv,
            check=True,
            capture_output=True,
            text=True,
            env=_env(None),
        ).stderr
        for line in err.splitlines():
            if not line.startswith("import time:") or "cumulative" in line:
                continue
            _, cumulative, name = line.split("|")
            name = name.strip()
            if name in MODULES:
                best[name] = min(best.get(name, float("inf")), int(cumulative) / 1e6)
    return best


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=5, help="runs of each (default 5)")
    parser.add_argument("--baseline", default=BASELINE, help="git revision of the old code")
    parser.add_argument("--csv", help="also write the table to this CSV file")
    args = parser.parse_args()
    rows = []
    load = os.getloadavg()[0]
    with tempfile.TemporaryDirectory() as tmp:
        (Path(tmp) / "old").mkdir()
        old_pkg = package_at(args.baseline, Path(tmp) / "old")
        for label, argv in COMMANDS.items():
            argv = [a.format(tmp=tmp) for a in argv]
            command = [sys.executable, "-m", "uavplan", *argv]
            old_wall, old_cpu = _runs(command, _env(old_pkg), args.repeat)
            new_wall, new_cpu = _runs(command, _env(None), args.repeat)
            rows.append(
                {
                    "measured": label,
                    "old_best_s": min(old_wall),
                    "old_median_s": statistics.median(old_wall),
                    "old_cpu_s": min(old_cpu),
                    "new_best_s": min(new_wall),
                    "new_median_s": statistics.median(new_wall),
                    "new_cpu_s": min(new_cpu),
                    "old / new": min(old_wall) / min(new_wall),
                }
            )
            print(rows[-1], flush=True)
    imported = _import_times(args.repeat)
    for name in MODULES:
        rows.append(
            {
                "measured": f"import {name}"
                + ("" if name in imported else " (not imported by solve dataset1)"),
                "new_best_s": imported.get(name, float("nan")),
            }
        )
    print(
        f"old: {args.baseline}; best and median of {args.repeat} runs each; imports: "
        f"cumulative, best of {args.repeat}; load average {load:.2f} at the start, "
        f"{os.getloadavg()[0]:.2f} at the end"
    )
    report(pd.DataFrame(rows), args.csv)


if __name__ == "__main__":
    main()
