r"""Problem 3: unreliable corrections, and the exact success probability of a fixed path.

The model
    At a point flagged unreliable a correction succeeds with probability p (0.8 in the data
    sets) and then zeroes its error as usual; when it fails (probability 1 - p) the error it
    should have zeroed becomes :math:`\min(e, c)`, with c the failure cap (5 units). Outcomes at
    different points are independent. The arrival rules are those of Problem 1 and are checked
    on arrival, before the correction is tried; the route is fixed before flight, so a flight
    fails at the first arrival whose limits its errors break. A reliable point always corrects.

Distribution propagation (:func:`propagate`)
    After each arrival the flight is in one of finitely many error states (v, h), each with a
    probability mass. Flying a leg of length d moves every state to (v + δd, h + δd) -- the
    checker's arithmetic, in its order, so the doubles are the checker's. On arrival the
    states that break a limit are lost (their mass is the failing mass lost there); at an
    unreliable correction each survivor splits into a success state (mass · p) and a failure
    state (mass · (1 - p), the corrected error capped at c); identical states merge. The mass
    still flying after the arrival at B is the success probability. Masses are exact rationals
    (:class:`fractions.Fraction`, p read from its shortest decimal form, so 0.8 is 4/5), so the
    probability is exact, not rounded: 2\ :sup:`u` outcome paths for u unreliable corrections
    at most, usually far fewer states after merging.

Two independent cross-checks
    :func:`enumerate_outcomes` flies each of the 2\ :sup:`u` outcome combinations on its own and
    adds the masses of those that arrive (exact, no merging); :func:`simulate` flies N seeded
    random flights and reports the estimate with a Wilson confidence interval.

Monotonicity (used by the solvers)
    Every outcome's error state is, at every point of the path, componentwise at most the
    state of the outcome in which every unreliable correction fails: by induction over the
    legs, the same growth keeps the order, a success gives 0 <= min(e', c) and a failure
    gives min(e, c) <= min(e', c) for e <= e'. As the limits are upper bounds on the errors,
    the all-fail flight arrives whenever any outcome does, and the all-success flight (the
    Problem 1 flight) arrives whenever any outcome does not fail before it. Hence a path has
    probability > 0 iff it is Problem 1 feasible, and, for p < 1 (every outcome has positive
    probability), probability 1 iff it is feasible with every unreliable correction failing.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from fractions import Fraction
from itertools import product

import numpy as np

from .instance import Instance
from .kinds import Kind
from .quoting import quote

MAX_FLIGHTS = 10**8
"""Most flights :func:`simulate` flies: about 20 s on data set 1's 9-leg path (0.18 µs per
flight), with a 99 % interval about 1e-4 wide."""

FLIGHT_BATCH = 10**6
"""Flights simulated at once (about 30 MB of arrays)."""

MAX_ENUMERATED = 20
"""Most unreliable corrections :func:`enumerate_outcomes` enumerates (2**20 combinations)."""


def _exact(value: float) -> Fraction:
    """The rational a user means by a float: its shortest decimal form (0.8 -> 4/5)."""
    return Fraction(repr(float(value)))


@dataclass(frozen=True)
class Reliability:
    """Problem 3's correction model at unreliable points.

    Parameters
    ----------
    success
        Probability that a correction at an unreliable point succeeds, in (0, 1].
    cap
        On failure the error to be zeroed becomes ``min(error, cap)``; ``cap >= 0``.

    Raises
    ------
    ValueError
        If a field is out of range; the message names it.
    """

    success: float = 0.8
    cap: float = 5.0

    def __post_init__(self) -> None:
        if not (math.isfinite(self.success) and 0.0 < self.success <= 1.0):
            raise ValueError(f"field 'success': must lie in (0, 1], got {quote(self.success)}")
        if not (math.isfinite(self.cap) and self.cap >= 0.0):
            raise ValueError(f"field 'cap': must be a number >= 0, got {quote(self.cap)}")
        object.__setattr__(self, "success", float(self.success))
        object.__setattr__(self, "cap", float(self.cap))

    @property
    def exact_success(self) -> Fraction:
        """``success`` as an exact rational (its shortest decimal form)."""
        return _exact(self.success)

    @property
    def can_fail(self) -> bool:
        """Whether a failure has positive probability (``success < 1``)."""
        return self.success < 1.0

    @property
    def failure_cap(self) -> float | None:
        """The cap of the all-fail flight whose feasibility is certainty (monotonicity
        theorem), or ``None`` when corrections never fail and certainty is Problem 1."""
        return self.cap if self.can_fail else None

    def as_dict(self) -> dict[str, float]:
        """A JSON-ready mapping."""
        return {"success": self.success, "cap": self.cap}

    def describe(self) -> str:
        """One line for reports."""
        return (
            f"unreliable corrections succeed with probability {self.success:g}; "
            f"a failure leaves min(error, {self.cap:g})"
        )


def default_reliability(instance: Instance) -> Reliability:
    """The instance's own success probability and failure cap."""
    return Reliability(instance.params.success_probability, instance.params.failure_cap)


