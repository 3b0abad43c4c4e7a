"""The allowable stresses of the strength checks: each material where it sits (``data/strength.toml``) at the check's
temperature, over the check's own safety factor (:func:`allowables`, an :class:`Allowables`).

The housing, the rotor and the rotary piston are AISI 4145H modified (110 ksi minimum yield per API Spec 7-1, the
rotor's steel changeable with ``shaft_yield``), whose yield falls linearly to ``steel_yield_ratio_300C`` of it at
300 C (:func:`steel_yield_factor`); the balls and their tracks are through-hardened M50 inserts, whose hardness
falls from ``track_hardness_20C`` to ``track_hardness_300C`` (:func:`track_hardness`) and whose contact limit,
ISO 76's 4200 MPa, holds at 58 HRC and above and falls with the Vickers hardness below (``contact_hardness_law``,
:func:`contact_limit_factor`, :func:`vickers`). The shear yield is 0.577 of the tensile yield (von Mises; Shigley).
The safety factors are on the load, the differential pressure: a stress that grows as the load has the strength
over its factor as its limit, the Hertz pressure, which grows as the load's cube root, the strength over the
factor's cube root (ISO 76's static safety factor is such a load ratio).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cache

from ..core.data import Parameter, load_parameters
from ..core.quantities import arg, number
from ..core.units import Q_, sigfig


@cache
def materials() -> dict[str, Parameter]:
    """The steels, limits, factors and the walls and bores of ``data/strength.toml`` (cached)."""
    return load_parameters("strength.toml")


def material_value(key: str, unit: str = "") -> float:
    """One entry of :func:`materials` as a float in ``unit`` (the checks read their walls and bores from it)."""
    return float(materials()[key].value.to(unit).m)


#: The checks' safety factors, by the kind of check: the entries of ``data/strength.toml``.
SAFETY_FACTORS = {"contact": "safety_factor_contact", "shear": "safety_factor_torsion",
                  "bending": "safety_factor_bending", "wall": "safety_factor_wall"}

#: The temperatures the materials' data cover (C): from 20 C (room) to the 300 C of geothermal service.
TEMPERATURE_RANGE = (20.0, 300.0)


@dataclass(frozen=True)
class Allowables:
    """The allowable stresses (Pa) at one temperature, each the material's strength there over its check's safety
    factor, and how they were made (``note``, ``notes`` by kind)."""

    wall: float  # von Mises of the housing and liner steel
    shear: float  # the rotor's and hub's shear
    bending: float  # the blades' and vanes' bending
    contact: float  # the Hertz peak pressure of the balls on their tracks
    temperature: float  # K
    notes: dict = field(default_factory=dict, compare=False)

    def note(self, kind: str) -> str:
        return self.notes.get(kind, "")


def _celsius(temperature) -> float:
    if temperature is None:
        return TEMPERATURE_RANGE[0]
    t = float(arg(temperature, "temperature", "T_f", low=0.0, low_inclusive=True)) - 273.15
    lo, hi = TEMPERATURE_RANGE
    if t > hi + 1e-9:
        raise ValueError(f"temperature = {sigfig(t)} C is outside the valid range of the materials' data, up to "
                         f"{hi:g} C (data/strength.toml: the steels' yield and the tracks' hardness at 20 and 300 C)")
    return max(t, lo)


def _linear(t: float, at_20: float, at_300: float) -> float:
    lo, hi = TEMPERATURE_RANGE
    return at_20 + (at_300 - at_20) * (t - lo) / (hi - lo)


def vickers(hrc: float) -> float:
    """The Vickers hardness of a steel of Rockwell C hardness ``hrc``: HV = (223 HRC + 14500) / (100 - HRC)
    (Schlecht 2010, the conversion of bearing calculations).

    >>> round(vickers(58.0))
    653
    """
    return (223 * hrc + 14500) / (100 - hrc)


def steel_yield_factor(temperature=None) -> float:
    """The collar steel's yield at ``temperature`` over its room-temperature value: 1 at 20 C (and below), linear to
    ``steel_yield_ratio_300C`` at 300 C (data/strength.toml).

    >>> from pmcalc import Q_
    >>> steel_yield_factor(Q_(20, "degC")), round(steel_yield_factor(Q_(300, "degC")), 3)
    (1.0, 0.8)
    """
    return _linear(_celsius(temperature), 1.0, material_value("steel_yield_ratio_300C"))


def track_hardness(temperature=None) -> float:
    """The M50 tracks' and balls' hardness (HRC) at ``temperature``: ``track_hardness_20C`` at 20 C, linear to
    ``track_hardness_300C`` at 300 C."""
    return _linear(_celsius(temperature), material_value("track_hardness_20C"), material_value("track_hardness_300C"))


def contact_limit_factor(hardness_hrc: float) -> float:
    """The static contact limit's factor at a track hardness (HRC): 1 from ``contact_hardness_law``'s 58 HRC up, the
    Vickers hardness' ratio below (data/strength.toml).

    >>> contact_limit_factor(60.0), round(contact_limit_factor(55.0), 3)
    (1.0, 0.911)
    """
    return min(1.0, vickers(hardness_hrc) / vickers(material_value("contact_hardness_law")))


def _factor(kind: str, safety_factor) -> float:
    if safety_factor is None:
        return material_value(SAFETY_FACTORS[kind])
    return float(number(safety_factor, "safety_factor", "k_r", low=1.0, low_inclusive=True))


def allowables(temperature=None, *, safety_factor=None, shaft_yield=None) -> Allowables:
    """The allowable stresses at ``temperature`` (a quantity; default 20 C; the materials' data reach 300 C): the
    collar steel's yield (housing and liner walls), shear yield (rotor, hub) and yield (blades, vanes) times
    :func:`steel_yield_factor`, and ISO 76's contact limit times :func:`contact_limit_factor` of the M50 tracks'
    hardness there, each over its own check's safety factor (``safety_factor`` overrides all four; ``shaft_yield``
    the rotor's and rotary piston's steel)."""
    t = _celsius(temperature)
    T = Q_(t, "degC")
    k_y = steel_yield_factor(T)
    hrc = track_hardness(T)
    k_c = contact_limit_factor(hrc)
    y_h = material_value("housing_yield", "Pa")
    y_s = (material_value("shaft_yield", "Pa") if shaft_yield is None
           else float(arg(shaft_yield, "shaft_yield", "P", low=0.0)))
    sf = {kind: _factor(kind, safety_factor) for kind in SAFETY_FACTORS}
    at = f" at {sigfig(t)} C"
    yield_note = f" x {sigfig(k_y, 3)}{at} (data/strength.toml steel_yield_ratio_300C)" if k_y < 1 else at
    notes = {kind: f"{yield_note}, safety factor {sigfig(sf[kind])} on the load" for kind in ("wall", "shear",
                                                                                              "bending")}
    notes["contact"] = (f", M50 tracks at {sigfig(hrc, 3)} HRC{at} (factor {sigfig(k_c, 3)}), safety factor "
                        f"{sigfig(sf['contact'])} on the load (its cube root)")
    return Allowables(wall=y_h * k_y / sf["wall"], shear=material_value("shear_yield_ratio") * y_s * k_y / sf["shear"],
                      bending=y_s * k_y / sf["bending"],
                      contact=material_value("contact_static_limit", "Pa") * k_c / sf["contact"] ** (1 / 3),
                      temperature=t + 273.15, notes=notes)

