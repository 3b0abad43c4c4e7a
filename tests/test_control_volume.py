"""The control-volume model: analytic limits, conservation, the quasi-static limit of chapter 3, bad input."""

import math
from concurrent.futures import ProcessPoolExecutor

import numpy as np
import pint
import pytest
from scipy.integrate import solve_ivp

from pmcalc import Q_
from pmcalc.axial_module import Motor
from pmcalc.control_volume import MotorModel, ValidityWarning, operating_map

N, PS, PE = Q_(200, "rpm"), Q_(2600, "psi"), Q_(2000, "psi")


@pytest.fixture(scope="module")
def model():
    return MotorModel.from_data()


@pytest.fixture(scope="module")
def run(model):
    return model.simulate(N, PS, PE)


def _sealed(model, p0_psi, fraction, rtol, points, **changes):
    """Ports shut and no clearance: the chambers' pressures integrated over ``fraction`` of a half-period from
    ``p0_psi``; returns the operating point, the start (Pa), the angles, the pressures there and the volumes."""
    closed = model.with_(port_area=Q_(0, "in**2"), clearance=Q_(0, "in"), **changes)
    op = closed.operating_point_si(N.to("rad/s").m, PS.to("Pa").m, PE.to("Pa").m)
    rhs, jac = closed.system_si(op)
    end = fraction * math.pi / closed.module.cam.harmonics
    p0 = Q_(np.asarray(p0_psi, dtype=float), "psi").to("Pa").m
    sol = solve_ivp(rhs, (0.0, end), p0, method="Radau", jac=jac, rtol=rtol, atol=1e-3, dense_output=True)
    th = np.linspace(0.0, end, points)
    return op, p0, th, sol.sol(th), closed.volumes_si(th)


def test_a_closed_chamber_conserves_its_mass(model):
    # Ports shut, no leakage: the mass in each chamber is fixed, so int dP/beta_e = ln(V0/V) (eq. 19 integrated),
    # with the modulus at the chamber's own pressure, the free gas and the liner.
    op, p0, th, P, (V_A, V_B, _, _) = _sealed(model, [2600, 2000], 0.4, 1e-10, 9)
    G = [op.fluid.integrals(P[i])[0] - op.fluid.integrals(p0[i])[0] for i in (0, 1)]
    assert G[1] == pytest.approx(np.log(V_B[0] / V_B), rel=1e-7, abs=1e-12)
    assert G[0] == pytest.approx(np.log(V_A[0] / V_A), rel=1e-6, abs=1e-12)


def test_a_closed_rigid_chamber_follows_murnaghan(model):
    # No gas, a rigid liner: the linear modulus K_0 + K_1 (P - P_e) integrates to P = P_e + K_0/K_1 ((V0/V)^K_1 - 1).
    op, p0, th, P, (_, V_B, _, _) = _sealed(model, [2000, 2000], 0.3, 1e-11, 7, free_gas=1e-12,
                                            liner_modulus=Q_(1e15, "ksi"))  # rigid
    K0, K1 = op.fluid.K_0, op.fluid.K_1
    assert 5 < K1 < 8  # water's dK/dP
    assert P[1] == pytest.approx(p0[1] + K0 / K1 * ((V_B[0] / V_B) ** K1 - 1), rel=1e-7)


def test_energy_is_conserved(run):
    # Hydraulic power in = shaft power + throttling + leakage + friction + compression, each loss >= 0.
    assert abs(run.energy_balance) < 1e-4
    assert all(v.m >= 0 for v in run.losses.values())
    assert run.efficiency < run.mechanical_efficiency * run.volumetric_efficiency + 0.01


def test_mass_is_conserved_over_a_cycle(run):
    # Supply in less exhaust out is what the chambers' water took up by compression: zero only for an
    # incompressible fluid; in the cycle mean it is -P/beta dV/dt (by parts), from the pressures alone.
    net = (run.mean_supply_flow - run.mean_exhaust_flow).to("gpm").m
    assert net == pytest.approx(run.mean_compressibility_flow.to("gpm").m, abs=1e-5 * run.mean_supply_flow.m)


