r"""The two-objective MILP of Problem 1 (the paper's Eq. 13) as solver-neutral data.

Three formulations of the same problem share the arc columns and the flow rows: ``big-m``
(:mod:`.big_m`), the paper's model with arrival-error variables; ``arc-flow``
(:mod:`.arc_flow`), a strengthened form that carries one residual error along the flown arcs;
and ``arc-pair``, arc-flow with the bounds of the arc-pair relaxation (:mod:`.pair_bounds`).
All are exact; :func:`build_milp` builds any of them as a :class:`~.data.MilpData`, and every
backend in :mod:`uavplan.solvers.milp.backends` solves the matrix it returns.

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

Arc elimination (:meth:`MilpData.removable`)
    A path through :math:`(i, j)` is at least :math:`\ell^A_i + d_{ij} + \ell^B_j` long and
    makes at least :math:`c^A_i + [j \ne B] + c^B_j` corrections (shortest-path and
    breadth-first bounds from A and to B). Against an incumbent of length :math:`U`, or a
    correction bound ε, an arc whose bound exceeds it can be fixed to 0 without losing any path
    that beats the incumbent or respects ε.

arc-pair: arc-flow and the arc-pair bounds
    The rows and columns of arc-flow, strengthened by the bounds of :mod:`.pair_bounds`, each
    valid for every path the checker accepts (the proofs are there), in three parts
    (:data:`ARC_PAIR_PARTS`):

    * ``fix``: an arc on no path of the pair relaxation gets :math:`x_{ij} \le 0`;
    * ``rows``: the (ε) row's lower end is the pair relaxation's fewest corrections, the
      (cap) row's its shortest length (less :data:`~.data.CUTOFF_SLACK`);
    * ``eliminate``: the per-arc bounds of arc elimination are the larger of the node bounds
      and the pair relaxation's (:meth:`MilpData.arc_bounds`).

Modelling choices
    The limits are those of the error rule (:mod:`uavplan.model.error_rule`), each loosened by
    its MILP margin, the strict limit at B included (:func:`~.rows.relaxed_limits`): the model
    is a relaxation in which every path the checker accepts lies strictly inside, whatever the
    solver's tolerances. Its solutions go through the checker; one the checker rejects lies
    within the margin of a limit, and the drivers cut it off with a no-good row and solve on
    (:mod:`uavplan.solvers.milp.run`). Flow conservation also admits cycles detached from the
    path; they only add length, so no optimum of the length objective contains one, and the
    solvers read the path from A anyway.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from ..instance import Instance
from .arc_flow import arc_flow_rows
from .big_m import big_m_rows
from .data import CUTOFF_SLACK, MilpData, loosen, removable_by
from .pair_bounds import pair_bounds
from .rows import Rows, flow_rows

FORMULATIONS = ("big-m", "arc-flow", "arc-pair")
"""Names accepted by :func:`build_milp` (and ``uavplan solve --formulation``)."""

ARC_PAIR_PARTS = frozenset({"fix", "rows", "eliminate"})
"""The parts of the arc-pair bounds that ``arc-pair`` uses (module docstring); a benchmark may
set a subset to measure each part."""

__all__ = [
    "ARC_PAIR_PARTS",
    "CUTOFF_SLACK",
    "FORMULATIONS",
    "MilpData",
    "build_milp",
    "loosen",
    "removable_by",
]


def build_milp(
    instance: Instance, formulation: str = "big-m", failure_cap: float | None = None
) -> MilpData:
    """Build the MILP of the module docstring over the candidate arcs of ``instance``.

    Parameters
    ----------
    instance
        The instance.
    formulation
        ``"big-m"`` (the paper's model with arrival errors), ``"arc-flow"`` (strengthened) or
        ``"arc-pair"`` (arc-flow with the arc-pair bounds).
    failure_cap
        Model the all-fail flight of Problem 3 (big-m only; module docstring).

    Raises
    ------
    ValueError
        For an unknown formulation, or a failure cap with arc-flow or arc-pair.
    """
    if formulation not in FORMULATIONS:
        raise ValueError(
            f"unknown formulation {formulation!r} (expected one of {', '.join(FORMULATIONS)})"
        )
    if failure_cap is not None and formulation != "big-m":
        raise ValueError("the all-fail flight (a failure cap) is modelled by big-m only")
    arcs = instance.arcs
    m = arcs.count
    rows = Rows()
    rows.label_columns(0, "x", np.column_stack([arcs.tails, arcs.heads]))
    flow_rows(instance, rows)
    arc_upper = np.ones(m)
    part = _error_part(instance, formulation, rows, arc_upper, failure_cap)
    through = None
    if formulation == "arc-pair":
        part, through = _pair_part(instance, part, arc_upper, ARC_PAIR_PARTS)
    not_end = np.flatnonzero(arcs.heads != instance.end)
    eps_row, length_row = _budget_rows(instance, rows, not_end, part.eps_lower, part.len_lower)
    n_cols = part.n_cols
    length, corrections, integrality = _objectives(instance, n_cols, not_end, part)
    return MilpData(
        formulation=formulation,
        length=length,
        corrections=corrections,
        matrix=rows.matrix(n_cols),
        row_lower=np.concatenate(rows.lower),
        row_upper=np.concatenate(rows.upper),
        col_lower=np.zeros(n_cols),
        col_upper=np.concatenate([arc_upper, part.extra_upper]),
        integrality=integrality,
        arc_tail=arcs.tails.copy(),
        arc_head=arcs.heads.copy(),
        arc_length=arcs.lengths.copy(),
        p_col=part.p_col,
        q_col=part.q_col,
        y_col=part.y_col,
        eps_row=eps_row,
        length_row=length_row,
        row_labels=tuple(rows.labels),
        column_labels=tuple(rows.column_labels),
        through=through,
    )


def _pair_part(
    instance: Instance, part: _ErrorPart, arc_upper: np.ndarray, parts: frozenset[str]
) -> tuple[_ErrorPart, tuple[np.ndarray, np.ndarray] | None]:
    """Apply the arc-pair bounds' ``parts`` (module docstring) to arc-flow's ``part`` and
    ``arc_upper``; return the new part and the per-arc bounds for elimination (or ``None``)."""
    unknown = set(parts) - ARC_PAIR_PARTS
    if unknown:
        raise ValueError(f"unknown arc-pair parts {sorted(unknown)}")
    bounds = pair_bounds(instance)
    if "fix" in parts:
        arc_upper[~np.isfinite(bounds.corrections)] = 0.0
    if "rows" in parts:
        rel, tol = CUTOFF_SLACK
        shortest = bounds.shortest * (1.0 - rel) - tol
        part = part._replace(
            eps_lower=max(part.eps_lower, bounds.fewest),
            len_lower=max(part.len_lower, shortest),
        )
    through = (bounds.length, bounds.corrections) if "eliminate" in parts else None
    return part, through


class _ErrorPart(NamedTuple):
    """What a formulation's error rows add: its columns and the lower ends of the budgets."""

    n_cols: int
    p_col: np.ndarray
    q_col: np.ndarray
    y_col: np.ndarray
    extra_upper: np.ndarray
    extra_integral: np.ndarray | None
    eps_lower: float
    len_lower: float


def _error_part(
    instance: Instance,
    formulation: str,
    rows: Rows,
    arc_upper: np.ndarray,
    failure_cap: float | None,
) -> _ErrorPart:
    """Add the error rows of ``formulation`` to ``rows`` and describe the columns they add."""
    arcs = instance.arcs
    if formulation == "big-m":
        n_cols, p_col, q_col, extra_upper, extra_integral = big_m_rows(instance, rows, failure_cap)
        y_col = np.full(arcs.count, -1, dtype=np.int64)
        return _ErrorPart(
            n_cols, p_col, q_col, y_col, extra_upper, extra_integral, -np.inf, -np.inf
        )
    n_cols, y_col, extra_upper = arc_flow_rows(instance, rows, arc_upper)
    none = np.full(instance.n, -1, dtype=np.int64)
    eps_lower = float(arcs.corrections_to_end[instance.start])
    len_lower = float(arcs.distance_to_end[instance.start])
    return _ErrorPart(n_cols, none, none.copy(), y_col, extra_upper, None, eps_lower, len_lower)


def _budget_rows(
    instance: Instance, rows: Rows, not_end: np.ndarray, eps_lower: float, len_lower: float
) -> tuple[int, int]:
    """Add the (ε) and (cap) rows, open above for the solver to set; return their indices."""
    arcs = instance.arcs
    eps_row = rows.block(
        1, eps_lower if math.isfinite(eps_lower) else -np.inf, np.inf, "corrections"
    )
    rows.add(np.full(not_end.size, eps_row), not_end, 1.0)
    length_row = rows.block(1, len_lower if math.isfinite(len_lower) else -np.inf, np.inf, "length")
    rows.add(np.full(arcs.count, length_row), np.arange(arcs.count), arcs.lengths)
    return eps_row, length_row


def _objectives(
    instance: Instance, n_cols: int, not_end: np.ndarray, part: _ErrorPart
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The length and corrections objective vectors over all columns, and which columns are
    integral (the arcs, and any the error part makes so)."""
    arcs = instance.arcs
    m = arcs.count
    length = np.zeros(n_cols)
    length[:m] = arcs.lengths
    corrections = np.zeros(n_cols)
    corrections[not_end] = 1.0
    integrality = np.zeros(n_cols, dtype=bool)
    integrality[:m] = True
    if part.extra_integral is not None:
        integrality[m:] = part.extra_integral
    return length, corrections, integrality
