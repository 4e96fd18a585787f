"""Tests of the interactive HTML report (uavplan.report): self-contained, one 3-D trace per front
point, the limits, the certificate's provenance; and the page rendered in headless Chromium."""

from __future__ import annotations

import base64
import html
import json
import re
from html.parser import HTMLParser
from pathlib import Path

import browser
import markup
import numpy as np
import pytest

import uavplan
from uavplan.html_report import plotly_bundle
from uavplan.model.files import OutputError
from uavplan.plotting import interactive
from uavplan.plotting.interactive import PATH_META
from uavplan.plotting.zones import zone_label
from uavplan.solvers.certificates.certificate import instance_digest

ROOT = Path(__file__).resolve().parents[2]
SCREENSHOTS = ROOT / "build" / "screenshots"

NO_BROWSER = browser.missing()


class Resources(HTMLParser):
    """Every resource a page loads: script src, link href, img/iframe/source src, CSS url()."""

    def __init__(self) -> None:
        super().__init__()
        self.loaded: list[str] = []
        self._in_style = False

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if tag == "script" and a.get("src"):
            self.loaded.append(f"script {a['src']}")
        if tag == "link" and a.get("href"):
            self.loaded.append(f"link {a['href']}")
        if tag in ("img", "iframe", "source", "video", "audio", "embed") and a.get("src"):
            self.loaded.append(f"{tag} {a['src']}")
        self._in_style = tag == "style"

    def handle_endtag(self, tag):
        self._in_style = False

    def handle_data(self, data):
        if self._in_style:
            self.loaded += [f"css {u}" for u in re.findall(r"url\(([^)]*)\)|@import", data)]


def values(trace: dict, key: str) -> list:
    """A trace's array: a JSON list, or plotly's base64 binary form (``bdata``, ``dtype``)."""
    array = trace[key]
    if isinstance(array, dict):
        return np.frombuffer(base64.b64decode(array["bdata"]), dtype=array["dtype"]).tolist()
    return list(array)


def islands(text: str) -> dict[str, object]:
    """The page's JSON islands (<script type="application/json" id=...>), parsed."""
    found = re.findall(r'<script type="application/json" id="([^"]+)">(.*?)</script>', text, re.S)
    return {key: json.loads(body) for key, body in found}


@pytest.fixture(scope="module")
def page(dataset1, tmp_path_factory):
    """Data set 1's Problem 1 front written as a report, with its certificate."""
    folder = tmp_path_factory.mktemp("report")
    result = uavplan.solve(dataset1, certificate=folder / "c.json", source="dataset1")
    certificate = uavplan.read_certificate(folder / "c.json")
    path = uavplan.report(dataset1, result, folder / "report.html", certificate=certificate)
    return path, result, certificate


def test_the_page_loads_nothing_from_anywhere(page):
    """No script, stylesheet, font or image is loaded by URL: plotly.js is inlined."""
    path, _, _ = page
    text = path.read_text(encoding="utf-8")
    parser = Resources()
    parser.feed(text)
    assert parser.loaded == []
    markup = re.sub(r"<script\b[^>]*>.*?</script>", "<script></script>", text, flags=re.S)
    assert not re.search(r"""(src|href)\s*=\s*["']?(https?:)?//""", markup)
    bundle, _ = plotly_bundle()
    assert "Plotly.newPlot" in text and bundle in text  # plotly.js itself is in the page, once
    assert text.count("Copyright 2012-") == 1


def test_the_page_inlines_the_partial_bundle_while_its_major_is_plotly_pys(monkeypatch):
    """The gl3d bundle (scatter, scatter3d, mesh3d: every trace the report draws) is inlined
    while its major version is that of the plotly.js plotly.py writes its figures for; the
    full bundle otherwise."""
    import plotly.offline

    from uavplan import html_report

    shipped = plotly.offline.get_plotlyjs_version()
    text, what = plotly_bundle()
    assert what.endswith("(gl3d bundle)") and what.split()[1].split(".")[0] == shipped[0]
    assert len(text) < len(plotly.offline.get_plotlyjs()) / 2
    assert text.startswith("/**\n* plotly.js (gl3d - minified)")
    html_report.plotly_bundle.cache_clear()
    monkeypatch.setattr(plotly.offline, "get_plotlyjs_version", lambda: "99.0.0")
    try:
        assert plotly_bundle() == (plotly.offline.get_plotlyjs(), "plotly.js 99.0.0")
    finally:
        html_report.plotly_bundle.cache_clear()


