"""The rotary piston module of the paper's sec. 6, in sympy: geometry, kinematics and the block diagrams.

The paper gives Figures 15-19 as captions and the symbols in its nomenclature; the
relations are derived here. The module (Figure 15): a rotary piston of n_b blades
turns back and forth through its stroke alpha in an annulus between the radii r_1 and
r_2, divided by n_b stationary vanes into n_b sectors, each split by a blade into two
chambers (n_c = 2 n_b). The rotary piston turns a power screw of radius r_ps and lead
angle lambda_ps (a helical, non-reversing track), which moves a ring axially; the ring
drives the harmonic drive (n harmonics, cam radius r) and so the rotor, as the axial
piston does in sec. 4.

Stated: the geometry (blade area, sector area, packing of blades and vanes), the
screw's lead and the force balances of the screw (the screw drives its load, Shigley's
power screw raising a load) and of the harmonic drive (eqs. 12-15, the load drives it).
Derived: the pressure centroid of a blade, the rotary piston torque and speed, the ring
speed and force, each block's gain (Figures 16-17), the power-screw efficiency, the
stroke that keeps the pressure angle (more harmonics, smaller amplitude), the cycle
means (mean speed Q / D, mean torque dp D / (2 pi)) and the periods.
"""

from __future__ import annotations

from functools import cache

import sympy as sp

from ..core.symbols import sym
from .registry import Step, get

# Symbols used throughout
r_1, r_2, L_b, n_b, n, alpha = (sym(k) for k in ("r_1", "r_2", "L_b", "n_b", "n", "alpha"))
r_ps, lam, mu_ps, mu, r, dp = (sym(k) for k in ("r_ps", "lambda_ps", "mu_ps", "mu", "r", "Delta_p_m"))


def blade_area() -> sp.Eq:
    """A_b = (r_2 - r_1) L_b: a blade spans the annulus radially over its axial length."""
    return sp.Eq(sym("A_b"), (r_2 - r_1) * L_b)


def pressure_centroid() -> sp.Eq:
    """r_b = int r dr / int dr over the blade: uniform pressure acts at mid-radius, (r_1 + r_2)/2 (by sympy)."""
    x = sp.Symbol("x", positive=True)
    return sp.Eq(sym("r_b_blade"), sp.simplify(sp.integrate(x, (x, r_1, r_2)) / sp.integrate(1, (x, r_1, r_2))))


def sector_area() -> sp.Eq:
    """A_s = (pi / n_b)(r_2^2 - r_1^2): one of the n_b sectors the vanes divide the annulus into."""
    return sp.Eq(sym("A_s"), sp.pi / n_b * (r_2**2 - r_1**2))


def stroke_limit() -> sp.Eq:
    """alpha_max = 2 pi / n_b - (t_b + t_v) / r_1: a blade swings in its sector less the angle a blade and a
    vane take at the inner radius, where they subtend the most."""
    return sp.Eq(sym("alpha_max"), 2 * sp.pi / n_b - (sym("t_b") + sym("t_v")) / r_1)


def chamber_area() -> sp.Eq:
    """A_c = alpha (r_2^2 - r_1^2) / 2: the annular sector a blade sweeps in one stroke (the chamber at full
    stroke; the two chambers of a blade always add up to it, plus dead space)."""
    return sp.Eq(sym("A_c"), alpha * (r_2**2 - r_1**2) / 2)


def chambers() -> sp.Eq:
    """n_c = 2 n_b: each blade splits its sector into a pressure and a return chamber."""
    return sp.Eq(sym("n_c"), 2 * n_b)


def total_area() -> sp.Eq:
    """A_t = n_b A_c: the swept area of all chambers (both chambers of every blade)."""
    return sp.Eq(sym("A_t"), n_b * chamber_area().rhs)


def total_volume() -> sp.Eq:
    """V_T = A_t L_b: the volume swept by all blades in one stroke."""
    return sp.Eq(sym("V_T"), total_area().rhs * L_b)


def displacement() -> sp.Eq:
    """D_p = 2 n V_T per revolution: 2n strokes per rotor revolution (n rise-return cycles of the harmonic drive)."""
    return sp.Eq(sym("D_p"), 2 * n * total_volume().rhs)


@cache
def rotary_piston_torque() -> sp.Eq:
    """T_RP = n_b dp A_b r_b = n_b dp L_b (r_2^2 - r_1^2) / 2: the blade forces at their pressure centroid."""
    torque = n_b * dp * blade_area().rhs * pressure_centroid().rhs
    return sp.Eq(sym("T_RP"), sp.factor(sp.expand(torque)))


