"""How big the interactive report is and how long it takes to draw, old and new in one run.

For data set 1 (Problems 1, 2 and 3) and the library's 200 km instance (``uavplan library get
p1-0200km-d061-v50-u25-z000-s1``, 2 446 points; the same three problems), ``uavplan report``
writes the page twice, as a whole process each: with the package at ``--baseline`` (old, a git
revision unpacked with ``git archive`` and put first on ``PYTHONPATH``) and with the working
tree (new); the table gives the command's wall and CPU time (user + system) and the page's
size. Each page is then opened ``--repeat`` times in one headless Chromium (the system's, as
``tests/support/browser.py`` drives it: WebGL in software, no GPU), each time in a new tab:

- ``first render``: from the navigation's start (``performance.timeOrigin``) to the first
  animation frame in which every figure of the page as it opens is drawn (its div is
  plotly's, with a drawn ``.main-svg`` or canvas of non-zero size), polled the same way on both
  pages; the old page draws its three figures at once, the new one the front and the errors;
- ``browser CPU``: the CPU time (user + system) every Chromium process spent meanwhile (from
  ``/proc``), which a busy machine inflates far less than the wall time;
- ``main thread``: the CPU time of the page's main thread meanwhile (Chromium's own count,
  ``Performance.getMetrics``' ``ThreadTime`` in thread ticks): the work that cannot run in
  parallel, and so about what a quiet machine takes where no WebGL is drawn (a 3-D scene's
  drawing is the GPU process's, counted in ``browser CPU`` only);
- ``plotly.js``: for the new page, the time its own script starts (``uavplan:script``: the
  page parsed and plotly.js evaluated), of the first render;
- ``3-D view``: for the new page, from the click on its tab to the frame in which the WebGL
  scene is drawn (the old page drew it in its first render).

Median and best of the repeats; ``old / new``: the ratio of the medians. Then the new
``uavplan report dataset1``'s CPU time phase by phase, in one process (best of
``--repeat``)::

    .venv/bin/python benchmarks/report_render.py [--repeat 5] [--baseline REV] [--csv FILE]

The machine is shared: the load average is printed with the table, and only the ratios and
the CPU times of one run carry over.
"""

from __future__ import annotations

import argparse
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

import pandas as pd
from common import package_at, report

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests" / "support"))

import browser  # noqa: E402  (tests/support: the Chromium the tests drive)

BASELINE = "96693a8"
"""The last revision before the report's bundle, tabs and thinning."""

LIBRARY = "p1-0200km-d061-v50-u25-z000-s1"
"""The library's 200 km instance at the contest's density (2 446 points)."""

DRAWN = """
() => {
  const shown = [...document.querySelectorAll("div.figure[data-figure]")]
    .filter(d => !d.closest("[hidden]"));
  return shown.length > 0 && shown.every(d => d.classList.contains("js-plotly-plot") &&
    [...d.querySelectorAll(".main-svg, canvas")].some(e => e.getBoundingClientRect().width > 0))
    ? performance.now() : false;
}
"""
"""The time (ms since the navigation's start) once every figure shown is drawn, else false."""

WAIT_MS = 600_000
"""How long a page may take to draw before the benchmark gives up on it."""

TICK = os.sysconf("SC_CLK_TCK")


def _children_cpu() -> float:
    used = resource.getrusage(resource.RUSAGE_CHILDREN)
    return used.ru_utime + used.ru_stime


def _tree_cpu() -> float:
    """CPU time (s) of every process below this one (Playwright's driver and Chromium's)."""
    parents: dict[int, tuple[int, float]] = {}
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            stat = Path(f"/proc/{entry}/stat").read_text()
        except OSError:
            continue
        fields = stat.rsplit(")", 1)[1].split()
        parents[int(entry)] = (int(fields[1]), (int(fields[11]) + int(fields[12])) / TICK)
    tree, grew = {os.getpid()}, True
    while grew:
        grew = False
        for pid, (ppid, _) in parents.items():
            if ppid in tree and pid not in tree:
                tree.add(pid)
                grew = True
    return sum(parents[p][1] for p in tree if p != os.getpid())


