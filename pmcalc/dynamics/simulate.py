"""Drilling with a motor on the string: :func:`drill` (quantities) over :func:`drill_si` (SI floats).

The rig's top drive turns the string's top at the surface speed (held stiff, or by the PI speed controller of
Aarsnes and Shor 2018 with its inertia); the string is the element chain of
:meth:`pmcalc.drillstring.Drillstring.elements_si`, damped by the mud at c_t = k_t rho J_p per metre; the
motor's housing is the string's bottom node and carries the motor's reaction; the motor's rotor and the bit
turn on the rock (:mod:`pmcalc.equations.bit_rock`: cutting at the weight on bit, friction weakening with
speed, sticking at rest). The rig's pumps deliver a set flow into the standpipe; the mud in the string's bore is
a hydraulic transmission line (:mod:`.mudline`: its waves at the speed of the mud's compressibility and the wall's
compliance, the smooth-pipe friction at the local flow with Trikha's unsteady part) from the standpipe's compliance
to the motor, whose flow at its differential pressure meets the line's bottom characteristic,

    p_motor = C_P(t) - (rho a / A) Q_motor(phi, omega, p_motor),

so that the motor slows and the standpipe pressure rises under load, and the motor's flow ripple meets the line's
impedance and travels up to the standpipe. At the motor's relief pressure, its rating
(:func:`pmcalc.rating.rating`, carried by its table), a relief at the motor holds it there, passing the line's excess
flow to the annulus (:attr:`Simulation.relief_flow`; the driller's or the pumps' relief in effect): the
result records the time held at the rating and whether the motor stalled there (its bit at rest, the motor's
torque at its rating short of the bit's); it does not raise. Without a motor the bit turns with the string
(rotary drilling).

The bit on the rock is :mod:`.bit`, the string on the wall :mod:`.wall`, the run's record :mod:`.record`.
"""

from __future__ import annotations

import math
import warnings
from dataclasses import replace
from functools import cache

import numpy as np
import pint

from ..core.quantities import arg
from ..core.units import Q_
from ..drillstring import Drillstring
from ..drillstring import design as string_design
from . import kernel, mudline
from .bit import Bit, bit, bit_inertia_si
from .motors import MOTORS, MotorTable, motor
from .record import Simulation, TableRangeWarning, quasi_steady, stall_hold, table_exit
from .wall import Wall, wall_friction_si

__all__ = ["drill", "drill_si", "mud_line", "mud_si", "pipe_loss_coefficients", "pipe_reynolds"]


def _schedule(value, name: str, key: str):
    """A constant quantity, or a list of (time, value) pairs (piecewise linear; a step is two pairs at one time),
    as (times s, values SI)."""
    if isinstance(value, pint.Quantity) and np.ndim(value.m) == 0:
        return np.array([0.0]), np.array([float(arg(value, name, key))])
    if not isinstance(value, list | tuple) or not value:
        raise ValueError(f"{name} = {value!r} must be a quantity or a list of (time, {name}) pairs")
    times = np.array([float(arg(t, f"{name} time", "t")) for t, _ in value])
    if np.any(np.diff(times) < 0):
        raise ValueError(f"{name}: the times of the schedule must not decrease")
    return times, np.array([float(arg(v, name, key)) for _, v in value])


