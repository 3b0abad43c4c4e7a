"""The motors between the housing and the bit, as tables the drillstring simulation interpolates.

Every motor is tabulated the same way: its rotor torque T(phi, omega, dp) and the flow it draws Q(phi, omega,
dp), on a grid of rotor angle relative to the housing phi (one revolution), relative speed omega and
differential pressure dp. The simulation interpolates them (linear in each direction) at every step; the
reaction torque acts on the housing.

- **The piston motors**, the axial motor (chapters 3-5: the paper's design as the data assume it, and the report's
  design, :func:`pmcalc.design.report_design`) and the rotary pair (two of chapter 9's rotary modules
  phased on one rotor: its ports, end clearance, leakage, the rotary piston's inertia and the friction of its
  screw, thrust bearings and spline): each one's control-volume model (:class:`pmcalc.control_volume.MotorModel`,
  :class:`pmcalc.control_volume.RotaryMotorModel`, both a :class:`pmcalc.control_volume.ChamberMotor`) solved once at
  each
  (omega, dp) of the grid (:func:`pmcalc.control_volume.angle_map`), its torque and supply flow at every rotor
  angle (:func:`chamber_table`). The table is quasi-steady in speed: each point is the periodic state at a
  constant speed, good while the speed changes little over the time the chambers take to fill (the simulation
  reports the ratio). Below its lowest solved speed the motor is at rest as far as the chambers are concerned:
  the torque is that speed's (quasi-static) and the flow is its leakage (the flow less the displaced flow, kept
  at omega = 0); at dp = 0 both are extrapolated linearly from the two lowest pressures.
- **The PDM** (chapter 2's 288-56-3): T = eta_m D_m dp / (2 pi) r(phi), Q = D_m N r(phi) + C_s dp, with the ripple
  of its Moineau section r(phi) = 1 + a cos(n phi) (:func:`pdm_ripple`). A displacement machine's torque at a
  constant differential pressure is the pressure times its instantaneous displacement per radian, and its displaced
  flow at a constant speed the speed times the same (Sliwinski 2025, measured on a satellite motor): the torque and
  the displaced flow pulse together, by the same fraction, the slip does not. The order n of an n_r:n_s section
  (n_s = n_r + 1) is n_r n_s per revolution (:func:`moineau_order`); the amplitude a is assumed
  (``data/pdm_models.toml``). The mean over a revolution is the linear motor's exactly, on a grid of 12 angles per
  ripple period. Its lateral excitation, the rotor's nutation, is :func:`pdm_lateral`'s.
- **The ideal motor**: T = D dp / (2 pi), Q = D N, the drillstring codes' motor (speed = flow x revolutions
  per gallon once the column is at rest).

**The relief pressure.** Each table carries the differential pressure at which the driller (or the pumps'
relief) holds the motor: its rating at the table's temperature (:func:`pmcalc.rating.rating`), the one verdict
on the motor's strength. A piston motor's rating is the largest continuous pressure at which every strength check
of :mod:`pmcalc.strength` holds on its control-volume solution; the PDM's is its maker's operating differential
pressure. The PDM keeps no separate stall pressure: its linear torque and slip have no stall of their own (the
seal lines' breakdown at the maker's stall, twice the rating, is not in the model), so a stall is what the
simulation finds, the motor's torque at its relief falling short of the bit's. Above its elastomer's limit the PDM
is not rated and has no table. The ideal motor, a reference without a strength, has no rating and no relief.

**Precomputed.** The piston motors' tables at the design's temperature (117 control-volume solves and a rating
each) are stored in ``data/motor_tables.json`` by ``tools/drilling_maps.py``, exact (float64), stamped with
:func:`tables_hash` (the data's numbers, the source of every layer below the dynamics and of this module, the
libraries' versions): :func:`motor` reads them while the stamp is current and computes them otherwise
(:func:`compute_table`), and a test compares the stored tables with computed ones number for number.

The SI core is :class:`MotorTable`; :func:`motor` builds the report's motors by name.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import cache

import numpy as np

from .. import pdm as pdm_models
from ..control_volume import ChamberMotor, MotorModel, angle_map
from ..control_volume import design as cv_design
from ..control_volume.rotary import RotaryMotorModel
from ..core.data import Parameter, load_parameters, report_design_overrides
from ..core.quantities import arg
from ..core.units import Q_, sigfig
from ..rating import Rating, rating

__all__ = ["MOTORS", "PISTON_MOTORS", "STORED_MOTORS", "MotorTable", "StaleTablesError", "chamber_table",
           "compute_table", "design", "ideal_table", "load_tables", "moineau_order", "motor", "pdm_ripple", "pdm_table",
           "report_design_name", "save_tables", "table_name", "tables_hash"]

PSI = 6894.757293168361
RPM = 2 * math.pi / 60


@cache
def design() -> dict[str, Parameter]:
    """The drilling data: bit, rotor inertias, the PDM's rotor (``data/dynamics.toml``, cached)."""
    return load_parameters("dynamics.toml")


