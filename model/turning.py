r"""Problem 2's settings: turning radius, heading at A, and turning model.

How one leg is flown under them is :mod:`uavplan.model.flown_leg` (the checker's geometry,
one leg at a time) and :mod:`uavplan.model.turning_flight` (the same arithmetic on arrays, for
the solvers).
"""

from __future__ import annotations

import math
import numbers
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from .accepted_input import MAX_RADIUS
from .option_error import OptionError
from .quoting import quote

if TYPE_CHECKING:
    from .instance import Instance

MODELS = ("geometric", "paper")
"""The turning models: the default geometric one and the paper's Eqs. 23--26."""


@dataclass(frozen=True)
class Turning:
    """How Problem 2 flies its legs: turning radius, heading at A, and turning model.

    Parameters
    ----------
    radius
        Minimum turning radius R (m), in (0, 1e9]: the bound of the coordinates
        (:data:`~uavplan.model.accepted_input.MAX_RADIUS`; ``docs/model.md``, *Accepted
        input*).
    heading
        Heading at A as a 3-vector of finite numbers, of any length but zero (it is stored as
        a unit vector), or ``None`` for a free heading.
    model
        ``"geometric"`` (the default) or ``"paper"`` (see the module docstring).

    Raises
    ------
    OptionError
        Option ``turning`` (a ``ValueError``), if a field is out of range; the reason names
        the field.
    """

    radius: float = 200.0
    heading: tuple[float, float, float] | None = None
    model: str = "geometric"

    def __post_init__(self) -> None:
        radius = self.radius
        if isinstance(radius, bool) or not isinstance(radius, numbers.Real):
            raise OptionError(
                "turning", f"the radius must be a number of metres, got {quote(radius)}"
            )
        radius = float(radius)
        if not (math.isfinite(radius) and 0 < radius <= MAX_RADIUS):
            raise OptionError(
                "turning",
                f"the radius must be a positive number of metres at most {MAX_RADIUS:g}, "
                f"got {quote(radius)}",
            )
        if self.model not in MODELS:
            raise OptionError(
                "turning",
                f"the turning model must be one of {', '.join(MODELS)}, got {quote(self.model)}",
            )
        if self.heading is not None:
            object.__setattr__(self, "heading", unit_heading(self.heading))
        object.__setattr__(self, "radius", radius)

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> Turning:
        """The settings :meth:`as_dict` wrote, bit for bit: a recorded heading is already a
        unit vector and is kept as written (normalising it again could move its last bit,
        and with it every flown length).

        Raises
        ------
        OptionError
            Option ``turning``, for a field out of range or a heading that is not a unit
            vector.
        """
        turning = cls(radius=data["radius"], heading=None, model=data["model"])
        heading = data.get("heading_at_a")
        if heading is not None:
            unit = unit_heading(heading)
            if max(abs(a - b) for a, b in zip(unit, heading)) > 1e-12:
                raise OptionError(
                    "turning",
                    f"a recorded heading at A must be a unit vector, got {quote(heading)}",
                )
            object.__setattr__(turning, "heading", tuple(float(c) for c in heading))
        return turning

    def as_dict(self) -> dict[str, object]:
        """A JSON-ready mapping."""
        return {
            "radius": self.radius,
            "heading_at_a": None if self.heading is None else list(self.heading),
            "model": self.model,
        }

    def describe(self) -> str:
        """One line for reports."""
        heading = "free" if self.heading is None else ",".join(f"{c:g}" for c in self.heading)
        return f"{self.model} turning model, R = {self.radius:g} m, heading at A {heading}"


def unit_heading(heading: object) -> tuple[float, float, float]:
    """``heading`` as a unit vector; any finite non-zero 3-vector, however long or short.

    The components are first scaled by the power of two that brings the largest to [0.5, 1):
    exact, so the squares can neither overflow nor underflow and an ordinary heading gets the
    very doubles of the direct quotient.

    Raises
    ------
    OptionError
        Option ``turning``, for anything but three finite numbers, not all zero.
    """
    try:
        h = tuple(float(c) for c in heading)  # type: ignore[attr-defined]
    except (TypeError, ValueError, OverflowError):
        h = ()
    if len(h) != 3 or not all(math.isfinite(c) for c in h):
        raise OptionError(
            "turning", f"the heading at A must be three finite numbers, got {quote(heading)}"
        )
    largest = max(abs(c) for c in h)
    if largest == 0.0:
        raise OptionError("turning", "the heading at A must not be the zero vector")
    exponent = math.frexp(largest)[1]
    x, y, z = (math.ldexp(c, -exponent) for c in h)
    norm = math.sqrt(x * x + y * y + z * z)
    return (x / norm, y / norm, z / norm)


def default_turning(instance: Instance) -> Turning:
    """The geometric model with the instance's turning radius and a free heading at A."""
    return Turning(radius=instance.params.turning_radius)


def least_excess(turning: Turning) -> float:
    r"""The least length (m) a leg flown from a set heading adds to its chord in ``turning``.

    0 in the geometric model (a straight leg adds nothing); :math:`(\pi - 2) R` in the paper's
    model, whose legs need :math:`r_j \ge R`. Lower bounds may add it once per such leg.
    """
    return (math.pi - 2.0) * turning.radius if turning.model == "paper" else 0.0
