"""Torque of one axial piston module and of a motor of phased modules (paper secs. 4.3-4.4).

Valving assumed
---------------
The piston is double-acting, with equal areas A_p on both lands: the rotary
valves (keyed to the rotor) put the differential pressure dp on the extension
land while the cam law's velocity is positive and on the retraction land while
it is negative, switching at the dwells. In eq. (11) that is p_1 - p_2 = +dp on
the extension stroke and -dp on the return, pressures above the exhaust. Each
stroke then does the work dp A_p S: the ideal displacement is D = 2 m A_p S per
revolution and the ideal mean torque dp D / (2 pi) (friction and inertia zero).

The axial force on the cam is F_A = F_R of eq. (11), with the piston's inertia
m_p a omega^2 at a constant rotor speed omega; the torque is eq. (15) at the
pressure angle of eq. (9), with the sign conventions of :mod:`pmcalc.forces`
(negative: the module absorbs torque). Pressure transients at the valve
switching (the paper's sec. 5) are not modelled here.

Means are integrals: :meth:`AxialModule.mean_torque` integrates over one
rise-return period by adaptive quadrature (breakpoints at the dwells, where the
torque has kinks). The motor statistics use a uniform periodic grid, whose mean is
the trapezoidal rule of a periodic function (exact to the grid's resolution of
the kinks: checked against the quadrature in the tests).

The SI core
-----------
Members ending in ``_si`` take and return coherent SI floats (rad, Pa, rad/s, N,
N m) without unit handling or validation: ``AxialModule.piston_area_si``,
``piston_mass_si``, ``displacement_si``, :meth:`AxialModule.axial_force_si`,
:meth:`AxialModule.torque_si`, :meth:`AxialModule.mean_torque_si` and
:meth:`Motor.torque_si`. The word-named methods validate quantities and call them.
"""

from __future__ import annotations

import math
import numbers
from dataclasses import dataclass, replace
from functools import cache, cached_property

import numpy as np
import pint
from scipy import integrate

from . import forces
from .core.data import Parameter, load_parameters, with_overrides
from .core.quantities import angle, arg, count, result, speed, twin, twin_property
from .core.quantities import friction as friction_coefficient
from .core.units import Q_, sigfig
from .equations import relation
from .equations.axial import annulus_area, displacement_relation, mean_torque_relation
from .kinematics import LAWS, CamLaw, cam

__all__ = ["AxialModule", "Motor", "PhasingRow", "StartUp", "TorqueStats", "design", "design_module",
           "law_study", "phasing_study"]

GRID = 3600  # points per revolution of the uniform grids (0.1 deg)
AT_REST = Q_(0.0, "rpm")  # the default speed: no inertia


@cache
def design() -> dict[str, Parameter]:
    """The chapter's design data, ``data/axial_module.toml`` (cached)."""
    return load_parameters("axial_module.toml")


def grid_si(points: int = GRID):
    """The uniform periodic grid of one revolution (rad), endpoint excluded."""
    return np.arange(points) * 2 * math.pi / points


def _mu(friction):
    return None if friction is None else float(friction_coefficient(friction))


def _friction_arg(value, name="friction"):
    """float or None: the friction coefficient at the cam (None: the module's own)"""
    return _mu(value)


@dataclass(frozen=True)
class TorqueStats:
    """Mean, minimum and maximum torque over a revolution, the ripple (max - min) / mean, and the
    rotor angle per revolution over which the torque is negative (absorbed)."""

    mean: pint.Quantity
    minimum: pint.Quantity
    maximum: pint.Quantity
    absorbing: pint.Quantity = Q_(0.0, "deg")

    @property
    def ripple(self) -> float:
        return float((self.maximum - self.minimum) / self.mean)

    @classmethod
    def of(cls, torque_si, mean_si: float | None = None) -> TorqueStats:
        """From a torque (N m) on a uniform periodic grid of a revolution; its mean is the grid mean
        (the trapezoidal rule of a periodic function) unless ``mean_si`` (a quadrature) is given."""
        t = np.asarray(torque_si, dtype=float)
        # Rounding residues (|T| < 1e-9 of the peak) are zeros: they would print as -7.7e-14.
        t = np.where(np.abs(t) < 1e-9 * np.abs(t).max(), 0.0, t)
        mean = float(t.mean()) if mean_si is None else mean_si
        return cls(mean=result(mean, "T_bar"), minimum=result(t.min(), "T_r"), maximum=result(t.max(), "T_r"),
                   absorbing=Q_(np.count_nonzero(t < 0) * 360.0 / t.size, "deg"))


