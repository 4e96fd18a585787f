"""What the problem is: instances, parameters, candidate arcs, turning, unreliable corrections,
no-fly zones, the checker, the MILP data."""

from .arcs import CandidateArcs, leg_lengths, reachability_issue
from .checker import CheckReport, Leg, check
from .error_rule import ErrorRule
from .flown_leg import FlownLeg, paper_leg, turn_leg
from .generator import generate
from .instance import Instance
from .io import InstanceError, bundled_names, load, load_bundled, write_instance
from .kinds import Kind
from .option_error import OptionError
from .parameters import DATASET_PARAMETERS, ParameterError, Parameters
from .reliability import (
    Reliability,
    Simulation,
    default_reliability,
    enumerate_outcomes,
    propagate,
    simulate,
    success_probability,
)
from .turning import MODELS as TURN_MODELS
from .turning import Turning, default_turning
from .zones import Box, Cylinder, Sphere, Zone, ZoneSet

__all__ = [
    "DATASET_PARAMETERS",
    "TURN_MODELS",
    "Box",
    "CandidateArcs",
    "CheckReport",
    "Cylinder",
    "ErrorRule",
    "FlownLeg",
    "Instance",
    "InstanceError",
    "Kind",
    "Leg",
    "OptionError",
    "ParameterError",
    "Parameters",
    "Reliability",
    "Simulation",
    "Sphere",
    "Turning",
    "Zone",
    "ZoneSet",
    "bundled_names",
    "check",
    "default_reliability",
    "default_turning",
    "enumerate_outcomes",
    "generate",
    "leg_lengths",
    "load",
    "load_bundled",
    "paper_leg",
    "propagate",
    "reachability_issue",
    "simulate",
    "success_probability",
    "turn_leg",
    "write_instance",
]
