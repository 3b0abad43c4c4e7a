"""Honest links: no link of the built book points at a repository or a host that the configuration does not name.
With no repository address (``repository.url`` in _config.yml, or PMCALC_REPOSITORY_URL at the build) there is no
launch button (Binder, Colab) and no link to any repository; the only outside links are the bibliography's DOIs."""

import os
import re
from pathlib import Path
from urllib.parse import urlsplit

import yaml

ROOT = Path(__file__).resolve().parents[2]
# The launch services and repository hosts a book theme may link: any link to one must be configured.
LAUNCH_AND_REPOSITORY_HOSTS = {"github.com", "gitlab.com", "bitbucket.org", "mybinder.org",
                               "colab.research.google.com", "deepnote.com", "hub.jupyter.org"}


def _configured() -> list[str]:
    """The addresses the configuration names for links out: the repository and, with it, the launch services."""
    config = yaml.safe_load((ROOT / "_config.yml").read_text(encoding="utf-8"))
    repository = os.environ.get("PMCALC_REPOSITORY_URL") or config["repository"].get("url") or ""
    if not repository:
        return []
    launch = config.get("launch_buttons", {})
    services = [launch.get(k) for k in ("binderhub_url", "colab_url", "jupyterhub_url") if launch.get(k)]
    return [repository.rstrip("/"), *(s.rstrip("/") for s in services)]


def _dois() -> set[str]:
    bib = (ROOT / "references.bib").read_text(encoding="utf-8")
    return {d.lower() for d in re.findall(r"doi\s*=\s*[{\"]([^}\"]+)", bib, re.I)}


def _outside_links(book_html: Path) -> dict[str, set[str]]:
    found: dict[str, set[str]] = {}
    for page in book_html.rglob("*.html"):
        if page.relative_to(book_html).as_posix().startswith("mathjax/"):
            continue
        text = page.read_text(encoding="utf-8")
        for url in re.findall(r"""(?:href|src|action|data-url)\s*=\s*["']([a-z][a-z0-9+.-]*:[^"']*)""", text, re.I):
            if urlsplit(url).scheme in ("http", "https") and urlsplit(url).hostname not in ("127.0.0.1", "localhost"):
                found.setdefault(url, set()).add(page.relative_to(book_html).as_posix())
    return found


def test_no_link_leaves_for_a_host_the_configuration_does_not_name(book_html):
    configured, dois = _configured(), _dois()
    bad = {}
    for url, pages in _outside_links(book_html).items():
        parts = urlsplit(url)
        if parts.hostname in ("doi.org", "dx.doi.org") and parts.path.lstrip("/").lower() in dois:
            continue  # a source of the bibliography
        if any(url == c or url.startswith(c + "/") or url.startswith(c + "?") for c in configured):
            continue
        if configured and parts.hostname in LAUNCH_AND_REPOSITORY_HOSTS:
            # A launch link names the repository in its path (mybinder.org/v2/gh/<owner>/<name>/...).
            owner_name = "/".join(urlsplit(configured[0]).path.strip("/").split("/")[:2])
            if owner_name and owner_name in url and any(url.startswith(c) for c in configured[1:]):
                continue
        bad[url] = sorted(pages)
    assert not bad


def test_without_a_repository_no_launch_button_and_no_repository_link(book_html):
    if _configured():
        return  # built for a configured repository: the test above checks its links
    for page in book_html.rglob("*.html"):
        text = page.read_text(encoding="utf-8")
        assert "Launch on" not in text and "launch-buttons" not in text, page
        hosts = {urlsplit(u).hostname for u in re.findall(r"""https?://[^"'\s<>)]+""", text)}
        assert not hosts & LAUNCH_AND_REPOSITORY_HOSTS, (page, hosts & LAUNCH_AND_REPOSITORY_HOSTS)
    chapter = (book_html / "chapters" / "03_piston_motors.html").read_text(encoding="utf-8")
    assert "dropdown-download-buttons" in chapter or "btn-download" in chapter  # the header buttons are still there


def test_the_front_page_says_how_to_run_the_explorers_locally(book_html):
    text = re.sub(r"<[^>]+>", "", (book_html / "intro.html").read_text(encoding="utf-8"))
    assert "make lab" in text and "no launch button" in text
