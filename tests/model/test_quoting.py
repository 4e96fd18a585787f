"""Tests of how error messages quote input: a bounded repr, whatever the value."""

import pytest

from uavplan.model.quoting import QUOTED, cut, quote


@pytest.mark.parametrize(
    "value",
    [
        "x" * 2_000_000,
        "é\n" * 1_000_000,
        list(range(1_000_000)),
        {str(i): i for i in range(100_000)},
        10**4000,
        [[[[[[[[1]]]]]]]],
        b"\x00" * 1_000_000,
    ],
    ids=["2 MB string", "escaped text", "long list", "big dict", "huge int", "deep", "bytes"],
)
def test_a_quoted_value_is_at_most_the_limit(value):
    """Every kind of value is quoted in at most :data:`QUOTED` characters."""
    assert 0 < len(quote(value)) <= QUOTED


def test_a_short_value_is_its_repr():
    """A value that fits is quoted exactly as ``repr`` writes it."""
    for value in ("20", 1.5, None, [16, 8], {"a": 1}, "a\nb"):
        assert quote(value) == repr(value)


def test_cut_keeps_the_start():
    """A long text keeps its first characters and ends in an ellipsis."""
    assert cut("abcdef", 5) == "ab..." and cut("abc", 5) == "abc"
