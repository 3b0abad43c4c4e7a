"""Equations 1-4: derived forms equal the printed ones, units are consistent, constants exact."""

import math

import pytest
import sympy as sp
from hypothesis import given
from hypothesis import strategies as st

import pmcalc
from pmcalc import Q_
from pmcalc.core.symbols import info, sym
from pmcalc.equations import available, get, numeric
from pmcalc.equations.convert import exact, in_units
from pmcalc.equations.printed import printed, printed_alternates

NUMBERS = [1, 2, 3, 4]


@pytest.mark.parametrize("n", NUMBERS)
def test_derived_equals_printed(n):
    eq = get(n)
    assert eq.printed.lhs == printed(n).lhs
    assert sp.simplify(eq.printed.rhs - printed(n).rhs) == 0
    for (alt, _), paper in zip(eq.alternates, printed_alternates(n), strict=True):
        assert alt.lhs == paper.lhs and sp.simplify(alt.rhs - paper.rhs) == 0


def test_printed_transcription_can_fail():
    # A wrong transcription (60*500 instead of 60*550) must not simplify to zero.
    T, N_m = sym("T"), sym("N_m")
    assert sp.simplify(get(4).printed.rhs - 2 * sp.pi * T * N_m / (60 * 500)) != 0


def test_public_equation_is_the_printed_form():
    assert pmcalc.equation(2) == get(2).printed
    assert set(NUMBERS) <= set(available())
    with pytest.raises(ValueError, match="equation 99 is not in pmcalc"):
        pmcalc.equation(99)


def test_eq2_is_eq1_at_teale_minimum():
    eq1, eq2 = get(1).coherent, get(2).coherent
    E_s, eps = sym("E_s"), sym("epsilon")
    # Substituting eq. 2's torque into eq. 1 returns the strength as the specific energy.
    assert sp.simplify(eq1.rhs.subs(sym("T"), eq2.rhs) - eps) == 0
    assert E_s not in eq2.free_symbols


def test_oilfield_constants_are_exact_fractions():
    ROP, N_m, T = sym("ROP"), sym("N_m"), sym("T")
    assert get(3).printed.rhs == ROP / (60 * N_m)
    assert get(3).alternate.rhs == ROP / (5 * N_m)
    assert get(4).printed.rhs / (T * N_m) == 2 * sp.pi / 33000
    assert exact(1 / 33000) == sp.Rational(1, 33000)
    with pytest.raises(ValueError, match="not a simple fraction"):
        exact(math.pi)


def _si_quantity(s):
    return Q_(1.0, info(s).si or "dimensionless")


@pytest.mark.parametrize("n", NUMBERS)
def test_coherent_forms_are_dimensionally_consistent(n):
    eq = get(n).coherent
    values = {s: _si_quantity(s) for s in eq.free_symbols}
    lhs = sp.lambdify(list(values), eq.lhs)(*values.values())
    rhs = sp.lambdify(list(values), eq.rhs)(*values.values())
    assert Q_(lhs).dimensionality == Q_(rhs).dimensionality


def test_dimension_check_catches_an_inconsistent_equation():
    T, d_b = sym("T"), sym("d_b")
    bad = sp.Eq(sym("E_s"), 8 * T / d_b**2)  # missing the depth of cut: a force, not a pressure
    values = {s: _si_quantity(s) for s in bad.free_symbols}
    lhs = sp.lambdify(list(values), bad.lhs)(*values.values())
    rhs = sp.lambdify(list(values), bad.rhs)(*values.values())
    assert Q_(lhs).dimensionality != Q_(rhs).dimensionality


positive = st.floats(min_value=1e-3, max_value=1e4, allow_nan=False)


@given(rop=positive, n=positive)
def test_printed_eq3_agrees_with_coherent_via_pint(rop, n):
    # Printed form in ft/hr, rpm -> ft/rev; coherent form in SI; pint converts between them.
    ROP, N_m = sym("ROP"), sym("N_m")
    printed_value = float(get(3).printed.rhs.subs({ROP: rop, N_m: n}))
    si = numeric(3, "delta")(ROP=Q_(rop, "ft/hr").to("m/s").m, N_m=Q_(n, "rpm").to("rev/s").m)
    assert math.isclose(Q_(si, "m/rev").to("ft/rev").m, printed_value, rel_tol=1e-12)


@given(t=positive, n=positive)
def test_printed_eq4_agrees_with_pint_torque_times_omega(t, n):
    # Independent of pmcalc: pint's own T * omega, with omega in rad/s.
    T, N_m = sym("T"), sym("N_m")
    printed_value = float(get(4).printed.rhs.subs({T: t, N_m: n}))
    expected = (Q_(t, "ft*lbf") * Q_(n, "rpm").to("rad/s")).to("hp").m
    assert math.isclose(printed_value, expected, rel_tol=1e-12)


def test_in_units_roundtrip_keeps_si():
    eq = get(2).coherent
    assert in_units(eq, {}) == eq


def test_numeric_form_requires_its_arguments():
    with pytest.raises(TypeError, match="needs"):
        numeric(2, "T")(d_b=0.2)
