"""Every public attribute of a documented class, listed with its type from its annotation.

The classes are dataclasses, exceptions with annotated attributes, and enumerations (whose
members are their attributes); their docstrings describe the fields in numpydoc's Parameters
or Attributes section, without types: the annotation is the type's one source. On
``autodoc-process-docstring``, before numpydoc reads the docstring, this extension writes the
class's Attributes section anew: one entry per public field, in the class's order,
``name : type`` (the annotation, short names) with the description the docstring gives it
(an ``a, b`` entry stays one if both are of one type, else it is split), followed by the
section's other entries (properties, instance attributes). The fields leave the Parameters section,
which the signature above already types. A public field without a description is a warning,
so that ``make docs`` (``-W``) fails on it.

On ``autodoc-process-signature``, a dataclass's ``field(default_factory=dict)`` shows as
``= dict()`` instead of ``= <factory>`` (which no parser of signatures reads).
"""

from __future__ import annotations

import dataclasses
import enum
import re
import sys
from typing import Any

from sphinx.util import logging
from sphinx.util.typing import stringify_annotation

logger = logging.getLogger(__name__)

_SECTIONS = ("Parameters", "Attributes")


def fields_of(cls: type) -> list[str]:
    """The public annotated attributes of ``cls``: a dataclass's fields, an enumeration's
    members, else its own and its bases' class-level annotations (an exception's
    ``option: str``)."""
    if issubclass(cls, enum.Enum):
        names = list(cls.__members__)
    elif dataclasses.is_dataclass(cls):
        names = [f.name for f in dataclasses.fields(cls)]
    else:
        names = []
        for base in reversed(cls.__mro__):
            for name in base.__dict__.get("__annotations__", {}):
                if name not in names:
                    names.append(name)
    return [n for n in names if not n.startswith("_")]


def _type_of(cls: type, name: str) -> str:
    """The annotation of ``name`` on ``cls``, with short names (``list[FrontPoint]``); an
    enumeration's member is of the enumeration."""
    if issubclass(cls, enum.Enum):
        return cls.__name__
    for base in cls.__mro__:
        annotation = base.__dict__.get("__annotations__", {}).get(name)
        if annotation is None:
            continue
        if isinstance(annotation, str):
            namespace = dict(vars(sys.modules[base.__module__]))
            try:
                annotation = eval(annotation, namespace, dict(vars(base)))  # noqa: S307
            except Exception:
                pass  # a name imported for type checking only: shown as written
        text = annotation if isinstance(annotation, str) else stringify_annotation(annotation)
        return re.sub(r"~?\b(?:[A-Za-z_]\w*\.)+([A-Za-z_]\w*)", r"\1", text)
    return ""


def _sections(lines: list[str]) -> dict[str, tuple[int, int]]:
    """Each numpydoc section's (first line, end) in ``lines``: its title to the next title."""
    starts = [
        i
        for i in range(len(lines) - 1)
        if lines[i].strip()
        and not lines[i].startswith(" ")
        and re.fullmatch(r"-{3,}", lines[i + 1].strip())
    ]
    return {lines[i].strip(): (i, (starts + [len(lines)])[k + 1]) for k, i in enumerate(starts)}


def _entries(lines: list[str]) -> list[tuple[str, list[str]]]:
    """A section's entries: (header line, description lines)."""
    out: list[tuple[str, list[str]]] = []
    for line in lines:
        if line.strip() and not line.startswith(" "):
            out.append((line, []))
        elif out:
            out[-1][1].append(line)
    return out


def _names(header: str) -> list[str]:
    return [n.strip() for n in header.split(" : ")[0].split(",")]


def descriptions(cls: type, lines: list[str]) -> dict[str, list[str]]:
    """The description of each name the docstring's Parameters and Attributes give (an
    enumeration's member, at least its value)."""
    found: dict[str, list[str]] = {}
    if issubclass(cls, enum.Enum):
        found = {n: [f"    The value ``{m.value!r}``."] for n, m in cls.__members__.items()}
    sections = _sections(lines)
    for title in ("Attributes", "Parameters"):
        if title in sections:
            start, end = sections[title]
            for header, text in _entries(lines[start + 2 : end]):
                for name in _names(header):
                    if issubclass(cls, enum.Enum) or name not in found:
                        found[name] = text
    return found


