"""Plot helpers the figure modules share, and the one style every figure is drawn in.

The printed report (``make pdf``: ``_static/print.css``) sets its body in 10 pt and its smallest text, the code,
the outputs and the tables, in 8 pt; it prints a figure at its own size up to the column, 673 CSS px (7.01 in), and
scales a wider or taller one down to fit. A figure drawn wider than the column therefore prints its words smaller
than they were set. :func:`figure` makes figures no wider than the column (nor taller than the page's figure
height), and :func:`styled` draws them in :data:`STYLE`, whose smallest size is :data:`MIN_PT`: every axis label,
tick label, legend, title and note then prints at 8 pt or more (``tests/report/test_figure_fonts.py`` measures it in
the built book). A legend goes where there are no data: in an empty corner, beside the axes or in an empty cell of
the grid (:func:`legend_beside`, :func:`legend_below`, :func:`legend_in`).
"""

from __future__ import annotations

import functools

import matplotlib as mpl
import matplotlib.pyplot as plt
import numpy as np

#: The printed report's column (in): the article is 673 CSS px wide at 96 px/in on A4 (``_static/print.css``;
#: ``tools/downloads.py``'s ``PDF_WIDTH_IN``). A figure up to this wide prints at its own size.
COLUMN_WIDTH = 673 / 96
#: The tallest a figure prints (``_static/print.css``: ``max-height: 20cm``); a taller one is scaled down.
PAGE_HEIGHT = 20 / 2.54
#: The smallest text of a figure as printed (pt): the print stylesheet's smallest size, that of its code, outputs
#: and tables (``_static/print.css``: ``font-size: 8pt``).
MIN_PT = 8.0
#: The width the figures are drawn at (in): the column less a little, so that the box the inline backend crops a
#: figure to stays inside the column.
WIDTH = 6.9
#: The size of the small words (legends, notes on a drawing, tick labels), and of the labels and titles (pt).
SMALL, LABEL = MIN_PT, 9.0

#: The report's figures' text sizes (matplotlib's rcParams), none below :data:`MIN_PT`.
STYLE = {
    "font.size": LABEL,
    "axes.titlesize": LABEL,
    "axes.labelsize": LABEL,
    "figure.titlesize": 9.5,
    "xtick.labelsize": SMALL,
    "ytick.labelsize": SMALL,
    "legend.fontsize": SMALL,
    "legend.title_fontsize": SMALL,
    # a compact legend, so that one beside the axes takes little of the column
    "legend.handlelength": 1.8,
    "legend.labelspacing": 0.3,
    "legend.columnspacing": 1.2,
    "legend.borderaxespad": 0.4,
}


def figure(height: float, width: float = WIDTH, **kwargs):
    """A figure ``width`` x ``height`` inches (``width`` capped at the column, ``height`` at the page's figure
    height), so that it prints at its own size and its words at their own points."""
    if not (height > 0 and width > 0):
        raise ValueError(f"figure: width = {width!r} in and height = {height!r} in must both be > 0")
    # whole hundredths of an inch: whole pixels at the inline backend's 100 dpi
    return plt.figure(figsize=(round(min(width, COLUMN_WIDTH), 2), round(min(height, PAGE_HEIGHT - 0.05), 2)),
                      **kwargs)


def styled(draw):
    """``draw`` (a figure function) under :data:`STYLE`. Text takes its size when it is made, so the sizes hold when
    the figure is shown or saved after ``draw`` has returned."""

    @functools.wraps(draw)
    def drawn_in_style(*args, **kwargs):
        with mpl.rc_context(STYLE):
            return draw(*args, **kwargs)

    return drawn_in_style


