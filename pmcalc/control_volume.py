"""The control-volume model of the axial motor (paper sec. 5, eqs. 16-25): chambers, rotary valves, water.

Each module's double-acting piston has two chambers, A (extension: it grows while the cam
rises) and B (retraction), of volumes V_A = V_0 + A_p z and V_B = V_0 + A_p (S - z) with the
cam law of chapter 3. Rotary valves keyed to the rotor connect A to the supply and B to the
exhaust on the rise, and the other way round on the return, through ports whose open area is
a smooth function of the rotor angle (largest area, opening ramp, timing advance, overlap or
underlap at the switch). The flow through each port is eq. (25), signed and regularised
(:func:`pmcalc.equations.control_volume.smooth_orifice`); laminar leakage flows past the
unsealed piston from one chamber to the other and along the rotor glands to the exhaust.
Each chamber's pressure obeys eq. (24), integrated in rotor angle at a constant rotor speed
with an implicit, error-controlled integrator (Radau) and the exact Jacobian from sympy.

The water's density, bulk modulus and viscosity come from IAPWS (:mod:`pmcalc.fluid`), once
per operating point, at the mean of supply and exhaust pressure: the **isentropic** bulk
modulus rho w^2, since a chamber is compressed in milliseconds, faster than heat can flow.

Identical modules on one rotor at constant speed, phased by beta / modules and fed from the
same supply and exhaust, are phase-shifted copies of one module: the model solves one module
and shifts it. The periodic steady state is reached by integrating period after period until
the chamber pressures at the period's start change by less than ``periodic_tol`` of the
differential pressure; means are integrals over the dense solution (composite Gauss-Legendre
quadrature with breakpoints at the valve edges and the dwells), never sample means.

The mechanics are those of chapter 3: the piston force of eq. (11) with the chamber pressures
(p_1 = P_A, p_2 = P_B) and the piston's inertia, through the harmonic drive with friction
(eqs. 12-15) to the rotor.
"""

from __future__ import annotations

import math
import sys
import time
from concurrent.futures import Executor
from dataclasses import dataclass, fields, replace
from functools import cache

import numpy as np
import pint
import sympy as sp
from scipy.integrate import Radau, solve_ivp
from scipy.linalg import lu_factor, lu_solve
from scipy.sparse import issparse

from . import forces
from .axial_module import AxialModule
from .axial_module import design as axial_design
from .core.data import Parameter, load_parameters
from .core.quantities import arg, count, number, result, speed
from .core.symbols import sym
from .core.units import Q_, sigfig
from .equations import control_volume as cv
from .equations import get
from .fluid import water_si
from .kinematics import cam

__all__ = ["INTEGRATOR", "MotorModel", "Run", "SmallRadau", "SolverError", "StudyRow", "convergence", "design",
           "instantaneous_si", "operating_map", "recommended_valves", "valve_study"]

GAUSS = np.polynomial.legendre.leggauss(8)
_MATH: dict = {}  # the right-hand side and Jacobian lambdified with the math module (one angle per call)


class SolverError(RuntimeError):
    """The integration failed or did not reach a periodic steady state."""


@cache
def design() -> dict[str, Parameter]:
    """The chapter's design data, ``data/control_volume.toml`` (cached)."""
    return load_parameters("control_volume.toml")


# --- the right-hand side and its Jacobian, from sympy ---------------------------------------------------

@cache
def _rhs_functions():
    """dP_A/dtheta and dP_B/dtheta (eq. 24 with eq. 25 and the leakage), and their Jacobian, lambdified.

    Arguments: P_A, P_B, then the angle-dependent inputs (V_A, V_B, dV_A, dV_B, a_sA, a_eA, a_sB, a_eB),
    then the operating point (P_s, P_e, omega, beta_f, rho, C_d, p_cr, G_ab, G_g).
    """
    P_A, P_B = sp.symbols("P_A P_B", real=True)
    V_A, V_B, dV_A, dV_B = sp.symbols("V_A V_B dV_A dV_B", real=True)
    a_sA, a_eA, a_sB, a_eB = sp.symbols("a_sA a_eA a_sB a_eB", nonnegative=True)
    P_s, P_e, omega, beta, rho, C_d, p_cr, G_ab, G_g = sp.symbols(
        "P_s P_e omega beta rho C_d p_cr G_ab G_g", positive=True)
    orifice = cv.smooth_orifice()

    def port(area, p_boundary, p_chamber):
        return orifice.rhs.subs({sym("C_d"): C_d, sym("A_0"): area, sym("rho"): rho, sym("p_cr"): p_cr,
                                 sym("P_b"): p_boundary, sym("P"): p_chamber})

    eq24 = get(24).coherent.rhs
    q_A = port(a_sA, P_s, P_A) + port(a_eA, P_e, P_A) - G_ab * (P_A - P_B) - G_g * (P_A - P_e)
    q_B = port(a_sB, P_s, P_B) + port(a_eB, P_e, P_B) - G_ab * (P_B - P_A) - G_g * (P_B - P_e)
    rates = [eq24.subs({sym("beta_f"): beta, sym("V"): V, sym("Q"): q, sym("omega"): omega,
                        sym("dV_dtheta"): dV}) for V, q, dV in ((V_A, q_A, dV_A), (V_B, q_B, dV_B))]
    jac = sp.Matrix(rates).jacobian([P_A, P_B])
    args = [P_A, P_B, V_A, V_B, dV_A, dV_B, a_sA, a_eA, a_sB, a_eB, P_s, P_e, omega, beta, rho, C_d, p_cr, G_ab,
            G_g]
    f = sp.lambdify(args, rates, "numpy", cse=True)
    j = sp.lambdify(args, jac, "numpy", cse=True)
    _MATH.update(f=sp.lambdify(args, rates, "math", cse=True), j=sp.lambdify(args, jac.tolist(), "math", cse=True))
    flows = sp.lambdify([P_A, P_B, a_sA, a_eA, a_sB, a_eB, P_s, P_e, rho, C_d, p_cr],
                        [port(a_sA, P_s, P_A), port(a_eA, P_e, P_A), port(a_sB, P_s, P_B), port(a_eB, P_e, P_B)],
                        "numpy", cse=True)
    return f, j, flows


