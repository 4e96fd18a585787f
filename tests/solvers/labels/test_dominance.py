"""Tests of dominance: the exact Pareto filter against a brute-force pairwise comparison."""

import numpy as np
import pytest

from uavplan.solvers.labels.dominance import Corners, Corners3, survivors


def brute(node, mask, L, r, s, n_old):
    """Entry i survives iff no other entry of its (node, mask) is at most it everywhere, the
    old entries and then the earlier ones winning exact ties."""
    keep = []
    for i in range(node.size):
        beaten = False
        for j in range(node.size):
            if j == i or node[j] != node[i] or mask[j] != mask[i]:
                continue
            at_most = L[j] <= L[i] and r[j] <= r[i] and s[j] <= s[i]
            equal = L[j] == L[i] and r[j] == r[i] and s[j] == s[i]
            first = (j < n_old) > (i < n_old) or ((j < n_old) == (i < n_old) and j < i)
            if at_most and (not equal or first):
                beaten = True
                break
        keep.append(not beaten)
    return np.array(keep)


@pytest.mark.parametrize("seed", range(12))
@pytest.mark.parametrize("second", [False, True])
def test_survivors_equal_a_pairwise_comparison(seed, second):
    """On random labels with many ties, the filter keeps exactly the undominated ones."""
    rng = np.random.default_rng(seed)
    m = 60
    node = rng.integers(0, 4, m)
    mask = rng.integers(0, 2, m).astype(np.uint64)
    L = rng.integers(0, 5, m).astype(float)
    r = rng.integers(0, 5, m).astype(float)
    s = rng.integers(0, 3, m).astype(float) if second else np.zeros(m)
    n_old = int(rng.integers(0, m))
    got = survivors(node, mask, L, r, n_old, True, s if second else None)
    assert got.tolist() == brute(node, mask, L, r, s, n_old).tolist()


def test_corners_keep_the_least_pairs():
    """Each point's corners are its least (L, r) and least (r, L) seen."""
    c = Corners(2)
    c.update(np.array([0, 0, 1]), np.array([3.0, 2.0, 5.0]), np.array([1.0, 4.0, 2.0]))
    c.update(np.array([0]), np.array([2.0]), np.array([3.0]))
    assert (c.L1[0], c.r1[0]) == (2.0, 3.0) and (c.r2[0], c.L2[0]) == (1.0, 3.0)
    assert (c.L1[1], c.r1[1]) == (5.0, 2.0)


@pytest.mark.parametrize("seed", range(6))
def test_three_residual_corners_only_drop_what_a_seen_label_dominates(seed):
    """A candidate Corners3 drops is at least some label fed to it on (L, r, s), and each
    corner is the lexicographic least of its order among the labels fed at its point."""
    rng = np.random.default_rng(seed)
    c = Corners3(3)
    seen = []
    for _ in range(5):
        node = rng.integers(0, 3, 8)
        L, r, s = (rng.integers(0, 4, 8).astype(float) for _ in range(3))
        c.update(node, L, r, s)
        seen += list(zip(node.tolist(), L.tolist(), r.tolist(), s.tolist()))
    for j in range(3):
        here = [(L, r, s) for n, L, r, s in seen if n == j]
        least = [min(here), min((r, L, s) for L, r, s in here), min((s, L, r) for L, r, s in here)]
        assert [tuple(float(col[j]) for col in corner) for corner in c.c] == least
    node = rng.integers(0, 3, 200)
    L, r, s = (rng.integers(0, 5, 200).astype(float) for _ in range(3))
    dropped = ~c.free(node, L, r, s)
    assert dropped.any()
    for i in np.flatnonzero(dropped).tolist():
        assert any(n == node[i] and a <= L[i] and b <= r[i] and d <= s[i] for n, a, b, d in seen)
