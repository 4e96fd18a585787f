"""Every bad or awkward input of tests/support/hostile.py ends with the contract's exit code
and one stderr line that says what it is: never a traceback, never an ambiguous 1."""

import shutil

import pytest

from hostile import CASES, LINE, run


@pytest.mark.parametrize("case", CASES, ids=[c.name for c in CASES])
def test_each_case_has_its_exit_code_and_one_line(case, tmp_path, processes):
    """The exit code and the first stderr line are the case's; a failure says one line only,
    and a file the case keeps is byte for byte as it was."""
    if case.unprivileged and shutil.which("setpriv") is None:
        pytest.skip("needs setpriv to drop the privilege of overriding file permissions")
    got = run(case, tmp_path, processes)
    assert got.code == case.code, (got.first, got.out[:200])
    assert got.first.startswith(case.stderr), got.first[:300]
    assert len(got.first) <= LINE, got.first[:300]
    assert not got.traceback
    if case.close_stdout:  # the reader has gone: nothing to say, and nobody to say it to
        assert got.lines == 0, got.first
    elif case.code not in (0, 1):
        assert got.lines == 1, got.first
    leftovers = [f for f in got.files if f.startswith(".") or f.endswith(".tmp") or "/." in f]
    assert leftovers == []
