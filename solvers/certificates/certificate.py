"""Certificates: an answer as one self-contained JSON document that a third party can re-check.

A certificate holds everything needed to re-check a solve without the package that made it.
The schema is ``certificate.schema.json`` beside this module (:data:`SCHEMA_PATH`); every
document :func:`certificate_of` builds is checked as :func:`read_certificate` checks one
(:func:`check_document`: the schema, and what it cannot say) before it is written.

- ``instance``: the name; ``source`` (a bundled name or the file's path, as given);
  ``sha256``, the digest of the instance's canonical text (:func:`instance_digest`: the
  project's own format with an empty name, so the points and every parameter, and nothing
  else); ``file_sha256``, the digest of the input file's bytes when it was read from a file;
  the point count; every parameter; the no-fly zones (``zones``: each as its own-format
  table, :func:`~uavplan.model.zones.zone_to_dict`, so that a third party can test every leg
  against them); the turning (Problem 2) and correction model (Problem 3).
- ``software``: the package's, Python's and every solver's version.
- ``solve``: problem, method, objective, backend, formulation, every option the method ran
  with, the time limit, and the start and end times (UTC, ISO 8601) and runtime.
- ``status``, ``reason`` and ``front``: per point its corrections, length, path, status, bound,
  gap, the methods that proved it, and the checker's waypoints (:meth:`CheckReport.waypoints
  <uavplan.model.check_report.CheckReport.waypoints>`: coordinates, kind, both errors on arrival
  and after correction, cumulative length; the flown leg under turning; the probability of
  reaching B and its exact fraction in Problem 3).

Floats are written by ``repr`` (JSON numbers that read back as the same doubles), and a
non-finite bound is ``null``: the document is strict JSON.
:func:`uavplan.solvers.certificates.verify.verify` re-checks one.
"""

from __future__ import annotations

import datetime as dt
import hashlib
import json
import os
from collections.abc import Mapping
from dataclasses import replace
from functools import cache
from pathlib import Path
from typing import Any

from ...model import Instance
from ...model.files import atomic_path, open_input, read_input
from ...model.own_format import own_text
from ...model.quoting import QUOTED, cut, quote
from ...model.strict_json import finite
from ...model.strict_json import loads as strict_loads
from ...model.zones import as_zones, zone_to_dict
from ..pipeline.task import Task
from ..result import Result
from .fields import NOT_RECORDED, overflow, registry_error
from .schema_walk import check_keywords, conforms

FORMAT = "uavplan-certificate"
FORMAT_VERSION = 1
SCHEMA_PATH = Path(__file__).with_name("certificate.schema.json")
"""The JSON Schema (draft 2020-12) every certificate is valid under."""


class CertificateError(ValueError):
    """A document that is not a valid certificate; the message names the file and the field."""


def instance_digest(instance: Instance) -> str:
    """The SHA-256 (hex) of ``instance``'s canonical text: the own format with an empty name.

    It covers the ids, coordinates, kinds, unreliable flags, every parameter and the no-fly
    zones (the own format's ``zone`` lines), written by
    ``repr`` so that every double counts to its last bit, and not the name, which a loader
    derives from a file name.
    """
    text = own_text(replace(instance, name=""))
    return hashlib.sha256(text.encode("utf-8")).hexdigest()


def file_digest(path: str | os.PathLike[str]) -> str:
    """The SHA-256 (hex) of a file's bytes."""
    digest = hashlib.sha256()
    with open_input(path) as fh:
        for block in iter(lambda: fh.read(1 << 20), b""):
            digest.update(block)
    return digest.hexdigest()


def now() -> str:
    """The current time, UTC, ISO 8601 with microseconds."""
    return dt.datetime.now(dt.timezone.utc).isoformat(timespec="microseconds")


def certificate_of(
    instance: Instance,
    result: Result,
    task: Task,
    *,
    started: str,
    finished: str,
    source: str | os.PathLike[str] | None = None,
) -> dict[str, Any]:
    """The certificate of ``result``, the answer to ``task`` on ``instance``.

    Parameters
    ----------
    instance, result, task
        What was solved, the answer, and the validated call that produced it.
    started, finished
        When the solve began and ended (:func:`now`).
    source
        Where the instance came from: a bundled name or a file path (its bytes are hashed
        too). ``None`` when it was built in memory.

    Returns
    -------
    dict
        A JSON-ready document, valid under :data:`SCHEMA_PATH` and every check of
        :func:`check_document`.
    """
    from uavplan.versions import installed_versions  # the public face lists the solvers

    options = {k: _plain(v) for k, v in task.options.items() if k not in NOT_RECORDED}
    document: dict[str, Any] = {
        "format": FORMAT,
        "format_version": FORMAT_VERSION,
        "instance": _instance_block(instance, result, source),
        "software": installed_versions(),
        "solve": {
            "problem": result.problem,
            "method": result.method,
            "objective": result.objective,
            "backend": options.get("backend"),
            "formulation": options.get("formulation"),
            "options": options,
            "time_limit": task.time_limit,
            "started": started,
            "finished": finished,
            "runtime_s": result.runtime,
        },
        "status": result.status.value,
        "reason": result.reason,
        "front": [_point(result, p) for p in result.front],
    }
    document = _plain(document)
    check_document(document, "certificate")  # what verify would refuse is never written
    return document


def write_certificate(document: Mapping[str, Any], path: str | os.PathLike[str]) -> None:
    """Write ``document`` as strict JSON, atomically (all or nothing)."""
    text = json.dumps(document, indent=2, allow_nan=False) + "\n"
    with atomic_path(path) as tmp, open(tmp, "w", encoding="utf-8") as fh:
        fh.write(text)


