"""The ``uavplan`` command line: solve, compare, check, convert, generate, export-model, bench,
library, verify, report.

``--problem 2`` (solve, compare, check) flies every leg under a turning radius: ``--radius``,
``--heading-at-a`` and ``--turn-model`` say how (see :mod:`uavplan.model.turning`).
``--problem 3`` (solve, check) makes corrections at unreliable points fail with probability
1 - ``--success``, leaving min(error, ``--cap``) (see :mod:`uavplan.model.reliability`).
``solve``'s choices and usage errors come from the registry
(:mod:`uavplan.solvers.pipeline.registry`).

Exit codes (:mod:`uavplan.cli.failures`): 0 success (``check``: feasible); 1 no path
(``solve``: infeasible, none found within the time limit, or none found by a heuristic) or an
infeasible path (``check``), and nothing else; 2 bad input or usage (one line on stderr,
nothing written); 3 a bug (a method returned a path the checker rejects, the two exact methods
disagree, a heuristic claims to beat the exact front, or any unexpected exception); 130 and 143
interrupted by SIGINT or SIGTERM (every output as it was, or whole). An output that is one of
the command's inputs (the parser declares both) is refused before anything is read or written.
Standard output closed by its reader (``| head``) ends the command silently with 0.

Start-up
    :func:`main` installs its SIGINT and SIGTERM handlers before it imports anything heavy
    (the package's names load on first use, see :mod:`uavplan`): a signal while numpy and
    the commands load ends the command with one line and 128 + the signal's number, and no
    traceback. The command's own handlers (:class:`~uavplan.cli.failures.Signals`) take over
    once it starts.
"""

from __future__ import annotations

import os
import signal
import sys
from types import FrameType
from typing import Any

SIGNALS = (signal.SIGINT, signal.SIGTERM)


def _interrupted_at_start(signum: int, frame: FrameType | None) -> None:
    """Nothing is written yet: say so in one line and end at once."""
    name = signal.Signals(signum).name
    os.write(2, f"uavplan: interrupted by {name}\n".encode())
    os._exit(128 + signum)


def main(argv: list[str] | None = None) -> int:
    """Run the command line; return the exit code (see :mod:`uavplan.cli.failures`).

    Without ``argv`` this is the process's own command line (``sys.argv``), run as a program:
    see :func:`uavplan.cli.program.run`.
    """
    program = argv is None
    if program:
        for s in SIGNALS:
            if signal.getsignal(s) is not signal.SIG_IGN:  # ignored by the parent: stays
                signal.signal(s, _interrupted_at_start)
    from .program import run

    return run(sys.argv[1:] if argv is None else list(argv), program=program)


def __getattr__(name: str) -> Any:
    if name in ("COMMANDS", "UsageError", "build_parser"):
        from . import program

        return getattr(program, name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


__all__ = ["COMMANDS", "UsageError", "build_parser", "main"]


if __name__ == "__main__":
    sys.exit(main())