@dataclass(frozen=True)
class AxialModule:
    """One axial piston module: a barrel cam, a double-acting annular piston and its ball transfer.

    Parameters
    ----------
    cam : CamLaw (stroke, cam radius, harmonics, law)
    piston_area : Quantity, area, > 0 (A_p, each land)
    piston_mass : Quantity, mass, > 0 (m_p, with the ball transfer)
    friction : float in [0, 1) (mu at the ball transfer)
    """

    cam: CamLaw
    piston_area: pint.Quantity
    piston_mass: pint.Quantity
    friction: float

    def __post_init__(self):
        # Validate once; the SI values are cached properties for the inner loops.
        self.piston_area_si, self.piston_mass_si  # noqa: B018 - validated (and cached) here
        if isinstance(self.friction, bool) or not isinstance(self.friction, numbers.Real):
            raise TypeError(f"friction = {self.friction!r} is not a plain number: AxialModule takes mu as a float "
                            "(from_geometry and from_data take a dimensionless quantity)")
        friction_coefficient(self.friction)

    @cached_property
    def piston_area_si(self) -> float:
        """A_p (m**2), each land."""
        return float(arg(self.piston_area, "piston_area", "A_p"))

    @cached_property
    def piston_mass_si(self) -> float:
        """m_p (kg), with the ball transfer."""
        return float(arg(self.piston_mass, "piston_mass", "m_p"))

    @cached_property
    def displacement_si(self) -> float:
        """D = 2 m A_p S (m**3/rev)."""
        return float(relation(displacement_relation, "D_p")(m=self.cam.harmonics, A_p=self.piston_area_si,
                                                              S=self.cam.stroke_si))

    # -- a chamber drive (pmcalc.control_volume.drive.ChamberDrive): the piston pushes the cam directly ---------
    @property
    def swept_area_si(self) -> float:
        """The chamber volume per metre of the cam follower's travel: the land's area A_p (m**2)."""
        return self.piston_area_si

    @property
    def moving_mass_si(self) -> float:
        """The mass the cam accelerates: the piston's with its ball transfer (kg)."""
        return self.piston_mass_si

    #: One valve port feeds each chamber.
    port_count = 1

    def cam_force_si(self, th, P_A, P_B, omega):
        """(F_A on the cam, F_A without the losses before the cam) at angles th (rad), chamber pressures P_A, P_B
        (Pa), omega (rad/s): eq. (11), A_p (P_A - P_B) - m_p zddot, both (the piston pushes the cam directly)."""
        zdd = self.cam.acceleration_si(th) * omega**2
        force = forces.piston_reaction_si(self.piston_area_si, P_A, P_B, self.moving_mass_si, zdd)
        return force, force

    @classmethod
    def from_geometry(cls, cam: CamLaw, liner_bore, rotor_diameter, piston_mass, friction):
        """A module whose annular piston fills the liner bore around the rotor."""
        bore = arg(liner_bore, "liner_bore", "d_l")
        rotor = arg(rotor_diameter, "rotor_diameter", "d_r", high=float(bore))
        area = result(relation(annulus_area, "A_p")(d_l=bore, d_r=rotor), "A_p")
        return cls(cam, area, piston_mass, float(friction_coefficient(friction)))

    @classmethod
    def from_data(cls, **overrides) -> AxialModule:
        """The module of ``data/axial_module.toml``; keywords override a value (e.g. ``law="cycloidal"``)."""
        d = with_overrides(design(), overrides, "axial_module.toml")
        c = cam(d["law"], d["stroke"], d["cam_radius"], d["harmonics"])
        return cls.from_geometry(c, d["liner_bore"], d["rotor_diameter"], d["piston_mass"],
                                 d["friction"])

    def with_(self, **changes) -> AxialModule:
        """A copy with some fields changed (``cam``, ``friction``, ...)."""
        return replace(self, **changes)

    # -- SI core ---------------------------------------------------------------------------------
    def axial_force_si(self, th, dp, omega):
        """F_A = F_R of eq. (11) with the valving above (N), at rotor angles th (rad), dp (Pa), omega (rad/s)."""
        valve = self.cam.stroke_direction(th)
        zdd = self.cam.acceleration_si(th) * omega**2
        return forces.piston_reaction_si(self.piston_area_si, np.where(valve > 0, dp, 0.0),
                                         np.where(valve < 0, dp, 0.0), self.piston_mass_si, zdd)

    def torque_si(self, th, dp, omega, mu=None):
        """The torque on the rotor, eq. (15) (N m, negative: absorbed); ``mu`` overrides the friction.

        Raises ValueError where the contact wedges (:func:`pmcalc.forces.check_wedge`).
        """
        mu = self.friction if mu is None else mu
        F_A = self.axial_force_si(th, dp, omega)
        phi = self.cam.pressure_angle_si(th)
        if np.any(forces.wedged(F_A, phi, mu)):
            forces.check_wedge(F_A, phi, mu)
        return forces.torque_si(F_A, phi, self.cam.radius_si, mu)

    def mean_torque_si(self, dp, omega, mu=None) -> float:
        """The mean torque over a revolution (N m), by adaptive quadrature over one rise-return period."""
        beta = math.pi / self.cam.harmonics
        # One rise-return period is a whole number of them per revolution; kinks at the dwells.
        value, _ = integrate.quad(lambda t: float(self.torque_si(t, dp, omega, mu)), 0.0, 2 * beta,
                                  points=[beta / 2, beta, 1.5 * beta], limit=200, epsabs=1e-10, epsrel=1e-10)
        return value / (2 * beta)

    def ideal_mean_torque_si(self, dp) -> float:
        """dp D / (2 pi) (N m)."""
        return float(relation(mean_torque_relation, "T_bar")(D_p=self.displacement_si, p_1=dp, p_2=0.0))

    # -- public ------------------------------------------------------------------------------------
    @twin_property("displacement_si", "D_p")
    def displacement(self):
        """Ideal displacement per revolution, D = 2 m A_p S (in**3/rev)."""

    @twin("ideal_mean_torque_si", "T_bar", differential_pressure="Delta_p_m")
    def ideal_mean_torque(self, differential_pressure):
        """dp D / (2 pi): the mean torque without friction or inertia (ft*lbf)."""

    def pressure_force(self, differential_pressure):
        """dp A_p: the pressure force on a land (lbf)."""
        return result(differential_pressure_si(differential_pressure) * self.piston_area_si, "F_A")

    def ideal_flow(self, rotary_speed):
        """D N: the flow the module swallows at a speed, without leakage (gpm)."""
        return (self.displacement * Q_(float(speed(rotary_speed)), "rad/s")).to("gpm")

    @twin("axial_force_si", "F_A", theta=angle, differential_pressure="Delta_p_m", rotary_speed=speed)
    def axial_force(self, theta, differential_pressure, rotary_speed=AT_REST):
        """Axial force on the cam, F_A = F_R of eq. (11) (lbf); inertia at the rotary speed."""

    @twin("torque_si", "T_r", theta=angle, differential_pressure="Delta_p_m", rotary_speed=speed,
          friction=_friction_arg)
    def torque(self, theta, differential_pressure, rotary_speed=AT_REST, friction=None):
        """Torque on the rotor, eq. (15) (ft*lbf; negative: absorbed). ``friction`` overrides mu."""

    @twin("mean_torque_si", "T_bar", differential_pressure="Delta_p_m", rotary_speed=speed,
          friction=_friction_arg)
    def mean_torque(self, differential_pressure, rotary_speed=AT_REST, friction=None):
        """Mean torque over a revolution by quadrature (ft*lbf)."""

    def mechanical_efficiency(self, differential_pressure, rotary_speed=AT_REST) -> float:
        """Mean torque with friction over the ideal dp D / (2 pi)."""
        return float(self.mean_torque(differential_pressure, rotary_speed)
                     / self.ideal_mean_torque(differential_pressure))

    def stats(self, differential_pressure, rotary_speed=AT_REST, friction=None) -> TorqueStats:
        """Mean (by quadrature), minimum, maximum and absorbing angle of the torque over a revolution."""
        dp, omega = float(differential_pressure_si(differential_pressure)), float(speed(rotary_speed))
        mu = _mu(friction)
        return TorqueStats.of(self.torque_si(grid_si(), dp, omega, mu), self.mean_torque_si(dp, omega, mu))

    def peak_inertia_force(self, rotary_speed):
        """The largest |m_p a omega^2| over a revolution (lbf): the piston's inertia at a constant speed."""
        omega = float(speed(rotary_speed))
        return result(self.piston_mass_si * self.cam.peak_acceleration_si() * omega**2, "F_A")