def _si(key: str, unit: str) -> float:
    return float(design()[key].value.to(unit).m)


@dataclass(frozen=True)
class MotorTable:
    """A motor as the simulation sees it (SI floats): torque and drawn flow on a grid of rotor angle phi (one
    revolution, uniform, end point included), relative speed omega (rad/s, from 0) and differential pressure
    dp (Pa, from 0); the rotor's inertia with the bit; the relief pressure (Pa), the differential pressure at
    which the driller holds it (its rating; inf for a motor without one); its displacement per revolution
    (m**3) and the excitation orders of its torque. ``rating`` is the :class:`pmcalc.rating.Rating` the relief
    pressure is (None for the ideal motor)."""

    name: str
    phi: np.ndarray
    omega: np.ndarray
    dp: np.ndarray
    torque: np.ndarray  # (phi, omega, dp) N m
    flow: np.ndarray  # (phi, omega, dp) m**3/s
    rotor_inertia: float
    relief_pressure: float
    displacement: float
    kind: str = "table"
    provenance: dict = field(default_factory=dict, compare=False)
    #: The rotor angle over which a chamber fills (a module's stroke, pi / m): the table's periodic states hold
    #: while the speed changes little over it (NaN for the PDM and the ideal motor, tabulated without chambers).
    stroke_angle: float = math.nan
    rating: Rating | None = field(default=None, compare=False)

    def __post_init__(self):
        shape = (self.phi.size, self.omega.size, self.dp.size)
        if self.torque.shape != shape or self.flow.shape != shape:
            raise ValueError(f"motor {self.name!r}: torque {self.torque.shape} and flow {self.flow.shape} must be "
                             f"(phi, omega, dp) = {shape}")
        if not (self.omega[0] == 0 and self.dp[0] == 0 and np.all(np.diff(self.omega) > 0)
                and np.all(np.diff(self.dp) > 0)):
            raise ValueError(f"motor {self.name!r}: the speed and pressure grids must rise from 0")
        if not (abs(self.phi[0]) < 1e-12 and abs(self.phi[-1] - 2 * math.pi) < 1e-9):
            raise ValueError(f"motor {self.name!r}: the angle grid must span one revolution, ends included")
        if not np.all(np.isfinite(self.torque)) or not np.all(np.isfinite(self.flow)):
            raise ValueError(f"motor {self.name!r}: the table holds a non-finite torque or flow")
        if not self.relief_pressure > 0:
            raise ValueError(f"motor {self.name!r}: relief pressure {sigfig(self.relief_pressure / PSI)} psi is "
                             "outside the valid range (0, inf] psi (a motor not rated cannot run)")
        if math.isfinite(self.relief_pressure) and self.relief_pressure > self.dp[-1]:
            raise ValueError(f"motor {self.name!r}: the pressure grid ends at {sigfig(self.dp[-1] / PSI)} psi, "
                             f"below the relief pressure {sigfig(self.relief_pressure / PSI)} psi it must reach")
        if self.rating is not None and not math.isclose(self.relief_pressure,
                                                        float(self.rating.pressure.to("Pa").m), rel_tol=1e-12):
            raise ValueError(f"motor {self.name!r}: relief pressure {sigfig(self.relief_pressure / PSI)} psi is not "
                             f"its rating {sigfig(self.rating.pressure.to('psi').m)} psi")
        # one memory layout for every table: numba compiles the simulation's step once per layout of its arrays
        # (on a fresh clone some 6 s more for a second one); the builders below hand over C-ordered arrays
        for key in ("torque", "flow"):
            if not getattr(self, key).flags.c_contiguous:
                raise ValueError(f"motor {self.name!r}: its {key} table must be C-ordered "
                                 "(numpy.ascontiguousarray): the drilling step is compiled for that layout")

    @property
    def max_speed(self) -> float:
        return float(self.omega[-1])

    def mean_torque_si(self, omega: float, dp: float) -> float:
        """The torque's mean over a revolution at (omega, dp), interpolated (N m; trapezoid on the uniform grid)."""
        return float(_mean_over_angle(self.torque, self.omega, self.dp, omega, dp))

    def mean_flow_si(self, omega: float, dp: float) -> float:
        """The drawn flow's mean over a revolution at (omega, dp) (m**3/s)."""
        return float(_mean_over_angle(self.flow, self.omega, self.dp, omega, dp))

    def speed_at_si(self, flow: float, dp: float) -> float:
        """The steady relative speed (rad/s) at which the motor draws ``flow`` at ``dp``: the root of the mean
        drawn flow (it rises with speed), 0 if the leakage alone takes it."""
        if self.mean_flow_si(0.0, dp) >= flow:
            return 0.0
        if self.mean_flow_si(self.max_speed, dp) < flow:
            raise ValueError(f"flow {flow:.4g} m**3/s is beyond motor {self.name!r}'s table at {dp / PSI:.4g} psi")
        lo, hi = 0.0, self.max_speed
        for _ in range(80):
            mid = 0.5 * (lo + hi)
            lo, hi = (mid, hi) if self.mean_flow_si(mid, dp) < flow else (lo, mid)
        return 0.5 * (lo + hi)

    def orders(self, omega: float, dp: float, count: int = 3):
        """The torque's largest harmonics over a revolution at (omega, dp), interpolated there: (orders, amplitudes
        in N m); empty for a motor without ripple. The orders excite the string at order x the relative speed."""
        t = _at(self.torque, self.omega, self.dp, omega, dp)[:-1]
        amplitude = 2 * np.abs(np.fft.rfft(t)) / t.size
        top = [int(i) for i in np.argsort(amplitude[1:])[::-1][:count] + 1 if amplitude[i] > 1e-6 * abs(t.mean())]
        return np.array(top, dtype=int), amplitude[top]


