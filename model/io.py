"""Reading and writing instances: the entry points.

Three layouts are read:

* **contest CSV** -- headerless, six columns ``id, x, y, z, kind, flag``; the parameters are
  not in the file and must be given (:mod:`uavplan.model.contest_format`).
* **contest XLSX** -- the official attachments: two header rows, then the same six columns;
  parameters must be given (:mod:`uavplan.model.contest_format`).
* **own CSV** -- the project's format, written by :func:`write_instance`: a header block
  carrying the name and every parameter, then one point a row
  (:mod:`uavplan.model.own_format`).

:func:`load` reads a file or a bundled name; :func:`loads` reads the same layouts from the
file's contents (``uavplan solve -`` reads standard input with it, labelled :data:`STDIN`).

Every problem found while reading raises :class:`InstanceError`, whose one-line message names
the file, the row (1-based line or spreadsheet row) and the field; cells, records and
parameters are read alike in every layout (:mod:`uavplan.model.point_records`), against the
ranges of :mod:`uavplan.model.accepted_input` (``docs/model.md``, *Accepted input*).

Loading judges the data, not the problem: an instance whose leg-length limits leave no chain of
legs from A to B is valid data, and :func:`uavplan.solve` answers it ``infeasible``
(:func:`~uavplan.model.arcs.reachability_issue`).
"""

from __future__ import annotations

import csv
import io
import os
import stat
from importlib import resources
from pathlib import Path

from .contest_format import csv_rows, parse_contest_rows, parse_xlsx
from .files import NOT_REGULAR, atomic_path, read_input
from .instance import Instance
from .instance_error import InstanceError
from .own_format import OWN_HEADER, is_own, own_text, parse_own
from .parameters import DATASET_PARAMETERS, Parameters
from .point_records import PARAMETER_NAMES, REQUIRED_PARAMETERS

__all__ = [
    "OWN_HEADER",
    "PARAMETER_NAMES",
    "REQUIRED_PARAMETERS",
    "STDIN",
    "InstanceError",
    "bundled_names",
    "load",
    "load_bundled",
    "loads",
    "write_instance",
]

STDIN = "standard input"
"""The label of an instance read from standard input: every error names it so."""

_ZIP = b"PK\x03\x04"
"""The first bytes of a zip archive, which an ``.xlsx`` workbook is."""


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
    return parse_own(text, name, overrides, _resolve_params(name, params))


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
        or own CSV file. An existing regular file wins over a bundled name; anything else at
        that path (a directory, a FIFO) is refused without being opened.
    params
        Parameters: a :class:`Parameters` object or a data set name (``"dataset1"``).
        Required for a contest file (unless all six limits and rates are in ``overrides``);
        for an own file or a bundled name it replaces the parameters the file carries.
    **overrides
        Individual parameter values (``theta=25``) replacing those of the file or ``params``.

    Raises
    ------
    InstanceError
        On any problem with the input. Parameters under which no chain of legs joins A to B
        are not one: the instance loads, and every method answers it ``infeasible``.

    Examples
    --------
    >>> import uavplan
    >>> inst = uavplan.load("dataset2")
    >>> inst
    Instance(name='dataset2', n=327, vertical=158, horizontal=167, unreliable=82)
    >>> uavplan.load("dataset2", theta=25).params.theta
    25.0
    """
    path = Path(source)
    label = str(source)
    not_a_file = _not_a_file(path)
    if not_a_file is not None:
        if path.suffix == "" and str(source) in bundled_names():
            return load_bundled(str(source), params, **overrides)
        raise InstanceError(label, not_a_file)
    base = _resolve_params(label, params)
    try:
        data = read_input(path)
        if path.suffix.lower() in (".xlsx", ".xlsm"):
            instance = parse_xlsx(io.BytesIO(data), label, base, overrides)
        else:
            instance = _parse_text(data.decode("utf-8-sig"), label, base, overrides)
    except UnicodeDecodeError as exc:
        raise InstanceError(label, f"not a UTF-8 text file ({exc.reason})") from None
    except csv.Error as exc:
        raise InstanceError(label, f"not a readable CSV file ({exc})") from None
    except OSError as exc:
        raise InstanceError(label, exc.strerror or str(exc)) from None
    return instance


def loads(
    data: str | bytes,
    label: str = STDIN,
    params: Parameters | str | None = None,
    **overrides: float,
) -> Instance:
    """Load an instance from the contents of a file instead of its path.

    Parameters
    ----------
    data
        An own or contest CSV, as text or UTF-8 bytes (a byte-order mark is skipped), or the
        bytes of a contest ``.xlsx`` workbook (recognised by its first bytes).
    label
        What every error message names as the source (default: ``standard input``); a contest
        file's instance is named after it.
    params, **overrides
        As in :func:`load`.

    Raises
    ------
    InstanceError
        On any problem with the input, as :func:`load`.
    """
    base = _resolve_params(label, params)
    try:
        if isinstance(data, bytes) and data.startswith(_ZIP):
            return parse_xlsx(io.BytesIO(data), label, base, overrides)
        text = data.decode("utf-8-sig") if isinstance(data, bytes) else data.removeprefix("\ufeff")
        return _parse_text(text, label, base, overrides)
    except UnicodeDecodeError as exc:
        raise InstanceError(label, f"not a UTF-8 text file ({exc.reason})") from None
    except csv.Error as exc:
        raise InstanceError(label, f"not a readable CSV file ({exc})") from None


def _parse_text(
    text: str, label: str, base: Parameters | None, overrides: dict[str, float]
) -> Instance:
    """The instance of a CSV text, own layout or contest layout."""
    if is_own(text):
        return parse_own(text, label, overrides, base)
    return parse_contest_rows(csv_rows(text), label, base, overrides)


def write_instance(instance: Instance, path: str | os.PathLike[str]) -> None:
    """Write ``instance`` in the project's own CSV format, atomically (all or nothing)."""
    text = own_text(instance)
    with atomic_path(path) as tmp, open(tmp, "w", encoding="utf-8", newline="") as fh:
        fh.write(text)


def _resolve_params(label: str, params: Parameters | str | None) -> Parameters | None:
    if params is None or isinstance(params, Parameters):
        return params
    if params not in DATASET_PARAMETERS:
        known = ", ".join(DATASET_PARAMETERS)
        raise InstanceError(
            label, f"unknown parameter set {params!r} (known: {known})", field="params"
        )
    return DATASET_PARAMETERS[params]


def _not_a_file(path: Path) -> str | None:
    """Why ``path`` is not a regular file to read, or ``None`` (then a bundled name may stand
    for it); the file itself is read by :func:`~uavplan.model.files.read_input`, which
    refuses a FIFO put there since without blocking."""
    try:
        mode = os.stat(path).st_mode
    except FileNotFoundError:
        return f"no such file or bundled instance (bundled: {', '.join(bundled_names())})"
    except OSError as exc:
        return exc.strerror or str(exc)
    except ValueError as exc:  # a path with a NUL character
        return f"not a usable path ({exc})"
    if stat.S_ISREG(mode):
        return None
    if stat.S_ISDIR(mode):
        return "is a directory, not an instance file"
    return NOT_REGULAR
