"""Tests of the Problem 3 goals: what each keeps of the arrivals offered (against the oracle's
selection), when a step of bounds is covered, the float screen and the search result."""

import random
from fractions import Fraction

import pytest

from uavplan.solvers import Stop
from uavplan.solvers.reliability.goal import LENGTH_TOL, SCREEN, Found, Goal, SearchResult

import oracle


def arrivals(seed, n=40):
    """Random arrivals over few values, so that ties in every objective occur."""
    rng = random.Random(seed)
    return [
        Found(
            Fraction(rng.choice([0, 1, 2, 4, 5])) / 5,
            rng.randint(2, 5),
            float(rng.choice([100, 110, 120, 130])),
            (0, i, 99),
        )
        for i in range(n)
    ]


def values_of(found):
    return [(f.probability, f.corrections, f.length) for f in found]


@pytest.mark.parametrize("seed", range(20))
def test_the_goals_keep_the_oracles_selection(seed):
    """Offered every arrival, each goal keeps the oracle's selection, one arrival per value."""
    offered = [f for f in arrivals(seed) if f.probability]
    values = values_of(offered)
    best, front = Goal("lexicographic", [], Fraction(0)), Goal("front", [], Fraction(0))
    for f in offered:
        best.offer(f)
        front.offer(f)
    assert values_of(best.points) == [oracle.most_probable(values, 5)]
    assert values_of(front.points) == oracle.tradeoff(values, 5)
    assert best.best_probability() == front.best_probability() == max(v[0] for v in values)


def test_a_floor_drops_known_arrivals_below_it_and_covers_every_step_below_it():
    """With floor 1 only certain incumbents count, and a step below 1 is always covered."""
    known = [Found(Fraction(4, 5), 2, 90.0, (0, 1, 9)), Found(Fraction(1), 3, 120.0, (0, 2, 9))]
    goal = Goal("front", known, Fraction(1))
    assert values_of(goal.points) == [(Fraction(1), 3, 120.0)]
    assert goal.prunes(Fraction(99, 100), 0, 0.0) and not goal.prunes(Fraction(1), 2, 0.0)
    assert goal.screen() == pytest.approx(1.0 - SCREEN)


def test_the_lexicographic_goal_covers_what_cannot_beat_its_incumbent():
    """A step is covered iff (probability, fewer corrections, shorter) cannot beat the incumbent."""
    goal = Goal("lexicographic", [], Fraction(0))
    assert goal.prunes(Fraction(0), 1, 1.0) and not goal.prunes(Fraction(1, 2), 99, 1e9)
    goal.offer(Found(Fraction(1, 2), 4, 100.0, (0, 1, 9)))
    assert goal.prunes(Fraction(2, 5), 0, 0.0) and not goal.prunes(Fraction(3, 5), 9, 1e9)
    assert goal.prunes(Fraction(1, 2), 5, 0.0) and not goal.prunes(Fraction(1, 2), 3, 1e9)
    assert goal.prunes(Fraction(1, 2), 4, 100.0 + LENGTH_TOL)
    assert not goal.prunes(Fraction(1, 2), 4, 100.0)  # a bound may exceed the truth by rounding
    assert goal.screen() == pytest.approx(0.5 - SCREEN)
    assert goal.prunes_all([(Fraction(2, 5), 1, 0.0), (Fraction(1, 2), 5, 0.0)])
    assert not goal.prunes_all([(Fraction(2, 5), 1, 0.0), (Fraction(3, 5), 5, 0.0)])


def test_the_front_goal_covers_what_a_found_point_dominates():
    """A step is covered iff a found point is as likely, with no more corrections, shorter."""
    goal = Goal("front", [Found(Fraction(1, 2), 4, 100.0, (0, 1, 9))], Fraction(0))
    assert goal.prunes(Fraction(1, 2), 4, 100.0 + LENGTH_TOL)
    assert not goal.prunes(Fraction(1, 2), 4, 100.0)
    assert not goal.prunes(Fraction(3, 5), 9, 1e9) and not goal.prunes(Fraction(1, 5), 3, 1e9)
    assert goal.screen() == 0.0  # every probability may still add a point to a front


def test_an_unknown_goal_is_refused():
    """A goal other than lexicographic or front is a ValueError naming both."""
    with pytest.raises(ValueError, match="unknown goal 'best'.*lexicographic, front"):
        Goal("best", [], Fraction(0))


@pytest.mark.parametrize("stop", list(Stop))
def test_a_search_result_is_complete_iff_it_ran_to_its_end(stop):
    """SearchResult.complete is its Stop's: only COMPLETE proves the answer."""
    result = SearchResult([], stop, Fraction(1))
    assert result.complete is (stop is Stop.COMPLETE)