def _window(phi, start, end, ramp, period):
    """A port's opening (0..1) on [start, end] of a periodic angle: shut outside, opening over ``ramp`` after
    ``start`` and closing over ``ramp`` before ``end`` by the C1 smoothstep x^2 (3 - 2x), so that a port
    opening where another closes does not leak between them (zero lap means zero overlap)."""
    phi = np.asarray(phi, dtype=float)
    out = np.zeros_like(phi)
    ramp = min(ramp, 0.5 * (end - start))
    for k in (-1.0, 0.0, 1.0):
        p = phi + k * period
        up = np.clip((p - start) / ramp, 0.0, 1.0)
        down = np.clip((end - p) / ramp, 0.0, 1.0)
        out = out + np.minimum(up * up * (3 - 2 * up), down * down * (3 - 2 * down))
    return np.clip(out, 0.0, 1.0)


def _smoothstep(x: float) -> float:
    x = 0.0 if x < 0.0 else (1.0 if x > 1.0 else x)
    return x * x * (3 - 2 * x)


def _window_scalar(phi: float, start: float, end: float, ramp: float, period: float) -> float:
    """:func:`_window` for one angle, in plain Python (the solver's right-hand side calls it per step).
    A shifted angle outside (start, end) adds exactly nothing, so only those inside are evaluated."""
    ramp = min(ramp, 0.5 * (end - start))
    total = 0.0
    for p in (phi - period, phi, phi + period):
        if start < p < end:
            total += min(_smoothstep((p - start) / ramp), _smoothstep((end - p) / ramp))
    return min(total, 1.0)


class SmallRadau(Radau):
    """scipy's Radau IIA (order 5, error-controlled, dense output) for a system of two states, its linear
    algebra done on the explicit 2 x 2 inverse instead of scipy.linalg's LU.

    The method, its error control and its step-size rule are scipy's; only how the real and the complex
    2 x 2 Newton systems of each step are solved changes (the explicit inverse: the same solutions to
    rounding, so the steps taken can differ in the last digits, a step or two in a thousand). For a system
    this small the LU helpers' per-call checks cost more than the algebra: about a third of the solve. A
    singular (or non-finite) iteration matrix falls back to the LU.
    ``benchmarks/bench_control_volume.py`` compares it with plain ``method="Radau"``.
    """

    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        if self.n != 2 or issparse(self.J):
            return

        def lu(A):
            self.nlu += 1
            a, b, c, d = A[0, 0], A[0, 1], A[1, 0], A[1, 1]
            det = a * d - b * c
            if det == 0 or not np.isfinite(det):
                return None, lu_factor(A)
            return np.array([[d, -b], [-c, a]]) / det, None

        def solve_lu(LU, rhs):
            inverse, factors = LU
            return inverse.dot(rhs) if factors is None else lu_solve(factors, rhs)

        self.lu, self.solve_lu = lu, solve_lu


#: The fraction of a half-period integrated from (P_s, P_e) to find a cold start (see MotorModel._periodic).
COLD_START_TAIL = 0.25

#: The integrator of the periodic solve (an ``OdeSolver`` class for ``solve_ivp``). scipy's ``Radau`` gives
#: the same solution, slower; the benchmark swaps it in to measure that.
INTEGRATOR = SmallRadau


# --- the model ----------------------------------------------------------------------------------------------

