"""Tests of reading an objective's answer off a complete front."""

import pytest

from uavplan.solvers.pipeline.objectives import choose

from helpers import random_instance


def test_each_objective_takes_its_point():
    """pareto keeps the front; min-corrections its first; min-length its last; weighted one."""
    inst = random_instance(2)
    front = ["first", "middle", "last"]
    assert choose(inst, front, "pareto", None) == front
    assert choose(inst, front, "min-corrections", None) == ["first"]
    assert choose(inst, front, "min-length", None) == ["last"]
    assert choose(inst, [], "weighted", 0.5) == []
    with pytest.raises(ValueError, match="no answer to the tradeoff objective"):
        choose(inst, front, "tradeoff", None)
