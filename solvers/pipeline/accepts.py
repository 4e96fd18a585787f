"""What an option accepts, declared once: the check that refuses a value and the docs' words.

Each declaration (scikit-learn's ``_parameter_constraints`` are the model) is data: a type and
a range (:class:`Interval`), a set of names (:class:`OneOf`), a callback, an object of a
class, paths, or a fixed number of numbers. The same object refuses a value, with the reason
the API and the command line give (``declaration(value) -> reason or None``), and says what it
accepts for the docs (:meth:`~Accepts.values`): the methods page and the docstring of
:func:`uavplan.solve` are written from it, so neither can say other than the check does.

``annotation`` is the type as :func:`uavplan.solve`'s signature spells it (a test holds the two
equal).
"""

from __future__ import annotations

import difflib
import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any, Protocol

from ...model.quoting import quote


class Accepts(Protocol):
    """The declaration of an option's accepted values."""

    @property
    def annotation(self) -> str:
        """The value's type, as :func:`uavplan.solve`'s signature spells it (``"float"``)."""
        ...

    def __call__(self, value: Any) -> str | None:
        """Why ``value`` is refused, or ``None``."""
        ...

    def values(self) -> str:
        """The accepted values in words, for the docs (``"0 < x < 1"``)."""
        ...


def _number(value: Any) -> bool:
    return not isinstance(value, bool) and isinstance(value, (int, float))


def _integer(value: Any) -> bool:
    return not isinstance(value, bool) and (isinstance(value, int) or hasattr(value, "__index__"))


def _shown(end: float) -> str:
    return str(int(end)) if float(end).is_integer() and abs(end) < 1e15 else f"{end:g}"


def did_you_mean(word: Any, known: Sequence[str]) -> str:
    """``"; did you mean 'x'?"`` for the closest of ``known`` to a misspelt ``word``, or ``""``
    (:func:`difflib.get_close_matches`)."""
    if not isinstance(word, str):
        return ""
    close = difflib.get_close_matches(word, known, n=1)
    return f"; did you mean {quote(close[0])}?" if close else ""


@dataclass(frozen=True)
class Interval:
    """The numbers from ``low`` to ``high`` (``None``: unbounded that way).

    Attributes
    ----------
    integer
        Whether only integers are accepted (else any finite number; never a boolean).
    low, high
        The ends; each belongs to the interval unless ``open_low`` / ``open_high``.
    noun
        What a value must be, in a refusal that names the end it passed: ``must be an
        integer >= 3, got 0``; ``None``: ``must be at least 1, got 0``.
    what
        The whole refusal instead, e.g. ``must be a positive number of seconds``.
    """

    integer: bool
    low: float | None = None
    high: float | None = None
    open_low: bool = False
    open_high: bool = False
    noun: str | None = None
    what: str | None = None

    @property
    def annotation(self) -> str:
        """``int`` or ``float``."""
        return "int" if self.integer else "float"

    def __call__(self, value: Any) -> str | None:
        """Why ``value`` is refused, or ``None``."""
        ok = _integer(value) if self.integer else _number(value) and math.isfinite(value)
        if not ok:
            return f"{self.words()}, got {quote(value)}"
        if self.low is not None and not (value > self.low if self.open_low else value >= self.low):
            return f"{self.words(high=False)}, got {quote(value)}"
        if self.high is not None and not (
            value < self.high if self.open_high else value <= self.high
        ):
            return f"{self.words(low=False)}, got {quote(value)}"
        return None

    def values(self) -> str:
        """The interval as inequalities: ``0 < x < 1``, ``x ≥ 1``; ``any finite number``."""
        low = None if self.low is None else _shown(self.low)
        high = None if self.high is None else _shown(self.high)
        below, above = ("<" if self.open_low else "≤"), ("<" if self.open_high else "≤")
        if low is not None and high is not None:
            return f"{low} {below} x {above} {high}"
        if low is not None:
            return f"x {'>' if self.open_low else '≥'} {low}"
        if high is not None:
            return f"x {above} {high}"
        return "any integer" if self.integer else "any finite number"

    def words(self, *, low: bool = True, high: bool = True) -> str:
        """What the interval accepts, as a refusal says it: the ``low`` end, the ``high``
        end, or both (the default)."""
        if self.what is not None:
            return self.what
        ends = []
        if low and self.low is not None:
            ends.append(
                (
                    ">" if self.open_low else ">=",
                    "more than" if self.open_low else "at least",
                    self.low,
                )
            )
        if high and self.high is not None:
            ends.append(
                (
                    "<" if self.open_high else "<=",
                    "less than" if self.open_high else "at most",
                    self.high,
                )
            )
        if self.noun is None:
            return "must be " + " and ".join(f"{word} {_shown(end)}" for _, word, end in ends)
        return f"must be {self.noun} " + " and ".join(f"{op} {_shown(end)}" for op, _, end in ends)


