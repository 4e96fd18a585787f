r"""The two-objective MILP of Problem 1 (the paper's Eq. 13) as solver-neutral data.

Sets and data
    :math:`V` vertical and :math:`H` horizontal correction points, start :math:`A`, end
    :math:`B`; :math:`E` the candidate arcs (:mod:`uavplan.model.arcs`) with lengths
    :math:`d_{ij}`; error growth :math:`\delta`; limits :math:`(\bar v_j, \bar h_j)` =
    :math:`(\alpha_1, \alpha_2)` on :math:`V`, :math:`(\beta_1, \beta_2)` on :math:`H`,
    :math:`(\theta, \theta)` at :math:`B`.

Variables
    :math:`x_{ij} \in \{0, 1\}` for :math:`(i, j) \in E`: the leg from i to j is flown.
    :math:`p_j \in [0, \bar v_j]`, :math:`q_j \in [0, \bar h_j]` for every :math:`j \ne A`:
    vertical and horizontal error on arrival at j, before its correction. Their bounds are the
    limits of j, so the bounds *are* the correction constraints.

Objectives (Eq. 13)
    length :math:`\sum_{E} d_{ij} x_{ij}` and corrections :math:`\sum_{E, j \ne B} x_{ij}`.

Constraints
    (flow)  :math:`\sum_j x_{Aj} = 1`, :math:`\sum_i x_{iB} = 1`, and for every correction
    point :math:`\sum_i x_{ij} = \sum_k x_{jk} \le 1` (each point visited at most once).

    (errors) the error after the correction at i is 0 for the corrected component and the
    arrival error otherwise; it grows by :math:`\delta d_{ij}` along a flown arc:

    * into j from :math:`i \in V \cup \{A\}` (vertical error reset at i):
      :math:`p_j \ge \delta d_{ij} x_{ij}`;
    * from :math:`i \in H`: :math:`p_j \ge p_i + \delta d_{ij} - M^p_{ij}(1 - x_{ij})`;
    * into j from :math:`i \in H \cup \{A\}`: :math:`q_j \ge \delta d_{ij} x_{ij}`;
    * from :math:`i \in V`: :math:`q_j \ge q_i + \delta d_{ij} - M^q_{ij}(1 - x_{ij})`.

    Per-arc big-M: the row must be void when :math:`x_{ij} = 0`, i.e.
    :math:`M \ge \max p_i + \delta d_{ij} - \min p_j`. With the bounds above,
    :math:`M^p_{ij} = \beta_1 + \delta d_{ij}` (:math:`p_i \le \beta_1` at a horizontal i) and
    :math:`M^q_{ij} = \alpha_2 + \delta d_{ij}` (:math:`q_i \le \alpha_2` at a vertical i): the
    smallest valid value. Written out, the rows are
    :math:`p_j - p_i - (\beta_1 + \delta d_{ij}) x_{ij} \ge -\beta_1` and the like.

    (ε) :math:`\sum_{E, j \ne B} x_{ij} \le \varepsilon`, the last row, its upper bound set by
    the solver (the ε-constraint method on the number of corrections).

Why it is exact
    Error variables are only bounded below by the rows, so any feasible solution has
    :math:`p, q` at least the true arrival errors, which therefore respect the limits: the
    path from A is feasible. Conversely the true errors of a feasible path satisfy every row.
    Flow conservation also admits cycles detached from the path; they only add length, so no
    optimum of the length objective contains one, and the solvers read the path from A anyway.

Modelling choices
    The strict limit at B (errors < θ) is modelled as ``<= theta - STRICT_MARGIN``; the checker
    applies the strict rule to every returned path.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp

from .instance import Instance
from .kinds import Kind

STRICT_MARGIN = 1e-9
"""Units by which the strict limit at B is tightened in the MILP."""


@dataclass(frozen=True, eq=False)
class MilpData:
    """A MILP ``min c'x  s.t.  row_lower <= A x <= row_upper,  col_lower <= x <= col_upper``.

    Attributes
    ----------
    length, corrections
        The two objective vectors (m; count).
    matrix
        Constraint matrix (CSR), rows as described in the module docstring.
    integrality
        True for the binary arc columns.
    arc_tail, arc_head
        Rows (instance rows) of the tail and head of each arc column ``0 .. n_arcs - 1``.
    p_col, q_col
        Column of :math:`p_j` / :math:`q_j` per instance row (-1 for A).
    eps_row
        Index of the ε row (corrections).
    """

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
    p_col: np.ndarray
    q_col: np.ndarray
    eps_row: int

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


def build_milp(instance: Instance) -> MilpData:
    """Build the big-M MILP of the module docstring over the candidate arcs of ``instance``."""
    arcs, prm, kinds = instance.arcs, instance.params, instance.kinds
    n, m = instance.n, arcs.count
    tail, head, d = arcs.tails, arcs.heads, arcs.lengths
    start, end = instance.start, instance.end
    others = np.flatnonzero(np.arange(n) != start)
    p_col = np.full(n, -1, dtype=np.int64)
    q_col = np.full(n, -1, dtype=np.int64)
    p_col[others] = m + np.arange(others.size)
    q_col[others] = m + others.size + np.arange(others.size)
    n_cols = m + 2 * others.size

    vlim = np.zeros(n)
    hlim = np.zeros(n)
    for kind in (Kind.VERTICAL, Kind.HORIZONTAL, Kind.END):
        lv, lh = prm.limits(kind)
        if kind is Kind.END:
            lv = lh = prm.theta - STRICT_MARGIN
        vlim[kinds == kind], hlim[kinds == kind] = lv, lh
    col_lower = np.zeros(n_cols)
    col_upper = np.ones(n_cols)
    col_upper[p_col[others]] = vlim[others]
    col_upper[q_col[others]] = hlim[others]
    integrality = np.zeros(n_cols, dtype=bool)
    integrality[:m] = True

    rows_i: list[np.ndarray] = []
    rows_j: list[np.ndarray] = []
    vals: list[np.ndarray] = []
    lower: list[np.ndarray] = []
    upper: list[np.ndarray] = []
    n_rows = 0

    def add(r: np.ndarray, c: np.ndarray, v: np.ndarray) -> None:
        rows_i.append(np.asarray(r, dtype=np.int64))
        rows_j.append(np.asarray(c, dtype=np.int64))
        vals.append(np.asarray(v, dtype=float))

    arc_ids = np.arange(m)
    # flow at A and B
    add(
        np.zeros(np.count_nonzero(tail == start)),
        arc_ids[tail == start],
        np.ones(np.count_nonzero(tail == start)),
    )
    add(
        np.ones(np.count_nonzero(head == end)),
        arc_ids[head == end],
        np.ones(np.count_nonzero(head == end)),
    )
    lower += [np.ones(2)]
    upper += [np.ones(2)]
    n_rows = 2
    # conservation and at-most-once at each correction point
    corr = np.flatnonzero((kinds == Kind.VERTICAL) | (kinds == Kind.HORIZONTAL))
    cons_row = np.full(n, -1, dtype=np.int64)
    cons_row[corr] = n_rows + np.arange(corr.size)
    once_row = np.full(n, -1, dtype=np.int64)
    once_row[corr] = n_rows + corr.size + np.arange(corr.size)
    into = cons_row[head] >= 0
    outof = cons_row[tail] >= 0
    add(cons_row[head[into]], arc_ids[into], np.ones(np.count_nonzero(into)))
    add(cons_row[tail[outof]], arc_ids[outof], -np.ones(np.count_nonzero(outof)))
    add(once_row[head[into]], arc_ids[into], np.ones(np.count_nonzero(into)))
    lower += [np.zeros(corr.size), np.full(corr.size, -np.inf)]
    upper += [np.zeros(corr.size), np.ones(corr.size)]
    n_rows += 2 * corr.size
    # error propagation, one row per arc and component
    gd = prm.delta * d
    for col_of, carried, big in (
        (p_col, Kind.HORIZONTAL, prm.beta1),
        (q_col, Kind.VERTICAL, prm.alpha2),
    ):
        r = n_rows + arc_ids
        carry = kinds[tail] == carried
        add(r, col_of[head], np.ones(m))
        add(r[carry], col_of[tail[carry]], -np.ones(np.count_nonzero(carry)))
        add(r, arc_ids, np.where(carry, -(big + gd), -gd))
        lower.append(np.where(carry, -big, 0.0))
        upper.append(np.full(m, np.inf))
        n_rows += m
    # ε row: number of corrections
    eps_row = n_rows
    not_end = arc_ids[head != end]
    add(np.full(not_end.size, eps_row), not_end, np.ones(not_end.size))
    lower.append(np.array([-np.inf]))
    upper.append(np.array([np.inf]))
    n_rows += 1

    matrix = sp.csr_matrix(
        (np.concatenate(vals), (np.concatenate(rows_i), np.concatenate(rows_j))),
        shape=(n_rows, n_cols),
    )
    length = np.zeros(n_cols)
    length[:m] = d
    corrections = np.zeros(n_cols)
    corrections[not_end] = 1.0
    return MilpData(
        length=length,
        corrections=corrections,
        matrix=matrix,
        row_lower=np.concatenate(lower),
        row_upper=np.concatenate(upper),
        col_lower=col_lower,
        col_upper=col_upper,
        integrality=integrality,
        arc_tail=tail.copy(),
        arc_head=head.copy(),
        p_col=p_col,
        q_col=q_col,
        eps_row=eps_row,
    )
