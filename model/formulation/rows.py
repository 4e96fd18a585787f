"""Sparse rows in the making, the flow rows both formulations share, and the limits they model."""

from __future__ import annotations

from typing import TYPE_CHECKING, NamedTuple

import numpy as np

from ..instance import Instance
from ..kinds import Kind

if TYPE_CHECKING:
    import scipy.sparse as sp


class Label(NamedTuple):
    """What a block of rows or columns stands for: a stem and, per row or column, its points.

    ``points`` has one line per row or column of the block, holding instance rows: none (the
    stem alone names it), one (a point) or two (an arc: tail, head). :mod:`.names` turns a
    label into the names written to model files; ``stem`` ``None`` is a block left unnamed.
    """

    first: int
    stem: str | None
    points: np.ndarray


def _label(first: int, size: int, stem: str | None, points: np.ndarray | None) -> Label:
    if points is None:
        return Label(first, stem, np.zeros((size, 0), dtype=np.int64))
    points = np.asarray(points, dtype=np.int64)
    if size == 0:  # an empty block (no arc of a kind): reshape cannot infer its width
        width = points.shape[1] if points.ndim == 2 else 0
        return Label(first, stem, np.zeros((0, width), dtype=np.int64))
    return Label(first, stem, points.reshape(size, -1))


class Rows:
    """Accumulates sparse rows as (row, column, value) triplets with their bounds, and the
    labels of those rows and of the columns the formulation adds (:class:`Label`)."""

    def __init__(self) -> None:
        self.i: list[np.ndarray] = []
        self.j: list[np.ndarray] = []
        self.v: list[np.ndarray] = []
        self.lower: list[np.ndarray] = []
        self.upper: list[np.ndarray] = []
        self.count = 0
        self.labels: list[Label] = []
        self.column_labels: list[Label] = []

    def block(
        self,
        size: int,
        lower: np.ndarray | float,
        upper: np.ndarray | float,
        stem: str | None = None,
        points: np.ndarray | None = None,
    ) -> int:
        """Open ``size`` new rows with bounds, labelled ``stem`` and ``points`` (see
        :class:`Label`); return the index of the first."""
        first = self.count
        self.lower.append(np.broadcast_to(np.asarray(lower, dtype=float), (size,)))
        self.upper.append(np.broadcast_to(np.asarray(upper, dtype=float), (size,)))
        self.labels.append(_label(first, size, stem, points))
        self.count += size
        return first

    def label_columns(self, first: int, stem: str, points: np.ndarray) -> None:
        """Label the columns ``first, first + 1, ...``, one per line of ``points``."""
        points = np.asarray(points, dtype=np.int64)
        self.column_labels.append(_label(first, points.shape[0], stem, points))

    def add(self, r: np.ndarray, c: np.ndarray, v: np.ndarray | float) -> None:
        """Add entries ``A[r, c] += v``."""
        r = np.asarray(r, dtype=np.int64)
        self.i.append(r)
        self.j.append(np.asarray(c, dtype=np.int64))
        self.v.append(np.broadcast_to(np.asarray(v, dtype=float), r.shape))

    def matrix(self, n_cols: int) -> sp.csr_matrix:
        """The rows as a CSR matrix (duplicate entries summed)."""
        import scipy.sparse as sp

        return sp.csr_matrix(
            (np.concatenate(self.v), (np.concatenate(self.i), np.concatenate(self.j))),
            shape=(self.count, n_cols),
        )


def relaxed_limits(instance: Instance) -> tuple[np.ndarray, np.ndarray]:
    """(vertical, horizontal) arrival limits per row as the MILP models them: the error rule's,
    loosened by its MILP margin (B's strict limit too), and 0 at A."""
    rule = instance.rule
    vlim = np.where(np.isfinite(rule.v_limit), rule.v_limit + rule.milp_margin, 0.0)
    hlim = np.where(np.isfinite(rule.h_limit), rule.h_limit + rule.milp_margin, 0.0)
    return vlim, hlim


def flow_rows(instance: Instance, rows: Rows) -> None:
    """Flow at A and B, conservation and at-most-once at each correction point."""
    arcs, kinds = instance.arcs, instance.kinds
    tail, head, m = arcs.tails, arcs.heads, arcs.count
    ids = np.arange(m)
    r = rows.block(1, 1.0, 1.0, "from_A")
    rows.block(1, 1.0, 1.0, "into_B")
    from_a, into_b = tail == instance.start, head == instance.end
    rows.add(np.full(from_a.sum(), r), ids[from_a], 1.0)
    rows.add(np.full(into_b.sum(), r + 1), ids[into_b], 1.0)
    corr = np.flatnonzero((kinds == Kind.VERTICAL) | (kinds == Kind.HORIZONTAL))
    cons_row = np.full(instance.n, -1, dtype=np.int64)
    cons_row[corr] = rows.block(corr.size, 0.0, 0.0, "flow", corr) + np.arange(corr.size)
    once_row = np.full(instance.n, -1, dtype=np.int64)
    once_row[corr] = rows.block(corr.size, -np.inf, 1.0, "once", corr) + np.arange(corr.size)
    into, outof = cons_row[head] >= 0, cons_row[tail] >= 0
    rows.add(cons_row[head[into]], ids[into], 1.0)
    rows.add(cons_row[tail[outof]], ids[outof], -1.0)
    rows.add(once_row[head[into]], ids[into], 1.0)
