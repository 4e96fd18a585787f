"""Check the built notebook pages: every exercise's solution is folded, and a click unfolds it.

    .venv/bin/python scripts/solution_folds.py                 # after make docs
    .venv/bin/python scripts/solution_folds.py --site build/docs/html

For each notebook of ``notebooks/``, its page on the site is opened in headless Chromium
(``tests/support/browser.py``: offline, every JavaScript or console error reported). The page
must hold one fold (myst-nb's ``details.hide``, made from the ``hide-cell`` tag) per solution
cell of the notebook's Exercises section, each labelled "Show the solution", closed when the
page loads with its code out of sight; a click on the label must open it and show the code,
which asserts its answer.

Exit 0 when every page passes, 1 with one line per problem, 2 when no browser can be driven
or a page is not built.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import nbformat

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests" / "support"))

import browser  # noqa: E402

PROMPT = "Show the solution"


def solution_cells(notebook: Path) -> int:
    """The code cells of the notebook's ``## Exercises`` section."""
    cells = nbformat.read(notebook, as_version=4).cells
    start = next(
        (
            i
            for i, c in enumerate(cells)
            if c.cell_type == "markdown" and c.source.startswith("## Exercises")
        ),
        len(cells),
    )
    return sum(c.cell_type == "code" for c in cells[start:])


def check(page_path: Path, expected: int, chromium: object) -> list[str]:
    """The problems of one page (empty: it passes), opened in ``chromium``."""
    name = page_path.name
    with browser.opened(page_path, browser=chromium) as (page, errors):
        folds = page.locator("details.hide")
        if folds.count() != expected:
            return [*errors, f"{name}: {folds.count()} folded cells, {expected} solutions"]
        for i in range(expected):
            fold = folds.nth(i)
            summary, code = fold.locator("summary"), fold.locator("div.cell_input").first
            if summary.inner_text().strip() != PROMPT:
                errors.append(f"{name}: fold {i + 1} is labelled {summary.inner_text()!r}")
            if fold.evaluate("d => d.open") or code.is_visible():
                errors.append(f"{name}: solution {i + 1} is open when the page loads")
            summary.click()
            if not code.is_visible():
                errors.append(f"{name}: solution {i + 1} stays hidden after a click")
            elif "assert" not in code.inner_text():
                errors.append(f"{name}: solution {i + 1} shows no assert")
        return errors


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--site", type=Path, default=ROOT / "build" / "docs" / "html")
    args = parser.parse_args(argv)
    why = browser.missing()
    if why is not None:
        print(f"solution folds not checked: {why}", file=sys.stderr)
        return 2
    notebooks = sorted((ROOT / "notebooks").glob("*.ipynb"))
    pages = [args.site / "notebooks" / f"{notebook.stem}.html" for notebook in notebooks]
    for page_path in pages:
        if not page_path.is_file():
            print(f"{page_path}: not built (make docs)", file=sys.stderr)
            return 2
    problems: list[str] = []
    with browser.launched() as chromium:
        for notebook, page_path in zip(notebooks, pages):
            expected = solution_cells(notebook)
            found = check(page_path, expected, chromium)
            problems += found
            if not found:
                print(f"{page_path.name}: {expected} solutions folded, each opens on a click")
    for line in problems:
        print(line)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
