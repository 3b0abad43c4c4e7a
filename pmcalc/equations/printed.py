"""The paper's printed equations, transcribed as typed, for checking only.

pmcalc never computes with these: they are the yardstick that the derived
forms of :mod:`pmcalc.equations` must equal (tests and the report show the
difference simplifying to zero). Where the paper has a slip, the transcription
keeps the paper's intent and the slip is listed in :data:`ERRATA`.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from ..core.symbols import sym


def printed(number: int) -> sp.Eq:
    """The paper's printed form of equation ``number`` (the last form on its line)."""
    E_s, T, d_b, delta, eps = (sym(k) for k in ("E_s", "T", "d_b", "delta", "epsilon"))
    ROP, N_m, P_m = sym("ROP"), sym("N_m"), sym("P_m")
    forms = {
        1: sp.Eq(E_s, 8 * T / (d_b**2 * delta)),
        2: sp.Eq(T, (d_b**2 / 8 * eps) * delta),
        3: sp.Eq(delta, ROP / (60 * N_m)),  # [ft/rev]
        4: sp.Eq(P_m, 2 * sp.pi * T * N_m / (60 * 550)),  # [hp]
        **_section4()[0],
        **_section5(),
    }
    try:
        return forms[number]
    except KeyError:
        raise ValueError(f"no transcription of equation {number}") from None


def printed_alternates(number: int) -> list[sp.Eq]:
    """Further printed forms on the same line (eq. 3 in in/rev)."""
    delta, ROP, N_m = sym("delta"), sym("ROP"), sym("N_m")
    return {3: [sp.Eq(delta, ROP / (5 * N_m))], **_section4()[1]}.get(number, [])


def _section4() -> tuple[dict, dict]:
    """Eqs. 5-15 as printed (last form on the line) and the earlier forms on the same line."""
    z, S, theta, beta, m, r = (sym(k) for k in ("z", "S", "theta", "beta", "m", "r"))
    v, a, phi, slope, s = sym("v"), sym("a"), sym("phi"), sym("dz_ds"), sym("s")
    p_1, p_2, A_p, F_R, m_p, zdd = (sym(k) for k in ("p_1", "p_2", "A_p", "F_R", "m_p", "zddot"))
    F_A, F_T, N, mu, T = (sym(k) for k in ("F_A", "F_T", "N", "mu", "T"))
    sin, cos, tan, atan, pi = sp.sin, sp.cos, sp.tan, sp.atan, sp.pi
    last = {
        5: sp.Eq(z, S / 2 * (1 - cos(m * theta))),
        6: sp.Eq(v, m * S / 2 * sin(m * theta)),
        7: sp.Eq(a, m**2 * S / 2 * cos(m * theta)),
        8: sp.Eq(slope, sp.Derivative(z, theta) * sp.Derivative(theta, s)),
        9: sp.Eq(phi, atan(m * S / (2 * r) * sin(m * theta))),  # the paper prints s for S: ERRATA
        10: sp.Eq(p_1 * A_p - p_2 * A_p - F_R - m_p * zdd, 0),
        11: sp.Eq(F_R, A_p * (p_1 - p_2) - m_p * zdd),
        12: sp.Eq(N, F_A / (cos(phi) + mu * sin(phi))),
        13: sp.Eq(F_T, N * (sin(phi) - mu * cos(phi))),
        14: sp.Eq(F_T, F_A * (tan(phi) - mu) / (1 + mu * tan(phi))),
        15: sp.Eq(T, F_A * r * (tan(phi) - mu) / (1 + mu * tan(phi))),
    }
    earlier = {
        5: [sp.Eq(z, S / 2 * (1 - cos(pi * theta / beta)))],
        6: [sp.Eq(v, pi * S / (2 * beta) * sin(pi * theta / beta))],
        7: [sp.Eq(a, pi**2 * S / (2 * beta**2) * cos(pi * theta / beta))],
        9: [sp.Eq(phi, atan(pi * S / (2 * beta * r) * sin(pi * theta / beta)))],
        14: [sp.Eq(F_T, F_A * (sin(phi) - mu * cos(phi)) / (cos(phi) + mu * sin(phi)))],
        15: [sp.Eq(T, F_T * r)],
    }
    return last, earlier


