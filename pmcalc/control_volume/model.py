"""The motor: chambers and geometry taken from the module, ports, gaps, fluid; the right-hand side of eq. (24).

Each module's double-acting piston has two chambers, A (extension: it grows while the cam rises) and B
(retraction), of volumes V_A = V_0 + A_p z and V_B = V_0 + A_p (S - z) with the cam law of chapter 3.
Each chamber's pressure obeys eq. (24) with the effective bulk modulus at its own pressure
(:mod:`.stiffness`) and the net inflow Q of its ports (eq. 25, signed and regularised), the leakage past
the piston to the other chamber with the piston's drag flow, and the leakage along the rotor's gland to
the exhaust (:mod:`.gaps`). The geometry has one source: the liner bore and the rotor diameter from which
the module's piston area is built; changing either (``with_(liner_bore=...)``) rebuilds the module.
"""

from __future__ import annotations

import math
import time
import warnings
from dataclasses import dataclass, fields, replace
from functools import cache, cached_property, partial

import numpy as np
import pint
import sympy as sp

from ..axial_module import AxialModule
from ..axial_module import design as axial_design
from ..core.data import Parameter, load_parameters
from ..core.quantities import arg, count, number, result, speed
from ..core.units import Q_, sigfig
from ..equations import chamber_rhs
from ..fluid import DrillingMud, fluid_state_si, mud
from ..kinematics import cam
from . import codegen, solver
from .drive import ChamberDrive
from .gaps import Gap
from .ports import PortTiming
from .stiffness import ChamberFluid, liner_stiffness_si


@cache
def design() -> dict[str, Parameter]:
    """The chapter's design data, ``data/control_volume.toml`` (cached)."""
    return load_parameters("control_volume.toml")


@cache
def _orifice():
    """The signed, regularised orifice of eq. (25) in k = C_d A_0 sqrt(2/rho) and its slope d Q / d dp, lambdified
    (math, numpy) from the form the compiled kernels are printed from (:func:`.codegen.orifice`)."""
    args, q = codegen.orifice()
    return (sp.lambdify(args, q, "math"), sp.lambdify(args, sp.diff(q, args[1]), "math"),
            sp.lambdify(args, q, "numpy"))


@cache
def _orifice_value_and_slope():
    """Eq. (25) signed and regularised as one function (k, dp, p_cr) -> (Q, dQ/d dp), lambdified (math, cse)."""
    args, q = codegen.orifice()
    return chamber_rhs.value_and_slope(args, q, args[1])


def power_fluid(value):
    """The power fluid a model takes: ``"water"``, a mud by its name in ``data/fluids.toml`` (``"bentonite"``), or
    a :class:`pmcalc.fluid.DrillingMud`."""
    if isinstance(value, str) and value != "water":
        return mud(value)
    return value


@dataclass(frozen=True)
class ChamberSI:
    """What :class:`ChamberMotor` reads of any motor's design values, as SI floats, validated once: the dead volume,
    the ports and their timing, the orifice, the fluid's temperature and nuclei, the chamber wall's stiffness."""

    V_0: float
    A_max: float
    theta_r: float
    theta_a: float
    theta_o: float
    C_d: float
    p_cr: float
    T_f: float
    x_g0: float
    n_g: float
    K_c: float


def shared_si(port_ramp, valve_advance, valve_overlap, discharge_coefficient, orifice_transition, temperature,
              free_gas, gas_exponent) -> dict:
    """The valves', the orifice's, the fluid's and the nuclei's design values (quantities, or plain numbers for
    the dimensionless ones) through the argument boundary: the :class:`ChamberSI` fields both motors share."""
    def plain(x):
        return float(np.asarray(x.to("dimensionless").m if isinstance(x, pint.Quantity) else x))

    return dict(
        theta_r=float(arg(port_ramp, "port_ramp", "theta_r")),
        theta_a=float(arg(valve_advance, "valve_advance", "theta_a")),
        theta_o=float(arg(valve_overlap, "valve_overlap", "theta_o")),
        C_d=float(number(plain(discharge_coefficient), "discharge_coefficient", "C_d", high=1.0,
                         high_inclusive=True)),
        p_cr=float(arg(orifice_transition, "orifice_transition", "p_cr")),
        # The liquid range of the water properties (pmcalc.fluid): 0 C to 370 C.
        T_f=float(arg(temperature, "temperature", "T_f", low=273.15, low_inclusive=True, high=643.15,
                      high_inclusive=True)),
        x_g0=float(number(plain(free_gas), "free_gas", "x_g0", low=0.0, low_inclusive=False, high=0.1)),
        n_g=float(number(plain(gas_exponent), "gas_exponent", "n_g", high=1.4, high_inclusive=True)),
    )


