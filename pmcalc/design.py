"""A motor to order: the axial motor synthesised for a drilling requirement, checked by the control-volume model.

A requirement (bit, rock, depth of cut, rotary speed, temperature, housing) fixes the torque the motor must make,
eq. (2) times a margin. The axial motor's modules are identical and phased, so the control-volume model's torque
and flows scale with their number while its efficiencies do not (chapter 4 solves one module and shifts it): a
design is a *module* (harmonics, stroke, cam radius, clearance, port area, valve advance) and the differential
pressure it runs at; its modules are the fewest whose torque meets the requirement, and its length is theirs
plus the ends. The search is for the Pareto set of length against overall efficiency: for each of a ladder of
efficiency floors, the shortest feasible motor (the epsilon-constraint method, Haimes, Lasdon and Wismer 1971),
each a mixed-integer problem solved by scipy's ``differential_evolution`` (Storn and Price 1997) with the
integer harmonics declared (``integrality``) and the control-volume model's points evaluated on any
Executor (its ``workers`` is the executor's ``map``). scipy's optimiser, not pymoo's NSGA-II: it is already a
dependency, takes integer variables and an Executor, and the epsilon ladder gives the front's points where
the report wants them (an efficiency floor per point) rather than where a population happens to settle.

The constraints, each checked on the control-volume solution of the whole motor (not the quasi-static model):
the torque meets the requirement with its margin (through the module count, up to ``max_modules``); the peak
chamber pressure and the cam's pressure angle within their limits (``data/design.toml``); no cavitation; the cam's
ball inside the liner; and the strength checks of :mod:`pmcalc.strength`, the report's one set, at the
requirement's temperature: the ball's contact on its track, the rotor's torsion (a tube, as built), the liner's
and the housing's walls, each at the run's peak over the revolution. The ball's and the rotor's diameters are
variables of the search (the ball inside the liner and its groove on the rotor).

A second family, ``family="rotary"``, searches chapter 6's rotary modules with the ports and end clearance of
chapter 9, solved by their control volume (:func:`evaluate_rotary`): the same physics and the same overall
efficiency as the axial family.
"""

from __future__ import annotations

import math
from concurrent.futures import Executor
from dataclasses import dataclass, field
from functools import cache

import pint
from scipy.optimize import differential_evolution

from .control_volume import MotorModel, Run
from .control_volume import design as cv_design
from .core.data import Parameter, load_parameters
from .core.data import rock as data_rock
from .core.quantities import arg
from .core.units import Q_, fmt
from .requirements import bit_torque_si
from .strength import axial_checks, rotary_run_checks

__all__ = ["Design", "REPORT_CASE", "ROTARY_VARIABLES", "ReportDesign", "Requirement", "VARIABLES", "data_variables",
           "design", "evaluate", "evaluate_rotary", "module_length_si", "record_variables", "report_design",
           "report_design_record",
           "report_requirement", "requirement", "synthesize"]

#: The search's variables and their bounds (SI: m, m^2, rad; harmonics an integer; dp in Pa).
VARIABLES = {
    "harmonics": (1, 3),
    "stroke": (Q_(0.75, "in").to("m").m, Q_(1.75, "in").to("m").m),
    "cam_radius": (Q_(0.6, "in").to("m").m, Q_(0.95, "in").to("m").m),
    "clearance": (Q_(0.0005, "in").to("m").m, Q_(0.002, "in").to("m").m),
    "port_area": (Q_(0.1, "in**2").to("m**2").m, Q_(0.4, "in**2").to("m**2").m),
    "valve_advance": (math.radians(-5.0), math.radians(5.0)),
    "differential_pressure": (Q_(300, "psi").to("Pa").m, Q_(1200, "psi").to("Pa").m),
    "ball_diameter": (Q_(0.3125, "in").to("m").m, Q_(0.5, "in").to("m").m),
    "rotor_diameter": (Q_(0.875, "in").to("m").m, Q_(1.25, "in").to("m").m),
}
_UNITS = {"stroke": "m", "cam_radius": "m", "clearance": "m", "port_area": "m**2", "valve_advance": "rad",
          "differential_pressure": "Pa", "ball_diameter": "m", "rotor_diameter": "m"}


