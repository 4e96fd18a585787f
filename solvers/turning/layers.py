r"""The layered enumeration of Problem 2's label route (:mod:`uavplan.solvers.turning.labels`).

A label is a partial sequence from A to a point m: its flown length L under turning, its
errors after the correction at m, its exit heading and the points it visited. Layers are made
in increasing corrections k: every label of layer k is extended along every candidate arc at
once, each leg flown on arrays by :mod:`uavplan.model.turning_flight` (the checker's arithmetic
bit for bit) and each arrival decided by the error rule. :class:`Enumeration` applies the
cheap chord bound before a leg is flown and the sharper cost-to-go bound after; the bounds and
why they are exact are in :mod:`uavplan.solvers.turning.labels`.

The arcs are those of the relaxation (:func:`~uavplan.solvers.turning.zones.relaxation_of`):
with no-fly zones under the geometric model they include the arcs whose chords enter a zone,
and every leg that survives the bounds, into a correction point or into B, is then kept only
if what is flown enters no zone (:class:`~uavplan.solvers.turning.zones.FlownZones`, the
checker's test). Without zones nothing of this runs.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

from ...model import Instance, Turning
from ...model.turning import least_excess
from ...model.turning_flight import fly_legs
from ..labels.budget_cost_to_go import BudgetCostToGo
from ..labels.known_paths import KnownPaths, Point
from ..labels.layers import CHUNK_ARCS
from ..status import Stop
from ..tolerance import BOUND_TOL
from .front import Relaxation, TurningStats
from .zones import relaxation_of, zone_test

ToGo = Callable[[np.ndarray, np.ndarray], np.ndarray]
"""A cost to go: its value at each (point, residual) pair."""


class Flight:
    """What the layers need: limits per point, bounds, the arcs of the relaxation, the zone
    test of the legs flown over them (``None``: none can enter a zone), and the turning model
    on arrays."""

    def __init__(self, instance: Instance, turning: Turning) -> None:
        arcs, n = relaxation_of(instance, turning).arcs, instance.n
        self.instance, self.turning, self.rule = instance, turning, instance.rule
        self.arcs = arcs
        self.zones = zone_test(instance, turning, arcs)
        self.vlim, self.hlim = self.rule.v_limit, self.rule.h_limit
        self.needed = np.asarray(arcs.corrections_to_end)
        self.lb = np.asarray(arcs.distance_to_end)
        self.excess = least_excess(turning)
        if self.excess:  # every leg after point m is flown from a set heading: each adds it
            self.lb = self.lb + (self.needed + 1.0) * self.excess
        self.cost_to_go: ToGo | None = None
        self.corrections_to_go: ToGo | None = None
        self.budget_to_go: BudgetCostToGo | None = None
        self.has_end = np.zeros(n, dtype=bool)
        into_end = np.flatnonzero(arcs.heads == instance.end)
        self.has_end[arcs.tails[into_end]] = True
        self.end_arc = np.full(n, -1, dtype=np.int64)
        self.end_arc[arcs.tails[into_end]] = into_end
        self.start_heading = np.zeros(3) if turning.heading is None else np.array(turning.heading)

    def legs(
        self, tails: np.ndarray, heading: np.ndarray, heads: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Fly legs from ``tails`` on ``heading`` to ``heads``: flown lengths, exit headings,
        and whether each can be flown."""
        coords = self.instance.coords
        out = fly_legs(self.turning, coords[tails], heading, coords[heads])
        return out.length, out.heading, out.flyable

    def rows(self, rows: Sequence[int]) -> tuple[bool, float]:
        """Fly a row sequence, A to B: ``(feasible, flown length)``.

        A fast test for seeding upper bounds; every path reported still goes through the
        checker.
        """
        rule, zones = self.rule, self.zones
        heading = self.start_heading[None, :]
        v = h = total = 0.0
        for a, b in zip(rows, rows[1:]):
            if zones is not None and zones.leg_blocked(a, heading[0], b):
                return False, math.inf
            d, heading, flyable = self.legs(np.array([a]), heading, np.array([b]))
            if not flyable[0]:
                return False, math.inf
            step = float(d[0])
            total += step
            v, h = rule.grow(v, step), rule.grow(h, step)
            if not rule.allows_one(b, v, h):
                return False, total
            if b == self.instance.end:
                return True, total
            v, h = rule.correct_one(b, v, h)
        return False, total


