r"""Exact label-setting over outcome distributions for Problem 3: the maximum probability, the
(probability, corrections, length) front and the probability-1 front, under a budget.

Labels
    A label is a partial path from A to a point m (the correction at m tried): its corrections
    k, its length L, and its *outcome distribution* D, the error states (v, h) the flight can
    be in after m with their masses (a sub-probability: the mass lost on the way is gone).
    Layer k holds the labels with k corrections; layer k + 1 extends each label of layer k
    along every candidate arc by the error rule (:mod:`uavplan.model.error_rule`, the
    checker's arithmetic): states breaking the head's limits are lost, at an unreliable head
    each survivor splits into success (mass · p, the corrected error 0) and failure (mass ·
    (1 - p), the corrected error ``min(e, c)``), and identical states merge. Each label also
    tries the leg into B; the mass meeting B's limits is the path's exact probability.

Exact masses
    With p = a/b in lowest terms, every mass of a layer-k label is an integer over b**k (a
    reliable correction multiplies by b/b, a success by a/b, a failure by (b - a)/b), so a
    label carries integer numerators and every comparison is exact integer arithmetic.

Dominance (proof)
    For a continuation σ from m (the rest of a path to B) let f(s) be the probability that a
    flight in state s after m flies σ to B. f is non-increasing in s componentwise: fly s <= s'
    with the same outcomes; the same leg adds the same rounded amount to both (IEEE addition is
    monotone), a success zeroes both, a failure leaves min(e, c) <= min(e', c), so the errors
    stay ordered, and as every limit is an upper bound, the flight from s' arriving implies the
    flight from s arriving. Label X *dominates* label Y at the same point if k_X <= k_Y,
    L_X <= L_Y, X's visited critical points (below) are among Y's, and there is a transport
    t(x, y) >= 0 over their states with Σ_x t(x, y) = D_Y(y), Σ_y t(x, y) <= D_X(x) and
    t(x, y) > 0 only if x <= y componentwise. Then for every σ

    .. math:: P(X σ) = Σ_x D_X(x) f(x) >= Σ_{x, y} t(x, y) f(x) >= Σ_{x, y} t(x, y) f(y)
              = Σ_y D_Y(y) f(y) = P(Y σ),

    and Xσ has no more corrections and no greater length (float addition is monotone), so
    every value Yσ attains, Xσ attains or beats in all three objectives: Y can be dropped.
    The distributions compared are those kept after the bound below drops states: a state
    dropped from X has no completion within K - k_X >= K - k_Y corrections, so f is 0 there
    for every σ that Y may still fly, and the sums above are unchanged by leaving it out.
    :func:`covers` looks for the transport greedily -- Y's states in increasing v, each drawing
    on X's states with v_x <= v_y, the one of largest h_x <= h_y first. It is a sufficient
    test only: when it misses a transport, Y is kept, which costs time, never exactness.

Bounds (the staircase)
    C(j, r) and G(j, r) (:class:`~uavplan.solvers.labels.cost_to_go.CostToGo`) are the fewest
    corrections and the shortest length of a completion from j feasible from residual r after
    a *successful* correction; a failure leaves more error and more error never helps, so a
    state at j with residual r and k + 1 + C(j, r) > K can never arrive within the budget K and
    is dropped. Of the kept states in increasing residual, with cumulative masses c_1 < c_2 <
    ..., an extension arriving with probability above c_(i-1) brings to B some state of
    residual at least r_i, so it has at least k + 1 + C(j, r_i) corrections and length at least
    L + G(j, r_i): the steps (c_i, k_i, L_i). A child is dropped when the goal
    (:mod:`uavplan.solvers.reliability.goal`) covers every step.

Exactness
    Take a goal value and a path P attaining it. Follow P's prefixes to the first whose label
    the search does not keep. If a bound dropped it, a found point already attains or beats
    every extension; if it was dominated, the dominating label (or, dominance being
    transitive, the last of a chain, which is kept) followed by P's remaining legs attains or
    beats P, and its first unkept prefix lies further along. So every goal value is attained
    by a path the search arrives along, or by a found point.

Elementarity (decremental state-space relaxation)
    As in :mod:`uavplan.solvers.labels.setting`, a label may revisit any point except the
    *critical* ones. The relaxation's goal values bound the elementary ones; if every path it
    returns is elementary they are the answer, else the repeated points become critical and
    the search runs again (elementary points found so far prune it). Critical points only
    accumulate, so this ends.

Independence
    The branch and bound (:mod:`uavplan.solvers.reliability.outcome_search`) shares with this module
    the error rule, the Problem 1 cost to go (held with the arrays both read in
    :class:`OutcomeNetwork`), the goal's covering rule and :func:`covers` (tested on its own
    against every down-set); the search order (layers here, depth first there),
    the mass arithmetic (integers here, fractions there), the distributions' propagation, the
    bounds' code and the elementarity rounds are written apart. Every returned path goes
    through the checker, whose own exact propagation must give the same rational.
"""

