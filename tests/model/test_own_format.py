"""Tests of the project's own CSV format: the exact text written, reading it back, and the
header block's messages."""

import pytest
from hypothesis import example, given, settings
from hypothesis import strategies as st

from uavplan.model import InstanceError, Parameters
from uavplan.model.own_format import is_own, own_text, parse_own

from helpers import E, S, V, make_instance

PRM = Parameters(alpha1=25, alpha2=15, beta1=20, beta2=25, theta=30, delta=0.001)
TEXT = """# uavplan instance: errors in units, delta in units per metre, lengths in metres
# name = "a \\"b\\" \\\\ c"
# alpha1 = 25.0
# alpha2 = 15.0
# beta1 = 20.0
# beta2 = 25.0
# theta = 30.0
# delta = 0.001
# turning_radius = 200.0
# success_probability = 0.8
# failure_cap = 5.0
id,x,y,z,kind,unreliable
0,0.0,0.1,0.0,start,0
1,5000.0,1e-05,7.25,vertical,1
2,9000.0,0.0,0.0,end,0
"""


def tiny():
    """Three points, one unreliable, with a name that needs escaping."""
    points = [(S, 0, 0.1, 0), (V, 5000, 1e-5, 7.25), (E, 9000, 0, 0)]
    return make_instance(points, PRM, unreliable=[0, 1, 0], name='a "b" \\ c')


def test_the_written_text():
    """The own format's text: a TOML header block by repr, then shortest-repr coordinates."""
    assert own_text(tiny()) == TEXT


def test_reading_the_text_back():
    """parse_own gives back the same points, flags, parameters and name, to the bit."""
    inst, back = tiny(), parse_own(TEXT, "x.csv", {})
    assert back.coords.tolist() == inst.coords.tolist() and back.name == inst.name
    assert back.kinds.tolist() == inst.kinds.tolist()
    assert back.unreliable.tolist() == inst.unreliable.tolist() and back.params == PRM


def test_comments_blank_rows_and_the_file_stem():
    """Comment lines and blank rows are skipped; without a name the file's stem is used."""
    text = TEXT.replace('# name = "a \\"b\\" \\\\ c"\n', "# just a comment\n") + "\n,,\n"
    assert parse_own(text, "some/dir/route.csv", {}).name == "route"


def test_a_base_and_overrides_replace_the_header_parameters():
    """A given parameter set replaces the header's values; overrides replace single ones."""
    base = Parameters(alpha1=9, alpha2=9, beta1=9, beta2=9, theta=9, delta=0.002)
    assert parse_own(TEXT, "x.csv", {}, base).params == base
    assert parse_own(TEXT, "x.csv", {"theta": 29.0}).params.theta == 29.0


def test_overrides_can_supply_a_missing_header_value():
    """A value missing from the header block may come from the overrides."""
    text = TEXT.replace("# theta = 30.0\n", "")
    assert parse_own(text, "x.csv", {"theta": 28.0}).params.theta == 28.0


@pytest.mark.parametrize(
    ("old", "new", "expected"),
    [
        ("# alpha1 = 25.0", "# alpha1 = = 25", "x.csv: row 3: field 'parameters': bad header line"),
        ("# alpha1 = 25.0", "# gamma = 1", "x.csv: row 3: field 'gamma': unknown header key"),
        ("# delta = 0.001", "# delta = -1", "x.csv: row 8: field 'delta': must be positive"),
        ("id,x,y", "id,x,w", "x.csv: row 12: field 'header': expected the header"),
        ("# theta = 30.0\n", "", "x.csv: row 11: field 'theta': missing from the header block"),
        ("1,5000.0,1e-05", "1,5000.0", "x.csv: row 14: field 'columns': expected 6 columns"),
        ("vertical,1", "diagonal,1", "x.csv: row 14: field 'kind': unknown kind 'diagonal'"),
        ("vertical,1", "vertical,x", "x.csv: row 14: field 'unreliable': unknown flag code"),
        (
            "# delta = 0.001\n",
            "# delta = 0.001\n# theta = 29.0\n",
            "x.csv: row 9: field 'theta': duplicate header key 'theta' (first on line 7)",
        ),
        (
            '# name = "a \\"b\\" \\\\ c"',
            "# name = {a=1}",
            "x.csv: row 2: field 'name': expected a string, got {'a': 1}",
        ),
        (
            '# name = "a \\"b\\" \\\\ c"',
            '# name = "a\\nb"',
            "x.csv: row 2: field 'name': must not contain control, format, line-break or "
            "unassigned characters, got '\\n' at 1",
        ),
        (
            '# name = "a \\"b\\" \\\\ c"',
            '# name = "a\\u2028b"',
            "x.csv: row 2: field 'name': must not contain control, format, line-break or "
            "unassigned characters, got '\\u2028' at 1",
        ),
        (
            '# name = "a \\"b\\" \\\\ c"',
            '# name = "abc\\u202Etxt.exe"',
            "x.csv: row 2: field 'name': must not contain control, format, line-break or "
            "unassigned characters, got '\\u202e' at 3",
        ),
        ("1,5000.0,1e-05", "1,1e200,1e-05", "x.csv: row 14: field 'x': outside the accepted"),
        ("1,5000.0,1e-05", "1e30,5000.0,1e-05", "x.csv: row 14: field 'id': outside the accepted"),
    ],
)
def test_bad_own_files_name_the_line_and_field(old, new, expected):
    """Every problem of an own file names its 1-based line and the field at fault."""
    with pytest.raises(InstanceError) as info:
        parse_own(TEXT.replace(old, new), "x.csv", {})
    assert str(info.value).startswith(expected)


@pytest.mark.parametrize(
    ("text", "own"),
    [
        (TEXT, True),
        ("\n\n  ID,x,y,z,kind,unreliable\n", True),
        ("0,0,0,0,-1,0\n", False),
        ("", False),
    ],
)
def test_is_own(text, own):
    """A text is in the own format iff its first non-blank line is a # line or the header."""
    assert is_own(text) is own


@settings(max_examples=300, deadline=None, derandomize=True)
@given(st.text(max_size=30))
@example("\u2028")
@example("\x85")
@example('A点 "b" \\ c \'')
@example("\u202e")
def test_every_name_an_instance_can_have_reads_back_as_itself(name):
    """A name is either refused when the instance is built, or written and read back intact."""
    try:
        inst = make_instance([(S, 0, 0, 0), (E, 9, 0, 0)], PRM, name=name)
    except ValueError as exc:
        assert str(exc).startswith("field 'name': must not contain control, format")
        return
    assert parse_own(own_text(inst), "x.csv", {}).name == name


def test_the_file_stem_of_an_unnamed_file_is_made_a_valid_name():
    """Without a name, a file stem holding a line break gives a name with ? in its place."""
    text = TEXT.replace('# name = "a \\"b\\" \\\\ c"\n', "")
    assert parse_own(text, "dir/two\nlines.csv", {}).name == "two?lines"
