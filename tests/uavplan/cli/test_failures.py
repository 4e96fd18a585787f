"""Tests of how every command ends: each exception's exit code and line, interrupts (SIGINT,
SIGTERM) with every output whole or as it was, and standard output that fails or closes."""

import errno
import os
import signal
import subprocess
import sys
import time

import pytest
from processes import HANG_GUARD, UAVPLAN, terminal_sigint

from uavplan import cli
from uavplan.cli.failures import Interrupted, Signals, StdoutClosed, _Stdout, exit_code
from uavplan.cli.usage import UsageError
from uavplan.model import InstanceError, ParameterError
from uavplan.model.files import OutputError
from uavplan.model.option_error import OptionError
from uavplan.solvers import CertificationError, CheckerRejected


@pytest.mark.parametrize(
    ("exc", "code", "line"),
    [
        (UsageError("--x: bad"), 2, "uavplan: error: --x: bad"),
        (InstanceError("f.csv", "bad", 3, "x"), 2, "uavplan: error: f.csv: row 3: field 'x': bad"),
        (OptionError("budget", "bad"), 2, "uavplan: error: budget: bad"),
        (OutputError("o.csv", "is read-only"), 2, "uavplan: error: o.csv: is read-only"),
        (ParameterError("density", "bad"), 2, "uavplan: error: "),
        (MemoryError(), 2, "uavplan: error: out of memory"),
        (CheckerRejected("label gives path [0]"), 3, "uavplan: internal error (a bug"),
        (CertificationError("they differ"), 3, "uavplan: internal error (a bug"),
        (RuntimeError("Solve error"), 3, "uavplan: internal error (a bug, please report it): "
         "RuntimeError: Solve error (--debug"),
        (KeyboardInterrupt(), 130, "uavplan: interrupted by SIGINT"),
        (Interrupted(signal.SIGTERM), 143, "uavplan: interrupted by SIGTERM"),
    ],
)  # fmt: skip
def test_each_exception_has_its_exit_code_and_one_line(exc, code, line):
    """Bad input is 2, a bug 3 (whatever the exception), an interrupt 128 + the signal."""
    got, text = exit_code(exc, None)
    assert got == code and text is not None and text.startswith(line) and "\n" not in text


def test_an_error_after_a_signal_is_the_interrupt():
    """A solver that turns the interrupt into an error of its own still ends as interrupted."""
    assert exit_code(RuntimeError("Solve error"), signal.SIGINT) == (
        130,
        "uavplan: interrupted by SIGINT",
    )


def test_a_closed_standard_output_ends_silently_with_0():
    """Standard output closed by its reader is success, with no line: the reader has what it
    asked for (141 would fail a pipeline under ``set -o pipefail``)."""
    assert exit_code(StdoutClosed(), None) == (0, None)


class Failing:
    def __init__(self, error):
        self.error = error

    def write(self, text):
        raise self.error

    def flush(self):
        raise self.error


def test_standard_output_errors_become_closed_or_output_errors():
    """EPIPE is a closed output; ENOSPC an OutputError naming standard output."""
    with pytest.raises(StdoutClosed):
        _Stdout(Failing(BrokenPipeError())).write("x")
    with pytest.raises(StdoutClosed):
        _Stdout(Failing(OSError(errno.EPIPE, "pipe"))).flush()
    with pytest.raises(OutputError, match=r"^standard output: could not be written \(full\)"):
        _Stdout(Failing(OSError(errno.ENOSPC, "full"))).write("x")


def test_signals_raise_interrupted_and_are_restored():
    """Inside Signals a SIGTERM raises Interrupted and is remembered; outside, the previous
    handler is back."""
    before = signal.getsignal(signal.SIGTERM)
    with pytest.raises(Interrupted), Signals() as caught:
        signal.raise_signal(signal.SIGTERM)
    assert caught.received == signal.SIGTERM
    assert signal.getsignal(signal.SIGTERM) is before


def test_a_command_that_fails_with_a_usage_error_never_exits_1(monkeypatch, capsys):
    """Through main: the command's exception is mapped, one line on stderr, nothing on
    stdout."""

    def refuse(args):
        raise OutputError("x.csv", "is read-only")

    monkeypatch.setitem(cli.COMMANDS, "check", refuse)
    assert cli.main(["check", "--path", "0,1"]) == 2
    out, err = capsys.readouterr()
    assert (out, err) == ("", "uavplan: error: x.csv: is read-only\n")


