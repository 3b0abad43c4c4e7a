"""The control-volume model's physics beyond the paper (issue 14): the gaps' regime, cavitation, the stiffness
at the chamber's pressure, braking, one geometry, the sealed chamber; and the studies' decisions."""

import math
import warnings

import numpy as np
import pytest

from pmcalc import Q_
from pmcalc.control_volume import Gap, MotorModel, StudyRow, ValidityWarning, gap_study, recommended_valves
from pmcalc.control_volume.stiffness import ChamberFluid
from pmcalc.fluid import water_si

N, PS, PE = Q_(200, "rpm"), Q_(2600, "psi"), Q_(2000, "psi")
HOT = Q_(300, "degC")


@pytest.fixture(scope="module")
def model():
    return MotorModel.from_data()


# --- 1. the gaps' regime -------------------------------------------------------------------------------------

def test_the_gap_law_is_the_laminar_annulus_in_its_limit():
    # 20 C: the piston's gap at 600 psi, Re about 220: the regime law within 0.4 % of pi d c^3 dp / (12 mu L) (the
    # entrance and exit losses are what remains), and exactly it without them.
    w = water_si(293.15, 15.3e6)
    d, c, L = (2.25 + 1.0) * 0.0254, 0.001 * 0.0254, 2 * 0.0254
    dp = 600 * 6894.757
    textbook = math.pi * d * c**3 * dp / (12 * w.viscosity * L)
    regimes = Gap(math.pi * d, c, L).flow_si(dp, w.density, w.viscosity)
    assert regimes / textbook == pytest.approx(0.9965, abs=1e-3)
    assert Gap(math.pi * d, c, L, law="laminar").flow_si(dp, w.density, w.viscosity) == pytest.approx(textbook,
                                                                                                    rel=1e-12)
    # eccentric: the laminar flow factor 1 + 3/2 e^2
    ecc = Gap(math.pi * d, c, L, eccentricity=0.5, law="laminar").flow_si(dp, w.density, w.viscosity)
    assert ecc / textbook == pytest.approx(1.375, rel=1e-12)


def test_the_gap_law_is_turbulent_where_it_must_be():
    # At Re* = 2/3 Re = 1e5 Churchill's factor is the smooth-tube one: Blasius 0.3164 Re*^-0.25 within 3 %.
    import sympy as sp

    from pmcalc.core.symbols import sym
    from pmcalc.equations import gap_flow as gf

    f = sp.lambdify([sym("Re_g"), sym("e_g")], gf.friction_factor().rhs)
    assert f(1.5e5, 0.0) == pytest.approx(0.3164 * 1e5**-0.25, rel=0.03)
    assert f(1000.0, 0.0) == pytest.approx(96 / 1000, rel=1e-9)  # laminar: (f Re)_lam = 96
    # and the flow solved from it satisfies the energy balance it came from
    w = water_si(573.15, 15.3e6)
    gap = Gap(math.pi * 3.25 * 0.0254, 0.001 * 0.0254, 2 * 0.0254)
    dp = 600 * 6894.757
    q = gap.flow_si(dp, w.density, w.viscosity)
    u = q / (gap.width * gap.clearance)
    re = w.density * u * gap.hydraulic_diameter / w.viscosity
    balance = (1.5 + f(re, 0.0) * gap.length / gap.hydraulic_diameter) * w.density * u**2 / 2
    assert balance == pytest.approx(dp, rel=1e-6)


def test_hot_water_leaks_turbulently_and_less_than_the_laminar_law(model):
    rows = gap_study(model, Q_([20, 300], "degC"), N, PS, PE)
    cold, hot = rows
    assert cold["piston_regime"] == "laminar" and cold["gland_regime"] == "laminar"
    assert hot["piston_regime"] == "turbulent" and hot["gland_regime"] == "turbulent"
    # 20 C: laminar; what the regime law takes off is the entrance and exit loss, K_g Re / ((f Re) L/D_h): 0.3 %
    # on the piston (Re 220, L/D_h 1000) and 5 % on the short gland (Re 850, L/D_h 250): 3 % of the total
    assert cold["leakage"].m == pytest.approx(cold["laminar_leakage"].m, rel=0.04)
    assert cold["leakage"] < cold["laminar_leakage"]
    # the laminar law overstates the hot leakage severalfold; the laminar Reynolds numbers were 2e4 and 8e4
    assert hot["laminar_leakage"] / hot["leakage"] > 2.5
    assert hot["laminar_piston_reynolds"] == pytest.approx(2.1e4, rel=0.1)
    assert hot["laminar_gland_reynolds"] == pytest.approx(8.3e4, rel=0.1)
    assert hot["volumetric_efficiency"] > 0.8 > 0.6 > hot["laminar_volumetric_efficiency"]


