r"""Check a rendered HTML page in headless Chromium: no JavaScript or console error, no request
off the machine, every plotly figure drawn; optionally a screenshot, and the 3-D views turned.

Used by the report's tests, and reusable for any built page (the docs site's, say)::

    python tests/support/browser.py build/docs/html/index.html --screenshot build/screenshots/x.png
    python tests/support/browser.py report.html --screenshot build/screenshots/report.png --rotate
    python tests/support/browser.py --site build/docs/html --width 1400 --screenshots build/shots

On every page it also waits for MathJax (2 or 3) to finish, counts the equations typeset, and
fails on an equation left untypeset and on a raw ``\(``, ``\[`` or ``$$`` left in the page's
text outside code. ``--site`` checks every page of a built site in one browser and prints a
line per page (its equations and figures) and the total.

Exit 0 when the page is clean, 1 with one line per error, 2 when no browser can be driven.
Chromium is the system's (Debian's ``chromium`` package, or ``$UAVPLAN_CHROMIUM``), driven by
Playwright's Python package, whose wheel bundles its driver: nothing is downloaded. Install
the browser with ``apt-get install -y chromium``.
"""

from __future__ import annotations

import argparse
import os
import shutil
import sys
from collections.abc import Iterator, Sequence
from contextlib import contextmanager
from pathlib import Path
from typing import Any

INSTALL = "apt-get install -y chromium"
"""The command that installs the browser these checks drive."""

CANDIDATES = ("chromium", "chromium-browser", "google-chrome", "google-chrome-stable")

CAMERAS: tuple[dict[str, Any], ...] = (
    {"eye": {"x": 1.6, "y": -1.6, "z": 0.9}, "up": {"x": 0, "y": 0, "z": 1}},
    {"eye": {"x": -0.3, "y": 2.1, "z": 1.4}, "up": {"x": 0, "y": 0, "z": 1}},
)
"""The two camera positions ``--rotate`` turns every 3-D scene to (plotly's ``scene.camera``)."""

ARGS = (
    "--no-sandbox",  # CI runs as root, where Chromium's sandbox refuses to start
    "--use-angle=swiftshader",  # WebGL in software: no GPU on the machines that run the tests
    "--enable-unsafe-swiftshader",
    "--disable-dev-shm-usage",
)

_FIGURES = """
() => {
  const problems = [];
  const pending = [...document.querySelectorAll("div.figure[data-figure]")]
    .filter(d => !d.classList.contains("js-plotly-plot"));
  for (const d of pending) problems.push(`figure ${d.id}: never drawn`);
  const plots = [...document.querySelectorAll("div.js-plotly-plot")]
    .filter(d => !d.closest("[hidden]"));
  plots.forEach((d, i) => {
    const name = d.id || `plot ${i + 1}`;
    const box = d.getBoundingClientRect();
    if (!(box.width > 0 && box.height > 0)) problems.push(`${name}: zero size`);
    const drawn = [...d.querySelectorAll(".main-svg, canvas")].some(e => {
      const r = e.getBoundingClientRect();
      return r.width > 0 && r.height > 0;
    });
    if (!drawn) problems.push(`${name}: no rendered .main-svg or canvas of non-zero size`);
    const scenes = Object.keys(d._fullLayout || {}).filter(k => /^scene\\d*$/.test(k));
    for (const s of scenes) {
      const canvas = [...d.querySelectorAll(".gl-container canvas")].some(c => c.width > 0);
      if (!canvas) problems.push(`${name}: 3-D ${s} has no WebGL canvas`);
    }
    if (/WebGL is not supported/i.test(d.textContent)) problems.push(`${name}: no WebGL`);
  });
  return {problems, plots: plots.length};
}
"""

_TURN = """
async (camera) => {
  for (const d of document.querySelectorAll("div.js-plotly-plot")) {
    const scenes = Object.keys(d._fullLayout || {}).filter(k => /^scene\\d*$/.test(k));
    const update = {};
    for (const s of scenes) update[`${s}.camera`] = camera;
    if (scenes.length) await Plotly.relayout(d, update);
  }
  await new Promise(r => requestAnimationFrame(() => requestAnimationFrame(r)));
}
"""


_FIRST_SCENE = """
() => [...document.querySelectorAll("div.js-plotly-plot")]
  .findIndex(d => !d.closest("[hidden]") &&
    Object.keys(d._fullLayout || {}).some(k => /^scene\\d*$/.test(k)))
"""
"""The index of the first 3-D figure shown (-1: none)."""

