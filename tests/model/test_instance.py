"""Tests of the immutable instance: validation at construction, lookups, and what it caches."""

import doctest

import numpy as np
import pytest

from uavplan.model import Instance, Kind, Parameters, load

from helpers import E, H, S, V, make_instance


def test_arrays_are_read_only():
    """An instance cannot be changed after construction."""
    inst = make_instance([(S, 0, 0, 0), (V, 5, 0, 0), (E, 9, 0, 0)])
    with pytest.raises(ValueError):
        inst.coords[0, 0] = 1.0
    with pytest.raises(AttributeError):
        inst.name = "other"


def test_start_end_and_lookup():
    """Start, end and id lookup refer to the right rows."""
    inst = make_instance([(V, 5, 0, 0), (S, 0, 0, 0), (E, 9, 0, 0), (H, 3, 3, 0)])
    assert (inst.start, inst.end) == (1, 2)
    assert inst.kind(3) is Kind.HORIZONTAL
    assert inst.row_of(3) == 3 and inst.has_id(2) and not inst.has_id(7)


def test_ids_need_not_be_rows():
    """Point numbers are looked up, not assumed to be positions; an unknown one is a KeyError."""
    inst = Instance(
        np.array([10, 30, 20]),
        np.array([[0, 0, 0], [5, 0, 0], [9, 0, 0]]),
        np.array([-1, 1, 2]),
        np.zeros(3, dtype=bool),
        Parameters(1, 1, 1, 1, 1, 1),
    )
    assert inst.row_of(20) == 2 and inst.ids_of([2, 0, 1]) == [20, 10, 30]
    with pytest.raises(KeyError):
        inst.row_of(2)


def test_the_arrays_are_copied_and_typed():
    """The constructor keeps its own int64 / float / int8 / bool copies of the arrays."""
    coords = np.array([[0, 0, 0], [5, 0, 0], [9, 0, 0]])
    flags = np.array([0, 1, 0])
    inst = Instance(np.arange(3), coords, [-1, 1, 2], flags, Parameters(1, 1, 1, 1, 1, 1))
    coords[1, 0] = 99
    assert inst.coords[1, 0] == 5.0
    dtypes = (inst.ids.dtype, inst.coords.dtype, inst.kinds.dtype, inst.unreliable.dtype)
    assert dtypes == (np.int64, np.float64, np.int8, np.bool_)
    assert inst.unreliable.tolist() == [False, True, False]


@pytest.mark.parametrize(
    ("change", "message"),
    [
        (dict(coords=np.array([[0, 0, 0], [np.nan, 0, 0], [9, 0, 0]])), "row 1: field 'coords'"),
        (dict(coords=np.zeros((3, 2))), r"field 'coords': expected shape \(3, 3\)"),
        (dict(ids=np.array([0, 0, 2])), "row 1: field 'id': duplicate"),
        (dict(ids=np.array([0.0, 1.0, 2.0])), "field 'ids': point numbers must be integers"),
        (dict(ids=np.array([0])), "field 'ids': expected a 1-D array of at least two"),
        (dict(kinds=np.array([-1, 1, 1])), "exactly one end"),
        (dict(kinds=np.array([-1, 5, 2])), "row 1: field 'kind': unknown kind code"),
        (dict(kinds=np.array([-1, 2])), r"field 'kinds': expected shape \(3,\)"),
        (dict(unreliable=np.array([0, 3, 0])), "row 1: field 'unreliable'"),
        (dict(params={"alpha1": 1}), "field 'params': expected a Parameters object"),
        (dict(ids=np.array([0, 2**53, 2])), "row 1: field 'id': point number 9007199254740992"),
        (
            dict(ids=np.array([0, 2**64 - 1, 2], dtype=np.uint64)),
            "row 1: field 'id': point number 18446744073709551615 is outside",
        ),
        (
            dict(coords=np.array([[0, 0, 0], [5, 0, -1e200], [9, 0, 0]])),
            r"row 1: field 'coords': coordinate -1e\+200 is outside the accepted coordinates",
        ),
        (dict(name="two\nlines"), r"field 'name': must not contain control, format, line-break"),
        (dict(name=None), "field 'name': expected a string, got None"),
    ],
)
def test_constructor_rejects_bad_arrays(change, message):
    """Each malformed array is rejected with a message naming its field and row."""
    base = dict(
        ids=np.arange(3),
        coords=np.array([[0, 0, 0], [5, 0, 0], [9, 0, 0]]),
        kinds=np.array([-1, 1, 2]),
        unreliable=np.zeros(3, dtype=bool),
        params=Parameters(1, 1, 1, 1, 1, 1),
    )
    with pytest.raises(ValueError, match=message):
        Instance(**{**base, **change})


def test_with_params_keeps_the_points():
    """with_params gives the same points, flags and name under other parameters."""
    inst = make_instance([(S, 0, 0, 0), (V, 5, 0, 0), (E, 9, 0, 0)], unreliable=[0, 1, 0])
    other = inst.with_params(Parameters(2, 2, 2, 2, 2, 0.5))
    np.testing.assert_array_equal(other.coords, inst.coords)
    assert other.unreliable.tolist() == [False, True, False] and other.name == inst.name
    assert other.params.delta == 0.5 and inst.params.delta == 1.0


