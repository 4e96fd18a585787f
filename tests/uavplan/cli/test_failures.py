"""Tests of how every command ends: each exception's exit code and line, interrupts (SIGINT,
SIGTERM) with every output whole or as it was, and standard output that fails or closes."""

import errno
import signal
import subprocess
import sys
import time

import pytest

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


def start(args, cwd):
    """``uavplan ARGS`` in a subprocess that takes SIGINT as a terminal would send it."""
    return subprocess.Popen(
        [sys.executable, "-m", "uavplan", *args],
        cwd=cwd,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL),
    )


def interrupt(proc, signum, marker):
    """Send ``signum`` once the command has printed ``marker`` on stderr; its exit code and
    stderr lines after that."""
    seen = []
    assert proc.stderr is not None
    for line in proc.stderr:
        seen.append(line)
        if marker in line:
            break
    time.sleep(0.5)
    proc.send_signal(signum)
    out, rest = proc.communicate(timeout=120)
    return proc.returncode, out, rest.splitlines()


@pytest.mark.parametrize(("signum", "code"), [(signal.SIGINT, 130), (signal.SIGTERM, 143)])
def test_an_interrupted_milp_ends_with_one_line(tmp_path, signum, code):
    """SIGINT or SIGTERM while HiGHS solves ends with 128 + the signal and one line, no
    traceback, and no figure or temporary file left. (arc-flow: its fewest-corrections solve
    runs long enough to be interrupted; arc-pair's whole front may end first.)"""
    args = ["solve", "dataset1", "--method", "milp", "--formulation", "arc-flow", "--plot", "f.png"]
    proc = start(args, tmp_path)
    got, out, err = interrupt(proc, signum, "min corrections")
    name = signal.Signals(signum).name
    assert (got, out) == (code, "")
    assert err[-1] == f"uavplan: interrupted by {name}" and not any("Traceback" in e for e in err)
    assert list(tmp_path.iterdir()) == []


def test_an_interrupted_compare_leaves_no_csv_and_no_temporary_file(tmp_path):
    """SIGTERM during compare leaves neither the table nor any temporary file."""
    proc = start(["compare", "dataset1", "--seeds", "30", "--csv", "c.csv"], tmp_path)
    got, out, err = interrupt(proc, signal.SIGTERM, "seed")
    assert got == 143 and err[-1] == "uavplan: interrupted by SIGTERM"
    assert list(tmp_path.iterdir()) == []


def test_standard_output_to_a_full_device_is_exit_2():
    """Writing the answer to /dev/full is exit 2 with one line, not a traceback."""
    with open("/dev/full", "w") as full:
        ran = subprocess.run(
            [sys.executable, "-m", "uavplan", "solve", "dataset2", "--quiet"],
            stdout=full,
            stderr=subprocess.PIPE,
            text=True,
        )
    assert ran.returncode == 2
    assert ran.stderr == (
        "uavplan: error: standard output: could not be written (No space left on device)\n"
    )


def test_a_reader_that_closes_early_ends_silently_with_0():
    """``uavplan solve | head -1`` with the reader gone before the answer is written: exit 0,
    nothing on stderr."""
    proc = subprocess.Popen(
        [sys.executable, "-m", "uavplan", "solve", "dataset1", "--quiet"],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
    )
    assert proc.stdout is not None and proc.stderr is not None
    proc.stdout.close()
    err = proc.stderr.read()
    proc.wait(timeout=120)
    assert (proc.returncode, err) == (0, b"")
