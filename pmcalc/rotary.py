"""The rotary piston module (paper sec. 6): block diagrams, configurations, speed and torque.

A rotary piston of n_b blades swings through its stroke alpha between n_b stationary
vanes; a power screw of radius r_ps and lead angle lambda_ps turns that rotary
reciprocation into the axial reciprocation of a ring; the ring drives the harmonic drive
(n harmonics, cam radius r) and the rotor, as the axial piston does in sec. 4. The
relations are derived in :mod:`pmcalc.equations.rotary`; this module evaluates them.

- Speed (Figure 16): the flow turns the rotary piston at omega_RP = Q / (n_b A_b r_b),
  the screw moves the ring at r_ps tan(lambda) omega_RP, and the rotor turns pi/n while the
  ring travels its stroke S = r_ps tan(lambda) alpha: the mean rotor speed is Q / D with
  D = 2 n V_T per revolution. Angle by angle, at a constant rotor speed, the flow the
  module draws follows the cam law: :meth:`RotaryModule.flow_at`.
- Torque (Figure 17): dp on the blades, T_RP = n_b dp A_b r_b, the screw's tangential
  force T_RP / r_ps, the ring's axial force with the screw's friction (the screw drives its
  load), and eqs. (14)-(15) at the harmonic drive (the load drives it). The ring is to the
  harmonic drive what the axial piston is: a constant axial force F_A on a cam of stroke S,
  so the angle-resolved torque is that of an :class:`pmcalc.axial_module.AxialModule` whose
  land area is F_A / dp (:attr:`RotaryModule.ring_module`), and motors of phased modules are
  :class:`pmcalc.axial_module.Motor` of it.

The block-diagram analysis is quasi-static, as the paper's (its sec. 6.2: "a linear block
diagram analysis may be used to predict trends and maximum values"): no leakage, no fluid
compressibility, the rotary piston's inertia left out; the ring's inertia enters only when a
rotor speed is given.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields, replace
from functools import cache, cached_property

import numpy as np
import pint
import sympy as sp

from . import requirements as req
from .axial_module import AT_REST, AxialModule, Motor, grid_si
from .control_volume.gaps import Gap
from .control_volume.model import SHARED_SI_KEYS, ChamberMotor, ChamberSI, shared_si
from .control_volume.stiffness import liner_stiffness_si
from .core.data import Parameter, load_parameters, with_overrides
from .core.quantities import angle, arg, count, number, result, speed
from .core.quantities import friction as friction_coefficient
from .core.symbols import sym
from .core.units import Q_, sigfig
from .equations import rotary as eq
from .kinematics import LAWS, CamLaw, cam

__all__ = ["Block", "MotorStats", "RotaryModule", "RotaryMotorModel", "RotarySI", "configurations", "cv_design",
           "design", "motor_stats"]

MODULES = (1, 2, 3, 4)


@cache
def design() -> dict[str, Parameter]:
    """The chapter's design data, ``data/rotary_module.toml`` (cached)."""
    return load_parameters("rotary_module.toml")


@cache
def _lambdified(builder, *args):
    """A relation's right-hand side lambdified in the symbols ``args`` (cached)."""
    expr = builder().rhs if callable(builder) else builder
    return sp.lambdify([sym(a) for a in args], expr, "numpy", cse=True)


@dataclass(frozen=True)
class Block:
    """One block of a block diagram: its name, its gain as sympy and as a number, the signal out of it."""

    name: str
    expression: sp.Expr
    gain: pint.Quantity
    output_name: str
    output: pint.Quantity


@dataclass(frozen=True)
class MotorStats:
    """A motor of phased rotary modules: mean, rms, minimum and maximum rotor torque and the ripple."""

    modules: int
    mean: pint.Quantity
    rms: pint.Quantity
    minimum: pint.Quantity
    maximum: pint.Quantity

    @property
    def ripple(self) -> float:
        return float((self.maximum - self.minimum) / self.mean)