_VIEWS = """
() => [...document.querySelectorAll('[role="tab"][aria-controls]')].map(t => t.id)
"""
"""The ids of a page's tabs (``role="tab"``, each controlling a ``role="tabpanel"``)."""

_VIEW_DRAWN = """
(id) => {
  const tab = document.getElementById(id);
  const panel = document.getElementById(tab.getAttribute("aria-controls"));
  return !panel.hidden && [...panel.querySelectorAll("div.figure[data-figure]")].every(
    d => d.classList.contains("js-plotly-plot") &&
      [...d.querySelectorAll(".main-svg, canvas")].some(e => e.getBoundingClientRect().width > 0));
}
"""

VIEW_WAIT_MS = 600_000
"""How long a view's figures may take to draw once its tab is clicked: a guard against a page
that never draws, not a measure (the machines are shared; the benchmark measures)."""


def open_view(page: Any, tab: str) -> None:
    """Click the tab ``tab`` (an id) and wait until every figure of its panel is drawn."""
    page.click(f"#{tab}")
    page.wait_for_function(_VIEW_DRAWN, arg=tab, polling="raf", timeout=VIEW_WAIT_MS)


def views(page: Any) -> list[str]:
    """The ids of the page's tabs, in order (none for a page without tabs)."""
    return list(page.evaluate(_VIEWS))


RAW_DELIMITERS = r"""
function rawDelimiters(root) {
  // Text outside code (pre, code, kbd, samp, a highlighted block) and outside MathJax's own
  // elements, hidden parts included: a collapsed solution must typeset as well.
  const SKIP = "pre, code, kbd, samp, script, style, textarea, .highlight, mjx-container, "
    + ".MathJax, .MathJax_Display, .MathJax_Preview, .MathJax_SVG, .MJX_Assistive_MathML";
  const found = [];
  const walk = document.createTreeWalker(root, NodeFilter.SHOW_TEXT);
  for (let n = walk.nextNode(); n; n = walk.nextNode()) {
    const text = n.nodeValue;
    const at = text.search(/\\\(|\\\[|\$\$/);
    if (at < 0 || n.parentElement?.closest(SKIP)) continue;
    found.push(text.slice(Math.max(0, at - 20), at + 40).replace(/\s+/g, " ").trim());
  }
  return found;
}
"""
"""The JavaScript function that lists the raw ``\\(``, ``\\[`` and ``$$`` of a page's text."""

_MATH = (
    "async (limit) => {\n"
    + RAW_DELIMITERS
    + """
  // MathJax 2 (MathJax.Hub) or 3 (MathJax.startup), once its script has defined it
  const loads = [...document.scripts].some(s => /mathjax/i.test(s.src));
  const start = Date.now();
  const ready = () => window.MathJax?.Hub?.Queue || window.MathJax?.startup?.promise;
  while (loads && !ready() && Date.now() - start < limit) {
    await new Promise(r => setTimeout(r, 50));
  }
  const problems = [];
  const mj = window.MathJax;
  let done = Promise.resolve();
  if (mj?.Hub?.Queue) {
    done = new Promise(r => mj.Hub.Register.StartupHook("End", () => mj.Hub.Queue(r)));
  } else if (mj?.startup?.promise) {
    done = mj.startup.promise;
  } else if (loads) {
    problems.push("MathJax is loaded but never started");
  }
  const rest = Math.max(0, limit - (Date.now() - start));
  const late = new Promise(r => setTimeout(() => r("late"), rest));
  if ((await Promise.race([done, late])) === "late") {
    problems.push(`MathJax did not finish in ${limit / 1000} s`);
  }
  const TYPESET = '[id^="MathJax-Element-"][id$="-Frame"], mjx-container';
  const typeset = document.querySelectorAll(TYPESET).length;
  // Sphinx writes each equation in an element of classes "math notranslate"
  const written = [...document.querySelectorAll(".math.notranslate")];
  const left = written.filter(e => !e.querySelector(TYPESET));
  if (left.length) {
    const tex = left[0].textContent.trim().slice(0, 60);
    problems.push(`${left.length} of ${written.length} equations not typeset (first: ${tex})`);
  }
  const errors = document.querySelectorAll("mjx-merror, .MathJax .merror, .noError");
  if (errors.length) problems.push(`${errors.length} equations typeset as a TeX error`);
  return {typeset, problems, raw: rawDelimiters(document.body)};
}
"""
)
"""Wait for MathJax, count the equations typeset, and find what it left: the page's raw
delimiters are found by :data:`RAW_DELIMITERS`."""

