"""Re-express a coherent-unit equation in other units, with the constants from pint.

The paper prints equations 3 and 4 in oilfield units with their conversion
constants folded in (1/60, 1/5, 60*550). pmcalc computes in coherent SI and
derives those printed forms here: each symbol x is replaced by c_x * x, where
c_x is the size of one display unit in the symbol's SI unit (asked of pint),
and the equation is solved again for its subject. The resulting decimal
constants are turned back into the exact fractions they are (1/33000 for
min/s and hp/(ft*lbf/s)), after checking the fraction to 1e-14.
"""

from __future__ import annotations

from fractions import Fraction

import sympy as sp

from ..core.symbols import info
from ..core.units import Q_


def scale(unit: str, si_unit: str) -> float:
    """Size of one ``unit`` in ``si_unit`` (1 ft/hr in m/s: 8.467e-05)."""
    return float(Q_(1.0, unit or "dimensionless").to(si_unit or "dimensionless").magnitude)


def exact(value: float, rel: float = 1e-14, max_denominator: int = 10**6) -> sp.Rational:
    """The simple fraction a conversion constant is, or an error if it is none.

    >>> exact(3.0303030303030302e-05)
    1/33000
    """
    frac = Fraction(value).limit_denominator(max_denominator)
    if abs(float(frac) - value) > rel * abs(value):
        raise ValueError(f"constant {value!r} is not a simple fraction")
    return sp.Rational(frac.numerator, frac.denominator)


def in_units(eq: sp.Eq, units: dict) -> sp.Eq:
    """``eq`` (coherent SI, solved for its left side) with the symbols in ``units``.

    ``units`` maps sympy symbols to unit strings; other symbols stay in SI. The
    returned equation holds between the numbers of each quantity in its unit.
    """
    subject = eq.lhs
    subs, sizes = {}, {}
    for s in eq.free_symbols:
        meta = info(s)
        c = sp.Dummy(f"c_{meta.key}", positive=True)
        sizes[c] = scale(units.get(s, meta.si), meta.si)
        subs[s] = c * s
    solved = sp.solve(sp.Eq(eq.lhs.subs(subs), eq.rhs.subs(subs)), subject)
    if len(solved) != 1:
        raise RuntimeError(f"cannot re-express {eq} in {units}")
    # Keep pi and the symbols exact; only the product of unit sizes is numeric.
    rest, constant = sp.powsimp(solved[0]).as_independent(*sizes)
    factor = exact(float(constant.subs(sizes)))
    return sp.Eq(subject, factor * rest)