@cache
def design() -> dict[str, Parameter]:
    """The synthesis' limits and lengths, ``data/design.toml`` (cached)."""
    return load_parameters("design.toml")


def _si(key: str, unit: str) -> float:
    return float(design()[key].value.to(unit).m)


@dataclass(frozen=True)
class Requirement:
    """What the motor must do (SI floats): bit diameter, rock UCS, depth of cut per revolution, rotary speed,
    temperature (K), and the torque margin."""

    bit_diameter: float
    rock_strength: float
    depth_of_cut: float
    rotary_speed: float
    temperature: float
    margin: float = 1.2

    @property
    def torque(self) -> float:
        """Eq. (2) times the margin (N m)."""
        return self.margin * bit_torque_si(self.bit_diameter, self.rock_strength, self.depth_of_cut)

    @property
    def required_torque(self) -> pint.Quantity:
        """:attr:`torque` as a quantity (ft*lbf), as a driller reads it."""
        return Q_(self.torque, "N*m").to("ft*lbf")

    def __repr__(self) -> str:
        """The requirement in oilfield units (its fields are the SI core's floats)."""
        return (f"Requirement({fmt(Q_(self.bit_diameter, 'm'), 'in')} bit, "
                f"rock {fmt(Q_(self.rock_strength, 'Pa'), 'ksi')}, "
                f"{fmt(Q_(self.depth_of_cut, 'm'), 'in')}/rev, {fmt(Q_(self.rotary_speed, 'rad/s'), 'rpm')}, "
                f"{fmt(Q_(self.temperature, 'K'), 'degC')}, margin {self.margin:g}: "
                f"{fmt(self.required_torque, 'ft*lbf')})")


@dataclass(frozen=True)
class Design:
    """A synthesised motor: its ``model`` (a :class:`MotorModel` to simulate again), the differential pressure
    it runs at, its length, overall efficiency, torque, the checks' values against their limits, and which
    constraint binds (the one nearest its limit)."""

    model: object  # a MotorModel (axial) or a RotaryMotorModel (rotary)
    differential_pressure: pint.Quantity
    length: pint.Quantity
    efficiency: float
    torque: pint.Quantity
    checks: dict = field(default_factory=dict)
    binding: str = ""
    feasible: bool = True
    run: Run | None = field(default=None, repr=False, compare=False)
    family: str = "axial"
    modules: int = 0


def _model(x: dict, modules: int, temperature: float) -> MotorModel:
    return MotorModel.from_data(modules=modules, harmonics=int(round(x["harmonics"])), stroke=Q_(x["stroke"], "m"),
                                cam_radius=Q_(x["cam_radius"], "m"), clearance=Q_(x["clearance"], "m"),
                                port_area=Q_(x["port_area"], "m**2"), valve_advance=Q_(x["valve_advance"], "rad"),
                                temperature=Q_(temperature, "K"), ball_diameter=Q_(x["ball_diameter"], "m"),
                                rotor_diameter=Q_(x["rotor_diameter"], "m"))


def module_length_si(stroke: float, ball_diameter: float | None = None) -> float:
    """One module's axial length (m): the cam track (stroke and ball), the piston and its two glands, the valve."""
    ball = _si("ball_diameter", "m") if ball_diameter is None else ball_diameter
    return (2 * stroke + ball + float(cv_design()["piston_length"].value.to("m").m)
            + 2 * float(cv_design()["gland_length"].value.to("m").m) + _si("valve_length", "m"))


