"""The book's downloads: every computed table and every figure's data as CSV, the data files and the PDF, linked
beside each table and figure and listed on the Downloads page.

    .venv/bin/python tools/downloads.py _build/html [--pdf _build/pdf/piston-motor-report.pdf]

Run after the book build (``make book`` does; ``make pdf`` again, to add the PDF). It reads the executed chapters
(``_build/jupyter_execute/chapters/*.ipynb``): a figure's data is the ``text/csv`` its output carries
(:mod:`pmcalc.report.downloads`), named by the figure's name (or its glue key); a table is a Markdown table a cell
printed under a bold title (:func:`pmcalc.report.tables.markdown`). It writes them to ``_downloads/`` in the built
HTML, with a copy of ``data/``, and adds a "data (CSV)" link after each table's title and in each figure's caption.
Running it again replaces what it wrote (the links are not doubled).
"""

from __future__ import annotations

import argparse
import csv
import html
import json
import re
import shutil
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
MARK = "pmcalc-download"
PLACEHOLDER = '<div id="pmcalc-downloads"></div>'
BEGIN, END = "<!-- pmcalc-downloads -->", "<!-- /pmcalc-downloads -->"


def slug(text: str) -> str:
    return re.sub(r"[^a-z0-9]+", "-", text.lower()).strip("-")[:60] or "table"


def markdown_table(text: str):
    """(title, rows) of a Markdown table under a bold title, or None."""
    m = re.match(r"\*\*(.+?)\*\*\s*\n\s*\n(\|.*)", text, flags=re.S)
    if not m:
        return None
    lines = [ln.strip() for ln in m.group(2).strip().splitlines() if ln.strip().startswith("|")]
    if len(lines) < 3:
        return None
    cells = [[c.strip() for c in ln.strip("|").split("|")] for ln in lines]
    return m.group(1), [cells[0]] + cells[2:]  # the header, then the rows (the alignment row dropped)


FONTS = "application/vnd.pmcalc.fonts+json"
#: The printed report's column (673 CSS px at 96 px/in) and the height a figure may take (_static/print.css).
PDF_WIDTH_IN, PDF_HEIGHT_IN = 673 / 96, 20 / 2.54


def readable(audit: dict) -> dict:
    """A figure's font audit with the size its smallest text prints at in the PDF, where the figure is scaled to
    the column (and to the page's figure height)."""
    scale = min(1.0, PDF_WIDTH_IN / audit["width_in"], PDF_HEIGHT_IN / audit["height_in"])
    return {**audit, "pdf_scale": round(scale, 3),
            "pdf_min_pt": None if audit["min_pt"] is None else round(audit["min_pt"] * scale, 2)}


def collect(executed: Path, fonts: dict | None = None, glue_dir: Path | None = None):
    """Per chapter: its figures' CSV texts by name, and its tables (title, rows); ``fonts`` collects each figure's
    font audit by name; ``glue_dir`` is the folder of myst-nb's ``.glue.json`` files (default ``executed``)."""
    out = {}
    for nb_path in sorted(executed.glob("*.ipynb")):
        nb = json.loads(nb_path.read_text())
        figures, tables = {}, []
        for cell in nb["cells"]:
            name = cell.get("metadata", {}).get("mystnb", {}).get("figure", {}).get("name")
            for o in cell.get("outputs", []):
                data = o.get("data", {})
                glued = o.get("metadata", {}).get("scrapbook", {}).get("name")
                if "text/csv" in data and name:
                    figures[name] = "".join(data["text/csv"])
                if "application/papermill.record/text/csv" in data and glued:
                    figures[glued] = "".join(data["application/papermill.record/text/csv"])
                if fonts is not None and FONTS in data and name:
                    fonts[name] = {"chapter": nb_path.stem, **readable(data[FONTS])}
                if fonts is not None and "application/papermill.record/" + FONTS in data and glued:
                    fonts[glued] = {"chapter": nb_path.stem, **readable(data["application/papermill.record/" + FONTS])}
                if "text/markdown" in data:
                    table = markdown_table("".join(data["text/markdown"]))
                    if table:
                        tables.append(table)
        # myst-nb keeps what a chapter glues (the spec sheets' and the conclusions' figures) beside it
        glued_file = (glue_dir or executed) / f"{nb_path.stem}.glue.json"
        if glued_file.is_file():
            for key, output in json.loads(glued_file.read_text()).items():
                data = output.get("data", {}) if isinstance(output, dict) else {}
                if "text/csv" in data:
                    figures[key] = "".join(data["text/csv"])
                if fonts is not None and FONTS in data:
                    fonts[key] = {"chapter": nb_path.stem, **readable(data[FONTS])}
        out[nb_path.stem] = (figures, tables)
    return out