#: The design values :func:`shared_si` takes, by name.
SHARED_SI_KEYS = ("port_ramp", "valve_advance", "valve_overlap", "discharge_coefficient", "orifice_transition",
                  "temperature", "free_gas", "gas_exponent")


@dataclass(frozen=True)
class MotorSI(ChamberSI):
    """The design values of a :class:`MotorModel` as SI floats, validated once."""

    c_r: float
    L_p: float
    L_g: float
    d_l: float
    d_r: float
    e_g: float


@dataclass(frozen=True)
class OperatingPoint:
    """One operating point, everything the right-hand side reads (SI floats): speed, pressures, water."""

    omega: float
    P_s: float
    P_e: float
    rho: float  # liquid density at the mean pressure: the ports' and the gaps' flows
    mu: float  # viscosity at the mean pressure
    vapour_pressure: float
    fluid: ChamberFluid  # the chamber's stiffness at its own pressure
    mean_bulk_modulus: float  # beta_e at the mean pressure (reported: the modulus a constant-modulus model would take)
    sound_speed: float  # in the liquid at the mean pressure: the ports' jets are incompressible while far below it
    yield_stress: float = 0.0  # a drilling mud's Bingham yield stress (Pa); water's is zero

    @property
    def dp(self) -> float:
        return self.P_s - self.P_e


MODULE_KEYS = ("law", "stroke", "cam_radius", "harmonics", "piston_mass", "friction")


