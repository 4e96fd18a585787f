r"""What the package accepts as an instance: the ranges of ids, coordinates, parameters and
sizes, and the rule for names (summarised in ``docs/model.md``, *Accepted input*).

Every range is wide around the contest's values (limits 10--30 units, δ = 0.001 units/m,
100 km) and chosen so that no intermediate any solver forms overflows or loses its meaning:

Point numbers, ``|id| <= 2**53 - 1``
    Ids are labels written into JSON and read from spreadsheet cells, which hold doubles: every
    integer up to 2⁵³ − 1 is exact in a double, so an id reads and prints as itself everywhere
    (and fits the ``int64`` arrays it is stored in).
Coordinates, ``|c| <= 1e9`` m
    A leg is then at most 2√3·10⁹ ≈ 3.5·10⁹ m and its squares at most 1.2·10¹⁹ (the k-d tree,
    :func:`~uavplan.model.arcs.leg_lengths`, the turn's ``D² − 2bR``): far from overflow. The
    spacing of doubles at 10⁹ is 1.2·10⁻⁷ m, below the solvers' absolute length tolerance of
    10⁻⁶ m (:mod:`uavplan.solvers.tolerance`), so a coordinate keeps its meaning to the
    tolerance lengths are compared with; at 10¹⁰ the spacing, 1.9·10⁻⁶ m, would exceed it.
Zone numbers, ``|x| <= 1e9`` m
    A zone's centre, radius, box bounds and finite column ends lie in the coordinates' range
    (:mod:`uavplan.model.zones`): the exact zone tests' float filter
    (:mod:`uavplan.model.zones.predicates`) then holds its bound and no square overflows.
Turning radius, ``0 < R <= 1e9`` m
    The scale of the coordinates: an arc R·φ is at most 2π·10⁹ m and ``2bR`` at most 7·10¹⁸.
Limits α1, α2, β1, β2, θ, ``1e-3 <= limit <= 1e6`` units; failure cap ``0 <= cap <= 1e6``
    CP-SAT holds errors as integers of 10⁻⁶ units (:mod:`uavplan.solvers.milp.backends.cpsat`): a
    limit is between 10³ and 10¹² steps, so it is resolved and far inside ``int64``. The
    MILP's margin (:data:`~uavplan.model.error_rule.MILP_MARGIN`: 10⁻⁷ of the largest limit,
    at least 10⁻⁷ units) is then at most 10⁻⁴ of a limit of the same scale; limits of very
    different scales only loosen the MILP's relaxation, and the checker with its no-good cuts
    keeps the answer exact.
Growth δ, ``1e-9 <= delta <= 1e3`` units per metre
    A leg adds at most 10³ · 3.5·10⁹ = 3.5·10¹² units, and a path of :data:`MAX_POINTS` legs
    at most 2·10¹⁸: finite. The longest leg into a point, limit / δ
    (:meth:`~uavplan.model.parameters.Parameters.max_leg`, the k-d tree's search radius), lies
    between 10⁻⁶ m -- the length tolerance -- and 10¹⁵ m, beyond any distance between accepted
    points.
Success probability, ``0 < p <= 1``
    Read as its shortest decimal and used as an exact rational: nothing rounds.
Size, at most :data:`MAX_POINTS` points (A and B included)
    Measured (``generate(side)`` at the contest's density and data set 1's parameters, then
    its candidate arcs and one ``uavplan.solve``; x86_64, 2 cores, 24 GiB): 61 102 points
    take 0.7 GiB at peak and 7 s; 244 402 points 2.2 GiB and 54 s; 488 542 points 4.3 GiB
    and 2.8 min. The arc build needs about 160 bytes per arc and holds 56 arcs per point at
    the contest's density, so 500 000 points stay near 4.5 GiB, a fifth of the machine's
    memory. Denser points or looser limits give more arcs per point: the bound is on points,
    which is all a loader can know before the arcs are built.
Names
    One rule for every name the model holds, an instance's and a zone's (:func:`name_issue`):
    letters, marks, numbers, punctuation, symbols and spaces, and nothing else -- no control
    character (a line break, a tab), no format character (the bidirectional controls such as
    U+202E, which reverse how the text after them is shown; zero-width joiners and marks), no
    line or paragraph separator, no lone surrogate (not writable as UTF-8), no private-use or
    unassigned code point. The own format then writes a name on one header line or zone line
    and reads it back as the same string, and a name shown in a message, a figure or a report
    reads as what it holds.
"""

from __future__ import annotations

import unicodedata

from .quoting import quote

MAX_ID = 2**53 - 1
"""The largest magnitude of a point number."""

MAX_COORDINATE = 1e9
"""The largest magnitude of a coordinate (m)."""

MAX_RADIUS = 1e9
"""The largest turning radius (m)."""

LIMIT_RANGE = (1e-3, 1e6)
"""The accepted range of the error limits α1, α2, β1, β2 and θ (units, inclusive)."""

DELTA_RANGE = (1e-9, 1e3)
"""The accepted range of δ (units per metre, inclusive)."""

MAX_CAP = 1e6
"""The largest failure cap (units); the smallest is 0."""

MAX_POINTS = 500_000
"""The most points an instance may have, A and B included (module docstring)."""

_REFUSED_CATEGORIES = frozenset(("Cc", "Cf", "Cs", "Co", "Cn", "Zl", "Zp"))
"""The Unicode categories no name may hold: control, format, surrogate, private-use and
unassigned code points, and the line and paragraph separators. Every character that
``str.splitlines`` breaks a line on is among them, and so is every bidirectional control."""


REFUSED_IN_NAMES = "must not contain control, format, line-break or unassigned characters"
"""What :func:`name_issue` says of a refused name, before the character it found."""


def id_issue(value: float) -> str | None:
    """Why ``value`` is not an accepted point number, or ``None``."""
    if value != int(value):
        return "not an integer"
    if abs(value) > MAX_ID:
        return f"outside the accepted point numbers, -{MAX_ID} to {MAX_ID}"
    return None


def coordinate_issue(value: float) -> str | None:
    """Why ``value`` is not an accepted coordinate (m), or ``None``."""
    if abs(value) > MAX_COORDINATE:
        return f"outside the accepted coordinates, -{MAX_COORDINATE:g} to {MAX_COORDINATE:g} m"
    return None


def points_issue(count: int) -> str | None:
    """Why an instance of ``count`` points is too large, or ``None``."""
    if count > MAX_POINTS:
        return f"{count} points, more than the {MAX_POINTS} an instance may have"
    return None


def name_issue(name: object) -> str | None:
    """Why ``name`` is not an accepted name (of an instance, of a zone), or ``None``."""
    if not isinstance(name, str):
        return f"expected a string, got {quote(name)}"
    for i, char in enumerate(name):
        if unicodedata.category(char) in _REFUSED_CATEGORIES:
            return f"{REFUSED_IN_NAMES}, got {quote(char)} at {i}"
    return None


def visible(text: str) -> str:
    """``text`` with every character the rule for names refuses written as its escape
    (``\\u202e``, ``\\n``): for showing a string no rule has judged, a path as given, so
    that it cannot reverse or break the text around it."""
    return "".join(
        c.encode("unicode_escape").decode("ascii")
        if unicodedata.category(c) in _REFUSED_CATEGORIES
        else c
        for c in text
    )


def derived_name(text: str) -> str:
    """A name made from ``text`` (a file's stem): every refused character becomes ``?``."""
    return "".join("?" if unicodedata.category(c) in _REFUSED_CATEGORIES else c for c in text)
