"""The public API fuzzed: property-based tests (hypothesis) over every public model function and class.

Inputs are drawn inside and beyond each parameter's symbol range (:mod:`pmcalc.core.symbols`, narrowed where the
function narrows it). Inside, a result is finite and physical (pressures at or above the vapour pressure,
efficiencies in (0, 1] or None with a named regime, torques finite, masses conserved) or a named error; outside,
a named error that names the parameter, its value and the valid range (an absolute pressure says *absolute*).

The profile (``tests/conftest.py``, env ``HYPOTHESIS_PROFILE``) bounds the time: "ci" (the default) is derandomized
with few examples; "long" (``make fuzz``) draws many, without a deadline. Each test names the public callables it
covers (:func:`covers`); :func:`test_every_public_name_is_fuzzed_or_excluded` fails on a public name that is
neither fuzzed nor excluded with a reason. The run's closing note (conftest's terminal summary) counts the
callables covered and the examples tried.
"""

from __future__ import annotations

import functools
import importlib
import math
from collections import Counter

import numpy as np
import pint
import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from pmcalc import Q_
from pmcalc.core.symbols import info

# -- bookkeeping: what is covered, what is excluded, how many examples ran ----------------------------------

#: The modules of the public API fuzzed here (pmcalc.dynamics, pmcalc.verdicts and pmcalc.uncertainty have their
#: own owners and tests; pmcalc.core and pmcalc.report are the boundary and the report's layer).
MODULES = ("requirements", "pdm", "pdm_capability", "kinematics", "cam_design", "forces", "axial_module",
           "swashplate", "housing", "fluid", "control_volume", "rotary", "comparison", "strength", "rating",
           "design", "drillstring", "sensitivity", "equations")

COVERED: set[str] = set()
#: Examples run per test (the closing note sums them).
FUZZ_TALLY: Counter = Counter()

_DATA = "a constant (data, not a callable)"
_SLOW = "a study of many control-volume solves (seconds to minutes each): too slow to fuzz; tested in its module"
EXCLUDED: dict[str, str] = {
    "pdm.RELATIONS": _DATA,
    "cam_design.RATIOS": _DATA,
    "fluid.P_MAX": _DATA, "fluid.T_MAX": _DATA, "fluid.T_MIN": _DATA,
    "control_volume.CAVITY_FLAG": _DATA,
    "control_volume.SolverError": "an exception class (raised, not called)",
    "control_volume.ValidityWarning": "a warning class (issued, not called)",
    "control_volume.SmallRadau": "the solver's integrator (scipy's OdeSolver interface), driven by simulate",
    "control_volume.ChamberMotor": "an abstract base: fuzzed through MotorModel and RotaryMotorModel",
    "control_volume.ChamberFluid": "the chamber fluid's SI record, built by simulate (fuzzed through it)",
    "control_volume.OperatingPoint": "an SI record built by simulate (fuzzed through it)",
    "control_volume.MotorSI": "an SI record built by MotorModel.si (fuzzed through simulate)",
    "control_volume.PortTiming": "an SI record built by MotorModel.si (fuzzed through simulate)",
    "control_volume.evaluate": "the post-processing of a solution inside simulate (fuzzed through it)",
    "control_volume.instantaneous_si": "the post-processing of a solution inside simulate (fuzzed through it)",
    "control_volume.StudyRow": "a study's result record", "control_volume.angle_map": _SLOW,
    "control_volume.convergence": _SLOW, "control_volume.gap_study": _SLOW, "control_volume.operating_map": _SLOW,
    "control_volume.valve_study": _SLOW, "control_volume.recommended_valves": "needs a valve_study: " + _SLOW,
    "control_volume.ChamberDrive": "a Protocol (what a drive provides, not a callable): tests/test_third_motor.py",
    "control_volume.DriveMotor": "a motor of any drive: solved with a toy drive in tests/test_third_motor.py",
    "rotary.Block": "a block-diagram record built by RotaryModule.speed_chain/torque_chain (fuzzed)",
    "rotary.MotorStats": "motor_stats' result record (fuzzed through it)",
    "comparison.FluidRow": "fluid_comparison's result record", "comparison.fluid_comparison": _SLOW,
    "comparison.block_diagram_study": _SLOW,
    "comparison.at_flow": "a root search over simulate (several solves each): " + _SLOW,
    "comparison.pressure_for_torque": "a root search over simulate (several solves each): " + _SLOW,
    "strength.CONTACT_MODELS": _DATA, "strength.SAFETY_FACTORS": _DATA,
    "strength.Check": "a check's result record", "strength.Allowables": "allowables' result record (fuzzed)",
    "strength.axial_checks": "needs a Run (a solve); run_checks is fuzzed", "strength.rotary_run_checks": "needs a "
    "rotary Run (a solve): tested in tests/test_strength.py",
    "strength.max_pressure_for": "a bisection over a check function: tested in tests/test_strength.py",
    "strength.describe": "formats a list of checks (text)",
    "rating.rating_si": "the bisection over simulate behind rating (fuzzed through rating with a PDM)",
    "rating.Rating": "rating's result record",
    "rating.rated": "the model with its rating (a bisection over simulate): tested in tests/test_rated.py",
    "design.REPORT_CASE": _DATA, "design.ROTARY_VARIABLES": _DATA, "design.VARIABLES": _DATA,
    "design.ReportDesign": "report_design's record",
    "design.report_design_record": "report_design's choice as a dict (no inputs)",
    "design.Design": "evaluate's result record",
    "design.synthesize": "a long differential-evolution search (minutes)",
    "design.report_design": "synthesizes the report's design (minutes)",
    "design.evaluate_rotary": "a rotary solve per module count (seconds): tested in tests/test_design.py",
    "design.record_variables": "reads a synthesize record", "design.design": "reads the data file (no inputs)",
    "design.data_variables": "reads the data file", "design.Requirement": "requirement's SI record (fuzzed)",
    "drillstring.design": "reads the data file (no inputs)",
    "sensitivity.AXIAL_OUTPUTS": _DATA, "sensitivity.ROTARY_OUTPUTS": _DATA, "sensitivity.FILES": _DATA,
    "sensitivity.study": "a variance-based study (hundreds of solves)",
    "sensitivity.axial_outputs": "one solve per call: tested in tests/test_sensitivity.py",
    "sensitivity.rotary_outputs": "one rotary solve per call: tested in tests/test_sensitivity.py",
    "equations.PaperEquation": "the registry's record (fuzzed through get)", "equations.Step": "a derivation step",
    "equations.relation": "the lambdifier behind numeric (fuzzed through it)",
    "axial_module.design": "reads the data file (no inputs)", "axial_module.PhasingRow": "phasing_study's record",
    "axial_module.StartUp": "Motor.start_up's record (fuzzed)", "axial_module.TorqueStats": "a stats record (fuzzed)",
    "axial_module.law_study": "loops over stats (fuzzed); no inputs of its own",
    "rotary.design": "reads the data file (no inputs)",
    "cam_design.PreferredRatio": "preferred_ratio's record (fuzzed)", "cam_design.RatioSweep": "ratio_sweep's "
    "record (fuzzed)",
    "housing.Entry": "a table row record", "housing.HousingComparison": "housing_comparison's record",
    "pdm_capability.Capability": "capability's record (fuzzed)", "pdm_capability.SurveyPoint": "a survey record",
    "pdm_capability.survey_points": "reads the survey records (data), no numeric inputs",
    "fluid.WaterSI": "water_si's record (fuzzed)", "fluid.Water": "water's record (fuzzed)",
    "swashplate.piston_torque_relation": "a sympy relation (no inputs)",
    "requirements.Requirement": "requirement's record (fuzzed)",
}


