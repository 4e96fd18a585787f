"""Tests of the one style: every figure saves as a real PNG, SVG or PDF of the size SIZES
sets, saving is atomic and by suffix, drawing runs under the style without leaking it, and a
figure made without pyplot can still be shown."""

import io
import re
import struct
import xml.etree.ElementTree as ET

import matplotlib
import matplotlib.image
import matplotlib.pyplot as plt
import matplotlib.text
import numpy as np
import pytest
from matplotlib.figure import Figure

import uavplan
from uavplan import plotting
from uavplan.model import Kind
from uavplan.plotting import DPI, FORMATS, SIZES
from uavplan.plotting.style import (
    KIND_COLOURS,
    KIND_LABELS,
    RC,
    ShowableFigure,
    new_axes,
    styled,
)

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


def png_size(data: bytes) -> tuple[int, int]:
    """(width, height) in pixels from a PNG's IHDR chunk."""
    assert data[:8] == PNG_SIGNATURE and data[12:16] == b"IHDR"
    width, height = struct.unpack(">II", data[16:24])
    return width, height


def figures(instance, drawn):
    """One figure of each kind SIZES names."""
    p1 = [p.report for p in drawn["front"]]
    p3 = uavplan.check(instance, drawn["tradeoff"][0].path, problem=3)
    return {
        "trajectory": plotting.trajectory(instance, p1 + [drawn["turning"][0].report]),
        "errors": plotting.error_profile(p3),
        "front": plotting.pareto_front(
            {"exact": drawn["front"], "heuristic": [(8, 105_000.0)]}, supported=[True, True]
        ),
        "front3d": plotting.probability_front(drawn["tradeoff"]),
        "convergence": plotting.convergence(drawn["runs"], target=0.7),
        "turn": plotting.turn_geometry((0, 0, 0), (1, 0, 0), (300, 250, 50), 200.0),
        "plan": plotting.plan_view(instance, p1),
    }


@pytest.mark.parametrize("fmt", ["png", "svg", "pdf"])
def test_every_figure_is_a_real_image_of_its_size(dataset1, drawn, tmp_path, fmt):
    """Each figure SIZES names saves as a decodable, non-blank image of SIZES[name] at DPI."""
    drawn_figures = figures(dataset1, drawn)
    assert drawn_figures.keys() == SIZES.keys()
    for name, fig in drawn_figures.items():
        w_in, h_in = SIZES[name]
        target = plotting.save(fig, tmp_path / f"{name}.{fmt}")
        if fmt == "png":
            data = target.read_bytes()
            assert png_size(data) == (round(w_in * DPI), round(h_in * DPI)), name
            pixels = matplotlib.image.imread(target)
            assert pixels.shape[:2] == (round(h_in * DPI), round(w_in * DPI))
            assert np.ptp(pixels[..., :3]) > 0.5, f"{name} is blank"
        elif fmt == "pdf":
            data = target.read_bytes()
            assert data.startswith(b"%PDF-") and data.rstrip().endswith(b"%%EOF")
            (box,) = re.findall(rb"/MediaBox \[ *0 0 ([\d.]+) ([\d.]+) *\]", data)
            assert tuple(map(float, box)) == pytest.approx((w_in * 72, h_in * 72)), name
            assert len(data) > 5_000, f"{name} draws almost nothing"
        else:
            root = ET.parse(target).getroot()
            assert root.tag.endswith("svg")
            assert float(root.get("width").removesuffix("pt")) == pytest.approx(w_in * 72)
            assert float(root.get("height").removesuffix("pt")) == pytest.approx(h_in * 72)
            assert len(list(root.iter())) > 100, f"{name} draws almost nothing"


def test_an_unknown_format_is_refused_and_writes_nothing(drawn, tmp_path):
    """Saving to a suffix other than .png, .svg or .pdf raises ValueError and leaves no file."""
    fig = plotting.error_profile(drawn["front"][0].report)
    with pytest.raises(ValueError, match=r"written as \.png, \.svg or \.pdf, not '\.eps'"):
        plotting.save(fig, tmp_path / "f.eps")
    assert list(tmp_path.iterdir()) == []


def test_the_format_is_the_suffix_in_any_case():
    """check_format reads the suffix case-blind and names a missing one."""
    assert FORMATS == (".png", ".svg", ".pdf")
    assert plotting.check_format("a/F.PNG") == "png" and plotting.check_format("f.svg") == "svg"
    assert plotting.check_format("f.Pdf") == "pdf"
    with pytest.raises(ValueError, match="not 'no suffix'"):
        plotting.check_format("figure")


def test_save_replaces_a_file_whole_and_leaves_no_temporary(tmp_path):
    """save over an existing file replaces it, and only the target is left in the folder."""
    target = tmp_path / "f.png"
    target.write_bytes(b"old")
    fig, _ = new_axes("front", None)
    assert plotting.save(fig, target) == target
    assert target.read_bytes()[:8] == PNG_SIGNATURE
    assert [p.name for p in tmp_path.iterdir()] == ["f.png"]


