"""The figures the pages quote, measured in one run and written to their one source.

README.md and the site quote a few figures in their prose: how long ``make demo``'s command
takes, how long the exact methods take on data set 1, how many tests the suite holds and how
long it runs. None is typed by hand: this script measures them and writes
``docs/data/quoted.toml`` (read by ``docs/_ext/quoted_figures.py``, which the site's
substitutions and README's check use). Each figure is the median of ``--repeat`` runs after one
discarded run; the slow ones run only when asked:

    .venv/bin/python benchmarks/quoted.py                   # print the table, write nothing
    .venv/bin/python benchmarks/quoted.py --write           # and write docs/data/quoted.toml
    .venv/bin/python benchmarks/quoted.py --only demo_s --write
    .venv/bin/python benchmarks/quoted.py --slow --suite --write   # the big-M MILP, the suite
    .venv/bin/python benchmarks/quoted.py --only docs_fresh_s docs_again_s --write

A figure not measured in a run keeps its entry (its own command, date and machine). The
machine is shared: the load average is printed with the table.
"""

from __future__ import annotations

import argparse
import datetime as dt
import functools
import os
import platform
import re
import statistics
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable
from pathlib import Path

import pandas as pd

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "docs" / "_ext"))

import quoted_figures  # noqa: E402

DEMO = ["solve", "dataset1", "--method", "certify", "--plot"]
"""``make demo``'s command, without its figure's file name."""


def _wall(command: list[str], cwd: Path = ROOT, shown: bool = False) -> float:
    began = time.perf_counter()
    subprocess.run(command, cwd=cwd, check=True, capture_output=not shown)
    return time.perf_counter() - began


def demo_s() -> float:
    """``make demo``'s command as a whole process, installed (the set-up excluded)."""
    with tempfile.TemporaryDirectory() as folder:
        return _wall([sys.executable, "-m", "uavplan", *DEMO, str(Path(folder) / "front.png")])


def _solve(method: str, **options: object) -> Callable[[], float]:
    def run() -> float:
        import uavplan

        return uavplan.solve(uavplan.load("dataset1"), method=method, **options).runtime

    return run


def tests_collected() -> float:
    """The number of tests ``make test`` runs."""
    out = subprocess.run(
        [sys.executable, "-m", "pytest", "--collect-only", "-q", "-p", "no:cacheprovider"],
        cwd=ROOT, check=True, capture_output=True, text=True,
    ).stdout  # fmt: skip
    found = re.search(r"^(\d+) tests? collected", out, flags=re.M)
    if found is None:
        raise RuntimeError("pytest --collect-only printed no count")
    return float(found.group(1))


def suite_s() -> float:
    """``make test``'s suite on every core (the set-up excluded)."""
    return _wall(
        [sys.executable, "-m", "pytest", "-n", "auto", "-q", "-p", "no:cacheprovider"], shown=True
    )


NOTEBOOKS = sorted((ROOT / "notebooks").glob("*.ipynb"))
"""The teaching notebooks, whose run times docs/notebooks.md quotes."""


def _notebook(path: Path) -> Callable[[], float]:
    def run() -> float:
        """One run in a fresh kernel, from the notebooks folder, kernel start included, as the
        site's build runs it (``docs/_ext/notebook_cache.py``: nbclient, the kernel over IPC)."""
        import notebook_cache

        began = time.perf_counter()
        notebook_cache.executed(path, 900)
        return time.perf_counter() - began

    return run


@functools.cache
def _clone_docs() -> tuple[float, float]:
    """``make docs`` in a fresh clone of the committed tree: the first build (the set-up of
    ``.venv`` and the notebooks' execution included), then the next one (cached)."""
    with tempfile.TemporaryDirectory() as folder:
        clone = Path(folder) / "uavplan"
        subprocess.run(["git", "clone", "-q", str(ROOT), str(clone)], check=True)
        first = _wall(["make", "docs"], cwd=clone, shown=True)
        again = _wall(["make", "docs"], cwd=clone, shown=True)
    return first, again


def _docs(which: int) -> Callable[[], float]:
    return lambda: _clone_docs()[which]


