"""Tampered certificates: every field a schema names, changed, and every claim, falsified.

Two families, drawn from a real certificate so that nothing is written by hand twice:

- :func:`malformed`: walked along the schema (``certificate.schema.json``), one case per enum
  field (its value replaced by ``"bogus"``) and one per object that admits no other key (a key
  ``"unexpected"`` added), at every nesting level the document has, each with the field the
  refusal must name. A field or an object added to the schema is covered without a new test.
- :data:`CLAIMS`: a claim made false while every path stays feasible (the front reversed, a
  point removed, a dominated point added, a longer path claimed optimal, infeasibility claimed),
  each with what ``verify`` must answer without and with ``resolve``.
"""

from __future__ import annotations

import copy
import json
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from typing import Any

from uavplan.solvers.certificate import SCHEMA_PATH

BOGUS = "bogus"
"""The value no enum lists."""

UNEXPECTED = "unexpected"
"""The key no object of the schema lists."""

OPEN = ("software",)
"""Objects whose keys are open by design (a version per installed solver)."""


@dataclass(frozen=True)
class Malformed:
    """A document changed at one field, and the field the refusal names."""

    what: str
    field: str
    change: Callable[[dict[str, Any]], None]

    def apply(self, document: dict[str, Any]) -> dict[str, Any]:
        """A changed deep copy of ``document``."""
        out = copy.deepcopy(document)
        self.change(out)
        return out


def schema() -> dict[str, Any]:
    """The shipped schema."""
    return json.loads(SCHEMA_PATH.read_text(encoding="utf-8"))  # type: ignore[no-any-return]


def enums() -> dict[str, list[Any]]:
    """Every enum of the schema, by its field's path (``front[].status``), ``$ref`` followed."""
    root = schema()
    return dict(_enums(root, root, ""))


def _enums(root: dict, node: dict, where: str) -> Iterator[tuple[str, list[Any]]]:
    node = _resolved(root, node)
    if "enum" in node:
        yield where.lstrip("."), node["enum"]
    for key, sub in node.get("properties", {}).items():
        yield from _enums(root, sub, f"{where}.{key}")
    if isinstance(node.get("items"), dict):
        yield from _enums(root, node["items"], f"{where}[]")


def _resolved(root: dict, node: dict) -> dict:
    """``node`` with its ``$ref`` merged in (the referring node's keywords win)."""
    if "$ref" not in node:
        return node
    target = root
    for part in node["$ref"].removeprefix("#/").split("/"):
        target = target[part]
    return {**_resolved(root, target), **{k: v for k, v in node.items() if k != "$ref"}}


def malformed(document: dict[str, Any]) -> list[Malformed]:
    """Every enum field and every closed object of ``document`` (first array item of each
    array), changed one at a time (module docstring)."""
    root = schema()
    return list(_walk(root, root, document, []))


def _walk(root: dict, node: dict, value: Any, path: list[str | int]) -> Iterator[Malformed]:
    node = _resolved(root, node)
    shown = _shown(path)
    if "enum" in node:
        yield Malformed(f"{shown or 'the document'} = {BOGUS!r}", shown, _setter(path, BOGUS))
    if isinstance(value, dict):
        if node.get("additionalProperties") is False or "properties" in node:
            if not (path and path[-1] in OPEN):
                key = [*path, UNEXPECTED]
                yield Malformed(
                    f"{shown or 'the document'} + {UNEXPECTED!r}",
                    shown or "(the document)",
                    _setter(key, 1),
                )
        for key, sub in value.items():
            schema_of = node.get("properties", {}).get(key)
            if schema_of is not None:
                yield from _walk(root, schema_of, sub, [*path, key])
    elif isinstance(value, list) and value and isinstance(node.get("items"), dict):
        yield from _walk(root, node["items"], value[0], [*path, 0])


def _shown(path: list[str | int]) -> str:
    """A path as the refusal names it: ``front[0].waypoints[0].kind``."""
    return "".join(f"[{p}]" if isinstance(p, int) else f".{p}" for p in path).lstrip(".")


def _setter(path: list[str | int], value: Any) -> Callable[[dict[str, Any]], None]:
    def change(document: dict[str, Any]) -> None:
        target: Any = document
        for part in path[:-1]:
            target = target[part]
        target[path[-1]] = value

    return change


__all__ = ["BOGUS", "OPEN", "UNEXPECTED", "Malformed", "enums", "malformed", "schema"]