def test_one_3d_trace_per_front_point(page, dataset1):
    """The 3-D figure holds one line trace per front point, and the points by kind, drawn in
    single precision (km), to within 10 cm."""
    path, result, _ = page
    fig = islands(path.read_text(encoding="utf-8"))["fig-3d-data"]
    paths = [t for t in fig["data"] if t["type"] == "scatter3d" and t.get("meta") == PATH_META]
    assert len(paths) == len(result.front) == 2
    assert {t.get("meta") for t in fig["data"]} >= {"vertical", "horizontal", "start", "end"}
    assert "unreliable" not in {t.get("meta") for t in fig["data"]}  # Problem 1: not marked
    drawn = [t for t in fig["data"] if t["type"] == "scatter3d"]
    assert {t[axis]["dtype"] for t in drawn for axis in "xyz"} == {"f4"}  # drawing precision
    first = result.front[0].report
    a, b = (dataset1.coords[dataset1.row_of(p)] / 1000 for p in (first.path[0], first.path[-1]))
    line = np.column_stack([values(paths[0], axis) for axis in "xyz"])
    np.testing.assert_allclose(line[[0, -1]], [a, b], atol=1e-4)  # 10 cm


def test_the_sawtooth_has_the_five_limits(page, dataset1):
    """The error figure draws α1, α2, β1, β2 and θ at the instance's values, and says which
    path each of its traces belongs to."""
    path, result, _ = page
    fig = islands(path.read_text(encoding="utf-8"))["fig-sawtooth-data"]
    drawn = [t for t in fig["data"] if t.get("meta") == "limit"]
    limits = {t["name"].split(" = ")[0]: values(t, "y") for t in drawn}
    p = dataset1.params
    assert limits == {
        "α1": [p.alpha1] * 2,
        "α2": [p.alpha2] * 2,
        "β1": [p.beta1] * 2,
        "β2": [p.beta2] * 2,
        "θ": [p.theta] * 2,
    }
    owners = fig["layout"]["meta"]["owners"]
    assert len(owners) == len(fig["data"]) and set(owners) == {-1, *range(len(result.front))}


def test_one_path_picker(page):
    """The page picks the path in one place: one <select>, one option per front point, and
    no figure with a dropdown of its own."""
    path, result, _ = page
    text = path.read_text(encoding="utf-8")
    found = Elements()
    found.feed(text)
    assert [tag for tag, _ in found.tags].count("select") == 1
    assert text.count("<option ") == len(result.front)
    for key, doc in islands(text).items():
        if key.startswith("fig-"):
            assert not doc["layout"].get("updatemenus"), key


def test_the_provenance_is_the_certificates(page, dataset1):
    """The page shows and embeds the certificate: the instance's SHA-256, method, status."""
    path, result, certificate = page
    text = path.read_text(encoding="utf-8")
    embedded = islands(text)["certificate"]
    assert embedded == certificate
    assert embedded["instance"]["sha256"] == instance_digest(dataset1)
    assert f"<code>{instance_digest(dataset1)}</code>" in text
    assert certificate["solve"]["started"] in text and "not recorded" not in text
    assert uavplan.verify(embedded).holds
    for leg in result.front[0].report.legs:
        assert f"<td>{leg.target}</td>" in text  # the per-leg table


def test_without_a_certificate_one_is_built_and_says_so(dataset1, tmp_path):
    """From a result alone the provenance is still the instance's digest, its times marked not
    recorded; a certificate of another instance is refused."""
    result = uavplan.solve(dataset1)
    text = uavplan.report_html(dataset1, result)
    assert islands(text)["certificate"]["instance"]["sha256"] == instance_digest(dataset1)
    assert "not recorded" in text
    other = uavplan.load("dataset2")
    with pytest.raises(ValueError, match="of another instance"):
        uavplan.report_html(other, result, islands(text)["certificate"])


def test_problem_3_marks_the_unreliable_points(dataset1):
    """In Problem 3 the unreliable correction points are drawn as their own trace."""
    result = uavplan.solve(dataset1, problem=3)
    fig = islands(uavplan.report_html(dataset1, result))["fig-3d-data"]
    (marked,) = [t for t in fig["data"] if t.get("meta") == "unreliable"]
    assert len(values(marked, "x")) == int(dataset1.unreliable.sum())


