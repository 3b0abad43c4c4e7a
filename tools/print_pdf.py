"""Print the built HTML report to one PDF.

``python tools/print_pdf.py [_build/html] [_build/pdf/piston-motor-report.pdf]`` (``make pdf``).

Every page of the table of contents (``_toc.yml``), in order, is taken from the built HTML (its article: no sidebars,
header or navigation), joined into one document that keeps the book's chapter, section, figure and equation numbers,
and printed by the headless Chromium the browser tests use (Debian's ``chromium``, driven by Playwright's
``page.pdf``) with the report's print stylesheet (``_static/print.css``) and page numbers in the footer. Math is
typeset by the book's vendored MathJax; the pages are served from 127.0.0.1 and any request leaving it is refused
(and fails the print). A title page (the report's title, the paper it reproduces, the build date and the commit) goes
in front (pypdf joins the two); the PDF's outline (bookmarks) is Chromium's, from the headings: the chapters, then
their sections. ``pdftoppm`` (Debian's poppler-utils), where installed, renders a few pages to
``<pdf folder>/pages/`` for review.
"""

from __future__ import annotations

import datetime as dt
import html
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from urllib.parse import urljoin, urlsplit

import yaml
from bs4 import BeautifulSoup
from pypdf import PdfReader, PdfWriter
from serving import serve  # tools/serving.py, beside this script

ROOT = Path(__file__).resolve().parents[1]
CHROMIUM = os.environ.get("PMCALC_CHROMIUM", "/usr/bin/chromium")
# As in tests/browsing.py: as root and on a closed network, no sandbox and no background connections.
ARGS = ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
        "--disable-background-networking", "--disable-component-update", "--disable-sync",
        "--disable-default-apps", "--disable-extensions"]
MARGIN = {"top": "16mm", "bottom": "18mm", "left": "16mm", "right": "16mm"}
FOOTER = ('<div style="width:100%; font-size:8pt; color:#555; text-align:center; font-family:sans-serif;">'
          '<span class="pageNumber"></span></div>')


#: Pages of the book that are for the screen alone: the downloads (links to files) are not printed.
SCREEN_ONLY = ("downloads",)


def toc_pages(toc_file: Path = ROOT / "_toc.yml") -> list[str]:
    """The documents of the table of contents in reading order (without suffix): the root, then each part's."""
    toc = yaml.safe_load(toc_file.read_text(encoding="utf-8"))
    pages = [toc["root"]]

    def walk(entries):
        for entry in entries or []:
            if "file" in entry:
                pages.append(entry["file"])
            walk(entry.get("sections"))

    for part in toc.get("parts", []):
        walk(part.get("chapters"))
    walk(toc.get("chapters"))
    return pages


def _key(doc: str) -> str:
    return re.sub(r"[^\w-]", "-", doc)


def _heading(tag) -> str:
    tag = BeautifulSoup(str(tag), "html.parser")
    for link in tag.select("a.headerlink"):
        link.decompose()
    return " ".join(tag.get_text(" ").split())


