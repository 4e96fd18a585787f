"""Write docs/methods.md and uavplan.solve's Parameters section from the registry.

    .venv/bin/python scripts/methods_table.py            # rewrite both
    .venv/bin/python scripts/methods_table.py --check    # exit 1 if either differs (the suite)

The page lists every problem's methods, objectives and options; the docstring of
:func:`uavplan.solve` (``solvers/pipeline/solve.py``) every keyword, with its type, accepted
values and default (:mod:`uavplan.solvers.pipeline.docstring`). Both are generated, never edited
by hand, so neither can drift from what the package accepts.
"""

from __future__ import annotations

import argparse
import inspect
import sys
from pathlib import Path

from uavplan.model.files import atomic_path
from uavplan.solvers.pipeline import docstring, registry
from uavplan.solvers.pipeline.options import OPTIONS
from uavplan.solvers.pipeline.solve import solve

ROOT = Path(__file__).resolve().parents[1]
PAGE = ROOT / "docs" / "methods.md"
SOLVE = ROOT / "solvers" / "pipeline" / "solve.py"
_HEAD = "    Parameters\n    ----------\n"
_TAIL = "\n    Returns\n"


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
        "| option | CLI flag | type | values | default | what it is | used by |",
        "| --- | --- | --- | --- | --- | --- | --- |",
    ]
    for o in OPTIONS.values():
        kind = f"`{o.check.annotation}`"
        values = o.check.values()
        default = "—" if o.default is None else f"`{o.default}`"
        flag = f"`{o.flag}`" if o.flag else "—"
        users = registry.users(o.name)
        used = (
            "every method"
            if o.name in registry.COMMON
            else (", ".join(f"Problem {p}" for p in users) or "—")
        )
        rows.append(
            f"| `{o.name}` | {flag} | {kind} | {values} | {default} | {o.summary} | {used} |"
        )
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


def solve_source() -> str:
    """``solve.py`` with the Parameters section of :func:`uavplan.solve` written anew."""
    text = SOLVE.read_text(encoding="utf-8")
    start = text.index(_HEAD)
    end = text.index(_TAIL, start)
    section = docstring.parameters(list(inspect.signature(solve).parameters))
    indented = "".join(f"    {line}" if line.strip() else line for line in section.splitlines(True))
    return text[:start] + indented.rstrip("\n") + text[end:]


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true", help="compare instead of writing")
    args = parser.parse_args()
    outputs = {PAGE: render(), SOLVE: solve_source()}
    if args.check:
        for path, text in outputs.items():
            if not path.exists() or path.read_text(encoding="utf-8") != text:
                print(
                    f"{path} differs from the registry: run scripts/methods_table.py",
                    file=sys.stderr,
                )
                return 1
        return 0
    for path, text in outputs.items():
        if path.read_text(encoding="utf-8") == text:
            continue
        with atomic_path(path) as tmp:
            Path(tmp).write_text(text, encoding="utf-8")
        print(f"written {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