FIGURES: dict[str, tuple[str, str, Callable[[], float], str]] = {
    "demo_s": ("s", "uavplan " + " ".join(DEMO) + " FILE.png", demo_s, "quick"),
    "dataset1_label_s": ("s", "uavplan.solve(dataset1, method='label').runtime",
                         _solve("label"), "quick"),
    "dataset1_milp_s": ("s", "uavplan.solve(dataset1, method='milp').runtime",
                        _solve("milp"), "quick"),
    "dataset1_bigm_s": ("s", "uavplan.solve(dataset1, method='milp', formulation='big-m')"
                        ".runtime", _solve("milp", formulation="big-m"), "slow"),
    "tests_collected": ("count", "pytest --collect-only -q", tests_collected, "once"),
    "suite_s": ("s", "python -m pytest -n auto", suite_s, "suite"),
    **{
        f"notebook_{nb.name.split('-')[0]}_s": (
            "s", f"nbclient: notebooks/{nb.name}", _notebook(nb), "once"
        )
        for nb in NOTEBOOKS
    },
    "docs_fresh_s": ("s", "git clone; make docs (the first build)", _docs(0), "docs"),
    "docs_again_s": ("s", "make docs again in that clone", _docs(1), "docs"),
}  # fmt: skip
"""Each figure: its unit, the command it times, how to measure it, and its kind (``quick``
figures run ``--repeat`` times; ``slow`` ones once and with ``--slow``; ``once`` ones once;
``suite`` only with ``--suite``, ``docs`` only with ``--docs``)."""


def _machine() -> str:
    return f"{platform.machine()}, {os.cpu_count()} cores, Python {platform.python_version()}"


def _toml(entries: dict[str, dict[str, object]]) -> str:
    lines = [
        "# The figures the pages quote: written by benchmarks/quoted.py, never by hand.",
        "# Read by docs/_ext/quoted_figures.py (the site's substitutions, README's check).",
    ]
    for name in sorted(entries):
        lines += ["", f"[{name}]"]
        for key in ("value", "unit", "command", "date", "machine", "load"):
            value = entries[name][key]
            shown = repr(float(value)) if isinstance(value, (int, float)) else _string(value)
            lines.append(f"{key} = {shown}")
    return "\n".join(lines) + "\n"


def _string(value: object) -> str:
    text = str(value).replace("\\", "\\\\").replace('"', '\\"')
    return f'"{text}"'


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=3, help="runs per quick figure")
    parser.add_argument("--only", nargs="+", choices=sorted(FIGURES), help="these figures")
    parser.add_argument("--slow", action="store_true", help="the big-M MILP too")
    parser.add_argument("--suite", action="store_true", help="the whole suite too")
    parser.add_argument("--docs", action="store_true", help="make docs in a fresh clone too")
    parser.add_argument("--write", action="store_true", help=f"write {quoted_figures.SOURCE}")
    args = parser.parse_args(argv)
    chosen = args.only or [
        n for n, (_u, _c, _f, kind) in FIGURES.items()
        if kind in ("quick", "once") or (kind == "slow" and args.slow)
        or (kind == "suite" and args.suite) or (kind == "docs" and args.docs)
    ]  # fmt: skip
    old = quoted_figures.entries() if quoted_figures.SOURCE.exists() else {}
    new = dict(old)
    rows = []
    for name in chosen:
        unit, command, measure, kind = FIGURES[name]
        load = os.getloadavg()[0]
        if kind == "quick":
            measure()  # discarded: caches and bytecode
            values = [measure() for _ in range(args.repeat)]
        else:
            values = [measure()]
        value = statistics.median(values)
        new[name] = {
            "value": round(value, 4), "unit": unit, "command": command,
            "date": dt.date.today().isoformat(), "machine": _machine(), "load": round(load, 2),
        }  # fmt: skip
        before = old.get(name, {}).get("value")
        rows.append({
            "figure": name, "value": value, "runs": len(values),
            "quoted": quoted_figures.text(new[name]),
            "before": before, "now / before": value / before if before else None,
        })  # fmt: skip
    print(f"machine: {_machine()}; load average at the start: {os.getloadavg()[0]:.2f}")
    print(pd.DataFrame(rows).to_string(index=False, float_format=lambda v: f"{v:.4g}"))
    if args.write:
        from uavplan.model.files import atomic_path

        with atomic_path(quoted_figures.SOURCE) as tmp:
            Path(tmp).write_text(_toml(new), encoding="utf-8")
        print(f"written to {quoted_figures.SOURCE.relative_to(ROOT)}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