def _at(table, omega_grid, dp_grid, omega, dp):
    """A (phi, omega, dp) table's profile over the angle at (omega, dp), bilinear in both (clamped to the grid)."""
    w = np.clip(omega, omega_grid[0], omega_grid[-1])
    p = np.clip(dp, dp_grid[0], dp_grid[-1])
    j = int(np.clip(np.searchsorted(omega_grid, w) - 1, 0, omega_grid.size - 2))
    k = int(np.clip(np.searchsorted(dp_grid, p) - 1, 0, dp_grid.size - 2))
    a = (w - omega_grid[j]) / (omega_grid[j + 1] - omega_grid[j])
    b = (p - dp_grid[k]) / (dp_grid[k + 1] - dp_grid[k])
    return ((1 - a) * (1 - b) * table[:, j, k] + a * (1 - b) * table[:, j + 1, k] + (1 - a) * b * table[:, j, k + 1]
            + a * b * table[:, j + 1, k + 1])


def _mean_over_angle(table, omega_grid, dp_grid, omega, dp):
    """The trapezoid over the uniform angle grid of the profile at (omega, dp)."""
    x = _at(table, omega_grid, dp_grid, omega, dp)
    return 0.5 * (x[:-1] + x[1:]).mean()


def _linear_table(name, displacement, efficiency, slip, rotor_inertia, relief_pressure, max_speed, max_dp, kind,
                  provenance, rated=None, ripple=(0, 0.0)):
    """T = eta D dp / 2 pi r(phi), Q = D omega / 2 pi r(phi) + C_s dp with r = 1 + a cos(n phi), ``ripple`` = (n, a):
    bilinear in (omega, dp), so a 2 x 2 grid there is exact; without a ripple three angles, with one 12 per period."""
    order, amplitude = ripple
    cells = 2 if order == 0 else 12 * order
    phi = np.linspace(0.0, 2 * math.pi, cells + 1)
    r = 1 + amplitude * np.cos(order * phi)
    omega, dp = np.array([0.0, max_speed]), np.array([0.0, max_dp])
    W, P = np.meshgrid(omega, dp, indexing="ij")
    torque = r[:, None, None] * (efficiency * displacement * P / (2 * math.pi))[None]
    flow = r[:, None, None] * (displacement * W / (2 * math.pi))[None] + slip * P[None]
    return MotorTable(name, phi, omega, dp, np.ascontiguousarray(torque), np.ascontiguousarray(flow), rotor_inertia,
                      relief_pressure, displacement, kind, provenance, rating=rated)


