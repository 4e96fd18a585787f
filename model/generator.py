"""Contest-like instances of any size, deterministic by seed.

The contest's data set 1 covers 100 km x 100 km x 10 km with 611 correction points (half
vertical, half horizontal, 148 of them unreliable), A on the west edge at mid-height and B on
the east edge. :func:`generate` draws instances of the same kind over any area:

- the number of correction points is ``round(density * x_km * y_km)``, exactly;
- they are uniform over ``[0, x] x [0, y] x [0, 10 km]``;
- exactly ``round(vertical_share * n)`` of them are vertical, the rest horizontal, and exactly
  ``round(unreliable_share * n)`` are flagged unreliable, both chosen uniformly at random;
- A is at ``(0, y / 2, 5 km)`` and B on the opposite edge, ``(x, y / 2 + u, z)`` with ``u``
  uniform within a tenth of ``y`` and ``z`` uniform in ``[4 km, 6 km]``;
- the parameters default to data set 1's;
- ``zones`` no-fly zones (:mod:`uavplan.model.zones`), drawn after everything else (so the
  points of a seed are the same with or without them): each a sphere, a vertical column
  (a cylinder of unbounded height) or a box, the shape uniform, the centre uniform over the
  volume, the radius (a box's half-widths: each uniform in [radius / 2, radius]; its height
  from the ground) uniform in ``zone_radius``; a zone that would hold A or B is drawn again.

The same arguments give the same instance, bit for bit, on every machine (numpy's PCG64 stream
is stable across platforms and versions for the calls used here).

An instance must fit the accepted input (:mod:`uavplan.model.accepted_input`; ``docs/model.md``,
*Accepted input*): a side is at most :data:`MAX_SIDE_KM` (coordinates of at most 10⁹ m), and the
points, A and B included, at most :data:`~uavplan.model.accepted_input.MAX_POINTS` (500 000;
about 4.5 GiB at peak to build the candidate arcs at the contest's density). Both are checked
before anything is drawn, so a size that cannot fit is refused at once rather than after a
long wait and a ``MemoryError``.
"""

from __future__ import annotations

import math

import numpy as np

from .accepted_input import MAX_COORDINATE, MAX_POINTS, name_issue
from .instance import Instance
from .kinds import Kind
from .parameters import DATASET_PARAMETERS, ParameterError, Parameters
from .quoting import quote
from .zones import Box, Cylinder, Sphere, Zone

CONTEST_DENSITY = 611 / 10_000.0
"""Correction points per km² in data set 1 (611 points over 100 km x 100 km)."""

CONTEST_UNRELIABLE_SHARE = 148 / 611
"""Share of unreliable correction points in data set 1."""

ZONE_RADIUS = (1000.0, 5000.0)
"""The default range of the zones' radii (m)."""

HEIGHT = 10_000.0
"""Height of the generated volume (m), as in the contest."""

MAX_SIDE_KM = MAX_COORDINATE / 1000.0
"""The longest side (km): B's coordinate ``x`` is the side in metres."""

MAX_ZONES = 100_000
"""The most no-fly zones a generated instance may have."""


def generate(
    area_km: float | tuple[float, float] = 100.0,
    *,
    seed: int = 0,
    density: float = CONTEST_DENSITY,
    vertical_share: float = 0.5,
    unreliable_share: float = CONTEST_UNRELIABLE_SHARE,
    params: Parameters | None = None,
    name: str | None = None,
    zones: int = 0,
    zone_radius: tuple[float, float] | None = None,
) -> Instance:
    """Draw a contest-like instance.

    Parameters
    ----------
    area_km
        Side of the square area (km), or its ``(x, y)`` extent; A and B lie on the two edges
        ``x = 0`` and ``x = x_km``.
    seed
        Seed of the random stream; equal arguments give equal instances.
    density
        Correction points per km² (default: data set 1's, about 0.061).
    vertical_share, unreliable_share
        Shares of vertical and of unreliable points among the correction points, in [0, 1].
    params
        Error-model parameters (default: data set 1's).
    name
        Name of the instance (default ``gen-<x>x<y>km-s<seed>``, with ``-z<zones>`` when there
        are zones), under the rule for names (:func:`~uavplan.model.accepted_input.name_issue`).
    zones
        Number of no-fly zones (default 0).
    zone_radius
        Range ``(low, high)`` of the zones' radii (m), ``0 < low <= high``; default
        :data:`ZONE_RADIUS`. Only with ``zones``: given without them it is refused.

    Raises
    ------
    ParameterError
        If an argument is out of range; ``field`` names it. A side above
        :data:`MAX_SIDE_KM` is an ``area_km`` error, and so are more than ``MAX_POINTS``
        points (a ``density`` error when the density is above the contest's).
    """
    x_km, y_km = _checked(area_km, seed, density, vertical_share, unreliable_share)
    zone_radius = _checked_zones(zones, zone_radius)
    # The rule is the Instance's; checked here too, so that it is refused before any drawing,
    # as a ParameterError like every other argument.
    if name is not None and name_issue(name) is not None:
        raise ParameterError("name", str(name_issue(name)))
    params = DATASET_PARAMETERS["dataset1"] if params is None else params
    n = int(round(density * x_km * y_km))
    x, y = 1000.0 * x_km, 1000.0 * y_km
    rng = np.random.default_rng(int(seed))
    inner = rng.uniform(0.0, 1.0, size=(n, 3)) * np.array([x, y, HEIGHT])
    n_vertical = int(round(vertical_share * n))
    kinds = np.full(n, int(Kind.HORIZONTAL), dtype=np.int8)
    kinds[rng.permutation(n)[:n_vertical]] = int(Kind.VERTICAL)
    unreliable = np.zeros(n, dtype=bool)
    unreliable[rng.permutation(n)[: int(round(unreliable_share * n))]] = True
    end_y = y / 2 + rng.uniform(-0.1, 0.1) * y
    end_z = rng.uniform(4000.0, 6000.0)
    coords = np.vstack([[0.0, y / 2, 5000.0], inner, [x, end_y, end_z]])
    all_kinds = np.concatenate([[int(Kind.START)], kinds, [int(Kind.END)]]).astype(np.int8)
    flags = np.concatenate([[False], unreliable, [False]])
    drawn = _draw_zones(rng, int(zones), zone_radius, (x, y), coords[0], coords[-1])
    if name is None:
        name = f"gen-{x_km:g}x{y_km:g}km-s{int(seed)}" + (f"-z{int(zones)}" if zones else "")
    return Instance(np.arange(n + 2), coords, all_kinds, flags, params, name, drawn)


