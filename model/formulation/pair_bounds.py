r"""Bounds from the arc-pair relaxation: shortest paths over consecutive pairs of arcs.

The node bounds of :meth:`~.data.MilpData.arc_bounds` ignore the errors. This relaxation keeps
the one error a correction point passes on (the *residual*, :mod:`.arc_flow`), as a lower
bound per arc, and asks which arc may follow which. It is a graph computation of its own on
the candidate arcs (breadth-first search and Dijkstra, :mod:`scipy.sparse.csgraph`), made by
the MILP's model builder from the instance; it uses nothing label-setting computes.

The relaxation
    Limits are the MILP's (:func:`~.rows.relaxed_limits`: the error rule's, each loosened by
    its margin). For an arc :math:`a = (i, j)` let :math:`g_a = \delta d_{ij}` and, when i is
    a correction point, :math:`\kappa_a = \min(\bar c_i, \bar c_j - g_a)` the largest
    residual i may pass on along a (:mod:`.arc_flow`'s capacity). An arc is *usable* if
    :math:`g_a` passes both of j's limits and :math:`\kappa_a \ge 0` (arc-flow fixes the others
    to 0). On a path, the residual :math:`r_a` that j keeps after arriving along a is
    :math:`g_a` if i is A or of the other kind than j, and :math:`r_{a'} + g_a` if i is of the
    same kind as j, with :math:`a'` the arc flown into i. The arc :math:`b = (j, k)` may follow
    a only if :math:`r_a \le \kappa_b` (the carried error must pass j's own limit and k's).

    Residual lower bounds :math:`\rho`. Start with :math:`\rho_a = g_a` (:math:`\le r_a`
    on every path, errors being non-negative). A pair (a, b) is *allowed* if both arcs are
    usable, k is not i, and :math:`\rho_a \le \kappa_b`. Then set :math:`\rho_b = g_b` if j is
    A or of the other kind than k, else :math:`g_b + \min \rho_a` over the allowed pairs
    (a, b) (:math:`+\infty` if there is none), and repeat. By induction every path the checker
    accepts uses only allowed pairs and has :math:`r_a \ge \rho_a` on each arc: its pairs pass
    the test under the true residuals, hence under their lower bounds; and its arc :math:`a'`
    before b is then among the allowed predecessors, so :math:`r_b = r_{a'} + g_b \ge \min
    \rho + g_b`. Each round only raises :math:`\rho` and removes pairs, so the rounds stop.

    Paths in the pair graph. Nodes are the usable arcs, a source S joined to every arc from A
    and a sink T joined from every arc into B; edges are the allowed pairs. Every path the
    checker accepts is an S-T path, so shortest S-T paths bound it from below:

    * corrections: an S-T path over the arcs :math:`a_1, \dots, a_{K+1}` makes K corrections.
      With :math:`h^S_a`, :math:`h^T_a` the fewest edges from S to a and from a to T
      (breadth-first search), a path through a makes at least
      :math:`h^S_a + h^T_a - 2` corrections;
    * length: with :math:`\ell^S_a` the shortest length from S to a including :math:`d_a` and
      :math:`\ell^T_a` the shortest from a to T including :math:`d_a` (Dijkstra, the weight of
      an edge being the length of the arc it enters, or leaves backwards), a path through a is
      at least :math:`\ell^S_a + \ell^T_a - d_a` long.

    An arc on no S-T path has both bounds :math:`+\infty`: no path the checker accepts flies
    it. The least bounds over the arcs into B are bounds on every path.

Floating point
    The bounds sum the same doubles as the checker (:math:`\delta d` as rounded) in another
    order and compare them with limits loosened by the MILP margin, which is many orders of
    magnitude above the rounding of those sums: they only err on the side of allowing.

Size
    One pair per arc into a point and arc out of it: about the arcs times the mean out-degree
    (data set 1: 29 458 arcs, 0.49 million pairs; 200 km: 128 749 arcs, 2.2 million). They are
    held as two int32 arrays.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..instance import Instance
from ..kinds import Kind
from .rows import relaxed_limits

ROUNDS = 8
"""At most this many rounds of raising the residual bounds (module docstring); on the data
sets and the generated instances the pairs stop changing after four or five."""


@dataclass(frozen=True, eq=False)
class PairBounds:
    """Per-arc lower bounds of the arc-pair relaxation (module docstring).

    Attributes
    ----------
    corrections, length
        Fewest corrections and shortest length (m) of any path through each candidate arc
        (``inf``: no path the checker accepts flies it).
    fewest, shortest
        The same over all paths (``inf``: there is none).
    pairs
        Number of allowed pairs left after the last round.
    """

    corrections: np.ndarray
    length: np.ndarray
    fewest: float
    shortest: float
    pairs: int


def usable_arcs(instance: Instance) -> tuple[np.ndarray, np.ndarray]:
    """The usable arcs and the capacities :math:`\\kappa` (``inf`` for arcs from A).

    The same test as :func:`~.arc_flow.arc_flow_rows` makes, written here on its own."""
    arcs, kinds = instance.arcs, instance.kinds
    tail, head = arcs.tails, arcs.heads
    gd = instance.params.delta * arcs.lengths
    vlim, hlim = relaxed_limits(instance)
    tail_kind = kinds[tail]
    from_v, from_h = tail_kind == Kind.VERTICAL, tail_kind == Kind.HORIZONTAL
    own = np.where(from_v, hlim[tail], np.where(from_h, vlim[tail], np.inf))
    other = np.where(from_v, hlim[head], np.where(from_h, vlim[head], np.inf))
    kappa = np.minimum(own, other - gd)
    usable = (gd <= np.minimum(vlim[head], hlim[head])) & (kappa >= 0.0)
    return usable, kappa


def _pairs(instance: Instance, usable: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Every pair (a, b) of usable arcs with b leaving the head of a, and b not back to a's
    tail: the arc indices as two int32 arrays."""
    arcs = instance.arcs
    tail, head, indptr = arcs.tails, arcs.heads, arcs.indptr
    outdeg = (indptr[head + 1] - indptr[head]).astype(np.int64)
    outdeg[(head == instance.end) | ~usable] = 0
    first = np.cumsum(outdeg) - outdeg
    src = np.repeat(np.arange(tail.size, dtype=np.int32), outdeg)
    dst = (np.repeat(indptr[head] - first, outdeg) + np.arange(src.size)).astype(np.int32)
    keep = usable[dst] & (head[dst] != tail[src])
    return src[keep], dst[keep]