def ideal_table(displacement: float, rotor_inertia: float, name: str = "ideal motor",
                max_speed: float = 2000 * RPM, max_dp: float = 3000 * PSI) -> MotorTable:
    """A lossless displacement motor of ``displacement`` m**3/rev: T = D dp / 2 pi, Q = D N (no rating, no relief)."""
    return _linear_table(name, displacement, 1.0, 0.0, rotor_inertia, math.inf, max_speed, max_dp, "ideal",
                         {"model": "lossless: T = D dp / 2 pi, Q = D N"})


def moineau_order(lobes: str) -> int:
    """The order per output revolution of the torque and flow ripple of a Moineau section of ``lobes`` = "n_r:n_s"
    (rotor and stator lobes, n_s = n_r + 1): n_r n_s. The rotor turns once on the stator per output revolution while
    its axis orbits n_r times the other way (:func:`pdm_lateral`); turning the picture by one stator lobe, 2 pi / n_s,
    and the rotor by one of its lobes, 2 pi / n_r, leaves the section as it was, so that its geometry, and with it the
    instantaneous displacement, repeats every 2 pi / (n_r n_s) of rotor angle (n_r and n_r + 1 are coprime). The orbit
    motor, the same hypocycloid pair with its stator fixed, displaces 6 x 7 = 42 tooth gaps a revolution (HAWE
    Hydraulik, Fluidlexikon, "Orbitmotor").

    >>> moineau_order("5:6"), moineau_order("1:2"), moineau_order("7:8")
    (30, 2, 56)
    """
    try:
        n_r, n_s = (int(x) for x in str(lobes).split(":"))
    except ValueError:
        raise ValueError(f"lobes = {lobes!r} is not of the form 'n_r:n_s' (rotor and stator lobes)") from None
    if not (n_r >= 1 and n_s == n_r + 1):
        raise ValueError(f"lobes = {lobes!r}: a Moineau section has one stator lobe more than its rotor's "
                         "(n_s = n_r + 1)")
    return n_r * n_s


def pdm_ripple(motor: pdm_models.PDM) -> tuple[int, float, Parameter]:
    """The PDM's ripple: its order (:func:`moineau_order` of its lobes), its amplitude (the first harmonic over the
    mean, a fraction) and the data entry that gives it (``data/pdm_models.toml``, ``<motor>.torque_ripple``)."""
    key = f"{motor.name}.torque_ripple"
    entry = load_parameters("pdm_models.toml").get(key)
    if entry is None:
        raise ValueError(f"PDM {motor.name}: no {key!r} in data/pdm_models.toml: its torque ripple is not given")
    return moineau_order(motor.lobes), float(entry.value.to("").m), entry


def pdm_table(motor: pdm_models.PDM, rotor_inertia: float, temperature=None, max_speed: float = 1000 * RPM,
              max_dp: float = 3000 * PSI, ripple: float | None = None) -> MotorTable:
    """The PDM of chapter 2: its torque line and its slip, with its Moineau section's ripple (``ripple``, a
    fraction of the mean; default :func:`pdm_ripple`'s, 0 for none) at the order of its lobes; its relief pressure
    its rating at ``temperature`` (default: the control-volume design's, ``data/control_volume.toml``), the maker's
    operating differential pressure. Raises ValueError above its elastomer's limit, where it is not rated."""
    p = motor.parameters_si
    r = rating(motor, _temperature(temperature))
    if not r.rated:
        raise ValueError(f"PDM {motor.name} has no table at {sigfig(r.temperature.to('degC').m)} C: {r.binding}")
    order, amplitude, entry = pdm_ripple(motor)
    if ripple is not None:
        amplitude = float(ripple)
    if not 0 <= amplitude < 1:
        raise ValueError(f"ripple = {amplitude!r} is outside the valid range [0, 1) (a fraction of the mean torque)")
    source = f"{sigfig(100 * amplitude)} % at order {order} ({motor.lobes} lobes: n_r n_s), {entry.provenance}"
    return _linear_table(f"PDM {motor.name}", p["D_m"], p["eta_m"], p["C_s"], rotor_inertia,
                         float(r.pressure.to("Pa").m), max_speed, max_dp, "pdm",
                         {"model": "chapter 2: T = eta_m D_m dp / 2 pi r(phi), Q = D_m N r(phi) + C_s dp, "
                                   "r = 1 + a cos(n phi)", **motor.provenance, "torque ripple": source},
                         rated=r, ripple=(order if amplitude > 0 else 0, amplitude))


