r"""The improved sparse A* of the paper (§4.2) and the basic A* it improves on, for Problems 1
and 2.

Both search the correction points with one node per point, an open list (a heap on f) and a
closed list, as A* does on a map. A node carries the flown length :math:`S_n`, the corrections
made :math:`R_n` and the errors on leaving the point. For each successor m of the expanded node
n, the three cases of the paper: m is closed -- skip it; m is open -- keep the node with the
smaller cost so far, re-parenting m if the new one is smaller; m is new -- open it. The search
ends when B is expanded (the path is read back through the parents) or the open list empties.

One node per point is what makes A* a heuristic here: the node kept at a point is the one with
the smaller cost so far, and it may carry larger errors than a rejected one, closing off the
continuation the optimum needs. Neither variant proves anything; every path goes through the
checker, and :func:`uavplan.compare.gaps` measures it against the exact front.

Improved sparse A* (Eqs. 28-32)
    .. math::

        f(n) = q_1 \frac{R_n}{c_A} + q_2 \frac{S_n}{|AB|} + q_3 \frac{h(n)}{|AB|}

    with :math:`h(n)` the Euclidean distance from n to B (the paper's Eq. 31 prints another
    symbol; the distance to B is what its text describes), and :math:`c_A`, :math:`|AB|` the
    normalisations of Eq. 14 so that the weights compare like with like. The expansion is
    *sparse*: from the errors :math:`(v, h)` on leaving n, a vertical point is reachable only
    within :math:`\min(\alpha_1 - v, \alpha_2 - h)/\delta`, a horizontal one within
    :math:`\min(\beta_1 - v, \beta_2 - h)/\delta`, B within :math:`(\theta - \max(v, h))/\delta`,
    so successors are generated only inside that sphere (a k-d tree ball query,
    :meth:`~.walk.ErrorWalk.reach`) and only if the error rule allows their arrival; nothing
    outside the error limits is ever generated.

Problem 2
    With a :class:`~uavplan.model.turning.Turning` a node also carries the heading its leg
    arrived on, and each leg is flown from it under the turning model: :math:`S_n` is the flown
    length, the errors grow over it, and the sphere's radius is compared with the *flown*
    length (the chord is a lower bound on it, so the ball query still finds every candidate).
    The turning limit is the model's: in the paper's model a leg whose radius
    :math:`r_j = (\eta_j/2)\cos\varphi_j` is below R is not generated (the sparse expansion
    skips it); in the geometric model every turn can be flown and costs its arc. The basic A*
    flies its legs the same way and checks on arrival. A leg whose flight enters a no-fly zone
    is not generated (:meth:`~.walk.ErrorWalk.fly`, the checker's test); the basic A* draws its
    legs from the arcs of Problem 2's relaxation
    (:func:`~uavplan.solvers.turning.zones.relaxation_of`), which under the geometric model
    keep the chords through zones, since a turning flight may pass around one.

Basic A* ("before improvement")
    :math:`f = g + h` with g the flown length and h the straight distance to B. Every
    candidate arc of the point is generated, and the error limits are checked only on arrival
    at the successor, which is discarded if it breaks one.

Weight rows
    :data:`WEIGHT_ROWS` holds the two rows this package runs by default: ``length`` (the
    flown length leads) and ``corrections`` (the correction count leads). Any row can be given
    as ``weights``.
"""

from __future__ import annotations

import heapq
import math
import time

import numpy as np

from ..model import Instance, Turning
from ..solvers.pipeline.options import ASTAR_WEIGHTS
from ..solvers.turning.zones import relaxation_of
from .result import HeuristicResult
from .walk import ErrorWalk, Heading

#: A successor: its row, the (flown) length of the leg to it, the heading on arrival.
Successor = tuple[int, float, Heading]

#: The (q1, q2, q3) weight rows run by default.
WEIGHT_ROWS: dict[str, tuple[float, float, float]] = {
    "length": ASTAR_WEIGHTS,
    "corrections": (2.0, 1.0, 1.0),
}


