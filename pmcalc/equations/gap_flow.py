"""Flow through the narrow annular gaps of the unsealed piston, in every regime (sympy).

The clearance between the piston and its liner or rotor, and along the rotor's gland, is a narrow
annulus: radial clearance c_r much smaller than its diameter, so it is the flow between parallel plates
of width W_g = pi d and hydraulic diameter D_h = 2 c_r. Its pressure difference is spent on the
entrance and exit losses and on wall friction (the mechanical energy balance with loss coefficients,
Idelchik 1994):

    dp = (K_g + f_D L_l / D_h) rho u_g^2 / 2,   Re = rho u_g D_h / mu_f.

The friction factor is Churchill's (1977) single correlation for the smooth duct, laminar through
transitional to turbulent, taken at the laminar-equivalent Reynolds number of Jones (1976) and Jones and
Leung (1981): the duct's own laminar product (f_D Re)_lam replaces the tube's 64, Re* = Re 64/(f_D Re)_lam, so
that the laminar branch is exactly the duct's and the turbulent one is the tube's law at the scaled
Reynolds number, as those papers found for rectangular ducts and concentric annuli. For the narrow
annulus (f_D Re)_lam = 96 / (1 + 3/2 eps^2), the eccentric annulus' flow factor (1 + 3/2 eps^2) (Piercy,
Hooper and Winny 1933; Merritt 1967, sec. 4.2).

Derived here by sympy: the dimensionless form X_g = Re^2 (K_g + f_D L_l / D_h), X_g = 2 rho D_h^2 dp / mu^2
(the pressure difference fixes X_g, and the one unknown Re follows from it), and the laminar limit, which
is :func:`pmcalc.equations.control_volume.annular_leakage` times the eccentricity factor. The moving
piston adds the drag (Couette) flow W_g c_r U_w / 2 of the wall it slides on (superposed on the pressure
flow; exact in the laminar regime).
"""

from __future__ import annotations

from functools import cache

import sympy as sp

from ..core.symbols import sym
from . import control_volume as cv

#: Entrance (sharp-edged, 0.5) and exit (1.0) loss of a gap in velocity heads (Idelchik 1994, diagrams 3-1
#: and 4-1): K_g = 1.5. An assumption of the model; the developing laminar flow's own extra loss (about 0.6
#: velocity heads between plates) is of the same order and is left in it.
K_ENTRANCE_EXIT = 1.5


def _gap_symbols():
    return tuple(sym(k) for k in ("Delta_p", "rho", "u_g", "mu_f", "D_h", "L_l", "K_g", "f_D", "Re_g", "c_r",
                                  "W_g", "e_g", "X_g"))


@cache
def energy_balance() -> sp.Eq:
    """dp = (K_g + f_D L_l / D_h) rho u_g^2 / 2: the gap's pressure difference spent on its losses (stated)."""
    dp, rho, u, mu, Dh, L, K, f, *_ = _gap_symbols()
    return sp.Eq(dp, (K + f * L / Dh) * rho * u**2 / 2)


@cache
def reynolds() -> sp.Eq:
    """Re = rho u_g D_h / mu_f (stated)."""
    dp, rho, u, mu, Dh, *_ = _gap_symbols()
    return sp.Eq(sym("Re_g"), rho * u * Dh / mu)


@cache
def laminar_product() -> sp.Expr:
    """(f_D Re)_lam = 96 / (1 + 3/2 eps^2): plane Poiseuille flow, with the eccentric annulus' flow factor."""
    return 96 / (1 + sp.Rational(3, 2) * sym("e_g") ** 2)


def churchill(re: sp.Expr) -> sp.Expr:
    """Churchill's (1977) Darcy friction factor of a smooth duct at Reynolds number ``re``, all regimes."""
    a = (sp.Rational(2457, 1000) * sp.log(1 / (7 / re) ** sp.Rational(9, 10))) ** 16
    b = (37530 / re) ** 16
    return 8 * ((8 / re) ** 12 + 1 / (a + b) ** sp.Rational(3, 2)) ** sp.Rational(1, 12)


@cache
def friction_factor() -> sp.Eq:
    """f_D = Churchill(Re*), Re* = 64 Re / (f_D Re)_lam: laminar-equivalent Reynolds number (Jones 1976)."""
    re = sym("Re_g")
    return sp.Eq(sym("f_D"), churchill(64 * re / laminar_product()))


@cache
def dimensionless() -> sp.Eq:
    """X_g = Re^2 (K_g + f_D L_l / D_h), X_g = 2 rho D_h^2 dp / mu^2: derived by sympy from the energy balance
    with u_g from the Reynolds number."""
    dp, rho, u, mu, Dh, L, K, f, Re, *_ = _gap_symbols()
    u_of_re = sp.solve(reynolds(), u)[0]
    balance = energy_balance().subs(u, u_of_re)
    x = sp.simplify(balance.lhs * 2 * rho * Dh**2 / mu**2)
    rhs = sp.expand(sp.simplify(balance.rhs * 2 * rho * Dh**2 / mu**2))
    form = Re**2 * (K + f * L / Dh)
    if sp.simplify(rhs - sp.expand(form)) != 0:
        raise RuntimeError(f"gap flow: {rhs} is not {form}")
    if sp.simplify(x - sym("X_g").subs(sym("X_g"), 2 * rho * Dh**2 * dp / mu**2)) != 0:
        raise RuntimeError("gap flow: X_g is not 2 rho D_h^2 dp / mu^2")
    return sp.Eq(sym("X_g"), form)


