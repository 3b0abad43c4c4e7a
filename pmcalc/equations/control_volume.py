"""Equations 16-25 of the paper (section 5, the control volume of a piston chamber).

Eq. 16 (the mass in the control volume) is stated; eq. 17 is its time derivative by
sympy. Eq. 18 is the conservation of mass: the paper writes dM/dt = rho Q =
Mdot_in - Mdot_out = 0, whose "= 0" is loose: what vanishes is the balance
dM/dt - (Mdot_in - Mdot_out), the mass stored changing only by what flows in net;
Q is the net volume inflow. Eq. 19 defines the bulk modulus; with it the density
rate is (rho / beta_f) dP/dt (the chain rule), and substituting into eqs. 17-18 gives
eq. 20, which sympy rearranges to eq. 21 and solves for the pressure rate, eq. 22.
The chain rule to the rotor angle, d/dt = omega d/dtheta, gives eqs. 23-24. Eq. 25 is
the orifice equation, stated; :func:`smooth_orifice` is its regularised, signed form
with a finite slope at zero pressure difference that the solver uses.
"""

from __future__ import annotations

import sympy as sp

from ..core.symbols import sym
from .registry import PaperEquation, Step, register

SECTION = "5.1 Control Volume Analysis"
t = sp.Symbol("t", real=True)


def _functions():
    """M, rho, V, P as functions of time (for the derivation); theta(t) for the chain rule."""
    return tuple(sp.Function(name)(t) for name in ("M", "rho", "V", "P"))


def _as_symbols(expr):
    """Replace the functions of time and their derivatives by the report's symbols."""
    M, rho, V, P = _functions()
    return expr.subs({sp.Derivative(M, t): sym("Mdot"), sp.Derivative(rho, t): sym("drho_dt"),
                      sp.Derivative(V, t): sym("dV_dt"), sp.Derivative(P, t): sym("dP_dt")}).subs(
        {M: sym("M"), rho: sym("rho"), V: sym("V"), P: sym("P")})


@register(16)
def _eq16() -> PaperEquation:
    eq = sp.Eq(sym("M"), sym("rho") * sym("V"))
    return PaperEquation(number=16, section=SECTION, title="mass in the control volume", coherent=eq, printed=eq,
                         steps=(Step("the fluid in the piston bore: density times volume", eq),),
                         basis="Definition of density.")


@register(17)
def _eq17() -> PaperEquation:
    M, rho, V, _ = _functions()
    in_time = sp.Eq(sp.Derivative(M, t), sp.diff(rho * V, t))
    eq = sp.Eq(sym("Mdot"), _as_symbols(in_time.rhs))
    return PaperEquation(number=17, section=SECTION, title="rate of change of the mass", coherent=eq, printed=eq,
                         steps=(Step("eq. (16) with density and volume functions of time, differentiated by sympy",
                                     in_time), Step("in the report's symbols", eq)),
                         basis="Product rule.")


@register(18)
def _eq18() -> PaperEquation:
    eq = sp.Eq(sym("Mdot"), sym("rho") * sym("Q"))
    return PaperEquation(
        number=18, section=SECTION, title="conservation of mass", coherent=eq, printed=eq,
        steps=(Step("the mass stored changes by the net mass inflow, rho Q (the paper's '= 0' is this balance: "
                    "dM/dt - (Mdot_in - Mdot_out) = 0)", eq),),
        basis="Conservation of mass; Q is the net volume flow into the control volume.")


@register(19)
def _eq19() -> PaperEquation:
    eq = sp.Eq(sym("beta_f"), sym("rho") * sym("dP_drho"))
    return PaperEquation(number=19, section=SECTION, title="bulk modulus", coherent=eq, printed=eq,
                         steps=(Step("definition of the bulk modulus", eq),), basis="Definition.")


def density_rate() -> sp.Eq:
    """d rho/dt = (rho / beta_f) dP/dt: the chain rule through eq. (19), d rho/dt = (d rho/dP) dP/dt."""
    drho_dP = 1 / sp.solve(_eq19().coherent, sym("dP_drho"))[0]
    return sp.Eq(sym("drho_dt"), drho_dP * sym("dP_dt"))


@register(20)
def _eq20() -> PaperEquation:
    mass_rate = _eq17().coherent.rhs.subs(sym("drho_dt"), density_rate().rhs)
    eq = sp.Eq(_eq18().coherent.rhs, mass_rate)
    return PaperEquation(
        number=20, section=SECTION, title="mass balance in pressure", coherent=eq, printed=eq,
        steps=(Step("the density rate by the chain rule through eq. (19)", density_rate()),
               Step("into eq. (17), equated with eq. (18)", eq)),
        basis="Eqs. (17)-(19).")


