"""Equations 16-25 (the control volume): derived by sympy, equal to the printed forms, and their limits."""

import math

import pytest
import sympy as sp

from pmcalc.core.symbols import sym
from pmcalc.equations import available, get, numeric
from pmcalc.equations import control_volume as cv
from pmcalc.report.equations import check_printed


@pytest.mark.parametrize("n", range(16, 26))
def test_derived_equals_printed(n):
    assert n in available()
    assert check_printed(n).startswith(f"eq. ({n}) equal")


def test_pressure_rate_and_angle_form():
    beta, V, Q, dV, omega, dVth = (sym(k) for k in ("beta_f", "V", "Q", "dV_dt", "omega", "dV_dtheta"))
    assert sp.simplify(get(22).coherent.rhs - beta / V * (Q - dV)) == 0
    # Eq. 24 evaluated: proportional flow (Q = omega dV/dtheta) leaves the pressure unchanged.
    f = numeric(24, "dP_dtheta")
    assert f(beta_f=2.2e9, V=1e-4, Q=3.0 * 2e-5, omega=3.0, dV_dtheta=2e-5) == pytest.approx(0.0, abs=1e-6)
    assert f(beta_f=2.2e9, V=1e-4, Q=0.0, omega=3.0, dV_dtheta=2e-5) == pytest.approx(-2.2e9 / 1e-4 * 2e-5)


def test_the_density_rate_is_the_chain_rule_through_eq_19():
    rel = cv.density_rate()
    assert sp.simplify(rel.rhs - sym("rho") / sym("beta_f") * sym("dP_dt")) == 0


def test_smooth_orifice_limits():
    rel = cv.smooth_orifice().rhs
    vals = {sym("C_d"): 0.61, sym("A_0"): 1e-4, sym("rho"): 1000.0, sym("p_cr"): 1e4, sym("P"): 0.0}
    q = sp.lambdify(sym("P_b"), rel.subs(vals))
    orifice = 0.61 * 1e-4 * math.sqrt(2 * 1e7 / 1000)
    assert q(1e7) == pytest.approx(orifice, rel=1e-6)  # |dp| >> p_cr: eq. (25)
    assert q(-1e7) == pytest.approx(-orifice, rel=1e-6)  # signed: flow from the higher pressure
    slope = sp.diff(rel.subs(vals), sym("P_b")).subs(sym("P_b"), 0)
    assert float(slope) == pytest.approx(0.61 * 1e-4 * math.sqrt(2 / 1000) / math.sqrt(1e4), rel=1e-12)


def test_annular_leakage_is_plane_poiseuille():
    rel = cv.annular_leakage()
    d = sp.Symbol("d", positive=True)
    # Per unit circumference, the flow between plates c apart is c^3 dp / (12 mu L).
    per_width = sp.simplify(rel.rhs / (sp.pi * d))
    assert sp.simplify(per_width - sym("c_r") ** 3 * (sym("P_b") - sym("P")) / (12 * sym("mu_f") * sym("L_l"))) == 0
