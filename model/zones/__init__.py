r"""No-fly zones: spheres, vertical cylinders and axis-aligned boxes a flown leg may not enter.

The rule
    A zone is an *open* set: a sphere :math:`|X - c| < r`, a vertical cylinder
    :math:`(x - c_x)^2 + (y - c_y)^2 < r^2` with ``bottom < z < top`` (either end may be
    infinite), or a box ``xmin < x < xmax``, ``ymin < y < ymax``, ``zmin < z < zmax``. A leg is
    *blocked* when some point of what is flown lies inside a zone; a leg that only touches a
    zone's surface (a tangent, a leg along a face, an end point on the surface) is allowed.
    In Problems 1 and 3 what is flown is the straight leg; in Problem 2 under the geometric
    turning model it is the turning arc and then the straight part
    (:mod:`uavplan.model.flown_leg`); under the paper's turning model, which has no geometry
    of its own, it is the chord.

Arithmetic
    This module's arithmetic is the definition of a blocked leg, as
    :mod:`uavplan.model.flown_leg`'s is of a flown length: the checker and every solver call
    these functions, so they decide every leg alike, to the bit. A straight leg
    :math:`P + t(Q - P)`, :math:`t \in [0, 1]`, is decided exactly on the input doubles by
    :mod:`.predicates` (a float filter with a proved error bound, and
    rational arithmetic in the band it leaves open), and so is a point's being inside
    (:meth:`Sphere.contains` and its siblings). A turning arc :math:`X(s) = P + R\sin s\,u +
    R(1 - \cos s)\,e_2`, :math:`s \in [0, \varphi]`, is cut at every angle where one of the
    zone's conditions can change (the roots of a sinusoid for a sphere or a plane, of a
    degree-2 trigonometric polynomial for a cylinder's side, found as polynomial roots on the
    unit circle); it is blocked iff the midpoint of some piece lies inside the zone. The arc's
    verdict is a floating-point one (trigonometry cannot be decided rationally); the straight
    part after it is the exact segment test from the arc's own end point.
    Every number of a zone lies within the accepted coordinates
    (:data:`~uavplan.model.accepted_input.MAX_COORDINATE`), where the filter's bound holds and
    no square overflows.

The index
    :class:`ZoneSet` keeps the zones of an instance with a :class:`scipy.spatial.cKDTree` over
    their horizontal centres, so that a leg is only tested against the zones whose horizontal
    extent comes within reach of it: thousands of zones cost little.

The modules
    :mod:`.shapes` (the shapes and their own-format mappings), :mod:`.predicates` (the exact
    segment and point tests), :mod:`.arcs` (a turning arc against a zone) and :mod:`.index`
    (:class:`ZoneSet`, the queries every method and the checker make). They import nothing of
    the package but :mod:`uavplan.model.accepted_input`, :mod:`uavplan.model.quoting` and, for
    a flown leg's geometry, :mod:`uavplan.model.flown_leg`.
"""

from __future__ import annotations

from .arcs import arc_blocked
from .index import ZoneSet
from .shapes import (
    SHAPES,
    Box,
    Cylinder,
    Point,
    Sphere,
    Zone,
    as_zones,
    zone_from_dict,
    zone_to_dict,
)

__all__ = [
    "SHAPES",
    "Box",
    "Cylinder",
    "Point",
    "Sphere",
    "Zone",
    "ZoneSet",
    "arc_blocked",
    "as_zones",
    "zone_from_dict",
    "zone_to_dict",
]