def test_rule_and_arcs_are_built_on_first_use_and_kept():
    """Neither is built at construction; each is built once, for that instance's parameters."""
    inst = make_instance([(S, 0, 0, 0), (V, 5, 0, 0), (E, 9, 0, 0)])
    assert "rule" not in vars(inst) and "arcs" not in vars(inst)
    assert inst.arcs is inst.arcs and inst.rule is inst.rule
    tighter = inst.with_params(Parameters(4, 4, 4, 4, 4.5, 1))
    assert inst.arcs.count == 3 and tighter.arcs.count == 1  # only V -> B (4 < 4.5)


def test_repr_counts_the_kinds():
    """The repr names the instance and counts its points by kind and flag."""
    inst = make_instance(
        [(S, 0, 0, 0), (V, 5, 0, 0), (H, 6, 0, 0), (V, 7, 0, 0), (E, 9, 0, 0)],
        unreliable=[0, 1, 0, 0, 0],
        name="r",
    )
    assert repr(inst) == "Instance(name='r', n=5, vertical=2, horizontal=1, unreliable=1)"


def test_the_extreme_accepted_ids_and_coordinates():
    """Ids of magnitude 2**53 - 1 and coordinates of magnitude 1e9 m are accepted as they are."""
    inst = Instance(
        np.array([-(2**53 - 1), 0, 2**53 - 1]),
        np.array([[-1e9, 0, 0], [0, 1e9, 0], [1e9, 0, -1e9]]),
        np.array([-1, 1, 2]),
        np.zeros(3, dtype=bool),
        Parameters(1, 1, 1, 1, 1, 1),
    )
    assert inst.ids.tolist() == [-(2**53 - 1), 0, 2**53 - 1] and abs(inst.coords).max() == 1e9


def test_more_points_than_the_maximum_are_refused(monkeypatch):
    """An instance of more than MAX_POINTS points is refused, naming the count and the maximum."""
    import uavplan.model.accepted_input as accepted

    monkeypatch.setattr(accepted, "MAX_POINTS", 3)
    with pytest.raises(ValueError, match="field 'ids': 4 points, more than the 3 an instance"):
        make_instance([(S, 0, 0, 0), (V, 1, 0, 0), (H, 2, 0, 0), (E, 3, 0, 0)])
    assert make_instance([(S, 0, 0, 0), (V, 1, 0, 0), (E, 3, 0, 0)]).n == 3


def test_two_loads_of_one_file_are_equal_and_hash_alike():
    """Loading data set 1 twice gives equal instances with equal hashes, usable as one key."""
    a, b = load("dataset1"), load("dataset1")
    assert a is not b and a == b and not (a != b)
    assert hash(a) == hash(b) and {a: "x"}[b] == "x"
    assert a != load("dataset2")


def _fields(inst):
    """Copies of the instance's arrays, with its parameters and name."""
    arrays = [a.copy() for a in (inst.ids, inst.coords, inst.kinds, inst.unreliable)]
    return [*arrays, inst.params, inst.name]


@pytest.mark.parametrize("what", ["coordinate", "kind", "flag", "id", "parameter", "name"])
def test_any_changed_field_makes_them_unequal(what):
    """One changed coordinate (by an ulp), kind, flag, id, parameter or name breaks equality."""
    inst = make_instance([(S, 0, 0, 0), (V, 5, 0, 0), (H, 6, 0, 0), (E, 9, 0, 0)])
    assert Instance(*_fields(inst)) == inst
    ids, coords, kinds, flags, params, name = _fields(inst)
    if what == "coordinate":
        coords[1, 0] = np.nextafter(coords[1, 0], np.inf)
    elif what == "kind":
        kinds[1], kinds[2] = kinds[2], kinds[1]
    elif what == "flag":
        flags[1] = True
    elif what == "id":
        ids[2] = 7
    elif what == "parameter":
        params = Parameters(10, 10, 10, 10, 10, 0.5)
    else:
        name = "other"
    other = Instance(ids, coords, kinds, flags, params, name)
    assert other != inst and inst != other


def test_signed_zeros_are_equal_and_hash_alike():
    """A coordinate of -0.0 equals 0.0, as numpy compares them, and the hashes agree."""
    plus = make_instance([(S, 0.0, 0, 0), (V, 5, 0, 0), (E, 9, 0, 0)])
    minus = make_instance([(S, -0.0, 0, 0), (V, 5, 0, 0), (E, 9, 0, 0)])
    assert plus == minus and hash(plus) == hash(minus)


def test_an_instance_equals_no_other_type():
    """Comparing with something that is not an Instance is False, not an error."""
    inst = make_instance([(S, 0, 0, 0), (V, 5, 0, 0), (E, 9, 0, 0)])
    assert inst != "tiny" and inst != 3 and inst != [inst]


def test_the_frame_methods_examples_run():
    """The Examples of from_frame and to_frame run as written."""
    for method in (Instance.from_frame, Instance.to_frame):
        finder = doctest.DocTestFinder()
        runner = doctest.DocTestRunner()
        for test in finder.find(method, method.__qualname__, globs={}):
            runner.run(test)
        assert runner.failures == 0 and runner.tries > 0