def combine(book_html: Path, docs: list[str], site: str = "/html/", pages: dict | None = None) -> tuple[str, list]:
    """One HTML document of the articles of ``docs``, resources addressed from the site root ``site``, every id
    made unique (``<doc>--<id>``) and every link between the pages turned into a link inside the document; a
    linked table of contents in front, with each entry's page number where ``pages`` (anchor -> number) gives it.
    Returns it and the outline: [(title, anchor, [(section, anchor), ...])]."""
    first = BeautifulSoup((book_html / f"{docs[0]}.html").read_text(encoding="utf-8"), "html.parser")
    head = first.head
    # Keep the stylesheets and MathJax (its configuration and the vendored script); the theme's scripts only
    # drive the screen layout that print.css removes.
    for script in head.find_all("script"):
        text = script.string or ""
        src = script.get("src", "")
        if not ("mathjax" in src.lower() or "MathJax" in text):
            script.decompose()
    for tag in head.find_all(["link", "script"]):
        for attr in ("href", "src"):
            if tag.get(attr) and not urlsplit(tag[attr]).scheme:
                tag[attr] = urljoin(site + docs[0] + ".html", tag[attr])
    print_css = head.find("link", href=re.compile(r"print\.css"))
    if print_css is not None:
        print_css["media"] = "all"  # the print rules, also while the page is laid out for printing
    known = set(docs)
    sections = []
    outline = []
    for doc in docs:
        soup = BeautifulSoup((book_html / f"{doc}.html").read_text(encoding="utf-8"), "html.parser")
        article = soup.find("article", class_="bd-article")
        if article is None:
            raise SystemExit(f"{doc}.html has no article: is {book_html} a built Jupyter Book?")
        base = site + doc + ".html"
        for tag in article.find_all(id=True):
            tag["id"] = f"{_key(doc)}--{tag['id']}"
        for tag in article.find_all(["img", "source"], src=True):
            if not urlsplit(tag["src"]).scheme:
                tag["src"] = urljoin(base, tag["src"])
        for a in article.find_all("a", href=True):
            href = a["href"]
            if urlsplit(href).scheme:
                continue  # an external link stays as it is
            target = urljoin(base, href)
            path, _, anchor = target.partition("#")
            page = path[len(site):].removesuffix(".html") if path.startswith(site) else None
            if page in known:
                a["href"] = f"#{_key(page)}--{anchor}" if anchor else f"#{_key(page)}"
            else:
                a["href"] = target
        h1 = article.find("h1")
        subs = []
        for h2 in article.find_all("h2"):
            section = h2.find_parent("section", id=True)
            if section is not None:
                subs.append((_heading(h2), section["id"]))
        outline.append((_heading(h1) if h1 else doc, _key(doc), subs))
        sections.append(f'<section class="pmcalc-print-page" id="{_key(doc)}">{article.decode_contents()}</section>')
    # The contents: each page of the table of contents and its sections, linked (so that each is a destination of
    # the PDF, which the outline points at).
    def number(anchor):
        n = (pages or {}).get(anchor)
        return f'<span class="pmcalc-page">{n}</span>' if n is not None else ""

    items = []
    for title, anchor, subs in outline:
        inner = "".join(f'<li><a href="#{a}">{html.escape(t)}</a>{number(a)}</li>' for t, a in subs)
        items.append(f'<li><a href="#{anchor}">{html.escape(title)}</a>{number(anchor)}'
                     f'{f"<ul>{inner}</ul>" if inner else ""}</li>')
    contents = (f'<section class="pmcalc-print-page pmcalc-print-contents" id="pmcalc-contents">'
                f'<p class="pmcalc-print-contents-title">Contents</p>'
                f'<ul>{"".join(items)}</ul></section>')
    document = (f'<!DOCTYPE html><html lang="en"><head>{head.decode_contents()}</head>'
                f'<body class="pmcalc-print"><main class="bd-main"><div class="bd-content"><article class="bd-article">'
                f'{contents}{"".join(sections)}</article></div></main></body></html>')
    return document, [("Contents", "pmcalc-contents", []), *outline]


def _reference(bib: Path = ROOT / "references.bib", key: str = "raymond_part1") -> str:
    """The paper the report reproduces, from references.bib: authors, title, institution or journal, year."""
    text = bib.read_text(encoding="utf-8")
    m = re.search(r"@\w+\{" + re.escape(key) + r",(.*?)\n\}", text, re.S)
    if not m:
        return "Raymond, Development of a Downhole Piston Motor Power Section for Improved Directional Drilling, Part I"
    fields = dict(re.findall(r"(\w+)\s*=\s*[{\"](.*?)[}\"],?\s*\n", m.group(1) + "\n", re.S))
    clean = {k: re.sub(r"[{}]", "", " ".join(v.split())).replace("\\&", "&amp;").replace("--", "\u2013")
             for k, v in fields.items()}
    parts = [clean.get("author", ""), f"<i>{clean.get('title', '')}</i>",
             clean.get("institution") or clean.get("journal") or clean.get("publisher", ""),
             clean.get("number", ""), clean.get("year", "")]
    return ", ".join(p for p in parts if p)


def _commit() -> str:
    try:
        out = subprocess.run(["git", "-C", str(ROOT), "describe", "--always", "--dirty", "--abbrev=12"],
                             capture_output=True, text=True, check=True)
        return out.stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "unknown (not a git checkout)"


