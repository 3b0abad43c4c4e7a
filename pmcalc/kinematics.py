"""Barrel-cam kinematics of the axial piston module (paper sec. 4.2, eqs. 5-9).

A cam law moves the piston through the stroke S while the rotor turns the rise
angle beta = pi/m, then back while it turns another beta: m rise-return cycles
per revolution, the dwell points (motion reversals) at multiples of beta.
Three laws of Mabie and Ocvirk (1978):

- :class:`HarmonicCam`, the paper's eq. (5): z = S/2 (1 - cos m theta);
- :class:`CycloidalCam`: zero acceleration at the dwells as well as zero velocity;
- :class:`PolynomialCam`, the 3-4-5 polynomial: the same end conditions by a quintic.

``velocity`` and ``acceleration`` are derivatives with respect to the rotor
angle (per radian, as eqs. 6-7); ``velocity_in_time`` and
``acceleration_in_time`` are dz/dt = v omega and d2z/dt2 = a omega^2 at a
constant rotary speed. ``pressure_angle`` is phi = atan(v / r) (eqs. 8-9).

The harmonic law is evaluated from the paper's equations (lambdified eqs. 5, 6,
7, 9); the others from their rise laws, derived by sympy from their boundary
conditions (:func:`pmcalc.equations.axial.rise_law`), the return stroke being
the rise mirrored about the top dwell. Angles are quantities (deg or rad);
results are in in, in/rad, in/rad**2, in/s, in/s**2 and deg.

The SI core
-----------
Members ending in ``_si`` take and return coherent SI floats (m, rad) and are what
the module and motor models and the benchmarks call: ``stroke_si``, ``radius_si``,
``displacement_si(theta)``, ``velocity_si``, ``acceleration_si``,
``pressure_angle_si``, ``stroke_direction`` and ``peak_velocity_si``. The
word-named methods wrap them with quantities.
"""

from __future__ import annotations

import math
from functools import cache

import numpy as np
import sympy as sp

from .core.quantities import angle, arg, count, speed, twin, twin_property
from .core.symbols import sym
from .core.units import Q_
from .equations import numeric
from .equations.axial import LAWS, law_kinematics, pressure_angle_relation
from .equations.registry import NumericForm

__all__ = ["CamLaw", "CycloidalCam", "HarmonicCam", "PolynomialCam", "cam"]


def harmonics_count(harmonics) -> int:
    """The number of harmonics per revolution m as an int (m = pi/beta)."""
    return count(harmonics, "harmonics", ", the number of rise-return cycles per revolution")


