"""Figures: 3-D trajectories, plan views, error sawtooth, Pareto fronts, GA convergence, turning
legs; an instance's no-fly zones drawn in the trajectories and plan views (:mod:`.zones`).

Every function draws on a :class:`matplotlib.figure.Figure` in the package's one style
(:mod:`.style`) and returns it, so a notebook shows it inline; outside a notebook
``fig.show()`` shows it (a :class:`ShowableFigure`; in a script, ``matplotlib.pyplot.show()``
then keeps the window open). Each takes ``ax=`` to draw into a panel of a larger figure.
:func:`save` writes PNG, SVG or PDF. ``uavplan solve --plot`` writes :func:`paths_figure`
through :func:`plot_paths`. The interactive figures (:mod:`.interactive`: :func:`trajectories_3d`,
:func:`front_figure`, :func:`sawtooth_figure`) are plotly's, for notebooks and the HTML report.
"""

from __future__ import annotations

from .convergence import convergence
from .fronts import pareto_front, probability_front
from .interactive import front_figure, sawtooth_figure, trajectories_3d
from .paths import (
    error_profile,
    flown_pieces,
    flown_polyline,
    path_label,
    sawtooth,
    trajectory,
    turn_geometry,
)
from .plan import plan_view
from .style import DPI, FORMATS, SIZES, ShowableFigure, check_format, save
from .summary import MAX_PROFILES, paths_figure, plot_paths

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