@cache
def volume_rate() -> sp.Eq:
    """dV/dpsi = n_b A_b r_b: the rate at which the pressure chambers grow with the rotary piston angle psi,
    by sympy from the swept sector n_b psi (r_2^2 - r_1^2) L_b / 2."""
    psi = sym("psi")
    swept = n_b * psi * (r_2**2 - r_1**2) / 2 * L_b
    rate = sp.diff(swept, psi)
    check = n_b * blade_area().rhs * pressure_centroid().rhs
    if sp.simplify(rate - check) != 0:
        raise RuntimeError("volume rate is not n_b A_b r_b")
    return sp.Eq(sp.Symbol("dV_dpsi"), sp.factor(rate))


@cache
def screw_force_balance() -> tuple[sp.Eq, sp.Eq]:
    """The power screw drives its load: the ring's axial force F_A and the tangential force F_T,PS at r_ps
    against the normal force N on the thread inclined at the lead angle, friction opposing the sliding
    (Shigley and Mitchell 1983, raising a load). Returns the two balances, each = 0."""
    N, F_A, F_T = sym("N"), sym("F_A"), sym("F_T_PS")
    axial = sp.Eq(N * sp.cos(lam) - mu_ps * N * sp.sin(lam) - F_A, 0)
    tangential = sp.Eq(F_T - N * sp.sin(lam) - mu_ps * N * sp.cos(lam), 0)
    return axial, tangential


@cache
def ring_force() -> sp.Eq:
    """F_A = F_T,PS (1 - mu_ps tan lambda) / (tan lambda + mu_ps): the two screw balances solved for F_A."""
    N, F_A, F_T = sym("N"), sym("F_A"), sym("F_T_PS")
    axial, tangential = screw_force_balance()
    sol = sp.solve([axial, tangential], [N, F_A], dict=True)[0]
    ratio = sp.simplify(sol[F_A] / F_T)
    # Dividing numerator and denominator by cos(lambda), as eq. (14) does:
    form = (1 - mu_ps * sp.tan(lam)) / (sp.tan(lam) + mu_ps)
    if sp.simplify(sp.expand_trig(ratio - form).rewrite(sp.cos)) != 0:
        raise RuntimeError(f"screw force ratio {ratio} is not {form}")
    return sp.Eq(F_A, F_T * form)


@cache
def screw_efficiency() -> sp.Eq:
    """eta_ps = F_A dz / (F_T,PS r_ps dpsi) = tan lambda (1 - mu_ps tan lambda) / (tan lambda + mu_ps)."""
    F_T = sym("F_T_PS")
    work_out = ring_force().rhs * r_ps * sp.tan(lam)  # F_A times the ring travel per radian of screw
    work_in = F_T * r_ps
    return sp.Eq(sym("eta_ps"), sp.simplify(work_out / work_in))


def self_locking_lead() -> sp.Expr:
    """The lead angle at and past which the screw cannot drive its load: 1 - mu_ps tan lambda = 0."""
    return sp.pi / 2 - sp.atan(mu_ps)


def ring_stroke() -> sp.Eq:
    """S = r_ps tan(lambda) alpha: the ring travel while the rotary piston turns its stroke."""
    return sp.Eq(sym("S"), r_ps * sp.tan(lam) * alpha)


@cache
def amplitude_for_pressure_angle() -> sp.Eq:
    """S = 2 r tan(phi_max) / n: the harmonic-drive amplitude that keeps the maximum pressure angle phi_max
    (eq. 9 at its peak) with n harmonics. More harmonics, proportionally smaller amplitude, the same angle."""
    phi = sym("phi")
    peak = get(9).coherent.rhs.subs(sym("theta"), sp.pi / (2 * sym("m"))).subs(sym("m"), n)
    S = sym("S")
    return sp.Eq(S, sp.solve(sp.Eq(sp.tan(phi), sp.tan(peak)), S)[0])


def _in_primitives(expr: sp.Expr) -> sp.Expr:
    """``expr`` with A_b, r_b and S replaced by the relations that define them (geometry and lead)."""
    return expr.subs({sym("A_b"): blade_area().rhs, sym("r_b_blade"): pressure_centroid().rhs,
                      sym("S"): ring_stroke().rhs})


def speed_blocks() -> dict[str, sp.Expr]:
    """The gains of Figure 16, flow to rotor speed: Q -> omega_RP -> ring speed -> rotor speed (cycle mean),
    in the module's symbols (A_b, r_b and S stand for their relations)."""
    return {
        "rotary piston": 1 / (n_b * sym("A_b") * sym("r_b_blade")),  # omega_RP = Q / (dV/dpsi)
        "power screw": r_ps * sp.tan(lam),  # ring speed = r_ps tan(lambda) omega_RP
        "harmonic drive": sp.pi / (n * sym("S")),  # the rotor turns pi/n while the ring travels S (mean)
    }


