"""The printed report (``make pdf``): one PDF with a title page, every page of the table of contents in order, page
numbers, the book's chapter, figure and equation numbers, every figure caption with its figure on the same page,
every labelled equation, no raw TeX, no text past the right margin, and an outline naming the chapters. Text is
extracted with pdfplumber; the page screenshots are pdftoppm's (in ``_build/pdf/pages/``)."""

import re
from pathlib import Path

import pytest
from browsing import chromium, guard_network, serve, unavailable
from bs4 import BeautifulSoup
from pypdf import PdfReader

ROOT = Path(__file__).resolve().parents[2]
# tools/print_pdf.py's page: A4 with 16 mm side margins (in PDF points).
MARGIN_PT = 16 / 25.4 * 72
RAW_TEX = ("$$", "\\(", "\\)", "\\[", "\\]", "\\begin{", "\\frac", "\\tag{")
CHAPTER_TITLES = {1: "Drill motor requirements", 2: "The reference PDM",
                  3: "Piston motors: from the swash plate to the axial module",
                  4: "The control-volume model of the axial motor",
                  5: "Verification of the control-volume model", 6: "The rotary piston module",
                  7: "The motor on a drillstring",
                  8: "What the assumptions decide, and a motor to order",
                  9: "The rotary module with losses, and drilling mud", 10: "Conclusions"}


def _squash(text: str) -> str:
    return re.sub(r"\s+", "", text)


def _toc_docs():
    import yaml

    toc = yaml.safe_load((ROOT / "_toc.yml").read_text(encoding="utf-8"))
    # the pages for the screen alone (tools/print_pdf.py's SCREEN_ONLY: the downloads) are not printed
    return [d for d in (toc["root"], *(c["file"] for part in toc["parts"] for c in part["chapters"]))
            if d not in ("downloads",)]


@pytest.fixture(scope="module")
def html_pages(request):
    path = request.config.getoption("--book-html")
    if path is None:
        pytest.skip("no --book-html given (make test builds the book and passes it)")
    out = {}
    for doc in _toc_docs():
        article = BeautifulSoup((Path(path) / f"{doc}.html").read_text(encoding="utf-8"), "html.parser").find(
            "article", class_="bd-article")
        for link in article.select("a.pmcalc-download"):  # the downloads' links are for the screen (print.css)
            link.decompose()
        out[doc] = article
    return out


@pytest.fixture(scope="module")
def pdf(request):
    """What the tests read of the PDF, extracted once: each page's text, its text without code (the prose), the
    characters past the margins, its images and where each figure caption starts."""
    option = request.config.getoption("--book-pdf")
    if option is None:
        pytest.skip("no --book-pdf given (make test prints the book and passes it)")
    path = Path(option)
    assert path.is_file(), f"{path} not found: run make pdf"
    import pdfplumber

    pages = []
    with pdfplumber.open(path) as doc:
        for number, page in enumerate(doc.pages):
            width = float(page.width)
            prose = page.filter(lambda o: o.get("object_type") != "char" or "Mono" not in o.get("fontname", ""))
            # Without the formulas either (MathJax's fonts): inline math breaks the lines of text extraction.
            plain = prose.filter(lambda o: o.get("object_type") != "char" or "MathJax" not in o.get("fontname", ""))
            outside = [(c["text"], round(c["x0"], 1), round(c["x1"], 1), round(c["top"], 1), c["fontname"])
                       for c in page.chars if c["x1"] > width - MARGIN_PT + 1.0 or c["x0"] < MARGIN_PT - 1.0]
            # "Fig. 3.4 Not a", "Fig. 10.1 Not a", the appendix's "Fig. 1 Not a": a caption's number and first two
            # words (a reference in the prose has others).
            captions = {" ".join(m["text"].split()): m["top"]
                        for m in page.search(r"Fig\. \d+(?:\.\d+)? \S+ \S+", regex=True)}
            pages.append({"number": number, "text": page.extract_text() or "", "prose": prose.extract_text() or "",
                          "plain": plain.extract_text() or "",
                          "outside": outside, "images": [(float(i["top"]), float(i["bottom"])) for i in page.images],
                          "captions": captions, "width": width,
                          "sizes": [round(c["size"], 1) for c in page.chars if c["fontname"].endswith("+DejaVuSans")]})
    reader = PdfReader(str(path))
    outline = []
    for item in reader.outline:
        if isinstance(item, list):
            outline[-1]["sections"] = [(s.title, reader.get_destination_page_number(s)) for s in item]
        else:
            outline.append({"title": item.title, "page": reader.get_destination_page_number(item), "sections": []})
    return {"path": path, "pages": pages, "outline": outline, "labels": reader.page_labels}


