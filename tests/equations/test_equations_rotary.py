"""The rotary module's relations (pmcalc.equations.rotary), derived by sympy, against hand forms and limits."""

import sympy as sp

from pmcalc.core.symbols import sym
from pmcalc.equations import rotary as eq


def test_pressure_centroid_is_mid_radius():
    assert sp.simplify(eq.pressure_centroid().rhs - (sym("r_1") + sym("r_2")) / 2) == 0


def test_rotary_piston_torque_and_volume_rate_agree():
    # T_RP = dp dV/dpsi: the work of the pressure on the volume swept is the work of the torque.
    t = eq.rotary_piston_torque().rhs
    assert sp.simplify(t - sym("Delta_p_m") * eq.volume_rate().rhs) == 0


def test_screw_force_limits():
    F_T, lam, mu = sym("F_T_PS"), sym("lambda_ps"), sym("mu_ps")
    ratio = eq.ring_force().rhs / F_T
    assert sp.simplify(ratio.subs(mu, 0) - 1 / sp.tan(lam)) == 0  # frictionless: F_A = F_T / tan(lambda)
    eta = eq.screw_efficiency().rhs
    assert sp.simplify(eta.subs(mu, 0)) == 1
    assert sp.simplify(eta.subs(lam, eq.self_locking_lead())) == 0  # locks at 90 deg - atan(mu)


def test_screw_efficiency_peaks_at_45_deg_less_half_the_friction_angle():
    lam, mu = sym("lambda_ps"), sym("mu_ps")
    eta = eq.screw_efficiency().rhs.subs(mu, sp.Rational(1, 10))
    best = sp.pi / 4 - sp.atan(sp.Rational(1, 10)) / 2
    assert abs(float(sp.diff(eta, lam).subs(lam, best))) < 1e-12


def test_means_multiply_out():
    assert eq.mean_speed().lhs == sym("omega")
    assert sp.simplify(eq.mean_speed().rhs - 2 * sp.pi * sym("Q") / eq.displacement().rhs) == 0
    assert eq.mean_torque().rhs == sym("eta_ps") * sym("eta_hd") * sym("Delta_p_m") * sym("D_p") / (2 * sp.pi)


def test_amplitude_halves_when_the_harmonics_double():
    S = eq.amplitude_for_pressure_angle().rhs
    assert sp.simplify(S.subs(sym("n"), 2 * sym("n")) - S / 2) == 0


def test_periods_of_the_oscillation():
    t_t, t_p = eq.periods()
    assert sp.simplify(t_t.rhs * eq.oscillation_frequency().rhs) == 1
    assert sp.simplify(t_p.rhs - t_t.rhs / 2) == 0