def table_name(model: ChamberMotor) -> str:
    """The name a piston motor's table goes by: "axial motor, 3 modules", "rotary pair (3 harmonics)" (two rotary
    modules), "rotary motor, 4 modules"."""
    if isinstance(model, RotaryMotorModel):
        return (f"rotary pair ({model.rotary.harmonics} harmonics)" if model.modules == 2 else
                f"rotary motor, {model.modules} modules")
    return f"axial motor, {model.modules} modules"


def chamber_table(model: ChamberMotor, rotor_inertia: float, speeds, pressures, *, points: int = 361,
                  executor=None, rated: Rating | None = None, name: str | None = None) -> MotorTable:
    """A piston motor of the control-volume model, the axial :class:`~pmcalc.control_volume.MotorModel` or the
    rotary :class:`~pmcalc.control_volume.RotaryMotorModel`, tabulated by :func:`pmcalc.control_volume.angle_map` at the
    positive ``speeds`` (rad/s, rising) and ``pressures`` (differential, Pa, rising, positive) over the design's
    exhaust pressure, at the model's temperature; the rows at omega = 0 and dp = 0 are added as the module
    docstring says. Its relief pressure is its rating there (``rated``, else :func:`pmcalc.rating.rating` of the
    model); the pressures must reach it. ``executor`` is any ``concurrent.futures.Executor``; ``name`` is the
    table's (default :func:`table_name`)."""
    speeds, pressures = np.asarray(speeds, float), np.asarray(pressures, float)
    if speeds[0] <= 0 or pressures[0] <= 0:
        raise ValueError("chamber_table: the solved speeds and pressures must be positive (0 is added)")
    r = rating(model) if rated is None else rated
    exhaust = float(model_exhaust())
    amap = angle_map(model, Q_(speeds, "rad/s"), Q_(pressures + exhaust, "Pa"), Q_(exhaust, "Pa"), points=points,
                     executor=executor)
    t = np.moveaxis(amap["torque"].to("N*m").m, 2, 0)  # (phi, omega, dp)
    q = np.moveaxis(amap["supply_flow"].to("m**3/s").m, 2, 0)
    D = float(model.displacement.to("m**3/rev").m)  # the motor's, per revolution
    # omega = 0: the chambers at rest at the lowest speed's state; the flow is its leakage alone.
    t = np.concatenate([t[:, :1], t], axis=1)
    q = np.concatenate([q[:, :1] - D * speeds[0] / (2 * math.pi), q], axis=1)
    # dp = 0: linear extrapolation from the two lowest pressures.
    a = pressures[0] / (pressures[1] - pressures[0])
    t = np.concatenate([t[:, :, :1] - a * (t[:, :, 1:2] - t[:, :, :1]), t], axis=2)
    q = np.concatenate([q[:, :, :1] - a * (q[:, :, 1:2] - q[:, :, :1]), q], axis=2)
    phi = np.radians(amap["theta"].to("deg").m)
    rotary = isinstance(model, RotaryMotorModel)
    source = ("chapter 9: the rotary modules' control-volume model's periodic states, angle-resolved" if rotary else
              "chapters 4-5: the control-volume model's periodic states, angle-resolved")
    return MotorTable(name or table_name(model), phi, np.concatenate([[0.0], speeds]),
                      np.concatenate([[0.0], pressures]), np.ascontiguousarray(t), np.ascontiguousarray(q),
                      rotor_inertia, float(r.pressure.to("Pa").m), D,
                      "rotary" if rotary else "axial",
                      {"model": source, "braking points": int((~amap["motoring"]).sum()), "rating": str(r)},
                      stroke_angle=math.pi / model.module.cam.harmonics, rating=r)


