"""Tests of the sweep's progress bar (on a terminal, under --progress, never under --quiet)
and of an interrupted front: the points proved before the signal, status interrupted, exit
128 + the signal, in text and in --json.

Each interrupt is sent from the display itself once the sweep's first step has ended, so the
test knows where the sweep was without timing anything.
"""

import json
import os
import signal
import sys

import pytest
from processes import terminal_sigint

from uavplan.cli import sweep_display

from known import KNOWN_FRONTS

D1_FIRST = KNOWN_FRONTS["dataset1"][0]
MILP = ("solve", "dataset1", "--method", "milp")


def test_the_bar_shows_each_step_k_of_n_with_its_numbers(run_cli, terminal):
    """On a terminal the sweep's bar shows each step as k of n (an upper bound said so, then
    the exact count), the incumbent, the bound, the gap, the points proved and the time; the
    answer on stdout is untouched."""
    ran = run_cli(*MILP, "--json")
    assert ran.code == 0 and ran.json()["status"] == "optimal"
    assert "milp sweep: step 1 of at most " in ran.err
    assert "milp sweep: step 3 of 3 (<= 10 corrections)" in ran.err
    assert f"incumbent {D1_FIRST[1]:.1f} m, bound " in ran.err
    assert "gap 0.00 %, 2 points proved" in ran.err and "\r" in ran.err


def test_no_bar_off_a_terminal_unless_asked(run_cli):
    """Off a terminal the progress lines stay and no bar is drawn (no carriage return);
    --progress draws it there too."""
    plain = run_cli(*MILP)
    assert plain.code == 0 and "sweep:" not in plain.err and "\r" not in plain.err
    assert "min length <= 8 corrections: started" in plain.err
    forced = run_cli(*MILP, "--progress")
    assert forced.code == 0 and "milp sweep: step 3 of 3" in forced.err


def test_quiet_draws_nothing_even_when_asked(run_cli, terminal):
    """--quiet silences the bar and the lines, on a terminal and with --progress."""
    ran = run_cli(*MILP, "--quiet", "--progress")
    assert ran.code == 0 and ran.err == ""


class InterruptAfterFirstStep:
    """Wraps :meth:`SweepDisplay.step` (:meth:`install`): sends ``signum`` once the sweep's
    first step has ended (the point with the fewest corrections proved)."""

    def __init__(self, signum):
        self.signum, self.sent = signum, False

    def install(self, monkeypatch):
        step = sweep_display.SweepDisplay.step

        def interrupting(display, event):
            step(display, event)
            if event.ended and event.index == 1 and not self.sent:
                self.sent = True
                os.kill(os.getpid(), self.signum)

        monkeypatch.setattr(sweep_display.SweepDisplay, "step", interrupting)
        return self


@pytest.mark.parametrize(("signum", "code"), [(signal.SIGINT, 130), (signal.SIGTERM, 143)])
def test_an_interrupted_front_prints_the_points_proved(run_cli, monkeypatch, signum, code):
    """A signal after the first step prints that step's point with the front's status
    interrupted and the reason, then the one line; exit 128 + the signal."""
    sender = InterruptAfterFirstStep(signum).install(monkeypatch)
    ran = run_cli(*MILP)
    name = signal.Signals(signum).name
    lines = ran.out.splitlines()
    assert sender.sent and ran.code == code
    assert lines[0] == "dataset1: Problem 1, method milp, objective pareto"
    assert lines[2].split()[:4] == [str(D1_FIRST[0]), f"{D1_FIRST[1]:.4f}", f"{D1_FIRST[1]:.4f}",
                                    "optimal"]  # fmt: skip
    assert lines[2].endswith("-".join(map(str, D1_FIRST[2])))
    assert lines[3].startswith("status interrupted, runtime ")
    assert lines[4] == (
        f"interrupted by {name} after step 1 of the sweep (at most 8 corrections): the points "
        "listed are proved, the front is unfinished"
    )
    assert len(lines) == 5
    assert ran.err.splitlines()[-1] == f"uavplan: interrupted by {name}"


