"""The motor's compiled kernels, on SI floats: the right-hand side of eq. (24) and its Jacobian in numba, and the
chamber fluid's integrals; :func:`integrate` hands the right-hand side to the generic Radau IIA of
:mod:`pmcalc.numerics.radau`.

The same model as :meth:`MotorModel.system_si` (a test holds the two to 1e-12 at random states). The equations
themselves are printed from sympy into ``kernels.py`` (:mod:`.codegen`): the cam laws, the orifice, the fluid's
modulus and the whole right-hand side of eq. (24) for both chambers with its Jacobian
(:mod:`pmcalc.equations.chamber_rhs`, the laws' values and slopes its arguments). This module holds the
algorithms the equations need: the cam's fold, the port windows, the gap tables' Hermite interpolation, the
Bingham gap's Newton iteration, the laws' evaluation, each a value and a slope (:func:`rhs_jac`, in the form the
integrator calls) and the Gauss-Legendre quadrature of the fluid's integrals. :func:`integrate` is scipy's
Radau IIA (Hairer & Wanner 1996, sec. IV.8) compiled into one function with :func:`rhs_jac` (the generic
integrator inlined, the right-hand side called directly): Python's per-call overhead, which takes most of a scipy
solve of a system this small, is gone. numba caches the machine
code on disk beside this module, so only the first run on a machine compiles (some seconds). The cache of
:func:`integrate` follows this file: after a change to ``pmcalc/numerics/radau.py`` alone, delete
``__pycache__/compiled.integrate-*`` (numba does not see it).

The parameters travel in one float array whose layout is defined once, by :data:`LAYOUT`; the kernels read its
slots by name (:func:`slot`'s constants, ``p[I_OMEGA]``), never by a number.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from . import kernels as k

#: The constants of one gap in its block of the parameter array, in :func:`gap`'s order (:meth:`.gaps.Gap.packed`
#: builds them; :func:`pack_gap` from names): the scales kx (X = kx |dp|) and kq (Q = kq Re), the laminar
#: (f Re) L / D_h, the entrance and exit loss K, the ln Re table's start u0 and step h, the X where the table starts
#: (below it the closed form), the gap law (:data:`GAP_TABLE` ...). A Bingham plastic's gap (:data:`GAP_BINGHAM`)
#: holds its conductance, its yield's pressure difference and its loss in the first three (:data:`GAP_G`,
#: :data:`GAP_A`, :data:`GAP_LOSS`).
GAP_FIELDS = ("kx", "kq", "lam", "K", "u0", "h", "xlow", "mode")
#: The gaps' blocks of the parameter array, by prefix: the gap across the piston, the gland, a second gap across
#: (the rotary module's hub; a shut gap where there is none).
GAPS = ("p_", "g_", "b_")
#: The positions of the parameters in the array the kernels read (built by :func:`pack`), the one definition of the
#: layout: the kernels read it through the slot constants below (``p[I_S]``, ``p[I_PISTON_GAP + GAP_MODE]``), so
#: that the packer and the reader cannot disagree; numba takes module-level ints as compile-time constants.
LAYOUT = ("law", "S", "m", "A", "V0", "period", "A_max", "r0", "r1", "rr", "t0", "t1", "tr", "k", "p_cr", "P_s",
          "P_e", "omega", "drag", "K0", "K1", "p_v", "x_g0", "n_g", "K_c", "floor",
          *(prefix + name for prefix in GAPS for name in GAP_FIELDS))
LAWS = ("harmonic", "cycloidal", "polynomial345")
#: The gap laws: the tabulated regimes, the laminar annulus, a shut gap, a Bingham plastic's laminar slot flow.
GAP_TABLE, GAP_LAMINAR, GAP_SHUT, GAP_BINGHAM = 0.0, 1.0, 2.0, 3.0


def slot(name: str) -> int:
    """The position of the parameter ``name`` in :data:`LAYOUT` (the slot constants' one source)."""
    if name not in LAYOUT:
        raise KeyError(f"compiled parameter {name!r} is not one of LAYOUT's {LAYOUT}")
    return LAYOUT.index(name)


#: The slots of the parameter array: ``I_`` and the name of :data:`LAYOUT` in capitals (a test holds every name to
#: its constant). The cam law (:data:`LAWS`' index), its stroke, its harmonics; the swept area, the dead volume,
#: the ports' period, their full area, the rise's and the return's windows (start, end, ramp); the orifice's
#: C_d sqrt(2 / rho), its critical pressure; the supply and exhaust pressures, the rotary speed, the walls' drag;
#: the chamber fluid's modulus (:func:`pmcalc.equations.chamber_fluid`'s K_0, K_1, p_v, x_g0, n_g, K_c, its floor).
I_LAW, I_S, I_M, I_A, I_V0 = slot("law"), slot("S"), slot("m"), slot("A"), slot("V0")
I_PERIOD, I_A_MAX, I_R0, I_R1, I_RR = slot("period"), slot("A_max"), slot("r0"), slot("r1"), slot("rr")
I_T0, I_T1, I_TR, I_K, I_P_CR = slot("t0"), slot("t1"), slot("tr"), slot("k"), slot("p_cr")
I_P_S, I_P_E, I_OMEGA, I_DRAG = slot("P_s"), slot("P_e"), slot("omega"), slot("drag")
I_K0, I_K1, I_P_V, I_X_G0 = slot("K0"), slot("K1"), slot("p_v"), slot("x_g0")
I_N_G, I_K_C, I_FLOOR = slot("n_g"), slot("K_c"), slot("floor")
#: The first slot of each gap's block (:data:`GAPS`): the gap across the piston, the gland, the second gap across.
I_PISTON_GAP, I_GLAND, I_SECOND_GAP = slot("p_kx"), slot("g_kx"), slot("b_kx")
#: A gap's constants within its block (:data:`GAP_FIELDS`): ``p[block + GAP_MODE]``.
GAP_KX, GAP_KQ, GAP_LAM, GAP_K = (GAP_FIELDS.index(name) for name in ("kx", "kq", "lam", "K"))
GAP_U0, GAP_H, GAP_XLOW, GAP_MODE = (GAP_FIELDS.index(name) for name in ("u0", "h", "xlow", "mode"))
#: A Bingham plastic's gap: its conductance g, yield's pressure difference a and loss k in the block's first slots.
GAP_G, GAP_A, GAP_LOSS = GAP_KX, GAP_KQ, GAP_LAM
#: The cam laws' codes in the ``law`` slot (their index in :data:`LAWS`).
LAW_HARMONIC, LAW_CYCLOIDAL, LAW_POLYNOMIAL345 = (LAWS.index(name) for name in ("harmonic", "cycloidal",
                                                                                   "polynomial345"))


def pack(values: dict) -> np.ndarray:
    """The parameter array from a dict keyed by :data:`LAYOUT` (every key required, no other)."""
    missing = set(LAYOUT) - set(values)
    if missing:
        raise KeyError(f"missing compiled parameters {sorted(missing)}")
    unknown = set(values) - set(LAYOUT)
    if unknown:
        raise KeyError(f"compiled parameters {sorted(unknown)} are not in LAYOUT, whose names are {LAYOUT}")
    return np.array([float(values[name]) for name in LAYOUT])


def pack_gap(values: dict) -> np.ndarray:
    """A gap's constants (its block of :func:`pack`'s array, :func:`gap`'s input) from a dict keyed by
    :data:`GAP_FIELDS` (every key required, no other)."""
    if set(values) != set(GAP_FIELDS):
        raise KeyError(f"gap constants {sorted(values)} must be exactly GAP_FIELDS' {GAP_FIELDS}")
    return np.array([float(values[name]) for name in GAP_FIELDS])


# --- the model -------------------------------------------------------------------------------------------------

@njit(cache=True)
def _kinematics(law, S, m, th):
    beta = math.pi / m
    psi = th % (2 * beta)
    sign = 1.0
    if psi > beta:
        psi, sign = 2 * beta - psi, -1.0  # the return mirrors the rise
    if law == LAW_HARMONIC:
        return k.rise_z_harmonic(S, m, psi), sign * k.rise_v_harmonic(S, m, psi)
    if law == LAW_CYCLOIDAL:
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
    """(Q, dQ/d dp) of a gap whose constants start at p[o] (:data:`GAP_FIELDS`: kx, kq, lam, K, u0, h, x_low, mode);
    for a Bingham plastic (mode GAP_BINGHAM) p[o + GAP_G] is the laminar conductance g, p[o + GAP_A] the yield's
    pressure difference a and p[o + GAP_LOSS] the entrance and exit loss k = K_g rho / (2 (W_g c_r)^2): the
    friction's share y of dp passes Q = g y (1 - 3/2 a/y + 1/2 (a/y)^3) above a, none below (Buckingham-Reiner), and
    dp = y + k Q^2, solved for y."""
    mode = p[o + GAP_MODE]
    if mode == GAP_SHUT:
        return 0.0, 0.0
    if mode == GAP_BINGHAM:
        return _bingham(p[o + GAP_G], p[o + GAP_A], p[o + GAP_LOSS], dp)
    kx, kq, lam, K = p[o + GAP_KX], p[o + GAP_KQ], p[o + GAP_LAM], p[o + GAP_K]
    if mode == GAP_LAMINAR:
        g = kq * kx / lam
        return g * dp, g
    X = kx * abs(dp)
    if X <= p[o + GAP_XLOW]:
        root = math.sqrt(lam * lam + 4 * K * X)
        re = 2 * X / (lam + root)
        dre = 1 / root
    else:
        u0, h = p[o + GAP_U0], p[o + GAP_H]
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
    K0, K1, P_e, p_v, x_g0, n_g, K_c = p[I_K0], p[I_K1], p[I_P_E], p[I_P_V], p[I_X_G0], p[I_N_G], p[I_K_C]
    if P <= p[I_FLOOR]:
        return k.beta_e(p[I_FLOOR], K0, K1, P_e, p_v, x_g0, n_g, K_c), 0.0
    return k.beta_e(P, K0, K1, P_e, p_v, x_g0, n_g, K_c), k.beta_e_slope(P, K0, K1, P_e, p_v, x_g0, n_g, K_c)


@njit(cache=True)
def rhs_jac(th, P, args, f, J, want_jac):
    """dP/dtheta of chambers A and B at their pressures ``P`` into ``f``, and their Jacobian into ``J`` when
    ``want_jac``, in the form :func:`pmcalc.numerics.radau.radau_iia` calls: ``args`` = (p, *tabs), the parameters
    (:func:`pack`) and the ln Re tables and slopes of the gap across the piston, the gland and the second gap
    across (:meth:`.model.ChamberMotor.compiled_si`). Here only the laws are evaluated, each a value and a slope
    at the calls of :data:`pmcalc.equations.chamber_rhs.CALLS`; eq. (24) and its Jacobian are the printed
    kernels ``chamber_rhs`` and ``chamber_jac`` (sympy's, :mod:`.codegen`)."""
    PA, PB = P[0], P[1]
    p, lr_p, sl_p, lr_g, sl_g, lr_b, sl_b = args
    z, v = _kinematics(int(p[I_LAW]), p[I_S], p[I_M], th)
    A, S, V0, omega, P_s, P_e = p[I_A], p[I_S], p[I_V0], p[I_OMEGA], p[I_P_S], p[I_P_E]
    kk, p_cr, drag, period, A_max = p[I_K], p[I_P_CR], p[I_DRAG], p[I_PERIOD], p[I_A_MAX]
    phi = th % period
    rise = A_max * opening(phi, p[I_R0], p[I_R1], p[I_RR], period)  # supply-A and exhaust-B
    ret = A_max * opening(phi, p[I_T0], p[I_T1], p[I_TR], period)  # exhaust-A and supply-B
    ka, kr = kk * rise, kk * ret
    q_ab, dq_ab = gap(p, I_PISTON_GAP, lr_p, sl_p, PA - PB)
    q_b, dq_b = gap(p, I_SECOND_GAP, lr_b, sl_b, PA - PB)  # a second gap across (the rotary module's hub)
    q_ab += q_b
    dq_ab += dq_b
    q_gA, dq_gA = gap(p, I_GLAND, lr_g, sl_g, PA - P_e)
    q_gB, dq_gB = gap(p, I_GLAND, lr_g, sl_g, PB - P_e)
    q_sA, q_eA = k.orifice(ka, P_s - PA, p_cr), k.orifice(kr, P_e - PA, p_cr)
    q_sB, q_eB = k.orifice(kr, P_s - PB, p_cr), k.orifice(ka, P_e - PB, p_cr)
    b_A, db_A = _beta(p, PA)
    b_B, db_B = _beta(p, PB)
    f[0], f[1] = k.chamber_rhs(PA, PB, z, v, rise, ret, V0, A, S, kk, omega, P_s, P_e, drag,
                               q_sA, q_eA, q_sB, q_eB, q_ab, q_gA, q_gB, b_A, b_B)
    if want_jac:
        dq_sA, dq_eA = k.orifice_slope(ka, P_s - PA, p_cr), k.orifice_slope(kr, P_e - PA, p_cr)
        dq_sB, dq_eB = k.orifice_slope(kr, P_s - PB, p_cr), k.orifice_slope(ka, P_e - PB, p_cr)
        J[0, 0], J[0, 1], J[1, 0], J[1, 1] = k.chamber_jac(
            PA, PB, z, v, rise, ret, V0, A, S, kk, omega, P_s, P_e, drag, q_sA, q_eA, q_sB, q_eB, q_ab, q_gA, q_gB,
            b_A, b_B, dq_sA, dq_eA, dq_sB, dq_eB, dq_ab, dq_gA, dq_gB, db_A, db_B)


# --- the integrator -------------------------------------------------------------------------------------------

@njit(cache=True)
def integrate(t0, t1, y0, rtol, atol, p, tabs, max_steps):
    """The chamber pressures from y0 (Pa) at angle t0 to t1 (rad) by Radau IIA, the gap tables ``tabs`` as
    :meth:`.model.ChamberMotor.compiled_si` returns them: :func:`pmcalc.numerics.radau.radau_iia`'s (ok, steps,
    ts, ys, Qs, nfev). Reach it through :func:`integrator`, which imports the integrator for its first compile."""
    args = (p, tabs[0], tabs[1], tabs[2], tabs[3], tabs[4], tabs[5])
    return radau.radau_iia(rhs_jac, t0, t1, y0, rtol, atol, args, max_steps)


def integrator():
    """:func:`integrate`, with :mod:`pmcalc.numerics.radau` imported for it. The import waits for the compiled
    engine's first solve: the scipy engine reads this module's kernels (the ports, the gaps, the fluid) and
    never loads the integrator."""
    global radau
    from ..numerics import radau

    return integrate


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