MATH_WAIT = 60_000
"""How long (ms) to wait for MathJax before calling a page's equations untypeset (a hang
guard: MathJax takes well under a second on a quiet machine)."""


def chromium() -> str | None:
    """The Chromium to drive: ``$UAVPLAN_CHROMIUM``, else the first on ``PATH``, else None."""
    given = os.environ.get("UAVPLAN_CHROMIUM")
    if given:
        return given if Path(given).is_file() else None
    for name in CANDIDATES:
        found = shutil.which(name)
        if found:
            return found
    return None


def missing() -> str | None:
    """Why no page can be checked here (no browser, no Playwright), or None."""
    if chromium() is None:
        return f"no Chromium found (install one with: {INSTALL})"
    try:
        import playwright.sync_api  # noqa: F401
    except ImportError:
        return "Playwright is not installed (pip install -e '.[test]')"
    return None


def angled(screenshot: Path, index: int) -> Path:
    """Where the ``index``-th (1-based) turned view of ``screenshot`` goes: ``NAME-angleI.png``."""
    stem = screenshot.stem
    return screenshot.with_name(f"{stem}-angle{index}{screenshot.suffix}")


def check_page(
    path: str | os.PathLike[str],
    screenshot: str | os.PathLike[str] | None = None,
    *,
    rotate: bool = False,
    cameras: Sequence[dict[str, Any]] = CAMERAS,
    width: int = 1280,
    height: int = 900,
    browser: Any = None,
) -> list[str]:
    """Open ``path`` in headless Chromium and return every error found (empty: clean).

    An error is one of :func:`opened`'s (an uncaught JavaScript exception, a console error,
    a dialog, a request off the machine, a failed request), or one of :func:`inspected`'s (a
    plotly figure not drawn, an equation not typeset, a raw TeX delimiter in the text). A page
    with tabs (``role="tab"``, as the report's views) has each opened in turn, last to first,
    and the figures of each checked while it is shown; the first is left open.

    Parameters
    ----------
    path
        The HTML file.
    screenshot
        A PNG to save the whole page to (its folder is made).
    rotate
        Also turn every 3-D scene to each of ``cameras`` in turn (``Plotly.relayout`` of
        ``scene.camera``) and save the first 3-D figure as ``NAME-angle1.png``,
        ``NAME-angle2.png``, ... beside ``screenshot``.
    browser
        A browser from :func:`launched` to open the page in (by default, one of its own).

    Raises
    ------
    RuntimeError
        If no browser can be driven (:func:`missing` says why).
    """
    with opened(path, width=width, height=height, browser=browser) as (page, errors):
        tabs = views(page)
        for tab in reversed(tabs):  # every view drawn and checked, the first left open
            open_view(page, tab)
            errors += [f"{tab}: {p}" for p in page.evaluate(_FIGURES)["problems"]]
        errors += inspected(page, figures=not tabs)["problems"]
        if screenshot is not None:
            shot = Path(screenshot)
            shot.parent.mkdir(parents=True, exist_ok=True)
            page.screenshot(path=str(shot), full_page=True)
            if rotate:
                errors += _turned(page, shot, cameras)
    return errors


def inspected(page: Any, figures: bool = True) -> dict[str, Any]:
    """What a loaded page shows: ``problems`` (every error found), ``plots`` (plotly figures
    drawn) and ``equations`` (typeset by MathJax). ``figures=False`` leaves the figures'
    problems out (a page whose views are checked one by one, hidden ones undrawn).

    A problem is a plotly figure not drawn (its div has no ``.main-svg`` or canvas of non-zero
    size; a 3-D scene without a WebGL canvas), an equation Sphinx wrote that MathJax did not
    typeset (or typeset as a TeX error; MathJax not started or not done in
    :data:`MATH_WAIT`), or a raw ``\\(``, ``\\[`` or ``$$`` left in the page's text outside
    code (:data:`RAW_DELIMITERS`).
    """
    drawn = page.evaluate(_FIGURES)
    math = page.evaluate(_MATH, MATH_WAIT)
    problems = (drawn["problems"] if figures else []) + math["problems"]
    problems += [f"raw TeX delimiter in the text: {snippet!r}" for snippet in math["raw"]]
    return {"problems": problems, "plots": drawn["plots"], "equations": math["typeset"]}


