"""The near-collinear sweep script certifies each instance through the command line, prints
its table, and exits 0 only when no run ends in exit 3."""

import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SCRIPT = ROOT / "scripts" / "collinear_sweep.py"


def test_a_small_sweep_has_no_exit_3(processes):
    """Six, three and three instances: a row per problem and objective, no exit 3."""
    out = processes.run(
        [sys.executable, str(SCRIPT), "--p1", "6", "--p2", "3", "--p3", "3"],
        capture_output=True,
        text=True,
    )
    assert out.returncode == 0, out.stdout + out.stderr
    rows = [
        line.split()
        for line in out.stdout.splitlines()
        if line.split()[:1] in (["1"], ["2"], ["3"])
    ]
    assert [row[:3] for row in rows] == [
        ["1", "pareto", "6"],
        ["2", "pareto", "3"],
        ["3", "prob1", "3"],
        ["3", "tradeoff", "3"],
        ["3", "max-probability", "3"],
    ]
    assert all(row[6] == "0" for row in rows)
    assert out.stdout.splitlines()[-1].endswith("exit 3: 0")
