"""The motor on the drillstring: the bit law as derived, the motor tables against direct solves (the axial and the
rotary motor's control volumes), the PDM's Moineau ripple, each motor's relief pressure its rating, energy and
frequencies of the stepped string, the wall's friction element by element, the steady state, the torsional
pendulum's stick-slip, stall at the rating (not a touch) and recovery, a motor leaving its table, the published
Well B case, maps on an Executor, and bad input."""

import math
import warnings
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest

from pmcalc import Q_, requirements
from pmcalc import drillstring as ds
from pmcalc.control_volume import MotorModel
from pmcalc.control_volume.rotary import RotaryMotorModel
from pmcalc.core.units import sigfig
from pmcalc.dynamics import TableRangeWarning, Wall, describe, drill, drill_si, kernel, motor, motors, studies
from pmcalc.dynamics.bit import Bit, bit
from pmcalc.dynamics.record import stall_hold
from pmcalc.dynamics.simulate import pipe_loss_coefficients, pipe_reynolds
from pmcalc.dynamics.wall import wall_friction_si
from pmcalc.equations import bit_rock
from pmcalc.pdm import load
from pmcalc.rating import rating

PSI = 6894.757293168361
RPM = 2 * math.pi / 60
FLOW = Q_(50, "gpm")
DRILL = dict(flow_rate=FLOW, weight_on_bit=Q_(3, "klbf"), surface_speed=Q_(30, "rpm"))


# -- the bit law ---------------------------------------------------------------------------------------------------
def test_the_bit_law_is_eq_2_with_the_weight_split():
    b = bit("Sierra White granite")
    W = Q_(3, "klbf").to("N").m
    cut, fs, fk, depth = b.constants_si(W)
    W_f = 150e6 * 1e-3 * b.diameter / 2  # sigma = UCS, l = 1 mm
    assert b.contact_force == pytest.approx(W_f, rel=1e-3)  # 21756 psi = 150.0 MPa
    # by hand: delta = 2 (W - W_f) / (zeta eps d_b); T_c = d_b (W - W_f) / (4 zeta); T_f = mu gamma d_b W_f / 4
    eps = Q_(21756, "psi").to("Pa").m
    assert depth == pytest.approx(2 * (W - b.contact_force) / (0.6 * eps * b.diameter), rel=1e-12)
    assert cut == pytest.approx(b.diameter * (W - b.contact_force) / (4 * 0.6), rel=1e-12)
    assert fs == pytest.approx(0.8 * b.diameter * b.contact_force / 4, rel=1e-12)
    assert fk == pytest.approx(0.5 * b.diameter * b.contact_force / 4, rel=1e-12)
    # the cutting torque is eq. 2 at that depth of cut (the requirements chapter's function)
    assert cut == pytest.approx(requirements.bit_torque_si(b.diameter, eps, depth), rel=1e-12)
    # below the contact force the bit rubs and does not cut
    assert b.constants_si(0.5 * b.contact_force)[0] == 0 and b.constants_si(0.5 * b.contact_force)[3] == 0


def test_the_derived_forms():
    import sympy as sp

    from pmcalc.core.symbols import sym
    W, W_f, d_b, eps, zeta, gamma, mu = (sym(k) for k in ("W_b", "W_f", "d_b", "epsilon", "zeta_b", "gamma_b",
                                                          "mu_b"))
    assert sp.simplify(bit_rock.depth_of_cut().rhs - 2 * (W - W_f) / (zeta * eps * d_b)) == 0
    assert sp.simplify(bit_rock.bit_torque().rhs - (d_b * (W - W_f) / (4 * zeta) + mu * gamma * d_b * W_f / 4)) == 0
    # velocity weakening: static at rest, Coulomb at speed
    w, w_v, mu_s, mu_c = sym("omega"), sym("omega_v"), sym("mu_s"), sym("mu_c")
    f = bit_rock.friction_coefficient().rhs
    assert f.subs(w, 0) == mu_s and sp.limit(f.subs(w, sp.Symbol("x", positive=True)), sp.Symbol("x", positive=True),
                                             sp.oo) == mu_c
    assert w_v in f.free_symbols


# -- the motor tables ----------------------------------------------------------------------------------------------
def test_the_linear_tables_are_exact():
    pdm = motor("PDM 288-56-3")
    # the 288-56-3 at its stall: 690 ft*lbf at 600 psi (its survey row), slip 12 gpm at stall
    assert pdm.mean_torque_si(50.0, 600 * PSI) == pytest.approx(Q_(690, "ft*lbf").to("N*m").m, rel=1e-9)
    D = Q_(0.45, "gal").to("m**3").m
    assert pdm.mean_flow_si(10.0, 600 * PSI) == pytest.approx(D * 10 / (2 * math.pi) + Q_(12, "gpm").to(
        "m**3/s").m, rel=1e-9)
    ideal = motor("ideal motor")
    assert ideal.speed_at_si(FLOW.to("m**3/s").m, 400 * PSI) == pytest.approx(
        2 * math.pi * FLOW.to("m**3/s").m / ideal.displacement, rel=1e-9)


