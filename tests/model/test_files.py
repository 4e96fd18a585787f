"""Tests of atomic file output: whole or nothing, and every target it cannot write refused."""

import errno
import os
import shutil
import sys
from pathlib import Path

import pytest

from uavplan.model.files import (
    NotRegularFile,
    OutputError,
    atomic_path,
    check_target,
    open_input,
    read_input,
    refuse_overlap,
    same_file,
)


def test_a_finished_write_replaces_the_target_with_ordinary_permissions(tmp_path):
    """A finished write replaces the target at once, with the umask's permissions."""
    target = tmp_path / "out.csv"
    target.write_text("old")
    with atomic_path(target) as tmp:
        assert os.path.dirname(tmp) == str(tmp_path) and tmp != str(target)
        with open(tmp, "w") as fh:
            fh.write("new")
        assert target.read_text() == "old"  # nothing shows before the end
    assert target.read_text() == "new"
    assert [p.name for p in tmp_path.iterdir()] == ["out.csv"]
    umask = os.umask(0)
    os.umask(umask)
    assert target.stat().st_mode & 0o777 == 0o666 & ~umask


def test_a_failed_write_leaves_the_target_and_no_temporary_file(tmp_path):
    """On an exception the target is unchanged (or still absent) and the temporary is gone."""
    target = tmp_path / "out.csv"
    target.write_text("old")
    with pytest.raises(RuntimeError), atomic_path(target) as tmp:
        with open(tmp, "w") as fh:
            fh.write("half")
        raise RuntimeError("interrupted")
    assert target.read_text() == "old"
    assert [p.name for p in tmp_path.iterdir()] == ["out.csv"]
    with pytest.raises(RuntimeError), atomic_path(tmp_path / "new.csv"):
        raise RuntimeError("interrupted")
    assert not (tmp_path / "new.csv").exists()


def test_a_target_that_cannot_be_replaced_is_refused_before_and_at_writing(tmp_path):
    """A directory, a device, a read-only file, a missing folder or a folder that is a file
    is an OutputError naming the file, from check_target and atomic_path alike; nothing is
    created and the target is untouched."""
    (tmp_path / "d.csv").mkdir()
    readonly = tmp_path / "ro.csv"
    readonly.write_text("keep")
    readonly.chmod(0o444)
    (tmp_path / "file").write_text("")
    cases = {
        tmp_path / "d.csv": "is a directory",
        Path("/dev/null"): "is not a regular file",
        readonly: "is read-only",
        tmp_path / "no" / "x.csv": "folder '.*no' does not exist",
        tmp_path / "file" / "x.csv": "'.*file' is not a folder",
    }
    before = sorted(p.name for p in tmp_path.iterdir())
    for target, why in cases.items():
        with pytest.raises(OutputError, match=f"^{target}: {why}"):
            check_target(target)
        with pytest.raises(OutputError, match=f"^{target}: {why}"), atomic_path(target):
            pytest.fail("the body must not run")
    assert sorted(p.name for p in tmp_path.iterdir()) == before
    assert readonly.read_text() == "keep"


def test_check_target_refuses_another_suffix_and_leaves_no_probe(tmp_path):
    """The suffix is checked case-insensitively; the folder's probe file does not stay."""
    check_target(tmp_path / "a.CSV", ".csv")
    with pytest.raises(OutputError, match=r"a\.txt: the file name must end in \.csv or \.parquet"):
        check_target(tmp_path / "a.txt", ".csv", ".parquet")
    assert list(tmp_path.iterdir()) == []


def test_a_failed_write_is_an_output_error_and_the_target_stays(tmp_path):
    """An OSError while writing (a full disk) is an OutputError; the target is as it was."""
    target = tmp_path / "out.csv"
    target.write_text("old")
    with pytest.raises(OutputError, match=r"out\.csv: could not be written \(No space left"):
        with atomic_path(target):
            raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))
    assert target.read_text() == "old"
    assert [p.name for p in tmp_path.iterdir()] == ["out.csv"]


@pytest.mark.skipif(shutil.which("setpriv") is None, reason="needs setpriv to drop privileges")
def test_a_read_only_folder_is_refused_without_privileges(tmp_path, processes):
    """In a folder without write permission (checked in a process that cannot override file
    permissions, as root otherwise can), check_target refuses with the system's reason."""
    folder = tmp_path / "ro"
    folder.mkdir()
    folder.chmod(0o555)
    code = (
        "from uavplan.model.files import check_target, OutputError\n"
        f"try:\n    check_target({str(folder / 'x.csv')!r})\n"
        "except OutputError as e:\n    print(e)\n"
    )
    drop = ["setpriv", "--bounding-set=-dac_override,-dac_read_search", "--"]
    out = processes.run([*drop, sys.executable, "-c", code], capture_output=True, text=True)
    assert out.stdout.strip().endswith(
        f"x.csv: cannot create a file in folder {str(folder)!r} (Permission denied)"
    ), out.stdout + out.stderr
    assert list(folder.iterdir()) == []


