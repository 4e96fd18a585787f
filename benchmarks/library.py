"""Prove the benchmark library's fronts again and compare them with the stored table.

Every instance of ``src/uavplan/library/instances.toml`` is drawn by the generator and its
fronts of Problems 1, 2 and 3 (probability 1) are proved by the methods the library names
(:func:`uavplan.library.provers`: two exact methods that must agree, or label-setting alone
where the other cannot finish). The fronts are compared with
``src/uavplan/library/fronts.csv``: the instance's digest, the methods, every point's
corrections and, to the package's tolerance, its length. Prints one line per instance and
problem with its runtime, then the differences; a front that could not be proved is a line
``failed: ...`` and exit 1 (with ``--write``, its stored rows are kept).

    .venv/bin/python benchmarks/library.py                 # compare; exit 1 on any difference
    .venv/bin/python benchmarks/library.py --write         # write the table anew
    .venv/bin/python benchmarks/library.py --only p1-0100km-d061-v50-u25-z000-s1 --problems 2
    .venv/bin/python benchmarks/library.py --timings FILE.csv   # also the runtimes per front

``--only``, ``--zones with|without`` and ``--problems`` prove a part; with ``--write`` that
part replaces its rows and every other row is kept. ``--time-limit S`` stops a front that
takes more than S seconds (an error: the library's fronts must all be proved).
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import pandas as pd
from common import header, report

from uavplan.library import definition, names
from uavplan.library.fronts import PROBLEMS, differences, parse_table, prove, table_text
from uavplan.model.files import atomic_path
from uavplan.solvers import CertificationError

TABLE = Path(__file__).resolve().parents[1] / "src" / "uavplan" / "library" / "fronts.csv"


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--write", action="store_true", help="write fronts.csv from this run")
    ap.add_argument("--only", nargs="+", metavar="NAME", help="these instances only")
    ap.add_argument("--problems", nargs="+", type=int, choices=PROBLEMS, default=list(PROBLEMS))
    ap.add_argument(
        "--time-limit", type=float, metavar="S", help="seconds per front (default: none)"
    )
    ap.add_argument(
        "--zones", choices=("all", "with", "without"), default="all", help="instances by zones"
    )
    ap.add_argument("--timings", metavar="FILE.csv", help="also write the runtimes table")
    args = ap.parse_args(argv)
    chosen = [
        n
        for n in args.only or names()
        if args.zones == "all" or (definition(n).zones > 0) == (args.zones == "with")
    ]
    stored = parse_table(TABLE.read_text(encoding="utf-8")) if TABLE.exists() else []
    print(header(), flush=True)
    fresh, timings, failed = [], [], []
    began = time.perf_counter()
    for name in chosen:
        d = definition(name)
        inst = d.generate()
        for problem in args.problems:
            t = time.perf_counter()
            try:
                f = prove(d, problem, inst, args.time_limit)
            except CertificationError as exc:
                failed.append(str(exc))
                print(f"failed: {exc}", flush=True)
                continue
            took = time.perf_counter() - t
            fresh.append(f)
            timings.append(
                {"instance": name, "points": inst.n, "problem": problem,
                 "proved_by": "+".join(f.proved_by), "front": len(f.points), "runtime_s": took}
            )  # fmt: skip
            by = "+".join(f.proved_by)
            print(f"{name}  P{problem}  {len(f.points)} points  {by}  {took:.2f} s", flush=True)
    total = time.perf_counter() - began
    print(f"proved {len(fresh)} fronts in {total:.1f} s")
    if args.timings:
        report(pd.DataFrame(timings), args.timings, "{:.2f}")
    done = {(f.instance, f.problem) for f in fresh}
    if args.write:
        kept = {(f.instance, f.problem): f for f in stored if (f.instance, f.problem) not in done}
        new = {(f.instance, f.problem): f for f in fresh}
        order = [(n, p) for n in names() for p in PROBLEMS]
        rows = [kept.get(k) or new.get(k) for k in order]
        with atomic_path(TABLE) as tmp:
            Path(tmp).write_text(table_text(f for f in rows if f is not None), encoding="utf-8")
        print(f"wrote {TABLE}" + (f"; {len(failed)} fronts not proved" if failed else ""))
        return 1 if failed else 0
    part = [f for f in stored if (f.instance, f.problem) in done]
    lines = differences(part, fresh)
    for line in lines:
        print(f"difference: {line}")
    print("the stored table holds" if not lines else f"{len(lines)} differences")
    return 1 if lines or failed else 0


if __name__ == "__main__":
    sys.exit(main())
