"""Studies on the motor: operating maps on any Executor, convergence, the valve study, the gaps' regime."""

from __future__ import annotations

import math
import sys
from concurrent.futures import Executor
from dataclasses import dataclass

import numpy as np
import pint

from ..core.quantities import arg, speed
from ..core.units import Q_
from .model import ChamberMotor, MotorModel
from .results import Run

__all__ = ["StudyRow", "angle_map", "convergence", "gap_study", "operating_map", "recommended_valves", "valve_study"]


def _nan(x):
    return math.nan if x is None else x


#: The operating map's fields: each one's name in the returned dict, its unit (None: a plain number), and how it is
#: read off a Run. A column of the map is a list of rows of these, in this order; the map is assembled by name.
MAP_FIELDS = (
    ("mean_torque", "ft*lbf", lambda run: run.mean_torque.to("ft*lbf").m),
    ("mean_supply_flow", "gpm", lambda run: run.mean_supply_flow.to("gpm").m),
    ("efficiency", None, lambda run: _nan(run.efficiency)),
    ("min_pressure", "psi", lambda run: run.min_pressure.to("psi").m),
    ("volumetric_efficiency", None, lambda run: _nan(run.volumetric_efficiency)),
    ("mechanical_efficiency", None, lambda run: _nan(run.mechanical_efficiency)),
    ("motoring", None, lambda run: float(run.regime == "motor")),
    ("max_cavity_fraction", None, lambda run: run.max_cavity_fraction),
    ("piston_reynolds", None, lambda run: max(v for k, v in run.gap_reynolds.items() if k != "gland")),
    ("gland_reynolds", None, lambda run: run.gap_reynolds["gland"]),
    ("port_mach", None, lambda run: run.port_mach),
    ("port_cavitation_number", None, lambda run: run.port_cavitation_number),
)


def _solve_column(args):
    """One supply pressure at every speed (a column of the map): a row of :data:`MAP_FIELDS` per speed."""
    model, speeds, ps, pe, rtol = args
    out = []
    for n in speeds:
        # Each point from a cold start: its quarter-period warm-up costs less than a whole half-period from
        # the last point's state, and lands as close to the periodic state.
        run = model.simulate(Q_(n, "rpm"), Q_(ps, "psi"), Q_(pe, "psi"), rtol=rtol,
                             periodic_tol=max(1e-6, 10 * rtol), points=61, warn=False)
        out.append(tuple(read(run) for _, _, read in MAP_FIELDS))
    return out