@cache
def flow_from_reynolds() -> sp.Eq:
    """Q_l = W_g mu_f Re / (2 rho): the gap's volume flow W_g c_r u_g with D_h = 2 c_r (derived)."""
    dp, rho, u, mu, Dh, L, K, f, Re, c, W, *_ = _gap_symbols()
    u_of_re = sp.solve(reynolds(), u)[0].subs(Dh, 2 * c)
    return sp.Eq(sym("Q_l"), sp.simplify(W * c * u_of_re))


@cache
def laminar_limit() -> sp.Eq:
    """The laminar limit of the gap law (no entrance loss, f_D = (f_D Re)_lam / Re), derived by sympy:
    Q_l = W_g c_r^3 dp (1 + 3/2 eps^2) / (12 mu_f L_l)."""
    dp, rho, u, mu, Dh, L, K, f, Re, c, W, eps, X = _gap_symbols()
    lam = dimensionless().rhs.subs({K: 0, f: laminar_product() / Re})
    re = sp.solve(sp.Eq(2 * rho * Dh**2 * dp / mu**2, lam), Re)[0]
    q = flow_from_reynolds().rhs.subs(Re, re).subs(Dh, 2 * c)
    return sp.Eq(sym("Q_l"), sp.simplify(q))


@cache
def laminar_limit_is_annular_leakage() -> bool:
    """The concentric laminar limit equals eq. :func:`cv.annular_leakage` with W_g = pi d (checked by sympy)."""
    d = sp.Symbol("d", positive=True)
    lam = laminar_limit().rhs.subs({sym("e_g"): 0, sym("W_g"): sp.pi * d, sym("Delta_p"): sym("P_b") - sym("P")})
    return sp.simplify(lam - cv.annular_leakage().rhs) == 0


@cache
def couette_flow() -> sp.Eq:
    """Q_c = W_g c_r U_w / 2: the flow a wall moving at U_w drags through a gap (plane Couette flow, stated)."""
    return sp.Eq(sym("Q_c"), sym("W_g") * sym("c_r") * sym("U_w") / 2)


@cache
def friction_factor_parts() -> tuple[sp.Eq, sp.Eq, sp.Eq, sp.Eq]:
    """:func:`friction_factor` in the four short lines a page can show (unevaluated, as Churchill prints them):
    f_D of Re* through Churchill's A and B, and Re*; checked by sympy to substitute back to the one expression."""
    from sympy.parsing.sympy_parser import parse_expr

    names = {"Re_s": sp.Symbol("Re_*", positive=True), "A": sp.Symbol("A_C", positive=True),
             "B": sp.Symbol("B_C", positive=True), "log": sp.log, "Rational": sp.Rational, "Re": sym("Re_g"),
             "e": sym("e_g")}
    forms = {"f": "8*((8/Re_s)**12 + (A + B)**Rational(-3, 2))**Rational(1, 12)",
             "A": "(2.457*log((Re_s/7)**0.9))**16", "B": "(37530/Re_s)**16",
             "Re_s": "Rational(2, 3)*Re*(1 + Rational(3, 2)*e**2)"}
    shown = {k: parse_expr(v, local_dict=names, evaluate=False) for k, v in forms.items()}
    exact = {k: parse_expr(v.replace("2.457", "(2457/1000)").replace("0.9", "(9/10)"), local_dict=names)
             for k, v in forms.items()}
    re_star = exact["Re_s"]
    if sp.simplify(re_star - 64 * sym("Re_g") / laminar_product()) != 0:
        raise RuntimeError("Re* is not 64 Re / (f Re)_lam")
    whole = exact["f"].subs({names["A"]: exact["A"], names["B"]: exact["B"]}).subs(names["Re_s"], re_star)
    one = friction_factor().rhs
    for re, e in ((300.0, 0.0), (3000.0, 0.3), (1e5, 0.0)):  # laminar, transitional, turbulent (simplify: minutes)
        at = {sym("Re_g"): re, sym("e_g"): e}
        if abs(float(whole.subs(at)) / float(one.subs(at)) - 1) > 1e-12:
            raise RuntimeError("the friction factor's parts are not friction_factor()")
    return (sp.Eq(sym("f_D"), shown["f"], evaluate=False), sp.Eq(names["A"], shown["A"], evaluate=False),
            sp.Eq(names["B"], shown["B"], evaluate=False),
            sp.Eq(names["Re_s"], shown["Re_s"], evaluate=False))