def _env(pythonpath: Path | None) -> dict[str, str]:
    env = {k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"}
    if pythonpath is not None:
        env["PYTHONPATH"] = str(pythonpath)
    return env


def _write(instance: str, problem: int, out: Path, env: dict[str, str]) -> tuple[float, float]:
    """Run ``uavplan report``; return its wall and CPU time (s)."""
    argv = [sys.executable, "-m", "uavplan", "report", instance, "--problem", str(problem)]
    cpu, began = _children_cpu(), time.perf_counter()
    subprocess.run([*argv, "-o", str(out), "--quiet"], check=True, env=env)
    return time.perf_counter() - began, _children_cpu() - cpu


def _open(context: Any, page_path: Path) -> dict[str, float]:
    """One load of ``page_path`` in a new tab: first render (ms), browser CPU (s), and the
    3-D view's time (ms) when the page has it as a tab."""
    page = context.new_page()
    try:
        page.route(
            "**/*",
            lambda route: (
                route.continue_()
                if route.request.url.startswith(("file:", "data:", "blob:"))
                else route.abort()
            ),
        )
        cdp = context.new_cdp_session(page)
        cdp.send("Performance.enable", {"timeDomain": "threadTicks"})
        cpu = _tree_cpu()
        page.goto(page_path.as_uri(), wait_until="commit")
        first = page.wait_for_function(DRAWN, polling="raf", timeout=WAIT_MS).json_value()
        out = {"first_ms": float(first), "cpu_s": _tree_cpu() - cpu}
        metrics = {m["name"]: m["value"] for m in cdp.send("Performance.getMetrics")["metrics"]}
        out["main_s"] = float(metrics["ThreadTime"])
        script = page.evaluate(
            "() => performance.getEntriesByName('uavplan:script').map(m => m.startTime)"
        )
        if script:
            out["script_ms"] = float(script[0])
        if page.query_selector("#tab-3d") is not None:
            began = page.evaluate("() => performance.now()")
            page.click("#tab-3d")
            done = page.wait_for_function(DRAWN, polling="raf", timeout=WAIT_MS).json_value()
            out["view_3d_ms"] = float(done) - began
            assert page.evaluate("() => performance.getEntriesByName('uavplan:drawn').length")
        return out
    finally:
        page.close()


def _phases(repeat: int) -> list[dict[str, Any]]:
    """The new ``uavplan report dataset1``'s CPU time by phase (best of ``repeat`` processes)."""
    code = r"""
import json, sys, time, tempfile
clock = time.process_time
marks = [("interpreter start-up", clock())]
import uavplan
import uavplan.cli.report_command  # noqa: F401  (what the command imports)
marks.append(("import uavplan and its report command", clock()))
inst = uavplan.load("dataset1")
marks.append(("read data set 1", clock()))
from uavplan.solvers.certificates.certificate import certificate_of, now
from uavplan.solvers.pipeline.task import make_task
task = make_task(1, "label", "pareto")
started = now()
result = uavplan.solve(inst)
marks.append(("solve (label, the front)", clock()))
doc = certificate_of(inst, result, task, started=started, finished=now(), source="dataset1")
marks.append(("certificate of the solve", clock()))
from uavplan.plotting.flown import path_label
from uavplan.plotting.interactive import front_figure, sawtooth_figure, trajectories_3d
reports = [p.report for p in result.front]
labels = [path_label(r) for r in reports]
figs = [front_figure(result.front), trajectories_3d(inst, reports, labels=labels),
        sawtooth_figure(reports, inst.params, labels=labels, menu=False)]
marks.append(("build the three figures (importing plotly's graph objects)", clock()))
for f in figs:
    f.to_json()
marks.append(("the figures' JSON", clock()))
from uavplan.html_report import plotly_bundle
plotly_bundle()
marks.append(("read plotly.js", clock()))
with tempfile.TemporaryDirectory() as tmp:
    uavplan.report(inst, result, tmp + "/r.html", certificate=doc)
marks.append(("the whole page written again (figures, JSON, HTML)", clock()))
json.dump(marks, sys.stdout)
"""
    best: dict[str, float] = {}
    order: list[str] = []
    for _ in range(repeat):
        marks = subprocess.run(
            [sys.executable, "-c", code], check=True, capture_output=True, text=True
        ).stdout
        import json

        pairs = json.loads(marks)
        previous = 0.0
        for name, at in pairs:
            if name not in best:
                order.append(name)
            best[name] = min(best.get(name, float("inf")), at - previous)
            previous = at
    return [{"phase": name, "cpu_s": best[name]} for name in order]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=5, help="loads of each page (default 5)")
    parser.add_argument("--baseline", default=BASELINE, help="git revision of the old code")
    parser.add_argument("--csv", help="also write the table to this CSV file")
    args = parser.parse_args()
    why = browser.missing()
    if why is not None:
        sys.exit(f"report_render.py: {why}")
    load = os.getloadavg()[0]
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        (folder / "old").mkdir()
        old_pkg = package_at(args.baseline, folder / "old")
        library = folder / f"{LIBRARY}.csv"
        subprocess.run(
            [sys.executable, "-m", "uavplan", "library", "get", LIBRARY, "-o", str(library)],
            check=True,
            stdout=subprocess.DEVNULL,
        )
        cases = [(f"dataset1, Problem {p}", "dataset1", p) for p in (1, 2, 3)] + [
            (f"200 km library, Problem {p}", str(library), p) for p in (1, 2, 3)
        ]
        pages = []
        for label, instance, problem in cases:
            written = {}
            for side, env in (("old", _env(old_pkg)), ("new", _env(None))):
                out = folder / f"{side}-{len(pages)}.html"
                written[side] = (out, *_write(instance, problem, out, env))
            pages.append((label, written))
        from playwright.sync_api import sync_playwright

        with sync_playwright() as pw:
            chromium = pw.chromium.launch(
                executable_path=browser.chromium(), headless=True, args=list(browser.ARGS)
            )
            try:
                context = chromium.new_context(viewport={"width": 1280, "height": 900})
                _open(context, pages[0][1]["new"][0])  # warm the browser's caches once
                for label, written in pages:
                    row: dict[str, Any] = {"page": label}
                    for side in ("old", "new"):
                        out, wall, cpu = written[side]
                        loads = [_open(context, out) for _ in range(args.repeat)]
                        first = [x["first_ms"] / 1000 for x in loads]
                        row[f"{side}_MB"] = out.stat().st_size / 1e6
                        row[f"{side}_first_s"] = statistics.median(first)
                        row[f"{side}_first_best_s"] = min(first)
                        row[f"{side}_browser_cpu_s"] = statistics.median(x["cpu_s"] for x in loads)
                        row[f"{side}_main_thread_s"] = statistics.median(x["main_s"] for x in loads)
                        if side == "new":
                            row["new_plotly_js_s"] = statistics.median(
                                x["script_ms"] / 1000 for x in loads
                            )
                            row["new_3d_view_s"] = statistics.median(
                                x["view_3d_ms"] / 1000 for x in loads
                            )
                        row[f"{side}_report_cpu_s"] = cpu
                    row["old / new"] = row["old_first_s"] / row["new_first_s"]
                    rows.append(row)
                    print(row, flush=True)
            finally:
                chromium.close()
    phases = _phases(args.repeat)
    print(
        f"old: {args.baseline}; {args.repeat} loads of each page (median, best); "
        f"load average {load:.2f} at the start, {os.getloadavg()[0]:.2f} at the end"
    )
    report(pd.DataFrame(rows), args.csv)
    print()
    print("the new `uavplan report dataset1 -o R --quiet`, CPU by phase (best of each):")
    table = pd.DataFrame(phases)
    print(table.to_string(index=False, float_format=lambda x: f"{x:.3f}"))
    print(f"sum of the command's phases (without the page written again): "
          f"{table['cpu_s'].iloc[:-1].sum():.3f} s")  # fmt: skip


if __name__ == "__main__":
    main()
