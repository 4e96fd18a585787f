"""What every benchmark shares: a fresh process per measurement, the machine, the table.

Each measurement runs in a new interpreter (``multiprocessing`` "spawn"), so its peak resident
memory (``ru_maxrss``) is its own and every run starts cold alike. The child reports its
runtime for the work only (imports excluded) and its peak; ``baseline_mib`` is the peak of a
child that only imports the package, so the difference is what the work itself needs.
"""

from __future__ import annotations

import multiprocessing as mp
import os
import platform
import resource
import shutil
import subprocess
import sys
import time
from collections.abc import Callable
from importlib.metadata import PackageNotFoundError, version
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from uavplan.model.files import atomic_path

PACKAGES = ("uavplan", "highspy", "ortools", "cvxpy", "numpy", "scipy", "pandas")


def _peak_mib() -> float:
    kib = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    return kib / 1024 if sys.platform != "darwin" else kib / 2**20


def _child(job: Callable[..., dict[str, Any]], args: tuple, queue: Any) -> None:
    try:
        began = time.perf_counter()
        out = job(*args)
        out.setdefault("runtime_s", time.perf_counter() - began)
        out["peak_mib"] = _peak_mib()
        queue.put(out)
    except BaseException as exc:  # reported to the parent, which raises
        queue.put({"error": f"{type(exc).__name__}: {exc}"})


def _nothing() -> dict[str, Any]:
    import uavplan  # noqa: F401  (the imports are the measurement)

    return {}


def in_fresh_process(job: Callable[..., dict[str, Any]], *args: Any) -> dict[str, Any]:
    """Run ``job(*args)`` in a new interpreter; return its dict plus runtime and peak memory."""
    ctx = mp.get_context("spawn")
    queue = ctx.Queue()
    proc = ctx.Process(target=_child, args=(job, args, queue))
    proc.start()
    out = queue.get()
    proc.join()
    if "error" in out:
        raise RuntimeError(f"benchmark job failed: {out['error']}")
    return out


def baseline_mib() -> float:
    """Peak memory (MiB) of a fresh interpreter that only imports uavplan."""
    return float(in_fresh_process(_nothing)["peak_mib"])


def growth_exponent(sizes: list[float], runtimes: list[float]) -> float:
    """Least-squares slope of log(runtime) against log(size): runtime ~ size ** slope."""
    if len(sizes) < 2:
        return float("nan")
    slope, _ = np.polyfit(np.log(sizes), np.log(runtimes), 1)
    return float(slope)


def header() -> str:
    """The machine and the library versions, as printed above every table."""
    cores = os.cpu_count()
    machine = (
        f"machine: {platform.machine()}, {cores} cores, {platform.platform()}, "
        f"Python {platform.python_version()}"
    )
    versions = "versions: " + ", ".join(f"{p} {_version(p)}" for p in PACKAGES)
    return machine + "\n" + versions


def _version(package: str) -> str:
    """A distribution's version, or "not installed" (an extra a user install lacks)."""
    try:
        return version(package)
    except PackageNotFoundError:
        return "not installed"


def report(table: pd.DataFrame, csv: str | None, floats: str = "{:.3f}") -> None:
    """Print the header and the table; also write it to ``csv`` if given.

    The CSV holds the table as printed (floats in the same format), so that the documentation
    site shows it as is (``docs/data/``); the header, machine and versions, goes beside it in
    ``FILE.machine.txt``.
    """
    print(header())
    print(table.to_string(index=False, float_format=lambda x: floats.format(x)))
    if csv:
        with atomic_path(csv) as tmp:
            table.to_csv(tmp, index=False, float_format=lambda x: floats.format(x))
        with atomic_path(str(Path(csv).with_suffix(".machine.txt"))) as tmp:
            Path(tmp).write_text(header() + "\n", encoding="utf-8")


def package_at(rev: str, into: Path) -> Path:
    """The package at git revision ``rev`` laid out as it installs (``src/uavplan`` with
    ``model/``, ``solvers/``, ``heuristics/`` and ``data/`` as its subpackages), unpacked with
    ``git archive`` under ``into``: put the returned folder first on ``PYTHONPATH`` to import
    the old code beside the new."""
    root = Path(__file__).resolve().parents[1]
    tree = into / "tree"
    tree.mkdir()
    archive = subprocess.run(
        ["git", "-C", str(root), "archive", rev], check=True, capture_output=True
    ).stdout
    subprocess.run(["tar", "-x", "-C", str(tree)], input=archive, check=True)
    pkg = into / "pkg"
    shutil.copytree(tree / "src" / "uavplan", pkg / "uavplan")
    for sub in ("model", "solvers", "heuristics", "data"):
        (pkg / "uavplan" / sub).symlink_to(tree / sub)
    return pkg
