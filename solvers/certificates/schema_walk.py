"""Whether a document conforms to the certificate's schema, decided by a walk of the schema.

:func:`conforms` answers what ``jsonschema.Draft202012Validator(schema).is_valid(document)``
answers, for the keywords the certificate's schema uses (:data:`KEYWORDS`), with the same
rules: ``integer`` admits a float with an integral value, neither ``number`` nor ``integer``
admits a bool, ``array`` is a list, an ``enum`` or ``const`` tells ``True`` from ``1``, a
``$ref`` (a JSON pointer into the same schema) applies beside its siblings, ``format`` is an
annotation, and each keyword applies only to the values of its own type. A schema that uses
any other keyword is refused (``ValueError``), so that the walk never judges what it does
not know.

Why a walk of our own: importing jsonschema costs about a second and a half where its
optional format checkers are installed (one of them compiles grammars at import), which every
written and every verified certificate paid. A certificate the walk admits needs nothing
more; one it refuses goes to jsonschema itself, which names the field at fault
(:func:`~uavplan.solvers.certificates.certificate.validate`). The tests hold the walk to
jsonschema on every tampered certificate and on random changes of real ones.
"""

from __future__ import annotations

import numbers
import re
from collections.abc import Mapping, Sequence
from typing import Any

KEYWORDS = frozenset(
    {
        "type", "enum", "const", "properties", "required", "additionalProperties", "items",
        "minItems", "maxItems", "minimum", "maximum", "exclusiveMinimum", "exclusiveMaximum",
        "pattern", "anyOf", "$ref", "$defs", "$schema", "$id", "format", "title",
        "description",
    }
)  # fmt: skip
"""The keywords the walk decides (the annotations among them decide nothing)."""

_TYPES = {
    "object": lambda x: isinstance(x, dict),
    "array": lambda x: isinstance(x, list),
    "string": lambda x: isinstance(x, str),
    "boolean": lambda x: isinstance(x, bool),
    "null": lambda x: x is None,
    "number": lambda x: isinstance(x, numbers.Number) and not isinstance(x, bool),
    "integer": lambda x: (
        (isinstance(x, int) and not isinstance(x, bool))
        or (isinstance(x, float) and x.is_integer())
    ),
}


def check_keywords(schema: Any) -> None:
    """Refuse a schema that uses a keyword outside :data:`KEYWORDS`.

    Raises
    ------
    ValueError
        Naming the keyword.
    """
    if isinstance(schema, dict):
        for key, value in schema.items():
            if key not in KEYWORDS:
                raise ValueError(f"the schema walk does not decide the keyword {key!r}")
            if key in ("properties", "$defs"):
                for sub in value.values():
                    check_keywords(sub)
            elif key in ("items", "additionalProperties"):
                check_keywords(value)
            elif key == "anyOf":
                for sub in value:
                    check_keywords(sub)
            elif key == "type":
                for name in [value] if isinstance(value, str) else value:
                    if name not in _TYPES:
                        raise ValueError(f"the schema walk knows no type {name!r}")


def conforms(document: Any, schema: dict[str, Any]) -> bool:
    """Whether ``document`` conforms to ``schema`` (module docstring); ``schema`` must pass
    :func:`check_keywords`."""
    return _valid(document, schema, schema)


def _valid(value: Any, node: Any, root: dict[str, Any]) -> bool:
    if node is True:
        return True
    if node is False:
        return False
    types = node.get("type")
    if types is not None:
        names = [types] if isinstance(types, str) else types
        if not any(_TYPES[name](value) for name in names):
            return False
    if "const" in node and not _equal(value, node["const"]):
        return False
    if "enum" in node and not any(_equal(each, value) for each in node["enum"]):
        return False
    if "$ref" in node and not _valid(value, _target(root, node["$ref"]), root):
        return False
    if "anyOf" in node and not any(_valid(value, sub, root) for sub in node["anyOf"]):
        return False
    if isinstance(value, dict):
        return _object_valid(value, node, root)
    if isinstance(value, list):
        if len(value) < node.get("minItems", 0) or len(value) > node.get("maxItems", len(value)):
            return False
        items = node.get("items")
        return items is None or all(_valid(item, items, root) for item in value)
    if isinstance(value, str):
        return "pattern" not in node or re.search(node["pattern"], value) is not None
    if _TYPES["number"](value):
        return _number_valid(value, node)
    return True


def _object_valid(value: dict[str, Any], node: dict[str, Any], root: dict[str, Any]) -> bool:
    if any(key not in value for key in node.get("required", ())):
        return False
    properties = node.get("properties", {})
    for key, sub in properties.items():
        if key in value and not _valid(value[key], sub, root):
            return False
    extra = node.get("additionalProperties", True)
    if extra is not True:
        return all(_valid(value[key], extra, root) for key in value if key not in properties)
    return True


def _number_valid(value: float, node: dict[str, Any]) -> bool:
    if "minimum" in node and value < node["minimum"]:
        return False
    if "maximum" in node and value > node["maximum"]:
        return False
    if "exclusiveMinimum" in node and value <= node["exclusiveMinimum"]:
        return False
    return not ("exclusiveMaximum" in node and value >= node["exclusiveMaximum"])


def _target(root: dict[str, Any], ref: str) -> Any:
    """The node a local ``$ref`` (``#/$defs/point``) points to."""
    if not ref.startswith("#"):
        raise ValueError(f"the schema walk follows only local references, not {ref!r}")
    node: Any = root
    for part in ref[1:].split("/")[1:]:
        part = part.replace("~1", "/").replace("~0", "~")
        node = node[int(part)] if isinstance(node, list) else node[part]
    return node


def _equal(one: Any, two: Any) -> bool:
    """Equality as JSON Schema has it: a bool equals only a bool, recursively."""
    if one is two:
        return True
    if isinstance(one, str) or isinstance(two, str):
        return bool(one == two)
    if isinstance(one, Sequence) and isinstance(two, Sequence):
        return len(one) == len(two) and all(_equal(a, b) for a, b in zip(one, two))
    if isinstance(one, Mapping) and isinstance(two, Mapping):
        return len(one) == len(two) and all(k in two and _equal(v, two[k]) for k, v in one.items())
    if isinstance(one, bool) or isinstance(two, bool):
        return isinstance(one, bool) and isinstance(two, bool) and one == two
    return bool(one == two)


__all__ = ["KEYWORDS", "check_keywords", "conforms"]
