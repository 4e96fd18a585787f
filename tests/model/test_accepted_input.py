"""Tests of the accepted input: the bounds hold what their docstrings claim, and the rules for
ids, coordinates, sizes and names."""

import math

import pandas as pd
import pytest
from hypothesis import example, given, settings
from hypothesis import strategies as st

from uavplan.model import Instance, InstanceError, ParameterError, load
from uavplan.model.accepted_input import (
    DELTA_RANGE,
    LIMIT_RANGE,
    MAX_CAP,
    MAX_COORDINATE,
    MAX_ID,
    MAX_POINTS,
    MAX_RADIUS,
    coordinate_issue,
    derived_name,
    id_issue,
    name_issue,
    points_issue,
    visible,
)
from uavplan.model.generator import generate
from uavplan.model.own_format import own_text, parse_own
from uavplan.model.zones import Box, Cylinder, Sphere, zone_from_dict, zone_to_dict
from uavplan.solvers.milp.backends.cpsat import ERROR_SCALE
from uavplan.solvers.tolerance import ABSOLUTE

from helpers import E, S, V, make_instance

LONGEST_LEG = 2 * math.sqrt(3) * MAX_COORDINATE
"""The longest leg between two accepted points (m)."""


def test_the_bounds_keep_every_intermediate_finite_and_meaningful():
    """The module docstring's claims, checked on the constants themselves."""
    assert float(MAX_ID) == MAX_ID and float(MAX_ID + 2) != MAX_ID + 2  # exact up to 2**53
    assert math.ulp(MAX_COORDINATE) < ABSOLUTE <= math.ulp(10 * MAX_COORDINATE)
    assert 3 * LONGEST_LEG**2 < 1e20 and 2 * LONGEST_LEG * MAX_RADIUS < 1e19
    assert LIMIT_RANGE[1] * ERROR_SCALE <= 1e12 and LIMIT_RANGE[0] * ERROR_SCALE >= 1e3
    assert MAX_CAP == LIMIT_RANGE[1] and MAX_RADIUS == MAX_COORDINATE
    assert DELTA_RANGE[1] * LONGEST_LEG * MAX_POINTS < 1e19
    assert LIMIT_RANGE[0] / DELTA_RANGE[1] >= ABSOLUTE
    assert LIMIT_RANGE[1] / DELTA_RANGE[0] > LONGEST_LEG


@pytest.mark.parametrize(
    ("value", "issue"),
    [
        (0.0, None),
        (-5.0, None),
        (float(MAX_ID), None),
        (-float(MAX_ID), None),
        (2.5, "not an integer"),
        (2.0**53, "outside the accepted point numbers, -9007199254740991 to 9007199254740991"),
        (1e30, "outside the accepted point numbers, -9007199254740991 to 9007199254740991"),
    ],
)
def test_id_issue(value, issue):
    """Whole numbers up to 2**53 - 1 in magnitude are ids; negatives are allowed."""
    assert id_issue(value) == issue


def test_coordinate_and_points_issues():
    """Coordinates up to 1e9 m in magnitude, and up to MAX_POINTS points, are accepted."""
    assert coordinate_issue(-1e9) is None and coordinate_issue(1e9) is None
    assert coordinate_issue(1.0000000001e9) == (
        "outside the accepted coordinates, -1e+09 to 1e+09 m"
    )
    assert points_issue(MAX_POINTS) is None
    assert points_issue(MAX_POINTS + 1) == (
        f"{MAX_POINTS + 1} points, more than the {MAX_POINTS} an instance may have"
    )


REFUSED = "must not contain control, format, line-break or unassigned characters"


@pytest.mark.parametrize(
    ("name", "issue"),
    [
        ("dataset1", None),
        ("", None),
        ('A点 "b" \\ c', None),
        ("no\xa0break\u3000spaces", None),
        ("<a href='x'>&amp;</a>", None),  # markup is text: the report escapes it
        ("a\nb", f"{REFUSED}, got '\\n' at 1"),
        ("tab\t", f"{REFUSED}, got '\\t' at 3"),
        ("\x85", f"{REFUSED}, got '\\x85' at 0"),
        ("x\u2028", f"{REFUSED}, got '\\u2028' at 1"),
        ("\ud800", f"{REFUSED}, got '\\ud800' at 0"),
        ("abc\u202etxt.exe", f"{REFUSED}, got '\\u202e' at 3"),
        ("\u2066isolate\u2069", f"{REFUSED}, got '\\u2066' at 0"),
        ("\ufeffbom", f"{REFUSED}, got '\\ufeff' at 0"),
        ("zero\u200dwidth", f"{REFUSED}, got '\\u200d' at 4"),
        ("private\ue000", f"{REFUSED}, got '\\ue000' at 7"),
        ("unassigned\U000e0fff", f"{REFUSED}, got '\\U000e0fff' at 10"),
        (5, "expected a string, got 5"),
    ],
)
def test_name_issue(name, issue):
    """A name holds no control, format (bidirectional, zero-width), line-break, surrogate,
    private-use or unassigned character."""
    assert name_issue(name) == issue


