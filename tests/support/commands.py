"""The subcommands of ``uavplan``, walked from its parser, for tests that must cover every
command and every option (a new one is covered without editing the test)."""

from __future__ import annotations

import argparse

from uavplan.cli.parser import build_parser


def commands(
    parser: argparse.ArgumentParser, path: tuple[str, ...] = ()
) -> list[tuple[tuple[str, ...], argparse.ArgumentParser]]:
    """Every (sub)command of ``parser`` that runs, with the words that name it."""
    found = []
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            for name, sub in action.choices.items():
                inner = commands(sub, (*path, name))
                found += inner or [((*path, name), sub)]
    return found


COMMANDS = commands(build_parser())
"""``(words, parser)`` of each command: ``(("solve",), ...)``, ``(("library", "score"), ...)``."""
