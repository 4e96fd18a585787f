"""The ``uavplan-cli`` directive: the CLI reference, rendered from the parser itself.

Each subcommand of ``uavplan.cli.parser.build_parser()`` (and each subcommand of one, such as
``library list``) gets a section with its usage and
its full ``--help`` text, as ``uavplan COMMAND --help`` prints them at a width of 100
columns, so that the reference cannot drift from the command line. :func:`sections` is what
the directive renders; ``tests/test_docs.py`` checks it lists every command of
``uavplan.cli.COMMANDS``.
"""

from __future__ import annotations

import argparse
import os
from contextlib import contextmanager
from typing import Any

from docutils import nodes
from docutils.parsers.rst import Directive

WIDTH = "100"


@contextmanager
def _columns(width: str):
    before = os.environ.get("COLUMNS")
    os.environ["COLUMNS"] = width
    try:
        yield
    finally:
        if before is None:
            del os.environ["COLUMNS"]
        else:
            os.environ["COLUMNS"] = before


def sections() -> list[tuple[str, str, str]]:
    """Return ``(name, usage, help)`` for ``uavplan`` itself and then each subcommand."""
    from uavplan.cli.parser import build_parser

    with _columns(WIDTH):
        parser = build_parser()
        out = [("uavplan", parser.format_usage(), parser.format_help())]
        for action in parser._subparsers._group_actions:  # the one subparsers action
            if isinstance(action, argparse._SubParsersAction):
                for name, sub in action.choices.items():
                    out.append((name, sub.format_usage(), sub.format_help()))
                    out.extend(_nested(name, sub))
    return out


def _nested(name: str, parser: argparse.ArgumentParser) -> list[tuple[str, str, str]]:
    """``(name, usage, help)`` of each subcommand of a subcommand (``library list``, ...)."""
    out = []
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            for child, sub in action.choices.items():
                out.append((f"{name} {child}", sub.format_usage(), sub.format_help()))
    return out


class CliReference(Directive):
    """Render every subcommand's usage and help as a section with a literal block."""

    has_content = False

    def run(self) -> list[nodes.Node]:
        result: list[nodes.Node] = []
        for name, _usage, text in sections():
            title = name if name == "uavplan" else f"uavplan {name}"
            section = nodes.section(
                ids=[nodes.make_id(f"cli-{name.replace(' ', '-')}")], names=[title]
            )
            section += nodes.title(text=title)
            block = nodes.literal_block(text.rstrip(), text.rstrip())
            block["language"] = "text"
            section += block
            result.append(section)
        return result


def setup(app: Any) -> dict[str, Any]:
    app.add_directive("uavplan-cli", CliReference)
    return {"version": "1", "parallel_read_safe": True, "parallel_write_safe": True}
