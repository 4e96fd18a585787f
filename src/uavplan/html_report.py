"""The interactive report: one self-contained HTML file of an answer, readable offline.

``uavplan report INSTANCE [solve options] -o REPORT.html`` and :func:`report` write one page:

- the front (corrections against length), each point clickable;
- every front path in rotatable 3-D, with the correction points by kind (the unreliable ones
  marked in Problem 3) and the instance's no-fly zones as translucent surfaces, each hover
  naming its zone as the checker does, with a table of the zones below;
- the error sawtooth of the selected path (vertical and horizontal error along the flown
  length) against the limits α1, α2, β1, β2 and θ, and its per-leg table
  (:meth:`CheckReport.table <uavplan.model.check_report.CheckReport.table>`);
- the provenance, from the answer's certificate (:mod:`uavplan.solvers.certificates.certificate`):
the
  instance's name, SHA-256 and parameters, the versions, the method, the status and the times.
  The certificate itself is embedded, as JSON, in ``<script id="certificate">``.

Every name is shown as text, never as markup: the page's own HTML escapes it (and shows any
character the rule for names refuses, in a path as given say, as its escape), the figures
write it through :func:`~uavplan.plotting.interactive.plotly_text` (plotly.js draws a subset
of HTML in legends, hover labels and titles), and the JSON in each ``<script>`` has every
``<`` as ``\\u003c``, so no string in it ends the element.

The figures are plotly's (:mod:`uavplan.plotting.interactive`: WebGL 3-D rotation in a static
file). plotly.js is inlined once, as its gl3d partial bundle (scatter, scatter3d and mesh3d are
all the page draws; :func:`plotly_bundle`), and the page asks for no script, stylesheet or font
from anywhere, so it works from a USB stick or an air-gapped machine; data set 1's page is
about 1.8 MB, nearly all of it plotly.js.

One picker chooses the path (a click on a front point does the same); the views of it are
tabs, and a view's figure is made when its tab is first opened, so that the page draws the
front and the errors first and the WebGL scene (the costly figure) only when asked for. A
page marks ``performance.mark("uavplan:script")`` as its own script starts (plotly.js
evaluated, the page parsed), ``"uavplan:drawn"`` when its first view is drawn and
``"uavplan:drawn fig-3d"`` when the 3-D view is (``benchmarks/report_render.py`` reads them).
Past :data:`~uavplan.plotting.interactive.DRAWN_POINTS` correction points the 3-D view draws a
sample of them, always with every point of every path, and says how many it draws of how many;
the embedded certificate, the tables and the errors are of the whole instance.
"""

from __future__ import annotations

import functools
import html
import json
import math
import os
import re
from importlib.metadata import version
from importlib.resources import files
from pathlib import Path
from typing import Any

from .model import CheckReport, Instance, Kind
from .model.accepted_input import visible
from .model.files import atomic_path, check_target
from .solvers import Result
from .solvers.certificates.certificate import certificate_of, instance_digest, now
from .solvers.pipeline.registry import CERTIFY, OBJECTIVES, find
from .solvers.pipeline.task import make_task

SUFFIX = ".html"

_STYLE = """
body { font-family: system-ui, -apple-system, "Segoe UI", Roboto, Helvetica, Arial, sans-serif;
       margin: 0 auto; max-width: 1200px; padding: 0 1.2em 3em; color: #222; }
h1 { font-size: 1.5em; margin: 0.8em 0 0.2em; } h2 { font-size: 1.15em; margin-top: 1.6em; }
.lead { color: #555; margin-top: 0; } .figure { width: 100%; min-height: 360px; }
table { border-collapse: collapse; font-size: 0.85em; margin: 0.4em 0; }
th, td { border-bottom: 1px solid #ddd; padding: 0.2em 0.6em; text-align: right; }
th { background: #f4f4f4; } td.text, th.text { text-align: left; }
.provenance td { text-align: left; } .provenance th { text-align: left; width: 14em; }
code { font-size: 0.95em; } .note { color: #8a5a00; } .legs { overflow-x: auto; }
label { font-weight: 600; margin-right: 0.5em; } select { font-size: 1em; }
.picker { position: sticky; top: 0; background: #fff; padding: 0.4em 0; z-index: 10;
          border-bottom: 1px solid #eee; }
.tabs { display: flex; gap: 0.3em; margin-top: 1.4em; border-bottom: 1px solid #bbb; }
.tabs button { font: inherit; padding: 0.35em 0.9em; border: 1px solid #bbb;
               border-bottom: none; background: #f4f4f4; cursor: pointer; }
.tabs button[aria-selected="true"] { background: #fff; font-weight: 600;
                                     margin-bottom: -1px; padding-bottom: calc(0.35em + 1px); }
"""

