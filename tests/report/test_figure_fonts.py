"""Every figure of the built book prints its words at least as large as the printed report's smallest text.

The printed report (``_static/print.css``) sets its code, outputs and tables in 8 pt, and prints a figure at its own
size up to the column (7.01 in) or scaled down to it. Each figure a chapter shows carries its font audit in the
executed chapter (:func:`pmcalc.report.downloads.figure_fonts`: its saved size and its smallest visible text);
``tools/downloads.py`` scales it to the column (``readable``) and writes ``fonts.json`` beside the downloads. These
tests read that file (or, before the downloads are written, the executed chapters it is made from) and fail on any
figure, named with its chapter, size and smallest text, that prints a word below :data:`MIN_PT`.
"""

from __future__ import annotations

import importlib.util
import json
import re
from pathlib import Path

import pytest

from pmcalc.report.figures.common import MIN_PT

ROOT = Path(__file__).resolve().parents[2]
CHAPTERS = sorted((ROOT / "chapters").glob("*.ipynb"))


def _tool():
    spec = importlib.util.spec_from_file_location("downloads_tool", ROOT / "tools" / "downloads.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def chapter_figures() -> dict[str, str]:
    """Every figure the chapters show, by its name (a figure cell's ``name``, or the key a cell glues a figure
    under), and its chapter."""
    out = {}
    for path in CHAPTERS:
        for cell in json.loads(path.read_text())["cells"]:
            name = cell.get("metadata", {}).get("mystnb", {}).get("figure", {}).get("name")
            if name:
                out[name] = path.stem
            if cell["cell_type"] == "code":
                for key in re.findall(r'glue\(\s*"([^"]+)",\s*fig\b', "".join(cell["source"])):
                    out[key] = path.stem
    return out


@pytest.fixture
def fonts(book_html) -> dict[str, dict]:
    """The built book's font audits, scaled to the PDF's column, of the chapters in the table of contents (an
    executed chapter the book no longer has is left out)."""
    path = book_html / "_downloads" / "pmcalc" / "fonts.json"
    if path.is_file():
        found = json.loads(path.read_text(encoding="utf-8"))
    else:
        found = {}
        _tool().collect(book_html.parent / "jupyter_execute" / "chapters", found)
    chapters = {p.stem for p in CHAPTERS}
    return {name: audit for name, audit in found.items() if audit["chapter"] in chapters}


def test_the_chapters_show_the_figures_this_test_knows():
    figures = chapter_figures()
    assert len(figures) >= 41, sorted(figures)
    assert {"fig-nomograph", "fig-figure14", "fig-assume-indices", "fig-headline-figure"} <= set(figures)


def test_every_figure_of_the_chapters_is_measured(fonts):
    missing = {name: chapter for name, chapter in chapter_figures().items() if name not in fonts}
    assert not missing, f"figures without a font audit in the built book (rebuild it: make book): {missing}"


def test_every_figure_prints_its_words_at_the_report_s_smallest_size(fonts):
    assert fonts, "the built book has no figure's font audit"
    offenders = {name: f"{a['chapter']}: smallest {a['pdf_min_pt']} pt in the PDF ({a['min_pt']} pt drawn, a "
                       f"{a['width_in']} x {a['height_in']} in figure scaled by {a['pdf_scale']}): {a['smallest']!r}"
                 for name, a in sorted(fonts.items())
                 if a["pdf_min_pt"] is not None and a["pdf_min_pt"] < MIN_PT}
    assert not offenders, (f"{len(offenders)} of {len(fonts)} figures print text below {MIN_PT} pt:\n"
                           + "\n".join(f"  {k}: {v}" for k, v in offenders.items()))
