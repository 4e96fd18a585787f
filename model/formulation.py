r"""The two-objective MILP of Problem 1 (the paper's Eq. 13) as solver-neutral data.

Two formulations of the same problem share the arc columns and the flow rows: ``big-m``, the
paper's model with arrival-error variables, and ``arc-flow``, a strengthened form that carries
one residual error along the flown arcs. Both are exact; :func:`build_milp` builds either, and
every backend in :mod:`uavplan.solvers.backends` solves the matrix it returns.

Sets and data
    :math:`V` vertical and :math:`H` horizontal correction points, start :math:`A`, end
    :math:`B`; :math:`E` the candidate arcs (:mod:`uavplan.model.arcs`) with lengths
    :math:`d_{ij}`; error growth :math:`\delta`; limits :math:`(\bar v_j, \bar h_j)` =
    :math:`(\alpha_1, \alpha_2)` on :math:`V`, :math:`(\beta_1, \beta_2)` on :math:`H`,
    :math:`(\theta, \theta)` at :math:`B`.

Shared part
    :math:`x_{ij} \in \{0, 1\}` for :math:`(i, j) \in E`: the leg from i to j is flown.
    Objectives (Eq. 13): length :math:`\sum_{E} d_{ij} x_{ij}` and corrections
    :math:`\sum_{E, j \ne B} x_{ij}`.
    (flow) :math:`\sum_j x_{Aj} = 1`, :math:`\sum_i x_{iB} = 1`, and for every correction
    point :math:`\sum_i x_{ij} = \sum_k x_{jk} \le 1` (each point visited at most once).
    (ε) :math:`\sum_{E, j \ne B} x_{ij} \le \varepsilon`, set by the solver (the ε-constraint
    method on the number of corrections).
    (cap) :math:`\sum_E d_{ij} x_{ij} \le \bar L`, set by the solver: an objective cutoff for
    the length, or the length cap of a lexicographic second stage.

big-m: arrival errors
    :math:`p_j \in [0, \bar v_j]`, :math:`q_j \in [0, \bar h_j]` for every :math:`j \ne A`:
    vertical and horizontal error on arrival at j, before its correction. Their bounds are the
    limits of j, so the bounds *are* the correction constraints. The error after the correction
    at i is 0 for the corrected component and the arrival error otherwise; it grows by
    :math:`\delta d_{ij}` along a flown arc:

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

    Why it is exact: error variables are only bounded below by the rows, so any feasible
    solution has :math:`p, q` at least the true arrival errors, which therefore respect the
    limits. Conversely the true errors of a feasible path satisfy every row.

big-m with a failure cap: Problem 3's all-fail flight
    With ``failure_cap`` c (:func:`build_milp`), every correction at an unreliable point i
    fails and leaves :math:`\min(e_i, c)` of the error e_i it corrects (:math:`p_i` at a
    vertical i, :math:`q_i` at a horizontal one): the flight whose feasibility is certainty
    in Problem 3 (:mod:`uavplan.model.reliability`). Per such i, a leftover
    :math:`w_i \in [0, c]` and a binary :math:`z_i` with

    * :math:`w_i \ge e_i - \bar e_i z_i` and :math:`w_i \ge c z_i` (:math:`\bar e_i` the
      limit on :math:`e_i`), so that :math:`w_i \ge \min(e_i, c)` for the better choice of
      :math:`z_i`, and any :math:`w_i` the rows allow is at least that;
    * the reset row of each arc (i, j) leaving i becomes a carry row from :math:`w_i`:
      :math:`p_j \ge w_i + \delta d_{ij} - (c + \delta d_{ij})(1 - x_{ij})` at a vertical
      i (and with q at a horizontal one), void when :math:`x_{ij} = 0` since
      :math:`w_i \le c`.

    Exact for the same reason as big-m: the rows only bound errors from below, by at least
    the all-fail flight's errors (induction, min being monotone), and the true errors with
    :math:`w_i = \min(e_i, c)`, :math:`z_i = [e_i \ge c]` satisfy every row.

arc-flow: one carried residual
    After the correction at a point one error is zero, so the state leaving a point is one
    number, the *residual* :math:`r_i`: the horizontal error left after a vertical correction,
    the vertical error left after a horizontal one (:math:`r_A = 0`). Write :math:`c(i)` for
    that component (h for :math:`i \in V`, v for :math:`i \in H`). Along an arc
    :math:`(i, j)` the component :math:`c(i)` arrives at j as :math:`r_i + \delta d_{ij}`, the
    other one as :math:`\delta d_{ij}` (it was reset at i). If j corrects the other component
    (consecutive corrections alternate), j's residual is :math:`\delta d_{ij}`, fixed by the
    arc alone; if j is of the same kind as i, the residual is carried on:
    :math:`r_j = r_i + \delta d_{ij}`. A counts as being of neither kind.

    Variables :math:`y_{ij} \ge 0` for arcs leaving a correction point: the residual carried
    on the arc. Rows:

    * (capacity) :math:`y_{ij} \le \kappa_{ij} x_{ij}` with
      :math:`\kappa_{ij} = \min(\bar c_i, \bar c_j - \delta d_{ij})`, where
      :math:`\bar c_j` is j's limit on component :math:`c(i)` (:math:`\theta` less the strict
      margin at B) and :math:`\bar c_i` i's own limit on it, which bounds :math:`r_i`. This is
      the correction constraint on the carried component, and it replaces both big-M rows.
    * (residual) for every correction point j:
      :math:`\sum_k y_{jk} \ge \sum_{i:\,\mathrm{kind}(i) = \mathrm{kind}(j)}
      (y_{ij} + \delta d_{ij} x_{ij}) + \sum_{i:\,\mathrm{kind}(i) \ne \mathrm{kind}(j)}
      \delta d_{ij} x_{ij}`.
    * The reset component needs no row: :math:`\delta d_{ij} \le \bar v_j, \bar h_j` is a
      property of the arc, and arcs that break it (or whose :math:`\kappa_{ij} < 0`) get
      :math:`x_{ij} \le 0`.

    Why it is exact: on a path exactly one arc leaves each visited point and y vanishes on
    unused arcs, so the residual row says the y of the arc flown out of j is at least the
    true residual of j (by induction from A); the capacity then bounds the true carried error
    on arrival. Conversely the true residuals satisfy every row with equality. The LP
    relaxation is tighter than big-M's: a fractional :math:`x_{ij}` scales the residual it
    carries and its capacity together instead of switching a row off by a constant.

    Valid inequalities added (each holds for every path):

    * :math:`x_{ij} + x_{ji} \le 1` for every pair of opposite arcs (a path visits each point
      once, so it cannot fly both);
    * :math:`\sum_{E, j \ne B} x_{ij} \ge c_A`, with :math:`c_A` the fewest correction points
      of any arc path from A to B (breadth-first search, errors ignored);
    * :math:`\sum_E d_{ij} x_{ij} \ge \ell_A`, with :math:`\ell_A` the shortest arc-path length
      from A to B (Dijkstra, errors ignored).

Arc elimination (:meth:`MilpData.removable`)
    A path through :math:`(i, j)` is at least :math:`\ell^A_i + d_{ij} + \ell^B_j` long and
    makes at least :math:`c^A_i + [j \ne B] + c^B_j` corrections (shortest-path and
    breadth-first bounds from A and to B). Against an incumbent of length :math:`U`, or a
    correction bound ε, an arc whose bound exceeds it can be fixed to 0 without losing any path
    that beats the incumbent or respects ε.

Modelling choices
    The strict limit at B (errors < θ) is modelled as ``<= theta - STRICT_MARGIN``; the checker
    applies the strict rule to every returned path. Flow conservation also admits cycles
    detached from the path; they only add length, so no optimum of the length objective
    contains one, and the solvers read the path from A anyway.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp

from .checker import check
from .instance import Instance
from .kinds import Kind

STRICT_MARGIN = 1e-9
"""Units by which the strict limit at B is tightened in the MILP."""

FORMULATIONS = ("big-m", "arc-flow")
"""Names accepted by :func:`build_milp` (and ``uavplan solve --formulation``)."""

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
        ``"big-m"`` or ``"arc-flow"`` (see the module docstring).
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
        an arc on no A-B path.
        """
        arcs = instance.arcs
        t, h = self.arc_tail, self.arc_head
        length = arcs.distance_from_start[t] + self.arc_length + arcs.distance_to_end[h]
        corrections = (
            arcs.corrections_from_start[t] + (h != instance.end) + arcs.corrections_to_end[h]
        )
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