def differential_pressure_si(value):
    """A differential pressure quantity across a module or motor as Pa (>= 0), named ``differential_pressure``."""
    return arg(value, "differential_pressure", "Delta_p_m")


@dataclass(frozen=True)
class StartUp:
    """Whether a motor at rest can start from every rotor angle (with friction, no inertia)."""

    modules: int
    friction: float
    can_start: bool
    minimum: pint.Quantity  # the least starting torque over all rotor angles
    at_angle: pint.Quantity  # where it occurs
    blocked: pint.Quantity  # total rotor angle per revolution from which it cannot start

    def describe(self) -> str:
        verdict = "starts from every angle" if self.can_start else (
            f"cannot start from {sigfig(self.blocked.to('deg').m, 3)} deg of each revolution")
        return (f"{self.modules} module(s), mu = {sigfig(self.friction)}: {verdict}; least starting torque "
                f"{sigfig(self.minimum.to('ft*lbf').m)} ft·lbf at {sigfig(self.at_angle.to('deg').m)} deg")


@dataclass(frozen=True)
class Motor:
    """``modules`` identical modules on one rotor, module k's cam turned by k beta / modules.

    A double-acting module's torque repeats every stroke (beta = pi/m), so phasing
    the modules by beta / modules spreads their dwells evenly.
    """

    module: AxialModule
    modules: int

    def __post_init__(self):
        if isinstance(self.modules, bool) or not isinstance(self.modules, int | np.integer):
            raise ValueError(f"modules = {self.modules!r} is outside the valid range: a positive integer")
        count(self.modules, "modules")

    @property
    def phases_si(self):
        """The rotor angle by which each module's cam is turned (rad)."""
        return np.arange(self.modules) * (math.pi / self.module.cam.harmonics) / self.modules

    @twin_property("phases_si", "theta")
    def phases(self):
        """The rotor angle by which each module's cam is turned (deg)."""

    @property
    def displacement(self):
        return self.module.displacement * self.modules

    def torque_si(self, th, dp, omega, mu=None):
        """The rotor torque (N m), the sum of the phased modules' (SI floats in, as AxialModule.torque_si)."""
        th = np.asarray(th, dtype=float)
        return sum(self.module.torque_si(th - p, dp, omega, mu) for p in self.phases_si)

    @twin("torque_si", "T_r", theta=angle, differential_pressure="Delta_p_m", rotary_speed=speed,
          friction=_friction_arg)
    def torque(self, theta, differential_pressure, rotary_speed=AT_REST, friction=None):
        """The rotor torque, the sum of the modules' (ft*lbf)."""

    def grid(self):
        """The uniform periodic grid of one revolution (deg), endpoint excluded."""
        return Q_(np.degrees(grid_si()), "deg")

    def stats(self, differential_pressure, rotary_speed=AT_REST, friction=None) -> TorqueStats:
        """Mean (uniform periodic grid), minimum and maximum of the rotor torque."""
        dp, omega = float(differential_pressure_si(differential_pressure)), float(speed(rotary_speed))
        return TorqueStats.of(self.torque_si(grid_si(), dp, omega, _mu(friction)))

    def start_up(self, differential_pressure, friction=None) -> StartUp:
        """Can the motor start from every rotor angle? The torque at rest must be positive everywhere.

        At rest there is no inertia; the valves are set by the rotor angle. A module
        that is self-locking there (tan|phi| <= mu) adds a negative torque, since the
        others must drag it; kinetic and static friction are taken as equal.
        """
        mu = self.module.friction if friction is None else _mu(friction)
        theta = grid_si()
        t = self.torque_si(theta, float(differential_pressure_si(differential_pressure)), 0.0, mu)
        # The first of the (equal, by symmetry) minima, so that rounding noise cannot pick another.
        i = int(np.flatnonzero(t <= t.min() + 1e-9 * np.abs(t).max())[0])
        blocked = Q_(np.count_nonzero(t <= 0) * 360.0 / GRID, "deg")
        return StartUp(modules=self.modules, friction=mu, can_start=bool(t.min() > 0), minimum=result(t[i], "T_r"),
                       at_angle=Q_(np.degrees(theta[i]), "deg"), blocked=blocked)


