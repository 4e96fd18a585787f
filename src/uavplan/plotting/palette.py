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
UNRELIABLE = "#7f007f"
EXACT = "#222222"
#: Colours of successive series (paths, methods) after the exact one.
SERIES = ("#9467bd", "#8c564b", "#17becf", "#bcbd22", "#e377c2", "#7f7f7f")


__all__ = ["EXACT", "HORIZONTAL", "KIND_COLOURS", "KIND_LABELS", "SERIES", "UNRELIABLE", "VERTICAL"]
