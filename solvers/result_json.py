"""The JSON document of a :class:`~uavplan.solvers.result.Result`, written and read exactly.

:meth:`Result.to_json <uavplan.solvers.result.Result.to_json>` and
:meth:`Result.from_json <uavplan.solvers.result.Result.from_json>` are the interface; this
module lays the document out. It is the ``uavplan solve --json`` object with what reading it
back exactly needs besides (see ``to_json``). Three things would not survive a plain JSON
round trip, and each is handled here:

* a non-finite float, which strict JSON cannot hold: written ``null``, with its value in the
  ``non_finite`` table (:mod:`uavplan.model.strict_json`);
* a tuple, which JSON writes as a list: the fields that are tuples (paths, provers, the
  report's fields) are made tuples again when read, and so is each list in ``stats`` named
  in the document's ``tuples`` (the JSON Pointers of the tuples it held, innermost first);
* a heading at A, which :class:`~uavplan.model.turning.Turning` normalises: normalising a unit
  vector again can move its last bit, so it is read by
  :meth:`~uavplan.model.turning.Turning.from_dict`, which keeps it as written.
"""

from __future__ import annotations

import json
from dataclasses import MISSING, fields
from fractions import Fraction
from typing import Any

from ..model import CheckReport, Leg, Reliability, Turning
from ..model.quoting import quote
from ..model.strict_json import loads as strict_loads
from ..model.strict_json import locate, pointer_key, restore_non_finite, split_non_finite
from .result import FrontPoint, Result
from .status import Status

FORMAT = "uavplan.result"
"""The ``format`` of every result document."""

VERSION = 1
"""The document version this module writes and reads."""


def dumps_result(result: Result, indent: int | None = None) -> str:
    """The document of ``result`` as strict JSON text."""
    data = {"format": FORMAT, "version": VERSION, **result._raw_dict()}
    for entry, point in zip(data["front"], result.front):
        if point.probability_bound is not None:
            entry.setdefault("probability_bound", point.probability_bound)
        entry["report"] = _report_data(point.report)
    data["provers"] = result.provers
    tuples: list[str] = []
    _find_tuples(result.stats, "/stats", tuples)
    strict, table = split_non_finite(data)
    strict["tuples"] = tuples
    strict["non_finite"] = table
    return json.dumps(strict, indent=indent, allow_nan=False)


def loads_result(text: str | bytes) -> Result:
    """The result of a document written by :func:`dumps_result`.

    Raises
    ------
    ValueError
        If ``text`` is not such a document; the message names what is wrong.
    """
    try:
        data = strict_loads(text)
    except ValueError as exc:
        raise ValueError(f"not a uavplan result document: not JSON ({exc})") from None
    if not isinstance(data, dict) or data.get("format") != FORMAT:
        raise ValueError(f"not a uavplan result document: its format is not {quote(FORMAT)}")
    if data.get("version") != VERSION:
        version = data.get("version")
        raise ValueError(f"uavplan result document version {quote(version)}: expected {VERSION}")
    try:
        restore_non_finite(data, data.get("non_finite", {}))
        for pointer in data.get("tuples", []):
            if not pointer.startswith("/stats/"):
                raise ValueError(f"a tuple outside the stats: {quote(pointer)}")
            container, key = locate(data, pointer)
            container[key] = tuple(container[key])
        return _result(data)
    except KeyError as exc:
        raise ValueError(f"uavplan result document: missing field {quote(exc.args[0])}") from None
    except (TypeError, ValueError, AttributeError) as exc:
        raise ValueError(f"uavplan result document: {exc}") from None


def _find_tuples(value: Any, pointer: str, out: list[str]) -> None:
    """Append to ``out`` the pointer of each tuple in ``value``, the innermost first, so that
    each is made a tuple again while its container is still a list."""
    if isinstance(value, dict):
        for key, item in value.items():
            _find_tuples(item, f"{pointer}/{pointer_key(str(key))}", out)
    elif isinstance(value, (list, tuple)):
        for i, item in enumerate(value):
            _find_tuples(item, f"{pointer}/{i}", out)
        if isinstance(value, tuple):
            out.append(pointer)


def _result(data: dict[str, Any]) -> Result:
    provers = data["provers"]
    return Result(
        instance=data["instance"],
        method=data["method"],
        objective=data["objective"],
        front=[_point(entry) for entry in data["front"]],
        status=Status(data["status"]),
        runtime=data["runtime_s"],
        reason=data["reason"],
        stats=data["stats"],
        problem=data["problem"],
        turning=_turning(data.get("turning")),
        reliability=_reliability(data.get("reliability")),
        provers=None if provers is None else tuple(provers),
    )


def _point(entry: dict[str, Any]) -> FrontPoint:
    return FrontPoint(
        corrections=entry["corrections"],
        length=entry["length"],
        path=tuple(entry["path"]),
        status=Status(entry["status"]),
        bound=entry["bound"],
        report=_report(entry["report"]),
        lower_bound=entry.get("lower_bound"),
        sequences=entry.get("sequences"),
        probability_bound=entry.get("probability_bound"),
    )


def _turning(data: dict[str, Any] | None) -> Turning | None:
    return None if data is None else Turning.from_dict(data)


def _reliability(data: dict[str, Any] | None) -> Reliability | None:
    return None if data is None else Reliability(success=data["success"], cap=data["cap"])


def _report_data(report: CheckReport) -> dict[str, Any]:
    """Every field of ``report``; each leg without the fields at their default."""
    out: dict[str, Any] = {}
    for f in fields(report):
        value = getattr(report, f.name)
        if f.name == "legs":
            value = [_leg_data(leg) for leg in value]
        elif f.name in ("turning", "reliability"):
            value = None if value is None else value.as_dict()
        elif f.name == "exact_probability":
            value = None if value is None else str(value)
        out[f.name] = value
    return out


def _report(data: dict[str, Any]) -> CheckReport:
    values: dict[str, Any] = {}
    for name, value in data.items():
        if name == "legs":
            values[name] = tuple(Leg(**leg) for leg in value)
        elif name == "turning":
            values[name] = _turning(value)
        elif name == "reliability":
            values[name] = _reliability(value)
        elif name == "exact_probability":
            values[name] = None if value is None else Fraction(value)
        else:
            values[name] = _tuples(value)
    return CheckReport(**values)


def _leg_data(leg: Leg) -> dict[str, Any]:
    return {
        f.name: getattr(leg, f.name)
        for f in fields(leg)
        if f.default is MISSING or not _same(getattr(leg, f.name), f.default)
    }


def _same(value: Any, default: Any) -> bool:
    """Whether ``value`` is ``default`` to the bit (``-0.0`` is not ``0.0``, NaN is NaN)."""
    return type(value) is type(default) and repr(value) == repr(default)


def _tuples(value: Any) -> Any:
    """``value`` with every list made a tuple again (the report's sequences are tuples)."""
    return tuple(_tuples(v) for v in value) if isinstance(value, list) else value