def test_the_pdm_ripples_as_its_moineau_section():
    pdm = load("288-56-3")
    table = motor("PDM 288-56-3")
    order, amplitude, entry = motors.pdm_ripple(pdm)
    # the order from the lobes of its survey row (5:6): n_r n_s per revolution; the amplitude from the data
    n_r, n_s = (int(x) for x in pdm.lobes.split(":"))
    assert order == motors.moineau_order(pdm.lobes) == n_r * n_s == 30
    assert amplitude == pytest.approx(0.02) and entry.status == "assumed" and entry.has_range
    cells = table.phi.size - 1
    assert cells / order >= 8 and cells % order == 0  # the angle grid resolves the ripple: 12 angles a period
    p = pdm.parameters_si
    lookup = np.linspace(0, 2 * math.pi, 20 * cells, endpoint=False)  # the simulation's interpolant, finely
    for w, dp in ((0.0, 0.0), (10.0, 150 * PSI), (26.6, 300 * PSI), (80.0, 2000 * PSI)):
        # the mean over a revolution is the linear motor's exactly, in the table and in the kernel's interpolation
        mean_t = p["eta_m"] * p["D_m"] * dp / (2 * math.pi)
        mean_q = p["D_m"] * w / (2 * math.pi) + p["C_s"] * dp
        assert table.mean_torque_si(w, dp) == pytest.approx(mean_t, rel=1e-12, abs=1e-12)
        assert table.mean_flow_si(w, dp) == pytest.approx(mean_q, rel=1e-12, abs=1e-15)
        t = [kernel.lookup(table.torque, table.phi.size, table.omega, table.dp, a, w, dp) for a in lookup]
        q = [kernel.lookup(table.flow, table.phi.size, table.omega, table.dp, a, w, dp) for a in lookup]
        assert np.mean(t) == pytest.approx(mean_t, rel=1e-12, abs=1e-12)
        assert np.mean(q) == pytest.approx(mean_q, rel=1e-12, abs=1e-15)
        # the torque and the displaced flow pulse by the same fraction, the slip does not
        phi = table.phi
        assert np.allclose(t[::20], mean_t * (1 + amplitude * np.cos(order * phi[:-1])), rtol=1e-12, atol=1e-9)
        assert np.allclose(q[::20], mean_q + amplitude * p["D_m"] * w / (2 * math.pi) * np.cos(order * phi[:-1]),
                           rtol=1e-12, atol=1e-15)
    orders, amplitudes = table.orders(100 * RPM, table.relief_pressure)
    assert list(orders) == [30]
    assert amplitudes[0] == pytest.approx(0.02 * table.mean_torque_si(100 * RPM, table.relief_pressure), rel=1e-9)
    # without its ripple the table is the linear motor's, constant over the angle
    flat = motors.pdm_table(pdm, table.rotor_inertia, ripple=0.0)
    assert flat.phi.size == 3 and flat.orders(100 * RPM, flat.relief_pressure)[0].size == 0
    with pytest.raises(ValueError, match="one stator lobe more"):
        motors.moineau_order("5:7")
    with pytest.raises(ValueError, match="ripple = 1.5 is outside the valid range"):
        motors.pdm_table(pdm, table.rotor_inertia, ripple=1.5)


def test_the_axial_table_against_direct_solves():
    table = motor("axial motor, 3 modules")
    model = MotorModel.from_data(modules=3)
    for n, dp in ((130.0, 450.0), (35.0, 900.0)):  # between grid points in both directions
        run = model.simulate(Q_(n, "rpm"), Q_(2000 + dp, "psi"), Q_(2000, "psi"), warn=False)
        assert table.mean_torque_si(n * RPM, dp * PSI) == pytest.approx(run.mean_torque.to("N*m").m, rel=5e-3)
        assert table.mean_flow_si(n * RPM, dp * PSI) == pytest.approx(run.mean_supply_flow.to("m**3/s").m,
                                                                      rel=5e-3)
    # at rest the chambers sit at the ports' pressures: the chapter-3 quasi-static torque (the friction as the
    # module's), and the flow is the leakage alone
    from pmcalc.axial_module import Motor
    th = table.phi
    quasi = Motor(model.module, 3).torque_si(th, 600 * PSI, 0.0)
    assert np.mean(table.torque[:-1, 0, 7]) == pytest.approx(np.mean(quasi[:-1]), rel=5e-3)
    assert 0 < table.mean_flow_si(0.0, 600 * PSI) < Q_(5, "gpm").to("m**3/s").m
    assert list(table.orders(200 * RPM, 600 * PSI)[0]) == [12, 24, 36]