class ChamberMotor:
    """The periodic solve of a motor of identical double-acting modules, written once for any chamber drive: the
    axial module's piston (:class:`MotorModel`), the rotary module's blades
    (:class:`pmcalc.control_volume.RotaryMotorModel`), a third drive (:class:`DriveMotor`).

    Each module has two lumped chambers, A (it grows while the cam rises) and B, of volumes V_0 + A z and
    V_0 + A (S - z): z the cam follower's travel, A the drive's swept area. A motor gives (a frozen dataclass's
    fields or cached properties):

    - ``module``: the drive, a :class:`pmcalc.control_volume.drive.ChamberDrive` (its cam, swept area, moving
      mass, friction, displacement, ports and the force on the cam);
    - ``modules``, ``si`` (a :class:`ChamberSI`: V_0, A_max, theta_r, theta_a, theta_o, C_d, p_cr, T_f, x_g0,
      n_g, K_c as SI floats), ``compression``, ``gap_law`` and ``fluid`` (``"water"`` or a
      :class:`pmcalc.fluid.DrillingMud`);
    - :meth:`gaps`: the leakage paths, named, the chamber-to-exhaust one named ``"gland"`` and one or two
      across the piston (A to B); :meth:`gap_drags_si`, each one's drag flow of the moving walls.
    """

    module: ChamberDrive
    modules: int
    si: ChamberSI

    def check_timing(self) -> None:
        """The options and the valve timing in their valid ranges (a subclass's ``__post_init__`` calls it)."""
        if self.compression not in ("isentropic", "isothermal"):
            raise ValueError(f"compression = {self.compression!r} is not one of 'isentropic' (the design) "
                             "and 'isothermal'")
        if self.gap_law not in ("regimes", "laminar"):
            raise ValueError(f"gap_law = {self.gap_law!r} is not one of 'regimes' (the design) and 'laminar'")
        if not (self.fluid == "water" or isinstance(self.fluid, DrillingMud)):
            raise TypeError(f"fluid = {self.fluid!r} is not 'water' or a pmcalc.fluid.DrillingMud "
                            "(pmcalc.fluid.mud('bentonite'), ...)")
        count(self.modules, "modules")
        si = self.si  # validates every design value
        beta = math.pi / self.module.cam.harmonics
        if si.theta_r > (beta + si.theta_o) / 2:
            raise ValueError(f"port_ramp = {sigfig(math.degrees(si.theta_r))} deg is outside the valid range "
                             f"(0, {sigfig(math.degrees((beta + si.theta_o) / 2))}] deg: a port must open fully "
                             "before it closes again (half its open window)")
        for name, value in (("valve_advance", si.theta_a), ("valve_overlap", si.theta_o)):
            if abs(value) >= beta / 2:
                raise ValueError(f"{name} = {sigfig(math.degrees(value))} deg is outside the valid range "
                                 f"(-{sigfig(math.degrees(beta / 2))}, {sigfig(math.degrees(beta / 2))}) deg: half a "
                                 "stroke either way")

    @property
    def displacement(self):
        """D per module times the modules (in**3/rev)."""
        return result(self.module.displacement_si, "D_p") * self.modules

    def gaps(self) -> dict[str, Gap]:  # pragma: no cover - every motor defines its own
        raise NotImplementedError

    def across_gaps(self) -> dict[str, Gap]:
        """The gaps from chamber A to chamber B (all but the gland)."""
        return {k: g for k, g in self.gaps().items() if k != "gland"}

    def gap_drags_si(self, omega: float) -> dict[str, float]:  # pragma: no cover - every motor defines its own
        """Each gap across's drag flow (A to B, m**3/s) per unit of the follower's dz/dtheta at speed omega."""
        raise NotImplementedError

    def drag_si(self, omega: float) -> float:
        """The drag flow across (A to B, m**3/s) per unit of dz/dtheta: the sum over the gaps across."""
        return sum(self.gap_drags_si(omega).values())

    @property
    def moving_mass_si(self) -> float:
        """The mass the cam accelerates (kg): the drive's."""
        return self.module.moving_mass_si

    @property
    def port_count(self) -> int:
        """The ports a lumped chamber's open area ``A_max`` is shared by (the drive's): the jets' diameter is that
        of one port."""
        return self.module.port_count

    def cam_force_si(self, th, P_A, P_B, omega):
        """(F_A on the cam follower, F_A without the losses before the cam) at angles th: the drive's."""
        return self.module.cam_force_si(th, P_A, P_B, omega)

    def fluid_state_si(self, T: float, p: float):
        """The power fluid's state (:func:`pmcalc.fluid.fluid_state_si`): water, or the mud of ``fluid``."""
        return fluid_state_si(self.fluid, T, p)

    # -- angle-dependent inputs (SI) ------------------------------------------------------------------------
    @cached_property
    def ports(self) -> PortTiming:
        """The valve timing (one object for the arrays, the solver's scalar form and the quadrature's edges)."""
        si = self.si
        return PortTiming(self.module.cam.harmonics, si.A_max, si.theta_r, si.theta_a, si.theta_o)

    def period_si(self) -> float:
        """One rise-return period of a module, 2 beta (rad)."""
        return self.ports.period

    def volumes_si(self, th):
        """V_A, V_B (m**3) and dV_A/dtheta, dV_B/dtheta (m**3/rad) at rotor angles th."""
        c, A = self.module.cam, self.module.swept_area_si
        z, v = c.displacement_si(th), c.velocity_si(th)
        V0 = self.si.V_0
        return V0 + A * z, V0 + A * (c.stroke_si - z), A * v, -A * v

    def port_areas_si(self, th):
        """Open areas (m**2) of the ports supply-A, exhaust-A, supply-B, exhaust-B at rotor angles th."""
        return self.ports.areas(th)

    def edges_si(self) -> np.ndarray:
        """The valve edges and the dwells in one period (rad): the quadrature's breakpoints."""
        return self.ports.edges()

    # -- the operating point ------------------------------------------------------------------------------------
    def operating_point_si(self, omega: float, P_s: float, P_e: float) -> OperatingPoint:
        """The fluid at the exhaust, the supply and their mean (water from IAPWS, or the mud; cached), the
        chamber's fluid (SI floats)."""
        si = self.si
        states = {}
        for name, p in (("exhaust_pressure", P_e), ("supply_pressure", P_s)):
            try:
                states[name] = self.fluid_state_si(si.T_f, p)
            except ValueError as exc:
                raise ValueError(f"{name} = {sigfig(Q_(p, 'Pa').to('psi').m)} psi: {exc}") from None
        mean = self.fluid_state_si(si.T_f, 0.5 * (P_s + P_e))

        def modulus(w):
            return w.bulk_modulus if self.compression == "isentropic" else w.isothermal_bulk_modulus

        lo, hi = states["exhaust_pressure"], states["supply_pressure"]
        span = P_s - P_e
        if span < 1e5:  # nearly equal pressures: the slope from a 1 MPa step
            hi, span = self.fluid_state_si(si.T_f, P_e + 1e6), 1e6
        K_0, K_1 = modulus(lo), (modulus(hi) - modulus(lo)) / span
        fluid = ChamberFluid(K_0=K_0, K_1=K_1, P_e=P_e, p_v=lo.vapour_pressure, x_g0=si.x_g0, n_g=si.n_g,
                             K_c=si.K_c)
        return OperatingPoint(omega=omega, P_s=P_s, P_e=P_e, rho=mean.density, mu=mean.viscosity,
                              vapour_pressure=lo.vapour_pressure, fluid=fluid,
                              mean_bulk_modulus=float(fluid.beta_si(0.5 * (P_s + P_e))),
                              sound_speed=mean.speed_of_sound, yield_stress=mean.yield_stress)

    def system_si(self, op: OperatingPoint):
        """The right-hand side and Jacobian of eq. (24) for both chambers as fast scalar functions
        ``(theta, P) -> dP/dtheta`` and ``(theta, P) -> J``, the operating point bound in."""
        # eq. (24) and its Jacobian for both chambers, built once in sympy (pmcalc.equations.chamber_rhs), the
        # laws it calls (ports, gaps, gland, the chamber's modulus) as value-and-slope functions
        gap = (op.rho, op.mu, op.yield_stress)
        return chamber_rhs.system(
            kinematics=self.module.cam.scalar_si(), openings=self.ports.scalar(),
            orifice=partial(_orifice_value_and_slope(), p_cr=self.si.p_cr),
            orifice_value=partial(_orifice()[0], p_cr=self.si.p_cr),
            piston_gap=chamber_rhs.summed(g.scalar(*gap) for g in self.across_gaps().values()),
            gland=self.gaps()["gland"].scalar(*gap), modulus=op.fluid.scalar(),
            A=self.module.swept_area_si, S=self.module.cam.stroke_si, V0=self.si.V_0,
            k=self.si.C_d * math.sqrt(2 / op.rho), omega=op.omega, P_s=op.P_s, P_e=op.P_e,
            drag=self.drag_si(op.omega))

    def compiled_si(self, op: OperatingPoint):
        """The parameter array and gap tables of the compiled right-hand side (:mod:`.compiled`): the same
        values :meth:`system_si` binds, in the layout :data:`.compiled.LAYOUT` defines."""
        from . import compiled

        si, ports = self.si, self.ports
        (r0, r1), (t0, t1) = ports.windows()
        across = list(self.across_gaps().values())
        if not 1 <= len(across) <= 2:
            raise ValueError(f"the compiled solve takes one or two gaps across the piston, not {len(across)}")
        slots = zip(compiled.GAPS, (across[0], self.gaps()["gland"], across[1] if len(across) > 1 else None),
                    strict=True)  # the piston's gap, the gland, a second gap across
        values = dict(law=compiled.LAWS.index(self.module.cam.law), S=self.module.cam.stroke_si,
                      m=self.module.cam.harmonics, A=self.module.swept_area_si, V0=si.V_0, period=ports.period,
                      A_max=si.A_max, r0=r0, r1=r1, rr=ports.window_ramp(r0, r1), t0=t0, t1=t1,
                      tr=ports.window_ramp(t0, t1),
                      k=si.C_d * math.sqrt(2 / op.rho), p_cr=si.p_cr, P_s=op.P_s, P_e=op.P_e, omega=op.omega,
                      drag=self.drag_si(op.omega),
                      K0=op.fluid.K_0, K1=op.fluid.K_1, p_v=op.fluid.p_v, x_g0=op.fluid.x_g0, n_g=op.fluid.n_g,
                      K_c=op.fluid.K_c, floor=op.fluid.floor)
        tabs = []
        for prefix, gap in slots:
            shut = Gap(1.0, 0.0, 1.0)  # no second gap across: a shut one
            constants, lr, sl = (gap or shut).packed(op.rho, op.mu, op.yield_stress)  # in compiled.gap's order
            values.update(zip((prefix + k for k in compiled.GAP_FIELDS), constants, strict=True))
            tabs += [np.ascontiguousarray(lr, dtype=float), np.ascontiguousarray(sl, dtype=float)]
        return compiled.pack(values), tuple(tabs)

    def flows_si(self, op: OperatingPoint, th, P_A, P_B) -> dict:
        """The ports' and gaps' flows (m**3/s, positive into the chamber for the ports; A to B and chamber to
        exhaust for the gaps) at angles th and chamber pressures (arrays): the evaluation's integrands."""
        _, _, q = _orifice()
        a_sA, a_eA, a_sB, a_eB = self.port_areas_si(th)
        k, p_cr = self.si.C_d * math.sqrt(2 / op.rho), self.si.p_cr
        v = self.module.cam.velocity_si(th)
        drags = self.gap_drags_si(op.omega)
        # each gap's pressure flow and its walls' drag
        across = {name: g.flow_si(P_A - P_B, op.rho, op.mu, op.yield_stress) + drags[name] * v
                  for name, g in self.across_gaps().items()}
        drag = sum(drags.values()) * v
        gland = self.gaps()["gland"]
        return dict(q_sA=q(k * a_sA, op.P_s - P_A, p_cr), q_eA=q(k * a_eA, op.P_e - P_A, p_cr),
                    q_sB=q(k * a_sB, op.P_s - P_B, p_cr), q_eB=q(k * a_eB, op.P_e - P_B, p_cr),
                    q_ab=sum(across.values()), q_drag=drag, q_across=across,
                    q_gA=gland.flow_si(P_A - op.P_e, op.rho, op.mu, op.yield_stress),
                    q_gB=gland.flow_si(P_B - op.P_e, op.rho, op.mu, op.yield_stress))

    def _quasi_steady_si(self, op: OperatingPoint, th: float) -> np.ndarray:
        """Chamber pressures (Pa) at angle th of the rise if each chamber passed its volume rate through its open
        port by eq. (25) alone: A below the supply, B above the exhaust. A start close to the cycle's own."""
        _, _, dV_A, dV_B = self.volumes_si(th)
        a_sA, _, _, a_eB = self.port_areas_si(th)
        if a_sA <= 0 or a_eB <= 0:  # a port shut: no quasi-steady flow through it; start from the manifolds
            return np.array([op.P_s, op.P_e])
        C_d = self.si.C_d
        drop_A = 0.5 * op.rho * (dV_A * op.omega / (C_d * a_sA)) ** 2
        drop_B = 0.5 * op.rho * (dV_B * op.omega / (C_d * a_eB)) ** 2
        return np.array([op.P_s - min(drop_A, op.dp), op.P_e + min(drop_B, op.dp)])

    # -- the solve ---------------------------------------------------------------------------------------------------
    def simulate(self, rotary_speed, supply_pressure, exhaust_pressure, *, rtol: float = 1e-6,
                 periodic_tol: float = 1e-6, max_periods: int = 30, panels: int = 240, start=None,
                 points: int = 3601, warn: bool = True, engine: str = "compiled"):
        """The periodic steady state at a constant rotor speed between a supply and an exhaust (absolute).

        ``points`` is the number of angles of the returned arrays over a revolution (the means do not depend
        on it: they are quadratures). ``start`` (a previous :class:`Run` of a nearby operating point)
        warm-starts the periods from its chamber pressures at theta = 0; the periodicity is verified all
        the same. Without it, the start is found by integrating the last quarter of a half-period from the
        quasi-steady port pressures (``solver.COLD_START_TAIL``).

        ``engine`` is ``"compiled"`` (the right-hand side and the Radau IIA integrator in numba,
        :mod:`.compiled`) or ``"scipy"`` (the same equations in Python through ``solve_ivp`` with
        ``solver.INTEGRATOR``): the same method, the same solution to the tolerance.

        A point where the motor brakes (the shaft absorbs power: at high speed the ports cannot feed the
        chambers) is solved and returned with ``regime == "brake"``, and ``warn`` raises a
        ``RuntimeWarning`` that names the speed.

        Raises ValueError for sealed chambers (no port and no clearance: their trapped mass, not the valves,
        would set the pressures) and SolverError when the integrator fails or the cycle-to-cycle change of
        the chamber pressures does not fall below ``periodic_tol`` of the differential pressure in
        ``max_periods``.
        """
        from .results import Run, ValidityWarning, evaluate

        for name, value, ok in (("rtol", rtol, 0 < rtol < 0.1), ("periodic_tol", periodic_tol, 0 < periodic_tol < 1),
                                ("max_periods", max_periods, isinstance(max_periods, int) and max_periods >= 1),
                                ("panels", panels, isinstance(panels, int) and panels >= 2),
                                ("points", points, isinstance(points, int) and points >= 3)):
            if not ok:
                raise ValueError(f"{name} = {value!r} is outside the valid range (rtol and periodic_tol in (0, 0.1) "
                                 "and (0, 1); max_periods >= 1, panels >= 2 and points >= 3 integers)")
        if engine not in ("compiled", "scipy"):
            raise ValueError(f"engine = {engine!r} is not one of 'compiled' (numba: the right-hand side and scipy's "
                             "Radau IIA compiled) and 'scipy' (the same equations in Python, solve_ivp)")
        if start is not None and not isinstance(start, Run):
            raise TypeError(f"start = {start!r} must be a previous Run or None")
        if self.si.A_max == 0 and all(g.clearance == 0 for g in self.gaps().values()):
            raise ValueError("port_area = 0 in^2 and clearance = 0 in seal the chambers: no flow reaches them, so "
                             "their trapped mass, not the supply and exhaust, would fix the pressures and there is "
                             "no operating point to solve; give the ports an area or the piston a clearance")
        omega = float(speed(rotary_speed))
        if omega <= 0:
            raise ValueError(f"rotary_speed = {sigfig(Q_(omega, 'rad/s').to('rpm').m)} rpm is outside the valid "
                             "range (0, inf) rpm: the model runs at a constant, positive speed")
        P_e = float(arg(exhaust_pressure, "exhaust_pressure", "P_e"))
        P_s = float(arg(supply_pressure, "supply_pressure", "P_s", low=P_e))
        op = self.operating_point_si(omega, P_s, P_e)
        t0 = time.perf_counter()
        y0 = None if start is None else start.start_state_si
        cold = lambda th: self._quasi_steady_si(op, th)  # noqa: E731
        atol = 1e-9 * op.dp
        if engine == "compiled":
            integrate = solver.compiled_integrator(*self.compiled_si(op), rtol, atol)
        else:
            integrate = solver.scipy_integrator(*self.system_si(op), rtol, atol)
        sol, periods, change = solver.periodic(integrate, self.period_si() / 2, op.dp, cold, periodic_tol, max_periods,
                                               y0, upper=P_s + 10 * op.dp)
        run = evaluate(self, op, sol, panels, points)
        rated = getattr(self, "rated_pressure", None)
        run = replace(run, periods=periods, cycle_change=change, converged=True,
                      solve_seconds=time.perf_counter() - t0, start_state_si=tuple(sol.sol(np.array([0.0]))[:, 0]),
                      rating_ratio=math.nan if rated is None else op.dp / float(rated.to("Pa").m))
        if warn and run.regime == "brake":
            warnings.warn(f"rotary_speed = {sigfig(Q_(omega, 'rad/s').to('rpm').m)} rpm: the motor brakes "
                          f"(mean torque {sigfig(run.mean_torque.to('ft*lbf').m)} ft*lbf, shaft power "
                          f"{sigfig(run.shaft_power.to('hp').m)} hp): the ports cannot feed the chambers at this "
                          "speed (the supply pressure is lost across them), so the rotor drives the pistons",
                          RuntimeWarning, stacklevel=2)
        failed = [law for law, holds in run.laws.items() if not holds]
        if warn and failed:
            numbers = run.validity()
            shown = {"ports incompressible": "port Mach", "ports' jets turbulent": "port Reynolds",
                     "ports not choked": "port cavitation number", "chambers filled": "cavity fraction",
                     "inside its rating": "rating ratio"}
            detail = "; ".join(f"{law}: {shown[law]} {sigfig(numbers[shown[law]][0], 3)}, valid "
                               f"{numbers[shown[law]][1]}" for law in failed)
            warnings.warn(ValidityWarning(f"rotary_speed = {sigfig(Q_(omega, 'rad/s').to('rpm').m)} rpm, "
                                          f"differential pressure {sigfig(Q_(op.dp, 'Pa').to('psi').m)} psi: "
                                          f"outside a law's range ({detail})"), stacklevel=2)
        return run


