"""Equations 5-15: derived forms equal the printed ones, units are consistent, derivations hold."""

import pytest
import sympy as sp

import pmcalc
from pmcalc import Q_
from pmcalc.core.symbols import info, sym
from pmcalc.equations import available, get
from pmcalc.equations.axial import ideal_mean_torque, law_kinematics, pressure_angle_relation, rise_law, time_rates
from pmcalc.equations.printed import ERRATA, printed, printed_alternates
from pmcalc.report.equations import check_printed

NUMBERS = list(range(5, 16))


@pytest.mark.parametrize("n", NUMBERS)
def test_derived_equals_printed(n):
    eq = get(n)
    assert eq.printed.lhs == printed(n).lhs
    assert sp.simplify(eq.printed.rhs - printed(n).rhs) == 0
    alternates = printed_alternates(n)
    assert len(eq.alternates) == len(alternates)
    for (alt, _), paper in zip(eq.alternates, alternates, strict=True):
        assert alt.lhs == paper.lhs and sp.simplify(alt.rhs - paper.rhs) == 0
    assert "equal to the paper's printed form" in check_printed(n)


def test_public_equations_available():
    assert set(NUMBERS) <= set(available())
    assert pmcalc.equation(6) == sp.Eq(sym("v"), sym("m") * sym("S") / 2 * sp.sin(sym("m") * sym("theta")))


def test_a_wrong_transcription_is_caught():
    # The paper's own slip (a lower-case s in eq. 9) is not the derived form.
    m, s, r, theta = sym("m"), sym("s"), sym("r"), sym("theta")
    slip = sp.atan(m * s / (2 * r) * sp.sin(m * theta))
    assert sp.simplify(get(9).printed.rhs - slip) != 0
    assert any(number == "9" for number, _ in ERRATA)
    # A sign slip in eq. 14's friction term does not simplify away either.
    F_A, phi, mu = sym("F_A"), sym("phi"), sym("mu")
    wrong = F_A * (sp.tan(phi) + mu) / (1 + mu * sp.tan(phi))
    assert sp.simplify(get(14).printed.rhs - wrong) != 0


def test_beta_and_m_forms_agree():
    beta, m = sym("beta"), sym("m")
    for n in (5, 6, 7, 9):
        in_beta = get(n).alternate.rhs
        assert sp.simplify(in_beta.subs(beta, sp.pi / m) - get(n).coherent.rhs) == 0


def test_eqs_6_7_are_derivatives_of_eq_5():
    theta = sym("theta")
    z = get(5).coherent.rhs
    assert sp.simplify(sp.diff(z, theta) - get(6).coherent.rhs) == 0
    assert sp.simplify(sp.diff(z, theta, 2) - get(7).coherent.rhs) == 0


def test_eq8_chain_rule_equals_direct_derivative():
    z, theta, s, r, v = sym("z"), sym("theta"), sym("s"), sym("r"), sym("v")
    chain = get(8).printed.rhs.xreplace({sp.Derivative(theta, s): sp.diff(s / r, s),
                                         sp.Derivative(z, theta): get(6).coherent.rhs})
    direct = sp.diff(get(5).coherent.rhs.subs(theta, s / r), s).subs(s, r * theta)
    assert sp.simplify(chain - direct) == 0
    assert get(8).coherent.rhs == v / r
    assert pressure_angle_relation().rhs == sp.atan(v / r)


def test_eq14_eliminates_the_normal_force():
    N, F_T = sym("N"), sym("F_T")
    # N of eq. 12 in F_T of eq. 13 gives eq. 14.
    combined = get(13).coherent.rhs.subs(N, get(12).coherent.rhs)
    assert N not in get(14).coherent.free_symbols
    assert sp.simplify(combined - get(14).coherent.rhs) == 0
    assert get(14).coherent.lhs == F_T


