"""Tests of the entry points of reading and writing: the bundled data, every layout through
:func:`load`, the writer, and every bad-input message."""

import os
from dataclasses import replace

import numpy as np
import pytest

from uavplan.model import (
    DATASET_PARAMETERS,
    InstanceError,
    Parameters,
    bundled_names,
    load,
    load_bundled,
    write_instance,
)
from uavplan.model import io as model_io
from uavplan.model.own_format import own_text

from helpers import FIXTURES

TINY = "0,0,0,0,-1,0\n1,5000,0,0,1,1\n2,9000,0,0,2,0\n"


def same(a, b):
    """Assert that two instances hold the same points, flags and parameters."""
    np.testing.assert_array_equal(a.ids, b.ids)
    np.testing.assert_array_equal(a.coords, b.coords)
    np.testing.assert_array_equal(a.kinds, b.kinds)
    np.testing.assert_array_equal(a.unreliable, b.unreliable)
    assert a.params == b.params


def test_bundled_instances():
    """Both data sets are bundled with their published parameters and sizes."""
    assert bundled_names() == ["dataset1", "dataset2"]
    for name, n, unreliable in (("dataset1", 613, 148), ("dataset2", 327, 82)):
        inst = load(name)
        assert (inst.name, inst.n, int(inst.unreliable.sum())) == (name, n, unreliable)
        assert inst.params == DATASET_PARAMETERS[name]
        assert inst.ids[inst.start] == 0 and inst.ids[inst.end] == n - 1


@pytest.mark.parametrize("name", ["dataset1", "dataset2"])
@pytest.mark.parametrize("layout", [".xlsx", "_contest.csv"])
def test_contest_layouts_equal_the_bundled_data(name, layout):
    """The official XLSX and the contest CSV read to exactly the bundled doubles."""
    same(load(FIXTURES / f"{name}{layout}", params=name), load(name))


def test_own_format_round_trip(tmp_path):
    """Writing and reading the own format returns the same instance."""
    inst = load("dataset2", theta=19.5)
    target = tmp_path / "copy.csv"
    write_instance(inst, target)
    back = load(target)
    same(inst, back)
    assert back.name == "dataset2" and back.params.theta == 19.5
    assert [p.name for p in tmp_path.iterdir()] == ["copy.csv"]
    umask = os.umask(0)
    os.umask(umask)
    assert target.stat().st_mode & 0o777 == 0o666 & ~umask


def test_overrides_replace_single_parameters(tmp_path):
    """Individual values override a file's or a named set's parameters."""
    assert load("dataset1", theta=25).params.theta == 25
    path = tmp_path / "tiny.csv"
    path.write_text(TINY)
    inst = load(path, params="dataset2", delta=0.002)
    assert inst.params.delta == 0.002 and inst.params.alpha1 == 20
    assert inst.unreliable.tolist() == [False, True, False]


OWN_HEADER = (
    '# name = "t"\n# alpha1 = 25\n# alpha2 = 15\n# beta1 = 20\n# beta2 = 25\n# theta = 30\n'
    "# delta = 0.001\nid,x,y,z,kind,unreliable\n"
)
OWN_ROWS = "0,0,0,0,start,0\n1,5000,0,0,vertical,0\n2,9000,0,0,end,0\n"

