"""Tests of the interactive (plotly) figures: one trace per path, the limits, the hooks."""

import numpy as np
import pytest

import uavplan
from uavplan.plotting.interactive import (
    LIMITS,
    PATH_META,
    front_figure,
    sawtooth_figure,
    trajectories_3d,
)


def test_one_line_per_path_and_the_points_by_kind(dataset1, drawn):
    """trajectories_3d draws each path once, as flown (Problem 2's arcs sampled), in km."""
    reports = [p.report for p in drawn["turning"]]
    fig = trajectories_3d(dataset1, reports)
    lines = [t for t in fig.data if t.meta == PATH_META]
    assert len(lines) == len(reports)
    first = lines[0]
    assert len(first.x) > len(reports[0].path)  # arcs sampled between the points
    a = dataset1.coords[dataset1.row_of(reports[0].path[0])] / 1000
    np.testing.assert_allclose((first.x[0], first.y[0], first.z[0]), a)


def test_zones_are_drawn_when_given(dataset1, drawn):
    """Zones given to the figure are drawn, each as one translucent volume, over the
    instance's own (here none)."""
    box = uavplan.Box(0, 0, 0, 1e4, 1e4, 2e3, name="test")
    fig = trajectories_3d(dataset1, [drawn["front"][0].report], zones=[box])
    (zone,) = [t for t in fig.data if t.meta == "no-fly zone"]
    assert zone.type == "mesh3d" and zone.name == "no-fly zone 0 'test'"
    assert (len(zone.x), len(zone.i)) == (8, 12)
    assert not [t for t in trajectories_3d(dataset1).data if t.meta == "no-fly zone"]


def test_the_sawtooth_shows_one_path_at_a_time(dataset1, drawn):
    """Only the selected path is visible; each dropdown entry shows its own and the limits."""
    reports = [p.report for p in drawn["front"]]
    fig = sawtooth_figure(reports, dataset1.params, selected=1)
    limits = [t for t in fig.data if t.meta == "limit"]
    assert [t.y[0] for t in limits] == [getattr(dataset1.params, f) for f, *_ in LIMITS]
    shown = [t.name for t in fig.data if t.visible is not False and t.meta != "limit"]
    assert shown and all("9 corrections" in name for name in shown)
    buttons = fig.layout.updatemenus[0].buttons
    assert len(buttons) == len(reports)
    first = [t for t, on in zip(fig.data, buttons[0].args[0]["visible"]) if on]
    assert {t.meta for t in first if "8 corrections" not in t.name} == {"limit"}


def test_bad_arguments_are_refused(dataset1, drawn):
    """A selection past the paths, or labels of the wrong count, is a ValueError."""
    reports = [p.report for p in drawn["front"]]
    with pytest.raises(ValueError, match="selected"):
        sawtooth_figure(reports, dataset1.params, selected=len(reports))
    with pytest.raises(ValueError, match="labels"):
        trajectories_3d(dataset1, reports, labels=["one"])


def test_the_front_is_its_points(drawn):
    """front_figure marks each front point at (corrections, length in km)."""
    fig = front_figure(drawn["front"])
    (points,) = [t for t in fig.data if t.meta == PATH_META]
    assert list(points.x) == [p.corrections for p in drawn["front"]]
    np.testing.assert_allclose(points.y, [p.length / 1000 for p in drawn["front"]])
