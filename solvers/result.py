"""Results shared by every method: status, front points, and the checker gate."""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field
from enum import Enum
from fractions import Fraction
from typing import Any

from ..model import CheckReport, Instance, Reliability, Turning, check


class Status(str, Enum):
    """Status of a front point or of a whole solve."""

    OPTIMAL = "optimal"
    FEASIBLE = "feasible"
    TIME_LIMIT = "time_limit"
    INFEASIBLE = "infeasible"
    NOT_FOUND = "not_found"


def same_length(a: float, b: float) -> bool:
    """Whether two lengths (m) agree to the exact methods' tolerance (1e-9 relative, 1e-6 m)."""
    return abs(a - b) <= 1e-9 * max(abs(a), abs(b)) + 1e-6


class CertificationError(RuntimeError):
    """The two exact methods disagree: one of them has a bug."""


class CheckerRejected(RuntimeError):
    """A method returned a path that the independent checker rejects: a bug in that method."""


@dataclass(frozen=True)
class FrontPoint:
    """One point of the (corrections, length) front, with the path that attains it.

    Attributes
    ----------
    corrections, length
        The two objectives, as measured by the checker (length in metres).
    path
        Point numbers from A to B.
    status
        ``OPTIMAL`` if no path with at most ``corrections`` corrections is shorter (proved by the
        method), ``FEASIBLE`` or ``TIME_LIMIT`` if only a bound is known.
    bound
        Best proved lower bound (m) on the length with at most ``corrections`` corrections.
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
        """A JSON-ready mapping."""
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


def certain_report(instance: Instance, path: list[int], failure_cap: float | None) -> CheckReport:
    """The checker's report on ``path``, feasible only if it is certain to arrive.

    Without a failure cap this is the Problem 1 check. With one, the path must reach B with
    probability 1 when failed corrections leave ``min(error, failure_cap)``: by the
    monotonicity theorem of :mod:`uavplan.model.reliability`, iff the all-fail flight
    arrives, for any success probability below 1 (0.5 here).
    """
    if failure_cap is None:
        return check(instance, path)
    report = check(instance, path, problem=3, reliability=Reliability(0.5, failure_cap))
    if report.exact_probability == 1:
        return report
    lost = next((leg for leg in report.legs if leg.lost), None)
    where = f"mass is lost on arrival at {lost.target}" if lost else "it breaks a limit"
    reason = report.first_violation or f"it is not certain to arrive: {where}"
    return dataclasses.replace(report, feasible=False, violations=(reason,))


def certified_point(
    instance: Instance,
    path: list[int],
    status: Status,
    bound: float,
    method: str,
    *,
    turning: Turning | None = None,
    lower_bound: float | None = None,
    sequences: int | None = None,
    reliability: Reliability | None = None,
    probability: Fraction | None = None,
    probability_bound: float | None = None,
) -> FrontPoint:
    """Pass ``path`` (point numbers) through the checker and build its front point.

    With ``turning`` the path is checked as a Problem 2 path flown under it; with
    ``reliability`` as a Problem 3 path, whose exact probability must then equal
    ``probability`` (the method's own computation) when that is given.

    Raises
    ------
    CheckerRejected
        If the checker finds the path infeasible, or a different probability: ``method`` has
        a bug.
    """
    problem = 2 if turning is not None else 3 if reliability is not None else 1
    report = check(instance, path, problem=problem, turning=turning, reliability=reliability)
    if not report.feasible:
        raise CheckerRejected(
            f"{method} returned path {list(path)} that the checker rejects: "
            f"{report.first_violation}"
        )
    if probability is not None and report.exact_probability != probability:
        raise CheckerRejected(
            f"{method} gives path {list(path)} the probability {probability}, the checker "
            f"{report.exact_probability}"
        )
    return FrontPoint(
        report.corrections,
        report.length,
        tuple(report.path),
        status,
        min(bound, report.length),
        report,
        lower_bound,
        sequences,
        probability_bound,
    )


@dataclass
class Result:
    """Outcome of a solve: the front (sorted by corrections) and how it was obtained.

    Attributes
    ----------
    status
        ``OPTIMAL`` if every front point is proved and the front is complete, ``TIME_LIMIT`` if
        the time limit stopped the method, ``INFEASIBLE`` if no path exists (see ``reason``);
        a heuristic reports ``FEASIBLE``, or ``NOT_FOUND`` when it found no path (which proves
        nothing about the instance); so does a Problem 2 enumeration stopped by its label or
        sequence limit.
    stats
        Method-specific counters (labels, nodes, solves).
    problem
        1, or 2 with ``turning`` the settings the front was flown under, or 3 with
        ``reliability`` the correction model.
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
        """The JSON object printed by ``uavplan solve --json``."""
        out = {
            "instance": self.instance,
            "problem": self.problem,
            "method": self.method,
            "objective": self.objective,
            "status": self.status.value,
            "reason": self.reason,
            "front": [{**p.as_dict(), "proved_by": self.proved_by(p)} for p in self.front],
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
        return ["label", "milp"] if self.method == "certify" else [self.method]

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
