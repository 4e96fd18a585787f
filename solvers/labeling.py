r"""Exact label-setting for the Problem 1 Pareto front (corrections, length).

The problem is a resource-constrained elementary shortest path over the candidate arcs of
:mod:`uavplan.model.arcs`. This module computes the complete Pareto front -- for every number of
corrections ``k`` that starts a new trade-off, the shortest feasible path with at most ``k``
corrections -- and a path for each point.

State
    A label is a partial path from A to a point ``j`` (the correction at ``j`` made) and carries
    its length ``L``, its number of corrections ``k``, and the errors ``(v, h)`` *after* the
    correction at ``j``. For Problem 1 one of them is zero (the one ``j`` corrects), but the code
    keeps both, so that Problem 3's two-dimensional residual fits the same machinery. The future
    of a label depends only on ``(j, v, h)`` and on which points it has visited.

Extension
    Along a candidate arc ``(j, m)`` of length ``d``: ``v' = v + delta d``, ``h' = h + delta d``
    (the checker's arithmetic, in the same order, so both compute the same doubles). The
    extension is allowed iff the limits of ``m`` hold (inclusive at corrections, strict at B);
    then the corrected error is set to 0 and ``k`` grows by one (B is not a correction).

Layers
    Labels are created layer by layer in ``k``: layer ``k + 1`` is made by extending every label
    of layer ``k``. The arrivals at B from layer ``k`` give the shortest path with exactly ``k``
    corrections among the labels kept; it is a new front point iff it is shorter than every
    front point with fewer corrections.

Dominance (safe)
    Label X dominates label Y at the same point if ``k_X <= k_Y``, ``L_X <= L_Y``,
    ``v_X <= v_Y``, ``h_X <= h_Y`` and X's visited critical points are a subset of Y's. Every
    completion of Y is then a completion of X (the limits are monotone in the errors, and IEEE
    rounding is monotone, so this holds for the computed doubles too) with no more corrections
    and no greater length, so dropping Y loses no front point. Layers are processed in
    increasing ``k``, so a new label can only dominate labels of its own layer.

Bound pruning (safe)
    ``lb(m)``, the shortest length from ``m`` to B over candidate arcs ignoring errors (a
    backward Dijkstra), bounds every completion from below. When the best front point found so
    far has length ``U`` with at most ``k`` corrections, a label with ``L + lb(m) >= U + tol``
    (``tol`` = 1e-6 m absorbs summation-order rounding) has only completions of length at least
    ``U`` with more corrections: they are dominated, and it is dropped.

Elementarity (decremental state-space relaxation)
    Paths must not repeat a point. Tracking every visited point would make dominance useless,
    so only a set C of *critical* points is tracked (Righini & Salani, 2008): a label may not
    revisit a point of C, and other repetitions are allowed. This relaxation's front is a
    pointwise lower bound on the elementary front. If every front path it returns is elementary,
    each is feasible for the true problem and so optimal for it; otherwise the repeated points
    join C and the relaxation is solved again. C only grows, so this terminates; C starts empty.

The :func:`enumerate_paths` generator lists every elementary feasible path up to a length bound,
for methods (Problem 2) that must evaluate all candidates under another length model.
"""

from __future__ import annotations

import math
import time
from collections.abc import Iterator
from dataclasses import dataclass, field

import numpy as np

from ..model import Instance, Kind

BOUND_TOL = 1e-6
"""Slack (m) in bound pruning, absorbing rounding differences between summation orders."""

MAX_CRITICAL = 64


@dataclass
class LabelStats:
    """Counters of one label-setting run (all relaxation rounds added up)."""

    labels: int = 0
    dominated: int = 0
    bound_pruned: int = 0
    layers: int = 0
    rounds: int = 0
    critical: list[int] = field(default_factory=list)


@dataclass
class LabelFront:
    """Raw front: ``(corrections, length, rows)`` per point, sorted by corrections."""

    points: list[tuple[int, float, list[int]]]
    complete: bool
    stats: LabelStats


class _Store:
    """Growable columns of the labels kept at one point."""

    __slots__ = ("L", "v", "h", "mask", "layer", "alive", "count")

    def __init__(self) -> None:
        self.count = 0
        self.L = np.empty(8)
        self.v = np.empty(8)
        self.h = np.empty(8)
        self.mask = np.empty(8, dtype=np.uint64)
        self.layer = np.empty(8, dtype=np.int64)
        self.alive = np.empty(8, dtype=np.int64)  # label number, -1 once dominated

    def add(self, L: float, v: float, h: float, mask: int, layer: int, label: int) -> None:
        if self.count == self.L.size:
            for name in ("L", "v", "h", "mask", "layer", "alive"):
                old = getattr(self, name)
                new = np.empty(2 * old.size, dtype=old.dtype)
                new[: old.size] = old
                setattr(self, name, new)
        c = self.count
        self.L[c], self.v[c], self.h[c] = L, v, h
        self.mask[c], self.layer[c], self.alive[c] = mask, layer, label
        self.count = c + 1


