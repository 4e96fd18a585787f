r"""Safe dominance between labels: the exact Pareto filter of label-setting's layers.

Label X dominates label Y at the same point if ``k_X <= k_Y``, ``L_X <= L_Y``, ``r_X <= r_Y``
(and ``s_X <= s_Y`` for the all-fail flight's second residual) and X's visited critical points
are those of Y. Every completion of Y is then a completion of X -- the limits are monotone in
the errors, and IEEE rounding is monotone, so this holds for the computed doubles too -- with
no more corrections and no greater length, so dropping Y loses no front point.

:func:`survivors` merges the labels kept so far with a new layer's candidates per point:
sorted by ``(point, mask, L, r, old first)``, an entry survives iff its ``r`` is strictly below
every ``r`` before it in its group -- an exact two-dimensional Pareto filter (ranks of ``r`` are
compared as integers; no tolerance enters). :class:`Corners` is the cheap first pass: two
labels per point (least ``(L, r)`` and least ``(r, L)`` ever kept there) remove most dominated
candidates without sorting; this is safe because whatever a corner dominates, a kept label
dominates (the corner, or by transitivity the label that dominated it since). With the
all-fail flight's second residual, :class:`Corners3` does the same on ``(L, r, s)`` with three
corners per point; without it every candidate went to the merge's sort.
"""

from __future__ import annotations

import bisect

import numpy as np


class Corners:
    """Per point, two labels ever kept there: least ``(L, r)`` and least ``(r, L)``.

    Any label they dominate is dominated by a kept label (the corner itself, or the label that
    dominated it since, by transitivity), so testing a candidate against the two corners is a
    safe first pass before the exact merge. Only valid without critical masks and with one
    residual.
    """

    def __init__(self, n: int) -> None:
        self.L1, self.r1 = np.full(n, np.inf), np.full(n, np.inf)
        self.r2, self.L2 = np.full(n, np.inf), np.full(n, np.inf)

    def update(self, node: np.ndarray, L: np.ndarray, r: np.ndarray) -> None:
        _lexmin(self.L1, self.r1, node, L, r)
        _lexmin(self.r2, self.L2, node, r, L)


class Corners3:
    """:class:`Corners` with the all-fail flight's second residual ``s``: per point, three
    labels ever kept there, least ``(L, r, s)``, least ``(r, L, s)`` and least ``(s, L, r)``.

    The same argument makes the test safe: whatever a corner dominates on ``(L, r, s)``, a
    kept label dominates. Only valid without critical masks.
    """

    def __init__(self, n: int) -> None:
        self.c = [tuple(np.full(n, np.inf) for _ in range(3)) for _ in range(3)]

    def update(self, node: np.ndarray, L: np.ndarray, r: np.ndarray, s: np.ndarray) -> None:
        cols = {"L": L, "r": r, "s": s}
        for corner, keys in zip(self.c, ("Lrs", "rLs", "sLr")):
            _lexmin3(corner, node, tuple(cols[k] for k in keys))

    def free(self, node: np.ndarray, L: np.ndarray, r: np.ndarray, s: np.ndarray) -> np.ndarray:
        """Which candidates no corner dominates on ``(L, r, s)``."""
        cols = {"L": L, "r": r, "s": s}
        out = np.ones(node.size, dtype=bool)
        for corner, keys in zip(self.c, ("Lrs", "rLs", "sLr")):
            out &= ~np.logical_and.reduce([c[node] <= cols[k] for c, k in zip(corner, keys)])
        return out


def _lexmin3(
    corner: tuple[np.ndarray, ...], node: np.ndarray, cols: tuple[np.ndarray, ...]
) -> None:
    """Lower ``corner[.][j]`` to the lexicographic minimum of it and every entry at ``j``."""
    if not node.size:
        return
    x, y, z = cols
    order = np.lexsort((z, y, x, node))
    first = np.empty(order.size, dtype=bool)
    first[:1] = True
    first[1:] = node[order][1:] != node[order][:-1]
    best = order[first]
    j = node[best]
    a, b, c = (col[j] for col in corner)
    bx, by, bz = x[best], y[best], z[best]
    lower = (bx < a) | ((bx == a) & ((by < b) | ((by == b) & (bz < c))))
    for col, new in zip(corner, (bx, by, bz)):
        col[j[lower]] = new[lower]


def _lexmin(a: np.ndarray, b: np.ndarray, node: np.ndarray, x: np.ndarray, y: np.ndarray) -> None:
    """Lower ``(a, b)[j]`` to the lexicographic minimum of it and every ``(x, y)`` at ``j``."""
    best = np.full(a.size, np.inf)
    np.minimum.at(best, node, x)
    at = x == best[node]
    second = np.full(a.size, np.inf)
    np.minimum.at(second, node[at], y[at])
    lower = best < a
    tie = best == a
    a[lower], b[lower] = best[lower], second[lower]
    b[tie] = np.minimum(b[tie], second[tie])


def _ranks(values: np.ndarray) -> np.ndarray:
    """Dense ranks (0, 1, ...) of ``values``: equal values share a rank, order is kept."""
    order = np.argsort(values, kind="stable")
    ordered = values[order]
    step = np.empty(values.size, dtype=np.int64)
    step[:1] = 0
    step[1:] = ordered[1:] != ordered[:-1]
    rank = np.empty(values.size, dtype=np.int64)
    rank[order] = np.cumsum(step)
    return rank


