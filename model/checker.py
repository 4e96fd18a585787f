"""The independent trajectory checker for Problems 1, 2 and 3.

Every path any method returns is passed through :func:`check` before it is reported. The checker
re-derives everything from the instance alone -- it shares no code with the solvers -- so that it
can catch their bugs. It follows the model literally:

* the path is a list of point numbers that starts at A, ends at B, uses existing points and
  visits no point twice;
* both errors start at 0 at A and grow by ``delta`` per metre along each straight leg, whose
  length is ``sqrt(dx*dx + dy*dy + dz*dz)`` (the same operation order as
  :func:`uavplan.model.leg_lengths`, so both give the same double);
* on arrival at a vertical point ``v <= alpha1`` and ``h <= alpha2`` are required, then
  ``v := 0``; at a horizontal point ``v <= beta1`` and ``h <= beta2``, then ``h := 0``;
* on arrival at B ``v < theta`` and ``h < theta`` (strict);
* no leg enters a no-fly zone of the instance (:mod:`uavplan.model.zones`: touching a zone's
  surface is allowed); a leg that does is named with the lowest-numbered zone it enters.

For Problem 2 (``problem=2``) each leg is flown under a :class:`~uavplan.model.turning.Turning`
(turning radius, heading at A, turning model; see :mod:`uavplan.model.turning`): the leg's
flown length -- arc plus straight -- replaces the chord, both errors grow over all of it, and
the exit heading of each leg starts the next. The one-leg functions used here
(:func:`~uavplan.model.flown_leg.turn_leg`, :func:`~uavplan.model.flown_leg.paper_leg`) are the
``math``-module implementations; the solvers fly the same arithmetic on arrays
(:mod:`uavplan.model.turning_flight`).

For Problem 3 (``problem=3``) the legs are straight, as in Problem 1, and the checker adds the
exact probability of reaching B under a :class:`~uavplan.model.reliability.Reliability`
(:func:`~uavplan.model.reliability.propagate`): the table gains, per arrival, the probability of
arriving still flying and the part of it lost there. The verdict is that of the flight in which
every correction succeeds: by monotonicity it is the most favourable outcome, so the path is
feasible iff its success probability is positive.

After a violation the table goes on as if the correction had been made, so that one check lists
every violation; the path is feasible only if there is none.

The settings are checked strictly: ``turning`` belongs to Problem 2 and ``reliability`` to
Problem 3, and either given with another problem is refused
(:class:`~uavplan.model.option_error.OptionError`), as is a problem other than 1, 2 or 3.
The report classes live in :mod:`uavplan.model.check_report`.
"""

from __future__ import annotations

import math
import operator
from collections.abc import Callable
from dataclasses import replace
from fractions import Fraction
from typing import NamedTuple

import numpy as np

from .check_report import CheckReport, Leg
from .flown_leg import LEG_FUNCTIONS
from .instance import Instance
from .kinds import Kind
from .option_error import OptionError, only_for_problem
from .parameters import Parameters
from .quoting import quote
from .reliability import Reliability, default_reliability, propagate
from .turning import Turning, default_turning

__all__ = ["PROBLEMS", "CheckReport", "Leg", "check"]

PROBLEMS = (1, 2, 3)
"""The problems :func:`check` knows."""


