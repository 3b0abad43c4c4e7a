# This module ports scipy's Radau IIA integrator (scipy/integrate/_ivp/radau.py, with select_initial_step from
# scipy/integrate/_ivp/common.py) to numba. scipy's licence applies to the ported algorithm and constants:
#
# Copyright (c) 2001-2002 Enthought, Inc. 2003-2024, SciPy Developers.
# All rights reserved.
#
# Redistribution and use in source and binary forms, with or without
# modification, are permitted provided that the following conditions
# are met:
#
# 1. Redistributions of source code must retain the above copyright
#    notice, this list of conditions and the following disclaimer.
#
# 2. Redistributions in binary form must reproduce the above
#    copyright notice, this list of conditions and the following
#    disclaimer in the documentation and/or other materials provided
#    with the distribution.
#
# 3. Neither the name of the copyright holder nor the names of its
#    contributors may be used to endorse or promote products derived
#    from this software without specific prior written permission.
#
# THIS SOFTWARE IS PROVIDED BY THE COPYRIGHT HOLDERS AND CONTRIBUTORS
# "AS IS" AND ANY EXPRESS OR IMPLIED WARRANTIES, INCLUDING, BUT NOT
# LIMITED TO, THE IMPLIED WARRANTIES OF MERCHANTABILITY AND FITNESS FOR
# A PARTICULAR PURPOSE ARE DISCLAIMED. IN NO EVENT SHALL THE COPYRIGHT
# OWNER OR CONTRIBUTORS BE LIABLE FOR ANY DIRECT, INDIRECT, INCIDENTAL,
# SPECIAL, EXEMPLARY, OR CONSEQUENTIAL DAMAGES (INCLUDING, BUT NOT
# LIMITED TO, PROCUREMENT OF SUBSTITUTE GOODS OR SERVICES; LOSS OF USE,
# DATA, OR PROFITS; OR BUSINESS INTERRUPTION) HOWEVER CAUSED AND ON ANY
# THEORY OF LIABILITY, WHETHER IN CONTRACT, STRICT LIABILITY, OR TORT
# (INCLUDING NEGLIGENCE OR OTHERWISE) ARISING IN ANY WAY OUT OF THE USE
# OF THIS SOFTWARE, EVEN IF ADVISED OF THE POSSIBILITY OF SUCH DAMAGE.
"""Radau IIA of order 5 in numba, for any system passed to it: scipy's ``Radau``, ported.

The method is the three-stage collocation method of Hairer & Wanner, *Solving Ordinary Differential Equations II*
(2nd ed., 1996), sec. IV.8, as scipy implements it (``scipy.integrate.Radau``): the simplified Newton iteration on
the transformed system (one real and one complex linear system per iteration), its convergence-rate test, the
embedded error estimate (with the improved estimate after a rejected step), Gustafsson's predictive step-size rule,
the reuse of the Jacobian and of its factorisations, the first step of scipy's ``select_initial_step`` and the
cubic dense output of each step. The constants are scipy's; so are the decisions, step for step, to rounding.

:func:`radau_iia` takes the right-hand side as its first argument, a numba-compiled function
``system(t, y, args, f, J, want_jac)`` that writes dy/dt at (t, y) into ``f`` (n,) and, when ``want_jac``, the
Jacobian d(dy/dt)/dy into ``J`` (n, n); ``args`` is passed through untouched (a tuple of arrays, say). It is
inlined into the compiled function that calls it (numba's ``inline="always"``), so a caller

    @njit(cache=True)
    def integrate(t0, t1, y0, rtol, atol, args, max_steps):
        return radau_iia(my_system, t0, t1, y0, rtol, atol, args, max_steps)

is one compiled function, its right-hand side called directly, and numba caches it beside the caller's module
(a dispatcher passed to a compiled function that is not inlined cannot be cached; the cache follows the caller's
file, not this one). Called from Python, it compiles for each system in each process. Let the system unpack
``args`` itself rather than through an inlined wrapper: a tuple of arrays unpacked inside the integrator's loop
costs a small system some 10 % (the reference counts of its arrays, at every call).

The linear systems: for two states on the explicit 2 x 2 inverse (the same solutions to rounding; the LU's
pivoting costs more than the algebra at this size), otherwise, and whenever the 2 x 2 matrix is singular, by LU
decomposition with partial pivoting, as scipy's ``lu_factor``. A singular or non-finite iteration matrix, like a
non-converging Newton iteration, halves the step. Integrates forward (t1 > t0), rtol and atol scalars, atol > 0.
This module knows nothing of what it integrates.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

S6 = 6**0.5
#: The collocation nodes (Hairer & Wanner, Table IV.5.6; scipy's C).
C = np.array([(4 - S6) / 10, (4 + S6) / 10, 1.0])
#: The error estimate's weights (scipy's E: eq. IV.8.20 divided by gamma_0).
E = np.array([-13 - 7 * S6, -13 + 7 * S6, -1.0]) / 3
#: The eigenvalues of the inverse of the method's matrix A: one real, a complex pair (scipy's MU_REAL, MU_COMPLEX).
MU_REAL = 3 + 3 ** (2 / 3) - 3 ** (1 / 3)
MU_COMPLEX = (3 + 0.5 * (3 ** (1 / 3) - 3 ** (2 / 3))) - 0.5j * (3 ** (5 / 6) + 3 ** (7 / 6))
#: The transformation to the eigenbasis, A^-1 = T diag(MU) T^-1 (scipy's T, TI, TI_REAL, TI_COMPLEX).
T = np.array([[0.09443876248897524, -0.14125529502095421, 0.03002919410514742],
              [0.25021312296533332, 0.20412935229379994, -0.38294211275726192],
              [1, 1, 0]])
TI = np.array([[4.17871859155190428, 0.32768282076106237, 0.52337644549944951],
               [-4.17871859155190428, -0.32768282076106237, 0.47662355450055044],
               [0.50287263494578682, -2.57192694985560522, 0.59603920482822492]])
TI_REAL = TI[0].copy()
TI_COMPLEX = TI[1] + 1j * TI[2]
#: The dense output's coefficients (scipy's P): y(t_old + x h) = y_old + (Z^T P) [x, x^2, x^3].
P_DENSE = np.array([[13 / 3 + 7 * S6 / 3, -23 / 3 - 22 * S6 / 3, 10 / 3 + 5 * S6],
                    [13 / 3 - 7 * S6 / 3, -23 / 3 + 22 * S6 / 3, 10 / 3 - 5 * S6],
                    [1 / 3, -8 / 3, 10 / 3]])
NEWTON_MAXITER = 6
MIN_FACTOR, MAX_FACTOR = 0.2, 10.0
EPS = np.finfo(float).eps


@njit(cache=True)
def rms(x):
    """scipy's ``norm``: the root mean square of ``x``."""
    s = 0.0
    for i in range(x.shape[0]):
        s += x[i] * x[i]
    return math.sqrt(s / x.shape[0])


