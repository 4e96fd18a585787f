"""How the problem is solved exactly: label-setting, the MILP on HiGHS, certification."""

from .front import METHODS, OBJECTIVES, CertificationError, same_length, solve
from .highs import HighsMilp, MilpSolve
from .labeling import LabelFront, enumerate_paths, label_front
from .result import CheckerRejected, FrontPoint, Result, Status, certified_point

__all__ = [
    "METHODS",
    "OBJECTIVES",
    "CertificationError",
    "CheckerRejected",
    "FrontPoint",
    "HighsMilp",
    "LabelFront",
    "MilpSolve",
    "Result",
    "Status",
    "certified_point",
    "enumerate_paths",
    "label_front",
    "same_length",
    "solve",
]