def test_an_interrupted_front_in_json(run_cli, monkeypatch):
    """With --json the interrupted front is one strict JSON object: status interrupted, the
    first point proved, where the sweep was."""
    InterruptAfterFirstStep(signal.SIGINT).install(monkeypatch)
    ran = run_cli(*MILP, "--json")
    data = ran.json()
    assert ran.code == 130 and data["status"] == "interrupted"
    assert [(p["corrections"], p["path"], p["status"]) for p in data["front"]] == [
        (D1_FIRST[0], D1_FIRST[2], "optimal")
    ]
    assert data["front"][0]["length"] == pytest.approx(D1_FIRST[1], rel=1e-9)
    assert data["stats"]["interrupted_at"] == {"step": 1, "budget": 8}
    assert ran.err.endswith("uavplan: interrupted by SIGINT\n")


def test_no_front_is_printed_before_the_sweep_reports(run_cli, monkeypatch):
    """A signal before the sweep's first step (here: as the model is built) prints nothing
    on stdout: there is no point to show, only the line."""
    from uavplan.solvers.milp import run as milp_run

    build = milp_run.build_milp

    def interrupted_build(*args, **kwargs):
        os.kill(os.getpid(), signal.SIGINT)
        return build(*args, **kwargs)

    monkeypatch.setattr(milp_run, "build_milp", interrupted_build)
    ran = run_cli(*MILP, "--json")
    assert (ran.code, ran.out) == (130, "")
    assert ran.err == "uavplan: interrupted by SIGINT\n"


PROBE = """
import os, signal, sys
from uavplan.cli import sweep_display
step = sweep_display.SweepDisplay.step
def interrupting(self, s):
    step(self, s)
    if s.ended and s.index == 1:
        os.kill(os.getpid(), signal.SIGINT)
sweep_display.SweepDisplay.step = interrupting
import uavplan.cli
sys.argv = ["uavplan", *sys.argv[1:]]
sys.exit(uavplan.cli.main())
"""
"""The command line as a process, which signals itself after the sweep's first step."""


def test_a_process_interrupted_after_the_first_step_exits_130_with_its_points(processes):
    """As a whole process (which ends by os._exit after its line): the JSON front on stdout,
    whole, with the first point, and exit 130."""
    ran = processes.run(
        [sys.executable, "-c", PROBE, *MILP, "--json", "--quiet"],
        capture_output=True,
        text=True,
        preexec_fn=terminal_sigint,
    )
    assert ran.returncode == 130 and ran.stderr == "uavplan: interrupted by SIGINT\n"
    data = json.loads(ran.stdout)
    assert data["status"] == "interrupted" and [p["corrections"] for p in data["front"]] == [8]


def test_an_interrupted_problem_2_front_keeps_its_turning_columns(run_cli, monkeypatch):
    """Problem 2's MILP route: the first budget's point, flown under turning, with its
    Problem 1 lower bound, status interrupted."""
    InterruptAfterFirstStep(signal.SIGINT).install(monkeypatch)
    ran = run_cli(*MILP, "--problem", "2", "--json")
    data = ran.json()
    assert ran.code == 130 and data["status"] == "interrupted" and data["problem"] == 2
    (point,) = data["front"]
    assert (point["corrections"], point["path"], point["status"]) == (8, D1_FIRST[2], "optimal")
    assert point["lower_bound"] == pytest.approx(D1_FIRST[1], rel=1e-9)
    assert point["length"] > point["lower_bound"] and data["turning"]["radius"] == 200.0


class _Stream:
    def __init__(self, tty):
        self.tty = tty

    def isatty(self):
        return self.tty


@pytest.mark.parametrize(
    ("quiet", "forced", "tty", "drawn"),
    [
        (False, False, True, True),
        (False, False, False, False),
        (False, True, False, True),
        (True, True, True, False),
        (True, False, True, False),
    ],
)
def test_the_bar_is_drawn_on_a_terminal_or_when_asked_never_when_quiet(quiet, forced, tty, drawn):
    """The one rule of every bar: --quiet wins, then --progress, then whether stderr is a
    terminal."""
    assert sweep_display.shown(quiet, forced, _Stream(tty)) is drawn


def test_a_step_after_the_bar_closed_is_kept_not_drawn(capsys):
    """A step that a solver's thread reports after the command closed its bar (an interrupt)
    is kept for the partial front but draws nothing."""
    from uavplan.solvers.step import Step

    display = sweep_display.SweepDisplay(forced=True)
    display.close()
    step = Step("milp", 1, 3, False, 8, 1.0, 0.5, 0.1, ())
    display.step(step)
    assert display.last is step and capsys.readouterr().err == ""
