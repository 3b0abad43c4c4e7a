import os

import matplotlib
import pytest
from hypothesis import settings

matplotlib.use("Agg")
# Derandomized: CI must not turn red on a new random draw; widen max_examples to explore.
settings.register_profile("ci", max_examples=60, deadline=None, derandomize=True, database=None)
settings.register_profile("explore", max_examples=2000, deadline=None)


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

# The fuzz tests' long run (`make fuzz`): many examples, no deadline, still derandomized so a failure reproduces.
settings.register_profile("long", max_examples=1000, deadline=None, derandomize=True, database=None)
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "ci"))


def pytest_terminal_summary(terminalreporter):
    """The fuzz run's closing note: the public callables covered and excluded, and the examples tried."""
    import sys

    fuzz = next((m for m in list(sys.modules.values()) if getattr(m, "FUZZ_TALLY", None) is not None
                 and hasattr(m, "EXCLUDED")), None)
    if fuzz is None or not fuzz.FUZZ_TALLY:
        return
    report = os.environ.get("PMCALC_FUZZ_REPORT")  # tools/reliability_study.py reads the run's counts from here
    if report:
        import json

        stats = terminalreporter.stats
        with open(report, "w") as f:
            json.dump({"profile": os.environ.get("HYPOTHESIS_PROFILE", "ci"),
                       "max_examples": settings.default.max_examples, "covered": sorted(fuzz.COVERED),
                       "excluded": len(fuzz.EXCLUDED), "examples": dict(sorted(fuzz.FUZZ_TALLY.items())),
                       "passed": len(stats.get("passed", [])), "failed": len(stats.get("failed", []))}, f, indent=1)
    terminalreporter.write_sep("-", "fuzz")
    terminalreporter.write_line(
        f"fuzz ({settings.default.max_examples} examples per test at most, profile "
        f"{os.environ.get('HYPOTHESIS_PROFILE', 'ci')}): {len(fuzz.COVERED)} public callables covered, "
        f"{len(fuzz.EXCLUDED)} excluded with a reason, {sum(fuzz.FUZZ_TALLY.values())} examples tried "
        f"over {len(fuzz.FUZZ_TALLY)} tests")
