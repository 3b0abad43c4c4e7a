"""The right-hand side of eq. (24) for both chambers of a module and its Jacobian, built once in sympy.

Chamber A grows while the cam rises, B shrinks: V_A = V_0 + A z, V_B = V_0 + A (S - z), dV_A/dtheta = A v =
-dV_B/dtheta (z, v = dz/dtheta the follower's travel and rate at the rotor angle). Each chamber's pressure obeys
eq. (24), dP/dtheta = beta_e(P) / V (Q / omega - dV/dtheta), with the net inflow Q of

- its two ports, the orifice law q_o(k A_0, dp) of eq. (25) (k = C_d sqrt(2/rho), A_0 the port's open area,
  dp the manifold's pressure less the chamber's): supply-A and exhaust-B open on the rise (their area ``rise``),
  exhaust-A and supply-B on the return (``ret``);
- the leakage across the piston, A to B: the gaps' pressure flow q_g(P_A - P_B) and the moving walls' drag flow
  ``drag`` v;
- the leakage along the gland to the exhaust, q_gl(P - P_e).

The laws (the orifice, the gaps, the chamber fluid's modulus) are sympy functions left undefined: their numeric
forms are algorithms (a regularised root, tabulated regimes, a Bingham plastic's Newton iteration, an equation of
state) that return a value and a slope. Each law's derivative is a second function, its slope (``dq_o`` for
``q_o``, ...), so that :func:`jacobian` is sympy's differentiation of :func:`rhs`, with no entry written by hand.

The compiled path prints these expressions into ``pmcalc/control_volume/kernels.py``
(:mod:`pmcalc.control_volume.codegen`, ``tools/generate_kernels.py``); the Python path lambdifies them
(:func:`system`). Both evaluate the law calls of :data:`CALLS` and pass the values and slopes in by name
(:func:`law_symbols`).
"""

from __future__ import annotations

import functools
import math
from functools import cache

import sympy as sp

from .registry import get


def _law(name: str, nargs: int, var: int, doc: str) -> type[sp.Function]:
    """An undefined sympy law ``name`` of ``nargs`` arguments whose derivative in argument ``var`` (1-based) is the
    undefined function ``d<name>`` of the same arguments (its slope); in the others it is constant."""
    slope = type("d" + name, (sp.Function,), {"nargs": nargs, "__doc__": f"The slope of {name}."})

    def fdiff(self, argindex=1):
        if argindex == var:
            return slope(*self.args)
        raise sp.ArgumentIndexError(self, argindex)  # the law's parameters do not depend on the state

    return type(name, (sp.Function,), {"nargs": nargs, "fdiff": fdiff, "slope": slope, "__doc__": doc})


#: The laws: the port's orifice q_o(k, dp) (eq. 25, signed and regularised), the gaps across the piston
#: q_g(dp) (their sum), the gland q_gl(dp), the chamber fluid's effective bulk modulus beta_e(P).
q_o = _law("q_o", 2, 2, "The orifice of eq. (25), signed and regularised: q_o(k, dp), dp the manifold's less the "
           "chamber's pressure.")
q_g = _law("q_g", 1, 1, "The pressure flow of the gaps across the piston, A to B: q_g(P_A - P_B).")
q_gl = _law("q_gl", 1, 1, "The gland's leakage, chamber to exhaust: q_gl(P - P_e).")
beta_e = _law("beta_e", 1, 1, "The chamber fluid's effective bulk modulus beta_e(P).")
LAWS = {"orifice": q_o, "piston_gap": q_g, "gland": q_gl, "modulus": beta_e}


def _symbols(names: str) -> tuple[sp.Symbol, ...]:
    return sp.symbols(names, real=True)


#: The state, the follower's kinematics and the ports' openings at the angle, and the constants of the operating
#: point: the names the printed kernels take.
P_A, P_B = _symbols("P_A P_B")
z, v, rise, ret = _symbols("z v rise ret")
V0, A, S, k, omega, P_s, P_e, drag = _symbols("V0 A S k omega P_s P_e drag")
STATE = (P_A, P_B)
INPUTS = (z, v, rise, ret, V0, A, S, k, omega, P_s, P_e, drag)

#: The law calls, named: the ports supply-A, exhaust-A, supply-B, exhaust-B, the gaps across (A to B), the
#: glands of A and of B, the moduli of A and of B: (law, its arguments in the state and the inputs).
CALLS = {
    "sA": (q_o, (k * rise, P_s - P_A)),
    "eA": (q_o, (k * ret, P_e - P_A)),
    "sB": (q_o, (k * ret, P_s - P_B)),
    "eB": (q_o, (k * rise, P_e - P_B)),
    "ab": (q_g, (P_A - P_B,)),
    "gA": (q_gl, (P_A - P_e,)),
    "gB": (q_gl, (P_B - P_e,)),
    "bA": (beta_e, (P_A,)),
    "bB": (beta_e, (P_B,)),
}


