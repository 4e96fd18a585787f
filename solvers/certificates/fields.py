"""What a certificate's fields may hold beyond the schema's own words: the registry's names,
numbers a double can hold, fractions that are numbers, settings the model accepts.

The schema (``certificate.schema.json``) lists every name a field may take -- the problem's
methods, the objectives, the backends, the formulations, the statuses, the options -- as
enums, so that a third party's validator refuses what this package would. Those lists are the
registry's (:mod:`uavplan.solvers.pipeline.registry`, :mod:`uavplan.solvers.status`, the backends
and formulations): :func:`schema_enums` says what each enum must be, and the test suite holds the
shipped schema to it, so the two cannot drift apart.

What JSON Schema cannot say is checked by :func:`overflow` (on any JSON value, before the
schema) and :func:`registry_error` (on a document the schema accepts):

1. every number is one a double holds: ``1e999`` reads back as infinity in Python (and an
   integer of 400 digits overflows the first float operation), so each is refused, named;
2. the method is one of the problem's, the objective one that method solves (a heuristic's:
   the label it reports), and the backend, the formulation and each option one it takes,
   each option's value one :data:`~uavplan.solvers.pipeline.options.OPTIONS` accepts;
3. the start and end times are ISO 8601 times with their UTC offset (the schema's
   ``date-time`` format, which validators need not check); every ``probability_fraction`` is
   a fraction (the schema's pattern already refuses a zero denominator; this also refuses one
   too long to read);
4. the instance's name is one the model accepts (:func:`~uavplan.model.accepted_input.name_issue`:
   no control or bidirectional character reaches ``verify``'s output), and the turning and the
   correction model are settings the model accepts.

Each finding is one line, ``field <path>: <why>``, the path as the schema validator names it.
"""

from __future__ import annotations

import datetime as dt
import math
import sys
from fractions import Fraction
from typing import Any

from ...model import Reliability, Turning
from ...model.accepted_input import name_issue
from ...model.quoting import quote
from ...model.turning import MODELS
from ...versions import LIBRARIES
from ..pipeline.options import BACKEND_NAMES, FORMULATION_NAMES, OPTIONS
from ..pipeline.registry import (
    CERTIFIERS,
    CERTIFY,
    COMMON,
    METHODS,
    OBJECTIVES,
    find,
    methods,
    objectives_of,
    options_of,
)
from ..status import Status, point_status

NOT_RECORDED = ("progress", "on_step", "on_generation")
"""Options that are callables: how a run reports, not what it solves."""

SETTINGS = ("turning", "reliability")
"""Options recorded as the settings' tables (``as_dict``), not as the values ``solve`` takes."""


def recorded_options() -> tuple[str, ...]:
    """Every option a certificate may record: any method's, in the table's order."""
    names = [*COMMON, *(o for m in METHODS for o in m.options)]
    names += [n for o in OBJECTIVES.values() for n in o.needs]
    return tuple(n for n in dict.fromkeys(names) if n not in NOT_RECORDED)


def reported_objectives() -> tuple[str, ...]:
    """Every objective a certificate may name: the registry's, then the heuristics' labels."""
    labels = [m.reports for m in METHODS if m.reports is not None]
    return tuple(dict.fromkeys([*OBJECTIVES, *labels]))


def schema_enums() -> dict[str, list[Any]]:
    """What each enum of the schema must list, by the field's path in the schema (for
    ``solve.options`` and ``software``: the keys the object may hold)."""
    every = [n for p in sorted({m.problem for m in METHODS}) for n in methods(p)]
    return {
        "solve.method": list(dict.fromkeys(every)),
        "solve.objective": list(reported_objectives()),
        "solve.backend": [*BACKEND_NAMES, None],
        "solve.formulation": [*FORMULATION_NAMES, None],
        "solve.problem": sorted({m.problem for m in METHODS}),
        "solve.options": list(recorded_options()),
        "status": [s.value for s in Status],
        "front[].status": [point_status(True).value, point_status(False).value],
        "front[].proved_by[]": list(dict.fromkeys(m.name for m in METHODS if m.exact)),
        "instance.turning.model": list(MODELS),
        "software": ["uavplan", "python", "platform", *LIBRARIES],
    }


def overflow(document: Any) -> str | None:
    """The first number of any JSON value ``document`` that no double holds, as
    ``field <path>: ...``; ``None`` if there is none (finding 1 of the module docstring)."""
    stack: list[tuple[str, Any]] = [("", document)]
    while stack:
        where, value = stack.pop()
        if isinstance(value, dict):
            stack += [(f"{where}.{k}", v) for k, v in reversed(value.items())]
        elif isinstance(value, list):
            stack += [(f"{where}[{i}]", v) for i, v in reversed(list(enumerate(value)))]
        elif isinstance(value, float) and not math.isfinite(value):
            return f"field {where.lstrip('.')}: a number beyond the range of a double"
        elif (
            isinstance(value, int)
            and not isinstance(value, bool)
            and abs(value) > sys.float_info.max
        ):
            return f"field {where.lstrip('.')}: an integer beyond the range of a double"
    return None