def report_design_name(model: ChamberMotor) -> str:
    """The name the report's design's table goes by: "report's design (6 modules)"."""
    return f"report's design ({model.modules} modules)"


def model_exhaust() -> float:
    """The exhaust pressure of the control-volume design (Pa): the annulus' hydrostatic head at the motor."""
    return float(cv_design()["exhaust_pressure"].value.to("Pa").m)


def _temperature(temperature=None):
    """The run's temperature (a quantity): the one given, or the control-volume design's (the report's water)."""
    t = cv_design()["temperature"].value if temperature is None else temperature
    arg(t, "temperature", "T_f", low=0.0)
    return Q_(t).to("degC")


#: The report's motors, by name.
MOTORS = ("axial motor, 3 modules", "axial motor, 6 modules", "report's design", "rotary pair", "PDM 288-56-3",
          "ideal motor")
#: The piston motors of :data:`MOTORS`: the paper's axial motor (three and six modules), the report's design
#: (:func:`pmcalc.design.report_design`, an axial motor) and the rotary pair.
PISTON_MOTORS = MOTORS[:4]

#: The piston motors' tables' grid: speeds (rpm) and differential pressures (psi), chosen to bracket the report's
#: flows (up to 120 gpm) and, with a margin, the motors' ratings; the tests check interpolation against direct
#: solves.
CHAMBER_SPEEDS_RPM = (2, 10, 25, 50, 75, 100, 150, 200, 250, 300, 400, 500, 650)
CHAMBER_PRESSURES_PSI = (25, 100, 200, 300, 400, 500, 600, 800, 1000)


def motor(name: str, executor=None, temperature=None) -> MotorTable:
    """One of :data:`MOTORS`, built from the report's data at ``temperature`` (default: the control-volume
    design's, 20 C; cached: a piston motor's table takes some seconds). Its relief pressure is its rating there.
    A piston motor's table at the stored temperature is read from ``data/motor_tables.json`` while that file is
    current (:func:`load_tables`), else computed (:func:`compute_table`): the same table either way.

    >>> from pmcalc.dynamics import motors
    >>> m = motors.motor("PDM 288-56-3")
    >>> round(m.relief_pressure / motors.PSI), m.relief_pressure == m.rating.pressure.to("Pa").m
    (300, True)
    >>> round(m.mean_torque_si(0.0, m.relief_pressure) / 1.3558179483314, 1)  # ft*lbf at its rating
    345.0
    """
    if name not in MOTORS:
        raise ValueError(f"motor = {name!r} is not one of {', '.join(MOTORS)}")
    return _motor(name, executor, float(_temperature(temperature).m))


@cache
def _motor(name: str, executor, temperature: float) -> MotorTable:
    stored = _stored_tables()
    if stored is not None and temperature == stored[0] and name in stored[1]:
        return stored[1][name]
    return compute_table(name, executor, Q_(temperature, "degC"))


def compute_table(name: str, executor=None, temperature=None) -> MotorTable:
    """The table of :func:`motor`, computed (never read from ``data/motor_tables.json`` and not cached): each
    piston motor's control-volume solves at the grid of :data:`CHAMBER_SPEEDS_RPM` x :data:`CHAMBER_PRESSURES_PSI`
    and its rating, some seconds."""
    if name not in MOTORS:
        raise ValueError(f"motor = {name!r} is not one of {', '.join(MOTORS)}")
    T = _temperature(temperature)
    speeds, pressures = np.array(CHAMBER_SPEEDS_RPM) * RPM, np.array(CHAMBER_PRESSURES_PSI) * PSI
    if name == "report's design":  # an axial motor: its rotor's inertia scaled by its modules, as the data say
        # from data/report_design.json, which a test holds to pmcalc.design's choice (the synthesis sits above)
        model = MotorModel.from_data(temperature=T, **report_design_overrides())
        return chamber_table(model, _si("rotor_inertia_axial", "kg*m**2") * model.modules / 3, speeds, pressures,
                             executor=executor, name=report_design_name(model))
    inertia = _si(f"rotor_inertia_{name.split(',')[0].split()[0].lower()}", "kg*m**2")
    if name.startswith("axial"):
        modules = int(name.split(",")[1].split()[0])
        return chamber_table(MotorModel.from_data(modules=modules, temperature=T), inertia * modules / 3, speeds,
                             pressures, executor=executor)
    if name == "rotary pair":
        return chamber_table(RotaryMotorModel.from_data(modules=2, temperature=T), inertia, speeds, pressures,
                             executor=executor)
    if name.startswith("PDM"):
        return pdm_table(pdm_models.load(name.split()[1]), inertia, T)
    axial = MotorModel.from_data(modules=3)
    return ideal_table(float(axial.displacement.to("m**3/rev").m), inertia, name="ideal motor")


