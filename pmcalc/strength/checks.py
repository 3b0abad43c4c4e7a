"""The strength checks a motor designer makes on the axial and the rotary module, the steels cited: each a stress of
:mod:`pmcalc.strength.formulas` against its allowable of :mod:`pmcalc.strength.allowables` (:class:`Check`, both in
ksi).

- the balls' **Hertz contact** pressure, at the harmonic drive's ball transfer (the cam track) and, in the rotary
  module, the power screw's ball track, against the static limit of ball bearings, 4200 MPa (ISO 76:2006). The
  ball of ``data/design.toml`` (3/8 in) runs in a groove of radius 0.52 ball diameters cut in a track taken
  straight along the rolling direction: at the largest pressure angle, where the ball's force peaks, the
  harmonic law's profile has its inflection. The contact is an elongated ellipse (the groove's radius is 26
  times the relative one along the track) and is solved exactly (:func:`~pmcalc.strength.formulas.hertz_elliptic_si`;
  Johnson, *Contact Mechanics*, sec. 4.2). The equivalent circle (Greenwood's R_e = sqrt(R_x R_y),
  :func:`~pmcalc.strength.formulas.hertz_equivalent_si`) gives 0.79 of its peak pressure at this conformity
  (``contact="equivalent"`` selects it);
- **torsion** of the rotor (a tube in the axial module, a solid shaft in the rotary one) and of the rotary
  piston's hub, tau = 16 T d_o / (pi (d_o^4 - d_i^4)) (Roark, table 10.1), against the shear yield, 0.577 of
  the tensile yield (von Mises; Shigley);
- the rotary piston's **blades and vanes** as cantilevered strips under the differential pressure, root stress
  3 dp b^2 / t^2 (Roark), against the yield;
- the **liner and housing walls** as thick-walled cylinders (Lame; Roark, table 13.5), closed-ended, the von
  Mises stress at the bore (where it is largest) against the yield.

The allowables are at the check's temperature over the check's own safety factor, on the load, so that a check's
``ratio`` is below 1 exactly where the motor carries its load times the safety factor. The largest differential
pressure at which every check holds is the motor's rating (:func:`max_pressure_for`; :mod:`pmcalc.rating`, on the
control-volume solution's peaks).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import pint
from scipy.optimize import brentq

from ..axial_module import Motor
from ..axial_module import design as axial_design
from ..core.quantities import arg, count
from ..core.units import Q_, sigfig
from ..rotary import design as rotary_design
from ..rotary import motor_stats
from .formulas import (
    absolute_pressure_si,
    ball_contact_si,
    ball_value,
    blade_bending_si,
    ksi,
    lame_stresses_si,
    torsion_shear_si,
)
from .limits import Allowables, allowables, material_value

#: The bracket the pressure limits are searched in (psi).
PRESSURE_BRACKET = 5000.0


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


def _ball_diameter(model=None) -> float:
    """The ball's diameter (m): the model's own (``ball_diameter``, where it has one) or ``data/design.toml``'s."""
    d = getattr(model, "ball_diameter", None)
    return ball_value("ball_diameter", "m") if d is None else float(arg(d, "ball_diameter", "D_i"))


def _check(name: str, value_si: float, limit_si: float, source: str) -> Check:
    return Check(name, ksi(value_si), ksi(limit_si), source)


def _lbf(x: float) -> str:
    return f"{sigfig(Q_(x, 'N').to('lbf').m)} lbf"


def _contact_check(name: str, F_N: float, allow: Allowables, contact: str, what: str,
                   ball_diameter: float | None = None) -> Check:
    d = ball_value("ball_diameter", "m") if ball_diameter is None else ball_diameter
    ball = sigfig(Q_(d, "m").to("in").m)
    kind = "elliptical contact (Johnson 4.2)" if contact == "elliptic" else "equivalent circle (Greenwood)"
    return _check(name, ball_contact_si(F_N, contact, d), allow.contact,
                  f"Hertz p0, {kind}, of a {ball} in ball in its {sigfig(ball_value('groove_conformity'))} groove at "
                  f"N = {_lbf(F_N)} ({what}); limit ISO 76:2006's 4200 MPa for ball bearings"
                  f"{allow.note('contact')}")


def _wall_check(name: str, p_in: float, p_out: float, d_in: float, d_out: float, allow: Allowables,
                what: str) -> Check:
    _, _, vm = lame_stresses_si(p_in, p_out, d_in / 2, d_out / 2)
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
    balls = ball_value("balls_per_module")
    ball = _ball_diameter(model)
    F_N = abs(F_A) / math.cos(phi) / balls
    d_r = float(model.rotor_diameter.to("m").m)
    bore = material_value("rotor_bore", "m")
    if not bore < d_r:
        raise ValueError(f"rotor_diameter = {sigfig(Q_(d_r, 'm').to('in').m)} in is outside the valid range: above "
                         f"the rotor's bore, {sigfig(Q_(bore, 'm').to('in').m)} in (data/strength.toml rotor_bore)")
    d_l, d_lo = (float(q.to("m").m) for q in (model.liner_bore, model.liner_outer_diameter))
    d_h = float(axial_design()["housing_diameter"].value.to("m").m)
    # A liner shrunk into the housing (the design, liner_outer_diameter = housing) is one wall with it: the housing
    # is checked where it carries the supply alone, unlined; around a separate liner it is bored to the liner's OD.
    d_hb = d_lo if d_lo < d_h * (1 - 1e-9) else material_value("axial_housing_bore", "m")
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
    P_s = absolute_pressure_si(supply_pressure, "supply_pressure")
    P_e = absolute_pressure_si(exhaust_pressure, "exhaust_pressure")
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
    wall = material_value("hub_wall", "m")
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
    P_e = absolute_pressure_si(exhaust_pressure, "exhaust_pressure")
    allow = allowables(temperature, safety_factor=safety_factor, shaft_yield=shaft_yield)
    si, d_rotor = _rotary_geometry(module)
    balls = ball_value("balls_per_module")
    screw_balls = material_value("screw_balls")  # data/strength.toml: the screw's own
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
    d_hb = 2 * si["r_2"] + 2 * material_value("sleeve_thickness", "m")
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
    P_s = absolute_pressure_si(supply_pressure, "supply_pressure")
    P_e = absolute_pressure_si(exhaust_pressure, "exhaust_pressure")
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
    P_e = absolute_pressure_si(exhaust_pressure, "exhaust_pressure")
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