@register(21)
def _eq21() -> PaperEquation:
    eq20 = _eq20().coherent
    rho, beta, V, dP, dV, Q = (sym(k) for k in ("rho", "beta_f", "V", "dP_dt", "dV_dt", "Q"))
    pressure_term = rho / beta * dP * V
    rest = sp.factor(sp.expand(eq20.lhs - (eq20.rhs - pressure_term)))
    if sp.simplify(rest - rho * (Q - dV)) != 0:
        raise RuntimeError(f"eq. 21: {rest} is not rho (Q - dV/dt)")
    eq = sp.Eq(pressure_term, rho * (Q - dV))
    return PaperEquation(number=21, section=SECTION, title="the pressure term isolated", coherent=eq, printed=eq,
                         steps=(Step("the volume term of eq. (20) moved to the left side, rho factored", eq),),
                         basis="Eq. (20) rearranged.")


@register(22)
def _eq22() -> PaperEquation:
    dP = sym("dP_dt")
    solved = sp.solve(_eq21().coherent, dP)[0]
    eq = sp.Eq(dP, sp.factor(solved))
    return PaperEquation(number=22, section=SECTION, title="pressure rate in time", coherent=eq, printed=eq,
                         steps=(Step("eq. (21) solved for the pressure rate by sympy", eq),),
                         basis="Eq. (21) solved.")


@register(23)
def _eq23() -> PaperEquation:
    omega, dP_th, dV_th = sym("omega"), sym("dP_dtheta"), sym("dV_dtheta")
    chain = {sym("dP_dt"): dP_th * omega, sym("dV_dt"): dV_th * omega}
    eq = sp.Eq(_eq22().coherent.lhs.subs(chain), _eq22().coherent.rhs.subs(chain))
    return PaperEquation(number=23, section=SECTION, title="the chain rule to the rotor angle", coherent=eq,
                         printed=eq,
                         steps=(Step("$d/dt = \\omega\\, d/d\\theta$ for the pressure and the volume in eq. (22)",
                                     eq),),
                         basis="Chain rule with omega = dtheta/dt.")


@register(24)
def _eq24() -> PaperEquation:
    dP_th = sym("dP_dtheta")
    solved = sp.solve(_eq23().coherent, dP_th)[0]
    beta, V, Q, omega, dV_th = (sym(k) for k in ("beta_f", "V", "Q", "omega", "dV_dtheta"))
    form = beta / V * (Q / omega - dV_th)
    if sp.simplify(solved - form) != 0:
        raise RuntimeError(f"eq. 24: {solved} is not {form}")
    eq = sp.Eq(dP_th, sp.Mul(beta / V, Q / omega - dV_th, evaluate=False))
    return PaperEquation(number=24, section=SECTION, title="pressure against rotor angle", coherent=eq, printed=eq,
                         steps=(Step("eq. (23) divided by the rotor speed", eq),), basis="Eq. (23) solved.")


@register(25)
def _eq25() -> PaperEquation:
    Q, C_d, A_0, P_b, P, rho = (sym(k) for k in ("Q", "C_d", "A_0", "P_b", "P", "rho"))
    eq = sp.Eq(Q, C_d * A_0 * sp.sqrt(2 * sp.Abs((P_b - P) / rho)))
    return PaperEquation(number=25, section="5.2 Flowrate", title="orifice equation", coherent=eq, printed=eq,
                         steps=(Step("Bernoulli through the port with the discharge coefficient C_d", eq),),
                         basis="The orifice equation (sharp-edged orifice).")


def smooth_orifice() -> sp.Eq:
    """Q = C_d A_0 sqrt(2/rho) dp / (dp^2 + p_cr^2)^(1/4), dp = P_b - P: eq. (25) signed (flow from the higher
    pressure), with a finite slope C_d A_0 sqrt(2/rho) / sqrt(p_cr) at dp = 0 (Simscape, Modelica regRoot); for
    |dp| >> p_cr it is eq. (25)."""
    Q, C_d, A_0, P_b, P, rho, p_cr = (sym(k) for k in ("Q", "C_d", "A_0", "P_b", "P", "rho", "p_cr"))
    dp = P_b - P
    return sp.Eq(Q, C_d * A_0 * sp.sqrt(2 / rho) * dp / (dp**2 + p_cr**2) ** sp.Rational(1, 4))


def annular_leakage() -> sp.Eq:
    """Q_l = pi d c^3 dp / (12 mu_f L): laminar flow through a concentric annulus of diameter d, radial clearance c
    and length L (plane Poiseuille flow, the gap unrolled)."""
    d = sp.Symbol("d", positive=True)  # the annulus' diameter: the liner bore or the rotor
    c, L, mu_f = sym("c_r"), sym("L_l"), sym("mu_f")
    dp = sym("P_b") - sym("P")
    return sp.Eq(sym("Q_l"), sp.pi * d * c**3 * dp / (12 * mu_f * L))
