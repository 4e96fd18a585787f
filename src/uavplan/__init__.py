"""uavplan: UAV trajectories under positioning-error correction constraints, solved exactly.

The public API::

    import uavplan
    inst = uavplan.load("dataset1")            # a bundled name or a file
    result = uavplan.solve(inst, method="label", objective="pareto")
    print(result.summary())
    report = uavplan.check(inst, result.front[0].path)
    p3 = uavplan.solve(inst, problem=3, objective="max-probability")   # unreliable corrections
    uavplan.check(inst, p3.front[0].path, problem=3).probability      # exact, 0.64
    run = uavplan.run_heuristic(inst, "ga", seed=3)   # the paper's heuristics
    runs, exact = uavplan.compare(inst, seeds=10)      # ... measured against the exact front
    uavplan.export_model(inst, "d1.mps", budget=8)     # the MILP, for any other solver
    uavplan.show_versions()                            # the package, Python and every solver
    uavplan.solve(inst, certificate="c.json", source="dataset1")   # the answer as a certificate
    uavplan.verify(uavplan.read_certificate("c.json")).holds      # ... re-checked: True
    uavplan.report(inst, result, "report.html")   # one offline page: 3-D paths, errors, provenance

Every name is imported on first use (PEP 562 ``__getattr__``, the way SciPy and scikit-image
load their submodules): ``import uavplan`` itself loads nothing heavy, so that the command
line, whose module lives inside the package, can install its signal handlers before numpy and
the solvers load.
"""

from __future__ import annotations

import importlib
import sys
import types
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from .compare import compare, gaps
    from .heuristics import HEURISTICS, HeuristicResult, run_heuristic
    from .html_report import report, report_html
    from .model import (
        DATASET_PARAMETERS,
        Box,
        CheckReport,
        Cylinder,
        Instance,
        InstanceError,
        Kind,
        OptionError,
        Parameters,
        Reliability,
        Sphere,
        Turning,
        bundled_names,
        check,
        generate,
        load,
        write_instance,
    )
    from .solvers import (
        CertificateError,
        CertificationError,
        CheckerRejected,
        FrontPoint,
        ModelFile,
        Result,
        Status,
        Verdict,
        export_model,
        read_certificate,
        solve,
    )
    from .solvers.certificates.verify import verify  # the function (as the package's verify is)
    from .versions import installed_versions, show_versions

_LAZY = {
    "compare": ".compare",
    "gaps": ".compare",
    "HEURISTICS": ".heuristics",
    "HeuristicResult": ".heuristics",
    "run_heuristic": ".heuristics",
    "report": ".html_report",
    "report_html": ".html_report",
    "DATASET_PARAMETERS": ".model",
    "Box": ".model",
    "CheckReport": ".model",
    "Cylinder": ".model",
    "Instance": ".model",
    "InstanceError": ".model",
    "Kind": ".model",
    "OptionError": ".model",
    "Parameters": ".model",
    "Reliability": ".model",
    "Sphere": ".model",
    "Turning": ".model",
    "bundled_names": ".model",
    "check": ".model",
    "generate": ".model",
    "load": ".model",
    "write_instance": ".model",
    "CertificateError": ".solvers",
    "CertificationError": ".solvers",
    "CheckerRejected": ".solvers",
    "FrontPoint": ".solvers",
    "ModelFile": ".solvers",
    "Result": ".solvers",
    "Status": ".solvers",
    "Verdict": ".solvers",
    "export_model": ".solvers",
    "read_certificate": ".solvers",
    "solve": ".solvers",
    "verify": ".solvers",
    "installed_versions": ".versions",
    "show_versions": ".versions",
}
"""Exported name -> the module (relative to this package) that defines it."""


def __getattr__(name: str) -> Any:
    if name not in _LAZY:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    value = getattr(importlib.import_module(_LAZY[name], __name__), name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted([*globals(), *__all__])


class _Package(types.ModuleType):
    """The package, where an exported name that is also a submodule's (``compare``) stays the
    exported object when the import system binds the submodule to it on its first import."""

    def __setattr__(self, name: str, value: Any) -> None:
        if isinstance(value, types.ModuleType) and _LAZY.get(name) == f".{name}":
            value = getattr(value, name)
        super().__setattr__(name, value)


sys.modules[__name__].__class__ = _Package


__all__ = [
    "CertificateError",
    "Verdict",
    "read_certificate",
    "verify",
    "report",
    "report_html",
    "DATASET_PARAMETERS",
    "HEURISTICS",
    "Box",
    "Cylinder",
    "Sphere",
    "CertificationError",
    "CheckReport",
    "CheckerRejected",
    "FrontPoint",
    "HeuristicResult",
    "Instance",
    "InstanceError",
    "Kind",
    "ModelFile",
    "OptionError",
    "Parameters",
    "Reliability",
    "Result",
    "Status",
    "Turning",
    "bundled_names",
    "check",
    "compare",
    "export_model",
    "gaps",
    "generate",
    "installed_versions",
    "load",
    "run_heuristic",
    "show_versions",
    "solve",
    "write_instance",
]

__version__ = "0.1.0"
"""The package's version, its one source: pyproject.toml reads it (``tool.setuptools.dynamic``)."""