def test_the_rotary_table_is_its_control_volume():
    # the rotary pair's table is RotaryMotorModel's periodic states, as the axial motor's is MotorModel's
    table = motor("rotary pair")
    model = RotaryMotorModel.from_data()
    assert table.kind == "rotary" and table.name == "rotary pair (3 harmonics)"
    assert table.displacement == pytest.approx(model.displacement.to("m**3/rev").m, rel=1e-12)
    for n, dp in ((130.0, 450.0), (35.0, 900.0)):  # between grid points in both directions
        run = model.simulate(Q_(n, "rpm"), Q_(2000 + dp, "psi"), Q_(2000, "psi"), warn=False)
        assert table.mean_torque_si(n * RPM, dp * PSI) == pytest.approx(run.mean_torque.to("N*m").m, rel=1e-2)
        assert table.mean_flow_si(n * RPM, dp * PSI) == pytest.approx(run.mean_supply_flow.to("m**3/s").m,
                                                                      rel=5e-3)
    # at rest: the torque of the quasi-steady solves at half an rpm, within 0.2 % in the mean (at a pressure
    # between grid points, 350 psi, and at one of the grid, 400 psi) and 1 % of the mean at every angle
    for dp in (350.0, 400.0):
        run = model.simulate(Q_(0.5, "rpm"), Q_(2000 + dp, "psi"), Q_(2000, "psi"), points=table.phi.size,
                             warn=False)
        mean = run.mean_torque.to("N*m").m
        assert table.mean_torque_si(0.0, dp * PSI) == pytest.approx(mean, rel=2e-3)
        assert table.mean_flow_si(0.5 * RPM, dp * PSI) == pytest.approx(run.mean_supply_flow.to("m**3/s").m,
                                                                        rel=5e-3)
    k = int(np.flatnonzero(np.isclose(table.dp, 400 * PSI))[0])
    assert np.max(np.abs(table.torque[:, 0, k] - run.torque.to("N*m").m)) < 0.01 * mean
    assert list(table.orders(150 * RPM, table.relief_pressure)[0]) == [12, 24, 36]


@pytest.mark.parametrize("name, model", [("axial motor, 3 modules", MotorModel.from_data(modules=3)),
                                         ("axial motor, 6 modules", MotorModel.from_data(modules=6)),
                                         ("rotary pair", RotaryMotorModel.from_data()),
                                         ("PDM 288-56-3", load("288-56-3"))])
def test_the_relief_pressure_is_the_motors_rating(name, model):
    table = motor(name)
    r = rating(model, Q_(20, "degC"))
    assert table.relief_pressure == pytest.approx(r.pressure.to("Pa").m, rel=1e-9)
    assert table.rating.binding == r.binding and table.rating.temperature.to("degC").m == pytest.approx(20)
    sim = drill(name, duration=Q_(2, "s"), **DRILL)
    assert sim.rating is table.rating and sim.relief_pressure.to("psi").m == pytest.approx(r.pressure.to("psi").m)
    assert motor("ideal motor").rating is None and motor("ideal motor").relief_pressure == math.inf


def test_the_reports_design_on_the_string_is_the_synthesis_design_at_its_rating():
    # the report's design (pmcalc.design.report_design) is a motor of the string like the paper's: its own model,
    # its own rating (about twice the paper's), the rotor inertia scaled by its modules as the data say
    from pmcalc import design

    rd = design.report_design()
    table = motor("report's design")
    assert table.name == f"report's design ({rd.model.modules} modules)" and table.kind == "axial"
    assert table.displacement == pytest.approx(rd.model.displacement.to("m**3/rev").m, rel=1e-12)
    r = rating(rd.model, Q_(20, "degC"))
    assert table.relief_pressure == pytest.approx(r.pressure.to("Pa").m, rel=1e-9)
    assert r.pressure.to("psi").m > 2 * motor("axial motor, 3 modules").relief_pressure / motors.PSI * 0.99
    assert table.rotor_inertia == pytest.approx(0.02 * rd.model.modules / 3)
    hot = motor("report's design", temperature=Q_(300, "degC"))
    assert hot.rating.temperature.to("degC").m == pytest.approx(300)
    assert hot.relief_pressure == pytest.approx(rating(rd.model, Q_(300, "degC")).pressure.to("Pa").m, rel=1e-9)


def test_the_relief_pressure_is_the_rating_at_the_runs_temperature():
    hot = motor("axial motor, 3 modules", temperature=Q_(300, "degC"))
    r = rating(MotorModel.from_data(), Q_(300, "degC"))
    assert hot.relief_pressure == pytest.approx(r.pressure.to("Pa").m, rel=1e-9)
    assert hot.rating.temperature.to("degC").m == pytest.approx(300) and hot.rating.binding == "cam ball contact"
    # above its elastomer's limit the PDM is not rated and cannot be put on the string
    with pytest.raises(ValueError, match="PDM 288-56-3 has no table at 200 C: elastomer above its 177 C limit"):
        motor("PDM 288-56-3", temperature=Q_(200, "degC"))


# -- the stepped string --------------------------------------------------------------------------------------------
PIPE = dict(length=Q_(1000, "m"), outer_diameter=Q_(5, "in"), inner_diameter=Q_(4.276, "in"),
            shear_modulus=Q_(79.3, "GPa"), density=Q_(7850, "kg/m**3"))


def _free_vibration(string, duration, dt=None):
    """The string let go from a linear twist, top held, no damping, no bit load, no motor."""
    h, k, m = string.elements_si(10.0)
    x = np.concatenate([[0.0], np.cumsum(h)])
    theta = 0.1 * x / x[-1]
    start = (theta, np.zeros_like(theta), np.zeros(4))
    zero = (np.array([0.0]), np.array([0.0]))
    out, stats, step, _ = drill_si(None, string, bit(), 0.0, zero, zero, duration, settle=0.0, dt=dt,
                                   damping_rate=0.0, ramp=0.0, record_every=1e-3, start=start)
    return out, step


