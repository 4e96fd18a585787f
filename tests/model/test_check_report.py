"""Tests of the checker's report: the per-leg table, the JSON mapping and the summary, on
reports built by hand, so that the layout is tested apart from the checking."""

import json
import math
from fractions import Fraction

import pytest

from uavplan.model import CheckReport, Leg, Reliability, Turning
from uavplan.model import checker as checker_module
from uavplan.model.check_report import CheckReport as ReportClass
from uavplan.model.check_report import Leg as LegClass

BASE = ["source", "target", "kind", "length", "v", "h"]
BASE += ["v_limit", "h_limit", "v_slack", "h_slack", "violation"]
TURN = ["chord", "arc", "straight", "turn_angle", "manoeuvre"]
PROBABILITY = ["unreliable", "arriving", "lost"]


def leg(target, kind, length, v, h, limit, violation="", **extra):
    """A leg from the previous point with the same limit on both errors."""
    return Leg(
        target - 1, target, kind, length, v, h, limit, limit, limit - v, limit - h, violation,
        **extra,
    )  # fmt: skip


LEGS = (
    leg(1, "vertical", 3.0, 3.0, 3.0, 10.0, chord=3.0, straight=3.0, unreliable=True),
    leg(2, "end", 4.0, 4.0, 7.0, 6.0, "horizontal error 7 breaks", chord=4.0, straight=4.0),
)


def report(problem=1, **kw):
    """A two-leg report of ``problem`` with the settings that problem carries."""
    settings = {
        2: {"turning": Turning(radius=50.0)},
        3: {"reliability": Reliability(0.8, 5.0), "exact_probability": Fraction(2, 5)},
    }.get(problem, {})
    base = dict(
        path=(0, 1, 2),
        feasible=False,
        length=7.0,
        corrections=1,
        legs=LEGS,
        violations=("horizontal error 7 breaks",),
        problem=problem,
        **settings,
    )
    return CheckReport(**{**base, **kw})


def test_the_checker_re_exports_the_report_classes():
    """``uavplan.model`` and ``uavplan.model.checker`` give the classes of check_report."""
    assert CheckReport is ReportClass is checker_module.CheckReport
    assert Leg is LegClass is checker_module.Leg


def test_leg_defaults_are_those_of_a_straight_leg():
    """A leg built without turning or probability fields is a straight one with no mass."""
    one = Leg(0, 1, "vertical", 2.0, 2.0, 2.0, 5.0, 5.0, 3.0, 3.0, "")
    assert (one.arc, one.turn_angle, one.manoeuvre, one.unreliable) == (0.0, 0.0, "straight", False)
    assert math.isnan(one.chord) and math.isnan(one.arriving) and math.isnan(one.lost)


@pytest.mark.parametrize(
    ("problem", "columns"),
    [(1, BASE), (2, BASE + TURN), (3, BASE + PROBABILITY)],
)
def test_table_columns_follow_the_problem(problem, columns):
    """Problem 1 shows the base columns, Problem 2 adds the turn, Problem 3 the masses."""
    table = report(problem).table()
    assert list(table.columns) == columns
    assert table["target"].tolist() == [1, 2] and table["length"].tolist() == [3.0, 4.0]


@pytest.mark.parametrize("problem", [1, 2, 3])
def test_as_dict_is_json_with_the_table_columns(problem):
    """as_dict holds the totals and, per leg, the table's columns, and survives JSON."""
    r = report(problem)
    data = json.loads(json.dumps(r.as_dict()))
    assert data["path"] == [0, 1, 2] and data["violations"] == ["horizontal error 7 breaks"]
    assert (data["problem"], data["feasible"], data["length"], data["corrections"]) == (
        problem,
        False,
        7.0,
        1,
    )
    assert [list(d) for d in data["legs"]] == [list(r.table().columns)] * 2


def test_as_dict_carries_the_settings_of_its_problem():
    """as_dict carries turning only for Problem 2 and the probability only for Problem 3."""
    one, two, three = (report(p).as_dict() for p in (1, 2, 3))
    extra = {"turning", "chord_length", "reliability", "probability", "probability_fraction"}
    assert not extra & set(one)
    assert two["turning"] == {"radius": 50.0, "heading_at_a": None, "model": "geometric"}
    assert two["chord_length"] == 7.0 and not {"reliability", "probability"} & set(two)
    assert three["reliability"] == {"success": 0.8, "cap": 5.0}
    assert (three["probability"], three["probability_fraction"]) == (0.4, "2/5")
    assert "turning" not in three