def test_the_zones_are_drawn_and_listed(dataset1):
    """A report of an instance with zones draws each as a mesh and lists it; one without has
    no zone trace and no zone table."""
    zones = [
        uavplan.Sphere(54866, 54809, 8552, 1500, name="sphere"),
        uavplan.Cylinder(67858, 55271, 800),
    ]
    inst = dataset1.with_zones(zones)
    text = uavplan.report_html(inst, uavplan.solve(inst))
    fig = islands(text)["fig-3d-data"]
    meshes = [t for t in fig["data"] if t.get("meta") == "no-fly zone"]
    assert [(t["type"], html.unescape(t["name"])) for t in meshes] == [
        ("mesh3d", "no-fly zone 0 'sphere'"),
        ("mesh3d", "no-fly zone 1"),
    ]
    assert "cylinder at (67858, 55271) of radius 800 m" in meshes[1]["hovertemplate"]
    assert '<table class="zones">' in text and "<th>no-fly zones</th><td>2</td>" in text
    plain = uavplan.report_html(dataset1, uavplan.solve(dataset1))
    assert not [t for t in islands(plain)["fig-3d-data"]["data"] if t.get("meta") == "no-fly zone"]
    assert '<table class="zones">' not in plain and "<th>no-fly zones</th><td>0</td>" in plain


def test_a_bad_suffix_is_refused_before_drawing(dataset1, tmp_path):
    """Only .html is written; anything else is an OutputError and nothing appears."""
    result = uavplan.solve(dataset1)
    with pytest.raises(OutputError, match=r"\.html"):
        uavplan.report(dataset1, result, tmp_path / "report.png")
    assert list(tmp_path.iterdir()) == []


@pytest.mark.skipif(NO_BROWSER is not None, reason=str(NO_BROWSER))
def test_the_report_renders_in_chromium(page):
    """In headless Chromium, offline: no JavaScript or console error, every plot drawn (the
    3-D one in WebGL), and screenshots of the page and of the 3-D view turned two ways."""
    path, _, _ = page
    shot = SCREENSHOTS / "report.png"
    errors = browser.check_page(path, shot, rotate=True)
    assert errors == []
    for saved in (shot, browser.angled(shot, 1), browser.angled(shot, 2)):
        assert saved.stat().st_size > 10_000, saved
    assert browser.angled(shot, 1).read_bytes() != browser.angled(shot, 2).read_bytes()


@pytest.mark.skipif(NO_BROWSER is not None, reason=str(NO_BROWSER))
def test_the_browser_check_sees_errors(tmp_path):
    """check_page reports an uncaught exception, a console error, a dialog, a request off the
    machine and a figure never drawn: the clean verdict above is not vacuous."""
    bad = tmp_path / "bad.html"
    bad.write_text(
        "<!DOCTYPE html><html><body>"
        '<div class="figure" id="f" data-figure="f-data"></div>'
        '<script src="https://example.invalid/x.js"></script>'
        "<script>alert('hi'); console.error('boom'); undefinedFunction();</script>"
        "</body></html>",
        encoding="utf-8",
    )
    errors = " | ".join(browser.check_page(bad))
    expected = ("JavaScript error", "console error: boom", "dialog opened: alert 'hi'")
    for words in (*expected, "network request", "never drawn"):
        assert words in errors


class Elements(HTMLParser):
    """Every element a page's markup makes (tag and attributes), and the text of its title
    and first heading."""

    def __init__(self) -> None:
        super().__init__(convert_charrefs=True)
        self.tags: list[tuple[str, dict[str, str | None]]] = []
        self.text: dict[str, str] = {}
        self._open: str | None = None

    def handle_starttag(self, tag, attrs):
        self.tags.append((tag, dict(attrs)))
        self._open = tag if tag in ("title", "h1") and tag not in self.text else None

    def handle_endtag(self, tag):
        self._open = None

    def handle_data(self, data):
        if self._open:
            self.text[self._open] = self.text.get(self._open, "") + data


@pytest.fixture(scope="module")
def hostile_page(dataset1, tmp_path_factory):
    """A report of data set 1 named, and with zones named, with links, scripts, images,
    template fields and a ``</script>``: the page, the instance and its title."""
    inst = markup.hostile(dataset1)
    result = uavplan.solve(inst)
    path = uavplan.report(inst, result, tmp_path_factory.mktemp("hostile") / "report.html")
    title = f"{inst.name}: Problem {result.problem}, {result.objective} ({result.method})"
    return path, inst, title


