r"""The paper's Eq. 14: the weighted sum of length and corrections, and what it can reach.

.. math:: F_\alpha = \alpha \frac{L}{|AB|} + (1 - \alpha) \frac{K}{c_A}

with :math:`|AB|` the straight distance from A to B and :math:`c_A \ge 1` the fewest correction
points of any arc path from A to B (breadth-first, errors ignored), so both terms are about 1 on
a good path. The normalisation only rescales α; which front points a weighted sum can reach
does not depend on it. A minimiser of :math:`F_\alpha` with :math:`0 < \alpha < 1` is always
a front point: a path with no more corrections and a shorter length would have a smaller
:math:`F_\alpha`. It is a *supported* point -- on the lower convex hull of the front. A front
point strictly above the segment joining two others is *unsupported*: no α reaches it, and only
the ε-constraint (or lexicographic) drivers find it. :func:`weighted_ranges` gives each front
point's α interval, and :func:`weighted_choice` the minimiser over a known front.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Protocol, TypeVar

import numpy as np

from ...model import Instance


class Scored(Protocol):
    """Anything with the two objectives (a front point)."""

    @property
    def corrections(self) -> int: ...

    @property
    def length(self) -> float: ...


P = TypeVar("P", bound=Scored)


def eq14_weights(instance: Instance, alpha: float) -> tuple[float, float]:
    """``(w_length, w_corrections)`` of :math:`F_\\alpha` (module docstring)."""
    ab = float(np.linalg.norm(instance.coords[instance.end] - instance.coords[instance.start]))
    c_a = max(1.0, float(instance.arcs.corrections_to_end[instance.start]))
    return alpha / max(ab, 1e-12), (1.0 - alpha) / c_a


def weighted_ranges(
    instance: Instance, front: list[tuple[int, float]]
) -> list[tuple[float, float] | None]:
    """For each front point ``(corrections, length)``, the α interval on which it minimises
    :math:`F_\\alpha`, or ``None`` if it is unsupported (no α in (0, 1) reaches it)."""
    out: list[tuple[float, float] | None] = []
    wl, wk = eq14_weights(instance, 1.0)[0], eq14_weights(instance, 0.0)[1]
    for k, L in front:
        lo, hi = 0.0, 1.0
        for k2, L2 in front:
            if (k2, L2) == (k, L):
                continue
            dl, dk = wl * (L - L2), wk * (k - k2)
            # alpha*dl + (1-alpha)*dk <= 0  <=>  alpha*(dl - dk) <= -dk
            coef, rhs = dl - dk, -dk
            if coef > 0:
                hi = min(hi, rhs / coef)
            elif coef < 0:
                lo = max(lo, rhs / coef)
            elif rhs < 0:
                hi = -1.0
        out.append((lo, hi) if lo < hi else None)
    return out


def weighted_choice(instance: Instance, points: Sequence[P], preference: float) -> P:
    r"""The minimiser of :math:`F_\alpha` over front points (fewest corrections on ties)."""
    wl, wk = eq14_weights(instance, preference)
    return min(points, key=lambda p: (wl * p.length + wk * p.corrections, p.corrections))