# (file text, extra load arguments, message the error must contain)
BAD = {
    "columns": (
        TINY.replace("1,5000,0,0,1,1", "1,5000,0,0,1"),
        {},
        "row 2: field 'columns': expected 6 columns, found 5",
    ),
    "not-a-number": (TINY.replace("5000", "abc"), {}, "row 2: field 'x': not a number: 'abc'"),
    "nan": (TINY.replace("1,5000,0,0", "1,5000,nan,0"), {}, "row 2: field 'y': must be finite"),
    "inf": (TINY.replace("1,5000,0,0", "1,5000,0,inf"), {}, "row 2: field 'z': must be finite"),
    "id": (TINY.replace("1,5000", "1.5,5000"), {}, "row 2: field 'id': not an integer: '1.5'"),
    "duplicate": (
        TINY.replace("2,9000", "1,9000"),
        {},
        "row 3: field 'id': duplicate point number 1 (first on row 2)",
    ),
    "no-end": (
        TINY.replace("0,2,0", "0,0,0"),
        {},
        "field 'kind': expected exactly one end point, found 0",
    ),
    "two-starts": (
        TINY.replace("0,2,0", "0,-1,0"),
        {},
        "row 3: field 'kind': expected exactly one start point, found 2 (rows 1, 3)",
    ),
    "kind": (TINY.replace("0,0,1,1", "0,0,7,1"), {}, "row 2: field 'kind': unknown kind code '7'"),
    "flag": (
        TINY.replace("0,0,1,1", "0,0,1,2"),
        {},
        "row 2: field 'unreliable': unknown flag code '2'",
    ),
    "no-params": (
        TINY,
        {"params": None},
        "field 'parameters': a contest file carries no parameters",
    ),
    "delta": (
        OWN_HEADER.replace("delta = 0.001", "delta = 0") + OWN_ROWS,
        {"params": None},
        "row 7: field 'delta': must be positive",
    ),
    "theta": (TINY, {"theta": -1.0}, "field 'theta': must be positive"),
    "id-1e30": (
        TINY.replace("1,5000", "1e30,5000"),
        {},
        "row 2: field 'id': outside the accepted point numbers, "
        "-9007199254740991 to 9007199254740991: '1e30'",
    ),
    "id-20-digits": (
        TINY.replace("1,5000", "99999999999999999999,5000"),
        {},
        "row 2: field 'id': outside the accepted point numbers",
    ),
    "coordinate-1e200": (
        TINY.replace("1,5000,0,0", "1,5000,1e200,0"),
        {},
        "row 2: field 'y': outside the accepted coordinates, -1e+09 to 1e+09 m: '1e200'",
    ),
    "theta-range": (TINY, {"theta": 1e7}, "field 'theta': must be at most 1e+06 units"),
    "own-duplicate-key": (
        OWN_HEADER.replace("# theta = 30\n", "# theta = 30\n# theta = 31\n") + OWN_ROWS,
        {"params": None},
        "row 7: field 'theta': duplicate header key 'theta' (first on line 6)",
    ),
    "own-name-table": (
        OWN_HEADER.replace('"t"', "{a=1}") + OWN_ROWS,
        {"params": None},
        "row 1: field 'name': expected a string, got {'a': 1}",
    ),
    "own-name-newline": (
        OWN_HEADER.replace('"t"', '"t\\nu"') + OWN_ROWS,
        {"params": None},
        "row 1: field 'name': must not contain control, format, line-break or unassigned "
        "characters",
    ),
    "own-kind": (
        OWN_HEADER + OWN_ROWS.replace("vertical", "diagonal"),
        {"params": None},
        "row 10: field 'kind': unknown kind 'diagonal'",
    ),
    "own-header": (
        OWN_HEADER.replace("unreliable", "flag") + OWN_ROWS,
        {"params": None},
        "row 8: field 'header': expected the header id,x,y,z,kind,unreliable",
    ),
    "own-missing": (
        OWN_HEADER.replace("# theta = 30\n", "") + OWN_ROWS,
        {"params": None},
        "field 'theta': missing from the header block",
    ),
}


@pytest.mark.parametrize("case", sorted(BAD))
def test_bad_input_names_file_row_and_field(case, tmp_path):
    """Each bad input raises InstanceError with a one-line message naming file, row, field."""
    text, kwargs, message = BAD[case]
    path = tmp_path / f"{case}.csv"
    path.write_text(text)
    kwargs = {"params": "dataset1", **kwargs}
    with pytest.raises(InstanceError) as info:
        load(path, **kwargs)
    assert str(info.value).startswith(str(path) + ": ")
    assert message in str(info.value)
    assert "\n" not in str(info.value)


def test_missing_source():
    """An unknown name or missing file says which bundled names exist."""
    with pytest.raises(InstanceError, match="no such file or bundled instance"):
        load("dataset9")


def test_a_directory_is_not_an_instance(tmp_path):
    """A directory given as the instance is reported as one, not as a missing file."""
    with pytest.raises(InstanceError) as info:
        load(tmp_path, params="dataset1")
    assert str(info.value) == f"{tmp_path}: is a directory, not an instance file"


