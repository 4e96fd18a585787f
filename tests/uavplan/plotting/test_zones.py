"""Tests of the no-fly zones drawn: each shape's surface, the zones in the 3-D figures, the plan
view and the --plot figure, and none in the figures of an instance without zones."""

import math

import numpy as np
import pytest

import uavplan
from uavplan import plotting
from uavplan.plotting.interactive import plotly_text, trajectories_3d
from uavplan.plotting.zones import LEGIBLE, ZONE_GID, z_range, zone_label, zone_mesh

ZONES = (
    uavplan.Sphere(54866, 54809, 8552, 1500, name="sphere"),
    uavplan.Cylinder(67858, 55271, 800, name="column"),
    uavplan.Box(78000, 52000, 8000, 80000, 55000, 10000),
)


@pytest.fixture(scope="module")
def zoned(dataset1):
    """Data set 1 with a sphere, an unbounded column and a box on its optimal paths, and the
    old 8-correction path checked against them."""
    inst = dataset1.with_zones(ZONES)
    old = uavplan.solve(dataset1, "label").front[0].path
    return inst, uavplan.check(inst, old)


def zone_artists(fig):
    """The zone surfaces and outlines of a matplotlib figure, by gid."""
    found = [
        a.get_gid()
        for ax in fig.axes
        for a in [*ax.collections, *ax.patches]
        if (a.get_gid() or "").startswith(ZONE_GID)
    ]
    return sorted(found)


def zone_texts(fig):
    """The zone labels written beside the zones."""
    return sorted(t.get_text() for ax in fig.axes for t in ax.texts if t.get_gid())


def surface_distance(vertices, zone):
    """Each vertex's distance from the zone's surface (for a sphere, from its centre less r)."""
    if isinstance(zone, uavplan.Sphere):
        return np.linalg.norm(vertices - [zone.x, zone.y, zone.z], axis=1) - zone.radius
    return np.hypot(vertices[:, 0] - zone.x, vertices[:, 1] - zone.y) - zone.radius


def test_a_sphere_is_a_closed_net_on_its_surface():
    """Every vertex of a sphere's mesh lies on the sphere; each edge joins two triangles."""
    zone = ZONES[0]
    vertices, tris = zone_mesh(zone, (0.0, 1e4), segments=16)
    np.testing.assert_allclose(surface_distance(vertices, zone), 0.0, atol=1e-6)
    assert tris.min() >= 0 and tris.max() < len(vertices)
    assert vertices[:, 2].min() == pytest.approx(zone.z - zone.radius)


def test_an_unbounded_column_is_cut_at_the_figures_heights():
    """An unbounded cylinder spans the figure's height range, with no disc at either cut end;
    a finite one inside it is drawn whole, with both discs."""
    column = ZONES[1]
    vertices, tris = zone_mesh(column, (100.0, 9000.0), segments=16)
    assert (vertices[:, 2].min(), vertices[:, 2].max()) == (100.0, 9000.0)
    np.testing.assert_allclose(surface_distance(vertices, column), 0.0, atol=1e-6)
    assert len(tris) == 2 * 16
    finite = uavplan.Cylinder(0, 0, 50, bottom=1000, top=2000)
    vertices, tris = zone_mesh(finite, (0.0, 9000.0), segments=16)
    assert (vertices[:, 2].min(), vertices[:, 2].max()) == (1000.0, 2000.0)
    assert len(tris) == 4 * 16 and len(vertices) == 2 * 16 + 2


def test_a_box_is_its_eight_corners_and_twelve_triangles():
    """A box's mesh is its corners, two triangles per face, every face's normal along an axis."""
    box = ZONES[2]
    vertices, tris = zone_mesh(box, (0.0, 1e4))
    assert {tuple(v) for v in vertices} == {
        (x, y, z) for x in (78000, 80000) for y in (52000, 55000) for z in (8000, 10000)
    }
    normals = np.cross(vertices[tris[:, 1]] - vertices[tris[:, 0]],
                       vertices[tris[:, 2]] - vertices[tris[:, 0]])  # fmt: skip
    assert len(tris) == 12 and all(np.count_nonzero(n) == 1 for n in normals)


def test_the_height_range_holds_the_points_and_the_finite_zones(dataset1):
    """z_range spans the points' heights, widened to a zone's finite top; a column adds none."""
    lo, hi = float(dataset1.coords[:, 2].min()), float(dataset1.coords[:, 2].max())
    assert z_range(dataset1, ZONES[1:2]) == (lo, hi)
    tall = uavplan.Cylinder(0, 0, 10, bottom=-math.inf, top=hi + 500)
    assert z_range(dataset1, [tall]) == (lo, hi + 500)


