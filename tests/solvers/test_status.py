"""Tests of the status vocabulary: one rule from how a search ended to the answer's status."""

import pytest

from uavplan.solvers.status import Status, Stop, point_status, solve_status


@pytest.mark.parametrize(
    ("stop", "found", "status"),
    [
        (Stop.COMPLETE, True, Status.OPTIMAL),
        (Stop.COMPLETE, False, Status.INFEASIBLE),
        (Stop.TIME_LIMIT, True, Status.TIME_LIMIT),
        (Stop.TIME_LIMIT, False, Status.TIME_LIMIT),
        (Stop.WORK_LIMIT, True, Status.FEASIBLE),
        (Stop.WORK_LIMIT, False, Status.NOT_FOUND),
    ],
)
def test_one_rule_maps_every_stop(stop, found, status):
    """Each (stop, found) pair gets the status of the module's table."""
    assert solve_status(stop, found) is status


def test_only_a_complete_search_proves():
    """Only COMPLETE counts as complete, and an unproved point is FEASIBLE."""
    assert [s.complete for s in Stop] == [True, False, False]
    assert point_status(True) is Status.OPTIMAL and point_status(False) is Status.FEASIBLE


def test_statuses_are_their_json_strings():
    """Each status compares equal to the string the JSON output carries."""
    assert [s.value for s in Status] == [
        "optimal",
        "feasible",
        "time_limit",
        "infeasible",
        "not_found",
        "interrupted",
    ]
    assert Status.OPTIMAL == "optimal"
