"""Forces and torque at the harmonic drive (paper secs. 4.3-4.4, eqs. 10-15).

The piston pushes the ball transfer against the cam track with the axial force
F_A (eq. 11: pressure on the piston lands less its inertia). Unrolled at the cam
radius the track is an inclined plane at the pressure angle phi, and the analysis
is that of a power screw lowering its load (Shigley and Mitchell 1983): the normal
force N (eq. 12), the tangential force F_T (eqs. 13-14) and the torque
T = F_T r (eq. 15).

Sign conventions
----------------
The rotor turns forward (theta increasing), so the ball slides along the track
in one direction and friction always opposes that sliding. F_A > 0 pushes the
track in +z (the extension stroke, the paper's case); phi > 0 where the track
rises. Eq. (15) as printed holds for F_A >= 0. A double-acting piston pushes the
opposite flank of the track on its return stroke (F_A < 0): the same equation
holds mirrored (z -> -z, i.e. F_A -> -F_A and phi -> -phi), which these functions
apply. Equivalently T = F_A r tan(phi - sign(F_A) lambda) with the friction angle
lambda = atan(mu).

**A negative torque means the module absorbs torque**: the rotor, driven by the
other modules or turning by its inertia, drags the ball along the track. That
happens wherever tan|phi| < mu with the force aligned to the motion (near the
dwells): a rotor at rest there cannot be started by this module (it is
self-locking, :func:`self_locking`). Where the cam must push the piston against its
force (1 + sign(F_A) mu tan(phi) <= 0) the contact wedges and no torque can move
it: that is refused with a ValueError.
"""

from __future__ import annotations

import math
from functools import cache

import numpy as np

from .core.quantities import arg, result, twin
from .core.quantities import friction as friction_coefficient
from .core.units import Q_
from .equations import numeric

__all__ = [
    "best_pressure_angle", "check_wedge", "drive_efficiency", "friction_angle", "harmonic_drive_torque",
    "normal_force", "normal_si", "piston_reaction", "piston_reaction_si", "self_locking", "tangential_force",
    "tangential_si", "torque_si", "wedged",
]

_RIGHT = math.pi / 2
_DEG = 180 / math.pi


def _pressure_angle(pressure_angle):
    """A pressure angle quantity as radians, |phi| < 90 deg."""
    return arg(pressure_angle, "pressure_angle", "phi", low=-_RIGHT, high=_RIGHT)


def _flank(F_A):
    """+1 where the piston loads the +z flank of the track (F_A >= 0), -1 for the other flank."""
    return np.where(np.asarray(F_A) < 0, -1.0, 1.0)


def wedged(F_A, phi, mu):
    """True where 1 + sign(F_A) mu tan(phi) <= 0: the cam cannot drive the follower (SI floats)."""
    return 1 + _flank(F_A) * mu * np.tan(phi) <= 0


def check_wedge(F_A, phi, mu):
    """Raise ValueError where the contact wedges (:func:`wedged`), naming the angle, force sign and friction."""
    bad = wedged(F_A, phi, mu)
    if np.any(bad):
        i = np.flatnonzero(np.broadcast_to(bad, np.broadcast(F_A, phi, mu).shape).ravel())[0]
        f, p, m = (np.broadcast_to(x, bad.shape).ravel()[i] for x in (F_A, phi, mu))
        raise ValueError(
            f"pressure_angle = {p * _DEG:.4g} deg with axial_force of sign {int(np.sign(f))} and friction "
            f"= {m:.4g} wedges the contact (1 + sign(F_A) mu tan(phi) <= 0): valid pressure angles "
            f"for this force satisfy sign(F_A) phi > -{90 - math.degrees(math.atan(m)):.4g} deg")


@cache
def _eq15():
    return numeric(15, "T")


@cache
def _eq14():
    return numeric(14, "F_T")


@cache
def _eq12():
    return numeric(12, "N")


def torque_si(F_A, phi, r, mu):
    """Eq. (15) on SI floats, mirrored for the return flank (no checks; see the module notes)."""
    # Mirroring z flips F_A and phi but not the rotation: the torque keeps its sign.
    s = _flank(F_A)
    return _eq15()(F_A=s * F_A, phi=s * phi, r=r, mu=mu)


