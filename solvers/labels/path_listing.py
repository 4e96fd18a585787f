"""Every elementary feasible Problem 1 path up to a length bound, by depth-first search.

For checks that must see every candidate (tests, oracles): no dominance, only the length bound
``L + lb(m) <= max_length`` (``lb`` the shortest length to B over candidate arcs, errors
ignored) and the error rule of :mod:`uavplan.model.error_rule`.
"""

from __future__ import annotations

from collections.abc import Iterator

from ...model import Instance
from ..tolerance import BOUND_TOL


def enumerate_paths(
    instance: Instance, max_length: float, *, max_corrections: int | None = None
) -> Iterator[tuple[list[int], float]]:
    """Yield every elementary feasible Problem 1 path of length at most ``max_length``.

    Depth-first over the candidate arcs, pruning a partial path of length ``L`` at ``m`` when
    ``L + lb(m) > max_length + tol`` (``lb`` the backward shortest-path bound, as in
    :func:`label_front`). Yields ``(rows, length)`` in no particular order.
    """
    arcs, rule, end = instance.arcs, instance.rule, instance.end
    lb = arcs.distance_to_end
    stack: list[tuple[list[int], float, float, float]] = [([instance.start], 0.0, 0.0, 0.0)]
    while stack:
        rows, L, v, h = stack.pop()
        s = arcs.out(rows[-1])
        for j, d in zip(arcs.heads[s].tolist(), arcs.lengths[s].tolist()):
            L1, v1, h1 = L + d, rule.grow(v, d), rule.grow(h, d)
            if L1 + lb[j] > max_length + BOUND_TOL or j in rows:
                continue
            if j == end:
                if rule.allows_one(j, v1, h1) and L1 <= max_length:
                    yield rows + [j], L1
                continue
            if max_corrections is not None and len(rows) > max_corrections:
                continue
            if rule.allows_one(j, v1, h1):
                stack.append((rows + [j], L1, *rule.correct_one(j, v1, h1)))
