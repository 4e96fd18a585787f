"""Reading and writing instances.

Three layouts are read:

* **contest CSV** -- headerless, six columns ``id, x, y, z, kind, flag`` with kind ``-1`` (A),
  ``2`` (B), ``1`` (vertical), ``0`` (horizontal) and flag ``1`` for an unreliable point; the
  parameters are not in the file and must be given.
* **contest XLSX** -- the official attachments: two header rows, then the same six columns with
  the kinds of A and B written ``A点`` / ``B点``; parameters must be given.
* **own CSV** -- the project's format, written by :func:`write_instance`. A header block of
  ``# key = value`` lines (each a line of TOML) carries ``name`` and every field of
  :class:`Parameters`; then the header ``id,x,y,z,kind,unreliable`` and one point a row, with
  ``kind`` one of ``start, end, vertical, horizontal`` and ``unreliable`` ``0`` or ``1``.
  Coordinates in metres, written with the shortest representation that reads back to the same
  double.

Every problem found while reading raises :class:`InstanceError`, whose one-line message names
the file, the row (1-based line or spreadsheet row) and the field.
"""

from __future__ import annotations

import csv
import io
import math
import os
import sys
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, fields, replace
from importlib import resources
from pathlib import Path

import numpy as np

from .arcs import reachability_issue
from .files import atomic_path
from .instance import Instance
from .kinds import Kind
from .parameters import DATASET_PARAMETERS, ParameterError, Parameters

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover
    import tomli as tomllib

OWN_HEADER = ["id", "x", "y", "z", "kind", "unreliable"]
PARAMETER_NAMES = [f.name for f in fields(Parameters)]
REQUIRED_PARAMETERS = ["alpha1", "alpha2", "beta1", "beta2", "theta", "delta"]


class InstanceError(ValueError):
    """Bad instance input. ``str()`` is one line naming the file, row and field."""

    def __init__(
        self, source: str, message: str, row: int | None = None, field: str | None = None
    ) -> None:
        self.source, self.row, self.field, self.message = source, row, field, message
        parts = [source]
        if row is not None:
            parts.append(f"row {row}")
        if field is not None:
            parts.append(f"field '{field}'")
        super().__init__(": ".join(parts + [message]))


@dataclass
class _Record:
    row: int
    point: int
    xyz: tuple[float, float, float]
    kind: Kind
    unreliable: bool


def bundled_names() -> list[str]:
    """Names of the instances shipped with the package."""
    root = resources.files("uavplan.data")
    return sorted(p.name[:-4] for p in root.iterdir() if p.name.endswith(".csv"))


def load_bundled(name: str, params: Parameters | str | None = None, **overrides: float) -> Instance:
    """Load a bundled instance by name (``dataset1``, ``dataset2``); ``params`` and
    ``overrides`` replace its parameters as in :func:`load`."""
    if name not in bundled_names():
        raise InstanceError(
            name, f"no bundled instance of that name (bundled: {', '.join(bundled_names())})"
        )
    text = (resources.files("uavplan.data") / f"{name}.csv").read_text(encoding="utf-8")
    return _finish(_parse_own(text, name, overrides, _resolve_params(name, params)), name)


def load(
    source: str | os.PathLike[str],
    params: Parameters | str | None = None,
    **overrides: float,
) -> Instance:
    """Load an instance from a bundled name or a file in any supported layout.

    Parameters
    ----------
    source
        A bundled name (see :func:`bundled_names`) or the path of a contest CSV, contest XLSX
        or own CSV file. An existing file wins over a bundled name.
    params
        Parameters: a :class:`Parameters` object or a data set name (``"dataset1"``).
        Required for a contest file (unless all six limits and rates are in ``overrides``);
        for an own file or a bundled name it replaces the parameters the file carries.
    **overrides
        Individual parameter values (``theta=25``) replacing those of the file or ``params``.

    Raises
    ------
    InstanceError
        On any problem with the input, including parameters under which no chain of legs joins
        A to B.
    """
    path = Path(source)
    label = str(source)
    if not path.is_file():
        if path.suffix == "" and str(source) in bundled_names():
            return load_bundled(str(source), params, **overrides)
        raise InstanceError(
            label, f"no such file or bundled instance (bundled: {', '.join(bundled_names())})"
        )
    base = _resolve_params(label, params)
    try:
        if path.suffix.lower() in (".xlsx", ".xlsm"):
            instance = _parse_xlsx(path, label, base, overrides)
        else:
            text = path.read_text(encoding="utf-8-sig")
            if _is_own(text):
                instance = _parse_own(text, label, overrides, base)
            else:
                instance = _parse_contest_rows(_csv_rows(text), label, base, overrides)
    except UnicodeDecodeError as exc:
        raise InstanceError(label, f"not a UTF-8 text file ({exc.reason})") from None
    except csv.Error as exc:
        raise InstanceError(label, f"not a readable CSV file ({exc})") from None
    except OSError as exc:
        raise InstanceError(label, exc.strerror or str(exc)) from None
    return _finish(instance, label)


