"""Tests of the depth limit of parsed documents: deep input is a ValueError, never a
RecursionError, whether the parser or a later walk would have run out of recursion."""

import json
import sys

import pytest

from uavplan.model.nesting import MAX_DEPTH, NestingError, depth, parse_bounded

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover
    import tomli as tomllib


def _nested(levels: int) -> str:
    return "[" * levels + "]" * levels


@pytest.mark.parametrize("levels", [MAX_DEPTH + 1, 900, 100_000])
@pytest.mark.parametrize("parse", [json.loads, lambda t: tomllib.loads(f"a = {t}")])
def test_too_deep_is_a_nesting_error(parse, levels):
    """Past the limit, by a little (the parser copes), or by far (it runs out of recursion)."""
    with pytest.raises(NestingError, match=f"nested deeper than {MAX_DEPTH} levels"):
        parse_bounded(parse, _nested(levels))


def test_at_the_limit_the_document_is_read():
    """A document exactly :data:`MAX_DEPTH` deep parses to its value."""
    value = parse_bounded(json.loads, _nested(MAX_DEPTH))
    assert depth(value) == MAX_DEPTH
    assert parse_bounded(tomllib.loads, "a = [[1]]") == {"a": [[1]]}


def test_depth_counts_lists_and_mappings_without_recursion():
    """Scalars are 0 deep; a list of 100 000 nested lists is measured (stopping past the
    limit) without a RecursionError."""
    assert depth(3) == 0 and depth([]) == 1 and depth({"a": [1, {"b": []}]}) == 4
    value: list = []
    for _ in range(100_000):
        value = [value]
    assert depth(value) == MAX_DEPTH + 1
