"""A campaign's results table: its columns, what an existing one must hold, reading and writing.

The table has one row per front point of a run (one row with empty point columns when the run
found none), with the columns of :data:`COLUMNS`. It is written atomically
(:func:`uavplan.model.files.atomic_path`): a reader sees the old table or the new one, never
part of one.

A campaign resumes onto an existing output only if it is a table the campaign could have
written; anything else is refused by :func:`read_table` with a :class:`GridError` naming the
file, the line (CSV, the header being line 1) or row (Parquet, counted from 1) and the column,
and the file is left as it was. A valid table is

- a CSV file (UTF-8, comma-separated, a header line; blank lines are skipped) or a Parquet
  file, as the output's suffix says;
- with exactly the columns of :data:`COLUMNS`, each once, in any order (a column the campaign
  does not write would be lost when it rewrites the table, so it is refused);
- whose every value is of its column's kind, as :data:`COLUMN_KINDS` declares: the instance
  a non-empty name; the method, objective and status ones a campaign can write; the seed
  empty or a non-negative integer; ``points`` a non-negative integer, ``point`` and
  ``corrections`` empty or one; ``length`` and ``exact_length`` empty or a number >= 0, ``gap``
  empty or a finite number, ``runtime_s`` a number >= 0; ``reason`` any text; ``path`` empty or
  point ids joined by ``-``. In Parquet, text columns hold strings (a null reads as empty) and
  number columns numbers;
- in which a row's ``point``, ``corrections``, ``length`` and ``path`` are given together or
  not at all, and no two rows have the same instance, method, seed and point.

A header alone is a valid table of no runs.
"""

from __future__ import annotations

import csv
import io
import math
import numbers
import re
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import pandas as pd

from .campaign_grid import METHODS, OBJECTIVES, GridError, shown
from .model.files import atomic_path, read_input
from .solvers import Status


@dataclass(frozen=True)
class Kind:
    """What one column holds: said in words for messages, and as a test of a whole column."""

    expected: str
    ok: Callable[[pd.Series], pd.Series]
    """True where a value is valid (numbers as floats, empty as NaN; text as ``str``)."""
    number: bool


def _text(expected: str, ok: Callable[[pd.Series], pd.Series]) -> Kind:
    return Kind(expected, ok, number=False)


def _one_of(names: Iterable[str]) -> Kind:
    names = list(names)
    return _text(f"one of {', '.join(names)}", lambda s: s.isin(names))


def _number(expected: str, ok: Callable[[pd.Series], pd.Series], *, empty: bool) -> Kind:
    if empty:
        return Kind(f"empty or {expected}", lambda s: s.isna() | ok(s), number=True)
    return Kind(expected, ok, number=True)


def _whole(s: pd.Series) -> pd.Series:
    return (s >= 0) & (s % 1 == 0) & s.abs().lt(math.inf)


COLUMN_KINDS: dict[str, Kind] = {
    "instance": _text("a non-empty name", lambda s: s != ""),
    "points": _number("a non-negative integer", _whole, empty=False),
    "method": _one_of(METHODS),
    "seed": _text("empty or a non-negative integer", lambda s: s.str.fullmatch("[0-9]*")),
    "objective": _one_of(OBJECTIVES),
    "status": _one_of(s.value for s in Status),
    "point": _number("a non-negative integer", _whole, empty=True),
    "corrections": _number("a non-negative integer", _whole, empty=True),
    "length": _number("a number >= 0", lambda s: s.ge(0) & s.lt(math.inf), empty=True),
    "exact_length": _number("a number >= 0", lambda s: s.ge(0) & s.lt(math.inf), empty=True),
    "gap": _number("a finite number", lambda s: s.abs().lt(math.inf), empty=True),
    "runtime_s": _number("a number >= 0", lambda s: s.ge(0) & s.lt(math.inf), empty=False),
    "reason": _text("text", lambda s: pd.Series(True, index=s.index)),
    "path": _text(
        "empty or point ids joined by '-'", lambda s: s.str.fullmatch("([0-9]+(-[0-9]+)*)?")
    ),
}
"""Every column of the table, in order, and the values it holds."""

