"""The compiled Radau IIA (pmcalc.numerics.radau) on textbook stiff problems with known answers, and against scipy's
Radau on the same problems at the same tolerances.

- Van der Pol at mu = 1000 (Hairer & Wanner 1996, sec. IV.1, the problem that opens the book's stiff chapters),
  y1'' - mu (1 - y1^2) y1' + y1 = 0 from (2, 0): the state at t = 3000 against a reference integrated with
  scipy's Radau and LSODA at rtol = atol = 1e-12 (which agree to 1e-9, the digits stored), and the relaxation
  oscillation's period against its asymptotic value T = (3 - 2 ln 2) mu + 3 a mu^(-1/3) + O(ln mu / mu), a = 2.3381
  the first zero of -Ai (Dorodnitsyn 1947; Strogatz, *Nonlinear Dynamics and Chaos*, 1994, sec. 7.5, gives the
  leading term): 1614.4 for mu = 1000.
- A stiff linear system y' = A y, eigenvalues -1, -1e2, -1e4 and -10 +- 100 i, A not normal: against
  scipy.linalg.expm(A t) y0 (five states: the integrator's LU path).
- Prothero-Robinson, y' = lambda (y - g(t)) + g'(t) with lambda = -1e6 and g = sin (Prothero & Robinson, Math.
  Comp. 28, 1974; Hairer & Wanner 1996, sec. IV.15): the exact solution is g from y(0) = g(0) (one state).
"""

import math

import numpy as np
import pytest
from numba import njit
from scipy.integrate import Radau, solve_ivp
from scipy.linalg import expm
from scipy.optimize import brentq

from pmcalc.numerics import radau
from pmcalc.numerics.dense import Dense
from pmcalc.numerics.radau import radau_iia

MU = 1000.0
#: y(3000) of Van der Pol, mu = 1000, y(0) = (2, 0): scipy's Radau and LSODA at rtol = atol = 1e-12 (Radau
#: -1.51060693676, 1.1783800007e-3; LSODA -1.51060693573, 1.1783800028e-3).
VDP_3000 = (-1.5106069368, 1.17838e-3)
#: The period of the relaxation oscillation (Dorodnitsyn's asymptotic series, its first two terms).
VDP_PERIOD = (3 - 2 * math.log(2)) * MU + 3 * 2.338107 * MU ** (-1 / 3)
LAMBDA = -1e6


@njit(cache=True)
def van_der_pol(t, y, args, f, J, want_jac):
    mu = args[0]
    f[0] = y[1]
    f[1] = mu * (1 - y[0] * y[0]) * y[1] - y[0]
    if want_jac:
        J[0, 0], J[0, 1] = 0.0, 1.0
        J[1, 0], J[1, 1] = -2 * mu * y[0] * y[1] - 1, mu * (1 - y[0] * y[0])


@njit(cache=True)
def linear(t, y, A, f, J, want_jac):
    n = y.shape[0]
    for i in range(n):
        s = 0.0
        for j in range(n):
            s += A[i, j] * y[j]
        f[i] = s
    if want_jac:
        J[:, :] = A


@njit(cache=True)
def prothero_robinson(t, y, args, f, J, want_jac):
    lam = args[0]
    f[0] = lam * (y[0] - math.sin(t)) + math.cos(t)
    if want_jac:
        J[0, 0] = lam


# Each system compiled with the integrator once, and cached beside this file.
@njit(cache=True)
def solve_van_der_pol(t1, y0, rtol, atol, args, max_steps):
    return radau_iia(van_der_pol, 0.0, t1, y0, rtol, atol, args, max_steps)


@njit(cache=True)
def solve_linear(t1, y0, rtol, atol, A, max_steps):
    return radau_iia(linear, 0.0, t1, y0, rtol, atol, A, max_steps)


@njit(cache=True)
def solve_prothero_robinson(t1, y0, rtol, atol, args, max_steps):
    return radau_iia(prothero_robinson, 0.0, t1, y0, rtol, atol, args, max_steps)


def python(system, args, n):
    """The compiled system as scipy's (fun, jac)."""
    f, J = np.empty(n), np.empty((n, n))

    def fun(t, y):
        system(t, np.asarray(y, dtype=float), args, f, J, False)
        return f.copy()

    def jac(t, y):
        system(t, np.asarray(y, dtype=float), args, f, J, True)
        return J.copy()

    return fun, jac


def dense(result):
    ok, n, ts, ys, Qs, _ = result
    assert ok
    return Dense(ts[:n + 1], ys[:n + 1], Qs[:n])


def stiff_matrix():
    rng = np.random.default_rng(7)
    D = np.zeros((5, 5))
    D[0, 0], D[1, 1], D[2, 2] = -1.0, -1e2, -1e4
    D[3:, 3:] = [[-10.0, 100.0], [-100.0, -10.0]]  # -10 +- 100 i
    V = np.eye(5) + 0.5 * rng.standard_normal((5, 5))
    return V @ D @ np.linalg.inv(V)


