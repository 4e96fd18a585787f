"""The project's own CSV format, which carries its parameters.

A header block of ``# key = value`` lines (each a line of TOML) carries ``name`` and every
field of :class:`~uavplan.model.parameters.Parameters`, each at most once; lines starting with
``#`` without an ``=`` are comments. The name is a TOML string under the rule for names (no
control, format or line-break character: :func:`~uavplan.model.accepted_input.name_issue`),
so every name an instance can have is written and read back as itself. Then the header
``id,x,y,z,kind,unreliable`` and one point a row, with ``kind`` one of ``start, end, vertical,
horizontal`` and ``unreliable`` ``0`` or ``1``.
Coordinates are in metres, written with the shortest representation that reads back to the
same double (``repr``).

No-fly zones (:mod:`uavplan.model.zones`) are header lines of their own, one zone a line and
as many as needed, numbered 0, 1, ... in file order, each a TOML inline table::

    # zone = {shape = "sphere", x = 1000.0, y = 2000.0, z = 500.0, radius = 300.0}
    # zone = {shape = "cylinder", x = 5000.0, y = 0.0, radius = 800.0, bottom = 0.0, top = 4000.0}
    # zone = {shape = "cylinder", x = 9000.0, y = 0.0, radius = 800.0}
    # zone = {shape = "box", xmin = 0.0, ymin = 0.0, zmin = 0.0, xmax = 9.0, ymax = 9.0, zmax = 9.0}

A cylinder without ``bottom`` or ``top`` is unbounded that way; any zone may carry a ``name``.
"""

from __future__ import annotations

import csv
import io
import math
import sys
from collections.abc import Mapping
from pathlib import Path

from .accepted_input import derived_name, name_issue
from .instance import Instance
from .instance_error import InstanceError
from .kinds import Kind
from .nesting import NestingError, parse_bounded
from .parameters import Parameters
from .point_records import (
    PARAMETER_NAMES,
    REQUIRED_PARAMETERS,
    PointRecord,
    assemble,
    build_parameters,
    count_points,
    read_flag,
    read_integer,
    read_xyz,
)
from .quoting import quote
from .zones import Zone, zone_from_dict, zone_to_dict

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover
    import tomli as tomllib

OWN_HEADER = ["id", "x", "y", "z", "kind", "unreliable"]
"""The column header of the own format."""


def is_own(text: str) -> bool:
    """Whether ``text`` is in the own format: its first non-blank line is a ``#`` line or the
    ``id,...`` header (a contest file starts with a number)."""
    for line in text.splitlines():
        stripped = line.strip()
        if stripped:
            return stripped.startswith("#") or stripped.split(",")[0].strip().lower() == "id"
    return False


def own_text(instance: Instance) -> str:
    """``instance`` written in the own format."""
    out = io.StringIO()
    out.write("# uavplan instance: errors in units, delta in units per metre, lengths in metres\n")
    out.write(f"# name = {_toml_string(instance.name)}\n")
    for key, value in instance.params.as_dict().items():
        out.write(f"# {key} = {value!r}\n")
    for zone in instance.zones:
        out.write(f"# zone = {_toml_table(zone_to_dict(zone))}\n")
    writer = csv.writer(out, lineterminator="\n")
    writer.writerow(OWN_HEADER)
    for i in range(instance.n):
        x, y, z = (repr(float(c)) for c in instance.coords[i])
        kind = instance.kind(i).label
        writer.writerow([int(instance.ids[i]), x, y, z, kind, int(instance.unreliable[i])])
    return out.getvalue()


def parse_own(
    text: str, label: str, overrides: Mapping[str, float], base: Parameters | None = None
) -> Instance:
    """The instance of an own-format text.

    ``base``, when given, replaces the parameters of the header block; ``overrides`` replace
    single values of either.
    """
    lines = text.splitlines()
    values, where, header_row, zone_lines = _header_block(lines, label)
    header = [c.strip().lower() for c in lines[header_row - 1].split(",")] if lines else []
    if header != OWN_HEADER:
        raise InstanceError(
            label, f"expected the header {','.join(OWN_HEADER)}", header_row, "header"
        )
    params = _parameters(label, values, where, header_row, overrides, base)
    name = values.get("name", derived_name(Path(label).stem))
    issue = name_issue(name)
    if issue is not None:
        raise InstanceError(label, issue, where.get("name"), "name")
    records = _records(lines, header_row, label)
    zones = _zones(zone_lines, label)
    instance = assemble(records, label, params, str(name))
    if not zones:
        return instance
    try:
        return instance.with_zones(zones)
    except ValueError as exc:  # a zone holding A or B: reported on the zone's own line
        k = int(str(exc).split(":")[0].split()[1])
        raise InstanceError(label, str(exc).split(": ", 1)[1], zone_lines[k][0], "zone") from None