def _heading(tag) -> str:
    tag = BeautifulSoup(str(tag), "html.parser")
    for link in tag.select("a.headerlink"):
        link.decompose()
    return " ".join(tag.get_text(" ").split())


def test_a_title_page_names_the_report_the_paper_the_date_and_the_commit(pdf):
    text = " ".join(pdf["pages"][0]["text"].split())
    assert "The Piston Motor Report" in text
    assert "Development of a Downhole Piston Motor Power Section" in text and "Raymond" in text
    assert re.search(r"Built \d{4}-\d\d-\d\d \d\d:\d\d UTC from commit [0-9a-f]{7,}", text), text


def test_about_a_hundred_pages_numbered_after_the_title(pdf):
    pages = pdf["pages"]
    assert 60 <= len(pages) <= 400, len(pages)
    assert pdf["labels"][0] == "i" and pdf["labels"][1:4] == ["1", "2", "3"]
    # The footer's page number is the last line of each body page, counting from the first page after the title.
    for page in pages[1:]:
        assert page["text"].splitlines()[-1].strip() == str(page["number"]), page["number"]


def test_the_outline_names_every_page_of_the_table_of_contents_in_order(pdf, html_pages):
    outline = pdf["outline"]
    titles = [item["title"] for item in outline]
    expected = [_heading(article.find("h1")) for article in html_pages.values()]
    assert titles == ["Title page", "Contents", *expected]
    assert [t for t in titles if re.match(r"\d+\. ", t)] == [f"{n}. {t}" for n, t in CHAPTER_TITLES.items()]
    starts = [item["page"] for item in outline]
    assert starts == sorted(starts) and len(set(starts[1:])) == len(starts) - 1
    # Each chapter's sections are listed under it, in order and numbered within the chapter.
    for item in outline:
        m = re.match(r"(\d+)\. ", item["title"])
        if m:
            numbers = [s.split(" ")[0] for s, _ in item["sections"]]
            assert numbers == [f"{m.group(1)}.{i}." for i in range(1, len(numbers) + 1)], item["title"]
            assert [p for _, p in item["sections"]] == sorted(p for _, p in item["sections"])


def test_the_contents_give_each_chapters_page(pdf):
    # the contents' page numbers are the footer's numbers of the pages the outline points at
    # the contents' pages: from its own to the one before the first entry's
    first, after = pdf["outline"][1]["page"], pdf["outline"][2]["page"]
    lines = [ln for page in pdf["pages"][first:after] for ln in page["plain"].splitlines()]
    for item in pdf["outline"][2:]:
        number = pdf["pages"][item["page"]]["number"]
        line = next(ln for ln in lines if _squash(ln).startswith(_squash(item["title"])[:25]))
        assert line.strip().endswith(f" {number}"), (item["title"], line, number)


def test_each_chapter_starts_on_the_page_its_bookmark_points_at(pdf):
    for item in pdf["outline"][2:]:
        page = pdf["pages"][item["page"]]
        top = _squash(" ".join(page["plain"].splitlines()[:4]))  # a long title wraps
        assert top.startswith(_squash(item["title"])), (item["title"], top[:120])


def _chapter_ranges(pdf):
    """{chapter number: range of its PDF pages}."""
    starts = [(int(m.group(1)), item["page"]) for item in pdf["outline"] if (m := re.match(r"(\d+)\. ", item["title"]))]
    ends = [item["page"] for item in pdf["outline"]] + [len(pdf["pages"])]
    out = {}
    for n, start in starts:
        end = min(e for e in ends if e > start)
        out[n] = range(start, end)
    return out


def test_every_figure_caption_is_in_the_pdf_with_its_figure_on_the_same_page(pdf, html_pages):
    text = _squash(" ".join(p["plain"] for p in pdf["pages"]))
    ranges = _chapter_ranges(pdf)
    captions = 0
    for article in html_pages.values():
        # An unnumbered page's figures (the appendix's "Fig. 1") are found in that page's pages of the PDF.
        title = _heading(article.find("h1"))
        own = [i for i, item in enumerate(pdf["outline"]) if item["title"] == title]
        if own:
            after = [item["page"] for item in pdf["outline"][own[0] + 1:]] + [len(pdf["pages"])]
            own_range = range(pdf["outline"][own[0]]["page"], min(after))
        for figure in article.select("figure[id^=fig-]"):
            caption = figure.find("figcaption")
            label = " ".join(caption.find("span", class_="caption-number").get_text().split())  # "Fig. 3.4"
            start = " ".join([label, *caption.find("span", class_="caption-text").get_text().split()[:2]])
            for link in caption.select("a.headerlink"):
                link.decompose()
            for math in caption.select(".math"):
                math.replace_with("\x00")
            for part in caption.get_text().split("\x00"):
                if len(part.strip()) >= 12:
                    assert _squash(part) in text, (label, part)
            # The figure is kept whole: its image above its caption, on the caption's page, in its chapter.
            number = label.split()[1]
            pages = ranges[int(number.split(".")[0])] if "." in number.rstrip(".") else own_range
            hits = [p for p in pdf["pages"] if start in p["captions"] and p["number"] in pages]
            assert len(hits) == 1, (start, [p["number"] for p in hits])
            top = hits[0]["captions"][start]
            assert any(bottom <= top + 1 for _, bottom in hits[0]["images"]), (label, hits[0]["number"])
            captions += 1
    assert captions == 41  # 24 in chapters 1-6, the verification chapter's one, the drillstring chapter's 5, the
    # assumptions chapter's 2, the rotary control volume's 4, the conclusions' headline figure and the appendix's 4
    # handbook charts


