"""The one boundary: every public argument is converted by pmcalc.core.quantities, with errors that name it."""

import math
import re

import pint
import pytest

from pmcalc import Q_
from pmcalc.core.quantities import angle, arg, count, friction, result, speed
from pmcalc.core.symbols import SYMBOLS


def wrong_unit(si: str) -> str:
    """A unit of another dimension than ``si``."""
    return "psi" if Q_(1, si).dimensionality != Q_(1, "psi").dimensionality else "in"


@pytest.mark.parametrize("key", sorted(k for k, s in SYMBOLS.items() if s.si))
def test_a_wrong_dimension_names_the_parameter_and_the_unit(key):
    meta = SYMBOLS[key]
    with pytest.raises(pint.DimensionalityError) as err:
        arg(Q_(1.0, wrong_unit(meta.si)), "the_parameter", key)
    text = str(err.value)
    assert "the_parameter" in text and key in text and repr(meta.unit) in text


@pytest.mark.parametrize("key", sorted(SYMBOLS))
def test_a_bare_number_is_refused_with_the_unit_to_attach(key):
    unit = re.escape(repr(SYMBOLS[key].unit))
    with pytest.raises(TypeError, match=f"the_parameter must be a pint quantity.*Q_\\(2.0, {unit}\\)"):
        arg(2.0, "the_parameter", key)


def test_ranges_come_from_the_symbol_and_can_be_narrowed():
    assert float(arg(Q_(1, "in"), "bore", "d_l")) == pytest.approx(0.0254)
    with pytest.raises(ValueError, match=r"bore = 0 in is outside the valid range \(0, inf\) in"):
        arg(Q_(0, "in"), "bore", "d_l")
    with pytest.raises(ValueError, match=r"rotor = 3 in is outside the valid range \(0, 2.25\) in"):
        arg(Q_(3, "in"), "rotor", "d_r", high=Q_(2.25, "in").to("m").m)
    assert float(arg(Q_(-5, "ft*lbf"), "torque", "T_r")) < 0  # a module's torque is signed
    with pytest.raises(ValueError, match="torque = -5 ft·lbf"):
        arg(Q_(-5, "ft*lbf"), "torque", "T")  # a requirement's is not


def test_speeds_angles_counts_friction():
    assert float(speed(Q_(60, "rpm"))) == pytest.approx(2 * math.pi)
    assert float(speed(Q_(0, "rpm"))) == 0.0
    with pytest.raises(ValueError, match=r"rotary_speed = -10 rpm is outside the valid range \[0, inf\) rpm"):
        speed(Q_(-10, "rpm"))
    with pytest.raises(pint.DimensionalityError, match="off by 2"):
        speed(Q_(1, "Hz"))
    assert float(angle(Q_(90, "deg"))) == pytest.approx(math.pi / 2)
    assert count(2.0, "modules") == 2
    for bad in (0, 2.5, True, -1, float("nan")):
        with pytest.raises(ValueError, match="modules = .* is outside the valid range: a positive integer"):
            count(bad, "modules")
    assert float(friction(Q_(0.1, ""))) == pytest.approx(0.1)
    for bad in (1.0, -0.01):
        with pytest.raises(ValueError, match=r"friction = .* is outside the valid range \[0, 1\)"):
            friction(bad)


def test_result_shows_the_display_unit():
    assert result(1.0, "T_r").units == Q_(1, "ft*lbf").units
    assert result(0.0254, "d_b").to("in").m == pytest.approx(1.0)