@contextmanager
def launched() -> Iterator[Any]:
    """Headless Chromium, driven by Playwright, closed when the block ends: pass it to
    :func:`opened` to open many pages in one browser.

    Raises
    ------
    RuntimeError
        If no browser can be driven (:func:`missing` says why).
    """
    why = missing()
    if why is not None:
        raise RuntimeError(why)
    from playwright.sync_api import sync_playwright

    with sync_playwright() as pw:
        browser = pw.chromium.launch(executable_path=chromium(), headless=True, args=list(ARGS))
        try:
            yield browser
        finally:
            browser.close()


@contextmanager
def opened(
    path: str | os.PathLike[str],
    *,
    width: int = 1280,
    height: int = 900,
    browser: Any = None,
) -> Iterator[tuple[Any, list[str]]]:
    """``path`` loaded in headless Chromium, offline: Playwright's page, and the list of the
    errors seen on it so far.

    An error is an uncaught JavaScript exception, a console message of type ``error``, a
    dialog opened (``alert``, ``confirm``, ``prompt``: dismissed), a request for anything but
    a ``file:``, ``data:`` or ``blob:`` URL (blocked) or a failed request. The page is closed
    when the block ends, whatever happens in it, and so is the browser unless it was given
    (``browser``, from :func:`launched`).

    Raises
    ------
    RuntimeError
        If no browser can be driven (:func:`missing` says why).
    """
    if browser is None:
        with launched() as own, opened(path, width=width, height=height, browser=own) as got:
            yield got
        return
    page = browser.new_page(viewport={"width": width, "height": height})
    try:
        errors = _watch(page)
        _load(page, path)
        yield page, errors
    finally:
        page.context.close()  # browser.new_page made the page a context of its own


def _watch(page: Any) -> list[str]:
    """Watch ``page`` for :func:`opened`'s errors, and block its requests off the machine;
    return the list the errors are appended to (cleared by the caller between two pages)."""
    errors: list[str] = []

    def dialog(d: Any) -> None:
        errors.append(f"dialog opened: {d.type} {d.message!r}")
        d.dismiss()

    page.on("pageerror", lambda exc: errors.append(f"JavaScript error: {exc}"))
    page.on(
        "console",
        lambda m: errors.append(f"console error: {m.text}") if m.type == "error" else None,
    )
    page.on("dialog", dialog)
    page.on(
        "requestfailed",
        lambda r: (
            errors.append(f"request failed: {r.url} ({r.failure})")
            if r.url.startswith(("file:", "data:"))
            else None
        ),
    )

    def offline(route: Any) -> None:
        url = route.request.url
        if url.startswith(("file:", "data:", "blob:")):
            route.continue_()
        else:
            errors.append(f"network request (the page must work offline): {url}")
            route.abort()

    page.route("**/*", offline)
    return errors


def _load(page: Any, path: str | os.PathLike[str]) -> None:
    page.goto(Path(path).resolve().as_uri(), wait_until="load")
    page.wait_for_timeout(300)  # plots draw on the load event's heels


def site_pages(folder: str | os.PathLike[str]) -> list[Path]:
    """Every page of a built Sphinx site: its HTML files, less those of its asset folders
    (``_static``, ``_sources``, ``_images``, ``_downloads``, ...)."""
    root = Path(folder)
    return sorted(
        p
        for p in root.rglob("*.html")
        if not any(part.startswith("_") for part in p.relative_to(root).parts[:-1])
    )


def check_site(
    folder: str | os.PathLike[str],
    screenshots: str | os.PathLike[str] | None = None,
    *,
    width: int = 1280,
    height: int = 900,
) -> list[dict[str, Any]]:
    """Check every page of the site in ``folder`` (:func:`site_pages`) in one browser: one
    row per page, its ``page`` (relative path), ``equations``, ``plots`` and ``errors``.

    Parameters
    ----------
    screenshots
        A folder to save each page's first screen to, as ``PAGE.png`` (``/`` as ``-``).

    Raises
    ------
    RuntimeError
        If no browser can be driven (:func:`missing` says why).
    """
    root = Path(folder)
    rows = []
    # one tab for every page: a new one costs more than loading a page of the site
    with launched() as browser:
        page = browser.new_page(viewport={"width": width, "height": height})
        errors = _watch(page)
        for path in site_pages(root):
            name = path.relative_to(root).as_posix()
            errors.clear()
            _load(page, path)
            found = inspected(page)
            if screenshots is not None:
                shot = Path(screenshots) / (name.removesuffix(".html").replace("/", "-"))
                shot.parent.mkdir(parents=True, exist_ok=True)
                page.screenshot(path=f"{shot}.png")
            rows.append(
                {
                    "page": name,
                    "equations": found["equations"],
                    "plots": found["plots"],
                    "errors": errors + found["problems"],
                }
            )
    return rows


