"""Water, the default drilling fluid: density, bulk moduli, viscosity, vapour pressure and speed of sound.

The properties come from the IAPWS formulations as CoolProp implements them:
IAPWS-95 (Wagner and Pruss 2002) for the equation of state (density, speed of
sound, compressibility, the saturation line) and IAPWS 2008 (Huber et al. 2009)
for the viscosity. At geothermal temperatures water softens and thins strongly,
so a motor model takes them at its operating point instead of at room temperature.

Which bulk modulus: a motor chamber is compressed in milliseconds, too fast for
heat to leave the fluid, so the compression is close to isentropic and the
modulus it sees is K_s = rho w^2 (w the speed of sound). That is
:attr:`WaterSI.bulk_modulus`. The isothermal K_T = 1/kappa_T, for slow
compression, is smaller by the factor c_p/c_v; the gap grows with temperature (at
20 degC under 1 %, at 300 degC and 10 MPa almost a factor of two) and is given too as
:attr:`WaterSI.isothermal_bulk_modulus`.

Validity as used here: liquid water from 0 degC to 370 degC (3.8 K below the
critical point, 373.946 degC), at an absolute pressure above the vapour pressure
(below it the water flashes to steam, which these functions refuse) and at most
100 MPa (a conservative bound for IAPWS 2008). Between 0 degC and the triple point
(0.01 degC) the vapour pressure is IAPWS-97's (its saturation-pressure equation,
eq. 30 of Wagner et al. 2000, evaluated here); it agrees with IAPWS-95 to 4e-6 at
the triple point.

The SI core is :func:`water_si` and :func:`vapour_pressure_si` (K, Pa in; SI
floats out; both cached); :func:`water` and :func:`vapour_pressure` take and
return quantities, and broadcast over arrays point by point.

Until pmcalc 0.1 the same formulations came from the ``iapws`` package (GPL-3.0);
CoolProp (MIT) gives the same numbers to within 1e-10 (``tests/test_fluid.py``
keeps reference values computed with iapws 1.5.5) in about a fiftieth of the time (0.13 ms a state).

References: Wagner and Pruss (2002); IAPWS R6-95(2018); Huber et al. (2009),
IAPWS R12-08; Wagner et al. (2000), IAPWS-IF97; Bell et al. (2014), CoolProp.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields
from functools import lru_cache

import numpy as np
import pint
from CoolProp import CoolProp as _cp

from ..core.quantities import arg, result, twin
from ..core.symbols import info
from ..core.units import Q_, require_range, sigfig, to_magnitude

T_MIN = 273.15
"""Lowest temperature accepted (K): 0 degC."""
T_MAX = 643.15
"""Highest temperature accepted (K): 370 degC, liquid below the critical point 647.096 K."""
P_MAX = 100e6
"""Highest absolute pressure accepted (Pa): 100 MPa."""

_T_TRIPLE = 273.16  # K; IAPWS-95's saturation line (and CoolProp's water) starts at the triple point
_RHO_HIGH = 1250.0  # kg/m3: denser than the liquid at P_MAX anywhere in [T_MIN, T_MAX]
_WHY_T = "the liquid below the critical point, 373.946 degC"
_WHY_P = "absolute; the IAPWS formulations as used here are taken to 100 MPa"


@dataclass(frozen=True)
class WaterSI:
    """Properties of liquid water (or of a drilling mud, :meth:`DrillingMud.state_si`) at one state, SI floats.

    density (kg/m3), bulk_modulus (isentropic, rho w^2, Pa), isothermal_bulk_modulus
    (1/kappa_T, Pa), viscosity (dynamic, Pa s; a mud's plastic viscosity), vapour_pressure (Pa),
    speed_of_sound (m/s), yield_stress (the Bingham yield stress tau_y, Pa: 0 for water, a Newtonian fluid).
    """

    density: float
    bulk_modulus: float
    isothermal_bulk_modulus: float
    viscosity: float
    vapour_pressure: float
    speed_of_sound: float
    yield_stress: float = 0.0


@dataclass(frozen=True)
class Water:
    """Properties of liquid water at a temperature and pressure, as quantities in the report's units.

    ``bulk_modulus`` is the isentropic one (what a fast chamber compression sees),
    ``isothermal_bulk_modulus`` the slow one; see :mod:`pmcalc.fluid`.
    """

    temperature: pint.Quantity
    pressure: pint.Quantity
    density: pint.Quantity
    bulk_modulus: pint.Quantity
    isothermal_bulk_modulus: pint.Quantity
    viscosity: pint.Quantity
    vapour_pressure: pint.Quantity
    speed_of_sound: pint.Quantity

    def describe(self) -> str:
        """One line: the state and its properties to 4 significant digits (one state, not arrays)."""
        if np.ndim(self.temperature.m) or np.ndim(self.pressure.m):
            raise ValueError("describe() summarises one state; this Water holds arrays: index them first")
        return (f"water at {sigfig(self.temperature.to('degC').m)} degC, {sigfig(self.pressure.to('psi').m)} psi: "
                f"rho = {sigfig(self.density.to('lb/gal').m)} lb/gal "
                f"({sigfig(self.density.to('kg/m**3').m)} kg/m3), "
                f"K_s = {sigfig(self.bulk_modulus.to('psi').m)} psi (isentropic), "
                f"K_T = {sigfig(self.isothermal_bulk_modulus.to('psi').m)} psi, "
                f"mu = {sigfig(self.viscosity.to('cP').m)} cP, "
                f"p_v = {sigfig(self.vapour_pressure.to('psi').m)} psi, "
                f"w = {sigfig(self.speed_of_sound.to('ft/s').m)} ft/s")


def _check_temperature_si(T) -> float:
    T = float(T)
    if not T_MIN <= T <= T_MAX:  # NaN fails too
        raise ValueError(f"T = {T!r} K is outside the valid range [{T_MIN}, {T_MAX}] K "
                         f"(0 to 370 degC, {_WHY_T})")
    return T


def _state():
    """A CoolProp IAPWS-95 state of water (one per call: an AbstractState is not thread-safe)."""
    return _cp.AbstractState("HEOS", "Water")


# IAPWS-IF97 (Wagner et al. 2000), region 4: the coefficients n1..n10 of the saturation-pressure equation.
_IF97_N = (0.11670521452767e4, -0.72421316703206e6, -0.17073846940092e2, 0.12020824702470e5,
           -0.32325550322333e7, 0.14915108613530e2, -0.48232657361591e4, 0.40511340542057e6,
           -0.23855557567849, 0.65017534844798e3)


def _if97_saturation_pressure(T: float) -> float:
    """IAPWS-IF97's saturation pressure (Pa) at T (K), its eq. 30: used only below the triple point."""
    n = _IF97_N
    theta = T + n[8] / (T - n[9])
    a = theta * theta + n[0] * theta + n[1]
    b = n[2] * theta * theta + n[3] * theta + n[4]
    c = n[5] * theta * theta + n[6] * theta + n[7]
    return (2 * c / (-b + math.sqrt(b * b - 4 * a * c))) ** 4 * 1e6


@lru_cache(maxsize=4096)
def _saturation(T: float):
    """(vapour pressure Pa, saturated liquid density kg/m3, its dp/drho at constant T in Pa m3/kg)."""
    sat = _state()
    sat.update(_cp.QT_INPUTS, 0.0, max(T, _T_TRIPLE))  # the Maxwell criterion solved on IAPWS-95
    p_sat = sat.p()
    if T < _T_TRIPLE:
        # 0 degC to the triple point: IAPWS-95's saturation line starts at 273.16 K.
        p_sat = _if97_saturation_pressure(T)
    return float(p_sat), float(sat.rhomass()), float(sat.first_partial_deriv(_cp.iP, _cp.iDmass, _cp.iT))


def vapour_pressure_si(T):
    """Vapour (saturation) pressure of water in Pa at ``T`` in K (273.15 to 643.15 K), IAPWS-95.

    >>> round(vapour_pressure_si(473.15) / 1e6, 4)
    1.5549
    """
    return _saturation(_check_temperature_si(T))[0]


def _liquid_state(T: float, p: float, p_sat: float, rho_sat: float, slope_sat: float):
    """The IAPWS-95 state (a CoolProp AbstractState) of the liquid at T (K) and p (Pa), p > p_sat.

    CoolProp's own (T, p) flash refuses pressures within 1e-6 of the saturation
    pressure (and a (T, p) solve there can land on the vapour root). Here p(rho) is
    solved on the liquid branch: Newton's method on IAPWS-95's (T, rho) states,
    safeguarded by bisection in a bracket [saturated liquid, 1250 kg/m3], started
    from CoolProp's (T, p) density where it gives one.
    """
    lo = rho_sat if T >= _T_TRIPLE else rho_sat - 0.01  # p(lo) <= p_sat < p: the liquid is denser
    hi = _RHO_HIGH
    state = _state()
    try:
        state.update(_cp.PT_INPUTS, p, T)
        rho = float(state.rhomass())
    except ValueError:  # next to the saturation line or below the triple point: start from saturation
        rho = lo
    if not lo < rho < hi:  # the vapour, or no start: step from saturation
        rho = rho_sat + (p - p_sat) / slope_sat
        if not lo < rho < hi:
            rho = 0.5 * (lo + hi)
    for _ in range(100):
        state.update(_cp.DmassT_INPUTS, rho, T)
        excess = state.p() - p
        if excess > 0:
            hi = rho
        else:
            lo = rho
        slope = state.first_partial_deriv(_cp.iP, _cp.iDmass, _cp.iT)
        new = rho - excess / slope if slope > 0 else 0.5 * (lo + hi)
        if not lo <= new <= hi:
            new = 0.5 * (lo + hi)
        if abs(new - rho) <= 1e-12 * rho:
            return state
        rho = new
    raise RuntimeError(f"IAPWS-95 density at T = {T!r} K, p = {p!r} Pa did not converge")


_POSITIVE_FIELDS = tuple(f.name for f in fields(WaterSI) if f.name != "yield_stress")  # water's yield stress is 0


@lru_cache(maxsize=4096)
def water_si(T, p) -> WaterSI:
    r"""Properties of liquid water at temperature ``T`` (K) and absolute pressure ``p`` (Pa), SI floats.

    .. math:: K_s = \rho w^2, \qquad K_T = 1/\kappa_T, \qquad K_s / K_T = c_p / c_v

    ``bulk_modulus`` is the isentropic K_s: a motor chamber compressed in
    milliseconds exchanges almost no heat with its walls, so the pressure rise per
    unit volume change is the isentropic one. ``isothermal_bulk_modulus`` K_T is
    the slow (constant-temperature) one, smaller, and more so the hotter the water.

    Density, speed of sound and isothermal compressibility are IAPWS-95 (the
    density solved for on the liquid branch), the viscosity IAPWS 2008 at that
    density and temperature (CoolProp's water viscosity, with its critical
    enhancement), the vapour pressure IAPWS-95's saturation line (IAPWS-97 below
    the triple point). The result is cached (models ask once per operating point;
    one call takes well under a millisecond uncached), so ``T`` and ``p`` are scalars.

    Parameters
    ----------
    T : float, K, in [273.15, 643.15] (0 to 370 degC)
    p : float, Pa absolute, above the vapour pressure at ``T`` and at most 1e8

    Returns
    -------
    WaterSI

    Raises
    ------
    ValueError
        outside those ranges; at or below the vapour pressure the water would boil (flash).

    References
    ----------
    Wagner and Pruss (2002), IAPWS-95; Huber et al. (2009), IAPWS 2008 viscosity;
    CoolProp (Bell et al. 2014).

    Examples
    --------
    Water at 20 degC and 0.1 MPa:

    >>> w = water_si(293.15, 0.1e6)
    >>> round(w.density, 1), round(w.isothermal_bulk_modulus / 1e9, 3), round(w.bulk_modulus / 1e9, 3)
    (998.2, 2.179, 2.193)
    >>> round(w.viscosity * 1e3, 4), round(w.speed_of_sound, 1)
    (1.0016, 1482.3)
    """
    T = _check_temperature_si(T)
    p = float(p)
    if not 0 < p <= P_MAX:
        raise ValueError(f"p = {p!r} Pa is outside the valid range (0, {P_MAX:g}] Pa ({_WHY_P})")
    p_sat, rho_sat, slope_sat = _saturation(T)
    if p <= p_sat:
        raise ValueError(f"p = {p!r} Pa is at or below the vapour pressure of water at T = {T!r} K, "
                         f"{p_sat:.6g} Pa: the water would boil (flash)")
    state = _liquid_state(T, p, p_sat, rho_sat, slope_sat)
    rho, w = state.rhomass(), state.speed_sound()
    props = WaterSI(
        density=float(rho),
        bulk_modulus=float(rho * w**2),
        isothermal_bulk_modulus=float(1.0 / state.isothermal_compressibility()),  # kappa_T in 1/Pa
        viscosity=float(state.viscosity()),
        vapour_pressure=p_sat,
        speed_of_sound=float(w),
    )
    if not all(np.isfinite(v) and v > 0 for v in (getattr(props, name) for name in _POSITIVE_FIELDS)):
        raise RuntimeError(f"IAPWS-95 gave no liquid state at T = {T!r} K, p = {p!r} Pa: {props}")
    return props


def _temperature(value, name: str = "temperature"):
    """Quantity (°C), temperature of the water (T_f), valid [0, 370] °C: the liquid below the critical point

    The temperature as K, the message in degC. Through :func:`pmcalc.core.units.to_magnitude` and
    :func:`~pmcalc.core.units.require_range` (what :func:`pmcalc.core.quantities.arg` does) because arg's message
    scales the offset unit degC as if it were a factor.
    """
    meta = info("T_f")
    T = to_magnitude(value, name, meta.si, meta.unit, meaning=f"T_f, {meta.meaning}")
    try:
        require_range(T - 273.15, name, "degC", 0.0, 370.0, True, True)
    except ValueError as err:
        raise ValueError(f"{err} ({_WHY_T})") from None
    return T


def _pressure(value, name: str = "pressure"):
    try:
        return arg(value, name, "P", low=0.0, high=P_MAX, high_inclusive=True)
    except ValueError as err:
        raise ValueError(f"{err} ({_WHY_P})") from None


def _boiling(p, T, p_sat, name: str = "pressure"):
    """Refuse the first point where the pressure does not exceed the vapour pressure."""
    p, T, p_sat = np.broadcast_arrays(p, T, p_sat)
    bad = np.flatnonzero(~(p > p_sat).ravel())
    if bad.size:
        i = bad[0]
        where = "" if p.ndim == 0 else f" (element {i})"
        psi = Q_(1.0, "Pa").to("psi").m
        raise ValueError(
            f"{name} = {sigfig(p.ravel()[i] * psi)} psi{where} is at or below the vapour pressure of water at "
            f"{sigfig(T.ravel()[i] - 273.15)} degC, {sigfig(p_sat.ravel()[i] * psi)} psi: the water would boil "
            f"(flash); the absolute pressure must exceed the vapour pressure")


# One state at a time (CoolProp's saturation solve, cached per temperature): pointwise over arrays.
@twin(vapour_pressure_si, "p_v", pointwise=True, temperature=_temperature)
def vapour_pressure(temperature):
    """Vapour (saturation) pressure of water: below it liquid water boils.

    IAPWS-95's saturation line (the Maxwell criterion, solved by CoolProp;
    IAPWS-97's below the triple point, 0.01 degC). Arrays broadcast. The pressure is absolute.

    References
    ----------
    Wagner and Pruss (2002), IAPWS-95; CoolProp (Bell et al. 2014).

    Examples
    --------
    >>> from pmcalc import Q_
    >>> round(vapour_pressure(Q_(200, "degC")).to("MPa").m, 4), round(vapour_pressure(Q_(300, "degC")).to("MPa").m, 3)
    (1.5549, 8.588)

    Water at 100 degC boils a little above one atmosphere (101.325 kPa) on the ITS-90 scale:

    >>> round(vapour_pressure(Q_(100, "degC")).to("kPa").m, 2)
    101.42
    """


def water(temperature, pressure):
    """Properties of liquid water (the drilling fluid) at a temperature and absolute pressure.

    Density, isentropic and isothermal bulk modulus, viscosity, vapour pressure and
    speed of sound, from IAPWS-95 and IAPWS 2008 by :func:`water_si` (cached).
    ``bulk_modulus`` is the isentropic rho w^2, the one a chamber compressed in
    milliseconds sees; ``isothermal_bulk_modulus`` is 1/kappa_T. Arrays broadcast
    (point by point).

    Parameters
    ----------
    temperature : Quantity, temperature, 0 to 370 degC
    pressure : Quantity, pressure, absolute, above the vapour pressure and at most 100 MPa

    Returns
    -------
    Water (density in lb/gal, moduli and pressures in psi, viscosity in cP, speed of sound in ft/s)

    Raises
    ------
    ValueError
        a temperature or pressure out of range, or a pressure at or below the vapour
        pressure (the water would boil, flash); TypeError for a bare number,
        pint.DimensionalityError for a wrong unit.

    References
    ----------
    Wagner and Pruss (2002), IAPWS-95; Huber et al. (2009), IAPWS 2008 viscosity;
    CoolProp (Bell et al. 2014).

    Examples
    --------
    >>> from pmcalc import Q_
    >>> print(water(Q_(20, "degC"), Q_(0.1, "MPa")).describe())
    water at 20 degC, 14.5 psi: rho = 8.33 lb/gal (998.2 kg/m3), K_s = 318100 psi (isentropic), \
K_T = 316000 psi, mu = 1.002 cP, p_v = 0.3393 psi, w = 4863 ft/s
    >>> hot = water(Q_(300, "degC"), Q_(10, "MPa"))
    >>> round(hot.density.to("kg/m**3").m, 1), round((hot.bulk_modulus / hot.isothermal_bulk_modulus).m, 2)
    (715.3, 1.86)
    """
    T = _temperature(temperature)
    p = _pressure(pressure)
    T, p = np.broadcast_arrays(T, p)
    p_sat = np.vectorize(vapour_pressure_si, otypes=[float])(T)
    _boiling(p, T, p_sat)
    states = [water_si(float(t), float(q)) for t, q in zip(T.ravel(), p.ravel(), strict=True)]

    def field(name):
        return np.array([getattr(s, name) for s in states], dtype=float).reshape(T.shape)

    return Water(
        temperature=result(T, "T_f"), pressure=result(p, "P"),
        density=result(field("density"), "rho"),
        bulk_modulus=result(field("bulk_modulus"), "beta_f"),
        isothermal_bulk_modulus=result(field("isothermal_bulk_modulus"), "beta_f"),
        viscosity=result(field("viscosity"), "mu_f"),
        vapour_pressure=result(field("vapour_pressure"), "p_v"),
        speed_of_sound=result(field("speed_of_sound"), "w_s"),
    )