class _Rows:
    """Accumulates sparse rows as (row, column, value) triplets with their bounds."""

    def __init__(self) -> None:
        self.i: list[np.ndarray] = []
        self.j: list[np.ndarray] = []
        self.v: list[np.ndarray] = []
        self.lower: list[np.ndarray] = []
        self.upper: list[np.ndarray] = []
        self.count = 0

    def block(self, size: int, lower: np.ndarray | float, upper: np.ndarray | float) -> int:
        """Open ``size`` new rows with bounds; return the index of the first."""
        first = self.count
        self.lower.append(np.broadcast_to(np.asarray(lower, dtype=float), (size,)))
        self.upper.append(np.broadcast_to(np.asarray(upper, dtype=float), (size,)))
        self.count += size
        return first

    def add(self, r: np.ndarray, c: np.ndarray, v: np.ndarray | float) -> None:
        """Add entries ``A[r, c] += v``."""
        r = np.asarray(r, dtype=np.int64)
        self.i.append(r)
        self.j.append(np.asarray(c, dtype=np.int64))
        self.v.append(np.broadcast_to(np.asarray(v, dtype=float), r.shape))

    def matrix(self, n_cols: int) -> sp.csr_matrix:
        """The rows as a CSR matrix (duplicate entries summed)."""
        return sp.csr_matrix(
            (np.concatenate(self.v), (np.concatenate(self.i), np.concatenate(self.j))),
            shape=(self.count, n_cols),
        )


