"""How soon each command ends after SIGINT or SIGTERM, in each phase: the interrupt latency.

Each case starts the command as a user would (the ``uavplan`` console script beside this
interpreter, or ``python -m uavplan``), in a session of its own, waits until it is in the phase
measured (a progress line on stderr, then a short pause; or a fixed delay after the start),
sends the signal and measures the wall time until the process has ended. Each case runs
``--repeat`` times; the table gives the median and the worst latency, and whether every run
ended as the contract says (exit 128 + the signal, one ``uavplan:`` line, no traceback, no
process of its group left):

    .venv/bin/python benchmarks/interrupt_latency.py [--repeat 5] [--csv FILE]

The goal is at most a second in every case. The load average of the machine is printed with
the table: the latency includes the time the command waits for a core.
"""

from __future__ import annotations

import argparse
import os
import signal
import statistics
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

import pandas as pd
from common import report

GRID = (
    'methods = ["label", "milp"]\n\n[[instances]]\nname = "dataset1"\n\n'
    '[[instances]]\nname = "dataset2"\n'
)
"""The campaign the bench cases run: four runs, two of them MILPs on data set 1."""

MILP = ["solve", "dataset1", "--method", "milp"]


@dataclass(frozen=True)
class Case:
    """One command, the phase it is interrupted in, and how to get there."""

    command: str
    phase: str
    args: list[str]
    marker: str | None  # stderr text that says the phase has begun (None: ``delay`` from start)
    delay: float  # seconds after the marker (or the start) before the signal
    signum: int = signal.SIGINT
    to_group: bool = False  # the signal goes to the process group (Ctrl-C at a terminal)


CASES = [
    Case("solve (any)", "start-up: importing", MILP, None, 0.15),
    Case("solve --method label", "label-setting", ["solve", "dataset1"], None, 0.7),
    Case("solve milp highs arc-flow", "MIP root LP (interior point)",
         [*MILP, "--formulation", "arc-flow"], "min corrections", 0.5),
    Case("solve milp highs big-m", "MIP search", [*MILP, "--formulation", "big-m"],
         "HiGHS ", 0.2),
    Case("solve milp highs big-m", "MIP search, SIGTERM", [*MILP, "--formulation", "big-m"],
         "HiGHS ", 0.2, signal.SIGTERM),
    Case("solve milp ortools-scip", "SCIP solve", [*MILP, "--backend", "ortools-scip"],
         "SCIP ", 0.3),
    Case("solve milp ortools-cpsat", "CP-SAT search", [*MILP, "--backend", "ortools-cpsat"],
         "CP-SAT #", 0.3),
    Case("solve milp cvxpy", "cvxpy solve (HiGHS)", [*MILP, "--backend", "cvxpy"],
         "started", 0.5),
    Case("bench --workers 2", "runs in workers, SIGTERM to the parent",
         ["bench", "grid.toml", "-o", "out.csv", "--workers", "2"], "campaign:", 0.5,
         signal.SIGTERM),
    Case("bench --workers 2", "runs in workers, Ctrl-C to the group",
         ["bench", "grid.toml", "-o", "out.csv", "--workers", "2"], "campaign:", 0.5,
         signal.SIGINT, to_group=True),
]  # fmt: skip
"""Every case the table reports."""


def _uavplan() -> list[str]:
    script = Path(sys.executable).with_name("uavplan")
    return [str(script)] if script.exists() else [sys.executable, "-m", "uavplan"]


def _sigint_default() -> None:
    signal.signal(signal.SIGINT, signal.SIG_DFL)  # as from a terminal


def measure(case: Case, folder: Path) -> tuple[float | None, bool]:
    """One run of ``case`` in ``folder``: the latency (``None`` if the command ended before
    the signal) and whether it ended as the contract says."""
    for name in ("out.csv",):
        (folder / name).unlink(missing_ok=True)
    proc = subprocess.Popen(
        [*_uavplan(), *case.args],
        cwd=folder,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.PIPE,
        bufsize=0,
        start_new_session=True,
        preexec_fn=_sigint_default,
    )
    assert proc.stderr is not None
    try:
        err = b""
        if case.marker is not None:
            marker = case.marker.encode()
            while marker not in err:
                char = proc.stderr.read(1)
                if not char:
                    break
                err += char
        time.sleep(case.delay)
        if proc.poll() is not None:
            proc.communicate()
            return None, True
        sent = time.perf_counter()
        if case.to_group:
            os.killpg(proc.pid, case.signum)
        else:
            proc.send_signal(case.signum)
        _, rest = proc.communicate(timeout=600)
        latency = time.perf_counter() - sent
    finally:
        try:
            os.killpg(proc.pid, signal.SIGKILL)
            group_left = True
        except ProcessLookupError:
            group_left = False
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    text = rest.decode(errors="replace")
    name = signal.Signals(case.signum).name
    lines = text.splitlines()
    ok = (
        proc.returncode == 128 + case.signum
        and bool(lines)
        and lines[-1] == f"uavplan: interrupted by {name}"
        and sum(line.startswith("uavplan:") for line in lines) == 1
        and "Traceback" not in text
        and not group_left
    )
    return latency, ok


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=5, help="runs of each case (default 5)")
    parser.add_argument("--csv", help="also write the table to this CSV file")
    args = parser.parse_args()
    loads = [os.getloadavg()[0]]
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        (folder / "grid.toml").write_text(GRID, encoding="utf-8")
        for case in CASES:
            latencies, every_ok, ended_first = [], True, 0
            for _ in range(args.repeat):
                latency, ok = measure(case, folder)
                every_ok &= ok
                if latency is None:
                    ended_first += 1
                else:
                    latencies.append(latency)
                loads.append(os.getloadavg()[0])
            rows.append(
                {
                    "command": case.command,
                    "phase": case.phase,
                    "signal": signal.Signals(case.signum).name
                    + (" (group)" if case.to_group else ""),
                    "runs": len(latencies),
                    "median_s": statistics.median(latencies) if latencies else float("nan"),
                    "worst_s": max(latencies) if latencies else float("nan"),
                    "contract": "kept" if every_ok else "BROKEN",
                    "ended_first": ended_first,
                }
            )
    print(
        f"{args.repeat} runs per case; 'ended_first': runs that ended before the signal; "
        f"1-minute load average during the runs: {min(loads):.1f} to {max(loads):.1f} "
        f"on {os.cpu_count()} cores"
    )
    report(pd.DataFrame(rows), args.csv)


if __name__ == "__main__":
    main()
