"""The package's colours and names by point kind, shared by the matplotlib figures
(:mod:`.style`) and the interactive ones (:mod:`.interactive`); it imports no drawing library,
so that the HTML report needs no matplotlib."""

from __future__ import annotations

from ..model.kinds import Kind

KIND_COLOURS = {
    Kind.VERTICAL: "#1f77b4",
    Kind.HORIZONTAL: "#ff7f0e",
    Kind.START: "#2ca02c",
    Kind.END: "#d62728",
}
KIND_LABELS = {
    Kind.VERTICAL: "vertical correction point",
    Kind.HORIZONTAL: "horizontal correction point",
    Kind.START: "A",
    Kind.END: "B",
}
VERTICAL, HORIZONTAL = KIND_COLOURS[Kind.VERTICAL], KIND_COLOURS[Kind.HORIZONTAL]
UNRELIABLE = "#ff00ff"
EXACT = "#222222"
#: Colours of successive series (paths, methods) after the exact one.
SERIES = ("#17becf", "#ab9004", "#601ef9", "#960056", "#0b5509", "#00035b")
"""Chosen by their CIEDE2000 distance (ΔE00): each of ``EXACT`` and ``SERIES`` lies at least
25 from every point kind's colour, from ``UNRELIABLE`` (the rings of the unreliable points)
and from the zones' grey, and at least 20 from each other, so that a path is never drawn in
the colour of a marker or of another path (``tests/uavplan/plotting/test_palette.py``
measures it on the figures); magenta rings lie at least 35 from every point kind."""


__all__ = ["EXACT", "HORIZONTAL", "KIND_COLOURS", "KIND_LABELS", "SERIES", "UNRELIABLE", "VERTICAL"]
