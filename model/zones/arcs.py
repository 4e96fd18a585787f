r"""Turning arcs against a zone, one arc at a time.

A turning arc :math:`X(s) = P + R\sin s\,u + R(1 - \cos s)\,e_2`, :math:`s \in [0, \varphi]`,
is cut at every angle where one of the zone's conditions can change (the roots of a sinusoid
for a sphere or a plane, of a degree-2 trigonometric polynomial for a cylinder's side, found as
polynomial roots on the unit circle); it is blocked iff the midpoint of some piece lies inside
the zone. The verdict is a floating-point one: trigonometry cannot be decided rationally.
"""

from __future__ import annotations

import math

import numpy as np

from .shapes import Cylinder, Point, Sphere, Zone

_TWO_PI = 2.0 * math.pi
_ON_CIRCLE = 1e-6
"""How far from the unit circle a polynomial root may be and still give a cut angle; an extra
cut only splits a piece in two, so a generous tolerance costs nothing."""


def _sinusoid_roots(alpha: float, beta: float, gamma: float) -> list[float]:
    """The angles s in [0, 2 pi) where ``alpha sin s + beta cos s == gamma``."""
    amp = math.hypot(alpha, beta)
    if amp == 0.0 or abs(gamma) > amp:
        return []
    psi = math.atan2(alpha, beta)
    spread = math.acos(max(-1.0, min(1.0, gamma / amp)))
    return [(psi + spread) % _TWO_PI, (psi - spread) % _TWO_PI]


def _trig2_roots(k: float, a1: float, b1: float, a2: float, b2: float) -> list[float]:
    """The angles where ``k + a1 sin s + b1 cos s + a2 sin 2s + b2 cos 2s == 0``."""
    coeffs = np.array(
        [(b2 - 1j * a2) / 2, (b1 - 1j * a1) / 2, k, (b1 + 1j * a1) / 2, (b2 + 1j * a2) / 2]
    )
    nonzero = np.flatnonzero(np.abs(coeffs) > 0.0)
    if nonzero.size < 2:
        return []
    roots = np.roots(coeffs[nonzero[0] : nonzero[-1] + 1])
    return [float(np.angle(z)) % _TWO_PI for z in roots if abs(abs(z) - 1.0) < _ON_CIRCLE]


def _arc_cuts(zone: Zone, centre: np.ndarray, ru: np.ndarray, re2: np.ndarray) -> list[float]:
    """The angles where the arc ``centre + sin s * ru - cos s * re2`` may cross the zone's
    surface (``ru`` = R u, ``re2`` = R e2)."""
    cuts: list[float] = []
    if isinstance(zone, Sphere):
        dv = centre - np.array([zone.x, zone.y, zone.z])
        r2 = float(ru @ ru)
        cuts += _sinusoid_roots(
            2.0 * float(dv @ ru), -2.0 * float(dv @ re2), zone.radius**2 - float(dv @ dv) - r2
        )
        return cuts
    if isinstance(zone, Cylinder):
        dh = centre[:2] - np.array([zone.x, zone.y])
        uh, eh = ru[:2], re2[:2]
        k = float(dh @ dh) + 0.5 * (float(uh @ uh) + float(eh @ eh)) - zone.radius**2
        cuts += _trig2_roots(
            k,
            2.0 * float(dh @ uh),
            -2.0 * float(dh @ eh),
            -float(uh @ eh),
            0.5 * (float(eh @ eh) - float(uh @ uh)),
        )
        for level in (zone.bottom, zone.top):
            if math.isfinite(level):
                cuts += _sinusoid_roots(float(ru[2]), -float(re2[2]), level - float(centre[2]))
        return cuts
    for axis in range(3):
        for level in (zone.lo[axis], zone.hi[axis]):
            cuts += _sinusoid_roots(float(ru[axis]), -float(re2[axis]), level - float(centre[axis]))
    return cuts


def arc_blocked(
    zone: Zone,
    p: Point,
    u: Point,
    e2: Point,
    radius: float,
    angle: float,
) -> bool:
    """Whether the turning arc from ``p`` (heading ``u``, toward unit ``e2``, radius ``radius``,
    turn ``angle``) enters ``zone``: cut at every angle where it may cross the surface, and
    blocked iff the midpoint of some piece is inside."""
    if not angle > 0.0:
        return False
    pv, uv, ev = (np.asarray(x, dtype=float) for x in (p, u, e2))
    ru, re2 = radius * uv, radius * ev
    centre = pv + re2
    cuts = sorted({0.0, angle, *(s for s in _arc_cuts(zone, centre, ru, re2) if 0.0 < s < angle)})
    for s0, s1 in zip(cuts, cuts[1:]):
        if zone.contains(arc_point(pv, ru, re2, 0.5 * (s0 + s1))):
            return True
    return False


def arc_point(p: np.ndarray, ru: np.ndarray, re2: np.ndarray, s: float) -> np.ndarray:
    """The point at angle ``s`` of the arc from ``p`` (``ru`` = R u, ``re2`` = R e2): the one
    formula for the pieces' midpoints and for the tangent point the straight part starts at."""
    return p + math.sin(s) * ru + (1.0 - math.cos(s)) * re2