@dataclass(frozen=True)
class RotaryModule:
    """A rotary piston module: rotary piston, power screw, ring and harmonic drive.

    Parameters (quantities unless said)
    ----------
    harmonics : int >= 1, n of the harmonic drive
    blades : int >= 1, n_b blades of the rotary piston (n_b vanes, 2 n_b chambers)
    stroke : angle, 0 < alpha <= alpha_max (the blades and vanes must fit)
    lead_angle : angle, 0 < lambda_ps < 90 deg - atan(screw_friction) (past it the screw locks)
    friction : float in [0, 1), mu at the harmonic drive's ball transfer
    screw_friction : float in [0, 1), mu_ps of the power screw
    inner_radius, outer_radius : r_1 < r_2 of the chambers
    blade_length : L_b; blade_thickness, vane_thickness : t_b, t_v
    screw_radius : r_ps; cam_radius : r of the harmonic drive; ring_mass : mass > 0
    law : the harmonic drive's cam law ("harmonic", "cycloidal", "polynomial345")

    SI core: the ``*_si`` members (floats in m, rad, Pa, m**3/s, N m).
    """

    harmonics: int
    blades: int
    stroke: pint.Quantity
    lead_angle: pint.Quantity
    friction: float
    screw_friction: float
    inner_radius: pint.Quantity
    outer_radius: pint.Quantity
    blade_length: pint.Quantity
    blade_thickness: pint.Quantity
    vane_thickness: pint.Quantity
    screw_radius: pint.Quantity
    cam_radius: pint.Quantity
    ring_mass: pint.Quantity
    law: str = "harmonic"

    def __post_init__(self):
        set_ = object.__setattr__
        set_(self, "harmonics", count(self.harmonics, "harmonics", ", the harmonics of the harmonic drive"))
        set_(self, "blades", count(self.blades, "blades", ", the blades of the rotary piston"))
        if self.law not in LAWS:
            raise ValueError(f"law = {self.law!r} is not a cam law; valid: {', '.join(LAWS)}")
        r_2 = float(arg(self.outer_radius, "outer_radius", "r_2"))
        r_1 = float(arg(self.inner_radius, "inner_radius", "r_1", high=r_2))
        t_b = float(arg(self.blade_thickness, "blade_thickness", "t_b"))
        t_v = float(arg(self.vane_thickness, "vane_thickness", "t_v"))
        limit = float(_lambdified(eq.stroke_limit, "n_b", "t_b", "t_v", "r_1")(self.blades, t_b, t_v, r_1))
        if limit <= 0:
            raise ValueError(
                f"blades = {self.blades} do not fit: {self.blades} blades and vanes of "
                f"{sigfig(Q_(t_b, 'm').to('in').m)} and {sigfig(Q_(t_v, 'm').to('in').m)} in need "
                f"{sigfig(math.degrees(2 * math.pi / self.blades - limit))} deg each at the inner radius, more than "
                f"the {sigfig(360 / self.blades)} deg sector: the valid range is blades <= "
                f"{int(2 * math.pi * r_1 / (t_b + t_v))} for this geometry")
        try:
            # The packing limit itself is valid: allow the round-off of its conversion to deg and back.
            alpha = float(arg(self.stroke, "stroke", "alpha", high=limit * (1 + 1e-12), high_inclusive=True))
            alpha = min(alpha, limit)
        except ValueError as exc:
            raise ValueError(f"{exc}: the {self.blades} blade(s) and vane(s) leave at most alpha_max") from None
        mu_ps = float(friction_coefficient(self.screw_friction, "screw_friction"))
        locking = float(_lambdified(eq.self_locking_lead(), "mu_ps")(mu_ps))
        try:
            lam = float(arg(self.lead_angle, "lead_angle", "lambda_ps", high=locking))
        except ValueError as exc:
            raise ValueError(f"{exc}: at 90 deg - atan(screw_friction) and past it the screw is self-locking, it "
                             "cannot drive the ring") from None
        set_(self, "friction", float(friction_coefficient(self.friction)))
        set_(self, "screw_friction", mu_ps)
        si = dict(r_1=r_1, r_2=r_2, t_b=t_b, t_v=t_v, alpha=alpha, lambda_ps=lam, mu_ps=mu_ps,
                  L_b=float(arg(self.blade_length, "blade_length", "L_b")),
                  r_ps=float(arg(self.screw_radius, "screw_radius", "r_ps")),
                  r=float(arg(self.cam_radius, "cam_radius", "r")),
                  n=self.harmonics, n_b=self.blades)
        set_(self, "parameters_si", si)  # the SI core: parameters by symbol key
        set_(self, "stroke_limit_si", limit)
        set_(self, "ring_mass_si", float(arg(self.ring_mass, "ring_mass", "m_p")))

    # -- construction ------------------------------------------------------------------------------
    @classmethod
    def from_data(cls, **overrides) -> RotaryModule:
        """The module of ``data/rotary_module.toml``; keywords override a design value or a field.

        Without ``stroke`` the stroke is the packing limit alpha_max; without ``lead_angle`` the lead
        angle is the one whose ring stroke keeps the design's maximum pressure angle
        (:meth:`configured`).
        """
        d = with_overrides(design(), overrides, "rotary_module.toml", known={f.name for f in fields(cls)})
        kw = {f.name: d[f.name] for f in fields(cls) if f.name in d and f.name not in ("stroke", "lead_angle")}
        kw["harmonics"] = int(np.asarray(number(d["harmonics"], "harmonics", "n")))
        kw["blades"] = int(np.asarray(number(d["blades"], "blades", "n_b")))
        return cls.configured(stroke=d.get("stroke"), lead_angle=d.get("lead_angle"),
                              pressure_angle_tangent=float(np.asarray(d["pressure_angle_tangent"].m)), **kw)

    @classmethod
    def configured(cls, *, stroke=None, lead_angle=None, pressure_angle_tangent=1.5, **fields_) -> RotaryModule:
        """A module whose stroke is the packing limit (unless given) and whose lead angle (unless given)
        makes the ring stroke S = 2 r tan(phi_max) / n: more harmonics, a smaller amplitude, the same
        maximum pressure angle (:func:`pmcalc.equations.rotary.amplitude_for_pressure_angle`)."""
        probe = cls(stroke=Q_(1e-6, "rad"), lead_angle=Q_(1.0, "deg"), **fields_)
        alpha = probe.stroke_limit_si if stroke is None else float(arg(stroke, "stroke", "alpha"))
        if lead_angle is None:
            s = float(_lambdified(eq.amplitude_for_pressure_angle, "r", "phi", "n")(
                probe.parameters_si["r"], math.atan(pressure_angle_tangent), probe.harmonics))
            lead_angle = Q_(math.atan(s / (probe.parameters_si["r_ps"] * alpha)), "rad").to("deg")
        return cls(stroke=Q_(alpha, "rad").to("deg"), lead_angle=lead_angle, **fields_)

    def with_(self, **changes) -> RotaryModule:
        """A copy with some fields changed (``harmonics``, ``blades``, ``stroke``, ``lead_angle``, ...)."""
        return replace(self, **changes)

    # -- geometry (SI core and quantities) ------------------------------------------------------------
    def _eval(self, builder, *names):
        return float(_lambdified(builder, *names)(*(self.parameters_si[k] for k in names)))

    @property
    def blade_area_si(self) -> float:
        return self._eval(eq.blade_area, "r_1", "r_2", "L_b")

    @property
    def pressure_centroid_si(self) -> float:
        return self._eval(eq.pressure_centroid, "r_1", "r_2")

    @property
    def total_volume_si(self) -> float:
        """V_T (m**3): the volume all blades sweep in one stroke."""
        return self._eval(eq.total_volume, "L_b", "alpha", "n_b", "r_1", "r_2")

    @property
    def displacement_si(self) -> float:
        """D = 2 n V_T (m**3/rev)."""
        return self._eval(eq.displacement, "L_b", "alpha", "n", "n_b", "r_1", "r_2")

    @property
    def ring_stroke_si(self) -> float:
        """S = r_ps tan(lambda) alpha (m)."""
        return self._eval(eq.ring_stroke, "alpha", "r_ps", "lambda_ps")

    @property
    def screw_efficiency(self) -> float:
        """eta_ps = tan(lambda) (1 - mu_ps tan(lambda)) / (tan(lambda) + mu_ps)."""
        return self._eval(eq.screw_efficiency, "lambda_ps", "mu_ps")

    @property
    def chambers(self) -> int:
        return 2 * self.blades

    @property
    def stroke_limit(self):
        """alpha_max, the stroke the blades and vanes leave (deg)."""
        return Q_(self.stroke_limit_si, "rad").to("deg")

    @property
    def blade_area(self):
        return result(self.blade_area_si, "A_b")

    @property
    def pressure_centroid(self):
        return result(self.pressure_centroid_si, "r_b_blade")

    @property
    def sector_area(self):
        return result(self._eval(eq.sector_area, "n_b", "r_1", "r_2"), "A_s")

    @property
    def chamber_area(self):
        return result(self._eval(eq.chamber_area, "alpha", "r_1", "r_2"), "A_c")

    @property
    def total_area(self):
        return result(self._eval(eq.total_area, "alpha", "n_b", "r_1", "r_2"), "A_t")

    @property
    def total_volume(self):
        return result(self.total_volume_si, "V_T")

    @property
    def displacement(self):
        """D = 2 n V_T (in**3/rev)."""
        return result(self.displacement_si, "D_p")

    @property
    def ring_stroke(self):
        """S (in): the harmonic drive's amplitude."""
        return Q_(self.ring_stroke_si, "m").to("in")

    # The cam, the ring's module and eta_hd are built once per module (a frozen dataclass: with_ makes a new one),
    # not on every call of the torque and the block gains.
    @cached_property
    def cam(self) -> CamLaw:
        """The harmonic drive the ring runs in: the law, the ring stroke, the cam radius, n harmonics."""
        return cam(self.law, self.ring_stroke, self.cam_radius, self.harmonics)

    @property
    def max_pressure_angle(self):
        return self.cam.max_pressure_angle

    @cached_property
    def ring_module(self) -> AxialModule:
        """The harmonic drive loaded by the ring: an axial module of land area F_A / dp, the ring's mass and
        the harmonic drive's friction (its angle-resolved torque is eqs. 11-15)."""
        si = self.parameters_si
        # F_A = T_RP eta_ps / (r_ps tan(lambda)) = dp n_b A_b r_b eta_ps / (r_ps tan(lambda)).
        area = (self.blades * self.blade_area_si * self.pressure_centroid_si * self.screw_efficiency
                / (si["r_ps"] * math.tan(si["lambda_ps"])))
        return AxialModule(self.cam, Q_(area, "m**2"), self.ring_mass, self.friction)

    # -- the speed chain (Figure 16) --------------------------------------------------------------------
    def speed_si(self, q):
        """The mean rotor speed (rad/s) at a flow q (m**3/s): 2 pi q / D."""
        return 2 * math.pi * np.asarray(q, dtype=float) / self.displacement_si

    def flow_at_si(self, th, omega):
        """The flow (m**3/s) the module draws at rotor angles th (rad) turning at omega (rad/s): the ring moves
        at v(theta) omega, the rotary piston at that over r_ps tan(lambda), the chambers grow n_b A_b r_b as fast."""
        si = self.parameters_si
        ring = np.abs(self.cam.velocity_si(th)) * omega
        return self.blades * self.blade_area_si * self.pressure_centroid_si * ring / (si["r_ps"] * math.tan(
            si["lambda_ps"]))

    def speed(self, flow_rate):
        """The mean rotor speed at a flow rate, Q / D (rpm)."""
        q = arg(flow_rate, "flow_rate", "Q", low=0.0, low_inclusive=True)
        return Q_(self.speed_si(q), "rad/s").to("rpm")

    def flow_at(self, theta, rotary_speed):
        """The flow drawn at each rotor angle at a constant rotor speed (gpm); its mean is D N."""
        return result(self.flow_at_si(angle(theta), speed(rotary_speed)), "Q")

    # -- the torque chain (Figure 17) -------------------------------------------------------------------
    def torque_si(self, dp, omega=0.0):
        """The mean rotor torque (N m) at dp (Pa), by quadrature of eq. (15) over a stroke."""
        return self.ring_module.mean_torque_si(dp, omega)

    def torque_at_si(self, th, dp, omega=0.0):
        """The rotor torque (N m) at rotor angles th (rad), eqs. (11)-(15) with the ring's force."""
        return self.ring_module.torque_si(th, dp, omega)

    def torque(self, differential_pressure, rotary_speed=AT_REST):
        """The mean rotor torque over a revolution at a differential pressure (ft*lbf)."""
        dp = arg(differential_pressure, "differential_pressure", "Delta_p_m")
        return result(np.vectorize(lambda p: self.torque_si(p, float(speed(rotary_speed))))(dp), "T_bar")

    def torque_at(self, theta, differential_pressure, rotary_speed=AT_REST):
        """The rotor torque at each rotor angle (ft*lbf; signed)."""
        dp = arg(differential_pressure, "differential_pressure", "Delta_p_m")
        return result(self.torque_at_si(angle(theta), dp, speed(rotary_speed)), "T_r")

    def ideal_mean_torque(self, differential_pressure):
        """dp D / (2 pi) (ft*lbf): the mean torque without friction."""
        dp = arg(differential_pressure, "differential_pressure", "Delta_p_m")
        return result(dp * self.displacement_si / (2 * math.pi), "T_bar")

    def harmonic_drive_efficiency(self) -> float:
        """eta_hd: the mean rotor torque over the frictionless one for the ring's force (no inertia)."""
        return self._hd_efficiency

    @cached_property
    def _hd_efficiency(self) -> float:
        return self.ring_module.mechanical_efficiency(Q_(1.0, "psi"))

    def mechanical_efficiency(self, differential_pressure=None, rotary_speed=AT_REST) -> float:
        """Mean torque over dp D / (2 pi): eta_ps eta_hd (without inertia it does not depend on dp)."""
        dp = Q_(1.0, "psi") if differential_pressure is None else differential_pressure
        return float(self.torque(dp, rotary_speed) / self.ideal_mean_torque(dp))

    # -- block diagrams --------------------------------------------------------------------------------------
    def speed_chain(self, flow_rate) -> list[Block]:
        """Figure 16 evaluated: each block's gain (its sympy expression and value) and the signal after it."""
        q = float(arg(flow_rate, "flow_rate", "Q", low=0.0, low_inclusive=True))
        blocks = eq.speed_blocks()
        units = {"rotary piston": ("rad/m**3", "omega_RP", "rad/s", "rpm"),
                 "power screw": ("m/rad", "u_ring", "m/s", "in/s"),
                 "harmonic drive": ("rad/m", "omega", "rad/s", "rpm")}
        out, signal = [], q
        for name, expr in blocks.items():
            gain = self._gain(expr)
            signal *= gain
            unit, key, si_unit, shown = units[name]
            out.append(Block(name, expr, Q_(gain, unit), key, Q_(signal, si_unit).to(shown)))
        return out

    def torque_chain(self, differential_pressure) -> list[Block]:
        """Figure 17 evaluated (the harmonic drive as its cycle mean, with its mean efficiency eta_hd)."""
        dp = float(arg(differential_pressure, "differential_pressure", "Delta_p_m"))
        units = {"blade": ("m**2", "F_b", "N", "lbf"), "rotary piston": ("m", "T_RP", "N*m", "ft*lbf"),
                 "power screw": ("1/m", "F_T_PS", "N", "lbf"), "screw to ring": ("", "F_A", "N", "lbf"),
                 "harmonic drive": ("", "F_T_HD", "N", "lbf"), "rotor": ("m", "T_bar", "N*m", "ft*lbf")}
        out, signal = [], dp
        for name, expr in eq.torque_blocks().items():
            gain = self._gain(expr)
            signal *= gain
            unit, key, si_unit, shown = units[name]
            out.append(Block(name, expr, Q_(gain, unit or "dimensionless"), key, Q_(signal, si_unit).to(shown)))
        return out

    def _gain(self, expr) -> float:
        values = {sym(k): v for k, v in self.parameters_si.items()}
        values.update({sym("eta_hd"): self.harmonic_drive_efficiency(), sym("A_b"): self.blade_area_si,
                       sym("r_b_blade"): self.pressure_centroid_si, sym("S"): self.ring_stroke_si})
        return float(expr.subs(values))

    # -- periods ---------------------------------------------------------------------------------------------
    def oscillation_frequency(self, rotary_speed):
        """f_p = n N: the rotary piston swings out and back n times per rotor revolution (Hz)."""
        return Q_(float(self.harmonics * speed(rotary_speed) / (2 * math.pi)), "Hz")

    def cycle_periods(self, rotary_speed):
        """(t_t, t_p): the total cycle 1 / f_p and the pressure cycle, one stroke, t_t / 2 (s)."""
        t_t = 1 / self.oscillation_frequency(rotary_speed)
        return t_t.to("s"), (t_t / 2).to("s")


