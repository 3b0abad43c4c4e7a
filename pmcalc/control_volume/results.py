"""One solved operating point: means by quadrature, angle-resolved arrays, the regime and the checks.

Means are integrals over the dense solution (composite Gauss-Legendre quadrature with breakpoints at the
valve edges and the dwells), never sample means. The mechanics are those of chapter 3: the piston force
of eq. (11) with the chamber pressures (p_1 = P_A, p_2 = P_B) and the piston's inertia, through the
harmonic drive with friction (eqs. 12-15) to the rotor.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
import pint

from .. import forces
from ..core.quantities import result
from ..core.units import Q_, sigfig
from ..fluid import hanks_critical_reynolds, hedstrom_number_si
from .gaps import regime as gap_regime

GAUSS = np.polynomial.legendre.leggauss(8)

#: The orifice law of eq. (25) takes the water as incompressible: it holds while the jets' Mach number stays below
#: this (the common bound for treating a flow as incompressible, a density change under 5 %).
PORT_MACH_LIMIT = 0.3
#: Chapter 3's quasi-static law (the chamber at the pressure its open port gives, at once) holds where the chamber's
#: filling time constant is well below the time its port takes to open: their ratio below this.
QUASI_STATIC_LIMIT = 0.1

#: The ports' cavitation number, sigma = (p_downstream - p_v) / (p_upstream - p_downstream), the least over the
#: open ports and the revolution: sharp-edged orifices and valve ports begin to cavitate (noise, erosion of the
#: edges) below about 1.5-2.5 and choke below about 0.5-1, where eq. (25)'s discharge coefficient no longer holds
#: (Tullis 1989, *Hydraulics of Pipelines*, ch. 6; ISA-RP75.23-1995, *Considerations for Evaluating Control Valve
#: Cavitation*). The report takes the middle of each band: inception 2, choking 0.75.
PORT_CAVITATION_INCEPTION = 2.0
PORT_CAVITATION_CHOKING = 0.75


class ValidityWarning(UserWarning):
    """A solved point lies outside the range of a law it used (:attr:`Run.laws` names which)."""


#: A chamber cavitates where free gas and vapour fill more than this share of it (a hundred times the nuclei
#: at the exhaust pressure for the design's x_g0 = 1e-5).
CAVITY_FLAG = 1e-3


def _in_unit_interval(x: float):
    """An efficiency: the ratio if it lies in (0, 1], else None (braking, or a chamber underfilled)."""
    return float(x) if 0 < x <= 1 else None


@dataclass(frozen=True)
class Run:
    """One solved operating point (quantities; angle-resolved arrays over one revolution of the motor)."""

    theta: pint.Quantity
    chamber_pressure: pint.Quantity  # rows: chamber A and B of module 1, of module 2, ...
    supply_flow: pint.Quantity
    torque: pint.Quantity
    module_force: pint.Quantity  # F_A of each module (modules, angles)
    cavity_volume: pint.Quantity  # V_g of chambers A and B of module 1 (2, angles)
    mean_torque: pint.Quantity
    mean_supply_flow: pint.Quantity
    hydraulic_power: pint.Quantity
    shaft_power: pint.Quantity
    losses: dict
    #: The mean power stored by compressing the chambers' fluid (an O(dp/beta) remainder over a cycle, by parts
    #: from the pressures and volumes) and the mean rate of the pistons' kinetic energy (zero over a cycle).
    compression: pint.Quantity
    kinetic: pint.Quantity
    min_pressure: pint.Quantity
    max_pressure: pint.Quantity
    vapour_pressure: pint.Quantity
    ideal_flow: pint.Quantity
    ideal_torque: pint.Quantity
    max_cavity_volume: pint.Quantity
    max_cavity_fraction: float
    floor_reached: bool
    #: The largest jet velocity through an open port, sqrt(2 |dp| / rho), over the speed of sound: eq. (25)'s
    #: incompressible law holds while it stays below PORT_MACH_LIMIT.
    port_mach: float
    #: The largest Reynolds number of each gap over the cycle (on D_h = 2 c_r) and its laminar-equivalent.
    gap_reynolds: dict = field(default_factory=dict)
    gap_regimes: dict = field(default_factory=dict)
    #: Mean leakage of the motor: across the pistons (|A to B|, pressure and drag) and along the glands.
    leakage_flows: dict = field(default_factory=dict)
    mean_bulk_modulus: pint.Quantity = Q_(math.nan, "psi")
    periods: int = 0
    cycle_change: float = math.nan
    converged: bool = False
    solve_seconds: float = math.nan
    start_state_si: tuple = ()  # the chamber pressures (Pa) at theta = 0 of the periodic state: a warm start
    mean_exhaust_flow: pint.Quantity = Q_(math.nan, "gpm")
    mean_compressibility_flow: pint.Quantity = Q_(math.nan, "gpm")
    compression_direct: pint.Quantity = Q_(math.nan, "hp")
    #: The ports' largest jet Reynolds number (on the open port's equivalent diameter; a mud's on its plastic
    #: viscosity) and the critical one below which a jet would not be the turbulent orifice of eq. (25) (2100;
    #: Hanks' at the port's Hedstrom number for a mud).
    port_reynolds: float = math.nan
    port_critical_reynolds: float = math.nan
    #: The ports' least cavitation number over the revolution (:data:`PORT_CAVITATION_INCEPTION`); inf where no
    #: port passes a jet.
    port_cavitation_number: float = math.inf
    rotary_speed: pint.Quantity = Q_(math.nan, "rpm")  # the constant rotor speed of the solve
    #: The chamber's filling time constant at its open port over the time the port takes to open
    #: (:data:`QUASI_STATIC_LIMIT`): what decides whether chapter 3's quasi-static law would hold here (the control
    #: volume needs no such assumption).
    quasi_static_ratio: float = math.nan
    #: The run's differential pressure over the motor's rating (its ``rated_pressure``; NaN where the model has none).
    rating_ratio: float = math.nan

    @property
    def regime(self) -> str:
        """"motor" where the shaft delivers power drawn from the supply; "brake" where it absorbs it."""
        return "motor" if self.shaft_power.m > 0 and self.hydraulic_power.m > 0 else "brake"

    def __repr__(self) -> str:
        """A few lines: the operating point, its means and efficiencies (the full record is the fields)."""
        eff = lambda x: "-" if x is None else f"{x:.3g}"  # noqa: E731
        return (f"<Run at {self.rotary_speed.to('rpm').m:.4g} rpm: mean torque {self.mean_torque.to('ft*lbf').m:.4g} "
                f"ft·lbf, supply {self.mean_supply_flow.to('gpm').m:.4g} gpm, shaft {self.shaft_power.to('hp').m:.4g} "
                f"hp, {self.regime}; efficiencies volumetric {eff(self.volumetric_efficiency)}, mechanical "
                f"{eff(self.mechanical_efficiency)}, overall {eff(self.efficiency)}>")

    @property
    def cavitation(self) -> bool:
        """True where free gas and vapour filled more than CAVITY_FLAG of a chamber during the cycle."""
        return bool(self.max_cavity_fraction > CAVITY_FLAG)

    @property
    def laws(self) -> dict[str, bool]:
        """Whether each law the run rests on holds at this point: the ports' jets incompressible (their Mach number
        below :data:`PORT_MACH_LIMIT`) and turbulent (their Reynolds number above the critical one, eq. 25), and the
        chambers filled (no cavitation, :data:`CAVITY_FLAG`). The gaps' laws switch with their regime themselves
        (``gap_regimes`` names it)."""
        return {"ports incompressible": bool(self.port_mach < PORT_MACH_LIMIT),
                "ports' jets turbulent": bool(self.port_reynolds > self.port_critical_reynolds),
                "ports not choked": bool(self.port_cavitation_number > PORT_CAVITATION_CHOKING),
                "chambers filled": not self.cavitation,
                # a law of the motor's strength, judged only where the model carries its rating
                **({} if math.isnan(self.rating_ratio) else {"inside its rating": bool(self.rating_ratio <= 1.0)})}

    @property
    def port_cavitation(self) -> bool:
        """True where a port's jet cavitates (its cavitation number below :data:`PORT_CAVITATION_INCEPTION`): the
        flow law still holds above choking, but the edges erode, the more so in hot water."""
        return bool(self.port_cavitation_number < PORT_CAVITATION_INCEPTION)

    def validity(self) -> dict:
        """The numbers that decide the laws at this point, each with its limit: the ports' jet Mach number, their
        Reynolds number, their cavitation number, the chambers' largest cavity fraction, the gaps' Reynolds
        numbers (their law switches with the regime)."""
        return {"port Mach": (self.port_mach, f"< {PORT_MACH_LIMIT}"),
                "port Reynolds": (self.port_reynolds, f"> {sigfig(self.port_critical_reynolds, 3)}"),
                "port cavitation number": (self.port_cavitation_number,
                                           f"> {PORT_CAVITATION_CHOKING} (choking), > {PORT_CAVITATION_INCEPTION} "
                                           "(inception)"),
                "cavity fraction": (self.max_cavity_fraction, f"< {CAVITY_FLAG}"),
                "quasi-static ratio": (self.quasi_static_ratio, f"< {QUASI_STATIC_LIMIT} (chapter 3's law)"),
                **({} if math.isnan(self.rating_ratio) else {"rating ratio": (self.rating_ratio, "<= 1 (its rating)")}),
                **{f"{k} gap Reynolds": (v, self.gap_regimes.get(k, "")) for k, v in self.gap_reynolds.items()}}

    @property
    def ripple(self) -> float:
        """(max - min) / |mean| of the rotor torque over the revolution."""
        t = self.torque.to("ft*lbf").m
        return float((t.max() - t.min()) / abs(t.mean()))

    @property
    def volumetric_efficiency(self):
        """D N / Q_s in (0, 1], else None (braking, or chambers underfilled by cavitation)."""
        return _in_unit_interval(self.ideal_flow / self.mean_supply_flow)

    @property
    def mechanical_efficiency(self):
        """T / (dp D / 2 pi) in (0, 1], else None."""
        return _in_unit_interval(self.mean_torque / self.ideal_torque)

    @property
    def efficiency(self):
        """Shaft over hydraulic power in (0, 1], else None (braking)."""
        return _in_unit_interval(self.shaft_power / self.hydraulic_power)

    def torque_orders(self, count: int = 4):
        """The rotor torque's largest harmonics over a revolution: (orders, amplitudes in ft*lbf), largest first,
        the mean left out. The torque repeats every half-period of a module and its modules are phased by
        beta / modules, so the ripple's orders are multiples of 2 m x modules (m the cam harmonics): what
        excites the string at order x the motor's speed relative to its housing."""
        deg = self.theta.to("deg").m
        step = np.diff(deg)
        if not (abs(deg[0]) < 1e-9 and abs(deg[-1] - 360) < 1e-9 and np.allclose(step, step[0])):
            raise ValueError("torque_orders needs the run's uniform grid over one revolution (simulate's points)")
        torque = self.torque.to("ft*lbf").m[:-1]  # one revolution, the end point left out
        amplitude = 2 * np.abs(np.fft.rfft(torque)) / torque.size
        top = np.argsort(amplitude[1:])[::-1][:count] + 1
        return top, Q_(amplitude[top], "ft*lbf")

    @property
    def energy_balance(self) -> float:
        """(hydraulic in - shaft - losses - compression) / hydraulic in, the compression by parts from the
        pressures and volumes alone: zero to the quadrature's accuracy only if the solution is periodic and
        satisfies eq. (24)."""
        rest = self.hydraulic_power - self.shaft_power - sum(self.losses.values()) - self.compression - self.kinetic
        return float(rest / abs(self.hydraulic_power))


