"""How the problem is solved exactly: one pipeline (:func:`solve`) over one registry of methods.

* The pipeline and the table: :mod:`.pipeline` (``solve``), :mod:`.registry` (problems,
  methods, objectives, certifiers), :mod:`.options` (every option), :mod:`.certify` (two
  exact methods that must agree), :mod:`.gate` (the checker every path passes),
  :mod:`.status`, :mod:`.result` (its JSON document: :mod:`.result_json`), :mod:`.tolerance`
  and :mod:`.front_order` (the one order on lengths, and the one definition of a front).
* Problem 1: label-setting (:mod:`.label_setting`, :mod:`.label_layers`, :mod:`.dominance`,
  :mod:`.known_paths`), the MILP (:mod:`.milp_run`, :mod:`.milp_drivers`, :mod:`.eq14`,
  :mod:`.backends`, each solver call interruptible by :mod:`.interrupt`), :mod:`.model_export`
  (the MILP as an MPS or LP file) and :mod:`.path_listing`.
* Problem 2: :mod:`.turning_labels` and :mod:`.turning_milp` over :mod:`.turning_front`, with
  :mod:`.cost_to_go`.
* Problem 3: :mod:`.certain_front`, :mod:`.probability_front` over :mod:`.outcome_search`
  and :mod:`.budget_listing`, with :mod:`.problem1_baseline`.
"""

from .backends import BACKENDS, Backend, MilpSolve, SolveRequest, make_backend
from .budget_listing import enumerate_budget
from .certificate import CertificateError, read_certificate
from .certify import CertificationError
from .eq14 import eq14_weights, weighted_ranges
from .gate import CheckerRejected, certified_point
from .label_setting import LabelFront, beam_paths, label_front
from .milp_drivers import milp_front
from .model_export import ModelFile, export_model
from .outcome_search import branch_and_bound
from .path_listing import enumerate_paths
from .pipeline import solve
from .registry import CERTIFIERS, METHODS, OBJECTIVES, PROBLEMS
from .result import FrontPoint, Result
from .status import Status, Stop
from .task import Task, make_task
from .tolerance import same_length
from .turning_front import TurningFront
from .turning_labels import turning_front
from .turning_milp import milp_turning_front
from .verify import Verdict, verify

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