COLUMNS = list(COLUMN_KINDS)
"""The table's columns, in the order they are written."""

KEY = ["instance", "method", "seed"]
"""The columns naming a run; a run whose key is in the table is not run again."""

POINT = ["point", "corrections", "length", "path"]
"""The columns a row with a front point fills, and a row without one leaves empty."""

_NOT_A_TABLE = "not a results table of uavplan bench"
# ASCII digits only: Python's \d, int() and float() take any script's digits too.
_DECIMAL = re.compile("[-+]?([0-9]+[.]?[0-9]*|[.][0-9]+)([eE][-+]?[0-9]+)?")
_INTEGER = re.compile("[-+]?[0-9]+")


def read_table(path: Path) -> pd.DataFrame:
    """The results table in ``path``, checked (see the module docstring).

    Raises
    ------
    GridError
        If ``path`` cannot be read or is not a valid results table.
    """
    if path.suffix.lower() == ".parquet":
        table, as_stored, where = _parquet(path)
    else:
        table, as_stored, where = _csv(path)
    for col in COLUMNS:
        kind = COLUMN_KINDS[col]
        values = table[col].astype("float64") if kind.number else table[col]
        ok = kind.ok(values).fillna(False).astype(bool) & (kind.number or values.notna())
        if not ok.all():
            i = int((~ok).to_numpy().argmax())
            given = as_stored[col].iloc[i]
            given = given.item() if hasattr(given, "item") else given
            raise GridError(
                f"{path}: {where[i]}: {col}: expected {kind.expected}, got {shown(given)}"
            )
    _check_rows(path, table, where)
    text = [c for c in COLUMNS if not COLUMN_KINDS[c].number]
    return table.astype(dict.fromkeys(text, str))


def _check_rows(path: Path, table: pd.DataFrame, where: list[str]) -> None:
    """Refuse half a front point, and two rows of the same run and point."""
    given = pd.DataFrame({c: table[c] != "" if c == "path" else table[c].notna() for c in POINT})
    half = given.any(axis=1) & ~given.all(axis=1)
    if half.any():
        i = int(half.to_numpy().argmax())
        raise GridError(f"{path}: {where[i]}: {', '.join(POINT)}: expected all four or none")
    cols = [*KEY, "point"]
    twice = table.duplicated(cols)
    if twice.any():
        i = int(twice.to_numpy().argmax())
        same = table[cols].iloc[: i + 1].duplicated(cols, keep="last")
        j = int(same.to_numpy().argmax())
        raise GridError(f"{path}: {where[i]}: {', '.join(cols)}: the same as {where[j]}")


def _columns(path: Path, header: list[str]) -> None:
    """Refuse a header that is not the campaign's columns, each once."""
    twice = [c for i, c in enumerate(header) if c in header[:i]]
    if twice:
        raise GridError(f"{path}: {_NOT_A_TABLE}: column {twice[0]} appears twice")
    missing = [c for c in COLUMNS if c not in header]
    if missing:
        raise GridError(f"{path}: {_NOT_A_TABLE}: missing columns {', '.join(missing)}")
    unknown = [c for c in header if c not in COLUMNS]
    if unknown:
        raise GridError(f"{path}: {_NOT_A_TABLE}: unknown columns {', '.join(unknown)}")


