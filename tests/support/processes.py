"""Processes a test starts, each ended whatever the test's outcome (the ``processes`` fixture).

Every process starts in a session of its own (so its process group holds it and whatever it
starts: a campaign's workers, a pip build), and :meth:`Processes.end_all` kills each group
that is still there, by its own id, when the test ends: a failed assertion, a timeout or an
interrupted wait leaves nothing running after the test.

:meth:`Processes.run` is :func:`subprocess.run` with a hang guard (:data:`HANG_GUARD`): a
timeout that only stops a test that would otherwise never end, not a margin any result
depends on.
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
from collections.abc import Sequence
from typing import Any

HANG_GUARD = 900.0
"""Seconds after which a process that has not ended fails its test (a hang, not a margin)."""

UAVPLAN = [sys.executable, "-m", "uavplan"]
"""The command line, as a user runs it."""


def terminal_sigint() -> None:
    """In the child: take SIGINT as a terminal would send it (a test runner may ignore it)."""
    signal.signal(signal.SIGINT, signal.SIG_DFL)


class Processes:
    """The processes one test started; see the module docstring."""

    def __init__(self) -> None:
        self.started: list[tuple[subprocess.Popen[Any], bool]] = []

    def start(self, argv: Sequence[str], **kwargs: Any) -> subprocess.Popen[Any]:
        """:class:`subprocess.Popen` in a session of its own, ended at the test's end."""
        kwargs.setdefault("start_new_session", True)
        proc = subprocess.Popen(list(argv), **kwargs)
        self.started.append((proc, bool(kwargs["start_new_session"])))
        return proc

    def uavplan(self, *args: str, **kwargs: Any) -> subprocess.Popen[Any]:
        """``python -m uavplan ARGS``, taking SIGINT as from a terminal, stdout and stderr
        piped as text."""
        kwargs.setdefault("stdout", subprocess.PIPE)
        kwargs.setdefault("stderr", subprocess.PIPE)
        kwargs.setdefault("text", True)
        kwargs.setdefault("preexec_fn", terminal_sigint)
        return self.start([*UAVPLAN, *args], **kwargs)

    def run(
        self,
        argv: Sequence[str],
        *,
        input: Any = None,
        capture_output: bool = False,
        check: bool = False,
        timeout: float = HANG_GUARD,
        **kwargs: Any,
    ) -> subprocess.CompletedProcess[Any]:
        """:func:`subprocess.run`, through :meth:`start` (so it is ended whatever happens)."""
        if input is not None:
            kwargs.setdefault("stdin", subprocess.PIPE)
        if capture_output:
            kwargs.setdefault("stdout", subprocess.PIPE)
            kwargs.setdefault("stderr", subprocess.PIPE)
        proc = self.start(argv, **kwargs)
        out, err = proc.communicate(input, timeout=timeout)
        done = subprocess.CompletedProcess(list(argv), proc.returncode, out, err)
        if check:
            done.check_returncode()
        return done

    def end_all(self) -> None:
        """Kill every process and its group (what it started), by the leader's id; reap it."""
        for proc, own_group in self.started:
            if own_group:  # the group outlives its leader while a child of it runs
                try:
                    os.killpg(proc.pid, signal.SIGKILL)
                except (ProcessLookupError, PermissionError):
                    pass
            if proc.poll() is None:
                proc.kill()
            proc.wait()
            for stream in (proc.stdin, proc.stdout, proc.stderr):
                if stream is not None:
                    stream.close()
        self.started.clear()
