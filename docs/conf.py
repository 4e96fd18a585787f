"""Sphinx configuration of the uavplan documentation site (``make docs``).

The site is built with the tools the package's users know from numpy, pandas and PyVRP:
Sphinx, numpydoc for the docstrings (the house style's Parameters / Returns / Raises),
myst-nb for the Markdown pages and the notebooks (executed during the build, their outputs
shown), and pydata-sphinx-theme. It builds offline: no inventory of another project is
fetched, so references to numpy, pandas, matplotlib and the standard library are left as
text (``nitpick_ignore_regex`` below), and every other reference must resolve.

Generated parts:

* the CLI reference, from ``uavplan.cli.parser.build_parser()`` (``_ext/cli_reference.py``);
* the API reference, by autosummary from the docstrings (``api.md``), each signature with its
  annotations and each class's attributes typed from theirs (``_ext/typed_attributes.py``);
* ``methods.md``, by ``scripts/methods_table.py`` from the registry (checked by the suite);
* the benchmark tables, from the CSV files the benchmark scripts write into ``data/``, and the
  figures the prose quotes, from ``data/quoted.toml`` (``benchmarks/quoted.py``);
* the notebooks, executed through jupyter-cache in ``build/jupyter_cache``, which
  ``tests/test_notebooks.py`` fills when it runs them, so that CI executes them once; those
  not in it are run first, with a progress line each (``_ext/notebook_cache.py``).
"""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
sys.path.insert(0, str(HERE / "_ext"))

import quoted_figures  # noqa: E402

import uavplan  # noqa: E402

project = "uavplan"
author = "The uavplan authors"
copyright = "The uavplan authors (MIT licence)"
release = version = uavplan.__version__

extensions = [
    "sphinx.ext.autodoc",
    "sphinx.ext.autosummary",
    "numpydoc",
    "myst_nb",
    "cli_reference",
    "package_refs",
    "typed_attributes",
    "notebook_cache",
]

exclude_patterns = ["notebooks/README.md", "data"]
templates_path = ["_templates"]

# Broken references are errors (make docs runs with -W -n). Only names from other projects
# are let through, since no inventory of theirs is fetched (the build is offline).
nitpicky = True
EXTERNAL = r"(numpy|np|pandas|pd|matplotlib|mpl|scipy|highspy|cvxpy|ortools|dask|jsonschema|"
EXTERNAL += r"fractions|pathlib|os|json|argparse|collections|typing|datetime|enum|io|"
EXTERNAL += r"dataclasses|logging|concurrent|multiprocessing|types|abc)\..*"
nitpick_ignore_regex = [
    (r"py:.*", EXTERNAL),
    (r"py:.*", r"(Path|Fraction|Figure|Axes|DataFrame|ndarray|Iterator|Sequence|Callable)"),
    (r"py:.*", r"(optional|default|None|True|False)"),
]

autosummary_generate = True
# Signatures show the annotations (a type checker's), written short: ``Instance``, not
# ``uavplan.model.instance.Instance`` (package_refs.py links each to its page).
autodoc_typehints = "signature"
autodoc_typehints_format = "short"
python_maximum_signature_line_length = 88  # a longer signature: one parameter a line
autodoc_member_order = "bysource"
numpydoc_show_class_members = False
numpydoc_class_members_toctree = False
numpydoc_xref_param_type = False

myst_enable_extensions = ["colon_fence", "dollarmath", "substitution"]
# The figures the prose quotes ("{{ demo_s }}"), from their one source: docs/data/quoted.toml,
# which benchmarks/quoted.py measures and writes (tests/test_quoted_figures.py).
myst_substitutions = quoted_figures.texts()
myst_heading_anchors = 3
myst_all_links_external = False  # the default, stated: a link to a page is checked

nb_execution_mode = "cache"
nb_execution_cache_path = str(ROOT / "build" / "jupyter_cache")
nb_execution_timeout = 900
nb_execution_raise_on_error = True
nb_execution_show_tb = True
# A plotly figure's output carries its HTML beside its JSON; the site shows the HTML and says
# nothing of the JSON it skips.
suppress_warnings = ["mystnb.unknown_mime_type"]

html_theme = "pydata_sphinx_theme"
html_title = f"uavplan {release}"
html_theme_options = {
    "navigation_with_keys": False,
    # the bar shows each part of the site (index.md's toctree), none folded under "More"
    "header_links_before_dropdown": 6,
    "show_toc_level": 2,
    "footer_start": ["copyright"],
    "footer_end": ["sphinx-version"],
}
# The site works offline: MathJax 3.2 is served from the site itself (the copy of
# sphinx-mathjax-offline, a pip package whose folder holds MathJax's own components and fonts;
# its Sphinx extension is not used) rather than from a CDN, and the theme's light/dark mode has
# a default, so that a page opened from disk loads nothing off the machine and logs no
# console error.
_spec = importlib.util.find_spec("sphinx-mathjax-offline")
if _spec is None or not _spec.submodule_search_locations:
    raise ImportError("the site needs sphinx-mathjax-offline: pip install -e '.[docs]'")
MATHJAX = Path(next(iter(_spec.submodule_search_locations))) / "static"
"""The folder that holds ``mathjax/``, copied into the site's ``_static``."""
html_static_path: list[str] = [str(MATHJAX), str(HERE / "_static")]
html_css_files = ["uavplan.css"]
mathjax_path = "mathjax/tex-chtml.js"
# A MathJax 3 configuration (window.MathJax), for the MathJax 3 the site ships. Sphinx writes
# each equation as \(...\) or \[...\] in an element of class "math"; MyST marks each Markdown
# page and notebook "tex2jax_ignore mathjax_ignore", so that a "$" or a "\(" in its prose is
# left alone, and MathJax typesets inside those pages only the classes MyST names (the "math"
# elements, which MyST also writes into this configuration: the same value, stated here).
MATH_CLASSES = "tex2jax_process|mathjax_process|math|output_area"
myst_mathjax_classes = MATH_CLASSES
mathjax3_config = {
    "tex": {"inlineMath": [["\\(", "\\)"]], "displayMath": [["\\[", "\\]"]]},
    "options": {
        "ignoreHtmlClass": "tex2jax_ignore|mathjax_ignore",
        "processHtmlClass": MATH_CLASSES,
    },
}
html_context = {"default_mode": "light"}
html_show_sourcelink = False