def test_zones_are_named_as_the_checker_names_them(zoned):
    """The figures' zone names are the checker's: its number and, if any, its own name."""
    inst, old = zoned
    assert zone_label(0, inst.zones[0]) == "no-fly zone 0 'sphere'"
    assert zone_label(2, inst.zones[2]) == "no-fly zone 2"
    assert any(zone_label(0, inst.zones[0]) in v for v in old.violations)


def test_the_3d_figure_draws_each_zone_and_labels_it(zoned, dataset1):
    """trajectory draws one translucent surface and one label per zone; without zones, none."""
    inst, old = zoned
    fig = plotting.trajectory(inst, [old])
    assert zone_artists(fig) == [f"{ZONE_GID} {k}" for k in range(3)]
    assert zone_texts(fig) == ["0 sphere", "1 column", "2"]
    assert "no-fly zones" in {t.get_text() for t in fig.axes[0].get_legend().texts}
    plain = plotting.trajectory(dataset1, [uavplan.check(dataset1, old.path)])
    assert zone_artists(plain) == [] and zone_texts(plain) == []
    assert zone_artists(plotting.trajectory(inst, [old], zones=())) == []


def test_many_zones_are_drawn_unlabelled(dataset1):
    """Past LEGIBLE zones the figures draw every zone but write no number beside them."""
    many = uavplan.generate(60, seed=3, zones=LEGIBLE + 1)
    fig = plotting.trajectory(many)
    assert len(zone_artists(fig)) == LEGIBLE + 1 and zone_texts(fig) == []


def test_the_plan_view_outlines_each_zone(zoned, dataset1):
    """plan_view draws each zone's outline from above: circles and the box's rectangle."""
    inst, old = zoned
    fig = plotting.plan_view(inst, [old], labels=["old"])
    (ax,) = fig.axes
    kinds = [type(p).__name__ for p in ax.patches]
    assert kinds == ["Circle", "Circle", "Rectangle"]
    assert ax.patches[0].get_radius() == pytest.approx(1.5)
    assert zone_texts(fig) == ["0 sphere", "1 column", "2"]
    assert zone_artists(plotting.plan_view(dataset1, [old])) == []
    with pytest.raises(ValueError, match="1 given for 0 paths"):
        plotting.plan_view(inst, labels=["one"])


def test_the_plot_figure_draws_the_zones(zoned, dataset1):
    """uavplan solve --plot's figure shows the zones in its 3-D panel, and none without zones."""
    inst, _ = zoned
    front = uavplan.solve(inst, "label").front
    fig = plotting.paths_figure(inst, [p.report for p in front], "zones", front=front)
    assert zone_artists(fig) == [f"{ZONE_GID} {k}" for k in range(3)]
    plain = uavplan.solve(dataset1, "label").front
    fig = plotting.paths_figure(dataset1, [p.report for p in plain], "none", front=plain)
    assert zone_artists(fig) == []


def test_the_interactive_figure_has_a_mesh_per_zone(zoned, dataset1):
    """trajectories_3d draws each zone as a Mesh3d whose legend entry and hover name it;
    an instance without zones has no zone trace."""
    inst, old = zoned
    fig = trajectories_3d(inst, [old])
    meshes = [t for t in fig.data if t.meta == ZONE_GID]
    assert [t.type for t in meshes] == ["mesh3d"] * 3
    assert [t.name for t in meshes] == [
        plotly_text(zone_label(k, z)) for k, z in enumerate(inst.zones)
    ]
    assert all(t.showlegend for t in meshes)
    assert "sphere at (54866, 54809, 8552) of radius 1500 m" in meshes[0].hovertemplate
    np.testing.assert_allclose(max(meshes[0].x), (54866 + 1500) / 1000)
    assert not [t for t in trajectories_3d(dataset1, [old]).data if t.meta == ZONE_GID]
    assert not [t for t in trajectories_3d(inst, [old], zones=()).data if t.meta == ZONE_GID]


def test_many_zones_share_one_legend_entry():
    """Past LEGIBLE zones, the interactive figure gives them one legend entry between them."""
    many = uavplan.generate(60, seed=3, zones=LEGIBLE + 1)
    meshes = [t for t in trajectories_3d(many).data if t.meta == ZONE_GID]
    assert len(meshes) == LEGIBLE + 1
    assert [t.showlegend for t in meshes] == [True] + [False] * LEGIBLE