def astar(
    instance: Instance,
    *,
    improved: bool = True,
    weights: tuple[float, float, float] = WEIGHT_ROWS["length"],
    time_limit: float | None = None,
    turning: Turning | None = None,
) -> HeuristicResult:
    """Run the improved sparse A* (``improved=True``) or the basic A*.

    Parameters
    ----------
    instance
        The instance.
    improved
        The improved sparse A*; else the basic A* (``weights`` is then unused).
    weights
        (q1, q2, q3) of the improved cost.
    time_limit
        Seconds; the search gives up when it passes them.
    turning
        Problem 2's turning settings (``None``: Problem 1).

    Returns
    -------
    HeuristicResult
        The path found (checked), or none, with the numbers of expansions and generated nodes.
    """
    if len(weights) != 3 or min(weights) < 0 or not all(map(math.isfinite, weights)):
        raise ValueError(f"weights must be three finite numbers >= 0, got {weights}")
    return _Search(instance, improved, weights, turning).run(time_limit)


class _Search:
    """One A* run: the cost terms, the successors, and the open and closed lists.

    ``node`` maps a point's row to the one node kept there:
    ``[cost so far, length, corrections, v, h, parent row, heading on arrival]``.
    """

    def __init__(
        self,
        instance: Instance,
        improved: bool,
        weights: tuple[float, float, float],
        turning: Turning | None,
    ) -> None:
        self.began = time.perf_counter()
        self.instance, self.improved = instance, improved
        self.weights, self.turning = weights, turning
        self.method = "astar" if improved else "astar-basic"
        self.walk = ErrorWalk(instance, turning)
        # Under turning a chord through a zone may be flown around it: the basic A* takes the
        # arcs of Problem 2's relaxation, and the walk tests each flown leg.
        legs = instance if turning is None else relaxation_of(instance, turning)
        self.arcs, self.coords = legs.arcs, instance.coords
        self.start, self.end = instance.start, instance.end
        self.to_end: list[float] = np.linalg.norm(
            self.coords - self.coords[self.end], axis=1
        ).tolist()
        self.ab = self.to_end[self.start]
        c_a = float(self.arcs.corrections_to_end[self.start])
        self.c_a = max(c_a, 1.0) if math.isfinite(c_a) else 1.0
        from scipy.spatial import cKDTree  # on first use: the k-d tree's import is slow

        self.tree = cKDTree(self.coords) if improved else None
        self.node: dict[int, list] = {
            self.start: [0.0, 0.0, 0, 0.0, 0.0, -1, self.walk.start_heading]
        }
        self.heap = [(self.ahead(self.start), 0, self.start)]
        self.closed: set[int] = set()
        self.expansions = self.generated = self.tick = 0

    def so_far(self, length: float, corrections: int) -> float:
        """The cost so far: q1 R/c_A + q2 S/|AB| (improved), or the length (basic)."""
        if self.improved:
            q1, q2, _ = self.weights
            return q1 * corrections / self.c_a + q2 * length / self.ab
        return length

    def ahead(self, row: int) -> float:
        """The cost ahead: q3 h/|AB| (improved), or h (basic), with h the distance to B."""
        return self.weights[2] * self.to_end[row] / self.ab if self.improved else self.to_end[row]

    def successors(self, row: int, v: float, h: float, heading: Heading) -> list[Successor]:
        """(row, flown length, heading on arrival) of each successor of the node at ``row``
        left with errors ``(v, h)`` on ``heading``."""
        if self.improved:
            return self.in_sphere(row, v, h, heading)
        return self.every_arc(row, heading)

    def every_arc(self, row: int, heading: Heading) -> list[Successor]:
        """The basic A*'s successors: every candidate arc out of ``row`` that can be flown."""
        arcs = self.arcs
        out = arcs.out(row)
        if self.turning is None:
            heads, lengths = arcs.heads[out].tolist(), arcs.lengths[out].tolist()
            return [(m, d, None) for m, d in zip(heads, lengths)]
        flown = [(m, *self.walk.fly(row, m, heading)) for m in arcs.heads[out].tolist()]
        return [(m, d, hd) for m, d, hd, ok in flown if ok]

    def in_sphere(self, row: int, v: float, h: float, heading: Heading) -> list[Successor]:
        """The sparse expansion: the points inside the sphere the errors allow whose arrival,
        by the chord and then (Problem 2) by the flown leg, the rule allows, over a leg that
        enters no no-fly zone (the sphere is not the candidate arcs, so each leg is tested)."""
        assert self.tree is not None
        walk = self.walk
        radius = walk.reach(v, h)
        if radius <= 0.0:
            return []
        found = []
        for m in self.tree.query_ball_point(self.coords[row], radius):
            if m == row or m == self.start:
                continue
            d, arrival = walk.leg(row, m), None
            if not walk.arrive(m, walk.grow(v, d), walk.grow(h, d))[0]:
                continue  # the chord alone breaks the limit, whatever the turn
            if self.turning is not None:
                d, arrival, flyable = walk.fly(row, m, heading)
                if not flyable or not walk.arrive(m, walk.grow(v, d), walk.grow(h, d))[0]:
                    continue
            found.append((m, d, arrival))
        if self.turning is None and walk.zones is not None and found:
            open_ = walk.open_legs(row, [m for m, _, _ in found])
            found = [f for f, ok in zip(found, open_) if ok]
        return found

    def expand(self, n: int) -> None:
        """Generate the successors of ``n``: skip the closed ones and those whose arrival the
        rule refuses, open the new ones, and re-parent an open one on a smaller cost so far."""
        walk = self.walk
        _, length, corr, v, h, _, heading = self.node[n]
        for m, d, arrival in self.successors(n, v, h, heading):
            if m in self.closed:
                continue
            self.generated += 1
            ok, v2, h2 = walk.arrive(m, walk.grow(v, d), walk.grow(h, d))
            if not ok:
                continue
            corr2 = corr + (m != self.end)
            g = self.so_far(length + d, corr2)
            old = self.node.get(m)
            if old is not None and old[0] <= g:
                continue
            self.node[m] = [g, length + d, corr2, v2, h2, n, arrival]
            self.tick += 1
            heapq.heappush(self.heap, (g + self.ahead(m), self.tick, m))

    def search(self, time_limit: float | None) -> str | None:
        """Expand nodes in order of f until B is taken off the open list: ``None`` then, else
        why the search stopped without reaching it."""
        while self.heap:
            _, _, n = heapq.heappop(self.heap)
            if n in self.closed:
                continue
            if n == self.end:
                return None
            self.closed.add(n)
            self.expansions += 1
            if time_limit is not None and time.perf_counter() - self.began > time_limit:
                return f"time limit reached after {self.expansions} expansions"
            self.expand(n)
        return (
            f"the open list emptied after {self.expansions} expansions without reaching B "
            "(one node per point; this proves nothing)"
        )

    def path(self) -> list[int]:
        """The rows from A to B, read back through the parents."""
        rows, r = [], self.end
        while r != -1:
            rows.append(r)
            r = self.node[r][5]
        rows.reverse()
        return rows

    def run(self, time_limit: float | None) -> HeuristicResult:
        """Search, then check the path found (if any)."""
        reason = self.search(time_limit)
        stats = {
            "weights": list(self.weights) if self.improved else None,
            "expansions": self.expansions,
            "generated": self.generated,
        }
        return HeuristicResult.checked(
            self.instance,
            self.method,
            self.path() if reason is None else None,
            time.perf_counter() - self.began,
            self.expansions,
            stats=stats,
            reason=reason,
            turning=self.turning,
        )