@dataclass(frozen=True)
class Arrival:
    """The distribution at one arrival of a path, as :func:`propagate` computes it.

    ``arriving`` is the probability of reaching the point still flying, ``lost`` the part of
    it that breaks the point's limits there, ``alive`` = ``arriving - lost``; ``states`` is the
    number of distinct error states after the arrival (and its correction).
    """

    point: int
    arriving: Fraction
    lost: Fraction
    states: int

    @property
    def alive(self) -> Fraction:
        return self.arriving - self.lost


def _limits(instance: Instance, kind: Kind) -> tuple[float, float]:
    prm = instance.params
    return {
        Kind.VERTICAL: (prm.alpha1, prm.alpha2),
        Kind.HORIZONTAL: (prm.beta1, prm.beta2),
        Kind.END: (prm.theta, prm.theta),
    }[kind]


def _legs(instance: Instance, ids: list[int]) -> list[tuple[int, Kind, bool, float]]:
    """Per leg: the arrival point, its kind, whether it is unreliable, the chord (m)."""
    coords = instance.coords
    out = []
    rows = [instance.row_of(p) for p in ids]
    for a, b in zip(rows, rows[1:]):
        dx = float(coords[b, 0]) - float(coords[a, 0])
        dy = float(coords[b, 1]) - float(coords[a, 1])
        dz = float(coords[b, 2]) - float(coords[a, 2])
        d = math.sqrt(dx * dx + dy * dy + dz * dz)
        out.append((int(instance.ids[b]), instance.kind(b), bool(instance.unreliable[b]), d))
    return out


def _allowed(kind: Kind, v: float, h: float, limits: tuple[float, float]) -> bool:
    if kind is Kind.END:
        return v < limits[0] and h < limits[1]
    return v <= limits[0] and h <= limits[1]


def propagate(
    instance: Instance, path: list[int] | tuple[int, ...], reliability: Reliability
) -> list[Arrival]:
    """Propagate the error-state distribution along ``path`` (point numbers, A to B).

    The path must name existing points; its other rules are the checker's business. Returns
    one :class:`Arrival` per leg; the last one's ``alive`` is the success probability.
    """
    p = reliability.exact_success
    cap, delta = reliability.cap, instance.params.delta
    states: dict[tuple[float, float], Fraction] = {(0.0, 0.0): Fraction(1)}
    arrivals = []
    for point, kind, unreliable, d in _legs(instance, [int(q) for q in path]):
        limits = _limits(instance, kind) if kind is not Kind.START else (math.inf, math.inf)
        arriving = sum(states.values(), Fraction(0))
        after: dict[tuple[float, float], Fraction] = {}
        for (v0, h0), mass in states.items():
            v, h = v0 + delta * d, h0 + delta * d
            if not _allowed(kind, v, h, limits):
                continue
            outcomes: list[tuple[tuple[float, float], Fraction]]
            if kind is Kind.VERTICAL:
                outcomes = [((0.0, h), mass)]
                if unreliable:
                    outcomes = [((0.0, h), mass * p), ((min(v, cap), h), mass * (1 - p))]
            elif kind is Kind.HORIZONTAL:
                outcomes = [((v, 0.0), mass)]
                if unreliable:
                    outcomes = [((v, 0.0), mass * p), ((v, min(h, cap)), mass * (1 - p))]
            else:
                outcomes = [((v, h), mass)]
            for state, m in outcomes:
                if m:
                    after[state] = after.get(state, Fraction(0)) + m
        states = after
        alive = sum(states.values(), Fraction(0))
        arrivals.append(Arrival(point, arriving, arriving - alive, len(states)))
    return arrivals


def success_probability(
    instance: Instance, path: list[int] | tuple[int, ...], reliability: Reliability
) -> Fraction:
    """The exact probability that a flight along ``path`` reaches B (see :func:`propagate`)."""
    arrivals = propagate(instance, path, reliability)
    return arrivals[-1].alive if arrivals else Fraction(0)


