"""The paper's six claims (Raymond, Part I, sec. 7), judged for the paper's design and for the report's design.

Each claim is judged at a stated operating point inside the design's rating (:mod:`pmcalc.rating`): the design
speed, 200 rpm, and :data:`RATING_SHARE` of the lower of its ratings at 20 C and at 300 C, so that every strength
check of :mod:`pmcalc.strength` holds there at both temperatures. A claim is *Confirmed* only if the design that
makes it true passes every check at that point and the claim's own test holds; *Qualified* where part of it holds
or the model cannot decide it (the reason given); *Not confirmed* where its test fails.

The band of a claim is the 5-95 % range of its key number over the assumed values that the design does not choose
(:data:`BAND_PARAMETERS`: the friction, masses, dead volume, lands, valve ramps, orifice, eccentricity, nuclei and
the liner's fit; the synthesis' variables are held at the design's values), a scrambled Sobol' sample of
:data:`BAND_SAMPLES` control-volume solves at the judging point; where a claim has no number a model computes, the
band says why.

SI inside; the table (:func:`table`) is strings in oilfield units, ready to print.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cache

import numpy as np
import pint
from scipy.stats import qmc

from . import comparison, strength
from . import design as design_mod
from . import rating as rating_mod
from .control_volume import MotorModel
from .control_volume import design as cv_design
from .control_volume.rotary import RotaryMotorModel
from .core.units import Q_, sigfig
from .requirements import largest_bit_si
from .uncertainty import Range

__all__ = ["BAND_PARAMETERS", "BAND_SAMPLES", "CLAIM2_FLOW", "CLAIMS", "DESIGNS", "Judged", "RATING_SHARE", "Verdict",
           "band", "design_model", "design_rows", "designs", "headline_curves", "judge", "judging_point",
           "max_motoring_speed", "motors_table", "table", "verdicts"]

#: The judging point's differential pressure as a share of the design's lower rating (20 C or 300 C).
RATING_SHARE = 0.95
#: The control-volume solves of a band.
BAND_SAMPLES = 32
#: The assumed values a band samples (their ranges in data/axial_module.toml and data/control_volume.toml): those
#: the synthesis does not choose.
BAND_PARAMETERS = ("liner_bore", "piston_mass", "friction", "dead_volume", "piston_length", "gland_length",
                   "port_ramp", "valve_overlap", "orifice_transition", "eccentricity", "free_gas", "gas_exponent",
                   "liner_outer_diameter")

#: The flow both piston motors are fed for claim 2 (a 2-7/8 in motor's mid-range, chapter 9's comparison).
CLAIM2_FLOW = Q_(60, "gpm")

#: The paper's six claims, in its words (sec. 7), and the chapter each rests on.
CLAIMS = {
    1: ("This motor concept can produce speed and torque amenable to driving standard drag drill bits.", "3, 4"),
    2: ("The axial piston configuration may be more amenable to high speed lower torque applications.", "4, 9"),
    3: ("The rotary piston configuration is amenable to use with conventional drilling fluids.", "9"),
    4: ("Computational modeling using the governing conservation of mass has demonstrated the concept can be "
        "configured to deliver rotary speed and torque required.", "4, 8"),
    5: ("The concept does not employ elastomers for seals, will work at elevated temperatures.", "4, 9"),
    6: ("... and does not introduce deleterious vibrations to the bottom hole assembly.", "7"),
}


@dataclass(frozen=True)
class Judged:
    """A design at its judging point: the model, the ratings at 20 C and 300 C, the judging pressure, and its runs
    there (``cold``, ``hot``) with their strength checks."""

    name: str
    model: MotorModel
    rating_cold: rating_mod.Rating
    rating_hot: rating_mod.Rating
    differential_pressure: pint.Quantity
    cold: object
    hot: object
    checks_cold: tuple
    checks_hot: tuple

    @property
    def laws_hold(self) -> bool:
        """Every law of both runs holds there (:attr:`pmcalc.control_volume.Run.laws`: the ports' jets
        incompressible and turbulent, the chambers filled)."""
        return all(self.cold.laws.values()) and all(self.hot.laws.values())

    @property
    def passes(self) -> bool:
        """Every strength check holds at 20 C and 300 C, on runs whose laws hold."""
        return strength.survives(self.checks_cold) and strength.survives(self.checks_hot) and self.laws_hold


@dataclass(frozen=True)
class Verdict:
    """One claim for one design: the verdict, its key number, the band of the key number, the reason, the
    chapters."""

    claim: int
    design: str
    verdict: str
    key: str
    band: str
    reason: str
    chapters: str


def _point():
    d = cv_design()
    return d["rotary_speed"].value, d["exhaust_pressure"].value


#: The two axial designs judged: the paper's (the data files' three modules) and the report's
#: (:func:`pmcalc.design.report_design`).
DESIGNS = ("paper's design", "report's design")


@cache
def design_model(name: str) -> MotorModel:
    """The design ``name`` (one of :data:`DESIGNS`) at 20 C."""
    if name == DESIGNS[0]:
        return MotorModel.from_data()
    if name == DESIGNS[1]:
        return design_mod.report_design().model
    raise ValueError(f"name = {name!r} is not one of {', '.join(DESIGNS)}")


def designs() -> dict[str, MotorModel]:
    """Both designs by name, at 20 C."""
    return {name: design_model(name) for name in DESIGNS}


def _solve(model, dp_pa: float, temperature=None):
    n, pe = _point()
    m = model if temperature is None else model.with_(temperature=temperature)
    run = m.simulate(n, pe + Q_(dp_pa, "Pa"), pe, rtol=1e-6, periodic_tol=1e-6, points=721, warn=False)
    return m, run


@cache
def judging_point(name: str) -> Judged:
    """The design ``name`` (a key of :func:`designs`) rated at 20 C and 300 C and solved at :data:`RATING_SHARE` of
    the lower rating."""
    model = design_model(name)
    cold_r, hot_r = (rating_mod.rating(model, Q_(t, "degC")) for t in (20, 300))
    dp = RATING_SHARE * min(cold_r.pressure, hot_r.pressure).to("Pa").m
    _, pe = _point()
    runs = {t: _solve(model, dp, Q_(t, "degC")) for t in (20, 300)}
    checks = {t: tuple(strength.axial_checks(m, r, pe + Q_(dp, "Pa"), pe)) for t, (m, r) in runs.items()}
    return Judged(name, model, cold_r, hot_r, Q_(dp, "Pa").to("psi"), runs[20][1], runs[300][1], checks[20],
                  checks[300])


def _band_sample(name: str, temperature_c: float, samples: int = BAND_SAMPLES) -> list:
    from .sensitivity import axial_parameters
    ranges = {k: axial_parameters()[k] for k in BAND_PARAMETERS}
    u = qmc.Sobol(len(ranges), scramble=True, seed=0).random(samples)
    j = judging_point(name)
    dp = j.differential_pressure.to("Pa").m
    model = design_model(name)
    out = []
    for row in u:
        values = {k: r.ppf(x) for (k, r), x in zip(ranges.items(), row, strict=True)}
        try:
            m = model.with_(temperature=Q_(temperature_c, "degC"), **values)
            out.append(_solve(m, dp)[1])
        except ValueError:  # a combination the model refuses (e.g. a liner bore the rotor does not fit)
            continue
    return out


@cache
def _bands(name: str, temperature_c: float) -> tuple:
    return tuple(_band_sample(name, temperature_c))


def band(name: str, temperature_c: float, quantity) -> tuple[float, float, int]:
    """The 5-95 % range of ``quantity(run)`` (a float) over :data:`BAND_SAMPLES` solves of the design at its judging
    point with the assumed values of :data:`BAND_PARAMETERS` sampled, and the count of samples used."""
    values = np.array([v for v in (quantity(r) for r in _bands(name, temperature_c)) if v is not None
                       and math.isfinite(v)])
    lo, hi = np.percentile(values, [5, 95])
    return float(lo), float(hi), int(values.size)


def max_motoring_speed(model, differential_pressure, *, high=None) -> pint.Quantity:
    """The highest rotor speed at which ``model`` still runs as a motor (its shaft power positive) at a
    differential pressure over the design's exhaust: above it the ports cannot feed the chambers and the rotor
    drives the pistons (``Run.regime == "brake"``). Bisection on the speed to 1 rpm, up to ``high`` (default
    3000 rpm)."""
    n_lo, n_hi = 50.0, 3000.0 if high is None else float(Q_(high).to("rpm").m)
    _, pe = _point()

    def motoring(rpm: float) -> bool:
        run = model.simulate(Q_(rpm, "rpm"), pe + differential_pressure, pe, rtol=1e-5, periodic_tol=1e-4,
                             points=361, warn=False)
        return run.regime == "motor"

    if not motoring(n_lo):
        return Q_(0.0, "rpm")
    if motoring(n_hi):
        return Q_(n_hi, "rpm")
    while n_hi - n_lo > 1.0:
        mid = 0.5 * (n_lo + n_hi)
        n_lo, n_hi = (mid, n_hi) if motoring(mid) else (n_lo, mid)
    return Q_(n_lo, "rpm")


#: Chapter 7's drilling conditions, at which claim 6 is judged: the pumps, the weight on bit and the top drive.
DRILLING_CONDITIONS = {"flow_rate": Q_(50, "gpm"), "weight_on_bit": Q_(3, "klbf"), "surface_speed": Q_(30, "rpm")}

#: Claim 6's band runs the rotor's inertia at the middles of this many equal-probability strata of its range.
INERTIA_STRATA = 8

#: The drillstring motor of each design (:data:`pmcalc.dynamics.motors.MOTORS`).
DRILLING_MOTORS = {DESIGNS[0]: "axial motor, 3 modules", DESIGNS[1]: "report's design"}


def vibration_limits() -> dict:
    """The torsional vibration limits at the bit and at the housing (``data/vibration_limits.toml``: the bit's from
    a cited field report, the electronics' a judgement), as their :class:`~pmcalc.core.data.Parameter`."""
    from .core.data import load_parameters

    d = load_parameters("vibration_limits.toml")
    return {"bit": d["bit_torsional_limit"], "housing": d["housing_torsional_limit"]}


@cache
def vibration(name: str) -> dict:
    """Claim 6 for the design ``name``: its motor drilling at :data:`DRILLING_CONDITIONS` on chapter 7's string
    (20 s; the last 10 s measured), the peak angular accelerations of the bit and the housing against their limits
    (:func:`vibration_limits`), the severity (the larger share), and its 5-95 % band over the limits' ranges and
    the rotor's assumed inertia (``data/dynamics.toml``, scaled by the modules as the motor's is), on
    :data:`BAND_SAMPLES` Sobol' points (the inertia run at :data:`INERTIA_STRATA` strata' middles)."""
    from dataclasses import replace

    from .core.data import load_parameters
    from .dynamics import drill, motor

    table = motor(DRILLING_MOTORS[name])
    limits = vibration_limits()
    inertia = load_parameters("dynamics.toml")["rotor_inertia_axial"]
    scale = table.rotor_inertia / float(inertia.value.to("kg*m**2").m)

    def run(tab):
        return drill(tab, duration=Q_(20, "s"), **DRILLING_CONDITIONS)

    def shares(sim, bit_limit, housing_limit):
        return sim.peak("bit").m / bit_limit, sim.peak("housing").m / housing_limit

    sim = run(table)
    centre = {k: float(p.value.to("rad/s**2").m) for k, p in limits.items()}
    bit_share, housing_share = shares(sim, centre["bit"], centre["housing"])
    u = qmc.Sobol(3, scramble=True, seed=0).random(BAND_SAMPLES)
    # the limits enter as divisors, the inertia through a run: the inertia's range in INERTIA_STRATA equal-probability
    # strata, each run once at its middle, and each sample takes its stratum's run
    strata = {}
    severities = []
    for ub, uh, ui in u:
        b, h = (float(Range.of(limits[k]).ppf(x).to("rad/s**2").m) for k, x in (("bit", ub), ("housing", uh)))
        k = min(int(ui * INERTIA_STRATA), INERTIA_STRATA - 1)
        if k not in strata:
            j = float(Range.of(inertia).ppf((k + 0.5) / INERTIA_STRATA).to("kg*m**2").m) * scale
            strata[k] = run(replace(table, rotor_inertia=j))
        severities.append(max(shares(strata[k], b, h)))
    lo, hi = np.percentile(severities, [5, 95])
    cond = DRILLING_CONDITIONS
    return {"bit_peak": sim.peak("bit").m, "housing_peak": sim.peak("housing").m, "bit_rms": sim.rms("bit").m,
            "housing_rms": sim.rms("housing").m, "bit_share": bit_share, "housing_share": housing_share,
            "severity": max(bit_share, housing_share), "band": (float(lo), float(hi)),
            "drills": not sim.stalled, "time_at_rating": sim.time_at_rating.m, "limits": centre,
            "conditions": f"{sigfig(cond['flow_rate'].to('gpm').m)} gpm, {sigfig(cond['weight_on_bit'].to('klbf').m)}"
                          f" klbf, {sigfig(cond['surface_speed'].to('rpm').m)} rpm"}


def _ft(x) -> str:
    return f"{sigfig(Q_(x).to('ft*lbf').m, 3)} ft·lbf"


def _range(lo: float, hi: float, unit: str = "", digits: int = 3) -> str:
    a, b = sigfig(lo, digits), sigfig(hi, digits)
    return f"{a}{unit}" if a == b else f"{a} to {b}{unit}"


@cache
def _rotary() -> tuple:
    model = RotaryMotorModel.from_data()
    cold, hot = (rating_mod.rating(model, Q_(t, "degC")) for t in (20, 300))
    return model, cold, hot


def judge(claim: int, name: str) -> Verdict:
    """Claim ``claim`` (1-6) for the design ``name`` (a key of :func:`designs`)."""
    if claim not in CLAIMS:
        raise ValueError(f"claim = {claim!r} is outside the valid range: the paper's claims 1-6")
    chapters = CLAIMS[claim][1]
    # claim 6 is judged on the drilling record alone: no control-volume point to solve
    if claim == 6:
        v = vibration(name)
        key = (f"bit peak {sigfig(v['bit_peak'], 3)} rad/s² ({sigfig(v['bit_share'], 2)} of its limit), housing peak "
               f"{sigfig(v['housing_peak'], 3)} rad/s² ({sigfig(v['housing_share'], 2)}) drilling at "
               f"{v['conditions']}; no lateral excitation (the rotor is concentric)")
        b = f"severity {_range(*v['band'], digits=2)} of the limit"
        if not v["drills"]:
            return Verdict(6, name, "Not confirmed", key, b, "it stalls at its rating at the chapter's conditions",
                           chapters)
        if v["band"][1] < 1:
            return Verdict(6, name, "Confirmed", key, b, "laterally none; torsionally its bit's and housing's peak "
                           "accelerations stay below the limits over their ranges and the assumed rotor inertia "
                           "(the limits rest on one field report and a judgement for the electronics)", chapters)
        if v["severity"] < 1:
            return Verdict(6, name, "Qualified", key, b, "below the limits at their central values, above them over "
                           "part of their ranges", chapters)
        return Verdict(6, name, "Not confirmed", key, b, "its peak torsional acceleration exceeds a limit", chapters)
    j = judging_point(name)
    n, pe = _point()
    dp = j.differential_pressure
    at = f"at {sigfig(dp.to('psi').m, 3)} psi and {sigfig(n.to('rpm').m)} rpm"
    req_cold = design_mod.report_requirement(Q_(20, "degC"))
    need = Q_(req_cold.torque, "N*m")
    t_cold, t_hot = j.cold.mean_torque, j.hot.mean_torque
    torque_band = lambda t: _range(*band(name, t, lambda r: r.mean_torque.to("ft*lbf").m)[:2], " ft·lbf")  # noqa
    if claim in (1, 4):
        meets = min(t_cold, t_hot) >= need * (1 - 1e-9)
        bit = Q_(largest_bit_si(min(t_cold, t_hot).to("N*m").m, req_cold.rock_strength, req_cold.depth_of_cut),
                 "m").to("in")
        key = f"{_ft(min(t_cold, t_hot))} {at} (the requirement {_ft(need)})"
        b = f"{torque_band(300)} at 300 C"
        if claim == 1:
            if meets and j.passes:
                return Verdict(1, name, "Confirmed", key, b, "it meets the requirement's torque at 20 C and 300 C "
                               "inside its rating, every check passing", chapters)
            return Verdict(1, name, "Qualified", key, b,
                           f"inside its rating it turns a drag bit of {sigfig(bit.m, 3)} in in the 44 ksi hard end at "
                           "0.1 in/rev, short of the requirement's 3-7/8 in: the concept drives drag bits, this "
                           "design not the report's", chapters)
        balance = max(abs(j.cold.energy_balance), abs(j.hot.energy_balance))
        if meets and j.passes:
            return Verdict(4, name, "Confirmed", key, b, f"the control volume (energy balance closed to "
                           f"{balance:.1e}) delivers the requirement at both temperatures inside the rating",
                           chapters)
        return Verdict(4, name, "Not confirmed", key, b, "inside its rating the model shows this configuration "
                       "short of the requirement; the report's design shows a configuration that delivers it",
                       chapters)
    if claim == 2:
        rot, rc, rh = _rotary()
        dp2 = RATING_SHARE * min(dp, rc.pressure, rh.pressure)
        ax_run = comparison.at_flow(j.model, CLAIM2_FLOW, dp2, pe)
        ro_run = comparison.at_flow(rot, CLAIM2_FLOW, dp2, pe)
        ax_n, ro_n = max_motoring_speed(j.model, dp2), max_motoring_speed(rot, dp2)
        rpm = lambda r: sigfig(r.rotary_speed.to("rpm").m, 3)  # noqa: E731
        key = (f"motoring to {sigfig(ax_n.to('rpm').m, 3)} rpm against the rotary motor's "
               f"{sigfig(ro_n.to('rpm').m, 3)} rpm at {sigfig(dp2.to('psi').m, 3)} psi; fed "
               f"{sigfig(CLAIM2_FLOW.to('gpm').m)} gpm there, {rpm(ax_run)} rpm and {_ft(ax_run.mean_torque)} against "
               f"{rpm(ro_run)} rpm and {_ft(ro_run.mean_torque)}")
        per_gal = lambda r: (r.rotary_speed / r.mean_supply_flow).to("rev/gal").m  # noqa: E731
        b = f"speed per flow {_range(*band(name, 20, per_gal)[:2], ' rev/gal')} (at its judging point, 20 C)"
        faster, lower = ax_n > ro_n, ax_run.mean_torque < ro_run.mean_torque
        if faster and lower:
            return Verdict(2, name, "Confirmed", key, b, "it runs to a higher speed before its ports brake it and, "
                           "fed the same flow across the same pressure, turns faster with less torque than the "
                           "rotary motor", chapters)
        if faster:
            return Verdict(2, name, "Qualified", key, b, "it runs to a higher speed before its ports brake it, but "
                           "fed the same flow across the same pressure it makes more torque than the rotary motor, "
                           "which leaks more: high speed yes, lower torque no", chapters)
        return Verdict(2, name, "Not confirmed", key, b, "the rotary motor runs to a higher speed", chapters)
    if claim == 3:
        rot, rc, rh = _rotary()
        dp3 = RATING_SHARE * min(dp, rc.pressure)
        ax = _solve(j.model.with_(fluid="bentonite"), dp3.to("Pa").m)[1]
        ro = rot.with_(fluid="bentonite").simulate(n, pe + dp3, pe, warn=False)
        key = (f"overall efficiency on the 10 lb/gal bentonite mud {sigfig(ax.efficiency, 3)} (this design) against "
               f"{sigfig(ro.efficiency, 3)} (the rotary motor) at {sigfig(dp3.to('psi').m, 3)} psi, 20 C")
        return Verdict(3, name, "Qualified", key, "none: what decides the claim, solids settling in the "
                       "clearances and dead volumes and the valves' erosion, is outside a fluid model",
                       "both motors run on mud, their gaps laminar Bingham flows; the fluid's rheology does not "
                       "favour the rotary module", chapters)
    if claim == 5:
        hot_r = j.rating_hot
        vol = j.hot.volumetric_efficiency
        key = (f"rated {sigfig(hot_r.pressure.to('psi').m, 3)} psi at 300 C ({hot_r.binding}); volumetric "
               f"efficiency {sigfig(vol, 3)}, overall {sigfig(j.hot.efficiency, 3)} {at}")
        b = f"volumetric efficiency {_range(*band(name, 300, lambda r: r.volumetric_efficiency)[:2])} at 300 C"
        if hot_r.rated and j.passes and vol is not None:
            return Verdict(5, name, "Confirmed", key, b, "without elastomers it is rated and runs at 300 C, its "
                           "steels and M50 tracks checked at temperature; the clearance's change with temperature "
                           "is outside the model", chapters)
        return Verdict(5, name, "Not confirmed", key, b, "no rating at 300 C", chapters)
    raise AssertionError(f"claim {claim} has no judgement")  # pragma: no cover - every claim is judged above


@cache
def verdicts() -> tuple[Verdict, ...]:
    """Every claim for both designs, claim by claim."""
    return tuple(judge(c, name) for c in CLAIMS for name in DESIGNS)


def table() -> list[dict]:
    """The verdict table: a row per claim and design (claim, design, verdict, key number, band, chapter)."""
    return [{"claim": v.claim, "design": v.design, "verdict": v.verdict, "key number": v.key, "band (5-95 %)": v.band,
             "chapter": v.chapters} for v in verdicts()]


def headline_curves(pressures=None) -> dict:
    """Mean torque against differential pressure at the design speed and 20 C for the PDM 288-56-3 (to its stall),
    the paper's and the report's axial designs and the two-module rotary motor (control volume), with each motor's
    ratings at 20 C and 300 C: {name: {"dp": psi array, "torque": ft*lbf array, "ratings": {temperature: Rating}}}."""
    from .pdm import load
    dp = np.linspace(50, 1200, 24) if pressures is None else np.asarray(Q_(pressures).to("psi").m, dtype=float)
    n, pe = _point()
    out = {}
    pdm = load("288-56-3")
    stall = pdm.stall_differential_pressure.to("psi").m
    p_dp = dp[dp <= stall]
    out["PDM 288-56-3"] = {"dp": p_dp, "torque": np.array([pdm.torque(Q_(p, "psi")).to("ft*lbf").m for p in p_dp]),
                           "ratings": {t: rating_mod.rating(pdm, Q_(t, "degC")) for t in (20, 300)}}
    rot, rc, rh = _rotary()
    motors = {**{name: (design_model(name), judging_point(name)) for name in DESIGNS}, "rotary motor": (rot, None)}
    for name, (m, j) in motors.items():
        torque, start = [], None
        for p in dp:
            run = m.simulate(n, pe + Q_(p, "psi"), pe, rtol=1e-5, periodic_tol=1e-4, points=361, warn=False,
                             start=start)
            start = run
            torque.append(run.mean_torque.to("ft*lbf").m)
        ratings = {20: rc, 300: rh} if j is None else {20: j.rating_cold, 300: j.rating_hot}
        out[name] = {"dp": dp, "torque": np.array(torque), "ratings": ratings}
    return out


def motors_table() -> list[dict]:
    """The motors side by side, each inside its rating: the PDM 288-56-3 at its rating (20 C; none at 300 C), the
    two axial designs and the two-module rotary motor at their judging points (:data:`RATING_SHARE` of the lower
    rating, 200 rpm): ratings, pressure, torque and overall efficiency at 20 C and 300 C, speed per flow, and the
    largest drag bit each turns in the 44 ksi hard end at 0.1 in/rev (eq. 2 solved for the diameter)."""
    from .pdm import load
    req = design_mod.report_requirement(Q_(20, "degC"))
    bit = lambda t: sigfig(Q_(largest_bit_si(Q_(t).to("N*m").m, req.rock_strength, req.depth_of_cut),  # noqa: E731
                              "m").to("in").m, 3)
    rows = []
    pdm = load("288-56-3")
    r20, r300 = (rating_mod.rating(pdm, Q_(t, "degC")) for t in (20, 300))
    q = pdm.flow_max
    rows.append({"motor": "PDM 288-56-3", "rating 20 C": f"{sigfig(r20.pressure.to('psi').m, 3)} psi",
                 "rating 300 C": "none (elastomer)" if not r300.rated else f"{sigfig(r300.pressure.m, 3)} psi",
                 "at": f"{sigfig(r20.pressure.to('psi').m, 3)} psi", "torque 20 C": _ft(r20.torque),
                 "torque 300 C": "–", "overall efficiency 20 C / 300 C":
                 f"{sigfig(pdm.efficiency(q, r20.pressure), 3)} / –",
                 "rev/gal": sigfig((1 / pdm.displacement).to("rev/gal").m, 3), "largest bit": f"{bit(r20.torque)} in"})
    rot, rc, rh = _rotary()
    n, pe = _point()
    dp_r = RATING_SHARE * min(rc.pressure, rh.pressure)
    judged = {label: judging_point(name) for name, label in (("paper's design", "axial, paper's design"),
                                                             ("report's design", "axial, report's design"))}
    for label, j in judged.items():
        rows.append({"motor": f"{label} ({j.model.modules} modules)",
                     "rating 20 C": f"{sigfig(j.rating_cold.pressure.to('psi').m, 3)} psi",
                     "rating 300 C": f"{sigfig(j.rating_hot.pressure.to('psi').m, 3)} psi",
                     "at": f"{sigfig(j.differential_pressure.to('psi').m, 3)} psi",
                     "torque 20 C": _ft(j.cold.mean_torque), "torque 300 C": _ft(j.hot.mean_torque),
                     "overall efficiency 20 C / 300 C":
                     f"{sigfig(j.cold.efficiency, 3)} / {sigfig(j.hot.efficiency, 3)}",
                     "rev/gal": sigfig((1 / j.model.displacement).to("rev/gal").m, 3),
                     "largest bit": f"{bit(min(j.cold.mean_torque, j.hot.mean_torque))} in"})
    cold = rot.simulate(n, pe + dp_r, pe, warn=False)
    hot = rot.with_(temperature=Q_(300, "degC")).simulate(n, pe + dp_r, pe, warn=False)
    rows.append({"motor": "rotary (2 modules, control volume)",
                 "rating 20 C": f"{sigfig(rc.pressure.to('psi').m, 3)} psi",
                 "rating 300 C": f"{sigfig(rh.pressure.to('psi').m, 3)} psi",
                 "at": f"{sigfig(dp_r.to('psi').m, 3)} psi", "torque 20 C": _ft(cold.mean_torque),
                 "torque 300 C": _ft(hot.mean_torque),
                 "overall efficiency 20 C / 300 C": f"{sigfig(cold.efficiency, 3)} / {sigfig(hot.efficiency, 3)}",
                 "rev/gal": sigfig((1 / rot.displacement).to("rev/gal").m, 3),
                 "largest bit": f"{bit(min(cold.mean_torque, hot.mean_torque))} in"})
    return rows


def _length(model, ball) -> pint.Quantity:
    """The motor's length: its modules (:func:`pmcalc.design.module_length_si`) and the ends."""
    one = design_mod.module_length_si(model.module.cam.stroke.to("m").m, ball.to("m").m)
    return Q_(model.modules * one + design_mod.design()["end_length"].value.to("m").m, "m")


def design_rows() -> list[dict]:
    """The paper's and the report's design side by side, the numbers every chapter quotes of them (one place):
    modules, harmonics, stroke, ball, rotor, port area, length, the ratings at 20 C and 300 C with the binding check,
    and at the judging point the torque, the overall efficiency at 20 C and 300 C and the volumetric at 300 C."""
    rows = []
    for name in DESIGNS:
        j = judging_point(name)
        m = j.model
        ball = design_mod.design()["ball_diameter"].value if m.ball_diameter is None else Q_(m.ball_diameter)
        rows.append({
            "design": name, "modules": str(m.modules), "harmonics": str(m.module.cam.harmonics),
            "stroke": f"{sigfig(m.module.cam.stroke.to('in').m, 3)} in",
            "ball": f"{sigfig(ball.to('in').m, 3)} in", "rotor": f"{sigfig(m.rotor_diameter.to('in').m, 3)} in",
            "port area": f"{sigfig(m.port_area.to('in**2').m, 3)} in²",
            "length": f"{sigfig(_length(m, ball).to('ft').m, 3)} ft",
            "rating 20 C / 300 C": f"{sigfig(j.rating_cold.pressure.to('psi').m, 3)} / "
                                   f"{sigfig(j.rating_hot.pressure.to('psi').m, 3)} psi ({j.rating_hot.binding})",
            "judged at": f"{sigfig(j.differential_pressure.to('psi').m, 3)} psi, 200 rpm",
            "torque 20 C / 300 C": f"{sigfig(j.cold.mean_torque.to('ft*lbf').m, 3)} / "
                                   f"{sigfig(j.hot.mean_torque.to('ft*lbf').m, 3)} ft·lbf",
            "overall efficiency 20 C / 300 C": f"{sigfig(j.cold.efficiency, 3)} / {sigfig(j.hot.efficiency, 3)}",
        })
    return rows
