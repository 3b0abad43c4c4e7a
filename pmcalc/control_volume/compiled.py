"""The compiled periodic solve: the right-hand side of eq. (24), its Jacobian and the Radau IIA integrator
in numba, on SI floats.

The same model as :meth:`MotorModel.system_si` (a test holds the two to 1e-12 at random states) and the
same method as scipy's ``Radau`` (order 5, three-stage collocation, its Newton iteration, error estimate,
step-size rule and dense output, ported line for line for two states; a test holds the two solutions
together to the tolerance). Python's per-call overhead, which takes most of a scipy solve of a system
this small, is gone. The equations themselves are printed from sympy into ``kernels.py``
(:mod:`.codegen`); this module holds the algorithms: the cam's fold, the port windows, the gap tables'
Hermite interpolation, the assembly, and the integrator. numba caches the machine code on disk, so only
the first run on a machine compiles (some seconds).

The parameters travel in one float array whose layout is defined once, by :data:`LAYOUT`.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from . import kernels as k

#: The positions of the parameters in the array the kernels read (built by :func:`pack`).
LAYOUT = ("law", "S", "m", "A", "V0", "period", "A_max", "r0", "r1", "rr", "t0", "t1", "tr", "k", "p_cr", "P_s",
          "P_e", "omega", "drag", "K0", "K1", "p_v", "x_g0", "n_g", "K_c", "floor",
          "p_kx", "p_kq", "p_lam", "p_K", "p_u0", "p_h", "p_xlow", "p_mode",
          "g_kx", "g_kq", "g_lam", "g_K", "g_u0", "g_h", "g_xlow", "g_mode",
          "b_kx", "b_kq", "b_lam", "b_K", "b_u0", "b_h", "b_xlow", "b_mode")
LAWS = ("harmonic", "cycloidal", "polynomial345")
#: The gap laws: the tabulated regimes, the laminar annulus, a shut gap, a Bingham plastic's laminar slot flow.
GAP_TABLE, GAP_LAMINAR, GAP_SHUT, GAP_BINGHAM = 0.0, 1.0, 2.0, 3.0


def pack(values: dict) -> np.ndarray:
    """The parameter array from a dict keyed by :data:`LAYOUT` (every key required)."""
    missing = set(LAYOUT) - set(values)
    if missing:
        raise KeyError(f"missing compiled parameters {sorted(missing)}")
    return np.array([float(values[name]) for name in LAYOUT])


# --- the model -------------------------------------------------------------------------------------------------

@njit(cache=True)
def _kinematics(law, S, m, th):
    beta = math.pi / m
    psi = th % (2 * beta)
    sign = 1.0
    if psi > beta:
        psi, sign = 2 * beta - psi, -1.0  # the return mirrors the rise
    if law == 0:
        return k.rise_z_harmonic(S, m, psi), sign * k.rise_v_harmonic(S, m, psi)
    if law == 1:
        return k.rise_z_cycloidal(S, m, psi), sign * k.rise_v_cycloidal(S, m, psi)
    return k.rise_z_polynomial345(S, m, psi), sign * k.rise_v_polynomial345(S, m, psi)


@njit(cache=True)
def _smoothstep(x):
    x = 0.0 if x < 0.0 else (1.0 if x > 1.0 else x)
    return x * x * (3 - 2 * x)


@njit(cache=True)
def opening(phi, start, end, ramp, period):
    """A port's opening (0..1) at the periodic angle ``phi``: the window of :class:`.ports.PortTiming`."""
    total = 0.0
    for shift in (-period, 0.0, period):
        p = phi + shift
        if start < p < end:
            total += min(_smoothstep((p - start) / ramp), _smoothstep((end - p) / ramp))
    return min(total, 1.0)


@njit(cache=True)
def openings(phi, start, end, ramp, period):
    """:func:`opening` at every angle of ``phi`` (the evaluation's arrays)."""
    out = np.empty(phi.shape[0])
    for i in range(phi.shape[0]):
        out[i] = opening(phi[i], start, end, ramp, period)
    return out


