"""Every page of the built report in a real headless Chromium, as a reader opens it: no console error,
every figure decoded, every formula typeset by MathJax, every reference landing on its target, no cell
error shown, a working search, and nothing requested from outside localhost. A screenshot of each page is
saved under _build/screenshots/ (a test artefact)."""

from pathlib import Path

import pytest
from browsing import chromium, guard_network, serve

# Text left on the page by a formula MathJax did not typeset.
RAW_TEX = ("$$", "\\(", "\\)", "\\[", "\\]", "\\begin{", "\\frac", "\\tag{")

# Collected in the page, after MathJax has finished: what the assertions look at.
INSPECT = """async () => {
  if (window.MathJax && MathJax.startup) { await MathJax.startup.promise; }
  const images = [...document.querySelectorAll('main img')].map(img => ({
    src: img.getAttribute('src'), complete: img.complete,
    width: img.naturalWidth, height: img.naturalHeight}));
  const maths = [...document.querySelectorAll('main .math')];
  // Not typeset, or typeset as an error (MathJax renders a formula it cannot parse as mjx-merror).
  const untypeset = maths.filter(m => !m.querySelector('mjx-container') || m.querySelector('mjx-merror'))
    .map(m => m.textContent.slice(0, 80));
  const figures = document.querySelectorAll('main figure img').length;
  const prose = document.querySelector('main').cloneNode(true);
  prose.querySelectorAll('pre, code, script, style, mjx-container, .highlight').forEach(e => e.remove());
  const links = [...document.querySelectorAll('main a.reference.internal[href]')].map(a => a.href);
  const ids = [...document.querySelectorAll('[id]')].map(e => e.id);
  const errors = [...document.querySelectorAll('main .output.traceback, main .output.error, main .stderr')]
    .map(e => e.textContent.slice(0, 200));
  // code a reader sees without a click (hide-input cells keep theirs in a collapsed toggle)
  const code = [...document.querySelectorAll('main .cell_input')]
    .filter(e => !e.closest('details:not([open])') && e.offsetHeight > 0).length;
  const downloads = [...document.querySelectorAll('main a.pmcalc-download[href], #pmcalc-downloads a[href]')]
    .map(a => a.href);
  const tables = [...document.querySelectorAll('main table')].map(t => t.innerText.slice(0, 2000));
  return {images, figures, maths: maths.length, untypeset, prose: prose.innerText, links, ids, errors,
          title: document.title, code, downloads, tables};
}"""


def pages(book_html: Path) -> list[str]:
    skip = ("_", "mathjax/")
    return sorted(p.relative_to(book_html).as_posix() for p in book_html.rglob("*.html")
                  if not p.relative_to(book_html).as_posix().startswith(skip))


@pytest.fixture(scope="module")
def site(request):
    """Every page opened once in Chromium: {page: what INSPECT found, its console errors and outside requests}."""
    path = request.config.getoption("--book-html")
    if path is None:
        pytest.skip("no --book-html given (make test builds the book and passes it)")
    book_html = Path(path)
    shots = book_html.parent / "screenshots"
    shots.mkdir(exist_ok=True)
    found = {}
    with serve(book_html) as base, chromium() as browser:
        for name in pages(book_html):
            page = browser.new_page(viewport={"width": 1280, "height": 900})
            console, outside = [], []
            page.on("console", lambda m, c=console: m.type == "error" and c.append(m.text))
            page.on("pageerror", lambda e, c=console: c.append(f"uncaught: {e}"))
            page.on("response", lambda r, c=console: r.status >= 400 and c.append(f"HTTP {r.status} {r.url}"))
            guard_network(page, outside)
            if 'http-equiv="Refresh"' in (book_html / name).read_text(encoding="utf-8"):
                # The site root only redirects (to the front page): check that it lands there.
                page.goto(base + name)
                page.wait_for_url("**/intro.html", timeout=15_000)
                found[name] = {"redirect": page.url, "console": console, "outside": outside}
                page.close()
                continue
            page.goto(base + name, wait_until="networkidle")
            record = page.evaluate(INSPECT)
            page.screenshot(path=str(shots / (name.replace("/", "_")[:-5] + ".png")), full_page=True)
            record.update(console=console, outside=outside, url=base + name)
            if name == "search.html":
                page.goto(base + "search.html?q=harmonic", wait_until="networkidle")
                # Sphinx adds the hits one by one and then writes its summary: wait for the summary.
                page.wait_for_function("() => (document.querySelector('#search-results p.search-summary') || "
                                       "{innerText: ''}).innerText.includes('Search finished')", timeout=30_000)
                record["hits"] = page.eval_on_selector_all(
                    "#search-results ul.search li a", "els => els.map(a => a.getAttribute('href'))")
                page.screenshot(path=str(shots / "search_harmonic.png"), full_page=True)
            found[name] = record
            page.close()
    return {"base": base, "pages": found, "shots": shots}