@dataclass(frozen=True)
class MotorModel:
    """A motor of ``modules`` identical axial modules with rotary valves, in water.

    Fields are the design values of ``data/axial_module.toml`` (the module) and
    ``data/control_volume.toml`` (valves, clearances, water); build with :meth:`from_data`.
    """

    module: AxialModule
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
    #: The bulk modulus of eq. (19): "isentropic" (rho w^2, the design: a chamber is compressed in
    #: milliseconds, too fast for heat to leave it) or "isothermal" (1/kappa_T, a slow compression), to
    #: measure what the choice changes.
    compression: str = "isentropic"

    def __post_init__(self):
        set_ = object.__setattr__
        if self.compression not in ("isentropic", "isothermal"):
            raise ValueError(f"compression = {self.compression!r} is not one of 'isentropic' (the design) "
                             "and 'isothermal'")
        set_(self, "modules", count(self.modules, "modules"))
        bore = float(arg(self.liner_bore, "liner_bore", "d_l"))
        area_bore = math.pi / 4 * bore**2
        si = {
            "V_0": float(arg(self.dead_volume, "dead_volume", "V_0")),
            "c_r": float(arg(self.clearance, "clearance", "c_r")),
            "L_p": float(arg(self.piston_length, "piston_length", "L_l")),
            "L_g": float(arg(self.gland_length, "gland_length", "L_l")),
            "d_l": bore, "d_r": float(arg(self.rotor_diameter, "rotor_diameter", "d_r", high=bore)),
            # A port larger than the bore it feeds is not a port; zero shuts it (the closed-chamber check).
            "A_max": float(arg(self.port_area, "port_area", "A_max", low=0.0, low_inclusive=True,
                               high=area_bore, high_inclusive=True)),
            "theta_r": float(arg(self.port_ramp, "port_ramp", "theta_r")),
            "theta_a": float(arg(self.valve_advance, "valve_advance", "theta_a")),
            "theta_o": float(arg(self.valve_overlap, "valve_overlap", "theta_o")),
            "C_d": float(number(self.discharge_coefficient, "discharge_coefficient", "C_d", high=1.0,
                                high_inclusive=True)),
            "p_cr": float(arg(self.orifice_transition, "orifice_transition", "p_cr")),
            # The liquid range of the water properties (pmcalc.fluid): 0 C to 370 C.
            "T_f": float(arg(self.temperature, "temperature", "T_f", low=273.15, low_inclusive=True, high=643.15,
                             high_inclusive=True)),
        }
        beta = math.pi / self.module.cam.harmonics
        if si["theta_r"] > (beta + si["theta_o"]) / 2:
            raise ValueError(f"port_ramp = {sigfig(math.degrees(si['theta_r']))} deg is outside the valid range "
                             f"(0, {sigfig(math.degrees((beta + si['theta_o']) / 2))}] deg: a port must open fully "
                             "before it closes again (half its open window)")
        for name, key in (("valve_advance", "theta_a"), ("valve_overlap", "theta_o")):
            if abs(si[key]) >= beta / 2:
                raise ValueError(f"{name} = {sigfig(math.degrees(si[key]))} deg is outside the valid range "
                                 f"(-{sigfig(math.degrees(beta / 2))}, {sigfig(math.degrees(beta / 2))}) deg: half a "
                                 "stroke either way")
        set_(self, "parameters_si", si)

    @classmethod
    def from_data(cls, modules=None, **overrides) -> MotorModel:
        """The motor of the data files; keywords override design values by name (module geometry included:
        ``harmonics``, ``stroke``, ``cam_radius``, ``law``, ``friction``, ``piston_mass``, ... and
        ``port_area``, ``port_ramp``, ``valve_advance``, ``valve_overlap``, ``dead_volume``, ``clearance``,
        ``temperature``)."""
        a = {k: p.value for k, p in axial_design().items()}
        c = {k: p.value for k, p in design().items()}
        own = {f.name for f in fields(cls)} - {"module", "modules"}
        module_keys = {"law", "stroke", "cam_radius", "harmonics", "liner_bore", "rotor_diameter", "piston_mass",
                       "friction"}
        unknown = set(overrides) - own - module_keys
        if unknown:
            raise TypeError(f"no design value {sorted(unknown)}; known: {sorted(own | module_keys)}")
        a.update({k: v for k, v in overrides.items() if k in module_keys})
        c.update({k: v for k, v in overrides.items() if k in own})
        module = AxialModule.from_geometry(cam(a["law"], a["stroke"], a["cam_radius"], a["harmonics"]),
                                           a["liner_bore"], a["rotor_diameter"], a["piston_mass"], a["friction"])
        n = c["modules"] if modules is None else modules
        return cls(module=module, modules=count(n, "modules"),
                   dead_volume=c["dead_volume"], clearance=c["clearance"], piston_length=c["piston_length"],
                   gland_length=c["gland_length"], liner_bore=a["liner_bore"], rotor_diameter=a["rotor_diameter"],
                   port_area=c["port_area"], port_ramp=c["port_ramp"], valve_advance=c["valve_advance"],
                   valve_overlap=c["valve_overlap"],
                   discharge_coefficient=float(number(c["discharge_coefficient"], "discharge_coefficient", "C_d")),
                   orifice_transition=c["orifice_transition"], temperature=c["temperature"],
                   compression=c.get("compression", "isentropic"))

    def with_(self, **changes) -> MotorModel:
        """A copy with some fields changed."""
        return replace(self, **changes)

    @property
    def displacement(self):
        """D = 2 m A_p S per module times the modules (in**3/rev)."""
        return self.module.displacement * self.modules

    # -- angle-dependent inputs (SI) ------------------------------------------------------------------------
    def period_si(self) -> float:
        """One rise-return period of a module, 2 beta (rad)."""
        return 2 * math.pi / self.module.cam.harmonics

    def volumes_si(self, th):
        """V_A, V_B (m**3) and dV_A/dtheta, dV_B/dtheta (m**3/rad) at rotor angles th."""
        c, A = self.module.cam, self.module.piston_area_si
        z, v = c.displacement_si(th), c.velocity_si(th)
        V0 = self.parameters_si["V_0"]
        return V0 + A * z, V0 + A * (c.stroke_si - z), A * v, -A * v

    def port_areas_si(self, th):
        """Open areas (m**2) of the ports supply-A, exhaust-A, supply-B, exhaust-B at rotor angles th."""
        si = self.parameters_si
        period = self.period_si()
        beta = period / 2
        phi = np.mod(np.asarray(th, dtype=float), period)
        ramp, half_lap = si["theta_r"], si["theta_o"] / 2
        # The switches are at the dwells less the advance; with overlap each port opens half the lap before
        # the switch and closes half the lap after it (negative: underlap, both shut around the switch).
        rise = _window(phi, -si["theta_a"] - half_lap, beta - si["theta_a"] + half_lap, ramp, period)
        ret = _window(phi, beta - si["theta_a"] - half_lap, period - si["theta_a"] + half_lap, ramp, period)
        a = si["A_max"]
        return a * rise, a * ret, a * ret, a * rise

    def edges_si(self) -> np.ndarray:
        """The valve edges and the dwells in one period (rad): the quadrature's breakpoints."""
        si = self.parameters_si
        period = self.period_si()
        beta = period / 2
        pts = [0.0, beta, period]
        ramp = si["theta_r"]
        for centre in (0.0, beta):
            for edge in (-si["theta_a"] - si["theta_o"] / 2, -si["theta_a"] + si["theta_o"] / 2):
                for shift in (0.0, ramp, -ramp):
                    pts.append(np.mod(centre + edge + shift, period))
        return np.unique(np.clip(pts, 0.0, period))

    # -- the operating point ------------------------------------------------------------------------------------
    def operating_point_si(self, omega: float, P_s: float, P_e: float) -> dict:
        """Water at the mean pressure, the leakage conductances, and the pressures (SI floats)."""
        si = self.parameters_si
        for name, p in (("exhaust_pressure", P_e), ("supply_pressure", P_s)):
            try:
                water_si(si["T_f"], p)
            except ValueError as exc:
                raise ValueError(f"{name} = {sigfig(Q_(p, 'Pa').to('psi').m)} psi: {exc}") from None
        w = water_si(si["T_f"], 0.5 * (P_s + P_e))
        c, mu = si["c_r"], w.viscosity
        # Laminar annular leakage: pi d c^3 / (12 mu L) per unit pressure difference.
        G_ab = math.pi * (si["d_l"] + si["d_r"]) * c**3 / (12 * mu * si["L_p"])
        G_g = math.pi * si["d_r"] * c**3 / (12 * mu * si["L_g"])
        beta = w.bulk_modulus if self.compression == "isentropic" else w.isothermal_bulk_modulus
        return dict(P_s=P_s, P_e=P_e, omega=omega, beta=beta, rho=w.density, C_d=si["C_d"],
                    p_cr=si["p_cr"], G_ab=G_ab, G_g=G_g, vapour_pressure=w.vapour_pressure)

    def system_si(self, op: dict):
        """The right-hand side and Jacobian of eq. (24) for both chambers as fast scalar functions
        ``(theta, P) -> dP/dtheta`` and ``(theta, P) -> J``, the operating point ``op`` bound in."""
        _rhs_functions()
        f, j = _MATH["f"], _MATH["j"]
        kin = self.module.cam.scalar_si()
        A, S = self.module.piston_area_si, self.module.cam.stroke_si
        si = self.parameters_si
        V0, amax, ramp, lap, adv = si["V_0"], si["A_max"], si["theta_r"], si["theta_o"] / 2, si["theta_a"]
        period = self.period_si()
        beta = period / 2
        rest = _op_args(op)

        # The two windows' edges, bound once (the right-hand side is called some 3000 times a solve).
        rise_edges = (-adv - lap, beta - adv + lap, min(ramp, 0.5 * (beta + 2 * lap)), period)
        ret_edges = (beta - adv - lap, period - adv + lap, min(ramp, 0.5 * (beta + 2 * lap)), period)

        def inputs(th):
            z, v = kin(th)
            phi = th % period
            rise = amax * _window_scalar(phi, *rise_edges)
            ret = amax * _window_scalar(phi, *ret_edges)
            Av = A * v
            return V0 + A * z, V0 + A * (S - z), Av, -Av, rise, ret, ret, rise

        def rhs(th, P):
            P_A, P_B = P
            return f(P_A, P_B, *inputs(th), *rest)

        def jac(th, P):
            P_A, P_B = P
            return j(P_A, P_B, *inputs(th), *rest)

        return rhs, jac

    def rhs_si(self, th, P, op: dict):
        """dP/dtheta of both chambers (Pa/rad) at rotor angle th, chamber pressures P = (P_A, P_B)."""
        f, _, _ = _rhs_functions()
        return np.array(f(P[0], P[1], *self.volumes_si(th), *self.port_areas_si(th), *_op_args(op)), dtype=float)

    def jacobian_si(self, th, P, op: dict):
        """The exact Jacobian of :meth:`rhs_si` with respect to (P_A, P_B), from sympy."""
        _, j, _ = _rhs_functions()
        return np.array(j(P[0], P[1], *self.volumes_si(th), *self.port_areas_si(th), *_op_args(op)), dtype=float)

    # -- the solve ---------------------------------------------------------------------------------------------------
    def simulate(self, rotary_speed, supply_pressure, exhaust_pressure, *, rtol: float = 1e-6,
                 periodic_tol: float = 1e-6, max_periods: int = 30, panels: int = 240, start=None,
                 points: int = 3601) -> Run:
        """The periodic steady state at a constant rotor speed between a supply and an exhaust (absolute).

        ``points`` is the number of angles of the returned arrays over a revolution (the means do not depend
        on it: they are quadratures). ``start`` (a previous :class:`Run` of a nearby operating point)
        warm-starts the periods from its chamber pressures at theta = 0; the periodicity is verified all
        the same (a half-period whose swapped end state equals its start to ``periodic_tol``), so a warm
        start can finish in one half-period. Without it, the start is found by integrating the last quarter
        of a half-period from the quasi-steady port pressures (``COLD_START_TAIL``), which for open ports
        lands on the periodic state to the tolerance: then one verified half-period follows.

        Raises SolverError when the integrator fails or the cycle-to-cycle change of the chamber
        pressures does not fall below ``periodic_tol`` of the differential pressure in ``max_periods``.
        """
        for name, value, ok in (("rtol", rtol, 0 < rtol < 0.1), ("periodic_tol", periodic_tol, 0 < periodic_tol < 1),
                                ("max_periods", max_periods, isinstance(max_periods, int) and max_periods >= 1),
                                ("panels", panels, isinstance(panels, int) and panels >= 2),
                                ("points", points, isinstance(points, int) and points >= 3)):
            if not ok:
                raise ValueError(f"{name} = {value!r} is outside the valid range (rtol and periodic_tol in (0, 0.1) "
                                 "and (0, 1); max_periods >= 1, panels >= 2 and points >= 3 integers)")
        if start is not None and not isinstance(start, Run):
            raise TypeError(f"start = {start!r} must be a previous Run or None")
        omega = float(speed(rotary_speed))
        if omega <= 0:
            raise ValueError(f"rotary_speed = {sigfig(Q_(omega, 'rad/s').to('rpm').m)} rpm is outside the valid "
                             "range (0, inf) rpm: the model runs at a constant, positive speed")
        P_e = float(arg(exhaust_pressure, "exhaust_pressure", "P_e"))
        P_s = float(arg(supply_pressure, "supply_pressure", "P_s", low=P_e))
        op = self.operating_point_si(omega, P_s, P_e)
        t0 = time.perf_counter()
        y0 = None if start is None else np.asarray(start.start_state_si, dtype=float)
        sol, periods, change = self._periodic(op, rtol, periodic_tol, max_periods, y0)
        run = _evaluate(self, op, sol, panels, points)
        return replace(run, periods=periods, cycle_change=change, converged=True,
                       solve_seconds=time.perf_counter() - t0, start_state_si=tuple(sol.sol(np.array([0.0]))[:, 0]))

    def _quasi_steady_si(self, op, th: float) -> np.ndarray:
        """Chamber pressures (Pa) at angle th of the rise if each chamber passed its volume rate through its open
        port by eq. (25) alone (no compressibility, no leakage): A below the supply, B above the exhaust. A
        start close to the cycle's own, so the integration from it has no start-up transient to resolve."""
        _, _, dV_A, dV_B = self.volumes_si(th)
        a_sA, _, _, a_eB = self.port_areas_si(th)
        rho, C_d, omega = op["rho"], op["C_d"], op["omega"]
        if a_sA <= 0 or a_eB <= 0:  # a port shut: no quasi-steady flow through it; start from the manifolds
            return np.array([op["P_s"], op["P_e"]])
        drop_A = 0.5 * rho * (dV_A * omega / (C_d * a_sA)) ** 2
        drop_B = 0.5 * rho * (dV_B * omega / (C_d * a_eB)) ** 2
        dp = op["P_s"] - op["P_e"]
        return np.array([op["P_s"] - min(drop_A, dp), op["P_e"] + min(drop_B, dp)])

    def _periodic(self, op, rtol, periodic_tol, max_periods, y0=None):
        """Integrate half-periods until the state repeats. The return stroke mirrors the rise (the cam law, the
        valves, the leakage are symmetric), so chamber A on the return is chamber B on the rise: the state after
        half a period, its chambers swapped, is the next start; periodic when it equals the current start."""
        beta = self.period_si() / 2
        dp = op["P_s"] - op["P_e"]
        atol = 1e-9 * dp
        warm = y0 is not None
        rhs, jac = self.system_si(op)
        if warm:
            y = np.clip(y0, 1.0, op["P_s"] + 10 * dp)
        else:
            # Cold start. Through the stroke the valves hold chamber A at the supply and B at the exhaust, and
            # the open ports wipe out the chambers' memory within a few degrees; so only the last quarter of a
            # half-period is integrated, from the quasi-steady pressures there, to find the state at the dwell.
            # The loop verifies it like any start: when it is periodic to the tolerance, one half-period does
            # instead of two. (With the ports shut late in the stroke, an underlap, it may not be, and the loop
            # goes on as from any start.)
            th0 = (1 - COLD_START_TAIL) * beta
            warm_up = solve_ivp(rhs, (th0, beta), self._quasi_steady_si(op, th0),
                                method=INTEGRATOR, jac=jac, rtol=rtol, atol=atol)
            y = warm_up.y[::-1, -1] if warm_up.success else np.array([op["P_s"], op["P_e"]])
        change = math.inf
        for k in range(1, 2 * max_periods + 1):
            sol = solve_ivp(rhs, (0.0, beta), y, method=INTEGRATOR, jac=jac, rtol=rtol, atol=atol, dense_output=True)
            if not sol.success:
                raise SolverError(f"the chamber pressures could not be integrated ({sol.message}); check "
                                  "port_area, dead_volume and the pressures")
            end = sol.y[::-1, -1]  # swapped: the start of the next half-period
            change = float(np.max(np.abs(end - y)) / dp)
            y = end
            if change < periodic_tol:
                return _FullPeriod(sol.sol, beta), (k + 1) // 2, change
        raise SolverError(f"no periodic steady state after {max_periods} periods: the chamber pressures still "
                          f"changed by {sigfig(change, 3)} of the differential pressure over the last half "
                          f"(tolerance {periodic_tol}); check port_area, valve timing and rtol")