@njit(cache=True)
def predict_factor(h_abs, h_abs_old, err, err_old):
    """scipy's ``predict_factor``: the step-size factor of the predictive (Gustafsson) controller, before safety;
    ``h_abs_old`` or ``err_old`` negative for none (the first step, or after a step at its lower limit)."""
    if err_old < 0 or h_abs_old < 0 or err == 0:
        multiplier = 1.0
    else:
        multiplier = h_abs / h_abs_old * (err_old / err) ** 0.25
    if err == 0:
        return np.inf
    return min(1.0, multiplier) * err**-0.25


@njit(cache=True)
def lu_factor(A, piv):
    """LU decomposition with partial pivoting of the square ``A`` in place (real or complex; L unit lower, U upper,
    the row swaps in ``piv``), as LAPACK's getrf. False when a pivot is zero or not finite (singular)."""
    n = A.shape[0]
    for k in range(n):
        p, big = k, abs(A[k, k])
        for i in range(k + 1, n):
            if abs(A[i, k]) > big:
                p, big = i, abs(A[i, k])
        piv[k] = p
        if big == 0 or not math.isfinite(big):
            return False
        if p != k:
            for j in range(n):
                A[k, j], A[p, j] = A[p, j], A[k, j]
        for i in range(k + 1, n):
            A[i, k] /= A[k, k]
            for j in range(k + 1, n):
                A[i, j] -= A[i, k] * A[k, j]
    return True


@njit(cache=True)
def lu_solve(LU, piv, b, x):
    """The solution of A x = b into ``x`` from :func:`lu_factor`'s ``LU`` and ``piv``."""
    n = LU.shape[0]
    for i in range(n):
        x[i] = b[i]
    for k in range(n):
        p = piv[k]
        if p != k:
            x[k], x[p] = x[p], x[k]
    for i in range(n):
        for j in range(i):
            x[i] -= LU[i, j] * x[j]
    for i in range(n - 1, -1, -1):
        for j in range(i + 1, n):
            x[i] -= LU[i, j] * x[j]
        x[i] /= LU[i, i]


