"""Near-collinear instances: correction points on the legs of a chain from A to B, placed so
that floating point makes the route through them a few ulps shorter than the leg they lie on.

:func:`collinear_instance` draws a chain A = V0, V1, ..., Vm = B (``segments`` = m legs; the
inner vertices are correction points off the line AB) and puts ``per_segment`` correction
points on each leg: for each, up to 64 positions are tried, and the first whose two legs sum,
in doubles, to less than the leg is kept (else the last tried, a few ulps longer); ``scatter``
points off the chain, in a band around AB, give the front real trade-offs between length and
corrections. A route through such a point makes one more correction to be, in floating point,
a few ulps shorter: no front point under the package's definition, yet a front point for an
order of lengths without tolerance. The limits are drawn around the error of flying A-B
straight, so the direct flight is sometimes feasible, sometimes not. With ``zones`` a sphere
blocks the line AB (clear of every leg of the chain) or, for a single leg, lies beside it;
``unreliable`` is the share of correction points flagged unreliable (Problem 3).
"""

from __future__ import annotations

import math

import numpy as np

from uavplan.model import Instance, Kind, Parameters
from uavplan.model.zones import Sphere


def _leg(a: np.ndarray, b: np.ndarray) -> float:
    """The leg's length as the checker sums it: sqrt(dx² + dy² + dz²)."""
    dx, dy, dz = (float(b[i]) - float(a[i]) for i in range(3))
    return math.sqrt(dx * dx + dy * dy + dz * dz)


def on_segment(rng: np.random.Generator, a: np.ndarray, b: np.ndarray) -> tuple[np.ndarray, bool]:
    """A point of segment a-b whose two legs sum to less than the leg a-b in doubles, if one
    is found among 64 tries (and whether it was)."""
    whole = _leg(a, b)
    p = a
    for _ in range(64):
        p = a + rng.uniform(0.15, 0.85) * (b - a)
        if _leg(a, p) + _leg(p, b) < whole:
            return p, True
    return p, False


def _distance_to_segment(c: np.ndarray, a: np.ndarray, b: np.ndarray) -> float:
    ab = b - a
    t = min(1.0, max(0.0, float(np.dot(c - a, ab) / np.dot(ab, ab))))
    return float(np.linalg.norm(c - (a + t * ab)))


def collinear_instance(
    seed: int,
    *,
    segments: int | None = None,
    per_segment: int | None = None,
    scatter: int | None = None,
    zones: bool = False,
    unreliable: float = 0.0,
) -> Instance:
    """A near-collinear instance (module docstring); ``segments`` (1 to 3), ``per_segment``
    (1 to 3) and ``scatter`` (0 to 3) are drawn from ``seed`` when not given."""
    rng = np.random.default_rng([seed, 32])
    m = int(segments if segments is not None else rng.integers(1, 4))
    c = per_segment
    total = rng.uniform(8_000.0, 40_000.0)
    a = np.array([rng.uniform(-30_000, 0), rng.uniform(-10_000, 10_000), rng.uniform(2e3, 9e3)])
    heading = rng.uniform(0, 2 * math.pi)
    climb = rng.uniform(-0.15, 0.15)
    d = np.array([math.cos(heading), math.sin(heading), climb])
    d /= np.linalg.norm(d)
    side = np.array([-math.sin(heading), math.cos(heading), 0.0])
    b = a + total * d
    vertices = [a]
    for i in range(1, m):
        offset = rng.uniform(0.05, 0.2) * total * rng.choice([-1.0, 1.0])
        vertices.append(a + (i / m) * total * d + offset * side)
    vertices.append(b)
    inner: list[np.ndarray] = list(vertices[1:-1])
    for u, w in zip(vertices, vertices[1:]):
        for _ in range(int(c if c is not None else rng.integers(1, 4))):
            inner.append(on_segment(rng, u, w)[0])
    for _ in range(int(scatter if scatter is not None else rng.integers(0, 4))):
        along = a + rng.uniform(0.1, 0.9) * total * d
        inner.append(along + rng.uniform(-0.15, 0.15) * total * side)
    n = len(inner)
    coords = np.vstack([a, *inner, b])
    kinds = np.concatenate([[int(Kind.START)], rng.integers(0, 2, size=n), [int(Kind.END)]])
    flags = np.zeros(n + 2, dtype=bool)
    flags[1:-1] = rng.random(n) < unreliable
    delta = rng.uniform(0.001, 0.002)
    straight = delta * total
    limits = straight * rng.uniform(0.25, 1.3, size=4)
    params = Parameters(
        alpha1=float(limits[0]),
        alpha2=float(limits[1]),
        beta1=float(limits[2]),
        beta2=float(limits[3]),
        theta=float(straight * rng.uniform(0.4, 1.4)),
        delta=float(delta),
    )
    name = f"collinear-{seed}-{m}{'z' if zones else ''}"
    inst = Instance(np.arange(n + 2), coords, kinds.astype(np.int8), flags, params, name)
    if not zones:
        return inst
    mid = 0.5 * (a + b)
    if m == 1:
        centre, radius = mid + 0.3 * total * side, 0.1 * total
    else:
        legs = zip(vertices, vertices[1:])
        clear = min(_distance_to_segment(mid, u, w) for u, w in legs)
        centre, radius = mid, 0.6 * clear
    zone = Sphere(float(centre[0]), float(centre[1]), float(centre[2]), float(radius), "z1")
    return inst.with_zones([zone])