def evaluate(x: dict, req: Requirement, max_modules: int | None = None) -> Design:
    """One design point (``x``: the :data:`VARIABLES` as SI floats): one module solved by the control-volume model
    at the requirement's speed and temperature, the fewest modules that meet the torque, every check."""
    max_modules = int(_si("max_modules", "")) if max_modules is None else max_modules
    one = _model(x, 1, req.temperature)
    exhaust = float(cv_design()["exhaust_pressure"].value.to("Pa").m)
    dp = x["differential_pressure"]
    run = one.simulate(Q_(req.rotary_speed, "rad/s"), Q_(exhaust + dp, "Pa"), Q_(exhaust, "Pa"), rtol=1e-5,
                       periodic_tol=1e-4, points=361, warn=False)
    t_module = float(run.mean_torque.to("N*m").m)
    modules = max(1, math.ceil(req.torque / t_module)) if t_module > 0 else max_modules + 1
    model = one.with_(modules=min(modules, max_modules))
    P_s, P_e = Q_(exhaust + dp, "Pa"), Q_(exhaust, "Pa")
    # the whole motor's run, for the peaks the strength checks take (the rotor carries the phased modules' torque)
    run = model.simulate(Q_(req.rotary_speed, "rad/s"), P_s, P_e, rtol=1e-5, periodic_tol=1e-4, points=361,
                         warn=False, start=run)
    torque = float(run.mean_torque.to("N*m").m)
    phi = float(model.module.cam.max_pressure_angle.to("rad").m)
    # the ball inside the liner, and its groove on the rotor (the ball's centre at the cam radius)
    ball_room = (x["cam_radius"] + x["ball_diameter"] / 2) / (float(model.liner_bore.to("m").m) / 2)
    groove_room = (x["rotor_diameter"] / 2 + x["ball_diameter"] / 2) / x["cam_radius"]
    checks = {
        "torque": req.torque / torque if torque > 0 else math.inf,  # <= 1 when the modules meet it
        "modules": modules / max_modules,
        "peak pressure": float(run.max_pressure.to("Pa").m) / _si("peak_pressure_limit", "Pa"),
        "pressure angle": phi / _si("pressure_angle_limit", "rad"),
        **{c.name: c.ratio for c in axial_checks(model, run, P_s, P_e, temperature=Q_(req.temperature, "K"))},
        "cavitation": run.max_cavity_fraction / 0.01,
        "ball in liner": ball_room,
        "ball on rotor": groove_room,
    }
    eff = run.efficiency
    feasible = eff is not None and all(v <= 1 for v in checks.values())
    length = model.modules * module_length_si(x["stroke"], x["ball_diameter"]) + _si("end_length", "m")
    binding = max(checks, key=checks.get)
    return Design(model, Q_(dp, "Pa").to("psi"), Q_(length, "m").to("ft"), math.nan if eff is None else float(eff),
                  Q_(torque, "N*m").to("ft*lbf"), checks, binding, feasible, run, "axial", model.modules)


#: The rotary family's variables (SI): n harmonics paired with n blades (chapter 6's configurations), the blades'
#: length, and the differential pressure.
ROTARY_VARIABLES = {
    "harmonics": (1, 6),
    "blade_length": (Q_(0.5, "in").to("m").m, Q_(4.0, "in").to("m").m),
    "differential_pressure": (Q_(300, "psi").to("Pa").m, Q_(1200, "psi").to("Pa").m),
}


