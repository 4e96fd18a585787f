"""The solver-neutral MILP: a matrix, its bounds, and how its columns map back to a path."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from ..checker import check
from ..instance import Instance
from ..kinds import Kind
from .rows import Label

if TYPE_CHECKING:
    import scipy.sparse as sp

CUTOFF_SLACK = (1e-9, 1e-6)
"""(relative, absolute m) slack added to a length cutoff, so that the incumbent itself stays."""


def loosen(length: float) -> float:
    """Return ``length`` (m) with :data:`CUTOFF_SLACK` added: a cutoff that keeps its path."""
    rel, tol = CUTOFF_SLACK
    return length * (1.0 + rel) + tol


@dataclass(frozen=True, eq=False)
class MilpData:
    """A MILP ``min c'x  s.t.  row_lower <= A x <= row_upper,  col_lower <= x <= col_upper``.

    Attributes
    ----------
    formulation
        ``"big-m"``, ``"arc-flow"`` or ``"arc-pair"`` (see the module docstring).
    length, corrections
        The two objective vectors (m; count).
    matrix
        Constraint matrix (CSR), rows as described in the module docstring.
    integrality
        True for the binary arc columns.
    arc_tail, arc_head, arc_length
        Rows (instance rows) of the tail and head, and the length (m), of each arc column
        ``0 .. n_arcs - 1`` (the candidate arcs, in their order).
    p_col, q_col
        big-m: column of :math:`p_j` / :math:`q_j` per instance row (-1 for A); arc-flow: all -1.
    y_col
        arc-flow: column of :math:`y_{ij}` per arc (-1 for arcs from A); big-m: all -1.
    eps_row, length_row
        Index of the ε row (corrections) and of the length row (cutoff).
    row_labels, column_labels
        What each block of rows and of columns stands for, in order (see
        :class:`~.rows.Label`; :mod:`.names` makes the names of model files from them).
    through
        arc-pair: (length, corrections) lower bounds of any path through each arc from the
        arc-pair relaxation (:mod:`.pair_bounds`), which :meth:`arc_bounds` joins to the node
        bounds; otherwise ``None``.
    """

    formulation: str
    length: np.ndarray
    corrections: np.ndarray
    matrix: sp.csr_matrix
    row_lower: np.ndarray
    row_upper: np.ndarray
    col_lower: np.ndarray
    col_upper: np.ndarray
    integrality: np.ndarray
    arc_tail: np.ndarray
    arc_head: np.ndarray
    arc_length: np.ndarray
    p_col: np.ndarray
    q_col: np.ndarray
    y_col: np.ndarray
    eps_row: int
    length_row: int
    row_labels: tuple[Label, ...] = ()
    column_labels: tuple[Label, ...] = ()
    through: tuple[np.ndarray, np.ndarray] | None = None

    @property
    def n_arcs(self) -> int:
        """Number of arc columns (they come first)."""
        return int(self.arc_tail.size)

    @property
    def shape(self) -> tuple[int, int]:
        """(rows, columns)."""
        return self.matrix.shape

    def path_rows(self, x: np.ndarray, start: int) -> list[int]:
        """Read the path from A out of arc values ``x`` (columns ``0 .. n_arcs - 1``)."""
        chosen = np.flatnonzero(np.asarray(x[: self.n_arcs]) > 0.5)
        succ = dict(zip(self.arc_tail[chosen].tolist(), self.arc_head[chosen].tolist()))
        rows = [start]
        while rows[-1] in succ and len(rows) <= len(succ) + 1:
            rows.append(succ[rows[-1]])
        return rows

    def solution(self, instance: Instance, path: list[int] | tuple[int, ...]) -> np.ndarray:
        """Return the column vector of a feasible path (point numbers): a MIP start.

        The arcs of the path are 1; the error columns hold the path's true errors as the
        checker measures them (arrival errors for big-m, carried residuals for arc-flow).

        Raises
        ------
        ValueError
            If the path is infeasible, or uses a leg that is not a candidate arc.
        """
        report = check(instance, path)
        if not report.feasible:
            raise ValueError(f"path {list(path)} is infeasible: {report.first_violation}")
        rows = [instance.row_of(p) for p in path]
        cols = self.arc_columns(instance, rows)
        x = np.zeros(self.shape[1])
        x[cols] = 1.0
        if self.formulation == "big-m":
            for leg, head in zip(report.legs, rows[1:]):
                x[self.p_col[head]], x[self.q_col[head]] = leg.v, leg.h
        else:
            # the arc leaving rows[k] carries the residual left at rows[k] by leg k - 1
            for col, leg, here in zip(cols[1:], report.legs, rows[1:]):
                vertical = instance.kinds[here] == Kind.VERTICAL
                x[self.y_col[col]] = leg.h if vertical else leg.v
        return x

    def arc_columns(self, instance: Instance, rows: list[int]) -> np.ndarray:
        """The arc columns of the legs of a row sequence, in flight order.

        Raises
        ------
        ValueError
            If a leg is not a candidate arc.
        """
        key = self.arc_tail * instance.n + self.arc_head
        order = np.argsort(key)
        legs = np.asarray(rows[:-1], dtype=np.int64) * instance.n + np.asarray(rows[1:])
        pos = np.searchsorted(key[order], legs)
        pos = np.minimum(pos, key.size - 1)
        if key.size == 0 or np.any(key[order][pos] != legs):
            path = instance.ids_of(list(rows))
            raise ValueError(f"path {path} uses a leg that is not a candidate arc")
        return order[pos]

    def arc_bounds(self, instance: Instance) -> tuple[np.ndarray, np.ndarray]:
        r"""Lower bounds on the length (m) and on the corrections of any path through each arc.

        :math:`\ell^A_i + d_{ij} + \ell^B_j` and :math:`c^A_i + [j \ne B] + c^B_j`, from the
        shortest-path and breadth-first bounds from A and to B (errors ignored); ``inf`` for
        an arc on no A-B path. With :attr:`through` (arc-pair), the larger of those and its.
        """
        arcs = instance.arcs
        t, h = self.arc_tail, self.arc_head
        length = arcs.distance_from_start[t] + self.arc_length + arcs.distance_to_end[h]
        corrections = (
            arcs.corrections_from_start[t] + (h != instance.end) + arcs.corrections_to_end[h]
        )
        if self.through is not None:
            length = np.maximum(length, self.through[0])
            corrections = np.maximum(corrections, self.through[1])
        return length, corrections

    def removable(
        self, instance: Instance, max_length: float = math.inf, max_corrections: float = math.inf
    ) -> np.ndarray:
        """Arcs that no path of length at most ``max_length`` with at most ``max_corrections``
        corrections can use (a boolean mask over the arc columns; see the module docstring)."""
        return removable_by(self.arc_bounds(instance), max_length, max_corrections)


def removable_by(
    bounds: tuple[np.ndarray, np.ndarray], max_length: float, max_corrections: float
) -> np.ndarray:
    """The mask of :meth:`MilpData.removable`, from precomputed :meth:`MilpData.arc_bounds`."""
    length, corrections = bounds
    out = np.zeros(length.size, dtype=bool)
    if math.isfinite(max_length):
        out |= length > loosen(max_length)
    if math.isfinite(max_corrections):
        out |= corrections > max_corrections + 0.5
    return out
