"""Results shared by every method: front points and the solve-level result."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

from ..model import CheckReport, Reliability, Turning
from ..model.strict_json import finite
from .status import Status
from .tolerance import same_length

if TYPE_CHECKING:
    import pandas as pd

__all__ = ["FrontPoint", "Result", "same_length"]

_FRAME_COLUMNS = ("corrections", "length", "bound", "gap", "status", "proved_by", "path")
"""The columns of :meth:`Result.to_frame` for every problem."""

_FRAME_EXTRA = {
    2: ("lower_bound", "chord_length", "sequences"),
    3: ("lower_bound", "probability", "probability_fraction", "probability_bound"),
}
"""The columns :meth:`Result.to_frame` adds for Problems 2 and 3."""


@dataclass(frozen=True)
class FrontPoint:
    """One point of the (corrections, length) front, with the path that attains it.

    Attributes
    ----------
    corrections
        The number of corrections, the first objective, as the checker counts them.
    length
        The length (m), the second objective, as the checker measures it.
    path
        Point numbers from A to B.
    status
        ``OPTIMAL`` if no path with at most ``corrections`` corrections is shorter (proved by the
        method), ``FEASIBLE`` or ``TIME_LIMIT`` if only a bound is known.
    bound
        Best proved lower bound (m) on the length with at most ``corrections`` corrections.
    report
        The checker's report of the path (:func:`uavplan.check`): its legs, errors and, in
        Problem 3, its probability.
    lower_bound
        Problem 2 only: the Problem 1 optimum with at most ``corrections`` corrections, the
        chord relaxation's bound on the flown length.
    sequences
        Problem 2 only: sequences with at most ``corrections`` corrections flown under turning.
    probability_bound
        Problem 3 only: a proved upper bound on the success probability the point competes
        for (its own probability when it is proved optimal). The probability itself is the
        checker's, ``report.probability``.
    """

    corrections: int
    length: float
    path: tuple[int, ...]
    status: Status
    bound: float
    report: CheckReport = field(repr=False, compare=False)
    lower_bound: float | None = None
    sequences: int | None = None
    probability_bound: float | None = None

    @property
    def probability(self) -> float | None:
        """Problem 3: the checker's probability of reaching B along the path."""
        return self.report.probability

    @property
    def gap(self) -> float:
        """Relative gap ``(length - bound) / length`` (python-mip's definition)."""
        return (self.length - self.bound) / self.length if self.length else 0.0

    def as_dict(self) -> dict[str, Any]:
        """A strict-JSON-ready mapping: a non-finite bound or gap is ``None`` (JSON ``null``)."""
        return finite(self._raw_dict())

    def _raw_dict(self) -> dict[str, Any]:
        """:meth:`as_dict` before the strict-JSON rule, its floats as they are."""
        out = {
            "corrections": self.corrections,
            "length": self.length,
            "path": list(self.path),
            "status": self.status.value,
            "bound": self.bound,
            "gap": self.gap,
        }
        if self.lower_bound is not None:
            out["lower_bound"] = self.lower_bound
            out["chord_length"] = self.report.chord_length
        if self.sequences is not None:
            out["sequences"] = self.sequences
        if self.report.reliability is not None:
            out["probability"] = self.report.probability
            out["probability_fraction"] = str(self.report.exact_probability)
            out["probability_bound"] = self.probability_bound
        return out