class _FullPeriod:
    """The periodic solution over a whole period from its first half: on the return the chambers swap."""

    def __init__(self, half, beta):
        self.half, self.beta = half, beta

    def sol(self, th):
        th = np.asarray(th, dtype=float)
        first = th < self.beta
        a = self.half(np.where(first, th, th - self.beta))
        return np.where(first, a, a[::-1])

    @property
    def y(self):
        return self.half(np.array([0.0, self.beta]))


def _op_args(op):
    return (op["P_s"], op["P_e"], op["omega"], op["beta"], op["rho"], op["C_d"], op["p_cr"], op["G_ab"], op["G_g"])


# --- the result ------------------------------------------------------------------------------------------------

@dataclass(frozen=True)
class Run:
    """One solved operating point (quantities; angle-resolved arrays over one revolution of the motor)."""

    theta: pint.Quantity
    chamber_pressure: pint.Quantity  # rows: chamber A and B of module 1, of module 2, ...
    supply_flow: pint.Quantity
    torque: pint.Quantity
    module_force: pint.Quantity  # F_A of each module (modules, angles)
    mean_torque: pint.Quantity
    mean_supply_flow: pint.Quantity
    hydraulic_power: pint.Quantity
    shaft_power: pint.Quantity
    losses: dict
    compression: pint.Quantity
    min_pressure: pint.Quantity
    max_pressure: pint.Quantity
    vapour_pressure: pint.Quantity
    ideal_flow: pint.Quantity
    ideal_torque: pint.Quantity
    periods: int = 0
    cycle_change: float = math.nan
    converged: bool = False
    solve_seconds: float = math.nan
    start_state_si: tuple = ()  # the chamber pressures (Pa) at theta = 0 of the periodic state: a warm start
    mean_exhaust_flow: pint.Quantity = Q_(math.nan, "gpm")
    mean_compressibility_flow: pint.Quantity = Q_(math.nan, "gpm")

    @property
    def cavitation(self) -> bool:
        """True where a chamber pressure fell below the vapour pressure during the cycle (flagged, not clipped)."""
        return bool(self.min_pressure < self.vapour_pressure)

    @property
    def ripple(self) -> float:
        """(max - min) / mean of the rotor torque over the revolution."""
        t = self.torque.to("ft*lbf").m
        return float((t.max() - t.min()) / t.mean())

    @property
    def volumetric_efficiency(self) -> float:
        return float(self.ideal_flow / self.mean_supply_flow)

    @property
    def mechanical_efficiency(self) -> float:
        return float(self.mean_torque / self.ideal_torque)

    @property
    def efficiency(self) -> float:
        return float(self.shaft_power / self.hydraulic_power)

    @property
    def energy_balance(self) -> float:
        """(hydraulic in - shaft - losses - compression) / hydraulic in: zero to the quadrature's accuracy."""
        rest = self.hydraulic_power - self.shaft_power - sum(self.losses.values()) - self.compression
        return float(rest / self.hydraulic_power)


