"""How every error message quotes input: a value's ``repr``, cut to a fixed length.

An error names the file, row and field, and quotes the value at fault so that the user can
find it; a value can be a 2 MB string or a list of a million numbers, and the message must
stay one readable line. :func:`quote` is the one way messages quote input: :mod:`reprlib`
abbreviates strings, long numbers and containers (a few items, a few levels) before anything
is formatted, so quoting costs little whatever the value, and :func:`cut` bounds the result
(and any other text taken from input) at :data:`QUOTED` characters.
"""

from __future__ import annotations

import reprlib
from typing import Any

__all__ = ["QUOTED", "cut", "quote"]

QUOTED = 80
"""The most characters of input an error message quotes at one place."""

_REPR = reprlib.Repr()
_REPR.maxstring = QUOTED
_REPR.maxother = QUOTED
_REPR.maxlong = QUOTED
_REPR.maxlevel = 3
for _name in ("maxlist", "maxtuple", "maxdict", "maxset", "maxfrozenset", "maxdeque", "maxarray"):
    setattr(_REPR, _name, 8)


def cut(text: str, limit: int = QUOTED) -> str:
    """``text``, or its first ``limit - 3`` characters and ``...`` when it is longer.

    Examples
    --------
    >>> cut("x" * 100, 10)
    'xxxxxxx...'
    """
    return text if len(text) <= limit else text[: limit - 3] + "..."


def quote(value: Any, limit: int = QUOTED) -> str:
    """``repr(value)`` at most ``limit`` characters long, for an error message.

    Examples
    --------
    >>> quote("20")
    "'20'"
    >>> len(quote("x" * 2_000_000)) <= QUOTED
    True
    >>> quote(list(range(100)))
    '[0, 1, 2, 3, 4, 5, 6, 7, ...]'
    """
    try:
        text = _REPR.repr(value)
    except (RecursionError, ValueError):  # ValueError: an int past Python's digit limit
        text = f"<{type(value).__name__}>"
    return cut(text, limit)
