"""The built HTML report: the pages exist, equations carry the paper's numbers, no network needed."""

import re


def test_pages_exist(book_html):
    for page in ("intro.html", "chapters/01_requirements.html", "chapters/02_reference_pdm.html",
                 "chapters/03_piston_motors.html", "chapters/nomenclature.html", "chapters/bibliography.html"):
        assert (book_html / page).is_file(), page


def test_equation_numbers_match_the_paper(book_html):
    html = (book_html / "chapters/01_requirements.html").read_text(encoding="utf-8")
    tags = [int(t) for t in re.findall(r"\\tag\{(\d+)\}", html)]
    assert tags == [1, 2, 3, 4]


def test_axial_equation_numbers_match_the_paper(book_html):
    html = (book_html / "chapters/03_piston_motors.html").read_text(encoding="utf-8")
    tags = sorted({int(t) for t in re.findall(r"\\tag\{(\d+)\}", html)})
    assert tags == list(range(5, 16))


def test_figure_and_summary_rendered(book_html):
    html = (book_html / "chapters/01_requirements.html").read_text(encoding="utf-8")
    assert html.count("<img") >= 1
    assert "Figure 1 summary" in html
    assert "Teale" in html  # a resolved citation, not a bare key


def test_pdm_chapter_has_figures_2_and_3(book_html):
    html = (book_html / "chapters/02_reference_pdm.html").read_text(encoding="utf-8")
    assert html.count("<img") >= 3
    assert "Figure 2 summary" in html and "calibrated mechanical efficiency" in html


def test_no_resource_loaded_from_the_network(book_html):
    pattern = re.compile(r"<(script|link|img)\b[^>]*\b(src|href)=\"(https?:)?//", re.I)
    for page in book_html.rglob("*.html"):
        offenders = pattern.findall(page.read_text(encoding="utf-8"))
        assert not offenders, f"{page} loads {offenders}"
    assert (book_html / "mathjax" / "tex-chtml.js").is_file()
