"""Benchmark of the control-volume solver against plain scipy baselines in the same process.

    .venv/bin/python benchmarks/bench_control_volume.py [--map] [--rk45]

The periodic steady state of the three-module motor at 200 rpm and 600 psi, rtol 1e-6, each result's mean
torque against a solve at rtol 1e-9 (equal accuracy: all within 0.1 %): pmcalc's compiled solve (one module,
the half-period symmetry, the exact Jacobian, Radau IIA in numba) against (1) a naive LSODA script of the same
equations (all six chambers, no symmetry, no Jacobian: as a user would write it), (2) scipy's ``Radau`` on the
same equations through ``engine="scipy"``, (3) ``SmallRadau`` there; and the explorer's re-solve. ``--rk45``
adds solve_ivp's explicit default as a footnote; ``--map`` a 20 x 20 operating map (100-400 rpm, 200-900 psi)
on a new 2-process pool at the map's default tolerance, timed, and its means against the same map at rtol 1e-7.
"""

from __future__ import annotations

import sys
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
sys.path.insert(0, str(Path(__file__).parent))

import numpy as np  # noqa: E402
from scipy.integrate import Radau, solve_ivp  # noqa: E402
from timing import median_time  # noqa: E402

from pmcalc import Q_  # noqa: E402
from pmcalc import control_volume as cvm  # noqa: E402
from pmcalc.control_volume import solver  # noqa: E402

N, PS, PE = Q_(200, "rpm"), Q_(2600, "psi"), Q_(2000, "psi")


def _mean_torque(model, op, dense, periods):
    """The mean torque of the last of ``periods`` integrated periods of all modules, by the same quadrature."""
    period = model.period_si()
    phases = np.arange(model.modules) * (period / 2) / model.modules
    x, w = np.polynomial.legendre.leggauss(8)
    edges = np.linspace((periods - 1) * period, periods * period, 241)
    th = np.concatenate([0.5 * (b - a) * x + 0.5 * (a + b) for a, b in zip(edges[:-1], edges[1:], strict=True)])
    wts = np.concatenate([0.5 * (b - a) * w for a, b in zip(edges[:-1], edges[1:], strict=True)]) / period
    total = 0.0
    for k, p in enumerate(phases):
        class One:  # the module's chambers as a dense solution in its own angle
            @staticmethod
            def sol(t, k=k, p=p):
                return dense(np.asarray(t) + p)[2 * k:2 * k + 2]
        terms = cvm.instantaneous_si(model, op, One, np.mod(th - p, period), balances=False)
        total += float(np.sum(wts * terms["torque"]))
    return total


def naive(model: cvm.MotorModel, method: str = "LSODA", periods: int = 3, rtol: float = 1e-6):
    """What a user would write: all six chambers of the three modules as one system, solve_ivp with ``method``
    and no Jacobian from the supply and exhaust pressures over ``periods`` periods, the mean torque of the last
    by the same quadrature (the same equations: the model's own Python right-hand side)."""
    op = model.operating_point_si(N.to("rad/s").m, PS.to("Pa").m, PE.to("Pa").m)
    rhs_one, _ = model.system_si(op)
    period = model.period_si()
    phases = np.arange(model.modules) * (period / 2) / model.modules

    def rhs(th, P):
        out = []
        for k, p in enumerate(phases):
            out += rhs_one(th - p, P[2 * k:2 * k + 2])
        return out

    y0 = np.tile([op.P_s, op.P_e], model.modules)
    # Integrate one period beyond the one averaged, so that every module's phase-shifted period lies inside.
    kw = {} if method == "RK45" else {"rtol": rtol, "atol": 1e-9 * op.dp}
    sol = solve_ivp(rhs, (0.0, (periods + 1) * period), y0, method=method, dense_output=True, **kw)
    return _mean_torque(model, op, sol.sol, periods), sol.nfev


def main(run_map: bool = False, run_rk45: bool = False):
    model = cvm.MotorModel.from_data()
    reference = model.simulate(N, PS, PE, rtol=1e-9, periodic_tol=1e-9).mean_torque.to("N*m").m
    run = model.simulate(N, PS, PE, rtol=1e-6)
    t_ours = median_time(lambda: model.simulate(N, PS, PE, rtol=1e-6), repeat=9, number=3)
    ours = run.mean_torque.to("N*m").m

    def line(name, t, torque):
        return (f"  {name}: {t * 1e3:8.1f} ms, mean torque {Q_(torque, 'N*m').to('ft*lbf').m:.3f} ft*lbf "
                f"({abs(torque / reference - 1) * 100:.4f} % from rtol 1e-9); ratio to pmcalc {t / t_ours:6.1f}")

    print(f"periodic steady state, 3 modules, 200 rpm, 600 psi, rtol 1e-6 (pmcalc: {run.periods} period verified)")
    print(line("pmcalc (compiled Radau IIA, one module, symmetry, exact Jacobian)", t_ours, ours))
    t0 = time.perf_counter()
    base_torque, nfev = naive(model, "LSODA")
    print(line(f"naive LSODA script (6 chambers, no symmetry, no Jacobian, {nfev} evaluations)",
               time.perf_counter() - t0, base_torque))
    # The same solve, the same equations in Python, through scipy's Radau and through SmallRadau.
    for name, integrator in (("scipy's Radau on the same equations", Radau), ("SmallRadau on the same equations",
                                                                                 cvm.SmallRadau)):
        solver.INTEGRATOR = integrator
        try:
            t = median_time(lambda: model.simulate(N, PS, PE, rtol=1e-6, engine="scipy"), repeat=5, number=1)
            torque = model.simulate(N, PS, PE, rtol=1e-6, engine="scipy").mean_torque.to("N*m").m
        finally:
            solver.INTEGRATOR = cvm.SmallRadau
        print(line(name, t, torque))
    if run_rk45:  # the explicit default, for the record: no user would pick it for a stiff problem
        t0 = time.perf_counter()
        base_torque, nfev = naive(model, "RK45", periods=2)
        print(line(f"footnote: solve_ivp defaults (RK45, rtol 1e-3, {nfev} evaluations)", time.perf_counter() - t0,
                   base_torque))

    from pmcalc.report.explorers.control_volume import ControlVolumeExplorer

    ex = ControlVolumeExplorer(model)
    values = iter(np.tile([210.0, 200.0], 100))
    t_update = median_time(lambda: setattr(ex.controls["rotary_speed"], "value", next(values)), repeat=9, number=1)
    print(f"explorer: re-solve, readout and figure update {t_update * 1e3:.0f} ms (median)")
    if run_map:
        speeds, pressures = np.linspace(100, 400, 20), Q_(np.linspace(2200, 2900, 20), "psi")
        t0 = time.perf_counter()
        with ProcessPoolExecutor(max_workers=2) as pool:
            grid = cvm.operating_map(model, speeds, pressures, PE, executor=pool)
        t_map = time.perf_counter() - t0
        print(f"20 x 20 operating map on 2 new processes (rtol 1e-5, the default): {t_map:.1f} s")
        with ProcessPoolExecutor(max_workers=2) as pool:
            fine = cvm.operating_map(model, speeds, pressures, PE, executor=pool, rtol=1e-7)
        for key in ("mean_torque", "mean_supply_flow", "efficiency"):
            a, b = np.asarray(getattr(grid[key], "m", grid[key])), np.asarray(getattr(fine[key], "m", fine[key]))
            print(f"  {key}: largest relative difference from rtol 1e-7: {np.max(np.abs(a / b - 1)):.1e}")


if __name__ == "__main__":
    main("--map" in sys.argv, "--rk45" in sys.argv)