def test_eq15_without_friction_is_force_times_slope():
    # T = F_A r tan(phi) and, with tan(phi) = v/r (eq. 8), T = F_A v: the virtual work.
    F_A, r, phi, mu, v = sym("F_A"), sym("r"), sym("phi"), sym("mu"), sym("v")
    t0 = get(15).coherent.rhs.subs(mu, 0)
    assert sp.simplify(t0 - F_A * r * sp.tan(phi)) == 0
    assert sp.simplify(t0.subs(phi, pressure_angle_relation().rhs) - F_A * v) == 0


def test_eq11_solves_eq10():
    F_R = sym("F_R")
    assert sp.simplify(get(10).coherent.lhs.subs(F_R, get(11).coherent.rhs)) == 0


def _si(s):
    return Q_(1.0, info(s).si or "dimensionless")


def _dimensions(eq):
    """The set of dimensions of the terms of lhs - rhs (one element if consistent)."""
    values = {s: _si(s) for s in eq.free_symbols}
    terms = sp.Add.make_args(sp.expand(eq.lhs - eq.rhs))
    return {Q_(sp.lambdify(list(values), term)(*values.values())).dimensionality for term in terms}


@pytest.mark.parametrize("n", NUMBERS)
def test_coherent_forms_are_dimensionally_consistent(n):
    # A balance "= 0" (eqs. 10, 12-13) is checked term by term.
    assert len(_dimensions(get(n).coherent)) == 1


def test_dimension_check_can_fail():
    # Eq. 11 without the piston area: a pressure where a force is due.
    assert len(_dimensions(sp.Eq(sym("F_R"), sym("p_1") - sym("p_2")))) == 2
    # Eq. 10 with the acceleration per radian squared (a) in place of z-double-dot.
    bad = get(10).coherent.subs(sym("zddot"), sym("a"))
    assert len(_dimensions(bad)) == 2


def test_time_rates_are_the_chain_rule():
    zdot, zddot = time_rates()
    v, a, omega, theta, t = sym("v"), sym("a"), sym("omega"), sym("theta"), sym("t")
    assert zdot.rhs == omega * v and zddot.rhs == a * omega**2
    # Check on the harmonic law: z(omega t) differentiated twice in time.
    z_t = get(5).coherent.rhs.subs(theta, omega * t)
    expected = zddot.rhs.subs(a, get(7).coherent.rhs).subs(theta, omega * t)
    assert sp.simplify(sp.diff(z_t, t, 2) - expected) == 0


@pytest.mark.parametrize("law", ["harmonic", "cycloidal", "polynomial345"])
def test_rise_laws_meet_their_boundary_conditions(law):
    f, _ = rise_law(law)
    u = sym("u")
    assert f.subs(u, 0) == 0 and sp.simplify(f.subs(u, 1)) == 1
    assert sp.diff(f, u).subs(u, 0) == 0 and sp.simplify(sp.diff(f, u).subs(u, 1)) == 0
    # Antisymmetric about mid-rise, so the return is the mirror of the rise.
    assert sp.simplify(f.subs(u, 1 - u) - (1 - f)) == 0
    if law != "harmonic":
        assert sp.diff(f, u, 2).subs(u, 0) == 0 and sp.simplify(sp.diff(f, u, 2).subs(u, 1)) == 0


def test_rise_laws_are_mabie_and_ocvirks():
    u = sym("u")
    assert sp.simplify(rise_law("cycloidal")[0] - (u - sp.sin(2 * sp.pi * u) / (2 * sp.pi))) == 0
    assert sp.expand(rise_law("polynomial345")[0] - (10 * u**3 - 15 * u**4 + 6 * u**5)) == 0
    z, v, a = law_kinematics("harmonic")
    assert sp.simplify(z - get(5).coherent.rhs) == 0 and sp.simplify(a - get(7).coherent.rhs) == 0
    with pytest.raises(ValueError, match="not a cam law"):
        rise_law("spiral")


def test_ideal_mean_torque_relation():
    displacement, mean, _ = ideal_mean_torque()
    A_p, S, m, D = sym("A_p"), sym("S"), sym("m"), sym("D_p")
    assert displacement.rhs == 2 * m * A_p * S
    assert sp.simplify(mean.rhs - (sym("p_1") - sym("p_2")) * D / (2 * sp.pi)) == 0