def title_page(site: str = "/html/") -> str:
    config = yaml.safe_load((ROOT / "_config.yml").read_text(encoding="utf-8"))
    built = dt.datetime.now(dt.UTC).strftime("%Y-%m-%d %H:%M UTC")
    return f"""<!DOCTYPE html><html lang="en"><head><meta charset="utf-8"><title>{html.escape(config['title'])}</title>
<style>
  body {{ font-family: sans-serif; margin: 0; }}
  .title {{ height: 240mm; display: flex; flex-direction: column; justify-content: center; padding: 0 10mm; }}
  h1 {{ font-size: 30pt; margin: 0 0 10mm; }}
  .paper {{ font-size: 13pt; line-height: 1.5; margin-bottom: 20mm; }}
  .meta {{ font-size: 10pt; color: #333; line-height: 1.7; }}
</style></head><body><div class="title">
<h1>{html.escape(config['title'])}</h1>
<div class="paper">An executable engineering report that reproduces, checks and extends<br>{_reference()}</div>
<div class="meta">{html.escape(config.get('author', ''))}<br>Built {built} from commit
<code>{html.escape(_commit())}</code><br>Printed from the HTML report by headless Chromium (<code>make pdf</code>)</div>
</div></body></html>"""


READY = """async () => {
  if (window.MathJax && MathJax.startup) { await MathJax.startup.promise; }
  await document.fonts.ready;
  await Promise.all([...document.images].map(img => img.complete ? null :
      new Promise(done => { img.onload = img.onerror = done; })));
  const untypeset = [...document.querySelectorAll('.math')].filter(
      m => !m.querySelector('mjx-container') || m.querySelector('mjx-merror')).length;
  const broken = [...document.images].filter(img => !img.naturalWidth).map(img => img.src.slice(0, 120));
  return {untypeset, broken, maths: document.querySelectorAll('mjx-container').length};
}"""


def body_pages(body: Path, anchors: list[str]) -> dict:
    """The page number (the footer's: 1 on the body's first page) of each anchor in a printed body."""
    reader = PdfReader(str(body))
    dests = reader.named_destinations
    out = {}
    for anchor in anchors:
        if anchor == "pmcalc-contents":
            out[anchor] = 1
        elif "/" + anchor in dests:
            out[anchor] = reader.get_destination_page_number(dests["/" + anchor]) + 1
    return out