def survivors(
    node: np.ndarray,
    mask: np.ndarray,
    L: np.ndarray,
    r: np.ndarray,
    n_old: int,
    masks: bool,
    s: np.ndarray | None = None,
) -> np.ndarray:
    """Which entries no other entry dominates; the first ``n_old`` win exact ties.

    With a second residual ``s``, groups where it is not all zero are filtered on
    ``(L, r, s)`` by :func:`_survivors_3d`; the others as before.
    """
    if s is not None and s.any():
        group = _groups(node, mask, masks)
        has_s = np.zeros(int(group.max(initial=-1)) + 1, dtype=bool)
        has_s[group[s != 0]] = True
        wide = has_s[group]
        keep = np.empty(node.size, dtype=bool)
        narrow = np.flatnonzero(~wide)
        old = np.arange(node.size) < n_old
        keep[narrow] = _survivors_2d(
            node[narrow], mask[narrow], L[narrow], r[narrow], old[narrow], masks
        )
        idx = np.flatnonzero(wide)
        keep[idx] = _survivors_3d(node[idx], mask[idx], L[idx], r[idx], s[idx], old[idx])
        return keep
    return _survivors_2d(node, mask, L, r, np.arange(node.size) < n_old, masks)


def _groups(node: np.ndarray, mask: np.ndarray, masks: bool) -> np.ndarray:
    """A group number per entry, equal iff the entries share the point (and the mask, with
    ``masks``): two integer sort keys instead of a row-wise ``np.unique``, which sorts the
    rows as opaque bytes and was most of a continental all-fail solve."""
    if not masks:
        return node
    order = np.lexsort((mask, node))
    first = np.empty(order.size, dtype=bool)
    first[:1] = True
    first[1:] = (node[order][1:] != node[order][:-1]) | (mask[order][1:] != mask[order][:-1])
    group = np.empty(order.size, dtype=np.int64)
    group[order] = np.cumsum(first) - 1
    return group


def _survivors_3d(
    node: np.ndarray,
    mask: np.ndarray,
    L: np.ndarray,
    r: np.ndarray,
    s: np.ndarray,
    old: np.ndarray,
) -> np.ndarray:
    """The exact Pareto filter on ``(L, r, s)`` per ``(node, mask)``, old entries first on ties.

    In order of ``(L, r, s, new)`` an entry is dominated iff an earlier one of its group has
    ``r' <= r`` and ``s' <= s``; each group keeps its undominated ``(r, s)`` as a staircase
    (``r`` increasing, ``s`` decreasing), so the test is one bisection.
    """
    order = np.lexsort((~old, s, r, L, mask, node))
    sorted_node, sorted_mask = node[order], mask[order]
    first = np.empty(order.size, dtype=bool)
    first[:1] = True
    first[1:] = (sorted_node[1:] != sorted_node[:-1]) | (sorted_mask[1:] != sorted_mask[:-1])
    starts = np.flatnonzero(first)
    ends = np.append(starts[1:], order.size)
    # The first entry of a group has nothing before it: kept, and alone it needs no staircase.
    kept = starts.tolist()
    rl, sl = r[order].tolist(), s[order].tolist()
    wide = ends - starts > 1
    for a, b in zip(starts[wide].tolist(), ends[wide].tolist()):
        rs, ss = [rl[a]], [sl[a]]
        for k in range(a + 1, b):
            ri, si = rl[k], sl[k]
            at = bisect.bisect_right(rs, ri) - 1
            if at >= 0 and ss[at] <= si:
                continue
            kept.append(k)
            lo = bisect.bisect_left(rs, ri)
            hi = lo
            while hi < len(rs) and ss[hi] >= si:
                hi += 1
            rs[lo:hi], ss[lo:hi] = [ri], [si]
    keep = np.zeros(node.size, dtype=bool)
    keep[order[kept]] = True
    return keep


def _survivors_2d(
    node: np.ndarray,
    mask: np.ndarray,
    L: np.ndarray,
    r: np.ndarray,
    old: np.ndarray,
    masks: bool,
) -> np.ndarray:
    """:func:`survivors` with one residual: a running minimum over sorted groups."""
    is_new = ~old
    order = np.lexsort((is_new, r, L, mask, node) if masks else (is_new, r, L, node))
    s_node = node[order]
    first = np.empty(order.size, dtype=bool)
    first[:1] = True
    first[1:] = s_node[1:] != s_node[:-1]
    if masks:
        s_mask = mask[order]
        first[1:] |= s_mask[1:] != s_mask[:-1]
    group = np.cumsum(first) - 1
    rank = _ranks(r[order])
    # Offsetting each group below the previous one lets one running minimum serve all groups.
    key = rank - group * (int(rank.max(initial=0)) + 2)
    running = np.minimum.accumulate(key)
    before = np.empty_like(running)
    before[1:] = running[:-1]
    before[first] = np.iinfo(np.int64).max
    keep = np.empty(order.size, dtype=bool)
    keep[order] = key < before
    return keep
