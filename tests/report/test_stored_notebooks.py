"""The chapters as stored: text outputs only (no images, no widget state: the book regenerates them), every code
cell collapsed for the reader, and the whole folder small enough that a refresh does not grow the history."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

CHAPTERS = Path(__file__).resolve().parents[2] / "chapters"
NOTEBOOKS = sorted(CHAPTERS.glob("*.ipynb"))
IMAGES = ("image/png", "image/svg+xml", "image/jpeg", "application/pdf", "application/papermill.record/image/png",
          "text/csv", "application/papermill.record/text/csv",
          "application/vnd.pmcalc.fonts+json", "application/papermill.record/application/vnd.pmcalc.fonts+json")


@pytest.mark.parametrize("path", NOTEBOOKS, ids=[p.name for p in NOTEBOOKS])
def test_a_stored_chapter_keeps_text_outputs_only(path):
    nb = json.loads(path.read_text())
    assert "widgets" not in nb["metadata"], f"{path.name} stores widget state: run tools/execute_notebooks.py"
    for i, cell in enumerate(nb["cells"]):
        for output in cell.get("outputs", []):
            stored = set(output.get("data", {})) & set(IMAGES)
            assert not stored, f"{path.name} cell {i} stores {sorted(stored)}: run tools/execute_notebooks.py"
        if cell["cell_type"] == "code":
            assert "hide-input" in cell["metadata"].get("tags", []), f"{path.name} cell {i} shows its code"


def test_the_stored_chapters_are_small():
    total = sum(p.stat().st_size for p in NOTEBOOKS)
    assert total < 2_000_000, f"the chapters store {total / 1e6:.1f} MB"
