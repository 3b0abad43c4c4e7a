"""The figures' one style (pmcalc.report.figures.common): no wider than the printed column, no word below the
printed report's smallest size, legends off the data."""

from __future__ import annotations

import importlib.util
import re
from pathlib import Path

import matplotlib
import pytest

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from pmcalc.report import downloads  # noqa: E402
from pmcalc.report.figures import common  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(autouse=True)
def close_figures():
    yield
    plt.close("all")


def _tool():
    spec = importlib.util.spec_from_file_location("downloads_tool", ROOT / "tools" / "downloads.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_the_threshold_and_the_page_are_the_print_stylesheet_s():
    css = (ROOT / "_static" / "print.css").read_text()
    sizes = [float(x) for x in re.findall(r"font-size:\s*([\d.]+)pt", css)]
    assert sizes and common.MIN_PT == min(sizes) == 8.0  # code, outputs and tables
    assert "max-height: 20cm" in css and common.PAGE_HEIGHT == pytest.approx(20 / 2.54)
    tool = _tool()
    assert (common.COLUMN_WIDTH, common.PAGE_HEIGHT) == (tool.PDF_WIDTH_IN, tool.PDF_HEIGHT_IN)
    assert common.WIDTH < common.COLUMN_WIDTH


def test_a_figure_is_no_wider_than_the_column_nor_taller_than_the_page():
    assert tuple(common.figure(3.0).get_size_inches()) == (common.WIDTH, 3.0)
    wide = common.figure(20.0, width=11.0)
    width, height = wide.get_size_inches()
    assert width == pytest.approx(common.COLUMN_WIDTH, abs=0.01) and height <= common.PAGE_HEIGHT
    with pytest.raises(ValueError, match=r"height = -1 in"):
        common.figure(-1)


def test_the_style_sets_no_size_below_the_threshold_and_holds_after_drawing():
    sizes = {k: v for k, v in common.STYLE.items() if k.endswith("size")}
    assert set(sizes) >= {"font.size", "axes.labelsize", "xtick.labelsize", "ytick.labelsize", "legend.fontsize",
                          "axes.titlesize"}
    assert min(sizes.values()) == common.MIN_PT
    before = plt.rcParams["xtick.labelsize"]

    @common.styled
    def draw():
        """A figure function."""
        fig = common.figure(3.0)
        ax = fig.subplots()
        ax.plot([0, 1], [2, 3], label="a line")
        ax.set(xlabel="x", ylabel="y", title="t")
        fig.tight_layout()
        common.legend_beside(ax)
        return fig

    assert draw.__doc__ == "A figure function."
    fig = draw()
    assert plt.rcParams["xtick.labelsize"] == before  # the style is the figure's, not the session's
    (ax,) = fig.axes
    assert ax.xaxis.get_ticklabels()[0].get_fontsize() == common.SMALL
    assert ax.xaxis.label.get_fontsize() == ax.title.get_fontsize() == common.LABEL
    audit = _tool().readable(downloads.figure_fonts(fig))
    assert audit["width_in"] <= common.COLUMN_WIDTH and audit["pdf_scale"] == 1.0
    assert audit["pdf_min_pt"] == common.MIN_PT


def _drawn(fig):
    fig.canvas.draw()
    return fig.canvas.get_renderer()


@pytest.mark.parametrize("side", ["right", "below"])
def test_a_legend_beside_the_axes_is_off_them(side):
    fig = common.figure(4.0)
    ax = fig.subplots()
    twin = ax.twinx()
    ax.plot([0, 1], [0, 1], label="one")
    twin.plot([0, 1], [1, 0], label="two")
    twin.set_ylabel("right axis")
    ax.set_xlabel("x")
    legend = common.legend_beside(ax, side, twins=(twin,))
    renderer = _drawn(fig)
    box = legend.get_window_extent(renderer)
    assert not box.overlaps(ax.bbox)
    if side == "right":  # beyond the twin's label, inside the figure
        assert box.x0 > twin.get_tightbbox(renderer).x1 - 1 and box.x1 <= fig.bbox.x1
    else:  # under the x axis' label
        assert box.y1 < ax.xaxis.label.get_window_extent(renderer).y0 and box.y0 >= fig.bbox.y0
    with pytest.raises(ValueError, match="side = 'left'"):
        common.legend_beside(ax, "left")


def test_one_legend_below_all_panels_names_each_series_once():
    fig = common.figure(4.0)
    a, b = fig.subplots(1, 2)
    for ax in (a, b):
        ax.plot([0, 1], [0, 1], label="shared")
    b.plot([0, 1], [1, 0], label="own")
    common.legend_below(fig, ncol=2)
    legend = common.legend_below(fig, ncol=2)  # again: it replaces the first
    assert fig.legends == [legend] and [t.get_text() for t in legend.get_texts()] == ["shared", "own"]
    renderer = _drawn(fig)
    box = legend.get_window_extent(renderer)
    assert all(box.y1 <= ax.get_tightbbox(renderer).y0 + 1 for ax in (a, b))


def test_a_legend_in_an_empty_cell_stays_in_it():
    fig = common.figure(4.0)
    grid = fig.add_gridspec(2, 2)
    axes = [fig.add_subplot(grid[i, j]) for i, j in ((0, 0), (0, 1), (1, 0))]
    lines = [ax.plot([0, 1], [0, k])[0] for k, ax in enumerate(axes)]
    legend = common.legend_in(fig, grid[1, 1], lines, ["a", "b", "c"])
    renderer = _drawn(fig)
    box = legend.get_window_extent(renderer)
    assert not any(box.overlaps(ax.bbox) for ax in axes)


def test_a_quiet_label_names_the_axis_in_the_figure_s_data_only():
    fig = common.figure(3.0)
    top, bottom = fig.subplots(2, 1, sharex=True)
    top.plot([0, 1], [0, 1])
    common.quiet_xlabel(top, "time [s]")
    common.quiet_ylabel(top, "speed [rpm]")
    assert not top.xaxis.label.get_visible() and not top.yaxis.label.get_visible()
    assert downloads.figure_csv(fig).splitlines()[1].startswith("panel 1,time [s],speed [rpm],")
    top.xaxis.label.set_fontsize(4)  # undrawn: not a word of the printed figure
    assert downloads.figure_fonts(fig)["min_pt"] >= common.MIN_PT