def enumerate_outcomes(
    instance: Instance, path: list[int] | tuple[int, ...], reliability: Reliability
) -> Fraction:
    """The success probability by flying every outcome combination on its own (exact).

    Independent of :func:`propagate`: no states are merged; each of the 2**u combinations of
    the u unreliable corrections is flown from A with its own errors.

    Raises
    ------
    ValueError
        If the path has more than :data:`MAX_ENUMERATED` unreliable corrections.
    """
    legs = _legs(instance, [int(q) for q in path])
    chances = [
        i
        for i, (_, kind, unrel, _) in enumerate(legs)
        if unrel and kind in (Kind.VERTICAL, Kind.HORIZONTAL)
    ]
    if len(chances) > MAX_ENUMERATED:
        raise ValueError(
            f"{len(chances)} unreliable corrections: more than {MAX_ENUMERATED} to enumerate"
        )
    p = reliability.exact_success
    delta, cap = instance.params.delta, reliability.cap
    total = Fraction(0)
    for outcome in product((True, False), repeat=len(chances)):
        succeeds = dict(zip(chances, outcome))
        mass = Fraction(1)
        for ok in outcome:
            mass *= p if ok else 1 - p
        if not mass:
            continue
        v = h = 0.0
        arrived = True
        for i, (_, kind, _, d) in enumerate(legs):
            v += delta * d
            h += delta * d
            if kind is Kind.START:
                continue
            if not _allowed(kind, v, h, _limits(instance, kind)):
                arrived = False
                break
            if kind is Kind.VERTICAL:
                v = 0.0 if succeeds.get(i, True) else min(v, cap)
            elif kind is Kind.HORIZONTAL:
                h = 0.0 if succeeds.get(i, True) else min(h, cap)
        if arrived:
            total += mass
    return total


@dataclass(frozen=True)
class Simulation:
    """A Monte Carlo estimate of a path's success probability.

    ``low`` and ``high`` bound the Wilson score interval at ``confidence``.
    """

    flights: int
    arrived: int
    seed: int
    confidence: float
    low: float
    high: float

    @property
    def estimate(self) -> float:
        return self.arrived / self.flights

    def contains(self, probability: float) -> bool:
        """Whether ``probability`` lies in the confidence interval."""
        return self.low <= probability <= self.high

    def as_dict(self) -> dict[str, float | int | list[float]]:
        return {
            "flights": self.flights,
            "arrived": self.arrived,
            "estimate": self.estimate,
            "seed": self.seed,
            "confidence": self.confidence,
            "interval": [self.low, self.high],
        }


def wilson_interval(successes: int, trials: int, confidence: float) -> tuple[float, float]:
    """The Wilson score interval for a binomial proportion."""
    from statistics import NormalDist

    z = NormalDist().inv_cdf(0.5 + confidence / 2.0)
    phat = successes / trials
    denom = 1.0 + z * z / trials
    centre = (phat + z * z / (2 * trials)) / denom
    half = z * math.sqrt(phat * (1 - phat) / trials + z * z / (4 * trials * trials)) / denom
    return max(0.0, centre - half), min(1.0, centre + half)


def simulate(
    instance: Instance,
    path: list[int] | tuple[int, ...],
    reliability: Reliability,
    flights: int,
    *,
    seed: int = 0,
    confidence: float = 0.99,
) -> Simulation:
    """Fly ``flights`` random flights along ``path`` (seeded) and count those reaching B.

    Each flight draws its own outcome at every unreliable correction; the flights advance
    together, one leg at a time, as numpy arrays, in batches of :data:`FLIGHT_BATCH` (so that
    memory stays bounded; a single batch draws exactly as an unbatched run would).

    Raises
    ------
    ValueError
        If ``flights`` is not between 1 and :data:`MAX_FLIGHTS`, or ``seed`` is negative.
    """
    if not 1 <= flights <= MAX_FLIGHTS:
        raise ValueError(f"flights must be between 1 and {MAX_FLIGHTS}, got {flights}")
    if seed < 0:
        raise ValueError(f"seed must be an integer >= 0, got {seed}")
    rng = np.random.default_rng(seed)
    legs = _legs(instance, [int(q) for q in path])
    arrived = 0
    for start in range(0, flights, FLIGHT_BATCH):
        arrived += _fly(instance, legs, reliability, min(FLIGHT_BATCH, flights - start), rng)
    low, high = wilson_interval(arrived, flights, confidence)
    return Simulation(flights, arrived, seed, confidence, low, high)


def _fly(
    instance: Instance,
    legs: list[tuple[int, Kind, bool, float]],
    reliability: Reliability,
    flights: int,
    rng: np.random.Generator,
) -> int:
    """Fly one batch of ``flights``; return how many reach B."""
    delta, cap = instance.params.delta, reliability.cap
    v = np.zeros(flights)
    h = np.zeros(flights)
    flying = np.ones(flights, dtype=bool)
    for _, kind, unreliable, d in legs:
        v = v + delta * d
        h = h + delta * d
        if kind is Kind.START:
            continue
        lv, lh = _limits(instance, kind)
        if kind is Kind.END:
            flying &= (v < lv) & (h < lh)
            continue
        flying &= (v <= lv) & (h <= lh)
        fixed = rng.random(flights) < reliability.success if unreliable else np.ones(flights, bool)
        if kind is Kind.VERTICAL:
            v = np.where(fixed, 0.0, np.minimum(v, cap))
        else:
            h = np.where(fixed, 0.0, np.minimum(h, cap))
    return int(np.count_nonzero(flying))
