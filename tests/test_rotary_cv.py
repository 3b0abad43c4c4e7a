"""The rotary module's control volume (issue 18): the same parts as the axial motor's, its limits and balances."""

import math

import numpy as np
import pytest

from pmcalc import Q_
from pmcalc.control_volume import Gap, MotorModel, operating_map
from pmcalc.control_volume.rotary import RotaryMotorModel
from pmcalc.fluid import DrillingMud, bingham_slot_flow_si, mud
from pmcalc.rotary import RotaryModule

N, PS, PE = Q_(200, "rpm"), Q_(2600, "psi"), Q_(2000, "psi")


@pytest.fixture(scope="module")
def model():
    return RotaryMotorModel.from_data()


@pytest.fixture(scope="module")
def run(model):
    return model.simulate(N, PS, PE)


def test_the_design_is_two_modules_of_chapter_6s_module_with_ports(model):
    assert model.modules == 2
    assert model.rotary.harmonics == 3 and model.rotary.blades == 3 and model.rotary.chambers == 6
    # the stroke the end clearance and the ports leave: the packing limit less twice both
    r_1 = model.rotary.parameters_si["r_1"]
    assert model.rotary.stroke_limit_si > model.rotary.parameters_si["alpha"]
    lost = model.rotary.stroke_limit_si - model.rotary.parameters_si["alpha"]
    assert lost > 2 * Q_(0.03, "in").to("m").m / r_1
    assert model.displacement < model.packing_displacement
    assert model.packing_displacement.to("in**3/turn").m == pytest.approx(2 * 43.05, rel=1e-3)  # chapter 6's module
    # the lumped chambers sweep the module's displacement: 2 n A_vol S = D
    D = 2 * model.rotary.harmonics * model.si.A_vol * model.rotary.ring_stroke_si
    assert D == pytest.approx(model.rotary.displacement_si, rel=1e-12)


def test_the_ports_pass_the_design_speeds_flow_at_their_drop(model):
    # q_peak = D N pi / 2 (the harmonic law's peak over mean) of one module at 200 rpm, through C_d A at 30 psi in
    # water; and the ports' arc with the end clearance is what the stroke lost
    D = model.rotary.displacement_si  # m**3 per revolution, one module
    q_peak = D * 200 / 60 * math.pi / 2
    area = q_peak / (model.si.C_d * math.sqrt(2 * Q_(30, "psi").to("Pa").m / 998.2))
    assert model.port_area.to("m**2").m == pytest.approx(area, rel=1e-6)
    s = model.rotary.parameters_si
    span = s["r_2"] - s["r_1"] - 2 * Q_(0.0625, "in").to("m").m
    arc = area / 3 / (span * 0.5 * (s["r_1"] + s["r_2"]))
    end = Q_(0.03, "in").to("m").m / s["r_1"]
    assert s["alpha"] == pytest.approx(model.rotary.stroke_limit_si - 2 * (end + arc), rel=1e-6)


def test_the_lossless_limit_is_the_block_diagram():
    lossless = RotaryMotorModel.from_data(friction=0.0, screw_friction=0.0, thrust_bearing_friction=0.0,
                                          spline_friction=0.0, blade_clearance=Q_(0, "in"),
                                          hub_clearance=Q_(0, "in"), port_drop=Q_(2, "psi"))
    r = lossless.simulate(Q_(60, "rpm"), PS, PE)
    block = lossless.block_diagram_si(r.mean_supply_flow.to("m**3/s").m, (PS - PE).to("Pa").m)
    assert r.mean_torque.to("N*m").m == pytest.approx(block["torque"], rel=5e-3)
    assert Q_(60, "rpm").to("rad/s").m == pytest.approx(block["speed"], rel=5e-3)
    assert r.mean_supply_flow.to("gpm").m == pytest.approx(r.ideal_flow.to("gpm").m, rel=5e-3)


def test_energy_is_conserved(run):
    assert abs(run.energy_balance) < 1e-4
    assert all(v.m >= 0 for v in run.losses.values())
    assert 0 < run.efficiency < 1


def test_mass_is_conserved_over_a_cycle(run):
    net = (run.mean_supply_flow - run.mean_exhaust_flow).to("gpm").m
    assert net == pytest.approx(run.mean_compressibility_flow.to("gpm").m, abs=1e-5 * run.mean_supply_flow.m)