@dataclass(frozen=True)
class MotorModel(ChamberMotor):
    """A motor of ``modules`` identical axial modules with rotary valves, in water (or a drilling mud).

    Fields are the design values of ``data/axial_module.toml`` (the module: its cam law, stroke, cam radius and
    harmonics, the piston's mass and the ball transfer's friction) and ``data/control_volume.toml`` (valves,
    clearances, water, the liner); the drive, ``module`` (an :class:`pmcalc.axial_module.AxialModule`), is built
    from them with the piston's annulus between ``liner_bore`` and ``rotor_diameter``, so that the piston and the
    gaps have one geometry. Build with :meth:`from_data`, change with :meth:`with_` (``dataclasses.replace``).
    """

    law: str
    stroke: pint.Quantity
    cam_radius: pint.Quantity
    harmonics: int
    piston_mass: pint.Quantity
    friction: float
    modules: int
    dead_volume: pint.Quantity
    clearance: pint.Quantity
    piston_length: pint.Quantity
    gland_length: pint.Quantity
    liner_bore: pint.Quantity
    rotor_diameter: pint.Quantity
    port_area: pint.Quantity
    port_ramp: pint.Quantity
    valve_advance: pint.Quantity
    valve_overlap: pint.Quantity
    discharge_coefficient: float
    orifice_transition: pint.Quantity
    temperature: pint.Quantity
    eccentricity: float
    free_gas: float
    gas_exponent: float
    liner_outer_diameter: pint.Quantity
    liner_modulus: pint.Quantity
    liner_poisson: float
    #: The liquid's bulk modulus: "isentropic" (rho w^2, the design: a chamber is compressed in milliseconds)
    #: or "isothermal" (1/kappa_T), to measure what the choice changes.
    compression: str = "isentropic"
    #: The gaps' law: "regimes" (laminar to turbulent, with entrance and exit losses; the design) or
    #: "laminar" (the textbook annulus), to measure what the regime changes.
    gap_law: str = "regimes"
    #: The power fluid: "water" (IAPWS; the design) or a drilling mud, :func:`pmcalc.fluid.mud`.
    fluid: object = "water"
    #: The cam followers' ball (a length): None for ``data/design.toml``'s; the strength checks' contact
    #: (:mod:`pmcalc.strength`) and the synthesis read it, the kinematics take the cam radius as given.
    ball_diameter: object = None
    #: The motor's rating (a differential pressure, :func:`pmcalc.rating.rated`), or None where it is not known:
    #: each Run then says how far inside it the run is (``Run.rating_ratio``, a law of ``Run.laws``).
    rated_pressure: object = None

    def __post_init__(self):
        self.module  # noqa: B018 - the module's values validated (and the module cached) here
        self.check_timing()

    @cached_property
    def module(self) -> AxialModule:
        """The drive: the axial module of the cam, the piston's annulus in the liner around the rotor, its mass
        and friction."""
        return AxialModule.from_geometry(cam(self.law, self.stroke, self.cam_radius, self.harmonics),
                                         self.liner_bore, self.rotor_diameter, self.piston_mass, self.friction)

    @cached_property
    def si(self) -> MotorSI:
        """The design values as SI floats, each through the argument boundary once."""
        bore = float(arg(self.liner_bore, "liner_bore", "d_l"))
        outer = float(arg(self.liner_outer_diameter, "liner_outer_diameter", "d_o", low=bore))
        E = float(arg(self.liner_modulus, "liner_modulus", "E_y"))
        nu = float(number(self.liner_poisson, "liner_poisson", "nu_p", high=0.5))
        return MotorSI(
            V_0=float(arg(self.dead_volume, "dead_volume", "V_0")),
            c_r=float(arg(self.clearance, "clearance", "c_r")),
            L_p=float(arg(self.piston_length, "piston_length", "L_l")),
            L_g=float(arg(self.gland_length, "gland_length", "L_l")),
            d_l=bore, d_r=float(arg(self.rotor_diameter, "rotor_diameter", "d_r", high=bore)),
            # A port larger than the bore it feeds is not a port; zero shuts it (the closed-chamber check).
            A_max=float(arg(self.port_area, "port_area", "A_max", low=0.0, low_inclusive=True,
                            high=math.pi / 4 * bore**2, high_inclusive=True)),
            e_g=float(number(self.eccentricity, "eccentricity", "e_g", high_inclusive=False)),
            K_c=liner_stiffness_si(bore, outer, E, nu),
            **shared_si(**{k: getattr(self, k) for k in SHARED_SI_KEYS}),
        )

    @classmethod
    def from_data(cls, modules=None, **overrides) -> MotorModel:
        """The motor of the data files; keywords override design values by name (module geometry included:
        ``harmonics``, ``stroke``, ``cam_radius``, ``law``, ``friction``, ``piston_mass``, ``liner_bore``,
        ``rotor_diameter``, and ``port_area``, ``clearance``, ``temperature``, ``eccentricity``, ...)."""
        a = {k: p.value for k, p in axial_design().items()}
        c = {k: p.value for k, p in design().items()}
        own = {f.name for f in fields(cls)} - {"modules"}
        unknown = set(overrides) - own
        if unknown:
            raise TypeError(f"no design value {sorted(unknown)}; known: {sorted(own)}")
        for key in ("liner_bore", "rotor_diameter"):
            c[key] = a[key]
        c.update({k: a[k] for k in MODULE_KEYS})
        c.update(overrides)
        n = c["modules"] if modules is None else modules
        kwargs = {k: c[k] for k in own if k in c}
        for key in ("discharge_coefficient", "eccentricity", "free_gas", "gas_exponent", "liner_poisson", "friction"):
            value = kwargs[key]
            kwargs[key] = float(value.to("dimensionless").m) if isinstance(value, pint.Quantity) else float(value)
        kwargs["harmonics"] = count(kwargs["harmonics"], "harmonics")
        if "fluid" in kwargs:
            kwargs["fluid"] = power_fluid(kwargs["fluid"])
        return cls(modules=count(n, "modules"), **kwargs)

    def with_(self, **changes) -> MotorModel:
        """A copy with some design values changed (``dataclasses.replace``): the module's own values (``law``,
        ``stroke``, ``cam_radius``, ``harmonics``, ``piston_mass``, ``friction``) and the bore and rotor rebuild
        the module, so that the piston area and the gaps keep one geometry."""
        if "fluid" in changes:
            changes["fluid"] = power_fluid(changes["fluid"])
        return replace(self, **changes)

    def gaps(self) -> dict[str, Gap]:
        """The piston's gap (liner and rotor lands in parallel, chamber to chamber) and the rotor's gland
        (chamber to exhaust)."""
        si = self.si
        return {"piston": Gap(math.pi * (si.d_l + si.d_r), si.c_r, si.L_p, si.e_g, self.gap_law),
                "gland": Gap(math.pi * si.d_r, si.c_r, si.L_g, si.e_g, self.gap_law)}

    def gap_drags_si(self, omega: float) -> dict[str, float]:
        """The piston's drag flow, from A to B against its motion: -(W_g c_r / 2) U_w with U_w = omega dz/dtheta,
        per unit of dz/dtheta."""
        g = self.gaps()["piston"]
        return {"piston": -g.width * g.clearance / 2 * omega}


