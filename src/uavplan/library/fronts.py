"""The library's certified fronts (``fronts.csv``): proving them, reading, writing, comparing.

For every instance the table holds three fronts, each proved by exact methods:

- Problem 1, the (corrections, length) Pareto front: label-setting and the MILP, which must
  agree (:func:`uavplan.solve` with ``method="certify"``), on every instance of at most
  :data:`MILP_MAX_POINTS` points; label-setting alone on larger ones, where the MILP does not
  finish in reasonable time;
- Problem 2, the front of the flown length under the instance's turning radius (200 m, the
  geometric turn model, a free heading at A): label enumeration and MILP enumeration under the
  same rule;
- Problem 3, the probability-1 front (the paths certain to reach B whatever the unreliable
  corrections do, with the instance's failure cap): label-setting on the all-fail flight and
  label-setting over outcome distributions on every instance of at most
  :data:`OUTCOME_MAX_POINTS` points, the first alone on larger ones.

The table has one row per front point: ``instance, sha256, problem, point, corrections,
length, proved_by, version, path``. ``sha256`` is the instance's digest
(:func:`uavplan.solvers.certificates.certificate.instance_digest`: points, parameters and zones), so
that a changed generator is seen before any front is compared; ``proved_by`` the exact methods
joined by ``+``; ``version`` the package version that proved the row; ``path`` the point
numbers joined by ``-``. Lengths are written by ``repr`` (every double to its last bit). A
front proved empty (no path at all) is one row with ``point``, ``corrections``, ``length``
and ``path`` empty.
"""

from __future__ import annotations

import csv
import io
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from functools import cache
from importlib import resources

from .. import __version__
from ..model import Instance
from ..model.quoting import quote
from ..solvers import CertificationError, Status, solve
from ..solvers.certificates.certificate import instance_digest
from ..solvers.front_order import same_front
from .catalogue import Definition, LibraryError, definition, definitions

FRONTS = "fronts.csv"
"""The table of fronts, package data of :mod:`uavplan.library`."""

COLUMNS = (
    "instance",
    "sha256",
    "problem",
    "point",
    "corrections",
    "length",
    "proved_by",
    "version",
    "path",
)
"""The columns of ``fronts.csv``, in order."""

PROBLEMS = (1, 2, 3)
"""The problems whose fronts the library stores."""

OBJECTIVE = {1: "pareto", 2: "pareto", 3: "prob1"}
"""The objective of each stored front."""

MILP_MAX_POINTS = 2500
"""The largest instance (points, A and B included) on which the MILP proves the Problem 1 and
2 fronts: about 200 km x 200 km at the contest's density, where it takes under half a minute."""

OUTCOME_MAX_POINTS = 16_000
"""The largest instance on which the outcome-distribution label-setting proves the
probability-1 front beside the all-fail label-setting (about 500 km x 500 km at the contest's
density, where it takes about 15 s; at 1 000 km it does not finish within minutes)."""


@dataclass(frozen=True)
class StoredPoint:
    """One point of a stored front: its corrections, length (m) and path.

    Attributes
    ----------
    corrections
        The number of corrections.
    length
        The path's length (m), as the checker measures it.
    path
        Point numbers from A to B.
    """

    corrections: int
    length: float
    path: tuple[int, ...]


@dataclass(frozen=True)
class StoredFront:
    """A certified front of one instance and problem, as the library stores it.

    ``points`` are sorted by corrections; empty when the instance was proved to have no path.

    Attributes
    ----------
    instance
        The library instance's name.
    problem
        The problem the front answers (1, 2 or 3).
    points
        The front's points, sorted by corrections.
    proved_by
        The exact methods that proved it.
    version
        The package version that proved it.
    sha256
        The instance's digest, so that a changed generator is caught.
    """

    instance: str
    problem: int
    points: tuple[StoredPoint, ...]
    proved_by: tuple[str, ...]
    version: str
    sha256: str

    def best(self, corrections: int) -> float | None:
        """The shortest length with at most ``corrections`` corrections (``None``: no path)."""
        within = [p.length for p in self.points if p.corrections <= corrections]
        return min(within) if within else None


def provers(d: Definition, problem: int) -> tuple[str, ...]:
    """The exact methods that prove ``d``'s front of ``problem`` (the module docstring's rule)."""
    if problem == 3:
        return ("label", "outcome-label") if d.points <= OUTCOME_MAX_POINTS else ("label",)
    return ("label", "milp") if d.points <= MILP_MAX_POINTS else ("label",)


def prove(
    d: Definition,
    problem: int,
    instance: Instance | None = None,
    time_limit: float | None = None,
) -> StoredFront:
    """Prove ``d``'s front of ``problem`` by the methods :func:`provers` names.

    Raises
    ------
    CertificationError
        If the two methods disagree, or a method did not finish (within ``time_limit``
        seconds, if given).
    """
    inst = d.generate() if instance is None else instance
    methods = provers(d, problem)
    method = "certify" if len(methods) == 2 else methods[0]
    result = solve(inst, method, OBJECTIVE[problem], time_limit, problem=problem)
    done = result.status in (Status.OPTIMAL, Status.INFEASIBLE)
    by = tuple(result.provers or (result.method,))
    if not done or by != methods:
        raise CertificationError(
            f"{d.name}: Problem {problem}: {'+'.join(methods)} did not prove the front "
            f"({result.status.value}, proved by {'+'.join(by)}: {result.reason})"
        )
    points = tuple(StoredPoint(p.corrections, p.length, tuple(p.path)) for p in result.front)
    return StoredFront(d.name, problem, points, by, __version__, instance_digest(inst))


