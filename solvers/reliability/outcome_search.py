r"""Exact branch and bound over paths for Problem 3: maximum success probability, and the
complete (probability, corrections, length) front, under a correction budget.

Partial paths
    A node is a partial path from A to a point m (the correction at m tried), with its
    corrections k, its length L, and its *outcome distribution*: the error states (v, h) the
    flight can be in after m, each with its probability mass (the states of
    :mod:`uavplan.model.reliability`, propagated here by separate numpy code). Masses are held
    twice: as floats, to screen all out-arcs at once, and as exact rationals
    (:class:`fractions.Fraction`), which decide every comparison; no tolerance enters a
    decision.

Bounds (backward, exact Problem 1 cost to go)
    :class:`~uavplan.solvers.labels.cost_to_go.CostToGo` gives C(j, r), the fewest corrections of
    any error-feasible completion from j with residual r after a *successful* correction, and
    G(j, r), the shortest such completion. A failed correction leaves more error, and more
    error never helps (monotonicity, :mod:`uavplan.model.reliability`), so a state at j with
    residual r (the error j does not correct) has no completion within the budget K if
    ``k + 1 + C(j, r) > K``, whatever the later outcomes: such states are dropped from the
    node (they can never arrive), and the node's surviving mass is an upper bound on the
    probability of every extension within the budget (masses are only ever lost).

    The staircase. Take the kept states in increasing residual r_1 <= r_2 <= ..., with masses
    summing to c_1 < c_2 < ... An extension that arrives with probability p > c_(i-1) brings
    to B a set of states of mass p, so one of them has residual at least r_i; the extension
    is feasible from that state, hence has at least ``k_i = k + 1 + C(j, r_i)`` corrections
    and length at least ``L_i = L + d + G(j, r_i)`` (C and G grow with r). So every
    extension with probability in (c_(i-1), c_i] has at least k_i corrections and length at
    least L_i: the node carries the steps (c_i, k_i, L_i). The first step is the
    all-success outcome's bound, the last (c = the surviving mass) the all-fail outcome's.

Goals
    See :mod:`uavplan.solvers.reliability.goal`.

Dominance
    A node popped at point m is dropped when a node X expanded earlier at m dominates it:
    no more corrections, no greater length, no visited critical point (below) the node has
    not visited, and a transport of all of the node's exact mass onto X's at componentwise
    smaller or equal states (:func:`~uavplan.solvers.reliability.outcome_labels.covers`). Then X
    followed by any continuation is at least as good in all three objectives (the proof is in
    :mod:`uavplan.solvers.reliability.outcome_labels`; it holds for the distributions left after the
    budget rule above, since a state dropped from X has no completion within the budget
    either label has left). ``dominance=False`` is the plain enumeration of elementary
    paths, without it.

Elementarity (with dominance)
    A dominating node may have visited points that the dominated one's continuations use, so
    with dominance the search allows revisiting every point except A and the *critical*
    ones; if a path it returns repeats a point, that point becomes critical and the search
    runs again, the elementary points found so far as incumbents (the decremental
    state-space relaxation of :mod:`uavplan.solvers.labels.setting`). Each round's goal
    values bound the elementary ones, so a round whose paths are all elementary is exact.

Exactness
    Without dominance the search is a depth-first enumeration of all elementary paths with at
    most K corrections, cut only by the two rules above, each of which only discards
    extensions no better than a point already found. With dominance, take a goal value and a
    path P attaining it, and P's first prefix the search does not expand: a bound covers it,
    or an expanded node X dominates it and X followed by the rest of P attains the value,
    with its first unexpanded prefix further along P. So when the search runs to the end the
    incumbent (or the front) is exact. Each arrival's probability is summed from the exact
    masses, and the path then goes through the checker, whose own exact propagation must
    give the same rational.

Limits
    A time limit or a node limit stops the search early; the incumbent is then only feasible,
    and the largest probability bound among the nodes left open (and the incumbent's own) is
    a valid upper bound on the optimum.
"""

from __future__ import annotations

import math
import time
from collections.abc import Sequence
from dataclasses import dataclass
from fractions import Fraction

import numpy as np

from ...model import Instance, Reliability
from ..status import Stop
from .goal import LENGTH_TOL, SCREEN, Found, Goal, SearchResult, SearchStats
from .outcome_labels import OutcomeNetwork, covers