def drill_si(table: MotorTable | None, string: Drillstring, bit_: Bit, flow_rate: float, weights, surface_speed,
             duration: float, *, settle: float, dt: float | None = None, element_length: float = 10.0,
             damping_rate: float | None = None, top_drive: str = "stiff", wall: Wall | None = None,
             ramp: float = 2.0, record_every: float = 2e-3, start=None, line_step: float | None = None,
             unsteady_friction: bool = True):
    """The SI core of :func:`drill`: ``weights`` = (times, N) and ``surface_speed`` = (times, rad/s) schedules; returns
    (record array with kernel.COLUMNS, stats dict, step, final state: a :class:`.kernel.State`). The surface speed and
    the pumps' flow rise linearly from rest over ``ramp`` seconds (a driller brings them up before going on bottom);
    ``start`` = a final state (node angles, node speeds, [rotor angle, rotor speed, standpipe pressure, controller
    integral], and the mud line's [p, Q, y_1..3] at its nodes; without the last the line starts at rest at the
    standpipe's pressure) continues a run (with ``ramp`` 0, at the schedules' values from its first instant). The mud
    line (:func:`mud_line`) steps every whole number of string steps nearest ``line_step`` (default
    :data:`pmcalc.dynamics.mudline.LINE_STEP`); ``unsteady_friction`` False leaves out Trikha's unsteady part."""
    h, k, m = string.elements_si(element_length)
    d = string_design()
    rate = float(d["damping_rate"].value.to("1/s").m) if damping_rate is None else damping_rate
    # c_t = k_t rho J per metre, lumped at the nodes as the inertias are: k_t times the node's inertia
    c = rate * m.copy()
    c[-1] = rate * (m[-1] - string.bottom_inertia_si)
    m = m.copy()
    fs = np.zeros(m.size)
    f_kin, w_c = 1.0, 1.0
    if wall is not None:
        fs = wall_friction_si(wall, h)
        f_kin, w_c = wall.kinetic_ratio, wall.threshold
    top_stiff = top_drive == "stiff"
    if top_drive not in ("stiff", "pi"):
        raise ValueError(f"top_drive = {top_drive!r} is not one of 'stiff' (held at its speed) and 'pi' "
                         "(the speed controller of data/drillstring.toml)")
    kp = float(d["top_drive_kp"].value.to("N*m*s").m)
    ki = float(d["top_drive_ki"].value.to("N*m").m)
    if not top_stiff:
        m[0] += float(d["top_drive_inertia"].value.to("kg*m**2").m)
    rotor = 0.0 if table is None else table.rotor_inertia
    if table is None:
        m[-1] += bit_inertia_si()
    # the step: stable for the chain, the bit, the table's angle cells and the ripple
    stable = kernel.stable_step(m, k)
    if dt is None:
        dt = min(0.5 * stable, 2e-4)
    elif dt >= stable:
        raise ValueError(f"dt = {dt:.4g} s is outside the valid range (0, {stable:.4g}) s: the explicit step is "
                         "unstable beyond 2 / omega_max of the string's elements (lengthen them or shorten dt)")
    # the line's step a whole number of string steps, the string's shortened to fit if need be (with a motor: without
    # one the line is not stepped)
    line = mud_line(string, unsteady=unsteady_friction)
    line_every, dt_line, dt_fit = mudline.line_step(dt, line.lengths, line.exact_speeds,
                                                    mudline.LINE_STEP if line_step is None else line_step)
    line = mud_line(string, dt_line, unsteady=unsteady_friction)
    if table is not None:
        dt = dt_fit
    steps = int(math.ceil(duration / dt))
    every = max(1, int(round(record_every / dt)))
    st, sv = surface_speed
    sv = np.concatenate([[0.0], sv]) if ramp > 0 else sv
    st = np.concatenate([[0.0], st + ramp]) if ramp > 0 else st
    pump_t = np.array([0.0, ramp]) if ramp > 0 else np.array([0.0])
    pump_v = np.array([0.0, flow_rate]) if ramp > 0 else np.array([flow_rate])
    wt, wv = weights
    torques = [bit_.constants_si(w) for w in wv]
    state = kernel.State(theta=np.zeros(m.size), omega=np.zeros(m.size), motor=np.zeros(len(kernel.STATE)),
                         line=np.zeros((len(kernel.LINE_STATE), line.nodes)))
    if start is not None:
        state.theta[:], state.omega[:], state.motor[:] = start[:3]
    if start is not None and len(start) > 3:
        state.line[:] = start[3]
    elif start is not None:  # a run continued without its line's state: the line at rest at that pressure
        state.line[kernel.LS_P] = state.motor[kernel.X_STANDPIPE_PRESSURE]
    if table is None:
        tab = np.zeros((2, 2, 2))
        motor_ = kernel.Motor(present=False, rotor_inertia=max(rotor, 1e-12), phi_count=2,
                              omega_grid=np.array([0.0, 1.0]), dp_grid=np.array([0.0, 1.0]), torque=tab, flow=tab,
                              relief_pressure=math.inf)
    else:
        motor_ = kernel.Motor(present=True, rotor_inertia=max(rotor, 1e-12), phi_count=table.phi.size,
                              omega_grid=table.omega, dp_grid=table.dp, torque=table.torque, flow=table.flow,
                              relief_pressure=table.relief_pressure)
    out, stats = kernel.run(
        kernel.Clock(dt=dt, steps=steps, every=every, settle=settle, line_every=line_every),
        kernel.Chain(m=m, k=k, c=c, wall=fs, kinetic_ratio=f_kin, wall_speed=w_c),
        kernel.TopDrive(stiff=top_stiff, kp=kp, ki=ki, times=st, speeds=sv),
        motor_, kernel.Pumps(times=pump_t, flows=pump_v), line.arrays(),
        kernel.BitRock(times=wt, cutting=np.array([b.cutting for b in torques], float),
                       static=np.array([b.static for b in torques], float),
                       kinetic=np.array([b.kinetic for b in torques], float),
                       weakening_speed=bit_.weakening_speed, stick_speed=bit_.stick_speed,
                       stall_hold=float(stall_hold().to("s").m)),
        state)
    return out, dict(zip(kernel.STATS, stats, strict=True)), dt, state


