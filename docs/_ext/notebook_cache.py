"""Run the notebooks the build is about to read into the jupyter-cache, one progress line each.

myst-nb, in its ``cache`` mode, runs a notebook the cache does not hold while it reads the
page, silently under ``sphinx-build -q``: a fresh build spends minutes with no output. This
extension runs them first, on Sphinx's ``env-before-read-docs`` event, and prints one line per
notebook to be read, whether taken from the cache or run (with its time)::

    notebook 1/7 notebooks/1-the-model: running ... 12.9 s
    notebook 2/7 notebooks/2-exact-methods: in the cache

The lines go to standard output even under ``-q``, which quiets Sphinx's own chatter, not a
step of minutes. Each notebook runs as myst-nb would run it (nbclient, a fresh kernel, the
notebook's folder as the working directory, ``nb_execution_timeout``) and is stored the way
``tests/test_notebooks.py`` stores it (the committed notebook with the outputs), so myst-nb
then finds every notebook in the cache and runs none.

The kernel talks to the build over IPC (Unix sockets) rather than TCP: nothing of a local
build needs a network port, and ipykernel warns of every kernel it runs over TCP unencrypted.
A cell that fails stops the build with the cell's error (``nb_execution_raise_on_error``).
"""

from __future__ import annotations

import fcntl
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

import nbformat
from nbclient import NotebookClient
from nbclient.exceptions import CellExecutionError, CellTimeoutError
from sphinx.errors import ExtensionError


def executed(path: Path, timeout: int | None) -> nbformat.NotebookNode:
    """The notebook at ``path`` run top to bottom in a fresh kernel, from its folder."""
    from jupyter_client.manager import KernelManager

    nb = nbformat.read(path, as_version=4)
    kernel = nb.metadata.get("kernelspec", {}).get("name", "python3")
    # The sockets' path is absolute: the kernel runs in the notebook's folder, the build in
    # its own, and a relative one would name two different files.
    with tempfile.TemporaryDirectory(prefix="uavplan-kernel-") as sockets:
        km = KernelManager(kernel_name=kernel, transport="ipc", ip=str(Path(sockets) / "k"))
        client = NotebookClient(
            nb, km=km, timeout=timeout, resources={"metadata": {"path": str(path.parent)}}
        )
        try:
            client.execute()
        finally:  # nbclient leaves a kernel it was given running
            if km.has_kernel:
                km.shutdown_kernel(now=False)
    return nb


def _store(cache: Any, path: Path, ran: nbformat.NotebookNode, seconds: float) -> None:
    """Store the committed notebook with ``ran``'s outputs (the cache matches notebooks
    by their code cells' source and metadata, to which the run added its timings)."""
    from jupyter_cache.base import CacheBundleIn

    stored = nbformat.read(path, as_version=4)
    for cell, done in zip(stored.cells, ran.cells):
        if cell.cell_type == "code":
            cell.outputs, cell.execution_count = done.outputs, done.execution_count
    bundle = CacheBundleIn(stored, str(path), data={"execution_seconds": seconds})
    cache.cache_notebook_bundle(bundle, check_validity=False, overwrite=True)


def run_notebooks(app: Any, env: Any, docnames: list[str]) -> None:
    """Run into the cache every notebook among ``docnames`` that it does not hold."""
    if app.config.nb_execution_mode != "cache":
        return
    notebooks = [d for d in sorted(docnames) if env.doc2path(d).suffix == ".ipynb"]
    if not notebooks:
        return
    from jupyter_cache import get_cache

    folder = Path(app.config.nb_execution_cache_path)
    folder.mkdir(parents=True, exist_ok=True)
    cache = get_cache(str(folder))
    for i, docname in enumerate(notebooks, start=1):
        path = Path(env.doc2path(docname))
        head = f"notebook {i}/{len(notebooks)} {docname}:"
        try:
            cache.match_cache_notebook(nbformat.read(path, as_version=4))
        except KeyError:
            pass
        else:
            print(f"{head} in the cache", flush=True)
            continue
        print(f"{head} running ...", end="", flush=True)
        start = time.perf_counter()
        try:
            ran = executed(path, app.config.nb_execution_timeout)
        except (CellExecutionError, CellTimeoutError) as exc:
            print(" failed", flush=True)
            if app.config.nb_execution_raise_on_error:
                raise ExtensionError(f"{path}: {exc}") from exc
            continue  # myst-nb runs it again while reading, and reports its error
        seconds = time.perf_counter() - start
        # the suite's workers store into the same SQLite file (tests/test_notebooks.py)
        with (folder.parent / f"{folder.name}.lock").open("w") as lock:
            fcntl.flock(lock, fcntl.LOCK_EX)
            _store(cache, path, ran, seconds)
        print(f" {seconds:.1f} s", flush=True)
    sys.stdout.flush()


def setup(app: Any) -> dict[str, Any]:
    """Register the step; it reads myst-nb's execution settings."""
    app.setup_extension("myst_nb")
    app.connect("env-before-read-docs", run_notebooks)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
