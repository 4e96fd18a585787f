"""Figures: 3-D trajectories, plan views, error sawtooth, Pareto fronts, GA convergence, turning
legs; an instance's no-fly zones drawn in the trajectories and plan views (:mod:`.zones`).

Every function draws on a :class:`matplotlib.figure.Figure` in the package's one style
(:mod:`.style`) and returns it, so a notebook shows it inline; outside a notebook
``fig.show()`` shows it (a :class:`ShowableFigure`; in a script, ``matplotlib.pyplot.show()``
then keeps the window open). Each takes ``ax=`` to draw into a panel of a larger figure.
:func:`save` writes PNG, SVG or PDF. ``uavplan solve --plot`` writes :func:`paths_figure`
through :func:`plot_paths`. The interactive figures (:mod:`.interactive`: :func:`trajectories_3d`,
:func:`front_figure`, :func:`sawtooth_figure`) are plotly's, for notebooks and the HTML report.
matplotlib and plotly are extras of the package (``plot`` and ``report``): a figure whose
library is missing says which extra to install.
"""

from __future__ import annotations

import importlib
import sys
import types
from typing import TYPE_CHECKING, Any

from ..model.extras import needs

if TYPE_CHECKING:
    from .convergence import convergence
    from .flown import flown_pieces, flown_polyline, path_label, sawtooth
    from .fronts import pareto_front, probability_front
    from .interactive import front_figure, sawtooth_figure, trajectories_3d
    from .paths import error_profile, trajectory, turn_geometry
    from .plan import plan_view
    from .style import DPI, FORMATS, SIZES, ShowableFigure, check_format, save
    from .summary import MAX_PROFILES, paths_figure, plot_paths

_LAZY = {
    "convergence": ".convergence",
    "flown_pieces": ".flown",
    "flown_polyline": ".flown",
    "path_label": ".flown",
    "sawtooth": ".flown",
    "pareto_front": ".fronts",
    "probability_front": ".fronts",
    "front_figure": ".interactive",
    "sawtooth_figure": ".interactive",
    "trajectories_3d": ".interactive",
    "error_profile": ".paths",
    "trajectory": ".paths",
    "turn_geometry": ".paths",
    "plan_view": ".plan",
    "DPI": ".style",
    "FORMATS": ".style",
    "SIZES": ".style",
    "ShowableFigure": ".style",
    "check_format": ".style",
    "save": ".style",
    "MAX_PROFILES": ".summary",
    "paths_figure": ".summary",
    "plot_paths": ".summary",
}
"""Exported name -> the module that defines it: each is imported on first use, so that the
interactive figures (plotly) load no matplotlib, and the matplotlib ones no plotly."""


def __getattr__(name: str) -> Any:
    if name not in _LAZY:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    with needs(f"uavplan.plotting.{name}"):
        value = getattr(importlib.import_module(_LAZY[name], __name__), name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted([*globals(), *__all__])


class _Package(types.ModuleType):
    """The package, where an exported name that is also a submodule's (``convergence``) stays
    the exported function when the import system binds the submodule to it."""

    def __setattr__(self, name: str, value: Any) -> None:
        if isinstance(value, types.ModuleType) and _LAZY.get(name) == f".{name}":
            value = getattr(value, name)
        super().__setattr__(name, value)


sys.modules[__name__].__class__ = _Package


__all__ = [
    "DPI",
    "FORMATS",
    "MAX_PROFILES",
    "SIZES",
    "ShowableFigure",
    "check_format",
    "convergence",
    "error_profile",
    "front_figure",
    "flown_pieces",
    "flown_polyline",
    "pareto_front",
    "path_label",
    "paths_figure",
    "plan_view",
    "plot_paths",
    "probability_front",
    "sawtooth",
    "sawtooth_figure",
    "save",
    "trajectories_3d",
    "trajectory",
    "turn_geometry",
]