def test_every_page_is_visited(site, book_html):
    names = set(site["pages"])
    assert {"intro.html", "search.html", "chapters/04_control_volume.html"} <= names
    assert len(names) == len(pages(book_html)) >= 12


def _each(site):
    """The pages that show content (not the redirect of the site root)."""
    return [(name, r) for name, r in site["pages"].items() if "redirect" not in r]


def test_the_site_root_redirects_to_the_front_page(site):
    assert site["pages"]["index.html"]["redirect"].endswith("/intro.html")


def test_no_console_errors(site):
    bad = {name: r["console"] for name, r in site["pages"].items() if r["console"]}
    assert not bad


def test_nothing_requested_outside_localhost(site):
    bad = {name: r["outside"] for name, r in site["pages"].items() if r["outside"]}
    assert not bad


def test_every_figure_image_is_present_and_decoded(site):
    total = 0
    for name, r in _each(site):
        for img in r["images"]:
            assert img["complete"] and img["width"] > 0 and img["height"] > 0, (name, img)
        total += len(r["images"])
    # The 41 captioned figures of the chapters (1 + 3 + 11 + 4 + 5 + 5 + 2 + 4, the verification chapter's gap
    # regimes, the conclusions' headline figure and the appendix's 4 handbook charts).
    assert sum(r["figures"] for _, r in _each(site)) == 41
    assert total >= 41


def test_mathjax_typeset_every_formula(site):
    for name, r in _each(site):
        assert not r["untypeset"], (name, r["untypeset"][:3])
        left = [t for t in RAW_TEX if t in r["prose"]]
        assert not left, (name, left)
    # The chapters with the paper's equations have formulas to typeset at all.
    for name in ("chapters/01_requirements.html", "chapters/03_piston_motors.html",
                 "chapters/04_control_volume.html"):
        assert site["pages"][name]["maths"] >= 4, name


def test_every_internal_reference_lands_on_its_target(site):
    base = site["base"]
    ids = {name: set(r["ids"]) for name, r in _each(site)}
    checked, targets = 0, set()
    for name, r in _each(site):
        for href in r["links"]:
            assert href.startswith(base), href
            target, _, anchor = href[len(base):].partition("#")
            target = target or name
            assert target in ids, (name, href)
            if anchor:
                assert anchor in ids[target], (name, href)
                checked += 1
                targets.add(anchor)
    assert checked >= 100, checked  # the equation, figure and section references
    # Among them: every captioned figure (36) and the paper's equations the prose cites (18 of 25).
    assert len({t for t in targets if t.startswith("fig-")}) >= 36
    assert len({t for t in targets if t.startswith("eq-")}) >= 18


def test_no_cell_error_or_traceback_shown(site):
    for name, r in _each(site):
        assert not r["errors"], (name, r["errors"])
        assert "Traceback (most recent call last)" not in r["prose"], name


def test_search_finds_harmonic(site):
    hits = site["pages"]["search.html"]["hits"]
    assert any("06_rotary_module" in h for h in hits), hits
    assert any("03_piston_motors" in h for h in hits), hits


def test_a_screenshot_of_every_page(site):
    for name, _ in _each(site):
        shot = site["shots"] / (name.replace("/", "_")[:-5] + ".png")
        assert shot.is_file() and shot.stat().st_size > 10_000, shot


def test_code_is_collapsed_for_the_reader(site):
    shown = {name: r["code"] for name, r in _each(site) if r["code"]}
    assert not shown, f"code cells shown without a click: {shown}"


def test_no_test_harness_comment_is_visible(site):
    bad = [name for name, r in _each(site) if "NBVAL_" in r["prose"]]  # a test harness's cell comment
    assert not bad, bad


def test_the_landing_page_lists_the_chapters_and_the_verdicts(site):
    intro = site["pages"]["intro.html"]
    # the ten chapters, in order (the numbers are the ordered list's)
    titles = ["Drill motor requirements", "The reference PDM", "Piston motors", "The control-volume model",
              "Verification of the control-volume model", "The rotary piston module", "The motor on a drillstring",
              "What the assumptions decide", "The rotary module with losses", "Conclusions"]
    at = [intro["prose"].find(t) for t in titles]
    assert -1 not in at and at == sorted(at), dict(zip(titles, at, strict=True))
    assert any("Confirmed" in t and "claim" in t.lower() for t in intro["tables"]), "no verdict table"
    assert any(link.endswith("downloads.html") for link in intro["links"])


def test_the_downloads_resolve(site, book_html):
    links = {link for _, r in _each(site) for link in r["downloads"]}
    assert sum("/figures/" in x for x in links) >= 41 and any("/tables/" in x for x in links)
    base = site["base"]
    missing = [x for x in links if not (book_html / x[len(base):].split("#")[0]).is_file()]
    assert not missing, missing[:5]