def interrupt(proc, signum, marker):
    """Send ``signum`` once the command has printed ``marker`` on stderr; its exit code and
    stderr lines after that (waiting for the end only up to the hang guard)."""
    seen = []
    assert proc.stderr is not None
    for line in proc.stderr:
        seen.append(line)
        if marker in line:
            break
    time.sleep(0.5)  # into the solve, as the user who reported it did: not a margin
    proc.send_signal(signum)
    out, rest = proc.communicate(timeout=HANG_GUARD)
    return proc.returncode, out, rest.splitlines()


@pytest.mark.parametrize(("signum", "code"), [(signal.SIGINT, 130), (signal.SIGTERM, 143)])
def test_an_interrupted_milp_ends_with_one_line(tmp_path, processes, signum, code):
    """SIGINT or SIGTERM while HiGHS solves ends with 128 + the signal and one line, no
    traceback, and no figure or temporary file left. (arc-flow: its fewest-corrections solve
    runs long enough to be interrupted; arc-pair's whole front may end first.)"""
    args = ["solve", "dataset1", "--method", "milp", "--formulation", "arc-flow", "--plot", "f.png"]
    proc = processes.uavplan(*args, cwd=tmp_path)
    got, out, err = interrupt(proc, signum, "min corrections")
    name = signal.Signals(signum).name
    assert (got, out) == (code, "")
    assert err[-1] == f"uavplan: interrupted by {name}" and not any("Traceback" in e for e in err)
    assert list(tmp_path.iterdir()) == []


class SignalFromHighs:
    """Subscribed to HiGHS's MIP interrupt check: sends ``signum`` to this process the first
    time HiGHS calls it, so that the signal arrives while HiGHS is in its MIP search."""

    def __init__(self, signum):
        self.signum, self.sent = signum, False

    def __call__(self, event):
        if not self.sent:
            self.sent = True
            os.kill(os.getpid(), self.signum)


def test_a_signal_inside_highs_stops_it_and_ends_the_command(monkeypatch, capsys):
    """Through main: a SIGTERM that arrives while HiGHS works in C code raises at once (exit
    143, one line) and asks HiGHS to stop; HiGHS then ends at its next MIP check."""
    from uavplan.solvers import interrupt as solver_interrupt
    from uavplan.solvers.milp.backends import highs

    backends, init = [], highs.HighsBackend.__init__
    signal_from_highs = SignalFromHighs(signal.SIGTERM)

    def watched(self, *args, **kwargs):
        init(self, *args, **kwargs)
        self.highs.cbMipInterrupt.subscribe(signal_from_highs)
        backends.append(self)

    monkeypatch.setattr(highs.HighsBackend, "__init__", watched)
    args = ["solve", "dataset1", "--method", "milp", "--formulation", "big-m", "--quiet"]
    assert cli.main(args) == 143
    assert capsys.readouterr() == ("", "uavplan: interrupted by SIGTERM\n")
    assert solver_interrupt.join_abandoned(HANG_GUARD)
    assert signal_from_highs.sent and backends[-1].stop_flag.stopped_in == "mip"


def test_a_signal_while_the_last_line_is_printed_is_ignored(monkeypatch, capsys):
    """Once the exit path starts, a further signal changes nothing: the exit code and the one
    line stay (no traceback, no exit 1)."""
    from uavplan.cli import program

    report = program.report

    def interrupted_report(*args):
        signal.raise_signal(signal.SIGTERM)
        signal.raise_signal(signal.SIGINT)
        report(*args)

    monkeypatch.setattr(program, "report", interrupted_report)
    before = signal.getsignal(signal.SIGINT), signal.getsignal(signal.SIGTERM)
    assert cli.main(["check", "dataset2", "--path", "0,99999"]) == 2
    assert capsys.readouterr().err == "uavplan: error: --path: dataset2 has no point 99999\n"
    assert (signal.getsignal(signal.SIGINT), signal.getsignal(signal.SIGTERM)) == before


STARTUP_PROBE = """
import importlib.abc, os, signal, sys
class SignalDuringImports(importlib.abc.MetaPathFinder):
    def find_spec(self, name, path, target=None):
        if name == "numpy":
            sys.meta_path.remove(self)
            os.kill(os.getpid(), signal.{name})
        return None
sys.meta_path.insert(0, SignalDuringImports())
import uavplan.cli
sys.argv = ["uavplan", "solve", "dataset2"]
sys.exit(uavplan.cli.main())
"""
"""A command line whose first import of numpy (the start of the heavy imports) is met by a
signal."""