def tangential_si(F_A, phi, mu):
    """Eq. (14) on SI floats, mirrored for the return flank."""
    s = _flank(F_A)
    return _eq14()(F_A=s * F_A, phi=s * phi, mu=mu)


def normal_si(F_A, phi, mu):
    """Eq. (12) on SI floats, mirrored for the return flank (N >= 0 on either flank)."""
    s = _flank(F_A)
    return _eq12()(F_A=s * F_A, phi=s * phi, mu=mu)


def piston_reaction_si(A_p, p_1, p_2, m_p, zddot):
    """Eq. (11) on SI floats: F_R = A_p (p_1 - p_2) - m_p zddot (N)."""
    return numeric(11, "F_R")(A_p=A_p, p_1=p_1, p_2=p_2, m_p=m_p, zddot=zddot)


def harmonic_drive_torque(axial_force, pressure_angle, radius, friction):
    r"""Torque on the harmonic drive from the axial force at the ball transfer, eq. (15).

    .. math:: T = F_T r = F_A r \frac{\tan\phi - \mu}{1 + \mu\tan\phi}

    for the rotor turning forward and F_A >= 0; for F_A < 0 (the return flank of a
    double-acting piston) the mirrored form, F_A -> -F_A and phi -> -phi. **A negative
    result means the module absorbs torque** (tan phi < mu: near the dwells, or the
    cam pushing the piston back); see :func:`self_locking`.

    Parameters
    ----------
    axial_force : Quantity, force (F_A, signed: + pushes the track in +z)
    pressure_angle : Quantity, angle, |phi| < 90 deg
    radius : Quantity, length, > 0 (ball contact radius r)
    friction : float in [0, 1) (mu at the ball transfer)

    Returns
    -------
    Quantity in ft*lbf (signed: the rotor torque T_r)

    Raises
    ------
    ValueError for a radius <= 0, friction outside [0, 1), |phi| >= 90 deg, or a
    wedged contact (1 + sign(F_A) mu tan(phi) <= 0).

    References
    ----------
    Raymond, Part I, sec. 4.4, eqs. (14)-(15); Shigley and Mitchell (1983), power screws.

    Examples
    --------
    1000 lbf at 45 deg on a 1 in radius: 1000 lbf * 1 in * tan 45 = 83.33 ft*lbf without friction,
    and (1 - 0.1)/(1 + 0.1) of it with mu = 0.1:

    >>> from pmcalc import Q_
    >>> from pmcalc.core.units import fmt
    >>> fmt(harmonic_drive_torque(Q_(1000, "lbf"), Q_(45, "deg"), Q_(1, "in"), 0.0), "ft*lbf")
    '83.33 ft·lbf'
    >>> fmt(harmonic_drive_torque(Q_(1000, "lbf"), Q_(45, "deg"), Q_(1, "in"), 0.1), "ft*lbf")
    '68.18 ft·lbf'
    >>> fmt(harmonic_drive_torque(Q_(1000, "lbf"), Q_(3, "deg"), Q_(1, "in"), 0.1), "ft*lbf")
    '-3.945 ft·lbf'
    """
    F_A = arg(axial_force, "axial_force", "F_A")
    phi = _pressure_angle(pressure_angle)
    r = arg(radius, "radius", "r")
    mu = friction_coefficient(friction)
    check_wedge(F_A, phi, mu)
    return result(torque_si(F_A, phi, r, mu), "T_r")


def tangential_force(axial_force, pressure_angle, friction):
    r"""Tangential force on the harmonic drive, eq. (14).

    .. math:: F_T = F_A \frac{\sin\phi - \mu\cos\phi}{\cos\phi + \mu\sin\phi}
        = F_A \frac{\tan\phi - \mu}{1 + \mu\tan\phi}

    Arguments and sign conventions as :func:`harmonic_drive_torque`.

    Returns
    -------
    Quantity in lbf

    References
    ----------
    Raymond, Part I, sec. 4.4, eq. (14); Shigley and Mitchell (1983).

    Examples
    --------
    >>> from pmcalc import Q_
    >>> round(tangential_force(Q_(100, "lbf"), Q_(45, "deg"), 0.0).to("lbf").m, 6)
    100.0
    """
    F_A = arg(axial_force, "axial_force", "F_A")
    phi = _pressure_angle(pressure_angle)
    mu = friction_coefficient(friction)
    check_wedge(F_A, phi, mu)
    return result(tangential_si(F_A, phi, mu), "F_T")