class CamLaw:
    """A barrel cam: stroke S, cam (ball contact) radius r, m harmonics per revolution.

    Parameters
    ----------
    stroke : Quantity, length, > 0
    radius : Quantity, length, > 0 (radius of the ball contact on the cam)
    harmonics : int >= 1 (rise-return cycles per revolution, m = pi/beta)
    """

    law = ""
    title = ""

    def __init__(self, stroke, radius, harmonics):
        # Validated once and read-only: the module and motor models cache what they derive from them.
        self._stroke_si = float(arg(stroke, "stroke", "S"))
        self._radius_si = float(arg(radius, "radius", "r"))
        self._harmonics = harmonics_count(harmonics)

    def __repr__(self):
        return (f"{type(self).__name__}(stroke={self.stroke:~.4g}, radius={self.radius:~.4g}, "
                f"harmonics={self.harmonics})")

    # -- parameters ---------------------------------------------------------------------------
    @property
    def stroke_si(self) -> float:
        """S (m)."""
        return self._stroke_si

    @property
    def radius_si(self) -> float:
        """r (m)."""
        return self._radius_si

    @property
    def harmonics(self) -> int:
        """m, the rise-return cycles per revolution."""
        return self._harmonics

    @property
    def strokes_per_revolution(self) -> int:
        """2 m: a rise and a return per harmonic."""
        return 2 * self._harmonics

    @property
    def travel_per_revolution(self):
        """2 m S: the piston's travel in one revolution (in)."""
        return Q_(2 * self._harmonics * self._stroke_si, "m").to("in")

    @twin_property("stroke_si", "S")
    def stroke(self):
        """S (in)."""

    @twin_property("radius_si", "r")
    def radius(self):
        """r, the radius of the ball contact on the cam (in)."""

    @property
    def rise_angle(self):
        """beta = pi/m: the rotor angle of one stroke (deg)."""
        return Q_(math.pi / self.harmonics, "rad").to("deg")

    @property
    def stroke_to_radius(self) -> float:
        """S / r."""
        return self.stroke_si / self.radius_si

    # -- SI float core (the module and motor models call these) ------------------------------
    def displacement_si(self, th):
        """z (m) at rotor angles ``th`` (rad); eq. (5) for the harmonic law."""
        raise NotImplementedError

    def velocity_si(self, th):
        """dz/dtheta (m/rad); eq. (6) for the harmonic law."""
        raise NotImplementedError

    def acceleration_si(self, th):
        """d2z/dtheta2 (m/rad**2); eq. (7) for the harmonic law."""
        raise NotImplementedError

    def pressure_angle_si(self, th):
        """phi = atan(v / r) (rad), eqs. (8)-(9)."""
        return _phi_form()(v=self.velocity_si(th), r=self.radius_si)

    def stroke_direction(self, th):
        """+1 on the rise [0, beta), -1 on the return [beta, 2 beta) of each period.

        The valves switch at the dwells; deciding by the angle, not by the sign of v
        (which is 0 or a rounding error there), gives the dwell to the stroke it starts.
        """
        beta = math.pi / self.harmonics
        return np.where(np.mod(np.asarray(th, dtype=float), 2 * beta) < beta, 1.0, -1.0)

    def peak_velocity_si(self) -> float:
        """The largest |dz/dtheta| (m/rad), at mid-stroke (theta = beta/2) for the symmetric laws."""
        return float(abs(self.velocity_si(math.pi / (2 * self.harmonics))))

    def scalar_si(self):
        """A plain-Python function theta -> (z, v) on floats (m, m/rad), for the right-hand sides of solvers that
        call it one angle at a time (numpy's per-call overhead dominates there). The same law as
        :meth:`displacement_si` and :meth:`velocity_si`, lambdified with the math module."""
        z, v = _law_math(self.law)
        S, m = self.stroke_si, self.harmonics
        beta = math.pi / m

        def kinematics(th: float):
            psi = th % (2 * beta)
            if psi <= beta:
                return z(S, m, psi), v(S, m, psi)
            return z(S, m, 2 * beta - psi), -v(S, m, 2 * beta - psi)  # the return mirrors the rise

        return kinematics

    def peak_acceleration_si(self, points: int = 14401) -> float:
        """The largest |d2z/dtheta2| (m/rad**2) over a revolution (on a grid of ``points``, dwells on it)."""
        th = np.linspace(0.0, 2 * math.pi, points)
        return float(np.abs(self.acceleration_si(th)).max())

    # -- public: quantities in, quantities out ---------------------------------------------------
    @twin("displacement_si", "z", theta=angle)
    def displacement(self, theta):
        """Piston displacement z from the bottom dwell (in); eq. (5) for the harmonic law."""

    @twin("velocity_si", "v", theta=angle)
    def velocity(self, theta):
        """dz/dtheta (in/rad); eq. (6) for the harmonic law."""

    @twin("acceleration_si", "a", theta=angle)
    def acceleration(self, theta):
        """d2z/dtheta2 (in/rad**2); eq. (7) for the harmonic law."""

    @twin("pressure_angle_si", "phi", theta=angle)
    def pressure_angle(self, theta):
        """phi = atan(v / r) (deg), positive on the rise and negative on the return; eq. (9)."""

    def velocity_in_time(self, theta, rotary_speed):
        """dz/dt = v omega at a constant rotary speed (in/s)."""
        return Q_(self.velocity_si(angle(theta)) * speed(rotary_speed), "m/s").to("in/s")

    def acceleration_in_time(self, theta, rotary_speed):
        """d2z/dt2 = a omega^2 at a constant rotary speed (in/s**2), the z-double-dot of eq. (10)."""
        return Q_(self.acceleration_si(angle(theta)) * speed(rotary_speed) ** 2, "m/s**2").to("in/s**2")

    @twin_property("peak_velocity_si", "v")
    def peak_velocity(self):
        """The largest |dz/dtheta| (in/rad)."""

    def peak_velocity_in_time(self, rotary_speed):
        """The largest |dz/dt| at a constant rotary speed (in/s)."""
        return Q_(self.peak_velocity_si() * speed(rotary_speed), "m/s").to("in/s")

    def peak_acceleration_in_time(self, rotary_speed):
        """The largest |d2z/dt2| at a constant rotary speed (in/s**2)."""
        return Q_(self.peak_acceleration_si() * speed(rotary_speed) ** 2, "m/s**2").to("in/s**2")

    @twin_property("peak_acceleration_si", "a")
    def peak_acceleration(self):
        """The largest |d2z/dtheta2| (in/rad**2)."""

    @property
    def max_pressure_angle(self):
        """The largest pressure angle, atan(peak velocity / r) (deg)."""
        return Q_(math.atan(self.peak_velocity_si() / self.radius_si), "rad").to("deg")


