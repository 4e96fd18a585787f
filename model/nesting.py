"""The depth limit of every document the package parses.

JSON and TOML nest without bound, and their parsers (:mod:`json`, :mod:`tomllib`) recurse:
a document nested 100 000 levels deep ends in :class:`RecursionError` inside the parser, and a
value nested 900 levels deep still breaks any code that walks it recursively later (``repr``
in an error message, a schema validator). No document of the package nests deeper than a
handful of levels (a certificate: document, front, point, waypoints, waypoint), so
:func:`parse_bounded` refuses anything deeper than :data:`MAX_DEPTH` as a
:class:`NestingError`, a :class:`ValueError` each reader turns into its own one-line error
naming the file: the parser's :class:`RecursionError` is caught where it is raised, and what
parsed is measured without recursion.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any, TypeVar

__all__ = ["MAX_DEPTH", "NestingError", "depth", "parse_bounded"]

MAX_DEPTH = 64
"""The deepest nesting of arrays and objects (JSON) or arrays and tables (TOML) accepted."""

T = TypeVar("T")
S = TypeVar("S")


class NestingError(ValueError):
    """A document nested deeper than :data:`MAX_DEPTH`."""

    def __init__(self) -> None:
        super().__init__(f"nested deeper than {MAX_DEPTH} levels")


def depth(value: Any) -> int:
    """How deep lists and mappings nest in ``value`` (a scalar: 0), found without recursion.

    Examples
    --------
    >>> depth({"front": [{"path": [0, 3, 9]}]})
    4
    """
    deepest = 0
    stack: list[tuple[Any, int]] = [(value, 0)]
    while stack:
        node, level = stack.pop()
        if isinstance(node, dict):
            children: Any = node.values()
        elif isinstance(node, (list, tuple)):
            children = node
        else:
            continue
        level += 1
        deepest = max(deepest, level)
        if deepest > MAX_DEPTH:
            return deepest
        stack += [(child, level) for child in children if isinstance(child, (dict, list, tuple))]
    return deepest


def parse_bounded(parse: Callable[[S], T], text: S) -> T:
    """``parse(text)``, refusing a document nested deeper than :data:`MAX_DEPTH`.

    Raises
    ------
    NestingError
        If the parser ran out of recursion, or what it returned nests too deep.
    """
    try:
        value = parse(text)
    except RecursionError:
        raise NestingError from None
    if depth(value) > MAX_DEPTH:
        raise NestingError
    return value
