"""The README's layout section names every module of pmcalc, file by file, and no file that is not there."""

from __future__ import annotations

import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def layout() -> str:
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    start = text.index("```\npmcalc/")
    return text[start:text.index("```", start + 4)]


def named() -> set[str]:
    """The files the layout names: ``name.py``, and the modules listed in a package's brackets (figures/ (...))."""
    block = " ".join(layout().split())
    out = set(re.findall(r"\b([a-z_]+)\.py\b", block))
    for package in ("figures", "explorers"):
        listed = re.search(rf"{package}/ \((?:one module per topic: )?([^)]*)\)", block)
        out |= set(re.findall(r"[a-z_]+", listed.group(1)))
    return out


def test_every_module_is_in_the_readme_layout():
    missing = [str(p.relative_to(ROOT)) for p in sorted((ROOT / "pmcalc").rglob("*.py"))
               if "__pycache__" not in p.parts and not (p.name == "__init__.py" and p.parent.name != "pmcalc")
               and p.stem not in named()]
    assert not missing, f"README's layout does not name: {missing}"


def test_the_readme_layout_names_no_missing_file():
    files = {p.stem for p in (ROOT / "pmcalc").rglob("*.py")}
    assert named() - files == set(), f"README's layout names files pmcalc does not have: {named() - files}"
