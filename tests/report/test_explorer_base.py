"""The explorers' figure machinery: limits with hysteresis, blitting that draws what a full redraw draws,
the PNG the page shows, and the static snapshot the book shows."""

import io

import numpy as np
import pytest
from matplotlib.figure import Figure
from PIL import Image

from pmcalc.report.explorers.base import fit_limits, nice_step
from pmcalc.report.explorers.cam import CamExplorer
from pmcalc.report.explorers.rotary import RotaryExplorer


def pixels(png: bytes) -> np.ndarray:
    return np.asarray(Image.open(io.BytesIO(png)).convert("RGB"), dtype=int)


@pytest.mark.parametrize(("span", "step"), [(1.0, 0.1), (7.0, 1.0), (13.0, 2.0), (40.0, 5.0), (0.03, 0.005)])
def test_nice_step(span, step):
    assert nice_step(span) == pytest.approx(step)


def test_fit_limits_edges():
    ax = Figure().add_subplot()
    assert fit_limits(ax, 0.0, 10.0) and ax.get_ylim()[0] == 0.0  # data from zero: no negative axis
    assert fit_limits(ax, 1000.0, 1000.0)  # flat data: a span of 0.1 % of the level, not of rounding noise
    lo, hi = ax.get_ylim()
    assert lo < 1000.0 < hi and hi - lo >= 0.5  # was 8e-13 wide
    assert fit_limits(ax, 5.0, -5.0) and ax.get_ylim()[0] < -5.0 < 5.0 < ax.get_ylim()[1]  # order does not matter


def test_fit_limits_hysteresis():
    ax = Figure().add_subplot()
    assert fit_limits(ax, 10.0, 20.0)
    lo, hi = ax.get_ylim()
    assert lo <= 10 - 0.3 * 10 + 1e-9 and hi >= 20 + 3 - 1e-9  # padded by 30 % of the span
    assert not fit_limits(ax, 11.0, 21.0)  # a small move stays inside: no redraw
    assert ax.get_ylim() == (lo, hi)
    assert fit_limits(ax, 30.0, 40.0)  # left the limits
    assert ax.get_ylim()[0] <= 30 <= 40 <= ax.get_ylim()[1]
    assert fit_limits(ax, 34.0, 35.0)  # fills under 40 %: narrowed
    assert ax.get_ylim()[1] - ax.get_ylim()[0] < 5
    assert not fit_limits(ax, np.nan, 1.0)


@pytest.fixture(scope="module")
def cam():
    return CamExplorer()


def test_small_moves_blit_and_large_ones_redraw(cam):
    c = cam.controls["stroke"]
    c.value = 1.5
    cam.renders.update(full=0, blit=0)
    c.value = 1.5625
    assert cam.renders == {"full": 0, "blit": 1}
    c.value = 3.0  # twice the stroke: the displacement axis must widen
    assert cam.renders["full"] == 1
    c.value = 1.5


def test_blitted_figure_is_the_full_redraw(cam):
    cam.controls["friction"].value = 0.10
    cam.renders.update(full=0, blit=0)
    cam.controls["friction"].value = 0.12  # moves every line and the self-locking band
    assert cam.renders == {"full": 0, "blit": 1}  # the image compared below was blitted
    blitted = pixels(cam.image.value)
    moving = cam.moving()
    for a in moving:
        a.set_animated(False)
    try:
        out = io.BytesIO()
        cam.fig.savefig(out, format="png", dpi=cam.fig.dpi)
        full = pixels(out.getvalue())
    finally:
        for a in moving:
            a.set_animated(True)
        cam.invalidate()
    assert blitted.shape == full.shape
    # The same pixels as a full redraw, but for antialiasing where a moving line crosses a static one.
    differ = np.any(np.abs(blitted - full) > 40, axis=-1).mean()
    assert differ < 2e-4, differ
    cam.controls["friction"].value = 0.05


def test_the_image_follows_the_controls(cam):
    before = cam.image.value
    cam.controls["harmonics"].value = 3
    assert cam.image.value != before and cam.image.value[:8] == b"\x89PNG\r\n\x1a\n"
    cam.controls["harmonics"].value = 2


def test_static_page_shows_readout_and_snapshot():
    ex = RotaryExplorer()
    bundle = ex._repr_mimebundle_()
    assert "application/vnd.jupyter.widget-view+json" in bundle
    page = bundle["text/html"]
    assert ex.readout.value in page and "src='data:image/png;base64," in page
    quiet = RotaryExplorer(draw=False)
    assert "<img" not in quiet._repr_mimebundle_()["text/html"]
