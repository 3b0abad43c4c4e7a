"""Sizing motors to the requirement in a 2-7/8 in housing (pmcalc.housing), against hand calculations."""

import math

import pint
import pytest

from pmcalc import Q_, pdm
from pmcalc import requirements as req
from pmcalc.axial_module import design, design_module
from pmcalc.core.data import rocks
from pmcalc.housing import Entry, housing_comparison, modules_needed, pressure_needed, scaled_barrel
from pmcalc.swashplate import design_motor

# A 3.875 in bit in 44 ksi rock at 0.1 in/rev: 3.875^2 * 44000 * 0.1 / 8 in*lbf.
REQUIRED_FTLBF = 3.875**2 * 44000 * 0.1 / 8 / 12
SWASH_D = 7 * math.pi / 4 * 0.5**2 * 2 * 0.65 * math.tan(math.radians(18))  # in^3/rev


@pytest.fixture(scope="module")
def comparison():
    d = design()
    rock = rocks()[d["rock"].value]
    need = req.bit_torque(d["bit_diameter"].value, rock.ucs, d["depth_of_cut"].value)
    return housing_comparison(Entry("requirement", "", need), design_module(), design_motor(), pdm.load("288-56-3"),
                              Q_(600, "psi"), Q_(3000, "psi"), d["swash_barrel_diameter"].value, Q_(200, "rpm"))


def test_requirement_by_hand(comparison):
    assert comparison.requirement.torque.to("ft*lbf").m == pytest.approx(REQUIRED_FTLBF, rel=1e-12)


def test_modules_needed():
    assert modules_needed(Q_(688.2, "ft*lbf"), Q_(119.3, "ft*lbf")) == 6
    assert modules_needed(Q_(200, "ft*lbf"), Q_(100, "ft*lbf")) == 2  # exactly enough
    assert modules_needed(Q_(200.001, "ft*lbf"), Q_(100, "ft*lbf")) == 3
    with pytest.raises(ValueError, match="module_torque = 0 ft·lbf is outside the valid range"):
        modules_needed(Q_(200, "ft*lbf"), Q_(0, "ft*lbf"))


def test_pressure_needed_is_2_pi_t_over_d():
    p = pressure_needed(Q_(REQUIRED_FTLBF, "ft*lbf"), Q_(SWASH_D, "in**3/rev"))
    assert p.to("psi").m == pytest.approx(2 * math.pi * REQUIRED_FTLBF * 12 / SWASH_D, rel=1e-9)
    assert round(p.to("psi").m, -2) == 89400
    with pytest.raises(pint.DimensionalityError, match="displacement"):
        pressure_needed(Q_(1, "ft*lbf"), Q_(1, "in**3"))  # a bare volume is not per revolution


def test_scaled_barrel_is_the_cube_root():
    assert scaled_barrel(Q_(2, "in"), Q_(27, "ft*lbf"), Q_(1, "ft*lbf")).to("in").m == pytest.approx(6)


def test_comparison_by_hand(comparison):
    c = comparison
    by_name = {(e.motor, e.condition): e.torque.to("ft*lbf").m for e in c.entries}
    assert by_name[("PDM 288-56-3", "at 600 psi")] == pytest.approx(1.15 * 600, rel=1e-12)
    assert by_name[("swash plate, 7 pistons", "at 600 psi")] == pytest.approx(600 * SWASH_D / (2 * math.pi) / 12,
                                                                             rel=1e-6)
    ideal_module = 600 * 4 * math.pi / 4 * (2.25**2 - 1) * 1.3125 / (2 * math.pi) / 12
    assert c.module_torque.to("ft*lbf").m == pytest.approx(ideal_module * 0.8946, rel=1e-4)
    assert c.modules_needed == 6
    assert c.share(c.entries[-1]) == pytest.approx(6 * c.module_torque.m / REQUIRED_FTLBF, rel=1e-9)
    at_rating = 3000 * SWASH_D / (2 * math.pi) / 12
    assert c.swash_barrel_needed.to("in").m == pytest.approx(2 * (REQUIRED_FTLBF / at_rating) ** (1 / 3), rel=1e-6)
    assert round(c.swash_barrel_needed.to("in").m, 1) == 6.2