def pair_bounds(instance: Instance) -> PairBounds:
    """Compute the bounds of the arc-pair relaxation of ``instance`` (module docstring)."""
    import scipy.sparse as sp  # on first use, like the candidate arcs' own
    from scipy.sparse.csgraph import dijkstra, shortest_path

    arcs, kinds = instance.arcs, instance.kinds
    tail, head, d = arcs.tails, arcs.heads, arcs.lengths
    m = arcs.count
    gd = instance.params.delta * d
    usable, kappa = usable_arcs(instance)
    src, dst = _pairs(instance, usable)
    from_start = tail == instance.start
    carried = ~from_start & (kinds[tail] == kinds[head])
    rho = np.where(usable, gd, np.inf)
    for _ in range(ROUNDS):
        keep = rho[src] <= kappa[dst]
        src, dst = src[keep], dst[keep]
        best = np.full(m, np.inf)
        np.minimum.at(best, dst, rho[src])
        reached = from_start | np.isfinite(best)
        new = np.where(carried, gd + best, np.where(reached, gd, np.inf))
        new = np.where(usable, np.maximum(rho, new), np.inf)
        if np.array_equal(new, rho) and keep.all():
            break
        rho = new
    keep = rho[src] <= kappa[dst]
    src, dst = src[keep], dst[keep]
    first = np.flatnonzero(from_start & usable & np.isfinite(rho))
    last = np.flatnonzero((head == instance.end) & usable & np.isfinite(rho))
    s, t = m, m + 1
    fwd_i = np.concatenate([src, np.full(first.size, s), last]).astype(np.int32)
    fwd_j = np.concatenate([dst, first, np.full(last.size, t)]).astype(np.int32)
    ones = np.ones(fwd_i.size)
    graph = sp.csr_matrix((ones, (fwd_i, fwd_j)), shape=(m + 2, m + 2))
    hops_s = shortest_path(graph, directed=True, unweighted=True, indices=s)
    hops_t = shortest_path(graph.T.tocsr(), directed=True, unweighted=True, indices=t)
    corrections = (hops_s[:m] + hops_t[:m]) - 2.0
    # length: forward the weight of the arc entered, backward (from T) of the arc left;
    # a zero-length arc would vanish from the sparse matrix, hence the floor
    w = np.maximum(d, np.finfo(float).tiny)
    fwd = sp.csr_matrix(
        (
            np.concatenate([w[dst], w[first]]),
            (np.concatenate([src, np.full(first.size, s)]), np.concatenate([dst, first])),
        ),
        shape=(m + 2, m + 2),
    )
    bwd = sp.csr_matrix(
        (
            np.concatenate([w[src], w[last]]),
            (np.concatenate([dst, np.full(last.size, t)]), np.concatenate([src, last])),
        ),
        shape=(m + 2, m + 2),
    )
    len_s = dijkstra(fwd, directed=True, indices=s)[:m]
    len_t = dijkstra(bwd, directed=True, indices=t)[:m]
    length = (len_s + len_t) - d
    dead = ~np.isfinite(corrections) | ~np.isfinite(length)
    corrections[dead] = np.inf
    length[dead] = np.inf
    into_b = head == instance.end
    fewest = float(corrections[into_b].min()) if into_b.any() else np.inf
    shortest = float(length[into_b].min()) if into_b.any() else np.inf
    for a in (corrections, length):
        a.setflags(write=False)
    return PairBounds(corrections, length, fewest, shortest, int(src.size))
