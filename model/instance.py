"""The immutable problem instance: points, their kinds and flags, and the parameters."""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property
from typing import TYPE_CHECKING

import numpy as np

from .accepted_input import (
    MAX_COORDINATE,
    MAX_ID,
    coordinate_issue,
    id_issue,
    name_issue,
    points_issue,
)
from .kinds import Kind
from .parameters import Parameters
from .quoting import quote

if TYPE_CHECKING:
    import pandas as pd

    from .arcs import CandidateArcs
    from .error_rule import ErrorRule
    from .zones import Zone, ZoneSet

_ARRAYS = ("ids", "coords", "kinds", "unreliable")
"""The array fields, compared element by element."""


def _frozen(array: np.ndarray) -> np.ndarray:
    array = np.array(array, copy=True)
    array.setflags(write=False)
    return array


@dataclass(frozen=True, eq=False)
class Instance:
    """A planning instance, validated once at construction.

    The accepted ranges are those of :mod:`uavplan.model.accepted_input` (``docs/model.md``,
    *Accepted input*).

    Parameters
    ----------
    ids
        Point numbers, shape ``(n,)``, unique integers of magnitude at most ``2**53 - 1``.
        Paths are written with these ids. At most
        :data:`~uavplan.model.accepted_input.MAX_POINTS` points.
    coords
        Coordinates x, y, z in metres, shape ``(n, 3)``, finite and of magnitude at most
        ``1e9``.
    kinds
        :class:`Kind` code per point, shape ``(n,)``; exactly one start and one end.
    unreliable
        True where a correction is unreliable (Problem 3), shape ``(n,)``.
    params
        The error model's :class:`Parameters`.
    name
        A name for reports, under the rule for names
        (:func:`~uavplan.model.accepted_input.name_issue`: no control, format or line-break
        character), so that the own format writes it on one line and reads it back, and a
        report shows it as written.
    zones
        No-fly zones (:mod:`uavplan.model.zones`): :class:`~uavplan.model.zones.Sphere`,
        :class:`~uavplan.model.zones.Cylinder` and :class:`~uavplan.model.zones.Box` objects,
        or mappings in the own format's form (``{"shape": "sphere", "x": ..., ...}``). No leg
        may enter one; none may hold A or B inside. Empty by default.

    Raises
    ------
    ValueError
        If any array has the wrong shape or content; the message names the field and the row
        (0-based position) at fault.

    Notes
    -----
    Two instances are equal (``==``) when their four arrays are equal element by element
    (:func:`numpy.array_equal`, so ``0.0`` equals ``-0.0``), in the same order, and their
    parameters, names and zones are equal: two loads of one file are equal, and a changed
    coordinate, kind, flag, parameter or name makes them unequal. The hash follows the same
    contents, so an instance can key a dict; it is computed once (the arrays cannot change).
    """

    ids: np.ndarray
    coords: np.ndarray
    kinds: np.ndarray
    unreliable: np.ndarray
    params: Parameters
    name: str = "instance"
    zones: tuple[Zone, ...] = ()
    _index: dict[int, int] = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        ids = np.asarray(self.ids)
        if ids.ndim != 1 or ids.size < 2:
            raise ValueError("field 'ids': expected a 1-D array of at least two point numbers")
        if not np.issubdtype(ids.dtype, np.integer):
            raise ValueError("field 'ids': point numbers must be integers")
        n = ids.size
        too_many = points_issue(n)
        if too_many is not None:
            raise ValueError(f"field 'ids': {too_many}")
        # Compared as doubles, so that an unsigned array beyond int64 is caught before the cast.
        bad = np.flatnonzero(np.abs(ids.astype(float)) > MAX_ID)
        if bad.size:
            issue = id_issue(float(ids[bad[0]]))
            raise ValueError(f"row {bad[0]}: field 'id': point number {ids[bad[0]]} is {issue}")
        coords = np.asarray(self.coords, dtype=float)
        if coords.shape != (n, 3):
            raise ValueError(f"field 'coords': expected shape ({n}, 3), got {coords.shape}")
        bad = np.flatnonzero(~np.isfinite(coords).all(axis=1))
        if bad.size:
            raise ValueError(f"row {bad[0]}: field 'coords': coordinates must be finite")
        bad = np.flatnonzero((np.abs(coords) > MAX_COORDINATE).any(axis=1))
        if bad.size:
            value = float(coords[bad[0]][np.abs(coords[bad[0]]) > MAX_COORDINATE][0])
            issue = coordinate_issue(value)
            raise ValueError(f"row {bad[0]}: field 'coords': coordinate {quote(value)} is {issue}")
        kinds = np.asarray(self.kinds)
        if kinds.shape != (n,):
            raise ValueError(f"field 'kinds': expected shape ({n},), got {kinds.shape}")
        valid = np.isin(kinds, [int(k) for k in Kind])
        if not valid.all():
            row = int(np.flatnonzero(~valid)[0])
            raise ValueError(f"row {row}: field 'kind': unknown kind code {quote(kinds[row])}")
        unreliable = np.asarray(self.unreliable)
        if unreliable.shape != (n,):
            raise ValueError(f"field 'unreliable': expected shape ({n},), got {unreliable.shape}")
        if unreliable.dtype != bool:
            if not np.isin(unreliable, [0, 1]).all():
                row = int(np.flatnonzero(~np.isin(unreliable, [0, 1]))[0])
                raise ValueError(f"row {row}: field 'unreliable': expected 0 or 1")
            unreliable = unreliable.astype(bool)
        index: dict[int, int] = {}
        for row, point in enumerate(ids.tolist()):
            if point in index:
                raise ValueError(f"row {row}: field 'id': duplicate point number {point}")
            index[point] = row
        for kind in (Kind.START, Kind.END):
            count = int(np.count_nonzero(kinds == kind))
            if count != 1:
                raise ValueError(
                    f"field 'kind': expected exactly one {kind.label} point, found {count}"
                )
        if not isinstance(self.params, Parameters):
            raise ValueError("field 'params': expected a Parameters object")
        issue = name_issue(self.name)
        if issue is not None:
            raise ValueError(f"field 'name': {issue}")
        zones = _checked_zones(self.zones, ids, coords, kinds)
        object.__setattr__(self, "zones", zones)
        object.__setattr__(self, "ids", _frozen(ids.astype(np.int64)))
        object.__setattr__(self, "coords", _frozen(coords))
        object.__setattr__(self, "kinds", _frozen(kinds.astype(np.int8)))
        object.__setattr__(self, "unreliable", _frozen(unreliable))
        object.__setattr__(self, "_index", index)

    @property
    def n(self) -> int:
        """Number of points, A and B included."""
        return int(self.ids.size)

    @cached_property
    def start(self) -> int:
        """Row of the start point A."""
        return int(np.flatnonzero(self.kinds == Kind.START)[0])

    @cached_property
    def end(self) -> int:
        """Row of the end point B."""
        return int(np.flatnonzero(self.kinds == Kind.END)[0])

    def kind(self, row: int) -> Kind:
        """Return the :class:`Kind` of the point in ``row``."""
        return Kind(int(self.kinds[row]))

    def row_of(self, point_id: int) -> int:
        """Return the row of point number ``point_id``; ``KeyError`` if there is none."""
        return self._index[int(point_id)]

    def has_id(self, point_id: int) -> bool:
        """Return whether a point numbered ``point_id`` exists."""
        return int(point_id) in self._index

    def ids_of(self, rows: list[int]) -> list[int]:
        """Translate rows to point numbers."""
        return [int(self.ids[r]) for r in rows]

    def with_params(self, params: Parameters) -> Instance:
        """Return the same points and zones under other parameters."""
        return Instance(
            self.ids, self.coords, self.kinds, self.unreliable, params, self.name, self.zones
        )

    def with_zones(self, zones: tuple[Zone, ...] | list[Zone]) -> Instance:
        """Return the same points and parameters with other no-fly zones (``()``: none)."""
        return Instance(
            self.ids,
            self.coords,
            self.kinds,
            self.unreliable,
            self.params,
            self.name,
            tuple(zones),
        )

    @cached_property
    def zone_set(self) -> ZoneSet:
        """The zones, indexed for leg queries (see :mod:`uavplan.model.zones`)."""
        from .zones import ZoneSet

        return ZoneSet(self.zones)

    @cached_property
    def arcs(self) -> CandidateArcs:
        """The candidate arcs, built on first use and kept (see :mod:`uavplan.model.arcs`)."""
        from .arcs import CandidateArcs

        return CandidateArcs.build(self)

    @cached_property
    def open_arcs(self) -> CandidateArcs:
        """The candidate arcs with the legs through no-fly zones kept: Problem 2's relaxation,
        whose flown legs are tested against the zones one by one (:attr:`arcs` when there are
        no zones)."""
        if not self.zones:
            return self.arcs
        from .arcs import CandidateArcs

        return CandidateArcs.build(self, through_zones=True)

    @cached_property
    def rule(self) -> ErrorRule:
        """The error rule the solvers apply (see :mod:`uavplan.model.error_rule`)."""
        from .error_rule import ErrorRule

        return ErrorRule(self)

    @classmethod
    def from_frame(
        cls,
        frame: pd.DataFrame,
        params: Parameters | str,
        name: str = "instance",
        zones: tuple[Zone, ...] | list[Zone] = (),
    ) -> Instance:
        """Build an instance from a :class:`pandas.DataFrame`, one point a row.

        The frame is read as the loaders read a file (:mod:`uavplan.model.frame_format`):
        every cell by the same readers, every refusal the same one-line
        :class:`~uavplan.model.instance_error.InstanceError`, naming the row (the 0-based
        position in the frame) and the field.

        Parameters
        ----------
        frame
            Columns ``id``, ``x``, ``y``, ``z``, ``kind`` and optionally ``unreliable``
            (0 for every point when absent), and no other. ``kind`` holds labels (``start``,
            ``end``, ``vertical``, ``horizontal``), the contest's codes (``-1``, ``2``,
            ``1``, ``0``) or :class:`Kind` members; ``unreliable`` 0/1 or booleans.
        params
            A :class:`Parameters` object or a data set name (``"dataset1"``).
        name
            The instance's name.
        zones
            No-fly zones, as for the constructor (none by default).

        Returns
        -------
        Instance
            The instance, its points in the frame's order.

        Raises
        ------
        TypeError
            If ``frame`` is not a DataFrame.
        InstanceError
            For a missing, repeated or unknown column, a bad cell, unknown parameters, a
            bad name or a bad zone (field ``zones``, naming the zone).

        Examples
        --------
        >>> import pandas as pd
        >>> from uavplan import DATASET_PARAMETERS, Instance
        >>> frame = pd.DataFrame(
        ...     {"id": [0, 1, 2], "x": [0.0, 5e3, 9e3], "y": 0.0, "z": 0.0, "kind": [-1, 1, 2]}
        ... )
        >>> Instance.from_frame(frame, DATASET_PARAMETERS["dataset1"], name="line")
        Instance(name='line', n=3, vertical=1, horizontal=0, unreliable=0)
        >>> Instance.from_frame(frame.assign(x=[0.0, "far", 9e3]), "dataset1")
        Traceback (most recent call last):
        ...
        uavplan.model.instance_error.InstanceError: frame: row 1: field 'x': not a number: 'far'
        """
        from .frame_format import parse_frame
        from .instance_error import InstanceError

        instance = parse_frame(frame, params, name)
        if not zones:
            return instance
        try:
            return instance.with_zones(zones)
        except ValueError as exc:
            raise InstanceError("frame", str(exc), field="zones") from None

    def to_frame(self) -> pd.DataFrame:
        """The points as a :class:`pandas.DataFrame`, the inverse of :meth:`from_frame`.

        Returns
        -------
        pandas.DataFrame
            Columns ``id`` (int64), ``x``, ``y``, ``z`` (float64, m), ``kind`` (the labels
            ``start``, ``end``, ``vertical``, ``horizontal``) and ``unreliable`` (bool), one
            point a row in the instance's order. The parameters, the name and the zones are
            not in it: ``Instance.from_frame(inst.to_frame(), inst.params, inst.name,
            inst.zones) == inst``.

        Examples
        --------
        >>> import uavplan
        >>> inst = uavplan.load("dataset1")
        >>> inst.to_frame().iloc[0].to_dict()
        {'id': 0, 'x': 0.0, 'y': 50000.0, 'z': 5000.0, 'kind': 'start', 'unreliable': False}
        >>> uavplan.Instance.from_frame(inst.to_frame(), inst.params, inst.name) == inst
        True
        """
        from .frame_format import frame_of

        return frame_of(self)

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, Instance):
            return NotImplemented
        if self is other:
            return True
        return (
            self.name == other.name
            and self.params == other.params
            and self.zones == other.zones
            and all(np.array_equal(getattr(self, a), getattr(other, a)) for a in _ARRAYS)
        )

    def __hash__(self) -> int:
        return self._hash

    @cached_property
    def _hash(self) -> int:
        # Adding 0.0 turns -0.0 into 0.0, which == holds equal, so equal instances hash alike.
        coords = self.coords + 0.0
        arrays = (self.ids, coords, self.kinds, self.unreliable)
        return hash((self.name, self.params, self.zones, *(a.tobytes() for a in arrays)))

    def __repr__(self) -> str:
        counts = {k.label: int(np.count_nonzero(self.kinds == k)) for k in Kind}
        return (
            f"Instance(name={self.name!r}, n={self.n}, vertical={counts['vertical']}, "
            f"horizontal={counts['horizontal']}, unreliable={int(self.unreliable.sum())}"
            + (f", zones={len(self.zones)})" if self.zones else ")")
        )


def _checked_zones(
    zones: object, ids: np.ndarray, coords: np.ndarray, kinds: np.ndarray
) -> tuple[Zone, ...]:
    """The zones as a tuple of zone objects, each valid and holding neither A nor B."""
    if not zones:
        return ()
    from .zones import as_zones

    if isinstance(zones, (str, bytes, dict)):
        raise ValueError("field 'zones': expected a sequence of zones")
    checked = as_zones(zones)  # type: ignore[arg-type]
    for kind in (Kind.START, Kind.END):
        row = int(np.flatnonzero(kinds == kind)[0])
        for k, zone in enumerate(checked):
            if zone.contains(coords[row]):
                raise ValueError(
                    f"zone {k}: the {kind.label} point {int(ids[row])} lies inside this "
                    f"{zone.describe()}"
                )
    return checked
