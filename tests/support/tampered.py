"""Tampered certificates: every field a schema names, changed, and every claim, falsified.

Two families, drawn from a real certificate so that nothing is written by hand twice:

- :func:`malformed`: walked along the schema (``certificate.schema.json``), one case per enum
  field (its value replaced by ``"bogus"``) and one per object that admits no other key (a key
  ``"unexpected"`` added), at every nesting level the document has, each with the field the
  refusal must name. A field or an object added to the schema is covered without a new test.
- :data:`CLAIMS`: a claim of a MILP certificate made false while every path stays feasible
  (the front reversed, a point removed, a dominated point added, a longer path claimed
  optimal, infeasibility claimed, a prover that did not run), each with the exit code and the
  words ``verify`` must answer without and with ``resolve`` (which re-solves by
  label-setting).
"""

from __future__ import annotations

import copy
import json
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from typing import Any

from uavplan.model import Instance, check
from uavplan.solvers.certificates.certificate import SCHEMA_PATH

BOGUS = "bogus"
"""The value no enum lists."""

UNEXPECTED = "unexpected"
"""The key no object of the schema lists."""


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
            yield Malformed(
                f"{shown or 'the document'} + {UNEXPECTED!r}",
                shown or "(the document)",
                _setter([*path, UNEXPECTED], 1),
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


# ----- false claims, every path feasible -----------------------------------------------


@dataclass(frozen=True)
class Expected:
    """What ``verify`` answers: the exit code and words its output must hold."""

    code: int
    words: tuple[str, ...]


@dataclass(frozen=True)
class Claim:
    """A Problem 1 front certificate with one claim made false, and what verify answers
    without and with ``--resolve`` (re-solved by ``other``, the method that did not make it)."""

    what: str
    change: Callable[[dict[str, Any], Instance], None]
    plain: Expected
    resolved: Expected

    def apply(self, document: dict[str, Any], instance: Instance) -> dict[str, Any]:
        """A changed deep copy of ``document``, a certificate of ``instance``."""
        out = copy.deepcopy(document)
        self.change(out, instance)
        return out


NOT_PROVED = "not checked: optimality (the answer is complete and every point optimal): not "
"""How the verdict lists an optimality claim it did not check."""

REFUTED = "FAILED: re-solve by label: the front is "
"""How the verdict opens a re-solve that refutes the certificate (a MILP certificate)."""

DISORDER = "FAILED: front: the point with "
"""How the verdict opens a front out of order."""

UNCHECKED_LINE = "certificate: every checked claim holds; not checked: "
"""The last line of a verdict whose checked claims hold while one claim was not checked."""


def point_of(instance: Instance, path: list[int], method: str) -> dict[str, Any]:
    """A front point of ``path`` as a certificate of ``method`` writes it, claimed optimal."""
    report = check(instance, path)
    assert report.feasible, report.first_violation
    return {
        "corrections": report.corrections,
        "length": report.length,
        "path": list(path),
        "status": "optimal",
        "bound": report.length,
        "gap": 0.0,
        "proved_by": [method],
        "waypoints": report.waypoint_records(),
    }


def longer(instance: Instance, path: list[int], below: float) -> list[int]:
    """A feasible path as long in corrections as ``path``, longer, and shorter than ``below``
    (so that it stays in the front's order): one correction point replaced by another."""
    length = check(instance, path).length
    for i in range(1, len(path) - 1):
        for j in instance.ids:
            other = [*path[:i], int(j), *path[i + 1 :]]
            if j in path:
                continue
            report = check(instance, other)
            if report.feasible and length < report.length < below:
                return other
    raise AssertionError("no longer path with as many corrections")


def detour(instance: Instance, path: list[int]) -> list[int]:
    """A feasible path with one correction more than ``path``: a point inserted."""
    for i in range(1, len(path)):
        for j in instance.ids:
            other = [*path[:i], int(j), *path[i:]]
            if j not in path and check(instance, other).feasible:
                return other
    raise AssertionError("no feasible detour")


def _reverse(doc: dict[str, Any], inst: Instance) -> None:
    doc["front"].reverse()


def _remove(doc: dict[str, Any], inst: Instance) -> None:
    doc["front"].pop()


def _dominated(doc: dict[str, Any], inst: Instance) -> None:
    first = doc["front"][0]
    worse = point_of(inst, detour(inst, first["path"]), doc["solve"]["method"])
    doc["front"] = sorted([*doc["front"], worse], key=lambda p: p["corrections"])


def _longer(doc: dict[str, Any], inst: Instance) -> None:
    before, last = doc["front"][-2:]
    path = longer(inst, last["path"], before["length"])
    doc["front"][-1] = point_of(inst, path, doc["solve"]["method"])


def _infeasible(doc: dict[str, Any], inst: Instance) -> None:
    doc.update(status="infeasible", front=[], reason="no path exists")


def _alien_prover(doc: dict[str, Any], inst: Instance) -> None:
    doc["front"][0]["proved_by"] = ["bnb"]


CLAIMS = [
    Claim("the front reversed", _reverse, Expected(1, (DISORDER,)),
          Expected(1, (DISORDER, REFUTED))),
    Claim("a front point removed", _remove, Expected(0, (NOT_PROVED, UNCHECKED_LINE)),
          Expected(1, (REFUTED,))),
    Claim("a dominated point added", _dominated, Expected(1, (DISORDER,)),
          Expected(1, (DISORDER, REFUTED))),
    Claim("a longer path claimed optimal", _longer,
          Expected(0, (NOT_PROVED, UNCHECKED_LINE)), Expected(1, (REFUTED,))),
    Claim("infeasibility claimed", _infeasible,
          Expected(0, ("not checked: infeasibility (no path exists): not re-proved (run with "
                       "--resolve)", UNCHECKED_LINE + "infeasibility")),
          Expected(1, (REFUTED,))),
    Claim("a prover that did not run", _alien_prover,
          Expected(1, ("proved by bnb, which the solve did not run (it ran milp)",)),
          Expected(1, ("proved by bnb, which the solve did not run (it ran milp)",))),
]  # fmt: skip
"""Every class of false claim a certificate of feasible paths can make."""


__all__ = [
    "BOGUS",
    "CLAIMS",
    "UNEXPECTED",
    "Claim",
    "Expected",
    "Malformed",
    "detour",
    "enums",
    "longer",
    "malformed",
    "point_of",
    "schema",
]