def test_names_are_text_in_the_markup(hostile_page):
    """The page's markup makes no element from a name: no link, image or extra script; the
    title and heading read as the name; every JSON island parses back, the certificate with
    the name as it is, and no figure string holds markup but plotly's <extra>."""
    path, inst, title = hostile_page
    text = path.read_text(encoding="utf-8")
    found = Elements()
    found.feed(text)
    tags = [tag for tag, _ in found.tags]
    assert "a" not in tags and "img" not in tags
    assert tags.count("script") == 6  # plotly.js, three figures, the certificate, the page's
    assert not [a for _, attrs in found.tags for a in attrs if a.startswith("on")]
    assert found.text == {"title": title, "h1": title}
    embedded = islands(text)
    assert embedded["certificate"]["instance"]["name"] == markup.NAME
    assert [z["name"] for z in embedded["certificate"]["instance"]["zones"]] == [
        z.name for z in markup.ZONES
    ]
    for key in ("fig-front-data", "fig-3d-data", "fig-sawtooth-data"):
        for where, value in markup.strings(embedded[key]):
            if ".template." not in where:
                assert not re.search("[<>]", re.sub("</?extra>", "", value)), (key, where)


def test_a_source_path_is_shown_without_its_controls(dataset1, tmp_path):
    """A path as given, which no rule for names judged, is shown with a bidirectional control
    as its escape: the page holds no such character, the certificate in it keeps the path."""
    source = "data/report\u202egpj.csv"
    result = uavplan.solve(dataset1, certificate=tmp_path / "c.json", source=source)
    document = uavplan.read_certificate(tmp_path / "c.json")
    text = uavplan.report_html(dataset1, result, document)
    assert "\u202e" not in text
    assert "<th>source</th><td>data/report\\u202egpj.csv</td>" in text
    assert islands(text)["certificate"]["instance"]["source"] == source


PROBE = """
() => {
  const outside = [];
  for (const e of document.querySelectorAll("*")) {
    for (const a of e.attributes) {
      if (a.name !== "data-unformatted" && /example\\.invalid|owned|alert/.test(a.value))
        outside.push(`${e.tagName} ${a.name}`);
      if (/^on/i.test(a.name)) outside.push(`${e.tagName} ${a.name}`);
    }
  }
  const legend = [...document.querySelectorAll("#fig-3d .legendtext")]
    .filter(t => t.getBBox().width > 0).map(t => t.textContent);
  return {
    title: document.title,
    h1: document.querySelector("h1").textContent,
    named: document.querySelectorAll('a[href*="example.invalid"]').length,
    links: document.querySelectorAll("a").length,
    images: document.querySelectorAll("img, image, iframe, object, embed").length,
    scripts: document.querySelectorAll("script").length,
    outside,
    legend,
  };
}
"""
"""What the rendered page holds: its title and heading as text, the links, images and scripts
in it (plotly writes a legend's link as an SVG ``<a xlink:href>``, which ``a[href]`` misses),
the attributes holding a payload's target or handler, and the legend entries drawn."""


@pytest.mark.skipif(NO_BROWSER is not None, reason=str(NO_BROWSER))
def test_names_stay_text_in_chromium(hostile_page):
    """In headless Chromium the report of an instance and zones named with markup makes no
    link, image or script from them and opens no dialog; the title, heading and each zone's
    legend entry show the names as written."""
    path, inst, title = hostile_page
    with browser.opened(path) as (page, errors):
        browser.open_view(page, "tab-3d")
        page.wait_for_timeout(300)  # an image's error handler would have run by now
        seen = page.evaluate(PROBE)
    assert errors == []
    assert (seen["named"], seen["links"], seen["images"], seen["scripts"]) == (0, 0, 0, 6)
    assert seen["outside"] == []
    assert (seen["title"], seen["h1"]) == (title, title)
    zones = [zone_label(k, z) for k, z in enumerate(inst.zones)]
    assert seen["legend"][: len(zones)] == zones


@pytest.mark.skipif(NO_BROWSER is not None, reason=str(NO_BROWSER))
def test_the_probe_sees_a_link_made_from_a_name(dataset1, tmp_path, monkeypatch):
    """With the figures' escaping undone, the same probe finds the zone's link in the legend:
    the inert verdict above is not vacuous."""
    monkeypatch.setattr(interactive, "_MARKUP", {})
    inst = markup.hostile(dataset1)
    path = uavplan.report(inst, uavplan.solve(inst), tmp_path / "raw.html")
    with browser.opened(path) as (page, _):
        browser.open_view(page, "tab-3d")
        seen = page.evaluate(PROBE)
    assert seen["links"] == 1 and seen["named"] == 0  # an SVG link: xlink:href, not href
    assert seen["outside"] == ["a xlink:href"]
    assert seen["legend"][0] == "no-fly zone 0 'x'"


