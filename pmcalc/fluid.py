"""The drilling fluid: water (the default), and water-based muds; density, bulk moduli, viscosity, vapour pressure,
speed of sound, and the Bingham-plastic flow laws of a mud.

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

A drilling mud (:class:`DrillingMud`, the muds of ``data/fluids.toml`` by :func:`mud`) is that water with
suspended solids, a Bingham plastic: :meth:`DrillingMud.state_si` gives its state as a :class:`WaterSI` (the
mixture's density and Wood's moduli, the plastic viscosity following the water's, the yield stress), and
:func:`fluid_state_si` either fluid's. The flow laws of a Bingham plastic are :func:`bingham_slot_flow_si` (the
Buckingham-Reiner law of a narrow slot), :func:`hedstrom_number_si`, :func:`bingham_reynolds_si` and Hanks'
laminar-turbulent transition :func:`hanks_critical_reynolds`.

References: Wagner and Pruss (2002); IAPWS R6-95(2018); Huber et al. (2009),
IAPWS R12-08; Wagner et al. (2000), IAPWS-IF97; Bell et al. (2014), CoolProp;
Wood (1930); Alderman et al. (1988); Hanks (1963); Bird, Stewart and Lightfoot (2002);
Bourgoyne et al. (1986).
"""

from __future__ import annotations

import math
import numbers
from dataclasses import dataclass, fields
from functools import lru_cache

import numpy as np
import pint
from CoolProp import CoolProp as _cp

from .core.data import DataError, load_parameters
from .core.quantities import arg, result
from .core.symbols import info
from .core.units import Q_, require_range, sigfig, to_magnitude

__all__ = ["P_MAX", "T_MAX", "T_MIN", "DrillingMud", "Water", "WaterSI", "bingham_reynolds_si",
           "bingham_slot_flow_si", "fluid_state_si", "hanks_critical_reynolds", "hedstrom_number_si", "mud", "muds",
           "vapour_pressure", "vapour_pressure_si", "water", "water_si"]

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
    """A temperature quantity as K, inside [0, 370] degC, the message in degC.

    Through :func:`pmcalc.core.units.to_magnitude` and :func:`~pmcalc.core.units.require_range`
    (what :func:`pmcalc.core.quantities.arg` does) because arg's message scales the
    offset unit degC as if it were a factor.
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


def vapour_pressure(temperature):
    """Vapour (saturation) pressure of water: below it liquid water boils.

    IAPWS-95's saturation line (the Maxwell criterion, solved by CoolProp;
    IAPWS-97's below the triple point, 0.01 degC). Arrays broadcast.

    Parameters
    ----------
    temperature : Quantity, temperature, 0 to 370 degC

    Returns
    -------
    Quantity in psi (absolute)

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
    T = _temperature(temperature)
    p_sat = np.vectorize(vapour_pressure_si, otypes=[float])(T)
    return result(p_sat, "p_v")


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


# -- drilling muds ---------------------------------------------------------------------------------------------------

_T_REF = 293.15  # K, 20 degC: the reference state of a mud's data
_P_REF = 101325.0  # Pa, one atmosphere
_RHO_MUD_MAX = 2300.0  # kg/m3, about 19.2 lb/gal
_PV_MAX = 0.2  # Pa s, 200 cP
_YP_MAX = 50.0  # Pa, about 104 lbf/100ft^2
_RHO_SOLIDS_MAX = 5000.0  # kg/m3
_HANKS = 16800.0  # Hanks (1963): x_c / (1 - x_c)^3 = He / 16800
_PA_PER_LBF_100FT2 = Q_(1.0, "lbf/ft**2").to("Pa").m / 100.0  # 1 lbf/100ft^2 in Pa (0.4788)


def _reference_water() -> WaterSI:
    """The base water at the reference state of a mud's data, 20 degC and 1 atm."""
    return water_si(_T_REF, _P_REF)


def _require(name: str, value: float, low: float, high: float, unit: str, why: str, *, low_open: bool = True,
             high_open: bool = False) -> None:
    """A ValueError naming the parameter, its value and the valid range unless low < (<=) value <= (<) high."""
    above = low < value if low_open else low <= value
    below = value < high if high_open else value <= high
    if not (above and below):  # NaN fails both
        interval = f"{'(' if low_open else '['}{low:g}, {high:g}{')' if high_open else ']'}"
        raise ValueError(f"{name} = {value!r} {unit} is outside the valid range {interval} {unit} ({why})")