class HarmonicCam(CamLaw):
    """The paper's harmonic barrel cam, eqs. (5)-(9).

    Examples
    --------
    >>> from pmcalc import Q_
    >>> cam = HarmonicCam(Q_(1, "in"), Q_(0.875, "in"), 2)
    >>> cam.displacement(Q_(45, "deg"))
    <Quantity(0.5, 'inch')>
    >>> round(cam.max_pressure_angle.to("deg").m, 2)  # atan(m S / 2 r)
    48.81
    """

    law = "harmonic"
    title = "harmonic (eq. 5)"

    def _args(self, th):
        return dict(S=self.stroke_si, m=self.harmonics, theta=th)

    def displacement_si(self, th):
        return numeric(5, "z")(**self._args(th))

    def velocity_si(self, th):
        return numeric(6, "v")(**self._args(th))

    def acceleration_si(self, th):
        return numeric(7, "a")(**self._args(th))

    def pressure_angle_si(self, th):
        return numeric(9, "phi")(r=self.radius_si, **self._args(th))


class _RiseReturnCam(CamLaw):
    """A law given by its rise over [0, beta]; the return over [beta, 2 beta] mirrors it."""

    def _fold(self, th):
        th = np.asarray(th, dtype=float)
        beta = math.pi / self.harmonics
        psi = np.mod(th, 2 * beta)
        rising = psi <= beta
        # On the return, z(theta) = z_rise(2 beta - psi): v changes sign, z and a do not.
        return np.where(rising, psi, 2 * beta - psi), np.where(rising, 1.0, -1.0)

    def _eval(self, which: int, th):
        folded, sign = self._fold(th)
        f = _law_numeric(self.law)[which]
        out = f(self.stroke_si, self.harmonics, folded)
        out = np.broadcast_to(out, np.shape(folded)).astype(float)
        result = sign * out if which == 1 else out
        return result.item() if result.ndim == 0 else result

    def displacement_si(self, th):
        return self._eval(0, th)

    def velocity_si(self, th):
        return self._eval(1, th)

    def acceleration_si(self, th):
        return self._eval(2, th)


class CycloidalCam(_RiseReturnCam):
    """Cycloidal rise and return: z = S (u - sin(2 pi u)/(2 pi)), u = theta/beta (Mabie and Ocvirk).

    Examples
    --------
    >>> from pmcalc import Q_
    >>> cam = CycloidalCam(Q_(1, "in"), Q_(0.875, "in"), 2)
    >>> round(cam.peak_velocity.to("in/rad").m, 4)  # 2 S / beta = 2 S m / pi
    1.2732
    """

    law = "cycloidal"
    title = "cycloidal"


class PolynomialCam(_RiseReturnCam):
    """3-4-5 polynomial rise and return: z = S (10 u^3 - 15 u^4 + 6 u^5), u = theta/beta (Mabie and Ocvirk).

    Examples
    --------
    >>> from pmcalc import Q_
    >>> cam = PolynomialCam(Q_(1, "in"), Q_(0.875, "in"), 2)
    >>> round(cam.peak_velocity.to("in/rad").m, 4)  # 15 S / (8 beta)
    1.1937
    """

    law = "polynomial345"
    title = "3-4-5 polynomial"


_CLASSES = {"harmonic": HarmonicCam, "cycloidal": CycloidalCam, "polynomial345": PolynomialCam}
if set(_CLASSES) != set(LAWS):
    raise RuntimeError("every cam law of pmcalc.equations.axial needs a class")


def cam(law: str, stroke, radius, harmonics) -> CamLaw:
    """The cam of law ``law`` (``"harmonic"``, ``"cycloidal"`` or ``"polynomial345"``)."""
    try:
        cls = _CLASSES[law]
    except KeyError:
        raise ValueError(f"law = {law!r} is not a cam law; valid: {', '.join(LAWS)}") from None
    return cls(stroke, radius, harmonics)


@cache
def _law_numeric(law: str):
    """z, v, a of a law's rise as numpy functions of (S, m, theta), lambdified with cse."""
    args = [sym("S"), sym("m"), sym("theta")]
    return tuple(sp.lambdify(args, expr, "numpy", cse=True) for expr in law_kinematics(law))


@cache
def _phi_form() -> NumericForm:
    return NumericForm(pressure_angle_relation(), "phi")


def law_title(law: str) -> str:
    """The display name of a law."""
    return _CLASSES[law].title


@cache
def _law_math(law: str):
    """z and v of a law's rise as plain-Python functions of (S, m, theta) (math module, cse)."""
    args = [sym("S"), sym("m"), sym("theta")]
    return tuple(sp.lambdify(args, expr, "math", cse=True) for expr in law_kinematics(law)[:2])