from __future__ import annotations

import bisect
import math
import time
from collections.abc import Sequence
from dataclasses import dataclass, field
from fractions import Fraction

import numpy as np

from ...model import Instance, Reliability
from ..labels.cost_to_go import CostToGo
from ..status import Stop
from .goal import LENGTH_TOL, Found, Goal, SearchResult, SearchStats

MAX_LABELS = 2_000_000
"""Default limit on the labels one search expands (all rounds)."""

BEAM_WIDTH = 8
"""Labels per layer of the heuristic first pass (the likeliest, then the shortest bound)."""


@dataclass
class LabelCounts(SearchStats):
    """The search's counters: ``nodes`` are the labels expanded."""

    dominated: int = 0
    rounds: int = 0
    critical: list[int] = field(default_factory=list)


@dataclass
class _Label:
    """A partial path: rows, corrections, length, critical points visited (bit mask), and its
    states after the last correction (sorted by (v, h)) with integer masses over b**k."""

    rows: tuple[int, ...]
    k: int
    L: float
    mask: int
    v: np.ndarray
    h: np.ndarray
    nums: list[int]
    total: int
    stairs: tuple[tuple[Fraction, int, float], ...]


def covers(
    x: tuple[list[float], list[float], list[int]], y: tuple[list[float], list[float], list[int]]
) -> bool:
    """Whether a transport moves all of y's mass onto x's at componentwise smaller or equal
    states (module docstring, Dominance), found greedily; masses are integers on one scale.

    ``x`` and ``y`` are ``(v, h, mass)`` lists, each sorted by ``(v, h)``.
    """
    xv, xh, xm = x
    yv, yh, ym = y
    left = list(xm)
    hs: list[float] = []  # h of X's available states, sorted, with their indices
    idx: list[int] = []
    nx, i = len(xv), 0
    for v, h, need in zip(yv, yh, ym):
        while i < nx and xv[i] <= v:
            at = bisect.bisect_right(hs, xh[i])
            hs.insert(at, xh[i])
            idx.insert(at, i)
            i += 1
        at = bisect.bisect_right(hs, h) - 1
        while need > 0:
            if at < 0:
                return False
            a = idx[at]
            take = min(need, left[a])
            need -= take
            left[a] -= take
            if not left[a]:
                del hs[at], idx[at]
                at -= 1
    return True


class OutcomeNetwork:
    """The arrays and bounds an outcome search reads, built once per instance: this module's
    and the branch and bound's (:mod:`.outcome_search`)."""

    def __init__(self, instance: Instance, reliability: Reliability) -> None:
        arcs, rule = instance.arcs, instance.rule
        self.instance, self.rule = instance, rule
        self.indptr, self.heads, self.lengths = arcs.indptr, arcs.heads, arcs.lengths
        self.vertical = rule.vertical
        self.vlim, self.hlim = rule.v_limit, rule.h_limit
        self.end = instance.end
        self.chancy = (instance.unreliable & reliability.can_fail).tolist()
        self.p = reliability.exact_success
        self.a, self.b = self.p.numerator, self.p.denominator
        self.cap = reliability.cap
        self.C = CostToGo(instance, corrections=True)
        self.G = CostToGo(instance)


