"""The requirements API: hand-computed values, the revolution trap, bad input, properties."""

import math

import numpy as np
import pint
import pytest
from hypothesis import given
from hypothesis import strategies as st

from pmcalc import Q_
from pmcalc import requirements as req

D8, UCS44, DOC = Q_(8, "in"), Q_(44, "ksi"), Q_(0.1, "in/rev")


def test_hand_computed_torque_8in_44ksi():
    # T = d^2 eps delta / 8 = 64 in^2 * 44000 psi * 0.1 in / 8 = 35200 in lbf = 2933.33 ft lbf
    t = req.bit_torque(D8, UCS44, DOC)
    assert t.units == Q_(1, "ft*lbf").units
    assert t.to("in*lbf").m == pytest.approx(35200, rel=1e-12)
    assert t.m == pytest.approx(2933.3333333, rel=1e-9)


def test_hand_computed_power():
    # P = 2 pi T N / 33000 = 2 pi 2933.33 * 120 / 33000 = 67.021 hp
    p = req.motor_power(Q_(2933.3333333333, "ft*lbf"), Q_(120, "rpm"))
    assert p.to("hp").m == pytest.approx(2 * math.pi * 2933.3333333333 * 120 / 33000, rel=1e-12)
    assert p.to("hp").m == pytest.approx(67.0206, rel=1e-5)


def test_hand_computed_depth_of_cut_and_rop():
    delta = req.depth_of_cut(Q_(60, "ft/hr"), Q_(120, "rpm"))  # 60 / (5 * 120) = 0.1
    assert delta.to("in/rev").m == pytest.approx(0.1, rel=1e-12)
    assert req.rate_of_penetration(DOC, Q_(120, "rpm")).to("ft/hr").m == pytest.approx(60)


def test_revolution_trap():
    delta = req.depth_of_cut(Q_(60, "ft/hr"), Q_(120, "rpm"))
    # The same speed in rad/s gives the same depth per revolution...
    same = req.depth_of_cut(Q_(60, "ft/hr"), Q_(4 * math.pi, "rad/s"))
    assert same.to("in/rev").m == pytest.approx(0.1, rel=1e-12)
    # ...which is 0.1/(2 pi) in per radian: pint's conversion, made explicit.
    assert delta.to("in/rad").m == pytest.approx(0.1 / (2 * math.pi), rel=1e-12)
    # A depth of cut per radian is accepted and gives the same torque as per revolution.
    t_rad = req.bit_torque(D8, UCS44, Q_(0.1 / (2 * math.pi), "in/rad"))
    assert t_rad.m == pytest.approx(req.bit_torque(D8, UCS44, DOC).m, rel=1e-12)
    # The ambiguous units are refused rather than silently off by 2 pi.
    with pytest.raises(pint.DimensionalityError, match="per revolution"):
        req.bit_torque(D8, UCS44, Q_(0.1, "in"))
    with pytest.raises(pint.DimensionalityError, match="rotary_speed .* is in revolutions or radians"):
        req.depth_of_cut(Q_(60, "ft/hr"), Q_(2, "Hz"))


def test_rock_bit_parameter_times_depth_is_torque():
    k = req.rock_bit_parameter(D8, UCS44)
    assert k.to("ft*lbf/(in/rev)").m == pytest.approx(64 * 44000 / 8 / 12, rel=1e-12)
    t = req.torque_from_parameter(k, DOC)
    assert t.m == pytest.approx(req.bit_torque(D8, UCS44, DOC).m, rel=1e-12)
    # pint multiplication of the quantities gives the same torque: the revolutions cancel.
    assert (k * DOC).to("ft*lbf").m == pytest.approx(t.m, rel=1e-12)


def test_requirement_factor_scales_torque_and_power():
    base = req.requirement(D8, UCS44, Q_(30, "ft/hr"), Q_(150, "rpm"))
    high = req.requirement(D8, UCS44, Q_(30, "ft/hr"), Q_(150, "rpm"), factor=1.5)
    assert high.torque.m == pytest.approx(1.5 * base.torque.m)
    assert high.power.m == pytest.approx(1.5 * base.power.m)
    assert high.depth_of_cut.m == pytest.approx(base.depth_of_cut.m)


def test_arrays_broadcast():
    d = Q_(np.array([4.0, 8.0, 12.0]), "in")
    t = req.bit_torque(d, UCS44, DOC)
    assert t.m.shape == (3,)
    assert t.m == pytest.approx(np.array([16, 64, 144]) * 44000 * 0.1 / 8 / 12)


BAD_VALUES = [0.0, -1.0, float("nan"), float("inf")]
ARGS = {
    "bit_diameter": (lambda v: req.bit_torque(Q_(v, "in"), UCS44, DOC), "in"),
    "ucs": (lambda v: req.bit_torque(D8, Q_(v, "psi"), DOC), "psi"),
    "depth_of_cut": (lambda v: req.bit_torque(D8, UCS44, Q_(v, "in/rev")), "in/rev"),
    "rate_of_penetration": (lambda v: req.depth_of_cut(Q_(v, "ft/hr"), Q_(100, "rpm")), "ft/hr"),
    "rotary_speed": (lambda v: req.motor_power(Q_(100, "ft*lbf"), Q_(v, "rpm")), "rpm"),
}


