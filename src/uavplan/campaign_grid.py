"""A campaign's grid: the TOML file, read and checked, expanded into runs.

See :mod:`uavplan.campaign` for the file's layout. Every key a grid table may hold is declared
once, with the values it accepts, in :data:`GRID_KEYS`, :data:`INSTANCE_KEYS`,
:data:`GENERATE_KEYS` and :data:`PARAMS_KEYS`; one reader checks each table against its
declaration. Every problem found while reading is a :class:`GridError` naming the file, the
entry and key at fault (``instances[2].generate.area_km``, entries counted from 1 as they
appear in the file) and what was expected.
"""

from __future__ import annotations

import dataclasses
import json
import math
import os
import sys
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from .model import DATASET_PARAMETERS, InstanceError, ParameterError, Parameters, generate, load
from .model.files import read_input
from .model.nesting import NestingError, parse_bounded
from .model.quoting import cut
from .solvers.pipeline import registry

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover
    import tomli as tomllib

METHODS = registry.methods(1)
"""Every method a campaign can run: Problem 1's exact methods, ``certify`` and heuristics."""

OBJECTIVES = [o for o in registry.P12_OBJECTIVES if not registry.OBJECTIVES[o].needs]
"""The objectives a grid can ask of its exact methods (``weighted`` needs a preference)."""


def randomised(method: str) -> bool:
    """Whether ``method`` runs once per seed (it takes a seed: the GAs)."""
    return method != registry.CERTIFY and "seed" in registry.options_of(1, method, None)


def exact(method: str) -> bool:
    """Whether ``method`` is exact (heuristics ignore the grid's objective)."""
    return method == registry.CERTIFY or registry.find(1, method).exact


class GridError(ValueError):
    """A grid file that cannot be run; the message names the file and the entry at fault."""


Check = Callable[[Any], str | None]
"""What is wrong with a value (``None`` if nothing)."""


def shown(value: Any) -> str:
    """``value`` as a grid file spells it (``true``, ``"20"``, ``[16, 8]``, ``nan``), cut to
    :data:`~uavplan.model.quoting.QUOTED` characters."""
    return cut(_spelt(value))


def _spelt(value: Any) -> str:
    if isinstance(value, float) and not math.isfinite(value):
        return str(value)
    if isinstance(value, str):
        value = cut(value)  # before it is escaped: the message shows only its start
    if isinstance(value, list):
        return "[" + ", ".join(map(_spelt, value[:8])) + (", ...]" if len(value) > 8 else "]")
    return json.dumps(value, ensure_ascii=False, default=str)


def _expect(expected: str, ok: Callable[[Any], bool]) -> Check:
    """The check refusing what ``ok`` refuses: ``expected <expected>, got <value>``."""

    def check(value: Any) -> str | None:
        return None if ok(value) else f"expected {expected}, got {shown(value)}"

    return check


def _real(value: Any) -> bool:
    """Whether ``value`` is a finite number (TOML's booleans are not numbers)."""
    return not isinstance(value, bool) and isinstance(value, (int, float)) and math.isfinite(value)


def _number(expected: str, within: Callable[[float], bool] = lambda v: True) -> Check:
    return _expect(expected, lambda v: _real(v) and within(v))


def _name(expected: str) -> Check:
    return _expect(expected, lambda v: isinstance(v, str) and v != "")


def _sides(value: Any) -> bool:
    """Whether ``value`` is one positive side or a pair of them."""
    sides = value if isinstance(value, list) and len(value) == 2 else [value]
    return all(_real(s) and s > 0 for s in sides)


def _choice(what: str, known: list[str]) -> Check:
    def check(value: Any) -> str | None:
        if isinstance(value, str) and value in known:
            return None
        return f"unknown {what} {shown(value)} (known: {', '.join(known)})"

    return check


def _distinct(expected: str, item: Check) -> Check:
    """A non-empty list of distinct values, each passing ``item``."""

    def check(value: Any) -> str | None:
        if not isinstance(value, list) or not value:
            return f"expected a non-empty list of {expected}, got {shown(value)}"
        for i, v in enumerate(value):
            problem = item(v)
            if problem is not None:
                return problem
            if v in value[:i]:
                return f"{shown(v)} appears twice"
        return None

    return check


def _params(value: Any) -> str | None:
    if isinstance(value, str):
        return _choice("parameter set", list(DATASET_PARAMETERS))(value)
    if isinstance(value, dict):
        return None  # its keys are checked against PARAMS_KEYS
    known = ", ".join(DATASET_PARAMETERS)
    return f"expected a parameter set's name ({known}) or a table of values, got {shown(value)}"