def _evaluate(model: MotorModel, op: dict, sol, panels: int, points: int | None = None) -> Run:
    """Means by composite Gauss-Legendre quadrature over the dense solution; arrays for the figures."""
    period = model.period_si()
    edges = model.edges_si()
    # Panels between breakpoints: many, so the quadrature resolves the port transients.
    nodes, weights = [], []
    x, wq = GAUSS
    for a, b in zip(edges[:-1], edges[1:], strict=True):
        n = max(2, int(math.ceil(panels * (b - a) / period)))
        cuts = np.linspace(a, b, n + 1)
        for lo, hi in zip(cuts[:-1], cuts[1:], strict=True):
            nodes.append(0.5 * (hi - lo) * x + 0.5 * (hi + lo))
            weights.append(0.5 * (hi - lo) * wq)
    th = np.concatenate(nodes)
    wts = np.concatenate(weights) / period  # a mean over the period
    terms = instantaneous_si(model, op, sol, th)
    mean = {k: float(np.sum(wts * v)) for k, v in terms.items()}
    omega, m = op["omega"], model.modules
    # Arrays over one motor revolution for the figures: uniform grid, the modules phase-shifted.
    grid = np.linspace(0.0, 2 * math.pi, 3601 if points is None else points)
    phases = np.arange(m) * (period / 2) / m
    per_module = [instantaneous_si(model, op, sol, np.mod(grid - p, period)) for p in phases]
    torque = sum(t["torque"] for t in per_module)
    flow = sum(t["supply_flow"] for t in per_module)
    pressures = np.concatenate([np.vstack([t["P_A"], t["P_B"]]) for t in per_module])
    dp = op["P_s"] - op["P_e"]
    D = model.module.displacement_si  # m**3/rev per module
    losses = {name: result(m * mean[name], "P_h") for name in ("throttling", "leakage", "friction")}
    return Run(
        theta=Q_(np.degrees(grid), "deg"), chamber_pressure=result(pressures, "P"),
        supply_flow=result(flow, "Q"), torque=result(torque, "T_r"), module_force=result(
            np.vstack([t["force"] for t in per_module]), "F_A"),
        mean_torque=result(m * mean["torque"], "T_bar"), mean_supply_flow=result(m * mean["supply_flow"], "Q"),
        hydraulic_power=result(m * mean["hydraulic"], "P_h"), shaft_power=result(m * mean["torque"] * omega, "P_m"),
        losses=losses, compression=result(m * mean["compression"], "P_h"),
        min_pressure=result(min(terms["P_A"].min(), terms["P_B"].min()), "P"),
        max_pressure=result(max(terms["P_A"].max(), terms["P_B"].max()), "P"),
        vapour_pressure=result(op["vapour_pressure"], "p_v"),
        ideal_flow=result(m * D * omega / (2 * math.pi), "Q"),
        ideal_torque=result(m * dp * D / (2 * math.pi), "T_bar"),
        mean_exhaust_flow=result(m * mean["exhaust_flow"], "Q"),
        mean_compressibility_flow=result(m * mean["compressibility_flow"], "Q"),
    )


