"""Tests of the listing of every feasible path up to a length."""

import pytest

from uavplan.model import check
from uavplan.solvers import enumerate_paths

import oracle
from helpers import random_instance


@pytest.mark.parametrize("seed", [1, 3, 4, 6, 8])
def test_the_listing_is_every_feasible_path_below_the_bound(seed):
    """enumerate_paths yields exactly the oracle's feasible paths up to L, with their lengths."""
    inst = random_instance(seed, n=7, size=40_000.0, width=0.25)
    bound = 46_000.0
    expected = {
        tuple(inst.row_of(p) for p in r.path) for r in oracle.every_path(inst) if r.length <= bound
    }
    got = {tuple(rows): L for rows, L in enumerate_paths(inst, bound)}
    assert set(got) == expected and expected
    for rows, length in got.items():
        assert length == check(inst, inst.ids_of(list(rows))).length


def test_a_correction_cap_drops_longer_sequences():
    """With max_corrections the listing keeps only paths with at most that many."""
    inst = random_instance(1, n=7, size=40_000.0, width=0.25)
    capped = list(enumerate_paths(inst, 60_000.0, max_corrections=2))
    assert capped and all(len(rows) - 2 <= 2 for rows, _ in capped)