def _turned(page: Any, shot: Path, cameras: Sequence[dict[str, Any]]) -> list[str]:
    """Turn the 3-D scenes to each camera and save the first 3-D figure at each."""
    for tab in views(page):
        open_view(page, tab)
        if page.evaluate(_FIRST_SCENE) >= 0:
            break
    index = page.evaluate(_FIRST_SCENE)
    if index < 0:
        return ["--rotate: the page has no 3-D figure to turn"]
    scene = page.locator("div.js-plotly-plot").nth(index)
    scene.scroll_into_view_if_needed()
    page.mouse.move(0, 0)  # no hover label left from the click on a tab
    for i, camera in enumerate(cameras, start=1):
        page.evaluate(_TURN, camera)
        page.wait_for_timeout(200)
        scene.screenshot(path=str(angled(shot, i)))
    return []


def main(argv: Sequence[str] | None = None) -> int:
    """The command line (see the module's docstring); return the exit code."""
    p = argparse.ArgumentParser(description="Check HTML pages in headless Chromium.")
    p.add_argument("page", metavar="FILE.html", nargs="?")
    p.add_argument("--site", metavar="FOLDER", help="check every page of this built site")
    p.add_argument("--screenshot", metavar="PNG", help="save the whole page as this PNG")
    p.add_argument(
        "--screenshots", metavar="FOLDER", help="with --site: save each page's first screen here"
    )
    p.add_argument(
        "--rotate",
        action="store_true",
        help="also turn the 3-D views to two angles and save NAME-angle1.png, NAME-angle2.png",
    )
    p.add_argument("--width", type=int, default=1280, help="the window's width in px")
    args = p.parse_args(argv)
    if (args.page is None) == (args.site is None):
        p.error("give one page (FILE.html) or --site FOLDER")
    if args.site and (args.screenshot or args.rotate):
        p.error("--site saves --screenshots FOLDER, not --screenshot or --rotate")
    if args.screenshots and not args.site:
        p.error("--screenshots goes with --site (one page: --screenshot PNG)")
    if args.rotate and not args.screenshot:
        p.error("--rotate needs --screenshot (the turned views are saved beside it)")
    why = missing()
    if why is not None:
        print(f"browser.py: {why}", file=sys.stderr)
        return 2
    if args.site:
        return _site(args.site, args.screenshots, args.width)
    if not Path(args.page).is_file():
        print(f"browser.py: {args.page}: no such file", file=sys.stderr)
        return 2
    errors = check_page(args.page, args.screenshot, rotate=args.rotate, width=args.width)
    for line in errors:
        print(line)
    if not errors:
        shots = [args.screenshot] if args.screenshot else []
        if args.rotate:
            shots += [str(angled(Path(args.screenshot), i)) for i in range(1, len(CAMERAS) + 1)]
        print(f"{args.page}: clean" + (f"; saved {', '.join(shots)}" if shots else ""))
    return 1 if errors else 0


def _site(folder: str, screenshots: str | None, width: int) -> int:
    """``--site``: a line per page, the errors, the totals; the exit code."""
    if not site_pages(folder):
        print(f"browser.py: {folder}: no HTML page", file=sys.stderr)
        return 2
    rows = check_site(folder, screenshots, width=width)
    wide = max(len(r["page"]) for r in rows)
    print(f"{'page':<{wide}}  equations  plots  verdict")
    for r in rows:
        verdict = f"{len(r['errors'])} errors" if r["errors"] else "clean"
        print(f"{r['page']:<{wide}}  {r['equations']:>9}  {r['plots']:>5}  {verdict}")
    bad = [r for r in rows if r["errors"]]
    for r in bad:
        for line in r["errors"]:
            print(f"{r['page']}: {line}")
    total = sum(r["equations"] for r in rows)
    print(
        f"{len(rows)} pages, {total} equations typeset, {sum(r['plots'] for r in rows)} plots; "
        + (f"{len(bad)} pages with errors" if bad else "every page clean")
        + (f"; first screens saved in {screenshots}" if screenshots else "")
    )
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