_SCRIPT = """
(function () {
  "use strict";
  performance.mark("uavplan:script");
  var config = {responsive: true, displaylogo: false};
  var made = {};
  var current = 0;
  var select = document.getElementById("path-select");
  var tabs = [].slice.call(document.querySelectorAll('[role="tab"]'));
  function apply(div) {
    if (div.id === "fig-sawtooth") {
      var owners = (div.layout.meta || {}).owners || [];
      Plotly.restyle(div, {visible: owners.map(function (o) {
        return o === -1 || o === current;
      })});
    } else if (div.id === "fig-3d") {
      var paths = [], widths = [];
      div.data.forEach(function (trace, i) {
        if (trace.meta === "front point") {
          widths.push(paths.length === current ? 9 : 4);
          paths.push(i);
        }
      });
      if (paths.length) { Plotly.restyle(div, {"line.width": widths}, paths); }
    }
    return div;
  }
  function draw(div) {
    if (!made[div.id]) {
      var fig = JSON.parse(document.getElementById(div.dataset.figure).textContent);
      made[div.id] = Plotly.newPlot(div, fig.data, fig.layout, config).then(function () {
        apply(div);
        performance.mark("uavplan:drawn " + div.id);
        return div;
      });
    } else if (div._fullLayout) {
      Plotly.Plots.resize(div);
    }
    return made[div.id];
  }
  function figuresIn(element) {
    return [].slice.call(element.querySelectorAll("div.figure[data-figure]"));
  }
  function open(tab) {
    var panel = null;
    tabs.forEach(function (t) {
      var on = t === tab;
      var view = document.getElementById(t.getAttribute("aria-controls"));
      t.setAttribute("aria-selected", on ? "true" : "false");
      view.hidden = !on;
      if (on) { panel = view; }
    });
    return Promise.all(figuresIn(panel).map(draw));
  }
  function show(index) {
    current = Number(index);
    if (select) { select.value = String(current); }
    document.querySelectorAll("div.legs[data-point]").forEach(function (div) {
      div.hidden = Number(div.dataset.point) !== current;
    });
    Object.keys(made).forEach(function (id) { made[id].then(apply); });
  }
  if (select) { select.addEventListener("change", function () { show(select.value); }); }
  tabs.forEach(function (tab) {
    tab.addEventListener("click", function () { open(tab); });
  });
  var first = figuresIn(document).filter(function (div) {
    return !div.closest('[role="tabpanel"]');
  }).map(draw);
  var shown = tabs.filter(function (t) { return t.getAttribute("aria-selected") === "true"; });
  if (shown.length) { first.push(open(shown[0])); }
  var front = document.getElementById("fig-front");
  Promise.all(first).then(function () {
    if (front && front.on) {
      front.on("plotly_click", function (e) {
        var p = e.points && e.points[0];
        if (p && p.data.meta === "front point") { show(p.pointIndex); }
      });
    }
    performance.mark("uavplan:drawn");
    document.body.dataset.drawn = "true";
  });
  window.uavplanReport = {
    show: show,
    open: function (id) { return open(document.getElementById(id)); },
  };
})();
"""


def _text(value: str) -> str:
    """``value`` as text of the page: its markup escaped, and any character the rule for
    names refuses (a bidirectional control in a path as given) shown as its escape."""
    return html.escape(visible(value))


def _json_island(element_id: str, text: str) -> str:
    """A ``<script type="application/json">`` holding the JSON document ``text``, as data.

    Every ``<`` is written as the JSON escape ``\\u003c``: JSON has ``<`` only inside strings,
    where the escape reads back as the same character, and the HTML parser then meets no
    ``</script>`` that would end the element, nor a ``<!--`` that would change how it looks
    for the end (``<\\!--`` would not be JSON).
    """
    safe = text.replace("<", "\\u003c")
    return f'<script type="application/json" id="{element_id}">{safe}</script>'


def _task_of(result: Result) -> Any:
    """The task a result answers, rebuilt from what the result records (its options then are
    the method's defaults)."""
    exact = result.method == CERTIFY or find(result.problem, result.method).exact
    objective = result.objective if exact and result.objective in OBJECTIVES else None
    return make_task(
        result.problem,
        result.method,
        objective,
        turning=result.turning,
        reliability=result.reliability,
    )