@njit(cache=True)
def factor(inv, LU, piv, J, mu):
    """The iteration matrix mu I - J, factorised: for two states its explicit inverse into ``inv`` (returns 1),
    otherwise (or when that 2 x 2 matrix is singular) its LU into ``LU``, ``piv`` (returns 2); 0 when singular."""
    n = J.shape[0]
    if n == 2:
        a, b, c, d = mu - J[0, 0], -J[0, 1] + 0 * mu, -J[1, 0] + 0 * mu, mu - J[1, 1]
        det = a * d - b * c
        if det != 0 and math.isfinite(abs(det)):
            inv[0, 0], inv[0, 1], inv[1, 0], inv[1, 1] = d / det, -b / det, -c / det, a / det
            return 1
    for i in range(n):
        for j in range(n):
            LU[i, j] = -J[i, j]
        LU[i, i] += mu
    return 2 if lu_factor(LU, piv) else 0


@njit(cache=True)
def solve(kind, inv, LU, piv, b, x):
    """The solution of (mu I - J) x = b into ``x`` from :func:`factor`'s result ``kind``."""
    if kind == 1:
        x[0] = inv[0, 0] * b[0] + inv[0, 1] * b[1]
        x[1] = inv[1, 0] * b[0] + inv[1, 1] * b[1]
    else:
        lu_solve(LU, piv, b, x)


