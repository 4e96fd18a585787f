"""Tests of Eq. 14: its weights, the α range of each front point, and the weighted choice."""

import dataclasses

import numpy as np
import pytest

from uavplan.solvers import eq14_weights, label_front, solve, weighted_ranges
from uavplan.solvers.milp.eq14 import weighted_choice

from helpers import random_instance


def test_weights_normalise_both_terms(dataset2):
    """w_L = α / |AB| and w_K = (1 - α) / c_A: a straight path with c_A corrections scores 1."""
    wl, wk = eq14_weights(dataset2, 0.5)
    ab = float(np.linalg.norm(dataset2.coords[dataset2.end] - dataset2.coords[dataset2.start]))
    c_a = float(dataset2.arcs.corrections_to_end[dataset2.start])
    assert wl == pytest.approx(0.5 / ab) and wk == pytest.approx(0.5 / c_a)
    assert wl * ab + wk * c_a == pytest.approx(1.0)


def test_weighted_reaches_exactly_the_supported_points():
    """For α inside each point's range the weighted MILP and label-setting return it."""
    inst = random_instance(4, n=80)
    ranges = front = None
    for alpha1 in (25, 20, 18):
        inst2 = dataclasses.replace(inst, params=dataclasses.replace(inst.params, alpha1=alpha1))
        front = [(k, L) for k, L, _ in label_front(inst2).points]
        if len(front) >= 2:
            inst, ranges = inst2, weighted_ranges(inst2, front)
            break
    assert ranges is not None and front is not None
    checked = 0
    for (k, L), rng in zip(front, ranges):
        if rng is None or not 0 < 0.5 * (rng[0] + rng[1]) < 1:
            continue
        alpha = 0.5 * (rng[0] + rng[1])
        for method in ("milp", "label"):
            r = solve(inst, method=method, objective="weighted", preference=alpha)
            assert (r.front[0].corrections, r.front[0].length) == pytest.approx((k, L), rel=1e-9)
            checked += 1
    assert checked >= 2


def test_data_set_1_with_a_larger_delta_has_an_unsupported_point(dataset1):
    """With δ = 0.0011 data set 1's 10-correction point is on no weighted sum's path."""
    inst = dataclasses.replace(
        dataset1, params=dataclasses.replace(dataset1.params, delta=0.0011), name="d1-delta"
    )
    front = [(k, L) for k, L, _ in label_front(inst).points]
    assert [k for k, _ in front] == [9, 10, 11]
    ranges = weighted_ranges(inst, front)
    assert ranges[1] is None and ranges[0] is not None and ranges[2] is not None
    reached = set()
    for alpha in np.linspace(0.01, 0.99, 99):
        r = solve(inst, method="label", objective="weighted", preference=float(alpha))
        reached.add(r.front[0].corrections)
    assert reached == {9, 11}


def test_weighted_choice_breaks_ties_by_fewer_corrections(dataset2):
    """Among points of equal Eq. 14 value the one with fewer corrections is chosen."""

    @dataclasses.dataclass
    class P:
        corrections: int
        length: float

    wl, wk = eq14_weights(dataset2, 0.5)
    a, b = P(3, 1000.0), P(2, 1000.0 + wk / wl)
    assert weighted_choice(dataset2, [a, b], 0.5) is b