def evaluate_rotary(x: dict, req: Requirement, max_modules: int | None = None) -> Design:
    """A rotary motor (``x``: :data:`ROTARY_VARIABLES` as SI floats): a module of n harmonics and n blades with the
    end clearance and the ports of chapter 9 (sized at the requirement's speed), solved by its control volume
    (:class:`pmcalc.control_volume.RotaryMotorModel`) at the requirement's speed and temperature, at least two
    modules (the
    fewest that start from every angle) and as many as meet the torque: its efficiency the overall one, as the
    axial family's. Checks: the torque, the module count, the peak chamber pressure, the harmonic drive's pressure
    angle, cavitation, and the strength checks of :func:`pmcalc.strength.rotary_run_checks` at the whole motor's
    run and the requirement's temperature (the balls at the ring and at the power screw, the rotor inside the hub,
    the hub, the blades and vanes, the housing)."""
    from .control_volume.rotary import RotaryMotorModel
    max_modules = int(_si("max_modules", "")) if max_modules is None else max_modules
    n = int(round(x["harmonics"]))
    dp = x["differential_pressure"]
    try:
        one = RotaryMotorModel.from_data(modules=1, harmonics=n, blades=n, blade_length=Q_(x["blade_length"], "m"),
                                         temperature=Q_(req.temperature, "K"),
                                         design_speed=Q_(req.rotary_speed, "rad/s"))
    except ValueError as exc:  # the blades do not fit, the ports leave no stroke, the screw locks: not a design
        return Design(None, Q_(dp, "Pa").to("psi"), Q_(math.inf, "ft"), math.nan, Q_(0.0, "ft*lbf"),
                      {"geometry": math.inf}, f"geometry: {exc}", False, None, "rotary", 0)
    exhaust = float(cv_design()["exhaust_pressure"].value.to("Pa").m)
    run = one.simulate(Q_(req.rotary_speed, "rad/s"), Q_(exhaust + dp, "Pa"), Q_(exhaust, "Pa"), rtol=1e-5,
                       periodic_tol=1e-4, points=361, warn=False)
    t_module = float(run.mean_torque.to("N*m").m)
    modules = max(2, math.ceil(req.torque / t_module)) if t_module > 0 else max_modules + 1
    k = min(modules, max_modules)
    model = one.with_(modules=k)
    P_s, P_e = Q_(exhaust + dp, "Pa"), Q_(exhaust, "Pa")
    run = model.simulate(Q_(req.rotary_speed, "rad/s"), P_s, P_e, rtol=1e-5, periodic_tol=1e-4, points=361,
                         warn=False, start=run)
    torque = float(run.mean_torque.to("N*m").m)
    module = model.rotary
    phi = float(module.max_pressure_angle.to("rad").m)
    checks = {
        "torque": req.torque / torque if torque > 0 else math.inf,
        "modules": modules / max_modules,
        "peak pressure": float(run.max_pressure.to("Pa").m) / _si("peak_pressure_limit", "Pa"),
        "pressure angle": phi / _si("pressure_angle_limit", "rad"),
        **{c.name: c.ratio for c in rotary_run_checks(model, run, P_s, P_e, temperature=Q_(req.temperature, "K"))},
        "cavitation": run.max_cavity_fraction / 0.01,
    }
    eff = run.efficiency
    feasible = eff is not None and all(v <= 1 for v in checks.values())
    # a module: the blades, the ring's stroke twice (the screw and the harmonic drive's track), a ball and a valve
    length = k * (x["blade_length"] + 2 * module.ring_stroke_si + _si("ball_diameter", "m")
                  + _si("valve_length", "m")) + _si("end_length", "m")
    return Design(model, Q_(dp, "Pa").to("psi"), Q_(length, "m").to("ft"), math.nan if eff is None else float(eff),
                  Q_(torque, "N*m").to("ft*lbf"), checks, max(checks, key=checks.get), feasible, run, "rotary", k)


def _unpack(v, family: str = "axial") -> dict:
    return dict(zip(VARIABLES if family == "axial" else ROTARY_VARIABLES, v, strict=True))


def _evaluate(family: str, v, req: Requirement) -> Design:
    x = _unpack(v, family)
    return evaluate(x, req) if family == "axial" else evaluate_rotary(x, req)


class _Objective:
    """The epsilon-constraint objective (picklable, for an Executor): length plus a penalty for every check
    above its limit and for an efficiency under the floor."""

    def __init__(self, req: Requirement, floor: float, family: str = "axial"):
        self.req, self.floor, self.family = req, floor, family

    def __call__(self, v) -> float:
        d = _evaluate(self.family, v, self.req)
        if math.isnan(d.efficiency):
            return 1e3
        excess = sum(max(0.0, c - 1) for c in d.checks.values()) + max(0.0, self.floor - d.efficiency) * 10
        return float(d.length.to("m").m) + 100 * excess


