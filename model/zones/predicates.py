r"""Whether a straight leg enters a zone, decided exactly on the input doubles.

The predicate
    The leg is :math:`X(t) = P + tD`, :math:`D = Q - P`, :math:`t \in [0, 1]`, and each zone
    is open (:mod:`uavplan.model.zones`). With :math:`W = c - P` and :math:`V = c - Q` (for a
    column, their horizontal parts), the leg enters the ball or the infinite column of centre
    ``c`` and radius ``r`` iff the least of :math:`|X(t) - c|^2` over [0, 1] is below
    :math:`r^2`; that least value is at an end, or at :math:`t^* = W \cdot D / |D|^2` when
    :math:`0 < t^* < 1`, where it is :math:`|W \times D|^2 / |D|^2` (Lagrange's identity).
    So the leg is blocked iff

    .. math::  |W|^2 < r^2 \;\lor\; |V|^2 < r^2 \;\lor\;
               \bigl(W \cdot D > 0 \land V \cdot D < 0 \land |W \times D|^2 < r^2 |D|^2\bigr),

    five signs of polynomials in the input doubles. A column of bounded height is the infinite
    column on the part of the leg in the closed slab ``bottom <= z <= top``, when that part is
    more than a point (the open zone then meets the leg iff the closed part meets the open
    column); a box is the slab test, the leg blocked iff :math:`\max(0, \text{lower ends}) <
    \min(1, \text{upper ends})`, each end a quotient ``(level - p) / d``.

The float filter and its bound
    Each sign is first taken in double precision. A sum-of-products tree evaluated in floating
    point carries, on each of its monomials, at most ``k`` rounding factors :math:`(1 +
    \delta)`, :math:`|\delta| \le u = 2^{-53}` (``k`` counted as ``k(a * b) = k(a) + k(b) +
    1``, ``k(a ± b) = max(k(a), k(b)) + 1``, a difference of inputs 1, an input 0), so the
    computed value is within :math:`\gamma_k M` of the exact one, where ``M`` is the tree with
    every term taken in absolute value, and the computed ``M`` is at least :math:`(1 -
    \gamma_k) M` (Higham, *Accuracy and Stability of Numerical Algorithms*, §3.1). A sign is
    therefore taken as computed when the value's magnitude exceeds ``E = 2 k u M + 2**-800``
    (the factor 2 covers :math:`\gamma_k / (1 - \gamma_k) \le (k + 1) u` and the rounding of
    ``E`` itself; ``2**-800`` is far above what underflow can add while every input is at most
    ``2**40`` in magnitude, and a pair with a larger input is decided exactly). A box's
    quotient is within :math:`3.1 u` of its computed value, relatively, so the slab test is
    taken as computed when its two ends differ by more than twice that bound.

The exact fallback
    A pair whose float signs leave the answer open (a leg ending on, starting on or tangent
    to a surface, a leg grazing an edge, a very long leg against a very small zone) is
    decided again in rational arithmetic: :class:`fractions.Fraction` of a double is exact,
    and the five signs (or the slab ends) are then exact. The float filter decides all but a
    band about :math:`10^{-14}` wide (relative), so the exact path is rare and the vectorised
    speed is kept. A call with a few legs (the flown-leg test asks for one at a time) runs
    the same filter, with the same bounds, on Python floats.
"""

from __future__ import annotations

from collections.abc import Sequence
from fractions import Fraction

import numpy as np

__all__ = ["in_ball", "point_in_zone", "segments_boxes", "segments_cylinders", "segments_spheres"]

_U = 2.0**-53
"""The unit roundoff of a double."""

_ETA = 2.0**-800
"""An absolute term of every bound, far above what underflow can add (module docstring)."""

_SAFE = 2.0**40
"""The largest input magnitude the float filter's bound covers; a pair beyond is exact."""


def _bound(k: int, m: np.ndarray) -> np.ndarray:
    return (2.0 * k * _U) * m + _ETA