@dataclass(frozen=True)
class PhasingRow:
    """A motor of ``modules`` phased modules: its running statistics and its start-up at each friction."""

    modules: int
    phase_step: pint.Quantity
    displacement: pint.Quantity
    running: TorqueStats
    start: dict  # friction -> StartUp


def phasing_study(module: AxialModule, differential_pressure, rotary_speed, modules=(1, 2, 3, 4),
                  frictions=()) -> list[PhasingRow]:
    """Motors of 1, 2, ... phased modules: running torque at the speed, start-up at rest for each friction.

    >>> from pmcalc import Q_
    >>> rows = phasing_study(design_module(), Q_(600, "psi"), Q_(200, "rpm"), (1, 2), (0.05,))
    >>> [r.start[0.05].can_start for r in rows]
    [False, True]
    """
    rows = []
    for n in modules:
        motor = Motor(module, n)
        rows.append(PhasingRow(modules=n, phase_step=module.cam.rise_angle / n, displacement=motor.displacement,
                               running=motor.stats(differential_pressure, rotary_speed),
                               start={mu: motor.start_up(differential_pressure, mu) for mu in frictions}))
    return rows


def law_study(module: AxialModule, differential_pressure, rotary_speed, modules=(1, 2, 3, 4)) -> dict:
    """The same study for each cam law at the module's stroke, radius and harmonics: law -> [PhasingRow]."""
    c = module.cam
    return {law: phasing_study(module.with_(cam=cam(law, c.stroke, c.radius, c.harmonics)), differential_pressure,
                               rotary_speed, modules, (module.friction,)) for law in LAWS}


def design_module(**overrides) -> AxialModule:
    """The design module of ``data/axial_module.toml`` (see :meth:`AxialModule.from_data`).

    Examples
    --------
    D = 2 m A_p S = 2 * 2 * pi/4 (2.25^2 - 1^2) in^2 * 1.3125 in = 16.75 in^3/rev, and at 600 psi
    the ideal mean torque 600 * 16.75 / (2 pi) in*lbf:

    >>> from pmcalc import Q_
    >>> from pmcalc.core.units import fmt
    >>> module = design_module()
    >>> fmt(module.displacement, "in**3/rev")
    '16.75 in³/rev'
    >>> fmt(module.ideal_mean_torque(Q_(600, "psi")), "ft*lbf")
    '133.3 ft·lbf'
    """
    return AxialModule.from_data(**overrides)
