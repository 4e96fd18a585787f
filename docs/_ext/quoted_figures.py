"""The figures the pages quote in their prose, from their one source, ``docs/data/quoted.toml``.

``benchmarks/quoted.py`` measures each figure and writes the file: one table per figure with
its ``value``, ``unit`` (``s``, ``count``), the ``command`` that measured it, the ``date`` and
the ``machine``. A page never types such a figure: the site's Markdown pages write the MyST
substitution ``{{ name }}`` (``docs/conf.py`` fills ``myst_substitutions`` from :func:`texts`),
and README.md, which GitHub renders without Sphinx, writes the text :func:`texts` gives, which
``tests/test_quoted_figures.py`` checks. The same test refuses a duration in any page's prose
that comes neither from here nor from a paragraph naming the benchmark that measured it.
"""

from __future__ import annotations

import math
import sys
from pathlib import Path
from typing import Any

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover - the lowest Python the package supports
    import tomli as tomllib

SOURCE = Path(__file__).resolve().parent.parent / "data" / "quoted.toml"
"""The file ``benchmarks/quoted.py`` writes."""


def _round(value: float) -> str:
    """Two significant digits from 1 up, one below, as a page quotes a measurement ("about
    3.4 s", "about 25 s", "about 0.008 s")."""
    if value == 0:
        return "0"
    significant = 2 if value >= 1 else 1
    digits = max(0, significant - 1 - math.floor(math.log10(abs(value))))
    text = f"{value:.{digits}f}"
    return text.rstrip("0").rstrip(".") if "." in text else text


def text(entry: dict[str, Any]) -> str:
    """How a page quotes one figure: a duration as "about 3.4 s" or "about 7 minutes", a count
    as the number with thin spaces between thousands ("3 931")."""
    value, unit = entry["value"], entry["unit"]
    if unit == "count":
        return f"{int(value):,}".replace(",", "\u202f")
    if unit != "s":
        raise ValueError(f"{SOURCE.name}: unit: expected 's' or 'count', got {unit!r}")
    if value >= 120:
        return f"about {_round(value / 60)} minutes"
    return f"about {_round(value)} s"


def entries(path: Path = SOURCE) -> dict[str, dict[str, Any]]:
    """Every figure of the source, by name."""
    with path.open("rb") as f:
        return dict(tomllib.load(f))


def texts(path: Path = SOURCE) -> dict[str, str]:
    """Every figure's quoted text, by name (the site's ``myst_substitutions``)."""
    return {name: text(entry) for name, entry in entries(path).items()}
