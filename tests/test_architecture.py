"""The layers of pmcalc, checked: imports run report -> models -> numerics -> equations -> core, never upward.

Every module of the package is parsed (not imported) and each of its imports resolved to the
module it names; a module may import from its own layer or a lower one only. Plotting and widget
libraries belong to the report alone, and no module reaches into another's private names.
"""

from __future__ import annotations

import ast
import subprocess
import sys
from pathlib import Path

import pytest

import pmcalc

ROOT = Path(pmcalc.__file__).parent
LAYERS = {"core": 0, "equations": 1, "numerics": 2, "models": 3, "report": 4}
PRESENTATION = ("matplotlib", "ipywidgets", "IPython")
SELF_NAMES = {"self", "cls"}


def module_name(path: Path) -> str:
    parts = path.relative_to(ROOT.parent).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def layer(name: str) -> int:
    """The layer of a pmcalc module: pmcalc.core.* 0, pmcalc.equations.* 1, pmcalc.numerics.* 2 (generic methods
    that know no motor), pmcalc.report.* 4, else 3."""
    parts = name.split(".")
    if len(parts) > 1 and parts[1] in ("core", "equations", "numerics", "report"):
        return LAYERS[parts[1]]
    return LAYERS["models"]  # the package root and the flat model modules: the public API


MODULES = {module_name(p): p for p in sorted(ROOT.rglob("*.py"))}


def imports(name: str, path: Path):
    """(line, imported pmcalc module or third-party top name) for every import in the file."""
    package = name if path.name == "__init__.py" else name.rpartition(".")[0]
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            for alias in node.names:
                yield node.lineno, alias.name
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")
                base = base[: len(base) - node.level + 1]
                target = ".".join(base + ([node.module] if node.module else []))
            else:
                target = node.module
            # `from . import forces` imports the module pmcalc.forces, not a name of the package.
            subs = [f"{target}.{a.name}" for a in node.names if f"{target}.{a.name}" in MODULES]
            yield from ((node.lineno, t) for t in (subs or [target]))


def test_the_layers_exist():
    assert {layer(n) for n in MODULES} == set(LAYERS.values())
    for package in ("core", "equations", "numerics", "report", "report.figures", "report.explorers"):
        assert (ROOT / package.replace(".", "/") / "__init__.py").is_file(), package


def test_resolver_sees_relative_imports():
    found = dict((t, line) for line, t in imports("pmcalc.axial_module", MODULES["pmcalc.axial_module"]))
    assert "pmcalc.forces" in found and "pmcalc.core.data" in found and "pmcalc.equations.axial" in found


@pytest.mark.parametrize("name", sorted(MODULES))
def test_imports_run_one_way(name):
    upward = [f"line {line}: {target} (layer {layer(target)})"
              for line, target in imports(name, MODULES[name])
              if target.split(".")[0] == "pmcalc" and layer(target) > layer(name)]
    assert not upward, f"{name} (layer {layer(name)}) imports upward: {upward}"


@pytest.mark.parametrize("name", sorted(n for n in MODULES if layer(n) < LAYERS["report"]))
def test_models_import_no_presentation_library(name):
    leaks = [f"line {line}: {t}" for line, t in imports(name, MODULES[name]) if t.split(".")[0] in PRESENTATION]
    assert not leaks, f"{name} imports {leaks}: plotting and widgets belong in pmcalc.report"


@pytest.mark.parametrize("name", sorted(MODULES))
def test_no_module_reaches_into_private_names(name):
    tree = ast.parse(MODULES[name].read_text(encoding="utf-8"))
    offences = []
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom):
            offences += [f"line {node.lineno}: imports {a.name}" for a in node.names
                         if a.name.startswith("_") and not a.name.startswith("__")]
        elif isinstance(node, ast.Attribute) and node.attr.startswith("_") and not node.attr.startswith("__") \
                and not node.attr.endswith("_"):  # _repr_*_ / _ipython_*_: IPython's display protocol, public
            own = isinstance(node.value, ast.Name) and node.value.id in SELF_NAMES
            parent = isinstance(node.value, ast.Call) and getattr(node.value.func, "id", "") == "super"
            if not (own or parent):
                offences.append(f"line {node.lineno}: .{node.attr}")
    assert not offences, f"{name} uses another object's private names: {offences}"


def test_importing_the_models_loads_no_plotting_or_widgets():
    models = sorted(n for n in MODULES if layer(n) < LAYERS["report"])
    code = ("import sys\n" + "".join(f"import {m}\n" for m in models)
            + f"print(sorted(m for m in sys.modules if m.split('.')[0] in {PRESENTATION!r}))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]", f"importing the models loaded {out.stdout.strip()}"


def test_the_public_names_keep_working():
    from pmcalc import Q_, axial_module, equation, forces, kinematics, pdm, requirements  # noqa: F401

    assert pmcalc.Q_ is Q_ and pmcalc.equation(2) == equation(2)


def _graph() -> dict[str, set[str]]:
    """Every pmcalc module's pmcalc imports, at module level or inside a function (a deferred import is still a
    dependency), each resolved to a module of the package."""
    out = {}
    for name, path in MODULES.items():
        deps = set()
        for _, target in imports(name, path):
            while target and target not in MODULES:
                target = target.rpartition(".")[0]
            if target and target != name and target.startswith("pmcalc"):
                deps.add(target)
        out[name] = deps
    return out


def test_no_import_cycle_among_the_models():
    # A package's __init__ re-exports its modules, so its edges to them are not dependencies of the package's
    # contents: they are left out, and a cycle is searched among the modules (depth-first, three colours).
    graph = {n: {d for d in deps if not (n.endswith(("__init__",)) or d.startswith(n + "."))}
             for n, deps in _graph().items()}
    graph = {n: {d for d in deps if not (MODULES[d].name == "__init__.py" and n.startswith(d + "."))}
             for n, deps in graph.items()}
    state, cycles = {}, []

    def visit(n, stack):
        state[n] = 1
        for d in sorted(graph.get(n, ())):
            if MODULES[d].name == "__init__.py" or MODULES[n].name == "__init__.py":
                continue
            if state.get(d) == 1:
                cycles.append(stack[stack.index(d):] + [d] if d in stack else [n, d])
            elif d not in state:
                visit(d, stack + [d])
        state[n] = 2

    for n in sorted(graph):
        if n not in state:
            visit(n, [n])
    assert not cycles, f"import cycles: {cycles}"