# -- the piston motors' tables, precomputed ------------------------------------------------------------------------
# Four tables of 117 control-volume solves and a rating each: some 12 s of CPU, and on a fresh clone the solver's
# compilation besides (some 25 s), in every process that drills. tools/drilling_maps.py writes them to
# data/motor_tables.json, stamped with tables_hash(); motor() reads them while the stamp is current and computes them
# otherwise (slower, never different), and tests/test_drilling_maps.py fails on a stale file and compares the stored
# tables with computed ones, number for number.

#: The file of the precomputed tables (in ``data/``), and the motors it holds: the piston motors (the PDM's and
#: the ideal motor's tables are closed forms, computed in a millisecond).
TABLES_FILE = "motor_tables.json"
STORED_MOTORS = PISTON_MOTORS
#: The layers the tables depend on: every module below the dynamics (tests/test_layers.py: a module imports only
#: from its own layer or a lower one) and this one; the modules above them (the simulation, the design, the
#: studies, the report) are left out of the hash, so that a change there leaves the tables current.
_ABOVE_TABLES = ("dynamics", "report", "design.py", "uncertainty.py", "sensitivity.py", "verdicts.py",
                 "spec_sheet.py")


class StaleTablesError(RuntimeError):
    """The stored motor tables were computed from other data, code or versions than the current ones, or are
    missing."""


def _table_sources() -> list:
    from pathlib import Path

    root = Path(__file__).resolve().parents[1]
    below = [p for p in sorted(root.rglob("*.py")) if p.relative_to(root).parts[0] not in _ABOVE_TABLES]
    return [*below, Path(__file__).resolve()]


def tables_hash() -> str:
    """A hash of everything the piston motors' tables depend on: the numbers of every data file
    (:func:`pmcalc.core.data.fingerprint`) and the report's design (``data/report_design.json``), the source of every
    module below the dynamics layer and of this one, the versions of pmcalc and of the numeric libraries (CoolProp's
    water among them), the grid and the temperature."""
    import hashlib
    import json
    from importlib.metadata import version

    from .. import __version__
    from ..core.data import data_dir, fingerprint

    root = _table_sources()[-1].parents[1]
    h = hashlib.sha256()
    names = sorted(p.name for p in data_dir().iterdir() if p.suffix in (".toml", ".csv"))
    h.update(fingerprint(*names).encode())
    h.update((data_dir() / "report_design.json").read_bytes())
    for path in _table_sources():
        h.update(str(path.relative_to(root).as_posix()).encode())
        h.update(path.read_bytes())
    libs = ("numpy", "scipy", "numba", "sympy", "pint", "CoolProp")
    h.update(json.dumps({"pmcalc": __version__, **{lib: version(lib) for lib in libs},
                         "grid": [CHAMBER_SPEEDS_RPM, CHAMBER_PRESSURES_PSI, list(STORED_MOTORS)],
                         "temperature_degC": float(_temperature().m)}).encode())
    return h.hexdigest()[:16]


def _encode(a: np.ndarray) -> dict:
    """An array as JSON: its shape and its float64 bytes (little-endian), xz-compressed and in base64: exact, and
    some 4 % of the decimal text (a revolution repeats one chamber's period, so most of a table's values recur)."""
    import base64
    import lzma

    a = np.ascontiguousarray(a, dtype="<f8")
    return {"shape": list(a.shape), "float64_xz_base64": base64.b64encode(lzma.compress(a.tobytes())).decode()}