def check(
    instance: Instance,
    path: list[int] | tuple[int, ...],
    problem: int = 1,
    turning: Turning | None = None,
    reliability: Reliability | None = None,
) -> CheckReport:
    """Check a path given as point numbers from A to B.

    Parameters
    ----------
    instance
        The instance the path is meant for.
    path
        Point numbers in flight order.
    problem
        1 (straight legs), 2 (legs flown under ``turning``) or 3 (straight legs, with the
        probability of reaching B under ``reliability``).
    turning
        Problem 2's turning settings; ``None`` means the geometric model with the instance's
        turning radius and a free heading at A. Only for Problem 2.
    reliability
        Problem 3's correction model; ``None`` means the instance's success probability and
        failure cap. Only for Problem 3.

    Returns
    -------
    CheckReport
        The per-leg table, the totals and every violation.

    Raises
    ------
    OptionError
        For a problem other than 1, 2 or 3 (option ``problem``), a ``turning`` given with a
        problem other than 2 or a ``reliability`` given with a problem other than 3.

    Examples
    --------
    >>> import uavplan
    >>> inst = uavplan.load("dataset1")
    >>> path = [0, 503, 294, 91, 607, 540, 250, 340, 277, 612]
    >>> report = uavplan.check(inst, path)
    >>> report.feasible, report.corrections, round(report.length, 4)
    (True, 8, 104861.065)
    >>> uavplan.check(inst, path, problem=3).probability
    0.64
    >>> uavplan.check(inst, [0, 612]).feasible
    False
    """
    turning, reliability = _settings(instance, problem, turning, reliability)
    ids = [int(p) for p in path]
    legs, violations, total, corrections = _measure(instance, ids, turning)
    probability = None
    if reliability is not None:
        legs, probability = _with_probabilities(instance, ids, legs, reliability, violations)
    return CheckReport(
        path=tuple(ids),
        feasible=not violations,
        length=total,
        corrections=corrections,
        legs=tuple(legs),
        violations=tuple(violations),
        problem=problem,
        turning=turning,
        reliability=reliability,
        exact_probability=probability,
        coords=_coords(instance, ids) if legs else (),
    )


def _coords(instance: Instance, ids: list[int]) -> tuple[tuple[float, float, float], ...]:
    """The coordinates of each point of a measured path."""
    out = []
    for p in ids:
        x, y, z = (float(c) for c in instance.coords[instance.row_of(p)])
        out.append((x, y, z))
    return tuple(out)


def _settings(
    instance: Instance, problem: int, turning: Turning | None, reliability: Reliability | None
) -> tuple[Turning | None, Reliability | None]:
    """The settings the check flies under: refuse those of another problem, fill defaults."""
    if problem not in PROBLEMS:
        raise OptionError("problem", f"expected 1, 2 or 3, got {quote(problem)}")
    if turning is not None and problem != 2:
        raise OptionError("turning", only_for_problem(2))
    if reliability is not None and problem != 3:
        raise OptionError("reliability", only_for_problem(3))
    if problem == 2 and turning is None:
        turning = default_turning(instance)
    if problem == 3 and reliability is None:
        reliability = default_reliability(instance)
    return turning, reliability


def _measure(
    instance: Instance, ids: list[int], turning: Turning | None
) -> tuple[list[Leg], list[str], float, int]:
    """The legs, every broken rule in path order, the length flown and the corrections made
    (no legs, length and corrections 0 for a path that cannot be measured)."""
    unmeasurable = _unmeasurable(instance, ids)
    if unmeasurable:
        return [], unmeasurable, 0.0, 0
    rows = [instance.row_of(p) for p in ids]
    kinds = [instance.kind(r) for r in rows]
    violations = _order_violations(ids, kinds)
    legs, broken, total = _fly(instance, ids, rows, kinds, turning)
    corrections = sum(k in (Kind.VERTICAL, Kind.HORIZONTAL) for k in kinds)
    return legs, violations + broken, total, corrections


def _unmeasurable(instance: Instance, ids: list[int]) -> list[str]:
    """Why no leg of the path can be measured (too short, or unknown points), if so."""
    violations = []
    if len(ids) < 2:
        violations.append("a path needs at least the start A and the end B")
    violations.extend(f"point {p} does not exist" for p in ids if not instance.has_id(p))
    return violations