SEEDS = _distinct(
    "non-negative integers",
    _expect(
        "non-negative integers",
        lambda v: isinstance(v, int) and not isinstance(v, bool) and v >= 0,
    ),
)

GRID_KEYS: dict[str, Check] = {
    "methods": _distinct("method names", _choice("method", METHODS)),
    "objective": _choice("objective", OBJECTIVES),
    "time_limit": _number("a positive number of seconds", lambda v: v > 0),
    "seeds": SEEDS,
    "instances": _expect(
        "a non-empty array of tables ([[instances]])", lambda v: isinstance(v, list) and v != []
    ),
}
"""The grid's top-level keys; ``methods`` and ``instances`` are required."""

REQUIRED = {"methods": "a non-empty list of method names", "instances": "[[instances]] tables"}

INSTANCE_KEYS: dict[str, Check] = {
    "name": _name("a bundled name or an instance file"),
    "generate": _expect("a table of generate() keywords", lambda v: isinstance(v, dict)),
    "library": _name('a library name or "all"'),
    "seeds": SEEDS,
}
"""The keys of one ``[[instances]]`` entry: exactly one of ``name``, ``generate`` and
``library`` (a name of :func:`uavplan.library.names`, or ``"all"`` for every one of them);
``seeds`` (default ``[0]``) only with ``generate``."""

GENERATE_KEYS: dict[str, Check] = {
    "area_km": _expect("a positive number of km or two of them [x, y]", _sides),
    "density": _number("a number >= 0 (points per km²)", lambda v: v >= 0),
    "vertical_share": _number("a number in [0, 1]", lambda v: 0 <= v <= 1),
    "unreliable_share": _number("a number in [0, 1]", lambda v: 0 <= v <= 1),
    "params": _params,
    "name": _name("a non-empty name"),
    "zones": _expect(
        "a non-negative integer",
        lambda v: isinstance(v, int) and not isinstance(v, bool) and v >= 0,
    ),
    "zone_radius": _expect(
        "two positive numbers [low, high] (m)",
        lambda v: isinstance(v, list) and len(v) == 2 and all(_real(r) and r > 0 for r in v),
    ),
}
"""The keywords of :func:`uavplan.model.generate` a ``generate`` table may give; its ``seed``
is each of the entry's ``seeds``. The generator's own checks (sizes among them) still apply."""

PARAMS_KEYS: dict[str, Check] = {
    name: _number("a number") for name in DATASET_PARAMETERS["dataset1"].as_dict()
}
"""The values a ``params`` table may override (over data set 1's); their ranges are
:class:`~uavplan.model.Parameters`' own."""


@dataclass(frozen=True)
class Run:
    """One cell of the grid: everything a worker needs, and nothing it must share.

    Attributes
    ----------
    instance
        The instance's name in the grid.
    source
        The bundled name or file it is read from (``None``: it is generated).
    generate
        The settings of :func:`uavplan.generate` it is drawn with (``None``: it is read).
    method
        The method that solves it.
    seed
        A heuristic's seed (``None`` for an exact method).
    objective
        The objective.
    time_limit
        The run's time limit (s), or ``None``.
    library
        A library instance's name: it is drawn by the library, and its gaps are measured
        against the library's stored front (nothing is solved to measure them).
    """

    instance: str
    source: str | None
    generate: tuple[tuple[str, Any], ...] | None
    method: str
    seed: int | None
    objective: str
    time_limit: float | None
    library: str | None = None

    @property
    def key(self) -> tuple[str, str, str]:
        return (self.instance, self.method, "" if self.seed is None else str(self.seed))


class _Reader:
    """Checks of one grid file; each refusal names the file and the key at fault."""

    def __init__(self, path: Path) -> None:
        self.path = path

    def bad(self, where: str, what: str) -> GridError:
        return GridError(f"{self.path}: {where}: {what}")

    def check(self, table: dict[str, Any], keys: dict[str, Check], where: str = "") -> None:
        """Refuse a key not in ``keys`` and a value its check refuses."""
        for key, value in table.items():
            at = f"{where}.{key}" if where else key
            if key not in keys:
                raise self.bad(at, f"unknown key (known: {', '.join(sorted(keys))})")
            problem = keys[key](value)
            if problem is not None:
                raise self.bad(at, problem)