def _groups(lines: list[str]) -> dict[str, list[str]]:
    """The names of each entry (``a, b``) of the Attributes and Parameters sections, by name."""
    out: dict[str, list[str]] = {}
    sections = _sections(lines)
    for title in ("Attributes", "Parameters"):
        if title in sections:
            start, end = sections[title]
            for header, _text in _entries(lines[start + 2 : end]):
                for name in _names(header):
                    out.setdefault(name, _names(header))
    return out


def undocumented(cls: type, lines: list[str]) -> list[str]:
    """The public fields of ``cls`` that its docstring ``lines`` do not describe."""
    known = descriptions(cls, lines)
    return [n for n in fields_of(cls) if not "".join(known.get(n, [])).strip()]


def typed_attributes(cls: type, lines: list[str]) -> list[str]:
    """``lines`` with the Attributes section written anew (the module docstring)."""
    fields = fields_of(cls)
    if not fields:
        return lines
    known = descriptions(cls, lines)
    together = _groups(lines)
    entries: list[str] = []
    done: set[str] = set()
    for name in fields:
        if name in done:
            continue
        group = [n for n in together.get(name, [name]) if n in fields and n not in done]
        if len({_type_of(cls, n) for n in group}) != 1 or name not in group:
            group = [name]
        done.update(group)
        entries += [f"{', '.join(group)} : {_type_of(cls, name)}", *known.get(name, [])]
        while entries and not entries[-1].strip():
            entries.pop()
    sections = _sections(lines)
    kept: dict[str, list[str]] = {}
    for title in _SECTIONS:
        if title in sections:
            start, end = sections[title]
            kept[title] = [
                line
                for header, text in _entries(lines[start + 2 : end])
                if not set(_names(header)) <= set(fields)
                for line in [header, *text]
            ]
    if "Attributes" in kept:
        entries += ["", *kept["Attributes"]]
    attributes = ["Attributes", "----------", *entries, ""]
    parameters = (
        ["Parameters", "----------", *kept["Parameters"], ""] if kept.get("Parameters") else []
    )
    present = [sections[t] for t in _SECTIONS if t in sections]
    if present:
        at = min(start for start, _ in present)
        rest = [
            line
            for i, line in enumerate(lines)
            if not any(start <= i < end for start, end in present)
        ]
        before = sum(1 for i in range(at) if not any(s <= i < e for s, e in present))
        return [*rest[:before], *parameters, *attributes, *rest[before:]]
    first = min((start for start, _ in sections.values()), default=len(lines))
    return [*lines[:first], "", *attributes, *lines[first:]]


def _process_docstring(
    app: Any, what: str, name: str, obj: Any, options: Any, lines: list[str]
) -> None:
    if what not in ("class", "exception") or not isinstance(obj, type):
        return
    warned = app.env.__dict__.setdefault("_typed_attributes_warned", set())
    for field in undocumented(obj, lines):
        if f"{name}.{field}" not in warned:  # autosummary reads the docstring too
            warned.add(f"{name}.{field}")
            logger.warning(f"{name}.{field}: a public attribute without a description")
    lines[:] = typed_attributes(obj, lines)


def _process_signature(
    app: Any,
    what: str,
    name: str,
    obj: Any,
    options: Any,
    signature: str | None,
    annotation: str | None,
) -> tuple[str | None, str | None] | None:
    if what != "class" or signature is None or not dataclasses.is_dataclass(obj):
        return None
    for f in dataclasses.fields(obj):
        if f.default_factory is dataclasses.MISSING:
            continue
        factory = getattr(f.default_factory, "__name__", "<lambda>")
        shown = "..." if factory.startswith("<") else f"{factory}()"
        signature = signature.replace("<factory>", shown, 1)
    return signature, annotation


def setup(app: Any) -> dict[str, Any]:
    app.connect("autodoc-process-docstring", _process_docstring, priority=400)
    app.connect("autodoc-process-signature", _process_signature)
    return {"version": "1", "parallel_read_safe": True, "parallel_write_safe": True}


__all__ = ["descriptions", "fields_of", "typed_attributes", "undocumented"]