@pytest.mark.parametrize("engine", ["compiled", "scipy"])
def test_a_cold_start_needs_one_verified_half_period(model, monkeypatch, engine):
    # The quarter-period warm-up from (P_s, P_e) lands on the periodic state to the tolerance: one verified
    # half-period after it, and the same state as a solve that keeps integrating whole half-periods.
    import pmcalc.control_volume.compiled as cm
    import pmcalc.control_volume.solver as cvm

    calls = []
    if engine == "scipy":
        real = cvm.solve_ivp
        monkeypatch.setattr(cvm, "solve_ivp", lambda *a, **k: calls.append(a[1]) or real(*a, **k))
    else:
        real = cm.integrate
        monkeypatch.setattr(cm, "integrate", lambda *a: calls.append(a[:2]) or real(*a))
    cold = model.simulate(N, PS, PE, rtol=1e-8, periodic_tol=1e-7, engine=engine)
    beta = model.period_si() / 2
    assert [round((t1 - t0) / beta, 6) for t0, t1 in calls] == [0.25, 1.0]
    monkeypatch.setattr(cvm, "COLD_START_TAIL", 1.0)  # a whole half-period of warm-up
    calls.clear()
    whole = model.simulate(N, PS, PE, rtol=1e-8, periodic_tol=1e-7, engine=engine)
    assert calls[0][0] == 0.0
    assert cold.mean_torque.m == pytest.approx(whole.mean_torque.m, rel=1e-7)
    assert cold.mean_supply_flow.m == pytest.approx(whole.mean_supply_flow.m, rel=1e-6)
    assert cold.start_state_si == pytest.approx(whole.start_state_si, rel=1e-8)


def test_a_warm_start_converges_in_one_verified_period(model, run):
    again = model.simulate(N, PS, PE, start=run)
    assert again.periods == 1 and again.cycle_change < 1e-6
    assert again.mean_torque.m == pytest.approx(run.mean_torque.m, rel=1e-6)
    nearby = model.simulate(Q_(210, "rpm"), PS, PE, start=run)
    cold = model.simulate(Q_(210, "rpm"), PS, PE)
    assert nearby.mean_torque.m == pytest.approx(cold.mean_torque.m, rel=1e-6)


def test_efficiency_does_not_depend_on_the_exhaust_level(model, run):
    # The input is dp Q_s: the same differential pressure at a lower absolute level gives the same efficiency,
    # up to the water's properties at the other mean pressure.
    with pytest.warns(ValidityWarning, match="ports not choked"):  # at 14.7 psia the jets choke: it says so
        low = model.simulate(N, Q_(614.7, "psi"), Q_(14.7, "psi"))
    assert low.efficiency == pytest.approx(run.efficiency, rel=1e-3)
    shaft = (run.mean_torque * N).to("W").m
    assert run.efficiency == pytest.approx(shaft / ((PS - PE) * run.mean_supply_flow).to("W").m, rel=1e-12)


def test_the_half_period_symmetry_holds(model):
    # A cycloidal cam, an advance and an underlap: integrate a whole period from the periodic start and compare
    # the second half with the first half's chambers swapped.
    m = MotorModel.from_data(law="cycloidal", valve_advance=Q_(3, "deg"), valve_overlap=Q_(-2, "deg"))
    r = m.simulate(N, PS, PE, rtol=1e-9, periodic_tol=1e-9)
    op = m.operating_point_si(N.to("rad/s").m, PS.to("Pa").m, PE.to("Pa").m)
    rhs, jac = m.system_si(op)
    beta = m.period_si() / 2
    full = solve_ivp(rhs, (0.0, 2 * beta), np.array(r.start_state_si), method="Radau", jac=jac, rtol=1e-10,
                     atol=1e-4, dense_output=True)
    th = np.linspace(0.05, 0.95, 7) * beta
    first, second = full.sol(th), full.sol(th + beta)
    dp = (PS - PE).to("Pa").m
    assert np.max(np.abs(second - first[::-1])) < 1e-6 * dp


def test_lossless_limit_is_dp_d_over_2pi(model):
    lossless = model.with_(port_area=Q_(3.0, "in**2"), clearance=Q_(0, "in"), friction=0.0)
    r = lossless.simulate(N, PS, PE)
    assert r.mean_torque.to("ft*lbf").m == pytest.approx(r.ideal_torque.to("ft*lbf").m, rel=5e-3)
    assert r.mean_supply_flow.to("gpm").m == pytest.approx(r.ideal_flow.to("gpm").m, rel=5e-3)


def test_large_ports_match_the_quasi_static_motor(model):
    big = model.with_(port_area=Q_(3.0, "in**2"), clearance=Q_(0, "in"))
    r = big.simulate(N, PS, PE)
    quasi = Motor(model.module, 3).stats(PS - PE, N).mean.to("ft*lbf").m
    assert r.mean_torque.to("ft*lbf").m == pytest.approx(quasi, rel=1e-2)