def _decode(d: dict) -> np.ndarray:
    import base64
    import lzma

    data = np.frombuffer(lzma.decompress(base64.b64decode(d["float64_xz_base64"])), dtype="<f8")
    return data.reshape(d["shape"]).astype(float)  # a writable copy in the machine's order


def _quantity(q) -> dict:
    return {"m": float(q.m), "unit": str(q.units)}


def _table_record(t: MotorTable) -> dict:
    r = t.rating
    rating_record = {"motor": r.motor, "temperature": _quantity(r.temperature), "pressure": _quantity(r.pressure),
                     "binding": r.binding, "torque": _quantity(r.torque), "speed": _quantity(r.speed),
                     "checks": [{"name": c.name, "value": _quantity(c.value), "limit": _quantity(c.limit),
                                 "source": c.source} for c in r.checks]}
    return {"name": t.name, "phi": _encode(t.phi), "omega": _encode(t.omega), "dp": _encode(t.dp),
            "torque": _encode(t.torque), "flow": _encode(t.flow), "rotor_inertia": t.rotor_inertia,
            "relief_pressure": t.relief_pressure, "displacement": t.displacement, "kind": t.kind,
            "provenance": t.provenance, "stroke_angle": t.stroke_angle, "rating": rating_record}


def _table_from(record: dict) -> MotorTable:
    from ..strength import Check

    q = lambda d: Q_(d["m"], d["unit"])  # noqa: E731
    r = record["rating"]
    rated = Rating(r["motor"], q(r["temperature"]), q(r["pressure"]), r["binding"], q(r["torque"]), q(r["speed"]),
                   tuple(Check(c["name"], q(c["value"]), q(c["limit"]), c["source"]) for c in r["checks"]))
    return MotorTable(record["name"], _decode(record["phi"]), _decode(record["omega"]), _decode(record["dp"]),
                      np.ascontiguousarray(_decode(record["torque"])), np.ascontiguousarray(_decode(record["flow"])),
                      float(record["rotor_inertia"]),
                      float(record["relief_pressure"]), float(record["displacement"]), record["kind"],
                      dict(record["provenance"]), stroke_angle=float(record["stroke_angle"]), rating=rated)


def save_tables(tables: dict, path=None):
    """Write ``tables`` ({name: :class:`MotorTable`} of :data:`STORED_MOTORS`, as :func:`compute_table` gives them)
    with their hash to ``data/motor_tables.json`` (or ``path``); the path written."""
    import json
    from pathlib import Path

    from ..core.data import data_dir

    if list(tables) != list(STORED_MOTORS):
        raise ValueError(f"tables: {', '.join(tables)} are not the stored motors {', '.join(STORED_MOTORS)}")
    path = data_dir() / TABLES_FILE if path is None else Path(path)
    record = {"inputs_hash": tables_hash(), "temperature_degC": float(_temperature().m),
              "speeds_rpm": CHAMBER_SPEEDS_RPM, "pressures_psi": CHAMBER_PRESSURES_PSI,
              "tables": {name: _table_record(t) for name, t in tables.items()}}
    path.write_text(json.dumps(record, indent=1) + "\n")
    return path


def load_tables(path=None) -> tuple[float, dict]:
    """The stored tables: (their temperature in degC, {name: :class:`MotorTable`}); raises :class:`StaleTablesError`
    when the file is missing or stale (run ``tools/drilling_maps.py``)."""
    import json
    from pathlib import Path

    from ..core.data import data_dir

    path = data_dir() / TABLES_FILE if path is None else Path(path)
    if not path.is_file():
        raise StaleTablesError(f"{path} not found: run .venv/bin/python tools/drilling_maps.py")
    record = json.loads(path.read_text())
    if record.get("inputs_hash") != tables_hash():
        raise StaleTablesError(f"{path.name} is stale (its inputs changed): run .venv/bin/python "
                               "tools/drilling_maps.py")
    return float(record["temperature_degC"]), {name: _table_from(r) for name, r in record["tables"].items()}


@cache
def _stored_tables():
    """:func:`load_tables`, or None when the file is missing or stale (then :func:`motor` computes)."""
    try:
        return load_tables()
    except StaleTablesError:
        return None
