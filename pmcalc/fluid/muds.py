"""Water-based drilling muds: the base water with suspended solids, a Bingham plastic.

A drilling mud (:class:`DrillingMud`, the muds of ``data/fluids.toml`` by :func:`mud`) is that water with
suspended solids: :meth:`DrillingMud.state_si` gives its state as a :class:`~pmcalc.fluid.water.WaterSI` (the
mixture's density and Wood's moduli, the plastic viscosity following the water's, the yield stress), and
:func:`fluid_state_si` either fluid's (the one door the motor models call).

References: Wood (1930); Alderman et al. (1988); Bourgoyne et al. (1986).
"""

from __future__ import annotations

import math
import numbers
from dataclasses import dataclass, fields
from functools import lru_cache

import numpy as np

from ..core.data import DataError, load_parameters
from ..core.units import Q_, sigfig
from .water import T_MAX, WaterSI, vapour_pressure_si, water_si

_T_REF = 293.15  # K, 20 degC: the reference state of a mud's data
_P_REF = 101325.0  # Pa, one atmosphere
_RHO_MUD_MAX = 2300.0  # kg/m3, about 19.2 lb/gal
_PV_MAX = 0.2  # Pa s, 200 cP
_YP_MAX = 50.0  # Pa, about 104 lbf/100ft^2
_RHO_SOLIDS_MAX = 5000.0  # kg/m3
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