def _limits(instance: Instance) -> tuple[np.ndarray, np.ndarray]:
    """(vertical, horizontal) arrival limits per row, θ less the margin at B, 0 at A."""
    prm, kinds = instance.params, instance.kinds
    vlim = np.zeros(instance.n)
    hlim = np.zeros(instance.n)
    for kind in (Kind.VERTICAL, Kind.HORIZONTAL, Kind.END):
        lv, lh = prm.limits(kind)
        if kind is Kind.END:
            lv = lh = prm.theta - STRICT_MARGIN
        vlim[kinds == kind], hlim[kinds == kind] = lv, lh
    return vlim, hlim


def _flow(instance: Instance, rows: _Rows) -> None:
    """Flow at A and B, conservation and at-most-once at each correction point."""
    arcs, kinds = instance.arcs, instance.kinds
    tail, head, m = arcs.tails, arcs.heads, arcs.count
    ids = np.arange(m)
    r = rows.block(2, 1.0, 1.0)
    from_a, into_b = tail == instance.start, head == instance.end
    rows.add(np.full(from_a.sum(), r), ids[from_a], 1.0)
    rows.add(np.full(into_b.sum(), r + 1), ids[into_b], 1.0)
    corr = np.flatnonzero((kinds == Kind.VERTICAL) | (kinds == Kind.HORIZONTAL))
    cons_row = np.full(instance.n, -1, dtype=np.int64)
    cons_row[corr] = rows.block(corr.size, 0.0, 0.0) + np.arange(corr.size)
    once_row = np.full(instance.n, -1, dtype=np.int64)
    once_row[corr] = rows.block(corr.size, -np.inf, 1.0) + np.arange(corr.size)
    into, outof = cons_row[head] >= 0, cons_row[tail] >= 0
    rows.add(cons_row[head[into]], ids[into], 1.0)
    rows.add(cons_row[tail[outof]], ids[outof], -1.0)
    rows.add(once_row[head[into]], ids[into], 1.0)


