"""Equations 5-15 of the paper (section 4, the axial piston motor module).

Eq. 5 (the harmonic cam law) is stated; eqs. 6-7 are its derivatives with
respect to the rotor angle, by sympy; eq. 8 is the chain rule with the circular
distance s = r theta and eq. 9 the pressure angle that follows from it. Eq. 10
is the piston's force balance and eq. 11 its solution for the cam reaction.
Eqs. 12-13 are the force balances at the ball/track contact (the power-screw
analysis of Shigley and Mitchell 1983), eq. 14 eliminates the normal force from
them and eq. 15 is the torque of the tangential force at the cam radius.

Besides the numbered equations this module derives the relations the paper
uses without numbering them: the rise laws of Mabie and Ocvirk (1978)
(harmonic, cycloidal, 3-4-5 polynomial) from their boundary conditions, the time
rates of the piston at constant rotor speed, and the ideal mean torque of a
double-acting module.
"""

from __future__ import annotations

from functools import cache

import sympy as sp

from ..core.symbols import sym
from .registry import PaperEquation, Step, get, register

KINEMATICS = "4.2 Kinematic Response"
FORCES = "4.3 Piston Force Balance"
TORQUE = "4.4 Rotor Torque Generation"


def _m_form(expr: sp.Expr) -> sp.Expr:
    """``expr`` with the rise angle beta replaced by pi/m (m harmonics per revolution)."""
    return expr.subs(sym("beta"), sp.pi / sym("m"))


@register(5)
def _eq5() -> PaperEquation:
    z, S, theta, beta, m = (sym(k) for k in ("z", "S", "theta", "beta", "m"))
    # Mabie and Ocvirk's simple harmonic rise: the follower is the projection of a
    # point on a circle of diameter S turning through pi while the cam turns beta.
    stated = sp.Eq(z, S / 2 * (1 - sp.cos(sp.pi * theta / beta)))
    in_m = sp.Eq(z, _m_form(stated.rhs))
    return PaperEquation(
        number=5, section=KINEMATICS, title="harmonic displacement of the piston",
        coherent=in_m, printed=in_m, alternates=((stated, {}),),
        steps=(
            Step("harmonic rise through the stroke $S$ while the rotor turns $\\beta$", stated),
            Step("$m = \\pi/\\beta$ harmonics per revolution", in_m),
        ),
        basis="Simple harmonic cam motion (Mabie and Ocvirk 1978).",
    )


def _derivative(number: int, source: int, subject: str, title: str, what: str) -> PaperEquation:
    theta = sym("theta")
    lhs = sym(subject)
    prior = get(source)
    in_beta = sp.Eq(lhs, sp.diff(prior.alternate.rhs, theta))
    in_m = sp.Eq(lhs, sp.diff(prior.coherent.rhs, theta))
    if sp.simplify(_m_form(in_beta.rhs) - in_m.rhs) != 0:
        raise RuntimeError(f"eq. {number}: the beta and m forms disagree")
    return PaperEquation(
        number=number, section=KINEMATICS, title=title,
        coherent=in_m, printed=in_m, alternates=((in_beta, {}),),
        steps=(
            Step(f"differentiate eq. ({source}) ($\\beta$ form) with respect to the rotor angle", in_beta),
            Step(f"the same for the $m$ form of eq. ({source}); it equals the $\\beta$ form with "
                 "$\\beta = \\pi/m$", in_m),
        ),
        basis=f"{what} with respect to the rotor angle (per radian), as the paper defines it.",
    )


@register(6)
def _eq6() -> PaperEquation:
    return _derivative(6, 5, "v", "piston velocity per radian", "First derivative of the displacement")


@register(7)
def _eq7() -> PaperEquation:
    return _derivative(7, 6, "a", "piston acceleration per radian squared", "Second derivative of the displacement")


