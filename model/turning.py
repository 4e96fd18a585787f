r"""Problem 2: the flown length of a leg under a minimum turning radius.

The geometric model (the default, ``"geometric"``)
    From point P with unit heading :math:`u` the UAV reaches the next point Q by turning on a
    circle of radius R (200 m unless given) in the plane spanned by :math:`u` and
    :math:`w = Q - P`, toward Q, until its heading points at Q, then flying straight. Write
    :math:`D = |w|`, :math:`a = w \cdot u` (how far Q lies ahead) and :math:`b = |w - a u|`
    (how far to the side), and let :math:`e_2 = (w - a u) / b` be the unit vector toward Q
    across the heading. In the plane's coordinates :math:`(u, e_2)`, Q is :math:`(a, b)` with
    :math:`b \ge 0` and the turning circle's centre is :math:`C = (0, R)`. When Q lies on or
    outside that circle (:math:`D^2 \ge 2bR`), the straight part is the tangent from Q,

    .. math:: s = \sqrt{|Q - C|^2 - R^2} = \sqrt{D^2 - 2bR},

    and the turn angle :math:`\varphi \in [0, 2\pi)` solves :math:`Q = T + s\,t` with the
    tangent point :math:`T = R(\sin\varphi, 1 - \cos\varphi)` and exit heading
    :math:`t = (\cos\varphi, \sin\varphi)`:

    .. math:: \cos\varphi = \frac{s a - R(b - R)}{s^2 + R^2}, \qquad
              \sin\varphi = \frac{R a + s (b - R)}{s^2 + R^2}.

    The leg's flown length is the arc plus the straight part, :math:`R\varphi + s`; both errors
    grow by δ per metre over all of it; the exit heading :math:`\cos\varphi\,u +
    \sin\varphi\,e_2` (the straight part's direction) is the heading of the next leg.

    Special cases, all decided here and used by every caller:

    * *Collinear ahead* (:math:`b = 0, a > 0`): no turn, the leg is the chord.
    * *Target behind*: nothing special -- the formulas give a turn of more than π/2 (up to
      nearly 2π for a point just behind the start of the circle). Exactly behind
      (:math:`b = 0, a < 0`) the plane is not defined by u and w; the turn is then made in the
      plane of u and the horizontal direction to its left, :math:`e_2 \propto \hat z \times u`
      (or :math:`\hat y` for a vertical heading). Every plane gives the same length.
    * *Q inside the turning circle* (:math:`D^2 < 2bR`, which needs :math:`D < 2R`): no
      turn toward Q followed by a straight line reaches it. The leg is then flown as the
      *turn away*: the same construction on the circle on the other side,
      :math:`e_2 \to -e_2`, :math:`b \to -b`, which always exists because Q lies outside
      that circle. This is a correct, flyable manoeuvre (radius R, then straight), longer than
      the chord; it is not claimed to be the shortest curvature-bounded path to Q (a Dubins
      path can be shorter). Legs flown this way are marked ``"turn-away"``.
    * *Q = P* (a zero-length leg, only possible with duplicated coordinates): length 0 and
      the heading is kept.
    * *Heading at A*: free unless given. When free, the first leg is flown straight and its
      direction becomes the heading; when given, the first leg turns like any other.

    Every flown leg is at least its chord: the arc-then-tangent path joins P to Q, and no
    curve joining two points is shorter than the segment between them. So a sequence feasible
    under turning is feasible in Problem 1, with a Problem 1 length no larger -- the relaxation
    the exact Problem 2 solvers rest on.

The paper's model (``"paper"``, its Eqs. 23--26)
    The paper gives each leg j (from point i to point j, chord :math:`\eta_j = d_{ij}`) a
    turning radius and a turning distance,

    .. math:: r_j = \frac{\eta_j}{2}\cos\varphi_j, \qquad l_j = \pi r_j - 2 r_j,
              \qquad 200 \le r_j,

    where :math:`\varphi_j \in [0, \pi]` is the yaw angle between the horizontal projections
    of the previous leg and of leg j (Eq. 25's limit, read on horizontal projections). We fly
    leg j as :math:`\eta_j + l_j`: the chord plus the turning distance (a semicircle of
    radius :math:`r_j` replacing its diameter), errors growing over all of it, and a leg with
    :math:`r_j < R` (equivalently :math:`\cos\varphi_j < 2R/\eta_j`: every turn on a leg
    shorter than 2R, and every turn of π/2 or more) is infeasible. The heading after a leg is
    its chord direction. With a free heading the first leg has no turn; a zero horizontal
    projection (a vertical leg or heading) counts as no yaw, :math:`\varphi_j = 0`.

    How this differs from the geometric model: the expression :math:`\frac{\eta}{2}\cos\varphi`
    is not the radius of any arc tangent to the heading through Q (that radius is
    :math:`\eta / (2\sin\varphi)`, infinite for a straight leg); :math:`l_j` is largest for a
    leg with no turn at all (:math:`(\pi/2 - 1)\,\eta_j`, 57 % of the chord) and shrinks as the
    turn grows; and the altitude change of a leg never enters the yaw angle. It is offered to
    reproduce the paper's figures, not as a flight model.

:func:`turn_leg` and :func:`paper_leg` compute one leg with the ``math`` module: the checker
uses them. :func:`turn_legs` and :func:`paper_legs` compute many legs at once with numpy: the
solvers use them. The two implementations are written apart and tested against each other.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING, NamedTuple

import numpy as np

if TYPE_CHECKING:
    from .instance import Instance

MODELS = ("geometric", "paper")
"""The turning models: the default geometric one and the paper's Eqs. 23--26."""

