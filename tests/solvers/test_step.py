"""Tests of the sweep's progress events: the gap and the words of a step."""

import math

from uavplan.solvers.step import Step


def _step(**changes):
    fields = dict(
        method="milp", index=2, total=9, exact=False, budget=5, incumbent=200.0, bound=150.0,
        elapsed=1.25, points=(), ended=False,
    )  # fmt: skip
    return Step(**{**fields, **changes})


def test_the_gap_is_relative_to_the_incumbent_and_infinite_without_both():
    """(incumbent - bound) / incumbent, 0 when they agree, inf without an incumbent or a
    bound."""
    assert _step().gap == 0.25
    assert _step(bound=200.0 * (1 - 1e-12)).gap == 0.0
    assert math.isinf(_step(incumbent=math.inf).gap)
    assert math.isinf(_step(bound=-math.inf).gap)


def test_a_step_says_k_of_n_and_whether_n_is_a_bound():
    """An upper bound on the steps is said so; an exact count is not."""
    assert _step().describe() == (
        "step 2 of at most 9 (<= 5 corrections, solving): incumbent 200.0000 m, bound "
        "150.0000 m, gap 25 %, 0 points proved, 1.2 s"
    )
    assert (
        _step(exact=True, total=2, ended=True)
        .describe()
        .startswith("step 2 of 2 (<= 5 corrections, done)")
    )
    assert "incumbent -, bound -, gap -" in _step(incumbent=math.inf, bound=-math.inf).describe()
