"""The checker's report: one :class:`Leg` per leg of a checked path, and the
:class:`CheckReport` that holds them with the totals, the violations and the tables.

:func:`uavplan.model.checker.check` builds them; this module only lays them out (the table, the
JSON mapping and the human summary) and decides nothing.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field
from fractions import Fraction
from typing import TYPE_CHECKING, Any

from .reliability import Reliability
from .strict_json import finite
from .turning import Turning

if TYPE_CHECKING:
    import pandas as pd


@dataclass(frozen=True)
class Leg:
    """One leg of a checked path: errors are those on arrival, before any correction.

    ``length`` is the flown length; in Problem 1 it is the chord, in Problem 2 the ``arc``
    (on the turning circle) plus the ``straight`` part, ``turn_angle`` in radians and
    ``manoeuvre`` as in :class:`~uavplan.model.flown_leg.FlownLeg`. In Problem 3 ``unreliable``
    flags an unreliable correction at ``target``, ``arriving`` is
    the probability of reaching ``target`` still flying and ``lost`` the part of it that breaks
    the limits there.
    """

    source: int
    target: int
    kind: str
    length: float
    v: float
    h: float
    v_limit: float
    h_limit: float
    v_slack: float
    h_slack: float
    violation: str
    chord: float = math.nan
    arc: float = 0.0
    straight: float = math.nan
    turn_angle: float = 0.0
    manoeuvre: str = "straight"
    unreliable: bool = False
    arriving: float = math.nan
    lost: float = math.nan


_TURN_COLUMNS = ("chord", "arc", "straight", "turn_angle", "manoeuvre")


def _cell(value: Any) -> str:
    """One cell of :meth:`CheckReport.text_table`: a float to four decimals, NaN as pandas
    writes it, anything else as ``str``."""
    if isinstance(value, float):
        return "NaN" if math.isnan(value) else f"{value:.4f}"
    return str(value)


_PROBABILITY_COLUMNS = ("unreliable", "arriving", "lost")


@dataclass(frozen=True)
class CheckReport:
    """Outcome of :func:`~uavplan.model.checker.check`.

    Attributes
    ----------
    path
        The point numbers checked.
    feasible
        True if the path breaks no rule.
    length
        Total length flown (m), summed over the legs that could be measured.
    corrections
        Number of correction points visited (A and B excluded).
    legs
        One :class:`Leg` per leg.
    violations
        Every broken rule, in path order, one sentence each.
    problem
        1 (straight legs), 2 (turning, under ``turning``) or 3 (unreliable corrections, under
        ``reliability``).
    turning
        The turning settings of a Problem 2 check, else ``None``.
    reliability, exact_probability
        Problem 3 only: the correction model, and the exact probability of reaching B.
    coords
        The coordinates (x, y, z) of each point of ``path`` (empty when a point does not
        exist), for :meth:`waypoints`.
    """

    path: tuple[int, ...]
    feasible: bool
    length: float
    corrections: int
    legs: tuple[Leg, ...] = field(repr=False)
    violations: tuple[str, ...]
    problem: int = 1
    turning: Turning | None = None
    reliability: Reliability | None = None
    exact_probability: Fraction | None = None
    coords: tuple[tuple[float, float, float], ...] = field(default=(), repr=False, compare=False)

    @property
    def probability(self) -> float | None:
        """Problem 3: the probability of reaching B (``None`` for Problems 1 and 2)."""
        return None if self.exact_probability is None else float(self.exact_probability)

    @property
    def chord_length(self) -> float:
        """Sum of the legs' straight-line distances (m): the Problem 1 length of the path."""
        return float(sum(leg.chord for leg in self.legs))

    @property
    def first_violation(self) -> str | None:
        """The first broken rule, or ``None`` for a feasible path."""
        return self.violations[0] if self.violations else None

    def table(self) -> pd.DataFrame:
        """The per-leg table as a :class:`pandas.DataFrame`."""
        import pandas as pd  # imported on first use: a plain solve needs none

        return pd.DataFrame([asdict(leg) for leg in self.legs], columns=self.columns())

    def text_table(self) -> str:
        """The per-leg table as text, laid out as ``table().to_string(index=False)`` with four
        decimals, without importing pandas (a plain ``check`` needs none)."""
        columns = self.columns()
        rows = [asdict(leg) for leg in self.legs]
        laid_out = []
        for name in columns:
            cells = [_cell(row[name]) for row in rows]
            # pandas pads a number or flag column's header by one (room for a sign); not a text's
            text = all(isinstance(row[name], str) for row in rows)
            width = max([len(name) + (0 if text else 1), *map(len, cells)])
            laid_out.append([c.rjust(width) for c in (name, *cells)])
        return "\n".join(" ".join(line) for line in zip(*laid_out, strict=True))

    def columns(self) -> list[str]:
        """The columns of the per-leg table (:meth:`table`): those of the problem checked."""
        hidden: tuple[str, ...] = () if self.problem == 2 else _TURN_COLUMNS
        if self.problem != 3:
            hidden += _PROBABILITY_COLUMNS
        return [c for c in Leg.__annotations__ if c not in hidden]

    def waypoints(self) -> pd.DataFrame:
        """The path point by point, as a :class:`pandas.DataFrame` (one row per point, A first).

        Columns: ``id``, ``x``, ``y``, ``z``, ``kind``; both errors on arrival (``v_arrival``,
        ``h_arrival``) and after the point's correction (``v_after``, ``h_after``: a vertical
        point zeroes ``v``, a horizontal one ``h``); ``length``, the length flown from A to the
        point. Problem 2 adds the leg into the point as flown (``leg_length``, ``chord``,
        ``arc``, ``straight``, ``turn_angle``, ``manoeuvre``); Problem 3 adds ``unreliable``,
        ``v_failed`` and ``h_failed`` (the errors left when the point's correction fails:
        ``min(error, cap)`` at an unreliable point, the corrected errors at a reliable one)
        and ``arriving``, the probability of reaching the point still
        flying. Empty for a path that names a point that does not exist.

        Examples
        --------
        >>> import uavplan
        >>> inst = uavplan.load("dataset2")
        >>> report = uavplan.check(inst, uavplan.solve(inst).front[0].path)
        >>> report.waypoints()[["id", "kind", "v_arrival", "h_after"]].iloc[0].tolist()
        [0, 'start', 0.0, 0.0]
        """
        import pandas as pd  # imported on first use: a plain solve needs none

        return pd.DataFrame(self.waypoint_records())

    def waypoint_records(self) -> list[dict[str, Any]]:
        """The rows of :meth:`waypoints` as plain Python mappings (JSON-ready)."""
        if not self.coords:
            return []
        turning, probable = self.problem == 2, self.reliability is not None
        x, y, z = self.coords[0]
        first: dict[str, Any] = {"id": self.path[0], "x": x, "y": y, "z": z, "kind": "start"}
        first.update(v_arrival=0.0, h_arrival=0.0, v_after=0.0, h_after=0.0, length=0.0)
        if turning:
            first.update(leg_length=0.0, chord=0.0, arc=0.0, straight=0.0, turn_angle=0.0)
            first.update(manoeuvre="start")
        if probable:
            first.update(unreliable=False, v_failed=0.0, h_failed=0.0, arriving=1.0)
        rows, flown = [first], 0.0
        for leg, (x, y, z) in zip(self.legs, self.coords[1:]):
            flown += leg.length
            v_after = 0.0 if leg.kind == "vertical" else leg.v
            h_after = 0.0 if leg.kind == "horizontal" else leg.h
            row: dict[str, Any] = {"id": leg.target, "x": x, "y": y, "z": z, "kind": leg.kind}
            row.update(v_arrival=leg.v, h_arrival=leg.h, v_after=v_after, h_after=h_after)
            row["length"] = flown
            if turning:
                row.update(leg_length=leg.length, chord=leg.chord, arc=leg.arc)
                row.update(straight=leg.straight, turn_angle=leg.turn_angle)
                row["manoeuvre"] = leg.manoeuvre
            if probable:
                assert self.reliability is not None
                cap = self.reliability.cap
                fails = leg.unreliable  # a reliable correction never fails
                v_failed = min(leg.v, cap) if fails and leg.kind == "vertical" else v_after
                h_failed = min(leg.h, cap) if fails and leg.kind == "horizontal" else h_after
                row.update(unreliable=leg.unreliable, v_failed=v_failed, h_failed=h_failed)
                row["arriving"] = leg.arriving
            rows.append(row)
        return rows

    def as_dict(self) -> dict[str, Any]:
        """A JSON-ready mapping."""
        out: dict[str, Any] = {
            "problem": self.problem,
            "path": list(self.path),
            "feasible": self.feasible,
            "length": self.length,
            "corrections": self.corrections,
            "violations": list(self.violations),
            "legs": [
                {k: v for k, v in asdict(leg).items() if k in self.columns()} for leg in self.legs
            ],
        }
        if self.turning is not None:
            out["turning"] = self.turning.as_dict()
            out["chord_length"] = self.chord_length
        if self.reliability is not None:
            out["reliability"] = self.reliability.as_dict()
            out["probability"] = self.probability
            out["probability_fraction"] = str(self.exact_probability)
        return finite(out)  # a leg back into A has no limits: NaN, written null

    def summary(self) -> str:
        """A human-readable report: the table, the totals and the verdict."""
        lines = []
        if self.legs:
            lines.append(self.text_table())
        verdict = "feasible" if self.feasible else f"INFEASIBLE: {self.first_violation}"
        if self.turning is not None:
            lines.append(f"Problem 2: {self.turning.describe()}")
            verdict = f"chord length {self.chord_length:.4f} m, {verdict}"
        if self.reliability is not None:
            lines.append(f"Problem 3: {self.reliability.describe()}")
            verdict = f"{verdict}, probability of reaching B {self.probability:.6g}"
            verdict += f" (= {self.exact_probability})"
        lines.append(f"length {self.length:.4f} m, {self.corrections} corrections, {verdict}")
        if len(self.violations) > 1:
            lines.extend(f"  - {v}" for v in self.violations)
        return "\n".join(lines)