def _order_violations(ids: list[int], kinds: list[Kind]) -> list[str]:
    """The broken rules of the point sequence itself: from A, to B, no point twice."""
    violations = []
    if kinds[0] is not Kind.START:
        violations.append(f"the path starts at point {ids[0]}, not at the start A")
    if kinds[-1] is not Kind.END:
        violations.append(f"the path ends at point {ids[-1]}, not at the end B")
    seen: set[int] = set()
    for p in ids:
        if p in seen:
            violations.append(f"point {p} is visited more than once")
        seen.add(p)
    for pos, (p, kind) in enumerate(zip(ids, kinds)):
        if kind is Kind.START and pos != 0:
            violations.append(f"the start A (point {p}) appears inside the path")
        if kind is Kind.END and pos != len(ids) - 1:
            violations.append(f"the end B (point {p}) appears inside the path")
    return violations


def _fly(
    instance: Instance, ids: list[int], rows: list[int], kinds: list[Kind], turning: Turning | None
) -> tuple[list[Leg], list[str], float]:
    """Fly the path leg by leg: the legs, every broken rule in order, the total length."""
    prm = instance.params
    limits = _limits(prm)
    v = h = total = 0.0
    legs, violations = [], []
    heading = None if turning is None else turning.heading
    for a, b, pa, pb, kind in zip(rows, rows[1:], ids, ids[1:], kinds[1:]):
        entered = _zone_entered(instance, (a, b), (pa, pb), turning, heading)
        shape, heading, broken = _leg_shape(instance.coords, (a, b), (pa, pb), turning, heading)
        broken += entered
        d = shape.length
        total += d
        v += prm.delta * d
        h += prm.delta * d
        v_lim, h_lim, over = _arrival(kind, pb, v, h, limits)
        broken += over
        violations.extend(broken)
        legs.append(
            Leg(
                source=pa,
                target=pb,
                kind=kind.label,
                length=d,
                v=v,
                h=h,
                v_limit=v_lim,
                h_limit=h_lim,
                v_slack=v_lim - v,
                h_slack=h_lim - h,
                violation="; ".join(broken),
                chord=shape.chord,
                arc=shape.arc,
                straight=shape.straight,
                turn_angle=shape.turn_angle,
                manoeuvre=shape.manoeuvre,
                unreliable=bool(instance.unreliable[b]),
            )
        )
        if kind is Kind.VERTICAL:
            v = 0.0
        elif kind is Kind.HORIZONTAL:
            h = 0.0
    return legs, violations, total


def _limits(prm: Parameters) -> dict[Kind, tuple[float, float]]:
    """The (vertical, horizontal) limits on arrival at each kind of point, as the model says."""
    return {
        Kind.VERTICAL: (prm.alpha1, prm.alpha2),
        Kind.HORIZONTAL: (prm.beta1, prm.beta2),
        Kind.END: (prm.theta, prm.theta),
    }


class _Shape(NamedTuple):
    """How one leg is flown: lengths in metres, the turn angle in radians."""

    length: float
    chord: float
    arc: float
    straight: float
    turn_angle: float
    manoeuvre: str


def _leg_shape(
    coords: np.ndarray,
    rows: tuple[int, int],
    points: tuple[int, int],
    turning: Turning | None,
    heading: tuple[float, float, float] | None,
) -> tuple[_Shape, tuple[float, float, float] | None, list[str]]:
    """How the leg between ``rows`` is flown, the heading it leaves on, and why it cannot be
    flown (if so)."""
    a, b = rows
    dx = float(coords[b, 0]) - float(coords[a, 0])
    dy = float(coords[b, 1]) - float(coords[a, 1])
    dz = float(coords[b, 2]) - float(coords[a, 2])
    chord = math.sqrt(dx * dx + dy * dy + dz * dz)
    if turning is None:
        return _Shape(chord, chord, 0.0, chord, 0.0, "straight"), heading, []
    fly = LEG_FUNCTIONS[turning.model]
    flown = fly(tuple(coords[a]), heading, tuple(coords[b]), turning.radius)
    broken = []
    if not flown.flyable:
        r = 0.5 * chord * math.cos(flown.angle)
        texts = (f"{r:.3f}", f"{turning.radius:g}")
        shown_r, shown_radius = _shown(r, turning.radius, texts, operator.lt)
        broken.append(
            f"the leg {points[0]} -> {points[1]} cannot be flown under the paper's turning "
            f"model: its turning radius {shown_r} m is below {shown_radius} m"
        )
    shape = _Shape(flown.length, chord, flown.arc, flown.straight, flown.angle, flown.manoeuvre)
    return shape, flown.heading, broken


