"""A spec sheet and a handbook chart per motor, in the form a drilling engineer reads a PDM maker's handbook.

A :class:`SpecSheet` gives, for each motor of :data:`MOTORS` (the PDM 288-56-3, the paper's axial motor of three
modules, the report's design and the rotary motor of two modules): the outer diameter, the length, the flow range,
the revolutions per gallon, the rated differential pressure at 20 C and at 300 C with the check that binds it, the
stall, the torque, speed, power and efficiency at the rating, and the temperature rating. Every number is computed by
the report's models; this module only gathers them by one rule per motor kind:

- **The PDM** is its maker's sheet: its outer diameter, rating (operating differential pressure and torque), stall
  differential pressure and torque from ``data/pdm_survey.csv`` (Raymond, Part I, sec. 2); its flow range and
  displacement, which the paper does not give, from ``data/pdm_models.toml`` (assumed, with their reasons); its
  rating and temperature limit from :mod:`pmcalc.rating` (the elastomer's 177 C, ``data/strength.toml``). Its point
  at the rating is the middle of its flow range at the operating differential pressure (:mod:`pmcalc.pdm`). Its
  length is not given by the paper or the survey, and the sheet leaves it blank.
- **A piston motor** (:class:`pmcalc.control_volume.MotorModel`, :class:`pmcalc.control_volume.RotaryMotorModel`) has no
  maker: its rating is :func:`pmcalc.rating.rating` (the largest continuous differential pressure at which every
  strength check holds, at the design's 200 rpm over its 2000 psi exhaust). Its **flow range** is the flow its
  control volume draws at its 20 C rating across the speed range a drag bit is run at, :data:`SPEED_RANGE` (the
  60-300 rpm of ``data/requirements.toml``), the top speed lowered to the highest speed it still motors at there
  (:func:`pmcalc.verdicts.max_motoring_speed`) where that is lower. Its point at the rating is the rating's own:
  200 rpm, its flow the one drawn there, inside the flow range. Its length is its modules'
  (:func:`pmcalc.design.module_length_si`; the rotary module's as :func:`pmcalc.design.evaluate_rotary` counts it)
  plus the ends (``data/design.toml``). **Stall**: a piston motor's chambers are sealed by steel clearances, not by
  an elastomer that the pressure lifts, so fed a flow it keeps turning as the load and the pressure rise until a
  strength check fails: its rating is its limit and the sheet gives no stall pressure (``stall_pressure`` None,
  ``stall_note`` saying so, with the leakage at the rating that a stall would need to take the whole flow).
  Its temperature rating is the highest of the report's temperatures (20 C and 300 C) at which it is rated.

:func:`handbook_chart_data` is the chart of a PDM handbook: torque, speed, power and overall efficiency against
differential pressure, a line per flow rate; a piston motor's every point is its control volume at that flow
(:func:`pmcalc.comparison.at_flow`: the speed at which the supply flow equals the flow), on water at 20 C.

SI floats inside (``*_si``); the sheets and the chart's arrays are quantities in oilfield units.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import cache

import numpy as np
import pint

from . import comparison, strength
from . import design as design_mod
from . import rating as rating_mod
from .control_volume import MotorModel, SolverError
from .control_volume import design as cv_design
from .control_volume.rotary import RotaryMotorModel
from .core.data import load_parameters
from .core.quantities import arg
from .core.units import Q_, sigfig
from .pdm import PDM
from .pdm import load as load_pdm

__all__ = ["MOTORS", "SPEED_RANGE", "SpecSheet", "chart_flows", "chart_pressures", "handbook_chart_data", "motor",
           "piston_point_si", "spec_sheet", "spec_sheets"]

#: The motors of the appendix, by the names the sheets carry.
MOTORS = ("PDM 288-56-3", "axial motor, 3 modules", "report's design", "rotary motor, 2 modules")

#: The speeds a drag bit is run at (data/requirements.toml ``rotary_speeds``: 60-300 rpm): a piston motor's flow
#: range is the flow it draws across them at its rating.
_SPEEDS = np.atleast_1d(load_parameters("requirements.toml")["rotary_speeds"].value.to("rpm").m)
SPEED_RANGE = (Q_(float(_SPEEDS.min()), "rpm"), Q_(float(_SPEEDS.max()), "rpm"))

#: The two temperatures of every rating: the report's 20 C and its geothermal 300 C (data/control_volume.toml).
TEMPERATURES = (Q_(20.0, "degC"), Q_(float(cv_design()["geothermal_temperature"].value.to("degC").m), "degC"))


@cache
def motor(name: str):
    """The model of the motor ``name`` (one of :data:`MOTORS`) at 20 C: a :class:`~pmcalc.pdm.PDM`, a
    :class:`~pmcalc.control_volume.MotorModel` or a :class:`~pmcalc.control_volume.RotaryMotorModel`."""
    if name == MOTORS[0]:
        return load_pdm("288-56-3")
    if name == MOTORS[1]:
        return MotorModel.from_data(modules=3)
    if name == MOTORS[2]:
        return design_mod.report_design().model
    if name == MOTORS[3]:
        return RotaryMotorModel.from_data(modules=2)
    raise ValueError(f"motor = {name!r} is not one of {', '.join(MOTORS)}")


def _model(m):
    """A motor given by name or as a model: the model."""
    if isinstance(m, str):
        return motor(m)
    if isinstance(m, PDM) or hasattr(m, "simulate"):
        return m
    raise TypeError(f"motor = {m!r} is not a motor's name ({', '.join(MOTORS)}), a PDM, a MotorModel or a "
                    "RotaryMotorModel")


@dataclass(frozen=True)
class SpecSheet:
    """A motor's spec sheet, in oilfield units (quantities; ``efficiency_at_rating`` a fraction).

    ``rating_cold`` and ``rating_hot`` are the :class:`pmcalc.rating.Rating` at 20 C and 300 C (pressure, binding
    check, torque, speed). The point at the rating (``flow_at_rating``, ``speed_at_rating``, ``torque_at_rating``,
    ``power_at_rating``, ``efficiency_at_rating``) is at the 20 C rated pressure: the PDM's at the middle of its flow
    range, a piston motor's at its rating's speed. ``length`` and ``stall_pressure``/``stall_torque`` are None where
    the motor has none (the PDM's length is not given; a piston motor has no stall, ``stall_note`` says why).
    ``notes`` gives each entry's rule or source."""

    motor: str
    kind: str
    outer_diameter: pint.Quantity
    length: pint.Quantity | None
    flow_min: pint.Quantity
    flow_max: pint.Quantity
    rev_per_gal: pint.Quantity
    rating_cold: rating_mod.Rating
    rating_hot: rating_mod.Rating
    stall_pressure: pint.Quantity | None
    stall_torque: pint.Quantity | None
    stall_note: str
    flow_at_rating: pint.Quantity
    speed_at_rating: pint.Quantity
    torque_at_rating: pint.Quantity
    power_at_rating: pint.Quantity
    efficiency_at_rating: float
    temperature_rating: pint.Quantity
    notes: dict = field(default_factory=dict, compare=False)

    @property
    def rated_pressure(self) -> pint.Quantity:
        """The rated differential pressure at 20 C (psi)."""
        return self.rating_cold.pressure

    def __str__(self) -> str:
        def q(x, unit, sig=4):
            return "not given" if x is None else f"{sigfig(x.to(unit).m, sig)} {unit}"
        hot = self.rating_hot
        return "\n".join([
            f"{self.motor} ({self.kind}): OD {q(self.outer_diameter, 'in')}, length {q(self.length, 'ft')}",
            f"  flow {sigfig(self.flow_min.to('gpm').m, 4)}-{sigfig(self.flow_max.to('gpm').m, 4)} gpm, "
            f"{sigfig(self.rev_per_gal.to('rev/gal').m, 4)} rev/gal",
            f"  rated {q(self.rating_cold.pressure, 'psi')} at 20 C ({self.rating_cold.binding}); "
            + (f"{q(hot.pressure, 'psi')} at {sigfig(hot.temperature.to('degC').m)} C ({hot.binding})" if hot.rated
               else f"none at {sigfig(hot.temperature.to('degC').m)} C ({hot.binding})"),
            f"  stall: {q(self.stall_pressure, 'psi')}, {q(self.stall_torque, 'ft*lbf')}" if self.stall_pressure
            is not None else "  stall: none (the rating is the limit)",
            f"  at the rating: {q(self.flow_at_rating, 'gpm')}, {q(self.speed_at_rating, 'rpm')}, "
            f"{q(self.torque_at_rating, 'ft*lbf')}, {q(self.power_at_rating, 'hp')}, overall efficiency "
            f"{sigfig(self.efficiency_at_rating, 3)}",
            f"  temperature rating {q(self.temperature_rating, 'degC')}",
        ])


# -- SI core ----------------------------------------------------------------------------------------------------

def _exhaust_si() -> float:
    return float(cv_design()["exhaust_pressure"].value.to("Pa").m)


def piston_point_si(model, q: float, dp: float, pe: float | None = None) -> dict | None:
    """A piston motor's point at the flow ``q`` (m**3/s) across ``dp`` (Pa) over the exhaust ``pe`` (Pa, absolute;
    default the design's): its control volume at the speed where its supply flow equals ``q``
    (:func:`pmcalc.comparison.at_flow`), as SI floats (``omega`` rad/s, ``torque`` N m, ``power`` W, ``efficiency``);
    None where no speed draws that flow (the motor brakes or the leakage takes it all)."""
    pe = _exhaust_si() if pe is None else pe
    try:
        run = comparison.at_flow(model, Q_(q, "m**3/s"), Q_(dp, "Pa"), Q_(pe, "Pa"))
    except (SolverError, ValueError):
        return None
    if run.regime != "motor" or run.efficiency is None:
        return None
    omega = float(run.rotary_speed.to("rad/s").m)
    torque = float(run.mean_torque.to("N*m").m)
    return {"omega": omega, "torque": torque, "power": torque * omega, "efficiency": float(run.efficiency)}


def _drawn_flow_si(model, rpm: float, dp: float, pe: float) -> tuple[float, object]:
    run = model.simulate(Q_(rpm, "rpm"), Q_(pe + dp, "Pa"), Q_(pe, "Pa"), rtol=1e-6, periodic_tol=1e-6, points=721,
                         warn=False)
    return float(run.mean_supply_flow.to("m**3/s").m), run


# -- the sheets -------------------------------------------------------------------------------------------------

def _pdm_sheet(name: str, m: PDM) -> SpecSheet:
    cold, hot = (rating_mod.rating(m, t) for t in TEMPERATURES)
    q_mid = 0.5 * (m.flow_min + m.flow_max)
    dp = cold.pressure
    limit = strength.materials()["pdm_elastomer_temperature"].value
    notes = {"outer diameter, rating, stall": m.provenance["rating"],
             "flow range, displacement": "assumed (data/pdm_models.toml): the paper gives neither",
             "length": "not given by the paper or the survey",
             "point at the rating": "the middle of the flow range at the maker's operating differential pressure",
             "temperature rating": "the elastomer's limit (data/strength.toml)"}
    return SpecSheet(
        motor=name, kind=f"PDM, {m.lobes} lobes, {sigfig(m.stages)} stages", outer_diameter=m.outer_diameter.to("in"),
        length=None, flow_min=m.flow_min.to("gpm"), flow_max=m.flow_max.to("gpm"),
        rev_per_gal=(1 / m.displacement).to("rev/gal"), rating_cold=cold, rating_hot=hot,
        stall_pressure=m.stall_differential_pressure.to("psi"), stall_torque=m.stall_torque.to("ft*lbf"),
        stall_note="the maker's stall differential pressure and torque", flow_at_rating=q_mid.to("gpm"),
        speed_at_rating=m.speed(q_mid, dp).to("rpm"), torque_at_rating=cold.torque.to("ft*lbf"),
        power_at_rating=m.output_power(q_mid, dp).to("hp"), efficiency_at_rating=float(m.efficiency(q_mid, dp)),
        temperature_rating=limit.to("degC"), notes=notes)


def _length_si(m) -> float:
    d = design_mod.design()
    ends = float(d["end_length"].value.to("m").m)
    ball_default = float(d["ball_diameter"].value.to("m").m)
    if isinstance(m, RotaryMotorModel):
        module = m.rotary
        one = (float(module.blade_length.to("m").m) + 2 * module.ring_stroke_si + ball_default
               + float(d["valve_length"].value.to("m").m))
        return m.modules * one + ends
    ball = ball_default if m.ball_diameter is None else float(Q_(m.ball_diameter).to("m").m)
    return m.modules * design_mod.module_length_si(float(m.module.cam.stroke.to("m").m), ball) + ends


def _housing(m) -> pint.Quantity:
    name = "rotary_module.toml" if isinstance(m, RotaryMotorModel) else "axial_module.toml"
    return load_parameters(name)["housing_diameter"].value.to("in")


def _piston_sheet(name: str, m) -> SpecSheet:
    from .verdicts import max_motoring_speed

    cold, hot = (rating_mod.rating(m, t) for t in TEMPERATURES)
    pe = _exhaust_si()
    dp = float(cold.pressure.to("Pa").m)
    lo, hi = (float(s.to("rpm").m) for s in SPEED_RANGE)
    q_hi, run_hi = _drawn_flow_si(m, hi, dp, pe)
    speed_rule = f"{sigfig(lo)}-{sigfig(hi)} rpm"
    if run_hi.regime != "motor":
        hi = float(max_motoring_speed(m, cold.pressure).to("rpm").m)
        q_hi, _ = _drawn_flow_si(m, hi, dp, pe)
        speed_rule = f"{sigfig(lo)}-{sigfig(hi, 3)} rpm (its highest motoring speed at the rating)"
    q_lo, _ = _drawn_flow_si(m, lo, dp, pe)
    n = float(cold.speed.to("rpm").m)
    q_r, run = _drawn_flow_si(m, n, dp, pe)
    ideal = float(m.displacement.to("m**3/turn").m) * n / 60.0
    leak = q_r - ideal
    torque = cold.torque.to("ft*lbf")
    power = Q_(float(torque.to("N*m").m) * float(cold.speed.to("rad/s").m), "W").to("hp")
    top = hot if hot.rated else cold
    source = "data/rotary_module.toml" if isinstance(m, RotaryMotorModel) else "data/axial_module.toml"
    notes = {"outer diameter": f"the housing ({source})",
             "length": "its modules and the ends (data/design.toml)",
             "flow range": f"the flow drawn at the 20 C rating across {speed_rule}",
             "rating": "every strength check holds (pmcalc.rating), at 200 rpm over the 2000 psi exhaust",
             "point at the rating": "the rating's own: its speed and the flow drawn there",
             "temperature rating": "the highest of 20 C and 300 C at which it is rated"}
    stall = (f"none: no elastomer seals its chambers, so fed a flow it turns until a strength check fails, and its "
             f"rating is its limit; at the rating it leaks {sigfig(Q_(leak, 'm**3/s').to('gpm').m, 3)} gpm of the "
             f"{sigfig(Q_(q_r, 'm**3/s').to('gpm').m, 3)} gpm it draws")
    kind = (f"rotary piston, {m.modules} modules" if isinstance(m, RotaryMotorModel)
            else f"axial piston, {m.modules} modules")
    return SpecSheet(
        motor=name, kind=kind, outer_diameter=_housing(m), length=Q_(_length_si(m), "m").to("ft"),
        flow_min=Q_(q_lo, "m**3/s").to("gpm"), flow_max=Q_(q_hi, "m**3/s").to("gpm"),
        rev_per_gal=(1 / m.displacement).to("rev/gal"), rating_cold=cold, rating_hot=hot, stall_pressure=None,
        stall_torque=None, stall_note=stall, flow_at_rating=Q_(q_r, "m**3/s").to("gpm"),
        speed_at_rating=cold.speed.to("rpm"), torque_at_rating=torque, power_at_rating=power,
        efficiency_at_rating=float(run.efficiency), temperature_rating=top.temperature.to("degC"), notes=notes)


@cache
def spec_sheet(name: str) -> SpecSheet:
    """The spec sheet of the motor ``name`` (one of :data:`MOTORS`)."""
    m = motor(name)
    return _pdm_sheet(name, m) if isinstance(m, PDM) else _piston_sheet(name, m)


def spec_sheets() -> dict[str, SpecSheet]:
    """Every motor's sheet, in the order of :data:`MOTORS`."""
    return {name: spec_sheet(name) for name in MOTORS}


# -- the handbook chart -----------------------------------------------------------------------------------------

def chart_flows(sheet: SpecSheet, count: int = 4) -> pint.Quantity:
    """``count`` flows spanning the sheet's flow range, rounded to 5 gpm inside it (gpm), a chart line each."""
    if count < 2:
        raise ValueError(f"count = {count!r} is outside the valid range [2, inf): a chart's flows span a range")
    lo, hi = sheet.flow_min.to("gpm").m, sheet.flow_max.to("gpm").m
    q = np.linspace(lo, hi, count)
    q = np.clip(5 * np.round(q / 5), 5 * np.ceil(lo / 5), 5 * np.floor(hi / 5))
    return Q_(np.unique(q), "gpm")


def chart_pressures(sheet: SpecSheet, count: int = 8) -> pint.Quantity:
    """``count`` differential pressures for the chart (psi): the PDM's from zero to its stall, a piston motor's from
    an eighth of its 20 C rating to the rating, its limit."""
    if count < 2:
        raise ValueError(f"count = {count!r} is outside the valid range [2, inf)")
    if sheet.stall_pressure is not None:
        return Q_(np.linspace(0.0, sheet.stall_pressure.to("psi").m, count), "psi")
    top = sheet.rated_pressure.to("psi").m
    return Q_(np.linspace(top / count, top, count), "psi")


def handbook_chart_data(motor, flows, pressures) -> dict:
    """Torque, speed, power and overall efficiency of ``motor`` (a name of :data:`MOTORS` or a model) against the
    differential ``pressures`` at each of the ``flows`` (quantities, 1-D): {"flows": gpm, "pressures": psi,
    "torque": ft*lbf, "speed": rpm, "power": hp, "efficiency": fraction}, each of the last four an array of shape
    (flows, pressures), NaN where the motor does not run (the PDM's flow outside its range or its slip taking the
    flow; a piston motor braking). The PDM's points are its calibrated model's (:mod:`pmcalc.pdm`); a piston motor's
    its control volume at the flow (:func:`piston_point_si`), on water at the model's temperature."""
    m = _model(motor)
    q = np.atleast_1d(np.asarray(arg(flows, "flows", "Q"), dtype=float))
    dp = np.atleast_1d(np.asarray(arg(pressures, "pressures", "Delta_p_m"), dtype=float))
    if q.ndim != 1 or dp.ndim != 1 or not q.size or not dp.size:
        raise ValueError("flows and pressures must be non-empty 1-D arrays")
    if np.any(q <= 0):
        raise ValueError(f"flows = {Q_(q, 'm**3/s').to('gpm').m} gpm is outside the valid range (0, inf) gpm")
    shape = (q.size, dp.size)
    omega, torque, eff = np.full(shape, np.nan), np.full(shape, np.nan), np.full(shape, np.nan)
    for i, qi in enumerate(q):
        for j, p in enumerate(dp):
            if isinstance(m, PDM):
                inside = m.flow_min.to("m**3/s").m * (1 - 1e-9) <= qi <= m.flow_max.to("m**3/s").m * (1 + 1e-9)
                n = float(m.speed_si(qi, p)) if inside and p <= m.stall_differential_pressure.to("Pa").m else -1.0
                if n > 0:
                    omega[i, j] = 2 * math.pi * n
                    torque[i, j] = float(m.torque_si(p))
                    eff[i, j] = float(m.efficiency_si(qi, p))
                continue
            point = piston_point_si(m, float(qi), float(p))
            if point is not None:
                omega[i, j], torque[i, j], eff[i, j] = point["omega"], point["torque"], point["efficiency"]
    return {"flows": Q_(q, "m**3/s").to("gpm"), "pressures": Q_(dp, "Pa").to("psi"),
            "torque": Q_(torque, "N*m").to("ft*lbf"), "speed": Q_(omega, "rad/s").to("rpm"),
            "power": Q_(torque * omega, "W").to("hp"), "efficiency": eff}