def _call(name: str) -> sp.Expr:
    law, args = CALLS[name]
    return law(*args)


def volumes() -> tuple[sp.Expr, sp.Expr, sp.Expr]:
    """V_A, V_B and dV_A/dtheta (= -dV_B/dtheta)."""
    return V0 + A * z, V0 + A * (S - z), A * v


def inflows() -> tuple[sp.Expr, sp.Expr]:
    """Q_A, Q_B: each chamber's net inflow (m**3/s)."""
    across = _call("ab") + drag * v  # A to B: the gaps' pressure flow and the walls' drag flow
    Q_A = _call("sA") + _call("eA") - across - _call("gA")
    Q_B = _call("sB") + _call("eB") + across - _call("gB")
    return Q_A, Q_B


@cache
def rhs() -> sp.Matrix:
    """(dP_A/dtheta, dP_B/dtheta): eq. (24) of the registry for each chamber, in the law functions."""
    eq24 = get(24).coherent.rhs
    names = {s.name: s for s in eq24.free_symbols}
    if set(names) != {"beta_f", "V", "Q", "omega", "dV_dtheta"}:
        raise RuntimeError(f"eq. 24 has the symbols {sorted(names)}")
    V_A, V_B, dV = volumes()
    Q_A, Q_B = inflows()
    rows = []
    for b, V, Q, dV_th in ((_call("bA"), V_A, Q_A, dV), (_call("bB"), V_B, Q_B, -dV)):
        values = {"beta_f": b, "V": V, "Q": Q, "omega": omega, "dV_dtheta": dV_th}
        rows.append(eq24.xreplace({names[key]: value for key, value in values.items()}))
    return sp.Matrix(rows)


@cache
def jacobian() -> sp.Matrix:
    """d(dP/dtheta)/d(P_A, P_B): sympy's differentiation of :func:`rhs`, the laws' derivatives their slopes."""
    return rhs().jacobian(STATE)


@cache
def law_symbols() -> tuple[dict, tuple[sp.Symbol, ...], tuple[sp.Symbol, ...]]:
    """({law call or its slope: symbol}, the values' symbols, the slopes' symbols): the call named ``sA`` is
    ``q_sA`` and its slope ``dq_sA`` (``b_A``, ``db_A`` for the moduli); in the order of :data:`CALLS`."""
    subs, values, slopes = {}, [], []
    for name, (law, args) in CALLS.items():
        stem = "b_" + name[1] if law is beta_e else "q_" + name
        value, slope = sp.Symbol(stem, real=True), sp.Symbol("d" + stem, real=True)
        subs[law(*args)] = value
        subs[law.slope(*args)] = slope
        values.append(value)
        slopes.append(slope)
    return subs, tuple(values), tuple(slopes)


def _in_symbols(m: sp.Matrix) -> list[sp.Expr]:
    subs = law_symbols()[0]
    out = [e.xreplace(subs) for e in m]
    for e in out:
        left = e.atoms(sp.Function)
        if left:
            raise RuntimeError(f"law calls not in CALLS: {left}")
    return out


@cache
def kernels() -> dict[str, tuple[tuple[sp.Symbol, ...], list[sp.Expr]]]:
    """{name: (arguments, expressions)} of the two kernels the solvers evaluate, the law calls as symbols:
    ``chamber_rhs`` (dP_A/dtheta, dP_B/dtheta) from the state, the inputs and the laws' values, and
    ``chamber_jac`` (J_AA, J_AB, J_BA, J_BB) from these and the laws' slopes."""
    _, values, slopes = law_symbols()
    return {"chamber_rhs": (STATE + INPUTS + values, _in_symbols(rhs())),
            "chamber_jac": (STATE + INPUTS + values + slopes, _in_symbols(jacobian()))}


#: The Python path's argument lists (:func:`lambdified`): the operating point's constants first (bound once), then
#: what changes with the angle and the state; each kernel reads a subset of :data:`INPUTS`.
PY_ARGS = {"law_args": ((k, P_s, P_e), (P_A, P_B, rise, ret)),
           "chamber_rhs": ((V0, A, S, omega, drag), (z, v)),
           "chamber_jac": ((V0, A, S, omega, drag), (z, v))}