def torque_blocks() -> dict[str, sp.Expr]:
    """The gains of Figure 17, differential pressure to rotor torque (the harmonic drive as its cycle mean)."""
    F_A_over_F_T = ring_force().rhs / sym("F_T_PS")
    return {
        "blade": sym("A_b"),  # F_b = dp A_b
        "rotary piston": n_b * sym("r_b_blade"),  # T_RP = n_b r_b F_b
        "power screw": 1 / r_ps,  # F_T,PS = T_RP / r_ps
        "screw to ring": F_A_over_F_T,  # F_A, with the screw's friction
        "harmonic drive": sym("eta_hd") * n * sym("S") / (sp.pi * r),  # mean F_T,HD / F_A (eq. 14)
        "rotor": r,  # T = F_T,HD r (eq. 15)
    }


@cache
def mean_speed() -> sp.Eq:
    """omega = 2 pi Q / D_p: the product of the Figure 16 gains, by sympy (the mean rotor speed is Q / D)."""
    Q = sym("Q")
    product = sp.simplify(_in_primitives(Q * sp.prod(list(speed_blocks().values()))))
    ideal = 2 * sp.pi * Q / displacement().rhs
    if sp.simplify(product - ideal.subs(alpha, alpha)) != 0:
        raise RuntimeError(f"flow-to-speed chain {product} is not 2 pi Q / D = {sp.simplify(ideal)}")
    return sp.Eq(sym("omega"), product)


@cache
def mean_torque() -> sp.Eq:
    """T_bar = eta_ps eta_hd dp D_p / (2 pi): the product of the Figure 17 gains, by sympy."""
    product = sp.simplify(_in_primitives(dp * sp.prod(list(torque_blocks().values()))))
    eta_ps = screw_efficiency().rhs
    ideal = sym("eta_hd") * eta_ps * dp * displacement().rhs / (2 * sp.pi)
    if sp.simplify(product - ideal) != 0:
        raise RuntimeError(f"pressure-to-torque chain {product} is not eta dp D / (2 pi) = {sp.simplify(ideal)}")
    return sp.Eq(sym("T_bar"), sym("eta_ps") * sym("eta_hd") * dp * sym("D_p") / (2 * sp.pi))


def oscillation_frequency() -> sp.Eq:
    """f_p = n omega / (2 pi): the rotary piston swings out and back once per rise-return cycle, n per revolution."""
    return sp.Eq(sym("f_p"), n * sym("omega") / (2 * sp.pi))


def periods() -> tuple[sp.Eq, sp.Eq]:
    """t_t = 1 / f_p, the total cycle; t_p = t_t / 2, the pressure cycle (one stroke, pressure on one side)."""
    t_t = sp.Eq(sym("t_t"), 1 / oscillation_frequency().rhs)
    return t_t, sp.Eq(sym("t_p"), t_t.rhs / 2)


def derivation_steps() -> tuple[Step, ...]:
    """The derivation as the chapter shows it, in order."""
    return (
        Step("blade area", blade_area()),
        Step("pressure centroid of a blade: $\\int r\\,dr / \\int dr$ over $r_1 \\le r \\le r_2$", pressure_centroid()),
        Step("rotary piston torque: $n_b$ blades, $\\Delta p A_b$ at $r_b$", rotary_piston_torque()),
        Step("sector between two vanes", sector_area()),
        Step("stroke left by a blade and a vane (angles at the inner radius)", stroke_limit()),
        Step("chamber swept in one stroke", chamber_area()),
        Step("chambers of $n_b$ blades", chambers()),
        Step("all chambers", total_area()),
        Step("volume of all chambers", total_volume()),
        Step("displacement per revolution: $2n$ strokes", displacement()),
        Step("ring travel per stroke of the rotary piston", ring_stroke()),
        Step("the amplitude that keeps the maximum pressure angle of eq. (9) with $n$ harmonics",
             amplitude_for_pressure_angle()),
        Step("the screw drives the ring: force balances solved for $F_A$", ring_force()),
        Step("power-screw efficiency", screw_efficiency()),
        Step("Figure 16 gains multiplied: the mean rotor speed", mean_speed()),
        Step("Figure 17 gains multiplied: the mean rotor torque", mean_torque()),
        Step("oscillation frequency of the rotary piston", oscillation_frequency()),
        Step("total cycle period", periods()[0]),
        Step("pressure cycle period", periods()[1]),
    )