def instantaneous_si(model: MotorModel, op: dict, sol, th) -> dict:
    """The instantaneous flows, powers and torque of one module at angles th (within one period), from a dense
    solution ``sol`` (``sol.sol(th)`` gives the two chamber pressures): the integrands of the means (SI floats)."""
    P_A, P_B = sol.sol(th)
    _, _, flows = _rhs_functions()
    a_sA, a_eA, a_sB, a_eB = model.port_areas_si(th)
    q_sA, q_eA, q_sB, q_eB = (np.asarray(q, dtype=float) for q in flows(
        P_A, P_B, a_sA, a_eA, a_sB, a_eB, op["P_s"], op["P_e"], op["rho"], op["C_d"], op["p_cr"]))
    P_s, P_e, omega = op["P_s"], op["P_e"], op["omega"]
    _, _, dV_A, dV_B = model.volumes_si(th)
    mod = model.module
    zdd = mod.cam.acceleration_si(th) * omega**2
    force = forces.piston_reaction_si(mod.piston_area_si, P_A, P_B, mod.piston_mass_si, zdd)
    phi = mod.cam.pressure_angle_si(th)
    torque = forces.torque_si(force, phi, mod.cam.radius_si, mod.friction)
    ideal_torque = forces.torque_si(force, phi, mod.cam.radius_si, 0.0)
    leak_ab = op["G_ab"] * (P_A - P_B)
    leak_gA, leak_gB = op["G_g"] * (P_A - P_e), op["G_g"] * (P_B - P_e)
    supply = q_sA + q_sB  # volume flow in from the supply (per module)
    # Powers per module (W). The hydraulic input is dp Q_s, the supply flow across the motor's differential
    # pressure (the convention of a PDM's rating and of chapter 2), which does not depend on the absolute level.
    exhaust_out = -(q_eA + q_eB) + leak_gA + leak_gB
    hydraulic = (P_s - P_e) * supply
    throttling = ((P_s - P_A) * q_sA + (P_e - P_A) * q_eA + (P_s - P_B) * q_sB + (P_e - P_B) * q_eB)
    leakage = (P_A - P_B) * leak_ab + (P_A - P_e) * leak_gA + (P_B - P_e) * leak_gB
    friction = (ideal_torque - torque) * omega
    # Energy stored by compressing the chambers' water, P V/beta dP/dt (returned over a cycle up to O(dp/beta)),
    # and the piston's kinetic energy (zero net over a cycle): what closes the balance exactly.
    # Over a periodic cycle the mean of P V/beta dP/dt equals that of -P^2/(2 beta) dV/dt (by parts): computed
    # from the pressures and volumes alone, so the energy balance also checks the solution, not only algebra.
    compression = -(P_A**2 * dV_A + P_B**2 * dV_B) * omega / (2 * op["beta"])
    kinetic = mod.piston_mass_si * zdd * mod.cam.velocity_si(th) * omega  # d(m zdot^2/2)/dt, zero over a cycle
    # What the chambers' water takes up by compression, V/beta dP/dt, in its cycle mean -P/beta dV/dt (by parts).
    compressibility = -(P_A * dV_A + P_B * dV_B) * omega / op["beta"]
    # With the input dp Q_s, the exhaust's share of the compressed water, P_e (Q_s - Q_e), joins the compression
    # term: together an O(dp/beta) remainder of the input, of either sign.
    compression = compression - P_e * compressibility
    return dict(P_A=P_A, P_B=P_B, supply_flow=supply, force=force, torque=torque, hydraulic=hydraulic,
                throttling=throttling, leakage=leakage, friction=friction, compression=compression + kinetic,
                exhaust_flow=exhaust_out, compressibility_flow=compressibility)


