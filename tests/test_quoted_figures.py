"""Every duration and count a page quotes has one source: a figure ``benchmarks/quoted.py``
measured (``docs/data/quoted.toml``), or a paragraph that names the benchmark that measured it.

A page's prose is scanned paragraph by paragraph (tables, lists and notes included; code
blocks, generated tables and included files left out, being output rather than prose). A
duration ("3 s", "about 5 minutes", "1.3–4 s") must be one of the source's figures (a MyST
substitution on the site, its text in README.md), a setting rather than a measurement (a time
limit, an interval, a grace), or stand in a paragraph that, or whose preceding paragraph, names
the script or command that measured it.
"""

from __future__ import annotations

import importlib.util
import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
DOCS = ROOT / "docs"


def _module(name: str, path: Path):
    spec = importlib.util.spec_from_file_location(name, path)
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


quoted = _module("quoted_figures", DOCS / "_ext" / "quoted_figures.py")

NUMBER = (
    r"(?:\d[\d.,\u202f ]*|(?:one|two|three|four|five|six|seven|eight|nine|ten|fifteen|twenty)\b)"
)

DURATION = re.compile(
    rf"(?<![\w.{{]){NUMBER}(?:\s?(?:[–-]|to)\s?{NUMBER})?\s?(?:ms|s|seconds?|minutes?|min|hours?)\b",
    flags=re.I,
)
"""A duration as prose writes one: ``3 s``, ``1.3–4 s``, ``25 seconds``, ``five to seven
minutes``."""

SETTING = re.compile(
    r"(limit|--time-limit|time_limit|timeout|every\s\d|grace|given\s\d|waits?\s\d|heartbeat|"
    r"interval)",
    flags=re.I,
)
"""Words that make a duration a setting (a limit, an interval), not a measurement."""

SOURCE = re.compile(r"benchmarks/\w+\.py|scripts/\w+\.py|measured (by|with) `[^`]+`")
"""A paragraph naming the script or command that measured its figures."""

README_FIGURES = (
    "demo_s", "dataset1_label_s", "dataset1_milp_s", "dataset1_bigm_s", "tests_collected",
    "docs_fresh_s", "docs_again_s", "suite_s",
)  # fmt: skip
"""The figures README.md quotes, each as its source's text."""

PAGES = sorted(DOCS.glob("*.md")) + [ROOT / "README.md", ROOT / "notebooks" / "README.md"]


def _as_written(figure: str) -> re.Pattern[str]:
    """A figure's text as a page may wrap it: any run of white space where it has a space."""
    return re.compile(r"\s+".join(re.escape(word) for word in figure.split(" ")))


def _blocks(text: str) -> list[str]:
    """The page's prose blocks: code fences and directives left out, split at blank lines."""
    prose = re.sub(r"^(```|~~~).*?^\1\s*$", "", text, flags=re.S | re.M)
    return [b for b in re.split(r"\n\s*\n", prose) if b.strip()]


def _timed_cells(block: str) -> list[str]:
    """The numbers of a Markdown table's columns whose header gives a unit of time
    ("runtime (s)")."""
    rows = [r.strip().strip("|").split("|") for r in block.splitlines() if r.startswith("|")]
    if len(rows) < 3:
        return []
    timed = [j for j, h in enumerate(rows[0]) if re.search(r"\((s|ms|min)\)", h)]
    return [
        f"{row[j].strip()} (column {rows[0][j].strip()!r})"
        for row in rows[2:]
        for j in timed
        if j < len(row) and re.match(r"\s*\d", row[j])
    ]


def _unsourced(text: str) -> list[str]:
    found = []
    blocks = _blocks(text)
    for i, block in enumerate(blocks):
        named = SOURCE.search(block) or (i > 0 and SOURCE.search(blocks[i - 1]))
        plain = re.sub(r"\{\{[^}]*\}\}", "", block)
        if not named:
            found += _timed_cells(plain)
        for match in DURATION.finditer(plain):
            around = plain[max(0, match.start() - 60) : match.end() + 20]
            if named or SETTING.search(around):
                continue
            found.append(f"{match.group(0)!r} in: ...{around.strip()}...")
    return found


@pytest.mark.parametrize("page", PAGES, ids=lambda p: str(p.relative_to(ROOT)))
def test_every_quoted_duration_has_a_source(page):
    """No page quotes a duration that no script measured."""
    text = page.read_text(encoding="utf-8")
    if page.name == "README.md" and page.parent == ROOT:
        for name in README_FIGURES:
            text = _as_written(quoted.texts()[name]).sub("", text)
    unsourced = _unsourced(text)
    assert not unsourced, "\n".join(unsourced)


def test_readme_quotes_the_source():
    """README.md quotes each of its figures as the source's text, so a figure measured anew
    fails here until README says it too."""
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    texts = quoted.texts()
    missing = [
        f"{name}: {texts[name]!r}"
        for name in README_FIGURES
        if not _as_written(texts[name]).search(readme)
    ]
    assert not missing, "README.md does not quote: " + ", ".join(missing)


def test_the_site_substitutes_only_known_figures():
    """Every ``{{ name }}`` of a page is a figure of the source (MyST would print an unknown
    one as an empty string, with a warning the build turns into an error)."""
    known = set(quoted.entries())
    for page in sorted(DOCS.glob("*.md")):
        names = set(re.findall(r"\{\{\s*(\w+)\s*\}\}", page.read_text(encoding="utf-8")))
        assert names <= known, f"{page.name}: unknown figures {sorted(names - known)}"


def test_the_source_was_written_by_its_script():
    """Each figure of docs/data/quoted.toml is one benchmarks/quoted.py measures, with the
    command, date and machine it was measured with."""
    script = _module("quoted_benchmark", ROOT / "benchmarks" / "quoted.py")
    for name, entry in quoted.entries().items():
        assert name in script.FIGURES, name
        assert set(entry) == {"value", "unit", "command", "date", "machine", "load"}, name
        assert entry["unit"] in ("s", "count") and entry["value"] >= 0


@pytest.mark.parametrize(
    ("entry", "expected"),
    [
        ({"value": 3.918, "unit": "s"}, "about 3.9 s"),
        ({"value": 25.4, "unit": "s"}, "about 25 s"),
        ({"value": 0.0082, "unit": "s"}, "about 0.008 s"),
        ({"value": 430.0, "unit": "s"}, "about 7.2 minutes"),
        ({"value": 3942.0, "unit": "count"}, "3\u202f942"),
    ],
)
def test_a_figure_is_quoted_rounded(entry, expected):
    """Two significant digits from 1 up, one below; minutes from two minutes on."""
    assert quoted.text(entry) == expected


def test_the_scan_finds_a_typed_duration():
    """The scan is not vacuous: a bare measurement is found, a sourced or set one is not."""
    assert _unsourced("The front takes about 3 s.")
    assert not _unsourced("The front takes about 3 s (`benchmarks/milp.py`).")
    assert not _unsourced("Run with a 600 s time limit.")
    assert not _unsourced("The demo takes {{ demo_s }}.")
    assert not _unsourced("```\nruntime 1.05 s\n```")
    table = "| run | runtime (s) |\n| --- | --- |\n| a | 3.2 |"
    assert _unsourced(table) == ["3.2 (column 'runtime (s)')"]
    assert not _unsourced("Measured by `benchmarks/x.py`:\n\n" + table)