# --- 2. cavitation ---------------------------------------------------------------------------------------------

@pytest.mark.parametrize("underlap", [15, 20])
def test_an_underlapped_valve_cavitates_without_negative_pressure(model, underlap):
    with pytest.warns(ValidityWarning, match="chambers filled: cavity fraction"):
        run = model.with_(valve_overlap=Q_(-underlap, "deg")).simulate(N, PS, PE)
    assert not run.laws["chambers filled"] and not run.laws["ports not choked"]
    assert run.min_pressure > run.vapour_pressure  # before: -762 and -1518 psi absolute
    assert run.min_pressure.to("psi").m < run.vapour_pressure.to("psi").m + 1.0  # held at the vapour pressure
    assert run.cavitation and run.max_cavity_volume.to("in**3").m > 0.01
    assert not run.floor_reached
    assert abs(run.energy_balance) < 2e-5  # the by-parts balance closes through the cavity's collapse


def test_the_design_does_not_cavitate(model):
    for t in (Q_(20, "degC"), HOT):
        run = model.with_(temperature=t).simulate(N, PS, PE)
        assert not run.cavitation and run.max_cavity_fraction < 2e-5


def test_the_cavity_collapses_at_the_nuclei_when_pressed():
    f = ChamberFluid(K_0=2.2e9, K_1=6.0, P_e=13.8e6, p_v=2339.0, x_g0=1e-5, n_g=1.0, K_c=2e10)
    assert f.cavity_fraction(13.8e6) == pytest.approx(1e-5, rel=1e-3)
    assert f.cavity_fraction(f.p_v + 1e3) > 0.1  # near p_v the gas and vapour take the volume
    # the modulus falls to n_g (P - p_v) (1 + 1/x_g) there (the gas dominates), x_g = x_g0 (P_e - p_v)/(P - p_v)
    x_g = 1e-5 * (f.P_e - f.p_v) / 10.0
    assert f.beta_si(f.p_v + 10.0) == pytest.approx(10.0 * (1 + 1 / x_g), rel=1e-3)


# --- 3. the stiffness at the chamber's pressure ---------------------------------------------------------------

def test_the_liquid_modulus_is_iapws_at_exhaust_supply_and_between(model):
    hot = model.with_(temperature=HOT)
    op = hot.operating_point_si(N.to("rad/s").m, PS.to("Pa").m, PE.to("Pa").m)
    for p in (PE, PS, 0.5 * (PE + PS)):
        p = p.to("Pa").m
        exact = water_si(573.15, p).bulk_modulus
        assert op.fluid.liquid_beta_si(p) == pytest.approx(exact, rel=2e-3 if p not in (op.P_e, op.P_s) else 1e-12)
    # the constant mean modulus is off by several per cent at the ends, at 300 C
    mean = water_si(573.15, 0.5 * (op.P_s + op.P_e)).bulk_modulus
    assert abs(mean / water_si(573.15, op.P_e).bulk_modulus - 1) > 0.015


def test_the_liner_is_a_lame_cylinder(model):
    # d_l = 2.25 in, d_o = 2.875 in, E = 29000 ksi, nu = 0.29: K_c = E / (2 ((d_o^2+d_l^2)/(d_o^2-d_l^2) + nu))
    ratio = (2.875**2 + 2.25**2) / (2.875**2 - 2.25**2)
    K_c = 29000e3 / (2 * (ratio + 0.29))
    assert Q_(model.si.K_c, "Pa").to("psi").m == pytest.approx(K_c, rel=1e-12)
    w = water_si(293.15, 15.3e6)
    assert 0.05 < w.bulk_modulus / model.si.K_c < 0.15  # about a tenth of the water's compliance at 20 C


def test_the_jacobian_is_the_derivative_of_the_right_hand_side(model):
    for m, P in ((model, (PS.to("Pa").m * 0.99, PE.to("Pa").m * 1.01)),
                 (model.with_(temperature=HOT), (PS.to("Pa").m, PE.to("Pa").m)),
                 (model.with_(valve_overlap=Q_(-15, "deg")), (5e3, 2e4))):  # near the vapour pressure
        op = m.operating_point_si(N.to("rad/s").m, PS.to("Pa").m, PE.to("Pa").m)
        rhs, jac = m.system_si(op)
        for th in (0.1, 0.7, 1.5, 3.0):
            J = np.array(jac(th, P))
            for k in range(2):
                h = 1e-6 * max(abs(P[k]), 1e4)
                up, down = list(P), list(P)
                up[k] += h
                down[k] -= h
                fd = (np.array(rhs(th, up)) - np.array(rhs(th, down))) / (2 * h)
                assert J[:, k] == pytest.approx(fd, rel=1e-4, abs=1e-6 * np.max(np.abs(J)))