def _solve_column(args):
    """One supply pressure at every speed (a column of the map)."""
    model, speeds, ps, pe, rtol = args
    out = []
    for n in speeds:
        # Each point from a cold start: its quarter-period warm-up costs less than a whole half-period from
        # the last point's state, and lands as close to the periodic state.
        run = model.simulate(Q_(n, "rpm"), Q_(ps, "psi"), Q_(pe, "psi"), rtol=rtol,
                             periodic_tol=max(1e-6, 10 * rtol), points=61)
        out.append((run.mean_torque.to("ft*lbf").m, run.mean_supply_flow.to("gpm").m, run.efficiency,
                    run.min_pressure.to("psi").m, run.volumetric_efficiency, run.mechanical_efficiency))
    return out


def operating_map(model: MotorModel, rotary_speeds, supply_pressures, exhaust_pressure,
                  executor: Executor | None = None, progress: bool | None = None, rtol: float = 1e-5):
    """Solve a grid of operating points (speed x supply pressure); ``executor`` is any
    ``concurrent.futures.Executor`` (a process pool, or a Dask cluster's ``get_executor()``).

    Returns a dict of arrays (shape speeds x pressures): mean torque (ft*lbf), mean supply flow (gpm), the
    overall, volumetric and mechanical efficiencies, the least chamber pressure (psi); and the grid.
    ``progress`` shows a text progress line: by default when the output is a terminal (an interactive sweep),
    never in the book build or a test; ``progress=True`` asks for it in a notebook. The solver
    tolerance is ``rtol``, the periodicity's ``max(1e-6, 10 rtol)``. The default 1e-5 keeps the means within
    about 1e-4 of single solves at rtol 1e-7 for the design and for the chapter's large-port valves (a test
    checks 2e-4 for both); 1e-4 is faster but lets the mean flow of the large-port valves drift by 0.2 %.
    """
    given = rotary_speeds if isinstance(rotary_speeds, pint.Quantity) else Q_(np.asarray(rotary_speeds, float), "rpm")
    speeds = np.atleast_1d(np.asarray(speed(given)) * 60 / (2 * math.pi))  # rpm
    pe = float(Q_(arg(exhaust_pressure, "exhaust_pressure", "P_e"), "Pa").to("psi").m)
    pressures = np.atleast_1d(Q_(arg(supply_pressures, "supply_pressures", "P_s"), "Pa").to("psi").m)
    # A job is a column (one supply pressure, every speed): few enough jobs that sending them costs little.
    if speeds.size == 0 or pressures.size == 0:
        raise ValueError(f"rotary_speeds ({speeds.size}) and supply_pressures ({pressures.size}) must not be empty")
    jobs = [(model, [float(n) for n in speeds], float(p), pe, rtol) for p in pressures]
    runner = executor.map if executor is not None else map
    progress = sys.stdout.isatty() if progress is None else progress
    columns = []
    for k, col in enumerate(runner(_solve_column, jobs), start=1):
        columns.append(col)
        if progress:
            print(f"\roperating map: {k * len(speeds)}/{len(jobs) * len(speeds)} points", end="", flush=True)
    if progress:
        print()
    arr = np.array(columns).transpose(1, 0, 2)  # (speeds, pressures, quantities)
    return {"rotary_speed": Q_(speeds, "rpm"), "supply_pressure": Q_(pressures, "psi"),
            "differential_pressure": Q_(pressures - pe, "psi"),
            "mean_torque": Q_(arr[..., 0], "ft*lbf"), "mean_supply_flow": Q_(arr[..., 1], "gpm"),
            "efficiency": arr[..., 2], "min_pressure": Q_(arr[..., 3], "psi"),
            "volumetric_efficiency": arr[..., 4], "mechanical_efficiency": arr[..., 5]}


