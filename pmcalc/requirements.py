"""Minimum torque and power to drill rock with a drag bit (paper section 2, eqs. 1-4).

Quantities in, quantities out (oilfield units). Each function converts its
arguments once to coherent SI floats, evaluates the equation lambdified from
sympy (:func:`pmcalc.equations.numeric`), and converts back. Arrays broadcast.

The SI core: each function has a twin ending in ``_si`` that takes and returns
coherent SI floats or arrays (m, Pa, m/rev, rev/s, N m, W) without unit handling,
for other models and benchmarks: :func:`bit_torque_si`, :func:`rock_bit_parameter_si`,
:func:`torque_from_parameter_si`, :func:`depth_of_cut_si`,
:func:`rate_of_penetration_si`, :func:`motor_power_si`, :func:`specific_energy_si`.

References: Raymond, Part I, sec. 2; Teale (1965); Detournay and Defourny (1992).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cache

import numpy as np
import pint
import sympy as sp

from .core.quantities import twin
from .core.symbols import info
from .equations import numeric
from .equations.registry import NumericForm
from .equations.requirements import rock_bit_parameter as _rbp_expr
from .equations.requirements import torque_from_parameter as _torque_from_k_eq

__all__ = [
    "Requirement", "bit_torque", "bit_torque_si", "depth_of_cut", "depth_of_cut_si", "largest_bit", "largest_bit_si",
    "motor_power",
    "motor_power_si", "rate_of_penetration", "rate_of_penetration_si", "requirement", "rock_bit_parameter",
    "rock_bit_parameter_si", "specific_energy", "specific_energy_si", "torque_from_parameter",
    "torque_from_parameter_si",
]


def bit_torque_si(d_b, epsilon, delta, factor=1.0):
    """Eq. (2) on SI floats: T = k_r d_b^2 epsilon delta / 8 (N m; delta in m/rev)."""
    return factor * numeric(2, "T")(d_b=d_b, epsilon=epsilon, delta=delta)


def rock_bit_parameter_si(d_b, epsilon):
    """K_rb = d_b^2 epsilon / 8 on SI floats (N m per m/rev)."""
    return _rbp_numeric()(d_b=d_b, epsilon=epsilon)


def torque_from_parameter_si(K_rb, delta, factor=1.0):
    """T = k_r K_rb delta on SI floats (N m)."""
    return factor * _torque_from_k()(K_rb=K_rb, delta=delta)


def depth_of_cut_si(ROP, N_m):
    """Eq. (3) on SI floats: delta = ROP / N_m (m/rev from m/s and rev/s)."""
    return numeric(3, "delta")(ROP=ROP, N_m=N_m)


def rate_of_penetration_si(delta, N_m):
    """Eq. (3) solved for ROP on SI floats (m/s from m/rev and rev/s)."""
    return numeric(3, "ROP")(delta=delta, N_m=N_m)


def motor_power_si(T, N_m):
    """Eq. (4) on SI floats: P_m = 2 pi T N_m (W from N m and rev/s)."""
    return numeric(4, "P_m")(T=T, N_m=N_m)


def specific_energy_si(T, d_b, delta):
    """Eq. (1) on SI floats: E_s = 8 T / (d_b^2 delta) (Pa)."""
    return numeric(1, "E_s")(T=T, d_b=d_b, delta=delta)


@twin(bit_torque_si, "T", bit_diameter="d_b", ucs="epsilon", depth_of_cut="delta", factor="k_r")
def bit_torque(bit_diameter, ucs, depth_of_cut, *, factor=1.0):
    r"""Minimum torque to drive a drag bit, at minimum specific energy: eq. (2).

    .. math:: T = k_r \left(\frac{d_b^2}{8}\varepsilon\right)\delta

    with the rock's unconfined compressive strength as its intrinsic specific
    energy (Teale 1965; Detournay and Defourny 1992) and ``factor`` k_r >= 1 for
    the conditions that raise it (bottom-hole pressure, bit wear, heterogeneous
    rock; the paper's minimum is k_r = 1).

    References
    ----------
    Raymond, Part I, sec. 2, eq. (2); Teale (1965); Detournay and Defourny (1992).

    Examples
    --------
    An 8 in bit in 44 ksi rock at 0.1 in/rev: 8^2 * 44000 / 8 * 0.1 = 35200 in*lbf.

    >>> from pmcalc import Q_
    >>> from pmcalc.core.units import fmt
    >>> fmt(bit_torque(Q_(8, "in"), Q_(44, "ksi"), Q_(0.1, "in/rev")), "in*lbf")
    '35200 in·lbf'
    """


@twin(rock_bit_parameter_si, "K_rb", bit_diameter="d_b", ucs="epsilon")
def rock_bit_parameter(bit_diameter, ucs):
    r"""The rock-bit interaction parameter of Fig. 1a, the torque per unit depth of cut.

    .. math:: K_{rb} = \frac{\partial T}{\partial \delta} = \frac{d_b^2 \varepsilon}{8}

    obtained by sympy as the derivative of eq. (2) with respect to the depth of cut.

    References
    ----------
    Raymond, Part I, sec. 2, Fig. 1a; Teale (1965).

    Examples
    --------
    >>> from pmcalc import Q_
    >>> from pmcalc.core.units import fmt
    >>> fmt(rock_bit_parameter(Q_(8, "in"), Q_(44, "ksi")), "ft*lbf/(in/rev)")
    '29330 ft·lbf per in/rev'
    """


@cache
def _rbp_numeric():
    return NumericForm(sp.Eq(info("K_rb").symbol, _rbp_expr()), "K_rb")


@cache
def _torque_from_k():
    form = NumericForm(_torque_from_k_eq(), "T")
    if set(form.args) != {"K_rb", "delta"}:
        raise RuntimeError(f"eq. 2 did not reduce to T = K_rb delta: {form.expr}")
    return form


@twin(torque_from_parameter_si, "T", rock_bit_parameter="K_rb", depth_of_cut="delta", factor="k_r")
def torque_from_parameter(rock_bit_parameter, depth_of_cut, *, factor=1.0):
    r"""Torque from the rock-bit parameter and the depth of cut (Fig. 1c).

    .. math:: T = k_r K_{rb} \delta

    eq. (2) with :math:`d_b^2\varepsilon/8` replaced by :math:`K_{rb}` (by sympy substitution).

    References
    ----------
    Raymond, Part I, sec. 2, eq. (2) and Fig. 1c.

    Examples
    --------
    >>> from pmcalc import Q_
    >>> from pmcalc.core.units import fmt
    >>> fmt(torque_from_parameter(Q_(10000, "ft*lbf/(in/rev)"), Q_(0.05, "in/rev")), "ft*lbf")
    '500 ft·lbf'
    """


@twin(depth_of_cut_si, "delta", rate_of_penetration="ROP", rotary_speed="N_m")
def depth_of_cut(rate_of_penetration, rotary_speed):
    r"""Depth of cut per revolution, eq. (3).

    .. math:: \delta = \frac{\mathrm{ROP}}{N_m}
        \quad\Longleftrightarrow\quad
        \delta\,[\mathrm{in/rev}] = \frac{\mathrm{ROP}\,[\mathrm{ft/hr}]}{5 N_m\,[\mathrm{rpm}]}

    The result is a length *per revolution*: convert it with ``.to("in/rev")``;
    pint's ``.to("in")`` would divide it by 2*pi (a revolution is 2*pi rad to pint).

    References
    ----------
    Raymond, Part I, sec. 2, eq. (3).

    Examples
    --------
    >>> from pmcalc import Q_
    >>> depth_of_cut(Q_(60, "ft/hr"), Q_(120, "rpm"))
    <Quantity(0.1, 'inch / turn')>
    """


@twin(rate_of_penetration_si, "ROP", depth_of_cut="delta", rotary_speed="N_m")
def rate_of_penetration(depth_of_cut, rotary_speed):
    r"""Rate of penetration from depth of cut and rotary speed, eq. (3) solved for ROP.

    .. math:: \mathrm{ROP} = \delta N_m

    References
    ----------
    Raymond, Part I, sec. 2, eq. (3) and Fig. 1b.

    Examples
    --------
    >>> from pmcalc import Q_
    >>> rate_of_penetration(Q_(0.1, "in/rev"), Q_(120, "rpm"))
    <Quantity(60.0, 'foot / hour')>
    """


@twin(motor_power_si, "P_m", torque="T", rotary_speed="N_m")
def motor_power(torque, rotary_speed):
    r"""Rotary power delivered by the motor, eq. (4).

    .. math:: P_m = 2\pi T N_m
        \quad\Longleftrightarrow\quad
        P_m\,[\mathrm{hp}] = \frac{2\pi\,T\,[\mathrm{ft\,lbf}]\,N_m\,[\mathrm{rpm}]}{60\cdot 550}

    References
    ----------
    Raymond, Part I, sec. 2, eq. (4) and Fig. 1d.

    Examples
    --------
    The oilfield rule hp = T rpm / 5252:

    >>> from pmcalc import Q_
    >>> round(motor_power(Q_(5252.113, "ft*lbf"), Q_(100, "rpm")).magnitude, 3)
    100.0
    """


@twin(specific_energy_si, "E_s", torque="T", bit_diameter="d_b", depth_of_cut="delta")
def specific_energy(torque, bit_diameter, depth_of_cut):
    r"""Specific energy of rotary drilling, eq. (1).

    .. math:: E_s = \frac{\int_0^{2\pi} T\,d\theta}{V_r} = \frac{8 T}{d_b^2 \delta}

    the rotary work of one revolution over the rock volume it removes.

    References
    ----------
    Raymond, Part I, sec. 2, eq. (1); Teale (1965).

    Examples
    --------
    >>> from pmcalc import Q_
    >>> specific_energy(Q_(35200, "in*lbf"), Q_(8, "in"), Q_(0.1, "in/rev")).to("ksi")
    <Quantity(44.0, 'kip_per_square_inch')>
    """


def largest_bit_si(T, epsilon, delta, factor=1.0):
    """Eq. (2) solved for the bit diameter on SI floats: the largest bit a torque T turns (m)."""
    return numeric(2, "d_b")(T=T / factor, epsilon=epsilon, delta=delta)


@twin(largest_bit_si, "d_b", torque=("T", {"low": 0.0}), ucs="epsilon", depth_of_cut="delta", factor="k_r")
def largest_bit(torque, ucs, depth_of_cut, *, factor=1.0):
    r"""The largest drag bit a torque turns in a rock at a depth of cut: eq. (2) solved for the diameter.

    .. math:: d_b = \sqrt{\frac{8 T}{k_r \varepsilon \delta}}

    Examples
    --------
    35200 in*lbf turns an 8 in bit in 44 ksi rock at 0.1 in/rev:

    >>> from pmcalc import Q_
    >>> round(largest_bit(Q_(35200, "in*lbf"), Q_(44, "ksi"), Q_(0.1, "in/rev")).to("in").m, 9)
    8.0
    """


@dataclass(frozen=True)
class Requirement:
    """The minimum motor requirement at one operating condition (the nomograph's answer)."""

    bit_diameter: pint.Quantity
    ucs: pint.Quantity
    rate_of_penetration: pint.Quantity
    rotary_speed: pint.Quantity
    factor: float
    rock_bit_parameter: pint.Quantity
    depth_of_cut: pint.Quantity
    torque: pint.Quantity
    power: pint.Quantity


def requirement(bit_diameter, ucs, rate_of_penetration, rotary_speed, *, factor=1.0):
    """Work the paper's four-step nomograph: d^2 eps/8, depth of cut, torque, power.

    Step 1 is :func:`rock_bit_parameter` (Fig. 1a), step 2 :func:`depth_of_cut`
    (Fig. 1b, eq. 3), step 3 :func:`bit_torque` (Fig. 1c, eq. 2) and step 4
    :func:`motor_power` (Fig. 1d, eq. 4). Arguments as for those functions.

    Returns
    -------
    Requirement

    References
    ----------
    Raymond, Part I, sec. 2, Fig. 1 and the procedure after it.

    Examples
    --------
    >>> from pmcalc import Q_
    >>> r = requirement(Q_(8, "in"), Q_(44, "ksi"), Q_(60, "ft/hr"), Q_(120, "rpm"))
    >>> round(r.torque.to("ft*lbf").magnitude, 1), round(r.power.to("hp").magnitude, 2)
    (2933.3, 67.02)
    """
    delta = depth_of_cut(rate_of_penetration, rotary_speed)
    torque = bit_torque(bit_diameter, ucs, delta, factor=factor)
    return Requirement(
        bit_diameter=bit_diameter, ucs=ucs, rate_of_penetration=rate_of_penetration,
        rotary_speed=rotary_speed, factor=float(np.asarray(factor)) if np.ndim(factor) == 0 else factor,
        rock_bit_parameter=rock_bit_parameter(bit_diameter, ucs),
        depth_of_cut=delta, torque=torque, power=motor_power(torque, rotary_speed),
    )
