"""The registry of the paper's numbered equations and their numeric forms.

Each equation is built by a function registered with :func:`register`. Stated
equations are written once; derived ones are obtained by sympy from earlier
ones (``get(n)``), never typed in. ``coherent`` is the form pmcalc computes
with (coherent SI units); ``printed`` is the form the paper prints, which for
the oilfield-unit equations (3, 4) is derived from ``coherent`` by unit
conversion in :mod:`pmcalc.equations.convert`.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from functools import cache

import sympy as sp

from ..core.symbols import info, latex


@dataclass(frozen=True)
class Step:
    """One line of a derivation: what was done, and the result."""

    text: str
    expr: sp.Basic


@dataclass(frozen=True)
class PaperEquation:
    number: int
    section: str
    title: str
    coherent: sp.Eq
    printed: sp.Eq
    printed_units: dict = field(default_factory=dict)
    alternates: tuple = ()
    steps: tuple = ()
    basis: str = ""

    @property
    def alternate(self) -> sp.Eq:
        """The first other form the paper prints: eq. (3) with the depth of cut in in/rev, eqs. (5)-(9)
        with the rise angle beta rather than the harmonics m."""
        if not self.alternates:
            raise ValueError(f"eq. {self.number} has no alternate form")
        return self.alternates[0][0]

    def latex(self, tag: bool = True) -> str:
        """LaTeX of the printed form, tagged with the paper's equation number."""
        body = latex(self.printed)
        if self.printed_units:
            body += r"\quad[" + _units_note(self.printed_units) + "]"
        return body + (rf" \tag{{{self.number}}}" if tag else "")


def _units_note(units: dict) -> str:
    from ..core.units import label

    parts = [f"{info(s).latex}: \\text{{{label(u)}}}" for s, u in units.items()]
    return ",\\ ".join(parts)


_BUILDERS: dict[int, Callable[[], PaperEquation]] = {}


def register(number: int):
    """Register the builder of the paper's equation ``number``."""

    def decorate(builder):
        _BUILDERS[number] = builder
        return builder

    return decorate


def available() -> list[int]:
    """The equation numbers pmcalc provides so far."""
    return sorted(_BUILDERS)


@cache
def get(number: int) -> PaperEquation:
    """The :class:`PaperEquation` record of equation ``number`` (built once)."""
    try:
        builder = _BUILDERS[number]
    except KeyError:
        raise ValueError(
            f"equation {number!r} is not in pmcalc; available: {available()}"
        ) from None
    return builder()


def equation(number: int) -> sp.Eq:
    """The sympy ``Eq`` of the paper's printed equation ``number``.

    >>> import pmcalc
    >>> pmcalc.equation(2)
    Eq(T, d_b**2*delta*epsilon/8)
    """
    return get(number).printed


class NumericForm:
    """An equation solved for ``target`` and lambdified to numpy (cse=True).

    Called with SI floats or arrays by symbol key: ``f(d_b=..., epsilon=..., delta=...)``.
    ``eq`` is a paper equation's number or a sympy ``Eq`` (a relation derived from one).
    """

    def __init__(self, eq: int | sp.Eq, target: str):
        self.name = f"eq. {eq}" if isinstance(eq, int) else str(eq)
        eq = get(eq).coherent if isinstance(eq, int) else eq
        tsym = info(target).symbol
        solutions = sp.solve(eq, tsym, dict=False)
        if len(solutions) != 1:
            raise RuntimeError(f"{self.name} has {len(solutions)} solutions for {target}")
        self.expr = solutions[0]
        self.args = tuple(sorted(info(s).key for s in self.expr.free_symbols))
        self._f = sp.lambdify([info(k).symbol for k in self.args], self.expr, "numpy", cse=True)
        self.target = target

    def __call__(self, **values):
        missing = set(self.args) - set(values)
        if missing:
            raise TypeError(f"{self.name} for {self.target} needs {sorted(missing)}")
        return self._f(*(values[k] for k in self.args))


@cache
def numeric(number: int, target: str) -> NumericForm:
    """The cached numeric form of equation ``number`` solved for ``target``."""
    return NumericForm(number, target)


@cache
def relation(builder: Callable[[], sp.Eq], target: str) -> NumericForm:
    """The cached numeric form of the relation ``builder()`` (a function returning a sympy ``Eq``)
    solved for ``target``: the unnumbered relations the models use, built once."""
    return NumericForm(builder(), target)
