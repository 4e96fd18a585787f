"""The error every entry point raises for an option that does not apply or a value out of range.

The Python API names an option by its keyword (``time_limit``), the command line by its flag
(``--time-limit``); the reason is the same words in both, so the CLI turns an
:class:`OptionError` into its one-line usage error by swapping the name alone.
"""

from __future__ import annotations


class OptionError(ValueError):
    """An option that does not apply, or a value out of its range.

    Attributes
    ----------
    option
        The option's keyword in the Python API (``"time_limit"``).
    reason
        What is wrong, in words the command line repeats after its flag.
    """

    option: str
    reason: str

    def __init__(self, option: str, reason: str) -> None:
        self.option, self.reason = option, reason
        super().__init__(f"{option}: {reason}")


def only_for_problem(problem: int) -> str:
    """The reason given for an option that only one problem uses."""
    return f"only used by Problem {problem}"
