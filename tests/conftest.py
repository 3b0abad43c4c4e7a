import os

import matplotlib
import pytest
from hypothesis import settings

matplotlib.use("Agg")
# Derandomized: CI must not turn red on a new random draw; widen max_examples to explore.
settings.register_profile("ci", max_examples=60, deadline=None, derandomize=True, database=None)
settings.register_profile("explore", max_examples=2000, deadline=None)
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "ci"))


def pytest_addoption(parser):
    parser.addoption("--book-html", default=None,
                     help="built HTML report to check (make test passes _build/html)")
    parser.addoption("--book-pdf", default=None,
                     help="printed PDF report to check (make test passes _build/pdf/piston-motor-report.pdf)")


@pytest.fixture
def book_html(request):
    from pathlib import Path

    path = request.config.getoption("--book-html")
    if path is None:
        pytest.skip("no --book-html given (make test builds the book and passes it)")
    path = Path(path)
    assert (path / "index.html").is_file(), f"{path} has no built report: run make book"
    return path