STRAIGHT_TOL = 1e-12
"""A target within this fraction of the leg's length of the heading line counts as on it."""

ON_CIRCLE_TOL = 1e-12
"""A target this close (relatively) to the turning circle counts as on it, not inside."""


@dataclass(frozen=True)
class Turning:
    """How Problem 2 flies its legs: turning radius, heading at A, and turning model.

    Parameters
    ----------
    radius
        Minimum turning radius R (m), positive.
    heading
        Heading at A as a 3-vector (any length but zero), or ``None`` for a free heading.
    model
        ``"geometric"`` (the default) or ``"paper"`` (see the module docstring).

    Raises
    ------
    ValueError
        If a field is out of range.
    """

    radius: float = 200.0
    heading: tuple[float, float, float] | None = None
    model: str = "geometric"

    def __post_init__(self) -> None:
        if not (math.isfinite(self.radius) and self.radius > 0):
            raise ValueError(f"field 'radius': must be a positive number, got {self.radius!r}")
        if self.model not in MODELS:
            raise ValueError(
                f"field 'model': expected one of {', '.join(MODELS)}, got {self.model!r}"
            )
        if self.heading is not None:
            h = tuple(float(c) for c in self.heading)
            if len(h) != 3 or not all(math.isfinite(c) for c in h):
                raise ValueError(f"field 'heading': expected three finite numbers, got {h!r}")
            norm = math.sqrt(h[0] * h[0] + h[1] * h[1] + h[2] * h[2])
            if norm == 0.0:
                raise ValueError("field 'heading': the heading at A must not be the zero vector")
            object.__setattr__(self, "heading", (h[0] / norm, h[1] / norm, h[2] / norm))
        object.__setattr__(self, "radius", float(self.radius))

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


def default_turning(instance: Instance) -> Turning:
    """The geometric model with the instance's turning radius and a free heading at A."""
    return Turning(radius=instance.params.turning_radius)


@dataclass(frozen=True)
class FlownLeg:
    """One leg flown under a turning model.

    Attributes
    ----------
    chord
        Straight-line distance P to Q (m).
    arc
        Length flown on the turning circle (m); for the paper's model its turning distance.
    straight
        Length flown straight after the turn (m); for the paper's model the chord.
    angle
        Turn angle (rad): the geometric model's φ, or the paper's yaw angle.
    heading
        Unit heading on arrival at Q, the next leg's starting heading (``None``: still free,
        after a zero-length first leg).
    manoeuvre
        ``"straight"``, ``"turn"``, ``"turn-away"`` (Q inside the turning circle) or
        ``"too-tight"`` (paper's model: r < R, the leg cannot be flown).
    centre
        Centre of the turning circle (geometric model, a turn only; else ``None``).
    """

    chord: float
    arc: float
    straight: float
    angle: float
    heading: tuple[float, float, float] | None
    manoeuvre: str
    centre: tuple[float, float, float] | None = None

    @property
    def length(self) -> float:
        """Flown length (m): arc plus straight."""
        return self.arc + self.straight

    @property
    def flyable(self) -> bool:
        """Whether the leg can be flown at all."""
        return self.manoeuvre != "too-tight"


Vec = tuple[float, float, float]


def _sub(a: Vec, b: Vec) -> Vec:
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def _dot(a: Vec, b: Vec) -> float:
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def _norm(a: Vec) -> float:
    return math.sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2])


def _scaled(a: Vec, k: float) -> Vec:
    return (a[0] * k, a[1] * k, a[2] * k)


def _side(u: Vec) -> Vec:
    """A unit vector across heading ``u``: horizontal and to its left, or y for a vertical u."""
    left = (-u[1], u[0], 0.0)  # z x u
    n = _norm(left)
    return (0.0, 1.0, 0.0) if n < 1e-12 else _scaled(left, 1.0 / n)


def _unit(a: Vec) -> Vec:
    return _scaled(a, 1.0 / _norm(a))


