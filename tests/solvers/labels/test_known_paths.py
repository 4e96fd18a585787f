"""Tests of the known paths: U(q) and the Pareto filter of points."""

import numpy as np

from uavplan.solvers.labels.known_paths import KnownPaths, pareto_points


def test_u_of_q_is_the_shortest_with_at_most_q_corrections():
    """U(q) falls with q, is inf below the fewest known corrections, and answers arrays."""
    known = KnownPaths()
    assert known(3) == np.inf and known.min_corrections() is None
    known.add(5, 100.0, [0, 9])
    known.add(3, 120.0, [0, 8])
    known.add(7, 110.0, [0, 7])
    assert known.min_corrections() == 3
    assert known(np.array([2, 3, 4, 5, 6, 7, 9])).tolist() == [
        np.inf, 120.0, 120.0, 100.0, 100.0, 100.0, 100.0,
    ]  # fmt: skip


def test_pareto_points_keep_each_strict_improvement():
    """A point survives iff it is strictly shorter than every point with fewer corrections,
    one per count."""
    points = [(4, 90.0, [1]), (3, 100.0, [2]), (4, 95.0, [3]), (5, 90.0, [4]), (6, 80.0, [5])]
    assert pareto_points(points) == [(3, 100.0, [2]), (4, 90.0, [1]), (6, 80.0, [5])]
