"""Point kinds, with the codes of the contest files and the names of the project's format."""

from __future__ import annotations

from enum import IntEnum


class Kind(IntEnum):
    """Kind of a point. The values are the contest files' codes (column 5)."""

    START = -1
    HORIZONTAL = 0
    VERTICAL = 1
    END = 2

    @property
    def label(self) -> str:
        """Name used in the project's own CSV format."""
        return self.name.lower()

    @classmethod
    def from_label(cls, text: str) -> Kind:
        """Parse a name of the project's own format (``start``, ``end``, ``vertical``, ...)."""
        try:
            return cls[text.strip().upper()]
        except KeyError:
            names = ", ".join(k.label for k in cls)
            raise ValueError(f"unknown kind {text.strip()!r} (expected one of {names})") from None