def requirement(bit_diameter, rock, depth_of_cut, rotary_speed, temperature, *, margin: float = 1.2) -> Requirement:
    """A :class:`Requirement` from quantities; ``rock`` a name or key of ``data/rocks.csv``; ``margin`` the factor on
    the bit's torque the design must deliver (1: none; below 1 the design would fall short of the bit)."""
    if isinstance(margin, bool) or not isinstance(margin, int | float) or not 1.0 <= float(margin) <= 10.0:
        raise ValueError(f"margin = {margin!r} is outside the valid range [1, 10]: a factor on the bit's torque "
                         "(1: no margin)")
    ucs = float(data_rock(rock).ucs.to("Pa").m)
    return Requirement(float(arg(bit_diameter, "bit_diameter", "d_b")), ucs,
                       float(arg(depth_of_cut, "depth_of_cut", "delta")),
                       # validated as N_m, so that a refusal is in rpm as the caller wrote it (omega = 2 pi N_m)
                       2 * math.pi * float(arg(rotary_speed, "rotary_speed", "N_m", low=0.0)),
                       float(arg(temperature, "temperature", "T_f", low=273.15, high=643.15)), margin)


def data_variables(differential_pressure=None) -> dict:
    """The data files' own module as the search's variables (SI), at ``differential_pressure`` (default the
    design's 600 psi): the report's design, to place on a front."""
    from .axial_module import design as axial_design
    a, c = axial_design(), cv_design()
    dp = c["differential_pressure"].value if differential_pressure is None else differential_pressure
    return {"harmonics": int(a["harmonics"].value.m), "stroke": float(a["stroke"].value.to("m").m),
            "cam_radius": float(a["cam_radius"].value.to("m").m), "clearance": float(c["clearance"].value.to("m").m),
            "port_area": float(c["port_area"].value.to("m**2").m),
            "valve_advance": float(c["valve_advance"].value.to("rad").m),
            "differential_pressure": float(arg(dp, "differential_pressure", "Delta_p_m")),
            "ball_diameter": _si("ball_diameter", "m"), "rotor_diameter": float(a["rotor_diameter"].value.to("m").m)}


def synthesize(bit_diameter, rock, depth_of_cut, rotary_speed, temperature, *, margin: float = 1.2,
               floors=(0.6, 0.7, 0.75, 0.8), executor: Executor | None = None, seed: int = 0, maxiter: int = 30,
               popsize: int = 8, family: str = "axial") -> list[Design]:
    """The Pareto set of the axial motor's length against its overall efficiency for a requirement: for each
    efficiency floor, the shortest feasible design found (a :class:`Design`; those that are dominated by
    another, or infeasible at every point tried, are left out), shortest first. ``rock`` is a name or key of
    ``data/rocks.csv``; ``executor`` any ``concurrent.futures.Executor``. ``family`` is "axial" (the
    control-volume model's motor, :data:`VARIABLES`) or "rotary" (chapter 6's modules by their control volume,
    :data:`ROTARY_VARIABLES`: see :func:`evaluate_rotary`)."""
    if family not in ("axial", "rotary"):
        raise ValueError(f"family = {family!r} is not one of 'axial' and 'rotary'")
    req = requirement(bit_diameter, rock, depth_of_cut, rotary_speed, temperature, margin=margin)
    variables = VARIABLES if family == "axial" else ROTARY_VARIABLES
    bounds = list(variables.values())
    integrality = [k == "harmonics" for k in variables]
    workers = executor.map if executor is not None else 1
    out = []
    for floor in floors:
        res = differential_evolution(_Objective(req, floor, family), bounds, integrality=integrality, seed=seed,
                                     maxiter=maxiter, popsize=popsize, polish=False, workers=workers,
                                     updating="deferred", tol=1e-3)
        d = _evaluate(family, res.x, req)
        if d.feasible and d.efficiency >= floor - 1e-9:
            out.append(d)
    # non-dominated, lengths within a millimetre counted equal (the designs differ by their modules, not by that):
    # d is dominated by o if o is no longer (to the millimetre) and no less efficient, and better in one of them
    tol = 1e-3
    L = lambda d: d.length.to("m").m  # noqa: E731

    def dominates(o, d):
        return (L(o) <= L(d) + tol and o.efficiency >= d.efficiency
                and (o.efficiency > d.efficiency or L(o) < L(d) - tol))

    front = [d for d in out if not any(o is not d and dominates(o, d) for o in out)]
    unique = {(round(L(d) / tol), round(d.efficiency, 4)): d for d in front}
    return sorted(unique.values(), key=lambda d: d.length.m)


