"""Headless Chromium for the browser tests: Debian's `chromium` driven by Playwright's Python package.

The one system package these tests need is Chromium (`apt-get install chromium`; `.ci/run` installs it).
Where it is missing the tests skip and say so, except when `PMCALC_REQUIRE_BROWSER=1` (set by `.ci/run`):
then a missing browser is a failure, so CI cannot go green by skipping them.
"""

import os
import shutil
import sys
from contextlib import contextmanager
from pathlib import Path
from urllib.parse import urlsplit

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tools"))
from serving import serve as _serve  # noqa: E402  (tools/serving.py: the PDF printer serves the book the same way)

CHROMIUM = os.environ.get("PMCALC_CHROMIUM", "/usr/bin/chromium")
# As root and on a closed network: no sandbox, and none of Chromium's own background connections
# (they would be refused here, and they are requests that leave localhost).
ARGS = ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
        "--disable-background-networking", "--disable-component-update", "--disable-sync",
        "--disable-default-apps", "--disable-extensions"]


def unavailable(reason: str):
    message = (f"{reason}: the browser tests need Debian's chromium at {CHROMIUM} "
               "(apt-get install chromium) and Playwright (in requirements.txt)")
    if os.environ.get("PMCALC_REQUIRE_BROWSER") == "1":
        pytest.fail(message)
    pytest.skip(message)


@contextmanager
def chromium():
    """A launched headless Chromium (a Playwright Browser)."""
    try:
        from playwright.sync_api import sync_playwright
    except ImportError:
        unavailable("playwright is not installed")
    if not (os.path.isfile(CHROMIUM) or shutil.which(CHROMIUM)):
        unavailable(f"no Chromium at {CHROMIUM}")
    with sync_playwright() as pw:
        browser = pw.chromium.launch(executable_path=CHROMIUM, args=ARGS, headless=True)
        try:
            yield browser
        finally:
            browser.close()


@contextmanager
def serve(directory):
    """Serve a folder on 127.0.0.1 (a free port) in a thread; yields the base URL, with its final slash."""
    with _serve(directory) as base:
        yield base + "/"


def is_local(url: str) -> bool:
    parts = urlsplit(url)
    return parts.scheme in ("data", "blob", "about") or parts.hostname in ("127.0.0.1", "localhost")


def guard_network(page, outside: list):
    """Abort, and record, every request of the page that would leave localhost."""
    def route(r):
        if is_local(r.request.url):
            r.continue_()
        else:
            outside.append(r.request.url)
            r.abort()
    page.route("**/*", route)
