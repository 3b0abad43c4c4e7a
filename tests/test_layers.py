"""The named layers inside pmcalc, enforced: core < equations < numerics < fluids and parts < control volume <
strength < dynamics < design < studies < report. A module imports from its own layer or a lower one (every import,
lazy ones too); within a layer, tests/test_import_cycles.py forbids a cycle."""

from __future__ import annotations

import importlib.util
from pathlib import Path

import pytest

HERE = Path(__file__).resolve().parent

#: The layers, lowest first, and the modules of each (a package names all its modules).
LAYERS = (
    ("core", ("pmcalc.core",)),
    ("equations", ("pmcalc.equations", "pmcalc")),  # the package root: the registry, units and equation() only
    ("numerics", ("pmcalc.numerics",)),
    ("fluids and parts", ("pmcalc.fluid", "pmcalc.requirements", "pmcalc.pdm", "pmcalc.kinematics", "pmcalc.forces",
                          "pmcalc.axial_module", "pmcalc.swashplate", "pmcalc.cam_design", "pmcalc.drillstring",
                          "pmcalc.rotary", "pmcalc.housing", "pmcalc.pdm_capability")),
    ("control volume", ("pmcalc.control_volume",)),
    ("strength", ("pmcalc.strength", "pmcalc.rating", "pmcalc.comparison")),
    ("dynamics", ("pmcalc.dynamics",)),
    ("design", ("pmcalc.design",)),
    ("studies", ("pmcalc.uncertainty", "pmcalc.sensitivity", "pmcalc.verdicts", "pmcalc.spec_sheet")),
    ("report", ("pmcalc.report",)),
)


def rank(module: str) -> int:
    """The layer of a module: the longest prefix named in :data:`LAYERS`."""
    best, depth = None, -1
    for i, (_, names) in enumerate(LAYERS):
        for name in names:
            if (module == name or module.startswith(name + ".")) and name.count(".") > depth:
                best, depth = i, name.count(".")
    if best is None:
        raise KeyError(f"{module} is in no layer of tests/test_layers.py")
    return best


def _graph():
    spec = importlib.util.spec_from_file_location("import_cycles", HERE / "test_import_cycles.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module.graph()


GRAPH = _graph()


def test_every_module_has_a_layer():
    assert {LAYERS[rank(m)][0] for m in GRAPH} == {name for name, _ in LAYERS} - (set() if any(
        m.startswith("pmcalc.numerics") for m in GRAPH) else {"numerics"})


@pytest.mark.parametrize("module", sorted(GRAPH))
def test_imports_run_down_the_layers(module):
    upward = [f"{t} ({LAYERS[rank(t)][0]})" for t in sorted(GRAPH[module]) if rank(t) > rank(module)]
    assert not upward, f"{module} ({LAYERS[rank(module)][0]}) imports from a higher layer: {upward}"
