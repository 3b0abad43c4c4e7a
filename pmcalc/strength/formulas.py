"""The stress formulas of the strength checks, each with its equation and its source: torsion of a shaft or
tube, the von Mises stress, Lame's thick-walled cylinder, a blade's root bending and the Hertz contact of a ball in
its groove (the exact ellipse and Greenwood's equivalent circle).

- **torsion** of a round shaft or tube, tau = 16 T d_o / (pi (d_o^4 - d_i^4)) (Roark, table 10.1);
- the **von Mises** equivalent of three principal stresses (Shigley, ch. 5);
- a **thick-walled cylinder**, closed-ended, its stresses at the bore (Lame; Roark, table 13.5);
- a **blade or vane** as a cantilevered strip under a pressure difference, root stress 3 dp b^2 / t^2 (Roark);
- the **Hertz contact** of a ball in a groove of radius ``conformity`` x its diameter: the exact elliptical contact
  (:func:`hertz_elliptic_si`; Johnson, *Contact Mechanics*, sec. 4.2) and the equivalent circle (Greenwood's
  R_e = sqrt(R_x R_y), :func:`hertz_equivalent_si`), 0.79 of the exact peak pressure at the design's 0.52 groove.
  :func:`ball_contact_si` and :func:`ball_contact` are the contact of ``data/design.toml``'s ball (3/8 in, groove
  0.52, its steel's elasticity) on a straight track, by either model (:data:`CONTACT_MODELS`).

SI core: the ``*_si`` functions (floats in Pa, m, N, N m); the others take and give pint quantities (ksi out).
"""

from __future__ import annotations

import math
from functools import cache

import numpy as np
from scipy.optimize import brentq
from scipy.special import ellipe, ellipk

from ..core.data import Parameter, load_parameters
from ..core.quantities import arg, twin
from ..core.units import Q_, require_range

#: The contact models: the exact elliptical Hertz contact (the checks' default) and the equivalent circle of
#: :func:`hertz_equivalent_si`.
CONTACT_MODELS = ("elliptic", "equivalent")


@cache
def ball_data() -> dict[str, Parameter]:
    """The balls, the groove and the steel's elasticity of ``data/design.toml`` (the synthesis' own)."""
    return load_parameters("design.toml")


def ball_value(key: str, unit: str = "") -> float:
    """One entry of :func:`ball_data` as a float in ``unit`` (the checks read the ball and its count from it)."""
    return float(ball_data()[key].value.to(unit).m)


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


def ball_contact_si(F_N: float, contact: str, ball_diameter: float | None = None) -> float:
    """p0 (Pa) of the ball (``ball_diameter``, m; default the design's) in its groove at a normal force F_N (N), by
    the chosen contact model: :func:`hertz_elliptic_si` ("elliptic") or :func:`hertz_equivalent_si` ("equivalent"),
    on a straight track, with ``data/design.toml``'s groove and steel (the SI core of :func:`ball_contact`)."""
    if contact not in CONTACT_MODELS:
        raise ValueError(f"contact = {contact!r} is not one of {', '.join(CONTACT_MODELS)}")
    d = ball_value("ball_diameter", "m") if ball_diameter is None else ball_diameter
    args = (d / 2, ball_value("groove_conformity"), ball_value("steel_modulus", "Pa"), ball_value("steel_poisson"))
    law = hertz_equivalent_si if contact == "equivalent" else hertz_elliptic_si
    return float(law(F_N, *args))


# -- quantities in and out ----------------------------------------------------------------------------------------
def ksi(x_si):
    """Quantity (ksi): the stress, computed in Pa (a float or an array)"""
    x = np.asarray(x_si, dtype=float)
    return Q_(x.item() if x.ndim == 0 else x, "Pa").to("ksi")


def absolute_pressure_si(value, name: str) -> float:
    """Quantity (psi): an absolute pressure, at least 0 (refused by its parameter's name outside its range)"""
    return float(arg(value, name, "P", low=0.0, low_inclusive=True, absolute=True))


def _inner_diameter(value, name: str) -> float:
    """Quantity (in) or None: the tube's bore, None for a solid shaft; at most d_outer (checked by the SI core)"""
    return 0.0 if value is None else float(arg(value, name, "D_i"))


def _ksi_each(stresses):
    """tuple of Quantity (ksi): (hoop, radial, von Mises) stress, computed in Pa"""
    return tuple(ksi(x) for x in stresses)


def _contact_model(value, name: str) -> str:
    """str: the contact model, "elliptic" (exact) or "equivalent" (the synthesis' circle)"""
    if value not in CONTACT_MODELS:
        raise ValueError(f"{name} = {value!r} is not one of {', '.join(CONTACT_MODELS)}")
    return value


@twin(torsion_shear_si, ksi, torque="T_r", d_outer="D_o", d_inner=_inner_diameter)
def torsion_shear(torque, d_outer, d_inner=None):
    """The shear stress at the surface of a shaft (``d_inner`` None) or a tube under a torque (ksi).

    >>> from pmcalc import Q_
    >>> round(torsion_shear(Q_(1000, "ft*lbf"), Q_(1, "in")).to("ksi").m, 2)  # 16 x 12000 / pi
    61.12
    """


@twin(lame_stresses_si, _ksi_each, p_in=absolute_pressure_si, p_out=absolute_pressure_si, r_in="r", r_out="r")
def lame_stresses(p_in, p_out, r_in, r_out):
    """(hoop, radial, von Mises) at the bore of a closed thick-walled cylinder (ksi); absolute pressures,
    :func:`lame_stresses_si` (which refuses r_out at or below r_in).

    >>> from pmcalc import Q_
    >>> [round(s.to("ksi").m, 3) for s in lame_stresses(Q_(1, "ksi"), Q_(1, "ksi"), Q_(1, "in"), Q_(2, "in"))]
    [-1.0, -1.0, 0.0]
    """


@twin(blade_bending_si, ksi, differential_pressure="Delta_p_m", span="r", thickness="t_b")
def blade_bending(differential_pressure, span, thickness):
    """The root bending stress of a blade or vane, 3 dp b^2 / t^2 (ksi).

    >>> from pmcalc import Q_
    >>> round(blade_bending(Q_(1500, "psi"), Q_(0.5, "in"), Q_(0.1875, "in")).to("ksi").m, 3)
    32.0
    """


@twin(ball_contact_si, ksi, normal_force=("N", {"low": 0.0, "low_inclusive": True}), contact=_contact_model)
def ball_contact(normal_force, contact: str = "elliptic"):
    """The Hertz peak pressure of the design's ball (``data/design.toml``: 3/8 in, groove 0.52) on a straight
    track at a normal force (ksi); ``contact`` "elliptic" (exact) or "equivalent" (the synthesis' circle).

    >>> from pmcalc import Q_
    >>> round(ball_contact(Q_(1000, "lbf")).to("ksi").m, 1)
    476.1
    """