@pytest.fixture
def fifo(tmp_path):
    """A FIFO with a writer end held open, so that a reader which regresses to a blocking open
    cannot hang the suite (it would read nothing, and be refused for that)."""
    path = tmp_path / "fifo.json"
    os.mkfifo(path)
    keep = os.open(path, os.O_RDWR | os.O_NONBLOCK)
    yield path
    os.close(keep)


def test_a_regular_file_is_read_whole(tmp_path):
    """``read_input`` returns a regular file's bytes, through a symbolic link too."""
    (tmp_path / "a.csv").write_bytes(b"x,y\n")
    os.symlink("a.csv", tmp_path / "link.csv")
    assert read_input(tmp_path / "a.csv") == b"x,y\n"
    assert read_input(tmp_path / "link.csv") == b"x,y\n"


def test_anything_but_a_regular_file_is_refused_as_an_os_error(tmp_path, fifo):
    """A directory, a FIFO, a device and a socket are each refused, with a reason."""
    import socket

    sock_path = tmp_path / "s.sock"
    sock = socket.socket(socket.AF_UNIX)
    sock.bind(str(sock_path))
    try:
        for path, why in [
            (tmp_path, "is a directory"),
            (fifo, "is not a regular file"),
            ("/dev/null", "is not a regular file"),
            (sock_path, "is not a regular file"),
        ]:
            with pytest.raises(NotRegularFile) as info:
                read_input(path)
            assert isinstance(info.value, OSError) and info.value.strerror.startswith(why)
    finally:
        sock.close()


def test_a_fifo_swapped_in_after_the_stat_is_refused_by_what_was_opened(fifo, monkeypatch):
    """The judgement is ``fstat`` of the opened descriptor: a ``stat`` that saw a regular file
    (the file replaced by a FIFO since) does not let the FIFO be read."""
    regular = os.stat(__file__)
    real_stat = os.stat
    monkeypatch.setattr(os, "stat", lambda p, *a, **k: regular if p == fifo else real_stat(p))
    with pytest.raises(NotRegularFile), open_input(fifo):
        pass


def test_a_fifo_never_blocks_a_reader_without_a_writer(tmp_path, processes):
    """Reading a FIFO nobody writes to ends at once in a refusal (in a child process with a
    timeout, so that a regression fails the test instead of hanging it)."""
    os.mkfifo(tmp_path / "f")
    code = (
        "from uavplan.model.files import read_input\n"
        "try:\n    read_input('f')\nexcept OSError as e:\n    print(e.strerror)"
    )
    done = processes.run(
        [sys.executable, "-c", code], cwd=tmp_path, capture_output=True, text=True, timeout=60
    )
    assert done.stdout.startswith("is not a regular file")


def test_same_file_sees_through_links_and_unresolved_names(tmp_path):
    """Symbolic and hard links and ``missing/../name`` are the file; another file is not."""
    (tmp_path / "a").write_text("a")
    (tmp_path / "b").write_text("b")
    os.symlink("a", tmp_path / "s")
    os.link(tmp_path / "a", tmp_path / "h")
    for other in ("a", "s", "h", "missing/../a"):
        assert same_file(tmp_path / "a", tmp_path / other)
    assert not same_file(tmp_path / "a", tmp_path / "b")
    assert not same_file(tmp_path / "a", tmp_path / "absent")


def test_refuse_overlap_names_the_output_and_the_input(tmp_path):
    """The first output that is an input, or an earlier output, is refused; others pass."""
    (tmp_path / "in.csv").write_text("x")
    inputs = [("instance file", str(tmp_path / "in.csv"))]
    refuse_overlap(inputs, [("-o", str(tmp_path / "out.csv"))])
    with pytest.raises(OutputError, match="-o is the instance file .*in.csv: an output never"):
        refuse_overlap(inputs, [("-o", str(tmp_path / "in.csv"))])
    with pytest.raises(OutputError, match="--plot is the file -o writes too"):
        refuse_overlap(inputs, [("-o", str(tmp_path / "x")), ("--plot", str(tmp_path / "x"))])