@njit(cache=True)
def _bingham(g, a, k, dp):
    """(Q, dQ/d dp) of a Bingham plastic's gap: y + k Q(y)^2 = |dp| for the friction's share y, Q(y) the
    Buckingham-Reiner slot flow. F(y) = y + k Q^2 - |dp| is increasing and convex on [a, |dp|], so Newton's
    method from the right converges monotonically; it starts from the larger of the root for a Newtonian fluid
    (a lower bound: Q(y) <= g y) and a."""
    d = abs(dp)
    if d <= a:
        return 0.0, 0.0
    if k == 0.0:
        y = d
    else:
        kg = k * g * g
        y = max(a, 2 * d / (1 + math.sqrt(1 + 4 * kg * d)))  # the Newtonian k g^2 y^2 + y = d
        for _ in range(100):
            x = a / y
            q = g * y * (1 - 1.5 * x + 0.5 * x * x * x)
            f = y + k * q * q - d
            step = f / (1 + 2 * k * q * g * (1 - x * x * x))
            y = min(d, max(a, y - step))
            if abs(step) <= 1e-13 * d:
                break
    x = a / y
    q = g * y * (1 - 1.5 * x + 0.5 * x * x * x)
    dq = g * (1 - x * x * x)  # dQ/dy; dp = y + k Q^2 gives dQ/d dp = dQ/dy / (1 + 2 k Q dQ/dy)
    slope = dq / (1 + 2 * k * q * dq)
    return (q if dp >= 0 else -q), slope


@njit(cache=True)
def gap(p, o, lr, sl, dp):
    """(Q, dQ/d dp) of a gap whose constants start at p[o] (kx, kq, lam, K, u0, h, x_low, mode); for a Bingham
    plastic (mode GAP_BINGHAM) p[o] is the laminar conductance g, p[o + 1] the yield's pressure difference a and
    p[o + 2] the entrance and exit loss k = K_g rho / (2 (W_g c_r)^2): the friction's share y of dp passes
    Q = g y (1 - 3/2 a/y + 1/2 (a/y)^3) above a, none below (Buckingham-Reiner), and dp = y + k Q^2, solved for y."""
    mode = p[o + 7]
    if mode == GAP_SHUT:
        return 0.0, 0.0
    if mode == GAP_BINGHAM:
        return _bingham(p[o], p[o + 1], p[o + 2], dp)
    kx, kq, lam, K = p[o], p[o + 1], p[o + 2], p[o + 3]
    if mode == GAP_LAMINAR:
        g = kq * kx / lam
        return g * dp, g
    X = kx * abs(dp)
    if X <= p[o + 6]:
        root = math.sqrt(lam * lam + 4 * K * X)
        re = 2 * X / (lam + root)
        dre = 1 / root
    else:
        u0, h = p[o + 4], p[o + 5]
        s = (math.log(X) - u0) / h
        i = min(int(s), lr.shape[0] - 2)
        t = s - i
        y0, y1, m0, m1 = lr[i], lr[i + 1], sl[i] * h, sl[i + 1] * h
        t2, t3 = t * t, t * t * t
        ly = (2 * t3 - 3 * t2 + 1) * y0 + (t3 - 2 * t2 + t) * m0 + (-2 * t3 + 3 * t2) * y1 + (t3 - t2) * m1
        dly = ((6 * t2 - 6 * t) * y0 + (3 * t2 - 4 * t + 1) * m0 + (-6 * t2 + 6 * t) * y1
               + (3 * t2 - 2 * t) * m1) / h
        re = math.exp(ly)
        dre = re * dly / X
    q = kq * re
    return (q if dp >= 0 else -q), kq * dre * kx


@njit(cache=True)
def gap_flows(p, lr, sl, dp):
    """:func:`gap` at every pressure difference of ``dp`` (the evaluation's arrays): the flows alone."""
    out = np.empty(dp.shape[0])
    for i in range(dp.shape[0]):
        out[i] = gap(p, 0, lr, sl, dp[i])[0]
    return out


@njit(cache=True)
def _beta(p, P):
    if P <= p[25]:
        return k.beta_e(p[25], p[19], p[20], p[16], p[21], p[22], p[23], p[24]), 0.0
    return (k.beta_e(P, p[19], p[20], p[16], p[21], p[22], p[23], p[24]),
            k.beta_e_slope(P, p[19], p[20], p[16], p[21], p[22], p[23], p[24]))


