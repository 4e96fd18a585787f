"""Strict JSON: the one rule for the numbers JSON cannot hold, and a lossless side table.

JSON (RFC 8259) has no infinity and no NaN; Python's :func:`json.dumps` writes ``Infinity``
and ``NaN`` unless told not to, which most other readers refuse. In this project a non-finite
number means *none*: no incumbent (a length of ``inf``), no proved bound (``-inf``), a gap that
cannot be measured. So every JSON-ready mapping the library produces (each ``as_dict``, the
command line's ``--json``) writes a non-finite float as ``null`` (:func:`finite`).

Where a document must read back bit for bit (:meth:`uavplan.solvers.result.Result.to_json`),
:func:`split_non_finite` also returns a side table mapping the JSON Pointer (RFC 6901) of each
value it nulled to ``"inf"``, ``"-inf"`` or ``"nan"``, and :func:`restore_non_finite` puts the
values back. Finite floats need nothing: :func:`json.dumps` writes them by ``repr``, the
shortest text that reads back to the same double.

:func:`loads` is the reader of every JSON document the package is given (certificates, run
files, result documents): strict (no ``NaN``, no ``Infinity``) and nested at most
:data:`~uavplan.model.nesting.MAX_DEPTH` levels deep.
"""

from __future__ import annotations

import json
import math
from typing import Any

import numpy as np

from .nesting import parse_bounded
from .quoting import quote

__all__ = [
    "dumps",
    "finite",
    "loads",
    "locate",
    "pointer_key",
    "restore_non_finite",
    "split_non_finite",
]

_NAMES = {math.inf: "inf", -math.inf: "-inf"}
_VALUES = {"inf": math.inf, "-inf": -math.inf, "nan": math.nan}


def finite(value: Any) -> Any:
    """``value`` as strict-JSON-ready data: each non-finite float becomes ``None``.

    Mappings and sequences are copied recursively (tuples become lists) and numpy scalars
    become Python numbers; anything else is returned as it is.

    Examples
    --------
    >>> finite({"bound": float("-inf"), "path": (0, 3, 9), "gap": 0.5})
    {'bound': None, 'path': [0, 3, 9], 'gap': 0.5}
    """
    return split_non_finite(value)[0]


def dumps(value: Any, **kwargs: Any) -> str:
    """:func:`json.dumps` of :func:`finite` of ``value``, refusing any ``NaN`` or ``Infinity``.

    Examples
    --------
    >>> dumps({"length": float("inf"), "corrections": 3})
    '{"length": null, "corrections": 3}'
    """
    return json.dumps(finite(value), allow_nan=False, **kwargs)


def loads(text: str | bytes) -> Any:
    """The value of the JSON document ``text``, read strictly.

    Raises
    ------
    ValueError
        If ``text`` is not JSON (a :class:`json.JSONDecodeError`, with the line), holds
        ``NaN``, ``Infinity`` or ``-Infinity``, or nests deeper than
        :data:`~uavplan.model.nesting.MAX_DEPTH` (a :class:`~uavplan.model.nesting.NestingError`).

    Examples
    --------
    >>> loads('{"path": [0, 3, 9]}')
    {'path': [0, 3, 9]}
    """
    return parse_bounded(lambda t: json.loads(t, parse_constant=_no_constant), text)


def _no_constant(name: str) -> None:
    raise ValueError(f"{name} is not a JSON number")


def split_non_finite(value: Any) -> tuple[Any, dict[str, str]]:
    """:func:`finite` of ``value``, and the table of what it nulled.

    Returns
    -------
    data
        ``value`` with each non-finite float replaced by ``None``.
    table
        JSON Pointer of each replaced value (in document order) to ``"inf"``, ``"-inf"`` or
        ``"nan"``.

    Examples
    --------
    >>> split_non_finite({"front": [{"bound": float("-inf")}]})
    ({'front': [{'bound': None}]}, {'/front/0/bound': '-inf'})
    """
    table: dict[str, str] = {}
    return _split(value, "", table), table


def restore_non_finite(data: Any, table: dict[str, str]) -> Any:
    """Put back into ``data`` (in place, and returned) the values :func:`split_non_finite`
    took out.

    NaN comes back as :data:`math.nan` itself, so that containers holding it compare equal
    (Python compares items by identity first).

    Raises
    ------
    ValueError
        For a pointer that names no ``null`` in ``data``, or a value other than ``"inf"``,
        ``"-inf"`` and ``"nan"``.

    Examples
    --------
    >>> restore_non_finite({"bound": None}, {"/bound": "-inf"})
    {'bound': -inf}
    """
    for pointer, name in table.items():
        if name not in _VALUES:
            raise ValueError(
                f"non-finite value {quote(name)} at {quote(pointer)}: expected inf, -inf or nan"
            )
        parent, key = locate(data, pointer)
        if parent[key] is not None:
            raise ValueError(
                f"non-finite value at {quote(pointer)}: the document holds no null there"
            )
        parent[key] = _VALUES[name]
    return data


def _split(value: Any, pointer: str, table: dict[str, str]) -> Any:
    if isinstance(value, np.generic):
        value = value.item()
    if isinstance(value, float) and not math.isfinite(value):
        table[pointer] = _NAMES.get(value, "nan")
        return None
    if isinstance(value, dict):
        return {k: _split(v, f"{pointer}/{pointer_key(str(k))}", table) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_split(v, f"{pointer}/{i}", table) for i, v in enumerate(value)]
    return value


def pointer_key(key: str) -> str:
    """``key`` as one step of a JSON Pointer (``~`` and ``/`` escaped, RFC 6901)."""
    return key.replace("~", "~0").replace("/", "~1")


def locate(data: Any, pointer: str) -> tuple[Any, Any]:
    """The container in ``data`` holding the value at the JSON Pointer ``pointer``, and the
    value's key or index there.

    Raises
    ------
    ValueError
        If ``pointer`` names no value of ``data``.
    """
    if not pointer.startswith("/"):
        raise ValueError(f"not a JSON Pointer to a value inside the document: {quote(pointer)}")
    keys = [k.replace("~1", "/").replace("~0", "~") for k in pointer[1:].split("/")]
    node = data
    try:
        for key in keys[:-1]:
            node = node[int(key)] if isinstance(node, list) else node[key]
        last: Any = int(keys[-1]) if isinstance(node, list) else keys[-1]
        node[last]  # noqa: B018 -- the value must exist
    except (KeyError, IndexError, ValueError, TypeError):
        raise ValueError(f"no value at {quote(pointer)} in the document") from None
    return node, last
