"""No import cycle anywhere in pmcalc: every import (module level and inside functions, which a lazy import hides
from the interpreter but not from a reader) resolved to the module it names, and the graph's strongly connected
components found by Tarjan's algorithm (Tarjan 1972, SIAM J. Comput. 1(2), 146-160) are single modules."""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent


def _architecture():
    spec = importlib.util.spec_from_file_location("architecture_rules", HERE / "test_architecture.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def graph() -> dict[str, set[str]]:
    """Each pmcalc module and the pmcalc modules it imports (a name imported from a module counts as that module)."""
    arch = _architecture()
    out = {}
    for name, path in arch.MODULES.items():
        targets = set()
        for _, target in arch.imports(name, path):
            if target.split(".")[0] != "pmcalc":
                continue
            while target not in arch.MODULES and "." in target:
                target = target.rpartition(".")[0]
            # a package's __init__ importing its own submodules is the package, not a cycle
            if target != name and not target.startswith(name + ".") and target in arch.MODULES:
                targets.add(target)
        out[name] = targets
    return out


def cycles(g: dict[str, set[str]]) -> list[list[str]]:
    """The strongly connected components of more than one module (Tarjan's algorithm)."""
    index, low, stack, on, found, counter = {}, {}, [], set(), [], [0]
    sys.setrecursionlimit(max(sys.getrecursionlimit(), 10 * len(g)))

    def visit(v):
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on.add(v)
        for w in sorted(g.get(v, ())):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            component = []
            while True:
                w = stack.pop()
                on.discard(w)
                component.append(w)
                if w == v:
                    break
            if len(component) > 1:
                found.append(sorted(component))

    for v in sorted(g):
        if v not in index:
            visit(v)
    return found


def test_the_cycle_finder_finds_a_cycle():
    assert cycles({"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}) == [["a", "b", "c"]]
    assert cycles({"a": {"b"}, "b": set()}) == []


def test_no_import_cycle_in_pmcalc():
    g = graph()
    assert len(g) > 80 and "pmcalc.design" in g and "pmcalc.strength" in g["pmcalc.design"]
    assert cycles(g) == [], "import cycles (each a strongly connected component): " + "; ".join(
        " <-> ".join(c) for c in cycles(g))
