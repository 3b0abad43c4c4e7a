"""Benchmark of the drillstring simulation with its mud line: the compiled step against the same scheme run as plain
Python over numpy arrays, and against scipy's solve_ivp of the lumped column's equations, in the same process.

    .venv/bin/python benchmarks/bench_dynamics.py [--map]

The case of issue 16: drilling with the axial motor of three modules on a 1000 m string (900 m of the report's
pipe over its 100 m of collars, 10 m elements; the mud line in 720 segments at its 1 ms step), 50 gpm, 3 klbf,
30 rpm, Sierra White granite. All start from the same drilling state (20 s after starting from rest, the bit turning
at full speed). pmcalc's compiled step (:mod:`pmcalc.dynamics.kernel` over :mod:`pmcalc.dynamics.mudline`) runs
60 s. The plain loop is the very same scheme and equations: the kernel's and the line's Python source (numba's
``py_func``), each compiled function it calls replaced by its own Python source, run by the interpreter over the
same numpy arrays for 0.1 s; it must reproduce the compiled run's record to rounding, and the ratio is per simulated
second. ``solve_ivp`` (RK45, its default method, rtol 1e-6) of the earlier lumped model's equations (the element
chain, the motor's table through scipy's ``RegularGridInterpolator``, the mud column as one compliance with the
bore's loss at the motor's flow: a method of lines of the mud line would need a step under dx / a, 1 ms, and RK45
takes thousands of evaluations a second even without it) runs 2 s; it must give the mean motor speed over those 2 s
within 0.5 % (the line changes the ripple, not the mean). ``--map`` adds a 10 x 10 stick-slip map (2-10 klbf x
10-100 rpm, 20 s each) on a 2-thread pool and on a 2-process pool.
"""

from __future__ import annotations

import math
import sys
import time
import types
from concurrent.futures import ProcessPoolExecutor, ThreadPoolExecutor
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parent))

import numpy as np  # noqa: E402
from numba.core.registry import CPUDispatcher  # noqa: E402
from scipy.integrate import solve_ivp  # noqa: E402
from scipy.interpolate import RegularGridInterpolator  # noqa: E402
from timing import median_time  # noqa: E402

from pmcalc import Q_  # noqa: E402
from pmcalc.drillstring import Drillstring  # noqa: E402
from pmcalc.drillstring import design as string_design  # noqa: E402
from pmcalc.dynamics import drill_si, kernel, motor, mudline, studies  # noqa: E402
from pmcalc.dynamics.bit import bit  # noqa: E402
from pmcalc.dynamics.simulate import mud_line, pipe_loss_coefficients  # noqa: E402

NAME = "axial motor, 3 modules"
FLOW, W, N = Q_(50, "gpm").to("m**3/s").m, Q_(3, "klbf").to("N").m, Q_(30, "rpm").to("rad/s").m
STRING = Drillstring.from_data(pipe_length=Q_(900, "m"))


def compiled(duration: float, start, ramp: float = 0.0):
    """pmcalc's run of ``duration`` seconds from ``start`` (copied: the kernel moves it on)."""
    state = None if start is None else tuple(np.array(a, copy=True) for a in start)
    return drill_si(motor(NAME), STRING, bit(), FLOW, (np.array([0.0]), np.array([W])),
                    (np.array([0.0]), np.array([N])), duration, settle=0.0, ramp=ramp, start=state)


def plain(fn, done=None):
    """The Python source of a numba function as a plain function, every compiled function it calls (through its
    module's names) replaced by its own plain one: the same scheme, run by the interpreter over numpy arrays."""
    done = {} if done is None else done
    if fn in done:
        return done[fn]
    py = fn.py_func
    names = dict(py.__globals__)
    out = types.FunctionType(py.__code__, names, py.__name__, py.__defaults__, py.__closure__)
    done[fn] = out
    for name in py.__code__.co_names:
        if isinstance(names.get(name), CPUDispatcher):
            names[name] = plain(names[name], done)
    return out


def numpy_loop(duration: float, start):
    """The kernel's scheme run as plain Python for ``duration`` seconds from ``start``: (record, stats)."""
    original = kernel.run
    kernel.run = plain(original)
    try:
        out, stats, _, _ = compiled(duration, start)
    finally:
        kernel.run = original
    return out, stats