@dataclass(frozen=True)
class OneOf:
    """One of a set of names; a misspelt one is refused with the closest name."""

    choices: tuple[str, ...]

    @property
    def annotation(self) -> str:
        """``str``."""
        return "str"

    def __call__(self, value: Any) -> str | None:
        """Why ``value`` is refused, or ``None``."""
        if isinstance(value, str) and value in self.choices:
            return None
        return f"expected one of {', '.join(self.choices)}, got {quote(value)}" + did_you_mean(
            value, self.choices
        )

    def values(self) -> str:
        """The names, comma-separated."""
        return ", ".join(self.choices)


@dataclass(frozen=True)
class Callback:
    """A function of one argument, ``argument`` of type ``argument_type``, returning nothing."""

    argument: str
    argument_type: str

    @property
    def annotation(self) -> str:
        """``Callable[[argument_type], None]``."""
        return f"Callable[[{self.argument_type}], None]"

    def __call__(self, value: Any) -> str | None:
        """Why ``value`` is refused, or ``None``."""
        return None if callable(value) else "expected a function of one argument"

    def values(self) -> str:
        """``a function f(message: str)``."""
        return f"a function f({self.argument}: {self.argument_type})"


@dataclass(frozen=True)
class InstanceOf:
    """An object of the class named ``kind`` (named, so that nothing heavy is imported)."""

    kind: str

    @property
    def annotation(self) -> str:
        """The class's name."""
        return self.kind

    def __call__(self, value: Any) -> str | None:
        """Why ``value`` is refused, or ``None``."""
        if type(value).__name__ != self.kind:
            return f"expected a {self.kind} object, got {type(value).__name__}"
        return None

    def values(self) -> str:
        """``a Kind object``."""
        return f"a {self.kind} object"


@dataclass(frozen=True)
class Paths:
    """A list of paths, each a list of point numbers (integers)."""

    @property
    def annotation(self) -> str:
        """``Sequence[Sequence[int]]``."""
        return "Sequence[Sequence[int]]"

    def __call__(self, value: Any) -> str | None:
        """Why ``value`` is refused, or ``None``."""
        shape = "expected a list of paths, each a list of point numbers"
        if isinstance(value, (str, bytes)) or not isinstance(value, Sequence):
            return shape
        for path in value:
            if isinstance(path, (str, bytes)) or not isinstance(path, Sequence):
                return shape
            if not all(_integer(p) for p in path):
                return f"path {quote(list(path))}: point numbers must be integers"
        return None

    def values(self) -> str:
        """The shape."""
        return "a list of paths, each a list of point numbers (integers) from A to B"


@dataclass(frozen=True)
class Numbers:
    """``len(names)`` numbers, each in ``each``; ``what`` is the refusal."""

    names: tuple[str, ...]
    each: Interval
    what: str

    @property
    def annotation(self) -> str:
        """``tuple[float, ...]`` with one ``float`` per name."""
        return f"tuple[{', '.join([self.each.annotation] * len(self.names))}]"

    def __call__(self, value: Any) -> str | None:
        """Why ``value`` is refused, or ``None``."""
        ok = isinstance(value, Sequence) and len(value) == len(self.names)
        if not (ok and all(self.each(q) is None for q in value)):
            return f"{self.what}, got {quote(value)}"
        return None

    def values(self) -> str:
        """``(q1, q2, q3), each x ≥ 0``."""
        return f"({', '.join(self.names)}), each {self.each.values()}"


@dataclass(frozen=True)
class Rule:
    """Any other check, with its words for the docs given."""

    annotation: str
    words: str
    check: Any
    """The function: ``check(value) -> reason or None``."""

    def __call__(self, value: Any) -> str | None:
        """Why ``value`` is refused, or ``None``."""
        return self.check(value)  # type: ignore[no-any-return]

    def values(self) -> str:
        """The given words."""
        return self.words