@cache
def lambdified() -> dict:
    """The Python path's functions, lambdified (math, cse): ``law_args``, the arguments of each call of
    :data:`CALLS` (a flat list), and the kernels of :func:`kernels`, each of :data:`PY_ARGS` (the constants, then
    the rest) and then the laws' values (and slopes)."""
    _, values, slopes = law_symbols()
    exprs = {"law_args": [a for _, args in CALLS.values() for a in args], **{n: e for n, (_, e) in kernels().items()}}
    laws = {"law_args": (), "chamber_rhs": values, "chamber_jac": values + slopes}
    out = {}
    for name, (consts, changing) in PY_ARGS.items():
        args = consts + changing + laws[name]
        left = set().union(*(sp.sympify(e).free_symbols for e in exprs[name])) - set(args)
        if left:
            raise RuntimeError(f"{name} reads {sorted(map(str, left))}, not among its arguments")
        out[name] = sp.lambdify(args, exprs[name], "math", cse=True)
    return out


def system(*, kinematics, openings, orifice, piston_gap, gland, modulus, A: float, S: float, V0: float, k: float,
           omega: float, P_s: float, P_e: float, drag: float, orifice_value=None):
    """The Python path: ``(rhs, jac)``, ``(theta, P) -> [dP_A/dtheta, dP_B/dtheta]`` and
    ``(theta, P) -> [[J_AA, J_AB], [J_BA, J_BB]]``, lambdified from :func:`kernels`, the laws' numeric forms and the
    operating point bound in. The laws: ``kinematics(theta) -> (z, v)``, ``openings(theta) -> (rise, ret)`` (the open
    areas of supply-A/exhaust-B and exhaust-A/supply-B, m**2), and as (value, slope): ``orifice(k, dp)``,
    ``piston_gap(dp)`` (the sum of the gaps across), ``gland(dp)``, ``modulus(P)``; ``orifice_value(k, dp)``, the
    orifice's value alone, if given, is what the right-hand side calls (the slope is the Jacobian's only)."""
    if tuple(CALLS) != ("sA", "eA", "sB", "eB", "ab", "gA", "gB", "bA", "bB"):  # the order unpacked below
        raise RuntimeError(f"the law calls changed: {tuple(CALLS)}")
    bound = {"V0": V0, "A": A, "S": S, "k": k, "omega": omega, "P_s": P_s, "P_e": P_e, "drag": drag}
    for name, x in bound.items():
        if not math.isfinite(x):
            raise ValueError(f"{name} = {x}: the chamber system's constants must be finite")
    f = {name: functools.partial(fn, *(bound[c.name] for c in PY_ARGS[name][0])) for name, fn in lambdified().items()}
    law_args, chamber_rhs, chamber_jac = f["law_args"], f["chamber_rhs"], f["chamber_jac"]
    if orifice_value is None:
        def orifice_value(k, dp):
            return orifice(k, dp)[0]

    def rhs(th, P):
        P_A, P_B = P
        z, v = kinematics(th)
        rise, ret = openings(th)
        k1, dp1, k2, dp2, k3, dp3, k4, dp4, d_ab, d_gA, d_gB, p_A, p_B = law_args(P_A, P_B, rise, ret)
        return chamber_rhs(z, v, orifice_value(k1, dp1), orifice_value(k2, dp2), orifice_value(k3, dp3),
                           orifice_value(k4, dp4), piston_gap(d_ab)[0], gland(d_gA)[0], gland(d_gB)[0],
                           modulus(p_A)[0], modulus(p_B)[0])

    def jac(th, P):
        P_A, P_B = P
        z, v = kinematics(th)
        rise, ret = openings(th)
        k1, dp1, k2, dp2, k3, dp3, k4, dp4, d_ab, d_gA, d_gB, p_A, p_B = law_args(P_A, P_B, rise, ret)
        sA, eA, sB, eB = orifice(k1, dp1), orifice(k2, dp2), orifice(k3, dp3), orifice(k4, dp4)
        ab, gA, gB, bA, bB = piston_gap(d_ab), gland(d_gA), gland(d_gB), modulus(p_A), modulus(p_B)
        J = chamber_jac(z, v, sA[0], eA[0], sB[0], eB[0], ab[0], gA[0], gB[0], bA[0], bB[0],
                        sA[1], eA[1], sB[1], eB[1], ab[1], gA[1], gB[1], bA[1], bB[1])
        return [[J[0], J[1]], [J[2], J[3]]]

    return rhs, jac


def summed(laws):
    """The law ``dp -> (value, slope)`` of several in parallel (the gaps across the piston): their sums."""
    laws = tuple(laws)
    if len(laws) == 1:
        return laws[0]

    def law(dp):
        q = g = 0.0
        for f in laws:
            dq, dg = f(dp)
            q, g = q + dq, g + dg
        return q, g

    return law


def value_and_slope(args, expr, var):
    """``expr`` of ``args`` and its derivative in ``var`` lambdified (math, cse) into one function returning
    (value, slope): the numeric form of a law given in sympy (the orifice of eq. 25, for one)."""
    return sp.lambdify(args, (expr, sp.diff(expr, var)), "math", cse=True)
