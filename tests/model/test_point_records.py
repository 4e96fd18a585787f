"""Tests of what every layout reads into: cells, point records, parameters and the assembled
instance, each problem reported with the file, row and field."""

import pytest

from uavplan.model import InstanceError, Kind, Parameters
from uavplan.model.point_records import (
    PARAMETER_NAMES,
    REQUIRED_PARAMETERS,
    PointRecord,
    assemble,
    build_parameters,
    count_points,
    read_flag,
    read_integer,
    read_number,
    read_xyz,
)

PRM = Parameters(alpha1=1, alpha2=1, beta1=1, beta2=1, theta=1, delta=1)


def record(row, point, kind, x=0.0):
    """A point record on row ``row``."""
    return PointRecord(row, point, (x, 0.0, 0.0), kind, False)


def message(call, *args):
    """The one-line message of the InstanceError ``call(*args)`` raises."""
    with pytest.raises(InstanceError) as info:
        call(*args)
    return str(info.value)


@pytest.mark.parametrize(("cell", "value"), [(" 2.5 ", 2.5), (7, 7.0), (1e3, 1000.0), ("-0", 0.0)])
def test_read_number_takes_text_and_spreadsheet_numbers(cell, value):
    """Text is stripped and parsed; a spreadsheet's int or float is taken as it is."""
    assert read_number("f", 2, "x", cell) == value


@pytest.mark.parametrize(
    ("cell", "text"),
    [
        ("abc", "f: row 2: field 'x': not a number: 'abc'"),
        (None, "f: row 2: field 'x': not a number: 'None'"),
        (" nan", "f: row 2: field 'x': must be finite, got 'nan'"),
        (float("inf"), "f: row 2: field 'x': must be finite, got 'inf'"),
    ],
)
def test_read_number_refuses_non_numbers_and_non_finite_values(cell, text):
    """What is not a finite number is refused, quoting the cell."""
    assert message(read_number, "f", 2, "x", cell) == text


def test_read_integer():
    """An integral number is an integer (5.0 from a spreadsheet too); 1.5 is refused."""
    assert read_integer("f", 4, "id", "12") == 12 and read_integer("f", 4, "id", 5.0) == 5
    assert message(read_integer, "f", 4, "id", "1.5") == (
        "f: row 4: field 'id': not an integer: '1.5'"
    )


@pytest.mark.parametrize(
    ("cell", "text"),
    [
        ("1e30", "f: row 4: field 'id': outside the accepted point numbers, "
         "-9007199254740991 to 9007199254740991: '1e30'"),
        ("99999999999999999999", "f: row 4: field 'id': outside the accepted point numbers, "
         "-9007199254740991 to 9007199254740991: '99999999999999999999'"),
        (2**53, "f: row 4: field 'id': outside the accepted point numbers, "
         "-9007199254740991 to 9007199254740991: '9007199254740992'"),
        (10**400, f"f: row 4: field 'id': must be finite, got '{'1' + '0' * 36}...'"),
    ],
)  # fmt: skip
def test_read_integer_refuses_ids_beyond_2_to_the_53(cell, text):
    """An id beyond 2**53 - 1 in magnitude is refused with file, row and field, not overflowed."""
    assert message(read_integer, "f", 4, "id", cell) == text


def test_read_integer_accepts_the_extreme_ids():
    """2**53 - 1 and its negative, the ends of the accepted range, read as themselves."""
    assert read_integer("f", 4, "id", "9007199254740991") == 2**53 - 1
    assert read_integer("f", 4, "id", "-9007199254740991") == -(2**53 - 1)


@pytest.mark.parametrize(("cell", "flag"), [("0", False), (" 1", True), (0.0, False), (1, True)])
def test_read_flag_accepts_zero_and_one(cell, flag):
    """0 and 1, written as text or as a spreadsheet's number, are the two flags."""
    assert read_flag("f", 3, cell) is flag


def test_read_flag_refuses_anything_else():
    """Any other flag is refused under the field 'unreliable'."""
    assert message(read_flag, "f", 3, "yes") == (
        "f: row 3: field 'unreliable': unknown flag code 'yes' (expected 0 or 1)"
    )


def test_read_xyz_names_the_coordinate_at_fault():
    """Three cells give x, y, z; a bad one is reported under its own name."""
    assert read_xyz("f", 5, ["1", "2.5", 3]) == (1.0, 2.5, 3.0)
    assert "field 'z'" in message(read_xyz, "f", 5, ["1", "2", "?"])


def test_read_xyz_refuses_coordinates_beyond_1e9():
    """A finite coordinate beyond 1e9 m is refused with its row and field; 1e9 is accepted."""
    assert read_xyz("f", 5, ["1e9", "-1e9", 0]) == (1e9, -1e9, 0.0)
    assert message(read_xyz, "f", 5, ["1", "1e200", "0"]) == (
        "f: row 5: field 'y': outside the accepted coordinates, -1e+09 to 1e+09 m: '1e200'"
    )


