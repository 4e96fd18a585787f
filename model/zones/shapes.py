"""The zone shapes: spheres, vertical cylinders (columns) and axis-aligned boxes, each an open
set validated once at construction, and their own-format mappings (:func:`zone_from_dict`,
:func:`zone_to_dict`).

A point's being inside (:meth:`Sphere.contains` and its siblings) is decided exactly on the
input doubles (:mod:`.predicates`); every number of a zone lies within the accepted
coordinates (:data:`~uavplan.model.accepted_input.MAX_COORDINATE`).
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence
from dataclasses import MISSING, dataclass, field, fields

import numpy as np

from ..accepted_input import MAX_COORDINATE, name_issue
from ..quoting import quote
from .predicates import in_ball

Point = Sequence[float] | np.ndarray
"""A point or a vector: three numbers."""

SHAPES = ("sphere", "cylinder", "box")
"""The zone shapes, as the own format names them."""


def _finite(name: str, value: object) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating)):
        raise ValueError(f"field '{name}': expected a number, got {quote(value)}")
    x = float(value)
    if not math.isfinite(x):
        raise ValueError(f"field '{name}': must be finite, got {x!r}")
    return _in_range(name, x)


def _in_range(name: str, x: float) -> float:
    """``x`` if within the accepted coordinates: the range every predicate decides exactly
    and no square of which overflows (:mod:`uavplan.model.zone_predicates`)."""
    if abs(x) > MAX_COORDINATE:
        raise ValueError(
            f"field '{name}': outside the accepted coordinates, -{MAX_COORDINATE:g} to "
            f"{MAX_COORDINATE:g} m, got {x!r}"
        )
    return x


def _positive(name: str, value: object) -> float:
    x = _finite(name, value)
    if not x > 0.0:
        raise ValueError(f"field '{name}': must be positive, got {x!r}")
    return x


def _end(name: str, value: object, infinite: float) -> float:
    """A cylinder's bottom or top: finite, or the infinity on its own side."""
    if isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating)):
        raise ValueError(f"field '{name}': expected a number, got {quote(value)}")
    x = float(value)
    if math.isnan(x) or (math.isinf(x) and x != infinite):
        raise ValueError(f"field '{name}': must be finite or {infinite!r}, got {x!r}")
    return x if math.isinf(x) else _in_range(name, x)


def _name(value: object) -> str:
    """A zone's name, under the one rule for names (:func:`~.accepted_input.name_issue`)."""
    issue = name_issue(value)
    if issue is not None:
        raise ValueError(f"field 'name': {issue}")
    return str(value)


@dataclass(frozen=True)
class Sphere:
    """A ball of the given centre and radius (m); its interior is a no-fly zone.

    Attributes
    ----------
    x, y, z
        The centre (m).
    radius
        The radius (m), positive.
    name
        A name for messages and reports (may be empty).
    shape
        ``"sphere"``: the shape's name in the own format's zone lines.
    """

    x: float
    y: float
    z: float
    radius: float
    name: str = ""
    shape: str = field(default="sphere", init=False, repr=False)

    def __post_init__(self) -> None:
        for key in ("x", "y", "z"):
            object.__setattr__(self, key, _finite(key, getattr(self, key)))
        object.__setattr__(self, "radius", _positive("radius", self.radius))
        object.__setattr__(self, "name", _name(self.name))

    def contains(self, p: Point) -> bool:
        """Whether point ``p`` lies inside (not on the surface), exactly."""
        x, y, z = float(p[0]), float(p[1]), float(p[2])
        centre = (self.x, self.y, self.z)
        return in_ball(x - self.x, y - self.y, z - self.z, self.radius, (x, y, z), centre)

    @property
    def extent(self) -> tuple[float, float, float, float, float]:
        """Horizontal centre, horizontal radius, lowest and highest z of the zone."""
        return self.x, self.y, self.radius, self.z - self.radius, self.z + self.radius

    def describe(self) -> str:
        """A short description for messages."""
        return f"sphere at ({self.x:g}, {self.y:g}, {self.z:g}) of radius {self.radius:g} m"


@dataclass(frozen=True)
class Cylinder:
    """A vertical cylinder: axis at ``(x, y)``, radius, from ``bottom`` to ``top`` (m).

    ``bottom`` may be ``-inf`` and ``top`` ``inf`` (the default: a column of unbounded height).

    Attributes
    ----------
    x, y
        The axis (m).
    radius
        The radius (m), positive.
    bottom, top
        The lowest and highest z of the cylinder (m).
    name
        A name for messages and reports (may be empty).
    shape
        ``"cylinder"``: the shape's name in the own format's zone lines.
    """

    x: float
    y: float
    radius: float
    bottom: float = -math.inf
    top: float = math.inf
    name: str = ""
    shape: str = field(default="cylinder", init=False, repr=False)

    def __post_init__(self) -> None:
        for key in ("x", "y"):
            object.__setattr__(self, key, _finite(key, getattr(self, key)))
        object.__setattr__(self, "radius", _positive("radius", self.radius))
        object.__setattr__(self, "bottom", _end("bottom", self.bottom, -math.inf))
        object.__setattr__(self, "top", _end("top", self.top, math.inf))
        if not self.bottom < self.top:
            raise ValueError(
                f"field 'top': must be above the bottom {self.bottom!r}, got {self.top!r}"
            )
        object.__setattr__(self, "name", _name(self.name))

    def contains(self, p: Point) -> bool:
        """Whether point ``p`` lies inside (not on the surface), exactly."""
        x, y, z = float(p[0]), float(p[1]), float(p[2])
        if not self.bottom < z < self.top:
            return False
        return in_ball(x - self.x, y - self.y, 0.0, self.radius, (x, y), (self.x, self.y))

    @property
    def extent(self) -> tuple[float, float, float, float, float]:
        """Horizontal centre, horizontal radius, lowest and highest z of the zone."""
        return self.x, self.y, self.radius, self.bottom, self.top

    def describe(self) -> str:
        """A short description for messages."""
        height = ""
        if math.isfinite(self.bottom) or math.isfinite(self.top):
            height = f", z from {self.bottom:g} to {self.top:g} m"
        return f"cylinder at ({self.x:g}, {self.y:g}) of radius {self.radius:g} m{height}"


