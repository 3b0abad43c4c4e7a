"""The chambers' right-hand side of eq. (24) in sympy (pmcalc.equations.chamber_rhs): its Jacobian is the
derivative (the laws' slopes their derivatives), its Python path (lambdified) is the compiled one."""

import functools
import inspect
import math

import numpy as np
import pytest
import sympy as sp

from pmcalc import Q_
from pmcalc.control_volume import MotorModel, RotaryMotorModel, codegen, compiled
from pmcalc.equations import chamber_rhs as cr
from pmcalc.equations import get

N, PS, PE = Q_(200, "rpm"), Q_(2600, "psi"), Q_(2000, "psi")


def test_each_chamber_obeys_eq24():
    beta, V, Q, omega, dV = (sp.Symbol(n) for n in ("beta_f", "V", "Q", "omega", "dV_dtheta"))
    form = get(24).coherent.rhs
    names = {s.name: s for s in form.free_symbols}
    V_A, V_B, dV_A = cr.volumes()
    Q_A, Q_B = cr.inflows()
    for row, (b, V, Q, dV) in zip(cr.rhs(), ((cr.beta_e(cr.P_A), V_A, Q_A, dV_A), (cr.beta_e(cr.P_B), V_B, Q_B, -dV_A)),
                                  strict=True):
        expected = b / V * (Q / cr.omega - dV)
        assert sp.simplify(row - expected) == 0
        assert sp.simplify(row - form.subs({names["beta_f"]: b, names["V"]: V, names["Q"]: Q,
                                            names["omega"]: cr.omega, names["dV_dtheta"]: dV})) == 0
    assert sp.simplify(V_A + V_B - 2 * cr.V0 - cr.A * cr.S) == 0  # the chambers share the stroke


def test_the_jacobian_is_the_derivative_with_the_laws_slopes():
    # Concrete laws in place of the undefined ones: the Jacobian's slopes become their derivatives, and it is then
    # the derivative of the right-hand side with the same laws (sympy's, symbolically).
    k_, dp, P = sp.symbols("k_ dp P", real=True)
    c1, c3, p_cr, K0, K1 = sp.symbols("c1 c3 p_cr K0 K1", positive=True)
    forms = {cr.q_o: (k_, dp), cr.q_g: (dp,), cr.q_gl: (dp,), cr.beta_e: (P,)}
    laws = {cr.q_o: k_ * dp / (dp**2 + p_cr**2) ** sp.Rational(1, 4), cr.q_g: c1 * dp + c3 * dp**3,
            cr.q_gl: 2 * c1 * dp, cr.beta_e: K0 + K1 * P}
    subs = {}
    for law, expr in laws.items():
        var = forms[law][-1]
        subs[law] = sp.Lambda(forms[law], expr)
        subs[law.slope] = sp.Lambda(forms[law], sp.diff(expr, var))

    def concrete(e):
        return e.replace(lambda x: isinstance(x, sp.Function) and type(x) in subs, lambda x: subs[type(x)](*x.args))

    J = cr.jacobian().applyfunc(concrete)
    direct = cr.rhs().applyfunc(concrete).jacobian(cr.STATE)
    for a, b in zip(J, direct, strict=True):
        assert sp.simplify(a - b) == 0
    assert cr.jacobian()[0, 1] != 0 and cr.jacobian()[1, 0] != 0  # the chambers couple through the gap only


def test_the_printed_kernels_take_the_law_symbols_only():
    for name, (args, exprs) in cr.kernels().items():
        free = set().union(*(e.free_symbols for e in exprs))
        assert free <= set(args), name
        assert not any(e.atoms(sp.Function) for e in exprs), name
    assert {"chamber_rhs", "chamber_jac"} <= {spec[0] for spec in codegen.kernel_specs()}


@functools.cache
def _orifice():
    args, q = codegen.orifice()
    return cr.value_and_slope(args, q, args[1]), sp.lambdify(args, q, "math")


def python_path(model, op):
    """What :meth:`ChamberMotor.system_si` returns through :func:`chamber_rhs.system` (the laws its own)."""
    both, value = _orifice()
    gap = (op.rho, op.mu, op.yield_stress)
    return cr.system(
        kinematics=model.module.cam.scalar_si(), openings=model.ports.scalar(),
        orifice=functools.partial(both, p_cr=model.si.p_cr), orifice_value=functools.partial(value, p_cr=model.si.p_cr),
        piston_gap=cr.summed(g.scalar(*gap) for g in model.across_gaps().values()),
        gland=model.gaps()["gland"].scalar(*gap), modulus=op.fluid.scalar(),
        A=model.module.swept_area_si, S=model.module.cam.stroke_si, V0=model.si.V_0,
        k=model.si.C_d * math.sqrt(2 / op.rho), omega=op.omega, P_s=op.P_s, P_e=op.P_e, drag=model.drag_si(op.omega))


MODELS = {"design": lambda: MotorModel.from_data(),
          "hot": lambda: MotorModel.from_data(temperature=Q_(300, "degC")),
          "mud": lambda: MotorModel.from_data(fluid="bentonite"),
          "laminar, eccentric": lambda: MotorModel.from_data(gap_law="laminar", eccentricity=0.5),
          "rotary": lambda: RotaryMotorModel.from_data()}


@pytest.mark.parametrize("name", MODELS)
def test_the_lambdified_path_is_the_compiled_one(name):
    m = MODELS[name]()
    op = m.operating_point_si(N.to("rad/s").m, PS.to("Pa").m, PE.to("Pa").m)
    p, tabs = m.compiled_si(op)
    rhs, jac = python_path(m, op)
    ref_rhs, ref_jac = m.system_si(op)
    f, J = np.empty(2), np.empty((2, 2))
    rng = np.random.default_rng(7)
    for _ in range(300):
        th = rng.uniform(-1.0, 7.0)
        P = rng.uniform(1e3, 2.5e7, 2)
        compiled.rhs_jac(th, P, (p, *tabs), f, J, True)
        for r, j in ((rhs, jac), (ref_rhs, ref_jac)):
            assert np.array(r(th, P)) == pytest.approx(f, rel=1e-12, abs=1e-300)
            assert np.array(j(th, P)) == pytest.approx(J, rel=1e-12, abs=1e-12 * np.abs(J).max())


def test_the_constants_must_be_finite():
    def law(*_):
        return 0.0, 0.0

    consts = dict(A=1e-3, S=0.02, V0=1e-5, k=1e-3, omega=math.nan, P_s=2e7, P_e=1e7, drag=0.0)
    with pytest.raises(ValueError, match="omega = nan"):
        cr.system(kinematics=law, openings=law, orifice=law, piston_gap=law, gland=law, modulus=law, **consts)


def test_the_compiled_path_calls_the_printed_kernels():
    # rhs_jac evaluates the laws and hands them to the printed right-hand side and Jacobian: no entry by hand.
    src = inspect.getsource(compiled.rhs_jac.py_func)
    assert "k.chamber_rhs(" in src and "k.chamber_jac(" in src
    assert src.count("J[") == 4 and "J[0, 0], J[0, 1], J[1, 0], J[1, 1] = k.chamber_jac(" in src
