"""Write docs/methods.md from the registry: every problem's methods, objectives and options.

    .venv/bin/python scripts/methods_table.py            # rewrite docs/methods.md
    .venv/bin/python scripts/methods_table.py --check    # exit 1 if it differs (as the suite does)

The page is generated, never edited by hand, so it cannot drift from what the package solves.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from uavplan.model.files import atomic_path
from uavplan.solvers.pipeline import registry
from uavplan.solvers.pipeline.options import OPTIONS

PAGE = Path(__file__).resolve().parents[1] / "docs" / "methods.md"


def _names(values: object) -> str:
    return ", ".join(f"`{v}`" for v in values) if values else "—"  # type: ignore[attr-defined]


def _methods(problem: int) -> list[str]:
    rows = [
        "| method | kind | objectives (default first) | options | what it is |",
        "| --- | --- | --- | --- | --- |",
    ]
    for m in registry.METHODS:
        if m.problem != problem:
            continue
        options = []
        for name, values in m.options.items():
            options.append(f"`{name}`" + (f" ({', '.join(map(str, values))})" if values else ""))
        kind = "exact" if m.exact else "heuristic"
        objectives = _names(m.objectives) if m.objectives else f"its own (`{m.reports}`)"
        rows.append(f"| `{m.name}` | {kind} | {objectives} | {', '.join(options) or '—'} | "
                    f"{m.summary} |")  # fmt: skip
    return rows


def _certifiers() -> list[str]:
    rows = ["| problem | objective | the two exact methods |", "| --- | --- | --- |"]
    for (problem, objective), (a, b) in registry.CERTIFIERS.items():
        rows.append(f"| {problem} | `{objective}` | `{a}` and `{b}` |")
    return rows


def _options() -> list[str]:
    rows = [
        "| option | CLI flag | values | default | what it is | used by |",
        "| --- | --- | --- | --- | --- | --- |",
    ]
    for o in OPTIONS.values():
        values = ", ".join(o.choices) if o.choices else "see its check"
        default = "—" if o.default is None else f"`{o.default}`"
        flag = f"`{o.flag}`" if o.flag else "—"
        users = registry.users(o.name)
        used = (
            "every method"
            if o.name in registry.COMMON
            else (", ".join(f"Problem {p}" for p in users) or "—")
        )
        rows.append(f"| `{o.name}` | {flag} | {values} | {default} | {o.summary} | {used} |")
    return rows


def render() -> str:
    """The page's Markdown."""
    lines = [
        "# Methods, objectives and options",
        "",
        "Generated from the registry (`solvers/pipeline/registry.py`,",
        "`solvers/pipeline/options.py`) by `scripts/methods_table.py`; the suite fails if this",
        "page and the registry differ.",
        "`uavplan.solve` and `uavplan solve` accept exactly what these tables list: an option",
        "that does not apply to the chosen problem, method and objective is refused.",
        "",
        "## Objectives",
        "",
        "| objective | what it is | needs |",
        "| --- | --- | --- |",
        *(
            f"| `{o.name}` | {o.summary} | {_names(o.needs)} |"
            for o in registry.OBJECTIVES.values()
        ),
    ]
    for problem in registry.PROBLEMS:
        lines += ["", f"## Problem {problem}", "", *_methods(problem)]
    lines += ["", "## `certify`", "", *_certifiers(), "", "## Options", "", *_options(), ""]
    return "\n".join(lines)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true", help="compare instead of writing")
    args = parser.parse_args()
    text = render()
    if args.check:
        if not PAGE.exists() or PAGE.read_text(encoding="utf-8") != text:
            print(
                f"{PAGE} differs from the registry: run scripts/methods_table.py", file=sys.stderr
            )
            return 1
        return 0
    with atomic_path(PAGE) as tmp:
        Path(tmp).write_text(text, encoding="utf-8")
    print(f"written {PAGE}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