MAX_NODES = 5_000_000
"""Default node limit of one search."""


@dataclass
class _Node:
    """A partial path: rows, corrections, length, states after its last correction (float
    arrays and exact masses), and its optimistic bounds."""

    rows: tuple[int, ...]
    k: int
    L: float
    v: np.ndarray
    h: np.ndarray
    w: np.ndarray
    exact: list[Fraction]
    stairs: tuple[tuple[Fraction, int, float], ...]

    @property
    def p_bound(self) -> Fraction:
        """The node's surviving mass: a bound on every extension's probability."""
        return self.stairs[-1][0]


def _merge(
    v: np.ndarray, h: np.ndarray, exact: list[Fraction]
) -> tuple[np.ndarray, np.ndarray, np.ndarray, list[Fraction]]:
    """Merge identical states, adding their masses."""
    if v.size <= 1:
        return v, h, np.array([float(m) for m in exact]), exact
    states, inverse = np.unique(np.column_stack([v, h]), axis=0, return_inverse=True)
    inverse = inverse.ravel()
    merged = [Fraction(0)] * states.shape[0]
    for i, m in zip(inverse.tolist(), exact):
        merged[i] += m
    return states[:, 0].copy(), states[:, 1].copy(), np.array([float(m) for m in merged]), merged


def branch_and_bound(
    instance: Instance,
    reliability: Reliability,
    budget: int | None,
    *,
    goal: str = "lexicographic",
    floor: Fraction = Fraction(0),
    incumbents: Sequence[Found] = (),
    time_limit: float | None = None,
    max_nodes: int = MAX_NODES,
    dominance: bool = True,
) -> SearchResult:
    """Search the paths with at most ``budget`` corrections (module docstring).

    Parameters
    ----------
    instance, reliability
        The instance and its correction model.
    budget
        The most corrections a path may make (``None``: no limit).
    goal
        ``"lexicographic"`` or ``"front"``.
    floor
        Only paths with at least this probability count (``1``: the probability-1 paths).
    incumbents
        Known arrivals (exact probabilities), e.g. the Problem 1 front's paths: they only
        prune.
    time_limit, max_nodes
        Limits; when one stops the search the result is not ``complete``.
    dominance
        Drop nodes that a node expanded earlier dominates, under the elementarity
        relaxation (module docstring); off: the plain enumeration of elementary paths, kept
        as the baseline.
    """
    began = time.perf_counter()
    deadline = began + (math.inf if time_limit is None else time_limit)
    net = OutcomeNetwork(instance, reliability)
    budget = instance.n if budget is None else budget
    known = [f for f in incumbents if f.corrections <= budget]
    stats = SearchStats()
    # None: no point may be revisited (the plain enumeration); else only these.
    critical: set[int] | None = set() if dominance else None
    while True:
        target = Goal(goal, known, floor)
        search = _Search(net, budget, target, stats, critical)
        stack = search.run(deadline, max_nodes)
        elementary = [f for f in target.points if len(set(f.rows)) == len(f.rows)]
        if stack:
            stats.seconds = time.perf_counter() - began
            kept = Goal(goal, known + elementary, floor)
            # The round's own best, elementary or not, bounds what its pruning may have cut.
            bound = max(target.best_probability(), max(n.p_bound for n in stack))
            if stats.nodes > max_nodes:
                return SearchResult(
                    kept.points, Stop.WORK_LIMIT, bound, stats, f"node limit {max_nodes} reached"
                )
            return SearchResult(kept.points, Stop.TIME_LIMIT, bound, stats, "time limit reached")
        repeated = {r for f in target.points for r in f.rows if f.rows.count(r) > 1}
        if critical is None or not repeated:
            stats.seconds = time.perf_counter() - began
            return SearchResult(target.points, Stop.COMPLETE, target.best_probability(), stats)
        critical |= repeated
        known = known + elementary


