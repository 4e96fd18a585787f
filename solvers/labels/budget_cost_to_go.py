r"""The Problem 1 cost to go per correction budget: :math:`G_c(m, r)`, for Problem 2's bounds.

:mod:`.cost_to_go` gives the shortest completion :math:`G(m, r)` from a point m and residual
r, whatever its corrections, and the fewest corrections :math:`C(m, r)`, whatever its
length. A label of Problem 2 is then kept while :math:`L + G < U(k + 1 + C)`: it is compared
with the known path at its *smallest* budget using the length of its *shortest* completion,
which may need many more corrections. Here

.. math:: G_c(m, r) = \min \{\, \text{length of } S : S \text{ a completion from } m
          \text{ feasible from residual } r \text{ with at most } c \text{ corrections} \,\}

(m's own correction not counted, elementarity ignored), for every c, and a label with k
corrections at m is kept only if some completion budget c could still pay:

.. math:: \exists\, c \ge C(m, r):\quad L + G_c(m, r) < U(\max(k + 1 + c, k_1)) + \text{tol}.

Exactness
    A completion of the label with c corrections flies at least :math:`G_c(m, r)` metres
    under turning (every leg at least its chord, the errors at least the chords': it is a
    Problem 1 completion from (m, r), :mod:`.cost_to_go`), and the path it makes has
    :math:`k + 1 + c` corrections, at least :math:`k_1`. If the test fails for every c, each
    completion is no shorter than a known path with no more corrections, which is what the
    bound of :mod:`uavplan.solvers.turning.labels` needs. The test implies the old one
    (:math:`G_c \ge G` and U does not increase), so it only prunes more.

Computation
    Backward layers in c, each a Pareto set per point on (length, tolerance ρ) of the
    completions with at most c corrections (the tolerances and the rule for prepending a leg
    are those of :mod:`.cost_to_go`): layer c extends the suffixes that entered layer
    c - 1 along every arc into their point, merges them with layer c - 1 and keeps an entry
    iff none kept at its point is at most as long and tolerates as much (exact: integer
    ranks, no tolerance). A suffix from i with c corrections is dropped when the shortest
    chord path from A to i plus its length reaches ``cutoff(c)``, a length that no path
    through such a suffix can beat and still matter (:meth:`BudgetCostToGo.__init__`).

The tables stand in for G and C
    Once a layer adds nothing (:attr:`BudgetCostToGo.converged`), its table is :math:`G`
    and the budget at which a point's best tolerance first reaches r is :math:`C(m, r)`,
    both over the suffixes the cutoffs keep. A label that only the cutoffs leave without a
    completion is dropped: each of its completions is no shorter than a known path with no
    more corrections (the cutoff's promise), which is all the bounds need.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from ...model import Instance


class BudgetCostToGo:
    """:math:`G_c(m, r)` for c = 0 .. ``top`` (module docstring).

    Parameters
    ----------
    instance
        The instance.
    top
        The largest budget c tabled.
    cutoff
        ``cutoff(c, i)``: suffixes with c corrections from point i so long that the shortest
        chord path from A to i plus their length reaches it are dropped. The caller passes
        U at the fewest corrections a path through such a suffix can have (a known path with
        at most that many corrections is then as short).
    """

    def __init__(
        self,
        instance: Instance,
        top: int,
        cutoff: Callable[[np.ndarray, np.ndarray], np.ndarray],
    ) -> None:
        arcs, rule = instance.arcs, instance.rule
        n, start, end = instance.n, instance.start, instance.end
        vertical, slack = rule.vertical, rule.bound_slack
        own, other = rule.own_limit, rule.other_limit
        ptr, tails, lengths = arcs.into
        from_a = np.asarray(arcs.distance_from_start)
        usable = (tails != start) & (tails != end)
        self._slack = slack
        self.top = top
        # Layer 0: the last leg, into B.
        j = np.arange(int(ptr[end]), int(ptr[end + 1]))
        d = lengths[j]
        e = rule.grow(0.0, d)
        ok = usable[j] & rule.at_end(e, e)
        ok &= from_a[tails[j]] + d < cutoff(np.zeros(j.size, dtype=np.int64), tails[j])
        node, L, rho = tails[j][ok], d[ok], rule.theta - e[ok]
        node, L, rho = _pareto(node, L, rho, np.zeros(node.size, dtype=bool))[:3]
        new = np.ones(node.size, dtype=bool)
        self.tables: list[tuple[np.ndarray, np.ndarray, np.ndarray]] = [self._table(node, L, rho)]
        # (point, budget, tolerance) where a point's best tolerance grows: the fewest
        # corrections table.
        widest = np.full(n, -np.inf)
        steps = [_growth(widest, node, rho, 0)]
        for c in range(1, top + 1):
            fresh = np.flatnonzero(new)
            m = node[fresh]
            cnt = ptr[m + 1] - ptr[m]
            pos = np.repeat(np.arange(m.size), cnt)
            s = np.arange(pos.size) + np.repeat(ptr[m] - np.cumsum(cnt) + cnt, cnt)
            tail, d_in, head = tails[s], lengths[s], m[pos]
            L_m, rho_m = L[fresh][pos], rho[fresh][pos]
            e = rule.grow(0.0, d_in)
            L2 = L_m + d_in
            same = vertical[tail] == vertical[head]
            rho_i = np.where(same, np.minimum(other[head], rho_m) - e, own[head] - e)
            ok = usable[s] & (rho_i >= -slack)
            ok &= np.where(same, e <= own[head], e <= np.minimum(other[head], rho_m) + slack)
            ok &= from_a[tail] + L2 < cutoff(np.full(tail.size, c, dtype=np.int64), tail)
            cand = np.flatnonzero(ok)
            node2 = np.concatenate([node, tail[cand]])
            L2a = np.concatenate([L, L2[cand]])
            rho2 = np.concatenate([rho, rho_i[cand]])
            is_new = np.concatenate([np.zeros(node.size, bool), np.ones(cand.size, bool)])
            node, L, rho, new = _pareto(node2, L2a, rho2, is_new)
            if not new.any():
                break
            self.tables.append(self._table(node, L, rho))
            steps.append(_growth(widest, node[new], rho[new], c))
        self.converged = len(self.tables) <= top
        self.size = int(sum(t[0].size for t in self.tables))
        f_node, f_c, f_rho = (np.concatenate(col) for col in zip(*steps))
        order = np.lexsort((f_rho, f_node))
        self._fewest = (f_node[order], f_c[order].astype(float), f_rho[order])
        self._n = n

    def _table(
        self, node: np.ndarray, L: np.ndarray, rho: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        order = np.lexsort((rho, node))
        node, L, rho = node[order], L[order], rho[order]
        return node, L, rho

    def __call__(self, c: int, node: np.ndarray, residual: np.ndarray) -> np.ndarray:
        """:math:`G_c` at each ``(node, residual)`` pair; ``inf`` where no suffix serves."""
        nodes, L, rho = self.tables[min(c, len(self.tables) - 1)]
        return _lookup(nodes, L, rho, node, residual, self._slack)

    def shortest(self, node: np.ndarray, residual: np.ndarray) -> np.ndarray:
        """:math:`G(m, r)` over every budget (the last table), valid once :attr:`converged`."""
        return self(len(self.tables) - 1, node, residual)

    def fewest(self, node: np.ndarray, residual: np.ndarray) -> np.ndarray:
        """The fewest corrections :math:`C(m, r)` of a completion kept by the tables (``inf``
        where none is), valid once :attr:`converged`."""
        return _lookup(*self._fewest, node, residual, self._slack)


def _lookup(
    nodes: np.ndarray,
    cost: np.ndarray,
    rho: np.ndarray,
    node: np.ndarray,
    residual: np.ndarray,
    slack: float,
) -> np.ndarray:
    """The cost of the first entry at each ``node`` (entries sorted by point, then increasing
    tolerance and cost) that tolerates ``residual`` less the slack (a bound may only err
    low); ``inf`` where none does."""
    out = np.full(np.shape(node), np.inf)
    if not nodes.size or not np.size(node):
        return out
    lo = np.searchsorted(nodes, node, side="left")
    end = np.searchsorted(nodes, node, side="right")
    hi = end.copy()
    query = np.maximum(residual, 0.0) - slack
    while True:
        open_ = lo < hi
        if not open_.any():
            break
        mid = (lo + hi) // 2
        low = open_ & (rho[np.minimum(mid, nodes.size - 1)] < query)
        lo = np.where(low, mid + 1, lo)
        hi = np.where(open_ & ~low, mid, hi)
    inside = lo < end
    out[inside] = cost[lo[inside]]
    return out


def _growth(
    widest: np.ndarray, node: np.ndarray, rho: np.ndarray, c: int
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The points whose best tolerance ``rho`` raises at budget c, as (point, c, tolerance);
    ``widest`` (the best so far per point) is raised."""
    top = np.full(widest.size, -np.inf)
    np.maximum.at(top, node, rho)
    up = np.flatnonzero(top > widest)
    widest[up] = top[up]
    return up, np.full(up.size, c, dtype=np.int64), top[up]


def _pareto(
    node: np.ndarray, L: np.ndarray, rho: np.ndarray, is_new: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """The entries no other at their point dominates (at most as long, tolerating at least as
    much); old entries win exact ties."""
    if not node.size:
        return node, L, rho, is_new
    order = np.lexsort((is_new, -rho, L, node))
    node, L, rho, is_new = node[order], L[order], rho[order], is_new[order]
    rank = _ranks(rho) + 1
    start = np.ones(node.size, dtype=bool)
    start[1:] = node[1:] != node[:-1]
    group = np.cumsum(start) - 1
    span = int(rank.max()) + 1
    prev = np.r_[0, rank[:-1]]
    prev[start] = 0
    run = np.maximum.accumulate(prev + group * span) - group * span
    keep = rank > run
    return node[keep], L[keep], rho[keep], is_new[keep]


def _ranks(values: np.ndarray) -> np.ndarray:
    order = np.argsort(values, kind="stable")
    step = np.empty(values.size, dtype=np.int64)
    step[:1] = 0
    step[1:] = values[order][1:] != values[order][:-1]
    rank = np.empty(values.size, dtype=np.int64)
    rank[order] = np.cumsum(step)
    return rank
