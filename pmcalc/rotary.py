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
import numbers
from dataclasses import dataclass, fields, replace
from functools import cache, cached_property

import numpy as np
import pint
import sympy as sp

from . import requirements as req
from .axial_module import AT_REST, AxialModule, Motor, grid_si
from .core.data import Parameter, load_parameters, with_overrides
from .core.quantities import angle, arg, count, number, result, speed, speed_result, twin, twin_property
from .core.quantities import friction as friction_coefficient
from .core.quantities import speed as speed_arg  # the class below has a method named speed
from .core.symbols import sym
from .core.units import Q_, sigfig
from .equations import rotary as eq
from .kinematics import LAWS, CamLaw, cam

__all__ = ["Block", "MotorStats", "RotaryModule", "configurations", "design", "motor_stats"]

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
        # Validated once, in this order; the SI core is cached (parameters_si, stroke_limit_si, ring_mass_si).
        count(self.harmonics, "harmonics", ", the harmonics of the harmonic drive")
        count(self.blades, "blades", ", the blades of the rotary piston")
        if self.law not in LAWS:
            raise ValueError(f"law = {self.law!r} is not a cam law; valid: {', '.join(LAWS)}")
        for name in ("friction", "screw_friction"):
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, numbers.Real):
                raise TypeError(f"{name} = {value!r} is not a plain number: RotaryModule takes mu as a float "
                                "(from_data and configured take a dimensionless quantity)")
        self.parameters_si, self.ring_mass_si  # noqa: B018 - validated (and cached) here

    @cached_property
    def stroke_limit_si(self) -> float:
        """alpha_max (rad): the stroke the blades and vanes leave at the inner radius (<= 0: they do not fit)."""
        r_2 = float(arg(self.outer_radius, "outer_radius", "r_2"))
        r_1 = float(arg(self.inner_radius, "inner_radius", "r_1", high=r_2))
        t_b = float(arg(self.blade_thickness, "blade_thickness", "t_b"))
        t_v = float(arg(self.vane_thickness, "vane_thickness", "t_v"))
        return float(_lambdified(eq.stroke_limit, "n_b", "t_b", "t_v", "r_1")(self.blades, t_b, t_v, r_1))

    @cached_property
    def parameters_si(self) -> dict[str, float]:
        """The SI core: the module's parameters by symbol key (m, rad), validated."""
        r_2 = float(arg(self.outer_radius, "outer_radius", "r_2"))
        r_1 = float(arg(self.inner_radius, "inner_radius", "r_1", high=r_2))
        t_b = float(arg(self.blade_thickness, "blade_thickness", "t_b"))
        t_v = float(arg(self.vane_thickness, "vane_thickness", "t_v"))
        limit = self.stroke_limit_si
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
        friction_coefficient(self.friction)
        return dict(r_1=r_1, r_2=r_2, t_b=t_b, t_v=t_v, alpha=alpha, lambda_ps=lam, mu_ps=mu_ps,
                    L_b=float(arg(self.blade_length, "blade_length", "L_b")),
                    r_ps=float(arg(self.screw_radius, "screw_radius", "r_ps")),
                    r=float(arg(self.cam_radius, "cam_radius", "r")),
                    n=self.harmonics, n_b=self.blades)

    @cached_property
    def ring_mass_si(self) -> float:
        return float(arg(self.ring_mass, "ring_mass", "m_p"))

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
        for name in ("friction", "screw_friction"):
            if name in fields_:
                fields_[name] = float(friction_coefficient(fields_[name], name))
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

    @twin_property("stroke_limit_si", "alpha_max")
    def stroke_limit(self):
        """alpha_max, the stroke the blades and vanes leave (deg)."""

    @twin_property("blade_area_si", "A_b")
    def blade_area(self):
        """A_b = (r_2 - r_1) L_b: a blade spans the annulus radially over its axial length (in**2)."""

    @twin_property("pressure_centroid_si", "r_b_blade")
    def pressure_centroid(self):
        """r_b = (r_1 + r_2) / 2: the uniform pressure on a blade acts at mid-radius (in)."""

    @property
    def sector_area(self):
        return result(self._eval(eq.sector_area, "n_b", "r_1", "r_2"), "A_s")

    @property
    def chamber_area(self):
        return result(self._eval(eq.chamber_area, "alpha", "r_1", "r_2"), "A_c")

    @property
    def total_area(self):
        return result(self._eval(eq.total_area, "alpha", "n_b", "r_1", "r_2"), "A_t")

    @twin_property("total_volume_si", "V_T")
    def total_volume(self):
        """V_T = A_t L_b: the volume all blades sweep in one stroke (in**3)."""

    @twin_property("displacement_si", "D_p")
    def displacement(self):
        """D = 2 n V_T (in**3/rev)."""

    @twin_property("ring_stroke_si", "S")
    def ring_stroke(self):
        """S = r_ps tan(lambda) alpha (in): the harmonic drive's amplitude."""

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

    @twin("speed_si", speed_result, flow_rate=("Q", {"low": 0.0, "low_inclusive": True}))
    def speed(self, flow_rate):
        """The mean rotor speed at a flow rate, Q / D (rpm)."""

    @twin("flow_at_si", "Q", theta=angle, rotary_speed=speed_arg)
    def flow_at(self, theta, rotary_speed):
        """The flow drawn at each rotor angle at a constant rotor speed (gpm); its mean is D N."""

    # -- the torque chain (Figure 17) -------------------------------------------------------------------
    def torque_si(self, dp, omega=0.0):
        """The mean rotor torque (N m) at dp (Pa), by quadrature of eq. (15) over a stroke."""
        return self.ring_module.mean_torque_si(dp, omega)

    def torque_at_si(self, th, dp, omega=0.0):
        """The rotor torque (N m) at rotor angles th (rad), eqs. (11)-(15) with the ring's force."""
        return self.ring_module.torque_si(th, dp, omega)

    # The quadrature takes one differential pressure at a time: pointwise.
    @twin("torque_si", "T_bar", pointwise=True, differential_pressure="Delta_p_m", rotary_speed=speed_arg)
    def torque(self, differential_pressure, rotary_speed=AT_REST):
        """The mean rotor torque over a revolution at a differential pressure (ft*lbf)."""

    @twin("torque_at_si", "T_r", theta=angle, differential_pressure="Delta_p_m", rotary_speed=speed_arg)
    def torque_at(self, theta, differential_pressure, rotary_speed=AT_REST):
        """The rotor torque at each rotor angle (ft*lbf; signed)."""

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