def baseline(duration: float, start):
    """solve_ivp (RK45) of the same equations from ``start``; returns the mean motor speed (rpm)."""
    table, b = motor(NAME), bit()
    h, k, m = STRING.elements_si(10.0)
    d = string_design()
    rate = float(d["damping_rate"].value.to("1/s").m)
    c = rate * m
    c[-1] = rate * (m[-1] - STRING.bottom_inertia_si)
    beta_v = float(d["mud_bulk_modulus"].value.to("Pa").m) / (
        STRING.bore_volume_si + float(d["surface_volume"].value.to("m**3").m))
    lam, bl, mc = pipe_loss_coefficients(STRING)
    loss = lambda q: float(np.sum(np.maximum.reduce([lam * abs(q), bl * abs(q) ** 1.75, mc * abs(q) ** 1.8]))  # noqa: E731
                           ) * np.sign(q)
    grid = (table.phi, table.omega, table.dp)
    torque = RegularGridInterpolator(grid, table.torque, bounds_error=False, fill_value=None)
    flow = RegularGridInterpolator(grid, table.flow, bounds_error=False, fill_value=None)
    cut, fs, fk, _ = b.constants_si(W)
    theta0, omega0, state0 = start[:3]
    n = m.size - 1  # the free nodes 1..n

    def rhs(t, y):
        theta, omega = y[:n], y[n:2 * n]
        phi_r, w_r, p_c = y[2 * n:]
        full = np.concatenate([[theta0[0] + N * t], theta])
        w_full = np.concatenate([[N], omega])
        te = k * (full[:-1] - full[1:])
        f = -c * w_full
        f[:-1] -= te
        f[1:] += te
        point = [(phi_r - theta[-1]) % (2 * math.pi), min(max(w_r - omega[-1], 0.0), table.omega[-1]), 0.0]
        dp = p_c
        for _ in range(3):
            point[2] = min(max(dp, 0.0), table.dp[-1])
            q_m = float(flow(point)[0])
            dp = p_c - loss(q_m)
        point[2] = min(max(dp, 0.0), table.dp[-1])
        t_m = float(torque(point)[0])
        f[-1] -= t_m
        t_bit = np.sign(w_r) * (cut + fk + (fs - fk) * math.exp(-abs(w_r) / b.weakening_speed))
        return np.concatenate([omega, f[1:] / m[1:], [w_r, (t_m - t_bit) / table.rotor_inertia,
                                                      beta_v * (FLOW - q_m)]])

    y0 = np.concatenate([theta0[1:], omega0[1:], state0[:3]])
    t = np.linspace(0, duration, 1001)
    sol = solve_ivp(rhs, (0.0, duration), y0, rtol=1e-6, atol=1e-6, t_eval=t)
    return float(np.trapezoid(sol.y[2 * n + 1] - sol.y[2 * n - 1], t) / duration * 60 / (2 * math.pi)), sol.nfev


def main():
    _, _, dt, start = compiled(20.0, None, ramp=2.0)  # from rest to settled drilling (and numba's compile)
    t_fast = median_time(lambda: compiled(60.0, start), repeat=5, number=1)
    short = 0.1
    ref, _, _, _ = compiled(short, start)
    t0 = time.perf_counter()
    slow, _ = numpy_loop(short, start)
    t_numpy = time.perf_counter() - t0
    same = float(np.max(np.abs(slow - ref) / (np.abs(ref) + 1e-9 * np.max(np.abs(ref), axis=0))))
    out, stats, _, _ = compiled(2.0, start)
    t = out[:, kernel.COLUMNS.index("time")]
    rel = out[:, kernel.COLUMNS.index("bit_speed")] - out[:, kernel.COLUMNS.index("housing_speed")]
    fast_speed = float(np.trapezoid(rel, t) / t[-1] * 60 / (2 * math.pi))
    t0 = time.perf_counter()
    base_speed, nfev = baseline(2.0, start)
    t_base = time.perf_counter() - t0
    k, dt_line, _ = mudline.line_step(2e-4, [s.si.length for s in STRING.sections],
                                      mud_line(STRING).exact_speeds)
    print(f"60 s of drilling, {NAME}, 1000 m string ({STRING.elements_si(10.0)[0].size} elements, dt {dt:.3e} s), "
          f"mud line of {mud_line(STRING, dt_line).nodes - 1} segments (step {dt_line * 1e3:.3f} ms, every {k} "
          f"steps): {t_fast:.3f} s, {60 / t_fast:.0f}x faster than real time")
    print(f"the same scheme as plain Python over numpy arrays: {t_numpy:.1f} s for {short} s, "
          f"{(t_numpy / short) / (t_fast / 60):.0f}x slower per simulated second than compiled "
          f"(records agree within {same:.1e})")
    print(f"solve_ivp (RK45, rtol 1e-6) of the lumped column's equations: {t_base:.1f} s for 2 s ({nfev} evaluations), "
          f"{2 / t_base:.3f}x real time; compiled over plain, per simulated second: "
          f"{(t_base / 2) / (t_fast / 60):.0f}x")
    print(f"mean motor speed over the 2 s: compiled {fast_speed:.3f} rpm, solve_ivp {base_speed:.3f} rpm "
          f"({abs(fast_speed / base_speed - 1):.1e} apart)")
    if same > 1e-9 or abs(fast_speed / base_speed - 1) > 5e-3:
        raise SystemExit("the plain loop or solve_ivp disagrees with the compiled run")
    if "--map" in sys.argv:
        args = (NAME, Q_(np.linspace(2, 10, 10), "klbf"), Q_(np.linspace(10, 100, 10), "rpm"))
        for label, pool in (("2 threads", ThreadPoolExecutor(2)), ("2 processes", ProcessPoolExecutor(2))):
            with pool as ex:
                t0 = time.perf_counter()
                studies.stick_slip_map(*args, duration=Q_(20, "s"), executor=ex)
                print(f"stick-slip map 10 x 10 (20 s each) on {label}: {time.perf_counter() - t0:.1f} s")


if __name__ == "__main__":
    main()
