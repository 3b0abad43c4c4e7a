"""A drilling run's record: :class:`Simulation` (quantities), its measures over the settled part, and what it says.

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
from dataclasses import dataclass, field

import numpy as np
import pint

from ..core.quantities import arg
from ..core.units import Q_, sigfig
from ..rating import Rating
from .motors import MotorTable

__all__ = ["Simulation", "TableRangeWarning", "describe", "quasi_steady", "stall_hold", "table_exit"]


class TableRangeWarning(RuntimeWarning):
    """A motor left its table's range in a run: its speed on the housing above the table's top speed, or its
    differential pressure above the table's pressure grid. The table holds its edge's torque and flow beyond it, so
    that the run past that time is not the motor's model. Raised once per run by :func:`drill`, naming the time, the
    value reached and the table's limit."""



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


def stall_hold() -> pint.Quantity:
    """How long the bit stays at rest from its motor's reaching its rating for a stall (``data/dynamics.toml``)."""
    from .motors import design
    return design()["stall_hold"].value.to("s")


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