@njit(cache=True)
def rhs_jac(th, PA, PB, p, tabs, f, J, want_jac):
    """dP/dtheta of chambers A and B into ``f``, and their Jacobian into ``J`` when ``want_jac``."""
    z, v = _kinematics(int(p[0]), p[1], p[2], th)
    A, S, V0, omega, P_s, P_e, kk, p_cr = p[3], p[1], p[4], p[17], p[15], p[16], p[13], p[14]
    phi = th % p[5]
    rise = p[6] * opening(phi, p[7], p[8], p[9], p[5])
    ret = p[6] * opening(phi, p[10], p[11], p[12], p[5])
    V_A, V_B, dV = V0 + A * z, V0 + A * (S - z), A * v
    ka, kr = kk * rise, kk * ret
    q_ab, g_ab = gap(p, 26, tabs[0], tabs[1], PA - PB)
    q_b, g_b = gap(p, 42, tabs[4], tabs[5], PA - PB)  # a second gap across (the rotary module's hub)
    q_ab += q_b + p[18] * v
    g_ab += g_b
    q_gA, g_gA = gap(p, 34, tabs[2], tabs[3], PA - P_e)
    q_gB, g_gB = gap(p, 34, tabs[2], tabs[3], PB - P_e)
    Q_A = k.orifice(ka, P_s - PA, p_cr) + k.orifice(kr, P_e - PA, p_cr) - q_ab - q_gA
    Q_B = k.orifice(kr, P_s - PB, p_cr) + k.orifice(ka, P_e - PB, p_cr) + q_ab - q_gB
    b_A, db_A = _beta(p, PA)
    b_B, db_B = _beta(p, PB)
    f[0] = k.eq24(b_A, V_A, Q_A, omega, dV)
    f[1] = k.eq24(b_B, V_B, Q_B, omega, -dV)
    if want_jac:
        dQA = -k.orifice_slope(ka, P_s - PA, p_cr) - k.orifice_slope(kr, P_e - PA, p_cr) - g_ab - g_gA
        dQB = -k.orifice_slope(kr, P_s - PB, p_cr) - k.orifice_slope(ka, P_e - PB, p_cr) - g_ab - g_gB
        J[0, 0] = db_A / V_A * (Q_A / omega - dV) + b_A / V_A * dQA / omega
        J[0, 1] = b_A / V_A * g_ab / omega
        J[1, 0] = b_B / V_B * g_ab / omega
        J[1, 1] = db_B / V_B * (Q_B / omega + dV) + b_B / V_B * dQB / omega


# --- Radau IIA (scipy's, for two states) ------------------------------------------------------------------------

S6 = 6**0.5
C = np.array([(4 - S6) / 10, (4 + S6) / 10, 1.0])
E = np.array([-13 - 7 * S6, -13 + 7 * S6, -1.0]) / 3
MU_REAL = 3 + 3 ** (2 / 3) - 3 ** (1 / 3)
MU_COMPLEX = (3 + 0.5 * (3 ** (1 / 3) - 3 ** (2 / 3))) - 0.5j * (3 ** (5 / 6) + 3 ** (7 / 6))
T = np.array([[0.09443876248897524, -0.14125529502095421, 0.03002919410514742],
              [0.25021312296533332, 0.20412935229379994, -0.38294211275726192],
              [1, 1, 0]])
TI = np.array([[4.17871859155190428, 0.32768282076106237, 0.52337644549944951],
               [-4.17871859155190428, -0.32768282076106237, 0.47662355450055044],
               [0.50287263494578682, -2.57192694985560522, 0.59603920482822492]])
P_DENSE = np.array([[13 / 3 + 7 * S6 / 3, -23 / 3 - 22 * S6 / 3, 10 / 3 + 5 * S6],
                    [13 / 3 - 7 * S6 / 3, -23 / 3 + 22 * S6 / 3, 10 / 3 - 5 * S6],
                    [1 / 3, -8 / 3, 10 / 3]])
NEWTON_MAXITER = 6
MIN_FACTOR, MAX_FACTOR = 0.2, 10.0
EPS = np.finfo(float).eps


@njit(cache=True)
def _norm2(a, b):
    return math.sqrt(0.5 * (a * a + b * b))


@njit(cache=True)
def _inverse(a, b, c, d):
    det = a * d - b * c
    return d / det, -b / det, -c / det, a / det


@njit(cache=True)
def _predict(h_abs, h_abs_old, err, err_old):
    if err_old < 0 or h_abs_old < 0 or err == 0:
        multiplier = 1.0
    else:
        multiplier = h_abs / h_abs_old * (err_old / err) ** 0.25
    if err == 0:
        return np.inf
    return min(1.0, multiplier) * err ** -0.25


