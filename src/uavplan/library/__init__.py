"""The benchmark library: generated instances with certified fronts, to measure heuristic gaps.

About thirty instances from 25 km to 1 000 km, with both parameter sets, several densities and
shares of vertical and unreliable points, with and without no-fly zones. Each is defined by
the generator's settings and a seed (``instances.toml``, :mod:`uavplan.library.catalogue`)
and named by them; its certified fronts of Problems 1, 2 and 3 (probability 1) are stored in
``fronts.csv`` (:mod:`uavplan.library.fronts`) with the methods that proved each and the
package version that did. ``benchmarks/library.py`` proves them all again and compares.

::

    import uavplan.library as lib
    lib.names()                                     # every instance
    inst = lib.load("p1-0100km-d061-v50-u25-z000-s1")   # drawn by the generator
    lib.front("p1-0100km-d061-v50-u25-z000-s1", 2)  # the stored Problem 2 front
    rows, summary = lib.score(["astar", "ga"], progress=True)  # gaps to the stored fronts

Scores (:mod:`uavplan.library.scoring`) measure the heuristics, or the paths of any program
written as run files, against the stored fronts without solving anything again.
"""

from .catalogue import Definition, LibraryError, definition, load, name_of, names
from .fronts import StoredFront, StoredPoint, front, provers
from .scoring import RUN_FORMAT, UserRun, read_run, read_runs, score, summary, write_run

__all__ = [
    "RUN_FORMAT",
    "Definition",
    "LibraryError",
    "StoredFront",
    "StoredPoint",
    "UserRun",
    "definition",
    "front",
    "load",
    "name_of",
    "names",
    "provers",
    "read_run",
    "read_runs",
    "score",
    "summary",
    "write_run",
]
