"""Tests of the strict-JSON rule: non-finite floats as null, and the side table that puts them
back."""

import doctest
import json
import math

import numpy as np
import pytest

from uavplan.model import strict_json
from uavplan.model.strict_json import dumps, finite, restore_non_finite, split_non_finite

NESTED = {
    "a": math.inf,
    "b": [1.5, -math.inf, {"c": math.nan}],
    "d": (2, "x", (math.inf,)),
    "e/f~g": np.float64(-np.inf),
    "h": np.int64(7),
}


def test_every_non_finite_float_however_nested_is_null():
    """inf, -inf and NaN (numpy's too) become None at any depth; tuples become lists."""
    assert finite(NESTED) == {
        "a": None,
        "b": [1.5, None, {"c": None}],
        "d": [2, "x", [None]],
        "e/f~g": None,
        "h": 7,
    }
    assert type(finite(NESTED)["h"]) is int


def test_dumps_is_strict_json():
    """dumps writes no NaN or Infinity, so a strict reader accepts it."""
    text = dumps(NESTED)
    assert "Infinity" not in text and "NaN" not in text
    json.loads(text, parse_constant=lambda name: pytest.fail(f"non-strict constant {name}"))


def test_the_side_table_names_each_value_by_its_json_pointer():
    """Each nulled value is listed by its RFC 6901 pointer, ~ and / escaped, in document order."""
    _, table = split_non_finite(NESTED)
    assert table == {
        "/a": "inf",
        "/b/1": "-inf",
        "/b/2/c": "nan",
        "/d/2/0": "inf",
        "/e~1f~0g": "-inf",
    }


def test_restoring_the_table_gives_back_every_value():
    """Through JSON text and back, each non-finite value returns where it was (NaN as math.nan)."""
    data, table = split_non_finite(NESTED)
    back = restore_non_finite(json.loads(json.dumps(data)), json.loads(json.dumps(table)))
    assert back["a"] == math.inf and back["b"][1] == -math.inf and back["b"][2]["c"] is math.nan
    assert back["d"][2] == [math.inf] and back["e/f~g"] == -math.inf


@pytest.mark.parametrize(
    ("table", "message"),
    [
        ({"/a": "Infinity"}, "non-finite value 'Infinity' at '/a': expected inf, -inf or nan"),
        ({"/b": "inf"}, "the document holds no null there"),
        ({"/z": "inf"}, "no value at '/z'"),
        ({"/a/0": "inf"}, "no value at '/a/0'"),
        ({"a": "inf"}, "not a JSON Pointer"),
    ],
)
def test_a_table_that_does_not_fit_the_document_is_refused(table, message):
    """A value other than inf/-inf/nan, or a pointer to no null, is a ValueError."""
    with pytest.raises(ValueError, match=message):
        restore_non_finite({"a": None, "b": 1}, table)


def test_the_examples_run():
    """The module's Examples run as written."""
    assert doctest.testmod(strict_json).failed == 0


def test_loads_refuses_constants_and_deep_documents():
    """The package's JSON reader refuses NaN and Infinity, and nesting past the limit."""
    from uavplan.model.nesting import NestingError
    from uavplan.model.strict_json import loads

    assert loads('{"a": [1.5, null]}') == {"a": [1.5, None]}
    for constant in ("NaN", "Infinity", "-Infinity"):
        with pytest.raises(ValueError, match=f"{constant} is not a JSON number"):
            loads(f"[{constant}]")
    with pytest.raises(NestingError):
        loads("[" * 100_000 + "]" * 100_000)