def test_energy_is_conserved_without_damping():
    string = ds.Drillstring(sections=(ds.Section(**PIPE),), bottom_inertia=Q_(40, "kg*m**2"))
    out, step = _free_vibration(string, 20.0)
    energy = out[:, kernel.COLUMNS.index("energy")]
    # symplectic Euler: the energy oscillates by O(dt omega) about its start and does not drift
    assert np.max(np.abs(energy / energy[0] - 1)) < 2e-3
    assert abs(energy[-2000:].mean() / energy[:2000].mean() - 1) < 2e-4


def test_the_free_string_rings_at_its_natural_frequency():
    string = ds.Drillstring(sections=(ds.Section(**PIPE),), bottom_inertia=Q_(40, "kg*m**2"))
    out, step = _free_vibration(string, 200.0)
    w = out[:, kernel.COLUMNS.index("housing_speed")]
    spectrum = np.abs(np.fft.rfft(w * np.hanning(w.size)))
    f = np.fft.rfftfreq(w.size, 1e-3)
    i = np.argmax(spectrum[1:]) + 1
    peak = f[i] + 0.5 * (f[1] - f[0]) * (spectrum[i + 1] - spectrum[i - 1]) / (
        2 * spectrum[i] - spectrum[i - 1] - spectrum[i + 1])  # parabolic interpolation of the peak
    exact = ds.uniform_frequencies_si(ds.Section(**PIPE).si, 40.0, 1)[0]
    assert peak == pytest.approx(exact, rel=2e-3)  # lumped masses on 10 m elements: 1e-4 below the exact root


def test_each_element_takes_its_own_wall_friction():
    # pipe and collars with their own friction per metre: the node at the joint takes half of each element's, and
    # off bottom at a steady speed the top drive turns the string against the sum over the elements of their own
    string = ds.Drillstring.from_data()
    pipe, collars = (s.si.length for s in string.sections)
    per_pipe, per_collar = 2.0, 8.0
    wall = Wall(lambda x: per_pipe if x < pipe else per_collar, 1.0, 0.05)  # no drop at rest: it slides steadily
    h, _, m = string.elements_si(10.0)
    fs = wall_friction_si(wall, h)
    joint = int(np.flatnonzero(np.isclose(np.concatenate([[0.0], np.cumsum(h)]), pipe))[0])
    assert fs[joint] == pytest.approx(per_pipe * h[joint - 1] / 2 + per_collar * h[joint] / 2, rel=1e-12)
    own = per_pipe * pipe + per_collar * collars  # the sum over the elements of each one's own friction
    assert fs.sum() == pytest.approx(own, rel=1e-12)
    rate, speed = 1.0, 60 * RPM
    sim = drill(None, string, weight_on_bit=Q_(0, "N"), surface_speed=Q_(60, "rpm"), duration=Q_(30, "s"),
                settle=Q_(20, "s"), wall=wall, damping_rate=rate)
    assert sim.stick_slip_index < 1e-3  # sliding steadily over the settled part
    # the top torque is the first element's, below the top drive's node, whose half element the rig turns itself:
    # the friction of every other node, and the mud's damping at the speed
    inertia = sum(s.si.density * s.si.polar_moment * s.si.length for s in string.sections)
    steady = (own - fs[0]) + rate * (inertia - m[0]) * speed
    top = np.mean(sim.settled(sim.top_torque.to("N*m").m))
    assert top == pytest.approx(steady, rel=2e-4)
    # the joint's node taking the pipe's friction for both halves would be 0.8 % off
    assert abs(top / (steady - (per_collar - per_pipe) * h[joint] / 2) - 1) > 5e-3


# -- drilling --------------------------------------------------------------------------------------------------------
@pytest.mark.parametrize("name", ["ideal motor", "PDM 288-56-3", "axial motor, 3 modules"])
def test_the_mean_bit_speed_is_surface_plus_motor_speed(name):
    sim = drill(name, duration=Q_(30, "s"), **DRILL)
    steady = studies.steady_state(name, **DRILL)
    assert sim.mean_bit_speed.to("rpm").m == pytest.approx(30 + sim.mean_motor_speed.to("rpm").m, rel=1e-3)
    assert sim.mean_motor_speed.to("rpm").m == pytest.approx(steady.motor_speed.to("rpm").m, rel=2e-3)
    assert sim.mean_differential_pressure.to("psi").m == pytest.approx(steady.differential_pressure.to("psi").m,
                                                                       rel=5e-3)
    assert not sim.stalled and sim.stick_slip_index < 0.3
    if name == "axial motor, 3 modules":
        # its pressure ripple at the motor (its flow ripple into the collars' bore, whose impedance rho a / A the mud
        # line gives it) reaches its 488 psi rating from its 442 psi mean at the peaks: the relief cracks for
        # moments, some 7 % of the settled time, passing under 0.2 % of the pumps' flow
        assert sim.above_rating and sim.stats["limit_time"] < 0.1 * 15
        assert np.mean(sim.settled(sim.relief_flow.to("gpm").m)) < 0.1
        assert sim.max_differential_pressure.m == pytest.approx(sim.relief_pressure.m, rel=1e-9)  # never above
    else:
        assert not sim.above_rating and sim.time_at_rating.m == 0
        assert sim.max_differential_pressure < sim.relief_pressure  # below its rating throughout
    # all the pumps' flow goes through the motor (the column's pressure is steady)
    assert np.mean(sim.settled(sim.motor_flow.to("gpm").m)) == pytest.approx(50.0, rel=2e-3)