def motor_stats(module: RotaryModule, modules: int, differential_pressure, rotary_speed=AT_REST) -> MotorStats:
    """A motor of ``modules`` rotary modules phased by beta / modules on one rotor (uniform periodic grid)."""
    motor = Motor(module.ring_module, count(modules, "modules"))
    dp = float(arg(differential_pressure, "differential_pressure", "Delta_p_m"))
    t = motor.torque_si(grid_si(), dp, float(speed(rotary_speed)))
    return MotorStats(motor.modules, result(t.mean(), "T_bar"), result(np.sqrt(np.mean(t**2)), "T_bar"),
                      result(t.min(), "T_r"), result(t.max(), "T_r"))


def configurations(max_harmonics: int = 6) -> dict[str, RotaryModule]:
    """The configurations of Figures 18-19: n harmonics paired with n blades, n = 1 ... 6, each at its packing
    stroke and the lead angle that keeps the design's maximum pressure angle.

    >>> c = configurations()
    >>> list(c)[:2], round(c["n = 3, 3 blades"].max_pressure_angle.to("deg").m, 2)
    (['n = 1, 1 blade', 'n = 2, 2 blades'], 56.31)
    """
    out = {}
    for n in range(1, count(max_harmonics, "max_harmonics") + 1):
        out[f"n = {n}, {n} blade{'s' if n > 1 else ''}"] = RotaryModule.from_data(harmonics=n, blades=n)
    return out


