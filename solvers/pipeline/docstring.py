"""The Parameters section of :func:`uavplan.solve`'s docstring, written from the registry.

Every keyword of :func:`uavplan.solve` has an entry in numpydoc's form, ``name : type`` and
then what it is: for each option of :data:`~.options.OPTIONS`, its type and accepted values
from its declaration (:mod:`.accepts`), its default, and the methods that take it
(:mod:`.registry`); for ``problem``, ``method`` and ``objective``, the registry's problems,
methods and objectives. The docstring holds the section as text (so that an editor's help and
``help(uavplan.solve)`` show it without importing anything); ``scripts/methods_table.py``
writes it into ``solvers/pipeline/solve.py``, and the suite fails if the two differ.
"""

from __future__ import annotations

import textwrap
from typing import Any

from . import registry
from .accepts import OneOf
from .options import GA_PREFERENCE, OPTIONS

WIDTH = 100
"""The longest line of the docstring (the project's line length), its indent included."""

INDENT = 4
"""The docstring's indent in ``solve.py``."""

_OTHERS: dict[str, tuple[str, str]] = {
    "instance": ("Instance", "The instance (:func:`uavplan.load`, :func:`uavplan.generate`)."),
    "certificate": (
        "str or os.PathLike, optional",
        "A ``.json`` file to write the answer's certificate to "
        "(:mod:`uavplan.solvers.certificates.certificate`; re-checked by :func:`uavplan.verify`). "
        "The target is checked before the solve starts; the file is written whole or not at "
        "all.",
    ),
    "source": (
        "str or os.PathLike, optional",
        "Where ``instance`` was read from (a bundled name or a file path), recorded in the "
        "certificate with the SHA-256 of the file's bytes; only with ``certificate``.",
    ),
}
"""The keywords that are no option of the registry: their type and description."""

_PROBLEMS = {1: "straight legs", 2: "a minimum turning radius", 3: "unreliable corrections"}


def _code(values: Any) -> str:
    return ", ".join(f"``{v}``" for v in values)


def _entry(name: str, kind: str, text: str) -> list[str]:
    inner = " " * (INDENT + 4)
    lines = [f"{name} : {kind}"]
    lines += textwrap.wrap(text, WIDTH - len(inner), break_long_words=False, break_on_hyphens=False)
    return [lines[0], *("    " + line for line in lines[1:])]


def _default(value: Any) -> str:
    return repr(value)


def _problems(problems: list[int]) -> str:
    if len(problems) == 1:
        return f"Problem {problems[0]}"
    return f"Problems {', '.join(map(str, problems[:-1]))} and {problems[-1]}"


def _taken_by(name: str) -> str:
    """Which methods take option ``name``, each with the values it allows if fewer."""
    if name in registry.COMMON:
        return "Every method takes it."
    problems: dict[tuple[str, tuple[Any, ...] | None], list[int]] = {}
    for m in registry.METHODS:
        if name in m.options:
            problems.setdefault((m.name, m.options[name]), []).append(m.problem)
    groups: dict[tuple[tuple[int, ...], tuple[Any, ...] | None], list[str]] = {}
    for (method, allowed), where in problems.items():
        groups.setdefault((tuple(where), allowed), []).append(method)
    parts = []
    for (shared, allowed), names in groups.items():
        only = f"; {_code(allowed)} only" if allowed else ""
        parts.append(f"{_code(names)} ({_problems(list(shared))}{only})")
    needing = [o.name for o in registry.OBJECTIVES.values() if name in o.needs]
    text = f"Taken by {', '.join(parts)}." if parts else ""
    if needing:
        text += f" Needed by the {_code(needing)} objective (every exact method)."
    if name == "preference":
        text += f" Default for {_code(registry.GA_METHODS)}: {GA_PREFERENCE}."
    return text.strip()


def _option(name: str) -> list[str]:
    o = OPTIONS[name]
    if isinstance(o.check, OneOf):
        kind = "{" + ", ".join(repr(c) for c in o.check.choices) + "}"
        accepted = ""
    else:
        kind = o.check.annotation
        accepted = f" Accepted: {o.check.values()}."
    kind += ", optional" if o.default is None else f", default {_default(o.default)}"
    summary = o.summary[0].upper() + o.summary[1:]
    return _entry(name, kind, f"{summary}.{accepted} {_taken_by(name)}")


def _problem() -> list[str]:
    problems = "; ".join(f"{p}: {_PROBLEMS[p]}" for p in registry.PROBLEMS)
    kind = "{" + ", ".join(map(str, registry.PROBLEMS)) + "}, default 1"
    return _entry("problem", kind, f"The problem: {problems}.")


def _method() -> list[str]:
    per = "; ".join(f"Problem {p}: {_code(registry.methods(p))}" for p in registry.PROBLEMS)
    first = _code(dict.fromkeys(registry.default_method(p, None) for p in registry.PROBLEMS))
    text = (
        f"A method of ``problem`` ({per}). ``certify`` runs two independent exact methods, "
        "which must agree, and takes the options of both; a heuristic minimises its own "
        "cost. Default: the objective's first exact method "
        f"({first} for the default objective)."
    )
    return _entry("method", "str, optional", text)


def _objective() -> list[str]:
    def listed(names: tuple[str, ...]) -> str:
        return _code(names).replace(f"``{names[0]}``", f"``{names[0]}`` (default)", 1)

    text = (
        f"{listed(registry.P12_OBJECTIVES)} (Problems 1 and 2); "
        f"{listed(registry.P3_OBJECTIVES)} (Problem 3): "
        + "; ".join(f"``{o.name}``, {o.summary}" for o in registry.OBJECTIVES.values())
        + ". The methods' default is their first objective; a heuristic takes none."
    )
    return _entry("objective", "str, optional", text)


def parameters(keywords: list[str]) -> str:
    """The Parameters section for ``keywords`` (the signature's, in its order), unindented."""
    out = ["Parameters", "----------"]
    for name in keywords:
        if name == "problem":
            out += _problem()
        elif name == "method":
            out += _method()
        elif name == "objective":
            out += _objective()
        elif name in OPTIONS:
            out += _option(name)
        else:
            kind, text = _OTHERS[name]
            out += _entry(name, kind, text)
    return "\n".join(out) + "\n"