@njit(cache=True)
def integrate(t0, t1, y0, rtol, atol, p, tabs, max_steps):
    """Radau IIA from t0 to t1 (angles, rad) from y0 (Pa): returns (ok, number of steps, step starts ts (n+1),
    states ys at them (n+1, 2), dense-output coefficients Q (n, 2, 3), right-hand-side evaluations)."""
    ts = np.empty(max_steps + 1)
    ys = np.empty((max_steps + 1, 2))
    Qs = np.empty((max_steps, 2, 3))
    f = np.empty(2)
    J = np.empty((2, 2))
    fz = np.empty((3, 2))
    nfev = 0
    t, y_a, y_b = t0, y0[0], y0[1]
    rhs_jac(t, y_a, y_b, p, tabs, f, J, True)
    nfev += 1
    f_a, f_b = f[0], f[1]
    J00, J01, J10, J11 = J[0, 0], J[0, 1], J[1, 0], J[1, 1]
    # the first step (scipy's select_initial_step, error order 3)
    s_a, s_b = atol + abs(y_a) * rtol, atol + abs(y_b) * rtol
    d0, d1 = _norm2(y_a / s_a, y_b / s_b), _norm2(f_a / s_a, f_b / s_b)
    h0 = 1e-6 if (d0 < 1e-5 or d1 < 1e-5) else 0.01 * d0 / d1
    length = abs(t1 - t0)
    h0 = min(h0, length)
    rhs_jac(t + h0, y_a + h0 * f_a, y_b + h0 * f_b, p, tabs, f, J, False)
    nfev += 1
    d2 = _norm2((f[0] - f_a) / s_a, (f[1] - f_b) / s_b) / h0
    if d1 <= 1e-15 and d2 <= 1e-15:
        h1 = max(1e-6, h0 * 1e-3)
    else:
        h1 = (0.01 / max(d1, d2)) ** 0.25
    H = min(100 * h0, h1, length)  # scipy's self.h_abs, self.h_abs_old, self.error_norm_old
    H_old, E_old = -1.0, -1.0
    newton_tol = max(10 * EPS / rtol, min(0.03, rtol**0.5))
    current_jac = True
    have_lu = False
    R00 = R01 = R10 = R11 = 0.0
    C00 = C01 = C10 = C11 = 0j
    have_sol = False
    Q_prev = np.zeros((2, 3))
    t_prev, h_prev, ya_prev, yb_prev = 0.0, 1.0, 0.0, 0.0
    n = 0
    ts[0], ys[0, 0], ys[0, 1] = t, y_a, y_b
    Z = np.zeros((3, 2))
    Z0 = np.zeros((3, 2))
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
        ya_new = yb_new = 0.0
        h = h_abs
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
                    Z0[i, 0] = ya_prev + Q_prev[0, 0] * x + Q_prev[0, 1] * x * x + Q_prev[0, 2] * x**3 - y_a
                    Z0[i, 1] = yb_prev + Q_prev[1, 0] * x + Q_prev[1, 1] * x * x + Q_prev[1, 2] * x**3 - y_b
                else:
                    Z0[i, 0] = 0.0
                    Z0[i, 1] = 0.0
            sc_a, sc_b = atol + abs(y_a) * rtol, atol + abs(y_b) * rtol
            converged = False
            while not converged:
                if not have_lu:
                    mr = MU_REAL / h
                    R00, R01, R10, R11 = _inverse(mr - J00, -J01, -J10, mr - J11)
                    mc = MU_COMPLEX / h
                    C00, C01, C10, C11 = _inverse(mc - J00, -J01 + 0j, -J10 + 0j, mc - J11)
                    have_lu = True
                # the collocation system (scipy's solve_collocation_system), from the guess Z0
                Z[:, :] = Z0
                W = np.empty((3, 2))
                for r in range(3):
                    W[r, 0] = TI[r, 0] * Z[0, 0] + TI[r, 1] * Z[1, 0] + TI[r, 2] * Z[2, 0]
                    W[r, 1] = TI[r, 0] * Z[0, 1] + TI[r, 1] * Z[1, 1] + TI[r, 2] * Z[2, 1]
                M_real, M_complex = MU_REAL / h, MU_COMPLEX / h
                norm_old = -1.0
                rate = -1.0
                converged = False
                k_it = 0
                for k_it in range(NEWTON_MAXITER):
                    finite = True
                    for i in range(3):
                        rhs_jac(t + h * C[i], y_a + Z[i, 0], y_b + Z[i, 1], p, tabs, f, J, False)
                        nfev += 1
                        fz[i, 0], fz[i, 1] = f[0], f[1]
                        if not (math.isfinite(f[0]) and math.isfinite(f[1])):
                            finite = False
                    if not finite:
                        break
                    fr0 = TI[0, 0] * fz[0, 0] + TI[0, 1] * fz[1, 0] + TI[0, 2] * fz[2, 0] - M_real * W[0, 0]
                    fr1 = TI[0, 0] * fz[0, 1] + TI[0, 1] * fz[1, 1] + TI[0, 2] * fz[2, 1] - M_real * W[0, 1]
                    wc0, wc1 = W[1, 0] + 1j * W[2, 0], W[1, 1] + 1j * W[2, 1]
                    fc0 = ((TI[1, 0] + 1j * TI[2, 0]) * fz[0, 0] + (TI[1, 1] + 1j * TI[2, 1]) * fz[1, 0]
                           + (TI[1, 2] + 1j * TI[2, 2]) * fz[2, 0] - M_complex * wc0)
                    fc1 = ((TI[1, 0] + 1j * TI[2, 0]) * fz[0, 1] + (TI[1, 1] + 1j * TI[2, 1]) * fz[1, 1]
                           + (TI[1, 2] + 1j * TI[2, 2]) * fz[2, 1] - M_complex * wc1)
                    dr0, dr1 = R00 * fr0 + R01 * fr1, R10 * fr0 + R11 * fr1
                    dc0, dc1 = C00 * fc0 + C01 * fc1, C10 * fc0 + C11 * fc1
                    dW = ((dr0 / sc_a) ** 2 + (dr1 / sc_b) ** 2 + (dc0.real / sc_a) ** 2 + (dc1.real / sc_b) ** 2
                          + (dc0.imag / sc_a) ** 2 + (dc1.imag / sc_b) ** 2)
                    dW_norm = math.sqrt(dW / 6)
                    if norm_old >= 0:
                        rate = dW_norm / norm_old
                    if rate >= 0 and (rate >= 1 or rate ** (NEWTON_MAXITER - k_it) / (1 - rate) * dW_norm
                                      > newton_tol):
                        break
                    W[0, 0] += dr0
                    W[0, 1] += dr1
                    W[1, 0] += dc0.real
                    W[1, 1] += dc1.real
                    W[2, 0] += dc0.imag
                    W[2, 1] += dc1.imag
                    for r in range(3):
                        Z[r, 0] = T[r, 0] * W[0, 0] + T[r, 1] * W[1, 0] + T[r, 2] * W[2, 0]
                        Z[r, 1] = T[r, 0] * W[0, 1] + T[r, 1] * W[1, 1] + T[r, 2] * W[2, 1]
                    if dW_norm == 0 or (rate >= 0 and rate / (1 - rate) * dW_norm < newton_tol):
                        converged = True
                        break
                    norm_old = dW_norm
                n_iter = k_it + 1
                if not converged:
                    if current_jac:
                        break
                    rhs_jac(t, y_a, y_b, p, tabs, f, J, True)
                    nfev += 1
                    J00, J01, J10, J11 = J[0, 0], J[0, 1], J[1, 0], J[1, 1]
                    current_jac = True
                    have_lu = False
            if not converged:
                h_abs *= 0.5
                have_lu = False
                continue
            ya_new, yb_new = y_a + Z[2, 0], y_b + Z[2, 1]
            ze0 = (Z[0, 0] * E[0] + Z[1, 0] * E[1] + Z[2, 0] * E[2]) / h
            ze1 = (Z[0, 1] * E[0] + Z[1, 1] * E[1] + Z[2, 1] * E[2]) / h
            e0, e1 = f_a + ze0, f_b + ze1
            er0, er1 = R00 * e0 + R01 * e1, R10 * e0 + R11 * e1
            sc_a = atol + max(abs(y_a), abs(ya_new)) * rtol
            sc_b = atol + max(abs(y_b), abs(yb_new)) * rtol
            err = _norm2(er0 / sc_a, er1 / sc_b)
            safety = 0.9 * (2 * NEWTON_MAXITER + 1) / (2 * NEWTON_MAXITER + n_iter)
            if rejected and err > 1:
                rhs_jac(t, y_a + er0, y_b + er1, p, tabs, f, J, False)
                nfev += 1
                e0, e1 = f[0] + ze0, f[1] + ze1
                er0, er1 = R00 * e0 + R01 * e1, R10 * e0 + R11 * e1
                err = _norm2(er0 / sc_a, er1 / sc_b)
            if err > 1:
                factor = _predict(h_abs, h_abs_old, err, err_old)
                h_abs *= max(MIN_FACTOR, safety * factor)
                have_lu = False
                rejected = True
            else:
                accepted = True
        recompute_jac = n_iter > 2 and rate > 1e-3
        factor = _predict(h_abs, h_abs_old, err, err_old)
        factor = min(MAX_FACTOR, safety * factor)
        if not recompute_jac and factor < 1.2:
            factor = 1.0
        else:
            have_lu = False
        rhs_jac(t_new, ya_new, yb_new, p, tabs, f, J, recompute_jac)
        nfev += 1
        f_a, f_b = f[0], f[1]
        if recompute_jac:
            J00, J01, J10, J11 = J[0, 0], J[0, 1], J[1, 0], J[1, 1]
            current_jac = True
        else:
            current_jac = False
        H_old, E_old = H, err
        # dense output of the accepted step: y(t_old + x h) = y_old + Q [x, x^2, x^3]
        for r in range(3):
            Qs[n, 0, r] = Z[0, 0] * P_DENSE[0, r] + Z[1, 0] * P_DENSE[1, r] + Z[2, 0] * P_DENSE[2, r]
            Qs[n, 1, r] = Z[0, 1] * P_DENSE[0, r] + Z[1, 1] * P_DENSE[1, r] + Z[2, 1] * P_DENSE[2, r]
        Q_prev[:, :] = Qs[n]
        t_prev, h_prev, ya_prev, yb_prev = t, t_new - t, y_a, y_b
        have_sol = True
        H = h_abs * factor
        t, y_a, y_b = t_new, ya_new, yb_new
        n += 1
        ts[n], ys[n, 0], ys[n, 1] = t, y_a, y_b
    return True, n, ts, ys, Qs, nfev


