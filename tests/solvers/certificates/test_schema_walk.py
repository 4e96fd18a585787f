"""Tests of the schema walk: it admits exactly the documents jsonschema admits."""

import copy
import json
import random

import jsonschema
import pytest
from tampered import malformed

import uavplan
from uavplan.model import Reliability, Turning
from uavplan.model.zones import Sphere
from uavplan.solvers.certificates.certificate import SCHEMA_PATH, read_certificate
from uavplan.solvers.certificates.schema_walk import check_keywords, conforms

from unreliable import case

SCHEMA = json.loads(SCHEMA_PATH.read_text(encoding="utf-8"))
REFERENCE = jsonschema.Draft202012Validator(SCHEMA)

VALUES = (
    None, True, False, 0, 1, -1, 2, 3, 4, 1.0, 0.5, -0.5, 2.5, 1e308, -1e308, "", "x",
    "optimal", "label", "vertical", "uavplan-certificate", "0" * 64, "a" * 64, "3/5", "1/0",
    "007", [], [0], [0, 1], [1.5, 2.5, 3.5], [True], ["x"], [[1, 2]], {}, {"x": 1},
    {"radius": 200.0, "heading_at_a": None, "model": "paper"}, {"success": 0.8, "cap": 5.0},
)  # fmt: skip
"""What the random changes put in a field: every JSON type, and values near the schema's
enums, bounds and patterns."""


@pytest.fixture(scope="module")
def documents(tmp_path_factory):
    """Certificates of Problems 1 (with a no-fly zone), 2 and 3 on a small instance."""
    folder = tmp_path_factory.mktemp("docs")
    inst, _ = case("tight", 3)
    zoned = inst.with_zones([Sphere(1e6, 1e6, 1e6, 10.0, name="far")])
    out = []
    for problem, instance, options in (
        (1, zoned, {}),
        (2, inst, {"turning": Turning(heading=(1.0, 0.0, 0.0))}),
        (3, inst, {"reliability": Reliability(0.8, 8.0), "objective": "tradeoff"}),
    ):
        path = folder / f"p{problem}.json"
        uavplan.solve(instance, problem=problem, certificate=path, **options)
        out.append(read_certificate(path))
    return out


def test_the_shipped_schema_uses_only_keywords_the_walk_decides():
    """The certificate's schema passes the keyword check; an unknown keyword is refused."""
    check_keywords(SCHEMA)
    with pytest.raises(ValueError, match="'uniqueItems'"):
        check_keywords({"properties": {"a": {"uniqueItems": True}}})
    with pytest.raises(ValueError, match="no type 'decimal'"):
        check_keywords({"type": ["decimal"]})


def test_every_real_certificate_conforms(documents):
    """The certificates of Problems 1, 2 and 3 conform, by the walk and by jsonschema."""
    for document in documents:
        assert conforms(document, SCHEMA) and REFERENCE.is_valid(document)


def test_every_tampered_certificate_is_refused_as_jsonschema_refuses_it(documents):
    """Every enum field given an unknown name and every closed object given an unknown key
    (tests/support/tampered.py) is refused by the walk, as by jsonschema."""
    for document in documents:
        for bad in malformed(document):
            changed = bad.apply(document)
            assert not REFERENCE.is_valid(changed), bad.what
            assert not conforms(changed, SCHEMA), bad.what


def _places(value, path=()):
    """Every path into ``value``: each key of each object, each item of each array."""
    yield path
    if isinstance(value, dict):
        for key, sub in value.items():
            yield from _places(sub, (*path, key))
    elif isinstance(value, list):
        for i, sub in enumerate(value[:3]):
            yield from _places(sub, (*path, i))


def _changed(document, rng):
    """A copy of ``document`` with one random field replaced, removed or added."""
    out = copy.deepcopy(document)
    path = rng.choice([p for p in _places(out) if p])
    parent = out
    for part in path[:-1]:
        parent = parent[part]
    what = rng.random()
    if what < 0.15 and isinstance(parent, dict):
        del parent[path[-1]]
    elif what < 0.25 and isinstance(parent[path[-1]], dict):
        parent[path[-1]][rng.choice(["extra", "name", "x", "radius"])] = rng.choice(VALUES)
    else:
        parent[path[-1]] = copy.deepcopy(rng.choice(VALUES))
    return out


@pytest.mark.parametrize("seed", range(4))
def test_random_changes_are_judged_as_jsonschema_judges_them(documents, seed):
    """Over random changes of real certificates (a field replaced by a value of any JSON
    type, removed, or given a sibling), the walk and jsonschema agree on every one."""
    rng = random.Random(seed)
    refused = 0
    for document in documents:
        for _ in range(400):
            changed = _changed(document, rng)
            expected = REFERENCE.is_valid(changed)
            assert conforms(changed, SCHEMA) == expected, changed
            refused += not expected
    assert refused > 100  # the changes reach the schema's refusals, not only what it ignores


@pytest.mark.parametrize(
    ("schema", "value", "valid"),
    [
        ({"type": "integer"}, 3.0, True),
        ({"type": "integer"}, True, False),
        ({"type": "number"}, False, False),
        ({"enum": [1, 2]}, True, False),
        ({"enum": [1, 2]}, 1.0, True),
        ({"const": 0}, False, False),
        ({"type": "array"}, (1, 2), False),
        ({"minimum": 0}, "text", True),
        ({"pattern": "^a"}, 5, True),
        ({"exclusiveMinimum": 0}, 0, False),
        ({"exclusiveMaximum": 1}, 1.0, False),
        ({"type": ["object", "null"], "$ref": "#/$defs/t", "$defs": {"t": {"required": ["a"]}}},
         {}, False),
        ({"type": ["object", "null"], "$ref": "#/$defs/t", "$defs": {"t": {"required": ["a"]}}},
         None, True),
    ],
)  # fmt: skip
def test_the_rules_where_json_differs_from_python(schema, value, valid):
    """A float with an integral value is an integer, a bool is neither a number nor equal to
    1, a tuple is no array, each keyword applies only to its own type, and a ``$ref`` applies
    beside its siblings, as jsonschema has them."""
    assert jsonschema.Draft202012Validator(schema).is_valid(value) is valid
    assert conforms(value, schema) is valid
