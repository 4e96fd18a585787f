"""Tests of interruptible solver calls: a signal raises in the caller at once and asks the
solver to stop, in every backend and in each phase of HiGHS (simplex, interior point, MIP).

Each signal is sent from inside the solver (its own callback or log line), so the test knows
the phase without timing anything; the solver's thread is awaited with a generous timeout only
so that a broken stop cannot hang the suite.
"""

import dataclasses
import os
import signal
import threading

import numpy as np
import pytest

from uavplan.cli.failures import Interrupted, Signals
from uavplan.model.formulation import build_milp
from uavplan.solvers import interrupt
from uavplan.solvers.milp.backends import SolveRequest, highs, make_backend
from uavplan.solvers.milp.backends.highs import PHASES

from helpers import random_instance

HANG_GUARD = 600.0
"""Seconds to wait for an interrupted solver to return before the test fails (not a margin:
a stop that works returns long before)."""

FEWEST = SolveRequest(weights=(0.0, 1.0))


class Once:
    """Sends SIGTERM to this process the first time it is called (from any thread)."""

    def __init__(self) -> None:
        self.sent = threading.Event()

    def __call__(self, *args: object) -> None:
        if not self.sent.is_set():
            self.sent.set()
            os.kill(os.getpid(), signal.SIGTERM)


def interrupted(solve):
    """Run ``solve()`` under the command line's signal handlers; assert it raised the
    interrupt, and wait for the solver's thread to return."""
    with pytest.raises(Interrupted) as caught, Signals():
        solve()
    assert caught.value.signum == signal.SIGTERM
    assert interrupt.join_abandoned(HANG_GUARD)


def test_a_signal_raises_at_once_and_stops_the_call():
    """The call's stop runs after the signal, in the caller; the call is not waited for
    beyond the grace period and is then listed as abandoned until it returns."""
    release = threading.Event()

    def call():
        os.kill(os.getpid(), signal.SIGTERM)
        release.wait(HANG_GUARD)

    stops = []
    with pytest.raises(Interrupted), Signals():
        interrupt.run_stoppable(call, lambda: stops.append(True), grace=0.0)
    assert stops == [True] and interrupt.abandoned()
    release.set()
    assert interrupt.join_abandoned(HANG_GUARD) and not interrupt.abandoned()


def test_a_call_that_honours_its_stop_is_not_abandoned():
    """A call that returns once stopped is awaited (no thread left behind)."""
    release = threading.Event()

    def call():
        os.kill(os.getpid(), signal.SIGTERM)
        release.wait(HANG_GUARD)

    with pytest.raises(Interrupted), Signals():
        interrupt.run_stoppable(call, release.set, grace=HANG_GUARD)
    assert not interrupt.abandoned()


def test_results_and_errors_pass_through():
    """Without a signal the call's value is returned and its exception raised."""
    assert interrupt.run_stoppable(lambda: 42, lambda: None) == 42
    with pytest.raises(ZeroDivisionError):
        interrupt.run_stoppable(lambda: 1 / 0, lambda: None)


def test_the_solver_thread_blocks_the_signals():
    """SIGINT and SIGTERM are blocked in the solver's thread, so they reach the caller."""
    mask = interrupt.run_stoppable(lambda: signal.pthread_sigmask(signal.SIG_BLOCK, []), print)
    assert {signal.SIGINT, signal.SIGTERM} <= set(mask)


def test_highs_stops_in_the_mip_search(dataset1):
    """A signal during HiGHS's MIP search ends it at its next MIP check."""
    backend = make_backend("highs", dataset1, build_milp(dataset1, "big-m"))
    backend.highs.cbMipInterrupt.subscribe(Once())
    interrupted(lambda: backend.solve(FEWEST))
    assert backend.stop_flag.stopped_in == "mip"


@pytest.mark.parametrize(("solver", "phase"), [("simplex", "simplex"), ("ipm", "ipm")])
def test_highs_stops_an_lp_in_its_iterations(dataset1, solver, phase):
    """A signal while HiGHS solves an LP (the relaxation) ends it at its next iteration."""
    data = build_milp(dataset1, "arc-flow")
    data = dataclasses.replace(data, integrality=np.zeros_like(data.integrality))
    backend = make_backend("highs", dataset1, data)
    backend.highs.setOptionValue("solver", solver)
    callback_type = next(t for t, name in PHASES.items() if name == phase)
    backend.highs.callbacks[int(callback_type)].subscribe(Once())
    interrupted(lambda: backend.solve(FEWEST))
    assert backend.stop_flag.stopped_in == phase


def test_scip_releases_the_caller_and_runs_on_in_its_thread():
    """A signal during SCIP's solve raises in the caller at once and silences the solve's
    progress; SCIP, which cannot be stopped (see its module), ends in its own thread."""
    once = Once()
    inst = random_instance(2)
    backend = make_backend("ortools-scip", inst, build_milp(inst, "big-m"), once)
    interrupted(lambda: backend.solve(FEWEST))
    assert once.sent.is_set() and backend._stopping


def test_cpsat_is_stopped_by_stop_search(dataset1):
    """A signal during CP-SAT's search calls stop_search, and CP-SAT ends."""
    once = Once()
    backend = make_backend("ortools-cpsat", dataset1, build_milp(dataset1, "big-m"), once)
    interrupted(lambda: backend.solve(FEWEST))
    assert once.sent.is_set() and backend.stopped


def test_cvxpy_stops_the_highs_it_makes(dataset1, monkeypatch):
    """A signal during cvxpy's solve reaches the HiGHS that cvxpy makes, which stops at its
    next MIP check."""
    attach = highs.StopFlag.attach

    def attach_and_signal(self, h):
        h.cbMipInterrupt.subscribe(Once())
        return attach(self, h)

    monkeypatch.setattr(highs.StopFlag, "attach", attach_and_signal)
    backend = make_backend("cvxpy", dataset1, build_milp(dataset1, "big-m"))
    interrupted(lambda: backend.solve(FEWEST))
    assert backend.stop_flag.stopped_in == "mip"