def turn_leg(p: Vec, u: Vec | None, q: Vec, radius: float) -> FlownLeg:
    """Fly from ``p`` with unit heading ``u`` (``None``: free) to ``q`` under the geometric model.

    Parameters
    ----------
    p, q
        Start and end of the leg (m).
    u
        Unit heading at ``p``; ``None`` for a free heading (the leg is flown straight).
    radius
        Turning radius R (m).

    Returns
    -------
    FlownLeg
        Arc and straight lengths, turn angle, exit heading (see the module docstring).
    """
    p = (float(p[0]), float(p[1]), float(p[2]))
    q = (float(q[0]), float(q[1]), float(q[2]))
    w = _sub(q, p)
    d = _norm(w)
    if d == 0.0:
        return FlownLeg(0.0, 0.0, 0.0, 0.0, u, "straight")
    if u is None:
        return FlownLeg(d, 0.0, d, 0.0, _scaled(w, 1.0 / d), "straight")
    a = _dot(w, u)
    across = _sub(w, _scaled(u, a))
    b = _norm(across)
    if b <= STRAIGHT_TOL * d:
        if a > 0:
            return FlownLeg(d, 0.0, d, 0.0, _scaled(w, 1.0 / d), "straight")
        b, e2 = 0.0, _side(u)
    else:
        e2 = _scaled(across, 1.0 / b)
    manoeuvre = "turn"
    if d * d < 2.0 * b * radius * (1.0 - ON_CIRCLE_TOL):
        manoeuvre, b, e2 = "turn-away", -b, _scaled(e2, -1.0)
    s = math.sqrt(max(d * d - 2.0 * b * radius, 0.0))
    y = radius * a + s * (b - radius)
    x = s * a - radius * (b - radius)
    phi = math.atan2(y, x)
    if phi < 0.0:
        # A target ahead is never reached by a turn of nearly 2 pi: that sign is rounding.
        phi = 0.0 if (a > 0.0 and phi > -1e-9) else phi + 2.0 * math.pi
    c, sn = math.cos(phi), math.sin(phi)
    heading = _unit((c * u[0] + sn * e2[0], c * u[1] + sn * e2[1], c * u[2] + sn * e2[2]))
    centre = (p[0] + radius * e2[0], p[1] + radius * e2[1], p[2] + radius * e2[2])
    return FlownLeg(d, radius * phi, s, phi, heading, manoeuvre, centre)


def paper_leg(p: Vec, u: Vec | None, q: Vec, radius: float) -> FlownLeg:
    """Fly from ``p`` with heading ``u`` (``None``: free) to ``q`` under the paper's Eqs. 23--26.

    See the module docstring; a leg whose radius :math:`r_j` is below ``radius`` is returned
    with manoeuvre ``"too-tight"``.
    """
    p = (float(p[0]), float(p[1]), float(p[2]))
    q = (float(q[0]), float(q[1]), float(q[2]))
    w = _sub(q, p)
    d = _norm(w)
    heading = _scaled(w, 1.0 / d) if d > 0.0 else u
    if u is None:
        return FlownLeg(d, 0.0, d, 0.0, heading, "straight")
    hu = math.hypot(u[0], u[1])
    hw = math.hypot(w[0], w[1])
    if hu == 0.0 or hw == 0.0:
        cos_yaw = 1.0
    else:
        cos_yaw = max(-1.0, min(1.0, (u[0] * w[0] + u[1] * w[1]) / (hu * hw)))
    r = 0.5 * d * cos_yaw
    yaw = math.acos(cos_yaw)
    if r < radius:
        return FlownLeg(d, 0.0, d, yaw, heading, "too-tight")
    return FlownLeg(d, (math.pi - 2.0) * r, d, yaw, heading, "turn")


def least_excess(turning: Turning) -> float:
    r"""The least length (m) a leg flown from a set heading adds to its chord in ``turning``.

    0 in the geometric model (a straight leg adds nothing); :math:`(\pi - 2) R` in the paper's
    model, whose legs need :math:`r_j \ge R`. Lower bounds may add it once per such leg.
    """
    return (math.pi - 2.0) * turning.radius if turning.model == "paper" else 0.0


LEG_FUNCTIONS = {"geometric": turn_leg, "paper": paper_leg}
"""Turning model name -> its one-leg function."""


class Legs(NamedTuple):
    """Many legs at once (:func:`turn_legs`, :func:`paper_legs`): arrays over the legs."""

    length: np.ndarray
    heading: np.ndarray
    flyable: np.ndarray