def registry_error(document: dict[str, Any]) -> str | None:
    """The first field of a schema-valid ``document`` that the registry or the model refuses
    (findings 2 to 4 of the module docstring), as ``field <path>: ...``; ``None`` if none."""
    return (
        _names(document["solve"])
        or _times(document["solve"])
        or _fractions(document["front"])
        or _settings(document)
    )


def _names(solve: dict[str, Any]) -> str | None:
    problem, method, objective = solve["problem"], solve["method"], solve["objective"]
    if method not in methods(problem):
        return f"field solve.method: {quote(method)} is no method of Problem {problem}"
    if method == CERTIFY or find(problem, method).exact:
        solves = objectives_of(problem, method)
    else:
        solves = (str(find(problem, method).reports),)
    if objective not in solves:
        return (
            f"field solve.objective: {method} of Problem {problem} solves "
            f"{', '.join(map(str, solves))}, not {quote(objective)}"
        )
    takes = _takes(problem, method, objective)
    for key in ("backend", "formulation"):
        if solve[key] is not None and key not in takes:
            return f"field solve.{key}: {method} of Problem {problem} takes no {key}"
    for key, value in solve["options"].items():
        if key not in takes:
            return f"field solve.options.{key}: not an option of {method} for {objective}"
        # The settings are checked as the instance block's; None is an option left unset.
        why = None if value is None or key in SETTINGS else OPTIONS[key].refuse(value)
        allowed = takes[key]
        if why is None and allowed is not None and value is not None and value not in allowed:
            why = f"{method} takes {', '.join(map(str, allowed))}, not {quote(value)}"
        if why is not None:
            return f"field solve.options.{key}: {why}"
    return None


def _takes(problem: int, method: str, objective: str) -> dict[str, tuple[Any, ...] | None]:
    """The options a certificate of ``method`` may record, each with the values it accepts.

    A ``certify`` run that only one of its methods finished is recorded under that method's
    name with ``certify``'s options (:func:`uavplan.solvers.certificates.certify.combine`), so a
    certifier of the objective may hold those too.
    """
    runs = [method]
    if method in CERTIFIERS.get((problem, objective), ()):
        runs.append(CERTIFY)
    takes: dict[str, tuple[Any, ...] | None] = dict.fromkeys(COMMON)
    for run in runs:
        for key, allowed in options_of(problem, run, objective).items():
            if allowed is None or (key in takes and takes[key] is None):
                takes[key] = None
            else:
                takes[key] = tuple(dict.fromkeys([*(takes.get(key) or ()), *allowed]))
    return takes


def _times(solve: dict[str, Any]) -> str | None:
    # The schema's "date-time" format is only checked where an optional package is installed.
    for key in ("started", "finished"):
        try:
            stamp = dt.datetime.fromisoformat(solve[key])
        except ValueError:
            stamp = None
        if stamp is None or stamp.tzinfo is None:
            return f"field solve.{key}: {quote(solve[key])} is not an ISO 8601 time with its offset"
    return None


def _fractions(front: list[dict[str, Any]]) -> str | None:
    for i, point in enumerate(front):
        text = point.get("probability_fraction")
        if text is None:
            continue
        try:
            Fraction(text)
        except (ValueError, ZeroDivisionError) as exc:
            return f"field front[{i}].probability_fraction: not a fraction ({exc})"
    return None


def _settings(document: dict[str, Any]) -> str | None:
    block, problem = document["instance"], document["solve"]["problem"]
    why = name_issue(block["name"])
    if why is not None:
        return f"field instance.name: {why}"
    for key, needed_by in (("turning", 2), ("reliability", 3)):
        if (block[key] is None) == (problem == needed_by):
            needs = "needs" if problem == needed_by else "takes no"
            return f"field instance.{key}: Problem {problem} {needs} {key} settings"
    try:
        if block["turning"] is not None:
            Turning.from_dict(block["turning"])
    except ValueError as exc:
        return f"field instance.turning: {exc}"
    try:
        if block["reliability"] is not None:
            Reliability(block["reliability"]["success"], block["reliability"]["cap"])
    except ValueError as exc:
        return f"field instance.reliability: {exc}"
    return None


__all__ = ["overflow", "recorded_options", "registry_error", "reported_objectives", "schema_enums"]
