r"""The improved adaptive genetic algorithm of the paper (§3.2) and its traditional baseline.

Encoding
    The paper's chromosome is a fixed number of real-number genes, the 3-D coordinates of
    waypoints between A and B. On this problem a waypoint is only useful at a correction point,
    so each gene snaps to one, and a chromosome is the ordered sequence of correction points
    flown from A to B (A and B implied). Genes that snap to the same point, or that the flight
    would not use, drop out, so the sequence has variable length; it is exactly the paper's
    chromosome after snapping and removing repeats, and the operators below act on it directly.

Initial population (step 2)
    Correction points in the rectangle around segment AB: projection on AB within
    ``[0, |AB|]`` and distance to the line at most ``corridor · |AB|``. Each individual is a
    random forward walk from A through that rectangle: the next point is drawn among those
    further along AB and reachable with the current errors, with probability proportional to
    its progress along AB; the walk ends at B as soon as B is reachable, or when no point is.
    A walk that got stuck still ends at B and enters the population infeasible (its penalty
    ranks it low).

Cost and fitness (Eqs. 15-18, adapted)
    The optimisation term is the preference-weighted objective of Eq. 14, and the penalty adds
    the relative excess of every broken error limit (:class:`~.walk.ErrorWalk`):

    .. math::

        C = \alpha \frac{L}{|AB|} + (1 - \alpha) \frac{K}{c_A}
            + \mu \sum_{\text{broken limits}} \frac{e - \bar e}{\bar e},
        \qquad F = 1 / C

    with :math:`c_A` the fewest correction points of any arc path from A to B and
    :math:`\mu` the penalty weight. A feasible path has no penalty.

Operators
    Selection is the roulette wheel on fitness, with the ``elite`` best individuals copied
    unchanged. Crossover (probability :math:`P_r` per pair) cuts both parents at one distance
    along AB and swaps the tails. Mutation (probability :math:`P_m` per gene, as in the
    classical GA) inserts a point near the midpoint of the leg into the gene, deletes the gene,
    or swaps it for one of its neighbours in the rectangle, one of the three at random. A light
    repair then removes repeated points and drops a point whose arrival breaks a limit when
    flying past it to the next point does not; it never calls an exact solver.

Improved versus traditional
    The improved GA sets :math:`P_r` and :math:`P_m` per pair and per individual by Eqs. 19-20
    (:mod:`.adaptive`); the traditional GA uses fixed probabilities. Everything else is shared,
    so the comparison isolates the adaptive probabilities.

Problem 2
    With a :class:`~uavplan.model.turning.Turning` the cost flies every leg under the turning
    model (:meth:`~.walk.ErrorWalk.score`): the length is the flown length and the errors grow
    over it, so selection sees Problem 2's objective and limits. The random walks and the
    repair keep testing arrivals with chord legs, a cheap proxy that the cost then corrects.

The result is the best feasible individual seen in any generation, passed through the checker.
The rectangle, the cost and the operators are :class:`~.ga_problem.GaProblem`'s; this module
runs the generations.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from ..model import Instance, Turning
from ..solvers.pipeline.options import GA_GENERATIONS, GA_POPULATION, GA_PREFERENCE
from .adaptive import CROSSOVER, MUTATION, crossover_probability, mutation_probability
from .ga_problem import GaProblem, Genes
from .result import HeuristicResult

#: Fixed (crossover, mutation) probabilities of the traditional GA.
TRADITIONAL = (0.8, 0.05)
#: Default preference α, population size and number of generations (the registry's).
PREFERENCE, POPULATION, GENERATIONS = GA_PREFERENCE, GA_POPULATION, GA_GENERATIONS


@dataclass(frozen=True)
class Generation:
    """Statistics of one generation, passed to the ``on_generation`` callback."""

    generation: int
    best_fitness: float
    mean_fitness: float
    best_cost: float
    best_feasible_cost: float
    feasible_share: float
    seconds: float


def genetic_algorithm(
    instance: Instance,
    *,
    adaptive: bool = True,
    preference: float = PREFERENCE,
    population: int = POPULATION,
    generations: int = GENERATIONS,
    elite: int = 2,
    penalty: float = 10.0,
    corridor: float = 0.1,
    crossover: tuple[float, float] = CROSSOVER,
    mutation: tuple[float, float] = MUTATION,
    fixed: tuple[float, float] = TRADITIONAL,
    neighbours: int = 8,
    seed: int = 0,
    time_limit: float | None = None,
    on_generation: Callable[[Generation], None] | None = None,
    turning: Turning | None = None,
) -> HeuristicResult:
    """Run the improved adaptive GA (``adaptive=True``) or the traditional GA.

    Parameters
    ----------
    instance
        The instance.
    adaptive
        Eqs. 19-20 with ``crossover`` = (P_r1, P_r2) and ``mutation`` = (P_m1, P_m2); else the
        fixed (P_r, P_m) of ``fixed``.
    preference
        α of Eq. 14 in (0, 1): the weight of the length in the cost.
    population, generations, elite
        Population size, number of generations, individuals copied unchanged.
    penalty
        μ, the weight of the relative excess of broken limits.
    corridor
        Half-width of the rectangle around AB, as a fraction of ``|AB|``.
    neighbours
        Candidates considered by the insert and swap mutations.
    seed
        Seed of the run's :class:`numpy.random.Generator`; the same seed gives the same run.
    time_limit
        Seconds; the run stops after the first generation that ends past it.
    on_generation
        Called after every generation (the CLI drives its progress bar with it).
    turning
        Problem 2's turning settings (``None``: Problem 1).

    Returns
    -------
    HeuristicResult
        The best feasible path of the run (checked), with the per-generation history.
    """
    if not 0.0 < preference < 1.0:
        raise ValueError(f"preference must lie in (0, 1), got {preference}")
    if population < 2 or generations < 1 or not 0 <= elite < population:
        raise ValueError("need population >= 2, generations >= 1 and 0 <= elite < population")
    settings = _Settings(
        adaptive, preference, population, generations, elite, penalty, corridor,
        crossover, mutation, fixed, neighbours,
    )  # fmt: skip
    return _Evolution(instance, settings, seed, turning).run(time_limit, on_generation)


@dataclass(frozen=True)
class _Settings:
    """The options of one run, as :func:`genetic_algorithm` takes them."""

    adaptive: bool
    preference: float
    population: int
    generations: int
    elite: int
    penalty: float
    corridor: float
    crossover: tuple[float, float]
    mutation: tuple[float, float]
    fixed: tuple[float, float]
    neighbours: int


class _Evolution:
    """One run of the GA: the population, the best feasible individual seen and the history.

    The fitness of the current population and its maximum and mean are kept between scoring
    a generation and breeding the next, which reads them (Eqs. 19-20).
    """

    def __init__(
        self, instance: Instance, settings: _Settings, seed: int, turning: Turning | None
    ) -> None:
        self.began = time.perf_counter()
        self.instance, self.settings, self.seed, self.turning = instance, settings, seed, turning
        self.method = "ga" if settings.adaptive else "ga-traditional"
        self.rng = np.random.default_rng(seed)
        self.problem = GaProblem(
            instance, settings.preference, settings.penalty, settings.corridor, turning
        )
        self.population: list[Genes] = []
        self.best: tuple[float, Genes] | None = None
        self.history: list[Generation] = []
        self.fit = np.empty(0)
        self.f_max = self.f_avg = 0.0

    def options(self) -> dict:
        """The options used and the rectangle's numbers, for the result's ``stats``."""
        s, prob = self.settings, self.problem
        return {
            "preference": s.preference,
            "population": s.population,
            "generations": s.generations,
            "elite": s.elite,
            "penalty": s.penalty,
            "corridor": s.corridor,
            "probabilities": {"crossover": s.crossover, "mutation": s.mutation}
            if s.adaptive
            else {"crossover": s.fixed[0], "mutation": s.fixed[1]},
            "rectangle_points": int(prob.rect.size),
            "ab": prob.ab,
            "c_a": prob.c_a,
        }

    def run(
        self, time_limit: float | None, on_generation: Callable[[Generation], None] | None
    ) -> HeuristicResult:
        """Evolve for the set number of generations (or until ``time_limit``), then check the
        best feasible individual."""
        s, prob = self.settings, self.problem
        options = self.options()
        if prob.tree is None:
            return HeuristicResult.checked(
                self.instance, self.method, None, time.perf_counter() - self.began, 0,
                seed=self.seed, stats=options,
                reason="no correction point lies in the rectangle around AB", turning=self.turning,
            )  # fmt: skip
        self.population = [prob.repair(prob.random_walk(self.rng)) for _ in range(s.population)]
        gen = 0
        for gen in range(1, s.generations + 1):
            stat = self.score(gen)
            self.history.append(stat)
            if on_generation is not None:
                on_generation(stat)
            if gen == s.generations or (time_limit is not None and stat.seconds >= time_limit):
                break
            self.population = self.breed()
        return self.finish(gen, options)

    def score(self, gen: int) -> Generation:
        """Score the population (cost, fitness 1/cost), update the best feasible individual,
        and return generation ``gen``'s statistics."""
        pop = self.population
        scored = [self.problem.cost(g) for g in pop]
        cost = np.array([c for c, _ in scored])
        self.fit = 1.0 / cost
        for g, (c, ok) in zip(pop, scored):
            if ok and (self.best is None or c < self.best[0]):
                self.best = (c, g)
        self.f_max, self.f_avg = float(self.fit.max()), float(self.fit.mean())
        return Generation(
            gen,
            self.f_max,
            self.f_avg,
            float(cost.min()),
            self.best[0] if self.best else math.inf,
            sum(ok for _, ok in scored) / len(pop),
            time.perf_counter() - self.began,
        )

    def breed(self) -> list[Genes]:
        """The next population: the elite unchanged, then the children of roulette-wheel
        parents, in pairs."""
        s, pop, fit = self.settings, self.population, self.fit
        order = np.argsort(-fit, kind="stable")
        nxt = [pop[i] for i in order[: s.elite]]
        # One parent more than the places left, so that an odd count still fills them in pairs.
        parents = self.rng.choice(len(pop), size=s.population - s.elite + 1, p=fit / fit.sum())
        for a, b in zip(parents[0::2], parents[1::2]):
            nxt.extend(self.offspring(int(a), int(b)))
        return nxt[: s.population]

    def offspring(self, a: int, b: int) -> list[Genes]:
        """The two children of parents ``a`` and ``b`` (indices in the population): crossed
        with probability P_r, then each mutated with probability P_m per gene and repaired."""
        s, prob, rng, fit = self.settings, self.problem, self.rng, self.fit
        pa, pb = self.population[a], self.population[b]
        pr = (
            crossover_probability(max(fit[a], fit[b]), self.f_avg, self.f_max, *s.crossover)
            if s.adaptive
            else s.fixed[0]
        )
        kids = prob.crossover(pa, pb, rng) if rng.random() < pr else (pa, pb)
        return [prob.repair(prob.mutate(kid, self.pm(kid), rng, s.neighbours)) for kid in kids]

    def pm(self, kid: Genes) -> float:
        """The mutation probability of ``kid``: Eq. 20 from its fitness, or the fixed one."""
        s = self.settings
        if not s.adaptive:
            return s.fixed[1]
        fitness = 1.0 / self.problem.cost(kid)[0]
        return mutation_probability(fitness, self.f_avg, self.f_max, *s.mutation)

    def finish(self, gen: int, options: dict) -> HeuristicResult:
        """The run's result after ``gen`` generations: the best feasible individual, checked."""
        import pandas as pd  # imported on first use: a plain solve needs none

        history = pd.DataFrame([vars(r) for r in self.history])
        start, end = self.instance.start, self.instance.end
        path = None if self.best is None else [start, *self.best[1], end]
        return HeuristicResult.checked(
            self.instance,
            self.method,
            path,
            time.perf_counter() - self.began,
            gen,
            seed=self.seed,
            history=history,
            stats={**options, "evaluations": len(self.problem.cache)},
            reason=None
            if path
            else f"no individual of {gen} generations was feasible (this proves nothing)",
            turning=self.turning,
        )