def _draw_zones(
    rng: np.random.Generator,
    count: int,
    radius: tuple[float, float],
    extent: tuple[float, float],
    a: np.ndarray,
    b: np.ndarray,
) -> tuple[Zone, ...]:
    """``count`` zones drawn from ``rng`` (see the module docstring), none holding A or B."""
    out: list[Zone] = []
    x, y = extent
    while len(out) < count:
        shape = int(rng.integers(3))
        r = float(rng.uniform(radius[0], radius[1]))
        cx, cy, cz = (float(c) for c in rng.uniform(0.0, 1.0, size=3) * np.array([x, y, HEIGHT]))
        zone: Zone
        if shape == 0:
            zone = Sphere(cx, cy, cz, r)
        elif shape == 1:
            zone = Cylinder(cx, cy, r)
        else:
            hx, hy = (float(h) for h in rng.uniform(0.5, 1.0, size=2) * r)
            zone = Box(cx - hx, cy - hy, 0.0, cx + hx, cy + hy, max(cz, 1.0))
        if not (zone.contains(a) or zone.contains(b)):
            out.append(zone)
    return tuple(out)


def _checked_zones(zones: int, zone_radius: tuple[float, float] | None) -> tuple[float, float]:
    """The radius range to draw from; refuse a bad zone count or radius range, or a range
    given without zones (a :class:`ParameterError`)."""
    if isinstance(zones, bool) or not isinstance(zones, (int, np.integer)) or zones < 0:
        raise ParameterError("zones", f"must be a non-negative integer, got {quote(zones)}")
    if zones > MAX_ZONES:
        raise ParameterError("zones", f"at most {MAX_ZONES}, got {quote(zones)}")
    if zone_radius is None:
        return ZONE_RADIUS
    if not zones:
        raise ParameterError("zone_radius", "applies only with zones (give zones > 0)")
    try:
        low, high = (float(r) for r in zone_radius)
    except (TypeError, ValueError):
        raise ParameterError(
            "zone_radius", f"expected two numbers (low, high), got {quote(zone_radius)}"
        ) from None
    if not (math.isfinite(low) and math.isfinite(high) and 0.0 < low <= high):
        raise ParameterError(
            "zone_radius", f"expected 0 < low <= high, both finite, got {quote(zone_radius)}"
        )
    return low, high


def _checked(
    area_km: float | tuple[float, float],
    seed: int,
    density: float,
    vertical_share: float,
    unreliable_share: float,
) -> tuple[float, float]:
    """The area's extent ``(x_km, y_km)``, once every argument is known to be in range."""
    if isinstance(area_km, tuple):
        x_km, y_km = (float(a) for a in area_km)
    else:
        x_km = y_km = float(area_km)
    for value in (x_km, y_km):
        if not math.isfinite(value) or value <= 0:
            raise ParameterError("area_km", f"must be positive and finite, got {quote(value)}")
        if value > MAX_SIDE_KM:
            raise ParameterError(
                "area_km",
                f"a side is at most {MAX_SIDE_KM:g} km (coordinates are at most "
                f"{MAX_COORDINATE:g} m), got {quote(value)}",
            )
    if not math.isfinite(density) or density < 0:
        raise ParameterError("density", f"must be >= 0 and finite, got {quote(density)}")
    inner = density * x_km * y_km  # finite or inf, never an OverflowError
    if inner > MAX_POINTS or round(inner) + 2 > MAX_POINTS:
        field = "density" if density > CONTEST_DENSITY else "area_km"
        count = f"{round(inner) + 2}" if inner < 1e15 else f"about {inner:.3g}"
        count = count if math.isfinite(inner) else "more than 1e308"
        raise ParameterError(
            field,
            f"{density:g} points per km² over {x_km:g} km x {y_km:g} km make {count} points "
            f"with A and B, more than the {MAX_POINTS} an instance may have",
        )
    shares = {"vertical_share": vertical_share, "unreliable_share": unreliable_share}
    for label, share in shares.items():
        if not 0.0 <= share <= 1.0:
            raise ParameterError(label, f"must lie in [0, 1], got {quote(share)}")
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
        raise ParameterError("seed", f"must be a non-negative integer, got {quote(seed)}")
    return x_km, y_km