@njit(inline="always")
def radau_iia(system, t0, t1, y0, rtol, atol, args, max_steps):
    """Radau IIA (order 5) from t0 to t1 > t0 from the state ``y0`` (n,), each step's local error held to
    ``rtol`` |y| + ``atol`` (scipy's ``Radau``; Hairer & Wanner 1996, sec. IV.8). ``system(t, y, args, f, J,
    want_jac)`` writes the right-hand side into ``f`` and, when ``want_jac``, its Jacobian into ``J``.

    Returns (ok, n, ts, ys, Qs, nfev): whether t1 was reached within ``max_steps`` steps without the step size
    falling below its limit, the number n of steps taken, their boundaries ts[:n + 1] and the states ys[:n + 1]
    there, each step's dense-output coefficients Qs[:n] (y(ts[i] + x h_i) = ys[i] + Qs[i] [x, x^2, x^3], h_i =
    ts[i + 1] - ts[i]: :class:`.dense.Dense`) and the number of right-hand-side evaluations.
    """
    n_y = y0.shape[0]
    ts = np.empty(max_steps + 1)
    ys = np.empty((max_steps + 1, n_y))
    Qs = np.empty((max_steps, n_y, 3))
    f = np.empty(n_y)  # the work arrays of the right-hand side
    Jw = np.empty((n_y, n_y))
    yw = np.empty(n_y)
    y = np.empty(n_y)  # the state, its right-hand side and the Jacobian held
    fy = np.empty(n_y)
    J = np.empty((n_y, n_y))
    y_new = np.empty(n_y)
    sc = np.empty(n_y)
    fz = np.empty((3, n_y))
    Z = np.zeros((3, n_y))
    Z0 = np.zeros((3, n_y))
    W = np.empty((3, n_y))
    fr = np.empty(n_y)
    dr = np.empty(n_y)
    fc = np.empty(n_y, dtype=np.complex128)
    dc = np.empty(n_y, dtype=np.complex128)
    ze = np.empty(n_y)
    ee = np.empty(n_y)
    er = np.empty(n_y)
    # the factorisations of the real and the complex iteration matrix
    inv_r, lu_r = np.empty((2, 2)), np.empty((n_y, n_y))
    inv_c, lu_c = np.empty((2, 2), dtype=np.complex128), np.empty((n_y, n_y), dtype=np.complex128)
    piv_r, piv_c = np.empty(n_y, dtype=np.int64), np.empty(n_y, dtype=np.int64)
    kind_r = kind_c = 0
    nfev = 0
    t = t0
    for j in range(n_y):
        y[j] = y0[j]
    system(t, y, args, f, Jw, True)
    nfev += 1
    for j in range(n_y):
        fy[j] = f[j]
        for i in range(n_y):
            J[j, i] = Jw[j, i]
    # the first step: scipy's select_initial_step (the error's order 3)
    for j in range(n_y):
        sc[j] = atol + abs(y[j]) * rtol
        yw[j] = y[j] / sc[j]
    d0 = rms(yw)
    for j in range(n_y):
        yw[j] = fy[j] / sc[j]
    d1 = rms(yw)
    h0 = 1e-6 if (d0 < 1e-5 or d1 < 1e-5) else 0.01 * d0 / d1
    length = abs(t1 - t0)
    h0 = min(h0, length)
    for j in range(n_y):
        yw[j] = y[j] + h0 * fy[j]
    system(t + h0, yw, args, f, Jw, False)
    nfev += 1
    for j in range(n_y):
        yw[j] = (f[j] - fy[j]) / sc[j]
    d2 = rms(yw) / h0
    if d1 <= 1e-15 and d2 <= 1e-15:
        h1 = max(1e-6, h0 * 1e-3)
    else:
        h1 = (0.01 / max(d1, d2)) ** 0.25
    H = min(100 * h0, h1, length)  # scipy's self.h_abs, self.h_abs_old, self.error_norm_old
    H_old, E_old = -1.0, -1.0
    newton_tol = max(10 * EPS / rtol, min(0.03, rtol**0.5))
    current_jac = True
    have_lu = False
    have_sol = False
    Q_prev = np.zeros((n_y, 3))
    y_prev = np.zeros(n_y)
    t_prev, h_prev = 0.0, 1.0
    n = 0
    ts[0] = t
    for j in range(n_y):
        ys[0, j] = y[j]
    while t < t1:
        if n >= max_steps:
            return False, n, ts, ys, Qs, nfev
        min_step = 10 * abs(np.nextafter(t, np.inf) - t)
        h_abs, h_abs_old, err_old = H, H_old, E_old
        if h_abs < min_step:
            h_abs, h_abs_old, err_old = min_step, -1.0, -1.0
        rejected = False
        accepted = False
        n_iter, rate = 0, 0.0
        err = 0.0
        h = h_abs
        t_new = t
        safety = 0.9
        while not accepted:
            if h_abs < min_step:
                return False, n, ts, ys, Qs, nfev
            h = h_abs
            t_new = t + h
            if t_new > t1:
                t_new = t1
            h = t_new - t
            h_abs = abs(h)
            # the starting guess: the last step's collocation polynomial, extrapolated
            for i in range(3):
                if have_sol:
                    x = (t + h * C[i] - t_prev) / h_prev
                    for j in range(n_y):
                        Z0[i, j] = (y_prev[j] + Q_prev[j, 0] * x + Q_prev[j, 1] * x * x + Q_prev[j, 2] * x**3
                                    - y[j])
                else:
                    for j in range(n_y):
                        Z0[i, j] = 0.0
            for j in range(n_y):
                sc[j] = atol + abs(y[j]) * rtol
            converged = False
            while not converged:
                if not have_lu:
                    kind_r = factor(inv_r, lu_r, piv_r, J, MU_REAL / h)
                    kind_c = factor(inv_c, lu_c, piv_c, J, MU_COMPLEX / h)
                    have_lu = True
                if kind_r == 0 or kind_c == 0:  # a singular iteration matrix: as a Newton iteration that failed
                    break
                # the collocation system (scipy's solve_collocation_system), from the guess Z0
                Z[:, :] = Z0
                for r in range(3):
                    for j in range(n_y):
                        W[r, j] = TI[r, 0] * Z[0, j] + TI[r, 1] * Z[1, j] + TI[r, 2] * Z[2, j]
                M_real, M_complex = MU_REAL / h, MU_COMPLEX / h
                norm_old = -1.0
                rate = -1.0
                converged = False
                k_it = 0
                for k_it in range(NEWTON_MAXITER):
                    finite = True
                    for i in range(3):
                        for j in range(n_y):
                            yw[j] = y[j] + Z[i, j]
                        system(t + h * C[i], yw, args, f, Jw, False)
                        nfev += 1
                        for j in range(n_y):
                            fz[i, j] = f[j]
                            if not math.isfinite(f[j]):
                                finite = False
                    if not finite:
                        break
                    for j in range(n_y):
                        fr[j] = TI_REAL[0] * fz[0, j] + TI_REAL[1] * fz[1, j] + TI_REAL[2] * fz[2, j] - M_real * W[0, j]
                        fc[j] = (TI_COMPLEX[0] * fz[0, j] + TI_COMPLEX[1] * fz[1, j] + TI_COMPLEX[2] * fz[2, j]
                                 - M_complex * (W[1, j] + 1j * W[2, j]))
                    solve(kind_r, inv_r, lu_r, piv_r, fr, dr)
                    solve(kind_c, inv_c, lu_c, piv_c, fc, dc)
                    dW = 0.0  # scipy's norm of the stacked real and complex corrections
                    for j in range(n_y):
                        dW += (dr[j] / sc[j]) ** 2
                    for j in range(n_y):
                        dW += (dc[j].real / sc[j]) ** 2
                    for j in range(n_y):
                        dW += (dc[j].imag / sc[j]) ** 2
                    dW_norm = math.sqrt(dW / (3 * n_y))
                    if norm_old >= 0:
                        rate = dW_norm / norm_old
                    if rate >= 0 and (rate >= 1 or rate ** (NEWTON_MAXITER - k_it) / (1 - rate) * dW_norm
                                      > newton_tol):
                        break
                    for j in range(n_y):
                        W[0, j] += dr[j]
                        W[1, j] += dc[j].real
                        W[2, j] += dc[j].imag
                    for r in range(3):
                        for j in range(n_y):
                            Z[r, j] = T[r, 0] * W[0, j] + T[r, 1] * W[1, j] + T[r, 2] * W[2, j]
                    if dW_norm == 0 or (rate >= 0 and rate / (1 - rate) * dW_norm < newton_tol):
                        converged = True
                        break
                    norm_old = dW_norm
                n_iter = k_it + 1
                if not converged:
                    if current_jac:
                        break
                    system(t, y, args, f, Jw, True)
                    nfev += 1
                    for j in range(n_y):
                        for i in range(n_y):
                            J[j, i] = Jw[j, i]
                    current_jac = True
                    have_lu = False
            if not converged:
                h_abs *= 0.5
                have_lu = False
                continue
            for j in range(n_y):
                y_new[j] = y[j] + Z[2, j]
                ze[j] = (Z[0, j] * E[0] + Z[1, j] * E[1] + Z[2, j] * E[2]) / h
                ee[j] = fy[j] + ze[j]
            solve(kind_r, inv_r, lu_r, piv_r, ee, er)
            for j in range(n_y):
                sc[j] = atol + max(abs(y[j]), abs(y_new[j])) * rtol
                yw[j] = er[j] / sc[j]
            err = rms(yw)
            safety = 0.9 * (2 * NEWTON_MAXITER + 1) / (2 * NEWTON_MAXITER + n_iter)
            if rejected and err > 1:  # scipy's improved estimate after a rejection
                for j in range(n_y):
                    yw[j] = y[j] + er[j]
                system(t, yw, args, f, Jw, False)
                nfev += 1
                for j in range(n_y):
                    ee[j] = f[j] + ze[j]
                solve(kind_r, inv_r, lu_r, piv_r, ee, er)
                for j in range(n_y):
                    yw[j] = er[j] / sc[j]
                err = rms(yw)
            if err > 1:
                step_factor = predict_factor(h_abs, h_abs_old, err, err_old)
                h_abs *= max(MIN_FACTOR, safety * step_factor)
                have_lu = False
                rejected = True
            else:
                accepted = True
        recompute_jac = n_iter > 2 and rate > 1e-3
        step_factor = predict_factor(h_abs, h_abs_old, err, err_old)
        step_factor = min(MAX_FACTOR, safety * step_factor)
        if not recompute_jac and step_factor < 1.2:
            step_factor = 1.0
        else:
            have_lu = False
        system(t_new, y_new, args, f, Jw, recompute_jac)
        nfev += 1
        for j in range(n_y):
            fy[j] = f[j]
        if recompute_jac:
            for j in range(n_y):
                for i in range(n_y):
                    J[j, i] = Jw[j, i]
            current_jac = True
        else:
            current_jac = False
        H_old, E_old = H, err
        # the dense output of the accepted step: y(t_old + x h) = y_old + Q [x, x^2, x^3]
        for j in range(n_y):
            for r in range(3):
                Qs[n, j, r] = Z[0, j] * P_DENSE[0, r] + Z[1, j] * P_DENSE[1, r] + Z[2, j] * P_DENSE[2, r]
                Q_prev[j, r] = Qs[n, j, r]
            y_prev[j] = y[j]
        t_prev, h_prev = t, t_new - t
        have_sol = True
        H = h_abs * step_factor
        t = t_new
        n += 1
        ts[n] = t
        for j in range(n_y):
            y[j] = y_new[j]
            ys[n, j] = y[j]
    return True, n, ts, ys, Qs, nfev
