"""The compiled path: the generated kernels are sympy's equations (their numbers, at random points), the
compiled right-hand side is the Python one, the compiled solve is the scipy solve, and the scipy engine loads no
compiled integrator. (The integrator itself, :mod:`pmcalc.numerics.radau`, is tested on stiff problems with known
answers in tests/numerics.)"""

import inspect
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import sympy as sp
from scipy.integrate import Radau, solve_ivp

from pmcalc import Q_
from pmcalc.control_volume import MotorModel, codegen, compiled, kernels
from pmcalc.numerics.dense import Dense

N, PS, PE = Q_(200, "rpm"), Q_(2600, "psi"), Q_(2000, "psi")
MODELS = {"design": {}, "hot": {"temperature": Q_(300, "degC")}, "cycloidal, underlap": {
    "law": "cycloidal", "valve_overlap": Q_(-15, "deg")}, "laminar, eccentric": {"gap_law": "laminar",
                                                                                 "eccentricity": 0.5},
          "polynomial, no clearance": {"law": "polynomial345", "clearance": Q_(0, "in")}}


#: Where each kernel argument is drawn from (SI; a seeded grid): the cam, the orifice, the chamber fluid, eq. (24),
#: the chambers' state and inputs, the laws' values and slopes.
RANGES = {"S": (0.01, 0.05), "m": (1.0, 4.0), "theta": (0.0, 0.8), "k": (1e-5, 1e-3), "dp": (-2e7, 2e7),
          "p_cr": (1e3, 1e5), "P": (1e5, 3e7), "K_0": (1.5e9, 2.5e9), "K_1": (4.0, 8.0), "P_e": (1e6, 2e7),
          "p_v": (1e3, 5e4), "x_g0": (1e-4, 1e-2), "n_g": (1.0, 1.4), "K_c": (1e10, 1e11), "beta_f": (1e9, 2e9),
          "V": (1e-5, 1e-3), "Q": (-1e-2, 1e-2), "omega": (10.0, 50.0), "dV_dtheta": (-1e-4, 1e-4),
          "P_A": (1e5, 3e7), "P_B": (1e5, 3e7), "z": (0.0, 0.03), "v": (-0.02, 0.02), "rise": (0.0, 1e-4),
          "ret": (0.0, 1e-4), "V0": (1e-5, 1e-4), "A": (1e-3, 1e-2), "P_s": (1e6, 3e7), "drag": (-1e-3, 1e-3),
          "q_": (-1e-2, 1e-2), "b_": (1e9, 2e9), "dq_": (1e-12, 1e-8), "db_": (1.0, 10.0)}


def _draw(rng, name):
    """A value of the argument ``name`` (the laws' values and slopes by their prefix: q_sA, dq_sA, b_A, db_A)."""
    key = name if name in RANGES else name[:name.index("_") + 1]
    return rng.uniform(*RANGES[key])


def test_the_tool_that_prints_the_kernels_exists():
    assert (Path(__file__).resolve().parents[1] / codegen.TOOL).is_file()
    assert codegen.TOOL in kernels.__doc__


@pytest.mark.parametrize("spec", codegen.kernel_specs(), ids=lambda spec: spec[0])
def test_the_printed_kernels_are_the_numbers_of_sympys_equations(spec):
    # Each kernel of kernels.py, compiled, against its sympy expression lambdified now (no cse: another
    # evaluation order), at 200 points of a seeded grid: 1e-12 relative, so the compiled path cannot drift.
    name, args, expr, _ = spec
    again = f"kernels.py differs from sympy's equations: regenerate with {codegen.TOOL}"
    printed = getattr(kernels, name, None)
    assert printed is not None, again
    assert list(inspect.signature(printed.py_func).parameters) == [a.name for a in args], again
    fresh = sp.lambdify(args, expr, "math")
    rng = np.random.default_rng(24)
    for _ in range(200):
        x = [_draw(rng, a.name) for a in args]
        assert np.atleast_1d(printed(*x)) == pytest.approx(np.atleast_1d(fresh(*x)), rel=1e-12, abs=1e-300), again
    assert set(n for n, f in vars(kernels).items() if hasattr(f, "py_func")) == {s[0] for s in codegen.kernel_specs()}


@pytest.mark.parametrize("name", MODELS)
def test_the_compiled_rhs_and_jacobian_are_the_python_ones(name):
    m = MotorModel.from_data(**MODELS[name])
    op = m.operating_point_si(N.to("rad/s").m, PS.to("Pa").m, PE.to("Pa").m)
    p, tabs = m.compiled_si(op)
    rhs, jac = m.system_si(op)
    f, J = np.empty(2), np.empty((2, 2))
    rng = np.random.default_rng(3)
    for _ in range(300):
        th = rng.uniform(-1.0, 7.0)
        P = rng.uniform(1e3, 2.5e7, 2)
        compiled.rhs_jac(th, P, (p, *tabs), f, J, True)
        assert f == pytest.approx(np.array(rhs(th, P)), rel=1e-12, abs=1e-300)
        assert J == pytest.approx(np.array(jac(th, P)), rel=1e-12, abs=1e-12 * np.abs(J).max())