def test_leakage_and_throttling_cost_torque_and_flow(model, run):
    quasi = Motor(model.module, 3).stats(PS - PE, N).mean.to("ft*lbf").m
    assert run.mean_torque.to("ft*lbf").m < quasi
    assert run.mean_supply_flow > run.ideal_flow
    assert run.losses["leakage"].m > 0 and run.losses["throttling"].m > 0


def test_results_do_not_depend_on_the_orifice_transition(model, run):
    other = model.with_(orifice_transition=Q_(0.25, "psi")).simulate(N, PS, PE)
    assert other.mean_torque.m == pytest.approx(run.mean_torque.m, rel=1e-3)


def test_bad_input_names_the_parameter(model):
    with pytest.raises(ValueError, match="rotary_speed = 0 rpm"):
        model.simulate(Q_(0, "rpm"), PS, PE)
    with pytest.raises(ValueError, match="supply_pressure = 2000 psi is outside the valid range"):
        model.simulate(N, PE, PE)
    with pytest.raises(ValueError, match="clearance = -0.001 in is outside the valid range"):
        model.with_(clearance=Q_(-0.001, "in"))
    with pytest.raises(ValueError, match="port_area = 5 in"):
        model.with_(port_area=Q_(5, "in**2"))
    with pytest.raises(ValueError, match="exhaust_pressure = 200 psi"):
        model.with_(temperature=Q_(300, "degC")).simulate(N, Q_(800, "psi"), Q_(200, "psi"))
    with pytest.raises(pint.DimensionalityError, match="port_area"):
        model.with_(port_area=Q_(1, "in"))


def test_more_bad_input(model):
    with pytest.raises(ValueError, match="discharge_coefficient = nan"):
        MotorModel.from_data(discharge_coefficient=float("nan"))
    with pytest.raises(ValueError, match="modules = 2.5 is outside the valid range: a positive integer"):
        MotorModel.from_data(modules=2.5)
    with pytest.raises(ValueError, match=r"temperature = 400 °C is outside the valid range \[0, 370\] °C"):
        model.with_(temperature=Q_(400, "degC"))
    with pytest.raises(ValueError, match=r"port_ramp = 60 deg is outside the valid range \(0, 45\] deg"):
        model.with_(port_ramp=Q_(60, "deg"))
    with pytest.raises(ValueError, match="rtol = -1"):
        model.simulate(N, PS, PE, rtol=-1)
    with pytest.raises(TypeError, match="start = 'x' must be a previous Run"):
        model.simulate(N, PS, PE, start="x")
    with pytest.raises(ValueError, match="must not be empty"):
        operating_map(model, [], Q_([2600], "psi"), PE)


def test_operating_map_with_a_process_pool(model):
    speeds, pressures = [150.0, 250.0], Q_([2400, 2600], "psi")
    serial = operating_map(model, speeds, pressures, PE)
    with ProcessPoolExecutor(max_workers=2) as pool:
        parallel = operating_map(model, speeds, pressures, PE, executor=pool)
    assert parallel["mean_torque"].m == pytest.approx(serial["mean_torque"].m, rel=1e-6)  # solver tolerance
    assert parallel["mean_torque"].shape == (2, 2)
    # Torque grows with the differential pressure.
    assert np.all(np.diff(serial["mean_torque"].m, axis=1) > 0)


def test_operating_map_on_a_local_dask_cluster(model):
    distributed = pytest.importorskip("distributed")
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None,
                                  host="127.0.0.1") as cluster, distributed.Client(cluster) as client:
        result = operating_map(model, [200.0], Q_([2600], "psi"), PE, executor=client.get_executor())
    serial = operating_map(model, [200.0], Q_([2600], "psi"), PE)
    assert result["mean_torque"].m == pytest.approx(serial["mean_torque"].m, rel=1e-6)


def test_small_radau_solves_a_stiff_linear_system_exactly():
    # y' = A y with eigenvalues -1 and -1e4 (stiff): the exact solution is expm(A t) y0.
    from scipy.linalg import expm

    from pmcalc.control_volume import SmallRadau

    A = np.array([[-1.0, 1.0], [0.0, -1e4]])
    y0 = np.array([1.0, 1.0])
    sol = solve_ivp(lambda t, y: A @ y, (0.0, 2.0), y0, method=SmallRadau, jac=lambda t, y: A,
                    rtol=1e-10, atol=1e-12)
    assert sol.success
    assert sol.y[:, -1] == pytest.approx(expm(2.0 * A) @ y0, rel=1e-8, abs=1e-14)
    # A singular iteration matrix falls back to scipy's LU, which warns as it does inside scipy's Radau.
    from scipy.linalg import LinAlgWarning

    solver = SmallRadau(lambda t, y: A @ y, 0.0, y0, 1.0, jac=lambda t, y: A)
    with pytest.warns(LinAlgWarning, match="Singular"):
        lu = solver.lu(np.array([[1.0, 2.0], [2.0, 4.0]]))
    assert lu[0] is None and lu[1] is not None


