"""The rotary module's control volume (issue 18): its chamber drive and its chambers, beside the axial motor's.

The n_b blades of a rotary piston module and the n_b vanes between them make 2 n_b chambers, alternately A
(growing while the ring rises) and B; by symmetry the n_b chambers of a kind hold one pressure, so a module is
two lumped chambers, as the axial module is. Its drive, :class:`RotaryDrive`, is the axial piston's sibling
(:class:`pmcalc.control_volume.drive.ChamberDrive`): the blades sweep A_vol = n_b A_b r_b / (r_ps tan lambda)
per unit of the ring's travel z (the rotary piston turns z / (r_ps tan lambda)), and their force reaches the
harmonic drive through the power screw, the two thrust bearings and the ring's spline.

:class:`RotaryChambers` is the motor's control volume (its SI design values, its drive, its gaps and their drag,
its inertia); :class:`pmcalc.rotary.RotaryMotorModel` builds it from chapter 6's module (the block diagram's
:class:`pmcalc.rotary.RotaryModule`) with the ports and the end clearance the stroke leaves room for.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cache, cached_property

import numpy as np
import pint

from ..core.data import Parameter, load_parameters
from ..core.quantities import arg, number
from ..core.quantities import friction as friction_coefficient
from ..core.units import Q_, sigfig
from ..equations import relation
from ..equations.axial import displacement_relation
from ..kinematics import CamLaw
from .gaps import Gap
from .model import SHARED_SI_KEYS, ChamberMotor, ChamberSI, shared_si
from .stiffness import liner_stiffness_si


@cache
def cv_design() -> dict[str, Parameter]:
    """What the block diagram leaves out, ``data/rotary_control_volume.toml`` (cached)."""
    return load_parameters("rotary_control_volume.toml")


#: The design values the rotary control volume takes from the axial motor's file (the same valves, orifice, water
#: and nuclei), so that both motors are solved on the same physics.
SHARED_KEYS = ("port_ramp", "valve_advance", "valve_overlap", "discharge_coefficient", "orifice_transition",
               "temperature", "free_gas", "gas_exponent", "liner_modulus", "liner_poisson")
#: The rotary control volume's own design values (``data/rotary_control_volume.toml``).
OWN_KEYS = ("end_clearance", "port_drop", "design_speed", "port_land", "port_passage_length", "blade_clearance",
            "hub_clearance", "face_land", "hub_bore_radius", "screw_sleeve_length", "steel_density",
            "thrust_bearing_friction", "thrust_bearing_radius", "spline_friction", "spline_radius")


def plain(value) -> float:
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
class RotaryDrive:
    """The rotary module's chamber drive (a :class:`pmcalc.control_volume.drive.ChamberDrive`): the blades, the
    power screw, the thrust bearings, the spline and the ring in the harmonic drive, SI floats.

    ``cam`` is the ring's harmonic drive, ``swept_area_si`` A_vol, ``ring_mass_si`` the ring's mass,
    ``rotary_inertia_mass_si`` the rotary piston's moment of inertia reflected to the ring, I_RP / (r_ps tan
    lambda)^2, ``chain_efficiency`` eta_ps eta_tb eta_sp (the screw, the bearings and the spline, motoring),
    ``friction`` the harmonic drive's, ``port_count`` the n_b ports of the chambers of a kind.
    """

    cam: CamLaw
    swept_area_si: float
    ring_mass_si: float
    rotary_inertia_mass_si: float
    chain_efficiency: float
    friction: float
    port_count: int

    @cached_property
    def displacement_si(self) -> float:
        """D = 2 m A_vol S (m**3/rev): the module's."""
        return float(relation(displacement_relation, "D_p")(m=self.cam.harmonics, A_p=self.swept_area_si,
                                                              S=self.cam.stroke_si))

    @property
    def moving_mass_si(self) -> float:
        """The ring's mass and the rotary piston's inertia reflected to it (kg)."""
        return self.ring_mass_si + self.rotary_inertia_mass_si

    def cam_force_si(self, th, P_A, P_B, omega):
        """(F_A on the harmonic drive, F_A without the losses before it) at angles th. The blades' torque less the
        rotary piston's inertia, reflected to the ring, A_vol (P_A - P_B) - I_RP zddot / (r_ps tan lambda)^2, passes
        the power screw, the thrust bearings and the spline (their efficiency eta when it drives the ring, 1/eta
        when the ring drives it back); the ring's own inertia follows."""
        zdd = self.cam.acceleration_si(th) * omega**2
        zdot = self.cam.velocity_si(th) * omega
        drive = self.swept_area_si * (np.asarray(P_A) - np.asarray(P_B)) - self.rotary_inertia_mass_si * zdd
        eta = self.chain_efficiency
        through = np.where(drive * zdot >= 0, eta * drive, drive / eta)
        ring = self.ring_mass_si * zdd
        return through - ring, drive - ring


