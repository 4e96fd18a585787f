"""Every output file of the package, written whole or not at all.

:func:`atomic_path` is the one writer: the data go to a temporary file beside the target,
which replaces the target only once it is complete. On any exception (a full disk, an
interrupt: the command line turns SIGINT and SIGTERM into exceptions) the temporary file is
removed and the target is left as it was. :func:`check_target` refuses, before any work
starts, a target that could never be written that way:

- a folder that does not exist, is not a folder, or in which no file can be created (read-only,
  or under ``/proc``);
- an existing directory, or an existing file that is not a regular file (a device such as
  ``/dev/full``, a FIFO, a socket): the file would be replaced, not written into;
- an existing file that is read-only (no write permission bit set, or not writable by this
  process): it is not replaced silently.

Both raise :class:`OutputError`, one line naming the file.

:func:`refuse_overlap` refuses a command whose output is one of its inputs (the same file
through a symbolic or hard link, or a path that resolves to an input's), before anything is
read or written: the command line declares each command's inputs and outputs once
(:func:`uavplan.cli.parser.declared_files`) and checks them here.

:func:`open_input` is the one way every input file is opened (:func:`read_input` reads it
whole): anything but a regular file (a FIFO, a socket, a device, a directory) is refused
without blocking, as :class:`NotRegularFile`, an :class:`OSError` whose ``strerror`` says why,
which every reader turns into its own one-line error.
"""

from __future__ import annotations

import contextlib
import errno
import os
import stat
import tempfile
from collections.abc import Iterable, Iterator
from pathlib import Path
from typing import BinaryIO

from .quoting import quote


class OutputError(ValueError):
    """An output that cannot be written. ``str()`` is one line naming the file.

    Attributes
    ----------
    path
        The output file.
    reason
        What is wrong.
    """

    def __init__(self, path: str | os.PathLike[str], reason: str) -> None:
        self.path, self.reason = str(path), reason
        super().__init__(f"{self.path}: {reason}")


def _refusal(target: Path) -> str | None:
    """Why ``target`` cannot be replaced by a new file, or ``None``."""
    folder = target.parent
    if not folder.exists():
        return f"folder {quote(str(folder))} does not exist"
    if not folder.is_dir():
        return f"{quote(str(folder))} is not a folder"
    try:
        st = target.lstat()
    except FileNotFoundError:
        return None
    except OSError as exc:
        return f"cannot be written ({exc.strerror or exc})"
    if stat.S_ISDIR(st.st_mode):
        return "is a directory"
    if stat.S_ISLNK(st.st_mode):
        return None  # the link itself is replaced, as by any atomic writer
    if not stat.S_ISREG(st.st_mode):
        return "is not a regular file (outputs are written whole, by replacing the file)"
    if not st.st_mode & 0o222 or not os.access(target, os.W_OK):
        return "is read-only"
    return None


def check_target(target: str | os.PathLike[str], *suffixes: str) -> None:
    """Refuse an output that :func:`atomic_path` could not write, before any work starts.

    Parameters
    ----------
    target
        The output file.
    suffixes
        The accepted suffixes (case-insensitive), e.g. ``".csv"``; none: any.

    Raises
    ------
    OutputError
        If the name has another suffix, or the file could not be written (see the module).
    """
    path = Path(target)
    if suffixes and path.suffix.lower() not in suffixes:
        raise OutputError(target, f"the file name must end in {' or '.join(suffixes)}")
    why = _refusal(path)
    if why is not None:
        raise OutputError(target, why)
    # A folder can look writable and refuse (read-only mount, /proc, no permission): try it.
    with _temporary(path):
        pass


@contextlib.contextmanager
def _temporary(target: Path) -> Iterator[str]:
    """A new empty file beside ``target``, removed on leaving unless it was renamed."""
    try:
        fd, tmp = tempfile.mkstemp(
            dir=target.parent, prefix=f".{target.name}.", suffix=target.suffix
        )
    except OSError as exc:
        folder = str(target.parent)
        raise OutputError(
            target, f"cannot create a file in folder {quote(folder)} ({exc.strerror or exc})"
        ) from None
    os.close(fd)
    try:
        yield tmp
    finally:
        with contextlib.suppress(FileNotFoundError):
            os.unlink(tmp)


