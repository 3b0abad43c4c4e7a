"""The flow laws of a Bingham plastic: the Buckingham-Reiner law of a narrow slot
(:func:`bingham_slot_flow_si`), the Hedstrom and Bingham-Reynolds numbers (:func:`hedstrom_number_si`,
:func:`bingham_reynolds_si`) and Hanks' laminar-turbulent transition (:func:`hanks_critical_reynolds`).

SI floats or arrays in and out; each argument is checked by name.

References: Hanks (1963); Bird, Stewart and Lightfoot (2002); Bourgoyne et al. (1986).
"""

from __future__ import annotations

import math

import numpy as np

_HANKS = 16800.0  # Hanks (1963): x_c / (1 - x_c)^3 = He / 16800


def _si_arrays(**named):
    """The arguments as float arrays, broadcast together; a TypeError names one that is not a number."""
    arrays = {}
    for name, value in named.items():
        try:
            arrays[name] = np.asarray(value, dtype=float)
        except (TypeError, ValueError):
            raise TypeError(f"{name} = {value!r} is not a number (an SI float or an array of them)") from None
    return dict(zip(arrays, np.broadcast_arrays(*arrays.values()), strict=True))


def _require_all(name: str, values, low: float, unit: str, *, low_open: bool = True) -> None:
    """A ValueError naming the first element of ``values`` that is not finite and above (at least) ``low``."""
    ok = np.isfinite(values) & ((values > low) if low_open else (values >= low))
    if not np.all(ok):
        bad = float(np.asarray(values).ravel()[np.flatnonzero(~ok.ravel())[0]])
        unit = f" {unit}" if unit else ""
        bound = "" if low == -math.inf else f" and {'>' if low_open else '>='} {low:g}{unit}"
        raise ValueError(f"{name} = {bad!r}{unit} must be finite{bound}")


def _out(value):
    return float(value) if np.ndim(value) == 0 else value


def bingham_slot_flow_si(dp, width, gap, length, plastic_viscosity, yield_stress):
    r"""Laminar flow rate (m3/s) of a Bingham plastic through a narrow slot: the Buckingham-Reiner law.

    The slot is two parallel plates ``gap`` h apart, ``width`` W wide and ``length`` L long (h << W), the
    pressure drop ``dp`` along it (Pa, signed: the flow follows it). With the threshold a = 2 tau_y L / h (the
    pressure drop at which the wall shear stress h dp / (2 L) reaches the yield stress),

    .. math::
        Q = \frac{W h^3 \Delta p}{12 \mu_p L}
            \left(1 - \frac{3}{2} \frac{a}{|\Delta p|} + \frac{1}{2} \left(\frac{a}{|\Delta p|}\right)^3\right)
        \quad (|\Delta p| > a), \qquad Q = 0 \quad (|\Delta p| \le a)

    At the threshold the flow and its slope d Q / d dp both go to zero (the plug fills the gap). At tau_y = 0
    it is exactly the Newtonian slot law W h^3 dp / (12 mu L). Arrays broadcast; scalars give a float.

    References
    ----------
    Bird, Stewart and Lightfoot, *Transport Phenomena*, 2nd ed. (2002), the Bingham fluid between parallel
    plates; Bourgoyne, Millheim, Chenevert and Young, *Applied Drilling Engineering* (1986), ch. 4, the
    narrow-slot approximation of laminar Bingham flow.

    Examples
    --------
    The bentonite mud (15 cP, 4.788 Pa) through a 25 um by 0.1 m slot 50 mm long: the threshold is
    a = 2 * 4.788 * 0.05 / 25e-6 = 19.15 kPa; at 1 MPa it passes 0.1686 mL/s, 2.9 % under the Newtonian
    0.1736 mL/s:

    >>> q = bingham_slot_flow_si(1e6, 0.1, 25e-6, 0.05, 0.015, 4.788)
    >>> round(q * 1e6, 4), round(bingham_slot_flow_si(1e6, 0.1, 25e-6, 0.05, 0.015, 0.0) * 1e6, 4)
    (0.1686, 0.1736)
    >>> bingham_slot_flow_si(19e3, 0.1, 25e-6, 0.05, 0.015, 4.788)  # below the threshold: no flow
    0.0
    """
    a = _si_arrays(dp=dp, width=width, gap=gap, length=length, plastic_viscosity=plastic_viscosity,
                   yield_stress=yield_stress)
    _require_all("dp", a["dp"], -math.inf, "Pa")
    for name in ("width", "gap", "length"):
        _require_all(name, a[name], 0.0, "m")
    _require_all("plastic_viscosity", a["plastic_viscosity"], 0.0, "Pa s")
    _require_all("yield_stress", a["yield_stress"], 0.0, "Pa", low_open=False)
    h, L, dp = a["gap"], a["length"], a["dp"]
    threshold = 2.0 * a["yield_stress"] * L / h
    size = np.abs(dp)
    flows = size > threshold
    s = np.where(flows, threshold / np.where(flows, size, 1.0), 1.0)  # a / |dp|, no division by zero
    q = a["width"] * h**3 * dp / (12.0 * a["plastic_viscosity"] * L) * (1.0 - 1.5 * s + 0.5 * s**3)
    return _out(np.where(flows, q, 0.0))