def test_a_fifo_is_refused_without_being_opened(tmp_path):
    """A FIFO is reported as not a regular file; the load returns at once (no writer needed)."""
    fifo = tmp_path / "pipe.csv"
    os.mkfifo(fifo)
    with pytest.raises(InstanceError) as info:
        load(fifo, params="dataset1")
    assert str(info.value) == (
        f"{fifo}: is not a regular file (a FIFO, socket or device), so it is not read"
    )


def test_a_bundled_name_still_wins_over_a_directory_of_that_name(tmp_path, monkeypatch):
    """A folder named like a bundled instance does not hide the bundled instance."""
    monkeypatch.chdir(tmp_path)
    (tmp_path / "dataset2").mkdir()
    assert load("dataset2").n == 327


def test_parameters_that_cut_a_from_b_load(tmp_path):
    """Limits that leave no chain of legs from A to B are valid data: the instance loads."""
    path = tmp_path / "tiny.csv"
    path.write_text(TINY)
    inst = load(path, params="dataset1", theta=3.0)
    assert inst.n == 3 and inst.params.theta == 3.0
    assert load("dataset1", delta=100).params.delta == 100


def test_a_file_of_more_points_than_the_maximum_is_refused(tmp_path, monkeypatch):
    """A file with more than MAX_POINTS points is refused on the first row beyond it."""
    import uavplan.model.accepted_input as accepted

    monkeypatch.setattr(accepted, "MAX_POINTS", 2)
    path = tmp_path / "tiny.csv"
    path.write_text(TINY)
    with pytest.raises(InstanceError) as info:
        load(path, params="dataset1")
    assert str(info.value) == (
        f"{path}: row 3: this point makes 3 points, more than the 2 an instance may have"
    )


def test_unusual_names_round_trip_through_a_file(tmp_path):
    """Quotes, backslashes, non-ASCII text and spaces in a name are written and read back."""
    name = "\u3000A点\xa0 \"b\" \\ c 'd' #e = f"
    inst = load("dataset2", theta=19.5)
    inst = type(inst)(inst.ids, inst.coords, inst.kinds, inst.unreliable, inst.params, name)
    write_instance(inst, tmp_path / "n.csv")
    back = load(tmp_path / "n.csv")
    same(inst, back)
    assert back.name == name


def test_a_file_name_with_a_line_break_is_escaped_in_the_message(tmp_path):
    """The message stays one line even when the file's own name holds a line break."""
    path = tmp_path / "two\nlines.csv"
    path.write_text(TINY.replace("5000", "abc"))
    with pytest.raises(InstanceError) as info:
        load(path, params="dataset1")
    assert "\n" not in str(info.value) and "two\\nlines.csv: row 2: field 'x'" in str(info.value)


def test_damaged_workbook(tmp_path):
    """A file named .xlsx that is not a workbook is reported, not crashed on."""
    path = tmp_path / "bad.xlsx"
    path.write_text("not a workbook")
    with pytest.raises(InstanceError, match="not a readable .xlsx workbook"):
        load(path, params="dataset1")


def test_a_named_set_replaces_a_files_parameters(tmp_path):
    """--params on an own file or bundled name swaps in that set; overrides still apply."""
    inst = load("dataset2", params="dataset1", theta=28)
    assert inst.n == 327 and inst.params == replace(DATASET_PARAMETERS["dataset1"], theta=28)


@pytest.mark.parametrize(
    ("content", "message"),
    [
        (b"", "expected at least two points, found 0"),
        (b"\xff\xfe\x00", "not a UTF-8 text file"),
        (b"0," + b"9" * 200_000 + b"\n", "not a readable CSV file"),
    ],
)
def test_unreadable_files(content, message, tmp_path):
    """Empty, binary or malformed CSV files give one-line errors, not tracebacks."""
    path = tmp_path / "f.csv"
    path.write_bytes(content)
    with pytest.raises(InstanceError, match=message):
        load(path, params="dataset1")