@register(8)
def _eq8() -> PaperEquation:
    z, theta, s, r, v, slope = (sym(k) for k in ("z", "theta", "s", "r", "v", "dz_ds"))
    chain = sp.Eq(slope, sp.Derivative(z, theta) * sp.Derivative(theta, s))
    # s = r theta is the arc length at the cam radius, so theta = s/r.
    dtheta_ds = sp.diff(sp.solve(sp.Eq(s, r * theta), theta)[0], s)
    coherent = sp.Eq(slope, chain.rhs.xreplace({sp.Derivative(theta, s): dtheta_ds,
                                                sp.Derivative(z, theta): v}))
    # Cross-check: differentiate eq. 5 written in s directly, then return to theta.
    z_of_s = get(5).coherent.rhs.subs(theta, s / r)
    direct = sp.Eq(slope, sp.diff(z_of_s, s).subs(s, r * theta))
    if sp.simplify(coherent.rhs.subs(v, get(6).coherent.rhs) - direct.rhs) != 0:
        raise RuntimeError("eq. 8: the chain rule and the direct derivative disagree")
    return PaperEquation(
        number=8, section=KINEMATICS, title="slope of the cam track by the chain rule",
        coherent=coherent, printed=chain,
        steps=(
            Step("chain rule for the track slope", chain),
            Step("$s = r\\theta$ at the cam radius, so $d\\theta/ds = 1/r$; $dz/d\\theta = v$ (eq. 6)", coherent),
            Step("check: eq. (5) written in $s$ and differentiated directly, then $s = r\\theta$", direct),
        ),
        basis="Chain rule; the track is the cam surface unrolled at the cam radius r.",
    )


def pressure_angle_relation() -> sp.Eq:
    """phi = atan(v / r): the pressure angle of any cam law (Figure 9 with eq. 8)."""
    return sp.Eq(sym("phi"), sp.atan(get(8).coherent.rhs))


@register(9)
def _eq9() -> PaperEquation:
    phi, slope, v = sym("phi"), sym("dz_ds"), sym("v")
    definition = sp.Eq(phi, sp.atan(slope))
    general = pressure_angle_relation()
    in_beta = sp.Eq(phi, general.rhs.subs(v, get(6).alternate.rhs))
    in_m = sp.Eq(phi, general.rhs.subs(v, get(6).coherent.rhs))
    return PaperEquation(
        number=9, section=KINEMATICS, title="pressure angle of the harmonic track",
        coherent=in_m, printed=in_m, alternates=((in_beta, {}),),
        steps=(
            Step("the inclination of the track is $\\tan^{-1}(dz/ds)$ (Figure 9)", definition),
            Step("$dz/ds = v/r$ from eq. (8)", general),
            Step("$v$ from eq. (6), $\\beta$ form", in_beta),
            Step("$v$ from eq. (6), $m$ form", in_m),
        ),
        basis="Pressure angle as the inclination of the unrolled track (Mabie and Ocvirk 1978).",
    )


@register(10)
def _eq10() -> PaperEquation:
    p_1, p_2, A_p, F_R, m_p, zdd = (sym(k) for k in ("p_1", "p_2", "A_p", "F_R", "m_p", "zddot"))
    balance = sp.Eq(p_1 * A_p - p_2 * A_p - F_R - m_p * zdd, 0)
    return PaperEquation(
        number=10, section=FORCES, title="axial force balance on the piston",
        coherent=balance, printed=balance,
        steps=(Step("pressure on both lands, the cam reaction and the inertia of the piston "
                    "(piston friction neglected)", balance),),
        basis="Newton's second law along the piston axis (Figure 11).",
    )


@register(11)
def _eq11() -> PaperEquation:
    F_R, A_p, p_1, p_2 = (sym(k) for k in ("F_R", "A_p", "p_1", "p_2"))
    solved = sp.Eq(F_R, sp.solve(get(10).coherent, F_R)[0])
    factored = sp.Eq(F_R, sp.collect(sp.expand(solved.rhs), A_p))
    return PaperEquation(
        number=11, section=FORCES, title="load reaction at the harmonic drive",
        coherent=factored, printed=factored,
        steps=(Step("solve eq. (10) for the reaction $F_R$", solved),
               Step("collect the piston area", factored)),
        basis="Eq. (10) solved for F_R.",
    )


def time_rates() -> tuple[sp.Eq, sp.Eq]:
    """zdot = v omega and zddot = a omega^2: the chain rule at constant rotor speed.

    The paper's v and a (eqs. 6-7) are per radian; eq. 10 needs the acceleration
    in time. With theta(t) and d(theta)/dt = omega constant, sympy differentiates
    z(theta(t)) and the derivatives are renamed v, a, omega.
    """
    t, omega, v, a = sym("t"), sym("omega"), sym("v"), sym("a")
    Z = sp.Function("z")
    th = sp.Function("theta")(t)
    names = {sp.Derivative(Z(th), (th, 2)): a, sp.Derivative(Z(th), th): v,
             sp.Derivative(th, (t, 2)): 0, sp.Derivative(th, t): omega}
    zdot = sp.diff(Z(th), t).xreplace(names)
    zddot = sp.diff(Z(th), t, 2).xreplace(names)
    return sp.Eq(sym("zdot"), zdot), sp.Eq(sym("zddot"), zddot)


