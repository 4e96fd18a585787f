"""Tests of the colours the figures draw: no path in a marker's colour, no two paths alike,
measured (CIEDE2000) on the colours each figure's data holds."""

from __future__ import annotations

import itertools

import colours
import pytest

import uavplan
from uavplan.plotting.interactive import PATH_META, sawtooth_figure, trajectories_3d
from uavplan.plotting.palette import SERIES

APART = 25.0
"""The least ΔE00 between a path's colour and a marker's, ring's or zone's in one figure."""

PATHS_APART = 20.0
"""The least ΔE00 between two paths' colours (as many paths as there are colours)."""


@pytest.mark.parametrize(
    ("lab1", "lab2", "expected"),
    [  # pairs 1, 7, 17 and 25 of Sharma, Wu and Dalal's test data
        ((50, 2.6772, -79.7751), (50, 0, -82.7485), 2.0425),
        ((50, 0, 0), (50, -1, 2), 2.3669),
        ((50, 2.5, 0), (73, 25, -18), 27.1492),
        ((60.2574, -34.0099, 36.2677), (60.4626, -34.1751, 39.4387), 1.2644),
    ],
)
def test_the_colour_difference_is_ciede2000(lab1, lab2, expected):
    """The distance the tests below use is CIEDE2000 as its authors' test data give it."""
    assert colours.delta_e00(lab1, lab2) == pytest.approx(expected, abs=1e-4)


def many_paths(drawn):
    """One checked path drawn under as many labels as there are path colours."""
    report = drawn["tradeoff"][0].report
    count = len(SERIES) + 1
    return [report] * count, [f"path {i}" for i in range(count)]


def trace_colours(fig):
    """(path colours, other colours) of a 3-D figure: each path line's, and every marker's,
    ring's and zone surface's."""
    paths, others = [], []
    for t in fig.data:
        if t.type == "scatter3d" and t.meta == PATH_META:
            paths.append(t.line.color)
        elif t.type == "scatter3d" and t.mode and "markers" in t.mode and t.legendgroup is None:
            others.append(t.marker.color)
        elif t.type == "mesh3d":
            others.append(t.color)
    return paths, others


def test_no_path_is_drawn_in_a_markers_colour(dataset1, drawn):
    """In the 3-D view of Problem 3 paths with zones, every path's colour is at least
    ``APART`` from every marker's, the unreliable rings' and the zones', and the paths'
    colours at least ``PATHS_APART`` from each other."""
    reports, labels = many_paths(drawn)
    inst = dataset1.with_zones([uavplan.Sphere(54866, 54809, 8552, 1500)])
    fig = trajectories_3d(inst, reports, labels=labels)
    paths, others = trace_colours(fig)
    assert len(paths) == len(SERIES) + 1 and len(set(paths)) == len(paths)
    kinds = {t.meta for t in fig.data if t.type == "scatter3d" and t.legendgroup is None}
    assert kinds >= {"vertical", "horizontal", "unreliable", "start", "end"}
    assert any(t.type == "mesh3d" for t in fig.data)
    close = [
        (p, o, round(colours.difference(p, o), 1))
        for p in paths
        for o in set(others)
        if colours.difference(p, o) < APART
    ]
    assert close == []
    alike = [
        (a, b, round(colours.difference(a, b), 1))
        for a, b in itertools.combinations(paths, 2)
        if colours.difference(a, b) < PATHS_APART
    ]
    assert alike == []
    for t in fig.data:  # each path's own corrections are marked in its colour
        if t.type == "scatter3d" and t.legendgroup and t.meta != PATH_META:
            assert t.marker.color in paths


def test_the_unreliable_lines_are_apart_from_the_error_lines(dataset1, drawn):
    """In the error figure of a Problem 3 path, the unreliable corrections' dotted lines are
    at least ``APART`` from the vertical and horizontal error lines."""
    fig = sawtooth_figure([p.report for p in drawn["tradeoff"]], dataset1.params)
    unreliable = {t.line.color for t in fig.data if str(t.name).startswith("unreliable")}
    errors = {t.line.color for t in fig.data if t.meta == PATH_META}
    assert unreliable and errors
    assert min(colours.difference(u, e) for u in unreliable for e in errors) >= APART