#: The report's requirement (chapters 9 and 10): a 3-7/8 in bit in the paper's 44 ksi hard end at its largest depth of
#: cut, 0.1 in/rev, at the design's 200 rpm: the case of ``data/synthesis.json`` the report's design is taken from.
REPORT_CASE = "3-7/8 in bit, 44 ksi hard end, 0.1 in/rev"


@dataclass(frozen=True)
class ReportDesign:
    """The report's design: the synthesis' design for :data:`REPORT_CASE` that meets the requirement at 300 C and
    at 20 C, every check of both passing (``hot`` and ``cold``, :class:`Design`); ``model`` is the motor at 20 C,
    ``variables`` its :data:`VARIABLES` (SI)."""

    model: MotorModel
    variables: dict
    hot: Design
    cold: Design
    front: int  # the designs of the case's 300 C front it was chosen from

    @property
    def differential_pressure(self) -> pint.Quantity:
        return self.hot.differential_pressure


def record_variables(record: dict) -> dict:
    """A synthesis record of ``data/synthesis.json`` as the search's :data:`VARIABLES` (SI)."""
    return {"harmonics": int(record["harmonics"]), "stroke": Q_(record["stroke_in"], "in").to("m").m,
            "cam_radius": Q_(record["cam_radius_in"], "in").to("m").m,
            "clearance": Q_(record["clearance_in"], "in").to("m").m,
            "port_area": Q_(record["port_area_in2"], "in**2").to("m**2").m,
            "valve_advance": Q_(record["valve_advance_deg"], "deg").to("rad").m,
            "differential_pressure": Q_(record["differential_pressure_psi"], "psi").to("Pa").m,
            "ball_diameter": Q_(record["ball_diameter_in"], "in").to("m").m,
            "rotor_diameter": Q_(record["rotor_diameter_in"], "in").to("m").m}


def report_design_record(chosen: ReportDesign | None = None) -> dict:
    """The report's design as ``data/report_design.json`` keeps it (``tools/report_design.py``): its modules and
    the overrides of ``MotorModel.from_data`` in the units of :data:`pmcalc.core.data.REPORT_DESIGN_UNITS`."""
    from .core.data import REPORT_DESIGN_UNITS

    chosen = report_design() if chosen is None else chosen
    x = chosen.variables
    out = {"modules": int(chosen.model.modules), "harmonics": int(round(x["harmonics"]))}
    out.update({k: float(x[k]) for k in REPORT_DESIGN_UNITS})  # the variables are SI, as the file is
    return out


def report_requirement(temperature) -> Requirement:
    """The report's requirement (:data:`REPORT_CASE`, the synthesis' margin) at ``temperature``."""
    return requirement(Q_(3.875, "in"), "hard_end", Q_(0.1, "in/rev"), Q_(200, "rpm"), temperature)


@cache
def report_design() -> ReportDesign:
    """The report's design, from ``data/synthesis.json`` (the precomputed synthesis): of the 300 C front of
    :data:`REPORT_CASE`, the most efficient design that also passes every check at 20 C, both re-evaluated here.
    Raises LookupError, with the binding checks, where no design of the front does (the report then says so)."""
    import json

    from .core.data import data_dir
    record = json.loads((data_dir() / "synthesis.json").read_text())["cases"]
    front = record[f"{REPORT_CASE}, 300 C"]["front"]
    tried = []
    for r in sorted(front, key=lambda r: -r["efficiency"]):
        x = record_variables(r)
        hot = evaluate(x, report_requirement(Q_(300, "degC")))
        cold = evaluate(x, report_requirement(Q_(20, "degC")))
        if hot.feasible and cold.feasible and cold.modules == hot.modules:
            return ReportDesign(cold.model, x, hot, cold, len(front))
        tried.append(f"{r['modules']} modules: binding {cold.binding} {cold.checks[cold.binding]:.3f} at 20 C")
    raise LookupError(f"no design of the 300 C front of {REPORT_CASE!r} passes every check at 20 C too: "
                      + "; ".join(tried))