def _signs(value: np.ndarray, m: np.ndarray, k: int) -> tuple[np.ndarray, np.ndarray]:
    """Where ``value`` (its absolute tree ``m``, ``k`` roundings) is certainly negative and
    certainly positive."""
    e = _bound(k, m)
    return value < -e, value > e


def _rows_dot(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """The dot product of each row of ``a`` with the same row of ``b`` (any order of the
    sum: the bound counts ``dim - 1`` additions whatever the order)."""
    return np.einsum("ij,ij->i", a, b)


def _ball_filter(
    p: np.ndarray, q: np.ndarray, c: np.ndarray, r: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Where the legs certainly enter and certainly miss the open balls (discs when the
    arrays have two columns) of centres ``c`` and radii ``r``: the module's five signs,
    filtered."""
    with np.errstate(over="ignore", invalid="ignore"):  # out of range: undecided, exact
        return _ball_filter_signs(p, q, c, r)


def _ball_filter_signs(
    p: np.ndarray, q: np.ndarray, c: np.ndarray, r: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    dim = p.shape[1]
    w, v, d = c - p, c - q, q - p
    r2 = r * r
    # roundings k: a difference 1, a product of two 3, a dot product 3 + (dim - 1)
    k_dot = 3 + dim - 1
    ww, vv = _rows_dot(w, w), _rows_dot(v, v)
    a_in, a_out = _signs(ww - r2, ww + r2, k_dot + 1)
    b_in, b_out = _signs(vv - r2, vv + r2, k_dot + 1)
    aw, ad = np.abs(w), np.abs(d)
    wd_neg, wd_pos = _signs(_rows_dot(w, d), _rows_dot(aw, ad), k_dot)
    vd_neg, vd_pos = _signs(_rows_dot(v, d), _rows_dot(np.abs(v), ad), k_dot)
    if dim == 2:
        left, right = w[:, 0] * d[:, 1], w[:, 1] * d[:, 0]
        cross, cross_m = left - right, np.abs(left) + np.abs(right)
        cross, cross_m = cross * cross, cross_m * cross_m
    else:
        left = w[:, [1, 2, 0]] * d[:, [2, 0, 1]]
        right = w[:, [2, 0, 1]] * d[:, [1, 2, 0]]
        comps, mags = left - right, np.abs(left) + np.abs(right)
        cross, cross_m = _rows_dot(comps, comps), _rows_dot(mags, mags)
    rd = r2 * _rows_dot(d, d)
    # a cross component 4, its square 9, their sum 9 + (components - 1); r^2 |D|^2 2 + k_dot
    k_cross = 9 + (0 if dim == 2 else 2)
    c_in, c_out = _signs(cross - rd, cross_m + rd, max(k_cross, k_dot + 2) + 1)
    interior = wd_pos & vd_neg
    not_interior = wd_neg | vd_pos | ~d.any(axis=1)  # or P == Q
    enters = a_in | b_in | (interior & c_in)
    misses = a_out & b_out & (not_interior | c_out)
    return enters, misses


def _large(*arrays: np.ndarray) -> np.ndarray:
    """Rows where some input exceeds what the float bound covers (or is not finite)."""
    out = np.zeros(arrays[0].shape[0], dtype=bool)
    for a in arrays:
        if not np.abs(a).max(initial=0.0) <= _SAFE:  # rarely: the accepted range is far below
            out |= ~(np.abs(a) <= _SAFE).all(axis=1)
    return out


def _settle(
    enters: np.ndarray, misses: np.ndarray, exact, p: np.ndarray, q: np.ndarray, z: np.ndarray
) -> np.ndarray:
    """The filtered answers, with every undecided row decided by ``exact``."""
    out = enters.copy()
    for i in np.flatnonzero(~(enters | misses)).tolist():
        out[i] = exact(p[i].tolist(), q[i].tolist(), z[i].tolist())
    return out


def _ball_scalar(p: Sequence[float], q: Sequence[float], c: Sequence[float], r: float) -> int:
    """:func:`_ball_filter` for one leg on Python floats (a single leg costs no numpy calls):
    1 enters, 0 misses, -1 undecided."""
    dim = len(p)
    if max(abs(x) for x in (*p, *q, *c, r)) > _SAFE:
        return -1
    w = [ci - pi for ci, pi in zip(c, p)]
    v = [ci - qi for ci, qi in zip(c, q)]
    d = [qi - pi for qi, pi in zip(q, p)]
    r2 = r * r
    k_dot = 3 + dim - 1
    ww, vv = sum(x * x for x in w), sum(x * x for x in v)
    e = 2.0 * (k_dot + 1) * _U
    a, b = ww - r2, vv - r2
    ea, eb = e * (ww + r2) + _ETA, e * (vv + r2) + _ETA
    if a < -ea or b < -eb:
        return 1
    ends_out = a > ea and b > eb
    e = 2.0 * k_dot * _U
    wd = sum(x * y for x, y in zip(w, d))
    vd = sum(x * y for x, y in zip(v, d))
    wd_e = e * sum(abs(x * y) for x, y in zip(w, d)) + _ETA
    vd_e = e * sum(abs(x * y) for x, y in zip(v, d)) + _ETA
    interior = wd > wd_e and vd < -vd_e
    not_interior = wd < -wd_e or vd > vd_e or not any(d)
    if dim == 2:
        pairs = [(w[0] * d[1], w[1] * d[0])]
    else:
        pairs = [(w[1] * d[2], w[2] * d[1]), (w[2] * d[0], w[0] * d[2]), (w[0] * d[1], w[1] * d[0])]
    cross = sum((x - y) * (x - y) for x, y in pairs)
    cross_m = sum((abs(x) + abs(y)) * (abs(x) + abs(y)) for x, y in pairs)
    rd = r2 * sum(x * x for x in d)
    k = max(9 + (0 if dim == 2 else 2), k_dot + 2) + 1
    g, eg = cross - rd, 2.0 * k * _U * (cross_m + rd) + _ETA
    if interior and g < -eg:
        return 1
    if ends_out and (not_interior or g > eg):
        return 0
    return -1


def _one_sphere(p: list[float], q: list[float], z: list[float]) -> bool:
    decided = _ball_scalar(p, q, z[:3], z[3])
    return sphere_exact(p, q, z) if decided < 0 else bool(decided)


def _one_cylinder(p: list[float], q: list[float], z: list[float]) -> bool:
    bottom, top = z[3], z[4]
    low, high = min(p[2], q[2]), max(p[2], q[2])
    if high <= bottom or low >= top:
        return False
    decided = _ball_scalar(p[:2], q[:2], z[:2], z[2])
    if decided == 0 or (decided == 1 and bottom <= low and high <= top):
        return bool(decided)
    return cylinder_exact(p, q, z)


def _one_box(p: list[float], q: list[float], z: list[float]) -> bool:
    lo, hi, size = 0.0, 1.0, 0.0
    for k in range(3):
        dk = q[k] - p[k]
        if dk == 0.0:
            if not z[k] < p[k] < z[k + 3]:
                return False
            continue
        t1, t2 = (z[k] - p[k]) / dk, (z[k + 3] - p[k]) / dk
        if max(abs(t1), abs(t2), abs(p[k]), abs(q[k]), abs(z[k]), abs(z[k + 3])) > _SAFE:
            return box_exact(p, q, z)
        lo, hi = max(lo, min(t1, t2)), min(hi, max(t1, t2))
        size = max(size, abs(t1), abs(t2))
    e = 2.0 * (4.0 * _U * size + _ETA)
    gap = hi - lo
    if gap > e or gap < -e:
        return gap > 0.0
    return box_exact(p, q, z)


_FEW = 4
"""Up to this many legs are tested one by one on Python floats, without numpy's overhead."""


# ---------------------------------------------------------------------------------------------
# Exact predicates on Python floats (every value a Fraction of its double).


def _ball_exact(p: list[Fraction], q: list[Fraction], c: list[Fraction], r2: Fraction) -> bool:
    """Whether the closed segment ``p`` -> ``q`` meets the open ball of centre ``c``, radius
    squared ``r2`` (any dimension), in exact arithmetic."""
    w = [ci - pi for ci, pi in zip(c, p)]
    v = [ci - qi for ci, qi in zip(c, q)]
    d = [qi - pi for qi, pi in zip(q, p)]
    ww = sum(x * x for x in w)
    if ww < r2 or sum(x * x for x in v) < r2:
        return True
    wd = sum(x * y for x, y in zip(w, d))
    if not (wd > 0 and sum(x * y for x, y in zip(v, d)) < 0):
        return False
    dd = sum(x * x for x in d)
    return ww * dd - wd * wd < r2 * dd


def sphere_exact(p: list[float], q: list[float], z: list[float]) -> bool:
    """Whether the leg ``p`` -> ``q`` enters the sphere ``z`` = (cx, cy, cz, r), exactly."""
    f = Fraction
    r = f(z[3])
    return _ball_exact([f(x) for x in p], [f(x) for x in q], [f(x) for x in z[:3]], r * r)


def cylinder_exact(p: list[float], q: list[float], z: list[float]) -> bool:
    """Whether the leg ``p`` -> ``q`` enters the cylinder ``z`` = (cx, cy, r, bottom, top),
    exactly: the infinite column on the part of the leg in the closed slab."""
    f = Fraction
    cx, cy, r, bottom, top = z
    pz, qz = f(p[2]), f(q[2])
    lo, hi = f(0), f(1)
    dz = qz - pz
    if dz == 0:
        if not bottom < p[2] < top:
            return False
    else:
        for level, lower in ((bottom, dz > 0), (top, dz < 0)):
            if level in (float("inf"), float("-inf")):
                continue
            t = (f(level) - pz) / dz
            lo, hi = (max(lo, t), hi) if lower else (lo, min(hi, t))
        if not lo < hi:
            return False
    ph, qh = [f(p[0]), f(p[1])], [f(q[0]), f(q[1])]
    dh = [b - a for a, b in zip(ph, qh)]
    start = [a + lo * e for a, e in zip(ph, dh)]
    end = [a + hi * e for a, e in zip(ph, dh)]
    rr = f(r)
    return _ball_exact(start, end, [f(cx), f(cy)], rr * rr)


def box_exact(p: list[float], q: list[float], z: list[float]) -> bool:
    """Whether the leg ``p`` -> ``q`` enters the box ``z`` = (xmin, ymin, zmin, xmax, ymax,
    zmax), exactly: the slab test in rationals."""
    f = Fraction
    lo, hi = f(0), f(1)
    for k in range(3):
        pk, dk = f(p[k]), f(q[k]) - f(p[k])
        if dk == 0:
            if not z[k] < p[k] < z[k + 3]:
                return False
            continue
        t1, t2 = (f(z[k]) - pk) / dk, (f(z[k + 3]) - pk) / dk
        lo, hi = max(lo, min(t1, t2)), min(hi, max(t1, t2))
        if not lo < hi:
            return False
    return True


# ---------------------------------------------------------------------------------------------
# Many legs at once: P (m, 3), Q (m, 3), each against the zone of its row.


def _rows(p: np.ndarray, q: np.ndarray, z: np.ndarray) -> zip[tuple[list, list, list]]:
    return zip(p.tolist(), q.tolist(), z.tolist())


def segments_spheres(p: np.ndarray, q: np.ndarray, z: np.ndarray) -> np.ndarray:
    """Straight legs against spheres ``z`` = (m, 4): cx, cy, cz, r."""
    if p.shape[0] <= _FEW:
        return np.array([_one_sphere(*r) for r in _rows(p, q, z)], dtype=bool)
    large = _large(p, q, z)
    enters, misses = _ball_filter(p, q, z[:, :3], z[:, 3])
    return _settle(enters & ~large, misses & ~large, sphere_exact, p, q, z)


def segments_cylinders(p: np.ndarray, q: np.ndarray, z: np.ndarray) -> np.ndarray:
    """Straight legs against cylinders ``z`` = (m, 5): cx, cy, r, bottom, top."""
    if p.shape[0] <= _FEW:
        return np.array([_one_cylinder(*r) for r in _rows(p, q, z)], dtype=bool)
    large = _large(p, q, z[:, :3])  # the ends are only compared, exactly
    enters, misses = _ball_filter(p[:, :2], q[:, :2], z[:, :2], z[:, 2])
    low, high = np.minimum(p[:, 2], q[:, 2]), np.maximum(p[:, 2], q[:, 2])
    bottom, top = z[:, 3], z[:, 4]
    off_slab = (high <= bottom) | (low >= top)  # the open slab holds no point of the leg
    in_slab = (bottom <= low) & (high <= top) & ~off_slab  # the closed slab holds all the leg
    enters = enters & in_slab & ~large
    misses = (misses | off_slab) & ~large
    return _settle(enters, misses, cylinder_exact, p, q, z)


def segments_boxes(p: np.ndarray, q: np.ndarray, z: np.ndarray) -> np.ndarray:
    """Straight legs against boxes ``z`` = (m, 6): xmin, ymin, zmin, xmax, ymax, zmax."""
    m = p.shape[0]
    if m <= _FEW:
        return np.array([_one_box(*r) for r in _rows(p, q, z)], dtype=bool)
    d = q - p
    lo, hi = np.zeros(m), np.ones(m)
    size = np.zeros(m)
    outside = np.zeros(m, dtype=bool)
    unsure = _large(p, q, z)
    for k in range(3):
        moving = d[:, k] != 0.0
        outside |= ~moving & ~((z[:, k] < p[:, k]) & (p[:, k] < z[:, k + 3]))
        with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
            t1 = (z[:, k] - p[:, k]) / d[:, k]
            t2 = (z[:, k + 3] - p[:, k]) / d[:, k]
        t1, t2 = np.where(moving, t1, 0.0), np.where(moving, t2, 1.0)
        unsure |= ~(np.isfinite(t1) & np.isfinite(t2))
        lo, hi = np.maximum(lo, np.minimum(t1, t2)), np.minimum(hi, np.maximum(t1, t2))
        size = np.maximum(size, np.maximum(np.abs(t1), np.abs(t2)))
    # each end is within 3.1 u |t| of its computed value; 4 u covers the rounding of the bound
    with np.errstate(invalid="ignore", over="ignore"):
        gap = hi - lo
        e = 2.0 * (4.0 * _U * size + _ETA)
    enters = ~outside & ~unsure & (gap > e)
    misses = outside | (~unsure & (gap < -e))
    return _settle(enters, misses, box_exact, p, q, z)


def point_in_zone(shape: str, point: list[float], z: list[float]) -> bool:
    """Whether ``point`` lies inside the open zone of ``shape`` and numbers ``z`` (as
    :func:`segments_spheres` and its siblings read them), exactly."""
    if shape == "box":
        return all(z[k] < point[k] < z[k + 3] for k in range(3))
    if shape == "sphere":
        return in_ball(point[0] - z[0], point[1] - z[1], point[2] - z[2], z[3], point, z[:3])
    if not z[3] < point[2] < z[4]:
        return False
    return in_ball(point[0] - z[0], point[1] - z[1], 0.0, z[2], point[:2], z[:2])


def in_ball(
    dx: float, dy: float, dz: float, r: float, point: Sequence[float], centre: Sequence[float]
) -> bool:
    """Whether ``point`` lies in the open ball of ``centre`` (of as many coordinates) and
    radius ``r``, given the differences ``point - centre`` as computed (``dz`` 0 for a disc):
    the filtered sign of ``|point - centre|^2 - r^2`` (k = 6 roundings; underflow adds at
    most a few ``2**-1075`` whatever the magnitudes, as there are no cofactors), then
    rationals."""
    ww = (dx * dx + dy * dy) + dz * dz
    r2 = r * r
    g = ww - r2
    e = (12.0 * _U) * (ww + r2) + _ETA
    if g < -e:
        return True
    if g > e:
        return False
    f = Fraction
    return sum((f(a) - f(b)) ** 2 for a, b in zip(point, centre)) < f(r) ** 2
