"""Benchmark of the control-volume solver against a plain scipy baseline in the same process.

    .venv/bin/python benchmarks/bench_control_volume.py [--map] [--no-baseline]

The periodic steady state of the three-module motor at 200 rpm and 600 psi: pmcalc's solve
(one module, Radau with the exact sympy Jacobian and scalar right-hand sides, rtol 1e-6, the
modules phase-shifted copies) against the baseline: the same equations for all six chambers
integrated by ``scipy.integrate.solve_ivp`` with its default settings (RK45, rtol 1e-3) and
no Jacobian, over as many periods, its mean torque by the same quadrature. Prints both times,
their ratio and both mean torques (``--no-baseline`` skips it: it takes several minutes). Also
pmcalc's integrator (:class:`pmcalc.control_volume.SmallRadau`) against scipy's ``Radau`` on the
same solve, and the explorer's re-solve (``benchmarks/bench_explorers.py`` has its redraw). With
``--map``: a 20 x 20 operating map (100-400 rpm, 200-900 psi) on a new 2-process pool at the map's
default tolerance, timed, and its means against the same map at rtol 1e-7.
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


def baseline(model: cvm.MotorModel, periods: int):
    """All chambers of all modules as one system, scipy's defaults, no Jacobian; the mean torque by quadrature."""
    op = model.operating_point_si(N.to("rad/s").m, PS.to("Pa").m, PE.to("Pa").m)
    period = model.period_si()
    phases = np.arange(model.modules) * (period / 2) / model.modules

    def rhs(th, P):
        return np.concatenate([model.rhs_si(th - p, P[2 * k:2 * k + 2], op) for k, p in enumerate(phases)])

    y0 = np.tile([op.P_s, op.P_e], model.modules)
    # Integrate one period beyond the one averaged, so that every module's phase-shifted period lies inside.
    sol = solve_ivp(rhs, (0.0, (periods + 1) * period), y0, dense_output=True)
    x, w = np.polynomial.legendre.leggauss(8)
    edges = np.linspace((periods - 1) * period, periods * period, 241)
    th = np.concatenate([0.5 * (b - a) * x + 0.5 * (a + b) for a, b in zip(edges[:-1], edges[1:], strict=True)])
    wts = np.concatenate([0.5 * (b - a) * w for a, b in zip(edges[:-1], edges[1:], strict=True)]) / period
    total = 0.0
    for k, p in enumerate(phases):
        class One:  # the module's chambers as a dense solution in its own angle
            @staticmethod
            def sol(t, k=k, p=p):
                return sol.sol(np.asarray(t) + p)[2 * k:2 * k + 2]
        terms = cvm.instantaneous_si(model, op, One, np.mod(th - p, period))  # the same integrand
        total += float(np.sum(wts * terms["torque"]))
    return total, sol.nfev


def main(run_map: bool = False, run_baseline: bool = True):
    model = cvm.MotorModel.from_data()
    run = model.simulate(N, PS, PE, rtol=1e-6)
    t_ours = median_time(lambda: model.simulate(N, PS, PE, rtol=1e-6), repeat=5, number=1)
    ours = run.mean_torque.to("N*m").m
    print(f"periodic steady state, 3 modules, 200 rpm, 600 psi (pmcalc: {run.periods} period verified)")
    print(f"  pmcalc (Radau, exact Jacobian, rtol 1e-6): {t_ours:.3f} s, mean torque "
          f"{Q_(ours, 'N*m').to('ft*lbf').m:.3f} ft*lbf")
    if run_baseline:
        t0 = time.perf_counter()
        base_torque, nfev = baseline(model, periods=2)  # the first period settles the start-up transient
        t_base = time.perf_counter() - t0
        print(f"  baseline (solve_ivp defaults, 6 chambers, no Jacobian, {nfev} evaluations): {t_base:.3f} s, mean "
              f"torque {Q_(base_torque, 'N*m').to('ft*lbf').m:.3f} ft*lbf")
        print(f"  ratio baseline / pmcalc: {t_base / t_ours:.1f}; mean torques differ by "
              f"{100 * abs(base_torque - ours) / ours:.3f} %")

    # The same solve with scipy's Radau: what the 2 x 2 linear algebra of SmallRadau saves.
    solver.INTEGRATOR = Radau
    try:
        t_scipy = median_time(lambda: model.simulate(N, PS, PE, rtol=1e-6), repeat=5, number=1)
        other = model.simulate(N, PS, PE, rtol=1e-6).mean_torque.to("N*m").m
    finally:
        solver.INTEGRATOR = cvm.SmallRadau
    print(f"  the same solve with scipy's Radau: {t_scipy:.3f} s; ratio {t_scipy / t_ours:.2f}; mean torques "
          f"differ by {abs(other - ours) / ours:.1e}")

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
    main("--map" in sys.argv, "--no-baseline" not in sys.argv)