# --- studies -------------------------------------------------------------------------------------------------

@dataclass(frozen=True)
class StudyRow:
    """One solve of a study: the parameter varied, its value, and the results that matter."""

    parameter: str
    value: object
    mean_torque: pint.Quantity
    ripple: float
    max_pressure: pint.Quantity
    min_pressure: pint.Quantity
    mean_supply_flow: pint.Quantity
    throttling: pint.Quantity
    efficiency: float
    solve_seconds: float


def _row(parameter, value, run: Run) -> StudyRow:
    return StudyRow(parameter, value, run.mean_torque, run.ripple, run.max_pressure,
                    run.min_pressure, run.mean_supply_flow, run.losses["throttling"], run.efficiency,
                    run.solve_seconds)


def convergence(model: MotorModel, rotary_speed, supply_pressure, exhaust_pressure,
                rtols=(1e-4, 1e-5, 1e-6, 1e-7, 1e-8), transitions=None) -> list[StudyRow]:
    """Mean torque, peak pressure and mean flow against the solver tolerance and the orifice transition p_cr."""
    rows = [_row("rtol", r, model.simulate(rotary_speed, supply_pressure, exhaust_pressure, rtol=r,
                                           periodic_tol=max(1e-6, 10 * r))) for r in rtols]
    base = model.orifice_transition.to("psi").m
    for p in (transitions if transitions is not None else Q_([4 * base, base, base / 4], "psi")):
        rows.append(_row("orifice_transition", p, model.with_(orifice_transition=p).simulate(
            rotary_speed, supply_pressure, exhaust_pressure)))
    return rows


def valve_study(model: MotorModel, rotary_speed, supply_pressure, exhaust_pressure, *, advances, port_areas,
                overlaps) -> dict[str, list[StudyRow]]:
    """One at a time: the valve timing advance, the port area and the overlap (negative: underlap)."""
    out = {}
    for name, values in (("valve_advance", advances), ("port_area", port_areas), ("valve_overlap", overlaps)):
        out[name] = [_row(name, v, model.with_(**{name: v}).simulate(rotary_speed, supply_pressure, exhaust_pressure))
                     for v in values]
    return out


def recommended_valves(study: dict[str, list[StudyRow]], model: MotorModel, min_gain: float = 0.005,
                       max_ripple: float | None = None) -> dict:
    """Per parameter, the value of the highest overall efficiency among those whose torque ripple is at most
    ``max_ripple`` (default: the least ripple of the sweep plus 5 percentage points), kept only if it beats the
    model's own value by more than ``min_gain`` in efficiency (smaller gains are within the model's sensitivity
    to its orifice transition): the valve design the rest of the report uses."""
    best = {}
    for name, rows in study.items():
        limit = (min(r.ripple for r in rows) + 0.05) if max_ripple is None else max_ripple
        ok = [r for r in rows if r.ripple <= limit] or rows
        top = max(ok, key=lambda r: r.efficiency)
        current = getattr(model, name)
        here = [r for r in rows if abs((r.value - current).m) < 1e-12]
        keep = here and top.efficiency - here[0].efficiency <= min_gain
        best[name] = current if keep else top.value
    return best
