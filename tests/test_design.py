"""The motor to order: the checks by hand, a design's modules and torque re-solved, a small synthesis whose designs
re-simulate to what it reports, and bad input."""

import math

import pytest

from pmcalc import Q_, design
from pmcalc.control_volume import MotorModel

REQ = design.Requirement(Q_(3.875, "in").to("m").m, 150e6, Q_(0.05, "in").to("m").m, 200 * 2 * math.pi / 60, 293.15)
DATA = {"harmonics": 2, "stroke": Q_(1.3125, "in").to("m").m, "cam_radius": Q_(0.875, "in").to("m").m,
        "clearance": Q_(0.001, "in").to("m").m, "port_area": Q_(0.25, "in**2").to("m**2").m, "valve_advance": 0.0,
        "differential_pressure": Q_(600, "psi").to("Pa").m, "ball_diameter": Q_(0.375, "in").to("m").m,
        "rotor_diameter": Q_(1.0, "in").to("m").m}


def test_the_requirement_is_eq_2_with_its_margin():
    # T = d_b^2 eps delta / 8 = 0.098425^2 m^2 x 150 MPa x 1.27 mm / 8 = 230.7 N m; x 1.2
    assert REQ.torque == pytest.approx(1.2 * 0.098425**2 * 150e6 * 0.00127 / 8, rel=1e-12)


def test_the_equivalent_hertz_contact_by_hand():
    # R = 3/16 in, groove 0.52 x 3/8 in: R_y = R r_g / (r_g - R) = 26 R, R_e = sqrt(26) R; E* = E / (2 (1 - nu^2))
    R = Q_(3 / 16, "in").to("m").m
    E_star = 200e9 / (2 * (1 - 0.29**2))
    p0 = (6 * 1e4 * E_star**2 / (math.pi**3 * 26 * R**2)) ** (1 / 3)
    from pmcalc.strength import hertz_equivalent_si
    assert hertz_equivalent_si(1e4, R, 0.52, 200e9, 0.29) == pytest.approx(p0, rel=1e-12)


def test_a_design_is_its_modules_re_solved():
    d = design.evaluate(DATA, REQ)
    assert d.model.modules == 2  # 204 ft*lbf with the margin; one module makes 115
    run = d.model.simulate(Q_(200, "rpm"), Q_(2600, "psi"), Q_(2000, "psi"), warn=False)
    # the data's design fails one check, pmcalc.strength's: its 3/8 in cam ball's exact elliptical Hertz pressure at
    # the run's peak force over ISO 76's 4200 MPa with the contact's safety factor (1.5 on the load) at 20 C
    from pmcalc import strength
    F_N = float(abs(run.module_force.to("N").m).max()) / math.cos(math.atan(1.5)) / 2
    p0 = float(strength.hertz_elliptic_si(F_N, Q_(0.1875, "in").to("m").m, 0.52, 200e9, 0.29))
    assert d.checks["cam ball contact"] == pytest.approx(p0 / (4200e6 / 1.5 ** (1 / 3)), rel=1e-3)
    assert d.checks["cam ball contact"] > 1 and not d.feasible and d.binding == "cam ball contact"
    # every strength check of the synthesis is pmcalc.strength's on the whole motor's run
    ratios = {c.name: c.ratio for c in strength.axial_checks(d.model, run, Q_(2600, "psi"), Q_(2000, "psi"))}
    assert {k: d.checks[k] for k in ratios} == pytest.approx(ratios, rel=2e-3)
    assert d.torque.to("ft*lbf").m == pytest.approx(run.mean_torque.to("ft*lbf").m, rel=1e-4)
    assert d.efficiency == pytest.approx(run.efficiency, rel=1e-3)
    assert d.checks["torque"] == pytest.approx(REQ.torque / run.mean_torque.to("N*m").m, rel=1e-4)
    # the module's length: 2 S + ball + piston + 2 glands + valve = 2.625 + 0.375 + 2 + 1 + 1 = 7 in, two of them and
    # the 24 in ends
    assert d.length.to("in").m == pytest.approx(2 * 7.0 + 24, rel=1e-12)
    # the pressure angle is chapter 3's, atan(m S / 2 r) = atan(1.5) for the data's cam
    assert d.checks["pressure angle"] == pytest.approx(math.atan(1.5) / math.radians(65), rel=1e-9)
    assert d.binding == max(d.checks, key=d.checks.get)