def test_an_ideal_motor_turns_at_flow_over_displacement():
    # the start's surge in the mud line (its half-wave mode at 0.45 Hz, damped by the bore's friction over some 3 s)
    # has settled by 25 s
    sim = drill("ideal motor", duration=Q_(40, "s"), settle=Q_(25, "s"), **DRILL)
    D = motor("ideal motor").displacement
    assert sim.mean_motor_speed.to("rpm").m == pytest.approx(FLOW.to("m**3/s").m / D * 60, rel=1e-4)


def test_the_step_and_the_elements_are_converged():
    a = drill("axial motor, 3 modules", duration=Q_(20, "s"), **DRILL)
    b = drill("axial motor, 3 modules", duration=Q_(20, "s"), dt=Q_(1e-4, "s"), element_length=Q_(5, "m"), **DRILL)
    assert a.mean_motor_speed.m == pytest.approx(b.mean_motor_speed.m, rel=1e-3)
    assert a.rms("bit").m == pytest.approx(b.rms("bit").m, rel=0.03)
    assert a.stick_slip_index == pytest.approx(b.stick_slip_index, rel=0.05)


def test_the_pendulum_sticks_and_slips_as_kyllingstad_and_halsey():
    # A massless spring k = G J / L with an end inertia I, its top at Omega, dry friction T_s at rest and T_d in
    # motion (no weakening): each slip starts from rest at T_s, so (derived for this idealisation, after
    # Kyllingstad and Halsey 1988) the peak bit speed is Omega + sqrt(Omega^2 + (dT omega_0 / k)^2) and the stick
    # lasts 2 dT / (k Omega).
    light = ds.Section(**(PIPE | {"density": Q_(1, "kg/m**3")}))  # 0.012 kg m^2 of string under 100
    inertia = 100.0
    string = ds.Drillstring(sections=(light,), bottom_inertia=Q_(inertia, "kg*m**2"))
    b = bit(weakening_speed=1e-9, stick_speed=1e-6)
    W = Q_(20, "klbf")
    cut, fs, fk, _ = b.constants_si(W.to("N").m)
    T_s, T_d = cut + fs, cut + fk
    Omega = 3 * RPM  # slow: the stick (0.37 s) spans 180 records of 2 ms
    sim = drill(None, string, weight_on_bit=W, surface_speed=Q_(3, "rpm"), duration=Q_(120, "s"), bit_=b,
                damping_rate=0.0, element_length=Q_(250, "m"), dt=Q_(2e-4, "s"))
    k = light.si.shear_modulus * light.si.polar_moment / light.si.length
    I_total = inertia + _locked_rotor()
    w0 = math.sqrt(k / I_total)
    peak = Omega + math.sqrt(Omega**2 + ((T_s - T_d) * w0 / k) ** 2)
    w = sim.settled(sim.bit_speed.to("rad/s").m)
    assert w.max() == pytest.approx(peak, rel=2e-3)
    assert sim.stats["bit_stuck_time"] > 0
    t = sim.settled(sim.time.to("s").m)
    stuck = w == 0
    starts = np.flatnonzero(stuck[1:] & ~stuck[:-1])
    ends = np.flatnonzero(~stuck[1:] & stuck[:-1])
    ends = ends[ends > starts[0]]
    n = min(starts.size, ends.size)
    stick = np.median(t[ends[:n]] - t[starts[:n]])
    assert stick == pytest.approx(2 * (T_s - T_d) / (k * Omega), rel=0.01)
    # the slip lasts (pi + 2 atan(k Omega / (omega_0 dT))) / omega_0
    slip = np.median(t[starts[1:n]] - t[ends[:n - 1]])
    assert slip == pytest.approx((math.pi + 2 * math.atan(k * Omega / (w0 * (T_s - T_d)))) / w0, rel=0.01)


def _locked_rotor():
    from pmcalc.dynamics.bit import bit_inertia_si
    return bit_inertia_si()