def inject(page: Path, figures: dict, tables: list, prefix: str):
    """Add the links to a chapter's page (after removing any this tool added before)."""
    text = page.read_text(encoding="utf-8")
    text = re.sub(rf' ?<a class="{MARK}[^"]*" href="[^"]*">[^<]*</a>', "", text)
    for name in figures:
        link = f' <a class="{MARK} reference download" href="{prefix}figures/{name}.csv">data (CSV)</a>'
        # a glued figure's key names its figure with "-figure" after it (fig-headline-figure: fig-headline)
        m = (re.search(rf'id="{re.escape(name)}"', text)
             or re.search(rf'id="{re.escape(name.removesuffix("-figure"))}"', text))
        if m:
            cap = text.find("</figcaption>", m.end())
            if cap != -1:
                end = text.rfind("</p>", m.end(), cap)
                at = end if end != -1 else cap
                text = text[:at] + link + text[at:]
    for k, (title, _) in enumerate(tables):
        strong = f"<strong>{html.escape(title, quote=False)}</strong>"
        at = text.find(strong)
        if at != -1:
            at += len(strong)
            text = (text[:at] + f' <a class="{MARK} reference download" href="{prefix}tables/{page.stem}-{k + 1}-'
                    f'{slug(title)}.csv">data (CSV)</a>' + text[at:])
    page.write_text(text, encoding="utf-8")


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("html", type=Path)
    parser.add_argument("--pdf", type=Path, default=None)
    args = parser.parse_args()
    site = args.html.resolve()
    # the notebooks executed whole by tools/execute_book.py (make book); the build's own copies otherwise
    built = site.parent / "jupyter_execute" / "chapters"
    executed = site.parent / "executed" / "chapters"
    executed = executed if executed.is_dir() else built
    target = site / "_downloads" / "pmcalc"
    if target.exists():
        shutil.rmtree(target)
    (target / "figures").mkdir(parents=True)
    (target / "tables").mkdir()
    shutil.copytree(ROOT / "data", target / "data")
    fonts = {}
    found = collect(executed, fonts, glue_dir=built)
    (target / "fonts.json").write_text(json.dumps(fonts, indent=1) + "\n", encoding="utf-8")
    items = []
    for chapter, (figures, tables) in found.items():
        for name, text in figures.items():
            (target / "figures" / f"{name}.csv").write_text(text, encoding="utf-8")
        for k, (title, rows) in enumerate(tables):
            with open(target / "tables" / f"{chapter}-{k + 1}-{slug(title)}.csv", "w", newline="",
                      encoding="utf-8") as f:
                csv.writer(f, lineterminator="\n").writerows(rows)
        page = site / "chapters" / f"{chapter}.html"
        if page.is_file():
            inject(page, figures, tables, "../_downloads/pmcalc/")
        items.append((chapter, sorted(figures), [(k, t) for k, (t, _) in enumerate(tables)]))
    pdf = None
    if args.pdf is not None and args.pdf.is_file():
        pdf = target / args.pdf.name
        shutil.copy2(args.pdf, pdf)
    downloads = site / "downloads.html"
    if downloads.is_file():
        parts = ['<div id="pmcalc-downloads">']
        parts.append("<h2>The printed report</h2><ul>" + (
            f'<li><a class="reference download" href="_downloads/pmcalc/{pdf.name}">{pdf.name}</a> '
            f'({pdf.stat().st_size / 1e6:.1f} MB)</li>' if pdf else
            "<li>Not built with this copy: <code>make pdf</code> prints it and links it here.</li>") + "</ul>")
        parts.append("<h2>The data files</h2><ul>" + "".join(
            f'<li><a class="reference download" href="_downloads/pmcalc/data/{p.name}">{p.name}</a></li>'
            for p in sorted((target / "data").iterdir()) if p.is_file()) + "</ul>")
        parts.append("<h2>Each chapter's figures and tables (CSV)</h2>")
        for chapter, figs, tabs in items:
            if not figs and not tabs:
                continue
            parts.append(f"<h3>{html.escape(chapter)}</h3><ul>" + "".join(
                f'<li><a class="reference download" href="_downloads/pmcalc/figures/{n}.csv">figure {n}</a></li>'
                for n in figs) + "".join(
                f'<li><a class="reference download" href="_downloads/pmcalc/tables/{chapter}-{k + 1}-{slug(t)}.csv">'
                f"table: {html.escape(t)}</a></li>" for k, t in tabs) + "</ul>")
        parts.append("</div>")
        text = downloads.read_text(encoding="utf-8")
        text = re.sub(re.escape(BEGIN) + ".*?" + re.escape(END), PLACEHOLDER, text, flags=re.S)
        downloads.write_text(text.replace(PLACEHOLDER, BEGIN + "".join(parts) + END, 1), encoding="utf-8")
    n_fig = sum(len(f) for f, _ in found.values())
    n_tab = sum(len(t) for _, t in found.values())
    print(f"downloads: {n_fig} figures' data, {n_tab} tables, {len(list((target / 'data').iterdir()))} data files"
          + (f", {pdf.name}" if pdf else ""))


if __name__ == "__main__":
    main()
