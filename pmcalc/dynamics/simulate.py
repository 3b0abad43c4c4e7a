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

**Named states.** A stall is the bit at rest on bottom for at least the stall's hold time (``data/dynamics.toml``,
``stall_hold``) from the moment its motor reached its rating during that rest: :attr:`Simulation.stalled`, from
:attr:`Simulation.stall_time` (the motor's pressure may dip below its rating in between, as its leakage varies with
the housing's angle over the resting rotor). A rest at the rating that ends sooner, the bit starting again (held at a
low point of the motor's torque ripple, or while the pumps come up), is a touch, :attr:`Simulation.touches` and
:attr:`Simulation.touch_time`, not a stall. A motor that leaves its table's range
(its speed on the housing above the table's top speed, or its differential pressure above the pressure grid), where
the table holds its edge's torque and flow and the run past it is not the motor's model, raises a
:class:`TableRangeWarning` once per run naming the time, the value reached and the table's limit
(:attr:`Simulation.table_exit`).
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass, field, replace
from functools import cache
from typing import NamedTuple

import numpy as np
import pint
import sympy as sp

from ..core.data import rock as rock_by_name
from ..core.quantities import arg
from ..core.symbols import sym
from ..core.units import Q_, sigfig
from ..drillstring import Drillstring
from ..drillstring import design as string_design
from ..equations import bit_rock
from ..rating import Rating
from . import kernel, mudline
from .motors import MOTORS, MotorTable, motor

__all__ = ["Bit", "BitTorques", "Simulation", "TableRangeWarning", "Wall", "bit", "drill", "drill_si", "mud_line",
           "rock_strength"]


class TableRangeWarning(RuntimeWarning):
    """A motor left its table's range in a run: its speed on the housing above the table's top speed, or its
    differential pressure above the table's pressure grid. The table holds its edge's torque and flow beyond it, so
    that the run past that time is not the motor's model. Raised once per run by :func:`drill`, naming the time, the
    value reached and the table's limit."""


@cache
def _bit_forms():
    """The bit law's constants at a weight on bit, lambdified from :mod:`pmcalc.equations.bit_rock`."""
    args = [sym(k) for k in ("W_b", "W_f", "d_b", "epsilon", "zeta_b", "gamma_b", "mu_b")]
    torque = bit_rock.bit_torque().rhs
    friction = bit_rock.friction_torque().rhs
    cutting = sp.simplify(torque - friction)
    return (sp.lambdify(args, cutting, "math"), sp.lambdify(args, friction, "math"),
            sp.lambdify(args, bit_rock.depth_of_cut().rhs, "math"))


class BitTorques(NamedTuple):
    """The bit's law at a weight on bit (:meth:`Bit.constants_si`)."""

    cutting: float  # the cutting torque (N m)
    static: float  # the static frictional torque (N m)
    kinetic: float  # the kinetic frictional torque (N m)
    depth: float  # the depth of cut (m/rev)


@dataclass(frozen=True)
class Bit:
    """The bit on the rock (SI floats): diameter, the rock's strength (intrinsic specific energy), the cutting
    ratio zeta, the bit constant gamma, the wear flats' length, the static and kinetic friction, the speed over
    which the friction weakens and the speed below which the bit sticks."""

    diameter: float
    rock_strength: float
    cutting_ratio: float
    bit_constant: float
    wear_flat_length: float
    static_friction: float
    kinetic_friction: float
    weakening_speed: float
    stick_speed: float

    @property
    def contact_force(self) -> float:
        """W_f = sigma l d_b / 2 with sigma the rock's strength (N): the wear flats' saturated contact force."""
        return self.rock_strength * self.wear_flat_length * self.diameter / 2

    def constants_si(self, weight: float) -> BitTorques:
        """(cutting torque, static and kinetic frictional torque (N m), depth of cut (m/rev)) at a weight on bit
        (N), a :class:`BitTorques`: below the contact force the wear flats take all of it and the bit does not cut."""
        cut, fric, depth = _bit_forms()
        W_f = min(weight, self.contact_force)
        args = (weight, W_f, self.diameter, self.rock_strength, self.cutting_ratio, self.bit_constant)
        return BitTorques(cutting=cut(*args, 0.0), static=fric(*args, self.static_friction),
                          kinetic=fric(*args, self.kinetic_friction), depth=depth(*args, 0.0))

    def torque_si(self, speed: float, weight: float) -> float:
        """The bit's kinetic torque at a bit speed (rad/s) and weight (N): cutting plus the weakened friction."""
        b = self.constants_si(weight)
        return b.cutting + b.kinetic + (b.static - b.kinetic) * math.exp(-abs(speed) / self.weakening_speed)


def rock_strength(rock: str) -> float:
    """The UCS (Pa) of a rock of ``data/rocks.csv``, by key or name."""
    return float(rock_by_name(rock).ucs.to("Pa").m)


def bit(rock: str = "Sierra White granite", **overrides) -> Bit:
    """The bit of ``data/dynamics.toml`` on a rock of ``data/rocks.csv``; keywords override a value (SI)."""
    from .motors import design
    d = design()
    units = {"bit_diameter": "m", "cutting_ratio": "", "bit_constant": "", "wear_flat_length": "m",
             "static_friction": "", "kinetic_friction": "", "weakening_speed": "rad/s", "stick_speed": "rad/s"}
    v = {k: float(d[k].value.to(u).m) if u else float(d[k].value.m) for k, u in units.items()}
    v.update(overrides)
    return Bit(diameter=v["bit_diameter"], rock_strength=rock_strength(rock), cutting_ratio=v["cutting_ratio"],
               bit_constant=v["bit_constant"], wear_flat_length=v["wear_flat_length"],
               static_friction=v["static_friction"], kinetic_friction=v["kinetic_friction"],
               weakening_speed=v["weakening_speed"], stick_speed=v["stick_speed"])


@dataclass(frozen=True)
class Wall:
    """Dry friction of the string on the borehole wall (SI): a static torque per metre at each depth (a function
    of measured depth, N m/m), the kinetic share of it, and the speed below which it is static (rad/s). Each element
    of the string takes its own friction, the torque per metre at its midpoint times its length (so that an element
    of the collars takes the collars' friction, one of the pipe the pipe's), half at each of its nodes: a node at the
    joint of two sections takes half of each."""

    static_per_length: object
    kinetic_ratio: float
    threshold: float


@dataclass(frozen=True)
class Simulation:
    """A drilling simulation's record (quantities) and its measures over the settled part (t >= settle).

    ``rating`` is the motor's :class:`pmcalc.rating.Rating` (None without a motor or for the ideal motor), whose
    pressure is the relief pressure the run is held at; :attr:`time_at_rating` and :attr:`above_rating` say how
    long and whether the differential pressure was at (held at, never above) the rating over the whole run,
    :attr:`stalled` whether the motor stalled there (its bit at rest for the stall's hold time, :attr:`stall_hold`,
    from its reaching the rating), :attr:`touches` the shorter rests there; :attr:`table_exit` whether and when the
    motor left its table's range (:class:`TableRangeWarning`)."""

    motor: str
    time: pint.Quantity
    top_speed: pint.Quantity
    housing_speed: pint.Quantity
    bit_speed: pint.Quantity
    motor_speed: pint.Quantity  # the rotor relative to the housing
    motor_torque: pint.Quantity
    differential_pressure: pint.Quantity
    bit_torque: pint.Quantity
    top_torque: pint.Quantity
    bit_acceleration: pint.Quantity
    housing_acceleration: pint.Quantity
    motor_flow: pint.Quantity
    energy: pint.Quantity
    settle: pint.Quantity
    depth_of_cut: pint.Quantity  # at the final weight on bit, per revolution
    stats: dict = field(default_factory=dict)
    checks: dict = field(default_factory=dict)
    step: pint.Quantity = Q_(math.nan, "s")
    #: The mud line's pressure at its top over the exhaust: what the standpipe gauge (and a mud-pulse telemetry
    #: receiver on the standpipe) shows, less the annulus' losses.
    standpipe_pressure: pint.Quantity = Q_(np.array([]), "psi")
    #: The mud line's pressure at its bottom, the motor's inlet, over the exhaust (the annulus lumped into the
    #: exhaust pressure: :mod:`.mudline`): the motor's differential pressure.
    inlet_pressure: pint.Quantity = Q_(np.array([]), "psi")
    #: The flow the relief at the motor passes to the annulus while the motor is held at its rating.
    relief_flow: pint.Quantity = Q_(np.array([]), "gpm")
    rating: Rating | None = None
    #: How the motor left its table's range, the text of the run's :class:`TableRangeWarning` (None if it did not).
    table_exit: str | None = None

    def __repr__(self) -> str:
        """A short summary (:func:`describe`); the full record is the dataclass' fields."""
        return f"<Simulation {describe(self)}>"

    def settled(self, x):
        """The samples of a recorded array (magnitudes, or a quantity) over the settled part, t >= settle."""
        t = self.time.to("s").m
        return x[t >= self.settle.to("s").m]

    def _mean(self, x):
        """The time mean over the settled part (the trapezoid: the record is uniform in time)."""
        t = self.settled(self.time.to("s").m)
        y = self.settled(x)
        return float(np.trapezoid(y, t) / (t[-1] - t[0])) if t.size > 1 else float(y[0])

    def recovery_time(self, after, band: float = 0.1):
        """How long after the time ``after`` the motor's speed last left the band of ``band`` (a fraction) about
        its settled mean: the time to recover from a disturbance at ``after`` (0 s if it never left)."""
        t0 = float(arg(after, "after", "t", low=0.0, low_inclusive=True))
        t, w = self.time.to("s").m, self.motor_speed.to("rpm").m
        target = self.mean_motor_speed.to("rpm").m
        out = np.flatnonzero((t >= t0) & (np.abs(w - target) > band * abs(target)))
        return Q_((t[out[-1]] if out.size else t0) - t0, "s")

    def time_to_speed(self, fraction: float = 0.9):
        """The first time the motor's speed reaches ``fraction`` of its settled mean (start-up), or None."""
        t, w = self.time.to("s").m, self.motor_speed.to("rpm").m
        hit = np.flatnonzero(w >= fraction * self.mean_motor_speed.to("rpm").m)
        return Q_(t[hit[0]], "s") if hit.size else None

    @property
    def speed_swing(self) -> float:
        """(max - min) / (2 mean) of the motor's speed relative to the housing over the settled part: the ripple
        of the motor's own speed (NaN if it does not turn on average)."""
        w = self.settled(self.motor_speed.to("rpm").m)
        mean = self._mean(self.motor_speed.to("rpm").m)
        return float((w.max() - w.min()) / (2 * mean)) if mean > 1e-9 else math.nan

    @property
    def stick_slip_index(self) -> float:
        """(max - min) / (2 mean) of the bit speed over the settled part (0 for a steady bit; 1 and above when it
        stops); NaN if the bit does not turn on average."""
        w = self.settled(self.bit_speed.to("rad/s").m)
        mean = self._mean(self.bit_speed.to("rad/s").m)
        return float((w.max() - w.min()) / (2 * mean)) if mean > 1e-9 else math.nan

    @property
    def mean_bit_speed(self) -> pint.Quantity:
        return Q_(self._mean(self.bit_speed.to("rpm").m), "rpm")

    @property
    def mean_motor_speed(self) -> pint.Quantity:
        return Q_(self._mean(self.motor_speed.to("rpm").m), "rpm")

    @property
    def mean_differential_pressure(self) -> pint.Quantity:
        return Q_(self._mean(self.differential_pressure.to("psi").m), "psi")

    @property
    def mean_motor_torque(self) -> pint.Quantity:
        return Q_(self._mean(self.motor_torque.to("ft*lbf").m), "ft*lbf")

    @property
    def max_differential_pressure(self) -> pint.Quantity:
        """The largest recorded differential pressure over the whole run (psi)."""
        return Q_(float(np.max(self.differential_pressure.to("psi").m)), "psi")

    @property
    def relief_pressure(self) -> pint.Quantity:
        """The differential pressure the run is held at: the motor's rating (psi; inf without one)."""
        return Q_(math.inf, "psi") if self.rating is None else self.rating.pressure.to("psi")

    @property
    def time_at_rating(self) -> pint.Quantity:
        """How long, over the whole run, the differential pressure was held at the motor's rating (s; the relief
        keeps it from going above)."""
        return Q_(self.stats.get("rating_time", 0.0), "s")

    @property
    def above_rating(self) -> bool:
        """True if the differential pressure reached the motor's rating (the relief pressure) at any time of the
        run: the load asked for more than the motor's rated continuous pressure, and the relief held it there."""
        return bool(self.stats.get("rating_first", -1.0) >= 0)

    @property
    def rating_time(self):
        """When the differential pressure first reached the motor's rating, or None."""
        return Q_(self.stats["rating_first"], "s") if self.above_rating else None

    @property
    def stalled(self) -> bool:
        """True if the motor stalled: its bit at rest for at least the stall's hold time (:attr:`stall_hold`) from the
        motor's reaching its rating (the relief pressure) during that rest. A shorter rest there is a touch
        (:attr:`touches`)."""
        return bool(self.stats.get("stall_first", -1.0) >= 0)

    @property
    def stall_time(self):
        """When the motor's first stall began (its first reaching its rating in the bit's rest), or None."""
        return Q_(self.stats["stall_first"], "s") if self.stalled else None

    @property
    def stalled_time(self) -> pint.Quantity:
        """How long, over the whole run, the motor was stalled (s)."""
        return Q_(self.stats.get("stalled_time", 0.0), "s")

    @property
    def touches(self) -> int:
        """How many times the motor reached its rating with its bit at rest and the bit started again within the
        stall's hold time (held at a low point of the motor's ripple, or while the pumps come up): not a stall."""
        return int(self.stats.get("touches", 0))

    @property
    def touch_time(self) -> pint.Quantity:
        """How long the touches lasted in all (s), each from the motor's reaching its rating to the bit's start."""
        return Q_(self.stats.get("touch_time", 0.0), "s")

    @property
    def first_touch(self):
        """When the first touch began, or None."""
        return Q_(self.stats["touch_first"], "s") if self.touches else None

    @property
    def stall_hold(self) -> pint.Quantity:
        """How long the bit stays at rest from its motor's reaching its rating for a stall (``data/dynamics.toml``)."""
        return stall_hold()

    @property
    def rate_of_penetration(self) -> pint.Quantity:
        """The depth of cut per revolution times the mean forward bit speed over the settled part (eq. 3)."""
        n = np.maximum(self.bit_speed.to("rev/s").m, 0.0)
        return Q_(self.depth_of_cut.to("m/rev").m * self._mean(n), "m/s").to("ft/hr")

    def rms(self, name: str) -> pint.Quantity:
        """The rms over the settled part of the bit's or the housing's angular acceleration (every step)."""
        key = {"bit": "bit_acc_sq", "housing": "housing_acc_sq"}[name]
        return Q_(math.sqrt(self.stats[key] / max(self.stats["steps"], 1)), "rad/s**2")

    def pressure_ripple(self, where: str = "motor", kind: str = "rms", above=None) -> pint.Quantity:
        """The pressure's ripple over the settled part at the motor's inlet (``where`` = "motor") or at the standpipe
        ("standpipe", what a mud-pulse telemetry receiver there sees of the motor): its rms (``kind`` = "rms") or
        its peak to peak ("peak-to-peak"), psi, of the record (every 2 ms) without its content below ``above``
        (default 5 Hz: the mud line's slow surges, its half-wave modes from 0.45 Hz, below the motors' pulses, 20 Hz
        and more at their speeds here; 0 Hz keeps all but the mean)."""
        series = {"motor": self.inlet_pressure, "standpipe": self.standpipe_pressure}
        if where not in series:
            raise ValueError(f"where = {where!r} is not one of 'motor' and 'standpipe'")
        if kind not in ("rms", "peak-to-peak"):
            raise ValueError(f"kind = {kind!r} is not one of 'rms' and 'peak-to-peak'")
        f_low = 5.0 if above is None else float(arg(above, "above", "f_n", low=0.0, low_inclusive=True))
        x = self.settled(series[where].to("psi").m)
        t = self.settled(self.time.to("s").m)
        x = x - np.mean(x)
        if f_low > 0 and x.size > 2:
            spectrum = np.fft.rfft(x)
            spectrum[np.fft.rfftfreq(x.size, t[1] - t[0]) < f_low] = 0.0
            x = np.fft.irfft(spectrum, x.size)
            # the filter's ringing at the record's ends (it is not periodic): a period of the cut-off off each end
            edge = min(int(math.ceil(1 / (f_low * (t[1] - t[0])))), x.size // 4)
            x = x[edge:x.size - edge]
        return Q_(float(np.sqrt(np.mean(x**2)) if kind == "rms" else np.ptp(x)), "psi")

    def peak(self, name: str) -> pint.Quantity:
        key = {"bit": "bit_acc_max", "housing": "housing_acc_max"}[name]
        return Q_(self.stats[key], "rad/s**2")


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


def wall_friction_si(wall: Wall, h) -> np.ndarray:
    """The static wall friction (N m) at each node of a string of elements ``h`` (m, from the top): each element's
    own, its friction per metre at its midpoint times its length, half on each of its two nodes."""
    h = np.asarray(h, float)
    x = np.concatenate([[0.0], np.cumsum(h)])
    own = np.array([float(wall.static_per_length(mid)) for mid in 0.5 * (x[:-1] + x[1:])]) * h
    fs = np.zeros(h.size + 1)
    fs[:-1] += own / 2
    fs[1:] += own / 2
    return fs


def stall_hold() -> pint.Quantity:
    """How long the bit stays at rest from its motor's reaching its rating for a stall (``data/dynamics.toml``)."""
    from .motors import design
    return design()["stall_hold"].value.to("s")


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


def bit_inertia_si() -> float:
    """The bit's inertia (kg m^2, ``data/dynamics.toml``): without a motor it turns with the housing."""
    from .motors import design
    return float(design()["bit_inertia"].value.to("kg*m**2").m)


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


def table_exit(table: MotorTable, stats: dict) -> str | None:
    """The text of a run's :class:`TableRangeWarning` from its statistics (None if the motor stayed in its table):
    when its speed first went above the table's top speed and the largest it reached, and likewise for the
    differential pressure and the table's pressure grid."""
    parts = []
    if stats["overspeed_first"] >= 0:
        parts.append(f"from {sigfig(stats['overspeed_first'], 3)} s its speed on the housing is above the table's top "
                     f"speed of {sigfig(Q_(table.max_speed, 'rad/s').to('rpm').m)} rpm, reaching "
                     f"{sigfig(Q_(stats['overspeed_peak'], 'rad/s').to('rpm').m, 3)} rpm")
    if stats["overpressure_first"] >= 0:
        parts.append(f"from {sigfig(stats['overpressure_first'], 3)} s its differential pressure is above the "
                     f"table's top pressure of {sigfig(Q_(table.dp[-1], 'Pa').to('psi').m)} psi, reaching "
                     f"{sigfig(Q_(stats['overpressure_peak'], 'Pa').to('psi').m, 3)} psi")
    if not parts:
        return None
    return (f"motor {table.name!r} left its table: " + "; ".join(parts) + " (the table holds its edge's torque and "
            "flow beyond it: the run is not the motor's model from then on)")


def quasi_steady(sim: Simulation, table: MotorTable) -> dict:
    """How far a simulation leaves the tables' assumption that each chamber fills at a constant speed: the change
    of the motor's speed within one stroke (beta of rotor angle: (max - min) / mean over each window of a stroke's
    duration at the mean speed; its 99th percentile over the settled part), the table's sensitivity of the mean
    torque to speed at the mean point ((omega / T) dT/domega), and their product, the order of the torque's
    error."""
    w = sim.settled(sim.motor_speed.to("rad/s").m)
    t = sim.settled(sim.time.to("s").m)
    mean_w = float(np.mean(w)) if w.size else 0.0
    nan = {"speed_change_per_stroke": math.nan, "torque_sensitivity": math.nan, "torque_error": math.nan}
    if t.size < 3 or mean_w <= 0:
        return nan
    n = max(2, int(round(table.stroke_angle / mean_w / (t[1] - t[0]))) + 1)
    if n > w.size:
        return nan
    windows = np.lib.stride_tricks.sliding_window_view(w, n)
    eps = float(np.percentile((windows.max(axis=1) - windows.min(axis=1)) / mean_w, 99))
    dp = float(sim.mean_differential_pressure.to("Pa").m)
    h = 0.05 * mean_w
    T = table.mean_torque_si(mean_w, dp)
    sens = abs((table.mean_torque_si(mean_w + h, dp) - table.mean_torque_si(mean_w - h, dp)) / (2 * h) * mean_w / T)
    return {"speed_change_per_stroke": eps, "torque_sensitivity": sens, "torque_error": eps * sens}


def describe(sim: Simulation) -> str:
    """One line of a simulation's key numbers (3-4 significant digits), for the printed summaries: the means, the
    motor's rating, and the time held at it (and the stall, or the touches) if the run reached it, and whether the
    motor left its table."""
    if sim.rating is None:
        rated = ""
    elif sim.above_rating:
        rated = (f" of its {sigfig(sim.relief_pressure.m)} psi rating, AT ITS RATING for "
                 f"{sigfig(sim.time_at_rating.to('s').m, 3)} s")
    else:
        rated = f" of its {sigfig(sim.relief_pressure.m)} psi rating"
    touched = (f", {sim.touches} touch{'es' if sim.touches > 1 else ''} of its rating "
               f"({sigfig(sim.touch_time.to('s').m, 2)} s)" if sim.touches else "")
    return (f"{sim.motor}: bit {sigfig(sim.mean_bit_speed.m)} rpm (motor {sigfig(sim.mean_motor_speed.m)} rpm), "
            f"dp {sigfig(sim.mean_differential_pressure.m)} psi{rated}, stick-slip index "
            f"{sigfig(sim.stick_slip_index)}, ROP {sigfig(sim.rate_of_penetration.m)} ft/hr, bit acceleration rms "
            f"{sigfig(sim.rms('bit').m)} rad/s^2{', STALLED' if sim.stalled else ''}{touched}"
            f"{', LEFT ITS TABLE' if sim.table_exit else ''}")
