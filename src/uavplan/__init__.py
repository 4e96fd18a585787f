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
"""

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
    verify,
)
from .versions import installed_versions, show_versions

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