def read_certificate(path: str | os.PathLike[str]) -> dict[str, Any]:
    """The certificate in ``path``, every field validated
    (:func:`~uavplan.solvers.certificates.certificate.check_document`).

    Raises
    ------
    CertificateError
        If the file cannot be read, is not strict JSON, or a field is refused (the message
        names the field).
    """
    label = os.fspath(path)
    try:
        text = read_input(path).decode("utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        reason = exc.strerror if isinstance(exc, OSError) and exc.strerror else str(exc)
        raise CertificateError(f"{label}: cannot be read ({reason})") from None
    try:
        document = strict_loads(text)
    except ValueError as exc:
        raise CertificateError(f"{label}: not a JSON document ({exc})") from None
    check_document(document, label)
    return document  # type: ignore[no-any-return]


def check_document(document: object, label: str) -> None:
    """Refuse a document that is no certificate, naming the first field refused: a number no
    double holds, then the schema, then what the schema cannot say (the problem's methods,
    each method's objectives and options, the fractions, the settings: :mod:`.certificate_fields`)
    and the zones.

    Raises
    ------
    CertificateError
        ``"<label>: field <path>: <why>"``.
    """
    why = overflow(document)
    if why is not None:
        raise CertificateError(f"{label}: {why}")
    validate(document, label)
    assert isinstance(document, dict)
    why = registry_error(document)
    if why is not None:
        raise CertificateError(f"{label}: {why}")
    _zones_valid(document, label)


def _zones_valid(document: dict[str, Any], label: str) -> None:
    """Refuse a document whose zones the schema admits but no instance could hold (a
    non-positive radius, an inverted box), naming the zone and its field."""
    listed = document["instance"].get("zones")
    if not listed:
        return
    try:
        as_zones(listed)
    except ValueError as exc:
        zone, reason = str(exc).split(": ", 1)
        raise CertificateError(
            f"{label}: field instance.zones[{zone.split()[1]}]: {reason}"
        ) from None


def validate(document: object, label: str) -> None:
    """Refuse a document that breaks the schema, naming the first field that does.

    The walk of :mod:`.schema_walk` decides; only a document it refuses is handed to
    jsonschema, whose first error (by field) names the field.
    """
    if conforms(document, _schema()):
        return
    errors = sorted(_validator().iter_errors(document), key=lambda e: list(e.absolute_path))
    if errors:
        first = errors[0]
        where = "".join(f"[{p}]" if isinstance(p, int) else f".{p}" for p in first.absolute_path)
        field = where.lstrip(".") or "(the document)"
        # jsonschema quotes the whole value at fault: quote it as every message does
        message = first.message.replace(repr(first.instance), quote(first.instance))
        raise CertificateError(f"{label}: field {cut(field)}: {cut(message, 4 * QUOTED)}")


@cache
def _schema() -> dict[str, Any]:
    schema = json.loads(SCHEMA_PATH.read_text(encoding="utf-8"))
    check_keywords(schema)
    return schema  # type: ignore[no-any-return]


@cache
def _validator() -> Any:
    import jsonschema  # imported only to name what a refused document breaks

    return jsonschema.Draft202012Validator(_schema())


def _no_constant(name: str) -> None:
    raise ValueError(f"{name} is not a JSON number")


def _instance_block(
    instance: Instance, result: Result, source: str | os.PathLike[str] | None
) -> dict[str, Any]:
    path = None if source is None else Path(source)
    from_file = path is not None and path.is_file()
    return {
        "name": instance.name,
        "source": None if source is None else os.fspath(source),
        "sha256": instance_digest(instance),
        "file_sha256": file_digest(path) if from_file and path is not None else None,
        "points": instance.n,
        "parameters": instance.params.as_dict(),
        "zones": [zone_to_dict(z) for z in instance.zones],
        "turning": None if result.turning is None else result.turning.as_dict(),
        "reliability": None if result.reliability is None else result.reliability.as_dict(),
    }


def _point(result: Result, point: Any) -> dict[str, Any]:
    report = point.report
    out = {
        "corrections": point.corrections,
        "length": point.length,
        "path": list(point.path),
        "status": point.status.value,
        "bound": point.bound,
        "gap": point.gap,
        "proved_by": result.proved_by(point),
        "waypoints": report.waypoint_records(),
    }
    if report.turning is not None:
        out["chord_length"] = report.chord_length
        out["lower_bound"] = point.lower_bound
    if report.reliability is not None:
        out["probability"] = report.probability
        out["probability_fraction"] = str(report.exact_probability)
        out["probability_bound"] = point.probability_bound
    return out


def _plain(value: Any) -> Any:
    """``value`` as plain JSON types: settings by their ``as_dict``, then the package's one
    strict-JSON rule (:func:`~uavplan.model.strict_json.finite`: tuples as lists, numpy
    scalars as Python numbers, a non-finite float as ``None``); anything else as its text."""
    if hasattr(value, "as_dict"):
        return _plain(value.as_dict())
    if isinstance(value, Mapping):
        return {str(k): _plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    out = finite(value)
    return out if out is None or isinstance(out, (bool, int, float, str)) else str(out)


__all__ = [
    "FORMAT",
    "FORMAT_VERSION",
    "SCHEMA_PATH",
    "CertificateError",
    "certificate_of",
    "check_document",
    "file_digest",
    "instance_digest",
    "now",
    "read_certificate",
    "validate",
    "write_certificate",
]
