"""The one style every figure shares: colours by point kind, sizes, fonts, and saving.

Figures are built directly, never through ``pyplot``'s global state, so that drawing works
without a display, nothing keeps a figure alive after use, and a notebook shows the returned
figure once, inline. Each is a :class:`ShowableFigure`, which :meth:`~ShowableFigure.show`
hands to ``pyplot`` when asked, so that a script or a terminal shows it too. :func:`save`
writes PNG, SVG or PDF, chosen by the file's suffix.
"""

from __future__ import annotations

import functools
import os
from collections.abc import Callable
from pathlib import Path
from typing import Any, TypeVar

import matplotlib
from matplotlib.axes import Axes
from matplotlib.figure import Figure, SubFigure

from ..model.files import atomic_path
from .palette import (  # noqa: F401  (the style's colours, by their old names too)
    EXACT,
    HORIZONTAL,
    KIND_COLOURS,
    KIND_LABELS,
    SERIES,
    UNRELIABLE,
    VERTICAL,
)

#: Figure sizes in inches; saved at ``DPI`` they give the pixel sizes the tests check.
SIZES = {
    "trajectory": (7.0, 5.5),
    "errors": (7.0, 3.2),
    "front": (6.0, 4.0),
    "front3d": (7.0, 5.5),
    "convergence": (7.0, 4.0),
    "turn": (6.0, 5.0),
    "plan": (7.0, 5.0),
}
DPI = 110
FORMATS = (".png", ".svg", ".pdf")

RC: Any = {
    "font.size": 9,
    "axes.titlesize": 10,
    "axes.labelsize": 9,
    "legend.fontsize": 8,
    "axes.grid": True,
    "grid.alpha": 0.3,
    "axes.spines.top": False,
    "axes.spines.right": False,
    "savefig.dpi": DPI,
    "svg.fonttype": "none",
}

AS_WRITTEN: Any = {"text.parse_math": False}
"""What drawing adds to :data:`RC`: mathtext off, so every text a drawing function makes (a
name, a label, a title) is drawn as written. With it on, a zone named ``$x^2$`` would be drawn
as a formula, and one named ``$\\frac$`` would stop the drawing (a parse error). Saving does
not set it: tick labels, made as the figure is drawn, keep matplotlib's own mathtext (a log
axis's powers of ten)."""

F = TypeVar("F", bound=Callable[..., Any])


class ShowableFigure(Figure):
    """A figure made without ``pyplot`` that can still be shown outside a notebook.

    In a notebook it shows as the cell's value, like any figure. Elsewhere, ``fig.show()``
    hands it to ``pyplot`` first (which gives it a window of the current backend), then shows
    it; in a script, ``matplotlib.pyplot.show()`` after it keeps the window open. A plain
    :class:`~matplotlib.figure.Figure` made without ``pyplot`` refuses ``show()``.
    """

    def show(self, warn: bool = True) -> None:
        """Show the figure in a window of the current backend, handing it to ``pyplot`` on
        the first call (``warn``: as :meth:`matplotlib.figure.Figure.show`)."""
        if self.canvas.manager is None:
            import matplotlib.pyplot as plt

            # pyplot.figure builds its manager and window around whatever FigureClass returns
            plt.figure(FigureClass=lambda *args, **kwargs: self)  # type: ignore[arg-type]
        super().show(warn)


def styled(func: F) -> F:
    """Run a drawing function under the package's rc settings, mathtext off
    (:data:`AS_WRITTEN`)."""

    @functools.wraps(func)
    def wrapper(*args: Any, **kwargs: Any) -> Any:
        with matplotlib.rc_context({**RC, **AS_WRITTEN}):
            return func(*args, **kwargs)

    return wrapper  # type: ignore[return-value]


def new_axes(size: str, ax: Axes | None, projection: str | None = None) -> tuple[Figure, Any]:
    """Return the root figure of ``ax`` and ``ax``, or a new figure of the named size with one
    axes (typed ``Any``: 3-D axes add methods the 2-D type does not declare)."""
    if ax is not None:
        fig = ax.figure
        root = fig.figure if isinstance(fig, SubFigure) else fig
        assert isinstance(root, Figure)
        ax.title.set_parse_math(False)  # made with the caller's axes, before AS_WRITTEN
        if projection is None:
            # Axes made outside the style (a caller's panel grid) get its look here.
            ax.grid(True, alpha=RC["grid.alpha"])
            ax.spines[["top", "right"]].set_visible(False)
        return root, ax
    fig = ShowableFigure(figsize=SIZES[size], dpi=DPI, layout="constrained")
    return fig, fig.add_subplot(1, 1, 1, projection=projection)


def check_format(path: str | os.PathLike[str]) -> str:
    """Return the file format of ``path`` (``png``, ``svg`` or ``pdf``), or raise
    ``ValueError``."""
    suffix = Path(path).suffix.lower()
    if suffix not in FORMATS:
        known = f"{', '.join(FORMATS[:-1])} or {FORMATS[-1]}"
        raise ValueError(
            f"{os.fspath(path)}: figures are written as {known}, not {suffix or 'no suffix'!r}"
        )
    return suffix[1:]


def save(fig: Figure, path: str | os.PathLike[str], dpi: int = DPI) -> Path:
    """Write ``fig`` to ``path`` as PNG, SVG or PDF (by suffix), atomically; return the path.

    The file appears complete or not at all. Its size is the figure's size at ``dpi`` (no
    tight cropping), so a figure of the size ``SIZES[name]`` gives a known pixel size.

    Examples
    --------
    >>> import tempfile
    >>> from pathlib import Path
    >>> from uavplan import plotting
    >>> fig = plotting.turn_geometry((0, 0, 0), (1, 0, 0), (500, 800, 100), radius=200)
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     plotting.save(fig, Path(folder) / "leg.svg").suffix
    '.svg'
    """
    fmt = check_format(path)
    with matplotlib.rc_context(RC), atomic_path(path) as tmp:
        fig.savefig(tmp, dpi=dpi, format=fmt)
    return Path(path)
