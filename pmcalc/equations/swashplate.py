"""The swash-plate motor of the paper's sec. 3 (Figure 4b), in sympy.

To a piston at barrel angle theta the plate inclined at alpha_b is a barrel cam of
one harmonic (eq. 5 with m = 1) of stroke S = 2 R_s tan(alpha_b) at the radius R_s.
Stated here: the stroke and the displacement of n_p single-acting pistons.
Derived: the torque of one pressurised piston (eqs. 9 and 15 with mu = 0) and,
by integrating it over the pressure half of a revolution, the mean torque,
which sympy shows to be the ideal (p_1 - p_2) D / (2 pi) of any displacement machine.
"""

from __future__ import annotations

from functools import cache

import sympy as sp

from ..core.symbols import sym
from .axial import mean_torque_relation
from .registry import get


def stroke_relation() -> sp.Eq:
    """S = 2 R_s tan(alpha_b): the piston travel between the plate's low and high points."""
    return sp.Eq(sym("S"), 2 * sym("R_s") * sp.tan(sym("alpha_b")))


def piston_area() -> sp.Eq:
    """A_p = pi d_p^2 / 4: the area of a piston of bore d_p."""
    return sp.Eq(sym("A_p"), sp.pi / 4 * sym("d_p") ** 2)


def displacement_relation() -> sp.Eq:
    """D_p = n_p (pi/4) d_p^2 S: each single-acting piston sweeps its bore area through S once a revolution."""
    return sp.Eq(sym("D_p"), sym("n_p") * piston_area().rhs * sym("S"))


@cache
def piston_torque_relation() -> sp.Eq:
    """T = F_A R_s tan(alpha_b) sin(theta): the torque of one pressurised piston, by sympy.

    Eq. (9) with m = 1, S = 2 R_s tan(alpha_b) and r = R_s gives tan(phi); eq. (15)
    with mu = 0 (hydrostatic slippers) gives the torque.
    """
    R_s, phi, mu = sym("R_s"), sym("phi"), sym("mu")
    swash = {sym("m"): 1, sym("S"): stroke_relation().rhs, sym("r"): R_s}
    tan_phi = sp.tan(get(9).coherent.rhs.subs(swash))
    torque = get(15).coherent.rhs.subs(mu, 0).subs(swash)
    return sp.Eq(sym("T"), sp.simplify(torque.subs(sp.tan(phi), tan_phi)))


@cache
def mean_torque() -> sp.Eq:
    """T_bar = n_p / (2 pi) * integral over the pressure half (0, pi) of the piston torque, F_A = dp pi d_p^2/4.

    Raises if it is not the ideal (p_1 - p_2) D_p / (2 pi) with D_p of :func:`displacement_relation`.
    """
    theta = sym("theta")
    dp = sym("p_1") - sym("p_2")
    force = dp * piston_area().rhs
    one = piston_torque_relation().rhs.subs(sym("F_A"), force)
    mean = sp.Eq(sym("T_bar"), sp.simplify(sym("n_p") * sp.integrate(one, (theta, 0, sp.pi)) / (2 * sp.pi)))
    ideal = mean_torque_relation().rhs.subs(sym("D_p"), displacement_relation().rhs).subs(
        sym("S"), stroke_relation().rhs)
    if sp.simplify(mean.rhs - ideal) != 0:
        raise RuntimeError(f"swash-plate mean torque {mean.rhs} is not dp D/(2 pi) = {ideal}")
    return mean
