"""The package's one tolerance on lengths, and the slack of its length bounds.

Feasibility is never decided with a tolerance: the error rule decides every limit exactly as
the checker does (:mod:`uavplan.model.error_rule`). Lengths, which different methods sum in
different orders, are compared with :func:`same_length`: two exact methods agree when every
front point's length agrees to 1e-9 relative plus 1e-6 m.

The same tolerance orders lengths, and so defines every front the package builds
(:mod:`uavplan.solvers.front_order`): a length is *strictly shorter* than another
(:func:`strictly_shorter`) only if it is shorter by more than the tolerance. A point with more
corrections belongs to a front only if it is strictly shorter than every front point with fewer
corrections (in Problem 3, every one with fewer or as many corrections and at least its
probability); of two points whose lengths agree to the tolerance, the front keeps the one with
fewer corrections. A path a few ulps shorter through one more correction is therefore never a
front point, whatever order a method sums its legs in.
"""

from __future__ import annotations

import math

RELATIVE = 1e-9
"""Relative part of the length tolerance."""

ABSOLUTE = 1e-6
"""Absolute part of the length tolerance (m)."""

BOUND_TOL = ABSOLUTE
"""Slack (m) in length-bound pruning: a label is pruned only when its bound exceeds a known
length by more than this, which absorbs the rounding between summation orders."""


def length_tolerance(length: float) -> float:
    """The tolerance (m) on a length: 1e-9 of it plus 1e-6 m."""
    return RELATIVE * abs(length) + ABSOLUTE


def same_length(a: float, b: float) -> bool:
    """Whether two lengths (m) agree to the package's tolerance (1e-9 relative, 1e-6 m); an
    infinite length agrees only with itself."""
    if math.isinf(a) or math.isinf(b):
        return a == b
    return abs(a - b) <= RELATIVE * max(abs(a), abs(b)) + ABSOLUTE


def strictly_shorter(a: float, b: float) -> bool:
    """Whether length ``a`` (m) is shorter than ``b`` by more than the package's tolerance
    (:func:`same_length`); anything finite is strictly shorter than an infinite length."""
    return a < b and not same_length(a, b)