def turn_legs(p: np.ndarray, u: np.ndarray, q: np.ndarray, radius: float) -> Legs:
    """The geometric model on arrays: legs from rows of ``p`` with headings ``u`` to ``q``.

    A heading row of zeros is a free heading. Returns flown lengths, exit headings (unit rows)
    and ``flyable`` (always True in this model). Written apart from :func:`turn_leg`, which
    the checker uses; the tests hold the two together.
    """
    w = q - p
    d2 = np.einsum("ij,ij->i", w, w)
    d = np.sqrt(d2)
    free = ~np.any(u != 0.0, axis=1)
    a = np.einsum("ij,ij->i", w, u)
    across = w - a[:, None] * u
    b = np.sqrt(np.einsum("ij,ij->i", across, across))
    on_line = b <= STRAIGHT_TOL * d
    straight = free | (on_line & (a > 0)) | (d == 0.0)
    with np.errstate(invalid="ignore", divide="ignore"):
        e2 = across / np.where(on_line, 1.0, b)[:, None]
    if np.any(on_line & ~straight):
        behind = np.flatnonzero(on_line & ~straight)
        left = np.stack([-u[behind, 1], u[behind, 0], np.zeros(behind.size)], axis=1)
        n = np.sqrt(np.einsum("ij,ij->i", left, left))
        vertical = n < 1e-12
        left[vertical] = (0.0, 1.0, 0.0)
        n[vertical] = 1.0
        e2[behind] = left / n[:, None]
        b[behind] = 0.0
    away = d2 < 2.0 * b * radius * (1.0 - ON_CIRCLE_TOL)
    b = np.where(away, -b, b)
    e2 = np.where(away[:, None], -e2, e2)
    s = np.sqrt(np.maximum(d2 - 2.0 * b * radius, 0.0))
    phi = np.arctan2(radius * a + s * (b - radius), s * a - radius * (b - radius))
    rounding = (phi < 0.0) & (a > 0.0) & (phi > -1e-9)
    phi = np.where(phi < 0.0, np.where(rounding, 0.0, phi + 2.0 * np.pi), phi)
    phi = np.where(straight, 0.0, phi)
    length = np.where(straight, d, radius * phi + s)
    heading = np.cos(phi)[:, None] * u + np.sin(phi)[:, None] * e2
    with np.errstate(invalid="ignore", divide="ignore"):
        chord_dir = w / np.where(d > 0, d, 1.0)[:, None]
    heading = np.where(straight[:, None], chord_dir, heading)
    heading = np.where((d == 0.0)[:, None], u, heading)
    norm = np.sqrt(np.einsum("ij,ij->i", heading, heading))
    heading = heading / np.where(norm > 0, norm, 1.0)[:, None]
    return Legs(length, heading, np.ones(d.size, dtype=bool))


def paper_legs(p: np.ndarray, u: np.ndarray, q: np.ndarray, radius: float) -> Legs:
    """The paper's Eqs. 23--26 on arrays (see :func:`turn_legs` for the conventions)."""
    w = q - p
    d = np.sqrt(np.einsum("ij,ij->i", w, w))
    free = ~np.any(u != 0.0, axis=1)
    hu = np.hypot(u[:, 0], u[:, 1])
    hw = np.hypot(w[:, 0], w[:, 1])
    flat = (hu == 0.0) | (hw == 0.0)
    with np.errstate(invalid="ignore", divide="ignore"):
        cos_yaw = (u[:, 0] * w[:, 0] + u[:, 1] * w[:, 1]) / (hu * hw)
    cos_yaw = np.where(flat, 1.0, np.clip(cos_yaw, -1.0, 1.0))
    r = 0.5 * d * cos_yaw
    flyable = free | (r >= radius)
    length = np.where(free | ~flyable, d, d + (np.pi - 2.0) * r)
    with np.errstate(invalid="ignore", divide="ignore"):
        heading = w / np.where(d > 0, d, 1.0)[:, None]
    heading = np.where((d == 0.0)[:, None], u, heading)
    return Legs(length, heading, flyable)


ARRAY_FUNCTIONS = {"geometric": turn_legs, "paper": paper_legs}
"""Turning model name -> its array function."""


def arc_points(p: Vec, u: Vec, leg: FlownLeg, samples: int = 24) -> np.ndarray:
    """Points along the turning arc of a geometric leg flown from ``p`` with heading ``u``.

    Returns an array of shape ``(samples, 3)`` from ``p`` to the tangent point (a single row
    ``p`` for a leg without a turn), for drawing.
    """
    if leg.centre is None or leg.arc == 0.0:
        return np.array([p], dtype=float)
    P, U, C = (np.asarray(x, dtype=float) for x in (p, u, leg.centre))
    e2 = (C - P) / np.linalg.norm(C - P)
    t = np.linspace(0.0, leg.angle, samples)
    r = np.linalg.norm(C - P)
    return P + r * (np.sin(t)[:, None] * U + (1.0 - np.cos(t))[:, None] * e2)