def test_a_weight_step_stalls_the_motor_at_its_rating_and_it_recovers():
    schedule = [(Q_(0, "s"), Q_(3, "klbf")), (Q_(10, "s"), Q_(3, "klbf")), (Q_(10, "s"), Q_(9, "klbf")),
                (Q_(20, "s"), Q_(9, "klbf")), (Q_(20, "s"), Q_(3, "klbf"))]
    sim = drill("axial motor, 3 modules", flow_rate=FLOW, weight_on_bit=schedule, surface_speed=Q_(30, "rpm"),
                duration=Q_(40, "s"), settle=Q_(30, "s"))
    rated = rating(MotorModel.from_data(), Q_(20, "degC")).pressure.to("psi").m  # 487.7 psi, its cam balls
    assert sim.stalled and 10 < sim.stall_time.to("s").m < 15
    t, dp = sim.time.to("s").m, sim.differential_pressure.to("psi").m
    # drilling at 3 klbf below its rating in the mean, its pressure ripple's peaks reaching it for moments
    assert dp[t < 10].max() <= rated * (1 + 1e-12) and np.mean(dp[(t > 5) & (t < 10)]) < 0.95 * rated
    assert dp[(t > 15) & (t < 20)].max() == pytest.approx(rated, rel=1e-4)  # held at its rating, the relief
    assert sim.max_differential_pressure.m == pytest.approx(rated, rel=1e-4)  # and never above it
    assert np.all(sim.bit_speed.to("rpm").m[(t > 15) & (t < 20)] == 0)  # the bit stuck, the housing turning
    # flagged: the bit stops within a step of the weight going on, and the mud line's pressure at the motor, above
    # its rating, is held at the rating until the weight comes off: stalled from 10 s. The rating was first reached
    # at the start (the line packing while the bit rests: a touch), and its ripple's peaks reach it for moments
    # while drilling at 3 klbf
    held = dp >= rated * (1 - 1e-4)
    assert sim.above_rating and sim.rating_time.to("s").m == pytest.approx(t[held][0], abs=0.01)
    assert 2 < sim.rating_time.to("s").m < 4 and sim.touches >= 1
    assert sim.stall_time.to("s").m == pytest.approx(10, abs=0.01)
    assert sim.time_at_rating.to("s").m == pytest.approx(held.sum() * (t[1] - t[0]), rel=0.02)
    assert sim.stalled_time.to("s").m == pytest.approx(10, abs=0.05)
    assert sim.stalled_time.m < sim.time_at_rating.m < sim.stalled_time.m + 3
    assert f"of its {rated:.1f} psi rating, AT ITS RATING for" in describe(sim) and "STALLED" in describe(sim)
    steady = studies.steady_state("axial motor, 3 modules", **DRILL)
    assert sim.mean_motor_speed.m == pytest.approx(steady.motor_speed.m, rel=3e-3)  # recovered
    # the recovery: the last time after the weight comes off that the speed is outside 10 % of its mean
    rec = sim.recovery_time(Q_(20, "s"))
    w = sim.motor_speed.to("rpm").m
    after = t >= 20 + rec.to("s").m + 1e-9
    assert 0 < rec.to("s").m < 10
    assert np.all(np.abs(w[after] / sim.mean_motor_speed.m - 1) <= 0.1)
    assert abs(w[np.argmin(np.abs(t - 20 - rec.to("s").m))] / sim.mean_motor_speed.m - 1) > 0.1


def test_a_motor_at_its_rating_without_a_stall_is_flagged():
    # the rotary pair at 2.5 klbf drills, its pressure ripple's peaks (its flow ripple into the collars' bore, 46 psi
    # rms at 2 klbf) touching its rating: above_rating, the time at it (some 30 % of the settled part), and no stall
    sim = drill("rotary pair", flow_rate=FLOW, weight_on_bit=Q_(2.5, "klbf"), surface_speed=Q_(30, "rpm"),
                duration=Q_(20, "s"))
    assert sim.above_rating and not sim.stalled and sim.stall_time is None
    assert 0 < sim.time_at_rating.to("s").m < 10 and sim.mean_bit_speed.to("rpm").m > 100
    assert sim.mean_differential_pressure < sim.relief_pressure
    # at 3 klbf its torque at its rating is short of the bit's: it stalls, its bit never turning
    stalled = drill("rotary pair", duration=Q_(10, "s"), **DRILL)
    assert stalled.stalled and stalled.mean_bit_speed.to("rpm").m == pytest.approx(0, abs=1e-6)
    # the mud line's pressure above its rating, the relief at the motor holds it there throughout (passing the pumps'
    # flow less the motor's, its leakage and its housing turning over the resting rotor: most of the 50 gpm): one
    # stall, from its first reaching the rating to the run's end, no touches
    t, dp = stalled.time.to("s").m, stalled.differential_pressure.to("psi").m
    after = t > stalled.stall_time.to("s").m + 0.5
    assert np.all(np.abs(dp[after] / stalled.relief_pressure.m - 1) < 1e-9)
    assert np.all(stalled.settled(stalled.relief_flow.to("gpm").m) > 25)
    assert stalled.touches == 0 and stalled.first_touch is None
    assert stalled.stalled_time.to("s").m == pytest.approx(10 - stalled.stall_time.to("s").m, abs=2e-3)
    # the stall counts from the first reaching of the rating; the line's pressure dips below it once more as it
    # settles (the start's surge), then holds
    assert stalled.stalled_time.m - 0.5 < stalled.time_at_rating.to("s").m < stalled.stalled_time.m
    with pytest.raises(ValueError, match=r"the motor 'rotary pair \(3 harmonics\)' stalls: at its relief pressure "
                                         r"\(its rating, 456.6 psi\)"):
        studies.steady_state("rotary pair", **DRILL)