def instantaneous_si(model, op, sol, th, balances: bool = True) -> dict:
    """The instantaneous flows, powers and torque of one module at angles th (within one period), from a dense
    solution ``sol`` (``sol.sol(th)`` gives the two chamber pressures): the integrands of the means (SI)."""
    P_A, P_B = sol.sol(th)
    fl = model.flows_si(op, th, P_A, P_B)
    q_sA, q_eA, q_sB, q_eB, q_ab, q_gA, q_gB = (np.asarray(fl[k], dtype=float) * np.ones_like(th) for k in (
        "q_sA", "q_eA", "q_sB", "q_eB", "q_ab", "q_gA", "q_gB"))
    P_s, P_e, omega = op.P_s, op.P_e, op.omega
    V_A, V_B, dV_A, dV_B = model.volumes_si(th)
    mod = model.module
    zdd = mod.cam.acceleration_si(th) * omega**2
    # The force on the cam follower, and the force without the losses before the cam (the rotary module's screw,
    # thrust bearings and spline; none for the axial piston): the friction loss is what both take.
    force, lossless = model.cam_force_si(th, P_A, P_B, omega)
    phi = mod.cam.pressure_angle_si(th)
    torque = forces.torque_si(force, phi, mod.cam.radius_si, mod.friction)
    ideal_torque = forces.torque_si(lossless, phi, mod.cam.radius_si, 0.0)
    supply = q_sA + q_sB  # volume flow in from the supply (per module)
    exhaust_out = -(q_eA + q_eB) + q_gA + q_gB
    # Powers per module (W). The hydraulic input is dp Q_s, the supply flow across the motor's differential
    # pressure (the convention of a PDM's rating and of chapter 2), which does not depend on the absolute level.
    hydraulic = (P_s - P_e) * supply
    throttling = (P_s - P_A) * q_sA + (P_e - P_A) * q_eA + (P_s - P_B) * q_sB + (P_e - P_B) * q_eB
    leakage = (P_A - P_B) * q_ab + (P_A - P_e) * q_gA + (P_B - P_e) * q_gB
    friction = (ideal_torque - torque) * omega
    # Energy stored by compressing the chambers' fluid, P V/beta_e dP/dt, and mass taken up, V/beta_e dP/dt.
    # Over a periodic cycle their means equal those of -H(P) dV/dt and -G(P) dV/dt (by parts; G = int dP/beta_e,
    # H = int P dP/beta_e): computed from the pressures and volumes alone, so that the balances check the
    # solution, not only the algebra. The direct form, from the flows, is kept beside them for the check.
    if balances:
        G_A, H_A = op.fluid.integrals(P_A)
        G_B, H_B = op.fluid.integrals(P_B)
    else:  # the arrays for the figures need no balances
        G_A = H_A = G_B = H_B = np.zeros_like(P_A)
    compression = -(H_A * dV_A + H_B * dV_B) * omega
    compressibility = -(G_A * dV_A + G_B * dV_B) * omega
    net_A, net_B = q_sA + q_eA - q_ab - q_gA, q_sB + q_eB + q_ab - q_gB
    direct = P_A * (net_A - dV_A * omega) + P_B * (net_B - dV_B * omega)
    kinetic = model.moving_mass_si * zdd * mod.cam.velocity_si(th) * omega  # d(m zdot^2/2)/dt, zero over a cycle
    # With the input dp Q_s, the exhaust's share of the compressed water, P_e (Q_s - Q_e), joins the compression
    # term: together an O(dp/beta) remainder of the input, of either sign.
    compression = compression - P_e * compressibility
    direct = direct - P_e * (supply - exhaust_out)
    cavity = np.vstack([op.fluid.cavity_fraction(P_A) * V_A, op.fluid.cavity_fraction(P_B) * V_B])
    open_ = 1e-3 * model.si.A_max
    jets = [np.where(a > open_, np.abs(dp), 0.0) for a, dp in zip(model.port_areas_si(th), (
        P_s - P_A, P_e - P_A, P_s - P_B, P_e - P_B), strict=True)]
    jet = np.sqrt(2 * np.maximum.reduce(jets) / op.rho)  # the orifice's jet velocity, eq. (25)
    # the cavitation number of each open port passing a jet of more than a thousandth of the motor's dp
    sigmas = [np.where((a > open_) & (np.abs(p1 - p2) > 1e-3 * op.dp),
                       (np.minimum(p1, p2) - op.vapour_pressure) / np.maximum(np.abs(p1 - p2), 1e-30), np.inf)
              for a, (p1, p2) in zip(model.port_areas_si(th), ((P_s, P_A), (P_e, P_A), (P_s, P_B), (P_e, P_B)),
                                     strict=True)]
    jet_sigma = np.minimum.reduce(sigmas)
    across = {f"leak_{name}": np.abs(np.asarray(q, dtype=float) * np.ones_like(th))
              for name, q in fl["q_across"].items()}
    return dict(**across, P_A=P_A, P_B=P_B, supply_flow=supply, force=force, torque=torque, hydraulic=hydraulic,
                throttling=throttling, leakage=leakage, friction=friction, compression=compression, kinetic=kinetic,
                compression_direct=direct, exhaust_flow=exhaust_out, compressibility_flow=compressibility,
                gland_leak=q_gA + q_gB, piston_dp=P_A - P_B,
                gland_dp=np.maximum(np.abs(P_A - P_e), np.abs(P_B - P_e)), cavity=cavity,
                cavity_fraction=np.maximum(cavity[0] / V_A, cavity[1] / V_B), jet=jet, jet_sigma=jet_sigma)


