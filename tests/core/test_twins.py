"""The generated unit twins (pmcalc.core.quantities.twin): a quantity function from its SI twin and the symbol
table, its numpydoc Parameters block generated with each symbol's unit and range, bad input refused by name."""

import inspect

import pytest

from pmcalc import Q_, requirements
from pmcalc.core.quantities import twin


def test_a_generated_twin_converts_calls_and_returns():
    t = requirements.bit_torque(Q_(8, "in"), Q_(44, "ksi"), Q_(0.1, "in/rev"), factor=1.5)
    si = requirements.bit_torque_si(8 * 0.0254, 44e3 * 6894.757293168361, 0.1 * 0.0254, 1.5)  # m per revolution
    assert t.units == Q_(1, "ft*lbf").units
    assert t.to("N*m").m == pytest.approx(si, rel=1e-12)
    assert t.to("in*lbf").m == pytest.approx(1.5 * 8**2 * 44e3 / 8 * 0.1, rel=1e-12)  # eq. (2) by hand


def test_the_signature_and_the_generated_docstring():
    assert str(inspect.signature(requirements.bit_torque)) == "(bit_diameter, ucs, depth_of_cut, *, factor=1.0)"
    doc = requirements.bit_torque.__doc__
    assert "Parameters\n----------\nbit_diameter : Quantity (in)\n    bit diameter (d_b), valid (0, inf) in" in doc
    assert "factor : float, default 1.0" in doc and "Returns\n-------\nQuantity (ft·lbf)" in doc
    assert doc.index("Parameters") < doc.index("References") < doc.index("Examples")
    assert requirements.bit_torque.__twin_of__ == "bit_torque_si"


def test_bad_input_names_the_parameter_its_value_and_the_range():
    with pytest.raises(ValueError, match=r"bit_diameter = -8 in is outside the valid range \(0, inf\) in"):
        requirements.bit_torque(Q_(-8, "in"), Q_(44, "ksi"), Q_(0.1, "in/rev"))
    with pytest.raises(ValueError, match=r"factor = 0.5 is outside the valid range \[1, inf\)"):
        requirements.bit_torque(Q_(8, "in"), Q_(44, "ksi"), Q_(0.1, "in/rev"), factor=0.5)
    with pytest.raises(ValueError, match=r"torque = -1 ft·lbf is outside the valid range \[0, inf\) ft·lbf"):
        requirements.largest_bit(Q_(-1, "ft*lbf"), Q_(44, "ksi"), Q_(0.1, "in/rev"))


def test_a_stub_must_name_a_converter_for_every_parameter():
    with pytest.raises(TypeError, match=r"no converter for \['ucs'\], no parameter \['rock'\]"):
        @twin(requirements.rock_bit_parameter_si, "K_rb", bit_diameter="d_b", rock="epsilon")
        def rock_bit_parameter(bit_diameter, ucs):
            """A stub."""


def test_a_method_twin_and_a_converter():
    class Bit:
        def __init__(self, d):
            self.d = d

        def torque_si(self, eps, delta):
            return requirements.bit_torque_si(self.d, eps, delta)

        def ucs(value, name):
            """Quantity (psi) or a plain number of psi"""
            return float(Q_(value, "psi").to("Pa").m) if not hasattr(value, "units") else float(value.to("Pa").m)

        @twin("torque_si", "T", ucs=ucs, depth_of_cut="delta")
        def torque(self, ucs, depth_of_cut):
            """The bit's torque."""

    t = Bit(0.2032).torque(44e3, Q_(0.1, "in/rev"))
    assert t.to("in*lbf").m == pytest.approx(35200, rel=1e-12)
    assert "ucs : Quantity (psi) or a plain number of psi" in Bit.torque.__doc__