def test_a_small_synthesis_re_simulates_to_its_designs():
    front = design.synthesize(Q_(3.875, "in"), "Sierra White granite", Q_(0.05, "in/rev"), Q_(200, "rpm"),
                              Q_(20, "degC"), floors=(0.75,), maxiter=4, popsize=4)
    assert front
    for d in front:
        assert d.feasible and d.efficiency >= 0.75 and isinstance(d.model, MotorModel)
        exhaust = Q_(2000, "psi")
        run = d.model.simulate(Q_(200, "rpm"), exhaust + d.differential_pressure, exhaust, warn=False)
        assert run.mean_torque.to("N*m").m >= REQ.torque * (1 - 1e-3)
        # the one set of checks holds at the design's pressure and temperature
        from pmcalc import strength
        assert strength.survives(strength.axial_checks(d.model, run, exhaust + d.differential_pressure, exhaust))
        assert run.efficiency == pytest.approx(d.efficiency, rel=2e-3)
        assert not run.cavitation


def test_bad_input_names_the_parameter():
    with pytest.raises(ValueError, match="rock = 'cheese' is not in data/rocks.csv"):
        design.synthesize(Q_(3.875, "in"), "cheese", Q_(0.05, "in/rev"), Q_(200, "rpm"), Q_(20, "degC"))
    with pytest.raises(Exception, match="depth_of_cut .* is per revolution"):
        design.synthesize(Q_(3.875, "in"), "sierra_white", Q_(0.05, "in"), Q_(200, "rpm"), Q_(20, "degC"))
    with pytest.raises(ValueError, match="temperature = 400 °C is outside the valid range"):
        design.synthesize(Q_(3.875, "in"), "sierra_white", Q_(0.05, "in/rev"), Q_(200, "rpm"), Q_(400, "degC"))
    for margin in (0, -1.2, 0.9, True):  # a margin is a factor at least 1 on the bit's torque
        with pytest.raises(ValueError, match=f"margin = {margin!r} is outside the valid range \\[1, 10\\]"):
            design.synthesize(Q_(3.875, "in"), "sierra_white", Q_(0.05, "in/rev"), Q_(200, "rpm"), Q_(20, "degC"),
                              margin=margin)
    # a refused speed is shown in rpm, as it was given (not in rad/s)
    with pytest.raises(ValueError, match=r"rotary_speed = -5 rpm is outside the valid range \(0, inf\) rpm"):
        design.requirement(Q_(3.875, "in"), "sierra_white", Q_(0.05, "in/rev"), Q_(-5, "rpm"), Q_(20, "degC"))
    assert design.requirement(Q_(3.875, "in"), "sierra_white", Q_(0.05, "in/rev"), Q_(150, "rpm"),
                              Q_(20, "degC")).rotary_speed == pytest.approx(150 * 2 * math.pi / 60, rel=1e-15)


def test_the_rotary_family():
    from pmcalc.control_volume.rotary import RotaryMotorModel
    from pmcalc.rotary import RotaryModule
    req = design.requirement(Q_(4.75, "in"), "sierra_white", Q_(0.1, "in/rev"), Q_(150, "rpm"), Q_(20, "degC"))
    x = {"harmonics": 3, "blade_length": Q_(2, "in").to("m").m, "differential_pressure": Q_(600, "psi").to("Pa").m}
    d = design.evaluate_rotary(x, req)
    # one module with chapter 9's ports (sized at the requirement's speed) by its control volume
    one = RotaryMotorModel.from_data(modules=1, harmonics=3, blades=3, blade_length=Q_(2, "in"),
                                     design_speed=Q_(150, "rpm"))
    run = one.simulate(Q_(150, "rpm"), Q_(2600, "psi"), Q_(2000, "psi"), rtol=1e-5, periodic_tol=1e-4, points=361)
    t = run.mean_torque.to("N*m").m
    assert d.family == "rotary" and d.modules == max(2, math.ceil(req.torque / t))
    assert d.torque.to("N*m").m == pytest.approx(d.modules * t, rel=1e-9)
    assert d.model.modules == d.modules and d.model.port_area == one.port_area
    assert d.efficiency == pytest.approx(run.efficiency, rel=1e-9)  # the overall one, as the axial family's
    # below chapter 6's lossless block diagram's mechanical efficiency, an upper bound
    block = RotaryModule.from_data(harmonics=3, blades=3, blade_length=Q_(2, "in"))
    assert d.efficiency < block.mechanical_efficiency()
    # two modules at least, even where one would make the torque (they start from every angle)
    small = design.requirement(Q_(3, "in"), "berea", Q_(0.01, "in/rev"), Q_(150, "rpm"), Q_(20, "degC"))
    assert design.evaluate_rotary(x, small).modules == 2
    with pytest.raises(ValueError, match="family = 'turbine' is not one of"):
        design.synthesize(Q_(4.75, "in"), "sierra_white", Q_(0.1, "in/rev"), Q_(150, "rpm"), Q_(20, "degC"),
                          family="turbine")


