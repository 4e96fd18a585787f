"""What the problem is: instances, parameters, candidate arcs, the checker, the MILP data."""

from .arcs import CandidateArcs, leg_lengths, reachability_issue
from .checker import CheckReport, Leg, check
from .generator import generate
from .instance import Instance
from .io import InstanceError, bundled_names, load, load_bundled, write_instance
from .kinds import Kind
from .parameters import DATASET_PARAMETERS, ParameterError, Parameters

__all__ = [
    "DATASET_PARAMETERS",
    "CandidateArcs",
    "CheckReport",
    "Instance",
    "InstanceError",
    "Kind",
    "Leg",
    "ParameterError",
    "Parameters",
    "bundled_names",
    "check",
    "generate",
    "leg_lengths",
    "load",
    "load_bundled",
    "reachability_issue",
    "write_instance",
]