def test_the_losses_cost_torque_below_the_block_diagrams_friction(model, run):
    # the block diagram with friction (eta_ps eta_hd) is above the control volume, which adds the bearings, the
    # spline, the ports and leakage
    block = model.block_diagram_si(0.0, (PS - PE).to("Pa").m)
    assert run.mean_torque.to("N*m").m < block["mechanical_torque"] < block["torque"]
    assert set(run.leakage_flows) == {"blade", "hub", "gland"}
    assert set(run.gap_reynolds) == {"blade", "hub", "gland"}


def test_the_chain_efficiency_is_the_product_of_its_parts(model):
    si = model.si
    s = model.rotary.parameters_si
    lead = s["r_ps"] * math.tan(s["lambda_ps"])
    r_tb, r_sp = Q_(1.0, "in").to("m").m, Q_(1.3, "in").to("m").m
    assert si.eta_thrust == pytest.approx(1 / (1 + 0.05 * r_tb * si.eta_screw / lead), rel=1e-12)
    assert si.eta_spline == pytest.approx(1 - 0.1 * lead / (si.eta_screw * r_sp), rel=1e-12)
    assert model.chain_efficiency == pytest.approx(si.eta_screw * si.eta_thrust * si.eta_spline, rel=1e-12)


def test_the_rotary_pistons_inertia_is_of_the_order_of_the_rings_mass(model):
    ratio = model.rotary_inertia_mass_si / model.rotary.ring_mass_si
    assert 0.2 < ratio < 5


def test_operating_map_accepts_the_rotary_motor(model):
    out = operating_map(model, Q_([100, 200], "rpm"), Q_([2600], "psi"), PE)
    assert out["mean_torque"].shape == (2, 1)
    assert np.all(out["mean_torque"].m > 0)


def test_with_rebuilds_the_stroke_and_ports(model):
    wider = model.with_(end_clearance=Q_(0.06, "in"))
    assert wider.rotary.parameters_si["alpha"] < model.rotary.parameters_si["alpha"]
    # the ports pass the stroke's flow: their area follows the stroke; a module's do not depend on the others
    ratio = wider.rotary.parameters_si["alpha"] / model.rotary.parameters_si["alpha"]
    assert wider.port_area.m == pytest.approx(ratio * model.port_area.m, rel=1e-6)
    assert model.with_(modules=1).port_area.m == pytest.approx(model.port_area.m, rel=1e-12)
    # a given port area and stroke are kept by with_
    given = RotaryMotorModel.from_data(port_area=Q_(0.2, "in**2"), stroke=Q_(40, "deg"))
    hot = given.with_(temperature=Q_(300, "degC"))
    assert hot.port_area.to("in**2").m == pytest.approx(0.2, rel=1e-12)
    assert hot.rotary.stroke.to("deg").m == pytest.approx(40, rel=1e-9)
    assert hot.si.T_f == pytest.approx(573.15)


def test_bad_input_names_the_parameter():
    with pytest.raises(TypeError, match="no design value"):
        RotaryMotorModel.from_data(end_gap=Q_(1, "in"))
    with pytest.raises(ValueError, match="no stroke is left"):
        RotaryMotorModel.from_data(end_clearance=Q_(0.8, "in"))
    with pytest.raises(TypeError, match="fluid"):
        RotaryMotorModel.from_data(fluid=3)


def test_the_bingham_gap_is_the_plug_flow_solution():
    g = Gap(0.05, Q_(0.001, "in").to("m").m, Q_(0.1875, "in").to("m").m, 0.0, "laminar")
    rho, mu, tau = 1200.0, 0.015, 5.0
    dp = np.array([-3e6, -1e5, 0.0, 1e3, 5e4, 3e5, 3e6])
    exact = bingham_slot_flow_si(dp, g.width, g.clearance, g.length, mu, tau)
    assert np.allclose(g.flow_si(dp, rho, mu, tau), exact, rtol=1e-12, atol=0)
    # no flow below the yield's pressure difference 2 tau L / c
    a = 2 * tau * g.length / g.clearance
    assert g.flow_si(np.array([0.99 * a]), rho, mu, tau)[0] == 0.0
    assert g.flow_si(np.array([1.01 * a]), rho, mu, tau)[0] > 0.0