@cache
def mud_si() -> tuple[float, float]:
    """The drilling fluid's density (kg/m^3) and viscosity (Pa s): the report's water at 20 C and the exhaust
    pressure (chapter 4's water model)."""
    from ..control_volume import design as cv_design
    from ..fluid import water_si
    T = float(cv_design()["temperature"].value.to("K").m)
    P = float(cv_design()["exhaust_pressure"].value.to("Pa").m)
    w = water_si(T, P)
    return float(w.density), float(w.viscosity)


def pipe_loss_coefficients(string: Drillstring):
    """Per section of the string, the coefficients of the flow's friction loss down its bore, dp = f (L/D) rho u^2 / 2
    with the smooth pipe's friction factor f: laminar 64 / Re (Hagen-Poiseuille: dp = 128 mu L Q / (pi D^4)),
    Blasius' 0.316 Re^-1/4 (1913; dp = c Q^1.75) and McAdams' 0.184 Re^-1/5 (Incropera and DeWitt, eq. 8.21,
    Re > 2e4; dp = c Q^1.8). The largest of the three is within 3 % of Prandtl's smooth-pipe law from Re = 4e3 to
    3e5 (a test checks it)."""
    rho, mu = mud_si()
    lam, blasius, mcadams = [], [], []
    for s in string.sections:
        L, D = s.si.length, s.si.inner_diameter
        A = math.pi * D**2 / 4
        lam.append(128 * mu * L / (math.pi * D**4))
        # f (L/D) rho u^2 / 2 with u = Q / A and Re = rho Q D / (A mu)
        for out, c, n in ((blasius, 0.3164, 0.25), (mcadams, 0.184, 0.2)):
            out.append(c * (mu * A / (rho * D)) ** n * L / D * rho / (2 * A**2))
    return np.array(lam), np.array(blasius), np.array(mcadams)


def mud_line(string: Drillstring, dt: float = mudline.LINE_STEP, *, unsteady: bool = True,
             bulk_modulus: float | None = None, surface_volume: float | None = None) -> mudline.MudLine:
    """The mud in the string's bore as a transmission line (:class:`pmcalc.dynamics.mudline.MudLine`) of step ``dt``:
    its sections the string's, the mud's density and viscosity :func:`mud_si`'s, its bulk modulus and the standpipe's
    volume ``data/drillstring.toml``'s (or the SI values given), the wall's Young's modulus the steel's there and
    Poisson's ratio E / (2 G) - 1 from it and the shear modulus; the friction :func:`pipe_loss_coefficients`'."""
    d = string_design()
    rho, mu = mud_si()
    E = float(d["young_modulus"].value.to("Pa").m)
    nu = E / (2 * float(d["shear_modulus"].value.to("Pa").m)) - 1
    K = float(d["mud_bulk_modulus"].value.to("Pa").m) if bulk_modulus is None else bulk_modulus
    V = float(d["surface_volume"].value.to("m**3").m) if surface_volume is None else surface_volume
    lam, bl, mc = pipe_loss_coefficients(string)
    sections = [s.si for s in string.sections]
    return mudline.MudLine.build([s.length for s in sections], [s.inner_diameter for s in sections],
                                 [s.outer_diameter for s in sections], density=rho, viscosity=mu, bulk_modulus=K,
                                 young_modulus=E, poisson=nu, surface_volume=V, laminar=lam, blasius=bl,
                                 mcadams=mc, dt=dt, unsteady=unsteady)


def pipe_reynolds(string: Drillstring, flow: float) -> np.ndarray:
    """The Reynolds number of the flow (m^3/s) down each section's bore, rho u D / mu."""
    rho, mu = mud_si()
    return np.array([4 * rho * flow / (math.pi * s.si.inner_diameter * mu) for s in string.sections])