def test_a_start_up_touch_is_not_a_stall():
    # at 50 gpm the pumps pack the mud line until the three-module motor's pressure reaches its rating while its bit
    # is still at rest on bottom; the bit starts within the stall's hold time and the motor drills on: a touch, not a
    # stall
    sim = drill("axial motor, 3 modules", flow_rate=Q_(50, "gpm"), weight_on_bit=Q_(3, "klbf"),
                surface_speed=Q_(30, "rpm"), duration=Q_(10, "s"))
    assert not sim.stalled and sim.stall_time is None and sim.stalled_time.m == 0
    assert sim.touches == 1 and 0 < sim.touch_time.to("s").m < stall_hold().to("s").m == sim.stall_hold.m == 1.0
    assert 2 < sim.first_touch.to("s").m < 4  # once the pumps are up, as the line packs
    t, w = sim.time.to("s").m, sim.bit_speed.to("rpm").m
    start = sim.first_touch.to("s").m + sim.touch_time.to("s").m
    assert np.all(w[t < sim.first_touch.to("s").m] == 0) and w[t > start + 0.01].min() > 0  # at rest, then turning
    assert sim.mean_bit_speed.to("rpm").m > 200 and "1 touch of its rating" in describe(sim)
    assert "STALLED" not in describe(sim)


def test_a_motor_beyond_its_table_warns_once_with_the_time():
    # at 150 gpm and a light weight the three-module motor runs past its table's top speed, 650 rpm, where the table
    # holds its edge's torque: a TableRangeWarning, once, with the time, the speed reached and the limit
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        sim = drill("axial motor, 3 modules", flow_rate=Q_(150, "gpm"), weight_on_bit=Q_(1, "klbf"),
                    surface_speed=Q_(30, "rpm"), duration=Q_(8, "s"))
    ranged = [w for w in caught if issubclass(w.category, TableRangeWarning)]
    assert len(ranged) == 1 and issubclass(TableRangeWarning, RuntimeWarning)
    text = str(ranged[0].message)
    assert text == sim.table_exit and ranged[0].filename == __file__
    first = sim.stats["overspeed_first"]
    assert 2 < first < 8 and f"from {sigfig(first, 3)} s" in text
    assert "above the table's top speed of 650 rpm" in text and text.startswith("motor 'axial motor, 3 modules'")
    peak = Q_(sim.stats["overspeed_peak"], "rad/s").to("rpm").m
    assert peak > 650 and sim.motor_speed.to("rpm").m.max() == pytest.approx(peak, rel=0.01)
    t, w = sim.time.to("s").m, sim.motor_speed.to("rpm").m
    assert w[t < first - 0.01].max() <= 650 < w.max()
    assert "LEFT ITS TABLE" in describe(sim)
    # inside its table (50 gpm) no warning
    with warnings.catch_warnings():
        warnings.simplefilter("error", TableRangeWarning)
        inside = drill("axial motor, 3 modules", duration=Q_(5, "s"), **DRILL)
    assert inside.table_exit is None and inside.stats["overspeed_first"] == -1


def test_start_up_on_bottom_and_the_quasi_steady_check():
    sim = drill("axial motor, 3 modules", duration=Q_(20, "s"), **DRILL)
    t90 = sim.time_to_speed(0.9).to("s").m
    t, w = sim.time.to("s").m, sim.motor_speed.to("rpm").m
    assert np.all(w[t < t90] < 0.9 * sim.mean_motor_speed.m) and 2 < t90 < 10  # the pumps come up over 2 s
    # the ripple swings the motor's speed by 6 %; over a stroke by about twice that (the mud line's reflections add
    # slower swings, so that a stroke's window sees some 5 % less than the whole swing); the table's torque moves by
    # an eighth of a relative speed change: the quasi-steady tables err by about 1.5 % of the torque
    q = sim.checks["quasi_steady"]
    assert q["speed_change_per_stroke"] == pytest.approx(2 * sim.speed_swing, rel=0.1)
    assert q["torque_error"] < 0.02
    assert "quasi_steady" not in drill("PDM 288-56-3", duration=Q_(5, "s"), **DRILL).checks


def test_without_a_motor_the_bit_sticks_at_low_speed_and_heavy_weight():
    low = drill(None, weight_on_bit=Q_(3, "klbf"), surface_speed=Q_(10, "rpm"), duration=Q_(30, "s"))
    fast = drill(None, weight_on_bit=Q_(3, "klbf"), surface_speed=Q_(100, "rpm"), duration=Q_(30, "s"))
    assert low.stick_slip_index > 1 and low.stats["bit_stuck_time"] > 1
    assert fast.stick_slip_index < 0.05 and fast.stats["bit_stuck_time"] == 0