def test_derived_properties():
    """probability, chord_length and first_violation follow from the fields."""
    assert report(3).probability == 0.4 and report(1).probability is None
    assert report(2).chord_length == 7.0
    assert report(1).first_violation == "horizontal error 7 breaks"
    assert report(1, violations=(), feasible=True).first_violation is None


def test_summary_of_a_feasible_problem1_report():
    """The table with four decimals, then one line of totals ending in the verdict."""
    lines = report(1, violations=(), feasible=True).summary().splitlines()
    assert lines[0].split() == BASE
    assert "3.0000" in lines[1] and "vertical" in lines[1]
    assert lines[-1] == "length 7.0000 m, 1 corrections, feasible"


def test_summary_names_the_first_violation_and_lists_them_when_several():
    """One violation is named in the verdict; with several they are listed below it."""
    one = report(1).summary().splitlines()
    assert one[-1] == "length 7.0000 m, 1 corrections, INFEASIBLE: horizontal error 7 breaks"
    two = report(1, violations=("first", "second")).summary().splitlines()
    assert two[-3:] == [
        "length 7.0000 m, 1 corrections, INFEASIBLE: first",
        "  - first",
        "  - second",
    ]


def test_summary_of_problems_2_and_3():
    """Summaries describe Problem 2's turning, Problem 3's reliability and probability."""
    two = report(2, violations=(), feasible=True).summary().splitlines()
    assert two[-2] == f"Problem 2: {Turning(radius=50.0).describe()}"
    assert two[-1] == "length 7.0000 m, 1 corrections, chord length 7.0000 m, feasible"
    three = report(3).summary().splitlines()
    assert three[-2] == f"Problem 3: {Reliability(0.8, 5.0).describe()}"
    assert three[-1] == (
        "length 7.0000 m, 1 corrections, INFEASIBLE: horizontal error 7 breaks, "
        "probability of reaching B 0.4 (= 2/5)"
    )


def test_a_report_without_legs_has_no_table_in_its_summary():
    """A path that could not be measured summarises as its verdict alone."""
    empty = report(1, legs=(), length=0.0, corrections=0, violations=("point 9 does not exist",))
    assert empty.summary() == ("length 0.0000 m, 0 corrections, INFEASIBLE: point 9 does not exist")
    assert empty.table().empty and list(empty.table().columns) == BASE


WAYPOINT = ["id", "x", "y", "z", "kind", "v_arrival", "h_arrival", "v_after", "h_after", "length"]


@pytest.mark.parametrize(
    ("problem", "extra"),
    [
        (1, []),
        (2, ["leg_length", "chord", "arc", "straight", "turn_angle", "manoeuvre"]),
        (3, ["unreliable", "v_failed", "h_failed", "arriving"]),
    ],
)
def test_waypoints_lay_out_the_path_point_by_point(problem, extra):
    """A from the origin, then each leg's arrival errors, the corrected errors, the length
    flown so far; a failed unreliable vertical correction leaves min(v, cap)."""
    coords = ((0.0, 0.0, 0.0), (3.0, 0.0, 0.0), (3.0, 4.0, 0.0))
    table = report(problem, coords=coords).waypoints()
    assert list(table.columns) == WAYPOINT + extra
    assert table["id"].tolist() == [0, 1, 2] and table["length"].tolist() == [0.0, 3.0, 7.0]
    assert table["v_after"].tolist() == [0.0, 0.0, 4.0]
    assert table["h_after"].tolist() == [0.0, 3.0, 7.0] and table["x"].tolist()[1] == 3.0
    if problem == 3:
        assert table["v_failed"].tolist() == [0.0, 3.0, 4.0]
        assert table["arriving"].tolist()[0] == 1.0


def test_waypoints_are_empty_without_coordinates():
    """A report of a path that names no existing point has no waypoints."""
    assert report().waypoint_records() == [] and report().waypoints().empty


def _pandas_layout(report_: CheckReport) -> str:
    return report_.table().to_string(index=False, float_format=lambda x: f"{x:.4f}")


@pytest.mark.parametrize("problem", [1, 2, 3])
def test_the_text_table_is_pandas_layout_without_pandas(problem):
    assert report(problem).text_table() == _pandas_layout(report(problem))


@pytest.mark.parametrize("problem", [1, 2, 3])
@pytest.mark.parametrize("seed", range(4))
def test_the_text_table_is_pandas_layout_on_checked_paths(problem, seed):
    import random

    import uavplan

    inst = uavplan.load("dataset2")
    rng = random.Random(seed)
    for _ in range(25):
        path = [inst.start, *rng.sample(range(1, inst.n - 1), rng.randint(1, 10)), inst.end]
        checked = uavplan.check(inst, path, problem=problem)
        assert checked.text_table() == _pandas_layout(checked)