@register(12)
def _eq12() -> PaperEquation:
    N = sym("N")
    balance = axial_balance()
    solved = sp.Eq(N, sp.solve(balance, N)[0])
    return PaperEquation(
        number=12, section=TORQUE, title="normal force at the ball transfer",
        coherent=solved, printed=solved,
        steps=(Step("forces along the piston axis: the axial load against the normal force "
                    "and the friction $\\mu N$ along the track", balance),
               Step("solve for the normal force", solved)),
        basis="Power-screw analysis of Shigley and Mitchell (1983), the track unrolled (Figure 12).",
    )


def axial_balance() -> sp.Eq:
    """The force balance along the piston axis at the contact (first part of eq. 12)."""
    F_A, N, phi, mu = (sym(k) for k in ("F_A", "N", "phi", "mu"))
    return sp.Eq(F_A - N * sp.cos(phi) - mu * N * sp.sin(phi), 0)


def tangential_balance() -> sp.Eq:
    """The force balance along the track's circumference (first part of eq. 13)."""
    F_T, N, phi, mu = (sym(k) for k in ("F_T", "N", "phi", "mu"))
    return sp.Eq(F_T - N * sp.sin(phi) + mu * N * sp.cos(phi), 0)


@register(13)
def _eq13() -> PaperEquation:
    F_T = sym("F_T")
    balance = tangential_balance()
    solved = sp.Eq(F_T, sp.factor(sp.solve(balance, F_T)[0], sym("N")))
    return PaperEquation(
        number=13, section=TORQUE, title="tangential force on the harmonic drive",
        coherent=solved, printed=solved,
        steps=(Step("forces along the circumference: the tangential load against the normal "
                    "force and the friction", balance),
               Step("solve for the tangential force", solved)),
        basis="Power-screw analysis of Shigley and Mitchell (1983).",
    )


@register(14)
def _eq14() -> PaperEquation:
    F_T, N, phi = sym("F_T"), sym("N"), sym("phi")
    both = sp.solve([axial_balance(), tangential_balance()], [N, F_T], dict=True)
    if len(both) != 1:
        raise RuntimeError("eqs. 12-13 do not determine N and F_T uniquely")
    sincos = sp.Eq(F_T, sp.factor(both[0][F_T]))
    num, den = sp.fraction(sp.together(sincos.rhs))
    # Divide top and bottom by cos(phi); trigsimp turns sin/cos into tan.
    c = sp.cos(phi)
    in_tan = sp.Eq(F_T, sp.trigsimp(sp.expand(num / c)) / sp.trigsimp(sp.expand(den / c)))
    return PaperEquation(
        number=14, section=TORQUE, title="tangential force from the axial force",
        coherent=in_tan, printed=in_tan, alternates=((sincos, {}),),
        steps=(
            Step("solve the balances of eqs. (12) and (13) together for $N$ and $F_T$", sincos),
            Step("divide numerator and denominator by $\\cos\\phi$", in_tan),
        ),
        basis="Eqs. (12)-(13); Shigley and Mitchell (1983) for the power screw lowering its load.",
    )


@register(15)
def _eq15() -> PaperEquation:
    T, F_T, r = sym("T"), sym("F_T"), sym("r")
    moment = sp.Eq(T, F_T * r)
    torque = sp.Eq(T, moment.rhs.subs(F_T, get(14).coherent.rhs))
    return PaperEquation(
        number=15, section=TORQUE, title="torque on the harmonic drive",
        coherent=torque, printed=torque, alternates=((moment, {}),),
        steps=(Step("moment of the tangential force at the ball contact radius $r = d/2$", moment),
               Step("$F_T$ from eq. (14)", torque)),
        basis="Torque of the tangential contact force about the rotor axis.",
    )


# --- cam laws of Mabie and Ocvirk (1978), normalised: f(u) rises from 0 to 1 as u goes 0 -> 1 ---

LAWS = ("harmonic", "cycloidal", "polynomial345")