# --- 4. braking ------------------------------------------------------------------------------------------------------

def test_braking_is_a_regime_not_an_efficiency(model):
    with pytest.warns(RuntimeWarning, match="rotary_speed = 1500 rpm: the motor brakes"):
        run = model.simulate(Q_(1500, "rpm"), PS, PE)
    assert run.regime == "brake" and run.mean_torque.m < 0
    assert run.efficiency is None and run.mechanical_efficiency is None
    design = model.simulate(N, PS, PE)
    assert design.regime == "motor" and 0 < design.efficiency <= 1
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        model.simulate(Q_(1500, "rpm"), PS, PE, warn=False)


def test_the_map_shows_where_the_motor_motors(model):
    from pmcalc.control_volume import operating_map

    grid = operating_map(model, [200.0, 1500.0], Q_([2600], "psi"), PE)
    assert grid["motoring"].tolist() == [[True], [False]]
    assert math.isnan(grid["efficiency"][1, 0]) and 0 < grid["efficiency"][0, 0] <= 1


# --- 5. one geometry; the sealed chamber ------------------------------------------------------------------------

def test_the_bore_has_one_source():
    bore = Q_(3.5, "in")
    outer = Q_(4.0, "in")  # the liner around the bigger bore
    a = MotorModel.from_data(liner_bore=bore, liner_outer_diameter=outer).simulate(N, PS, PE)
    b = MotorModel.from_data().with_(liner_bore=bore, liner_outer_diameter=outer).simulate(N, PS, PE)
    assert a.mean_torque.m == pytest.approx(b.mean_torque.m, rel=1e-9)
    assert a.mean_torque.to("ft*lbf").m > 600  # the bigger piston: about twice the torque
    m = MotorModel.from_data()
    # the module is built from the bore and the rotor, never given: its piston is their annulus
    bigger = m.with_(liner_bore=bore, liner_outer_diameter=outer)
    annulus = math.pi / 4 * (bore**2 - m.rotor_diameter**2)
    assert bigger.module.piston_area_si == pytest.approx(annulus.to("m**2").m, rel=1e-12)
    with pytest.raises(TypeError):
        m.with_(module=bigger.module)
    assert m.with_(stroke=Q_(1.0, "in")).module.cam.stroke.to("in").m == pytest.approx(1.0)


def test_sealed_chambers_are_refused_before_integrating(model):
    with pytest.raises(ValueError, match="seal the chambers"):
        model.with_(port_area=Q_(0, "in**2"), clearance=Q_(0, "in")).simulate(N, PS, PE)


# --- the studies' decisions --------------------------------------------------------------------------------------

def _rows(values, efficiencies, ripples, cavities=None):
    cavities = cavities or [0.0] * len(values)
    return [StudyRow("port_area", Q_(v, "in**2"), Q_(300, "ft*lbf"), r, Q_(2600, "psi"), Q_(2000, "psi"),
                     Q_(40, "gpm"), Q_(0.5, "hp"), e, 0.1, Q_(c, "in**3"))
            for v, e, r, c in zip(values, efficiencies, ripples, cavities, strict=True)]


def test_recommended_valves_take_the_best_efficiency_within_the_ripple_band(model):
    study = {"port_area": _rows([0.1, 0.25, 0.5, 1.0], [0.70, 0.80, 0.83, 0.85], [0.15, 0.15, 0.16, 0.30])}
    # 1.0 in^2 is the most efficient but its ripple is 15 points above the least: 0.5 in^2 wins
    assert recommended_valves(study, model)["port_area"] == Q_(0.5, "in**2")
    # a gain within min_gain keeps the design's own value (0.25 in^2)
    assert recommended_valves(study, model, min_gain=0.05)["port_area"] == Q_(0.25, "in**2")
    # braking (None) and cavitating rows are never chosen
    study = {"port_area": _rows([0.1, 0.25, 0.5], [None, 0.80, 0.95], [0.1, 0.15, 0.15], [0.0, 0.0, 1.0])}
    assert recommended_valves(study, model)["port_area"] == Q_(0.25, "in**2")


def test_convergence_varies_the_tolerance_and_the_transition(model):
    from pmcalc.control_volume import convergence

    rows = convergence(model, N, PS, PE, rtols=(1e-5, 1e-7), transitions=Q_([2.0, 0.5], "psi"))
    assert [r.parameter for r in rows] == ["rtol", "rtol", "orifice_transition", "orifice_transition"]
    torques = [r.mean_torque.m for r in rows]
    assert max(torques) / min(torques) - 1 < 2e-3