@pytest.mark.parametrize("problem", [1, 2, 3])
def test_the_leg_table_is_laid_out_as_pandas_writes_it(dataset1, problem):
    """The report's per-leg table, written without pandas, is the very HTML of
    ``table().to_html(...)`` for a feasible path and an infeasible one (whose violations
    hold markup characters), in each problem's columns."""
    from uavplan.html_report import leg_table

    paths = ([0, 503, 294, 91, 607, 540, 250, 340, 277, 612], [0, 503, 612], [0, 612])
    for path in paths:
        report = uavplan.check(dataset1, path, problem=problem)
        expected = report.table().to_html(
            index=False, border=0, float_format=lambda x: f"{x:.4f}", na_rep="—"
        )
        assert leg_table(report) == expected, (problem, path)
    assert any("<" in v or ">" in v for v in uavplan.check(dataset1, [0, 612]).violations)


def test_a_thinned_view_says_so_and_keeps_the_data(dataset1, monkeypatch):
    """Past the limit the 3-D view draws a sample with every point of every path, the page
    says how many of how many; the leg tables and the certificate are of the whole paths."""
    total = dataset1.n - 2
    whole = uavplan.report_html(dataset1, uavplan.solve(dataset1))
    assert f"All {total:,} correction points are drawn." in whole
    monkeypatch.setattr(interactive, "DRAWN_POINTS", 100)
    result = uavplan.solve(dataset1, problem=3)
    text = uavplan.report_html(dataset1, result)
    assert f"100 of the {total:,} correction points are drawn" in text
    fig = islands(text)["fig-3d-data"]
    ids = [i for t in fig["data"] if t.get("meta") in ("vertical", "horizontal")
           for i in values(t, "customdata")]  # fmt: skip
    assert len(ids) == 100
    for point in result.front:
        assert set(point.report.path[1:-1]) <= set(ids)
        for leg in point.report.legs:
            assert f"<td>{leg.target}</td>" in text
    paths = [p["path"] for p in islands(text)["certificate"]["front"]]
    assert paths == [list(p.report.path) for p in result.front]


SELECTED = """
() => {
  const saw = document.getElementById("fig-sawtooth");
  const owners = saw.layout.meta.owners;
  const shown = owners.filter((o, i) => o !== -1 && saw.data[i].visible !== false);
  const scene = document.getElementById("fig-3d");
  return {
    select: document.getElementById("path-select").value,
    errors: [...new Set(shown)],
    legs: [...document.querySelectorAll("div.legs[data-point]")]
      .filter(d => !d.hidden).map(d => Number(d.dataset.point)),
    widths: scene.data ? scene.data.filter(t => t.meta === "front point").map(t => t.line.width)
                       : null,
  };
}
"""
"""Which path each view shows: the picker's value, the error figure's visible paths, the leg
table shown, and the 3-D paths' line widths (the selected one wider)."""

FRONT_POINT = """
(index) => {
  const d = document.getElementById("fig-front");
  const trace = d._fullData.find(t => t.meta === "front point");
  const xa = d._fullLayout.xaxis, ya = d._fullLayout.yaxis;
  const box = d.querySelector(".nsewdrag").getBoundingClientRect();
  return [box.left + xa.l2p(trace.x[index]), box.top + ya.l2p(trace.y[index])];
}
"""
"""Where, in the page's pixels, the front figure draws its ``index``-th point."""


@pytest.mark.skipif(NO_BROWSER is not None, reason=str(NO_BROWSER))
def test_the_one_picker_drives_every_view(page):
    """Choosing the second path shows its errors and its legs and draws it wider in the 3-D
    view (made after the choice); a click on the first front point picks the first path in
    every view, the picker included."""
    path, result, _ = page
    assert len(result.front) == 2
    with browser.opened(path) as (tab, errors):
        browser.open_view(tab, "tab-errors")
        tab.select_option("#path-select", "1")
        before_3d = tab.evaluate(SELECTED)
        browser.open_view(tab, "tab-3d")
        chosen = tab.evaluate(SELECTED)
        browser.open_view(tab, "tab-errors")
        tab.locator("#fig-front").scroll_into_view_if_needed()
        x, y = tab.evaluate(FRONT_POINT, 0)
        tab.mouse.move(x, y)
        tab.mouse.click(x, y)
        tab.wait_for_function("() => document.getElementById('path-select').value === '0'")
        clicked = tab.evaluate(SELECTED)
    assert errors == []
    assert (before_3d["select"], before_3d["errors"], before_3d["legs"]) == ("1", [1], [1])
    assert chosen == {"select": "1", "errors": [1], "legs": [1], "widths": [4, 9]}
    assert clicked == {"select": "0", "errors": [0], "legs": [0], "widths": [9, 4]}