@dataclass(frozen=True)
class DrillingMud:
    """A water-based drilling mud: its base water (IAPWS-95) and suspended solids, a Bingham plastic. SI floats.

    The fields are the mud's data at the reference state, 20 degC and 0.101325 MPa:

    - ``name``: what :func:`mud` and the messages call it;
    - ``density`` (kg/m3), in (998.2, 2300]: heavier than water (998.21 kg/m3), at most about 19.2 lb/gal;
    - ``plastic_viscosity`` (Pa s), in (0, 0.2]: the Bingham plastic viscosity mu_p (0 to 200 cP);
    - ``yield_point`` (Pa), in [0, 50]: the Bingham yield stress tau_y (0 to about 104 lbf/100ft^2);
    - ``solids_density`` (kg/m3), in (density, 5000]: the grain density of the solids (clays, weighting material);
    - ``solids_modulus`` (Pa), > 0: the bulk modulus of the solids;
    - ``max_temperature`` (K), in (293.15, 643.15]: the highest temperature the mud's data hold for.

    The mass fraction of solids x_s is constant (the solids neither dissolve nor settle) and follows from the
    reference density, with the base water's rho_w0 = 998.21 kg/m3 at 20 degC and 1 atm:

    .. math:: 1 / \\rho_{ref} = x_s / \\rho_s + (1 - x_s) / \\rho_{w0}

    Each field is checked on construction: a ValueError names the parameter, its value and the valid range; a
    value that is not a real number (a quantity, a string) is a TypeError. :func:`mud` builds the muds of
    ``data/fluids.toml``; :meth:`state_si` gives the mud's properties at a temperature and pressure.

    Examples
    --------
    >>> m = DrillingMud("light", density=1100.0, plastic_viscosity=0.01, yield_point=5.0, solids_density=2650.0,
    ...                 solids_modulus=50e9, max_temperature=473.15)
    >>> print(m.describe())
    light mud at 20 degC, 1 atm: rho = 9.18 lb/gal (1100 kg/m3), PV = 10 cP, YP = 10.44 lbf/100ft^2 (5 Pa), \
solids 2650 kg/m3 (x_s = 0.1485 by mass, 6.16 % by volume), K_solids = 50 GPa; its data hold to 200 degC
    >>> DrillingMud("bad", 1100.0, 0.01, -1.0, 2650.0, 50e9, 473.15)
    Traceback (most recent call last):
    ...
    ValueError: yield_point = -1.0 Pa is outside the valid range [0, 50] Pa (the Bingham yield stress, 0 to \
about 104 lbf/100ft^2; a yield stress is not negative)
    """

    name: str
    density: float
    plastic_viscosity: float
    yield_point: float
    solids_density: float
    solids_modulus: float
    max_temperature: float

    def __post_init__(self):
        if not isinstance(self.name, str) or not self.name.strip():
            raise ValueError(f"name = {self.name!r}: a drilling mud needs a name, a non-empty string")
        for f in fields(self)[1:]:
            value = getattr(self, f.name)
            if isinstance(value, bool) or not isinstance(value, numbers.Real):
                raise TypeError(f"{f.name} = {value!r} is not a real number: DrillingMud takes SI floats "
                                f"(kg/m3, Pa s, Pa, K); mud() builds one from data/fluids.toml")
        rho_w = _reference_water().density
        _require("density", self.density, rho_w, _RHO_MUD_MAX, "kg/m3",
                 f"heavier than water at 20 degC and 1 atm, {rho_w:.2f} kg/m3, and at most about 19.2 lb/gal")
        _require("plastic_viscosity", self.plastic_viscosity, 0.0, _PV_MAX, "Pa s", "0 to 200 cP")
        _require("yield_point", self.yield_point, 0.0, _YP_MAX, "Pa",
                 "the Bingham yield stress, 0 to about 104 lbf/100ft^2; a yield stress is not negative",
                 low_open=False)
        _require("solids_density", self.solids_density, self.density, _RHO_SOLIDS_MAX, "kg/m3",
                 "the solids are denser than the mud, density; at most 5000 kg/m3")
        _require("solids_modulus", self.solids_modulus, 0.0, math.inf, "Pa", "a bulk modulus, positive and finite",
                 high_open=True)
        _require("max_temperature", self.max_temperature, _T_REF, T_MAX, "K",
                 "above the 20 degC reference, at most 370 degC, the base water's limit")

    def state_si(self, T, p) -> WaterSI:
        r"""The mud's properties at temperature ``T`` (K) and absolute pressure ``p`` (Pa), SI floats (cached).

        The base water w is :func:`water_si` at (T, p); the solids s keep their mass fraction x_s (see
        :class:`DrillingMud`) and their grain density rho_s (their compression, under 0.2 % at 100 MPa and
        50 GPa, is left out of the density but kept in the moduli). Then

        .. math::
            \frac{1}{\rho} = \frac{x_s}{\rho_s} + \frac{1 - x_s}{\rho_w(T, p)}, \qquad
            \phi = \frac{x_s \rho}{\rho_s}, \qquad
            \frac{1}{K} = \frac{\phi}{K_{solids}} + \frac{1 - \phi}{K_w}, \qquad w = \sqrt{K_s / \rho}

        K by Wood's (Reuss) mixture rule of a suspension, both for the isentropic modulus (with the water's K_s)
        and the isothermal one (the water's K_T), the speed of sound w of the mixture from the isentropic one
        (Wood 1930, *A Textbook of Sound*). The vapour pressure is the water's: the mud flashes where its water
        does. The viscosity is the plastic viscosity, following the base water's temperature dependence,

        .. math:: \mu_p(T, p) = \mu_{p,ref} \, \mu_w(T, p) / \mu_w(20\,^\circ C, p)

        (an assumption: the plastic viscosity of a water-based mud scales with that of its water; Alderman,
        Gavignet, Guillot and Maitland 1988, *High-temperature, high-pressure rheology of water-based muds*,
        SPE 18035). The yield stress is the yield point, held constant with temperature: Alderman et al. found
        it to vary much less than the plastic viscosity below about 130 degC; above that, up to
        ``max_temperature``, the value is the data file's, whose range covers the change. At a pressure below
        the water's vapour pressure at 20 degC (2.34 kPa, reachable only below 20 degC) the reference viscosity
        is taken at 4.68 kPa, twice that.

        Raises
        ------
        ValueError
            ``T`` above ``max_temperature`` (the message names the temperature in degC, the mud and its limit),
            or what :func:`water_si` refuses: out of range, or at or below the vapour pressure (flash).

        Examples
        --------
        >>> s = mud("bentonite").state_si(293.15, 101325.0)
        >>> round(s.density, 2), s.viscosity, round(s.yield_stress, 4)
        (1198.26, 0.015, 4.788)
        >>> hot = mud("sepiolite").state_si(573.15, 20e6)
        >>> round(hot.density, 1), round(hot.bulk_modulus / 1e9, 3), round(hot.viscosity * 1e3, 3)
        (859.0, 0.796, 1.085)
        """
        return _mud_state_si(self, T, p)

    def describe(self) -> str:
        """One line: the mud at its reference state in oilfield units (lb/gal, cP, lbf/100ft^2), 4 digits."""
        x_s = _solids_mass_fraction(self)
        phi = x_s * self.density / self.solids_density
        return (f"{self.name} mud at 20 degC, 1 atm: rho = {sigfig(Q_(self.density, 'kg/m**3').to('lb/gal').m)} "
                f"lb/gal ({sigfig(self.density)} kg/m3), PV = {sigfig(self.plastic_viscosity * 1e3)} cP, "
                f"YP = {sigfig(self.yield_point / _PA_PER_LBF_100FT2)} lbf/100ft^2 ({sigfig(self.yield_point)} Pa), "
                f"solids {sigfig(self.solids_density)} kg/m3 (x_s = {sigfig(x_s)} by mass, {sigfig(100 * phi, 3)} % "
                f"by volume), K_solids = {sigfig(self.solids_modulus / 1e9)} GPa; "
                f"its data hold to {sigfig(self.max_temperature - 273.15)} degC")


