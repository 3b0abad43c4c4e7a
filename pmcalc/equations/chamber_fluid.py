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

import sympy as sp

from ..core.symbols import sym

P = sym("P")


def liquid_modulus() -> sp.Eq:
    """beta_l = K_0 + K_1 (P - P_e) (stated: the linear, Murnaghan bulk modulus)."""
    return sp.Eq(sym("beta_l"), sym("K_0") + sym("K_1") * (P - sym("P_e")))


def liquid_volume() -> sp.Eq:
    """v_l = v_0 (1 + K_1 (P - P_e)/K_0)^(-1/K_1): eq. (19), dv/v = -dP/beta_l, integrated by sympy from P_e."""
    p = sp.Symbol("p", real=True)
    K0, K1, Pe, v0 = sym("K_0"), sym("K_1"), sym("P_e"), sym("v_0")
    beta = liquid_modulus().rhs.subs(P, p)
    log_ratio = -sp.integrate(1 / beta, (p, Pe, P), conds="none")
    v = sp.simplify(v0 * sp.exp(log_ratio))
    form = v0 * (1 + K1 * (P - Pe) / K0) ** (-1 / K1)
    if sp.simplify(sp.expand_log(sp.log(v) - sp.log(form), force=True)) != 0:
        raise RuntimeError(f"liquid volume: {v} is not {form}")
    return sp.Eq(sym("v_l"), form)


def gas_fraction() -> sp.Eq:
    """x_g = x_g0 ((P_e - p_v)/(P - p_v))^(1/n_g): the free gas at its partial pressure P - p_v (stated)."""
    return sp.Eq(sym("x_g"), sym("x_g0") * ((sym("P_e") - sym("p_v")) / (P - sym("p_v"))) ** (1 / sym("n_g")))


def mixture_volume() -> sp.Eq:
    """v_m = v_l + x_g v_0: liquid and the free gas and vapour it carries (the gas volume per liquid volume
    taken at the liquid's exhaust volume, since x_g0 << 1)."""
    return sp.Eq(sym("v_m"), liquid_volume().rhs + gas_fraction().rhs * sym("v_0"))


def mixture_modulus() -> sp.Eq:
    """beta_m = -v_m / (dv_m/dP): eq. (19) for the mixture, rho dP/drho with rho = 1/v_m (derived by sympy)."""
    v = mixture_volume().rhs
    # eq. (19): beta = rho dP/drho; with rho = 1/v, drho/dP = -v'/v^2, so beta = (1/v) / (-v'/v^2) = -v / v'.
    drho_dP = sp.diff(1 / v, P)
    beta = sp.simplify((1 / v) / drho_dP)
    check = -v / sp.diff(v, P)
    if sp.simplify(beta - check) != 0:
        raise RuntimeError("mixture modulus: eq. (19) does not give -v/v'")
    return sp.Eq(sym("beta_m"), check)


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


def effective_modulus() -> sp.Eq:
    """1/beta_e = 1/beta_m + 1/K_c: the mixture and the liner in series (Merritt 1967, eq. 2-34)."""
    return sp.Eq(sym("beta_e"), 1 / (1 / sym("beta_m") + 1 / sym("K_c")))