class Dense:
    """The dense output of :func:`integrate` over [ts[0], ts[-1]] (vectorised): ``sol(th)`` -> (2, ...)."""

    def __init__(self, ts, ys, Qs):
        self.ts, self.ys, self.Qs = ts, ys, Qs

    def __call__(self, th):
        th = np.asarray(th, dtype=float)
        flat = th.ravel()
        i = np.clip(np.searchsorted(self.ts, flat, side="right") - 1, 0, len(self.Qs) - 1)
        h = self.ts[i + 1] - self.ts[i]
        x = (flat - self.ts[i]) / h
        Q = self.Qs[i]
        out = self.ys[i].T + Q[:, :, 0].T * x + Q[:, :, 1].T * x**2 + Q[:, :, 2].T * x**3
        return out.reshape((2,) + th.shape)


_GX, _GW = np.polynomial.legendre.leggauss(24)
_GX8, _GW8 = np.polynomial.legendre.leggauss(8)


@njit(cache=True)
def fluid_integrals(P, K0, K1, P_e, p_v, x_g0, n_g, K_c, floor):
    """G(P) = int dP/beta_e and H(P) = int P dP/beta_e from P_e at each pressure of ``P`` (Gauss-Legendre in
    s = ln(P - p_v); 24 points, 8 where the span in s is under 0.5, where the integrand is nearly linear):
    the compiled form of :meth:`.stiffness.ChamberFluid.integrals`."""
    G = np.empty(P.shape[0])
    H = np.empty(P.shape[0])
    s0 = math.log(P_e - p_v)
    for j in range(P.shape[0]):
        s1 = math.log(max(P[j], floor) - p_v)
        half, mid = 0.5 * (s1 - s0), 0.5 * (s1 + s0)
        g = 0.0
        h = 0.0
        gx, gw = (_GX8, _GW8) if abs(s1 - s0) < 0.5 else (_GX, _GW)
        for i in range(gx.shape[0]):
            x = math.exp(mid + half * gx[i])
            q = p_v + x
            w = gw[i] * x / k.beta_e(max(q, floor), K0, K1, P_e, p_v, x_g0, n_g, K_c)
            g += w
            h += w * q
        G[j] = half * g
        H[j] = half * h
    return G, H
