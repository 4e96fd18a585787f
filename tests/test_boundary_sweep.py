"""The boundary sweep script runs every method, prints its table, and exits 0 only when no
method disagrees with brute force."""

import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SCRIPT = ROOT / "scripts" / "boundary_sweep.py"


def sweep(processes, *args):
    return processes.run([sys.executable, str(SCRIPT), *args], capture_output=True, text=True)


def test_a_small_sweep_finds_nothing_and_exits_0(processes):
    """Five instances per problem: a row per method, every count 0, the CLI's codes 0 or 1."""
    out = sweep(processes, "--p1", "5", "--p2", "5", "--p3", "5", "--cli", "2")
    assert out.returncode == 0, out.stdout + out.stderr
    rows = [
        line.split()
        for line in out.stdout.splitlines()[1:]
        if line.split()[:1] in (["1"], ["2"], ["3"])
    ]
    assert len(rows) == 7 + 3 + 7
    assert all(row[-3:-1] == ["0", "0"] for row in rows)
    codes = out.stdout.splitlines()[-1]
    assert codes.startswith("command-line exit codes (2 instances x 3 problems): ")
    assert "3:" not in codes


def test_a_disagreement_exits_3(tmp_path, processes):
    """A method that drops the last point of its front is counted and fails the sweep."""
    wrapper = tmp_path / "wrong.py"
    wrapper.write_text(
        "import runpy, sys, dataclasses\n"
        "import uavplan\n"
        "real = uavplan.solve\n"
        "def solve(instance, *a, **k):\n"
        "    r = real(instance, *a, **k)\n"
        "    if k.get('method') == 'label' and r.front:\n"
        "        r = dataclasses.replace(r, front=r.front[:-1])\n"
        "    return r\n"
        "uavplan.solve = solve\n"
        f"sys.argv = [{str(SCRIPT)!r}, '--p1', '8', '--p2', '0', '--p3', '0', '--cli', '0']\n"
        f"runpy.run_path({str(SCRIPT)!r}, run_name='__main__')\n",
        encoding="utf-8",
    )
    out = processes.run([sys.executable, str(wrapper)], capture_output=True, text=True)
    assert out.returncode == 3, out.stdout + out.stderr
    label = next(line.split() for line in out.stdout.splitlines() if " label " in line)
    assert int(label[-3]) > 0