@dataclass
class Result:
    """Outcome of a solve: the front (sorted by corrections) and how it was obtained.

    Attributes
    ----------
    instance
        The instance's name.
    method
        The method that solved it (``certify`` for the two that must agree).
    objective
        The objective solved (a heuristic's: its own label).
    front
        The answer: the front's points sorted by corrections (one point for a single-point
        objective or a heuristic; empty when no path was found).
    status
        ``OPTIMAL`` if every front point is proved and the front is complete, ``TIME_LIMIT`` if
        the time limit stopped the method, ``INFEASIBLE`` if no path exists (see ``reason``);
        a heuristic reports ``FEASIBLE``, or ``NOT_FOUND`` when it found no path (which proves
        nothing about the instance); so does a Problem 2 enumeration stopped by its label or
        sequence limit.
    runtime
        Wall-clock seconds of the solve.
    reason
        Why no front was found or proved (the unreachable limit, the limit hit), or ``None``.
    stats
        Method-specific counters (labels, nodes, solves).
    problem
        1, or 2 with ``turning`` the settings the front was flown under, or 3 with
        ``reliability`` the correction model.
    turning
        Problem 2: the turning settings the front was flown under (else ``None``).
    reliability
        Problem 3: the correction model the probabilities are of (else ``None``).
    provers
        The exact methods whose proofs the optimal points carry (default: ``method``, or
        label and milp for ``certify``).
    """

    instance: str
    method: str
    objective: str
    front: list[FrontPoint]
    status: Status
    runtime: float
    reason: str | None = None
    stats: dict[str, Any] = field(default_factory=dict)
    problem: int = 1
    turning: Turning | None = None
    reliability: Reliability | None = None
    provers: tuple[str, ...] | None = None

    @property
    def feasible(self) -> bool:
        """Whether at least one path was found."""
        return bool(self.front)

    def as_dict(self) -> dict[str, Any]:
        """The JSON object printed by ``uavplan solve --json``, strict JSON: every non-finite
        number (no bound, an unmeasurable gap, a counter of ``inf``) is ``None``."""
        return finite(self._raw_dict())

    def _raw_dict(self) -> dict[str, Any]:
        """:meth:`as_dict` before the strict-JSON rule, its floats as they are."""
        out = {
            "instance": self.instance,
            "problem": self.problem,
            "method": self.method,
            "objective": self.objective,
            "status": self.status.value,
            "reason": self.reason,
            "front": [{**p._raw_dict(), "proved_by": self.proved_by(p)} for p in self.front],
            "runtime_s": self.runtime,
            "stats": self.stats,
        }
        if self.turning is not None:
            out["turning"] = self.turning.as_dict()
        if self.reliability is not None:
            out["reliability"] = self.reliability.as_dict()
        return out

    def proved_by(self, point: FrontPoint) -> list[str]:
        """The exact methods that proved ``point`` optimal (none if it is not proved)."""
        if point.status is not Status.OPTIMAL:
            return []
        if self.provers is not None:
            return list(self.provers)
        return [self.method]

    def to_frame(self) -> pd.DataFrame:
        """The front as a :class:`pandas.DataFrame`, one row per point, sorted as the front.

        The columns are those of :meth:`FrontPoint.as_dict` with ``proved_by``: always
        ``corrections``, ``length``, ``bound``, ``gap``, ``status`` (the status's value,
        ``"optimal"`` or ``"feasible"``), ``proved_by`` and ``path`` (both tuples); Problem 2
        adds ``lower_bound``, ``chord_length`` and ``sequences``, Problem 3 ``lower_bound``,
        ``probability``, ``probability_fraction`` (the exact rational as text) and
        ``probability_bound``. The columns depend on the problem alone, so that the frames of
        many runs concatenate; a value a point does not have is missing (``None`` or NaN).
        Unlike :meth:`as_dict`, numbers are kept as they are: a point without a bound has
        ``bound`` ``-inf`` and ``gap`` ``inf``.

        Examples
        --------
        >>> import uavplan
        >>> result = uavplan.solve(uavplan.load("dataset2"))
        >>> frame = result.to_frame()
        >>> frame.loc[0, ["corrections", "status", "proved_by"]].to_dict()
        {'corrections': 12, 'status': 'optimal', 'proved_by': ('label',)}
        >>> round(float(frame["length"].iloc[0]), 4)
        109342.2806
        """
        columns = [*_FRAME_COLUMNS, *_FRAME_EXTRA.get(self.problem, ())]
        rows = [self._frame_row(p) for p in self.front]
        import pandas as pd  # imported on first use: a plain solve needs none

        return pd.DataFrame([[row[c] for c in columns] for row in rows], columns=columns)

    def _frame_row(self, p: FrontPoint) -> dict[str, Any]:
        fraction = p.report.exact_probability
        return {
            "corrections": p.corrections,
            "length": p.length,
            "bound": p.bound,
            "gap": p.gap,
            "status": p.status.value,
            "proved_by": tuple(self.proved_by(p)),
            "path": p.path,
            "lower_bound": p.lower_bound,
            "chord_length": p.report.chord_length,
            "sequences": p.sequences,
            "probability": p.probability,
            "probability_fraction": None if fraction is None else str(fraction),
            "probability_bound": p.probability_bound,
        }

    def to_json(self, indent: int | None = None) -> str:
        """The result as strict JSON that :meth:`from_json` reads back exactly.

        The document is the object of :meth:`as_dict` (what ``uavplan solve --json``
        prints), so any reader of that reads this, with ``"format": "uavplan.result"`` and
        ``"version": 1`` first and, for an exact reading back: ``provers``; each point's
        ``probability_bound`` (when it has one) and ``report``, every field of its
        :class:`~uavplan.model.check_report.CheckReport` (each leg's fields but those at
        their default, the exact probability as a fraction's text); ``tuples``, the JSON
        Pointer of each list in ``stats`` that was a tuple; and ``non_finite``, the JSON
        Pointer of each ``null`` that stands for ``inf``, ``-inf`` or ``nan``
        (:mod:`uavplan.model.strict_json`). Floats are written by ``repr``, so every one reads
        back bit for bit.

        Parameters
        ----------
        indent
            Passed to :func:`json.dumps`: ``None`` for one line, or spaces per level.

        Examples
        --------
        >>> import uavplan
        >>> result = uavplan.solve(uavplan.load("dataset2"))
        >>> text = result.to_json()
        >>> text[:45]
        '{"format": "uavplan.result", "version": 1, "i'
        >>> uavplan.Result.from_json(text) == result
        True
        """
        from .result_json import dumps_result

        return dumps_result(self, indent)

    @classmethod
    def from_json(cls, text: str | bytes) -> Result:
        """Read a result written by :meth:`to_json`, exactly as it was.

        Every field comes back bit for bit: floats, statuses as :class:`Status`, the turning
        and reliability settings, ``stats`` (made of dicts, lists, tuples, strings, numbers,
        booleans and ``None``; a key that is not a string comes back as text), ``provers``,
        and each point's ``report``. The derived values of each point (``gap``,
        ``proved_by``, ``probability``, ``chord_length``) are recomputed, not read.

        The reports are rebuilt from the document, not checked again, and no instance is
        asked for. A result file then reads on its own, without the data set, and gives the
        very reports the solve produced (the report's own ``as_dict`` could not serve: it
        leaves out the columns its problem does not show, such as the chords of Problem 1).
        Re-checking a stored answer against an instance is what a certificate and
        ``uavplan verify`` are for; a single point is ``uavplan.check(instance, point.path,
        ...)``.

        Parameters
        ----------
        text
            A document written by :meth:`to_json`.

        Raises
        ------
        ValueError
            If ``text`` is not JSON, not a version 1 ``uavplan.result`` document, or misses
            or misspells a field; the message says which.

        Examples
        --------
        >>> import uavplan
        >>> result = uavplan.solve(uavplan.load("dataset2"), problem=3)
        >>> again = uavplan.Result.from_json(result.to_json())
        >>> again == result, again.to_json() == result.to_json()
        (True, True)
        >>> again.front[0].report.exact_probability == result.front[0].report.exact_probability
        True
        """
        from .result_json import loads_result

        return loads_result(text)

    def summary(self) -> str:
        """The front as a table, for humans."""
        head = (
            f"{self.instance}: Problem {self.problem}, method {self.method}, "
            f"objective {self.objective}"
        )
        if self.turning is not None:
            head += f"\n{self.turning.describe()}; length is the flown length, lower bound the "
            head += "Problem 1 optimum (chords)"
        if self.reliability is not None:
            head += f"\n{self.reliability.describe()}"
        if not self.front:
            what = (
                "infeasible"
                if self.status is Status.INFEASIBLE
                else f"no path found ({self.status.value})"
            )
            return f"{head}\n{what}: {self.reason}"
        if self.reliability is not None:
            return "\n".join([head, *self._probability_rows()])
        turning = self.turning is not None
        extra = f"  {'lower bound':>14}  {'sequences':>9}" if turning else ""
        rows = [
            f"{'corrections':>11}  {'length (m)':>14}  {'bound (m)':>14}{extra}  "
            f"{'status':<10}  {'proved by':<10}  path"
        ]
        for p in self.front:
            bound = f"{p.bound:14.4f}" if math.isfinite(p.bound) else f"{'-':>14}"
            proof = "+".join(self.proved_by(p)) or "-"
            more = ""
            if turning:
                lb = f"{p.lower_bound:14.4f}" if p.lower_bound is not None else f"{'-':>14}"
                more = f"  {lb}  {p.sequences if p.sequences is not None else '-':>9}"
            rows.append(
                f"{p.corrections:>11}  {p.length:14.4f}  {bound}{more}  {p.status.value:<10}  "
                f"{proof:<10}  " + "-".join(map(str, p.path))
            )
        tail = f"status {self.status.value}, runtime {self.runtime:.2f} s"
        return "\n".join([head, *rows, tail])

    def _probability_rows(self) -> list[str]:
        costs = any(p.lower_bound is not None for p in self.front)
        extra = f"  {'Problem 1 (m)':>14}" if costs else ""
        rows = [
            f"{'corrections':>11}  {'length (m)':>14}{extra}  {'probability':>11}  "
            f"{'bound':>8}  {'status':<10}  {'proved by':<14}  path"
        ]
        for p in self.front:
            bound = "-" if p.probability_bound is None else f"{p.probability_bound:.6g}"
            proof = "+".join(self.proved_by(p)) or "-"
            more = f"  {p.lower_bound:14.4f}" if costs and p.lower_bound is not None else ""
            rows.append(
                f"{p.corrections:>11}  {p.length:14.4f}{more}  {p.probability:11.6g}  "
                f"{bound:>8}  {p.status.value:<10}  {proof:<14}  " + "-".join(map(str, p.path))
            )
        if costs:
            rows.append(
                "Problem 1 (m): the shortest path with at most as many corrections when all succeed"
            )
        rows.append(f"status {self.status.value}, runtime {self.runtime:.2f} s")
        return rows