class _Search:
    """One depth-first search: the stack, and the nodes expanded so far per point (for the
    dominance test) when ``critical`` is a set."""

    def __init__(
        self,
        net: OutcomeNetwork,
        budget: int,
        target: Goal,
        stats: SearchStats,
        critical: set[int] | None,
    ) -> None:
        self.net, self.budget, self.target, self.stats = net, budget, target, stats
        self.critical = critical
        self.expanded: dict[int, list[tuple[int, float, float, frozenset[int], _Masses]]] = {}

    def run(self, deadline: float, max_nodes: int) -> list[_Node]:
        """Search to the end (return ``[]``) or to a limit (return the open nodes)."""
        net, target, stats = self.net, self.target, self.stats
        root = _Node(
            (net.instance.start,), 0, 0.0, np.zeros(1), np.zeros(1), np.ones(1),
            [Fraction(1)], ((Fraction(1), 0, 0.0),),
        )  # fmt: skip
        stack = [root]
        while stack:
            node = stack.pop()
            if target.prunes_all(node.stairs):
                stats.pruned += 1
                continue
            if self.critical is not None and self._dominated(node):
                stats.pruned += 1
                continue
            stats.nodes += 1
            if stats.nodes > max_nodes or time.perf_counter() > deadline:
                stack.append(node)
                return stack
            blocked = list(node.rows) if self.critical is None else self._seen(node)
            stack.extend(_children(net, node, self.budget, target, stats, blocked))
        return []

    def _seen(self, node: _Node) -> list[int]:
        """The points a child may not visit: A and the critical points visited."""
        assert self.critical is not None
        return [node.rows[0], *(r for r in node.rows if r in self.critical)]

    def _dominated(self, node: _Node) -> bool:
        """Whether a node expanded earlier at the same point dominates ``node``; if not,
        ``node`` joins them (module docstring, Dominance)."""
        assert self.critical is not None
        seen = frozenset(r for r in node.rows if r in self.critical)
        mass = float(node.w.sum())
        here = self.expanded.setdefault(node.rows[-1], [])
        mine = _Masses(node)
        for k, L, w, crit, other in here:
            if k > node.k or L > node.L or w < mass - SCREEN or not crit <= seen:
                continue
            if other.cover(mine):
                return True
        here.append((node.k, node.L, mass, seen, mine))
        return False