def operating_map(model: ChamberMotor, rotary_speeds, supply_pressures, exhaust_pressure,
                  executor: Executor | None = None, progress: bool | None = None, rtol: float = 1e-5):
    """Solve a grid of operating points (speed x supply pressure); ``executor`` is any
    ``concurrent.futures.Executor`` (a process pool, or a Dask cluster's ``get_executor()``).

    Returns a dict of arrays (shape speeds x pressures): mean torque (ft*lbf), mean supply flow (gpm), the
    overall, volumetric and mechanical efficiencies (NaN where they leave (0, 1]: braking, underfilled), the
    least chamber pressure (psi), ``motoring`` (True where the motor runs as a motor, False where it brakes),
    the largest cavity fraction, the gaps' largest Reynolds numbers, the ports' jet Mach number and their least
    cavitation number (what decides the laws: ``piston_reynolds`` is the largest of the gaps across the piston,
    the rotary module's blades and hub); and the grid. ``model`` is any :class:`.model.ChamberMotor`: the axial
    :class:`MotorModel` or the rotary :class:`pmcalc.control_volume.RotaryMotorModel`.
    ``progress`` shows a text progress line: by default when the output is a terminal (an interactive sweep),
    never in the book build or a test; ``progress=True`` asks for it in a notebook. The solver
    tolerance is ``rtol``, the periodicity's ``max(1e-6, 10 rtol)``. The default 1e-5 keeps the means within
    2e-4 (torque) and 5e-4 (flow) of single solves at rtol 1e-7 for the design and for the chapter's large-port
    valves (a test checks both); 1e-4 is faster but lets the mean flow of the large-port valves drift by 0.2 %.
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
    arr = np.array(columns).transpose(1, 0, 2)  # (speeds, pressures, fields)
    out = {"rotary_speed": Q_(speeds, "rpm"), "supply_pressure": Q_(pressures, "psi"),
           "differential_pressure": Q_(pressures - pe, "psi")}
    for k, (name, unit, _) in enumerate(MAP_FIELDS):
        out[name] = arr[..., k] if unit is None else Q_(arr[..., k], unit)
    out["motoring"] = out["motoring"] > 0.5
    return out


def _solve_angle_column(args):
    """One supply pressure at every speed: the angle-resolved torque and supply flow (SI)."""
    model, speeds, ps, pe, rtol, points = args
    torque, flow, motoring = [], [], []
    for n in speeds:
        run = model.simulate(Q_(n, "rpm"), Q_(ps, "psi"), Q_(pe, "psi"), rtol=rtol,
                             periodic_tol=max(1e-6, 10 * rtol), points=points, warn=False)
        torque.append(run.torque.to("N*m").m)
        flow.append(run.supply_flow.to("m**3/s").m)
        motoring.append(run.regime == "motor")
    return torque, flow, motoring


def angle_map(model: MotorModel, rotary_speeds, supply_pressures, exhaust_pressure, *, points: int = 361,
              executor: Executor | None = None, rtol: float = 1e-6) -> dict:
    """The rotor torque and the supply flow at every rotor angle of a revolution, on a grid of speeds x supply
    pressures: what a drillstring simulation interpolates (:mod:`pmcalc.dynamics`). ``executor`` is any
    ``concurrent.futures.Executor``.

    Returns quantities: ``theta`` (points, one revolution), ``rotary_speed``, ``differential_pressure``,
    ``torque`` and ``supply_flow`` of shape (speeds, pressures, points), and ``motoring`` (speeds, pressures).
    """
    given = rotary_speeds if isinstance(rotary_speeds, pint.Quantity) else Q_(np.asarray(rotary_speeds, float), "rpm")
    speeds = np.atleast_1d(np.asarray(speed(given)) * 60 / (2 * math.pi))
    pe = float(Q_(arg(exhaust_pressure, "exhaust_pressure", "P_e"), "Pa").to("psi").m)
    pressures = np.atleast_1d(Q_(arg(supply_pressures, "supply_pressures", "P_s"), "Pa").to("psi").m)
    if speeds.size == 0 or pressures.size == 0:
        raise ValueError(f"rotary_speeds ({speeds.size}) and supply_pressures ({pressures.size}) must not be empty")
    jobs = [(model, [float(n) for n in speeds], float(p), pe, rtol, points) for p in pressures]
    runner = executor.map if executor is not None else map
    columns = list(runner(_solve_angle_column, jobs))
    torque = np.array([c[0] for c in columns]).transpose(1, 0, 2)
    flow = np.array([c[1] for c in columns]).transpose(1, 0, 2)
    motoring = np.array([c[2] for c in columns]).T
    return {"theta": Q_(np.linspace(0.0, 360.0, points), "deg"), "rotary_speed": Q_(speeds, "rpm"),
            "differential_pressure": Q_(pressures - pe, "psi"), "torque": Q_(torque, "N*m"),
            "supply_flow": Q_(flow, "m**3/s"), "motoring": motoring}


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
    efficiency: float | None
    solve_seconds: float
    max_cavity_volume: pint.Quantity = Q_(0.0, "in**3")
    #: The laws that do not hold at the row's point (:attr:`Run.laws`): a study shows them instead of warning.
    laws_failed: tuple = ()
    port_cavitation_number: float = math.inf


def _row(parameter, value, run: Run) -> StudyRow:
    return StudyRow(parameter, value, run.mean_torque, run.ripple, run.max_pressure,
                    run.min_pressure, run.mean_supply_flow, run.losses["throttling"], run.efficiency,
                    run.solve_seconds, run.max_cavity_volume, tuple(k for k, v in run.laws.items() if not v),
                    run.port_cavitation_number)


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
        # a study explores past the laws' ranges on purpose: each row names the laws that fail (laws_failed)
        out[name] = [_row(name, v, model.with_(**{name: v}).simulate(rotary_speed, supply_pressure, exhaust_pressure,
                                                                   warn=False)) for v in values]
    return out


def recommended_valves(study: dict[str, list[StudyRow]], model: MotorModel, min_gain: float = 0.005,
                       max_ripple: float | None = None) -> dict:
    """Per parameter, the value of the highest overall efficiency, among those at which the motor runs as a
    motor without cavitating, whose torque ripple is at most
    ``max_ripple`` (default: the least ripple of the sweep plus 5 percentage points), kept only if it beats the
    model's own value by more than ``min_gain`` in efficiency (smaller gains are within the model's sensitivity
    to its orifice transition): the valve design the rest of the report uses."""
    best = {}
    for name, rows in study.items():
        limit = (min(r.ripple for r in rows) + 0.05) if max_ripple is None else max_ripple
        # Only values at which the motor runs as a motor and no chamber cavitates are candidates.
        sound = [r for r in rows if r.efficiency is not None and r.max_cavity_volume.m <= 0.001 * _chamber(model)]
        ok = [r for r in sound if r.ripple <= limit] or sound
        if not ok:
            best[name] = getattr(model, name)
            continue
        top = max(ok, key=lambda r: r.efficiency)
        current = getattr(model, name)
        here = [r for r in rows if abs((r.value - current).m) < 1e-12 and r.efficiency is not None]
        keep = bool(here) and top.efficiency - here[0].efficiency <= min_gain
        best[name] = current if keep else top.value
    return best


def _chamber(model: MotorModel) -> float:
    """A chamber's largest volume (in**3): the scale of a cavity that counts."""
    return (model.dead_volume + model.module.piston_area * model.module.cam.stroke).to("in**3").m


def gap_study(model: MotorModel, temperatures, rotary_speed, supply_pressure, exhaust_pressure) -> list[dict]:
    """Per temperature: the gaps' largest Reynolds numbers and regimes, and the motor's leakage, mean flow and
    torque with the all-regime gap law against the laminar one (the textbook annulus)."""
    rows = []
    for t in temperatures:
        runs = {law: model.with_(temperature=t, gap_law=law).simulate(rotary_speed, supply_pressure,
                                                                        exhaust_pressure)
                for law in ("regimes", "laminar")}
        r, lam = runs["regimes"], runs["laminar"]
        rows.append(dict(temperature=t, piston_reynolds=r.gap_reynolds["piston"],
                         gland_reynolds=r.gap_reynolds["gland"], piston_regime=r.gap_regimes["piston"],
                         gland_regime=r.gap_regimes["gland"],
                         laminar_piston_reynolds=lam.gap_reynolds["piston"],
                         laminar_gland_reynolds=lam.gap_reynolds["gland"],
                         leakage=r.leakage_flows["piston"] + r.leakage_flows["gland"],
                         laminar_leakage=lam.leakage_flows["piston"] + lam.leakage_flows["gland"],
                         volumetric_efficiency=r.volumetric_efficiency,
                         laminar_volumetric_efficiency=lam.volumetric_efficiency,
                         mean_torque=r.mean_torque, efficiency=r.efficiency, laminar_efficiency=lam.efficiency,
                         run=r))
    return rows
