"""How the problem is solved exactly: one pipeline (:func:`solve`) over one registry of methods.

One folder a concept; this top level keeps only what every method shares.

* Shared by every method: :mod:`.status` (one enum of statuses), :mod:`.result` (the answer;
  its JSON document: :mod:`.result_json`), :mod:`.gate` (the checker every returned path
  passes), :mod:`.tolerance` and :mod:`.front_order` (the one order on lengths, and the one
  definition of a front), :mod:`.heartbeat` (progress of long solves), :mod:`.step` (a
  sweep's steps, for a progress display).
* :mod:`.pipeline`: the table (registry, options, task, objectives) and :func:`solve`.
* :mod:`.labels`: label-setting (Problem 1) and the backward bounds other routes reuse.
* :mod:`.milp`: the MILP of Eq. 13, its drivers, its model files and :mod:`.milp.backends`.
* :mod:`.turning`: Problem 2's two exact routes.
* :mod:`.reliability`: Problem 3's exact searches.
* :mod:`.certificates`: ``certify``, the certificate document and ``verify``.

A new method is one module in its concept's folder with a runner ``run(instance, task)`` and one
entry in :data:`~uavplan.solvers.pipeline.registry.METHODS`; a new backend is one file in
:mod:`.milp.backends` and one entry in its ``BACKENDS`` (docs/architecture.md).
"""

from .certificates.certificate import CertificateError, read_certificate
from .certificates.certify import CertificationError
from .certificates.verify import Verdict, verify
from .gate import CheckerRejected, certified_point
from .labels.path_listing import enumerate_paths
from .labels.setting import LabelFront, beam_paths, label_front
from .milp.backends import BACKENDS, Backend, MilpSolve, SolveRequest, make_backend
from .milp.drivers import milp_front
from .milp.eq14 import eq14_weights, weighted_ranges
from .milp.export import ModelFile, export_model
from .pipeline.registry import CERTIFIERS, METHODS, OBJECTIVES, PROBLEMS
from .pipeline.solve import solve
from .pipeline.task import Task, make_task
from .reliability.budget_listing import enumerate_budget
from .reliability.outcome_search import branch_and_bound
from .result import FrontPoint, Result
from .status import Status, Stop
from .tolerance import same_length
from .turning.front import TurningFront
from .turning.labels import turning_front
from .turning.milp import milp_turning_front

__all__ = [
    "CertificateError",
    "Verdict",
    "read_certificate",
    "verify",
    "BACKENDS",
    "CERTIFIERS",
    "METHODS",
    "OBJECTIVES",
    "PROBLEMS",
    "Backend",
    "CertificationError",
    "CheckerRejected",
    "FrontPoint",
    "LabelFront",
    "MilpSolve",
    "ModelFile",
    "Result",
    "SolveRequest",
    "Status",
    "Stop",
    "Task",
    "TurningFront",
    "beam_paths",
    "branch_and_bound",
    "certified_point",
    "enumerate_budget",
    "enumerate_paths",
    "eq14_weights",
    "export_model",
    "label_front",
    "make_backend",
    "milp_front",
    "milp_turning_front",
    "same_length",
    "solve",
    "make_task",
    "turning_front",
    "weighted_ranges",
]