def write_instance(instance: Instance, path: str | os.PathLike[str]) -> None:
    """Write ``instance`` in the project's own CSV format, atomically (all or nothing)."""
    out = io.StringIO()
    out.write("# uavplan instance: errors in units, delta in units per metre, lengths in metres\n")
    out.write(f"# name = {_toml_string(instance.name)}\n")
    for key, value in instance.params.as_dict().items():
        out.write(f"# {key} = {value!r}\n")
    writer = csv.writer(out, lineterminator="\n")
    writer.writerow(OWN_HEADER)
    for i in range(instance.n):
        x, y, z = (repr(float(c)) for c in instance.coords[i])
        kind = instance.kind(i).label
        writer.writerow([int(instance.ids[i]), x, y, z, kind, int(instance.unreliable[i])])
    with atomic_path(path) as tmp, open(tmp, "w", encoding="utf-8", newline="") as fh:
        fh.write(out.getvalue())


# -- parsing ------------------------------------------------------------------------------------


def _toml_string(text: str) -> str:
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"') + '"'


def _resolve_params(label: str, params: Parameters | str | None) -> Parameters | None:
    if params is None or isinstance(params, Parameters):
        return params
    if params not in DATASET_PARAMETERS:
        known = ", ".join(DATASET_PARAMETERS)
        raise InstanceError(
            label, f"unknown parameter set {params!r} (known: {known})", field="params"
        )
    return DATASET_PARAMETERS[params]


def _is_own(text: str) -> bool:
    for line in text.splitlines():
        stripped = line.strip()
        if stripped:
            return stripped.startswith("#") or stripped.split(",")[0].strip().lower() == "id"
    return False


def _csv_rows(text: str) -> Iterable[tuple[int, list[str]]]:
    for line_no, row in enumerate(csv.reader(io.StringIO(text)), start=1):
        if any(cell.strip() for cell in row):
            yield line_no, row


def _number(label: str, row: int, field: str, cell: object) -> float:
    try:
        value = float(str(cell).strip()) if not isinstance(cell, (int, float)) else float(cell)
    except ValueError:
        raise InstanceError(label, f"not a number: {str(cell).strip()!r}", row, field) from None
    if not math.isfinite(value):
        raise InstanceError(label, f"must be finite, got {str(cell).strip()!r}", row, field)
    return value


def _integer(label: str, row: int, field: str, cell: object) -> int:
    value = _number(label, row, field, cell)
    if value != int(value):
        raise InstanceError(label, f"not an integer: {str(cell).strip()!r}", row, field)
    return int(value)


def _flag(label: str, row: int, cell: object) -> bool:
    text = str(cell).strip()
    if text in ("0", "1", "0.0", "1.0"):
        return text.startswith("1")
    raise InstanceError(label, f"unknown flag code {text!r} (expected 0 or 1)", row, "unreliable")


_CONTEST_KINDS = {
    "-1": Kind.START,
    "2": Kind.END,
    "1": Kind.VERTICAL,
    "0": Kind.HORIZONTAL,
    "A点": Kind.START,
    "B点": Kind.END,
    "A": Kind.START,
    "B": Kind.END,
}


def _contest_kind(label: str, row: int, cell: object) -> Kind:
    text = "".join(str(cell).split())
    if text.endswith(".0"):
        text = text[:-2]
    if text not in _CONTEST_KINDS:
        raise InstanceError(
            label,
            f"unknown kind code {str(cell).strip()!r} (expected -1, 0, 1, 2, A点 or B点)",
            row,
            "kind",
        )
    return _CONTEST_KINDS[text]


def _contest_record(label: str, row: int, cells: list[object]) -> _Record:
    while cells and (cells[-1] is None or str(cells[-1]).strip() == ""):
        cells = cells[:-1]
    if len(cells) != 6:
        raise InstanceError(label, f"expected 6 columns, found {len(cells)}", row, "columns")
    xyz = tuple(_number(label, row, f, c) for f, c in zip("xyz", cells[1:4]))
    return _Record(
        row,
        _integer(label, row, "id", cells[0]),
        xyz,  # type: ignore[arg-type]
        _contest_kind(label, row, cells[4]),
        _flag(label, row, cells[5]),
    )