def print_pdf(book_html: Path, out: Path) -> dict:
    """Print the report to ``out``; returns what the print found (pages, seconds, formulas typeset)."""
    from playwright.sync_api import sync_playwright

    if not (os.path.isfile(CHROMIUM) or shutil.which(CHROMIUM)):
        raise SystemExit(f"no Chromium at {CHROMIUM}: apt-get install chromium")
    start = time.perf_counter()
    docs = [d for d in toc_pages() if d not in SCREEN_ONLY]
    out.parent.mkdir(parents=True, exist_ok=True)
    # Served from the build folder, the combined document beside the HTML (so its addresses resolve as the book's).
    work = Path(tempfile.mkdtemp(prefix=".print-", dir=book_html.parent))
    try:
        document, outline = combine(book_html, docs, site=f"/{book_html.name}/")
        (work / "report.html").write_text(document, encoding="utf-8")
        anchors = [a for _, anchor, subs in outline for a in (anchor, *(x for _, x in subs))]
        (work / "title.html").write_text(title_page(), encoding="utf-8")
        outside: list[str] = []
        errors: list[str] = []
        with serve(book_html.parent) as base, sync_playwright() as pw:
            browser = pw.chromium.launch(executable_path=CHROMIUM, args=ARGS, headless=True)
            try:
                page = browser.new_page()

                def route(r):
                    parts = urlsplit(r.request.url)
                    if parts.scheme in ("data", "blob", "about") or parts.hostname == "127.0.0.1":
                        r.continue_()
                    else:
                        outside.append(r.request.url)
                        r.abort()

                page.route("**/*", route)
                page.on("pageerror", lambda e: errors.append(str(e)))
                page.on("response", lambda r: r.status >= 400 and errors.append(f"HTTP {r.status} {r.url}"))
                rel = work.relative_to(book_html.parent).as_posix()
                page.goto(f"{base}/{rel}/title.html", wait_until="networkidle")
                page.pdf(path=str(work / "title.pdf"), format="A4", print_background=True, margin=MARGIN)
                page.emulate_media(media="print")

                def body_pdf():
                    page.goto(f"{base}/{rel}/report.html", wait_until="networkidle", timeout=120_000)
                    ready = page.evaluate(READY)
                    if ready["untypeset"] or ready["broken"]:
                        raise SystemExit(f"the print is not ready: {ready}")
                    page.pdf(path=str(work / "body.pdf"), format="A4", print_background=True, margin=MARGIN,
                             display_header_footer=True, header_template="<span></span>", footer_template=FOOTER,
                             tagged=True, prefer_css_page_size=False)
                    return ready, body_pages(work / "body.pdf", anchors)

                # The contents' page numbers: printed once to find where each entry falls, then again with them
                # (the numbers take no extra lines, so the pages stay where they fell; checked, else once more).
                state, numbers = body_pdf()
                for _ in range(2):
                    document, _ = combine(book_html, docs, site=f"/{book_html.name}/", pages=numbers)
                    (work / "report.html").write_text(document, encoding="utf-8")
                    state, again = body_pdf()
                    if again == numbers:
                        break
                    numbers = again
                else:
                    raise SystemExit("the contents' page numbers do not settle")
            finally:
                browser.close()
        if outside or errors:
            raise SystemExit(f"the print requested outside 127.0.0.1 {outside[:5]} or failed: {errors[:5]}")
        writer = PdfWriter()
        writer.append(str(work / "title.pdf"), import_outline=False)
        title_pages = len(writer.pages)
        body = PdfReader(str(work / "body.pdf"))
        writer.append(body, import_outline=False)
        # The outline (bookmarks): each page of the table of contents, then its sections, at the destinations
        # Chromium made for the contents' links.
        dests = body.named_destinations

        def page_of(anchor):
            if anchor == "pmcalc-contents":
                return title_pages  # the first page of the body
            dest = dests.get("/" + anchor)
            if dest is None:
                raise SystemExit(f"no destination {anchor!r} in the printed body")
            return title_pages + body.get_destination_page_number(dest)

        writer.add_outline_item(title="Title page", page_number=0)
        for title, anchor, subs in outline:
            parent = writer.add_outline_item(title=title, page_number=page_of(anchor))
            for sub, sub_anchor in subs:
                writer.add_outline_item(title=sub, page_number=page_of(sub_anchor), parent=parent)
        writer.page_mode = "/UseOutlines"
        writer.set_page_label(0, title_pages - 1, style="/r")
        writer.set_page_label(title_pages, len(writer.pages) - 1, style="/D", start=1)
        config = yaml.safe_load((ROOT / "_config.yml").read_text(encoding="utf-8"))
        writer.add_metadata({"/Title": config["title"], "/Author": config.get("author", ""),
                             "/Subject": "Raymond, Development of a Downhole Piston Motor Power Section for Improved "
                                         "Directional Drilling, Part I: the executable report",
                             "/Creator": "pmcalc tools/print_pdf.py (Chromium, pypdf)"})
        with out.open("wb") as fh:
            writer.write(fh)
        pages = len(PdfReader(str(out)).pages)
    finally:
        shutil.rmtree(work, ignore_errors=True)
    return {"pages": pages, "seconds": time.perf_counter() - start, "formulas": state["maths"],
            "title_pages": title_pages}


def review_pages(pdf: Path, count: int) -> list[int]:
    """A few pages to look at: the title, the first body page, some spread through the report, the last."""
    picks = {1, 2, 3, count}
    picks.update(round(count * f) for f in (0.2, 0.4, 0.6, 0.8))
    return sorted(p for p in picks if 1 <= p <= count)


def screenshots(pdf: Path, count: int) -> list[Path]:
    """PNGs of a few pages by pdftoppm (poppler-utils) in ``<pdf folder>/pages/``."""
    folder = pdf.parent / "pages"
    shutil.rmtree(folder, ignore_errors=True)
    folder.mkdir(parents=True)
    if not shutil.which("pdftoppm"):
        print("pdftoppm not found (apt-get install poppler-utils): no page screenshots", file=sys.stderr)
        return []
    made = []
    for number in review_pages(pdf, count):
        stem = folder / f"page-{number:03d}"
        subprocess.run(["pdftoppm", "-png", "-r", "70", "-f", str(number), "-l", str(number), "-singlefile",
                        str(pdf), str(stem)], check=True)
        made.append(stem.with_suffix(".png"))
    return made


def main(argv: list[str]) -> int:
    book_html = Path(argv[0] if argv else ROOT / "_build" / "html").resolve()
    out = Path(argv[1] if len(argv) > 1 else ROOT / "_build" / "pdf" / "piston-motor-report.pdf").resolve()
    if not (book_html / "index.html").is_file():
        raise SystemExit(f"{book_html} has no built report: run make book")
    found = print_pdf(book_html, out)
    shots = screenshots(out, found["pages"])
    print(f"wrote {out} ({found['pages']} pages, {found['formulas']} formulas) in {found['seconds']:.1f} s; "
          f"{len(shots)} page screenshots in {out.parent / 'pages'}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