@dataclass
class Layer:
    node: np.ndarray
    L: np.ndarray
    v: np.ndarray
    h: np.ndarray
    heading: np.ndarray
    path: np.ndarray  # (labels, k + 1) rows visited, A first

    def take(self, idx: np.ndarray) -> Layer:
        return Layer(
            self.node[idx], self.L[idx], self.v[idx], self.h[idx], self.heading[idx],
            self.path[idx],
        )  # fmt: skip


@dataclass
class Limits:
    """What one enumeration may do: corrections, labels kept per layer (a beam), time, labels."""

    max_corrections: int | None
    beam: int | None
    deadline: float
    max_labels: float


class Enumeration:
    """One layered enumeration in progress."""

    def __init__(
        self,
        flight: Flight,
        known: KnownPaths,
        relaxed: Relaxation,
        limits: Limits,
        stats: TurningStats,
    ) -> None:
        self.flight, self.known, self.relaxed, self.limits = flight, known, relaxed, limits
        self.stats = stats
        self.arrivals: list[Point] = []
        start = flight.instance.start
        self.layer = Layer(
            np.array([start]), np.zeros(1), np.zeros(1), np.zeros(1),
            flight.start_heading[None, :].copy(), np.array([[start]], dtype=np.int32),
        )  # fmt: skip

    @property
    def exact(self) -> bool:
        return self.limits.beam is None

    def run(self) -> tuple[Stop, str | None]:
        """Enumerate layer after layer; return how it ended, and why if it stopped early."""
        k = 0
        while self.layer.node.size:
            if self.exact:
                self.stats.layers += 1
            if time.perf_counter() > self.limits.deadline:
                return Stop.TIME_LIMIT, "time limit reached"
            self.arrive(k)
            if self.limits.max_corrections is not None and k >= self.limits.max_corrections:
                return Stop.COMPLETE, None
            if not self.next_layer(k):
                return Stop.TIME_LIMIT, "time limit reached"
            if self.exact:
                self.stats.labels += int(self.layer.node.size)
                if self.stats.labels > self.limits.max_labels:
                    return Stop.WORK_LIMIT, f"more than {int(self.limits.max_labels)} labels"
            k += 1
        return Stop.COMPLETE, None

    def arrive(self, k: int) -> None:
        """On to B: each label with an arc to B closes a sequence; keep the best arrival."""
        flight, layer, rule = self.flight, self.layer, self.flight.rule
        to_end = np.flatnonzero(flight.has_end[layer.node])
        if self.exact:
            while len(self.stats.sequences) <= k:
                self.stats.sequences.append(0)
            self.stats.sequences[k] += int(to_end.size)
        if not to_end.size:
            return
        end = flight.instance.end
        d, _, flyable = flight.legs(
            layer.node[to_end], layer.heading[to_end], np.full(to_end.size, end)
        )
        v, h = rule.grow(layer.v[to_end], d), rule.grow(layer.h[to_end], d)
        ok = flyable & rule.at_end(v, h)
        if flight.zones is not None and ok.any():
            ok = self.clear(ok, flight.end_arc[layer.node[to_end]], to_end, d, end)
        if ok.any():
            arrive = layer.L[to_end] + d
            i = int(np.flatnonzero(ok)[np.argmin(arrive[ok])])
            if arrive[i] < self.known(k):
                rows = layer.path[to_end[i]].tolist() + [end]
                self.arrivals.append((k, float(arrive[i]), rows))
                self.known.add(k, float(arrive[i]), rows)

    def clear(
        self, keep: np.ndarray, arc: np.ndarray, src: np.ndarray, d: np.ndarray, head: object
    ) -> np.ndarray:
        """``keep`` less the legs over ``arc`` from labels ``src`` (flown ``d``) to ``head``
        that enter a zone."""
        zones, layer = self.flight.zones, self.layer
        assert zones is not None
        sel = np.flatnonzero(keep)
        heads = np.broadcast_to(np.asarray(head), src.shape)
        hit = zones.blocked(
            arc[sel], layer.node[src[sel]], layer.heading[src[sel]], heads[sel], d[sel]
        )
        out = keep.copy()
        out[sel[hit]] = False
        self.stats.zone_blocked += int(np.count_nonzero(hit))
        return out

    def next_layer(self, k: int) -> bool:
        """Make layer ``k + 1``; return False if the deadline passed."""
        arcs, layer = self.flight.arcs, self.layer
        total = np.cumsum(arcs.indptr[layer.node + 1] - arcs.indptr[layer.node])
        cuts = np.searchsorted(total, np.arange(CHUNK_ARCS, int(total[-1]), CHUNK_ARCS)) + 1
        bounds = np.unique(np.concatenate([[0], cuts, [layer.node.size]]))
        parts = []
        for a, b in zip(bounds[:-1].tolist(), bounds[1:].tolist()):
            if time.perf_counter() > self.limits.deadline:
                return False
            parts.append(self.fly(*self.screen(a, b, k), k))
        src, head, L, v, h, heading = (np.concatenate(col) for col in zip(*parts))
        path = np.concatenate([layer.path[src], head[:, None].astype(np.int32)], axis=1)
        self.layer = Layer(head, L, v, h, heading, path)
        beam, flight = self.limits.beam, self.flight
        if beam is not None and self.layer.node.size > beam:
            node = self.layer.node
            self.layer = self.layer.take(
                np.lexsort((self.layer.L + flight.lb[node], flight.needed[node]))[:beam]
            )
        return True

    def screen(
        self, a: int, b: int, k: int
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray | None]:
        """The cheap tests on the arcs of labels ``a .. b - 1``, before any leg is flown: into
        a correction point, not yet visited, within the chord bound. Returns the surviving
        ``(label, head, q, arc)`` with ``q`` the fewest corrections of a completion and ``arc``
        the arcs (only for the zone test: ``None`` without one)."""
        flight, layer, stats = self.flight, self.layer, self.stats
        instance, cap = flight.instance, self.limits.max_corrections
        arcs = flight.arcs
        node = layer.node[a:b]
        cnt = arcs.indptr[node + 1] - arcs.indptr[node]
        src = np.repeat(np.arange(a, b), cnt)
        arc = np.arange(src.size) - np.repeat(np.cumsum(cnt) - cnt - arcs.indptr[node], cnt)
        head = arcs.heads[arc]
        q = np.maximum(k + 1 + flight.needed[head], self.relaxed.fewest)
        ok = head != instance.end
        if cap is not None:
            ok &= q <= cap
        first = instance.start == node[0] and flight.turning.heading is None
        excess = 0.0 if first else flight.excess
        chord_lb = layer.L[src] + arcs.lengths[arc] + excess + flight.lb[head]
        keep = ok & (chord_lb < self.known(q) + BOUND_TOL)
        stats.bound_pruned += int(np.count_nonzero(ok)) - int(np.count_nonzero(keep))
        keep &= ~(layer.path[src] == head[:, None]).any(axis=1)
        idx = np.flatnonzero(keep)
        return src[idx], head[idx], q[idx], None if flight.zones is None else arc[idx]

    def fly(
        self, src: np.ndarray, head: np.ndarray, q: np.ndarray, arc: np.ndarray | None, k: int
    ) -> tuple[np.ndarray, ...]:
        """Fly the screened legs; return the kept ``(label, head, L, v, h, heading)``, errors
        after the corrections. A leg that enters a zone is dropped last, after every bound,
        where the fewest legs are left to test."""
        flight, layer, rule, stats = self.flight, self.layer, self.flight.rule, self.stats
        d, heading, flyable = flight.legs(layer.node[src], layer.heading[src], head)
        L = layer.L[src] + d
        v = rule.grow(layer.v[src], d)
        h = rule.grow(layer.h[src], d)
        ok = flyable & rule.at_correction(v, h, flight.vlim[head], flight.hlim[head])
        residual = rule.residual(head, v, h)
        ahead, q, ok = self.ahead(head, residual, q, ok, k)
        bound = ok & (L + ahead < self.known(q) + BOUND_TOL)
        if flight.budget_to_go is not None and bound.any():
            bound[bound] = self.budgets(head[bound], residual[bound], L[bound], ahead[bound], k)
        stats.bound_pruned += int(np.count_nonzero(ok)) - int(np.count_nonzero(bound))
        stats.limit_pruned += int(ok.size - np.count_nonzero(ok))
        if arc is not None and bound.any():
            bound = self.clear(bound, arc, src, d, head)
        idx = np.flatnonzero(bound)
        src, head, L, v, h, heading = src[idx], head[idx], L[idx], v[idx], h[idx], heading[idx]
        v, h = rule.correct(head, v, h)
        return src, head, L, v, h, heading

    def budgets(
        self, head: np.ndarray, residual: np.ndarray, L: np.ndarray, ahead: np.ndarray, k: int
    ) -> np.ndarray:
        """Whether some completion budget c could still pay for each arrival (the test of
        :mod:`.budget_cost_to_go`): ``L`` plus the budget's cost to go (and ``ahead``, every
        budget's bound) below U at ``k + 1 + c`` corrections.

        U is a step function of the budget and :math:`G_c` does not grow with c, so only the
        last c before each step needs testing: ``c = q - k - 2`` for each budget q of a known
        path (U is then U(q - 1), as for every c since the step before). The c beyond the
        last one tested are covered at once by G, every budget's bound, and U there."""
        flight, known, fewest = self.flight, self.known, self.relaxed.fewest
        table = flight.budget_to_go
        assert table is not None and flight.corrections_to_go is not None
        need = np.maximum(flight.corrections_to_go(head, residual), flight.needed[head])
        alive = np.zeros(head.size, dtype=bool)
        low = int(need.min()) if head.size else 0
        top = math.inf if table.converged else table.top
        tested = low - 1
        for q in known.corrections().tolist():
            c = q - k - 2
            if c < max(low, 0) or c > top:
                continue
            tested = c
            sel = np.flatnonzero(~alive & (need <= c))
            if not sel.size:
                continue
            togo = table(c, head[sel], residual[sel])
            if flight.excess:
                togo = togo + (need[sel] + 1.0) * flight.excess
            cap = known(max(k + 1 + c, fewest))
            alive[sel] = L[sel] + np.maximum(ahead[sel], togo) < cap + BOUND_TOL
        rest = np.flatnonzero(~alive)
        q = np.maximum(np.maximum(k + 1 + need[rest], k + 2 + tested), fewest)
        alive[rest] = L[rest] + ahead[rest] < known(q) + BOUND_TOL
        return alive

    def ahead(
        self, head: np.ndarray, residual: np.ndarray, q: np.ndarray, ok: np.ndarray, k: int
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The length still to fly from each arrival (the chord bound, sharpened by the cost
        to go), the fewest corrections of a completion, and ``ok`` less the dead ends."""
        flight, cap = self.flight, self.limits.max_corrections
        ahead = flight.lb[head]
        if flight.cost_to_go is None or flight.corrections_to_go is None:
            return ahead, q, ok
        need = np.maximum(flight.corrections_to_go(head, residual), flight.needed[head])
        togo = flight.cost_to_go(head, residual)
        if flight.excess:
            togo = togo + (np.where(ok, need, 0.0) + 1.0) * flight.excess
        ok = ok & np.isfinite(need)  # no feasible completion at all
        q = np.maximum(q, k + 1 + need)
        if cap is not None:
            ok &= q <= cap
        return np.maximum(ahead, togo), q, ok
