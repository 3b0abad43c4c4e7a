"""The book's downloads: a figure's data read back from its artists, the formatter that carries it into the
executed chapters, the tool that writes the CSVs and links them, and (with the built book) every link resolving."""

from __future__ import annotations

import csv
import importlib.util
import io
import json
import re
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from pmcalc.report import downloads  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]


def _tool():
    spec = importlib.util.spec_from_file_location("downloads_tool", ROOT / "tools" / "downloads.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_a_figures_data_is_what_it_draws():
    fig, (a, b) = plt.subplots(1, 2)
    a.plot([1, 2], [3, 4], label="torque")
    a.plot([0, 1], [0, 2])
    a.set_xlabel("dp [psi]")
    a.set_title("left")
    b.scatter([5.0], [6.0], label="rating")
    b.bar([1, 2], [7, 8], label="ratio")
    rows = list(csv.reader(io.StringIO(downloads.figure_csv(fig))))
    plt.close(fig)
    assert rows[0] == list(downloads.COLUMNS)
    assert rows[1:] == [["left", "dp [psi]", "", "torque", "1", "3"], ["left", "dp [psi]", "", "torque", "2", "4"],
                        ["left", "dp [psi]", "", "line 2", "0", "0"], ["left", "dp [psi]", "", "line 2", "1", "2"],
                        ["panel 2", "", "", "rating", "5", "6"], ["panel 2", "", "", "ratio", "1", "7"],
                        ["panel 2", "", "", "ratio", "2", "8"]]


def test_the_formatter_carries_the_data_in_a_kernel():
    from IPython.testing.globalipapp import start_ipython

    ip = start_ipython()
    assert downloads.register(ip)
    fig, ax = plt.subplots()
    ax.plot([1, 2], [3, 4])
    data, _ = ip.display_formatter.format(fig)
    plt.close(fig)
    assert data["text/csv"].splitlines()[1] == "panel 1,,,line 1,1,3"
    assert downloads.register(None) in (True, False)  # outside a kernel: nothing to do, no error


def test_the_tool_writes_and_links(tmp_path):
    tool = _tool()
    table = tool.markdown_table("**Faults**\n\n| a | b |\n|:--|:--|\n| 1 | x |\n")
    assert table == ("Faults", [["a", "b"], ["1", "x"]])
    assert tool.markdown_table("no table") is None
    executed = tmp_path / "jupyter_execute" / "chapters"
    executed.mkdir(parents=True)
    nb = {"cells": [
        {"cell_type": "code", "metadata": {"mystnb": {"figure": {"name": "fig-a"}}},
         "outputs": [{"output_type": "display_data", "data": {"text/csv": "panel,x\n1,2\n", "text/plain": "F"}}]},
        {"cell_type": "code", "metadata": {},
         "outputs": [{"output_type": "display_data", "data": {"text/markdown": "**T & U**\n\n| a |\n|:-|\n| 1 |"}}]}]}
    (executed / "01_x.ipynb").write_text(json.dumps(nb))
    site = tmp_path / "html"
    (site / "chapters").mkdir(parents=True)
    page = site / "chapters" / "01_x.html"
    page.write_text('<figure id="fig-a"><img/><figcaption><p>Caption.</p></figcaption></figure>'
                    "<p><strong>T &amp; U</strong></p><table></table>")
    (site / "downloads.html").write_text('<section><div id="pmcalc-downloads"></div></section>')
    tool.ROOT = ROOT
    import sys

    for _ in range(2):  # twice: the second run replaces the first's links and lists
        sys.argv = ["downloads.py", str(site)]
        tool.main()
    text = page.read_text()
    assert text.count("data (CSV)") == 2
    assert ('<p>Caption. <a class="pmcalc-download reference download" '
            'href="../_downloads/pmcalc/figures/fig-a.csv">') in text
    assert (site / "_downloads/pmcalc/figures/fig-a.csv").read_text() == "panel,x\n1,2\n"
    assert (site / "_downloads/pmcalc/tables/01_x-1-t-u.csv").read_text() == "a\n1\n"
    listing = (site / "downloads.html").read_text()
    assert listing.count("<!-- pmcalc-downloads -->") == 1 and "figure fig-a" in listing and "rocks.csv" in listing


def test_the_built_books_downloads_resolve(book_html):
    listing = (book_html / "downloads.html").read_text(encoding="utf-8")
    links = re.findall(r'href="(_downloads/pmcalc/[^"]+)"', listing)
    figures = [x for x in links if "/figures/" in x]
    assert len(figures) >= 41 and any("/tables/" in x for x in links) and any("/data/" in x for x in links)
    for link in links:
        assert (book_html / link).is_file(), link
    for page in (book_html / "chapters").glob("*.html"):
        for href in re.findall(r'class="pmcalc-download[^"]*" href="([^"]+)"', page.read_text(encoding="utf-8")):
            assert (page.parent / href).resolve().is_file(), (page.name, href)
    one = next((book_html / "_downloads/pmcalc/figures").glob("*.csv"))
    with one.open() as f:
        rows = list(csv.reader(f))
    assert rows[0] == list(downloads.COLUMNS) and len(rows) > 1
