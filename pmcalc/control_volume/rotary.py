"""The rotary module's control volume (issue 18): its chamber drive and its chambers, beside the axial motor's.

The n_b blades of a rotary piston module and the n_b vanes between them make 2 n_b chambers, alternately A
(growing while the ring rises) and B; by symmetry the n_b chambers of a kind hold one pressure, so a module is
two lumped chambers, as the axial module is. Its drive, :class:`RotaryDrive`, is the axial piston's sibling
(:class:`pmcalc.control_volume.drive.ChamberDrive`): the blades sweep A_vol = n_b A_b r_b / (r_ps tan lambda)
per unit of the ring's travel z (the rotary piston turns z / (r_ps tan lambda)), and their force reaches the
harmonic drive through the power screw, the two thrust bearings and the ring's spline.

:class:`RotaryChambers` is the motor's control volume (its SI design values, its drive, its gaps and their drag,
its inertia); :class:`pmcalc.control_volume.RotaryMotorModel` builds it from chapter 6's module (the block diagram's
:class:`pmcalc.rotary.RotaryModule`) with the ports and the end clearance the stroke leaves room for.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields, replace
from functools import cache, cached_property

import numpy as np
import pint

from ..core.data import Parameter, load_parameters
from ..core.quantities import arg, count, number, speed
from ..core.quantities import friction as friction_coefficient
from ..core.units import Q_, sigfig
from ..equations import relation
from ..equations.axial import displacement_relation
from ..kinematics import CamLaw
from ..rotary import RotaryModule, design
from . import design as axial_cv_design
from .gaps import Gap
from .model import SHARED_SI_KEYS, ChamberMotor, ChamberSI, power_fluid, shared_si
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
    dataclass, :class:`pmcalc.control_volume.RotaryMotorModel`) that gives the rotary module ``rotary``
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


#: The rotary module's values a rotary motor takes (``data/rotary_module.toml``): the fields of
#: :class:`RotaryModule` but the stroke and the lead angle, which the motor derives unless given.
MODULE_FIELDS = ("harmonics", "blades", "friction", "screw_friction", "inner_radius", "outer_radius", "blade_length",
                 "blade_thickness", "vane_thickness", "screw_radius", "cam_radius", "ring_mass", "law")
#: The dimensionless design values, kept as floats.
_PLAIN = ("friction", "screw_friction", "pressure_angle_tangent", "thrust_bearing_friction", "spline_friction",
          "discharge_coefficient", "free_gas", "gas_exponent", "liner_poisson")


@dataclass(frozen=True)
class RotaryMotorModel(RotaryChambers):
    """A motor of ``modules`` rotary piston modules with rotary valves: the control volume of chapter 6's module.

    The n_b blades of a module and the n_b vanes between them make 2 n_b chambers, alternately A (growing while
    the ring rises) and B; by symmetry the n_b chambers of a kind hold one pressure, so a module is two lumped
    chambers, as the axial module is, whose volume per unit of the ring's travel z is
    A_vol = n_b A_b r_b / (r_ps tan lambda) (the rotary piston turns z / (r_ps tan lambda)). It is solved by the
    same parts as the axial motor (:class:`pmcalc.control_volume.ChamberMotor`: the ports and their timing, the
    gap law in every regime, the chamber's stiffness with cavitation, the periodic solve, the quadratures); its
    drive (``module``, a :class:`pmcalc.control_volume.rotary.RotaryDrive`) is the axial piston's sibling.

    What the block diagram leaves out, here in (:class:`pmcalc.control_volume.rotary.RotaryChambers`):

    - an **end clearance** and **real ports**: each chamber's port is a slot in the end plate beside its vane,
      sized for ``port_drop`` at the design flow's peak, which the blade must not cover at the end of its
      stroke: the stroke is the packing limit less twice (end clearance + the port's arc), the dead volume what
      is left at the stroke's end plus the port's passage;
    - **leakage** past the blades' tips and sides (``"blade"``), the vanes' tips on the hub (``"hub"``), both
      with the walls' drag, and from the chambers across the hub's end faces to the rotor's bore (``"gland"``);
    - the **rotary piston's inertia** (its hub, blades and screw sleeve), reflected to the ring;
    - the friction of the **power screw**, of the **two thrust bearings** that carry the ring's force on the
      rotary piston, and of the ring's **anti-rotation spline**, and the harmonic drive's (eqs. 12-15).

    The fields are the design values of ``data/rotary_module.toml`` (the module), ``data/rotary_control_volume.toml``
    (what the block diagram leaves out) and the valves', orifice's and fluid's of ``data/control_volume.toml``;
    ``stroke``, ``lead_angle`` and ``port_area`` are derived unless given. Build with :meth:`from_data`, change
    with :meth:`with_` (``dataclasses.replace``: the stroke, the ports and the dead volume follow the geometry).
    ``rotary`` is the rotary module (its block diagram, at the stroke the ports leave); ``module`` the drive as the
    solve sees it.

    >>> from pmcalc import Q_
    >>> m = RotaryMotorModel.from_data()
    >>> m.modules, m.rotary.chambers, round(m.displacement.to("in**3/turn").m, 2)
    (2, 6, 54.01)
    >>> run = m.simulate(Q_(200, "rpm"), Q_(2600, "psi"), Q_(2000, "psi"))
    >>> round(run.mean_torque.to("ft*lbf").m), round(run.torque.min().to("ft*lbf").m), run.regime
    (270, 205, 'motor')
    """

    # the rotary module (data/rotary_module.toml)
    harmonics: int
    blades: int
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
    law: str
    pressure_angle_tangent: float  # the design's maximum pressure angle, which the lead angle keeps
    housing_diameter: pint.Quantity
    # what the block diagram leaves out (data/rotary_control_volume.toml)
    end_clearance: pint.Quantity
    port_drop: pint.Quantity  # the ports' drop at the design speed's peak flow: their size
    design_speed: pint.Quantity
    port_land: pint.Quantity
    port_passage_length: pint.Quantity
    blade_clearance: pint.Quantity
    hub_clearance: pint.Quantity
    face_land: pint.Quantity
    hub_bore_radius: pint.Quantity
    screw_sleeve_length: pint.Quantity
    steel_density: pint.Quantity
    thrust_bearing_friction: float
    thrust_bearing_radius: pint.Quantity
    spline_friction: float
    spline_radius: pint.Quantity
    # shared with the axial motor (data/control_volume.toml)
    port_ramp: pint.Quantity
    valve_advance: pint.Quantity
    valve_overlap: pint.Quantity
    discharge_coefficient: float
    orifice_transition: pint.Quantity
    temperature: pint.Quantity
    free_gas: float
    gas_exponent: float
    liner_modulus: pint.Quantity
    liner_poisson: float
    modules: int
    #: The blades' stroke: None for what the packing limit, the end clearance and the ports leave.
    stroke: pint.Quantity | None = None
    #: The power screw's lead angle: None for the one that keeps the design's maximum pressure angle.
    lead_angle: pint.Quantity | None = None
    #: The ports' open area (all of a module's chambers of a kind): None for the one sized for ``port_drop``;
    #: :attr:`port_area` is the area either way.
    given_port_area: pint.Quantity | None = None
    compression: str = "isentropic"
    gap_law: str = "regimes"
    fluid: object = "water"
    rated_pressure: object = None  # the motor's rating (a differential pressure), as MotorModel's

    def __post_init__(self):
        self.check_timing()  # builds the module, its stroke and ports: their errors raise here

    # -- construction -------------------------------------------------------------------------------------------
    @staticmethod
    def _normalised(values: dict) -> dict:
        """Keywords as fields: ``port_area`` the given area, the dimensionless values floats, the counts ints, the
        fluid a fluid."""
        out = dict(values)
        if "port_area" in out:
            out["given_port_area"] = out.pop("port_area")
        for key in _PLAIN:
            if key in out:
                out[key] = plain(out[key])
        for key in ("harmonics", "blades", "modules"):
            if key in out:
                out[key] = count(out[key].m if isinstance(out[key], pint.Quantity) else out[key], key)
        if "fluid" in out:
            out["fluid"] = power_fluid(out["fluid"])
        return out

    @classmethod
    def from_data(cls, modules=None, **overrides) -> RotaryMotorModel:
        """The two-module motor of the data files; keywords override a design value of
        ``data/rotary_module.toml`` (``harmonics``, ``blades``, ``blade_length``, ``friction``, ...),
        ``data/rotary_control_volume.toml`` (``end_clearance``, ``port_drop``, ``blade_clearance``, ...), the
        shared ones of ``data/control_volume.toml`` (``temperature``, ``port_ramp``, ...), or ``stroke``,
        ``lead_angle``, ``port_area`` (instead of the ones derived), ``fluid`` (``"water"``, a mud's name or a
        :class:`pmcalc.fluid.DrillingMud`), ``compression``, ``gap_law``."""
        names = {f.name for f in fields(cls)} - {"given_port_area"} | {"port_area"}
        unknown = set(overrides) - names
        if unknown:
            raise TypeError(f"no design value {sorted(unknown)}; known: {sorted(names)}")
        d, own, shared = design(), cv_design(), axial_cv_design()
        values = {k: d[k].value for k in (*MODULE_FIELDS, "pressure_angle_tangent", "housing_diameter")}
        values.update({k: own[k].value for k in OWN_KEYS})
        values.update({k: shared[k].value for k in SHARED_KEYS})
        values.update(overrides)
        values["modules"] = own["modules"].value if modules is None else modules
        return cls(**cls._normalised(values))

    def with_(self, **changes) -> RotaryMotorModel:
        """A copy with some design values changed (``dataclasses.replace``; ``port_area`` is the given area): the
        stroke, the ports and the dead volume follow the geometry unless given."""
        return replace(self, **self._normalised(changes))

    @property
    def values(self) -> tuple:
        """(name, value) of the design values of the control volume's and the shared data files, the modules and a
        given port area."""
        names = (*OWN_KEYS, *SHARED_KEYS, "modules") + (() if self.given_port_area is None else ("port_area",))
        return tuple(sorted((k, self.value(k)) for k in names))

    def value(self, name: str):
        """A design value of the motor (after the overrides): ``value("end_clearance")``, ..."""
        if name == "port_area":
            return self.port_area
        if name not in {f.name for f in fields(self)}:
            raise KeyError(f"no design value {name!r}; known: {sorted(f.name for f in fields(self))}")
        return getattr(self, name)

    # -- the geometry the ports leave -------------------------------------------------------------------------------
    @cached_property
    def _layout(self) -> tuple:
        """(the rotary module at the stroke left, the ports' area (m**2), the dead volume (m**3)). The ports: each
        chamber's slot in the end plate, sized for port_drop at the peak of the flow a module draws at the design
        speed (water at 20 C, 998.2 kg/m**3: sized once, not per fluid). That flow is the stroke's, and the stroke is
        what the ports and the end clearance leave: alpha = alpha_max - 2 (delta + c alpha), with the port's arc
        c alpha, solved in closed form."""
        module_over = {k: getattr(self, k) for k in MODULE_FIELDS}
        module_over["pressure_angle_tangent"] = Q_(self.pressure_angle_tangent, "dimensionless")
        if self.lead_angle is not None:
            module_over["lead_angle"] = self.lead_angle
        probe = RotaryModule.from_data(**module_over)
        si = probe.parameters_si
        r_1, r_2, n_b = si["r_1"], si["r_2"], probe.blades
        span = r_2 - r_1 - 2 * float(arg(self.port_land, "port_land", "L_l", high=(r_2 - r_1) / 2))
        C_d = self.discharge_coefficient
        r_mid = 0.5 * (r_1 + r_2)
        end = float(arg(self.end_clearance, "end_clearance", "L_l", low=0.0, low_inclusive=True)) / r_1
        th = np.linspace(0.0, 2 * math.pi / probe.harmonics, 4000, endpoint=False)  # a uniform periodic grid
        v = np.abs(probe.cam.velocity_si(th))
        peak_over_mean = float(v.max() / v.mean())
        drop = float(arg(self.port_drop, "port_drop", "Delta_p_m"))
        omega = float(speed(self.design_speed, "design_speed"))
        # the module's displacement per radian of stroke, and the port area per radian of stroke
        d_alpha = 2 * probe.harmonics * n_b * si["L_b"] * (r_2**2 - r_1**2) / 2
        area_per_alpha = d_alpha * omega / (2 * math.pi) * peak_over_mean / (C_d * math.sqrt(2 * drop / 998.2))
        if self.given_port_area is not None:
            A_total = float(arg(self.given_port_area, "port_area", "A_max"))
            port_arc = A_total / n_b / (span * r_mid)
            alpha = probe.stroke_limit_si - 2 * (end + port_arc)
        else:
            c = area_per_alpha / (n_b * span * r_mid)
            alpha = (probe.stroke_limit_si - 2 * end) / (1 + 2 * c)
            A_total = area_per_alpha * alpha
            port_arc = c * alpha
        lost = 2 * (end + port_arc)
        if self.stroke is not None:
            alpha = float(arg(self.stroke, "stroke", "alpha"))
        if alpha <= 0 or alpha + lost > probe.stroke_limit_si * (1 + 1e-9):
            raise ValueError(
                f"no stroke is left: the blades' packing limit {sigfig(math.degrees(probe.stroke_limit_si))} deg "
                f"less twice the end clearance ({sigfig(math.degrees(end))} deg) and the port's arc "
                f"({sigfig(math.degrees(port_arc))} deg for {sigfig(Q_(A_total / n_b, 'm**2').to('in**2').m)} in^2 "
                f"a chamber) leaves {sigfig(math.degrees(probe.stroke_limit_si - lost))} deg; the valid range of "
                "the stroke is (0, that]: fewer blades, a larger port_drop or a smaller end_clearance")
        module = RotaryModule.from_data(**{**module_over, "stroke": Q_(alpha, "rad").to("deg")})
        L_b = module.parameters_si["L_b"]
        passage = float(arg(self.port_passage_length, "port_passage_length", "L_l"))
        V_0 = n_b * (0.5 * (end + port_arc) * (r_2**2 - r_1**2) * L_b + A_total / n_b * passage)
        return module, A_total, V_0

    @cached_property
    def rotary(self) -> RotaryModule:
        """The rotary module at the stroke the ports and the end clearance leave (or the one given)."""
        return self._layout[0]

    @cached_property
    def port_area(self) -> pint.Quantity:
        """The ports' open area (in**2): the one sized for ``port_drop``, or the one given."""
        return Q_(self._layout[1], "m**2").to("in**2")

    @cached_property
    def dead_volume(self) -> pint.Quantity:
        """A chamber's volume at the end of its stroke with its port's passage (in**3)."""
        return Q_(self._layout[2], "m**3").to("in**3")
