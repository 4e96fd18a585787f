"""The library's instances: their definitions (``instances.toml``), names and loading.

Every instance is :func:`uavplan.generate` with the settings of one ``[[instance]]`` table of
``instances.toml`` (package data beside this module): nothing large is stored, and the
generator draws the same instance, bit for bit, on every machine.

A table holds ``name``, ``params`` (``"dataset1"`` or ``"dataset2"``), ``area_km`` (a side,
or ``[x, y]``), ``density`` (points per km²), ``vertical_share``, ``unreliable_share``,
``zones`` (a count; the radii are the generator's default range, 1 to 5 km) and ``seed``;
every key is required. The name is made from the settings (:func:`name_of`), so that it says
what the instance is::

    p1-0100km-d061-v50-u25-z040-s1
    |  |      |    |   |   |    seed
    |  |      |    |   |   no-fly zones (count)
    |  |      |    |   unreliable share (%)
    |  |      |    vertical share (%)
    |  |      density (points per 1 000 km², rounded)
    |  side of the square area (km; 1000x0100km for a rectangle)
    parameter set (p1: data set 1's, p2: data set 2's)

A table whose name is not the one its settings make is refused, as is an unknown key.
"""

from __future__ import annotations

import math
import sys
from dataclasses import dataclass
from functools import cache
from importlib import resources
from typing import Any

from ..model import DATASET_PARAMETERS, Instance, generate
from ..model.quoting import quote

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover
    import tomli as tomllib

DEFINITIONS = "instances.toml"
"""The file of definitions, package data of :mod:`uavplan.library`."""

PARAMS = {"dataset1": "p1", "dataset2": "p2"}
"""The parameter sets an instance may use, and their tag in its name."""

KEYS = (
    "name",
    "params",
    "area_km",
    "density",
    "vertical_share",
    "unreliable_share",
    "zones",
    "seed",
)
"""The keys of one ``[[instance]]`` table, every one required."""


class LibraryError(ValueError):
    """A name that is not in the library, or a library file that is not valid; the message
    names it (and, for a file, the entry and field)."""


@dataclass(frozen=True)
class Definition:
    """One library instance: the settings :func:`uavplan.generate` draws it from.

    Attributes
    ----------
    name
        The instance's name in the library.
    params
        The name of its parameters in :data:`uavplan.DATASET_PARAMETERS`.
    area_km
        The sides of the area (km).
    density
        Correction points per km².
    vertical_share, unreliable_share
        The shares of vertical and of unreliable correction points.
    zones
        The number of no-fly zones.
    seed
        The generator's seed.
    """

    name: str
    params: str
    area_km: tuple[float, float]
    density: float
    vertical_share: float
    unreliable_share: float
    zones: int
    seed: int

    @property
    def points(self) -> int:
        """The number of points, A and B included (the generator's count, drawn or not)."""
        return int(round(self.density * self.area_km[0] * self.area_km[1])) + 2

    @property
    def size(self) -> str:
        """The area as text: ``100 km`` for a square, ``1000 x 100 km`` for a rectangle."""
        x, y = self.area_km
        return f"{x:g} km" if x == y else f"{x:g} x {y:g} km"

    def generate(self) -> Instance:
        """Draw the instance (named :attr:`name`)."""
        x, y = self.area_km
        return generate(
            x if x == y else (x, y),
            seed=self.seed,
            density=self.density,
            vertical_share=self.vertical_share,
            unreliable_share=self.unreliable_share,
            params=DATASET_PARAMETERS[self.params],
            name=self.name,
            zones=self.zones,
        )


def name_of(
    params: str,
    area_km: tuple[float, float],
    density: float,
    vertical_share: float,
    unreliable_share: float,
    zones: int,
    seed: int,
) -> str:
    """The library name of these settings (the scheme of the module docstring)."""
    x, y = area_km
    side = f"{x:04.0f}km" if x == y else f"{x:04.0f}x{y:04.0f}km"
    return (
        f"{PARAMS[params]}-{side}-d{round(1000 * density):03d}-v{round(100 * vertical_share):02d}"
        f"-u{round(100 * unreliable_share):02d}-z{zones:03d}-s{seed}"
    )


def _number(value: Any) -> bool:
    return not isinstance(value, bool) and isinstance(value, (int, float)) and math.isfinite(value)


def _count(value: Any) -> bool:
    return isinstance(value, int) and not isinstance(value, bool) and value >= 0


def definition_from(table: Any, where: str) -> Definition:
    """The :class:`Definition` of one ``[[instance]]`` table; ``where`` names it in errors.

    Raises
    ------
    LibraryError
        If a key is missing or unknown, a value is of the wrong kind, or the name is not the
        one the settings make.
    """
    if not isinstance(table, dict):
        raise LibraryError(f"{where}: expected a table")
    for key in table:
        if key not in KEYS:
            raise LibraryError(f"{where}.{key}: unknown key (known: {', '.join(KEYS)})")
    for key in KEYS:
        if key not in table:
            raise LibraryError(f"{where}.{key}: missing")
    area = table["area_km"]
    sides = area if isinstance(area, list) and len(area) == 2 else [area]
    checks = {
        "name": isinstance(table["name"], str),
        "params": table["params"] in PARAMS,
        "area_km": all(_number(s) and s > 0 for s in sides),
        "density": _number(table["density"]) and table["density"] >= 0,
        "vertical_share": _number(table["vertical_share"]),
        "unreliable_share": _number(table["unreliable_share"]),
        "zones": _count(table["zones"]),
        "seed": _count(table["seed"]),
    }
    for key, ok in checks.items():
        if not ok:
            raise LibraryError(f"{where}.{key}: invalid value {quote(table[key])}")
    settings = {k: table[k] for k in KEYS if k != "name"}
    settings["area_km"] = (float(sides[0]), float(sides[-1]))
    expected = name_of(**settings)
    if table["name"] != expected:
        raise LibraryError(
            f"{where}.name: {quote(table['name'])} is not {quote(expected)}, its settings' name"
        )
    return Definition(name=table["name"], **settings)


@cache
def definitions() -> dict[str, Definition]:
    """Every library instance, by name, in the order of ``instances.toml``."""
    text = resources.files(__package__).joinpath(DEFINITIONS).read_text(encoding="utf-8")
    out: dict[str, Definition] = {}
    for i, table in enumerate(tomllib.loads(text).get("instance", []), start=1):
        d = definition_from(table, f"{DEFINITIONS}: instance[{i}]")
        if d.name in out:
            raise LibraryError(f"{DEFINITIONS}: instance[{i}].name: {quote(d.name)} appears twice")
        out[d.name] = d
    return out


def names() -> list[str]:
    """The names of the library's instances, in the order of ``instances.toml``.

    Examples
    --------
    >>> import uavplan.library
    >>> uavplan.library.names()[0]
    'p2-0025km-d061-v50-u25-z000-s1'
    """
    return list(definitions())


def definition(name: str) -> Definition:
    """The definition of the library instance ``name``.

    Raises
    ------
    LibraryError
        If there is no such instance.
    """
    try:
        return definitions()[name]
    except KeyError:
        raise LibraryError(
            f"{quote(name)} is not a library instance (uavplan library list names them)"
        ) from None


def load(name: str) -> Instance:
    """The library instance ``name``, drawn by the generator.

    Raises
    ------
    LibraryError
        If there is no such instance.
    """
    return definition(name).generate()