def _synthesis_study():
    import importlib.util
    from pathlib import Path
    path = Path(__file__).resolve().parents[1] / "tools" / "synthesis_study.py"
    spec = importlib.util.spec_from_file_location("synthesis_study", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_every_precomputed_design_passes_the_strength_checks_at_its_temperature():
    # data/synthesis.json's designs, re-evaluated here: feasible, and pmcalc.strength's checks hold on the whole
    # motor's run at the case's temperature (the synthesis has no strength rules of its own)
    import json

    from pmcalc import strength
    from pmcalc.core.data import data_dir
    tool = _synthesis_study()
    cases = json.loads((data_dir() / "synthesis.json").read_text())["cases"]
    seen = 0
    for label, (bit, rock, depth, speed) in tool.CASES.items():
        for tlabel, temperature in tool.TEMPERATURES.items():
            req = design.requirement(bit, rock, depth, speed, temperature)
            for record in cases[f"{label}, {tlabel}"]["front"]:
                d = design.evaluate(design.record_variables(record), req)
                assert d.feasible, (label, tlabel, d.binding, d.checks[d.binding])
                exhaust = Q_(2000, "psi")
                checks = strength.axial_checks(d.model, d.run, exhaust + d.differential_pressure, exhaust)
                assert strength.survives(checks) and d.model.temperature == temperature
                seen += 1
    assert seen >= 6


def test_the_reports_design_meets_the_requirement_at_both_temperatures_within_its_rating():
    from pmcalc.rating import rating
    rd = design.report_design()
    assert rd.hot.feasible and rd.cold.feasible and rd.hot.checks["torque"] <= 1 and rd.cold.checks["torque"] <= 1
    for t in (20, 300):
        r = rating(rd.model, Q_(t, "degC"))
        assert rd.differential_pressure <= r.pressure * (1 + 1e-3), t


def test_a_requirement_reads_in_oilfield_units():
    r = design.requirement(Q_(3.875, "in"), "sierra_white", Q_(0.05, "in/rev"), Q_(200, "rpm"), Q_(20, "degC"))
    assert r.required_torque.units == Q_(1, "ft*lbf").units
    assert r.required_torque.m == pytest.approx(Q_(r.torque, "N*m").to("ft*lbf").m, rel=1e-15)
    assert repr(r) == ("Requirement(3.875 in bit, rock 21.76 ksi, 0.05 in/rev, 200 rpm, 20 °C, margin 1.2: "
                       "204.2 ft·lbf)")


def test_the_report_design_file_is_the_synthesis_choice():
    # data/report_design.json (which the drilling dynamics build the motor from, below the synthesis) is what
    # pmcalc.design chooses today: stale after a new synthesis until tools/report_design.py is run
    import json

    from pmcalc.core.data import data_dir, report_design_overrides

    stored = json.loads((data_dir() / "report_design.json").read_text())["design"]
    assert stored == design.report_design_record(), "data/report_design.json is stale: run tools/report_design.py"
    chosen = design.report_design().model
    assert MotorModel.from_data(temperature=chosen.temperature, **report_design_overrides()) == chosen