def evaluate(model, op, sol, panels: int, points: int | None = None) -> Run:
    """Means by composite Gauss-Legendre quadrature over the dense solution; arrays for the figures."""
    period = model.period_si()
    edges = model.edges_si()
    # The solver's own steps are breakpoints too: the dense output is one polynomial per step, so a sharp event
    # the integrator resolved (a cavity collapsing) is resolved by the quadrature as well.
    steps = getattr(sol, "steps", None)
    if steps is not None:
        edges = np.unique(np.concatenate([edges, steps]))
    x, wq = GAUSS
    # Each interval between breakpoints cut into panels of at most period/panels, Gauss-Legendre on each.
    a, b = edges[:-1], edges[1:]
    keep = b - a >= 1e-12 * period
    a, b = a[keep], b[keep]
    counts = np.maximum(1 if steps is not None else 2, np.ceil(panels * (b - a) / period).astype(int))
    owner = np.repeat(np.arange(a.size), counts)
    index = np.arange(owner.size) - np.repeat(np.cumsum(counts) - counts, counts)
    width = ((b - a) / counts)[owner]
    lo = a[owner] + index * width
    th = (lo[:, None] + 0.5 * width[:, None] * (x + 1)).ravel()
    wts = (0.5 * width[:, None] * wq).ravel() / period  # a mean over the period
    terms = instantaneous_si(model, op, sol, th)
    mean = {k: float(np.sum(wts * terms[k])) for k in (
        "torque", "supply_flow", "hydraulic", "throttling", "leakage", "friction", "compression", "kinetic",
        "compression_direct", "exhaust_flow", "compressibility_flow", "gland_leak")}
    across = model.across_gaps()
    omega, m = op.omega, model.modules
    grid = np.linspace(0.0, 2 * math.pi, 3601 if points is None else points)
    phases = np.arange(m) * (period / 2) / m
    # The modules are phase-shifted copies: where the shifts and the period fall on the grid, one module's
    # values over a period, re-indexed, give every module's (else each module is evaluated on its own).
    step = grid[1] - grid[0]
    shifts, cells = phases / step, period / step
    if np.allclose(shifts, np.round(shifts), atol=1e-9) and abs(cells - round(cells)) < 1e-9:
        cells = int(round(cells))
        one = instantaneous_si(model, op, sol, np.arange(cells) * step, balances=False)
        j = np.arange(grid.size)
        per_module = [{key: (value[..., (j - int(round(s))) % cells] if np.ndim(value) else value)
                       for key, value in one.items()} for s in shifts]
    else:
        per_module = [instantaneous_si(model, op, sol, np.mod(grid - p, period), balances=False) for p in phases]
    torque = sum(t["torque"] for t in per_module)
    flow = sum(t["supply_flow"] for t in per_module)
    pressures = np.concatenate([np.vstack([t["P_A"], t["P_B"]]) for t in per_module])
    dp = op.P_s - op.P_e
    D = model.module.displacement_si  # m**3/rev per module
    gaps = model.gaps()
    reynolds, regimes = {}, {}
    for name, gap in gaps.items():
        key = "gland_dp" if name == "gland" else "piston_dp"
        re = float(np.max(gap.reynolds_si(terms[key], op.rho, op.mu, op.yield_stress)))
        reynolds[name] = re
        if op.yield_stress > 0:  # a Bingham plastic: laminar below Hanks' critical Reynolds number, where its law holds
            regimes[name] = "laminar" if re < gap.bingham_critical_reynolds(op.rho, op.mu, op.yield_stress) else (
                "turbulent")
        else:
            regimes[name] = gap_regime(float(gap.laminar_equivalent(re)))
    # The ports' jets: eq. (25) is the turbulent orifice, which holds far above the laminar range (Re on the open
    # port's equivalent diameter; for a mud, on its plastic viscosity, against Hanks' critical value).
    d_port = math.sqrt(4 * max(model.si.A_max, 1e-30) / (math.pi * model.port_count))
    port_re = float(op.rho * np.max(terms["jet"]) * d_port / op.mu)
    port_critical = float(hanks_critical_reynolds(hedstrom_number_si(op.rho, op.yield_stress, op.mu, d_port)))
    p_min = min(terms["P_A"].min(), terms["P_B"].min())
    # The quasi-static ratio: the chamber's filling time constant tau = (V / beta_e) R, its fluid's capacitance
    # times the open port's linearized resistance R = d(dp)/dQ = rho Q / (C_d A)^2 (eq. 25 at the largest flow
    # into a chamber), against the time the port takes to open, theta_r / omega (Merritt 1967, sec. 5.2).
    V_mean = float(np.sum(wts * model.volumes_si(th)[0]))  # the quadrature's mean over the period
    R_port = op.rho * float(np.max(np.abs(terms["supply_flow"]))) / (model.si.C_d * max(model.si.A_max, 1e-30)) ** 2
    quasi_static = V_mean / op.mean_bulk_modulus * R_port * omega / max(model.si.theta_r, 1e-12)
    return Run(
        theta=Q_(np.degrees(grid), "deg"), chamber_pressure=result(pressures, "P"),
        supply_flow=result(flow, "Q"), torque=result(torque, "T_r"), module_force=result(
            np.vstack([t["force"] for t in per_module]), "F_A"),
        cavity_volume=result(per_module[0]["cavity"], "V_g"),
        mean_torque=result(m * mean["torque"], "T_bar"), mean_supply_flow=result(m * mean["supply_flow"], "Q"),
        hydraulic_power=result(m * mean["hydraulic"], "P_h"), shaft_power=result(m * mean["torque"] * omega, "P_m"),
        losses={name: result(m * mean[name], "P_h") for name in ("throttling", "leakage", "friction")},
        compression=result(m * mean["compression"], "P_h"), kinetic=result(m * mean["kinetic"], "P_h"),
        compression_direct=result(m * mean["compression_direct"], "P_h"),
        min_pressure=result(p_min, "P"),
        max_pressure=result(max(terms["P_A"].max(), terms["P_B"].max()), "P"),
        vapour_pressure=result(op.vapour_pressure, "p_v"),
        ideal_flow=result(m * D * omega / (2 * math.pi), "Q"),
        ideal_torque=result(m * dp * D / (2 * math.pi), "T_bar"),
        max_cavity_volume=result(float(np.max(terms["cavity"])), "V_g"),
        max_cavity_fraction=float(np.max(terms["cavity_fraction"])),
        floor_reached=bool(p_min <= op.fluid.floor * (1 + 1e-12)),
        port_mach=float(np.max(terms["jet"]) / op.sound_speed),
        gap_reynolds=reynolds, gap_regimes=regimes,
        leakage_flows={**{name: result(m * float(np.sum(wts * terms[f"leak_{name}"])), "Q_l") for name in across},
                       "gland": result(m * mean["gland_leak"], "Q_l")},
        port_reynolds=port_re, port_critical_reynolds=port_critical,
        port_cavitation_number=float(np.min(terms["jet_sigma"])), rotary_speed=Q_(omega, "rad/s").to("rpm"),
        quasi_static_ratio=float(quasi_static),
        mean_bulk_modulus=result(op.mean_bulk_modulus, "beta_e"),
        mean_exhaust_flow=result(m * mean["exhaust_flow"], "Q"),
        mean_compressibility_flow=result(m * mean["compressibility_flow"], "Q"),
    )
