"""Problem 2 ``certify`` with no-fly zones: the package now against the package at a git
revision, one process each, in one run.

Each row runs ``python -m uavplan solve FILE --problem 2 --method certify --json`` in a fresh
process: once with this tree, once with the package at ``--baseline REV`` (unpacked with
``git archive``, :func:`common.package_at`). A run still going after ``--cap`` seconds is
ended and shown as ``> cap``; a ratio is given only where both finished. The rows are the
instance of ``uavplan generate --area-km 35 --zones 200 --zone-radius 100 400 --seed 839``
(zones smaller than 2R) and every library instance with zones, or those named. ``agree``
says whether the new run certified (both routes finished with one front); ``load`` is the
one-minute load average before each run, as the machine (2 cores) is shared.

    .venv/bin/python benchmarks/turning_zones.py [--baseline REV] [--cap 300]
        [--library-cap 60] [--names NAME ...] [--csv FILE]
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

GENERATED = ("gen-35km-z200", ["--area-km", "35", "--zones", "200", "--zone-radius", "100",
             "400", "--seed", "839"])  # fmt: skip


def _library_with_zones() -> list[str]:
    from uavplan.library.catalogue import definitions

    return [name for name, d in definitions().items() if d.zones]


def _run(path: Path, env: dict[str, str], cap: float) -> dict[str, Any]:
    """One certify in a fresh process: wall seconds, status, front (``None`` past the cap)."""
    load = os.getloadavg()[0]
    command = [sys.executable, "-m", "uavplan", "solve", str(path), "--problem", "2",
               "--method", "certify", "--json", "--quiet"]  # fmt: skip
    began = time.perf_counter()
    proc = subprocess.Popen(command, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    try:
        out, _ = proc.communicate(timeout=cap)
    except subprocess.TimeoutExpired:
        proc.kill()
        proc.communicate()
        return {"seconds": None, "status": f"> {cap:g} s", "front": None, "load": load}
    seconds = time.perf_counter() - began
    try:
        result = json.loads(out)
    except json.JSONDecodeError:
        return {"seconds": seconds, "status": f"exit {proc.returncode}", "front": None,
                "load": load}  # fmt: skip
    front = [(p["corrections"], round(p["length"], 4)) for p in result["front"]]
    return {"seconds": seconds, "status": result["status"], "method": result["method"],
            "front": front, "load": load}  # fmt: skip


def _shown(seconds: float | None, cap: float) -> str:
    return f"> {cap:g}" if seconds is None else f"{seconds:.2f}"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--baseline", metavar="REV", default="main")
    parser.add_argument("--cap", type=float, default=300.0, help="seconds, generated row")
    parser.add_argument("--library-cap", type=float, default=60.0, help="seconds, library rows")
    parser.add_argument("--names", nargs="+", help="library instances (default: with zones)")
    parser.add_argument("--skip-generated", action="store_true")
    parser.add_argument("--csv")
    args = parser.parse_args()
    names = args.names or _library_with_zones()
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        here = Path(tmp)
        (here / "old").mkdir()
        old_env = dict(os.environ, PYTHONPATH=str(package_at(args.baseline, here / "old")))
        new_env = dict(os.environ)
        jobs = []
        if not args.skip_generated:
            path = here / "gen.csv"
            subprocess.run([sys.executable, "-m", "uavplan", "generate", *GENERATED[1],
                            "-o", str(path), "--quiet"], check=True)  # fmt: skip
            jobs.append((GENERATED[0], path, args.cap))
        for name in names:
            path = here / f"{name}.csv"
            subprocess.run([sys.executable, "-m", "uavplan", "library", "get", name,
                            "-o", str(path), "--quiet"], check=True)  # fmt: skip
            jobs.append((name, path, args.library_cap))
        for name, path, cap in jobs:
            new = _run(path, new_env, cap)
            old = _run(path, old_env, cap)
            ratio = old["seconds"] / new["seconds"] if old["seconds"] and new["seconds"] else None
            rows.append({
                "instance": name,
                "old_s": _shown(old["seconds"], cap),
                "new_s": _shown(new["seconds"], cap),
                "speedup": "" if ratio is None else f"{ratio:.1f}",
                "new_status": new["status"],
                "proved_by": new.get("method", ""),
                "same_front": "" if old["front"] is None else str(old["front"] == new["front"]),
                "front": "" if new["front"] is None else str(new["front"]),
                "load_new": f"{new['load']:.1f}",
                "load_old": f"{old['load']:.1f}",
            })  # fmt: skip
            print(rows[-1], flush=True)
    report(pd.DataFrame(rows), args.csv)


if __name__ == "__main__":
    main()
