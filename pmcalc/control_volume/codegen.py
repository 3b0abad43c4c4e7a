"""Generate the compiled solver's equation kernels from the sympy objects (the PyDy way: derive, then print).

:func:`kernel_specs` lists, and :func:`kernel_source` prints as numba functions, the sympy expressions the
compiled right-hand side needs: the three cam laws' rise (z, dz/dtheta; :func:`pmcalc.equations.axial.law_kinematics`),
the signed orifice of eq. (25) and its slope (:func:`pmcalc.equations.control_volume.smooth_orifice`), the
chamber's effective bulk modulus and its slope (:mod:`pmcalc.equations.chamber_fluid`), eq. (24) itself, and the
whole right-hand side of eq. (24) for both chambers with its Jacobian (:mod:`pmcalc.equations.chamber_rhs`: the
laws' values and slopes their arguments). The text is committed as ``kernels.py`` (so numba can cache the
machine code next to it) and ``tools/generate_kernels.py`` rewrites it; a test evaluates each printed kernel
against the same expression freshly lambdified from sympy, so the compiled path cannot drift from the equations.
"""

from __future__ import annotations

import textwrap

import sympy as sp
from sympy.printing.pycode import PythonCodePrinter

from ..core.symbols import sym
from ..equations import chamber_fluid as cf
from ..equations import chamber_rhs as cr
from ..equations import control_volume as cv
from ..equations import get
from ..equations.axial import LAWS, law_kinematics

WIDTH = 120  # the project's line length (ruff)
#: The tool that rewrites ``kernels.py`` (relative to the checkout).
TOOL = "tools/generate_kernels.py"

HEADER = f'''"""Equation kernels of the compiled solver, GENERATED from pmcalc's sympy objects by
pmcalc.control_volume.codegen (run {TOOL}); do not edit by hand."""

import math

from numba import njit
'''


class _Printer(PythonCodePrinter):
    def _print_Symbol(self, expr):
        return expr.name


def _function(name: str, args, expr, doc: str) -> str:
    """A numba function ``name(args)`` returning ``expr`` (a tuple where ``expr`` is a list), common
    subexpressions shared."""
    printer = _Printer({"fully_qualified_modules": True})
    many = isinstance(expr, (list, tuple))
    reps, body = sp.cse(list(expr) if many else [expr], symbols=sp.numbered_symbols("x_"))
    lines = ["@njit(cache=True)"] + textwrap.wrap(", ".join(a.name for a in args) + "):", WIDTH,
                                                   initial_indent=f"def {name}(", subsequent_indent=" " * 8,
                                                   break_long_words=False, break_on_hyphens=False)
    lines.append(f'    """{doc}"""')
    lines += [f"    {s.name} = {printer.doprint(v)}" for s, v in reps]
    if many:
        lines += ["    return ("] + [f"        {printer.doprint(e)}," for e in body] + ["    )"]
    else:
        lines.append(f"    return {printer.doprint(body[0])}")
    long = [line for line in lines if len(line) > WIDTH]
    if long:
        raise RuntimeError(f"kernel {name}: a printed line is longer than {WIDTH} characters: {long[0]}")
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


def kernel_specs() -> list[tuple[str, list[sp.Symbol], sp.Expr | list[sp.Expr], str]]:
    """(name, arguments, expression or list of expressions, docstring) of each kernel of ``kernels.py``."""
    specs = []
    S, m, th = sym("S"), sym("m"), sym("theta")
    for law in LAWS:
        z, v, _ = law_kinematics(law)
        specs.append((f"rise_z_{law}", [S, m, th], z, f"z on the rise of the {law} law (m)."))
        specs.append((f"rise_v_{law}", [S, m, th], v, f"dz/dtheta on the rise of the {law} law (m/rad)."))
    args, q = orifice()
    specs.append(("orifice", args, q, "Eq. (25), signed and regularised (m**3/s)."))
    specs.append(("orifice_slope", args, sp.diff(q, args[1]), "d Q / d dp of eq. (25)."))
    args, beta = effective_modulus()
    specs.append(("beta_e", args, beta, "The chamber's effective bulk modulus (Pa)."))
    specs.append(("beta_e_slope", args, sp.diff(beta, sym("P")), "d beta_e / dP."))
    specs.append(("eq24", [sym(k) for k in ("beta_f", "V", "Q", "omega", "dV_dtheta")], get(24).coherent.rhs,
                  "Eq. (24): dP/dtheta."))
    docs = {"chamber_rhs": "Eq. (24) for chambers A and B: (dP_A/dtheta, dP_B/dtheta) (pmcalc.equations.chamber_rhs).",
            "chamber_jac": "The Jacobian of chamber_rhs in (P_A, P_B): (J_AA, J_AB, J_BA, J_BB), by sympy."}
    for name, (args, exprs) in cr.kernels().items():
        specs.append((name, list(args), exprs, docs[name]))
    return specs


def kernel_source() -> str:
    """The text of ``kernels.py``."""
    return "\n\n".join([HEADER] + [_function(*spec) for spec in kernel_specs()])