@pytest.mark.parametrize(("signum", "code"), [(signal.SIGINT, 130), (signal.SIGTERM, 143)])
def test_a_signal_during_start_up_ends_with_one_line(processes, signum, code):
    """A signal while the command line imports its libraries ends it with 128 + the signal
    and one line, no KeyboardInterrupt traceback."""
    name = signal.Signals(signum).name
    ran = processes.run(
        [sys.executable, "-c", STARTUP_PROBE.format(name=name)],
        capture_output=True,
        text=True,
        preexec_fn=terminal_sigint,
    )
    assert (ran.returncode, ran.stdout, ran.stderr) == (
        code,
        "",
        f"uavplan: interrupted by {name}\n",
    )


BENCH_GRID = (
    'methods = ["label", "milp"]\n\n[[instances]]\nname = "dataset1"\n\n'
    '[[instances]]\nname = "dataset2"\n'
)


@pytest.mark.parametrize("to_group", [False, True], ids=["parent", "process group"])
@pytest.mark.parametrize(("signum", "code"), [(signal.SIGINT, 130), (signal.SIGTERM, 143)])
def test_an_interrupted_bench_with_workers_ends_them_and_itself(
    tmp_path, processes, signum, code, to_group
):
    """bench --workers 2, signalled alone or with its workers (Ctrl-C reaches the terminal's
    process group): one line, no worker traceback, and no worker left once it has ended."""
    (tmp_path / "grid.toml").write_text(BENCH_GRID, encoding="utf-8")
    # unbuffered bytes: what is read before the signal must not stay in a reader's buffer
    proc = processes.uavplan(
        "bench", "grid.toml", "-o", "out.csv", "--workers", "2",
        cwd=tmp_path, text=False, bufsize=0,
    )  # fmt: skip
    err = b""
    while b"campaign:" not in err:
        char = proc.stderr.read(1)
        assert char, err
        err += char
    if to_group:
        os.killpg(proc.pid, signum)
    else:
        proc.send_signal(signum)
    _, rest = proc.communicate(timeout=HANG_GUARD)
    err, rest = err.decode(), rest.decode()
    lines = (err + rest).splitlines()
    name = signal.Signals(signum).name
    assert proc.returncode == code and lines[-1] == f"uavplan: interrupted by {name}"
    assert sum(line.startswith("uavplan:") for line in lines) == 1
    assert not any("Traceback" in line or "Error" in line for line in lines), lines
    with pytest.raises(ProcessLookupError):  # the workers ended with it
        os.killpg(proc.pid, 0)


def test_an_interrupted_compare_leaves_no_csv_and_no_temporary_file(tmp_path, processes):
    """SIGTERM during compare leaves neither the table nor any temporary file."""
    proc = processes.uavplan("compare", "dataset1", "--seeds", "30", "--csv", "c.csv", cwd=tmp_path)
    got, out, err = interrupt(proc, signal.SIGTERM, "seed")
    assert got == 143 and err[-1] == "uavplan: interrupted by SIGTERM"
    assert list(tmp_path.iterdir()) == []


def test_standard_output_to_a_full_device_is_exit_2(processes):
    """Writing the answer to /dev/full is exit 2 with one line, not a traceback."""
    with open("/dev/full", "w") as full:
        ran = processes.run(
            [*UAVPLAN, "solve", "dataset2", "--quiet"],
            stdout=full,
            stderr=subprocess.PIPE,
            text=True,
        )
    assert ran.returncode == 2
    assert ran.stderr == (
        "uavplan: error: standard output: could not be written (No space left on device)\n"
    )


def test_a_reader_that_closes_early_ends_silently_with_0(processes):
    """``uavplan solve | head -1`` with the reader gone before the answer is written: exit 0,
    nothing on stderr."""
    proc = processes.start(
        [*UAVPLAN, "solve", "dataset1", "--quiet"],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
    )
    assert proc.stdout is not None and proc.stderr is not None
    proc.stdout.close()
    err = proc.stderr.read()
    proc.wait(timeout=HANG_GUARD)
    assert (proc.returncode, err) == (0, b"")