def test_the_public_names_of_io():
    """uavplan.model.io keeps its public names after the split into format modules."""
    for name in ("load", "bundled_names", "load_bundled", "write_instance", "InstanceError"):
        assert callable(getattr(model_io, name)), name
    assert model_io.REQUIRED_PARAMETERS == ["alpha1", "alpha2", "beta1", "beta2", "theta", "delta"]
    assert model_io.OWN_HEADER == ["id", "x", "y", "z", "kind", "unreliable"]
    assert model_io.PARAMETER_NAMES[-3:] == ["turning_radius", "success_probability", "failure_cap"]
    assert set(model_io.__all__) <= set(dir(model_io))


def test_load_bundled_by_name():
    """load_bundled reads a bundled name under its own or given parameters, refuses others."""
    assert load_bundled("dataset2").params == DATASET_PARAMETERS["dataset2"]
    p = Parameters(alpha1=30, alpha2=30, beta1=30, beta2=30, theta=30, delta=0.001)
    assert load_bundled("dataset2", p, theta=29).params == replace(p, theta=29)
    with pytest.raises(InstanceError) as info:
        load_bundled("dataset3")
    assert str(info.value) == (
        "dataset3: no bundled instance of that name (bundled: dataset1, dataset2)"
    )


def test_an_unknown_parameter_set_is_named():
    """params must be a Parameters object or a data set's name."""
    with pytest.raises(InstanceError) as info:
        load("dataset1", params="dataset7")
    assert str(info.value) == (
        "dataset1: field 'params': unknown parameter set 'dataset7' (known: dataset1, dataset2)"
    )


def test_an_unknown_override_is_named():
    """A keyword that is no parameter is refused, naming it."""
    with pytest.raises(InstanceError, match="field 'gamma': unknown parameter 'gamma'"):
        load("dataset1", gamma=3.0)


def test_an_existing_file_wins_over_a_bundled_name(tmp_path, monkeypatch):
    """A file called like a bundled instance is read as the file."""
    monkeypatch.chdir(tmp_path)
    (tmp_path / "dataset1").write_text(TINY)
    inst = load("dataset1", params="dataset2")
    assert inst.n == 3 and inst.name == "dataset1"


def test_a_contest_csv_with_every_parameter_given_needs_no_set(tmp_path):
    """All six limits and rates as keywords stand in for a parameter set."""
    path = tmp_path / "tiny.csv"
    path.write_text(TINY)
    inst = load(path, alpha1=9, alpha2=9, beta1=9, beta2=9, theta=9.5, delta=0.001)
    assert inst.params.theta == 9.5 and inst.name == "tiny"


@pytest.mark.parametrize("layout", ["own", "own bytes with a BOM", "_contest.csv", ".xlsx"])
def test_loads_reads_every_layout_from_its_contents(layout):
    """loads reads the own CSV (text or bytes, a BOM skipped), the contest CSV and the bytes
    of a workbook to the instance load reads from the file."""
    want = load("dataset2")
    if layout == "own":
        got = model_io.loads(own_text(want))
    elif layout == "own bytes with a BOM":
        got = model_io.loads(b"\xef\xbb\xbf" + own_text(want).encode())
    else:
        got = model_io.loads((FIXTURES / f"dataset2{layout}").read_bytes(), params="dataset2")
    same(got, want)


def test_loads_names_its_label_in_every_error():
    """An error of loads names the label, standard input by default; a contest file's
    instance is named after it."""
    assert model_io.STDIN == "standard input"
    with pytest.raises(InstanceError, match=r"^standard input: not a UTF-8 text file"):
        model_io.loads(b"\xff\xfe\x00", params="dataset1")
    with pytest.raises(InstanceError, match=r"^standard input: not a readable \.xlsx workbook"):
        model_io.loads(b"PK\x03\x04 truncated", params="dataset1")
    with pytest.raises(InstanceError, match=r"^pasted: row 1: field 'kind'"):
        model_io.loads("0,0,0,0,7,0\n", "pasted", params="dataset1")
    assert model_io.loads(TINY, params="dataset1").name == "standard input"
    assert model_io.loads(TINY, "piped.csv", params="dataset1").name == "piped"