def test_the_plug_flow_law_is_the_integral_of_its_velocity_profile():
    # Independent of the closed form: the Bingham slot's velocity profile (a plug of half-width y_p = tau / G in the
    # middle, G = dp / L; outside it mu u' = -(G y - tau)), integrated across the gap by quadrature.
    from scipy.integrate import quad
    W, h, L, mu, tau = 0.05, 2.5e-5, 4.8e-3, 0.015, 5.0
    for dp in (5e3, 5e4, 3e5):
        G = dp / L
        y_p = min(tau / G, h / 2)

        def u(y, G=G, y_p=y_p):  # the velocity at y from the mid-plane (symmetric)
            y = max(abs(y), y_p)
            return (G / (2 * mu)) * ((h / 2) ** 2 - y**2) - (tau / mu) * (h / 2 - y)
        q = 2 * W * quad(u, 0.0, h / 2, points=[y_p], epsabs=0, epsrel=1e-12)[0]
        assert bingham_slot_flow_si(dp, W, h, L, mu, tau) == pytest.approx(q, rel=1e-9)


def test_the_bingham_gap_keeps_the_entrance_and_exit_loss():
    # the "regimes" law: dp = y + K_g rho u^2 / 2, y the friction's share through the plug flow
    from scipy.optimize import brentq

    from pmcalc.equations.gap_flow import K_ENTRANCE_EXIT
    g = Gap(0.05, Q_(0.002, "in").to("m").m, Q_(0.1875, "in").to("m").m, 0.0, "regimes")
    rho, mu, tau = 1200.0, 0.003, 5.0
    for dp in (3e4, 1e6, 4e6):
        q = float(g.flow_si(np.array([dp]), rho, mu, tau)[0])
        y = brentq(lambda y, q=q: bingham_slot_flow_si(y, g.width, g.clearance, g.length, mu, tau) - q,
                   2 * tau * g.length / g.clearance, dp, xtol=1e-9 * dp, rtol=1e-14)
        u = q / (g.width * g.clearance)
        assert y + K_ENTRANCE_EXIT * rho * u**2 / 2 == pytest.approx(dp, rel=1e-8)
    # and at a vanishing yield stress it is the Newtonian regimes law in its laminar range (Re < 500)
    dp = np.linspace(-2e5, 2e5, 9)
    assert np.all(g.reynolds_si(dp, rho, mu) < 500)
    assert np.allclose(g.flow_si(dp, rho, mu, 1e-12), g.flow_si(dp, rho, mu), rtol=1e-9, atol=1e-18)


def test_both_motors_run_on_mud():
    bentonite = mud("bentonite")
    axial = MotorModel.from_data(fluid=bentonite).simulate(N, PS, PE)
    rotary = RotaryMotorModel.from_data(fluid="bentonite").simulate(N, PS, PE)
    water = MotorModel.from_data().simulate(N, PS, PE)
    for r in (axial, rotary):
        assert abs(r.energy_balance) < 1e-4
        assert all(v == "laminar" for v in r.gap_regimes.values())
        assert r.port_reynolds > r.port_critical_reynolds  # the orifice law's turbulent jets
    # the mud's plastic viscosity (15 cP) leaks far less than water: the volumetric efficiencies rise
    assert axial.volumetric_efficiency > water.volumetric_efficiency
    rotary_water = RotaryMotorModel.from_data().simulate(N, PS, PE)
    assert rotary.volumetric_efficiency > rotary_water.volumetric_efficiency + 0.2


def test_a_mud_at_zero_yield_point_is_the_newtonian_fluid():
    newtonian = DrillingMud("n", 1200.0, 0.015, 0.0, 2650.0, 5e10, 473.15)
    tiny = DrillingMud("t", 1200.0, 0.015, 1e-9, 2650.0, 5e10, 473.15)
    for law in ("laminar", "regimes"):
        a = MotorModel.from_data(fluid=newtonian, gap_law=law).simulate(N, PS, PE)
        b = MotorModel.from_data(fluid=tiny, gap_law=law).simulate(N, PS, PE)
        assert b.mean_torque.m == pytest.approx(a.mean_torque.m, rel=1e-6)
        assert b.mean_supply_flow.m == pytest.approx(a.mean_supply_flow.m, rel=1e-6)


def test_the_mud_is_refused_past_its_temperature():
    with pytest.raises(ValueError, match="temperature"):
        RotaryMotorModel.from_data(fluid="bentonite", temperature=Q_(300, "degC")).simulate(N, PS, PE)


def test_the_block_diagram_module_is_unchanged_by_the_control_volume():
    assert RotaryModule.from_data().displacement.to("in**3/turn").m == pytest.approx(43.05, rel=1e-3)