def test_every_labelled_equation_is_typeset_with_its_number_in_its_chapter(pdf, html_pages):
    ranges = _chapter_ranges(pdf)
    found = 0
    for doc, article in html_pages.items():
        m = re.match(r"chapters/0(\d)_", doc)
        for target in article.select("[id^=eq-]"):
            n = target["id"].removeprefix("eq-")
            lines = [line.strip() for i in ranges[int(m.group(1))] for line in pdf["pages"][i]["prose"].splitlines()]
            assert any(line.endswith(f"({n})") and "=" in line for line in lines), f"eq. ({n}) not in the PDF"
            found += 1
    assert found == 25  # the paper's equations 1-25


def test_no_raw_tex_outside_the_code(pdf):
    for page in pdf["pages"]:
        left = [t for t in RAW_TEX if t in page["prose"]]
        assert not left, (page["number"], left)


def test_no_text_runs_past_the_margins(pdf):
    # Every character, code and outputs included, lies inside the printed area: a line that did not wrap would
    # reach past the right margin (Chromium clips it at the page box but keeps its glyphs in the PDF).
    for page in pdf["pages"]:
        assert not page["outside"], (page["number"], page["outside"][:5])
    # The code is left out of the printed report (collapsed in the HTML, hide-input), its outputs are printed.
    assert not any("glue(" in p["text"] or "import matplotlib" in p["text"] for p in pdf["pages"])
    assert sum("Figure summary" in p["text"] for p in pdf["pages"]) >= 5


def test_the_pages_are_printed_at_full_size(pdf):
    # Chromium shrinks a page whose content is wider than the paper: the body text would come out smaller than
    # print.css's 10 pt.
    sizes = sorted(size for page in pdf["pages"][1:] for size in page["sizes"])
    assert sizes and sizes[len(sizes) // 2] == pytest.approx(10.0, abs=0.2)


def test_screenshots_of_a_few_pages_for_review(pdf):
    import shutil

    if not shutil.which("pdftoppm"):
        unavailable("no pdftoppm (apt-get install poppler-utils)")
    shots = sorted((pdf["path"].parent / "pages").glob("page-*.png"))
    assert len(shots) >= 5
    for shot in shots:
        assert shot.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and shot.stat().st_size > 10_000, shot


LAYOUT = """() => {
  const style = s => { const e = document.querySelector(s); return e ? getComputedStyle(e) : null; };
  const display = s => { const c = style(s); return c ? c.display : 'absent'; };
  return {sidebar: display('.bd-sidebar-primary'), contents: display('.bd-sidebar-secondary'),
          header: display('.bd-header'), navigation: display('.prev-next-area'),
          buttons: display('.article-header-buttons'), output: style('div.cell_output pre').whiteSpace,
          code: style('div.cell_input pre').whiteSpace, figure: style('figure').breakInside};
}"""


def test_the_print_stylesheet_lays_a_chapter_out_for_paper(request):
    # The browser's own Print of a chapter (not only make pdf): print.css removes the screen layout.
    path = request.config.getoption("--book-html")
    if path is None:
        pytest.skip("no --book-html given (make test builds the book and passes it)")
    with serve(Path(path)) as base, chromium() as browser:
        page = browser.new_page(viewport={"width": 1280, "height": 900})
        outside = []
        guard_network(page, outside)
        page.goto(base + "chapters/03_piston_motors.html", wait_until="networkidle")
        screen = page.evaluate(LAYOUT)
        page.emulate_media(media="print")
        paper = page.evaluate(LAYOUT)
        page.close()
    assert not outside
    assert screen["sidebar"] != "none" and screen["header"] != "none"  # the screen layout has them
    for part in ("sidebar", "contents", "header", "navigation", "buttons"):
        assert paper[part] in ("none", "absent"), (part, paper[part])
    assert paper["output"] == paper["code"] == "pre-wrap"
    assert paper["figure"] == "avoid"
