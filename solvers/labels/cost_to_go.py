r"""The exact Problem 1 cost to go from a point and a residual error: bounds for Problem 2.

After the correction at a point m, the only error left is the *residual* r (the horizontal
error at a vertical point, the vertical one at a horizontal point). The shortest Problem 1
completion from m to B that stays within every limit starting from residual r is

.. math:: G(m, r) = \min \{\, \text{length of } S : S \text{ a leg sequence } m \to B
          \text{ feasible from residual } r \,\}

(elementarity ignored), and :math:`C(m, r)`, the fewest corrections of such a completion, is
the same minimum with each correction point counting 1 instead of each leg its length. Under
turning every leg is at least its chord and the errors grow at least as fast, so a completion
that flies from a label at m with residual r is such a sequence: its flown length is at least
:math:`G(m, r)` and it makes at least :math:`C(m, r)` corrections. These are far better
bounds than the shortest chord path to B and the fewest points to B, which ignore the errors.

Backward labels
    A suffix S from m is summarised by its length and its *tolerance* ρ: the largest residual
    at m from which it is feasible. Its feasibility is monotone in r, so it serves exactly the
    residuals :math:`r \le \rho`. Prepending the leg (i, m) of length d, with :math:`e = \delta
    d` and x the residual at i:

    * i and m of the same kind -- m sees the corrected error e and the residual x + e, and
      keeps x + e as its own residual: it needs :math:`e \le` m's limit on the error both
      correct, and gives :math:`\rho_i = \min(\text{m's other limit}, \rho_m) - e`;
    * of different kinds -- m sees x + e on the error it corrects and keeps e as its residual:
      it needs :math:`e \le \min(\text{m's limit on the error i corrects}, \rho_m)`, and gives
      :math:`\rho_i = \text{m's limit on the error it corrects} - e`;
    * m = B: :math:`e < \theta` and :math:`\rho_i = \theta - e` (the strict limit read as
      inclusive, which can only lower the bound).

    A suffix is kept iff no kept suffix at the same point costs at most as much with at least
    the tolerance: a Dijkstra over (point, cost) with a Pareto set per point, in increasing
    cost (length for G, corrections for C). Each point's kept suffixes, sorted by cost, have
    increasing tolerance, so :math:`G(m, r)` is the cost of the first one with
    :math:`\rho \ge r` (infinite if none: no completion is feasible from that state).

Cutoff
    A suffix from i so long that even the shortest chord path from A to i plus the suffix
    reaches ``cutoff`` is not kept: no label that could still beat ``cutoff`` uses it. The
    caller passes a length no label can beat and still matter (the shortest known path with
    the fewest possible corrections), so dropping these suffixes only turns bounds that prune
    anyway into infinite ones. (Length only; C is computed without a cutoff.)
"""

from __future__ import annotations

import heapq
import math

import numpy as np

from ...model import Instance


class CostToGo:
    """:math:`G(m, r)` for every point (module docstring), built once per instance and cutoff.

    Parameters
    ----------
    instance
        The instance.
    cutoff
        Suffixes that cannot lead to a path shorter than this are dropped (``inf``: none).
    corrections
        Count corrections (C) instead of metres (G).
    """

    def __init__(
        self, instance: Instance, cutoff: float = math.inf, *, corrections: bool = False
    ) -> None:
        arcs, rule = instance.arcs, instance.rule
        n, start, end = instance.n, instance.start, instance.end
        vertical, slack = rule.vertical, rule.bound_slack
        own, other = rule.own_limit, rule.other_limit
        ptr, tails, lengths = arcs.into
        from_a = np.asarray(arcs.distance_from_start)
        usable = (tails != start) & (tails != end)
        heap: list[tuple[float, float, int]] = []
        for j in range(int(ptr[end]), int(ptr[end + 1])):
            i, d = int(tails[j]), float(lengths[j])
            e = rule.grow(0.0, d)
            if usable[j] and rule.at_end(e, e) and (corrections or d + from_a[i] < cutoff):
                heap.append((0.0 if corrections else d, -(rule.theta - e), i))
        heapq.heapify(heap)
        best = np.full(n, -np.inf)
        node: list[int] = []
        length: list[float] = []
        tolerance: list[float] = []
        while heap:
            L, neg, m = heapq.heappop(heap)
            rho = -neg
            if rho <= best[m]:
                continue  # a kept suffix at m is at most as long and tolerates more
            best[m] = rho
            node.append(m)
            length.append(L)
            tolerance.append(rho)
            s = slice(int(ptr[m]), int(ptr[m + 1]))
            tail, d_in = tails[s], lengths[s]
            e = rule.grow(0.0, d_in)
            L2 = np.full(d_in.shape, L + 1.0) if corrections else L + d_in
            same = vertical[tail] == vertical[m]
            rho_i = np.where(same, min(other[m], rho) - e, own[m] - e)
            # Tolerances are carried backwards by subtraction, not in the checker's order:
            # the slack keeps every suffix the checker might accept (a bound may only err low).
            ok = usable[s] & (rho_i >= -slack)
            if not corrections:
                ok &= L2 + from_a[tail] < cutoff
            ok &= np.where(same, e <= own[m], e <= min(other[m], rho) + slack)
            ok &= rho_i > best[tail]
            for a, b, c in zip(L2[ok].tolist(), rho_i[ok].tolist(), tail[ok].tolist()):
                heapq.heappush(heap, (a, -b, c))
        nodes = np.asarray(node, dtype=np.int64)
        order = np.lexsort((np.asarray(tolerance), nodes))
        self.node = nodes[order]
        self.length = np.asarray(length)[order]
        self.tolerance = np.asarray(tolerance)[order]
        self.first = np.searchsorted(self.node, np.arange(n + 1))
        self.size = int(self.node.size)
        # One sorted key over all points: the point's number, then its tolerance in [0, 1).
        self._scale = float(max(self.tolerance.max(initial=0.0), 1.0)) * 2.0
        self._key = self.node + self.tolerance / self._scale
        self._slack = slack

    def __call__(self, node: np.ndarray, residual: np.ndarray) -> np.ndarray:
        """:math:`G` at each ``(node, residual)`` pair (m); ``inf`` where no suffix serves."""
        if not self.size:
            return np.full(np.shape(node), np.inf)
        # The rule's bound slack below the residual: a suffix whose tolerance equals the
        # residual up to the rounding of either order still serves (a bound may only err low).
        key = node + (np.maximum(residual, 0.0) - self._slack) / self._scale
        pos = np.searchsorted(self._key, key, side="left")
        inside = pos < self.first[node + 1]
        return np.where(inside, self.length[np.minimum(pos, self.size - 1)], np.inf)