def _solids_mass_fraction(m: DrillingMud) -> float:
    """x_s from 1/rho_ref = x_s/rho_s + (1 - x_s)/rho_w0, the base water at 20 degC and 1 atm."""
    v_w = 1.0 / _reference_water().density
    return (v_w - 1.0 / m.density) / (v_w - 1.0 / m.solids_density)


@lru_cache(maxsize=4096)
def _mud_state_si(m: DrillingMud, T, p) -> WaterSI:
    """:meth:`DrillingMud.state_si`, cached on the (hashable, frozen) mud and the state."""
    T, p = float(T), float(p)
    if T > m.max_temperature:
        raise ValueError(f"temperature T = {T!r} K ({sigfig(T - 273.15)} degC) is above the highest temperature of "
                         f"the mud {m.name!r}, {sigfig(m.max_temperature - 273.15)} degC (max_temperature): "
                         f"its data do not hold there")
    w = water_si(T, p)
    x_s = _solids_mass_fraction(m)
    rho = 1.0 / (x_s / m.solids_density + (1.0 - x_s) / w.density)
    phi = x_s * rho / m.solids_density
    k_s = 1.0 / (phi / m.solids_modulus + (1.0 - phi) / w.bulk_modulus)
    k_t = 1.0 / (phi / m.solids_modulus + (1.0 - phi) / w.isothermal_bulk_modulus)
    p_ref = max(p, 2.0 * vapour_pressure_si(_T_REF))
    viscosity = m.plastic_viscosity * w.viscosity / water_si(_T_REF, p_ref).viscosity
    return WaterSI(density=rho, bulk_modulus=k_s, isothermal_bulk_modulus=k_t, viscosity=viscosity,
                   vapour_pressure=w.vapour_pressure, speed_of_sound=math.sqrt(k_s / rho),
                   yield_stress=m.yield_point)