def covers(*names):
    """Mark a test as fuzzing the public callables ``names`` (``module.name``) and count its examples."""
    COVERED.update(names)

    def wrap(fn):
        @functools.wraps(fn)
        def counted(*args, **kwargs):
            FUZZ_TALLY[fn.__name__] += 1
            return fn(*args, **kwargs)
        return counted
    return wrap


def few(n: int):
    """Settings for an expensive test: ``n`` examples under "ci", a tenth of the profile's under "long"."""
    base = settings.default.max_examples
    return settings(max_examples=max(n, min(base // 10, 10 * n)), deadline=None,
                    suppress_health_check=[HealthCheck.too_slow])


# -- strategies: inside and beyond a symbol's range -----------------------------------------------------------

def value_in(lo: float, hi: float, *, log: bool = True):
    """Floats in [lo, hi], log-uniform where both bounds are positive (so every decade is tried)."""
    if log and lo > 0:
        return st.floats(math.log10(lo), math.log10(hi)).map(lambda e: 10.0 ** e)
    return st.floats(lo, hi, allow_nan=False, allow_infinity=False)


def q(lo: float, hi: float, unit: str, *, log: bool = True):
    """Quantities in [lo, hi] ``unit``."""
    return value_in(lo, hi, log=log).map(lambda x: Q_(x, unit))


def beyond(key: str, unit: str, *, low=None, high=None, low_inclusive=None, high_inclusive=None):
    """Quantities of ``unit`` outside symbol ``key``'s range (narrowed like :func:`pmcalc.core.quantities.arg`):
    below its low, above its high, on an exclusive bound, NaN and +-inf."""
    meta = info(key)
    scale = Q_(1.0, meta.si).to(unit).magnitude if meta.si else 1.0
    lo = meta.low if low is None else low
    hi = meta.high if high is None else high
    lo_in = meta.low_inclusive if low_inclusive is None else low_inclusive
    hi_in = meta.high_inclusive if high_inclusive is None else high_inclusive
    options = [st.sampled_from([math.nan, math.inf, -math.inf])]
    # Clear of a bound by more than round-off (a subnormal -1e-323 rpm is -0.0 rev/s, on the bound).
    if math.isfinite(lo):
        a = lo * scale
        gap = 1e-9 * max(1.0, abs(a))
        options.append(st.floats(a - 1e6 * max(1.0, abs(a)), a - gap))
        if not lo_in:
            options.append(st.just(a))
    if math.isfinite(hi):
        b = hi * scale
        gap = 1e-9 * max(1.0, abs(b))
        options.append(st.floats(b + gap, b + 1e6 * max(1.0, abs(b))))
        if not hi_in:
            options.append(st.just(b))
    return st.one_of(options).map(lambda x: Q_(x, unit) if unit else x)


def finite(x) -> bool:
    """Every magnitude of ``x`` (a quantity, number or array) is finite."""
    m = x.m if isinstance(x, pint.Quantity) else x
    return bool(np.all(np.isfinite(np.asarray(m, dtype=float))))


def refuses(call, name: str, *, absolute: bool = False, exc=ValueError):
    """``call()`` raises ``exc`` naming ``name`` and its value (``name = ...``) and the valid range."""
    with pytest.raises(exc) as err:
        call()
    text = str(err.value)
    assert f"{name} = " in text, text
    assert "valid" in text, text
    if absolute:
        assert "absolute" in text, text
    return text


def unit_or_none(eff, regime=None):
    """An efficiency in (0, 1], or None where ``regime`` names why (braking, underfilled chambers)."""
    if eff is None:
        assert regime, "an efficiency of None needs a named regime"
    else:
        assert 0.0 < eff <= 1.0 + 1e-12, eff


# -- requirements --------------------------------------------------------------------------------------------

from pmcalc import requirements as rq  # noqa: E402

bits = q(1.0, 30.0, "in")
rock = q(100.0, 60e3, "psi")
cuts = q(1e-4, 2.0, "in/rev")
rpm = q(1.0, 2000.0, "rpm")
factor = st.floats(1.0, 5.0)


@given(bits, rock, cuts, factor)
@covers("requirements.bit_torque", "requirements.bit_torque_si", "requirements.rock_bit_parameter",
        "requirements.rock_bit_parameter_si", "requirements.torque_from_parameter",
        "requirements.torque_from_parameter_si", "requirements.largest_bit", "requirements.largest_bit_si",
        "requirements.specific_energy", "requirements.specific_energy_si")
def test_requirements_round_trip(d, eps, delta, k):
    T = rq.bit_torque(d, eps, delta, factor=k)
    assert finite(T) and T.m > 0
    K = rq.rock_bit_parameter(d, eps)
    assert rq.torque_from_parameter(K, delta, factor=k).to("N*m").m == pytest.approx(T.to("N*m").m, rel=1e-9)
    assert rq.largest_bit(T, eps, delta, factor=k).to("in").m == pytest.approx(d.to("in").m, rel=1e-9)
    E = rq.specific_energy(T / k, d, delta)
    assert E.to("psi").m == pytest.approx(eps.to("psi").m, rel=1e-9)  # Detournay: E = epsilon at the bit
    si = rq.bit_torque_si(d.to("m").m, eps.to("Pa").m, delta.to("m/rev").m / (2 * math.pi), k)
    assert math.isfinite(si) and si > 0
    assert math.isfinite(rq.rock_bit_parameter_si(d.to("m").m, eps.to("Pa").m))
    assert math.isfinite(rq.torque_from_parameter_si(1.0, 1e-3, k))
    assert math.isfinite(rq.largest_bit_si(si, eps.to("Pa").m, 1e-3, k))
    assert math.isfinite(rq.specific_energy_si(si, d.to("m").m, 1e-3))


@given(cuts, rpm, bits, rock, factor)
@covers("requirements.depth_of_cut", "requirements.depth_of_cut_si", "requirements.rate_of_penetration",
        "requirements.rate_of_penetration_si", "requirements.motor_power", "requirements.motor_power_si",
        "requirements.requirement")
def test_requirements_speeds_and_power(delta, n, d, eps, k):
    rop = rq.rate_of_penetration(delta, n)
    assert finite(rop) and rop.m > 0
    assert rq.depth_of_cut(rop, n).to("in/rev").m == pytest.approx(delta.to("in/rev").m, rel=1e-9)
    r = rq.requirement(d, eps, rop, n, factor=k)
    assert finite(r.torque) and r.torque.m > 0 and finite(r.power) and r.power.m > 0
    assert rq.motor_power(r.torque, n).to("hp").m == pytest.approx(r.power.to("hp").m, rel=1e-9)
    assert math.isfinite(rq.depth_of_cut_si(1e-3, 2.0)) and math.isfinite(rq.rate_of_penetration_si(1e-3, 2.0))
    assert math.isfinite(rq.motor_power_si(100.0, 2.0))


REQ_ARGS = {"bit_diameter": ("d_b", "in"), "ucs": ("epsilon", "psi"), "depth_of_cut": ("delta", "in/rev")}


@given(st.sampled_from(sorted(REQ_ARGS)), st.data())
@covers()
def test_requirements_refuse_outside(which, data):
    key, unit = REQ_ARGS[which]
    good = {"bit_diameter": Q_(8.5, "in"), "ucs": Q_(20e3, "psi"), "depth_of_cut": Q_(0.1, "in/rev")}
    good[which] = data.draw(beyond(key, unit))
    refuses(lambda: rq.bit_torque(**good), which)
    bad_factor = data.draw(st.one_of(st.floats(max_value=1.0, exclude_max=True), st.just(math.nan)))
    refuses(lambda: rq.bit_torque(Q_(8.5, "in"), Q_(20e3, "psi"), Q_(0.1, "in/rev"), factor=bad_factor), "factor")
    refuses(lambda: rq.motor_power(Q_(1000, "ft*lbf"), data.draw(beyond("N_m", "rpm"))), "rotary_speed")


# -- forces ---------------------------------------------------------------------------------------------------

from pmcalc import forces  # noqa: E402

mu = st.floats(0.0, 0.99)
phi = q(-89.9, 89.9, "deg", log=False)
force = q(-1e6, 1e6, "lbf", log=False)


@given(force, phi, q(0.1, 20.0, "in"), mu)
@covers("forces.normal_force", "forces.tangential_force", "forces.harmonic_drive_torque", "forces.drive_efficiency",
        "forces.self_locking", "forces.wedged", "forces.check_wedge", "forces.normal_si", "forces.tangential_si",
        "forces.torque_si", "forces.friction_angle", "forces.best_pressure_angle")
def test_forces_inside(F, angle, r, m):
    Fn, ph = F.to("N").m, angle.to("rad").m
    if forces.wedged(Fn, ph, m):
        # Wedged: a named error, never a silent infinity.
        refuses(lambda: forces.normal_force(F, angle, m), "pressure_angle")
        with pytest.raises(ValueError, match="wedges"):
            forces.check_wedge(Fn, ph, m)
        return
    forces.check_wedge(Fn, ph, m)
    N = forces.normal_force(F, angle, m)
    Ft = forces.tangential_force(F, angle, m)
    T = forces.harmonic_drive_torque(F, angle, r, m)
    assert finite(N) and finite(Ft) and finite(T) and N.m >= 0
    assert T.to("N*m").m == pytest.approx(Ft.to("N").m * r.to("m").m, rel=1e-9, abs=1e-9)
    # Self-locking is a regime, not an error: the module absorbs torque there (F_T <= 0 for F_A >= 0).
    if bool(forces.self_locking(angle, m)) and Fn > 0:
        assert Ft.m <= 1e-9 * abs(Fn)
    eff = float(forces.drive_efficiency(angle, m))
    assert eff <= 1.0 + 1e-12 and not math.isnan(eff)
    si = (forces.normal_si(Fn, ph, m), forces.tangential_si(Fn, ph, m), forces.torque_si(Fn, ph, r.to("m").m, m))
    assert all(finite(x) for x in si)
    rho = forces.friction_angle(m)
    best = forces.best_pressure_angle(m)
    assert 0 <= rho.to("deg").m < 45 and 45 <= best.to("deg").m < 67.5


@given(st.data())
@covers()
def test_forces_refuse_outside(data):
    refuses(lambda: forces.normal_force(Q_(1, "lbf"), Q_(10, "deg"), data.draw(beyond("mu", "", high_inclusive=False,
                                                                                   high=1.0))), "friction")
    refuses(lambda: forces.drive_efficiency(data.draw(beyond("phi", "rad", low=-math.pi / 2, high=math.pi / 2)), 0.1),
            "pressure_angle")
    refuses(lambda: forces.harmonic_drive_torque(Q_(1, "lbf"), Q_(10, "deg"), data.draw(beyond("r", "in")), 0.1),
            "radius")
    refuses(lambda: forces.piston_reaction(Q_(100, "psi"), Q_(10, "psi"), data.draw(beyond("A_p", "in**2")),
                                           Q_(1, "lb"), Q_(0, "in/s**2")), "piston_area")


@given(q(-1e4, 1e4, "psi", log=False), q(-1e4, 1e4, "psi", log=False), q(0.01, 100, "in**2"), q(0.01, 100, "lb"),
       q(-1e6, 1e6, "in/s**2", log=False))
@covers("forces.piston_reaction", "forces.piston_reaction_si")
def test_piston_reaction(p1, p2, A, m, a):
    F = forces.piston_reaction(p1, p2, A, m, a)
    assert finite(F)
    expect = (p1 - p2).to("Pa").m * A.to("m**2").m - m.to("kg").m * a.to("m/s**2").m
    assert F.to("N").m == pytest.approx(expect, rel=1e-9, abs=1e-6)
    assert math.isfinite(forces.piston_reaction_si(1e-3, 1e6, 1e5, 1.0, 10.0))


# -- kinematics and cam design ---------------------------------------------------------------------------------

from pmcalc import cam_design, kinematics  # noqa: E402

laws = st.sampled_from(["harmonic", "cycloidal", "polynomial345"])


@given(laws, q(0.01, 5.0, "in"), q(0.1, 10.0, "in"), st.integers(1, 8), q(-720, 720, "deg", log=False), rpm)
@covers("kinematics.cam", "kinematics.CamLaw", "kinematics.HarmonicCam", "kinematics.CycloidalCam",
        "kinematics.PolynomialCam")
def test_cam_inside(law, S, r, m, theta, n):
    c = kinematics.cam(law, S, r, m)
    assert isinstance(c, kinematics.CamLaw)
    z = c.displacement(theta)
    assert finite(z) and -1e-12 <= z.to("in").m <= S.to("in").m * (1 + 1e-9)
    for v in (c.velocity(theta), c.acceleration(theta), c.pressure_angle(theta), c.velocity_in_time(theta, n),
              c.acceleration_in_time(theta, n), c.peak_velocity, c.peak_acceleration, c.max_pressure_angle,
              c.peak_velocity_in_time(n), c.peak_acceleration_in_time(n)):
        assert finite(v)
    assert abs(c.pressure_angle(theta).to("deg").m) < 90


@given(laws, st.data())
@covers()
def test_cam_refuses_outside(law, data):
    refuses(lambda: kinematics.cam(law, data.draw(beyond("S", "in")), Q_(1, "in"), 2), "stroke")
    refuses(lambda: kinematics.cam(law, Q_(1, "in"), data.draw(beyond("r", "in")), 2), "radius")
    bad_m = data.draw(st.one_of(st.integers(max_value=0), st.floats(0.1, 0.9), st.just(math.nan)))
    refuses(lambda: kinematics.cam(law, Q_(1, "in"), Q_(1, "in"), bad_m), "harmonics")
    with pytest.raises(ValueError, match="law = 'spiral' is not a cam law"):
        kinematics.cam("spiral", Q_(1, "in"), Q_(1, "in"), 2)
    refuses(lambda: kinematics.cam(law, Q_(1, "in"), Q_(1, "in"), 2).velocity_in_time(
        Q_(0, "deg"), data.draw(beyond("N_m", "rpm", low=0.0, low_inclusive=True))), "rotary_speed")


@few(15)
@given(laws, st.integers(1, 4), mu)
@covers("cam_design.ratio_sweep", "cam_design.preferred_ratio", "cam_design.ratio_study")
def test_cam_design_inside(law, m, f):
    sweep = cam_design.ratio_sweep(law, m, f, ratios=(0.2, 0.5, 1.0, 2.0))
    assert np.all(np.isfinite(sweep.max_pressure_angle)) and np.all(np.isfinite(sweep.ideal_torque_per_force))
    assert np.all(np.isfinite(sweep.torque_per_force) | np.isnan(sweep.torque_per_force))
    try:
        best = cam_design.preferred_ratio(law, m, f, ratios=(0.2, 0.5, 1.0, 2.0))
    except ValueError as e:
        assert f"friction = {f:.4g}" in str(e) and "valid range" in str(e)
    else:
        assert 0 < best.efficiency <= 1 and math.isfinite(best.torque_per_force)
    study = cam_design.ratio_study(f, laws=(law,), harmonics=(m,))
    assert study


# -- axial module, swash plate, housing ------------------------------------------------------------------------

from pmcalc import axial_module, housing, swashplate  # noqa: E402

dp = q(1.0, 5000.0, "psi")


@given(dp, q(0.0, 600.0, "rpm", log=False), st.integers(1, 4), st.floats(0.0, 0.3), q(0, 360, "deg", log=False))
@covers("axial_module.design_module", "axial_module.AxialModule", "axial_module.Motor",
        "axial_module.phasing_study")
def test_axial_module_inside(p, n, modules, f, theta):
    mod = axial_module.design_module(friction=f)
    assert isinstance(mod, axial_module.AxialModule)
    assert finite(mod.torque(theta, p, n)) and finite(mod.axial_force(theta, p, n))
    stats = mod.stats(p, n)
    assert finite(stats.mean) and finite(stats.minimum) and finite(stats.maximum)
    eff = mod.mechanical_efficiency(p, n)
    assert eff is None or (math.isfinite(eff) and eff <= 1.0 + 1e-9)
    assert mod.ideal_mean_torque(p).m > 0 and finite(mod.ideal_flow(n)) and finite(mod.pressure_force(p))
    motor = axial_module.Motor(mod, modules)
    assert finite(motor.torque(theta, p, n)) and finite(motor.stats(p, n).mean)
    start = motor.start_up(p)
    assert isinstance(start.can_start, bool) and finite(start.minimum)
    rows = axial_module.phasing_study(mod, p, n, modules=(modules,))
    assert rows and all(finite(r.running.mean) for r in rows)


@given(st.data())
@covers()
def test_axial_module_refuses_outside(data):
    mod = axial_module.design_module()
    refuses(lambda: mod.torque(Q_(0, "deg"), data.draw(beyond("Delta_p_m", "psi")), Q_(0, "rpm")),
            "differential_pressure")
    refuses(lambda: mod.torque(Q_(0, "deg"), Q_(100, "psi"), data.draw(beyond("N_m", "rpm", low=0.0,
                                                                            low_inclusive=True))), "rotary_speed")
    refuses(lambda: axial_module.Motor(mod, data.draw(st.integers(max_value=0))), "modules")


@given(st.integers(1, 15), dp, q(0, 360, "deg", log=False), st.floats(0.1, 4.0))
@covers("swashplate.SwashPlateMotor", "swashplate.design_motor", "swashplate.ripple_closed_form",
        "swashplate.ripple_sweep")
def test_swashplate_inside(n, p, theta, k):
    m = swashplate.design_motor(n)
    assert finite(m.torque(theta, p)) and finite(m.piston_torque(theta, p)) and m.ideal_mean_torque(p).m > 0
    s = m.stats(p)
    assert s.minimum.m <= s.mean.m * (1 + 1e-9) <= s.maximum.m * (1 + 1e-9)
    assert finite(m.scaled(k).displacement)
    r = swashplate.ripple_closed_form(n)
    assert math.isfinite(r) and r >= 0
    sweep = swashplate.ripple_sweep(m, (n,), p)
    assert sweep is not None


@given(st.data())
@covers()
def test_swashplate_refuses_outside(data):
    m = swashplate.design_motor()
    refuses(lambda: swashplate.SwashPlateMotor(9, m.pitch_radius, m.piston_bore,
                                               data.draw(beyond("alpha_b", "deg", high=math.pi / 4))), "swash_angle")
    refuses(lambda: swashplate.SwashPlateMotor(9, data.draw(beyond("R_s", "in")), m.piston_bore, m.swash_angle),
            "pitch_radius")
    refuses(lambda: m.torque(Q_(0, "deg"), data.draw(beyond("Delta_p_m", "psi"))), "differential_pressure")
    refuses(lambda: swashplate.ripple_closed_form(data.draw(st.integers(max_value=0))), "pistons")


@given(q(1.0, 1e5, "ft*lbf"), q(1.0, 1e4, "ft*lbf"), q(0.1, 100.0, "in**3/rev"), q(1.0, 20.0, "in"))
@covers("housing.modules_needed", "housing.pressure_needed", "housing.scaled_barrel", "housing.housing_comparison")
def test_housing_inside(need, one, D, barrel):
    n = housing.modules_needed(need, one)
    assert isinstance(n, int) and n >= 1 and n * one.m >= need.to(one.u).m * (1 - 1e-9)
    p = housing.pressure_needed(need, D)
    assert finite(p) and p.m > 0
    d = housing.scaled_barrel(barrel, need, one)
    assert finite(d) and d.m > 0


@given(st.data())
@covers()
def test_housing_refuses_outside(data):
    refuses(lambda: housing.modules_needed(Q_(100, "ft*lbf"), data.draw(beyond("T_r", "ft*lbf", low=0.0))),
            "module_torque")
    refuses(lambda: housing.pressure_needed(Q_(100, "ft*lbf"), data.draw(beyond("D_p", "in**3/rev"))), "displacement")
    refuses(lambda: housing.scaled_barrel(data.draw(beyond("d_s", "in")), Q_(100, "ft*lbf"), Q_(10, "ft*lbf")),
            "barrel_diameter")


def test_housing_comparison_runs():
    COVERED.add("housing.housing_comparison")
    from pmcalc import pdm
    comp = housing.housing_comparison(housing.Entry("bit", "hard rock", Q_(1000, "ft*lbf")),
                                      axial_module.design_module(), swashplate.design_motor(),
                                      next(iter(pdm.motors().values())), Q_(1000, "psi"), Q_(3000, "psi"),
                                      Q_(6, "in"), Q_(200, "rpm"))
    assert comp.modules_needed >= 1 and finite(comp.swash_pressure_needed)


# -- the PDM and its capability --------------------------------------------------------------------------------

from pmcalc import pdm, pdm_capability  # noqa: E402


@given(st.floats(0.0, 1.0), st.floats(0.0, 1.2), st.booleans())
@covers("pdm.PDM", "pdm.load", "pdm.motors")
def test_pdm_inside(dp_frac, q_frac, extrapolate):
    (name, motor), = list(pdm.motors().items())[:1]
    assert pdm.load(name) == motor
    stall = motor.stall_differential_pressure
    p = stall * dp_frac
    flow = motor.flow_min + (motor.flow_max - motor.flow_min) * min(q_frac, 1.0)
    if extrapolate:
        flow = motor.flow_max * q_frac + Q_(1e-6, "gpm")
    T = motor.torque(p, extrapolate=extrapolate)
    assert finite(T) and T.m >= 0
    try:
        n = motor.speed(flow, p, extrapolate=extrapolate)
    except ValueError as e:
        assert "would not turn" in str(e)
        return
    assert finite(n) and n.m > 0
    eff = motor.efficiency(flow, p, extrapolate=extrapolate)
    assert 0.0 <= eff <= 1.0 + 1e-12
    assert motor.output_power(flow, p, extrapolate=extrapolate).to("hp").m == pytest.approx(
        eff * motor.hydraulic_power(flow, p, extrapolate=extrapolate).to("hp").m, rel=1e-9, abs=1e-12)


@given(st.data())
@covers()
def test_pdm_refuses_outside(data):
    motor = next(iter(pdm.motors().values()))
    stall = motor.stall_differential_pressure.to("Pa").m
    refuses(lambda: motor.torque(data.draw(beyond("Delta_p_m", "psi", high=stall, high_inclusive=True))),
            "differential_pressure")
    fmin, fmax = motor.flow_min.to("m**3/s").m, motor.flow_max.to("m**3/s").m
    refuses(lambda: motor.speed(data.draw(beyond("Q", "gpm", low=fmin, low_inclusive=True, high=fmax,
                                                 high_inclusive=True)), Q_(100, "psi")), "flow_rate")
    with pytest.raises(KeyError, match="no motor 'no-such-motor'.*known"):
        pdm.load("no-such-motor")


@few(15)
@given(bits, rock, q(0.01, 1.0, "in/rev"), factor)
@covers("pdm_capability.capability", "pdm_capability.largest_bit", "pdm_capability.capability_table",
        "pdm_capability.requirement_band")
def test_pdm_capability_inside(d, eps, delta, k):
    motor = next(iter(pdm.motors().values()))
    c = pdm_capability.capability(motor, d, eps, delta, factor=k)
    assert finite(c.depth_of_cut) and c.depth_of_cut.m > 0 and finite(c.differential_pressure)
    assert c.depth_of_cut.to("in/rev").m <= delta.to("in/rev").m * (1 + 1e-9)
    b = pdm_capability.largest_bit(motor, eps, delta, factor=k)
    assert finite(b) and b.m > 0
    from pmcalc.core.data import load_rocks
    table = pdm_capability.capability_table(motor, d, list(load_rocks().values())[:1], delta, factor=k)
    assert len(table) == 1
    band = pdm_capability.requirement_band(motor.outer_diameter, (1.1, 1.6), eps, delta, Q_(150, "rpm"))
    assert band is not None


# -- fluid ------------------------------------------------------------------------------------------------------

from pmcalc import fluid  # noqa: E402

temps = q(0.5, 370.0, "degC", log=False)


@given(temps, st.floats(1e-6, 1.0), st.sampled_from(["water", "bentonite", "sepiolite"]))
@covers("fluid.water", "fluid.water_si", "fluid.vapour_pressure", "fluid.vapour_pressure_si", "fluid.fluid_state_si",
        "fluid.mud", "fluid.muds", "fluid.DrillingMud")
def test_fluid_inside(t, frac, which):
    T = t.to("K").m
    pv = fluid.vapour_pressure_si(T)
    assert math.isfinite(pv) and pv > 0
    assert fluid.vapour_pressure(t).to("Pa").m == pytest.approx(pv, rel=1e-12)
    p = pv + frac * (fluid.P_MAX - pv)
    w = fluid.water(t, Q_(p, "Pa"))
    assert w.pressure.to("Pa").m >= w.vapour_pressure.to("Pa").m
    for v in (w.density, w.bulk_modulus, w.isothermal_bulk_modulus, w.viscosity, w.speed_of_sound):
        assert finite(v) and v.m > 0
    s = fluid.water_si(T, p)
    assert s.density == pytest.approx(w.density.to("kg/m**3").m, rel=1e-12)
    f = "water" if which == "water" else fluid.mud(which)
    assert which == "water" or which in fluid.muds()
    if which != "water" and T > f.max_temperature:
        with pytest.raises(ValueError, match="temperature|T = "):
            fluid.fluid_state_si(f, T, p)
        return
    state = fluid.fluid_state_si(f, T, p)
    assert state.density > 0 and state.viscosity > 0 and state.bulk_modulus > 0 and state.yield_stress >= 0
    assert state.vapour_pressure <= p


@given(temps, st.floats(1e-9, 1.0))
@covers()
def test_water_below_vapour_pressure_is_refused(t, frac):
    pv = fluid.vapour_pressure_si(t.to("K").m)
    with pytest.raises(ValueError, match=r"pressure = .* is at or below the vapour pressure"):
        fluid.water(t, Q_(frac * pv, "Pa"))


@given(st.data())
@covers()
def test_fluid_refuses_outside(data):
    refuses(lambda: fluid.water(Q_(20, "degC"), data.draw(beyond("P", "psi", low=0.0, high=fluid.P_MAX,
                                                                 high_inclusive=True))), "pressure", absolute=True)
    refuses(lambda: fluid.water(data.draw(st.one_of(q(-273, -0.01, "degC", log=False), q(374.0, 1e4, "degC"),
                                                    st.just(Q_(math.nan, "degC")))), Q_(1000, "psi")), "temperature")
    refuses(lambda: fluid.vapour_pressure(data.draw(st.one_of(q(-100, -0.01, "degC", log=False),
                                                              q(374.0, 1e4, "degC")))), "temperature")
    with pytest.raises(ValueError, match="mud"):
        fluid.mud("custard")


@given(value_in(500, 3000), value_in(1e-3, 10), value_in(1e-4, 1), value_in(1e-4, 1), value_in(0.0, 50, log=False),
       value_in(1e3, 1e7), value_in(1e-6, 1e-3), value_in(1e-3, 1.0))
@covers("fluid.bingham_reynolds_si", "fluid.hedstrom_number_si", "fluid.hanks_critical_reynolds",
        "fluid.bingham_slot_flow_si")
def test_bingham_inside(rho, v, d, mu_p, tau_y, dp_, h, L):
    re = fluid.bingham_reynolds_si(rho, v, d, mu_p)
    he = fluid.hedstrom_number_si(rho, tau_y, mu_p, d)
    assert math.isfinite(re) and re > 0 and math.isfinite(he) and he >= 0
    rc = fluid.hanks_critical_reynolds(he)
    assert math.isfinite(rc) and rc >= 2000 * (1 - 1e-9)
    flow = fluid.bingham_slot_flow_si(dp_, 0.01, h, L, mu_p, tau_y)
    assert np.all(np.isfinite(flow)) and np.all(np.asarray(flow) >= 0)
    # A yield stress only holds flow back: never more than the Newtonian slot's.
    assert np.all(np.asarray(flow) <= fluid.bingham_slot_flow_si(dp_, 0.01, h, L, mu_p, 0.0) * (1 + 1e-9) + 1e-30)


# -- control volume: a few solves -------------------------------------------------------------------------------

from pmcalc import control_volume as cv  # noqa: E402


@pytest.fixture(scope="module")
def axial_model():
    return cv.MotorModel.from_data()


def check_run(run, supply_psi, exhaust_psi):
    """A run's physics: finite, pressures at or above the vapour pressure, efficiencies in (0, 1] or None with a
    named regime, mass conserved (the supply's mean flow is the exhaust's and the compressibility's)."""
    for name in ("mean_torque", "mean_supply_flow", "hydraulic_power", "shaft_power", "max_pressure"):
        assert finite(getattr(run, name)), name
    assert np.all(np.isfinite(run.chamber_pressure.m)) and np.all(np.isfinite(run.torque.m))
    floor = run.vapour_pressure.to("psi").m
    assert run.min_pressure.to("psi").m >= floor * (1 - 1e-6) - 1e-6
    assert np.all(run.chamber_pressure.to("psi").m >= floor * (1 - 1e-6) - 1e-6)
    for eff in (run.efficiency, run.mechanical_efficiency, run.volumetric_efficiency):
        unit_or_none(eff, run.regime if eff is None else None)
    assert run.regime in ("motor", "brake")
    if run.converged:
        supply, out = run.mean_supply_flow.to("gpm").m, run.mean_exhaust_flow.to("gpm").m
        comp = run.mean_compressibility_flow.to("gpm").m
        assert supply == pytest.approx(out + comp, rel=2e-2, abs=1e-2 * max(1.0, abs(supply)))


@few(3)
@given(q(50, 400, "rpm"), q(100, 1500, "psi"), q(14.7, 3000, "psi"))
@covers("control_volume.MotorModel", "control_volume.Run", "control_volume.Gap", "control_volume.design",
        "control_volume.liner_stiffness_si")
def test_control_volume_simulate(axial_model, n, dpm, pe):
    run = axial_model.simulate(n, pe + dpm, pe, rtol=1e-5, periodic_tol=1e-4, points=361, warn=False)
    check_run(run, (pe + dpm).m, pe.m)
    assert all(isinstance(g, cv.Gap) for g in axial_model.gaps().values())
    assert cv.design()
    k = cv.liner_stiffness_si(0.05, 0.08, 2e11, 0.3)
    assert math.isfinite(k) and k > 0


@given(value_in(1e-3, 1.0), st.floats(1.001, 5.0), value_in(1e9, 4e11), st.floats(-0.99, 0.49), st.data())
@covers()
def test_liner_stiffness(bore, ratio, E, nu, data):
    k = cv.liner_stiffness_si(bore, bore * ratio, E, nu)
    assert math.isfinite(k) and k > 0
    thin = data.draw(st.floats(0.0, 1.0))
    refuses(lambda: cv.liner_stiffness_si(bore, bore * thin, E, nu), "outer")  # was a negative K_c, silently
    refuses(lambda: cv.liner_stiffness_si(bore, bore * ratio, -E, nu), "youngs")


@given(st.data())
@covers()
def test_control_volume_refuses_outside(axial_model, data):
    pe = data.draw(beyond("P_e", "psi"))
    refuses(lambda: axial_model.simulate(Q_(200, "rpm"), Q_(3000, "psi"), pe), "exhaust_pressure", absolute=True)
    ps = data.draw(beyond("P_s", "psi"))
    refuses(lambda: axial_model.simulate(Q_(200, "rpm"), ps, Q_(2000, "psi")), "supply_pressure", absolute=True)
    refuses(lambda: axial_model.simulate(data.draw(beyond("N_m", "rpm")), Q_(3000, "psi"), Q_(2000, "psi")),
            "rotary_speed")


# -- rotary ---------------------------------------------------------------------------------------------------

from pmcalc import rotary  # noqa: E402


@given(st.integers(1, 6), st.integers(1, 4), dp, q(0, 600, "rpm", log=False), q(0, 360, "deg", log=False),
       q(1, 200, "gpm"))
@covers("rotary.RotaryModule", "rotary.configurations", "rotary.motor_stats")
def test_rotary_inside(m, modules, p, n, theta, flow):
    mod = list(rotary.configurations(6).values())[m - 1]
    assert finite(mod.torque(p, n)) and finite(mod.torque_at(theta, p, n)) and mod.ideal_mean_torque(p).m > 0
    eff = mod.mechanical_efficiency(p, n)
    assert eff is None or 0 < eff <= 1.0 + 1e-9
    assert 0 < mod.harmonic_drive_efficiency() <= 1
    assert finite(mod.speed(flow)) and mod.speed(flow).m > 0 and finite(mod.flow_at(theta, n))
    assert finite(mod.oscillation_frequency(n))
    assert mod.speed_chain(flow) and mod.torque_chain(p)
    s = rotary.motor_stats(mod, modules, p, n)
    assert finite(s.mean) and s.minimum.m <= s.mean.m * (1 + 1e-9) + 1e-9 and finite(s.rms)


@few(2)
@given(q(100, 300, "rpm"), q(200, 1500, "psi"))
@covers("control_volume.RotaryMotorModel")
def test_rotary_simulate(n, dpm):
    model = cv.RotaryMotorModel.from_data()
    pe = Q_(2000, "psi")
    run = model.simulate(n, pe + dpm, pe, rtol=1e-5, periodic_tol=1e-4, points=361, warn=False)
    check_run(run, (pe + dpm).m, pe.m)


@given(st.data())
@covers()
def test_rotary_refuses_outside(data):
    mod = next(iter(rotary.configurations(2).values()))
    refuses(lambda: mod.torque(data.draw(beyond("Delta_p_m", "psi"))), "differential_pressure")
    refuses(lambda: mod.speed(data.draw(beyond("Q", "gpm"))), "flow_rate")
    refuses(lambda: rotary.motor_stats(mod, data.draw(st.integers(max_value=0)), Q_(100, "psi")), "modules")


# -- strength ---------------------------------------------------------------------------------------------------

from pmcalc import strength  # noqa: E402


@given(q(0, 3e4, "psi", log=False), q(0, 3e4, "psi", log=False), q(0.1, 5, "in"), st.floats(1.01, 5.0))
@covers("strength.lame_stresses", "strength.lame_stresses_si", "strength.von_mises_si")
def test_lame_inside(p_in, p_out, a, ratio):
    b = a * ratio
    hoop, radial, vm = strength.lame_stresses(p_in, p_out, a, b)
    assert finite(hoop) and finite(radial) and finite(vm) and vm.m >= 0
    assert radial.to("psi").m == pytest.approx(-p_in.to("psi").m, rel=1e-9, abs=1e-6)
    assert math.isfinite(strength.von_mises_si(1e6, -1e6, 0.0))


@given(q(-1e5, 1e5, "ft*lbf", log=False), q(0.1, 10, "in"), st.floats(0.0, 0.99), q(0, 1e4, "psi", log=False),
       q(0.01, 5, "in"), q(0.01, 2, "in"), q(0, 1e5, "lbf", log=False), st.sampled_from(["elliptic", "equivalent"]))
@covers("strength.torsion_shear", "strength.torsion_shear_si", "strength.blade_bending", "strength.blade_bending_si",
        "strength.ball_contact", "strength.hertz_elliptic_si", "strength.hertz_equivalent_si")
def test_strength_formulae_inside(T, d_o, inner, dp_, span, t, F, contact):
    tau = strength.torsion_shear(T, d_o, d_o * inner if inner > 0 else None)
    assert finite(tau) and tau.m * np.sign(T.m) >= 0
    s = strength.blade_bending(dp_, span, t)
    assert finite(s)
    stress = strength.ball_contact(F, contact)
    assert finite(stress) and stress.m >= 0
    assert math.isfinite(strength.hertz_elliptic_si(1e3, 5e-3, 0.52, 2e11, 0.3))
    assert math.isfinite(strength.hertz_equivalent_si(1e3, 5e-3, 0.52, 2e11, 0.3))


@given(q(-40, 300, "degC", log=False), st.floats(1.0, 5.0), value_in(20, 70, log=False))
@covers("strength.allowables", "strength.steel_yield_factor", "strength.track_hardness", "strength.vickers",
        "strength.contact_limit_factor", "strength.materials")
def test_allowables_inside(t, sf, hrc):
    a = strength.allowables(t, safety_factor=sf)
    for v in (a.wall, a.shear, a.bending, a.contact):
        assert math.isfinite(v) and v > 0
    k = strength.steel_yield_factor(t)
    assert 0 < k <= 1.0 + 1e-9
    h = strength.track_hardness(t)
    assert math.isfinite(h) and h > 0
    assert strength.vickers(hrc) > 0 and 0 < strength.contact_limit_factor(hrc) <= 1.0 + 1e-9
    assert strength.materials()


@few(5)
@given(st.integers(1, 4), dp, q(14.7, 3000, "psi"))
@covers("strength.quasi_static_checks", "strength.rotary_checks", "strength.survives", "strength.run_checks")
def test_checks_inside(modules, p, pe):
    mod = next(iter(rotary.configurations(2).values()))
    checks = strength.rotary_checks(mod, modules, p, pe)
    assert checks and all(finite(c.value) and finite(c.limit) for c in checks)
    assert isinstance(strength.survives(checks), bool)
    model = cv.MotorModel.from_data()
    checks = strength.quasi_static_checks(model, p, pe)
    assert all(finite(c.value) and finite(c.limit) for c in checks)


@given(st.data())
@covers()
def test_strength_refuses_outside(data):
    refuses(lambda: strength.lame_stresses(data.draw(beyond("P", "psi", low=0.0, low_inclusive=True)), Q_(0, "psi"),
                                           Q_(1, "in"), Q_(2, "in")), "p_in", absolute=True)
    refuses(lambda: strength.lame_stresses(Q_(0, "psi"), Q_(1, "psi"), Q_(1, "in"),
                                           data.draw(st.one_of(q(1e-3, 1.0, "in"), beyond("r", "in")))), "r_out")
    refuses(lambda: strength.torsion_shear(Q_(100, "ft*lbf"), data.draw(beyond("D_o", "in"))), "d_outer")
    refuses(lambda: strength.ball_contact(data.draw(beyond("N", "lbf", low=0.0, low_inclusive=True))), "normal_force")
    refuses(lambda: strength.allowables(safety_factor=data.draw(st.floats(max_value=1.0, exclude_max=True))),
            "safety_factor")
    refuses(lambda: strength.allowables(data.draw(q(-1e4, -273.16, "degC", log=False))), "temperature")


# -- rating, design, drillstring, sensitivity, equations --------------------------------------------------------

from pmcalc import design, drillstring, equations, rating, sensitivity  # noqa: E402


@given(q(-20, 300, "degC", log=False))
@covers("rating.rating")
def test_rating_pdm_inside(t):
    motor = next(iter(pdm.motors().values()))
    r = rating.rating(motor, t)
    assert finite(r.pressure) and r.pressure.m >= 0 and finite(r.torque) and r.binding


@given(st.data())
@covers()
def test_rating_refuses_outside(data):
    with pytest.raises(TypeError, match="motor = "):
        rating.rating(data.draw(st.one_of(st.integers(), st.text(max_size=5))))
    refuses(lambda: rating.rating(next(iter(pdm.motors().values())), data.draw(q(-1e4, -273.16, "degC", log=False))),
            "temperature")


ROCKS = ("berea", "sierra_white")


@given(bits, st.sampled_from(ROCKS), q(0.005, 0.5, "in/rev"), q(50, 400, "rpm"), q(0.01, 369.99, "degC", log=False),
       st.floats(1.0, 10.0))
@covers("design.requirement", "design.module_length_si", "design.report_requirement")
def test_design_requirement_inside(d, rk, delta, n, t, margin):
    req = design.requirement(d, rk, delta, n, t, margin=margin)
    assert req.torque > 0 and math.isfinite(req.torque)
    length = design.module_length_si(0.02)
    assert math.isfinite(length) and length > 0
    assert design.report_requirement(t).torque > 0


@few(2)
@given(st.sampled_from([0.8, 1.0, 1.2]))
@covers("design.evaluate")
def test_design_evaluate(scale):
    req = design.requirement(Q_(4.75, "in"), "berea", Q_(0.05, "in/rev"), Q_(150, "rpm"), Q_(20, "degC"))
    x = dict(design.data_variables())
    d = design.evaluate(x, req, max_modules=3)
    assert isinstance(d.feasible, bool) and finite(d.length)
    assert d.efficiency is None or 0 < d.efficiency <= 1 or not d.feasible


@given(st.data())
@covers()
def test_design_refuses_outside(data):
    args = dict(bit_diameter=Q_(6, "in"), rock="berea", depth_of_cut=Q_(0.1, "in/rev"), rotary_speed=Q_(150, "rpm"),
                temperature=Q_(20, "degC"))
    which = data.draw(st.sampled_from(["bit_diameter", "depth_of_cut", "temperature"]))
    key, unit = {"bit_diameter": ("d_b", "in"), "depth_of_cut": ("delta", "in/rev"),
                 "temperature": ("T_f", "K")}[which]
    narrow = dict(low=273.15, high=643.15) if which == "temperature" else {}
    args[which] = data.draw(beyond(key, unit, **narrow))
    refuses(lambda: design.requirement(**args), which)
    refuses(lambda: design.requirement(Q_(6, "in"), "berea", Q_(0.1, "in/rev"), Q_(150, "rpm"), Q_(20, "degC"),
                                       margin=data.draw(st.one_of(st.floats(max_value=0.99), st.floats(10.01)))),
            "margin")


@few(15)
@given(q(40, 3000, "m"), q(3, 8, "in"), st.floats(0.2, 0.8), q(1e3, 1e5, "kg*m**2"), st.integers(1, 4))
@covers("drillstring.Section", "drillstring.Drillstring", "drillstring.resonances", "drillstring.resonances_si",
        "drillstring.uniform_frequencies_si")
def test_drillstring_inside(L, od, ratio, J, count):
    sec = drillstring.Section(L, od, od * ratio, Q_(80, "GPa"), Q_(7850, "kg/m**3"))
    string = drillstring.Drillstring((sec,), Q_(J.to("kg*m**2").m * 1e-3, "kg*m**2"))
    f = string.natural_frequencies(count)
    assert finite(f) and np.all(f.m > 0) and np.all(np.diff(f.m) > 0)
    u = drillstring.uniform_frequencies_si(sec.si, string.bottom_inertia_si, count)
    assert np.all(np.isfinite(u))
    res = drillstring.resonances(string, (2, 4), Q_([50, 300], "rpm"), count=count)
    assert res is not None
    assert isinstance(drillstring.resonances_si(u, (2,), 1.0, 100.0), list)
    refuses(lambda: drillstring.uniform_frequencies_si(sec.si, 1.0, 0), "count")  # was [], silently


@given(st.data())
@covers()
def test_drillstring_refuses_outside(data):
    refuses(lambda: drillstring.Section(data.draw(beyond("L_s", "m")), Q_(5, "in"), Q_(2, "in"), Q_(80, "GPa"),
                                        Q_(7850, "kg/m**3")), "length")


@given(st.sampled_from(sorted(sensitivity.axial_parameters())), st.sampled_from(["axial", "rotary"]),
       st.integers(1, 4096), st.integers(0, 2**31))
@covers("sensitivity.axial_parameters", "sensitivity.rotary_parameters", "sensitivity.inputs_hash")
def test_sensitivity_cheap(name, kind, samples, seed):
    params = sensitivity.axial_parameters() if kind == "axial" else sensitivity.rotary_parameters()
    assert params and name in sensitivity.axial_parameters()
    h = sensitivity.inputs_hash(kind, samples, seed)
    assert isinstance(h, str) and h == sensitivity.inputs_hash(kind, samples, seed)


@given(st.sampled_from(equations.available()), st.data())
@covers("equations.available", "equations.equation", "equations.get", "equations.numeric")
def test_equations_numeric(number, data):
    import sympy as sp
    eq = equations.equation(number)
    assert isinstance(eq, sp.Eq) and equations.get(number).number == number
    targets = sorted(s.name for s in eq.free_symbols)
    target = data.draw(st.sampled_from(targets))
    try:
        form = equations.numeric(number, target)
    except (RuntimeError, ValueError, NotImplementedError) as e:
        assert target in str(e) or "solution" in str(e)
        return
    needs = sorted(s.name for s in eq.free_symbols if s.name != target)
    vals = {n: data.draw(value_in(0.1, 10.0)) for n in needs}
    with np.errstate(all="ignore"):
        try:
            out = form(**vals)
        except (ValueError, ZeroDivisionError, TypeError) as e:
            assert str(e)
            return
    out = np.asarray(out, dtype=complex)
    assume(np.all(np.isfinite(out)))


# -- every public name: fuzzed or excluded with a reason ---------------------------------------------------------

def _public(module: str) -> list[str]:
    mod = importlib.import_module(f"pmcalc.{module}")
    names = getattr(mod, "__all__", None)
    assert names is not None, f"pmcalc.{module} has no __all__: its public API is unstated"
    return list(names)


def test_every_public_name_is_fuzzed_or_excluded():
    public = {f"{m}.{n}" for m in MODULES for n in _public(m)}
    missing = sorted(public - COVERED - set(EXCLUDED))
    assert not missing, f"public names neither fuzzed nor excluded with a reason: {missing}"
    stale = sorted((COVERED | set(EXCLUDED)) - public)
    assert not stale, f"fuzzed or excluded names that are not public: {stale}"
    assert not COVERED & set(EXCLUDED), sorted(COVERED & set(EXCLUDED))
    assert all(EXCLUDED.values())
