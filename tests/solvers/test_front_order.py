"""Tests of the one definition of a front: the filter every method uses and certify's test."""

import math
from fractions import Fraction

import pytest

from uavplan.solvers.front_order import front_values, is_front, same_front
from uavplan.solvers.tolerance import length_tolerance, strictly_shorter

L = 16866.917639266438
ULP = math.ulp(L)


def test_strictly_shorter_means_shorter_by_more_than_the_tolerance():
    """A few ulps or the tolerance itself is not shorter; just beyond it is; inf is beaten."""
    assert not strictly_shorter(L - 2 * ULP, L)
    assert not strictly_shorter(L - length_tolerance(L) * 0.99, L)
    assert strictly_shorter(L - length_tolerance(L) * 1.01, L)
    assert not strictly_shorter(L, L - 1.0)
    assert strictly_shorter(1e300, math.inf) and not strictly_shorter(math.inf, math.inf)


def test_a_point_a_few_ulps_shorter_with_one_more_correction_is_no_front_point():
    """Of two lengths that agree to the tolerance, the point with fewer corrections stays."""
    assert front_values([(1, L - 2 * ULP, None), (0, L, None)]) == [(0, L, None)]
    assert front_values([(0, L, None), (1, L - 1.0, None)]) == [(0, L, None), (1, L - 1.0, None)]


def test_each_kept_point_is_compared_with_the_last_one_kept():
    """Steps each below the tolerance add a point once they sum past it, no sooner."""
    tol = length_tolerance(L)
    steps = [(k, L - 0.6 * k * tol, None) for k in range(5)]
    assert [v[0] for v in front_values(steps)] == [0, 2, 4]


def test_the_shortest_of_equal_corrections_is_kept_whatever_the_order():
    """Candidates in any order: one per count, the shortest, sorted by corrections."""
    got = front_values([(2, 90.0, None), (1, 100.0, None), (2, 80.0, None), (1, 120.0, None)])
    assert got == [(1, 100.0, None), (2, 80.0, None)]


def test_problem_3_points_are_compared_with_those_of_at_least_their_probability():
    """A less probable point with as many corrections stays only if strictly shorter; a more
    probable one with more corrections stays whatever its length."""
    half, one = Fraction(1, 2), Fraction(1)
    got = front_values(
        [(1, L, half), (1, L - 2 * ULP, Fraction(1, 4)), (2, L + 5.0, one), (2, L - 9.0, half)]
    )
    assert got == [(1, L, half), (2, L + 5.0, one), (2, L - 9.0, half)]


def test_same_front_ignores_a_point_below_the_tolerance():
    """Two fronts that differ by a point a few ulps shorter, or by a length within the
    tolerance, are the same front."""
    a = [(0, L, None)]
    assert same_front(a, [(0, L + 3 * ULP, None)])
    tol = length_tolerance(L)
    # the threshold case: one method's sums put the second point just past the tolerance
    assert same_front([(0, L, None), (1, L - 1.001 * tol, None)], [(0, L - 0.002 * tol, None)])


@pytest.mark.parametrize(
    "b",
    [
        [],
        [(1, L, None)],
        [(0, L, None), (1, L - 1.0, None)],
        [(0, L + 1.0, None)],
        [(0, L, None), (0, L, None)],
        [(0, L, Fraction(1, 2))],
    ],
)
def test_same_front_refuses_a_real_difference(b):
    """Empty against not, other corrections, a point shorter by a metre, a longer length, a
    repeated point, another probability: not the same front."""
    assert not same_front([(0, L, Fraction(1))], b)


def test_is_front_refuses_what_the_filter_would_change():
    """A list out of order or with a point not strictly shorter is not a front."""
    assert is_front([(0, 2.0, None), (1, 1.0, None)]) and is_front([])
    assert not is_front([(1, 1.0, None), (0, 2.0, None)])
    assert not is_front([(0, L, None), (1, L - ULP, None)])