def hedstrom_number_si(density, yield_stress, plastic_viscosity, diameter):
    r"""The Hedstrom number of a Bingham plastic in a pipe (or a hydraulic diameter) D, dimensionless.

    .. math:: He = \frac{\rho \tau_y D^2}{\mu_p^2}

    The product of the Bingham (yield) number tau_y D / (mu_p v) and the Reynolds number rho v D / mu_p: the
    yield stress's share of the flow, free of the velocity (Hedstrom 1952; Hanks 1963; Bourgoyne et al. 1986,
    ch. 4). Arrays broadcast.

    >>> round(hedstrom_number_si(1198.26, 4.788, 0.015, 0.05))
    63747
    """
    a = _si_arrays(density=density, yield_stress=yield_stress, plastic_viscosity=plastic_viscosity,
                   diameter=diameter)
    _require_all("density", a["density"], 0.0, "kg/m3")
    _require_all("yield_stress", a["yield_stress"], 0.0, "Pa", low_open=False)
    _require_all("plastic_viscosity", a["plastic_viscosity"], 0.0, "Pa s")
    _require_all("diameter", a["diameter"], 0.0, "m")
    return _out(a["density"] * a["yield_stress"] * a["diameter"] ** 2 / a["plastic_viscosity"] ** 2)


def bingham_reynolds_si(density, velocity, diameter, plastic_viscosity):
    r"""The Reynolds number of a Bingham plastic on its plastic viscosity, dimensionless.

    .. math:: Re = \frac{\rho |v| D}{\mu_p}

    ``velocity`` the mean velocity (m/s; its sign, the direction, does not matter), ``diameter`` the pipe's or
    the hydraulic diameter (m). Laminar below :func:`hanks_critical_reynolds` of the Hedstrom number
    (Bourgoyne et al. 1986, ch. 4). Arrays broadcast.

    >>> round(bingham_reynolds_si(1198.26, 2.0, 0.05, 0.015))
    7988
    """
    a = _si_arrays(density=density, velocity=velocity, diameter=diameter, plastic_viscosity=plastic_viscosity)
    _require_all("density", a["density"], 0.0, "kg/m3")
    _require_all("velocity", a["velocity"], -math.inf, "m/s")
    _require_all("diameter", a["diameter"], 0.0, "m")
    _require_all("plastic_viscosity", a["plastic_viscosity"], 0.0, "Pa s")
    return _out(a["density"] * np.abs(a["velocity"]) * a["diameter"] / a["plastic_viscosity"])


def hanks_critical_reynolds(hedstrom):
    r"""The Reynolds number (on the plastic viscosity) where a Bingham plastic's pipe flow turns turbulent.

    Hanks (1963), *The laminar-turbulent transition for fluids with a yield stress*, AIChE J. 9, 306: with x_c
    the ratio of the yield stress to the wall shear stress at the transition,

    .. math::
        \frac{x_c}{(1 - x_c)^3} = \frac{He}{16800}, \qquad
        Re_c = \frac{He}{8 x_c} \left(1 - \frac{4}{3} x_c + \frac{1}{3} x_c^4\right)
             = 700 \, \frac{x_c^2 + 2 x_c + 3}{1 - x_c}

    (the second form eliminates He with the first and factors 1 - 4/3 x + 1/3 x^4 = (1 - x)^2 (x^2 + 2x + 3) / 3:
    it is exactly 2100, the Newtonian limit, at He = 0, continuous there with no threshold needed, and exact as
    x_c -> 1). x_c is found by bisection on u = 1 - x_c in (0, 1], where He/16800 u^3 + u - 1 rises from -1 to
    He/16800 >= 0: a bracketing solve that cannot fail, to the last bit of u. Re_c rises with He, about as
    4200 (He/16800)^(1/3) at large He. Scalars give a float; arrays work element by element.

    >>> hanks_critical_reynolds(0.0), round(hanks_critical_reynolds(1e4)), round(hanks_critical_reynolds(1e5))
    (2100.0, 3329, 6816)
    """
    try:
        he = np.asarray(hedstrom, dtype=float)
    except (TypeError, ValueError):
        raise TypeError(f"hedstrom = {hedstrom!r} is not a number (a float or an array of them)") from None
    _require_all("hedstrom", he, 0.0, "", low_open=False)
    y = he / _HANKS
    lo, hi = np.zeros_like(y), np.ones_like(y)  # the root u of y u^3 + u - 1 lies in (lo, hi]
    for _ in range(1100):  # each halves the bracket: float64 bisection on (0, 1] settles within ~1075 steps
        mid = 0.5 * (lo + hi)
        done = (mid == lo) | (mid == hi)
        if np.all(done):
            break
        above = y * mid**3 + mid - 1.0 >= 0.0
        hi = np.where(above, mid, hi)
        lo = np.where(above, lo, mid)
    u = hi
    return _out(700.0 * (u * u - 4.0 * u + 6.0) / u)