def _relaxed_front(
    instance: Instance,
    critical: list[int],
    max_corrections: int | None,
    first_only: bool,
    deadline: float,
    stats: LabelStats,
) -> tuple[list[tuple[int, float, list[int]]], bool]:
    arcs, prm = instance.arcs, instance.params
    end, delta = instance.end, prm.delta
    kinds = instance.kinds
    n = instance.n
    vlim = np.full(n, -np.inf)
    hlim = np.full(n, -np.inf)
    vlim[kinds == Kind.VERTICAL], hlim[kinds == Kind.VERTICAL] = prm.alpha1, prm.alpha2
    vlim[kinds == Kind.HORIZONTAL], hlim[kinds == Kind.HORIZONTAL] = prm.beta1, prm.beta2
    lb = np.asarray(arcs.distance_to_end)
    heads, lengths = arcs.heads, arcs.lengths
    # Arcs into B are handled apart (strict limits, no correction); the rest are corrections.
    into_end = heads == end
    corr = ~into_end
    to_end = np.full(n, np.inf)
    to_end[arcs.tails[into_end]] = lengths[into_end]
    arc_vlim, arc_hlim, arc_lb = vlim[heads], hlim[heads], lb[heads]
    arc_vreset = kinds[heads] == Kind.VERTICAL
    bit = {row: 1 << b for b, row in enumerate(critical)}
    arc_bit = np.zeros(heads.size, dtype=np.uint64)
    for row, b in bit.items():
        arc_bit[heads == row] = b
    use_masks = bool(critical)

    node, parent = [instance.start], [-1]
    Ls, vs, hs, masks = [0.0], [0.0], [0.0], [bit.get(instance.start, 0)]
    stores = [_Store() for _ in range(n)]
    frontier = [0]
    alive_at: dict[int, tuple[_Store, int]] = {}
    front: list[tuple[int, float, list[int]]] = []
    best = math.inf
    k = 0
    theta = prm.theta
    while frontier:
        stats.layers += 1
        if time.perf_counter() > deadline:
            return front, False
        fnode = np.asarray([node[x] for x in frontier])
        fL = np.asarray([Ls[x] for x in frontier])
        fv = np.asarray([vs[x] for x in frontier])
        fh = np.asarray([hs[x] for x in frontier])
        dB = to_end[fnode]
        LB = fL + dB
        ok = (fv + delta * dB < theta) & (fh + delta * dB < theta) & (LB < best)
        if ok.any():
            pick = int(np.flatnonzero(ok)[np.argmin(LB[ok])])
            best = float(LB[pick])
            front.append((k, best, _rows(node, parent, frontier[pick]) + [end]))
            if first_only:
                return front, True
        if max_corrections is not None and k >= max_corrections:
            return front, True
        new_frontier: list[int] = []
        for count, lab in enumerate(frontier):
            if count % 256 == 255 and time.perf_counter() > deadline:
                return front, False
            if lab in alive_at:
                store, slot = alive_at.pop(lab)
                if store.alive[slot] < 0:
                    continue
            s = arcs.out(node[lab])
            d = lengths[s]
            Lp = Ls[lab] + d
            vp = vs[lab] + delta * d
            hp = hs[lab] + delta * d
            ok = corr[s] & (vp <= arc_vlim[s]) & (hp <= arc_hlim[s])
            if use_masks:
                ok &= (arc_bit[s] & np.uint64(masks[lab])) == 0
            keep = ok & (Lp + arc_lb[s] < best + BOUND_TOL)
            stats.bound_pruned += int(np.count_nonzero(ok)) - int(np.count_nonzero(keep))
            reset_v = arc_vreset[s]
            for idx in np.flatnonzero(keep).tolist():
                j = int(heads[s][idx])
                L1 = float(Lp[idx])
                v1 = 0.0 if reset_v[idx] else float(vp[idx])
                h1 = float(hp[idx]) if reset_v[idx] else 0.0
                m1 = masks[lab] | bit.get(j, 0)
                store = stores[j]
                c = store.count
                if c:
                    dom = (store.L[:c] <= L1) & (store.v[:c] <= v1) & (store.h[:c] <= h1)
                    dom &= store.alive[:c] >= 0
                    if use_masks:
                        dom &= (store.mask[:c] & ~np.uint64(m1)) == 0
                    if dom.any():
                        stats.dominated += 1
                        continue
                    worse = (store.L[:c] >= L1) & (store.v[:c] >= v1) & (store.h[:c] >= h1)
                    worse &= (store.layer[:c] == k + 1) & (store.alive[:c] >= 0)
                    if use_masks:
                        worse &= (np.uint64(m1) & ~store.mask[:c]) == 0
                    if worse.any():
                        stats.dominated += int(np.count_nonzero(worse))
                        store.alive[:c][worse] = -1
                new = len(node)
                node.append(j)
                parent.append(lab)
                Ls.append(L1)
                vs.append(v1)
                hs.append(h1)
                masks.append(m1)
                alive_at[new] = (store, store.count)
                store.add(L1, v1, h1, m1, k + 1, new)
                new_frontier.append(new)
                stats.labels += 1
        frontier = new_frontier
        k += 1
    return front, True