@dataclass(frozen=True)
class CheckRow:
    """One motor against the section 2 requirement: its mean torque and the largest bit it turns per rock."""

    motor: str
    torque: pint.Quantity
    largest_bit: dict  # rock label -> Quantity (in)


def requirement_check(torques: dict, rocks, depth_of_cut) -> list[CheckRow]:
    """For each motor (name -> mean torque), the largest bit it turns at ``depth_of_cut`` in each rock (eq. 2).

    >>> from pmcalc import Q_
    >>> from pmcalc.core.data import rocks
    >>> row, = requirement_check({"x": Q_(35200, "in*lbf")}, [rocks()["hard_end"]], Q_(0.1, "in/rev"))
    >>> round(row.largest_bit["44 ksi hard end"].to("in").m, 6)
    8.0
    """
    return [CheckRow(name, t.to("ft*lbf"), {r.label: req.largest_bit(t, r.ucs, depth_of_cut).to("in") for r in rocks})
            for name, t in torques.items()]


# -- the rotary module's control volume (issue 18) --------------------------------------------------------------------

@cache
def cv_design() -> dict[str, Parameter]:
    """What the block diagram leaves out, ``data/rotary_control_volume.toml`` (cached)."""
    return load_parameters("rotary_control_volume.toml")


#: The design values the rotary control volume takes from the axial motor's file (the same valves, orifice, water
#: and nuclei), so that both motors are solved on the same physics.
SHARED_KEYS = ("port_ramp", "valve_advance", "valve_overlap", "discharge_coefficient", "orifice_transition",
               "temperature", "free_gas", "gas_exponent", "liner_modulus", "liner_poisson")