def prove_all(
    names: Iterable[str] | None = None,
    problems: Iterable[int] = PROBLEMS,
    progress: Callable[[str], None] | None = None,
) -> list[StoredFront]:
    """Prove the fronts of ``names`` (default: every instance) for ``problems``."""
    out = []
    for name in list(definitions()) if names is None else names:
        d = definition(name)
        inst = d.generate()
        for problem in problems:
            front = prove(d, problem, inst)
            if progress is not None:
                progress(f"{name}: Problem {problem}: {len(front.points)} points")
            out.append(front)
    return out


def table_text(fronts: Iterable[StoredFront]) -> str:
    """The CSV text of ``fronts`` (the module docstring's table)."""
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(COLUMNS)
    for f in fronts:
        head = [f.instance, f.sha256, f.problem]
        tail = ["+".join(f.proved_by), f.version]
        if not f.points:
            w.writerow([*head, "", "", "", *tail, ""])
        for i, p in enumerate(f.points):
            path = "-".join(map(str, p.path))
            w.writerow([*head, i, p.corrections, repr(p.length), *tail, path])
    return buf.getvalue()


def parse_table(text: str, where: str = FRONTS) -> list[StoredFront]:
    """The fronts of a table's text, in its order.

    Raises
    ------
    LibraryError
        If the text is not such a table; the message names the line and column.
    """
    rows = list(csv.reader(io.StringIO(text)))
    if not rows or tuple(rows[0]) != COLUMNS:
        raise LibraryError(f"{where}: line 1: expected the header {','.join(COLUMNS)}")
    fronts: dict[tuple[str, int], dict] = {}
    for line, row in enumerate(rows[1:], start=2):
        if len(row) != len(COLUMNS):
            raise LibraryError(f"{where}: line {line}: {len(row)} fields, expected {len(COLUMNS)}")
        cell = dict(zip(COLUMNS, row))
        col = "problem"
        try:
            problem = int(cell["problem"])
            key = (cell["instance"], problem)
            by = tuple(cell["proved_by"].split("+"))
            f = fronts.setdefault(
                key, {"points": [], "by": by, "version": cell["version"], "sha": cell["sha256"]}
            )
            if cell["point"] != "":
                col = "corrections"
                k = int(cell["corrections"])
                col = "length"
                length = float(cell["length"])
                col = "path"
                path = tuple(int(v) for v in cell["path"].split("-"))
                f["points"].append(StoredPoint(k, length, path))
        except ValueError:
            raise LibraryError(
                f"{where}: line {line}: {col}: invalid value {quote(cell[col])}"
            ) from None
    return [
        StoredFront(name, problem, tuple(f["points"]), f["by"], f["version"], f["sha"])
        for (name, problem), f in fronts.items()
    ]


@cache
def stored() -> dict[tuple[str, int], StoredFront]:
    """The library's stored fronts, by (instance, problem)."""
    text = resources.files(__package__).joinpath(FRONTS).read_text(encoding="utf-8")
    return {(f.instance, f.problem): f for f in parse_table(text)}


def front(name: str, problem: int = 1) -> StoredFront:
    """The stored certified front of the library instance ``name`` for ``problem``.

    Raises
    ------
    LibraryError
        If there is no such instance, or ``problem`` is not 1, 2 or 3.

    Examples
    --------
    >>> import uavplan.library
    >>> f = uavplan.library.front("p1-0100km-d061-v50-u25-z000-s1", 1)
    >>> [p.corrections for p in f.points], f.proved_by
    ([8, 9], ('label', 'milp'))
    """
    definition(name)
    if problem not in PROBLEMS:
        raise LibraryError(f"problem: expected 1, 2 or 3, got {quote(problem)}")
    try:
        return stored()[(name, problem)]
    except KeyError:
        raise LibraryError(f"{FRONTS}: no Problem {problem} front of {quote(name)}") from None


def differences(old: Iterable[StoredFront], new: Iterable[StoredFront]) -> list[str]:
    """What differs between two sets of fronts, one line each (empty: the same).

    Instances and their digests, the methods that proved each front must be equal, and the
    fronts the same under the package's one definition of a front, as ``certify`` compares
    two methods' (:func:`~uavplan.solvers.front_order.same_front`: the same corrections,
    lengths equal to the package's tolerance). The version and, between points of the same
    length, the path are not compared: a tie may be broken another way.
    """
    a = {(f.instance, f.problem): f for f in old}
    b = {(f.instance, f.problem): f for f in new}
    out = [f"{n}: Problem {p}: only in the stored table" for n, p in a if (n, p) not in b]
    out += [f"{n}: Problem {p}: not in the stored table" for n, p in b if (n, p) not in a]
    for key in (k for k in a if k in b):
        fa, fb = a[key], b[key]
        at = f"{key[0]}: Problem {key[1]}"
        if fa.sha256 != fb.sha256:
            out.append(f"{at}: the instance's digest is {fb.sha256[:12]}, stored {fa.sha256[:12]}")
        if fa.proved_by != fb.proved_by:
            out.append(f"{at}: proved by {'+'.join(fb.proved_by)}, stored {'+'.join(fa.proved_by)}")
        old_points = [(p.corrections, p.length) for p in fa.points]
        new_points = [(p.corrections, p.length) for p in fb.points]
        if not same_front(
            [(k, L, None) for k, L in old_points], [(k, L, None) for k, L in new_points]
        ):
            out.append(f"{at}: front {_shown(new_points)}, stored {_shown(old_points)}")
    return out


def _shown(points: list[tuple[int, float]]) -> str:
    return "[" + ", ".join(f"({k}, {L:.4f})" for k, L in points) + "]" if points else "infeasible"