def drill(motor_=None, string: Drillstring | None = None, *, rock: str = "Sierra White granite", flow_rate=None,
          weight_on_bit, surface_speed, duration, settle=None, top_drive: str = "stiff", dt=None,
          element_length=None, damping_rate=None, wall: Wall | None = None, bit_: Bit | None = None,
          ramp=None, line_step=None) -> Simulation:
    """Drill for ``duration`` with ``motor_`` (a name of :data:`pmcalc.dynamics.motors.MOTORS`, a
    :class:`MotorTable`, or None for rotary drilling without a motor) on ``string`` (default: the report's),
    in ``rock`` (a name or key of ``data/rocks.csv``), the pumps at ``flow_rate``, ``weight_on_bit`` and
    ``surface_speed`` quantities or lists of (time, value) pairs. ``settle`` (default half the duration) starts
    the part the measures average over; ``ramp`` (default 2 s) is the time the surface speed and the pumps take
    to come up from rest; ``line_step`` the mud line's step, at most (default
    :data:`pmcalc.dynamics.mudline.LINE_STEP`, 1 ms: what it changes, there).

    >>> from pmcalc import Q_
    >>> from pmcalc.dynamics import drill
    >>> sim = drill("ideal motor", flow_rate=Q_(50, "gpm"), weight_on_bit=Q_(3, "klbf"),
    ...             surface_speed=Q_(30, "rpm"), duration=Q_(40, "s"), settle=Q_(25, "s"))
    >>> round(sim.mean_motor_speed.to("rpm").m), sim.stalled
    (230, False)
    """
    table = motor(motor_) if isinstance(motor_, str) else motor_
    if table is not None and not isinstance(table, MotorTable):
        raise TypeError(f"motor = {motor_!r} must be one of {', '.join(MOTORS)}, a MotorTable or None")
    string = Drillstring.from_data() if string is None else string
    T = float(arg(duration, "duration", "t", low=0.0))
    S = T / 2 if settle is None else float(arg(settle, "settle", "t", low=0.0, high=T, low_inclusive=True))
    q = 0.0
    if table is not None:
        if flow_rate is None:
            raise ValueError("flow_rate is needed with a motor: the pumps' flow drives it")
        q = float(arg(flow_rate, "flow_rate", "Q_p", low=0.0))
    weights = _schedule(weight_on_bit, "weight_on_bit", "W_b")
    speeds = _schedule(surface_speed, "surface_speed", "Omega_s")
    b = bit(rock) if bit_ is None else bit_
    h = 10.0 if element_length is None else float(arg(element_length, "element_length", "L_s"))
    step = None if dt is None else float(arg(dt, "dt", "t", low=0.0, high=0.01))
    out, stats, dt_used, _ = drill_si(table, string, b, q, weights, speeds, T, settle=S, dt=step, element_length=h,
                                      damping_rate=damping_rate, top_drive=top_drive, wall=wall,
                                      line_step=None if line_step is None else float(
                                          arg(line_step, "line_step", "t", low=0.0, high=0.01)),
                                      ramp=2.0 if ramp is None else float(arg(ramp, "ramp", "t", low=0.0,
                                                                                low_inclusive=True)))
    col = {name: out[:, i] for i, name in enumerate(kernel.COLUMNS)}
    rpm = lambda x: Q_(x, "rad/s").to("rpm")  # noqa: E731
    torque = lambda x: Q_(x, "N*m").to("ft*lbf")  # noqa: E731
    sim = Simulation(
        motor="no motor" if table is None else table.name, time=Q_(col["time"], "s"), top_speed=rpm(col["top_speed"]),
        housing_speed=rpm(col["housing_speed"]), bit_speed=rpm(col["bit_speed"]),
        motor_speed=rpm(col["bit_speed"] - col["housing_speed"]), motor_torque=torque(col["motor_torque"]),
        differential_pressure=Q_(col["differential_pressure"], "Pa").to("psi"), bit_torque=torque(col["bit_torque"]),
        top_torque=torque(col["top_torque"]), bit_acceleration=Q_(col["bit_acceleration"], "rad/s**2"),
        housing_acceleration=Q_(col["housing_acceleration"], "rad/s**2"),
        motor_flow=Q_(col["motor_flow"], "m**3/s").to("gpm"), energy=Q_(col["energy"], "J"), settle=Q_(S, "s"),
        depth_of_cut=Q_(b.constants_si(weights[1][-1]).depth, "m/rev").to("in/rev"), stats=stats, step=Q_(dt_used, "s"),
        standpipe_pressure=Q_(col["standpipe_pressure"], "Pa").to("psi"),
        inlet_pressure=Q_(col["inlet_pressure"], "Pa").to("psi"),
        relief_flow=Q_(col["relief_flow"], "m**3/s").to("gpm"),
        rating=None if table is None else table.rating)
    if table is not None and math.isfinite(table.stroke_angle):
        sim = replace(sim, checks={"quasi_steady": quasi_steady(sim, table)})
    exit_ = None if table is None else table_exit(table, stats)
    if exit_ is not None:
        sim = replace(sim, table_exit=exit_)
        warnings.warn(exit_, TableRangeWarning, stacklevel=2)
    return sim
