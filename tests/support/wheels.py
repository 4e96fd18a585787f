"""The package's wheel, built as a user's ``pip wheel .`` would, for the tests of installs."""

from __future__ import annotations

import shutil
import sys
from pathlib import Path

from processes import Processes

ROOT = Path(__file__).resolve().parents[2]

COPY_IGNORES = (".venv", ".git", "build", "*.egg-info", "__pycache__", ".*_cache", ".hypothesis")
"""What the copy of the clone leaves out: environments, caches and earlier builds."""


def built_wheel(tmp: Path, processes: Processes) -> Path:
    """The wheel of the clone, built from a copy of it in ``tmp/src`` (so the build leaves
    nothing, ``build/`` or ``*.egg-info``, in the source tree) into ``tmp/wheels``."""
    src, wheels = tmp / "src", tmp / "wheels"
    shutil.copytree(ROOT, src, ignore=shutil.ignore_patterns(*COPY_IGNORES))
    pip = [sys.executable, "-m", "pip", "--disable-pip-version-check"]
    build = ["wheel", "--quiet", "--no-deps", "--no-build-isolation", "-w", str(wheels), str(src)]
    processes.run([*pip, *build], check=True, cwd=tmp, capture_output=True)
    return next(wheels.glob("uavplan-*.whl"))