def outcome_labels(
    instance: Instance,
    reliability: Reliability,
    budget: int | None,
    *,
    goal: str = "lexicographic",
    floor: Fraction = Fraction(0),
    incumbents: Sequence[Found] = (),
    time_limit: float | None = None,
    max_labels: int = MAX_LABELS,
    beam: int | None = BEAM_WIDTH,
) -> SearchResult:
    """Label-setting over outcome distributions (module docstring).

    Parameters
    ----------
    instance, reliability
        The instance and its correction model.
    budget
        The most corrections a path may make (``None``: no limit).
    goal
        ``"lexicographic"`` or ``"front"`` (:mod:`uavplan.solvers.reliability.goal`).
    floor
        Only paths with at least this probability count (``1``: the probability-1 front).
    incumbents
        Known arrivals with their exact probabilities (elementary, checked): they only prune.
    time_limit, max_labels
        Limits; when one stops the search the result is not ``complete``.
    beam
        Labels per layer of the first, heuristic pass whose elementary arrivals prune the
        exact search (``None``: no such pass).
    """
    began = time.perf_counter()
    deadline = began + (math.inf if time_limit is None else time_limit)
    net = OutcomeNetwork(instance, reliability)
    budget = instance.n if budget is None else budget
    known = [f for f in incumbents if f.corrections <= budget]
    stats = LabelCounts()
    critical: dict[int, int] = {}
    if beam:
        dive = Goal(goal, known, floor)
        _Round(net, budget, dive, critical, deadline, max_labels, LabelCounts(), beam).search()
        known = known + [f for f in dive.points if len(set(f.rows)) == len(f.rows)]
    while True:
        stats.rounds += 1
        target = Goal(goal, known, floor)
        run = _Round(net, budget, target, critical, deadline, max_labels, stats)
        stop = run.search()
        elementary = [f for f in target.points if len(set(f.rows)) == len(f.rows)]
        if stop is not Stop.COMPLETE:
            stats.seconds = time.perf_counter() - began
            # The round's own best, elementary or not, bounds what its pruning may have cut.
            bound = max(target.best_probability(), run.open_bound)
            reason = "time limit reached" if stop is Stop.TIME_LIMIT else "label limit reached"
            kept = Goal(goal, known + elementary, floor).points
            return SearchResult(kept, stop, bound, stats, reason)
        repeated = sorted({r for f in target.points for r in f.rows if f.rows.count(r) > 1})
        if not repeated:
            stats.seconds = time.perf_counter() - began
            stats.critical = [int(instance.ids[r]) for r in critical]
            return SearchResult(target.points, Stop.COMPLETE, target.best_probability(), stats)
        for r in repeated:
            critical.setdefault(r, len(critical))
        known = known + elementary


