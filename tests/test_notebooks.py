"""The teaching notebooks are committed without outputs and run top to bottom without error."""

from __future__ import annotations

import fcntl
import json
import warnings
from pathlib import Path

import nbclient
import nbformat
import pytest

FOLDER = Path(__file__).resolve().parent.parent / "notebooks"
CACHE = FOLDER.parent / "build" / "jupyter_cache"
"""jupyter-cache of the executed notebooks, which the site's build (docs/conf.py) reuses."""
EXPECTED = [
    "1-the-model.ipynb",
    "2-exact-methods.ipynb",
    "3-heuristics.ipynb",
    "4-turning-radius.ipynb",
    "5-unreliable-corrections.ipynb",
    "6-auditing-the-paper.ipynb",
    "7-no-fly-zones.ipynb",
]
NOTEBOOKS = sorted(FOLDER.glob("*.ipynb"))


def test_the_seven_notebooks_are_there():
    """notebooks/ holds exactly the seven teaching notebooks, in reading order."""
    assert [p.name for p in NOTEBOOKS] == EXPECTED


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.stem)
def test_committed_without_outputs(path):
    """No code cell carries outputs or an execution count, and no widget state is stored."""
    raw = json.loads(path.read_text(encoding="utf-8"))
    nbformat.validate(nbformat.reads(json.dumps(raw), as_version=4))
    for i, cell in enumerate(raw["cells"]):
        if cell["cell_type"] == "code":
            assert cell.get("outputs") == [], f"{path.name}: cell {i} has outputs"
            assert cell.get("execution_count") is None, f"{path.name}: cell {i} was executed"
    assert "widgets" not in raw.get("metadata", {}), f"{path.name}: widget state stored"


@pytest.mark.slow
@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.stem)
def test_runs_top_to_bottom(path):
    """Every cell executes without error in a fresh kernel, from the notebooks folder."""
    nb = nbformat.read(path, as_version=4)
    client = nbclient.NotebookClient(
        nb, timeout=900, kernel_name="python3", resources={"metadata": {"path": str(FOLDER)}}
    )
    client.execute()
    errors = [
        out
        for cell in nb.cells
        if cell.cell_type == "code"
        for out in cell.get("outputs", [])
        if out.get("output_type") == "error"
    ]
    assert not errors, errors
    _cache(path, nb)


def _cache(path: Path, executed: nbformat.NotebookNode) -> None:
    """Store the executed notebook for ``make docs``, which then need not run it again."""
    try:
        from jupyter_cache import get_cache
        from jupyter_cache.base import CacheBundleIn
    except ImportError:  # the docs extra is not installed: nothing will read the cache
        return
    # the committed notebook with the outputs: the cache matches notebooks by their code
    # cells' source and metadata, to which the run added its timings
    stored = nbformat.read(path, as_version=4)
    for cell, ran in zip(stored.cells, executed.cells):
        if cell.cell_type == "code":
            cell.outputs, cell.execution_count = ran.outputs, ran.execution_count
    CACHE.mkdir(parents=True, exist_ok=True)
    try:
        with (CACHE.parent / "jupyter_cache.lock").open("w") as lock:
            fcntl.flock(lock, fcntl.LOCK_EX)  # xdist workers share one SQLite file
            get_cache(str(CACHE)).cache_notebook_bundle(
                CacheBundleIn(stored, str(path)), check_validity=False, overwrite=True
            )
    except Exception as exc:  # noqa: BLE001 - a cache miss only costs the docs a rerun
        warnings.warn(f"{path.name}: not cached for the docs ({exc})", stacklevel=1)
