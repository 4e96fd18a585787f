"""What every command shares: usage errors, flag names, value parsing, output checks, printing.

A usage error is one line on stderr and exit code 2. The registry and the checker refuse bad
options with :class:`~uavplan.model.option_error.OptionError` naming the Python keyword; the
command line says the same reason after the flag the user gave (:func:`as_usage`).
"""

from __future__ import annotations

import argparse
import math
import sys
from collections.abc import Callable
from typing import Any, NoReturn

from ..model import Instance, InstanceError, Reliability, Turning, load, write_instance
from ..model.extras import require
from ..model.files import check_target
from ..model.io import REQUIRED_PARAMETERS, STDIN, loads
from ..model.option_error import OptionError
from ..model.own_format import own_text
from ..model.quoting import quote
from ..model.strict_json import dumps as strict_dumps
from ..solvers.pipeline.options import OPTIONS

TURNING_FLAGS = ("--radius", "--heading-at-a", "--turn-model")
"""The flags that build Problem 2's ``turning``."""

RELIABILITY_FLAGS = ("--success", "--cap")
"""The flags that build Problem 3's ``reliability``."""

DASH = "-"
"""The file name that means standard input (an instance read) or standard output (an instance
written); a file of that name is ``./-``."""


class UsageError(Exception):
    """Bad usage; the message is printed as one line and the exit code is 2."""


class Parser(argparse.ArgumentParser):
    """An argument parser whose errors are :class:`UsageError` (one line, exit 2)."""

    def error(self, message: str) -> NoReturn:
        raise UsageError(message)


def given_flags(args: argparse.Namespace, flags: tuple[str, ...]) -> list[str]:
    """The flags among ``flags`` the user gave."""
    return [f for f in flags if getattr(args, f[2:].replace("-", "_"), None) is not None]


def flag_of(option: str, args: argparse.Namespace) -> str:
    """The flag that gave ``option`` (the first one given, for turning and reliability)."""
    if option == "turning":
        return (given_flags(args, TURNING_FLAGS) or ["--radius"])[0]
    if option == "reliability":
        return (given_flags(args, RELIABILITY_FLAGS) or ["--success"])[0]
    if option in OPTIONS and OPTIONS[option].flag is not None:
        return str(OPTIONS[option].flag)
    return f"--{option.replace('_', '-')}"


def as_usage(error: OptionError, args: argparse.Namespace) -> UsageError:
    """The usage error for an option the registry or the checker refused."""
    return UsageError(f"{flag_of(error.option, args)}: {error.reason}")


def instance_of(args: argparse.Namespace) -> Instance:
    """Load the command's instance with its parameter flags (``-``: from standard input)."""
    overrides = {k: getattr(args, k) for k in REQUIRED_PARAMETERS if getattr(args, k) is not None}
    if args.instance == DASH:
        return loads(read_stdin(), STDIN, params=args.params, **overrides)
    return load(args.instance, params=args.params, **overrides)


def read_stdin() -> bytes:
    """Standard input's bytes, to its end; a closed or unreadable one is an
    :class:`~uavplan.model.InstanceError` naming ``standard input``."""
    stream = getattr(sys.stdin, "buffer", None)
    if stream is None:
        raise InstanceError(STDIN, "is closed")
    try:
        return bytes(stream.read())
    except (OSError, ValueError) as exc:
        reason = getattr(exc, "strerror", None) or str(exc)
        raise InstanceError(STDIN, f"cannot be read ({reason})") from None


def write_own(instance: Instance, output: str, quiet: bool) -> None:
    """Write ``instance`` in the own CSV format to ``output`` (atomically), or to standard
    output for ``-`` (and then nothing else); say so on standard output unless ``quiet``."""
    if output == DASH:
        sys.stdout.write(own_text(instance))
        return
    write_instance(instance, output)
    if not quiet:
        print(f"{instance!r} written to {output}")


