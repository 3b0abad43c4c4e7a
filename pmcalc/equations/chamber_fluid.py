"""The stiffness of a chamber at its own pressure: liquid, free gas and vapour, and the liner (sympy).

Eq. (24) needs the bulk modulus of what fills the chamber at the chamber's pressure, not at the mean of
supply and exhaust. Three parts, in series:

- **The liquid.** Its isentropic bulk modulus varies nearly linearly with pressure (Murnaghan 1944; water's
  K_1 = dbeta_l/dP is about 5 to 7): beta_l = K_0 + K_1 (P - P_e), K_0 and K_1 from IAPWS-95 at the exhaust
  and the supply pressure of the operating point. Its specific volume then follows by sympy from the
  definition, eq. (19), d v_l / v_l = -dP / beta_l: the Murnaghan equation of state.
- **Free gas and vapour.** Water carries nuclei of undissolved gas; below the vapour pressure it cannot
  stay liquid. A lumped chamber models both by a small volume of free gas per volume of liquid, x_g0 at the
  exhaust pressure, in bubbles whose pressure is the vapour's plus the gas's (the entrained-gas chamber of
  lumped fluid-power codes: Simscape's hydraulic chambers and MapleSim's after Merritt 1967 and Manring 2005,
  here with the gas's partial pressure P - p_v, so that the pressure is bounded below by the vapour
  pressure): the gas expands polytropically, x_g = x_g0 ((P_e - p_v)/(P - p_v))^(1/n_g). When a chamber
  is pulled below the pressure its inflow can hold, the bubbles grow (the cavity V_g) at a pressure just
  above p_v, and collapse when it is pressed again.
- **The liner.** A thick-walled cylinder under internal pressure grows in bore (Lame): its volume's
  stiffness is K_c = E / (2 ((d_o^2 + d_l^2)/(d_o^2 - d_l^2) + nu)), in series with the fluid's
  (Merritt 1967, eq. 2-34): 1/beta_e = 1/beta_m + 1/K_c.

The mixture's bulk modulus beta_m = -v_m dP/dv_m is eq. (19) applied to v_m = v_l + x_g v_0, derived by
sympy, and so is its derivative for the Jacobian.
"""

from __future__ import annotations

from functools import cache

import sympy as sp

from ..core.symbols import sym

P = sym("P")


@cache
def liquid_modulus() -> sp.Eq:
    """beta_l = K_0 + K_1 (P - P_e) (stated: the linear, Murnaghan bulk modulus)."""
    return sp.Eq(sym("beta_l"), sym("K_0") + sym("K_1") * (P - sym("P_e")))


@cache
def liquid_volume() -> sp.Eq:
    """v_l = v_0 (1 + K_1 (P - P_e)/K_0)^(-1/K_1): eq. (19), dv/v = -dP/beta_l, integrated by sympy from P_e."""
    p = sp.Symbol("p", real=True)
    K0, K1, Pe, v0 = sym("K_0"), sym("K_1"), sym("P_e"), sym("v_0")
    beta = liquid_modulus().rhs.subs(P, p)
    log_ratio = -sp.integrate(1 / beta, (p, Pe, P), conds="none")
    v = v0 * sp.exp(log_ratio)
    form = v0 * (1 + K1 * (P - Pe) / K0) ** (-1 / K1)
    # sympy's integral, exponentiated, against the Murnaghan form at sample values (simplify takes seconds here)
    for values in ((2.0e7, 2.2e9, 6.0, 1.4e7), (1.0e5, 6.6e8, 11.0, 1.4e7)):
        at = dict(zip((P, K0, K1, Pe), values, strict=True)) | {v0: 1e-3}
        if abs(float(v.subs(at)) / float(form.subs(at)) - 1) > 1e-12:
            raise RuntimeError(f"liquid volume: {v} is not {form}")
    return sp.Eq(sym("v_l"), form)


@cache
def gas_fraction() -> sp.Eq:
    """x_g = x_g0 ((P_e - p_v)/(P - p_v))^(1/n_g): the free gas at its partial pressure P - p_v (stated)."""
    return sp.Eq(sym("x_g"), sym("x_g0") * ((sym("P_e") - sym("p_v")) / (P - sym("p_v"))) ** (1 / sym("n_g")))


@cache
def mixture_volume() -> sp.Eq:
    """v_m = v_l + x_g v_0: liquid and the free gas and vapour it carries (the gas volume per liquid volume
    taken at the liquid's exhaust volume, since x_g0 << 1)."""
    return sp.Eq(sym("v_m"), liquid_volume().rhs + gas_fraction().rhs * sym("v_0"))


@cache
def mixture_modulus() -> sp.Eq:
    """beta_m = -v_m / (dv_m/dP): eq. (19) for the mixture, rho dP/drho with rho = 1/v_m (derived by sympy)."""
    v = mixture_volume().rhs
    # eq. (19): beta = rho dP/drho; with rho = 1/v, drho/dP = -v'/v^2, so beta = (1/v) / (-v'/v^2) = -v / v'.
    drho_dP = sp.diff(1 / v, P)
    beta = (1 / v) / drho_dP
    form = -v / sp.diff(v, P)
    # The identity (1/v) / (d(1/v)/dP) = -v/v' checked at sample values of every symbol (sympy's simplify of
    # these powers with symbolic exponents takes seconds; the identity is exact at any point).
    for values in ({"P": 2.0e7, "K_0": 2.2e9, "K_1": 6.0, "P_e": 1.4e7, "p_v": 2.3e3, "x_g0": 1e-5, "n_g": 1.0},
                   {"P": 9.0e6, "K_0": 6.6e8, "K_1": 11.0, "P_e": 1.4e7, "p_v": 8.6e6, "x_g0": 1e-3, "n_g": 1.4}):
        at = {sym(key): value for key, value in values.items()} | {sym("v_0"): 1e-3}
        if abs(float(beta.subs(at)) / float(form.subs(at)) - 1) > 1e-12:
            raise RuntimeError("mixture modulus: eq. (19) does not give -v/v'")
    return sp.Eq(sym("beta_m"), form)


@cache
def liner_stiffness() -> sp.Eq:
    """K_c = E / (2 ((d_o^2 + d_l^2)/(d_o^2 - d_l^2) + nu)): the volume strain 2 u/a of a thick-walled cylinder
    whose bore a = d_l/2 grows by u = p a/E ((b^2 + a^2)/(b^2 - a^2) + nu) (Lame; Roark, table 13.5)."""
    p, E, nu = sp.Symbol("p", positive=True), sym("E_y"), sym("nu_p")
    a, b = sym("d_l") / 2, sym("d_o") / 2
    u = p * a / E * ((b**2 + a**2) / (b**2 - a**2) + nu)
    K = sp.simplify(p / (2 * u / a))
    form = E / (2 * ((sym("d_o") ** 2 + sym("d_l") ** 2) / (sym("d_o") ** 2 - sym("d_l") ** 2) + nu))
    if sp.simplify(K - form) != 0:
        raise RuntimeError(f"liner stiffness: {K} is not {form}")
    return sp.Eq(sym("K_c"), form)


@cache
def effective_modulus() -> sp.Eq:
    """1/beta_e = 1/beta_m + 1/K_c: the mixture and the liner in series (Merritt 1967, eq. 2-34)."""
    return sp.Eq(sym("beta_e"), 1 / (1 / sym("beta_m") + 1 / sym("K_c")))
