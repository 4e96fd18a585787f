"""Error-correction parameters of an instance.

Errors are dimensionless "units" (the contest's wording); they grow by ``delta`` units per metre
flown. The limits are the paper's α1, α2 (vertical correction point), β1, β2 (horizontal
correction point) and θ (end point B).

Every value must lie in its accepted range (:mod:`uavplan.model.accepted_input`, where each
range is justified; ``docs/model.md``, *Accepted input*), so that ``delta * length``,
``limit / delta`` and every product a solver forms stay finite and meaningful.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, fields

from .accepted_input import DELTA_RANGE, LIMIT_RANGE, MAX_CAP, MAX_RADIUS
from .kinds import Kind
from .quoting import quote

LIMITS = ("alpha1", "alpha2", "beta1", "beta2", "theta")
"""The error limits, whose range is :data:`~uavplan.model.accepted_input.LIMIT_RANGE`."""

RANGES: dict[str, tuple[float, float, str]] = {
    **{name: (*LIMIT_RANGE, "units") for name in LIMITS},
    "delta": (*DELTA_RANGE, "units per metre"),
    "turning_radius": (0.0, MAX_RADIUS, "m"),
    "success_probability": (0.0, 1.0, ""),
    "failure_cap": (0.0, MAX_CAP, "units"),
}
"""Each field's accepted range ``(low, high, unit)``, both ends inclusive except a low of 0 for
the radius and the success probability, which must be positive."""


class ParameterError(ValueError):
    """An invalid parameter value; ``field`` names it and ``reason`` says what is wrong."""

    def __init__(self, field: str, reason: str) -> None:
        self.field, self.reason = field, reason
        super().__init__(f"field '{field}': {reason}")


@dataclass(frozen=True)
class Parameters:
    """Limits and rates of the error model.

    Parameters
    ----------
    alpha1, alpha2
        Largest vertical / horizontal error (units) allowed on arrival at a vertical correction
        point (inclusive); in [1e-3, 1e6].
    beta1, beta2
        Largest vertical / horizontal error (units) allowed on arrival at a horizontal correction
        point (inclusive); in [1e-3, 1e6].
    theta
        Both errors on arrival at B must be strictly below ``theta`` (units); in [1e-3, 1e6].
    delta
        Growth of each error per metre flown (units / m); in [1e-9, 1e3].
    turning_radius
        Minimum turning radius of Problem 2 (m); in (0, 1e9].
    success_probability
        Probability that a correction at an unreliable point succeeds (Problem 3); in (0, 1].
    failure_cap
        On a failed correction the error it should have zeroed becomes ``min(error,
        failure_cap)`` (units, Problem 3); in [0, 1e6].

    Raises
    ------
    ParameterError
        For a value that is not a number or lies outside its range (:data:`RANGES`), naming
        the field.
    """

    alpha1: float
    alpha2: float
    beta1: float
    beta2: float
    theta: float
    delta: float
    turning_radius: float = 200.0
    success_probability: float = 0.8
    failure_cap: float = 5.0

    def __post_init__(self) -> None:
        for f in fields(self):
            value = getattr(self, f.name)
            if isinstance(value, bool) or not isinstance(value, (int, float)):
                raise ParameterError(f.name, f"expected a number, got {_shown(value)}")
            try:
                number = float(value)
            except OverflowError:  # an integer beyond any double
                number = math.inf
            if not math.isfinite(number):
                raise ParameterError(f.name, f"must be finite, got {_shown(value)}")
            object.__setattr__(self, f.name, number)
        for name, (low, high, unit) in RANGES.items():
            value = getattr(self, name)
            issue = _range_issue(name, value, low, high, unit)
            if issue is not None:
                raise ParameterError(name, issue)

    def limits(self, kind: Kind) -> tuple[float, float]:
        """Return the (vertical, horizontal) error limits on arrival at a point of ``kind``.

        For :attr:`Kind.END` both limits are ``theta`` and are strict; for the correction kinds
        they are inclusive. The start has no arrival and no limits.
        """
        if kind is Kind.VERTICAL:
            return self.alpha1, self.alpha2
        if kind is Kind.HORIZONTAL:
            return self.beta1, self.beta2
        if kind is Kind.END:
            return self.theta, self.theta
        raise ValueError(f"a point of kind {kind.name.lower()} has no arrival limits")

    def max_leg(self, kind: Kind) -> float:
        """The smaller of the two limits at ``kind`` divided by ``delta`` (m): a search radius
        and a number for messages, not a rule.

        Both errors are at least ``delta`` times the last leg on arrival, so about this length
        bounds the legs into a point of ``kind``. The candidate arcs use it only as the k-d
        tree's search radius (widened by a relative 1e-9), and
        :func:`~uavplan.model.arcs.reachability_issue` quotes it; whether a leg is kept is
        decided by the error rule, ``delta * d`` against the limits as the checker decides them
        (:meth:`~uavplan.model.error_rule.ErrorRule.leg_allowed`). The quotient rounds on its
        own, so at an exact boundary ``d <= max_leg(kind)`` and the rule may disagree.
        """
        return min(self.limits(kind)) / self.delta

    def as_dict(self) -> dict[str, float]:
        """Return the parameters as a plain ``{name: value}`` mapping."""
        return asdict(self)


def parameter_issue(name: str, value: float) -> str | None:
    """Why the finite-or-not number ``value`` cannot be parameter ``name`` (its range in
    :data:`RANGES`), or ``None``; the command line checks a parameter flag with it."""
    if not math.isfinite(value):
        return f"must be finite, got {quote(value)}"
    low, high, unit = RANGES[name]
    return _range_issue(name, value, low, high, unit)


def _range_issue(name: str, value: float, low: float, high: float, unit: str) -> str | None:
    """Why ``value`` lies outside ``[low, high]`` (``(0, high]`` for the success probability
    and the radius), or ``None``."""
    if name == "success_probability":
        return None if 0 < value <= 1 else f"must lie in (0, 1], got {quote(value)}"
    if name == "failure_cap":
        if value < 0:
            return f"must be >= 0, got {quote(value)}"
    elif value <= 0:
        return f"must be positive, got {quote(value)}"
    unit = f" {unit}" if unit else ""
    if value < low:
        return f"must be at least {low:g}{unit}, got {quote(value)}"
    if value > high:
        return f"must be at most {high:g}{unit}, got {quote(value)}"
    return None


def _shown(value: object) -> str:
    """``value`` quoted in a message, cut to 40 characters."""
    try:
        text = repr(value)
    except ValueError:  # an integer with more digits than Python converts to text
        return "<a very long number>"
    return text if len(text) <= 40 else text[:37] + "..."


DATASET_PARAMETERS: dict[str, Parameters] = {
    "dataset1": Parameters(alpha1=25, alpha2=15, beta1=20, beta2=25, theta=30, delta=0.001),
    "dataset2": Parameters(alpha1=20, alpha2=10, beta1=15, beta2=20, theta=20, delta=0.001),
}
"""Parameters published with the two reference data sets."""
