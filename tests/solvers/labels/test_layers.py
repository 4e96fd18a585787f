"""Tests of the layered search: beams, chunks, critical masks, and the last finished layer."""

import math

import numpy as np
import pytest

from uavplan.solvers import label_front
from uavplan.solvers.labels import layers
from uavplan.solvers.labels.known_paths import KnownPaths

from helpers import random_instance


def test_the_label_store_rebuilds_paths():
    """Labels appended with parents give back their paths, A first, past a reallocation."""
    store = layers.LabelStore()
    first = store.extend(np.array([0]), np.array([-1]))
    nodes = np.arange(1, 2000)
    labels = store.extend(nodes, np.full(nodes.size, first[0]))
    store.extend(np.array([7]), np.array([labels[-1]]))
    assert store.rows(store.size - 1) == [0, 1999, 7]


def test_small_chunks_give_the_same_front(monkeypatch):
    """Extending a layer in chunks of 50 arcs instead of 2**20 changes nothing."""
    inst = random_instance(3, n=60)
    whole = label_front(inst).points
    monkeypatch.setattr(layers, "CHUNK_ARCS", 50)
    assert label_front(inst).points == whole


def test_a_beam_search_finds_feasible_paths_only():
    """A width-4 beam returns arrivals no shorter than the front, and reports its last layer."""
    inst = random_instance(3, n=60)
    front = {k: L for k, L, _ in label_front(inst).points}
    stats = layers.LabelStats()
    found = layers.search(inst, layers.Search([], beam=4), KnownPaths(), stats)
    assert found.complete and found.arrivals and found.last_layer >= 0
    for k, length, _ in found.arrivals:
        assert length >= min(L for kk, L in front.items() if kk <= k) - 1e-6


def test_a_deadline_in_the_past_stops_before_any_layer():
    """With the deadline passed, the search stops at once: nothing proved, nothing found."""
    inst = random_instance(3, n=60)
    found = layers.search(
        inst, layers.Search([], deadline=-math.inf), KnownPaths(), layers.LabelStats()
    )
    assert not found.complete and found.arrivals == [] and found.last_layer == -1


@pytest.mark.parametrize("seed", [3, 7])
def test_critical_points_forbid_revisits(seed):
    """With every point critical, no arrival repeats a point, and the front is unchanged."""
    inst = random_instance(seed, n=20)
    critical = [r for r in range(inst.n) if r not in (inst.start, inst.end)][:60]
    found = layers.search(inst, layers.Search(critical), KnownPaths(), layers.LabelStats())
    assert all(len(set(rows)) == len(rows) for _, _, rows in found.arrivals)
    best = {k: L for k, L, _ in label_front(inst).points}
    got = {}
    for k, L, _ in found.arrivals:
        got[k] = min(L, got.get(k, math.inf))
    for k, L in best.items():
        assert min(v for kk, v in got.items() if kk <= k) == pytest.approx(L, rel=1e-12)