def legend_beside(ax, side: str = "right", twins=(), **kwargs):
    """``ax``'s legend outside the axes, off the data: to the right of them (beyond the tick labels and label of any
    of ``twins``, axes sharing ``ax``'s place: a ``twinx``) or below them (under the x axis' label). Call it last:
    it lays the figure out (``tight_layout``) to measure the axes' labels, and again with room for the legend."""
    from matplotlib.transforms import ScaledTranslation

    if side not in ("right", "below"):
        raise ValueError(f"legend_beside: side = {side!r} must be 'right' or 'below'")
    fig = ax.figure
    fig.tight_layout()
    renderer = fig.canvas.get_renderer()
    boxes = [a.get_tightbbox(renderer) for a in (ax, *twins)]
    if side == "right":
        gap = (max(b.x1 for b in boxes) - ax.bbox.x1) / fig.dpi + 0.06
        offset, anchor = ScaledTranslation(gap, 0.0, fig.dpi_scale_trans), (1.0, 1.0)
        kwargs.setdefault("loc", "upper left")
    else:
        gap = (ax.bbox.y0 - min(b.y0 for b in boxes)) / fig.dpi + 0.04
        offset, anchor = ScaledTranslation(0.0, -gap, fig.dpi_scale_trans), (0.5, 0.0)
        kwargs.setdefault("loc", "upper center")
    kwargs.setdefault("borderaxespad", 0.0)
    legend = ax.legend(bbox_to_anchor=anchor, bbox_transform=ax.transAxes + offset, **kwargs)
    fig.tight_layout()
    return legend


def legend_below(fig, handles=None, labels=None, ncol: int = 3, **kwargs):
    """One legend for the whole figure, centred under its axes, laid out with room kept for it (``tight_layout``);
    a legend this function put there before is replaced. ``handles`` and ``labels`` default to every labelled
    artist of the figure's axes, each label once."""
    if handles is None:
        found = {}
        for ax in fig.axes:
            for h, label in zip(*ax.get_legend_handles_labels(), strict=True):
                found.setdefault(label, h)
        labels, handles = list(found), list(found.values())
    for old in [g for g in fig.legends if g.get_gid() == "legend-below"]:
        old.remove()
    fig.tight_layout()
    legend = fig.legend(handles, labels, loc="lower center", bbox_to_anchor=(0.5, 0.0), ncol=ncol, frameon=False,
                        **kwargs)
    legend.set_gid("legend-below")
    height = legend.get_window_extent(fig.canvas.get_renderer()).height / fig.bbox.height
    fig.tight_layout(rect=(0.0, height + 0.01, 1.0, 1.0))
    return legend


def legend_in(fig, cell, handles, labels, **kwargs):
    """A figure legend centred in an empty cell of the grid (``cell``: a ``SubplotSpec``), after ``tight_layout``."""
    fig.tight_layout()
    box = cell.get_position(fig)
    kwargs.setdefault("frameon", False)
    return fig.legend(handles, labels, loc="center", bbox_to_anchor=(box.x0, box.y0, box.width, box.height),
                      **kwargs)


def quiet_xlabel(ax, text: str):
    """Set ``ax``'s x label to ``text`` without drawing it: the panel under it, sharing the axis, shows it, and the
    figure's data (:func:`pmcalc.report.downloads.figure_csv`) still name the panel's x axis."""
    ax.set_xlabel(text)
    ax.xaxis.label.set_visible(False)


def quiet_ylabel(ax, text: str):
    """Set ``ax``'s y label to ``text`` without drawing it (its title or the row's first panel shows it), so that
    the figure's data still name the panel's y axis."""
    ax.set_ylabel(text)
    ax.yaxis.label.set_visible(False)


def deg_axis(ax, top=360, step=45):
    """An x axis of rotor angle in degrees from 0 to ``top``, ticks every ``step``, a light grid."""
    ax.set_xlim(0, top)
    ax.set_xticks(np.arange(0, top + 1, step))
    ax.grid(True, alpha=0.3)


def mark_ratings(ax, ratings: dict, *, color="k", label_prefix: str = "") -> list:
    """Each rating (``ratings``: label -> :class:`pmcalc.rating.Rating` or a pressure quantity) as a vertical line at
    its differential pressure on ``ax`` (an x axis in psi): dashed at 20 C, dotted at other temperatures, named in
    the legend. A motor without a rating there (the PDM above its elastomer's limit) is left out."""
    lines = []
    for k, (label, r) in enumerate(ratings.items()):
        pressure = getattr(r, "pressure", r)
        if getattr(r, "rated", True) is False:
            continue
        psi = float(pressure.to("psi").m)
        ls = "--" if k == 0 else ":"
        lines.append(ax.axvline(psi, color=color, ls=ls, lw=1.0,
                                label=f"{label_prefix}rating{' ' + label if label else ''}: {psi:.0f} psi"))
    return lines