class _Masses:
    """A node's states as lists and its exact masses as integers over one denominator, for
    :func:`~uavplan.solvers.reliability.outcome_labels.covers`."""

    def __init__(self, node: _Node) -> None:
        self.v, self.h = node.v.tolist(), node.h.tolist()
        self.den = math.lcm(*(m.denominator for m in node.exact))
        self.nums = [m.numerator * (self.den // m.denominator) for m in node.exact]

    def cover(self, y: _Masses) -> bool:
        """Whether all of y's mass moves onto this node's at componentwise smaller or equal
        states."""
        den = math.lcm(self.den, y.den)
        xs = (self.v, self.h, [n * (den // self.den) for n in self.nums])
        ys = (y.v, y.h, [n * (den // y.den) for n in y.nums])
        return covers(xs, ys)


class _Expansion:
    """The arcs out of one node and every state flown along each: the errors on arrival."""

    def __init__(self, net: OutcomeNetwork, node: _Node) -> None:
        m = node.rows[-1]
        s = slice(int(net.indptr[m]), int(net.indptr[m + 1]))
        self.j, self.d = net.heads[s], net.lengths[s]
        self.V = net.rule.grow(node.v[None, :], self.d[:, None])
        self.H = net.rule.grow(node.h[None, :], self.d[:, None])
        self.into_end = self.j == net.end


def _arrive(
    net: OutcomeNetwork, node: _Node, ex: _Expansion, target: Goal, stats: SearchStats
) -> None:
    """Offer the node's arrival at B (its mass that meets B's limits) to the goal."""
    if not ex.into_end.any():
        return
    i = int(np.flatnonzero(ex.into_end)[0])
    arrive = net.rule.at_end(ex.V[i], ex.H[i])
    if arrive.any():
        p = sum((node.exact[a] for a in np.flatnonzero(arrive).tolist()), Fraction(0))
        found = Found(p, node.k, node.L + float(ex.d[i]), node.rows + (net.end,))
        stats.arrivals += 1
        if p and not target.prunes(p, found.corrections, found.length + LENGTH_TOL):
            target.offer(found)


def _children(
    net: OutcomeNetwork,
    node: _Node,
    budget: int,
    target: Goal,
    stats: SearchStats,
    blocked: list[int],
) -> list[_Node]:
    """Expand ``node``: record its arrival at B and return its unpruned children, the most
    promising last (the stack pops them first)."""
    ex = _Expansion(net, node)
    _arrive(net, node, ex, target, stats)
    if node.k >= budget:
        return []
    j, rule = ex.j, net.rule
    visited = np.zeros(net.instance.n, dtype=bool)
    visited[blocked] = True
    ok = (~ex.into_end & ~visited[j])[:, None] & rule.at_correction(
        ex.V, ex.H, net.vlim[j][:, None], net.hlim[j][:, None]
    )
    R = rule.residual(j[:, None], ex.V, ex.H)  # the error the point does not correct
    need = net.C(np.broadcast_to(j[:, None], R.shape).ravel(), R.ravel()).reshape(R.shape)
    ok &= node.k + 1 + need <= budget
    candidates = np.flatnonzero((ok * node.w[None, :]).sum(axis=1) > target.screen())
    stats.pruned += int(np.count_nonzero(ok.any(axis=1))) - int(candidates.size)
    if not candidates.size:
        return []
    okc = ok[candidates]
    Rc = np.where(okc, R[candidates], np.inf)
    order = np.argsort(Rc, axis=1, kind="stable")
    jc_all = np.broadcast_to(j[candidates][:, None], Rc.shape)
    length_to_go = net.G(jc_all.ravel(), np.where(okc, Rc, 0.0).ravel()).reshape(Rc.shape)
    children = []
    for row, c in enumerate(candidates.tolist()):
        L_new = node.L + float(ex.d[c])
        stairs = _stairs(
            order[row, : int(okc[row].sum())].tolist(),
            node.exact,
            (node.k + 1 + need[c]).tolist(),
            (L_new + length_to_go[row]).tolist(),
        )
        if target.prunes_all(stairs):
            stats.pruned += 1
            continue
        children.append(_child(net, node, ex, c, ok[c], L_new, stairs))
    children.sort(key=lambda n: (n.p_bound, -n.stairs[0][1], -n.stairs[0][2]))
    return children


def _child(
    net: OutcomeNetwork,
    node: _Node,
    ex: _Expansion,
    c: int,
    ok: np.ndarray,
    L_new: float,
    stairs: tuple[tuple[Fraction, int, float], ...],
) -> _Node:
    """The child along arc ``c``: its states after the correction (split into success and
    failure at an unreliable point), merged, with their exact masses."""
    jc = int(ex.j[c])
    keep = np.flatnonzero(ok)
    v, h = ex.V[c, keep], ex.H[c, keep]
    exact = [node.exact[a] for a in keep.tolist()]
    vertical = bool(net.vertical[jc])
    corrected = v if vertical else h
    fixed = np.zeros_like(corrected)
    if net.chancy[jc]:
        failed = net.rule.fail(corrected, net.cap)
        corrected = np.concatenate([fixed, failed])
        other = np.concatenate([h, h]) if vertical else np.concatenate([v, v])
        exact = [m * net.p for m in exact] + [m * (1 - net.p) for m in exact]
    else:
        corrected, other = fixed, (h if vertical else v)
    nv, nh = (corrected, other) if vertical else (other, corrected)
    live = [i for i, m in enumerate(exact) if m]  # a success probability of 1 fails never
    if len(live) < len(exact):
        nv, nh, exact = nv[live], nh[live], [exact[i] for i in live]
    nv, nh, w, exact = _merge(nv, nh, exact)
    return _Node(node.rows + (jc,), node.k + 1, L_new, nv, nh, w, exact, stairs)


def _stairs(
    by_residual: list[int], exact: list[Fraction], k: list[float], L: list[float]
) -> tuple[tuple[Fraction, int, float], ...]:
    """The staircase of a child (module docstring): for the states in increasing residual,
    the mass up to each and the corrections and length bounds from its residual; of equal
    consecutive bounds only the last (largest mass) is kept."""
    stairs: list[tuple[Fraction, int, float]] = []
    mass = Fraction(0)
    for a in by_residual:
        mass += exact[a]
        step = (mass, int(k[a]), L[a])
        if stairs and stairs[-1][1:] == step[1:]:
            stairs[-1] = step
        else:
            stairs.append(step)
    return tuple(stairs)
