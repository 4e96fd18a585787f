"""The instance as the GA sees it: the rectangle around AB, the cost and the operators.

:mod:`.ga` states the algorithm (encoding, initial population, Eqs. 15-18, operators) and runs
the generations; :class:`GaProblem` holds what those steps read and the steps that change a
chromosome: the random forward walk of the initial population, crossover, mutation and the
light repair. A chromosome is a tuple of correction-point rows, A and B implied. Every arrival
is decided by the instance's error rule through :class:`~.walk.ErrorWalk`.
"""

from __future__ import annotations

import math

import numpy as np

from ..model import Instance, Kind, Turning
from .walk import ErrorWalk

#: A chromosome: the correction-point rows flown from A to B, in order (A and B implied).
Genes = tuple[int, ...]


class GaProblem:
    """The instance as the GA sees it: the rectangle, the error walk and the cost.

    Parameters
    ----------
    instance
        The instance.
    preference
        α of Eq. 14: the weight of the length in the cost.
    penalty
        μ, the weight of the relative excess of broken limits.
    corridor
        Half-width of the rectangle around AB, as a fraction of ``|AB|``.
    turning
        Problem 2's turning settings (``None``: Problem 1); the cost flies every leg under it.

    Attributes
    ----------
    ab, c_a
        ``|AB|`` and the fewest correction points of any arc path (at least 1), the
        normalisations of Eq. 14.
    rect
        Rows of the correction points in the rectangle around AB.
    tree
        A k-d tree on the rectangle's points, ``None`` when the rectangle is empty.
    cache
        Cost and feasibility of every chromosome scored so far.
    """

    def __init__(
        self,
        instance: Instance,
        preference: float,
        penalty: float,
        corridor: float,
        turning: Turning | None = None,
    ):
        self.instance = instance
        self.walk = ErrorWalk(instance, turning)
        self.turning = turning
        a, b = instance.coords[instance.start], instance.coords[instance.end]
        self.ab = float(np.linalg.norm(b - a))
        axis = (b - a) / self.ab
        rel = instance.coords - a
        along = rel @ axis
        off = np.linalg.norm(rel - np.outer(along, axis), axis=1)
        kinds = instance.kinds
        corrective = (kinds == Kind.VERTICAL) | (kinds == Kind.HORIZONTAL)
        inside = corrective & (along >= 0.0) & (along <= self.ab) & (off <= corridor * self.ab)
        self.rect = np.flatnonzero(inside)
        self.in_rect: list[bool] = inside.tolist()
        self.along: list[float] = along.tolist()
        from scipy.spatial import cKDTree  # on first use: the k-d tree's import is slow

        self.tree = cKDTree(instance.coords[self.rect]) if self.rect.size else None
        c_a = float(instance.arcs.corrections_to_end[instance.start])
        self.c_a = max(c_a, 1.0) if math.isfinite(c_a) else 1.0
        self.wl, self.wk = preference / self.ab, (1.0 - preference) / self.c_a
        self.penalty = penalty
        self.cache: dict[Genes, tuple[float, bool]] = {}

    def cost(self, genes: Genes) -> tuple[float, bool]:
        """Cost and feasibility of a chromosome (cached)."""
        hit = self.cache.get(genes)
        if hit is None:
            w = self.walk.score(genes)
            value = self.wl * w.length + self.wk * w.corrections + self.penalty * w.excess
            hit = self.cache[genes] = (value, w.feasible)
        return hit

    def near(self, point: np.ndarray, k: int) -> np.ndarray:
        """Rows of the ``k`` rectangle points nearest ``point``."""
        assert self.tree is not None
        k = min(k, self.rect.size)
        _, idx = self.tree.query(point, k=k)
        return self.rect[np.atleast_1d(idx)]

    def random_walk(self, rng: np.random.Generator) -> Genes:
        """One individual of the initial population: a random forward walk from A.

        The next point is drawn among the rectangle's points further along AB whose arrival
        the rule allows, with probability proportional to its progress; the walk ends as soon
        as B can be reached, or when no point can (the individual is then infeasible).
        """
        walk, arcs, in_rect = self.walk, self.instance.arcs, self.in_rect
        end = self.instance.end
        cur, v, h = self.instance.start, 0.0, 0.0
        genes: list[int] = []
        while True:
            out = arcs.out(cur)
            heads, lengths = arcs.heads[out], arcs.lengths[out]
            if end in heads.tolist():
                d = walk.leg(cur, end)
                if walk.arrive(end, walk.grow(v, d), walk.grow(h, d))[0]:
                    return tuple(genes)
            here = self.along[cur]
            options, gains, states = [], [], []
            for row, d in zip(heads.tolist(), lengths.tolist()):
                gain = self.along[row] - here
                if not in_rect[row] or gain <= 0.0:
                    continue
                ok, v2, h2 = walk.arrive(row, walk.grow(v, d), walk.grow(h, d))
                if ok:
                    options.append(row)
                    gains.append(gain)
                    states.append((v2, h2))
            if not options:
                return tuple(genes)
            weights = np.asarray(gains)
            pick = int(rng.choice(len(options), p=weights / weights.sum()))
            cur, (v, h) = options[pick], states[pick]
            genes.append(cur)

    def crossover(self, a: Genes, b: Genes, rng: np.random.Generator) -> tuple[Genes, Genes]:
        """Cut both parents at one random distance along AB and swap their tails.

        The children hold exactly the parents' genes between them.
        """
        cut = rng.uniform(0.0, self.ab)

        def split(genes: Genes) -> int:
            for i, g in enumerate(genes):
                if self.along[g] >= cut:
                    return i
            return len(genes)

        i, j = split(a), split(b)
        return a[:i] + b[j:], b[:j] + a[i:]

    def mutate(self, genes: Genes, pm: float, rng: np.random.Generator, neighbours: int) -> Genes:
        """Mutate each gene with probability ``pm``: insert a point near the midpoint of the
        leg into it, delete it, or swap it for one of its ``neighbours`` nearest rectangle
        points, one of the three at random."""
        seq = list(genes)
        # Each gene mutates with probability pm, as in the classical GA; an empty chromosome can
        # only grow, so it gets one insertion with probability pm. Positions are visited from
        # the back so that an insertion or deletion leaves the positions still to visit valid.
        hits = np.flatnonzero(rng.random(max(len(seq), 1)) < pm)[::-1]
        coords = self.instance.coords
        for pos in hits.tolist():
            op = int(rng.integers(3)) if seq else 0
            if op == 0:
                rows = [self.instance.start, *seq, self.instance.end]
                mid = 0.5 * (coords[rows[pos]] + coords[rows[pos + 1]])
                seq.insert(pos, int(rng.choice(self.near(mid, neighbours))))
            elif op == 1:
                del seq[pos]
            else:
                near = self.near(coords[seq[pos]], neighbours + 1)
                near = near[near != seq[pos]]
                if near.size:
                    seq[pos] = int(rng.choice(near))
        return tuple(seq)

    def repair(self, genes: Genes) -> Genes:
        """Remove repeated points, and drop a point whose arrival breaks a limit when flying
        past it to the next point does not (chord legs; never an exact solver)."""
        seen: set[int] = set()
        seq = [g for g in genes if not (g in seen or seen.add(g))]  # type: ignore[func-returns-value]
        walk = self.walk
        out: list[int] = []
        prev, v, h = self.instance.start, 0.0, 0.0
        for i, row in enumerate(seq):
            d = walk.leg(prev, row)
            ok, v2, h2 = walk.arrive(row, walk.grow(v, d), walk.grow(h, d))
            if not ok:
                nxt = seq[i + 1] if i + 1 < len(seq) else self.instance.end
                d2 = walk.leg(prev, nxt)
                if walk.arrive(nxt, walk.grow(v, d2), walk.grow(h, d2))[0]:
                    continue  # flying past the broken arrival keeps the next one allowed
            out.append(row)
            prev, v, h = row, v2, h2
        return tuple(out)
