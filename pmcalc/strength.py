"""Strength: the checks a motor designer makes on the axial and the rotary module, the steels cited.

Each check is a stress against its allowable (:class:`Check`, both in ksi):

- the balls' **Hertz contact** pressure, at the harmonic drive's ball transfer (the cam track) and, in the rotary
  module, the power screw's ball track, against the static limit of ball bearings, 4200 MPa (ISO 76:2006). The
  ball of ``data/design.toml`` (3/8 in) runs in a groove of radius 0.52 ball diameters cut in a track taken
  straight along the rolling direction: at the largest pressure angle, where the ball's force peaks, the
  harmonic law's profile has its inflection. The contact is an elongated ellipse (the groove's radius is 26
  times the relative one along the track) and is solved exactly (:func:`hertz_elliptic_si`; Johnson,
  *Contact Mechanics*, sec. 4.2). The equivalent circle (Greenwood's
  R_e = sqrt(R_x R_y), :func:`hertz_equivalent_si`) gives 0.79 of its peak pressure at this conformity
  (``contact="equivalent"`` selects it);
- **torsion** of the rotor (a tube in the axial module, a solid shaft in the rotary one) and of the rotary
  piston's hub, tau = 16 T d_o / (pi (d_o^4 - d_i^4)) (Roark, table 10.1), against the shear yield, 0.577 of
  the tensile yield (von Mises; Shigley);
- the rotary piston's **blades and vanes** as cantilevered strips under the differential pressure, root stress
  3 dp b^2 / t^2 (Roark), against the yield;
- the **liner and housing walls** as thick-walled cylinders (Lame; Roark, table 13.5), closed-ended, the von
  Mises stress at the bore (where it is largest) against the yield.

Allowables (:func:`allowables`): each material where it sits (``data/strength.toml``) at the check's temperature,
over the check's own safety factor. The housing, the rotor and the rotary piston are AISI 4145H modified (110 ksi
minimum yield per API Spec 7-1, the rotor's steel changeable with ``shaft_yield``), whose yield falls linearly to
``steel_yield_ratio_300C`` of it at 300 C; the balls and their tracks are through-hardened M50 inserts, whose
hardness falls from ``track_hardness_20C`` to ``track_hardness_300C`` and whose contact limit, ISO 76's 4200 MPa,
holds at 58 HRC and above and falls with the Vickers hardness below (``contact_hardness_law``). The safety
factors are on the load, the differential pressure: a stress that grows as the load has the strength over its
factor as its limit, the Hertz pressure, which grows as the load's cube root, the strength over the factor's
cube root (ISO 76's static safety factor is such a load ratio). A check's ``ratio`` is then below 1 exactly
where the motor carries its load times the safety factor. The largest differential pressure at which every
check holds is the motor's rating (:mod:`pmcalc.rating`, on the control-volume solution's peaks).

SI core: the ``*_si`` functions (floats in Pa, m, N, N m); the others take and give pint quantities.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field
from functools import cache

import numpy as np
import pint
from scipy.optimize import brentq
from scipy.special import ellipe, ellipk

from .axial_module import Motor
from .axial_module import design as axial_design
from .core.data import Parameter, load_parameters
from .core.quantities import arg, count, number
from .core.units import Q_, require_range, sigfig
from .rotary import design as rotary_design
from .rotary import motor_stats

__all__ = ["Allowables", "CONTACT_MODELS", "Check", "SAFETY_FACTORS", "allowables", "axial_checks", "ball_contact",
           "blade_bending", "blade_bending_si", "contact_limit_factor", "describe", "hertz_elliptic_si",
           "hertz_equivalent_si", "lame_stresses", "lame_stresses_si", "materials", "max_pressure_for",
           "quasi_static_checks", "rotary_checks", "rotary_run_checks", "run_checks", "steel_yield_factor",
           "survives", "torsion_shear", "torsion_shear_si", "track_hardness", "vickers", "von_mises_si"]

#: The contact models: the exact elliptical Hertz contact (the checks' default) and the equivalent circle of
#: :func:`hertz_equivalent_si`.
CONTACT_MODELS = ("elliptic", "equivalent")

#: The bracket the pressure limits are searched in (psi).
PRESSURE_BRACKET = 5000.0


@cache
def materials() -> dict[str, Parameter]:
    """The steels, limits, factors and the walls and bores of ``data/strength.toml`` (cached)."""
    return load_parameters("strength.toml")


@cache
def _balls() -> dict[str, Parameter]:
    """The balls, the groove and the steel's elasticity of ``data/design.toml`` (the synthesis' own)."""
    return load_parameters("design.toml")


def _m(key: str, unit: str = "") -> float:
    return float(materials()[key].value.to(unit).m)


def _b(key: str, unit: str = "") -> float:
    return float(_balls()[key].value.to(unit).m)


def _out(x):
    """A scalar as a float, an array as an array."""
    x = np.asarray(x, dtype=float)
    return float(x) if x.ndim == 0 else x


def _geometric(x, name: str, low=0.0, low_inclusive=False, high=math.inf) -> float:
    return float(require_range(x, name, "", low, high, low_inclusive, False))


# -- the SI core -------------------------------------------------------------------------------------------------
def torsion_shear_si(T, d_outer, d_inner=0.0):
    """The largest shear stress (Pa) of a round shaft or tube under a torque T (N m): at its outer surface,
    tau = 16 T d_o / (pi (d_o^4 - d_i^4)) (Roark's Formulas for Stress and Strain, table 10.1).

    >>> round(torsion_shear_si(100.0, 0.0254) / 1e6, 3)  # 16 T / (pi d^3)
    31.079
    """
    d_o = _geometric(d_outer, "d_outer")
    d_i = _geometric(d_inner, "d_inner", low_inclusive=True, high=d_o)
    return _out(16 * np.asarray(T, dtype=float) * d_o / (math.pi * (d_o**4 - d_i**4)))


def von_mises_si(s1, s2, s3=0.0):
    """The von Mises (distortion-energy) equivalent stress of three principal stresses (Pa):
    sqrt(((s1 - s2)^2 + (s2 - s3)^2 + (s3 - s1)^2) / 2) (Shigley's Mechanical Engineering Design, ch. 5).

    >>> von_mises_si(1.0, 0.0, 0.0), round(von_mises_si(1.0, -1.0, 0.0), 6)  # tension; pure shear: sqrt(3) tau
    (1.0, 1.732051)
    """
    s1, s2, s3 = (np.asarray(s, dtype=float) for s in (s1, s2, s3))
    return _out(np.sqrt(((s1 - s2) ** 2 + (s2 - s3) ** 2 + (s3 - s1) ** 2) / 2))


def _lame_si(p_in, p_out, r_in, r_out):
    p_i = float(require_range(p_in, "p_in", "Pa", 0.0, math.inf, True))
    p_o = float(require_range(p_out, "p_out", "Pa", 0.0, math.inf, True))
    a = _geometric(r_in, "r_in")
    b = float(require_range(r_out, "r_out", "m", a, math.inf))
    k = b * b - a * a
    hoop = (p_i * (a * a + b * b) - 2 * p_o * b * b) / k
    radial = -p_i
    axial = (p_i * a * a - p_o * b * b) / k  # closed ends: the pressures on the end caps over the wall's section
    return hoop, radial, axial, float(von_mises_si(hoop, radial, axial))


def lame_stresses_si(p_in, p_out, r_in, r_out):
    """(hoop, radial, von Mises) stress (Pa) at the bore of a thick-walled cylinder of radii r_in < r_out under
    absolute pressures p_in inside and p_out outside (Lame; Roark's Formulas for Stress and Strain, table 13.5,
    closed ends):

    sigma_t = (p_i (a^2 + b^2) - 2 p_o b^2) / (b^2 - a^2), sigma_r = -p_i,
    sigma_z = (p_i a^2 - p_o b^2) / (b^2 - a^2) (the end caps' load over the wall),

    the von Mises stress of the three, largest at the bore for p_i >= p_o. Pressures are absolute (>= 0): the
    same differential pressure at a higher annulus pressure adds a compressive mean stress, which von Mises
    does not count, and lowers the hoop stress by p_o.

    >>> [round(s / 1e6, 3) for s in lame_stresses_si(10e6, 0.0, 0.05, 0.06)]  # hoop, radial, von Mises (MPa)
    [55.455, -10.0, 56.685]
    """
    hoop, radial, _, vm = _lame_si(p_in, p_out, r_in, r_out)
    return hoop, radial, vm


def blade_bending_si(dp, span, thickness):
    """The root bending stress (Pa) of a blade or vane: a plate strip of span b cantilevered from its root under
    a uniform pressure difference dp, sigma = 6 M / t^2 with M = dp b^2 / 2, i.e. 3 dp b^2 / t^2 (Roark's
    Formulas for Stress and Strain, a cantilever under a uniform load, per unit length of the blade; the
    blade's ends, held by the end plates, only lower it).

    >>> round(blade_bending_si(1.0, 2.0, 1.0), 6)
    12.0
    """
    p = np.asarray(require_range(dp, "dp", "Pa", 0.0, math.inf, True), dtype=float)
    b = _geometric(span, "span")
    t = _geometric(thickness, "thickness")
    return _out(3 * p * b * b / (t * t))


@cache
def _ellipse(ratio: float) -> tuple[float, float, float]:
    """For curvature sums B/A = ratio >= 1 of a Hertz contact: e^2 (m), K(m) and E(m), from Johnson's eq. (4.39)
    B/A = (E/(1 - e^2) - K) / (K - E) (cached: it depends on the geometry only)."""
    if ratio <= 1 + 1e-12:
        return 0.0, math.pi / 2, math.pi / 2

    def f(m):
        K, E = ellipk(m), ellipe(m)
        return (E / (1 - m) - K) / (K - E) - ratio

    m = brentq(f, 1e-12, 1 - 1e-15, xtol=1e-15, rtol=1e-14)
    return m, float(ellipk(m)), float(ellipe(m))


def hertz_elliptic_si(F, R, conformity, E, nu, track_radius=math.inf):
    """The peak contact pressure p0 (Pa) of a ball of radius R pressed by F (N) into a groove of radius
    ``conformity`` x 2R of the same steel, the exact elliptical Hertz contact (Johnson, *Contact Mechanics*,
    sec. 4.2, eqs. 4.39-4.41; Harris and Kotzalas, *Rolling Bearing Analysis*, ch. 6).

    The relative curvatures are B = (1/R + 1/R_t) / 2 along the track (R_t = ``track_radius``, convex; infinite
    for a straight track) and A = (1/R - 1/r_g) / 2 across the groove. The ellipse's eccentricity e solves
    B/A = (E(e)/(1 - e^2) - K(e)) / (K(e) - E(e)); its major semi-axis across the groove is
    a = (3 F (K - E) / (2 pi E* e^2 A))^(1/3), the minor b = a sqrt(1 - e^2), and p0 = 3 F / (2 pi a b), with
    E* = E / (2 (1 - nu^2)). For a 6206 ball bearing at its static rating it gives ISO 76's 4200 MPa.

    >>> R = 0.1875 * 0.0254  # a 3/8 in ball in a 0.52 groove, straight track, 1000 lbf
    >>> round(hertz_elliptic_si(4448.2216, R, 0.52, 200e9, 0.29) / 6.894757e6, 1)  # ksi
    476.1
    """
    F = np.asarray(require_range(F, "F", "N", 0.0, math.inf, True), dtype=float)
    R = _geometric(R, "R")
    c = _geometric(conformity, "conformity", low=0.5)
    r_g = 2 * c * R
    track = float(track_radius)
    if not track > 0:
        raise ValueError(f"track_radius = {track!r} is outside the valid range (0, inf] m: a convex track's radius")
    A = (1 / R - 1 / r_g) / 2
    B = (1 / R + 1 / track) / 2
    if A > B:
        A, B = B, A
    m, K, Ee = _ellipse(B / A)
    E_star = _geometric(E, "E") / (2 * (1 - float(require_range(nu, "nu", "", 0.0, 0.5, True)) ** 2))
    if m == 0.0:  # a circle: p0 = (6 F E*^2 / (pi^3 R_e^2))^(1/3), R_e = 1 / (2 A)
        p1 = (6 * E_star**2 * (2 * A) ** 2 / math.pi**3) ** (1 / 3)
    else:  # the semi-axes at F = 1 N; a and b grow as F^(1/3), p0 as F^(1/3)
        a = (3 * (K - Ee) / (2 * math.pi * E_star * m * A)) ** (1 / 3)
        p1 = 3 / (2 * math.pi * a * a * math.sqrt(1 - m))
    return _out(p1 * np.cbrt(F))


def hertz_equivalent_si(F, R, conformity, E, nu):
    """The peak contact pressure (Pa) of a ball of radius R pressed by F into a groove of radius ``conformity`` x 2R
    cut in a flat track of the same steel: Hertz's circular contact at the equivalent radius R_e = sqrt(R_x R_y)
    (R_x = R along the track, R_y = R r_g / (r_g - R) across the groove; Greenwood 1997; Johnson, *Contact
    Mechanics*, sec. 4.2): p0 = (6 F E*^2 / (pi^3 R_e^2))^(1/3), E* = E / (2 (1 - nu^2)). For a ball in a 0.52
    groove it gives 0.789 of the exact elliptical contact (:func:`hertz_elliptic_si`), more than the 10 % Greenwood
    gives for milder ellipticities: the checks use the exact contact, this approximation is kept for comparison.

    >>> R, args = 0.1875 * 0.0254, (0.52, 200e9, 0.29)
    >>> round(hertz_equivalent_si(4448.2216, R, *args) / hertz_elliptic_si(4448.2216, R, *args), 4)
    0.7894
    """
    F = np.asarray(require_range(F, "F", "N", 0.0, math.inf, True), dtype=float)
    R = _geometric(R, "R")
    r_g = _geometric(conformity, "conformity", low=0.5) * 2 * R
    R_e = math.sqrt(R * R * r_g / (r_g - R))
    E_star = _geometric(E, "E") / (2 * (1 - float(require_range(nu, "nu", "", 0.0, 0.5, True)) ** 2))
    return _out((6 * F * E_star**2 / (math.pi**3 * R_e**2)) ** (1 / 3))


def _ball_diameter(model=None) -> float:
    """The ball's diameter (m): the model's own (``ball_diameter``, where it has one) or ``data/design.toml``'s."""
    d = getattr(model, "ball_diameter", None)
    return _b("ball_diameter", "m") if d is None else float(arg(d, "ball_diameter", "D_i"))


def _contact_si(F_N: float, contact: str, ball_diameter: float | None = None) -> float:
    """p0 (Pa) of the ball (``ball_diameter``, m; default the design's) in its groove at a normal force F_N (N), by
    the chosen contact model."""
    if contact not in CONTACT_MODELS:
        raise ValueError(f"contact = {contact!r} is not one of {', '.join(CONTACT_MODELS)}")
    d = _b("ball_diameter", "m") if ball_diameter is None else ball_diameter
    args = (d / 2, _b("groove_conformity"), _b("steel_modulus", "Pa"), _b("steel_poisson"))
    law = hertz_equivalent_si if contact == "equivalent" else hertz_elliptic_si
    return float(law(F_N, *args))


# -- quantities in and out ----------------------------------------------------------------------------------------
def _ksi(x_si):
    x = np.asarray(x_si, dtype=float)
    return Q_(x.item() if x.ndim == 0 else x, "Pa").to("ksi")


def _pressure(value, name: str) -> float:
    return float(arg(value, name, "P", low=0.0, low_inclusive=True, absolute=True))


def torsion_shear(torque, d_outer, d_inner=None):
    """The shear stress at the surface of a shaft (``d_inner`` None) or a tube under a torque (ksi).

    >>> from pmcalc import Q_
    >>> round(torsion_shear(Q_(1000, "ft*lbf"), Q_(1, "in")).to("ksi").m, 2)  # 16 x 12000 / pi
    61.12
    """
    T = arg(torque, "torque", "T_r")
    d_o = float(arg(d_outer, "d_outer", "D_o"))
    d_i = 0.0 if d_inner is None else float(arg(d_inner, "d_inner", "D_i", high=d_o))
    return _ksi(torsion_shear_si(T, d_o, d_i))


def lame_stresses(p_in, p_out, r_in, r_out):
    """(hoop, radial, von Mises) at the bore of a closed thick-walled cylinder (ksi); absolute pressures,
    :func:`lame_stresses_si`.

    >>> from pmcalc import Q_
    >>> [round(s.to("ksi").m, 3) for s in lame_stresses(Q_(1, "ksi"), Q_(1, "ksi"), Q_(1, "in"), Q_(2, "in"))]
    [-1.0, -1.0, 0.0]
    """
    p_i, p_o = _pressure(p_in, "p_in"), _pressure(p_out, "p_out")
    a = float(arg(r_in, "r_in", "r"))
    b = float(arg(r_out, "r_out", "r", low=a))
    return tuple(_ksi(s) for s in lame_stresses_si(p_i, p_o, a, b))


def blade_bending(differential_pressure, span, thickness):
    """The root bending stress of a blade or vane, 3 dp b^2 / t^2 (ksi).

    >>> from pmcalc import Q_
    >>> round(blade_bending(Q_(1500, "psi"), Q_(0.5, "in"), Q_(0.1875, "in")).to("ksi").m, 3)
    32.0
    """
    dp = arg(differential_pressure, "differential_pressure", "Delta_p_m")
    return _ksi(blade_bending_si(dp, float(arg(span, "span", "r")), float(arg(thickness, "thickness", "t_b"))))


def ball_contact(normal_force, contact: str = "elliptic"):
    """The Hertz peak pressure of the design's ball (``data/design.toml``: 3/8 in, groove 0.52) on a straight
    track at a normal force (ksi); ``contact`` "elliptic" (exact) or "equivalent" (the synthesis' circle).

    >>> from pmcalc import Q_
    >>> round(ball_contact(Q_(1000, "lbf")).to("ksi").m, 1)
    476.1
    """
    F = float(arg(normal_force, "normal_force", "N", low=0.0, low_inclusive=True))
    return _ksi(_contact_si(F, contact))


# -- checks --------------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class Check:
    """One strength check: a stress (``value``, ksi) against its allowable (``limit``, ksi), and what it is."""

    name: str
    value: pint.Quantity
    limit: pint.Quantity
    source: str

    @property
    def ratio(self) -> float:
        """value / limit: at most 1 where the part carries its load times the safety factor."""
        return float((self.value / self.limit).to("dimensionless").m)

    @property
    def ok(self) -> bool:
        return self.ratio <= 1

    def __str__(self) -> str:
        return (f"{self.name}: {sigfig(self.value.to('ksi').m)} ksi / {sigfig(self.limit.to('ksi').m)} ksi "
                f"= {self.ratio:.3f}{'' if self.ok else ' FAILS'}")


def survives(checks) -> bool:
    """True where every check holds (ratio <= 1)."""
    return all(c.ok for c in checks)


def describe(checks) -> str:
    """The checks as lines of text, one each: name, value / limit = ratio."""
    return "\n".join(str(c) for c in checks)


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
    return _linear(_celsius(temperature), 1.0, _m("steel_yield_ratio_300C"))


def track_hardness(temperature=None) -> float:
    """The M50 tracks' and balls' hardness (HRC) at ``temperature``: ``track_hardness_20C`` at 20 C, linear to
    ``track_hardness_300C`` at 300 C."""
    return _linear(_celsius(temperature), _m("track_hardness_20C"), _m("track_hardness_300C"))


def contact_limit_factor(hardness_hrc: float) -> float:
    """The static contact limit's factor at a track hardness (HRC): 1 from ``contact_hardness_law``'s 58 HRC up, the
    Vickers hardness' ratio below (data/strength.toml).

    >>> contact_limit_factor(60.0), round(contact_limit_factor(55.0), 3)
    (1.0, 0.911)
    """
    return min(1.0, vickers(hardness_hrc) / vickers(_m("contact_hardness_law")))


def _factor(kind: str, safety_factor) -> float:
    if safety_factor is None:
        return _m(SAFETY_FACTORS[kind])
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
    y_h = _m("housing_yield", "Pa")
    y_s = _m("shaft_yield", "Pa") if shaft_yield is None else float(arg(shaft_yield, "shaft_yield", "P", low=0.0))
    sf = {kind: _factor(kind, safety_factor) for kind in SAFETY_FACTORS}
    at = f" at {sigfig(t)} C"
    yield_note = f" x {sigfig(k_y, 3)}{at} (data/strength.toml steel_yield_ratio_300C)" if k_y < 1 else at
    notes = {kind: f"{yield_note}, safety factor {sigfig(sf[kind])} on the load" for kind in ("wall", "shear",
                                                                                              "bending")}
    notes["contact"] = (f", M50 tracks at {sigfig(hrc, 3)} HRC{at} (factor {sigfig(k_c, 3)}), safety factor "
                        f"{sigfig(sf['contact'])} on the load (its cube root)")
    return Allowables(wall=y_h * k_y / sf["wall"], shear=_m("shear_yield_ratio") * y_s * k_y / sf["shear"],
                      bending=y_s * k_y / sf["bending"],
                      contact=_m("contact_static_limit", "Pa") * k_c / sf["contact"] ** (1 / 3),
                      temperature=t + 273.15, notes=notes)


def _check(name: str, value_si: float, limit_si: float, source: str) -> Check:
    return Check(name, _ksi(value_si), _ksi(limit_si), source)


def _lbf(x: float) -> str:
    return f"{sigfig(Q_(x, 'N').to('lbf').m)} lbf"


def _contact_check(name: str, F_N: float, allow: Allowables, contact: str, what: str,
                   ball_diameter: float | None = None) -> Check:
    d = _b("ball_diameter", "m") if ball_diameter is None else ball_diameter
    ball = sigfig(Q_(d, "m").to("in").m)
    kind = "elliptical contact (Johnson 4.2)" if contact == "elliptic" else "equivalent circle (Greenwood)"
    return _check(name, _contact_si(F_N, contact, d), allow.contact,
                  f"Hertz p0, {kind}, of a {ball} in ball in its {sigfig(_b('groove_conformity'))} groove at "
                  f"N = {_lbf(F_N)} ({what}); limit ISO 76:2006's 4200 MPa for ball bearings"
                  f"{allow.note('contact')}")


def _wall_check(name: str, p_in: float, p_out: float, d_in: float, d_out: float, allow: Allowables,
                what: str) -> Check:
    _, _, _, vm = _lame_si(p_in, p_out, d_in / 2, d_out / 2)
    shown = (sigfig(Q_(x, "m").to("in").m) for x in (d_in, d_out))
    return _check(name, vm, allow.wall,
                  f"von Mises at the bore of a closed {' x '.join(shown)} in cylinder (Lame, Roark table 13.5) at "
                  f"{sigfig(Q_(p_in, 'Pa').to('psi').m)} psi inside ({what}) and "
                  f"{sigfig(Q_(p_out, 'Pa').to('psi').m)} psi outside (the annulus, at the exhaust pressure); "
                  f"limit the 4145H yield (API Spec 7-1){allow.note('wall')}")


def _torsion_check(name: str, T: float, d_o: float, d_i: float, allow: Allowables, what: str) -> Check:
    shaft = f"{sigfig(Q_(d_o, 'm').to('in').m)} in " + (
        f"tube of {sigfig(Q_(d_i, 'm').to('in').m)} in bore" if d_i > 0 else "solid shaft")
    return _check(name, float(torsion_shear_si(abs(T), d_o, d_i)), allow.shear,
                  f"16 T d_o / (pi (d_o^4 - d_i^4)) (Roark table 10.1), a {shaft}, at T = "
                  f"{sigfig(Q_(abs(T), 'N*m').to('ft*lbf').m)} ft*lbf ({what}); limit 0.577 x the shaft yield "
                  f"(von Mises, Shigley){allow.note('shear')}")


def _axial(model, F_A: float, T: float, p_peak: float, P_s: float, P_e: float, allow: Allowables,
           contact: str, what: str) -> list[Check]:
    """The axial motor's checks at a peak axial force per module, a peak rotor torque, a peak chamber
    pressure, the supply and the exhaust (SI floats)."""
    phi = float(model.module.cam.max_pressure_angle.to("rad").m)
    balls = _b("balls_per_module")
    ball = _ball_diameter(model)
    F_N = abs(F_A) / math.cos(phi) / balls
    d_r = float(model.rotor_diameter.to("m").m)
    bore = _m("rotor_bore", "m")
    if not bore < d_r:
        raise ValueError(f"rotor_diameter = {sigfig(Q_(d_r, 'm').to('in').m)} in is outside the valid range: above "
                         f"the rotor's bore, {sigfig(Q_(bore, 'm').to('in').m)} in (data/strength.toml rotor_bore)")
    d_l, d_lo = (float(q.to("m").m) for q in (model.liner_bore, model.liner_outer_diameter))
    d_h = float(axial_design()["housing_diameter"].value.to("m").m)
    # A liner shrunk into the housing (the design, liner_outer_diameter = housing) is one wall with it: the housing
    # is checked where it carries the supply alone, unlined; around a separate liner it is bored to the liner's OD.
    d_hb = d_lo if d_lo < d_h * (1 - 1e-9) else _m("axial_housing_bore", "m")
    deg = sigfig(math.degrees(phi))
    return [
        _contact_check("cam ball contact", F_N, allow, contact,
                       f"peak |F_A| {_lbf(abs(F_A))} / cos {deg} deg / {balls:g} balls, {what}", ball),
        _torsion_check("rotor torsion", T, d_r, bore, allow, f"the motor's peak, {what}"),
        _wall_check("liner wall", p_peak, P_e, d_l, d_lo, allow, f"the peak chamber pressure, {what}"),
        _wall_check("housing wall", P_s, P_e, d_hb, d_h, allow, "the supply"),
    ]


def axial_checks(model, run, supply_pressure, exhaust_pressure, *, temperature=None, safety_factor=None,
                 shaft_yield=None, contact: str = "elliptic") -> list[Check]:
    """The axial motor's strength checks on a solved control-volume point.

    ``model`` a :class:`pmcalc.control_volume.MotorModel`, ``run`` its :class:`~pmcalc.control_volume.Run` between
    ``supply_pressure`` and ``exhaust_pressure`` (absolute, as given to ``simulate``). The checks:

    - **cam ball contact**: Hertz at the ball's peak normal force, the peak |F_A| over modules and angles over
      cos(phi_max) and the balls per module (as :func:`pmcalc.design.evaluate`; friction, which lowers the
      normal force by eq. 12, left out);
    - **rotor torsion**: the peak rotor torque over the revolution on the rotor as a tube of
      ``data/strength.toml``'s ``rotor_bore`` (the 1/2 in exhaust manifold inside it, axial_module.toml);
    - **liner wall**: Lame at the peak chamber pressure inside and the exhaust pressure outside. The liner carries
      the chamber pressure less the pressure outside it; the lowest outside pressure in the motor is the exhaust
      (the annulus), the worst case whatever the liner's fit;
    - **housing wall**: Lame at the supply pressure inside and the annulus (exhaust) pressure outside, the
      housing where it carries the supply alone (``axial_housing_bore``), or around a separate liner (a
      ``liner_outer_diameter`` below the 2-7/8 in housing) its bore the liner's outer diameter.

    The allowables are at ``temperature`` (default the model's own, the temperature the run was solved at:
    :func:`allowables`); ``safety_factor`` overrides the data's four, ``shaft_yield`` the rotor's steel (e.g.
    ``materials()["shaft_yield_4340"].value``), ``contact`` the contact model. The ball is the model's
    ``ball_diameter`` where it has one, else ``data/design.toml``'s.
    """
    P_s = _pressure(supply_pressure, "supply_pressure")
    P_e = _pressure(exhaust_pressure, "exhaust_pressure")
    if not P_s >= P_e:
        raise ValueError(f"supply_pressure = {sigfig(Q_(P_s, 'Pa').to('psi').m)} psi is outside the valid range: "
                         f"at least the exhaust_pressure, {sigfig(Q_(P_e, 'Pa').to('psi').m)} psi")
    F_A = float(np.max(np.abs(run.module_force.to("N").m)))
    T = float(np.max(np.abs(run.torque.to("N*m").m)))
    p_peak = float(run.max_pressure.to("Pa").m)
    temp = model.temperature if temperature is None else temperature
    return _axial(model, F_A, T, p_peak, P_s, P_e, allowables(temp, safety_factor=safety_factor,
                                                              shaft_yield=shaft_yield), contact,
                  "the control-volume run's peak")


def _rotary_geometry(module):
    si = module.parameters_si
    wall = _m("hub_wall", "m")
    d_rotor = 2 * si["r_1"] - 2 * wall
    if not d_rotor > 0:
        raise ValueError(f"inner_radius = {sigfig(Q_(si['r_1'], 'm').to('in').m)} in is outside the valid range: "
                         f"above the hub wall, {sigfig(Q_(wall, 'm').to('in').m)} in (data/strength.toml hub_wall)")
    return si, d_rotor


def rotary_checks(module, modules, differential_pressure, exhaust_pressure, peak_force=None, peak_torque=None,
                  peak_chamber_difference=None, *, temperature=None, safety_factor=None, shaft_yield=None,
                  contact: str = "elliptic") -> list[Check]:
    """The rotary motor's strength checks: ``modules`` of a :class:`pmcalc.rotary.RotaryModule` at a
    differential pressure over the exhaust (absolute), quasi-statically (chapter 6's block diagrams) where no
    peaks are given; :func:`rotary_run_checks` gives them from a control-volume run.

    - **harmonic drive ball contact**: the ring's force F_A = dp x ``ring_module.piston_area_si`` (the screw's
      efficiency in it), or ``peak_force``, over cos(phi_max) and the balls per module;
    - **power screw ball contact**: the rotary piston's torque T_RP = n_b dp A_b r_b drives the screw with the
      tangential force F_t = T_RP / r_ps; the track's normal leans from the axis by the lead angle lambda
      (measured from the transverse plane: S = r_ps tan(lambda) alpha), so F_t = N sin(lambda) and
      N = T_RP / (r_ps sin lambda) over the screw's balls (``screw_balls``, data/strength.toml), the same ball
      and groove as the harmonic drive (friction, which lowers N, left out); T_RP at
      ``peak_chamber_difference`` (the largest |P_A - P_B| of a run) where given, else at dp;
    - **rotor torsion**: the peak rotor torque of the ``modules`` phased modules over a revolution (quasi-static,
      :func:`pmcalc.rotary.motor_stats`), or ``peak_torque``, on a solid rotor of 2 r_1 - 2 ``hub_wall``
      (``data/strength.toml``: rotary_module.toml's hub surrounds the rotor; the flow passages are taken in the
      hub's wall);
    - **rotary piston hub torsion**: T_RP on the hub, a tube of 2 r_1 outside, 2 r_1 - 2 hub_wall inside;
    - **blade root bending** and **vane root bending**: dp over the span r_2 - r_1, thicknesses t_b and t_v;
    - **housing wall**: Lame at the supply (exhaust + dp) inside the 3 in housing, bored to 2 r_2 plus twice the
      chamber sleeve (``sleeve_thickness``, taken to carry no hoop load), the exhaust outside.

    ``peak_force`` (the ring's axial force) and ``peak_torque`` (the rotor's) are quantities: a
    control-volume run's angle-resolved peaks, where one exists. ``temperature`` (default 20 C),
    ``safety_factor``, ``shaft_yield`` and ``contact`` as for :func:`axial_checks`.
    """
    n = count(modules, "modules")
    dp = float(arg(differential_pressure, "differential_pressure", "Delta_p_m"))
    P_e = _pressure(exhaust_pressure, "exhaust_pressure")
    allow = allowables(temperature, safety_factor=safety_factor, shaft_yield=shaft_yield)
    si, d_rotor = _rotary_geometry(module)
    balls = _b("balls_per_module")
    screw_balls = _m("screw_balls")  # data/strength.toml: the screw's own
    phi = float(module.max_pressure_angle.to("rad").m)
    lam = si["lambda_ps"]
    F_A = (dp * module.ring_module.piston_area_si if peak_force is None
           else abs(float(arg(peak_force, "peak_force", "F_A"))))
    dp_rp = dp if peak_chamber_difference is None else abs(float(arg(peak_chamber_difference,
                                                                     "peak_chamber_difference", "Delta_p_m")))
    T_RP = si["n_b"] * dp_rp * module.blade_area_si * module.pressure_centroid_si
    if peak_torque is None:
        T = float(motor_stats(module, n, Q_(dp, "Pa")).maximum.to("N*m").m)
        t_what = f"the quasi-static peak of {n} phased modules"
    else:
        T = abs(float(arg(peak_torque, "peak_torque", "T_r")))
        t_what = "given"
    span = si["r_2"] - si["r_1"]
    d_h = float(rotary_design()["housing_diameter"].value.to("m").m)
    d_hb = 2 * si["r_2"] + 2 * _m("sleeve_thickness", "m")
    if not d_hb < d_h:
        raise ValueError(f"outer_radius = {sigfig(Q_(si['r_2'], 'm').to('in').m)} in is outside the valid range: "
                         f"the chambers and sleeve must fit the {sigfig(Q_(d_h, 'm').to('in').m)} in housing")
    psi = f"dp {sigfig(Q_(dp, 'Pa').to('psi').m)} psi"
    bending = (f"3 dp b^2 / t^2 (a cantilevered strip, Roark), {psi}, span r_2 - r_1 = "
               f"{sigfig(Q_(span, 'm').to('in').m)} in, t = ")
    return [
        _contact_check("harmonic drive ball contact", F_A / math.cos(phi) / balls, allow, contact,
                       f"ring force {_lbf(F_A)} / cos {sigfig(math.degrees(phi))} deg / {balls:g} balls"),
        _contact_check("power screw ball contact", T_RP / (si["r_ps"] * math.sin(lam)) / screw_balls, allow,
                       contact, f"T_RP / (r_ps sin {sigfig(math.degrees(lam))} deg) / {screw_balls:g} balls"),
        _torsion_check("rotor torsion", T, d_rotor, 0.0, allow, t_what),
        _torsion_check("rotary piston hub torsion", T_RP, 2 * si["r_1"], d_rotor, allow,
                       "the rotary piston's T_RP"),
        _check("blade root bending", float(blade_bending_si(dp, span, si["t_b"])), allow.bending,
               bending + f"{sigfig(Q_(si['t_b'], 'm').to('in').m)} in; limit the shaft yield{allow.note('bending')}"),
        _check("vane root bending", float(blade_bending_si(dp, span, si["t_v"])), allow.bending,
               bending + f"{sigfig(Q_(si['t_v'], 'm').to('in').m)} in; limit the shaft yield{allow.note('bending')}"),
        _wall_check("housing wall", P_e + dp, P_e, d_hb, d_h, allow, "the supply"),
    ]


# -- from a control-volume run -------------------------------------------------------------------------------------
def rotary_run_checks(model, run, supply_pressure, exhaust_pressure, *, temperature=None, safety_factor=None,
                      shaft_yield=None, contact: str = "elliptic") -> list[Check]:
    """The rotary motor's checks on a solved control-volume point (``model`` a
    :class:`pmcalc.control_volume.RotaryMotorModel`, ``run`` its :class:`~pmcalc.control_volume.Run`):
    :func:`rotary_checks`
    at the run's peaks over the revolution, the ring's force, the rotor's torque and the chambers' largest pressure
    difference (the rotary piston's torque on the power screw), at ``temperature`` (default the model's)."""
    P_s = _pressure(supply_pressure, "supply_pressure")
    P_e = _pressure(exhaust_pressure, "exhaust_pressure")
    P = run.chamber_pressure.to("Pa").m
    return rotary_checks(model.rotary, model.modules, Q_(P_s - P_e, "Pa"), Q_(P_e, "Pa"),
                         peak_force=Q_(float(np.max(np.abs(run.module_force.to("N").m))), "N"),
                         peak_torque=Q_(float(np.max(np.abs(run.torque.to("N*m").m))), "N*m"),
                         peak_chamber_difference=Q_(float(np.max(np.abs(P[0] - P[1]))), "Pa"),
                         temperature=model.value("temperature") if temperature is None else temperature,
                         safety_factor=safety_factor, shaft_yield=shaft_yield, contact=contact)


def run_checks(model, run, supply_pressure, exhaust_pressure, **options) -> list[Check]:
    """The checks of either piston motor on a control-volume run: :func:`axial_checks` for a
    :class:`pmcalc.control_volume.MotorModel`, :func:`rotary_run_checks` for a
    :class:`pmcalc.control_volume.RotaryMotorModel`
    (told apart by its ``rotary`` module)."""
    fn = rotary_run_checks if hasattr(model, "rotary") else axial_checks
    return fn(model, run, supply_pressure, exhaust_pressure, **options)


def quasi_static_checks(model, differential_pressure, exhaust_pressure, *, temperature=None, safety_factor=None,
                        shaft_yield=None, contact: str = "elliptic") -> list[Check]:
    """The axial motor's checks on its quasi-static loads, without a solve: the piston force A_p dp, the supply as
    the peak chamber pressure and the quasi-static motor's peak torque (:class:`pmcalc.axial_module.Motor`,
    friction included). A first estimate; the rating (:mod:`pmcalc.rating`) uses the control volume's peaks."""
    dp = float(arg(differential_pressure, "differential_pressure", "Delta_p_m"))
    P_e = _pressure(exhaust_pressure, "exhaust_pressure")
    stats = Motor(model.module, model.modules).stats(Q_(dp, "Pa"))
    allow = allowables(model.temperature if temperature is None else temperature, safety_factor=safety_factor,
                       shaft_yield=shaft_yield)
    return _axial(model, model.module.piston_area_si * dp, float(stats.maximum.to("N*m").m), P_e + dp, P_e + dp,
                  P_e, allow, contact, "quasi-static")


# -- the largest pressure the checks allow ---------------------------------------------------------------------
def max_pressure_for(check_fn: Callable, high=None, low=None) -> tuple[pint.Quantity, str]:
    """The largest differential pressure in [``low``, ``high``] (default 0 to 5000 psi) at which every check of
    ``check_fn(dp)`` (a quantity in, a list of :class:`Check` out) holds, and the name of the check that binds
    there.

    The worst ratio is continuous and grows with dp (each stress grows with the load: linearly, the Hertz
    pressure as its cube root, the walls' von Mises stress from zero at dp = 0), so it crosses 1 once: Brent's
    method on the bracket finds the crossing to 1e-6 psi, whatever the binding check's law. Where every check
    holds at ``high`` the answer is ``high`` and the name says so; where one fails at ``low``, ``low``.
    """
    hi = float(arg(Q_(PRESSURE_BRACKET, "psi") if high is None else high, "high", "Delta_p_m", low=0.0))
    lo = 0.0 if low is None else float(arg(low, "low", "Delta_p_m", low=0.0, low_inclusive=True, high=hi))

    def worst(dp_pa: float) -> float:
        return max(c.ratio for c in check_fn(Q_(dp_pa, "Pa")))

    if worst(hi) <= 1:
        return Q_(hi, "Pa").to("psi"), f"none (every check holds at {sigfig(Q_(hi, 'Pa').to('psi').m)} psi)"
    if worst(lo) > 1:
        return Q_(lo, "Pa").to("psi"), max(check_fn(Q_(lo, "Pa")), key=lambda c: c.ratio).name
    psi = float(Q_(1.0, "psi").to("Pa").m)
    root = brentq(lambda p: worst(p * psi) - 1, lo / psi, hi / psi, xtol=1e-6, rtol=1e-12)
    # Brent's root may sit a rounding above the crossing: step down by its tolerance until every check holds, so
    # that at the returned pressure the checks pass and just above it one fails.
    while root > lo / psi and worst(root * psi) > 1:
        root -= 1e-5
    binding = max(check_fn(Q_(root, "psi")), key=lambda c: c.ratio).name
    return Q_(root, "psi"), binding