def test_maps_run_on_an_executor_and_agree():
    args = ("PDM 288-56-3", Q_([2, 6], "klbf"), Q_([20, 60], "rpm"))
    serial = studies.stick_slip_map(*args, duration=Q_(10, "s"))
    with ThreadPoolExecutor(2) as ex:
        parallel = studies.stick_slip_map(*args, duration=Q_(10, "s"), executor=ex)
    np.testing.assert_array_equal(serial["index"], parallel["index"])
    # 6 klbf: beyond the PDM's 345 ft*lbf at its 300 psi rating
    assert parallel["stalled"].tolist() == [[False, False], [True, True]]
    assert parallel["above_rating"].tolist() == [[False, False], [True, True]]


def test_the_campbell_crossings_are_the_resonances():
    string = ds.Drillstring.from_data()
    c = studies.campbell(string, [motor("axial motor, 3 modules")], np.linspace(1, 400, 50), count=8)
    hits = c["crossings"]["axial motor, 3 modules"]
    f = string.natural_frequencies_si(8)
    assert (1, 12, pytest.approx(f[0] / 12 * 60), pytest.approx(f[0])) in hits


def test_the_pdm_nutation():
    lat = studies.pdm_lateral(Q_(100, "rpm"))
    w = 100 * RPM
    assert lat["frequency"].to("Hz").m == pytest.approx(5 * 100 / 60)
    assert lat["force"].to("N").m == pytest.approx(30 * 3.5e-3 * (5 * w) ** 2)


def test_the_pipe_loss_is_the_smooth_pipes():
    from scipy.optimize import brentq

    from pmcalc.dynamics.simulate import mud_si
    string = ds.Drillstring.from_data()
    lam, bl, mc = pipe_loss_coefficients(string)
    rho, mu = mud_si()
    for q in np.linspace(0.3, 7.3, 40) * 1e-3:  # 5 to 116 gpm
        re = pipe_reynolds(string, q)
        assert np.all((re > 4e3) & (re < 3e5))  # the turbulent laws' range at the report's flows
        # against Prandtl's smooth-pipe law 1/sqrt(f) = 2 log10(Re sqrt(f)) - 0.8, section by section
        for s, r, a, b, c in zip(string.sections, re, lam, bl, mc, strict=True):
            f = brentq(lambda f, r=r: 1 / math.sqrt(f) - 2 * math.log10(r * math.sqrt(f)) + 0.8, 1e-3, 0.2)
            D, L = s.si.inner_diameter, s.si.length
            u = q / (math.pi * D**2 / 4)
            exact = f * L / D * rho * u**2 / 2
            one = kernel.pipe_loss(q, np.array([a]), np.array([b]), np.array([c]))
            assert one == pytest.approx(exact, rel=0.03)
    # below Re = 2000 (a trickle) the loss is laminar's
    q = 1e-5
    assert kernel.pipe_loss(q, lam, bl, mc) == pytest.approx(np.sum(lam) * q, rel=1e-12)


def test_bad_input_names_the_parameter():
    with pytest.raises(ValueError, match="motor = 'turbine' is not one of"):
        motors.motor("turbine")
    with pytest.raises(ValueError, match="flow_rate is needed with a motor"):
        drill("ideal motor", weight_on_bit=Q_(1, "klbf"), surface_speed=Q_(30, "rpm"), duration=Q_(1, "s"))
    with pytest.raises(ValueError, match="weight_on_bit = -1 klbf is outside the valid range"):
        drill(None, weight_on_bit=Q_(-1, "klbf"), surface_speed=Q_(30, "rpm"), duration=Q_(1, "s"))
    with pytest.raises(ValueError, match="top_drive = 'soft' is not one of"):
        drill(None, weight_on_bit=Q_(1, "klbf"), surface_speed=Q_(30, "rpm"), duration=Q_(1, "s"), top_drive="soft")
    with pytest.raises(ValueError, match="rock = 'cheese' is not in data/rocks.csv"):
        drill(None, rock="cheese", weight_on_bit=Q_(1, "klbf"), surface_speed=Q_(30, "rpm"), duration=Q_(1, "s"))
    with pytest.raises(ValueError, match="the motor 'PDM 288-56-3' stalls"):
        studies.steady_state("PDM 288-56-3", flow_rate=FLOW, weight_on_bit=Q_(10, "klbf"), surface_speed=Q_(30, "rpm"))
    with pytest.raises(TypeError, match="must be one of"):
        drill(3.0, flow_rate=FLOW, weight_on_bit=Q_(1, "klbf"), surface_speed=Q_(30, "rpm"), duration=Q_(1, "s"))
    with pytest.raises(ValueError, match="dt = 0.005 s is outside the valid range"):
        drill(None, weight_on_bit=Q_(1, "klbf"), surface_speed=Q_(30, "rpm"), duration=Q_(1, "s"), dt=Q_(5e-3, "s"))
    assert isinstance(bit(), Bit)


def test_the_cell_search_from_a_hint_is_the_search():
    # the kernel keeps the last step's table cells and searches from them: the same cell and fraction whatever the
    # hint, inside the grid, on its points and beyond its ends
    grid = motor("axial motor, 3 modules").dp
    xs = np.concatenate([np.linspace(-1e5, grid[-1] * 1.1, 301), grid])
    for x in xs:
        want = kernel._index(grid, x)
        for hint in range(grid.size - 1):
            assert kernel._index_near(grid, x, hint) == want
