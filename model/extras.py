"""The optional libraries: each heavy library that only an optional feature uses is an extra of
the package (``pip install 'uavplan[plot]'``), and a feature whose extra is missing says which
one to install, in one line (:class:`MissingExtra`; the command line's exit 2).

===========  ============================  ==================================================
extra        libraries                     what needs them
===========  ============================  ==================================================
``plot``     matplotlib                    the figures: ``--plot``, :mod:`uavplan.plotting`
``report``   plotly                        ``uavplan report``, the interactive figures
``ortools``  ortools                       the MILP backends ``ortools-scip``, ``ortools-cpsat``
``cvxpy``    cvxpy                         the MILP backend ``cvxpy`` (the teaching model)
``campaign`` dask[distributed], pyarrow    campaigns on a Dask cluster, Parquet tables
``all``      every library above
===========  ============================  ==================================================

Without any extra the package solves every problem exactly (label-setting and the MILP on
HiGHS, ``--method certify``), checks, verifies and writes certificates, reads every input
format (the contest's ``.xlsx`` too: openpyxl is small) and runs the benchmark library.
"""

from __future__ import annotations

import importlib
from collections.abc import Iterator
from contextlib import contextmanager

EXTRAS = {
    "matplotlib": "plot",
    "plotly": "report",
    "ortools": "ortools",
    "cvxpy": "cvxpy",
    "dask": "campaign",
    "distributed": "campaign",
    "pyarrow": "campaign",
}
"""Optional library (its top-level module) -> the extra that installs it."""


class MissingExtra(ImportError):
    """A feature's optional library is not installed; the message names the extra.

    Attributes
    ----------
    feature
        What was asked for (``"--plot"``, ``"backend ortools-scip"``).
    extra
        The extra that installs the missing library (``"plot"``).
    """

    def __init__(self, feature: str, module: str) -> None:
        self.feature, self.extra = feature, EXTRAS[module]
        super().__init__(
            f"{feature}: needs {module}, which is not installed "
            f"(pip install 'uavplan[{self.extra}]')",
            name=module,
        )


@contextmanager
def needs(feature: str) -> Iterator[None]:
    """Turn the failed import of an optional library (:data:`EXTRAS`) inside the block into
    :class:`MissingExtra` for ``feature``; any other import error stays what it is (a library
    that is installed but broken is not a missing extra)."""
    try:
        yield
    except ModuleNotFoundError as exc:
        top = (exc.name or "").partition(".")[0]
        if top not in EXTRAS:
            raise
        raise MissingExtra(feature, top) from None


def require(feature: str, module: str) -> None:
    """Import ``module`` (an optional library of :data:`EXTRAS`) for ``feature``, before any
    work is done.

    Raises
    ------
    MissingExtra
        If it is not installed.
    """
    with needs(feature):
        importlib.import_module(module)


__all__ = ["EXTRAS", "MissingExtra", "needs", "require"]