@dataclass(frozen=True)
class Box:
    """An axis-aligned box from ``(xmin, ymin, zmin)`` to ``(xmax, ymax, zmax)`` (m).

    Attributes
    ----------
    xmin, ymin, zmin
        The lowest corner (m).
    xmax, ymax, zmax
        The highest corner (m).
    name
        A name for messages and reports (may be empty).
    shape
        ``"box"``: the shape's name in the own format's zone lines.
    """

    xmin: float
    ymin: float
    zmin: float
    xmax: float
    ymax: float
    zmax: float
    name: str = ""
    shape: str = field(default="box", init=False, repr=False)

    def __post_init__(self) -> None:
        for key in ("xmin", "ymin", "zmin", "xmax", "ymax", "zmax"):
            object.__setattr__(self, key, _finite(key, getattr(self, key)))
        for axis in "xyz":
            lo, hi = getattr(self, f"{axis}min"), getattr(self, f"{axis}max")
            if not lo < hi:
                raise ValueError(
                    f"field '{axis}max': must be above {axis}min {lo!r}, got {hi!r} "
                    "(an inverted or empty box)"
                )
        object.__setattr__(self, "name", _name(self.name))

    @property
    def lo(self) -> tuple[float, float, float]:
        return self.xmin, self.ymin, self.zmin

    @property
    def hi(self) -> tuple[float, float, float]:
        return self.xmax, self.ymax, self.zmax

    def contains(self, p: Point) -> bool:
        """Whether point ``p`` lies inside (not on the surface)."""
        return all(lo < float(c) < hi for lo, c, hi in zip(self.lo, p, self.hi))

    @property
    def extent(self) -> tuple[float, float, float, float, float]:
        """Horizontal centre, horizontal radius, lowest and highest z of the zone."""
        cx, cy = 0.5 * (self.xmin + self.xmax), 0.5 * (self.ymin + self.ymax)
        rho = 0.5 * math.hypot(self.xmax - self.xmin, self.ymax - self.ymin)
        return cx, cy, rho, self.zmin, self.zmax

    def describe(self) -> str:
        """A short description for messages."""
        return (
            f"box from ({self.xmin:g}, {self.ymin:g}, {self.zmin:g}) "
            f"to ({self.xmax:g}, {self.ymax:g}, {self.zmax:g})"
        )


Zone = Sphere | Cylinder | Box
"""Any no-fly zone."""

_CLASSES: dict[str, type] = {"sphere": Sphere, "cylinder": Cylinder, "box": Box}


def zone_from_dict(record: dict[str, object]) -> Zone:
    """The zone a mapping describes: ``shape`` and the shape's fields (its own format line).

    Raises
    ------
    ValueError
        For an unknown shape, a missing or unknown field or a bad value; the message names
        the field.
    """
    if not isinstance(record, dict):
        raise ValueError(f"field 'zone': expected a table of fields, got {quote(record)}")
    shape = record.get("shape")
    if shape not in _CLASSES:
        raise ValueError(f"field 'shape': expected one of {', '.join(SHAPES)}, got {quote(shape)}")
    cls = _CLASSES[str(shape)]
    names = [f.name for f in fields(cls) if f.init]
    unknown = [k for k in record if k != "shape" and k not in names]
    if unknown:
        raise ValueError(f"field '{unknown[0]}': unknown for a {shape}")
    required = [f.name for f in fields(cls) if f.init and f.default is MISSING]
    missing = [k for k in required if k not in record]
    if missing:
        raise ValueError(f"field '{missing[0]}': missing for a {shape}")
    return cls(**{k: v for k, v in record.items() if k != "shape"})  # type: ignore[no-any-return]


def zone_to_dict(zone: Zone) -> dict[str, object]:
    """The mapping :func:`zone_from_dict` reads back as ``zone`` (defaults left out)."""
    out: dict[str, object] = {"shape": zone.shape}
    for f in fields(zone):
        if not f.init:
            continue
        value = getattr(zone, f.name)
        if f.default is not MISSING and value == f.default:
            continue
        out[f.name] = value
    return out


def as_zones(zones: Iterable[Zone | dict[str, object]]) -> tuple[Zone, ...]:
    """Zones given as zone objects or own-format mappings, as a tuple of zone objects; a bad
    one raises ``ValueError`` naming ``zone k`` (0-based) and the field."""
    out = []
    for k, zone in enumerate(zones):
        try:
            out.append(zone if isinstance(zone, (Sphere, Cylinder, Box)) else zone_from_dict(zone))
        except (TypeError, ValueError) as exc:
            raise ValueError(f"zone {k}: {exc}") from None
    return tuple(out)