def _section5() -> dict:
    """Eqs. 16-25 as printed (the last form on each line; eq. 18 without its loose '= 0')."""
    M, rho, V, Mdot, Q, P, P_b = (sym(k) for k in ("M", "rho", "V", "Mdot", "Q", "P", "P_b"))
    beta, dP_drho, dP, dV, drho = (sym(k) for k in ("beta_f", "dP_drho", "dP_dt", "dV_dt", "drho_dt"))
    omega, dP_th, dV_th, C_d, A_0 = (sym(k) for k in ("omega", "dP_dtheta", "dV_dtheta", "C_d", "A_0"))
    return {
        16: sp.Eq(M, rho * V),
        17: sp.Eq(Mdot, drho * V + rho * dV),
        18: sp.Eq(Mdot, rho * Q),
        19: sp.Eq(beta, rho * dP_drho),
        20: sp.Eq(rho * Q, rho / beta * dP * V + rho * dV),
        21: sp.Eq(rho / beta * dP * V, rho * (Q - dV)),
        22: sp.Eq(dP, beta / V * (Q - dV)),
        23: sp.Eq(dP_th * omega, beta / V * (Q - dV_th * omega)),
        24: sp.Eq(dP_th, beta / V * (Q / omega - dV_th)),
        25: sp.Eq(Q, C_d * A_0 * sp.sqrt(2 * sp.Abs((P_b - P) / rho))),
    }


ERRATA = [
    ("3", "N appears where the rotary speed N_m is meant (the text then names N_m)."),
    ("3", "delta is said to be in ft/rev after eq. 1, while the nomenclature and eq. 3's "
          "second form use in/rev; pmcalc carries the unit explicitly."),
    ("9", "a lower-case s (the circular distance) is printed where the stroke S is meant, in both "
          "forms; with s the angle would grow along the track. The transcription uses S."),
    ("6-7", "v and a are derivatives with respect to the rotor angle (per radian), although the "
            "nomenclature calls them piston velocity and acceleration; eq. 10's z-double-dot is the "
            "time derivative, a omega^2 at constant rotor speed."),
    ("12-13", "'horizontal' and 'vertical' follow the power-screw figure of Shigley and Mitchell, "
              "where the load is vertical; for the piston, eq. 12 is along the piston axis and eq. 13 "
              "along the circumference. The caption of Figure 12 itself renames F to F_A and P to F_T."),
    ("18", "'= Mdot_in - Mdot_out = 0' is loose: what is zero is the balance dM/dt - (Mdot_in - Mdot_out); "
           "dM/dt itself is rho Q, Q the net volume inflow, and is zero only at a steady state."),
    ("23", "the paper prints dP/dt = dP/dtheta dtheta/dt on the left; the form transcribed is its last, "
           "with dtheta/dt = omega."),
]


@dataclass(frozen=True)
class PrintedCheck:
    """The derived forms of an equation against the paper's printed ones: the residues and the verdict."""

    number: int
    residues: tuple
    same_subject: bool

    @property
    def equal(self) -> bool:
        return self.same_subject and all(r == 0 for r in self.residues)


def check(number: int) -> PrintedCheck:
    """Derived minus printed, simplified by sympy, for the printed form and each alternate of eq. ``number``."""
    from .registry import get

    eq = get(number)
    derived = [eq.printed] + [alt for alt, _ in eq.alternates]
    paper = [printed(number)] + printed_alternates(number)
    residues = tuple(sp.simplify(d.rhs - p.rhs) for d, p in zip(derived, paper, strict=True))
    return PrintedCheck(number, residues, all(d.lhs == p.lhs for d, p in zip(derived, paper, strict=True)))