def _zone_entered(
    instance: Instance,
    rows: tuple[int, int],
    points: tuple[int, int],
    turning: Turning | None,
    heading: tuple[float, float, float] | None,
) -> list[str]:
    """Why the leg between ``rows``, flown from ``heading``, is not allowed by the no-fly
    zones (the lowest-numbered zone it enters), if so."""
    if not instance.zones:
        return []
    zones, coords = instance.zone_set, instance.coords
    a, b = rows
    if turning is None:
        k = int(zones.first_blocking(coords[a], coords[b])[0])
    else:
        k = zones.first_blocking_flown(coords[a], heading, coords[b], turning.radius, turning.model)
    if k < 0:
        return []
    zone = instance.zones[k]
    label = f"no-fly zone {k}" + (f" {quote(zone.name)}" if zone.name else "")
    flown = "" if turning is None else "flown "
    return [f"the {flown}leg {points[0]} -> {points[1]} enters {label}: {zone.describe()}"]


def _arrival(
    kind: Kind, point: int, v: float, h: float, limits: dict[Kind, tuple[float, float]]
) -> tuple[float, float, list[str]]:
    """The limits on arrival at ``point`` and the ones errors ``(v, h)`` break: inclusive at a
    correction point, strict at B, none at A."""
    if kind is Kind.START:
        return math.nan, math.nan, []
    v_lim, h_lim = limits[kind]
    strict = kind is Kind.END
    broken = []
    for name, err, lim in (("vertical", v, v_lim), ("horizontal", h, h_lim)):
        if (err >= lim) if strict else (err > lim):
            rel = "<" if strict else "<="
            breaks = operator.ge if strict else operator.gt
            shown_err, shown_lim = _shown(err, lim, (f"{err:.6f}", f"{lim:g}"), breaks)
            broken.append(
                f"{name} error {shown_err} on arrival at {kind.label} point {point} "
                f"breaks the limit {rel} {shown_lim}"
            )
    return v_lim, h_lim, broken


def _shown(
    value: float,
    limit: float,
    texts: tuple[str, str],
    breaks: Callable[[float, float], bool],
) -> tuple[str, str]:
    """How a value that breaks a limit is printed: the usual ``texts`` when, read back, they
    still break it (``breaks(value, limit)``), else the shortest digits that read back as each
    double (``repr``), which always do.

    So a report never reads as if the limit held ("error 7.052615 breaks the limit <=
    7.05262"), and the short form is kept wherever it shows the breach.
    """
    if breaks(float(texts[0]), float(texts[1])):
        return texts
    return repr(value), repr(limit)


def _with_probabilities(
    instance: Instance,
    ids: list[int],
    legs: list[Leg],
    reliability: Reliability,
    violations: list[str],
) -> tuple[list[Leg], Fraction]:
    """Problem 3: the legs with their arriving and lost masses, and the probability of
    reaching B (0 for a path that breaks any rule)."""
    if not legs:
        return legs, Fraction(0)  # unknown points or no leg: nothing to propagate
    arrivals = propagate(instance, ids, reliability)
    legs = [
        replace(leg, arriving=float(a.arriving), lost=float(a.lost))
        for leg, a in zip(legs, arrivals)
    ]
    return legs, arrivals[-1].alive if not violations else Fraction(0)
