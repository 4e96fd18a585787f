"""How long the command line takes as a whole process, and what its imports cost.

Each command runs ``--repeat`` times as a new process (the ``uavplan`` console script beside
this interpreter, or ``python -m uavplan`` without one); the table gives the best and the median
wall time. The baseline is the same command with the libraries the command line once imported
at start-up imported first (:data:`EAGER`: pandas, highspy, scipy's k-d tree and shortest
paths), measured in the same run, and ``eager / lazy`` is the ratio of the best times. Then
``python -X importtime -c "import uavplan.cli"`` runs as many times, and the table gives the
best cumulative import time of the heaviest modules, or "not imported" for those the command
line leaves to first use:

    .venv/bin/python benchmarks/startup.py [--repeat 5] [--csv FILE]
"""

from __future__ import annotations

import argparse
import statistics
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd
from common import report

PATH = "0,503,294,91,607,540,250,340,277,612"
"""Data set 1's fewest-corrections path, for ``check``."""

COMMANDS = {
    "uavplan --version": ["--version"],
    "uavplan solve dataset1 --quiet": ["solve", "dataset1", "--quiet"],
    f"uavplan check dataset1 --path {PATH}": ["check", "dataset1", "--path", PATH],
}
"""What the table calls each command -> its arguments."""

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
    "uavplan",
    "uavplan.cli",
)
"""The modules whose import the table shows (cumulative: with everything they import)."""


EAGER = ("pandas", "highspy", "scipy.spatial", "scipy.sparse.csgraph")
"""What ``import uavplan`` loaded before each waited for first use: the baseline's imports."""


def _eager(argv: list[str]) -> list[str]:
    """The command ``argv`` with :data:`EAGER` imported first."""
    code = f"import sys, {', '.join(EAGER)}\nfrom uavplan.cli import main\nsys.exit(main({argv!r}))"
    return [sys.executable, "-c", code]


def _uavplan() -> list[str]:
    script = Path(sys.executable).with_name("uavplan")
    return [str(script)] if script.exists() else [sys.executable, "-m", "uavplan"]


def _wall(argv: list[str], repeat: int) -> list[float]:
    times = []
    for _ in range(repeat):
        began = time.perf_counter()
        subprocess.run(argv, check=True, stdout=subprocess.DEVNULL)
        times.append(time.perf_counter() - began)
    return times


def _import_times(repeat: int) -> dict[str, float]:
    """Each module's best cumulative import time (s) over ``repeat`` fresh interpreters."""
    best: dict[str, float] = {}
    for _ in range(repeat):
        err = subprocess.run(
            [sys.executable, "-X", "importtime", "-c", "import uavplan.cli"],
            check=True,
            capture_output=True,
            text=True,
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
    parser.add_argument("--csv", help="also write the table to this CSV file")
    args = parser.parse_args()
    uavplan = _uavplan()
    runs = {label: (uavplan + argv, _eager(argv)) for label, argv in COMMANDS.items()}
    runs['python -c "import uavplan"'] = (
        [sys.executable, "-c", "import uavplan"],
        [sys.executable, "-c", f"import {', '.join(EAGER)}, uavplan"],
    )
    rows = []
    for label, (argv, eager) in runs.items():
        times, baseline = _wall(argv, args.repeat), _wall(eager, args.repeat)
        rows.append(
            {
                "measured": label,
                "what": "whole process",
                "best_s": min(times),
                "median_s": statistics.median(times),
                "eager_best_s": min(baseline),
                "eager / lazy": min(baseline) / min(times),
            }
        )
    imported = _import_times(args.repeat)
    for name in MODULES:
        rows.append(
            {
                "measured": f"import {name}",
                "what": "in import uavplan.cli" if name in imported else "not imported",
                "best_s": imported.get(name, float("nan")),
                "median_s": float("nan"),
            }
        )
    print(f"best and median of {args.repeat} runs each; imports: cumulative, best of {args.repeat}")
    report(pd.DataFrame(rows), args.csv)


if __name__ == "__main__":
    main()