PARTIAL_BUNDLE = "plotly-gl3d.min.js"
"""plotly.js's gl3d partial bundle (scatter, scatter3d, mesh3d, and the other 3-D traces), at
``uavplan/plotting/js/`` (``scripts/plotly_bundle.py`` fetches it at plotly.py's version)."""


@functools.lru_cache(maxsize=1)
def plotly_bundle() -> tuple[str, str]:
    """The plotly.js the page inlines, and what it is.

    The gl3d partial bundle (1.8 MB) while its major version is that of the plotly.js which
    plotly.py ships (the figures' JSON is written for it); plotly.py's full bundle (4.8 MB)
    otherwise.
    """
    import plotly.offline

    shipped = plotly.offline.get_plotlyjs_version()
    partial = (files("uavplan.plotting") / "js" / PARTIAL_BUNDLE).read_text(encoding="utf-8")
    found = re.search(r"v(\d+)\.(\d+)\.(\d+)", partial[:200])
    if found is not None and found.group(1) == shipped.split(".")[0]:
        return partial, f"plotly.js {found.group(0)[1:]} (gl3d bundle)"
    return plotly.offline.get_plotlyjs(), f"plotly.js {shipped}"


def report_html(
    instance: Instance, result: Result, certificate: dict[str, Any] | None = None
) -> str:
    """The report of ``result`` on ``instance`` as one self-contained HTML document.

    Parameters
    ----------
    instance, result
        What was solved, and the answer (:func:`uavplan.solve`).
    certificate
        The answer's certificate document (:func:`uavplan.read_certificate`, or the document
        ``uavplan.solve(..., certificate=...)`` wrote). Without it one is built from the
        result alone (:func:`~uavplan.solvers.certificates.certificate.certificate_of`): its options
        are then the method's defaults and its times the report's, and the page says so.

    Raises
    ------
    ValueError
        If ``certificate`` is of another instance (its SHA-256 differs).
    """
    from .model.extras import needs

    with needs("uavplan.report"):
        from .plotting import interactive
        from .plotting.flown import path_label
        from .plotting.interactive import front_figure, sawtooth_figure, trajectories_3d

    rebuilt = certificate is None
    if certificate is None:
        stamp = now()
        certificate = certificate_of(
            instance, result, _task_of(result), started=stamp, finished=stamp
        )
    digest = instance_digest(instance)
    if certificate["instance"]["sha256"] != digest:
        raise ValueError(
            f"certificate: of another instance (SHA-256 {certificate['instance']['sha256']}, "
            f"{instance.name}'s is {digest})"
        )
    reports = [p.report for p in result.front]
    labels = [path_label(r) for r in reports]
    title = f"{instance.name}: Problem {result.problem}, {result.objective} ({result.method})"
    figures = {
        "fig-front": front_figure(result.front, title="front: corrections against length"),
        "fig-3d": trajectories_3d(
            instance,
            reports,
            labels=labels,
            title="paths in 3-D",
            drawn=interactive.DRAWN_POINTS,
        ),  # fmt: skip
        "fig-sawtooth": sawtooth_figure(reports, instance.params, labels=labels, menu=False),
    }
    script, _ = plotly_bundle()
    parts = [
        "<!DOCTYPE html>",
        '<html lang="en"><head><meta charset="utf-8">',
        '<meta name="viewport" content="width=device-width, initial-scale=1">',
        f"<title>{_text(title)}</title>",
        f"<style>{_STYLE}</style>",
        f'<script type="text/javascript">{script}</script>',
        "</head><body>",
        f"<h1>{_text(title)}</h1>",
        f'<p class="lead">{_text(_lead(result))}</p>',
    ]
    if result.front:
        parts += _figure_blocks(labels, _drawn_note(instance, reports), _zone_table(instance))
        parts += _leg_tables(reports)
        parts.append("</section>")
    else:
        parts.append("<p><strong>No path.</strong> The answer holds no front point.</p>")
    parts += _provenance(certificate, rebuilt)
    for element_id, fig in figures.items():
        parts.append(_json_island(f"{element_id}-data", fig.to_json()))
    parts.append(_json_island("certificate", json.dumps(certificate, allow_nan=False)))
    parts += [f"<script>{_SCRIPT}</script>", "</body></html>", ""]
    return "\n".join(parts)


def _lead(result: Result) -> str:
    reason = f" ({result.reason})" if result.reason else ""
    points = len(result.front)
    return (
        f"status {result.status.value}{reason}; {points} front point{'s' * (points != 1)}; "
        f"solved in {result.runtime:.3f} s"
    )