class RotaryChambers(ChamberMotor):
    """The control volume of ``modules`` rotary piston modules with rotary valves (chapter 9), for a motor (a frozen
    dataclass, :class:`pmcalc.rotary.RotaryMotorModel`) that gives the rotary module ``rotary``
    (:class:`pmcalc.rotary.RotaryModule`: its block diagram, at the stroke the ports leave), its ``port_area`` and
    ``dead_volume``, and the design values of :data:`OWN_KEYS` and :data:`SHARED_KEYS` and ``housing_diameter``
    by name.

    What the block diagram leaves out, here in: the **end clearance** and the **real ports** (``port_area``,
    ``dead_volume``); the **leakage** past the blades' tips and sides (``"blade"``), the vanes' tips on the hub
    (``"hub"``), both with the walls' drag, and from the chambers across the hub's end faces to the rotor's bore
    (``"gland"``); the **rotary piston's inertia** (its hub, blades and screw sleeve), reflected to the ring; the
    friction of the **power screw**, of the **two thrust bearings** and of the ring's **anti-rotation spline**
    (:class:`RotaryDrive`), and the harmonic drive's (eqs. 12-15).
    """

    # -- the SI core ---------------------------------------------------------------------------------------------
    @cached_property
    def si(self) -> RotarySI:
        """The design values as SI floats, each through the argument boundary once."""
        v = {k: getattr(self, k) for k in (*OWN_KEYS, *SHARED_KEYS)}
        m = self.rotary
        s = m.parameters_si
        r_1, r_2, L_b, n_b = s["r_1"], s["r_2"], s["L_b"], m.blades
        housing = float(arg(self.housing_diameter, "housing_diameter", "d_o", low=2 * r_2))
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
        mu_tb = float(friction_coefficient(plain(v["thrust_bearing_friction"]), "thrust_bearing_friction"))
        r_tb = float(arg(v["thrust_bearing_radius"], "thrust_bearing_radius", "r"))
        mu_sp = float(friction_coefficient(plain(v["spline_friction"]), "spline_friction"))
        r_sp = float(arg(v["spline_radius"], "spline_radius", "r"))
        eta_ps = m.screw_efficiency
        lead = r_ps * math.tan(lam)
        eta_sp = 1 - mu_sp * lead / (eta_ps * r_sp)
        if eta_sp <= 0:
            raise ValueError(f"spline_friction = {mu_sp} locks the ring: its friction force exceeds the screw's "
                             f"axial force (valid range: below {sigfig(eta_ps * r_sp / lead)} for this screw)")
        E = float(arg(v["liner_modulus"], "liner_modulus", "E_y"))
        nu = float(number(plain(v["liner_poisson"]), "liner_poisson", "nu_p", high=0.5))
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

    @property
    def lead_si(self) -> float:
        """r_ps tan lambda (m per rad): the ring's travel per radian of the rotary piston."""
        s = self.rotary.parameters_si
        return s["r_ps"] * math.tan(s["lambda_ps"])

    @cached_property
    def module(self) -> RotaryDrive:
        """The chamber drive the solve sees (``rotary`` is the rotary module itself): the ring's harmonic drive,
        the blades' volume per unit of its travel, the ring's mass and the rotary piston's reflected inertia, the
        chain's efficiency, the harmonic drive's friction."""
        si, m = self.si, self.rotary
        return RotaryDrive(cam=m.cam, swept_area_si=si.A_vol, ring_mass_si=m.ring_mass_si,
                           rotary_inertia_mass_si=si.I_rp / self.lead_si ** 2,
                           chain_efficiency=si.eta_screw * si.eta_thrust * si.eta_spline, friction=m.friction,
                           port_count=m.blades)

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
        v = {k: getattr(self, k) for k in ("blade_clearance", "hub_clearance", "face_land")}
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
        lead = self.lead_si
        r_mid = 0.5 * (r_1 + r_2)
        blade = g["blade"].clearance / 2 * n_b * (L_b * r_2 + 2 * (r_2 - r_1) * r_mid)
        hub = g["hub"].clearance / 2 * n_b * L_b * r_1
        return {"blade": -blade * omega / lead, "hub": -hub * omega / lead}

    @property
    def rotary_inertia_mass_si(self) -> float:
        """The rotary piston's inertia reflected to the ring, I_RP / (r_ps tan lambda)^2 (kg)."""
        return self.module.rotary_inertia_mass_si

    @property
    def chain_efficiency(self) -> float:
        """eta_ps eta_tb eta_sp: the power screw, the thrust bearings and the spline, in the motoring direction."""
        return self.module.chain_efficiency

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