def _rows(node: list[int], parent: list[int], lab: int) -> list[int]:
    rows = []
    while lab >= 0:
        rows.append(node[lab])
        lab = parent[lab]
    return rows[::-1]


def label_front(
    instance: Instance,
    *,
    max_corrections: int | None = None,
    first_only: bool = False,
    time_limit: float | None = None,
) -> LabelFront:
    """Compute the exact Pareto front of Problem 1 by label-setting.

    Parameters
    ----------
    instance
        The instance.
    max_corrections
        Stop after this many corrections (the front is then complete up to it).
    first_only
        Stop at the first front point: the fewest corrections, and the shortest path among
        those (the lexicographic "min-corrections" answer).
    time_limit
        Wall-clock limit in seconds; front points found before it are still exact.

    Returns
    -------
    LabelFront
        Points ``(corrections, length, rows)``; ``complete`` is False if the time limit hit.
    """
    deadline = time.perf_counter() + (math.inf if time_limit is None else time_limit)
    stats = LabelStats()
    critical: list[int] = []
    while True:
        stats.rounds += 1
        front, complete = _relaxed_front(
            instance, critical, max_corrections, first_only, deadline, stats
        )
        repeated = sorted({r for _, _, rows in front for r in rows if rows.count(r) > 1})
        if not repeated:
            stats.critical = instance.ids_of(critical)
            return LabelFront(front, complete, stats)
        critical = critical + [r for r in repeated if r not in critical]
        if len(critical) > MAX_CRITICAL:
            raise RuntimeError(f"more than {MAX_CRITICAL} critical points needed for elementarity")


def enumerate_paths(
    instance: Instance, max_length: float, *, max_corrections: int | None = None
) -> Iterator[tuple[list[int], float]]:
    """Yield every elementary feasible Problem 1 path of length at most ``max_length``.

    Depth-first over the candidate arcs, pruning a partial path of length ``L`` at ``m`` when
    ``L + lb(m) > max_length + tol`` (``lb`` the backward shortest-path bound, as in
    :func:`label_front`). Yields ``(rows, length)`` in no particular order.
    """
    arcs, prm = instance.arcs, instance.params
    end, delta, kinds = instance.end, prm.delta, instance.kinds
    lb = arcs.distance_to_end
    limits = {Kind.VERTICAL: (prm.alpha1, prm.alpha2), Kind.HORIZONTAL: (prm.beta1, prm.beta2)}
    stack: list[tuple[list[int], float, float, float]] = [([instance.start], 0.0, 0.0, 0.0)]
    while stack:
        rows, L, v, h = stack.pop()
        s = arcs.out(rows[-1])
        for j, d in zip(arcs.heads[s].tolist(), arcs.lengths[s].tolist()):
            L1, v1, h1 = L + d, v + delta * d, h + delta * d
            if L1 + lb[j] > max_length + BOUND_TOL or j in rows:
                continue
            if j == end:
                if v1 < prm.theta and h1 < prm.theta and L1 <= max_length:
                    yield rows + [j], L1
                continue
            if max_corrections is not None and len(rows) > max_corrections:
                continue
            vmax, hmax = limits[Kind(int(kinds[j]))]
            if v1 <= vmax and h1 <= hmax:
                if kinds[j] == Kind.VERTICAL:
                    stack.append((rows + [j], L1, 0.0, h1))
                else:
                    stack.append((rows + [j], L1, v1, 0.0))