def turning_of(args: argparse.Namespace, instance: Instance | None) -> Turning | None:
    """Problem 2's settings from the flags: built for Problem 2, or whenever one is given (so
    that the registry can refuse it elsewhere); ``None`` otherwise."""
    if args.problem != 2 and not given_flags(args, TURNING_FLAGS):
        return None
    default = 200.0 if instance is None else instance.params.turning_radius
    radius = default if args.radius is None else args.radius
    if not (math.isfinite(radius) and radius > 0):
        raise UsageError(f"--radius: must be a positive number of metres, got {quote(args.radius)}")
    heading = None
    text = args.heading_at_a
    if text is not None and text.strip().lower() != "free":
        try:
            heading = tuple(float(x) for x in text.split(","))
        except ValueError:
            heading = ()
        if len(heading) != 3 or not all(math.isfinite(x) for x in heading):
            raise UsageError(f"--heading-at-a: expected free or X,Y,Z, got {quote(text)}")
        if not any(heading):
            raise UsageError("--heading-at-a: the heading must not be the zero vector")
    return Turning(radius, heading, args.turn_model or "geometric")  # type: ignore[arg-type]


def reliability_of(args: argparse.Namespace, instance: Instance | None) -> Reliability | None:
    """Problem 3's correction model from the flags, like :func:`turning_of`."""
    success_flag, cap_flag = getattr(args, "success", None), getattr(args, "cap", None)
    if args.problem != 3 and success_flag is None and cap_flag is None:
        return None
    prm = None if instance is None else instance.params
    success = (
        (0.8 if prm is None else prm.success_probability) if success_flag is None else success_flag
    )
    cap = (5.0 if prm is None else prm.failure_cap) if cap_flag is None else cap_flag
    if not (math.isfinite(success) and 0.0 < success <= 1.0):
        raise UsageError(f"--success: must be a probability in (0, 1], got {quote(success_flag)}")
    if not (math.isfinite(cap) and cap >= 0.0):
        raise UsageError(f"--cap: must be an error >= 0, got {quote(cap_flag)}")
    return Reliability(success, cap)


def parse_weights(text: str) -> tuple[float, ...]:
    """``--weights Q1,Q2,Q3`` as numbers (the registry checks them)."""
    try:
        return tuple(float(x) for x in text.split(","))
    except ValueError:
        raise UsageError(
            f"--weights: expected three numbers >= 0 as Q1,Q2,Q3, got {quote(text)}"
        ) from None


def parse_path(text: str) -> list[int]:
    """``--path 0,503,...`` as point numbers (at least one)."""
    try:
        path = [int(p) for p in text.split(",") if p.strip()]
    except ValueError:
        raise UsageError(
            f"--path: expected comma-separated point numbers, got {quote(text)}"
        ) from None
    if not path:
        raise UsageError(f"--path: expected comma-separated point numbers, got {quote(text)}")
    return path


def path_of(text: str, instance: Instance) -> list[int]:
    """``--path`` as a path of ``instance``: known points, each once, starting at A.

    A path that ends short of B is still a path (``check`` reports it infeasible); one that
    names a point the instance lacks, repeats a point or starts elsewhere is bad input.
    """
    path = parse_path(text)
    for point in path:
        if not instance.has_id(point):
            raise UsageError(f"--path: {instance.name} has no point {point}")
    seen: set[int] = set()
    for point in path:
        if point in seen:
            raise UsageError(f"--path: point {point} appears more than once")
        seen.add(point)
    start = int(instance.ids[instance.start])
    if path[0] != start:
        raise UsageError(f"--path: must start at A (point {start}), starts at {path[0]}")
    return path


def writable(path: str, *suffixes: str) -> None:
    """Refuse, before any work, an output that could not be written whole (another suffix, a
    missing or read-only folder, a directory, a device, a read-only file): an
    :class:`~uavplan.model.files.OutputError`, exit 2."""
    check_target(path, *suffixes)


def writable_figure(path: str) -> None:
    """:func:`writable` for a figure: the suffixes the plotting module writes (matplotlib,
    an extra: its absence is a usage error, before any work)."""
    require("--plot", "matplotlib")
    from ..plotting import FORMATS

    writable(path, *FORMATS)


def as_json(obj: dict[str, Any]) -> str:
    """Strict JSON: a non-finite number (no incumbent, no bound) is written as null, the
    library's rule (:func:`uavplan.model.strict_json.dumps`)."""
    return strict_dumps(obj)


def progress_printer(quiet: bool) -> Callable[[str], None]:
    """Print progress lines on stderr, unless ``quiet``."""

    def say(msg: str) -> None:
        if not quiet:
            print(msg, file=sys.stderr, flush=True)

    return say


__all__ = ["InstanceError", "OptionError", "Parser", "UsageError"]