def _big_m(
    instance: Instance, rows: _Rows, cap: float | None = None
) -> tuple[int, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """The big-M error rows (with ``cap``, the all-fail flight's as well); return (columns,
    p_col, q_col, column upper bounds beyond arcs, integrality beyond arcs)."""
    arcs, prm, kinds = instance.arcs, instance.params, instance.kinds
    n, m = instance.n, arcs.count
    tail, head = arcs.tails, arcs.heads
    others = np.flatnonzero(np.arange(n) != instance.start)
    p_col = np.full(n, -1, dtype=np.int64)
    q_col = np.full(n, -1, dtype=np.int64)
    p_col[others] = m + np.arange(others.size)
    q_col[others] = m + others.size + np.arange(others.size)
    vlim, hlim = _limits(instance)
    upper = [vlim[others], hlim[others]]
    n_cols = m + 2 * others.size
    # the all-fail flight: w_i >= min(arrival error i corrects, cap), with a binary z_i
    failing = np.zeros(n, dtype=bool)
    if cap is not None:
        failing = instance.unreliable & ((kinds == Kind.VERTICAL) | (kinds == Kind.HORIZONTAL))
    fail = np.flatnonzero(failing)
    w_col = np.full(n, -1, dtype=np.int64)
    w_col[fail] = n_cols + np.arange(fail.size)
    z_col = n_cols + fail.size + np.arange(fail.size)
    n_cols += 2 * fail.size
    upper += [np.full(fail.size, 0.0 if cap is None else cap), np.ones(fail.size)]
    gd = prm.delta * arcs.lengths
    ids = np.arange(m)
    for col_of, carried, big in (
        (p_col, Kind.HORIZONTAL, prm.beta1),
        (q_col, Kind.VERTICAL, prm.alpha2),
    ):
        carry = kinds[tail] == carried
        leftover = ~carry & failing[tail]
        c = 0.0 if cap is None else cap
        r = rows.block(m, np.where(carry, -big, np.where(leftover, -c, 0.0)), np.inf) + ids
        rows.add(r, col_of[head], 1.0)
        rows.add(r[carry], col_of[tail[carry]], -1.0)
        rows.add(r[leftover], w_col[tail[leftover]], -1.0)
        rows.add(r, ids, np.where(carry, -(big + gd), np.where(leftover, -(c + gd), -gd)))
    if fail.size and cap is not None:
        vertical = kinds[fail] == Kind.VERTICAL
        own = np.where(vertical, p_col[fail], q_col[fail])
        limit = np.where(vertical, prm.alpha1, prm.beta2)
        r = rows.block(fail.size, 0.0, np.inf) + np.arange(fail.size)  # w - own + M z >= 0
        rows.add(r, w_col[fail], 1.0)
        rows.add(r, own, -1.0)
        rows.add(r, z_col, limit)
        r = rows.block(fail.size, 0.0, np.inf) + np.arange(fail.size)  # w - cap z >= 0
        rows.add(r, w_col[fail], 1.0)
        rows.add(r, z_col, -cap)
    integral = np.concatenate(
        [np.zeros(2 * others.size + fail.size, dtype=bool), np.ones(fail.size, dtype=bool)]
    )
    return n_cols, p_col, q_col, np.concatenate(upper), integral


def _arc_flow(
    instance: Instance, rows: _Rows, arc_upper: np.ndarray
) -> tuple[int, np.ndarray, np.ndarray]:
    """The arc-flow rows; return (columns, y_col, column upper bounds beyond arcs).

    ``arc_upper`` (the arcs' column upper bounds) is set to 0 for structurally impossible arcs.
    """
    arcs, prm, kinds = instance.arcs, instance.params, instance.kinds
    m = arcs.count
    tail, head, d = arcs.tails, arcs.heads, arcs.lengths
    gd = prm.delta * d
    vlim, hlim = _limits(instance)
    tail_kind, head_kind = kinds[tail], kinds[head]
    from_v, from_h = tail_kind == Kind.VERTICAL, tail_kind == Kind.HORIZONTAL
    # reset component: must fit j's limit on it by the arc alone
    reset_limit = np.where(from_v, vlim[head], np.where(from_h, hlim[head], 0.0))
    other_limit = np.where(from_v, hlim[head], np.where(from_h, vlim[head], 0.0))
    start_ok = (tail != instance.start) | (gd <= np.minimum(vlim[head], hlim[head]))
    # carried component c(i): its limit at j, and i's own limit on it
    own = np.where(from_v, hlim[tail], np.where(from_h, vlim[tail], 0.0))
    kappa = np.minimum(own, other_limit - gd)
    carries = from_v | from_h
    bad = (carries & ((gd > reset_limit) | (kappa < 0.0))) | ~start_ok
    arc_upper[bad] = 0.0
    kappa = np.maximum(kappa, 0.0)

    y_arcs = np.flatnonzero(carries)
    y_col = np.full(m, -1, dtype=np.int64)
    y_col[y_arcs] = m + np.arange(y_arcs.size)
    n_cols = m + y_arcs.size
    # capacity: y_ij - kappa_ij x_ij <= 0
    r = rows.block(y_arcs.size, -np.inf, 0.0) + np.arange(y_arcs.size)
    rows.add(r, y_col[y_arcs], 1.0)
    rows.add(r, y_arcs, -kappa[y_arcs])
    # residual at each correction point j: out - same-kind in - delta d x >= 0
    corr = np.flatnonzero((kinds == Kind.VERTICAL) | (kinds == Kind.HORIZONTAL))
    res_row = np.full(instance.n, -1, dtype=np.int64)
    res_row[corr] = rows.block(corr.size, 0.0, np.inf) + np.arange(corr.size)
    rows.add(res_row[tail[y_arcs]], y_col[y_arcs], 1.0)
    same = carries & (tail_kind == head_kind)
    rows.add(res_row[head[same]], y_col[same], -1.0)
    into = res_row[head] >= 0
    rows.add(res_row[head[into]], np.flatnonzero(into), -gd[into])
    # valid inequality: x_ij + x_ji <= 1 for opposite arcs
    key = tail * instance.n + head
    rev = head * instance.n + tail
    order = np.argsort(key)
    pos = np.minimum(np.searchsorted(key[order], rev), max(m - 1, 0))
    has_rev = (key[order][pos] == rev) & (tail < head) if m else np.zeros(0, dtype=bool)
    first = np.flatnonzero(has_rev)
    second = order[pos[first]]
    r = rows.block(first.size, -np.inf, 1.0) + np.arange(first.size)
    rows.add(r, first, 1.0)
    rows.add(r, second, 1.0)
    return n_cols, y_col, kappa[y_arcs]


def build_milp(
    instance: Instance, formulation: str = "big-m", failure_cap: float | None = None
) -> MilpData:
    """Build the MILP of the module docstring over the candidate arcs of ``instance``.

    Parameters
    ----------
    instance
        The instance.
    formulation
        ``"big-m"`` (the paper's model with arrival errors) or ``"arc-flow"`` (strengthened).
    failure_cap
        Model the all-fail flight of Problem 3 (big-m only; module docstring).

    Raises
    ------
    ValueError
        For an unknown formulation, or a failure cap with arc-flow.
    """
    if formulation not in FORMULATIONS:
        raise ValueError(
            f"unknown formulation {formulation!r} (expected one of {', '.join(FORMULATIONS)})"
        )
    if failure_cap is not None and formulation != "big-m":
        raise ValueError("the all-fail flight (a failure cap) is modelled by big-m only")
    arcs = instance.arcs
    m = arcs.count
    rows = _Rows()
    _flow(instance, rows)
    arc_upper = np.ones(m)
    none = np.full(instance.n, -1, dtype=np.int64)
    extra_integral = None
    if formulation == "big-m":
        n_cols, p_col, q_col, extra_upper, extra_integral = _big_m(instance, rows, failure_cap)
        y_col = np.full(m, -1, dtype=np.int64)
        eps_lower, len_lower = -np.inf, -np.inf
    else:
        n_cols, y_col, extra_upper = _arc_flow(instance, rows, arc_upper)
        p_col, q_col = none, none.copy()
        eps_lower = float(arcs.corrections_to_end[instance.start])
        len_lower = float(arcs.distance_to_end[instance.start])
    ids = np.arange(m)
    not_end = ids[arcs.heads != instance.end]
    eps_row = rows.block(1, eps_lower if math.isfinite(eps_lower) else -np.inf, np.inf)
    rows.add(np.full(not_end.size, eps_row), not_end, 1.0)
    length_row = rows.block(1, len_lower if math.isfinite(len_lower) else -np.inf, np.inf)
    rows.add(np.full(m, length_row), ids, arcs.lengths)

    length = np.zeros(n_cols)
    length[:m] = arcs.lengths
    corrections = np.zeros(n_cols)
    corrections[not_end] = 1.0
    integrality = np.zeros(n_cols, dtype=bool)
    integrality[:m] = True
    if extra_integral is not None:
        integrality[m:] = extra_integral
    return MilpData(
        formulation=formulation,
        length=length,
        corrections=corrections,
        matrix=rows.matrix(n_cols),
        row_lower=np.concatenate(rows.lower),
        row_upper=np.concatenate(rows.upper),
        col_lower=np.zeros(n_cols),
        col_upper=np.concatenate([arc_upper, extra_upper]),
        integrality=integrality,
        arc_tail=arcs.tails.copy(),
        arc_head=arcs.heads.copy(),
        arc_length=arcs.lengths.copy(),
        p_col=p_col,
        q_col=q_col,
        y_col=y_col,
        eps_row=eps_row,
        length_row=length_row,
    )
