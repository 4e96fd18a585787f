"""Tests of the interactive (plotly) figures: one trace per path, the limits, the hooks, and
every name shown as text."""

import html
import inspect
import json
import re

import markup
import numpy as np
import plotly.graph_objects as go
import pytest
from hypothesis import given
from hypothesis import strategies as st

import uavplan
from uavplan.plotting import interactive
from uavplan.plotting.interactive import (
    LIMITS,
    PATH_META,
    front_figure,
    plotly_text,
    sawtooth_figure,
    trajectories_3d,
)
from uavplan.plotting.zones import zone_label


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
    assert zone.type == "mesh3d" and html.unescape(zone.name) == "no-fly zone 0 'test'"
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


OWN_MARKUP = re.compile(r"</?extra>")
"""The only markup the figures write themselves: the secondary box of a hover template."""


def builders(inst, drawn):
    """Every figure builder of the module, each called with names and labels that are markup
    (on Problem 1, 2 and 3 paths); a builder added to the module and not here fails."""
    labels = [markup.PAYLOADS[i % len(markup.PAYLOADS)] for i in range(len(drawn["front"]))]
    reports = [p.report for p in drawn["front"]]
    tradeoff = [p.report for p in drawn["tradeoff"]]
    calls = {
        "trajectories_3d": [
            trajectories_3d(inst, reports),
            trajectories_3d(inst, reports, labels=labels, title=markup.NAME),
            trajectories_3d(inst, [p.report for p in drawn["turning"]]),
            trajectories_3d(inst, tradeoff, unreliable=True),
        ],
        "front_figure": [front_figure(drawn["front"], title=markup.NAME)],
        "sawtooth_figure": [
            sawtooth_figure(reports, inst.params, labels=labels, title=markup.NAME),
            sawtooth_figure(tradeoff, inst.params),
        ],
    }
    made = {
        name
        for name, f in inspect.getmembers(interactive, inspect.isfunction)
        if f.__module__ == interactive.__name__
        and not name.startswith("_")
        and inspect.signature(f).return_annotation in (go.Figure, "go.Figure")
    }
    assert made == set(calls)
    return [(name, fig) for name, figs in calls.items() for fig in figs]


def test_no_figure_holds_markup_from_its_input(dataset1, drawn):
    """In the JSON of every figure the module builds, with an instance, zones, labels and
    titles named with links, scripts, images and template fields, no string holds a < or >
    but the builders' own <extra>, nor a template field from the input; each zone's legend
    entry and the title read back, as plotly decodes them, as the names given."""
    inst = markup.hostile(dataset1)
    for builder, fig in builders(inst, drawn):
        doc = json.loads(fig.to_json())
        for where, text in markup.strings(doc):
            if ".template." in where:
                continue  # plotly's own theme
            bare = OWN_MARKUP.sub("", text)
            assert "<" not in bare and ">" not in bare, (builder, where, text)
            assert not [p for p in markup.PAYLOADS if p in text], (builder, where, text)
        if builder == "trajectories_3d":
            zones = [t for t in doc["data"] if t.get("meta") == "no-fly zone"]
            names = [html.unescape(t["name"]) for t in zones]
            assert names == [zone_label(k, z) for k, z in enumerate(inst.zones)]
        title = html.unescape(doc["layout"]["title"]["text"])
        assert title in (markup.NAME, "Pareto front", "error along the flown path"), title


@given(st.text())
def test_plotly_text_reads_back_and_holds_no_markup(text):
    """plotly_text leaves no markup character but in character references, which decode to
    the text given."""
    shown = plotly_text(text)
    assert not set(re.sub(r"&#\d+;", "", shown)) & set("&<>\"'%{}")
    assert html.unescape(shown) == text


def correction_ids(fig):
    """The ids of the correction points a 3-D figure draws by kind (its points' traces)."""
    return [int(i) for t in fig.data if t.meta in ("vertical", "horizontal") for i in t.customdata]


def test_past_the_limit_a_sample_is_drawn_with_every_path_point(dataset1, drawn):
    """With more correction points than ``drawn``, the 3-D view draws that many: every point
    of every path among them, each kind's legend entry saying how many of how many, the
    unreliable rings only on drawn points; the same sample each time."""
    reports = [p.report for p in drawn["tradeoff"]]
    fig = trajectories_3d(dataset1, reports, drawn=100)
    ids = correction_ids(fig)
    assert len(ids) == len(set(ids)) == 100
    on_paths = {p for r in reports for p in r.path[1:-1]}
    assert on_paths <= set(ids)
    for t in fig.data:
        if t.meta in ("vertical", "horizontal"):
            every = int((dataset1.kinds == getattr(uavplan.Kind, t.meta.upper())).sum())
            assert t.name.endswith(f"({len(t.customdata):,} of {every:,} drawn)")
    (rings,) = [t for t in fig.data if t.meta == "unreliable"]
    assert set(rings.customdata) <= set(ids)
    assert rings.name.endswith(f"of {int(dataset1.unreliable.sum()):,} drawn)")
    assert correction_ids(trajectories_3d(dataset1, reports, drawn=100)) == ids
    lines = [t for t in fig.data if t.meta == PATH_META]
    assert [len(t.x) for t in lines] == [len(r.path) for r in reports]  # the paths whole


def test_under_the_limit_every_point_is_drawn(dataset1, drawn):
    """At or under the limit, or with no limit, every correction point is drawn and no legend
    entry speaks of a sample."""
    reports = [p.report for p in drawn["front"]]
    every = dataset1.n - 2
    for limit in (every, None):
        fig = trajectories_3d(dataset1, reports, drawn=limit)
        ids = correction_ids(fig)
        assert len(ids) == every
        assert set(ids) == {
            int(i)
            for i, k in zip(dataset1.ids, dataset1.kinds)
            if k in (uavplan.Kind.VERTICAL, uavplan.Kind.HORIZONTAL)
        }
        assert not [t.name for t in fig.data if "drawn)" in str(t.name)]


def test_the_page_picks_the_path_itself(dataset1, drawn):
    """``menu=False`` draws no dropdown; the figure still says, trace by trace, whose it is."""
    reports = [p.report for p in drawn["front"]]
    fig = sawtooth_figure(reports, dataset1.params, menu=False)
    assert not fig.layout.updatemenus
    owners = fig.layout.meta["owners"]
    assert len(owners) == len(fig.data)
    assert [t.meta == "limit" for t in fig.data] == [o == -1 for o in owners]