class _Round:
    """One layered search of the relaxation with the given critical points."""

    def __init__(
        self,
        net: OutcomeNetwork,
        budget: int,
        target: Goal,
        critical: dict[int, int],
        deadline: float,
        max_labels: int,
        stats: LabelCounts,
        beam: int | None = None,
    ) -> None:
        self.net, self.budget, self.target, self.beam = net, budget, target, beam
        self.bit = np.zeros(net.instance.n, dtype=object)
        for row, b in critical.items():
            self.bit[row] = 1 << b
        self.critical = np.zeros(net.instance.n, dtype=bool)
        self.critical[list(critical)] = True
        self.deadline, self.max_labels, self.stats = deadline, max_labels, stats
        self.kept: dict[int, list[_Label]] = {}
        self.open_bound = Fraction(0)

    def search(self) -> Stop:
        net = self.net
        start = net.instance.start
        root = _Label(
            (start,), 0, 0.0, int(self.bit[start]), np.zeros(1), np.zeros(1), [1], 1,
            ((Fraction(1), 0, 0.0),),
        )  # fmt: skip
        layer = [root]
        while layer:
            children: list[_Label] = []
            for i, label in enumerate(layer):
                if time.perf_counter() > self.deadline or self.stats.nodes > self.max_labels:
                    rest = layer[i:] + children
                    self.open_bound = max(
                        (Fraction(c.total, net.b**c.k) for c in rest), default=Fraction(0)
                    )
                    return (
                        Stop.TIME_LIMIT
                        if self.stats.nodes <= self.max_labels
                        else (Stop.WORK_LIMIT)
                    )
                if self.target.prunes_all(label.stairs):
                    self.stats.pruned += 1
                    continue
                self.stats.nodes += 1
                children.extend(self._expand(label))
            layer = self._survivors(children)
            if self.beam is not None and len(layer) > self.beam:
                layer.sort(key=lambda c: (-Fraction(c.total, net.b**c.k), c.stairs[-1][2]))
                del layer[self.beam :]
        return Stop.COMPLETE

    def _survivors(self, children: list[_Label]) -> list[_Label]:
        """The children no kept label dominates, each kept at its point."""
        children.sort(key=lambda c: (c.rows[-1], c.L, -c.total))
        out = []
        b = self.net.b
        for c in children:
            kept = self.kept.setdefault(c.rows[-1], [])
            yv, yh = c.v.tolist(), c.h.tolist()
            dominated = False
            for x in kept:
                if x.L > c.L or x.k > c.k or x.mask & ~c.mask:
                    continue
                scale = b ** (c.k - x.k)
                if x.total * scale < c.total:
                    continue
                if covers(
                    (x.v.tolist(), x.h.tolist(), [m * scale for m in x.nums]), (yv, yh, c.nums)
                ):
                    dominated = True
                    break
            if dominated:
                self.stats.dominated += 1
                continue
            kept.append(c)
            out.append(c)
        return out

    def _expand(self, label: _Label) -> list[_Label]:
        """Offer the label's arrival at B; return its children that no bound drops."""
        net, rule, target = self.net, self.net.rule, self.target
        m = label.rows[-1]
        s = slice(int(net.indptr[m]), int(net.indptr[m + 1]))
        j, d = net.heads[s], net.lengths[s]
        V = rule.grow(label.v[None, :], d[:, None])
        H = rule.grow(label.h[None, :], d[:, None])
        into_end = j == net.end
        scale = net.b**label.k
        if into_end.any():
            e = int(np.flatnonzero(into_end)[0])
            arrive = rule.at_end(V[e], H[e])
            num = sum(label.nums[a] for a in np.flatnonzero(arrive).tolist())
            if num:
                p = Fraction(num, scale)
                found = Found(p, label.k, label.L + float(d[e]), label.rows + (net.end,))
                self.stats.arrivals += 1
                if not target.prunes(p, found.corrections, found.length + LENGTH_TOL):
                    target.offer(found)
        if label.k >= self.budget:
            return []
        allowed = ~into_end
        if self.critical.any():
            allowed &= ~np.array(
                [bool(self.critical[q]) and bool(label.mask & int(self.bit[q])) for q in j]
            )
        ok = allowed[:, None] & rule.at_correction(V, H, net.vlim[j][:, None], net.hlim[j][:, None])
        R = rule.residual(j[:, None], V, H)
        need = net.C(np.broadcast_to(j[:, None], R.shape).ravel(), R.ravel()).reshape(R.shape)
        ok &= label.k + 1 + need <= self.budget
        weights = np.array([n / scale for n in label.nums])
        screen = target.screen()
        candidates = np.flatnonzero((ok * weights[None, :]).sum(axis=1) > screen)
        out: list[_Label] = []
        if not candidates.size:
            return out
        okc = ok[candidates]
        Rc = np.where(okc, R[candidates], 0.0)
        length_to_go = net.G(
            np.broadcast_to(j[candidates][:, None], Rc.shape).ravel(), Rc.ravel()
        ).reshape(Rc.shape)
        ranks = np.argsort(np.where(okc, Rc, np.inf), axis=1, kind="stable")
        for row, c in enumerate(candidates.tolist()):
            keep = np.flatnonzero(okc[row])
            jc = int(j[c])
            L_new = label.L + float(d[c])
            order = ranks[row, : keep.size]
            stairs = _stairs(
                [label.nums[a] for a in order.tolist()],
                scale,
                (label.k + 1 + need[c, order]).tolist(),
                (L_new + length_to_go[row, order]).tolist(),
            )
            if target.prunes_all(stairs):
                self.stats.pruned += 1
                continue
            out.append(self._child(label, jc, V[c, keep], H[c, keep], keep, L_new, stairs))
        return out

    def _child(
        self,
        label: _Label,
        j: int,
        v: np.ndarray,
        h: np.ndarray,
        keep: np.ndarray,
        L: float,
        stairs: tuple[tuple[Fraction, int, float], ...],
    ) -> _Label:
        """The child at ``j``: the corrected error zeroed (or, on failure, capped), masses
        rescaled to the next layer, identical states merged."""
        net = self.net
        nums = [label.nums[a] for a in keep.tolist()]
        vertical = bool(net.vertical[j])
        corrected, other = (v, h) if vertical else (h, v)
        states: dict[tuple[float, float], int] = {}
        pairs: list[tuple[list[float], list[float], int]] = []
        if net.chancy[j]:
            failed = net.rule.fail(corrected, net.cap)
            zero = [0.0] * len(nums)
            pairs = [
                (zero, other.tolist(), net.a),
                (failed.tolist(), other.tolist(), net.b - net.a),
            ]
        else:
            pairs = [([0.0] * len(nums), other.tolist(), net.b)]
        for cs, os, factor in pairs:
            for ce, oe, num in zip(cs, os, nums):
                key = (ce, oe) if vertical else (oe, ce)
                states[key] = states.get(key, 0) + num * factor
        ordered = sorted(states)
        vs = np.array([s[0] for s in ordered])
        hs = np.array([s[1] for s in ordered])
        masses = [states[s] for s in ordered]
        mask = label.mask | int(self.bit[j])
        return _Label(label.rows + (j,), label.k + 1, L, mask, vs, hs, masses, sum(masses), stairs)


def _stairs(
    nums: list[int], scale: int, k: list[int], L: list[float]
) -> tuple[tuple[Fraction, int, float], ...]:
    """The staircase (module docstring) of states given in increasing residual: the mass up
    to each with its bounds; of equal consecutive bounds only the last is kept."""
    stairs: list[tuple[Fraction, int, float]] = []
    mass = 0
    for num, kk, LL in zip(nums, k, L):
        mass += num
        step = (Fraction(mass, scale), int(kk), LL)
        if stairs and stairs[-1][1:] == step[1:]:
            stairs[-1] = step
        else:
            stairs.append(step)
    return tuple(stairs)
