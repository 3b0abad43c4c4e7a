"""The conventional swash-plate piston motor of the paper's sec. 3 (Figure 4b).

n_p pistons sit on a pitch circle of radius R_s in a barrel that turns; their
slippers bear on a plate inclined at the swash angle alpha_b. A piston at barrel
angle theta is at z = R_s tan(alpha_b) (1 - cos theta) from its bottom position:
to the piston the plate is a barrel cam of one harmonic with the stroke
S = 2 R_s tan(alpha_b) at the radius R_s (eq. 5 with m = 1). A piston on the
pressure side of the valve plate (extending, 0 < theta < pi) pushes with
dp A and, by eqs. (9) and (15) without friction (hydrostatic slippers), gives
the barrel the torque dp A R_s tan(alpha_b) sin(theta); the pistons on the
exhaust side give none. The motor's torque is the sum over the pistons, and its
ripple depends on whether the count is odd or even.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cached_property

import numpy as np
import pint

from . import forces
from .axial_module import GRID, TorqueStats, design
from .core.quantities import angle, arg, count, number, result, twin, twin_property
from .core.units import Q_
from .equations import relation
from .equations.axial import mean_torque_relation
from .equations.swashplate import displacement_relation, piston_area, piston_torque_relation, stroke_relation
from .kinematics import HarmonicCam

__all__ = ["SwashPlateMotor", "design_motor", "piston_torque_relation", "ripple_closed_form", "ripple_sweep"]


def ripple_closed_form(pistons: int) -> float:
    """(max - min) / mean of the swash-plate torque: pi/(2n) tan(pi/(4n)) for odd n, pi/n tan(pi/(2n)) for even.

    >>> round(ripple_closed_form(7), 5), round(ripple_closed_form(8), 5)
    (0.02528, 0.07811)
    """
    n = count(pistons, "pistons")
    k = 2 * n if n % 2 else n  # odd counts ripple at twice the piston count per revolution
    return math.pi / k * math.tan(math.pi / (2 * k))


@dataclass(frozen=True)
class SwashPlateMotor:
    """A swash-plate (axial piston) motor: n_p pistons of bore d_p on the pitch radius R_s, swash angle alpha_b.

    SI core: ``pitch_radius_si``, ``piston_bore_si``, ``swash_angle_si``, ``stroke_si``,
    ``displacement_si`` (m**3/rev) and :meth:`piston_torque_si`.

    Examples
    --------
    >>> from pmcalc import Q_
    >>> motor = SwashPlateMotor(7, Q_(0.65, "in"), Q_(0.5, "in"), Q_(18, "deg"))
    >>> round(motor.displacement.to("in**3/rev").m, 4)
    0.5806
    """

    pistons: int
    pitch_radius: pint.Quantity
    piston_bore: pint.Quantity
    swash_angle: pint.Quantity

    def __post_init__(self):
        # Validated once, in this order; the SI values are cached properties.
        count(self.pistons, "pistons")
        self.swash_angle_si, self.pitch_radius_si, self.piston_bore_si  # noqa: B018 - validated (and cached) here

    @cached_property
    def swash_angle_si(self) -> float:
        return float(arg(self.swash_angle, "swash_angle", "alpha_b", high=math.pi / 4))

    @cached_property
    def pitch_radius_si(self) -> float:
        return float(arg(self.pitch_radius, "pitch_radius", "R_s"))

    @cached_property
    def piston_bore_si(self) -> float:
        return float(arg(self.piston_bore, "piston_bore", "d_p"))

    @cached_property
    def stroke_si(self) -> float:
        """S = 2 R_s tan(alpha_b) (m)."""
        return float(relation(stroke_relation, "S")(R_s=self.pitch_radius_si, alpha_b=self.swash_angle_si))

    @cached_property
    def piston_area_si(self) -> float:
        return float(relation(piston_area, "A_p")(d_p=self.piston_bore_si))

    @cached_property
    def displacement_si(self) -> float:
        """D_p = n_p (pi/4) d_p^2 S (m**3/rev)."""
        return float(relation(displacement_relation, "D_p")(n_p=int(self.pistons), d_p=self.piston_bore_si,
                                                              S=self.stroke_si))

    @cached_property
    def cam(self) -> HarmonicCam:
        """To a piston the plate is a one-harmonic barrel cam of this stroke at the pitch radius."""
        return HarmonicCam(Q_(self.stroke_si, "m"), self.pitch_radius, 1)

    @twin_property("piston_area_si", "A_p")
    def piston_area(self):
        """pi d_p^2 / 4 (in**2)."""

    @twin_property("stroke_si", "S")
    def stroke(self):
        """S = 2 R_s tan(alpha_b) (in)."""

    @twin_property("displacement_si", "D_p")
    def displacement(self):
        """D_p = n_p (pi/4) d_p^2 S per revolution (single-acting pistons), in**3/rev."""

    def ideal_mean_torque(self, differential_pressure):
        """dp D / (2 pi) (ft*lbf), the mean the pistons' torques integrate to (derived by sympy)."""
        dp = arg(differential_pressure, "differential_pressure", "Delta_p_m")
        return result(relation(mean_torque_relation, "T_bar")(D_p=self.displacement_si, p_1=dp, p_2=0.0), "T_bar")

    def piston_torque_si(self, th, dp):
        """Torque of each piston (rows) at barrel angles th (rad), dp (Pa), in N m; zero on the exhaust side."""
        th = np.asarray(th, dtype=float)
        offsets = 2 * math.pi * np.arange(self.pistons) / self.pistons
        each = th[None, ...] + offsets.reshape((-1,) + (1,) * th.ndim)
        pressurised = self.cam.stroke_direction(each) > 0
        force = np.where(pressurised, dp * self.piston_area_si, 0.0)
        return forces.torque_si(force, self.cam.pressure_angle_si(each), self.pitch_radius_si, 0.0)

    def torque_si(self, th, dp):
        """The barrel torque (N m), the sum over the pistons."""
        return self.piston_torque_si(th, dp).sum(axis=0)

    @twin("piston_torque_si", "T_r", theta=angle, differential_pressure="Delta_p_m")
    def piston_torque(self, theta, differential_pressure):
        """Each piston's torque at the barrel angles ``theta`` (ft*lbf; rows are pistons)."""

    @twin("torque_si", "T_r", theta=angle, differential_pressure="Delta_p_m")
    def torque(self, theta, differential_pressure):
        """The barrel torque, the sum over the pistons on the pressure side (ft*lbf)."""

    def stats(self, differential_pressure) -> TorqueStats:
        """Mean (uniform periodic grid: exact for this trigonometric torque), minimum and maximum over a revolution."""
        dp = arg(differential_pressure, "differential_pressure", "Delta_p_m")
        return TorqueStats.of(self.torque_si(np.arange(GRID) * 2 * math.pi / GRID, dp))

    def with_pistons(self, pistons: int) -> SwashPlateMotor:
        """The same plate, radius and bore with another piston count."""
        return SwashPlateMotor(pistons, self.pitch_radius, self.piston_bore, self.swash_angle)

    def scaled(self, factor: float) -> SwashPlateMotor:
        """The same motor with every length times ``factor`` (displacement times factor**3)."""
        k = float(number(factor, "factor", "k_s"))
        return SwashPlateMotor(self.pistons, self.pitch_radius * k, self.piston_bore * k, self.swash_angle)


@dataclass(frozen=True)
class RippleSweep:
    """Torque ripple of a swash-plate motor against its piston count, computed and in closed form."""

    pistons: tuple
    ripple: tuple
    closed_form: tuple

    @property
    def ripples_per_revolution(self) -> tuple:
        """2 n_p for an odd count, n_p for an even one."""
        return tuple(2 * n if n % 2 else n for n in self.pistons)


def ripple_sweep(motor: SwashPlateMotor, pistons, differential_pressure) -> RippleSweep:
    """The ripple (max - min)/mean of ``motor`` with each piston count in ``pistons``."""
    counts = tuple(count(n, "pistons") for n in pistons)
    ripple = tuple(motor.with_pistons(n).stats(differential_pressure).ripple for n in counts)
    return RippleSweep(counts, ripple, tuple(ripple_closed_form(n) for n in counts))


def design_motor(pistons: int | None = None) -> SwashPlateMotor:
    """The swash-plate motor of ``data/axial_module.toml`` (optionally another piston count)."""
    d = design()
    n = int(d["swash_pistons"].value.m) if pistons is None else pistons
    return SwashPlateMotor(n, d["swash_pitch_radius"].value, d["swash_piston_bore"].value,
                           d["swash_angle"].value)