def read_grid(path: str | os.PathLike[str]) -> list[Run]:
    """Read a grid file and expand it into runs.

    Raises
    ------
    GridError
        If the file cannot be read or an entry is invalid.
    """
    path = Path(path)
    grid = _toml(path)
    reader = _Reader(path)
    reader.check(grid, GRID_KEYS)
    for required in ("methods", "instances"):
        if required not in grid:
            raise reader.bad(required, f"missing ({REQUIRED[required]})")
    methods = grid["methods"]
    objective = grid.get("objective", "pareto")
    limit = grid.get("time_limit")
    seeds = grid.get("seeds", [0])
    instances = [
        one
        for i, entry in enumerate(grid["instances"], start=1)
        for one in _entry(reader, entry, f"instances[{i}]")
    ]
    names = [name for name, _, _, _ in instances]
    if len(set(names)) != len(names):
        dup = next(n for n in names if names.count(n) > 1)
        raise reader.bad("instances", f"instance {shown(dup)} appears twice")
    return [
        Run(name, src, gen, method, run_seed, objective, limit, lib)
        for name, src, gen, lib in instances
        for method in methods
        for run_seed in (list(seeds) if randomised(method) else [None])
    ]


def _toml(path: Path) -> dict[str, Any]:
    try:
        return parse_bounded(tomllib.loads, read_input(path).decode("utf-8"))
    except OSError as exc:
        raise GridError(f"{path}: cannot read ({exc.strerror})") from None
    except (tomllib.TOMLDecodeError, UnicodeDecodeError, NestingError) as exc:
        raise GridError(f"{path}: not valid TOML ({exc})") from None


Entry = tuple[str, str | None, tuple[tuple[str, Any], ...] | None, str | None]
"""One instance of an entry: its name, file, generate keywords and library name."""


def _entry(reader: _Reader, entry: Any, where: str) -> list[Entry]:
    """The instances of one ``[[instances]]`` entry (:data:`Entry`)."""
    if not isinstance(entry, dict):
        raise reader.bad(where, f"expected a table, got {shown(entry)}")
    reader.check(entry, INSTANCE_KEYS, where)
    if sum(key in entry for key in ("name", "generate", "library")) != 1:
        raise reader.bad(where, "give exactly one of 'name', 'generate' and 'library'")
    if "library" in entry:
        return _library(reader, entry, where)
    if "name" in entry:
        if "seeds" in entry:
            raise reader.bad(
                f"{where}.seeds",
                "only for a 'generate' entry (randomised methods take the top-level 'seeds')",
            )
        local = reader.path.parent / entry["name"]
        source = str(local) if local.exists() else entry["name"]
        try:
            inst = load(source)
        except (InstanceError, ValueError) as exc:  # the loader's own one-line message
            raise reader.bad(f"{where}.name", str(exc)) from None
        return [(inst.name, source, None, None)]
    options = dict(entry["generate"])
    if "seed" in options:
        raise reader.bad(f"{where}.generate.seed", "not here: the entry's 'seeds' gives the seeds")
    reader.check(options, GENERATE_KEYS, f"{where}.generate")
    if isinstance(options.get("params"), dict):
        options["params"] = _overrides(reader, options["params"], f"{where}.generate.params")
    elif "params" in options:
        options["params"] = DATASET_PARAMETERS[options["params"]]
    for key in ("area_km", "zone_radius"):
        if isinstance(options.get(key), list):
            options[key] = tuple(options[key])
    out: list[Entry] = []
    for seed in entry.get("seeds", [0]):
        kw = {**options, "seed": seed}
        try:
            name = generate(**kw).name
        except ParameterError as exc:
            raise _generator_refused(reader, exc, where) from None
        out.append((name, None, tuple(sorted(kw.items())), None))
    return out


def _library(reader: _Reader, entry: dict[str, Any], where: str) -> list[Entry]:
    """The instances of a ``library`` entry: one name, or every one for ``"all"``."""
    from .library import names

    if "seeds" in entry:
        raise reader.bad(f"{where}.seeds", "only for a 'generate' entry")
    chosen = names() if entry["library"] == "all" else [entry["library"]]
    if chosen[0] not in names():
        raise reader.bad(
            f"{where}.library",
            f"{shown(chosen[0])} is not a library instance (uavplan library list names them)",
        )
    return [(name, None, None, name) for name in chosen]


def _generator_refused(reader: _Reader, exc: ParameterError, where: str) -> GridError:
    """The generator's refusal, at the grid key that gave the field it names."""
    if exc.field == "seed":
        return reader.bad(f"{where}.seeds", exc.reason)
    if exc.field in GENERATE_KEYS:
        return reader.bad(f"{where}.generate.{exc.field}", exc.reason)
    return reader.bad(f"{where}.generate", str(exc))


def _overrides(reader: _Reader, values: dict[str, Any], where: str) -> Parameters:
    """Data set 1's parameters with ``values`` overriding them."""
    reader.check(values, PARAMS_KEYS, where)
    try:
        return dataclasses.replace(DATASET_PARAMETERS["dataset1"], **values)
    except ParameterError as exc:
        raise reader.bad(f"{where}.{exc.field}", exc.reason) from None