@pytest.mark.parametrize("value", BAD_VALUES)
@pytest.mark.parametrize("name", sorted(ARGS))
def test_bad_values_name_parameter_value_and_range(name, value):
    call, unit = ARGS[name]
    with pytest.raises(ValueError) as info:
        call(value)
    message = str(info.value)
    assert message.startswith(f"{name} = ")
    assert "valid range (0, inf)" in message
    assert unit in message


def test_negative_torque_refused_zero_allowed():
    assert req.motor_power(Q_(0, "ft*lbf"), Q_(100, "rpm")).m == 0
    with pytest.raises(ValueError, match=r"torque = -5 ft·lbf is outside the valid range \[0, inf\)"):
        req.motor_power(Q_(-5, "ft*lbf"), Q_(100, "rpm"))


def test_bad_element_of_array_is_located():
    with pytest.raises(ValueError, match=r"bit_diameter = nan in \(element 1\)"):
        req.bit_torque(Q_([8.0, float("nan")], "in"), UCS44, DOC)


def test_bare_number_refused_with_the_unit_to_attach():
    with pytest.raises(TypeError, match=r"bit_diameter must be a pint quantity.*Q_\(8, 'in'\)"):
        req.bit_torque(8, UCS44, DOC)
    with pytest.raises(TypeError, match=r"depth_of_cut .*'in/rev'"):
        req.bit_torque(D8, UCS44, 0.1)


def test_wrong_dimension_refused():
    with pytest.raises(pint.DimensionalityError):
        req.bit_torque(D8, Q_(44, "kg"), DOC)
    with pytest.raises(pint.DimensionalityError):
        req.motor_power(Q_(100, "ft"), Q_(100, "rpm"))


@pytest.mark.parametrize("factor", [0.5, 0.0, -1.0, float("nan")])
def test_factor_below_one_refused(factor):
    with pytest.raises(ValueError, match=r"factor = .* valid range \[1, inf\)"):
        req.bit_torque(D8, UCS44, DOC, factor=factor)


pos = st.floats(min_value=1e-2, max_value=1e3, allow_nan=False, allow_infinity=False)


@given(d=pos, ucs=pos, delta=st.floats(min_value=1e-4, max_value=1.0))
def test_torque_linear_in_depth_and_quadratic_in_diameter(d, ucs, delta):
    t = req.bit_torque(Q_(d, "in"), Q_(ucs, "ksi"), Q_(delta, "in/rev")).m
    assert req.bit_torque(Q_(d, "in"), Q_(ucs, "ksi"), Q_(2 * delta, "in/rev")).m == \
        pytest.approx(2 * t, rel=1e-12)
    assert req.bit_torque(Q_(3 * d, "in"), Q_(ucs, "ksi"), Q_(delta, "in/rev")).m == \
        pytest.approx(9 * t, rel=1e-12)


@given(d=pos, ucs=pos, delta=st.floats(min_value=1e-4, max_value=1.0))
def test_specific_energy_of_the_torque_is_the_ucs(d, ucs, delta):
    t = req.bit_torque(Q_(d, "in"), Q_(ucs, "ksi"), Q_(delta, "in/rev"))
    e = req.specific_energy(t, Q_(d, "in"), Q_(delta, "in/rev"))
    assert e.to("ksi").m == pytest.approx(ucs, rel=1e-12)


@given(rop=pos, n=pos)
def test_depth_of_cut_and_rop_are_inverse(rop, n):
    delta = req.depth_of_cut(Q_(rop, "ft/hr"), Q_(n, "rpm"))
    assert req.rate_of_penetration(delta, Q_(n, "rpm")).to("ft/hr").m == pytest.approx(rop)


@given(t=pos, n=pos)
def test_power_is_torque_times_omega(t, n):
    expected = (Q_(t, "ft*lbf") * Q_(n, "rpm").to("rad/s")).to("hp").m
    assert req.motor_power(Q_(t, "ft*lbf"), Q_(n, "rpm")).to("hp").m == \
        pytest.approx(expected, rel=1e-12)


def test_the_si_core_is_the_same_calculation():
    # 8 in bit, 44 ksi, 0.1 in/rev = 35200 in*lbf; on SI floats with delta in m/rev.
    d, eps, delta = 0.2032, Q_(44, "ksi").to("Pa").m, Q_(0.1, "in/rev").to("m/rev").m
    assert req.bit_torque_si(d, eps, delta) == pytest.approx(Q_(35200, "in*lbf").to("N*m").m, rel=1e-12)
    assert req.bit_torque_si(d, eps, delta, 2.0) == pytest.approx(2 * req.bit_torque_si(d, eps, delta))
    assert req.rock_bit_parameter_si(d, eps) * delta == pytest.approx(req.bit_torque_si(d, eps, delta))
    n = Q_(120, "rpm").to("rev/s").m
    rop = req.rate_of_penetration_si(delta, n)
    assert rop == pytest.approx(Q_(60, "ft/hr").to("m/s").m, rel=1e-12)
    assert req.depth_of_cut_si(rop, n) == pytest.approx(delta, rel=1e-12)
    t = req.bit_torque_si(d, eps, delta)
    assert req.motor_power_si(t, n) == pytest.approx(2 * math.pi * t * n, rel=1e-12)
    assert req.specific_energy_si(t, d, delta) == pytest.approx(eps, rel=1e-12)
