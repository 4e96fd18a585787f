"""Tests of the declarations of accepted values: one object refuses and describes."""

import math

import pytest

from uavplan.solvers.pipeline.accepts import (
    Callback,
    InstanceOf,
    Interval,
    Numbers,
    OneOf,
    Paths,
    did_you_mean,
)
from uavplan.solvers.pipeline.options import OPTIONS

DESCRIBED = [
    (Interval(False, 0.0, open_low=True), "x > 0"),
    (Interval(True, 1), "x ≥ 1"),
    (Interval(False, 0.0, 1.0, open_low=True, open_high=True), "0 < x < 1"),
    (Interval(True, 3, 1_000_000), "3 ≤ x ≤ 1000000"),
    (Interval(False, high=2.5, open_high=True), "x < 2.5"),
    (Interval(False), "any finite number"),
    (OneOf(("a", "b")), "a, b"),
    (Callback("message", "str"), "a function f(message: str)"),
    (InstanceOf("Turning"), "a Turning object"),
    (Numbers(("q1", "q2"), Interval(False, 0.0), "two"), "(q1, q2), each x ≥ 0"),
]


@pytest.mark.parametrize(("declared", "words"), DESCRIBED)
def test_each_declaration_says_what_it_accepts(declared, words):
    """The docs' words of a declaration are its range, choices or shape."""
    assert declared.values() == words


@pytest.mark.parametrize(
    ("declared", "inside", "outside"),
    [
        (Interval(False, 0.0, open_low=True), [1e-300, 5.0], [0.0, -1, math.inf, True, "1"]),
        (Interval(True, 3, 10), [3, 10], [2, 11, 3.0, True]),
        (Interval(False, 0.0, 1.0, open_low=True, open_high=True), [0.5], [0.0, 1.0]),
        (OneOf(("a", "b")), ["a", "b"], ["c", None, ["a"]]),
        (Callback("x", "int"), [print], [3]),
        (Paths(), [[[0, 1]], ()], ["01", [0, 1], [[0, 1.5]]]),
        (Numbers(("q1", "q2"), Interval(False, 0.0), "two"), [(0, 1.5)], [(1,), (1, -1)]),
    ],
)
def test_the_same_declaration_accepts_and_refuses(declared, inside, outside):
    """What a declaration describes is what it accepts: values inside pass, others are
    refused with a reason."""
    for value in inside:
        assert declared(value) is None, value
    for value in outside:
        assert declared(value), value


def test_a_misspelt_choice_is_refused_with_the_closest():
    """OneOf's refusal of a near miss names the closest choice; of a far one, none."""
    backends = OPTIONS["backend"].check
    assert backends("higs").endswith("got 'higs'; did you mean 'highs'?")
    assert "did you mean" not in backends("gurobi")
    assert did_you_mean(3, ["a"]) == "" and did_you_mean("b", []) == ""


def test_every_option_declares_its_values_in_words():
    """Every option of solve says what it accepts (no option is left to 'see its check')."""
    for option in OPTIONS.values():
        assert option.check.values() and option.check.annotation, option.name