@pytest.mark.parametrize("dtype", [float, complex])
def test_small_radau_solves_its_newton_systems(dtype):
    # Radau's iteration matrices mu/h I - J, real and complex, full (b c != 0, the determinant cancels).
    from pmcalc.control_volume import SmallRadau

    rng = np.random.default_rng(7)
    A = np.array([[-1.0, 1.0], [0.5, -1e4]])
    solver = SmallRadau(lambda t, y: A @ y, 0.0, np.ones(2), 1.0, jac=lambda t, y: A)
    for _ in range(200):
        M = rng.normal(size=(2, 2)) * 10.0 ** rng.uniform(-3, 6)
        b = rng.normal(size=2)
        if dtype is complex:
            M = M + 1j * rng.normal(size=(2, 2)) * abs(M).max()
            b = b + 1j * rng.normal(size=2)
        x = solver.solve_lu(solver.lu(M), b)
        assert x == pytest.approx(np.linalg.solve(M, b), rel=1e-9 * np.linalg.cond(M), abs=1e-300)


def test_small_radau_gives_scipys_solution(model, monkeypatch):
    # Only the 2 x 2 linear algebra differs from scipy's Radau: the same periodic state, its rounding
    # differences inside the tolerances rtol = periodic_tol = 1e-6 (here 5e-9 in torque, 4e-7 in flow).
    from scipy.integrate import Radau

    import pmcalc.control_volume.solver as cvm

    ours = model.simulate(N, PS, PE, rtol=1e-6, engine="scipy")
    monkeypatch.setattr(cvm, "INTEGRATOR", Radau)
    scipys = model.simulate(N, PS, PE, rtol=1e-6, engine="scipy")
    assert ours.mean_torque.m == pytest.approx(scipys.mean_torque.m, rel=1e-7)
    assert ours.mean_supply_flow.m == pytest.approx(scipys.mean_supply_flow.m, rel=1e-6)
    assert ours.periods == scipys.periods


@pytest.mark.parametrize("port_area", [None, Q_(1.0, "in**2")])
def test_operating_map_default_tolerance_is_accurate(model, port_area):
    # The map's default rtol (1e-5) against single solves at rtol 1e-7, for the design's ports and for the
    # chapter's recommended large ports: their sharper transients are where the integration error shows in
    # the mean flow (up to 2.3e-4 at 1e-5; over 0.1 % at rtol 1e-4, which this would catch).
    m = model if port_area is None else model.with_(port_area=port_area, valve_advance=Q_(0, "deg"),
                                                    valve_overlap=Q_(0, "deg"))
    speeds, pressures = [100.0, 200.0], Q_([2300, 2600], "psi")
    grid = operating_map(m, speeds, pressures, PE)
    for i, n in enumerate(speeds):
        for j, ps in enumerate(pressures):
            exact = m.simulate(Q_(n, "rpm"), ps, PE, rtol=1e-7)
            assert grid["mean_torque"][i, j].m == pytest.approx(exact.mean_torque.to("ft*lbf").m, rel=2e-4)
            assert grid["mean_supply_flow"][i, j].m == pytest.approx(exact.mean_supply_flow.to("gpm").m, rel=5e-4)


def test_isothermal_compression_scales_the_compressed_water_by_ks_over_kt(model):
    # eq. (20): the water taken up by compression goes as 1/beta, so swapping K_T for K_s scales it by K_s/K_T
    # (1.8 at 300 C); the rest of the cycle hardly moves (the design point: 0.01 % in torque).
    from pmcalc.fluid import water_si

    hot = model.with_(temperature=Q_(300, "degC"))
    s = hot.simulate(N, PS, PE)
    i = hot.with_(compression="isothermal").simulate(N, PS, PE)
    w = water_si(573.15, 0.5 * (PS + PE).to("Pa").m)
    ratio = i.mean_compressibility_flow.m / s.mean_compressibility_flow.m
    assert w.bulk_modulus / w.isothermal_bulk_modulus == pytest.approx(1.8, abs=0.05)
    assert ratio == pytest.approx(w.bulk_modulus / w.isothermal_bulk_modulus, rel=0.02)
    assert i.mean_torque.m == pytest.approx(s.mean_torque.m, rel=1e-3)
    assert abs(i.energy_balance) < 1e-3
    with pytest.raises(ValueError, match="compression = 'adiabatic' is not one of"):
        model.with_(compression="adiabatic")