def test_the_pixel_size_follows_the_dpi(tmp_path):
    """A figure saved at twice the DPI has twice the pixels on each side."""
    fig, _ = new_axes("errors", None)
    w_in, h_in = SIZES["errors"]
    plotting.save(fig, tmp_path / "f.png", dpi=2 * DPI)
    assert png_size((tmp_path / "f.png").read_bytes()) == (
        round(2 * w_in * DPI),
        round(2 * h_in * DPI),
    )


@pytest.mark.parametrize("name", [r"$\frac$", "$x^2$ costs $5"])
def test_names_are_drawn_as_text_never_as_mathtext(dataset1, drawn, name):
    """A dollar sign in an instance's, a zone's or a label's name is drawn as written in
    every figure: no text is parsed as mathtext (a bad formula would stop the drawing)."""
    zone = uavplan.Sphere(54866, 54809, 8552, 1500, name=name)
    inst = uavplan.Instance(
        dataset1.ids, dataset1.coords, dataset1.kinds, dataset1.unreliable, dataset1.params, name
    ).with_zones([zone])
    for kind, fig in figures(inst, drawn).items():
        fig.savefig(io.BytesIO(), format="png")
        named = [t for t in fig.findobj(matplotlib.text.Text) if "$" in t.get_text()]
        assert not [t.get_text() for t in named if t.get_parse_math()], kind
    shown = {t.get_text() for t in figures(inst, drawn)["trajectory"].findobj(matplotlib.text.Text)}
    assert name in shown and f"0 {name}" in shown
    panel = Figure().add_subplot(1, 1, 1)  # a caller's axes, made outside the style
    plotting.plan_view(inst, [p.report for p in drawn["front"]], ax=panel)
    assert panel.title.get_text() == f"{name}, from above" and not panel.title.get_parse_math()
    panel.figure.savefig(io.BytesIO(), format="png")


def test_tick_labels_keep_their_mathtext_when_saved(tmp_path):
    """Mathtext is off only while drawing: a log axis saved through save still writes its
    powers of ten as formulas, not as the text of the formula."""
    fig = Figure()
    fig.add_subplot(1, 1, 1).loglog([1, 10, 1000], [1, 100, 1e4])
    plotting.save(fig, tmp_path / "log.svg")
    svg = (tmp_path / "log.svg").read_text(encoding="utf-8")
    drawn = re.sub(r"<!--.*?-->", "", svg, flags=re.S)  # each text's source, as a comment
    assert "mathdefault" in svg and "mathdefault" not in drawn


def test_drawing_runs_under_the_style_and_leaves_rcparams_alone():
    """A styled function sees the package's rc settings; after it, the caller's are back."""
    before = matplotlib.rcParams["font.size"]

    @styled
    def look():
        return matplotlib.rcParams["font.size"], matplotlib.rcParams["axes.grid"]

    assert look() == (RC["font.size"], True)
    assert matplotlib.rcParams["font.size"] == before


def test_new_axes_makes_a_sized_figure_or_draws_into_a_panel():
    """new_axes makes a figure of SIZES[name], or styles a given panel and finds its figure."""
    fig, ax = new_axes("turn", None)
    assert isinstance(fig, Figure) and tuple(fig.get_size_inches()) == SIZES["turn"]
    assert ax.figure is fig
    root = Figure()
    panel = root.subfigures(1, 2)[1].add_subplot(1, 1, 1)
    got, same = new_axes("front", panel)
    assert got is root and same is panel
    assert not panel.spines["top"].get_visible() and not panel.spines["right"].get_visible()
    assert any(line.get_visible() for line in panel.xaxis.get_gridlines())


def test_every_kind_has_a_colour_and_a_label():
    """Each point kind is drawn in its own colour with its own legend entry."""
    assert set(KIND_COLOURS) == set(KIND_LABELS) == set(Kind)
    assert len(set(KIND_COLOURS.values())) == len(Kind)


def test_every_figure_can_be_shown_outside_a_notebook(dataset1, drawn):
    """Each figure is made without pyplot (no manager, none of pyplot's figures) and show()
    hands it to pyplot, which gives it a manager; it still saves afterwards."""
    made = [*figures(dataset1, drawn).values()]
    made.append(plotting.paths_figure(dataset1, [p.report for p in drawn["front"]], "front"))
    before = set(plt.get_fignums())
    for fig in made:
        assert isinstance(fig, ShowableFigure) and fig.canvas.manager is None
    assert set(plt.get_fignums()) == before
    try:
        for fig in made:
            fig.show(warn=False)  # a non-interactive backend (Agg) would only warn
            assert fig.canvas.manager is not None and fig.number in plt.get_fignums()
            fig.show(warn=False)  # a second show reuses the window
        assert len(set(plt.get_fignums()) - before) == len(made)
        assert made[0].canvas.get_width_height() == tuple(
            round(x * DPI) for x in SIZES["trajectory"]
        )
    finally:
        for fig in made:
            plt.close(fig)
    assert set(plt.get_fignums()) == before


def test_a_plain_figure_made_without_pyplot_cannot_show():
    """The reason for ShowableFigure: matplotlib's own Figure() refuses show()."""
    with pytest.raises(AttributeError, match="managed by pyplot"):
        Figure().show()
