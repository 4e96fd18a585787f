"""Tests of the instance generator: determinism, density, area, shares, placement of A and B."""

import numpy as np
import pytest

from uavplan.model import Kind, ParameterError, Parameters, generate, load
from uavplan.model.generator import CONTEST_DENSITY, CONTEST_UNRELIABLE_SHARE, HEIGHT


def test_same_seed_same_instance_other_seed_other_instance():
    """Equal arguments give bit-identical instances; another seed gives another one."""
    a, b, c = generate(60, seed=3), generate(60, seed=3), generate(60, seed=4)
    for name in ("ids", "coords", "kinds", "unreliable"):
        np.testing.assert_array_equal(getattr(a, name), getattr(b, name))
    assert a.params == b.params and a.name == b.name
    assert not np.array_equal(a.coords, c.coords)


@pytest.mark.parametrize(
    ("area", "density", "vertical", "unreliable"),
    [(100, CONTEST_DENSITY, 0.5, 0.25), ((250, 40), 0.02, 0.3, 0.0), ((10, 70), 0.5, 1.0, 1.0)],
)
def test_density_area_and_shares_are_honoured(area, density, vertical, unreliable):
    """Point count, extent, kind and unreliable shares, and A/B placement are as asked."""
    inst = generate(
        area, seed=11, density=density, vertical_share=vertical, unreliable_share=unreliable
    )
    x_km, y_km = (area, area) if np.isscalar(area) else area
    n = round(density * x_km * y_km)
    inner = (inst.kinds == Kind.VERTICAL) | (inst.kinds == Kind.HORIZONTAL)
    assert inst.n == n + 2 and inner.sum() == n
    xyz = inst.coords[inner]
    assert (xyz >= 0).all() and (xyz <= [1000 * x_km, 1000 * y_km, HEIGHT]).all()
    assert (inst.kinds == Kind.VERTICAL).sum() == round(vertical * n)
    assert inst.unreliable.sum() == round(unreliable * n) and not inst.unreliable[~inner].any()
    a, b = inst.coords[inst.start], inst.coords[inst.end]
    assert a[0] == 0 and b[0] == 1000 * x_km
    assert abs(b[1] - 500 * y_km) <= 100 * y_km


def test_contest_defaults_match_data_set_1():
    """The defaults reproduce data set 1's size, parameters and shares."""
    inst, ref = generate(seed=1), load("dataset1")
    assert inst.n == ref.n and inst.params == ref.params
    assert inst.unreliable.sum() == ref.unreliable.sum()
    assert (
        abs(int((inst.kinds == Kind.VERTICAL).sum()) - int((ref.kinds == Kind.VERTICAL).sum())) <= 1
    )


@pytest.mark.parametrize(
    ("kw", "field"),
    [
        (dict(area_km=0), "area_km"),
        (dict(area_km=(5, float("nan"))), "area_km"),
        (dict(density=-1), "density"),
        (dict(vertical_share=1.5), "vertical_share"),
        (dict(unreliable_share=-0.1), "unreliable_share"),
        (dict(seed=-1), "seed"),
    ],
)
def test_bad_arguments_name_the_field(kw, field):
    """An out-of-range argument raises ParameterError naming it."""
    with pytest.raises(ParameterError) as info:
        generate(**kw)
    assert info.value.field == field


def test_parameters_pass_through():
    """Custom parameters are stored on the instance."""
    p = Parameters(alpha1=5, alpha2=5, beta1=5, beta2=5, theta=5, delta=0.01)
    assert generate(20, params=p).params == p


def test_names_and_the_empty_area():
    """The default name records the area and the seed; a density of 0 gives A and B alone."""
    assert generate((30, 20), seed=5).name == "gen-30x20km-s5"
    assert generate(12.5, seed=0, name="mine").name == "mine"
    empty = generate(10, density=0.0)
    assert empty.n == 2 and empty.kinds.tolist() == [int(Kind.START), int(Kind.END)]


def test_the_contest_constants():
    """The constants are data set 1's density and unreliable share, over 10 km of height."""
    assert CONTEST_DENSITY * 100 * 100 == pytest.approx(611)
    assert CONTEST_UNRELIABLE_SHARE * 611 == pytest.approx(148)
    assert HEIGHT == 10_000.0


def test_a_known_draw_is_stable():
    """The stream is numpy's PCG64: a fixed seed gives these coordinates on every machine."""
    inst = generate(5, seed=42, density=0.2)
    assert inst.n == 7
    np.testing.assert_array_equal(inst.coords[0], [0.0, 2500.0, 5000.0])
    assert inst.coords[1].tolist() == [3869.7802427798165, 2194.3921987602616, 8585.979199113825]
    assert inst.coords[-1].tolist() == [5000.0, 2758.0877400853738, 4709.051936259737]


@pytest.mark.parametrize(
    ("kw", "field", "reason"),
    [
        (
            dict(area_km=1e5),
            "area_km",
            "0.0611 points per km² over 100000 km x 100000 km make 611000002 points with A and "
            "B, more than the 500000 an instance may have",
        ),
        (
            dict(area_km=(1e6, 1e6)),
            "area_km",
            "0.0611 points per km² over 1e+06 km x 1e+06 km make 61100000002 points with A and "
            "B, more than the 500000 an instance may have",
        ),
        (
            dict(area_km=1000, density=1e12),
            "density",
            "1e+12 points per km² over 1000 km x 1000 km make about 1e+18 points with A and B, "
            "more than the 500000 an instance may have",
        ),
        (
            dict(area_km=100, density=1e308),
            "density",
            "1e+308 points per km² over 100 km x 100 km make more than 1e308 points with A and "
            "B, more than the 500000 an instance may have",
        ),
        (
            dict(area_km=(2e6, 1), density=0.0),
            "area_km",
            "a side is at most 1e+06 km (coordinates are at most 1e+09 m), got 2000000.0",
        ),
        (
            dict(name="two\nlines"),
            "name",
            "must not contain control, format, line-break or unassigned characters, got '\\n' at 3",
        ),
    ],
)
def test_sizes_that_cannot_fit_are_refused_before_drawing(kw, field, reason):
    """Too many points, too long a side or an unwritable name are refused at once, named."""
    with pytest.raises(ParameterError) as info:
        generate(**kw)
    assert (info.value.field, info.value.reason) == (field, reason)


def test_the_largest_accepted_size_is_drawn(monkeypatch):
    """Exactly MAX_POINTS points (A and B included) are accepted; one more is refused."""
    import uavplan.model.accepted_input as accepted

    monkeypatch.setattr(accepted, "MAX_POINTS", 12)
    monkeypatch.setattr("uavplan.model.generator.MAX_POINTS", 12)
    assert generate(10, density=0.1).n == 12
    with pytest.raises(ParameterError, match="make 13 points with A and B, more than the 12"):
        generate(10, density=0.11)
