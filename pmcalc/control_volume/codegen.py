"""Generate the compiled solver's equation kernels from the sympy objects (the PyDy way: derive, then print).

:func:`kernel_source` prints, as numba functions, the sympy expressions the compiled right-hand side needs:
the three cam laws' rise (z, dz/dtheta; :func:`pmcalc.equations.axial.law_kinematics`), the signed
orifice of eq. (25) and its slope (:func:`pmcalc.equations.control_volume.smooth_orifice`), the chamber's
effective bulk modulus and its slope (:mod:`pmcalc.equations.chamber_fluid`) and eq. (24) itself. The
text is committed as ``kernels.py`` (so numba can cache the machine code next to it) and
``tools/generatekernels.py`` rewrites it; a test fails when it differs from what sympy prints now, so the
compiled path cannot drift from the equations.
"""

from __future__ import annotations

import sympy as sp
from sympy.printing.pycode import PythonCodePrinter

from ..core.symbols import sym
from ..equations import chamber_fluid as cf
from ..equations import control_volume as cv
from ..equations import get
from ..equations.axial import LAWS, law_kinematics

HEADER = '''"""Equation kernels of the compiled solver, GENERATED from pmcalc's sympy objects by
pmcalc.control_volume.codegen (run tools/generatekernels.py); do not edit by hand."""

import math

from numba import njit
'''


class _Printer(PythonCodePrinter):
    def _print_Symbol(self, expr):
        return expr.name


def _function(name: str, args: list[sp.Symbol], expr: sp.Expr, doc: str) -> str:
    printer = _Printer({"fully_qualified_modules": True})
    reps, (body,) = sp.cse(expr, symbols=sp.numbered_symbols("x_"))
    lines = ["@njit(cache=True)", f"def {name}({', '.join(a.name for a in args)}):", f'    """{doc}"""']
    lines += [f"    {s.name} = {printer.doprint(v)}" for s, v in reps]
    lines.append(f"    return {printer.doprint(body)}")
    return "\n".join(lines) + "\n"


def orifice() -> tuple[list[sp.Symbol], sp.Expr]:
    """Eq. (25) signed and regularised, in k = C_d A_0 sqrt(2/rho) and dp = P_b - P."""
    k, dp, p_cr = sp.Symbol("k", positive=True), sp.Symbol("dp", real=True), sp.Symbol("p_cr", positive=True)
    rel = cv.smooth_orifice().rhs.subs(sym("P_b"), sym("P") + dp).subs(sym("p_cr"), p_cr)
    q = sp.simplify(rel.subs(sym("C_d"), k / (sym("A_0") * sp.sqrt(2 / sym("rho")))))
    return [k, dp, p_cr], q


def effective_modulus() -> tuple[list[sp.Symbol], sp.Expr]:
    """beta_e(P) with the mixture's modulus substituted (v_0 cancels)."""
    args = [sym(k) for k in ("P", "K_0", "K_1", "P_e", "p_v", "x_g0", "n_g", "K_c")]
    beta_m = cf.mixture_modulus().rhs.subs(sym("v_0"), 1)
    return args, cf.effective_modulus().rhs.subs(sym("beta_m"), beta_m)


def kernel_source() -> str:
    """The text of ``kernels.py``."""
    parts = [HEADER]
    S, m, th = sym("S"), sym("m"), sym("theta")
    for law in LAWS:
        z, v, _ = law_kinematics(law)
        parts.append(_function(f"rise_z_{law}", [S, m, th], z, f"z on the rise of the {law} law (m)."))
        parts.append(_function(f"rise_v_{law}", [S, m, th], v, f"dz/dtheta on the rise of the {law} law (m/rad)."))
    args, q = orifice()
    parts.append(_function("orifice", args, q, "Eq. (25), signed and regularised (m**3/s)."))
    parts.append(_function("orifice_slope", args, sp.diff(q, args[1]), "d Q / d dp of eq. (25)."))
    args, beta = effective_modulus()
    parts.append(_function("beta_e", args, beta, "The chamber's effective bulk modulus (Pa)."))
    parts.append(_function("beta_e_slope", args, sp.diff(beta, sym("P")), "d beta_e / dP."))
    eq24 = get(24).coherent.rhs
    parts.append(_function("eq24", [sym(k) for k in ("beta_f", "V", "Q", "omega", "dV_dtheta")], eq24,
                           "Eq. (24): dP/dtheta."))
    return "\n\n".join(parts)
