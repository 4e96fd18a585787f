"""What every layout reads into: cells parsed to numbers, point records, parameters, and the
:class:`~uavplan.model.instance.Instance` assembled from them.

Each function raises :class:`~uavplan.model.instance_error.InstanceError` naming the file
(``label``), the row and the field, so that every reader reports a bad cell alike. A cell is
judged against the ranges of :mod:`uavplan.model.accepted_input` as it is read, so that nothing
out of range reaches an array.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, fields, replace

import numpy as np

from .accepted_input import coordinate_issue, id_issue, name_issue, points_issue
from .instance import Instance
from .instance_error import InstanceError
from .kinds import Kind
from .parameters import ParameterError, Parameters
from .quoting import cut, quote

PARAMETER_NAMES = [f.name for f in fields(Parameters)]
"""Every field of :class:`Parameters`, in order."""

REQUIRED_PARAMETERS = ["alpha1", "alpha2", "beta1", "beta2", "theta", "delta"]
"""The parameters without a default, which a file or the caller must give."""


@dataclass
class PointRecord:
    """One point as read, with the row it came from."""

    row: int
    point: int
    xyz: tuple[float, float, float]
    kind: Kind
    unreliable: bool


SHOWN = 40
"""The most characters of a cell quoted in a message."""


def shown(cell: object) -> str:
    """A cell as quoted in a message: stripped, and cut to :data:`SHOWN` characters."""
    try:
        text = str(cell).strip()
    except ValueError:  # an integer with more digits than Python converts to text
        return "<a very long number>"
    return quote(cut(text, SHOWN))


def read_number(label: str, row: int, field: str, cell: object) -> float:
    """A finite number from a cell (text or a spreadsheet's number)."""
    try:
        value = float(cell) if isinstance(cell, (int, float)) else float(str(cell).strip())
    except ValueError:
        raise InstanceError(label, f"not a number: {shown(cell)}", row, field) from None
    except OverflowError:  # an integer cell beyond any double
        value = math.inf
    if not math.isfinite(value):
        raise InstanceError(label, f"must be finite, got {shown(cell)}", row, field)
    return value


def read_integer(label: str, row: int, field: str, cell: object) -> int:
    """A point number from a cell; ``5.0`` counts as 5, ``5.5`` is refused, and so is any
    magnitude above ``2**53 - 1`` (:data:`~uavplan.model.accepted_input.MAX_ID`)."""
    value = read_number(label, row, field, cell)
    issue = id_issue(value)
    if issue is not None:
        raise InstanceError(label, f"{issue}: {shown(cell)}", row, field)
    return int(value)


def read_flag(label: str, row: int, cell: object) -> bool:
    """The unreliable flag from a cell: ``0`` or ``1`` (``0.0``, ``1.0`` from a spreadsheet)."""
    text = str(cell).strip() if isinstance(cell, str) else str(cell)
    if text in ("0", "1", "0.0", "1.0"):
        return text.startswith("1")
    raise InstanceError(
        label, f"unknown flag code {shown(cell)} (expected 0 or 1)", row, "unreliable"
    )


def read_coordinate(label: str, row: int, field: str, cell: object) -> float:
    """A coordinate (m) from a cell: finite, of magnitude at most ``1e9``
    (:data:`~uavplan.model.accepted_input.MAX_COORDINATE`)."""
    value = read_number(label, row, field, cell)
    issue = coordinate_issue(value)
    if issue is not None:
        raise InstanceError(label, f"{issue}: {shown(cell)}", row, field)
    return value


def read_xyz(label: str, row: int, cells: list) -> tuple[float, float, float]:
    """The coordinates from the three cells ``x, y, z``."""
    x, y, z = (read_coordinate(label, row, f, c) for f, c in zip("xyz", cells))
    return x, y, z


def count_points(label: str, records: list[PointRecord], row: int) -> None:
    """Refuse a point on ``row`` beyond the most an instance may have
    (:data:`~uavplan.model.accepted_input.MAX_POINTS`); call it before each record is added."""
    issue = points_issue(len(records) + 1)
    if issue is not None:
        raise InstanceError(label, f"this point makes {issue}", row)


def build_parameters(
    label: str,
    base: Parameters | None,
    overrides: Mapping[str, object],
    rows: Mapping[str, int] | None = None,
) -> Parameters:
    """Build the parameters: ``base`` with ``overrides`` replaced, or ``overrides`` alone.

    An invalid value is reported with its field and, from ``rows``, the header row it came
    from.
    """
    unknown = [k for k in overrides if k not in PARAMETER_NAMES]
    if unknown:
        raise InstanceError(label, f"unknown parameter {unknown[0]!r}", field=unknown[0])
    if base is None:
        missing = [k for k in REQUIRED_PARAMETERS if k not in overrides]
        if missing:
            raise InstanceError(
                label,
                "a contest file carries no parameters: give a parameter set or all of "
                + ", ".join(REQUIRED_PARAMETERS)
                + f" (missing {', '.join(missing)})",
                field="parameters",
            )
    try:
        if base is None:
            return Parameters(**overrides)  # type: ignore[arg-type]
        return replace(base, **overrides)  # type: ignore[arg-type]
    except ParameterError as exc:
        row = (rows or {}).get(exc.field)
        raise InstanceError(label, exc.reason, row, exc.field) from None


def assemble(records: list[PointRecord], label: str, params: Parameters, name: str) -> Instance:
    """The instance of ``records``: at least two points and at most
    :data:`~uavplan.model.accepted_input.MAX_POINTS`, unique numbers, one A and one B, and an
    accepted name."""
    if len(records) < 2:
        raise InstanceError(label, f"expected at least two points, found {len(records)}")
    too_many = points_issue(len(records))
    if too_many is not None:
        raise InstanceError(label, too_many, records[-1].row)
    bad_name = name_issue(name)
    if bad_name is not None:
        raise InstanceError(label, bad_name, field="name")
    seen: dict[int, int] = {}
    for rec in records:
        if rec.point in seen:
            raise InstanceError(
                label,
                f"duplicate point number {rec.point} (first on row {seen[rec.point]})",
                rec.row,
                "id",
            )
        seen[rec.point] = rec.row
    for kind in (Kind.START, Kind.END):
        rows = [rec.row for rec in records if rec.kind is kind]
        if len(rows) != 1:
            where = f" (rows {', '.join(map(str, rows))})" if rows else ""
            raise InstanceError(
                label,
                f"expected exactly one {kind.label} point, found {len(rows)}{where}",
                rows[1] if len(rows) > 1 else None,
                "kind",
            )
    return Instance(
        ids=np.array([r.point for r in records], dtype=np.int64),
        coords=np.array([r.xyz for r in records], dtype=float),
        kinds=np.array([int(r.kind) for r in records], dtype=np.int8),
        unreliable=np.array([r.unreliable for r in records], dtype=bool),
        params=params,
        name=name,
    )
