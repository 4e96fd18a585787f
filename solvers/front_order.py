"""The one definition of a front, which every method, ``certify`` and ``verify`` share.

A front is built from candidate points ``(corrections k, length L, probability p)`` (``p`` is
``None`` outside Problem 3: every point then has the same probability). Sorted by ``(k, -p,
L)``, a candidate joins the front iff it is :func:`~uavplan.solvers.tolerance.strictly_shorter`
(shorter by more than the package's length tolerance) than every point already kept with at
most its corrections and at least its probability. Hence:

* of the candidates with the same ``(k, p)`` only the shortest can be kept;
* a point with more corrections (or less probability) is kept only if it buys more than the
  tolerance in length: when two lengths agree to the tolerance, the point with fewer
  corrections (or more probability) is the front's, whichever is a few ulps shorter.

In Problems 1 and 2 the kept lengths strictly decrease, and being strictly shorter than the
last point kept is enough: it makes a candidate strictly shorter than every earlier one (the
tolerance grows with the length by less than the length does), so the front's consecutive
points are what ``verify`` checks. Filtering
all candidates or only the exactly non-dominated ones gives the same front: a candidate that
another dominates exactly is dropped by that one or by whatever dropped it.

Two fronts answer the same question (:func:`same_front`) when they describe the same
staircase to the tolerance: for every point of either, the shortest length of each front
among its points with at most that many corrections and at least that probability agrees
(:func:`~uavplan.solvers.tolerance.same_length`), and each is a front by the definition
above. The fewest corrections and the exact probabilities must match; a length that differs
by more than the tolerance, or a point that one front holds and the other cannot match, is a
real disagreement. Only a gap between two lengths within a few ulps of the tolerance itself
(not a gap of a few ulps) can make two correct methods, summing in different orders, keep
different points with staircases more than the tolerance apart.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable, Sequence
from fractions import Fraction
from typing import TypeVar

from .tolerance import same_length, strictly_shorter

T = TypeVar("T")

Value = tuple[int, float, Fraction | None]
"""``(corrections, length, exact probability or None)``: what a front point is compared by."""


def _order(v: Value) -> tuple[int, Fraction, float]:
    k, length, p = v
    return (k, -(p if p is not None else Fraction(1)), length)


def _covers(g: Value, v: Value) -> bool:
    """Whether ``g`` has at most ``v``'s corrections and at least its probability."""
    return g[0] <= v[0] and (g[2] is None or v[2] is None or g[2] >= v[2])


def front_of(items: Iterable[T], value: Callable[[T], Value]) -> list[T]:
    """Return the front of ``items`` (module docstring), in order of ``(k, -p, L)``.

    ``value`` gives each item's ``(corrections, length, probability or None)``.
    """
    kept: list[tuple[Value, T]] = []
    for item in sorted(items, key=lambda it: _order(value(it))):
        v = value(item)
        if all(strictly_shorter(v[1], g[1]) for g, _ in kept if _covers(g, v)):
            kept.append((v, item))
    return [item for _, item in kept]


def front_values(values: Iterable[Value]) -> list[Value]:
    """The front of some ``(corrections, length, probability)`` values (:func:`front_of`)."""
    return front_of(values, lambda v: v)


def is_front(values: Sequence[Value]) -> bool:
    """Whether ``values`` is a front: its own :func:`front_values`, in order."""
    return front_values(values) == list(values)


def shortest_covering(front: Sequence[Value], v: Value) -> float:
    """The shortest length in ``front`` with at most ``v``'s corrections and at least its
    probability (``inf`` if none)."""
    return min((g[1] for g in front if _covers(g, v)), default=math.inf)


def same_front(a: Sequence[Value], b: Sequence[Value]) -> bool:
    """Whether two fronts describe the same staircase to the tolerance (module docstring);
    a list that is not a front (out of order, a point repeated or not strictly shorter than
    the one it follows) is the same as nothing."""
    if bool(a) != bool(b) or not (is_front(a) and is_front(b)):
        return False
    return all(same_length(shortest_covering(a, v), shortest_covering(b, v)) for v in [*a, *b])