def _toml_table(record: dict[str, object]) -> str:
    """A zone's mapping as a TOML inline table (numbers by ``repr``, so they read back)."""
    cells = []
    for key, value in record.items():
        if isinstance(value, str):
            text = _toml_string(value)
        elif value == math.inf:
            text = "inf"
        elif value == -math.inf:
            text = "-inf"
        else:
            text = repr(float(value))  # type: ignore[arg-type]
        cells.append(f"{key} = {text}")
    return "{" + ", ".join(cells) + "}"


def _zones(zone_lines: list[tuple[int, object]], label: str) -> list[Zone]:
    """The zones of the header's ``zone`` lines; a bad one is reported on its line."""
    zones = []
    for line_no, record in zone_lines:
        try:
            zones.append(zone_from_dict(record))  # type: ignore[arg-type]
        except (TypeError, ValueError) as exc:
            text = str(exc)
            field = "zone"
            if text.startswith("field '"):
                field, text = text[7:].split("': ", 1)
            raise InstanceError(label, text, line_no, field) from None
    return zones


def _toml_string(text: str) -> str:
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"') + '"'


def _header_block(
    lines: list[str], label: str
) -> tuple[dict[str, object], dict[str, int], int, list[tuple[int, object]]]:
    """The header block's values, the line of each, the line after the block (the
    header's, 1-based), and the zone lines (line, table)."""
    values: dict[str, object] = {}
    where: dict[str, int] = {}
    zone_lines: list[tuple[int, object]] = []
    line_no = 0
    for line_no, line in enumerate(lines, start=1):
        stripped = line.strip()
        if not stripped.startswith("#"):
            break
        body = stripped.lstrip("#").strip()
        if "=" not in body:
            continue  # a comment line
        try:
            parsed = parse_bounded(tomllib.loads, body)
        except (tomllib.TOMLDecodeError, NestingError) as exc:
            what = "zone" if body.split("=", 1)[0].strip() == "zone" else "parameters"
            line = "zone line" if what == "zone" else "header line"
            raise InstanceError(label, f"bad {line} {quote(body)} ({exc})", line_no, what) from None
        for key, value in parsed.items():
            if key == "zone":
                zone_lines.append((line_no, value))
                continue
            if key != "name" and key not in PARAMETER_NAMES:
                raise InstanceError(label, f"unknown header key {quote(key)}", line_no, key)
            if key in where:
                first = f"first on line {where[key]}"
                raise InstanceError(
                    label, f"duplicate header key {quote(key)} ({first})", line_no, key
                )
            values[key], where[key] = value, line_no
    return values, where, line_no, zone_lines


def _parameters(
    label: str,
    values: Mapping[str, object],
    where: Mapping[str, int],
    header_row: int,
    overrides: Mapping[str, float],
    base: Parameters | None,
) -> Parameters:
    """The parameters of the header block (or ``base``) with ``overrides``; a bad value is
    reported on the header line it came from."""
    missing = [k for k in REQUIRED_PARAMETERS if k not in values and k not in overrides]
    if missing and base is None:
        raise InstanceError(
            label, f"missing from the header block: {', '.join(missing)}", header_row, missing[0]
        )
    if base is not None:
        return build_parameters(label, base, overrides)
    params_in = {k: v for k, v in values.items() if k != "name"}
    rows = {k: row for k, row in where.items() if k not in overrides}
    return build_parameters(label, None, {**params_in, **overrides}, rows)


def _records(lines: list[str], header_row: int, label: str) -> list[PointRecord]:
    """The point rows after the header, blank rows skipped."""
    # The whole body is split into cells first, so that a CSV error is raised before any
    # row's content is judged.
    body_rows = [
        (r + header_row, cells)
        for r, cells in enumerate(csv.reader(io.StringIO("\n".join(lines[header_row:]))), start=1)
    ]
    records: list[PointRecord] = []
    for row, cells in body_rows:
        if not any(c.strip() for c in cells):
            continue
        if len(cells) != 6:
            raise InstanceError(label, f"expected 6 columns, found {len(cells)}", row, "columns")
        count_points(label, records, row)
        xyz = read_xyz(label, row, cells[1:4])
        try:
            kind = Kind.from_label(cells[4])
        except ValueError as exc:
            raise InstanceError(label, str(exc), row, "kind") from None
        records.append(
            PointRecord(
                row,
                read_integer(label, row, "id", cells[0]),
                xyz,
                kind,
                read_flag(label, row, cells[5]),
            )
        )
    return records
