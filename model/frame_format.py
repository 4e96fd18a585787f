"""Instances as :class:`pandas.DataFrame`: one point a row, columns ``id, x, y, z, kind`` and
optionally ``unreliable``.

The frame is read as the files are: each cell by the readers of
:mod:`uavplan.model.point_records`, so that a bad cell is the same one-line
:class:`~uavplan.model.instance_error.InstanceError`, naming the row and the field. The row is
the 0-based position in the frame (``frame.iloc[row]``), whatever its index. ``kind`` takes
the project's labels (``start``, ``end``, ``vertical``, ``horizontal``, any case), the contest's
codes (``-1``, ``2``, ``1``, ``0`` as numbers or text, ``A点``, ``B点``) or
:class:`~uavplan.model.kinds.Kind` members; ``unreliable`` takes ``0``, ``1``, ``False`` and
``True``, and is 0 for every point when the column is absent. Any other column is refused, so
that a misspelt ``unreliable`` cannot pass for an absent one.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import pandas as pd

from .contest_format import CONTEST_KINDS
from .instance_error import InstanceError
from .kinds import Kind
from .parameters import DATASET_PARAMETERS, Parameters
from .point_records import (
    PointRecord,
    assemble,
    count_points,
    read_flag,
    read_integer,
    read_xyz,
    shown,
)
from .quoting import quote

if TYPE_CHECKING:
    from .instance import Instance

FRAME_LABEL = "frame"
"""The source every :class:`InstanceError` of a frame names."""

REQUIRED_COLUMNS = ("id", "x", "y", "z", "kind")
"""The columns a frame must have."""

COLUMNS = (*REQUIRED_COLUMNS, "unreliable")
"""Every column a frame may have, in the order :func:`frame_of` writes them."""


def frame_of(instance: Instance) -> pd.DataFrame:
    """``instance`` as a frame: ``id`` (int64), ``x``, ``y``, ``z`` (float64), ``kind`` (the
    labels) and ``unreliable`` (bool), one point a row in the instance's order."""
    return pd.DataFrame(
        {
            "id": instance.ids.copy(),
            "x": instance.coords[:, 0].copy(),
            "y": instance.coords[:, 1].copy(),
            "z": instance.coords[:, 2].copy(),
            "kind": [Kind(int(k)).label for k in instance.kinds],
            "unreliable": instance.unreliable.copy(),
        },
        columns=list(COLUMNS),
    )


def parse_frame(frame: pd.DataFrame, params: Parameters | str, name: str) -> Instance:
    """The instance of ``frame`` under ``params`` (a :class:`Parameters` or a data set name).

    Raises
    ------
    TypeError
        If ``frame`` is not a :class:`pandas.DataFrame`.
    InstanceError
        For a missing, repeated or unknown column, a bad cell (naming its row and field), an
        unknown parameter set or a bad name, or an instance the loaders would refuse.
    """
    if not isinstance(frame, pd.DataFrame):
        raise TypeError(f"expected a pandas DataFrame, got {type(frame).__name__}")
    label = FRAME_LABEL
    base = _parameters(label, params)
    columns = _columns(label, frame)
    cells = {c: frame.iloc[:, i].tolist() for c, i in columns.items()}
    flags = cells.get("unreliable", [0] * len(frame))
    records: list[PointRecord] = []
    for row in range(len(frame)):
        count_points(label, records, row)
        xyz = read_xyz(label, row, [cells["x"][row], cells["y"][row], cells["z"][row]])
        flag = flags[row]
        records.append(
            PointRecord(
                row,
                read_integer(label, row, "id", cells["id"][row]),
                xyz,
                _kind(label, row, cells["kind"][row]),
                read_flag(label, row, int(flag) if isinstance(flag, bool) else flag),
            )
        )
    return assemble(records, label, base, name)


def _parameters(label: str, params: Parameters | str) -> Parameters:
    # A frame carries no parameters, so, as for a contest file, they must be given.
    if isinstance(params, Parameters):
        return params
    if isinstance(params, str) and params in DATASET_PARAMETERS:
        return DATASET_PARAMETERS[params]
    known = ", ".join(DATASET_PARAMETERS)
    raise InstanceError(
        label,
        f"expected a Parameters object or a parameter set ({known}), got {quote(params)}",
        field="params",
    )


def _columns(label: str, frame: pd.DataFrame) -> dict[str, int]:
    """The position of each column, its name stripped and lower-cased as in a file's header."""
    found: dict[str, int] = {}
    for i, column in enumerate(frame.columns):
        key = column.strip().lower() if isinstance(column, str) else column
        if key not in COLUMNS:
            expected = ", ".join(REQUIRED_COLUMNS) + " and optionally unreliable"
            raise InstanceError(label, f"unknown column {quote(column)} (expected {expected})")
        if key in found:
            raise InstanceError(label, f"column {quote(key)} appears more than once", field=key)
        found[key] = i
    missing = [c for c in REQUIRED_COLUMNS if c not in found]
    if missing:
        raise InstanceError(label, f"missing column {quote(missing[0])}", field=missing[0])
    return found


def _kind(label: str, row: int, cell: object) -> Kind:
    """A label, a contest code or a :class:`Kind` member."""
    if isinstance(cell, Kind):
        return cell
    if isinstance(cell, str) and cell.strip().upper() in Kind.__members__:
        return Kind[cell.strip().upper()]
    text = "".join(str(cell).split())
    if text.endswith(".0"):
        text = text[:-2]
    if text in CONTEST_KINDS:
        return CONTEST_KINDS[text]
    labels = ", ".join(k.label for k in Kind)
    raise InstanceError(
        label,
        f"unknown kind {shown(cell)} (expected {labels}, or a code -1, 0, 1, 2, A点, B点)",
        row,
        "kind",
    )