def _zone_table(instance: Instance) -> list[str]:
    """The instance's no-fly zones, numbered as the checker names them (none: nothing)."""
    if not instance.zones:
        return []
    from .plotting.zones import zone_label

    rows = "".join(
        f'<tr><td>{k}</td><td class="text">{_text(zone_label(k, zone))}</td>'
        f'<td class="text">{_text(zone.describe())}</td></tr>'
        for k, zone in enumerate(instance.zones)
    )
    head = '<tr><th>zone</th><th class="text">name</th><th class="text">shape</th></tr>'
    return [
        '<p class="lead">No-fly zones (open sets: a path may touch a zone, not enter it):</p>',
        f'<table class="zones">{head}{rows}</table>',
    ]


def _div(element_id: str) -> str:
    return f'<div class="figure" id="{element_id}" data-figure="{element_id}-data"></div>'


def _tab(view: str, label: str, selected: bool) -> str:
    return (
        f'<button type="button" role="tab" id="tab-{view}" aria-controls="view-{view}" '
        f'aria-selected="{"true" if selected else "false"}">{label}</button>'
    )


def _figure_blocks(labels: list[str], drawn: str, zones: list[str]) -> list[str]:
    """The picker, the front, and the two views of the paths as tabs: the errors of the
    selected path with its legs (open first; the leg tables follow, then ``</section>``), and
    the paths in 3-D (made when first opened)."""
    options = "".join(
        f'<option value="{i}">{_text(label)}</option>' for i, label in enumerate(labels)
    )
    return [
        '<p class="picker"><label for="path-select">path</label>'
        f'<select id="path-select">{options}</select> '
        "(or click a point of the front)</p>",
        "<h2>The front</h2>",
        _div("fig-front"),
        '<div class="tabs" role="tablist" aria-label="views of the paths">',
        _tab("errors", "Errors and legs of the selected path", True),
        _tab("3d", "The paths in 3-D", False),
        "</div>",
        '<section id="view-3d" role="tabpanel" aria-labelledby="tab-3d" hidden>',
        "<h2>The paths in 3-D</h2>",
        '<p class="lead">Drag to turn, scroll to zoom; click a legend entry to hide it. '
        "The selected path is drawn wider.</p>",
        f'<p class="lead">{_text(drawn)}</p>',
        _div("fig-3d"),
        *zones,
        "</section>",
        '<section id="view-errors" role="tabpanel" aria-labelledby="tab-errors">',
        "<h2>Errors along the selected path</h2>",
        _div("fig-sawtooth"),
    ]


def _drawn_note(instance: Instance, reports: list[Any]) -> str:
    """How many of the instance's correction points the 3-D view draws."""
    from .plotting import interactive

    kinds = instance.kinds
    correction = (kinds == Kind.VERTICAL) | (kinds == Kind.HORIZONTAL)
    total = int(correction.sum())
    rows = interactive.drawn_rows(instance, reports, interactive.DRAWN_POINTS)
    drawn = int(correction[rows].sum())
    if drawn == total:
        return f"All {total:,} correction points are drawn."
    return (
        f"{drawn:,} of the {total:,} correction points are drawn: every point of each path, "
        "and a fixed sample of the others. Only the drawing is thinned; the paths, their "
        "checks and the certificate are of the whole instance."
    )


def _leg_tables(reports: list[Any]) -> list[str]:
    parts = ["<h2>Legs of the selected path</h2>"]
    for i, report in enumerate(reports):
        table = leg_table(report)
        hidden = "" if i == 0 else " hidden"
        parts.append(f'<div class="legs" data-point="{i}"{hidden}>{table}</div>')
    return parts


_ESCAPED = str.maketrans({"&": "&amp;", "<": "&lt;", ">": "&gt;"})


def leg_table(report: CheckReport) -> str:
    """The per-leg table of ``report`` in HTML, as ``report.table().to_html(index=False,
    border=0, float_format=lambda x: f"{x:.4f}", na_rep="—")`` writes it, without pandas
    (whose import was a third of the report's time): floats to four decimals, NaN as a dash,
    text escaped as pandas escapes it."""
    columns = report.columns()
    lines = ['<table class="dataframe">', "  <thead>", '    <tr style="text-align: right;">']
    lines += [f"      <th>{name}</th>" for name in columns]
    lines += ["    </tr>", "  </thead>", "  <tbody>"]
    for leg in report.legs:
        lines.append("    <tr>")
        lines += [f"      <td>{_leg_cell(getattr(leg, name))}</td>" for name in columns]
        lines.append("    </tr>")
    lines += ["  </tbody>", "</table>"]
    return "\n".join(lines)