def test_a_long_cell_is_quoted_cut_short():
    """A cell is quoted in a message cut to 40 characters, so the line stays readable."""
    assert message(read_number, "f", 2, "x", "a" * 1000) == (
        f"f: row 2: field 'x': not a number: '{'a' * 37}...'"
    )


def test_count_points_refuses_one_point_beyond_the_maximum(monkeypatch):
    """The point that would pass MAX_POINTS is refused on its row, before it is recorded."""
    import uavplan.model.accepted_input as accepted

    monkeypatch.setattr(accepted, "MAX_POINTS", 3)
    records = [record(1, 0, Kind.START), record(2, 1, Kind.VERTICAL), record(3, 2, Kind.END)]
    count_points("f", records[:2], 3)
    assert message(count_points, "f", records, 4) == (
        "f: row 4: this point makes 4 points, more than the 3 an instance may have"
    )
    assert message(assemble, [*records, record(4, 3, Kind.VERTICAL)], "f", PRM, "n") == (
        "f: row 4: 4 points, more than the 3 an instance may have"
    )


def test_assemble_refuses_a_name_that_cannot_be_written():
    """A name with a control character is refused under the field 'name'."""
    records = [record(1, 0, Kind.START), record(2, 1, Kind.END)]
    assert message(assemble, records, "f", PRM, "a\x07b") == (
        "f: field 'name': must not contain control, format, line-break or unassigned "
        "characters, got '\\x07' at 1"
    )


def test_the_parameter_names():
    """PARAMETER_NAMES are the fields of Parameters; the six limits and rates are required."""
    assert PARAMETER_NAMES == list(PRM.as_dict())
    assert REQUIRED_PARAMETERS == PARAMETER_NAMES[:6]


def test_build_parameters_from_overrides_or_a_base():
    """Without a base every required value must be given; with one, overrides replace it."""
    full = dict(alpha1=2, alpha2=2, beta1=2, beta2=2, theta=2, delta=0.5)
    assert build_parameters("f", None, full) == Parameters(**full)
    assert build_parameters("f", PRM, {"theta": 3.0}).theta == 3.0
    assert build_parameters("f", PRM, {}) == PRM


def test_build_parameters_errors():
    """Unknown, missing and invalid parameters are named, a bad one with its header row."""
    assert message(build_parameters, "f", PRM, {"gamma": 1}) == (
        "f: field 'gamma': unknown parameter 'gamma'"
    )
    assert message(build_parameters, "f", None, {"alpha1": 1}) == (
        "f: field 'parameters': a contest file carries no parameters: give a parameter set or "
        "all of alpha1, alpha2, beta1, beta2, theta, delta (missing alpha2, beta1, beta2, theta, "
        "delta)"
    )
    assert message(build_parameters, "f", PRM, {"delta": -1}, {"delta": 6}) == (
        "f: row 6: field 'delta': must be positive, got -1.0"
    )


def test_assemble_builds_the_instance_in_record_order():
    """Ids, coordinates, kinds and flags come from the records, in their order."""
    records = [record(1, 7, Kind.END, 9.0), record(2, 3, Kind.START), record(3, 5, Kind.VERTICAL)]
    records[2].unreliable = True
    inst = assemble(records, "f", PRM, "named")
    assert inst.ids.tolist() == [7, 3, 5] and inst.coords[:, 0].tolist() == [9.0, 0.0, 0.0]
    assert inst.kinds.tolist() == [2, -1, 1] and inst.unreliable.tolist() == [False, False, True]
    assert (inst.name, inst.params) == ("named", PRM)


@pytest.mark.parametrize(
    ("records", "text"),
    [
        ([record(1, 0, Kind.START)], "f: expected at least two points, found 1"),
        (
            [record(1, 0, Kind.START), record(2, 1, Kind.VERTICAL), record(3, 1, Kind.END)],
            "f: row 3: field 'id': duplicate point number 1 (first on row 2)",
        ),
        (
            [record(1, 0, Kind.VERTICAL), record(2, 1, Kind.END)],
            "f: field 'kind': expected exactly one start point, found 0",
        ),
        (
            [record(1, 0, Kind.START), record(2, 1, Kind.END), record(4, 2, Kind.END)],
            "f: row 4: field 'kind': expected exactly one end point, found 2 (rows 2, 4)",
        ),
    ],
)
def test_assemble_errors(records, text):
    """Too few points, a repeated number, or not exactly one A and one B are refused."""
    assert message(assemble, records, "f", PRM, "n") == text
