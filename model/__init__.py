"""What the problem is: instances, parameters, candidate arcs, turning, the checker, the MILP
data."""

from .arcs import CandidateArcs, leg_lengths, reachability_issue
from .checker import CheckReport, Leg, check
from .generator import generate
from .instance import Instance
from .io import InstanceError, bundled_names, load, load_bundled, write_instance
from .kinds import Kind
from .parameters import DATASET_PARAMETERS, ParameterError, Parameters
from .turning import MODELS as TURN_MODELS
from .turning import FlownLeg, Turning, default_turning, paper_leg, turn_leg

__all__ = [
    "DATASET_PARAMETERS",
    "TURN_MODELS",
    "CandidateArcs",
    "CheckReport",
    "FlownLeg",
    "Instance",
    "InstanceError",
    "Kind",
    "Leg",
    "ParameterError",
    "Parameters",
    "Turning",
    "bundled_names",
    "check",
    "default_turning",
    "generate",
    "leg_lengths",
    "load",
    "load_bundled",
    "paper_leg",
    "reachability_issue",
    "turn_leg",
    "write_instance",
]