@pytest.mark.parametrize("name", MODELS)
def test_the_compiled_solve_is_the_scipy_solve(name):
    m = MotorModel.from_data(**MODELS[name])
    # an underlap cavitates (it says so: its run's laws do not all hold); both engines solve it alike
    a = m.simulate(N, PS, PE, rtol=1e-7, periodic_tol=1e-8, warn=False)
    b = m.simulate(N, PS, PE, rtol=1e-7, periodic_tol=1e-8, engine="scipy", warn=False)
    assert a.laws == b.laws
    assert a.mean_torque.m == pytest.approx(b.mean_torque.m, rel=1e-6)
    assert a.mean_supply_flow.m == pytest.approx(b.mean_supply_flow.m, rel=1e-6)
    assert np.asarray(a.start_state_si) == pytest.approx(np.asarray(b.start_state_si), rel=1e-6)


def test_the_compiled_radau_takes_scipys_steps():
    # The design's half-period from the same start: the same accepted steps as scipy's Radau (a port of the
    # method, not another one) until rounding differences (1e-10 after 40 steps: the 2 x 2 inverse against
    # scipy's LU) move a step-size decision; the same number of steps within 5 %, the same end state. On the
    # motor's own system, whose ports switch within a step: the textbook problems have no such events.
    m = MotorModel.from_data()
    op = m.operating_point_si(N.to("rad/s").m, PS.to("Pa").m, PE.to("Pa").m)
    p, tabs = m.compiled_si(op)
    rhs, jac = m.system_si(op)
    beta, y0, atol = m.period_si() / 2, np.array([PS.to("Pa").m, PE.to("Pa").m]), 1e-9 * op.dp
    ok, n, ts, ys, _, _ = compiled.integrator()(0.0, beta, y0, 1e-6, atol, p, tabs, 20000)
    ref = solve_ivp(rhs, (0.0, beta), y0, method=Radau, jac=jac, rtol=1e-6, atol=atol)
    assert ok and abs(n - (len(ref.t) - 1)) <= 0.05 * len(ref.t)
    assert ts[:40] == pytest.approx(ref.t[:40], rel=1e-8, abs=1e-12)
    assert ys[n] == pytest.approx(ref.y[:, -1], rel=2e-6)


def test_the_dense_output_interpolates_the_steps():
    m = MotorModel.from_data()
    op = m.operating_point_si(N.to("rad/s").m, PS.to("Pa").m, PE.to("Pa").m)
    p, tabs = m.compiled_si(op)
    beta, y0 = m.period_si() / 2, np.array([PS.to("Pa").m, PE.to("Pa").m])
    ok, n, ts, ys, Qs, _ = compiled.integrator()(0.0, beta, y0, 1e-8, 1e-9 * op.dp, p, tabs, 20000)
    dense = Dense(ts[:n + 1], ys[:n + 1], Qs[:n])
    assert dense(ts[:n + 1]) == pytest.approx(ys[:n + 1].T, rel=1e-12)  # each step's ends
    rhs, jac = m.system_si(op)
    th = np.linspace(0.0, beta, 37)
    ref = solve_ivp(rhs, (0.0, beta), y0, method=Radau, jac=jac, rtol=1e-10, atol=1e-3, dense_output=True)
    assert dense(th) == pytest.approx(ref.sol(th), rel=1e-6)


def test_the_fluid_integrals_compiled_and_in_numpy_agree():
    m = MotorModel.from_data(temperature=Q_(300, "degC"))
    op = m.operating_point_si(N.to("rad/s").m, PS.to("Pa").m, PE.to("Pa").m)
    P = np.concatenate([np.geomspace(op.fluid.p_v * 1.0001, 3e7, 50), [op.P_e]])
    G, H = op.fluid.integrals(P)
    G2, H2 = op.fluid.integrals_numpy(P)
    assert G == pytest.approx(G2, rel=1e-12, abs=1e-18) and H == pytest.approx(H2, rel=1e-12, abs=1e-12)
    assert G[-1] == 0 and H[-1] == 0


def test_bad_engine_is_refused():
    with pytest.raises(ValueError, match="engine = 'fast' is not one of"):
        MotorModel.from_data().simulate(N, PS, PE, engine="fast")


def test_the_scipy_engine_loads_no_compiled_integrator():
    # The scipy engine reads the compiled module's kernels (the ports' windows, the gaps, the fluid's integrals:
    # one definition for both engines, so numba is imported), but never the integrator; the compiled engine does.
    code = ("import sys\nfrom pmcalc import Q_\nfrom pmcalc.control_volume import MotorModel\n"
            "MotorModel.from_data().simulate(Q_(200, 'rpm'), Q_(2600, 'psi'), Q_(2000, 'psi'), engine={!r})\n"
            "print('pmcalc.numerics.radau' in sys.modules, 'pmcalc.numerics.dense' in sys.modules)")
    for engine, loaded in (("scipy", "False False"), ("compiled", "True True")):
        out = subprocess.run([sys.executable, "-c", code.format(engine)], capture_output=True, text=True, check=True)
        assert out.stdout.strip() == loaded, (engine, out.stdout, out.stderr)