@contextlib.contextmanager
def atomic_path(target: str | os.PathLike[str]) -> Iterator[str]:
    """Yield a temporary path beside ``target``; on success it replaces ``target``.

    On an exception (an interrupt included) the temporary file is removed and ``target`` is
    left as it was. The new file gets the permissions the process's umask gives any new file
    (not mkstemp's 0600).

    Raises
    ------
    OutputError
        If ``target`` cannot be written (see the module), or writing it fails (a full disk):
        ``target`` is then as it was.
    """
    path = Path(target)
    why = _refusal(path)
    if why is not None:
        raise OutputError(target, why)
    with _temporary(path) as tmp:
        try:
            yield tmp
            umask = os.umask(0)
            os.umask(umask)
            os.chmod(tmp, 0o666 & ~umask)
            os.replace(tmp, path)
        except OSError as exc:
            raise OutputError(target, f"could not be written ({exc.strerror or exc})") from None


class NotRegularFile(OSError):
    """An input that is not a regular file; ``strerror`` says what it is instead."""


NOT_REGULAR = "is not a regular file (a FIFO, socket or device), so it is not read"
"""Why an input that is not a regular file or a directory is refused."""


def _kind_refusal(mode: int) -> str | None:
    if stat.S_ISREG(mode):
        return None
    if stat.S_ISDIR(mode):
        return "is a directory"
    return NOT_REGULAR


@contextlib.contextmanager
def open_input(path: str | os.PathLike[str]) -> Iterator[BinaryIO]:
    """The regular file ``path``, open for reading in binary mode.

    The file is opened with ``O_NONBLOCK`` and judged by ``fstat`` of what was opened, so that
    a FIFO never blocks the program (opening one for reading without it waits for a writer)
    and a file swapped for a FIFO after a ``stat`` is still refused. A path that ``stat``
    already shows to be something else is not opened at all (opening a device can act).

    Raises
    ------
    NotRegularFile
        If ``path`` is a directory, FIFO, socket or device.
    OSError
        If it cannot be opened (``strerror`` says why).
    """
    why = _kind_refusal(os.stat(path).st_mode)
    if why is not None:
        raise NotRegularFile(errno.EINVAL, why, os.fspath(path))
    fd = os.open(path, os.O_RDONLY | os.O_NONBLOCK | getattr(os, "O_CLOEXEC", 0))
    try:
        why = _kind_refusal(os.fstat(fd).st_mode)
        if why is not None:
            raise NotRegularFile(errno.EINVAL, why, os.fspath(path))
        os.set_blocking(fd, True)
        fh = os.fdopen(fd, "rb")
    except BaseException:
        os.close(fd)
        raise
    with fh:
        yield fh


def read_input(path: str | os.PathLike[str]) -> bytes:
    """The bytes of the regular file ``path`` (see :func:`open_input`)."""
    with open_input(path) as fh:
        return fh.read()


def same_file(a: str | os.PathLike[str], b: str | os.PathLike[str]) -> bool:
    """Whether ``a`` and ``b`` name one file: :func:`os.path.samefile` when both exist (so
    through symbolic and hard links), else equal resolved paths."""
    try:
        return os.path.samefile(a, b)
    except (OSError, ValueError):
        pass
    try:
        return os.path.realpath(a) == os.path.realpath(b)
    except (OSError, ValueError):
        return False


def refuse_overlap(inputs: Iterable[tuple[str, str]], outputs: Iterable[tuple[str, str]]) -> None:
    """Refuse outputs that are inputs, or one another, before anything is read or written.

    Parameters
    ----------
    inputs
        ``(what, path)`` of each input file.
    outputs
        ``(flag, path)`` of each output file.

    Raises
    ------
    OutputError
        For the first output that is the same file as an input (:func:`same_file`) or as an
        earlier output, naming both.
    """
    read = list(inputs)
    written: list[tuple[str, str]] = []
    for flag, path in outputs:
        for what, entry in read:
            if same_file(path, entry):
                raise OutputError(
                    path, f"{flag} is the {what} {entry}: an output never replaces an input"
                )
        for other, earlier in written:
            if same_file(path, earlier):
                raise OutputError(path, f"{flag} is the file {other} writes too")
        written.append((flag, path))