def test_the_friction_factor_shown_in_parts_is_the_one_computed():
    from pmcalc.equations import gap_flow as gf

    parts = gf.friction_factor_parts()  # raises if the parts do not substitute back to friction_factor()
    assert [str(p.lhs) for p in parts] == ["f_D", "A_C", "B_C", "Re_*"]
    assert gf.laminar_limit_is_annular_leakage()


def test_the_valve_study_varies_one_value_at_a_time(model):
    from pmcalc.control_volume import valve_study

    study = valve_study(model, N, PS, PE, advances=Q_([0, 2], "deg"), port_areas=Q_([0.25, 1.0], "in**2"),
                        overlaps=Q_([-15, 0], "deg"))
    assert list(study) == ["valve_advance", "port_area", "valve_overlap"]
    for name, rows in study.items():
        assert [r.parameter for r in rows] == [name, name]
    # the design's own value reproduces the design solve; each other row differs from it
    design = model.simulate(N, PS, PE)
    assert study["port_area"][0].mean_torque.m == pytest.approx(design.mean_torque.m, rel=1e-9)
    assert study["port_area"][1].mean_torque > design.mean_torque  # larger ports throttle less
    assert study["valve_overlap"][0].max_cavity_volume.m > 0.01  # the underlap cavitates
    assert "chambers filled" in study["valve_overlap"][0].laws_failed and not study["valve_overlap"][1].laws_failed


@pytest.mark.parametrize("modules, order", [(1, 4), (3, 12), (6, 24)])
def test_the_torque_ripple_is_at_twice_the_harmonics_times_the_modules(modules, order):
    run = MotorModel.from_data(modules=modules).simulate(N, PS, PE)
    orders, amplitudes = run.torque_orders(3)
    assert orders[0] == order and set(orders[1:]) <= {2 * order, 3 * order}
    # the ripple falls as the modules multiply; its peak-to-peak is at least twice the first harmonic's amplitude
    t = run.torque.to("ft*lbf").m
    assert t.max() - t.min() >= 2 * amplitudes[0].m * 0.99


def test_the_ports_jets_stay_incompressible_where_the_report_runs(model):
    # eq. (25) takes the water incompressible: the jets' Mach number at the report's points, from 100 to 300 rpm and
    # 300 to 900 psi at 20 C and 300 C (chapter 4's maps), stays below 0.3
    from pmcalc.control_volume import operating_map
    from pmcalc.control_volume.results import PORT_MACH_LIMIT

    run = model.simulate(N, PS, PE)
    w = water_si(293.15, 0.5 * (PS + PE).to("Pa").m)
    whole = math.sqrt(2 * (PS - PE).to("Pa").m / w.density) / w.speed_of_sound  # the whole differential on a port
    assert 0.5 * whole < run.port_mach <= whole
    for t in (Q_(20, "degC"), HOT):
        grid = operating_map(model.with_(temperature=t, port_area=Q_(1.0, "in**2")), [100.0, 300.0],
                             PE + Q_([300, 900], "psi"), PE)
        assert np.all(grid["port_mach"] < PORT_MACH_LIMIT), grid["port_mach"]


def test_the_ports_cavitation_number_is_computed_and_a_choked_port_warns(model):
    # sigma = (p_down - p_v) / (p_up - p_down), the least over the open ports: at the 300 C design point the hot
    # water's vapour pressure brings it near inception; a tiny port at 600 psi chokes and the run says so
    from pmcalc.control_volume.results import PORT_CAVITATION_CHOKING, PORT_CAVITATION_INCEPTION

    cold, hot = (model.with_(temperature=t).simulate(N, PS, PE) for t in (Q_(20, "degC"), HOT))
    assert cold.port_cavitation_number > hot.port_cavitation_number > PORT_CAVITATION_CHOKING
    # by hand: every port's downstream pressure is at least the exhaust's and its drop at most the motor's dp, so
    # sigma is at least (P_e - p_v) / (P_s - P_e) (3.33 at 2000 psi and 600 psi)
    p_v = cold.vapour_pressure.to("psi").m
    assert cold.port_cavitation_number >= (PE.to("psi").m - p_v) / (PS - PE).to("psi").m
    assert cold.laws["ports not choked"] and not cold.port_cavitation
    assert PORT_CAVITATION_CHOKING < PORT_CAVITATION_INCEPTION
    small = model.with_(port_area=Q_(0.001, "in**2"), clearance=Q_(0.0001, "in"))
    with pytest.warns(ValidityWarning, match=r"ports incompressible: port Mach 0\.\d+, valid < 0\.3"):
        with pytest.warns(RuntimeWarning, match="the motor brakes"):
            run = small.simulate(N, PS, PE)
    assert not run.laws["ports not choked"] and run.validity()["port cavitation number"][0] < 0.75