@pytest.mark.parametrize("rtol", [1e-4, 1e-6, 1e-8])
def test_van_der_pol_at_mu_1000_reaches_the_reference(rtol):
    y0, args = np.array([2.0, 0.0]), np.array([MU])
    ok, n, ts, ys, _, nfev = solve_van_der_pol(3000.0, y0, rtol, rtol, args, 100000)
    assert ok and ts[n] == 3000.0
    # measured: y1 within 0.5 rtol of the reference, y2 within 1.5 rtol (rtol 1e-4 to 1e-8)
    assert ys[n] == pytest.approx(np.array(VDP_3000), rel=10 * rtol)
    fun, jac = python(van_der_pol, args, 2)
    ref = solve_ivp(fun, (0.0, 3000.0), y0, method=Radau, jac=jac, rtol=rtol, atol=rtol)
    assert ys[n] == pytest.approx(ref.y[:, -1], rel=rtol)  # measured: 4e-6 rtol or closer
    assert abs(n - (len(ref.t) - 1)) <= 0.1 * len(ref.t)  # the same method: as many steps, within 10 %


def test_van_der_pol_has_the_relaxation_period():
    sol = dense(solve_van_der_pol(3000.0, np.array([2.0, 0.0]), 1e-8, 1e-8, np.array([MU]), 100000))
    t = np.linspace(0.0, 3000.0, 300001)
    y1 = sol(t)[0]
    down = [brentq(lambda s: sol(s)[0], t[i], t[i + 1]) for i in np.flatnonzero((y1[:-1] > 0) & (y1[1:] <= 0))]
    up = [brentq(lambda s: sol(s)[0], t[i], t[i + 1]) for i in np.flatnonzero((y1[:-1] < 0) & (y1[1:] >= 0))]
    assert len(down) == 2 and len(up) == 1
    assert down[1] - down[0] == pytest.approx(VDP_PERIOD, rel=1e-3)  # the series' next term: ~ln(mu)/mu
    assert up[0] - down[0] == pytest.approx(VDP_PERIOD / 2, rel=1e-3)  # the cycle's halves are symmetric


@pytest.mark.parametrize("rtol", [1e-5, 1e-7, 1e-9])
def test_a_stiff_linear_system_is_the_matrix_exponential(rtol):
    A, y0 = stiff_matrix(), np.array([1.0, -2.0, 0.5, 1.0, 3.0])
    atol = 1e-3 * rtol
    sol = dense(solve_linear(2.0, y0, rtol, atol, A, 100000))
    for t in (0.01, 0.3, 1.0, 2.0):
        exact = expm(A * t) @ y0
        assert np.abs(sol(t) - exact).max() <= 2 * rtol * np.abs(exact).max(), t  # measured: 0.15 rtol at most
    fun, jac = python(linear, A, 5)
    ref = solve_ivp(fun, (0.0, 2.0), y0, method=Radau, jac=jac, rtol=rtol, atol=atol)
    assert np.abs(sol(2.0) - ref.y[:, -1]).max() <= rtol * np.abs(ref.y[:, -1]).max()  # measured: 1e-4 rtol
    assert abs(len(sol.ts) - len(ref.t)) <= 0.1 * len(ref.t)


@pytest.mark.parametrize("rtol", [1e-4, 1e-6, 1e-8])
def test_prothero_robinson_follows_its_exact_solution(rtol):
    y0, args = np.array([0.0]), np.array([LAMBDA])
    ok, n, ts, ys, Qs, _ = solve_prothero_robinson(10.0, y0, rtol, rtol, args, 100000)
    assert ok and ts[n] == 10.0
    assert np.abs(ys[:n + 1, 0] - np.sin(ts[:n + 1])).max() <= 2 * rtol  # at every step; measured: 1.2 rtol at most
    fun, jac = python(prothero_robinson, args, 1)
    ref = solve_ivp(fun, (0.0, 10.0), y0, method=Radau, jac=jac, rtol=rtol, atol=rtol, dense_output=True)
    assert abs(ys[n, 0] - ref.y[0, -1]) <= 1e-3 * rtol  # measured: 4e-9 rtol or closer
    # Between the steps (6 to 14 of them over 10 s) the collocation polynomial is no approximation of sin to the
    # tolerance (the error is controlled at the steps' ends), but it is scipy's: the same dense output to a small
    # fraction of the tolerance (measured: 5e-3 rtol; the stages converge to the Newton tolerance, not to rounding).
    t = np.linspace(0.0, 10.0, 1001)
    assert Dense(ts[:n + 1], ys[:n + 1], Qs[:n])(t)[0] == pytest.approx(ref.sol(t)[0], abs=0.1 * rtol)
    assert abs(n - (len(ref.t) - 1)) <= 0.1 * len(ref.t) + 2


def test_a_step_budget_too_small_is_a_failure():
    ok, n, ts, _, _, _ = solve_van_der_pol(3000.0, np.array([2.0, 0.0]), 1e-6, 1e-6, np.array([MU]), 50)
    assert not ok and n == 50 and ts[n] < 3000.0


def test_the_lu_solves_real_and_complex_systems():
    rng = np.random.default_rng(1)
    for dtype in (float, complex):
        A = rng.standard_normal((6, 6)) + (1j * rng.standard_normal((6, 6)) if dtype is complex else 0)
        b = rng.standard_normal(6).astype(dtype)
        LU, piv, x = A.astype(dtype), np.empty(6, dtype=np.int64), np.empty(6, dtype=dtype)
        assert radau.lu_factor(LU, piv)
        radau.lu_solve(LU, piv, b, x)
        assert x == pytest.approx(np.linalg.solve(A, b), rel=1e-12, abs=1e-12)
    assert not radau.lu_factor(np.zeros((3, 3)), np.empty(3, dtype=np.int64))  # singular: refused
