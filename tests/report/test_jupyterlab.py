"""The explorers live, where a reader moves them: JupyterLab (as `make lab` starts it) in headless Chromium
runs a chapter notebook, a slider is moved from the keyboard, and the printed numbers and the figure change
to what pmcalc computes for the new value."""

import json
import os
import secrets
import shutil
import socket
import subprocess
import sys
import time
import urllib.request
from pathlib import Path

import pytest
from browsing import chromium, guard_network

ROOT = Path(__file__).resolve().parents[2]
CHAPTER = "01_requirements.ipynb"
# A checksum of the pixels the page shows for an image (a new blob URL alone would not prove a new figure).
PIXELS = """img => { const c = document.createElement('canvas');
  c.width = img.naturalWidth; c.height = img.naturalHeight;
  const g = c.getContext('2d'); g.drawImage(img, 0, 0);
  const d = g.getImageData(0, 0, c.width, c.height).data;
  let s = 0; for (let i = 0; i < d.length; i += 3) { s = (s * 31 + d[i]) % 1000000007; } return s; }"""
KERNEL_IDLE = """() => { const w = window.jupyterapp && window.jupyterapp.shell.currentWidget;
  const s = w && w.sessionContext && w.sessionContext.session;
  return !!(s && s.kernel && s.kernel.status === 'idle'); }"""


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture(scope="module")
def lab(tmp_path_factory):
    """A JupyterLab server on localhost, configured as `make lab` does, on a copy of a chapter."""
    folder = tmp_path_factory.mktemp("lab")
    shutil.copy(ROOT / "chapters" / CHAPTER, folder / CHAPTER)
    port, token = _free_port(), secrets.token_hex(16)
    log_path = tmp_path_factory.mktemp("lab-log") / "jupyterlab.log"
    log = open(log_path, "w")
    cmd = [sys.executable, "-m", "jupyter", "lab", f"--config={ROOT / 'tools' / 'jupyter_lab_config.py'}",
           f"--port={port}", "--port_retries=0", f"--IdentityProvider.token={token}",
           f"--ServerApp.root_dir={folder}", "--LabApp.expose_app_in_browser=True"]
    if os.geteuid() == 0:  # CI runs as root; Jupyter refuses root unless told
        cmd.append("--allow-root")
    server = subprocess.Popen(cmd, cwd=ROOT, stdout=log, stderr=subprocess.STDOUT,
                              env={**os.environ, "PYDEVD_DISABLE_FILE_VALIDATION": "1"})
    base = f"http://127.0.0.1:{port}"
    try:
        for _ in range(120):
            if server.poll() is not None:
                pytest.fail(f"JupyterLab exited: {log_path.read_text()[-2000:]}")
            try:
                with urllib.request.urlopen(f"{base}/api/status?token={token}", timeout=2) as r:
                    json.load(r)
                break
            except OSError:
                time.sleep(0.5)
        else:
            pytest.fail("JupyterLab did not answer on localhost within 60 s")
        yield {"base": base, "token": token, "folder": folder}
    finally:
        server.terminate()
        try:
            server.wait(timeout=20)
        except subprocess.TimeoutExpired:
            server.kill()
        log.close()


@pytest.fixture(scope="module")
def session(lab, request):
    """The chapter opened in JupyterLab and run to the end, with its explorer shown."""
    shots = ROOT / "_build" / "screenshots"
    shots.mkdir(parents=True, exist_ok=True)
    with chromium() as browser:
        page = browser.new_page(viewport={"width": 1400, "height": 1000})
        errors, outside = [], []
        page.on("pageerror", lambda e: errors.append(str(e)))
        guard_network(page, outside)
        page.goto(f"{lab['base']}/lab/tree/{CHAPTER}?token={lab['token']}")
        page.wait_for_function(KERNEL_IDLE, timeout=90_000)
        page.evaluate("() => window.jupyterapp.commands.execute('notebook:run-all-cells')")
        page.wait_for_selector(".jupyter-widgets.widget-image", timeout=120_000)
        page.wait_for_function(KERNEL_IDLE, timeout=120_000)
        yield {"page": page, "errors": errors, "outside": outside, "shots": shots}
        page.close()


def test_the_explorer_responds_to_its_slider(session):
    page = session["page"]
    # The explorer: the one output of the chapter holding an image widget (its figure).
    explorer = page.locator(".jp-OutputArea-output", has=page.locator("img.widget-image"))
    assert explorer.count() == 1
    readout = explorer.locator(".widget-html-content")
    figure = explorer.locator("img.widget-image")
    figure.scroll_into_view_if_needed()
    figure.evaluate("img => img.decode()")  # decoded before its pixels are read
    assert figure.evaluate("img => img.complete && img.naturalWidth > 0")
    page.screenshot(path=str(session["shots"] / "jupyterlab_before.png"))
    before_text, before_pixels = readout.inner_text(), figure.evaluate(PIXELS)
    assert "580.2 ft·lbf" in before_text  # the worked example: 8 in bit, Sierra White granite

    # Bit diameter 8 -> 9 in: eight steps of 0.125 in from the keyboard on the slider's handle.
    slider = explorer.locator(".widget-slider", has_text="bit diameter")
    handle = slider.locator(".noUi-handle")
    handle.focus()
    for _ in range(8):
        page.keyboard.press("ArrowRight")
    # Each key press is an update of its own: wait for the last one's numbers, then for the kernel to finish.
    # Torque scales with d_b^2 at a fixed depth of cut (eq. 2): 580.16 (9/8)^2 = 734.27 ft·lbf.
    readout.filter(has_text="734.3 ft").wait_for(timeout=60_000)
    page.wait_for_function(KERNEL_IDLE, timeout=30_000)
    page.screenshot(path=str(session["shots"] / "jupyterlab_after.png"))
    assert slider.locator(".widget-readout").inner_text().strip() == "9.00"
    assert "20.97 hp" in readout.inner_text()  # P_m = T N: 734.27 ft·lbf at 150 rpm
    # The figure's marks moved: new pixels (the widget swaps its image in; decode it before reading it).
    page.wait_for_function(f"async () => {{ const img = document.querySelector('img.widget-image'); await img.decode();"
                           f" return ({PIXELS})(img) !== {before_pixels}; }}", timeout=30_000)
    assert figure.evaluate("img => img.complete && img.naturalWidth > 0")


def test_no_page_errors_and_nothing_from_outside(session):
    assert not session["errors"]
    assert not session["outside"]
