"""Tests of the backend table: each name loads its class, an unknown name is refused, and a
backend made from it holds the MILP it was given."""

import pytest

from uavplan.model.formulation import build_milp
from uavplan.solvers.milp.backends import BACKENDS, backend_class, make_backend
from uavplan.solvers.milp.backends.base import Backend

from helpers import random_instance
from milp_checks import installed


def test_the_table_names_one_class_per_backend():
    """Each backend name loads a Backend subclass of that name; an unknown one is refused."""
    for name in BACKENDS:
        cls = backend_class(name)
        assert issubclass(cls, Backend) and cls.name == name and cls.takes_no_good
    with pytest.raises(ValueError, match=r"^unknown backend 'gurobi' \(expected one of highs, "):
        backend_class("gurobi")


@pytest.mark.parametrize("name", [pytest.param(b, marks=installed(b)) for b in BACKENDS])
def test_make_backend_loads_the_milp_into_the_named_backend(name):
    """make_backend gives an instance of the named class, over the instance and data given."""
    inst = random_instance(2, n=14)
    data = build_milp(inst, "arc-flow")
    backend = make_backend(name, inst, data)
    assert type(backend) is backend_class(name)
    assert backend.instance is inst and backend.data is data