def _parse_contest_rows(
    rows: Iterable[tuple[int, list]],
    label: str,
    params: Parameters | None,
    overrides: Mapping[str, float],
) -> Instance:
    records = [_contest_record(label, row, list(cells)) for row, cells in rows]
    return _assemble(records, label, _parameters(label, params, overrides), Path(label).stem)


def _parse_xlsx(
    path: Path, label: str, params: Parameters | None, overrides: Mapping[str, float]
) -> Instance:
    import warnings

    import openpyxl

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # openpyxl warns about unused sheet extensions
        try:
            book = openpyxl.load_workbook(path, read_only=True, data_only=True)
            sheet = book.worksheets[0]
            rows = [
                (number, list(values))
                for number, values in enumerate(sheet.iter_rows(values_only=True), start=1)
                if number > 2 and any(v is not None and str(v).strip() for v in values)
            ]
            book.close()
        except Exception as exc:  # openpyxl raises many types for a damaged file
            raise InstanceError(label, f"not a readable .xlsx workbook ({exc})") from None
    return _parse_contest_rows(rows, label, params, overrides)


def _parse_own(
    text: str, label: str, overrides: Mapping[str, float], base: Parameters | None = None
) -> Instance:
    values: dict[str, object] = {}
    where: dict[str, int] = {}
    lines = text.splitlines()
    line_no = 0
    for line_no, line in enumerate(lines, start=1):
        stripped = line.strip()
        if not stripped.startswith("#"):
            break
        body = stripped.lstrip("#").strip()
        if "=" not in body:
            continue  # a comment line
        try:
            parsed = tomllib.loads(body)
        except tomllib.TOMLDecodeError as exc:
            raise InstanceError(
                label, f"bad header line {body!r} ({exc})", line_no, "parameters"
            ) from None
        for key, value in parsed.items():
            if key != "name" and key not in PARAMETER_NAMES:
                raise InstanceError(label, f"unknown header key {key!r}", line_no, key)
            values[key], where[key] = value, line_no
    header_row = line_no
    header = [c.strip().lower() for c in lines[header_row - 1].split(",")] if lines else []
    if header != OWN_HEADER:
        raise InstanceError(
            label, f"expected the header {','.join(OWN_HEADER)}", header_row, "header"
        )
    missing = [k for k in REQUIRED_PARAMETERS if k not in values and k not in overrides]
    if missing and base is None:
        raise InstanceError(
            label, f"missing from the header block: {', '.join(missing)}", header_row, missing[0]
        )
    params_in = {k: v for k, v in values.items() if k != "name"}
    params = (
        _parameters(
            label,
            None,
            {**params_in, **overrides},
            {k: row for k, row in where.items() if k not in overrides},
        )
        if base is None
        else _parameters(label, base, overrides)
    )
    records = []
    body_rows = [
        (r + header_row, cells)
        for r, cells in enumerate(csv.reader(io.StringIO("\n".join(lines[header_row:]))), start=1)
    ]
    for row, cells in body_rows:
        if not any(c.strip() for c in cells):
            continue
        if len(cells) != 6:
            raise InstanceError(label, f"expected 6 columns, found {len(cells)}", row, "columns")
        xyz = tuple(_number(label, row, f, c) for f, c in zip("xyz", cells[1:4]))
        try:
            kind = Kind.from_label(cells[4])
        except ValueError as exc:
            raise InstanceError(label, str(exc), row, "kind") from None
        records.append(
            _Record(
                row,
                _integer(label, row, "id", cells[0]),
                xyz,  # type: ignore[arg-type]
                kind,
                _flag(label, row, cells[5]),
            )
        )
    name = values.get("name", Path(label).stem)
    return _assemble(records, label, params, str(name))


def _parameters(
    label: str,
    base: Parameters | None,
    overrides: Mapping[str, object],
    rows: Mapping[str, int] | None = None,
) -> Parameters:
    """Build the parameters; an invalid value is reported with its field and, from ``rows``,
    the header row it came from."""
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


def _assemble(records: list[_Record], label: str, params: Parameters, name: str) -> Instance:
    if len(records) < 2:
        raise InstanceError(label, f"expected at least two points, found {len(records)}")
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


def _finish(instance: Instance, label: str) -> Instance:
    issue = reachability_issue(instance)
    if issue is not None:
        raise InstanceError(label, issue, field="parameters")
    return instance