def check_drive(module) -> None:
    """A TypeError unless ``module`` is a :class:`pmcalc.control_volume.drive.ChamberDrive`."""
    if not isinstance(module, ChamberDrive):
        raise TypeError(f"module = {module!r} is not a chamber drive: it needs cam, swept_area_si, displacement_si, "
                        "moving_mass_si, friction, port_count and cam_force_si "
                        "(pmcalc.control_volume.drive.ChamberDrive)")


@dataclass(frozen=True)
class DriveMotor(ChamberMotor):
    """``modules`` modules of any chamber drive (a :class:`pmcalc.control_volume.drive.ChamberDrive`) with the
    rotary valves, the orifice, the fluid and the nuclei of ``data/control_volume.toml``: a third motor is its
    drive and these values.

    Each module's chambers leak into each other through one gap across the piston (``"piston"``: width
    ``seal_width``, the drive's perimeter; its wall moves with the follower and drags fluid from A to B), and
    to the exhaust through the gland (``"gland"``, of ``gland_clearance``: zero, sealed, unless given). The
    chamber walls are rigid. Build with :meth:`from_data`, change with :meth:`with_`.
    """

    module: ChamberDrive
    modules: int
    dead_volume: pint.Quantity
    port_area: pint.Quantity
    clearance: pint.Quantity
    seal_width: pint.Quantity
    seal_length: pint.Quantity
    gland_clearance: pint.Quantity
    port_ramp: pint.Quantity
    valve_advance: pint.Quantity
    valve_overlap: pint.Quantity
    discharge_coefficient: float
    orifice_transition: pint.Quantity
    temperature: pint.Quantity
    free_gas: float
    gas_exponent: float
    compression: str = "isentropic"
    gap_law: str = "regimes"
    fluid: object = "water"
    rated_pressure: object = None  # the motor's rating (a differential pressure), as MotorModel's

    def __post_init__(self):
        check_drive(self.module)
        self.check_timing()

    @classmethod
    def from_data(cls, module: ChamberDrive, modules: int = 1, **overrides) -> DriveMotor:
        """The motor of ``modules`` of the drive ``module``; the dead volume, the port area, the clearance, the
        seal's length (the axial piston's) and the valves', the orifice's and the fluid's values from
        ``data/control_volume.toml``; the seal's width that of a round piston of the drive's swept area, the
        gland sealed. Keywords override any field by name."""
        check_drive(module)
        known = {f.name for f in fields(cls)} - {"module", "modules"}
        unknown = set(overrides) - known
        if unknown:
            raise TypeError(f"no design value {sorted(unknown)}; known: {sorted(known)}")
        c = design()
        values = {k: c[k].value for k in ("dead_volume", "port_area", "clearance", *SHARED_SI_KEYS)}
        values.update(seal_length=c["piston_length"].value, gland_clearance=Q_(0.0, "in"),
                      seal_width=Q_(math.sqrt(4 * math.pi * module.swept_area_si), "m").to("in"))
        values.update(overrides)
        for key in ("discharge_coefficient", "free_gas", "gas_exponent"):
            value = values[key]
            values[key] = float(value.to("dimensionless").m) if isinstance(value, pint.Quantity) else float(value)
        values["fluid"] = power_fluid(values.get("fluid", "water"))
        return cls(module=module, modules=count(modules, "modules"), **values)

    def with_(self, **changes) -> DriveMotor:
        """A copy with some values changed (``dataclasses.replace``)."""
        if "fluid" in changes:
            changes["fluid"] = power_fluid(changes["fluid"])
        return replace(self, **changes)

    @cached_property
    def si(self) -> ChamberSI:
        """The design values as SI floats, each through the argument boundary once (the walls rigid)."""
        return ChamberSI(V_0=float(arg(self.dead_volume, "dead_volume", "V_0")),
                         A_max=float(arg(self.port_area, "port_area", "A_max", low=0.0, low_inclusive=True)),
                         K_c=math.inf, **shared_si(**{k: getattr(self, k) for k in SHARED_SI_KEYS}))

    def gaps(self) -> dict[str, Gap]:
        """The piston's seal (chamber to chamber) and the gland (chamber to exhaust)."""
        width = float(arg(self.seal_width, "seal_width", "L_l"))
        length = float(arg(self.seal_length, "seal_length", "L_l"))
        return {"piston": Gap(width, float(arg(self.clearance, "clearance", "c_r", low=0.0, low_inclusive=True)),
                              length, 0.0, self.gap_law),
                "gland": Gap(width, float(arg(self.gland_clearance, "gland_clearance", "c_r", low=0.0,
                                              low_inclusive=True)), length, 0.0, self.gap_law)}

    def gap_drags_si(self, omega: float) -> dict[str, float]:
        """The piston's drag flow, from A to B against its motion: -(W_g c_r / 2) U_w with U_w = omega dz/dtheta,
        per unit of dz/dtheta."""
        g = self.gaps()["piston"]
        return {"piston": -g.width * g.clearance / 2 * omega}