def normal_force(axial_force, pressure_angle, friction):
    r"""Normal force between ball transfer and track, eq. (12): N = F_A / (cos phi + mu sin phi).

    For F_A < 0 the mirrored form (the return flank), so that N >= 0 always.

    Returns
    -------
    Quantity in lbf

    References
    ----------
    Raymond, Part I, sec. 4.4, eq. (12).

    Examples
    --------
    >>> from pmcalc import Q_
    >>> round(normal_force(Q_(100, "lbf"), Q_(60, "deg"), 0.0).to("lbf").m, 6)  # 100 / cos 60
    200.0
    """
    F_A = arg(axial_force, "axial_force", "F_A")
    phi = _pressure_angle(pressure_angle)
    mu = friction_coefficient(friction)
    check_wedge(F_A, phi, mu)
    return result(normal_si(F_A, phi, mu), "N")


@twin(piston_reaction_si, "F_R", forward_pressure="p_1", back_pressure="p_2", piston_area="A_p", piston_mass="m_p",
      acceleration="zddot")
def piston_reaction(forward_pressure, back_pressure, piston_area, piston_mass, acceleration):
    r"""Load reaction of the piston at the harmonic drive, eq. (11).

    .. math:: F_R = A_p (p_1 - p_2) - m_p \ddot{z}

    with the acceleration in time (:meth:`pmcalc.kinematics.CamLaw.acceleration_in_time`).
    The axial force on the drive is F_A = F_R.

    References
    ----------
    Raymond, Part I, sec. 4.3, eqs. (10)-(11).

    Examples
    --------
    >>> from pmcalc import Q_
    >>> F = piston_reaction(Q_(700, "psi"), Q_(100, "psi"), Q_(3, "in**2"), Q_(2, "lb"), Q_(0, "in/s**2"))
    >>> round(F.to("lbf").m, 6)
    1800.0
    """


def friction_angle(friction):
    """lambda = atan(mu) (deg): below this pressure angle the drive is self-locking.

    >>> round(float(friction_angle(0.05).to("deg").m), 3)
    2.862
    """
    return Q_(np.arctan(friction_coefficient(friction)), "rad").to("deg")


def self_locking(pressure_angle, friction):
    """True where the drive is self-locking: tan|phi| <= mu (eq. 14 gives F_T <= 0).

    There an axial force cannot start the rotor, and a rotor turned by other means
    is dragged: the module absorbs torque. Shigley and Mitchell's power screw is
    self-locking under the same condition.

    >>> from pmcalc import Q_
    >>> self_locking(Q_([1, 2.8, 3, 30], "deg"), 0.05).tolist()
    [True, True, False, False]
    """
    phi = _pressure_angle(pressure_angle)
    return np.abs(np.tan(phi)) <= friction_coefficient(friction)


def drive_efficiency(pressure_angle, friction):
    """Torque with friction over torque without, tan(|phi| - lambda)/tan|phi| (negative: absorbing).

    The efficiency of the drive at one contact angle, for the force aligned with the
    motion; it is largest at |phi| = 45 deg + lambda/2 (the power screw's optimum).

    >>> from pmcalc import Q_
    >>> round(float(drive_efficiency(Q_(45, "deg"), 0.1)), 4)
    0.8182
    """
    phi = np.abs(_pressure_angle(pressure_angle))
    mu = friction_coefficient(friction)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # phi -> 0+: the ratio -> -inf (absorbing)
        return np.where(phi > 0, tangential_si(1.0, phi, mu) / np.tan(np.where(phi > 0, phi, 1.0)), -np.inf)


def best_pressure_angle(friction):
    """45 deg + lambda/2: the pressure angle of the drive's best efficiency (the power screw's optimum).

    >>> round(float(best_pressure_angle(0.1).to("deg").m), 3)
    47.855
    """
    return Q_(math.pi / 4 + np.arctan(friction_coefficient(friction)) / 2, "rad").to("deg")
