"""Does numba earn its place? The label extension kernel in numpy against the same in numba.

Label-setting spends its time in two places: extending a layer's labels along their arcs
(array arithmetic and filtering, ``solvers.labels.layers.extend``) and the exact Pareto merge
(sorts). This script swaps ``extend`` for a numba-compiled loop that computes the very same
candidates, runs the whole front with each on the same instances, checks the fronts are
identical, and prints both times and their ratio. Compilation is done before timing (a warm-up
run), so the figure favours numba. numba is not a dependency of the package:

    .venv/bin/pip install numba
    .venv/bin/python benchmarks/numba_kernel.py [--areas 400 1000] [--repeat 3] [--csv FILE]
"""

from __future__ import annotations

import argparse
import statistics
import time
from importlib.metadata import version
from typing import Any

import numpy as np
import pandas as pd
from common import report

try:
    from numba import njit
except ImportError:  # pragma: no cover - a benchmark-only requirement
    raise SystemExit("this benchmark needs numba: .venv/bin/pip install numba") from None

from uavplan.solvers import label_layers, label_setting, tolerance


@njit(cache=True)
def _kernel(
    indptr, heads, lengths, correction, vlim, hlim, head_bit, head_needed, head_lb,
    head_vertical, node, L0, v0, h0, mask, label, a, b, delta, prune, use_masks, k1,
    max_corrections, ub, tol, cL1, cr1, cL2, cr2,
):  # fmt: skip
    total = 0
    for i in range(a, b):
        total += indptr[node[i] + 1] - indptr[node[i]]
    o_node = np.empty(total, np.int64)
    o_mask = np.empty(total, np.uint64)
    o_L = np.empty(total)
    o_r = np.empty(total)
    o_parent = np.empty(total, np.int64)
    n = 0
    pruned = 0
    dominated = 0
    for i in range(a, b):
        u = node[i]
        for e in range(indptr[u], indptr[u + 1]):
            if not correction[e]:
                continue
            d = lengths[e]
            L = L0[i] + d
            vp = v0[i] + delta * d
            hp = h0[i] + delta * d
            if not (vp <= vlim[e] and hp <= hlim[e]):
                continue
            if use_masks and (head_bit[e] & mask[i]) != 0:
                continue
            if prune:
                need = head_needed[e]
                if not np.isfinite(need):
                    pruned += 1
                    continue
                q = k1 + int(need)
                if max_corrections >= 0 and q > max_corrections:
                    pruned += 1
                    continue
                if not (L + head_lb[e] < ub[min(q - k1, ub.size - 1)] + tol):
                    pruned += 1
                    continue
            r = hp if head_vertical[e] else vp
            j = heads[e]
            if not use_masks and not ((L < cL1[j] or r < cr1[j]) and (L < cL2[j] or r < cr2[j])):
                dominated += 1
                continue
            o_node[n] = j
            o_mask[n] = mask[i] | head_bit[e]
            o_L[n] = L
            o_r[n] = r
            o_parent[n] = label[i]
            n += 1
    return o_node[:n], o_mask[:n], o_L[:n], o_r[:n], o_parent[:n], pruned, dominated


def numba_extend(instance, t, layer, errors, a, b, bound, corners, stats):
    """Drop-in for ``label_layers.extend`` computing the same candidates with :func:`_kernel`
    (Problem 1 only: no failure cap, so the second residual is zero)."""
    arcs = instance.arcs
    needed = arcs.corrections_to_end  # per point: cheap, unlike a pass over every arc
    top = int(needed[np.isfinite(needed)].max(initial=0))
    if bound is None:
        k1, cap, ub = 0, -1, np.full(1, np.inf)
    else:
        k1, known, max_corrections = bound
        cap = -1 if max_corrections is None else int(max_corrections)
        ub = np.asarray(known(np.arange(k1, k1 + top + 1)), dtype=float)
    v, h = errors
    *out, pruned, dominated = _kernel(
        arcs.indptr, arcs.heads, arcs.lengths, t.correction, t.vlim, t.hlim, t.head_bit,
        t.head_needed, t.head_lb, t.head_vertical, layer.node, layer.L, v, h,
        layer.mask, layer.label, a, b, instance.params.delta, bound is not None, t.use_masks,
        k1, cap, ub, tolerance.BOUND_TOL, corners.L1, corners.r1, corners.L2, corners.r2,
    )  # fmt: skip
    stats.bound_pruned += int(pruned)
    stats.dominated += int(dominated)
    node, mask, L, r, parent = out
    return node, mask, L, r, np.zeros(r.size), parent


def timed_front(inst: Any, kernel: Any, repeat: int) -> tuple[float, list]:
    label_layers.extend = kernel
    times, front = [], []
    for _ in range(repeat):
        began = time.perf_counter()
        front = label_setting.label_front(inst).points
        times.append(time.perf_counter() - began)
    return statistics.median(times), [(k, L) for k, L, _ in front]


def main() -> None:
    import uavplan

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--areas", type=float, nargs="+", default=[400, 1000])
    parser.add_argument("--seed", type=int, default=7)
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--csv", help="also write the table to this CSV file")
    args = parser.parse_args()
    numpy_extend = label_layers.extend
    warm = uavplan.load("dataset1")
    timed_front(warm, numba_extend, 1)  # compile
    rows = []
    for area in args.areas:
        inst = uavplan.generate(area, seed=args.seed)
        inst.arcs.distance_to_end, inst.arcs.corrections_to_end  # noqa: B018  (not timed)
        t_np, f_np = timed_front(inst, numpy_extend, args.repeat)
        t_nb, f_nb = timed_front(inst, numba_extend, args.repeat)
        rows.append(
            {
                "area_km": area,
                "points": inst.n,
                "identical fronts": f_np == f_nb,
                "numpy_s": t_np,
                "numba_s": t_nb,
                "numpy/numba": t_np / t_nb,
            }
        )
    label_layers.extend = numpy_extend
    print(f"numba {version('numba')}; search only (arcs and bounds built before timing)")
    report(pd.DataFrame(rows), args.csv)


if __name__ == "__main__":
    main()
