"""Equations 1-4 of the paper (section 2, drill motor requirements).

Eq. 1 is the definition of specific energy (Teale 1965) for one revolution of a
bit; eq. 2 follows from it with the minimum specific energy set to the rock's
strength (Teale 1965; Detournay and Defourny 1992); eq. 3 is the kinematics of
advance per revolution; eq. 4 is rotary power. Equations 3 and 4 are printed in
oilfield units, whose constants are derived by :func:`convert.in_units`.
"""

from __future__ import annotations

import sympy as sp

from ..core.symbols import sym
from .convert import in_units
from .registry import PaperEquation, Step, get, register

SECTION = "2.0 Downhole Drill Motor Requirements"


@register(1)
def _eq1() -> PaperEquation:
    E_s, T, V_r, r_b, d_b, delta, theta = (
        sym(k) for k in ("E_s", "T", "V_r", "r_b", "d_b", "delta", "theta"))
    # Rotary work in one revolution at constant torque, over the rock volume of
    # that revolution: a cylinder of bit radius r_b and height delta (per rev).
    work = sp.Integral(T, (theta, 0, 2 * sp.pi))
    volume = sp.pi * r_b**2 * delta
    definition = sp.Eq(E_s, work / V_r)
    per_rev = sp.Eq(E_s, sp.Mul(work.doit(), sp.Pow(volume, -1, evaluate=False), evaluate=False))
    in_radius = sp.Eq(E_s, sp.simplify(work.doit() / volume))
    in_diameter = sp.Eq(E_s, in_radius.rhs.subs(r_b, d_b / 2))
    return PaperEquation(
        number=1, section=SECTION, title="specific energy of rotary drilling",
        coherent=in_diameter, printed=in_diameter,
        steps=(
            Step("definition: rotary energy over the rock volume removed", definition),
            Step("one revolution at constant torque: work $2\\pi T$, rock $V_r = \\pi r_b^2 \\delta$", per_rev),
            Step("cancel $\\pi$", in_radius),
            Step("bit radius $r_b = d_b/2$", in_diameter),
        ),
        basis="Teale (1965): rotary work dominates the energy input of rotary drilling.",
    )


@register(2)
def _eq2() -> PaperEquation:
    E_s, T, eps = sym("E_s"), sym("T"), sym("epsilon")
    eq1 = get(1).coherent
    teale = eq1.subs(E_s, eps)
    torque = sp.Eq(T, sp.solve(teale, T)[0])
    return PaperEquation(
        number=2, section=SECTION, title="torque at minimum specific energy",
        coherent=torque, printed=torque,
        steps=(
            Step("eq. 1 with $E_s$ at its minimum, the rock strength $\\varepsilon$ (Teale 1965)", teale),
            Step("solve for the torque", torque),
        ),
        basis="Teale (1965): the minimum specific energy is of the order of the compressive "
              "strength; Detournay and Defourny (1992): it approaches the intrinsic specific "
              "energy in pure cutting by a PDC drag bit.",
    )


def rock_bit_parameter() -> sp.Expr:
    """d_b^2 epsilon / 8 of Fig. 1a: the torque per unit depth of cut, dT/d(delta) of eq. 2."""
    return sp.diff(get(2).coherent.rhs, sym("delta"))


def torque_from_parameter() -> sp.Eq:
    """Eq. 2 in the nomograph's form T = K_rb delta (Fig. 1c), by substitution."""
    K_rb = sym("K_rb")
    return sp.Eq(sym("T"), get(2).coherent.rhs.subs(rock_bit_parameter(), K_rb))


@register(3)
def _eq3() -> PaperEquation:
    delta, ROP, N_m = sym("delta"), sym("ROP"), sym("N_m")
    # In one revolution the bit advances delta; N_m revolutions per unit time.
    advance = sp.Eq(ROP, delta * N_m)
    coherent = sp.Eq(delta, sp.solve(advance, delta)[0])
    ft_units = {delta: "ft/rev", ROP: "ft/hr", N_m: "rpm"}
    in_units_ = {delta: "in/rev", ROP: "ft/hr", N_m: "rpm"}
    printed = in_units(coherent, ft_units)
    alternate = in_units(coherent, in_units_)
    return PaperEquation(
        number=3, section=SECTION, title="depth of cut per revolution",
        coherent=coherent, printed=printed, printed_units=ft_units,
        alternates=((alternate, in_units_),),
        steps=(
            Step("the bit advances $\\delta$ per revolution at $N_m$ revolutions per unit time", advance),
            Step("solve for the depth of cut (coherent units: m/rev, m/s, rev/s)", coherent),
            Step("ROP in ft/hr, $N_m$ in rpm, $\\delta$ in ft/rev (constants from pint)", printed),
            Step("the same with $\\delta$ in in/rev", alternate),
        ),
        basis="Kinematics of a bit advancing delta per revolution.",
    )


@register(4)
def _eq4() -> PaperEquation:
    P_m, T, N_m = sym("P_m"), sym("T"), sym("N_m")
    omega = sym("omega")
    # Power is torque times angular speed; omega = 2 pi N_m (2 pi rad per revolution).
    power = sp.Eq(P_m, T * omega)
    coherent = sp.Eq(P_m, power.rhs.subs(omega, 2 * sp.pi * N_m))
    units = {P_m: "hp", T: "ft*lbf", N_m: "rpm"}
    printed = in_units(coherent, units)
    return PaperEquation(
        number=4, section=SECTION, title="rotary power delivered by the motor",
        coherent=coherent, printed=printed, printed_units=units,
        steps=(
            Step("rotary power is torque times angular speed", power),
            Step("$\\omega = 2\\pi N_m$ (coherent units: W, N·m, rev/s)", coherent),
            Step("$P_m$ in hp, $T$ in ft·lbf, $N_m$ in rpm (pint: 60 s/min, "
                 "550 ft·lbf/s per hp)", printed),
        ),
        basis="Mechanical power of a rotating shaft.",
    )
