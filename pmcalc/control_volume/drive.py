"""What a chamber drive gives the periodic solve: the contract of :class:`pmcalc.control_volume.ChamberMotor`.

A module of a chamber motor has two lumped chambers, A (it grows while the cam rises) and B, of volumes
V_0 + A z and V_0 + A (S - z): z the travel of the cam follower, S its stroke, A the chamber volume swept per
unit of z. The drive is what turns the chambers' pressures into a force on the follower and the follower's
travel into the rotor's angle; the motor around it adds the dead volume, the ports, the gaps and the fluid.

Two drives satisfy :class:`ChamberDrive`, as siblings: the axial module's double-acting piston
(:class:`pmcalc.axial_module.AxialModule`: A the piston's annulus, the piston pushes the cam) and the rotary
module's blades, power screw and ring (:class:`pmcalc.control_volume.rotary.RotaryDrive`: A the blades' swept
volume per unit of the ring's travel, the force through the screw, the thrust bearings and the spline). A third
motor is a third drive.
"""

from __future__ import annotations

from typing import Protocol, runtime_checkable

from ..kinematics import CamLaw


@runtime_checkable
class ChamberDrive(Protocol):
    """A chamber drive, in coherent SI floats (m, kg, Pa, rad, rad/s, N).

    - ``cam``: the cam law of the follower (:class:`pmcalc.kinematics.CamLaw`): its stroke S (``stroke_si``),
      harmonics m (a rise-return period is 2 pi / m; the valves open and close with it), the travel
      z(theta) and its derivatives (``displacement_si``, ``velocity_si``, ``acceleration_si``, ``scalar_si``)
      and ``law`` (the compiled solve's cam law by name);
    - ``swept_area_si``: A, the chamber volume per metre of the follower's travel (m**2): V_A = V_0 + A z;
    - ``displacement_si``: the volume a module swallows per revolution, 2 m A S (m**3/rev);
    - ``moving_mass_si``: the mass the cam accelerates, with any inertia reflected to the follower (kg);
    - ``friction``: the friction coefficient mu at the cam (eq. 15: the force on the cam to the rotor's torque);
    - ``port_count``: the ports a chamber's open area is shared by (the jets' diameter is one port's);
    - :meth:`cam_force_si`: the force on the cam follower from the chamber pressures.
    """

    @property
    def cam(self) -> CamLaw: ...

    @property
    def swept_area_si(self) -> float: ...

    @property
    def displacement_si(self) -> float: ...

    @property
    def moving_mass_si(self) -> float: ...

    @property
    def friction(self) -> float: ...

    @property
    def port_count(self) -> int: ...

    def cam_force_si(self, th, P_A, P_B, omega):
        """(F_A on the cam follower, F_A without the losses between the chambers and the cam) (N) at rotor angles
        th (rad), chamber pressures P_A, P_B (Pa, arrays) and a constant rotor speed omega (rad/s); the
        follower's inertia is in both (the difference is the drive's own friction, a power loss)."""
        ...