def _csv(path: Path) -> tuple[pd.DataFrame, pd.DataFrame, list[str]]:
    """The table in a CSV file, its cells as written, and the line of each row."""
    try:
        data = read_input(path)
    except OSError as exc:
        raise GridError(f"{path}: cannot read ({exc.strerror})") from None
    try:
        text = data.decode("utf-8-sig")
    except UnicodeDecodeError:
        raise GridError(f"{path}: {_NOT_A_TABLE}: not UTF-8 text") from None
    reader = csv.reader(io.StringIO(text, newline=""))
    records, where = [], []
    try:
        header = next(reader, None)
        if header is None:
            raise GridError(f"{path}: {_NOT_A_TABLE}: the file is empty")
        _columns(path, header)
        line = reader.line_num
        for record in reader:
            start, line = line + 1, reader.line_num
            if not record:
                continue
            if len(record) != len(header):
                raise GridError(
                    f"{path}: line {start}: {len(record)} fields, the header has {len(header)}"
                )
            records.append(record)
            where.append(f"line {start}")
    except csv.Error as exc:
        raise GridError(f"{path}: {_NOT_A_TABLE}: not a readable CSV file ({exc})") from None
    cells = pd.DataFrame(records, columns=header, dtype=object)[COLUMNS]
    table = pd.DataFrame(
        {c: _parsed(cells[c]) if COLUMN_KINDS[c].number else cells[c].astype(str) for c in COLUMNS}
    )
    return table, cells, where


def _parsed(cells: pd.Series) -> pd.Series:
    """A CSV column of numbers: integers if every cell is one (as pandas reads them), else
    floats with NaN for an empty cell and -inf, which every check refuses, for a cell that is
    no number."""
    if len(cells) and all(_INTEGER.fullmatch(c) for c in cells):
        try:
            return cells.map(int).astype("int64")
        except OverflowError:
            pass
    number = cells.map(lambda c: float(c) if _DECIMAL.fullmatch(c) else math.nan)
    return number.where((cells == "") | number.notna(), -math.inf).astype("float64")


def _parquet(path: Path) -> tuple[pd.DataFrame, pd.DataFrame, list[str]]:
    """The table in a Parquet file, its values as stored, and the number of each row."""
    import pyarrow

    try:
        stored = pd.read_parquet(io.BytesIO(read_input(path)))
    except (OSError, ValueError, pyarrow.ArrowException) as exc:
        reason = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
        raise GridError(f"{path}: {_NOT_A_TABLE}: not a readable Parquet file ({reason})") from None
    _columns(path, [str(c) for c in stored.columns])
    stored = stored[COLUMNS].reset_index(drop=True)
    table = pd.DataFrame({c: _stored(stored[c], COLUMN_KINDS[c].number) for c in COLUMNS})
    as_stored = stored.astype(object).where(stored.notna(), None)
    return table, as_stored, [f"row {i}" for i in range(1, len(stored) + 1)]


def _stored(values: pd.Series, number: bool) -> pd.Series:
    """A Parquet column as the checks take it: numbers as numbers (-inf for any other value)
    and text as ``str`` (empty for a null, None, which the checks refuse, for any other)."""
    null = values.isna()
    if number:
        if pd.api.types.is_numeric_dtype(values) and not pd.api.types.is_bool_dtype(values):
            return values
        real = values.map(lambda v: isinstance(v, numbers.Real) and not isinstance(v, bool))
        return values.where(real | null, -math.inf).astype("float64")
    text = values.map(lambda v: isinstance(v, str))
    return values.astype(object).where(text, None).mask(null, "")


def tidy(rows: Iterable[dict[str, Any]]) -> pd.DataFrame:
    """The table of ``rows``, sorted by run and point, its text columns as text."""
    table = pd.DataFrame(list(rows), columns=COLUMNS)
    table["seed"] = table["seed"].astype(str)
    for col in ("reason", "path"):
        table[col] = table[col].fillna("").astype(str)
    table = table.sort_values([*KEY, "point"], na_position="first", kind="stable")
    return table.reset_index(drop=True)


def write_table(table: pd.DataFrame, path: Path) -> None:
    """Write ``table`` to ``path`` (CSV or Parquet by its suffix), atomically."""
    with atomic_path(path) as tmp:
        if path.suffix.lower() == ".parquet":
            table.to_parquet(tmp, index=False)
        else:
            table.to_csv(tmp, index=False)