def _leg_cell(value: Any) -> str:
    if isinstance(value, float):
        return "—" if math.isnan(value) else f"{value:.4f}"
    return str(value).translate(_ESCAPED)


def _row(name: str, value: Any, code: bool = False) -> str:
    text = _text("—" if value is None else str(value))
    cell = f"<code>{text}</code>" if code else text
    return f"<tr><th>{_text(name)}</th><td>{cell}</td></tr>"


def _provenance(doc: dict[str, Any], rebuilt: bool) -> list[str]:
    inst, solve, software = doc["instance"], doc["solve"], doc["software"]
    params = ", ".join(f"{k} = {v:g}" for k, v in inst["parameters"].items())
    versions = ", ".join(f"{k} {v}" for k, v in software.items() if k != "platform")
    rows = [
        _row("instance", inst["name"]),
        _row("source", inst["source"]),
        _row("SHA-256 of the instance", inst["sha256"], code=True),
        _row("SHA-256 of the file", inst["file_sha256"], code=True),
        _row("points", inst["points"]),
        _row("parameters", params),
        _row("no-fly zones", len(inst.get("zones") or [])),
    ]
    if inst["turning"] is not None:
        rows.append(_row("turning", json.dumps(inst["turning"])))
    if inst["reliability"] is not None:
        rows.append(_row("correction model", json.dumps(inst["reliability"])))
    options = json.dumps(solve["options"], sort_keys=True)
    rows += [
        _row("problem", solve["problem"]),
        _row("method", solve["method"]),
        _row("objective", solve["objective"]),
        _row("backend", solve["backend"]),
        _row("formulation", solve["formulation"]),
        _row("options", options + (" (the method's defaults)" if rebuilt else ""), code=True),
        _row("time limit (s)", solve["time_limit"]),
        _row("status", doc["status"] + (f" ({doc['reason']})" if doc["reason"] else "")),
        _row("started (UTC)", "not recorded" if rebuilt else solve["started"]),
        _row("finished (UTC)", "not recorded" if rebuilt else solve["finished"]),
        _row("runtime (s)", f"{solve['runtime_s']:.6g}"),
        _row("software", versions),
        _row("platform", software.get("platform")),
        _row("report drawn with", f"plotly {version('plotly')}, {plotly_bundle()[1]}"),
    ]
    note = (
        '<p class="note">Built from the result alone: pass the certificate of the solve '
        "(uavplan.solve(..., certificate=...)) for its own options and times.</p>"
        if rebuilt
        else ""
    )
    return [
        "<h2>Provenance</h2>",
        f'<p class="lead">From the answer\'s certificate (format {doc["format"]} '
        f"{doc['format_version']}), embedded in this page as JSON.</p>",
        note,
        f'<table class="provenance">{"".join(rows)}</table>',
    ]


def report(
    instance: Instance,
    result: Result,
    path: str | os.PathLike[str],
    *,
    certificate: dict[str, Any] | None = None,
) -> Path:
    """Write the interactive report of ``result`` (:func:`report_html`) to ``path``.

    The file is one self-contained HTML page, written whole or not at all
    (:func:`~uavplan.model.files.atomic_path`); its target is checked before anything is drawn.

    Parameters
    ----------
    instance, result
        What was solved, and the answer (:func:`uavplan.solve`).
    path
        The ``.html`` file to write.
    certificate
        The answer's certificate document (see :func:`report_html`).

    Returns
    -------
    Path
        ``path``.

    Raises
    ------
    OutputError
        (a ``ValueError``) If ``path`` does not end in ``.html`` or cannot be written.
    ValueError
        If ``certificate`` is of another instance.

    Examples
    --------
    >>> import uavplan
    >>> inst = uavplan.load("dataset2")
    >>> uavplan.report(inst, uavplan.solve(inst), "dataset2.html")  # doctest: +SKIP
    PosixPath('dataset2.html')
    """
    check_target(path, SUFFIX)
    text = report_html(instance, result, certificate)
    with atomic_path(path) as tmp, open(tmp, "w", encoding="utf-8") as fh:
        fh.write(text)
    return Path(path)


__all__ = ["PARTIAL_BUNDLE", "SUFFIX", "leg_table", "plotly_bundle", "report", "report_html"]