def test_every_bidirectional_control_is_refused_in_a_name():
    """Every character that reorders the text around it (Unicode's Bidi_Control) is refused."""
    controls = [0x61C, 0x200E, 0x200F, *range(0x202A, 0x202F), *range(0x2066, 0x206A)]
    for code in controls:
        assert name_issue(f"a{chr(code)}b") is not None, hex(code)


def test_every_line_break_is_refused_in_a_name():
    """No accepted name is split by str.splitlines, so a header line stays one line."""
    for code in range(0x3000):
        char = chr(code)
        if len(f"a{char}b".splitlines()) > 1:
            assert name_issue(char) is not None, hex(code)


def test_visible_writes_each_refused_character_as_its_escape():
    """A string no rule judged is shown with each refused character as its escape, the rest
    as it is; the result is an accepted name."""
    assert visible("dir/a\u202egpj.csv\n") == "dir/a\\u202egpj.csv\\n"
    assert visible('A点 "b" \\ <c>') == 'A点 "b" \\ <c>'
    assert name_issue(visible("".join(map(chr, range(0x3000))))) is None


def test_derived_name_replaces_the_refused_characters():
    """A file stem becomes a valid name: each refused character is a question mark."""
    assert derived_name("route\n2\x00") == "route?2?"
    assert derived_name("abc\u202etxt") == "abc?txt"
    assert name_issue(derived_name("".join(map(chr, range(0x100))))) is None


BIDI = "report\u202egpj.exe"
"""A name that shows as ``reportexe.jpg``: U+202E reverses the text after it."""


def test_every_constructor_and_reader_refuses_a_name_by_the_one_rule(tmp_path):
    """An instance's name and a zone's are judged by name_issue wherever they enter: the
    constructors raise ValueError naming the field, the readers InstanceError naming the file,
    the line and the field."""
    expected = f"field 'name': {name_issue(BIDI)}"
    points = [(S, 0, 0, 0), (V, 3, 0, 0), (E, 6, 0, 0)]
    with pytest.raises(ValueError) as info:
        make_instance(points, name=BIDI)
    assert str(info.value) == expected
    for shape in (Sphere(9, 9, 9, 1.0), Cylinder(9, 9, 1.0), Box(8, 8, 8, 9, 9, 9)):
        record = {**zone_to_dict(shape), "name": BIDI}
        with pytest.raises(ValueError) as info:
            zone_from_dict(record)
        assert str(info.value) == expected
        with pytest.raises(ValueError) as info:
            type(shape)(**{k: v for k, v in record.items() if k != "shape"})
        assert str(info.value) == expected
    text = own_text(make_instance(points, name="plain"))
    head, _, rest = text.partition("id,")
    path = tmp_path / "bad.csv"
    for line in ('# name = "report\\u202Egpj.exe"', '# zone = {shape = "sphere", x = 9.0, '
                 'y = 9.0, z = 9.0, radius = 1.0, name = "report\\u202Egpj.exe"}'):  # fmt: skip
        bad = head.replace('# name = "plain"\n', "") + f"{line}\nid,{rest}"
        path.write_text(bad, encoding="utf-8")
        with pytest.raises(InstanceError) as info:
            load(path)
        row = 1 + bad.splitlines().index(line)
        assert (info.value.row, info.value.field) == (row, "name")
        assert str(info.value) == f"{path}: row {row}: field 'name': {name_issue(BIDI)}"
    frame = pd.DataFrame({"id": [0, 1], "x": [0, 1], "y": 0, "z": 0, "kind": ["start", "end"]})
    frame["unreliable"] = 0
    with pytest.raises(InstanceError) as info:
        Instance.from_frame(frame, "dataset1", name=BIDI)
    assert info.value.field == "name"
    with pytest.raises(ParameterError, match="name"):
        generate(10, name=BIDI)


@settings(max_examples=300, deadline=None, derandomize=True)
@given(st.text(max_size=30))
@example("no\xa0break")
@example("\u202e")
@example('q"uote \\ #x = {y}')
def test_every_name_a_zone_can_have_reads_back_as_itself(name):
    """A zone's name is refused by the one rule, or written in the own format and read back
    intact."""
    try:
        zone = Sphere(9, 9, 9, 1.0, name=name)
    except ValueError as exc:
        assert str(exc) == f"field 'name': {name_issue(name)}"
        return
    assert name_issue(name) is None
    inst = make_instance([(S, 0, 0, 0), (V, 3, 0, 0), (E, 6, 0, 0)]).with_zones([zone])
    assert parse_own(own_text(inst), "x.csv", {}).zones[0].name == name