_OWN_KEYS = ("end_clearance", "port_drop", "design_speed", "port_land", "port_passage_length", "blade_clearance",
             "hub_clearance", "face_land", "hub_bore_radius", "screw_sleeve_length", "steel_density",
             "thrust_bearing_friction", "thrust_bearing_radius", "spline_friction", "spline_radius")
_OPTIONS = ("compression", "gap_law", "fluid", "port_area")


def _plain(value) -> float:
    """A dimensionless design value as a float (a data file's quantity or a keyword's number)."""
    return float(np.asarray(value.to("dimensionless").m if isinstance(value, pint.Quantity) else value))


@dataclass(frozen=True)
class RotarySI(ChamberSI):
    """The rotary control volume's design values as SI floats: the fields :class:`ChamberMotor` reads
    (:class:`pmcalc.control_volume.model.ChamberSI`) and the rotary module's own."""

    A_vol: float  # the chambers' volume per metre of the ring's travel, n_b A_b r_b / (r_ps tan lambda)
    I_rp: float  # the rotary piston's moment of inertia (kg m**2)
    eta_screw: float
    eta_thrust: float
    eta_spline: float


@dataclass(frozen=True)
class RotaryMotorModel(ChamberMotor):
    """A motor of ``modules`` rotary piston modules with rotary valves: the control volume of chapter 6's module.

    The n_b blades of a module and the n_b vanes between them make 2 n_b chambers, alternately A (growing while
    the ring rises) and B; by symmetry the n_b chambers of a kind hold one pressure, so a module is two lumped
    chambers, as the axial module is, whose volume per unit of the ring's travel z is
    A_vol = n_b A_b r_b / (r_ps tan lambda) (the rotary piston turns z / (r_ps tan lambda)). It is solved by the
    same parts as the axial motor (:class:`pmcalc.control_volume.ChamberMotor`: the ports and their timing, the
    gap law in every regime, the chamber's stiffness with cavitation, the periodic solve, the quadratures).

    What the block diagram leaves out, here in:

    - an **end clearance** and **real ports**: each chamber's port is a slot in the end plate beside its vane,
      sized for ``port_drop`` at the design flow's peak, which the blade must not cover at the end of its
      stroke: the stroke is the packing limit less twice (end clearance + the port's arc), the dead volume what
      is left at the stroke's end plus the port's passage;
    - **leakage** past the blades' tips and sides (``"blade"``), the vanes' tips on the hub (``"hub"``), both
      with the walls' drag, and from the chambers across the hub's end faces to the rotor's bore (``"gland"``);
    - the **rotary piston's inertia** (its hub, blades and screw sleeve), reflected to the ring;
    - the friction of the **power screw**, of the **two thrust bearings** that carry the ring's force on the
      rotary piston, and of the ring's **anti-rotation spline**, and the harmonic drive's (eqs. 12-15).

    Build with :meth:`from_data`; change with :meth:`with_` (which rebuilds the stroke and ports). ``rotary`` is
    the rotary module (its block diagram, at the stroke the ports leave); ``module`` the harmonic drive as the
    solve sees it.

    >>> from pmcalc import Q_
    >>> m = RotaryMotorModel.from_data()
    >>> m.modules, m.rotary.chambers, round(m.displacement.to("in**3/turn").m, 2)
    (2, 6, 54.01)
    >>> run = m.simulate(Q_(200, "rpm"), Q_(2600, "psi"), Q_(2000, "psi"))
    >>> round(run.mean_torque.to("ft*lbf").m), round(run.torque.min().to("ft*lbf").m), run.regime
    (270, 205, 'motor')
    """

    rotary: RotaryModule
    modules: int
    port_area: pint.Quantity
    dead_volume: pint.Quantity
    values: tuple  # (name, value) of the design values of the three data files, after the overrides
    compression: str = "isentropic"
    gap_law: str = "regimes"
    fluid: object = "water"

    def __post_init__(self):
        self.check_timing()

    # -- construction -------------------------------------------------------------------------------------------
    @classmethod
    def from_data(cls, modules=None, **overrides) -> RotaryMotorModel:
        """The two-module motor of the data files; keywords override a design value of
        ``data/rotary_module.toml`` (``harmonics``, ``blades``, ``blade_length``, ``friction``, ...),
        ``data/rotary_control_volume.toml`` (``end_clearance``, ``port_drop``, ``blade_clearance``, ...), the
        shared ones of ``data/control_volume.toml`` (``temperature``, ``port_ramp``, ...), or ``port_area``
        (instead of the one ``port_drop`` sizes), ``fluid`` (``"water"``, a mud's name or a
        :class:`pmcalc.fluid.DrillingMud`), ``compression``, ``gap_law``."""
        from .control_volume import design as axial_cv_design
        from .control_volume.model import power_fluid

        module_keys = {f.name for f in fields(RotaryModule)} | set(design())
        known = module_keys | set(_OWN_KEYS) | set(SHARED_KEYS) | set(_OPTIONS)
        unknown = set(overrides) - known
        if unknown:
            raise TypeError(f"no design value {sorted(unknown)}; known: {sorted(known)}")
        own = {k: p.value for k, p in cv_design().items()}
        shared = {k: axial_cv_design()[k].value for k in SHARED_KEYS}
        own.update({k: v for k, v in overrides.items() if k in _OWN_KEYS})
        shared.update({k: v for k, v in overrides.items() if k in SHARED_KEYS})
        module_over = {k: v for k, v in overrides.items() if k in module_keys}
        n_mod = count(own["modules"].m if modules is None else modules, "modules")
        fluid = power_fluid(overrides.get("fluid", "water"))
        probe = RotaryModule.from_data(**{k: v for k, v in module_over.items() if k != "stroke"})
        si = probe.parameters_si
        r_1, r_2, n_b = si["r_1"], si["r_2"], probe.blades
        span = r_2 - r_1 - 2 * float(arg(own["port_land"], "port_land", "L_l", high=(r_2 - r_1) / 2))
        # The ports: each chamber's slot in the end plate, sized for port_drop at the peak of the flow a module draws
        # at the design speed (water at 20 C, 998.2 kg/m**3: sized once, not per fluid). That flow is the stroke's,
        # and the stroke is what the ports and the end clearance leave: alpha = alpha_max - 2 (delta + c alpha),
        # with the port's arc c alpha, solved in closed form.
        C_d = float(_plain(shared["discharge_coefficient"]))
        r_mid = 0.5 * (r_1 + r_2)
        end = float(arg(own["end_clearance"], "end_clearance", "L_l", low=0.0, low_inclusive=True)) / r_1
        th = np.linspace(0.0, 2 * math.pi / probe.harmonics, 4000, endpoint=False)  # a uniform periodic grid
        v = np.abs(probe.cam.velocity_si(th))
        peak_over_mean = float(v.max() / v.mean())
        drop = float(arg(own["port_drop"], "port_drop", "Delta_p_m"))
        omega = float(speed(own["design_speed"], "design_speed"))
        # the module's displacement per radian of stroke, and the port area per radian of stroke
        d_alpha = 2 * probe.harmonics * n_b * si["L_b"] * (r_2**2 - r_1**2) / 2
        area_per_alpha = d_alpha * omega / (2 * math.pi) * peak_over_mean / (C_d * math.sqrt(2 * drop / 998.2))
        if "port_area" in overrides:
            A_total = float(arg(overrides["port_area"], "port_area", "A_max"))
            port_arc = A_total / n_b / (span * r_mid)
            alpha = probe.stroke_limit_si - 2 * (end + port_arc)
        else:
            c = area_per_alpha / (n_b * span * r_mid)
            alpha = (probe.stroke_limit_si - 2 * end) / (1 + 2 * c)
            A_total = area_per_alpha * alpha
            port_arc = c * alpha
        lost = 2 * (end + port_arc)
        if "stroke" in module_over:
            alpha = float(arg(module_over["stroke"], "stroke", "alpha"))
        if alpha <= 0 or alpha + lost > probe.stroke_limit_si * (1 + 1e-9):
            raise ValueError(
                f"no stroke is left: the blades' packing limit {sigfig(math.degrees(probe.stroke_limit_si))} deg "
                f"less twice the end clearance ({sigfig(math.degrees(end))} deg) and the port's arc "
                f"({sigfig(math.degrees(port_arc))} deg for {sigfig(Q_(A_total / n_b, 'm**2').to('in**2').m)} in^2 "
                f"a chamber) leaves {sigfig(math.degrees(probe.stroke_limit_si - lost))} deg; the valid range of "
                "the stroke is (0, that]: fewer blades, a larger port_drop or a smaller end_clearance")
        module = RotaryModule.from_data(**{**module_over, "stroke": Q_(alpha, "rad").to("deg")})
        L_b = module.parameters_si["L_b"]
        passage = float(arg(own["port_passage_length"], "port_passage_length", "L_l"))
        V_0 = n_b * (0.5 * (end + port_arc) * (r_2**2 - r_1**2) * L_b + A_total / n_b * passage)
        # every design value after the overrides, and the overrides of the module and the ports themselves, so that
        # with_ rebuilds the same motor with a change
        given = {k: v for k, v in overrides.items() if k in module_keys or k == "port_area"}
        values = {**own, **shared, **given, "modules": n_mod}
        return cls(rotary=module, modules=n_mod, port_area=Q_(A_total, "m**2").to("in**2"),
                   dead_volume=Q_(V_0, "m**3").to("in**3"), values=tuple(sorted(values.items())),
                   compression=overrides.get("compression", "isentropic"),
                   gap_law=overrides.get("gap_law", "regimes"), fluid=fluid)

    @cached_property
    def _overrides(self) -> dict:
        return dict(self.values)

    def value(self, name: str):
        """A design value of the motor (after the overrides): ``value("end_clearance")``, ..."""
        try:
            return self._overrides[name]
        except KeyError:
            raise KeyError(f"no design value {name!r}; known: {sorted(self._overrides)}") from None

    def with_(self, **changes) -> RotaryMotorModel:
        """A copy with some design values changed, rebuilt from the data (the stroke, the ports and the dead
        volume follow the geometry)."""
        m = self.rotary
        kept = {**{k: v for k, v in self._overrides.items() if k != "modules"}, "harmonics": m.harmonics,
                "blades": m.blades, "friction": m.friction, "screw_friction": m.screw_friction, "law": m.law,
                "compression": self.compression, "gap_law": self.gap_law, "fluid": self.fluid}
        for f in ("inner_radius", "outer_radius", "blade_length", "blade_thickness", "vane_thickness",
                  "screw_radius", "cam_radius", "ring_mass"):
            kept[f] = getattr(m, f)
        modules = changes.pop("modules", self.modules)
        return RotaryMotorModel.from_data(modules=modules, **{**kept, **changes})

    # -- the SI core ---------------------------------------------------------------------------------------------
    @cached_property
    def si(self) -> RotarySI:
        v = self._overrides
        m = self.rotary
        s = m.parameters_si
        r_1, r_2, L_b, n_b = s["r_1"], s["r_2"], s["L_b"], m.blades
        housing = float(arg(design()["housing_diameter"].value, "housing_diameter", "d_o", low=2 * r_2))
        rho_s = float(arg(v["steel_density"], "steel_density", "rho"))
        r_0 = float(arg(v["hub_bore_radius"], "hub_bore_radius", "r", high=r_1))
        sleeve = float(arg(v["screw_sleeve_length"], "screw_sleeve_length", "L_l"))
        r_ps, lam = s["r_ps"], s["lambda_ps"]
        # the rotary piston: its hub (a tube r_0..r_1), its blades (plates r_1..r_2) and the screw's sleeve
        # (1/4 in thick at the screw radius)
        t_sl = Q_(0.25, "in").to("m").m
        I_hub = rho_s * math.pi * L_b * (r_1**4 - r_0**4) / 2
        span, r_mid = r_2 - r_1, 0.5 * (r_1 + r_2)
        I_blades = n_b * rho_s * s["t_b"] * L_b * span * (r_mid**2 + span**2 / 12)
        a, b = r_ps - t_sl / 2, r_ps + t_sl / 2
        I_sleeve = rho_s * math.pi * sleeve * (b**4 - a**4) / 2
        mu_tb = float(friction_coefficient(_plain(v["thrust_bearing_friction"]), "thrust_bearing_friction"))
        r_tb = float(arg(v["thrust_bearing_radius"], "thrust_bearing_radius", "r"))
        mu_sp = float(friction_coefficient(_plain(v["spline_friction"]), "spline_friction"))
        r_sp = float(arg(v["spline_radius"], "spline_radius", "r"))
        eta_ps = m.screw_efficiency
        lead = r_ps * math.tan(lam)
        eta_sp = 1 - mu_sp * lead / (eta_ps * r_sp)
        if eta_sp <= 0:
            raise ValueError(f"spline_friction = {mu_sp} locks the ring: its friction force exceeds the screw's "
                             f"axial force (valid range: below {sigfig(eta_ps * r_sp / lead)} for this screw)")
        E = float(arg(v["liner_modulus"], "liner_modulus", "E_y"))
        nu = float(number(_plain(v["liner_poisson"]), "liner_poisson", "nu_p", high=0.5))
        return RotarySI(
            V_0=float(arg(self.dead_volume, "dead_volume", "V_0")),
            # a module's ports cannot be larger than the end plate's annulus they are cut in
            A_max=float(arg(self.port_area, "port_area", "A_max", low=0.0, low_inclusive=True,
                            high=math.pi * (r_2**2 - r_1**2), high_inclusive=True)),
            **shared_si(**{k: v[k] for k in SHARED_SI_KEYS}),
            # the chambers' outer wall is the housing's bore (the blades' tips seal on it): its compliance
            K_c=liner_stiffness_si(2 * r_2, housing, E, nu),
            A_vol=n_b * m.blade_area_si * m.pressure_centroid_si / lead,
            I_rp=I_hub + I_blades + I_sleeve,
            eta_screw=eta_ps,
            eta_thrust=1 / (1 + mu_tb * r_tb * eta_ps / lead),
            eta_spline=eta_sp,
        )

    @cached_property
    def module(self) -> AxialModule:
        """The harmonic drive loaded by the ring, as the solve's module (``rotary`` is the rotary module itself):
        the ring's cam, the chambers' volume per unit of its travel as the area (so that its displacement is the
        module's), the ring's mass, the harmonic drive's friction."""
        return AxialModule(self.rotary.cam, Q_(self.si.A_vol, "m**2"), self.rotary.ring_mass, self.rotary.friction)

    # -- what the solve needs (ChamberMotor) ------------------------------------------------------------------------
    def _lengths(self):
        s = self.rotary.parameters_si
        return s["r_1"], s["r_2"], s["L_b"], self.rotary.blades, s["t_b"], s["t_v"]

    def gaps(self) -> dict[str, Gap]:
        """The leakage paths of a module, all n_b blades and vanes together: across each blade (its tip on the
        housing bore and its two sides on the end plates, over the blade's thickness), across each vane (its tip
        on the hub, over the vane's thickness), and from each lumped chamber across the hub's end faces to the
        rotor's bore (the exhaust: two faces, over the chambers' half of the hub's circumference, on the land)."""
        r_1, r_2, L_b, n_b, t_b, t_v = self._lengths()
        v = self._overrides
        c_b = float(arg(v["blade_clearance"], "blade_clearance", "c_r", low=0.0, low_inclusive=True))
        c_h = float(arg(v["hub_clearance"], "hub_clearance", "c_r", low=0.0, low_inclusive=True))
        land = float(arg(v["face_land"], "face_land", "L_l"))
        return {"blade": Gap(n_b * (L_b + 2 * (r_2 - r_1)), c_b, t_b, 0.0, self.gap_law),
                "hub": Gap(n_b * L_b, c_h, t_v, 0.0, self.gap_law),
                "gland": Gap(2 * math.pi * r_1, c_b, land, 0.0, self.gap_law)}

    def gap_drags_si(self, omega: float) -> dict[str, float]:
        """The walls' drag flow across (A to B) per unit of the ring's dz/dtheta: -(c/2) U for each gap, the blades'
        tips moving at r_2 psi', their sides at the mid radius, the hub under the vanes at r_1, with
        psi' = omega dz/dtheta / (r_ps tan lambda)."""
        r_1, r_2, L_b, n_b, _, _ = self._lengths()
        g = self.gaps()
        s = self.rotary.parameters_si
        lead = s["r_ps"] * math.tan(s["lambda_ps"])
        r_mid = 0.5 * (r_1 + r_2)
        blade = g["blade"].clearance / 2 * n_b * (L_b * r_2 + 2 * (r_2 - r_1) * r_mid)
        hub = g["hub"].clearance / 2 * n_b * L_b * r_1
        return {"blade": -blade * omega / lead, "hub": -hub * omega / lead}

    @property
    def rotary_inertia_mass_si(self) -> float:
        """The rotary piston's inertia reflected to the ring, I_RP / (r_ps tan lambda)^2 (kg)."""
        s = self.rotary.parameters_si
        return self.si.I_rp / (s["r_ps"] * math.tan(s["lambda_ps"])) ** 2

    @property
    def moving_mass_si(self) -> float:
        """The ring's mass and the rotary piston's inertia reflected to it (kg)."""
        return self.rotary.ring_mass_si + self.rotary_inertia_mass_si

    @property
    def port_count(self) -> int:
        """Each of the n_b chambers of a kind has its own port: A_max is shared by n_b slots."""
        return self.rotary.blades

    @property
    def chain_efficiency(self) -> float:
        """eta_ps eta_tb eta_sp: the power screw, the thrust bearings and the spline, in the motoring direction."""
        si = self.si
        return si.eta_screw * si.eta_thrust * si.eta_spline

    def cam_force_si(self, th, P_A, P_B, omega):
        """(F_A on the harmonic drive, F_A without the losses before it) at angles th. The blades' torque less the
        rotary piston's inertia, reflected to the ring, A_vol (P_A - P_B) - I_RP zddot / (r_ps tan lambda)^2, passes
        the power screw, the thrust bearings and the spline (their efficiency eta when it drives the ring, 1/eta
        when the ring drives it back); the ring's own inertia follows."""
        mod, si = self.module, self.si
        zdd = mod.cam.acceleration_si(th) * omega**2
        zdot = mod.cam.velocity_si(th) * omega
        drive = si.A_vol * (np.asarray(P_A) - np.asarray(P_B)) - self.rotary_inertia_mass_si * zdd
        eta = self.chain_efficiency
        through = np.where(drive * zdot >= 0, eta * drive, drive / eta)
        ring = self.rotary.ring_mass_si * zdd
        return through - ring, drive - ring

    # -- the block diagram's prediction for the same module ----------------------------------------------------------
    def block_diagram_si(self, flow_rate: float, dp: float) -> dict:
        """Chapter 6's lossless block diagram for this motor's module (its stroke and lead angle): the mean speed
        Q / D (rad/s) and the mean torque dp D / (2 pi) (N m), with ``modules`` modules."""
        D = self.rotary.displacement_si * self.modules
        return {"speed": 2 * math.pi * flow_rate / D, "torque": dp * D / (2 * math.pi),
                "mechanical_torque": self.modules * self.rotary.torque_si(dp)}

    @property
    def packing_displacement(self):
        """The displacement at the blades' packing limit, chapter 6's module (in**3/rev, all modules): D is
        proportional to the stroke."""
        s = self.rotary.parameters_si
        return self.displacement * (self.rotary.stroke_limit_si / s["alpha"])
