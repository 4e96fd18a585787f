"""Session fixtures: the two bundled data sets, loaded once; and the processes a test starts."""

from __future__ import annotations

from collections.abc import Iterator

import pytest
from processes import HANG_GUARD, Processes

from uavplan.model import Instance, load


@pytest.fixture(scope="session")
def dataset1() -> Instance:
    """Data set 1 (613 points) with its published parameters."""
    return load("dataset1")


@pytest.fixture(scope="session")
def dataset2() -> Instance:
    """Data set 2 (327 points) with its published parameters."""
    return load("dataset2")


@pytest.fixture
def processes() -> Iterator[Processes]:
    """Starts processes for one test and kills each (and its group) when the test ends,
    whatever its outcome (see ``tests/support/processes.py``)."""
    started = Processes()
    try:
        yield started
    finally:
        started.end_all()


@pytest.fixture(autouse=True)
def no_solver_left_running() -> Iterator[None]:
    """Every solver call a test interrupted has returned before the next test starts: a solve
    abandoned in its thread (solvers/interrupt.py) would still hold the worker's HiGHS
    scheduler, and a later solve in the same process would fail."""
    yield
    from uavplan.solvers import interrupt

    assert interrupt.join_abandoned(HANG_GUARD), "an interrupted solver call never returned"
