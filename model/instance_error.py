"""The error every instance reader raises: one line naming the file, the row and the field."""

from __future__ import annotations


class InstanceError(ValueError):
    """Bad instance input. ``str()`` is one line naming the file, row and field (a line break in
    any of them, or in the message, is written as its escape).

    Attributes
    ----------
    source
        The file (or bundled name) being read.
    message
        What is wrong.
    row
        The 1-based line or spreadsheet row at fault, or ``None``.
    field
        The field at fault (``"x"``, ``"kind"``, ``"theta"``, ...), or ``None``.
    """

    source: str
    message: str
    row: int | None
    field: str | None

    def __init__(
        self, source: str, message: str, row: int | None = None, field: str | None = None
    ) -> None:
        self.source, self.row, self.field, self.message = source, row, field, message
        parts = [source]
        if row is not None:
            parts.append(f"row {row}")
        if field is not None:
            parts.append(f"field '{field}'")
        super().__init__(one_line(": ".join(parts + [message])))


LINE_BREAKS = "\n\r\v\f\x1c\x1d\x1e\x85\u2028\u2029"
"""Every character ``str.splitlines`` breaks a line on."""

_ESCAPES = {ord(c): repr(c)[1:-1] for c in LINE_BREAKS}


def one_line(text: str) -> str:
    """``text`` with each line break written as its escape (a file name may hold one)."""
    return text.translate(_ESCAPES)
