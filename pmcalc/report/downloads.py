"""The data behind each figure, for the book's downloads.

:func:`figure_csv` writes what a figure draws as long-format CSV: one row per plotted point, with the panel (its
title, or its position), the axes' labels, the series (its legend label) and the x and y values; lines, markers and
bars are read back from the figure's own artists, so the file holds exactly what the reader sees. :func:`register`
adds it to IPython's display formatters as ``text/csv``: every figure a chapter shows then carries its data in the
executed notebook, where ``tools/downloads.py`` finds it after the book build and links it beside the figure.
"""

from __future__ import annotations

import csv
import io

import numpy as np

__all__ = ["FONTS_MIME", "figure_csv", "figure_fonts", "register"]

#: The mime type of a figure's font audit (:func:`figure_fonts`) in the executed chapters.
FONTS_MIME = "application/vnd.pmcalc.fonts+json"

COLUMNS = ("panel", "x label", "y label", "series", "x", "y")


def _series(ax):
    """(label, x array, y array) of every line, marker set and bar group of an axes."""
    from matplotlib.collections import PathCollection
    from matplotlib.container import BarContainer

    out = []
    for k, line in enumerate(ax.get_lines()):
        x, y = (np.asarray(v, dtype=float) for v in line.get_data(orig=False))
        label = line.get_label()
        if x.size and y.size and x.shape == y.shape:
            out.append((label if not label.startswith("_") else f"line {k + 1}", x, y))
    for k, coll in enumerate(c for c in ax.collections if isinstance(c, PathCollection)):
        xy = np.asarray(coll.get_offsets(), dtype=float)
        if xy.ndim == 2 and xy.shape[0]:
            label = coll.get_label()
            out.append((label if not label.startswith("_") else f"markers {k + 1}", xy[:, 0], xy[:, 1]))
    for k, bars in enumerate(c for c in ax.containers if isinstance(c, BarContainer)):
        x = np.array([r.get_x() + r.get_width() / 2 for r in bars])
        y = np.array([r.get_height() for r in bars])
        label = bars.get_label()
        out.append((label if label and not label.startswith("_") else f"bars {k + 1}", x, y))
    return out


def figure_csv(fig) -> str:
    """The points a matplotlib figure draws, as CSV text (columns :data:`COLUMNS`)."""
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    writer.writerow(COLUMNS)
    for i, ax in enumerate(fig.get_axes()):
        if not ax.get_visible():
            continue
        panel = ax.get_title() or ax.get_title(loc="left") or f"panel {i + 1}"
        for label, x, y in _series(ax):
            for xv, yv in zip(x.ravel(), y.ravel(), strict=False):
                writer.writerow((panel, ax.get_xlabel(), ax.get_ylabel(), label, f"{xv:.6g}", f"{yv:.6g}"))
    return buffer.getvalue()


def figure_fonts(fig) -> dict:
    """What decides whether a figure's words can be read once it is scaled to a page: its size as saved (the tight
    box the inline backend crops it to, in inches) and its smallest visible text (points, and the text)."""
    from matplotlib.text import Text

    renderer = fig.canvas.get_renderer()
    box = fig.get_tightbbox(renderer)
    texts = [t for t in fig.findobj(Text) if t.get_visible() and t.get_text().strip() and t.figure is fig
             and t.get_window_extent(renderer).width > 0]
    smallest = min(texts, key=lambda t: t.get_fontsize(), default=None)
    return {"width_in": round(float(box.width), 3), "height_in": round(float(box.height), 3),
            "min_pt": None if smallest is None else round(float(smallest.get_fontsize()), 2),
            "smallest": "" if smallest is None else smallest.get_text()[:60]}


def register(ip=None) -> bool:
    """Add :func:`figure_csv` to the running IPython's display formatters (``text/csv`` for matplotlib figures);
    False outside IPython."""
    try:
        from IPython import get_ipython
        from IPython.core.formatters import BaseFormatter
    except ImportError:  # pragma: no cover - the report's layer has IPython
        return False
    ip = ip if ip is not None else get_ipython()
    if ip is None:
        return False
    formatters = ip.display_formatter.formatters
    if "text/csv" not in formatters:
        class CSVFormatter(BaseFormatter):
            """text/csv of a matplotlib figure. It decides by the object's type itself, not by a registered
            printer: IPython's inline backend removes every formatter's Figure printer when it is configured
            (``select_figure_formats``), which happens at the first pyplot call, after this registration."""

            format_type = "text/csv"
            print_method = "_repr_csv_"

            def __call__(self, obj):
                from matplotlib.figure import Figure

                return figure_csv(obj) if self.enabled and isinstance(obj, Figure) else None

        class FontsFormatter(BaseFormatter):
            """The font audit of a matplotlib figure (:func:`figure_fonts`), decided by the object's type."""

            format_type = FONTS_MIME
            print_method = "_repr_pmcalc_fonts_"
            _return_type = dict

            def __call__(self, obj):
                from matplotlib.figure import Figure

                return figure_fonts(obj) if self.enabled and isinstance(obj, Figure) else None

        formatters["text/csv"] = CSVFormatter(parent=ip.display_formatter)
        formatters[FONTS_MIME] = FontsFormatter(parent=ip.display_formatter)
    # display() computes only the active types (set when the shell started): add ours
    missing = [m for m in ("text/csv", FONTS_MIME) if m not in ip.display_formatter.active_types]
    if missing:
        ip.display_formatter.active_types = [*ip.display_formatter.active_types, *missing]
    return True