@cache
def rise_law(law: str) -> tuple[sp.Expr, tuple[Step, ...]]:
    """The normalised rise f(u) = z/S, u = theta/beta, of a cam law, and its derivation.

    harmonic: eq. (5) itself; cycloidal: acceleration one full sine wave over the
    rise, integrated twice with zero displacement and velocity at u = 0 and full
    rise at u = 1; 3-4-5 polynomial: the quintic with displacement, velocity and
    acceleration prescribed at both ends (Mabie and Ocvirk 1978).
    """
    u, f = sym("u"), sp.Symbol("f")
    if law == "harmonic":
        z5 = get(5).alternate.rhs
        expr = sp.simplify((z5 / sym("S")).subs(sym("theta"), sym("beta") * u))
        return expr, (Step("eq. (5) with $\\theta = \\beta u$, divided by the stroke", sp.Eq(f, expr)),)
    if law == "cycloidal":
        c, c1, c2 = sp.symbols("C c_1 c_2")
        accel = c * sp.sin(2 * sp.pi * u)
        vel = sp.integrate(accel, u) + c1
        disp = sp.integrate(vel, u) + c2
        conditions = [sp.Eq(disp.subs(u, 0), 0), sp.Eq(vel.subs(u, 0), 0), sp.Eq(disp.subs(u, 1), 1)]
        constants = sp.solve(conditions, [c, c1, c2], dict=True)[0]
        expr = sp.expand(disp.subs(constants))
        return expr, (
            Step("acceleration one sine wave over the rise", sp.Eq(sp.Derivative(f, u, 2), accel)),
            Step("integrate twice; $f(0) = 0$, $f'(0) = 0$, $f(1) = 1$ fix the constants", sp.Eq(f, expr)),
        )
    if law == "polynomial345":
        cs = sp.symbols("c_0:6")
        poly = sum(ck * u**k for k, ck in enumerate(cs))
        conditions = []
        for at, values in ((0, (0, 0, 0)), (1, (1, 0, 0))):
            for order, value in enumerate(values):
                conditions.append(sp.Eq(sp.diff(poly, u, order).subs(u, at), value))
        constants = sp.solve(conditions, cs, dict=True)[0]
        expr = sp.expand(poly.subs(constants))
        return expr, (
            Step("a quintic in $u$", sp.Eq(f, poly)),
            Step("$f = 0, f' = 0, f'' = 0$ at $u = 0$ and $f = 1, f' = 0, f'' = 0$ at $u = 1$", sp.Eq(f, expr)),
        )
    raise ValueError(f"law = {law!r} is not a cam law; valid: {', '.join(LAWS)}")


def law_kinematics(law: str) -> tuple[sp.Expr, sp.Expr, sp.Expr]:
    """z, v = dz/dtheta and a = d2z/dtheta2 on the rise (0 <= theta <= beta = pi/m), by sympy."""
    theta, S, m = sym("theta"), sym("S"), sym("m")
    f, _ = rise_law(law)
    z = S * f.subs(sym("u"), theta * m / sp.pi)
    v = sp.diff(z, theta)
    return z, v, sp.diff(v, theta)


def ideal_mean_torque() -> tuple[sp.Eq, sp.Eq, tuple[Step, ...]]:
    """Mean torque of a double-acting module without friction or inertia, and its displacement.

    Every stroke (2m per revolution) the pressure dp on the area A_p does the work
    dp A_p S (the integral of eq. 6 over a rise is S); the mean torque is the work of
    one revolution over 2 pi, i.e. dp D / (2 pi) with D = 2 m A_p S per revolution.
    """
    theta, beta, S, m = sym("theta"), sym("beta"), sym("S"), sym("m")
    dp, A_p, D, T_bar = sym("p_1") - sym("p_2"), sym("A_p"), sym("D_p"), sym("T_bar")
    v_beta = get(6).alternate.rhs
    stroke_work = sp.integrate(dp * A_p * v_beta, (theta, 0, beta))
    per_rev = 2 * m * stroke_work
    displacement = sp.Eq(D, 2 * m * A_p * S)
    mean = sp.Eq(T_bar, sp.simplify(per_rev / (2 * sp.pi)))
    in_d = sp.Eq(T_bar, mean.rhs.subs(S, D / (2 * m * A_p)))
    steps = (
        Step("work of one stroke: $\\int_0^\\beta (p_1 - p_2) A_p v\\,d\\theta$ with $v$ of eq. (6)",
             sp.Eq(sp.Symbol("W"), stroke_work)),
        Step("2m strokes per revolution (double-acting piston), over $2\\pi$", mean),
        Step("ideal displacement per revolution", displacement),
        Step("in terms of the displacement", in_d),
    )
    return displacement, in_d, steps


def displacement_relation() -> sp.Eq:
    """D_p = 2 m A_p S: the ideal displacement per revolution of a double-acting module."""
    return ideal_mean_torque()[0]


def mean_torque_relation() -> sp.Eq:
    """T_bar = (p_1 - p_2) D_p / (2 pi): the ideal mean torque, the work of a revolution over 2 pi."""
    return ideal_mean_torque()[1]


def annulus_area() -> sp.Eq:
    """A_p = pi (d_l^2 - d_r^2) / 4: the annular piston between the liner bore and the rotor."""
    return sp.Eq(sym("A_p"), sp.pi * (sym("d_l") ** 2 - sym("d_r") ** 2) / 4)