_MUD_UNITS = {"density": "kg/m**3", "plastic_viscosity": "Pa*s", "yield_point": "Pa", "solids_density": "kg/m**3",
              "solids_modulus": "Pa", "max_temperature": "K"}
_FLUIDS_FILE = "fluids.toml"


@lru_cache(maxsize=1)
def _muds() -> dict[str, DrillingMud]:
    """The muds of ``data/fluids.toml`` (entries ``<mud>_<field>``), in file order, validated."""
    values: dict[str, dict[str, float]] = {}
    suffixes = sorted(_MUD_UNITS, key=len, reverse=True)  # solids_density before density
    for entry, parameter in load_parameters(_FLUIDS_FILE).items():
        field = next((f for f in suffixes if entry.endswith("_" + f) and len(entry) > len(f) + 1), None)
        if field is None or isinstance(parameter.value, str) or np.ndim(parameter.value.magnitude):
            raise DataError(f"{_FLUIDS_FILE}: entry [{entry}]: not <mud>_<field> with a single number, "
                            f"the fields being {', '.join(_MUD_UNITS)}")
        name = entry[:-len(field) - 1]
        values.setdefault(name, {})[field] = float(parameter.value.to(_MUD_UNITS[field]).magnitude)
    out = {}
    for name, given in values.items():
        missing = [f for f in _MUD_UNITS if f not in given]
        if missing:
            raise DataError(f"{_FLUIDS_FILE}: mud {name!r}: no entry {', '.join(f'[{name}_{f}]' for f in missing)}")
        try:
            out[name] = DrillingMud(name, **given)
        except ValueError as err:
            raise DataError(f"{_FLUIDS_FILE}: mud {name!r}: {err}") from None
    return out


def muds() -> dict[str, DrillingMud]:
    """The drilling muds of ``data/fluids.toml`` by name, in file order (a new dict; the muds are read once).

    >>> list(muds())
    ['bentonite', 'sepiolite']
    """
    return dict(_muds())


@lru_cache(maxsize=64)
def mud(name: str = "bentonite") -> DrillingMud:
    """The drilling mud ``name`` of ``data/fluids.toml`` (cached); a ValueError lists the known ones.

    Each value there has its source or its reason (``status = "cited"`` or ``"assumed"``, with a plausible
    range): "bentonite", a 10 lb/gal water-based bentonite mud (to 200 degC), and "sepiolite", a 9.5 lb/gal
    geothermal sepiolite mud (to 315 degC).

    >>> print(mud().describe())
    bentonite mud at 20 degC, 1 atm: rho = 10 lb/gal (1198 kg/m3), PV = 15 cP, YP = 10 lbf/100ft^2 (4.788 Pa), \
solids 2650 kg/m3 (x_s = 0.2679 by mass, 12.1 % by volume), K_solids = 50 GPa; its data hold to 200 degC
    """
    table = _muds()
    if name not in table:
        raise ValueError(f"mud = {name!r} is not in data/{_FLUIDS_FILE}; known: {', '.join(table)}")
    return table[name]


def fluid_state_si(fluid, T, p) -> WaterSI:
    """The drilling fluid's properties at ``T`` (K) and ``p`` (Pa absolute), SI floats: the one door for either fluid.

    ``fluid`` is ``"water"`` (:func:`water_si`, IAPWS-95 and IAPWS 2008: the default fluid) or a
    :class:`DrillingMud` (:meth:`DrillingMud.state_si`: the base water and the solids, Wood 1930; the plastic
    viscosity scaled as the water's, Alderman et al. 1988). Anything else is a TypeError naming ``fluid``.

    >>> fluid_state_si("water", 293.15, 0.1e6) is water_si(293.15, 0.1e6)
    True
    >>> round(fluid_state_si(mud("sepiolite"), 293.15, 0.1e6).density, 1)
    1138.4
    """
    if isinstance(fluid, DrillingMud):
        return fluid.state_si(T, p)
    if isinstance(fluid, str) and fluid == "water":
        return water_si(T, p)
    raise TypeError(f"fluid = {fluid!r} is not a drilling fluid: give \"water\" or a DrillingMud "
                    f"(mud(name) builds one of data/{_FLUIDS_FILE}: {', '.join(_muds())})")


# -- Bingham-plastic flow laws -----------------------------------------------------------------------------------------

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
