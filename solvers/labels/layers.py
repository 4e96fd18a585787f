r"""The layered label search of label-setting (:mod:`uavplan.solvers.labels.setting`).

A label is a partial path from A to a point ``j`` (the correction at ``j`` made): its length
``L``, its corrections ``k``, its *residual* ``r`` (the error ``j`` keeps: ``h`` at a vertical
point, ``v`` at a horizontal one, 0 at A), a second residual ``s`` (what a failed correction
leaves of the error ``j`` corrects; 0 unless the all-fail flight is solved), and the bit mask
of the critical points it has visited.

Layers are made in increasing ``k``: layer ``k + 1`` extends every label of layer ``k`` along
every candidate arc at once, as numpy arrays over the CSR arcs (in chunks of at most
:data:`CHUNK_ARCS` extensions), by the error rule (:mod:`uavplan.model.error_rule`: the
checker's arithmetic, so every limit is decided as the checker decides it). Extensions that
break a limit, revisit a critical point or fail a bound are dropped; the rest are filtered by
dominance (:mod:`uavplan.solvers.labels.dominance`) against every label kept so far. The arrivals at
B from layer ``k`` give the shortest path with exactly ``k`` corrections among the labels
kept.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import NamedTuple

import numpy as np

from ...model import Instance
from ..tolerance import BOUND_TOL
from .dominance import Corners, Corners3, survivors
from .known_paths import KnownPaths, Point

CHUNK_ARCS = 1 << 20
"""Most label extensions formed at once (bounds the working memory of a layer)."""


@dataclass
class LabelStats:
    """Counters of one label-setting run (all relaxation rounds added up)."""

    labels: int = 0
    dominated: int = 0
    bound_pruned: int = 0
    layers: int = 0
    rounds: int = 0
    critical: list[int] = field(default_factory=list)
    upper_bound_paths: int = 0
    beam_seconds: float = 0.0


class LabelStore:
    """Append-only point and parent columns of every label kept, to rebuild paths."""

    def __init__(self) -> None:
        self.size = 0
        self.node = np.empty(1024, dtype=np.int64)
        self.parent = np.empty(1024, dtype=np.int64)

    def extend(self, node: np.ndarray, parent: np.ndarray) -> np.ndarray:
        """Append labels; return their numbers."""
        n0, n1 = self.size, self.size + node.size
        if n1 > self.node.size:
            cap = max(2 * self.node.size, n1)
            for name in ("node", "parent"):
                new = np.empty(cap, dtype=np.int64)
                new[:n0] = getattr(self, name)[:n0]
                setattr(self, name, new)
        self.node[n0:n1], self.parent[n0:n1] = node, parent
        self.size = n1
        return np.arange(n0, n1)

    def rows(self, label: int) -> list[int]:
        """The path of a label, A first."""
        rows = []
        while label >= 0:
            rows.append(int(self.node[label]))
            label = int(self.parent[label])
        return rows[::-1]


class LayerArcs:
    """Per-arc and per-point arrays the layers read, derived once per search.

    With a failure ``cap`` (Problem 3's all-fail flight), the correction at an unreliable
    point leaves ``min(error, cap)`` instead of 0: the label's second residual.
    """

    def __init__(self, instance: Instance, critical: list[int], cap: float | None = None) -> None:
        arcs, rule, n = instance.arcs, instance.rule, instance.n
        self.rule = rule
        self.vertical = rule.vertical
        self.lb = np.asarray(arcs.distance_to_end)
        self.needed = np.asarray(arcs.corrections_to_end)
        heads = arcs.heads
        into_end = heads == instance.end
        # Arcs into B are handled apart (strict limits, no correction); the rest are corrections.
        self.to_end = np.full(n, np.inf)
        self.to_end[arcs.tails[into_end]] = arcs.lengths[into_end]
        self.correction = ~into_end
        self.vlim, self.hlim = rule.v_limit[heads], rule.h_limit[heads]
        self.head_lb = self.lb[heads]
        self.head_vertical = self.vertical[heads]
        self.node_bit = np.zeros(n, dtype=np.uint64)
        for b, row in enumerate(critical):
            self.node_bit[row] = np.uint64(1 << b)
        self.head_bit = self.node_bit[heads]
        self.use_masks = bool(critical)
        self.cap = 0.0 if cap is None else cap
        self.head_capped = (
            np.zeros(heads.size, dtype=bool) if cap is None else instance.unreliable[heads]
        )
        self.two_residuals = bool(self.head_capped.any())
        self.use_corners = not (self.use_masks or self.two_residuals)
        self.use_corners3 = self.two_residuals and not self.use_masks


class Layer(NamedTuple):
    """The labels of one layer: point, length, residuals, mask and label number."""

    node: np.ndarray
    L: np.ndarray
    r: np.ndarray
    s: np.ndarray
    mask: np.ndarray
    label: np.ndarray

    def take(self, idx: np.ndarray) -> Layer:
        """The labels at ``idx``."""
        return Layer(*(a[idx] for a in self))


@dataclass(frozen=True)
class Search:
    """What one layered search is asked (see :func:`search`)."""

    critical: list[int]
    max_corrections: int | None = None
    first_only: bool = False
    prune: bool = True
    beam: int | None = None
    deadline: float = float("inf")
    cap: float | None = None


class _Kept:
    """Every label kept so far, as columns, for the merge with each new layer."""

    KEYS = ("node", "mask", "L", "r", "s")

    def __init__(self, n: int) -> None:
        self.n = n
        self.cols = {
            "node": np.empty(0, dtype=np.int64),
            "mask": np.empty(0, dtype=np.uint64),
            "L": np.empty(0),
            "r": np.empty(0),
            "s": np.empty(0),
        }

    def merge(self, cand: dict[str, np.ndarray], t: LayerArcs, stats: LabelStats) -> np.ndarray:
        """Merge the candidates in; return the mask of those that survive."""
        touched = np.zeros(self.n, dtype=bool)
        touched[cand["node"]] = True
        old = touched[self.cols["node"]]
        merged = {key: np.concatenate([self.cols[key][old], cand[key]]) for key in self.KEYS}
        n_old = int(np.count_nonzero(old))
        keep = survivors(
            merged["node"], merged["mask"], merged["L"], merged["r"], n_old, t.use_masks,
            merged["s"] if t.two_residuals else None,
        )  # fmt: skip
        stats.dominated += int(keep.size - np.count_nonzero(keep))
        self.cols = {
            key: np.concatenate([self.cols[key][~old], merged[key][keep]]) for key in self.KEYS
        }
        return keep[n_old:]


def extend(
    instance: Instance,
    t: LayerArcs,
    layer: Layer,
    errors: tuple[np.ndarray, np.ndarray],
    a: int,
    b: int,
    bound: tuple[int, KnownPaths, int | None] | None,
    corners: Corners,
    stats: LabelStats,
    corners3: Corners3 | None = None,
) -> tuple[np.ndarray, ...]:
    """Extend labels ``a .. b - 1`` of ``layer`` along all their arcs; return the candidates
    ``(point, mask, L, r, s, parent)`` that meet the limits, the bounds and the corner test.

    ``errors`` are the layer's ``(v, h)`` after its corrections; ``bound`` is ``(k, U,
    max_corrections)`` for labels of layer ``k`` (``None``: no pruning).
    """
    indptr, heads, lengths = instance.arcs.indptr, instance.arcs.heads, instance.arcs.lengths
    rule = t.rule
    cnt = indptr[layer.node[a:b] + 1] - indptr[layer.node[a:b]]
    src = np.repeat(np.arange(a, b), cnt)
    arc = np.arange(src.size) - np.repeat(np.cumsum(cnt) - cnt - indptr[layer.node[a:b]], cnt)
    d = lengths[arc]
    v, h = errors
    Lp = layer.L[src] + d
    vp = rule.grow(v[src], d)
    hp = rule.grow(h[src], d)
    ok = t.correction[arc] & rule.at_correction(vp, hp, t.vlim[arc], t.hlim[arc])
    if t.use_masks:
        ok &= (t.head_bit[arc] & layer.mask[src]) == 0
    if bound is not None:
        k, known, cap = bound
        # U(q) + tol per head point, gathered: the same doubles as per arc, at the cost of
        # n look-ups instead of one per extension.
        q = k + t.needed
        head = heads[arc]
        keep = ok & (Lp + t.head_lb[arc] < (known(q) + BOUND_TOL)[head])
        if cap is not None:
            keep &= (q <= cap)[head]
        stats.bound_pruned += int(np.count_nonzero(ok)) - int(np.count_nonzero(keep))
        ok = keep
    idx = np.flatnonzero(ok)
    arc, src = arc[idx], src[idx]
    r = np.where(t.head_vertical[arc], hp[idx], vp[idx])
    second = np.zeros(idx.size)
    if t.two_residuals:
        capped = t.head_capped[arc]
        corrected = np.where(t.head_vertical[arc], vp[idx], hp[idx])
        second[capped] = rule.fail(corrected[capped], t.cap)
    if t.use_corners:
        # Cheap first pass: drop what a point's corner labels already dominate.
        j, Lj = heads[arc], Lp[idx]
        free = ((Lj < corners.L1[j]) | (r < corners.r1[j])) & (
            (Lj < corners.L2[j]) | (r < corners.r2[j])
        )
        stats.dominated += int(free.size - np.count_nonzero(free))
        idx, arc, src, r, second = idx[free], arc[free], src[free], r[free], second[free]
    elif t.use_corners3 and corners3 is not None:
        free = corners3.free(heads[arc], Lp[idx], r, second)
        stats.dominated += int(free.size - np.count_nonzero(free))
        idx, arc, src, r, second = idx[free], arc[free], src[free], r[free], second[free]
    return heads[arc], layer.mask[src] | t.head_bit[arc], Lp[idx], r, second, layer.label[src]


class _Layers:
    """One layered search in progress: the arcs, the labels, what is kept, the arrivals."""

    def __init__(self, instance: Instance, ask: Search, known: KnownPaths, stats: LabelStats):
        self.instance, self.ask, self.known, self.stats = instance, ask, known, stats
        self.t = LayerArcs(instance, ask.critical, ask.cap)
        self.labels = LabelStore()
        self.kept = _Kept(instance.n)
        self.corners = Corners(instance.n)
        self.corners3 = Corners3(instance.n) if self.t.use_corners3 else None
        self.arrivals: list[Point] = []
        start = np.array([instance.start], dtype=np.int64)
        self.layer = Layer(
            start, np.zeros(1), np.zeros(1), np.zeros(1), self.t.node_bit[start],
            self.labels.extend(start, np.array([-1])),
        )  # fmt: skip

    def errors(self) -> tuple[np.ndarray, np.ndarray]:
        """The layer's errors ``(v, h)`` after its corrections."""
        vertical, layer = self.t.vertical[self.layer.node], self.layer
        return np.where(vertical, layer.s, layer.r), np.where(vertical, layer.r, layer.s)

    def arrive(self, k: int) -> bool:
        """Fly the layer's labels on to B; return True if that ends the search."""
        t, rule, layer = self.t, self.t.rule, self.layer
        fv, fh = self.errors()
        dB = t.to_end[layer.node]
        arrive = layer.L + dB
        ok = rule.at_end(rule.grow(fv, dB), rule.grow(fh, dB))
        if ok.any():
            i = int(np.flatnonzero(ok)[np.argmin(arrive[ok])])
            if arrive[i] < self.known(k):
                rows = self.labels.rows(int(layer.label[i])) + [self.instance.end]
                self.arrivals.append((k, float(arrive[i]), rows))
                if len(set(rows)) == len(rows):
                    self.known.add(k, float(arrive[i]), rows)
                if self.ask.first_only:
                    return True
        return self.ask.max_corrections is not None and k >= self.ask.max_corrections

    def chunks(self) -> list[tuple[int, int]]:
        """Label ranges of the layer whose extensions fit in :data:`CHUNK_ARCS`."""
        indptr, node = self.instance.arcs.indptr, self.layer.node
        total = np.cumsum(indptr[node + 1] - indptr[node])
        cuts = np.searchsorted(total, np.arange(CHUNK_ARCS, int(total[-1]), CHUNK_ARCS)) + 1
        bounds = np.unique(np.concatenate([[0], cuts, [node.size]]))
        return list(zip(bounds[:-1].tolist(), bounds[1:].tolist()))

    def next_layer(self, k: int) -> bool:
        """Make layer ``k + 1``; return False if the deadline passed."""
        parts = []
        bound = (k + 1, self.known, self.ask.max_corrections) if self.ask.prune else None
        errors = self.errors()
        for a, b in self.chunks():
            if time.perf_counter() > self.ask.deadline:
                return False
            parts.append(
                extend(
                    self.instance,
                    self.t,
                    self.layer,
                    errors,
                    a,
                    b,
                    bound,
                    self.corners,
                    self.stats,
                    self.corners3,
                )
            )
        columns = [np.concatenate(col) for col in zip(*parts)]
        cand = dict(zip(_Kept.KEYS, columns[:5]))
        new = self.kept.merge(cand, self.t, self.stats)
        node, mask, L, r, s = (cand[key][new] for key in _Kept.KEYS)
        self.layer = Layer(node, L, r, s, mask, self.labels.extend(node, columns[5][new]))
        self.stats.labels += int(node.size)
        self.corners.update(node, L, r)
        if self.corners3 is not None:
            self.corners3.update(node, L, r, s)
        beam = self.ask.beam
        if beam is not None and node.size > beam:
            t = self.t
            self.layer = self.layer.take(np.lexsort((L + t.lb[node], t.needed[node]))[:beam])
        return True


@dataclass(frozen=True)
class Searched:
    """What one layered search found: its arrivals at B, whether it ran to its end, and the
    last layer whose arrivals were all made (the front of the arrivals and the known paths is
    exact up to that many corrections even when a limit stopped the search)."""

    arrivals: list[Point]
    complete: bool
    last_layer: int


def search(instance: Instance, ask: Search, known: KnownPaths, stats: LabelStats) -> Searched:
    """One layered search (see :class:`Searched`).

    With ``ask.first_only``, stop at the first arrival at B. With ``ask.beam`` set, only that
    many labels per layer are kept: a heuristic, not exact. With ``ask.cap``, every correction
    at an unreliable point fails and leaves ``min(error, cap)``.
    """
    run = _Layers(instance, ask, known, stats)
    k = 0
    while run.layer.node.size:
        stats.layers += 1
        if time.perf_counter() > ask.deadline:
            return Searched(run.arrivals, False, k - 1)
        if run.arrive(k):
            return Searched(run.arrivals, True, k)
        if not run.next_layer(k):
            return Searched(run.arrivals, False, k)
        k += 1
    return Searched(run.arrivals, True, k)
