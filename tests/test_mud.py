"""Drilling muds (pmcalc.fluid): the mixture's mass balance and Wood's moduli, the plastic viscosity following the
water's, the data file, the Bingham-plastic slot law (Newtonian at zero yield stress, zero below its threshold),
Hanks' transition, and the named errors."""

import math
from dataclasses import replace

import numpy as np
import pytest
from scipy.optimize import brentq

from pmcalc import Q_, fluid
from pmcalc.core.data import load_parameters
from pmcalc.fluid import DrillingMud

T_REF, P_REF = 293.15, 101325.0
# A 25 um by 0.1 m slot, 50 mm long (a piston land's clearance, unrolled).
W, H, L = 0.1, 25e-6, 0.05


def _newtonian_slot(dp, mu):
    return W * H**3 * np.asarray(dp, dtype=float) / (12 * mu * L)


def _mass_fraction(m):
    """x_s from 1/rho_ref = x_s/rho_s + (1 - x_s)/rho_w0, as the docstring states it."""
    v_w = 1 / fluid.water_si(T_REF, P_REF).density
    return (v_w - 1 / m.density) / (v_w - 1 / m.solids_density)


# -- the muds of data/fluids.toml -------------------------------------------------------------------------------------

def test_the_muds_of_the_data_file():
    table = fluid.muds()
    assert list(table) == ["bentonite", "sepiolite"]
    assert fluid.mud() is fluid.mud("bentonite") is table["bentonite"]
    b, s = table["bentonite"], table["sepiolite"]
    assert Q_(b.density, "kg/m**3").to("lb/gal").m == pytest.approx(10.0, rel=1e-12)
    assert Q_(s.density, "kg/m**3").to("lb/gal").m == pytest.approx(9.5, rel=1e-12)
    assert (b.plastic_viscosity, s.plastic_viscosity) == pytest.approx((0.015, 0.012), rel=1e-12)
    # 10 and 12 lbf/100ft^2; 1 lbf/ft^2 = 47.880259 Pa
    assert (b.yield_point, s.yield_point) == pytest.approx((4.7880259, 5.7456311), rel=1e-7)
    assert (b.solids_density, s.solids_density) == (2650.0, 2500.0)
    assert b.solids_modulus == s.solids_modulus == pytest.approx(50e9)
    assert (b.max_temperature, s.max_temperature) == pytest.approx((473.15, 588.15))
    table.clear()  # a new dict each call: the muds stay
    assert list(fluid.muds()) == ["bentonite", "sepiolite"]


def test_the_data_file_gives_every_value_its_provenance_and_every_assumed_one_its_range():
    for name, p in load_parameters("fluids.toml").items():
        assert p.provenance, name
        if p.status == "assumed":
            assert p.has_range and p.range_reason, name


def test_unknown_mud_lists_the_known_ones():
    with pytest.raises(ValueError, match=r"mud = 'oil' is not in data/fluids.toml; known: bentonite, sepiolite"):
        fluid.mud("oil")


def test_describe():
    assert fluid.mud("sepiolite").describe() == (
        "sepiolite mud at 20 degC, 1 atm: rho = 9.5 lb/gal (1138 kg/m3), PV = 12 cP, YP = 12 lbf/100ft^2 "
        "(5.746 Pa), solids 2500 kg/m3 (x_s = 0.2049 by mass, 9.33 % by volume), K_solids = 50 GPa; "
        "its data hold to 315 degC")


# -- the mixture ---------------------------------------------------------------------------------------------------

@pytest.mark.parametrize("name", ["bentonite", "sepiolite"])
def test_mass_balance_at_the_reference(name):
    m = fluid.mud(name)
    state = m.state_si(T_REF, P_REF)
    assert state.density == pytest.approx(m.density, rel=1e-9)
    assert state.viscosity == pytest.approx(m.plastic_viscosity, rel=1e-12)
    assert state.yield_stress == m.yield_point
    assert 0 < _mass_fraction(m) < 1


def test_hot_sepiolite_lies_between_its_water_and_its_solids():
    m = fluid.mud("sepiolite")
    state, water = m.state_si(573.15, 20e6), fluid.water_si(573.15, 20e6)
    assert water.density < state.density < m.solids_density
    x = _mass_fraction(m)  # the solids keep their mass fraction: the volumes add
    assert 1 / state.density == pytest.approx(x / m.solids_density + (1 - x) / water.density, rel=1e-12)
    assert state.density == pytest.approx(859.02, abs=0.01)
    assert state.vapour_pressure == water.vapour_pressure


@pytest.mark.parametrize("name, T, p", [("bentonite", 293.15, 0.1e6), ("bentonite", 423.15, 20e6),
                                        ("sepiolite", 573.15, 20e6)])
def test_woods_moduli_and_speed_of_sound(name, T, p):
    m = fluid.mud(name)
    state, water = m.state_si(T, p), fluid.water_si(T, p)
    phi = _mass_fraction(m) * state.density / m.solids_density
    assert state.bulk_modulus == pytest.approx(1 / (phi / m.solids_modulus + (1 - phi) / water.bulk_modulus),
                                               rel=1e-12)
    assert state.isothermal_bulk_modulus == pytest.approx(
        1 / (phi / m.solids_modulus + (1 - phi) / water.isothermal_bulk_modulus), rel=1e-12)
    assert state.speed_of_sound == pytest.approx(math.sqrt(state.bulk_modulus / state.density), rel=1e-12)
    # mineral solids are stiffer than water: the mud is stiffer, and the isentropic modulus stays the larger
    assert state.bulk_modulus > water.bulk_modulus
    assert state.bulk_modulus > state.isothermal_bulk_modulus
    # Wood's density effect: at room temperature the heavy mud carries sound slower than its water
    if T == T_REF:
        assert state.speed_of_sound < water.speed_of_sound


def test_soft_solids_soften_the_mud():
    soft = replace(fluid.mud("bentonite"), solids_modulus=1e9)  # a hypothetical solid softer than water
    state, water = soft.state_si(T_REF, 1e6), fluid.water_si(T_REF, 1e6)
    assert state.bulk_modulus < water.bulk_modulus


def test_plastic_viscosity_follows_the_water():
    m = fluid.mud("bentonite")
    ratio = fluid.water_si(423.15, 20e6).viscosity / fluid.water_si(T_REF, 20e6).viscosity
    state = m.state_si(423.15, 20e6)
    assert state.viscosity / m.plastic_viscosity == pytest.approx(ratio, rel=1e-12)
    assert 0.15 < ratio < 0.25  # water thins about fivefold from 20 to 150 degC
    assert state.yield_stress == m.yield_point  # held constant with temperature


def test_state_is_cached():
    m = fluid.mud("sepiolite")
    assert m.state_si(400.0, 5e6) is m.state_si(400, 5000000)


def test_zero_yield_point_is_newtonian():
    b = fluid.mud("bentonite")
    newtonian = replace(b, name="bentonite, no yield", yield_point=0.0)
    state, plastic = newtonian.state_si(350.0, 10e6), b.state_si(350.0, 10e6)
    assert state.yield_stress == 0.0
    assert replace(state, yield_stress=plastic.yield_stress) == plastic  # the yield point changes nothing else
    dp = np.array([-2e6, -1.0, 0.0, 1e-3, 5e3, 1e6])
    q = fluid.bingham_slot_flow_si(dp, W, H, L, state.viscosity, state.yield_stress)
    np.testing.assert_allclose(q, _newtonian_slot(dp, state.viscosity), rtol=1e-12, atol=0)
    he = fluid.hedstrom_number_si(state.density, state.yield_stress, state.viscosity, 0.05)
    assert he == 0.0 and fluid.hanks_critical_reynolds(he) == 2100.0


# -- the Bingham flow laws -----------------------------------------------------------------------------------------

def test_slot_law_by_hand():
    # 15 cP, tau_y = 4.788 Pa, 1 MPa over W = 0.1 m, h = 25 um, L = 50 mm:
    #   Newtonian W h^3 dp / (12 mu L) = 0.1 * 1.5625e-14 * 1e6 / (12 * 0.015 * 0.05) = 1.7361111e-7 m3/s;
    #   a = 2 tau_y L / h = 2 * 4.788 * 0.05 / 25e-6 = 19152 Pa, s = a / dp = 0.019152,
    #   1 - 1.5 s + 0.5 s^3 = 1 - 0.028728 + 3.5125e-6 = 0.9712755; Q = 1.6862422e-7 m3/s.
    q = fluid.bingham_slot_flow_si(1e6, W, H, L, 0.015, 4.788)
    assert isinstance(q, float)
    assert q == pytest.approx(1.6862422e-7, rel=1e-7)
    assert fluid.bingham_slot_flow_si(-1e6, W, H, L, 0.015, 4.788) == -q  # signed with dp


def test_no_flow_below_the_threshold_and_a_smooth_start_at_it():
    mu, tau = 0.015, 4.788
    a = 2 * tau * L / H
    below = np.array([-a, -0.5 * a, 0.0, 0.5 * a, a])
    assert np.all(fluid.bingham_slot_flow_si(below, W, H, L, mu, tau) == 0.0)
    scale = W * H**3 * a / (12 * mu * L)  # the Newtonian flow at the threshold
    for e in (1e-2, 1e-3, 1e-4):
        dp = a * (1 + e)
        q = fluid.bingham_slot_flow_si(dp, W, H, L, mu, tau)
        assert q / scale == pytest.approx(1.5 * e**2, rel=3 * e)  # Q ~ 3/2 a e^2: the flow -> 0 ...
        step = 1e-2 * a * e  # a central difference, inside the flowing side
        slope = (fluid.bingham_slot_flow_si(dp + step, W, H, L, mu, tau)
                 - fluid.bingham_slot_flow_si(dp - step, W, H, L, mu, tau)) / (2 * step)
        # ... and its slope (C / a) (1 - s^3), s = 1 / (1 + e), about 3 e: -> 0
        assert slope / (scale / a) == pytest.approx(1 - (1 + e) ** -3, rel=1e-3)
        assert slope / (scale / a) < 3 * e


def test_slot_law_broadcasts():
    q = fluid.bingham_slot_flow_si(np.array([[1e5], [1e6]]), W, np.array([20e-6, 25e-6, 30e-6]), L, 0.015, 4.788)
    assert q.shape == (2, 3)
    assert q[1, 1] == fluid.bingham_slot_flow_si(1e6, W, 25e-6, L, 0.015, 4.788)
    assert np.all(np.diff(q, axis=1) > 0) and np.all(q[1] > q[0])


def test_hedstrom_and_reynolds_by_hand():
    # 1198.26 * 4.788 * 0.05^2 / 0.015^2 = 63747.432; 1198.26 * 2 * 0.05 / 0.015 = 7988.4
    assert fluid.hedstrom_number_si(1198.26, 4.788, 0.015, 0.05) == pytest.approx(63747.432, rel=1e-12)
    assert fluid.bingham_reynolds_si(1198.26, -2.0, 0.05, 0.015) == pytest.approx(7988.4, rel=1e-12)
    np.testing.assert_allclose(fluid.hedstrom_number_si(1000.0, [0.0, 1.0], 0.01, 0.1), [0.0, 1e5], rtol=1e-14)


def _hanks_by_root(he):
    """Hanks' two equations as published, solved by brentq on x_c."""
    x = brentq(lambda x: x / (1 - x) ** 3 - he / 16800, 0.0, 1.0 - 1e-12, xtol=1e-15, rtol=1e-15)
    return he * (1 - 4 / 3 * x + x**4 / 3) / (8 * x)


def test_hanks_critical_reynolds():
    assert fluid.hanks_critical_reynolds(0.0) == 2100.0
    assert fluid.hanks_critical_reynolds(1e-9) == pytest.approx(2100.0, rel=1e-12)  # continuous at He -> 0
    for he, re_c in [(1e3, 2289.58), (1e4, 3328.77), (1e5, 6815.60), (1e6, 15289.1)]:
        assert fluid.hanks_critical_reynolds(he) == pytest.approx(re_c, rel=1e-6)
        assert fluid.hanks_critical_reynolds(he) == pytest.approx(_hanks_by_root(he), rel=1e-9)
    he = np.concatenate([[0.0], np.logspace(-6, 9, 61)])
    re_c = fluid.hanks_critical_reynolds(he)
    assert re_c.shape == he.shape and np.all(np.diff(re_c) > 0)
    assert re_c[-1] == pytest.approx(4200 * (1e9 / 16800) ** (1 / 3), rel=0.01)  # the large-He asymptote
    assert re_c[17] == fluid.hanks_critical_reynolds(float(he[17]))


# -- the fluid door and the errors ------------------------------------------------------------------------------

def test_fluid_state_si():
    assert fluid.fluid_state_si("water", 400.0, 5e6) is fluid.water_si(400.0, 5e6)
    assert fluid.water_si(400.0, 5e6).yield_stress == 0.0  # water is Newtonian
    m = fluid.mud("sepiolite")
    assert fluid.fluid_state_si(m, 400.0, 5e6) is m.state_si(400.0, 5e6)
    for bad in ("bentonite", None, 3.0):
        with pytest.raises(TypeError, match=r"fluid = .* is not a drilling fluid: give \"water\" or a DrillingMud"):
            fluid.fluid_state_si(bad, 400.0, 5e6)


GOOD = dict(name="m", density=1200.0, plastic_viscosity=0.015, yield_point=5.0, solids_density=2650.0,
            solids_modulus=50e9, max_temperature=473.15)


@pytest.mark.parametrize("field, value, message", [
    ("yield_point", -1.0, r"^yield_point = -1.0 Pa is outside the valid range \[0, 50\] Pa"),
    ("yield_point", math.nan, r"^yield_point = nan Pa"),
    ("density", 998.0, r"^density = 998.0 kg/m3 is outside the valid range \(998.2\d*, 2300\] kg/m3"),
    ("density", 2400.0, r"^density = 2400.0 kg/m3 is outside"),
    ("plastic_viscosity", 0.0, r"^plastic_viscosity = 0.0 Pa s is outside the valid range \(0, 0.2\]"),
    ("solids_density", 1100.0, r"^solids_density = 1100.0 kg/m3 is outside the valid range \(1200, 5000\]"),
    ("solids_modulus", math.inf, r"^solids_modulus = inf Pa"),
    ("max_temperature", 700.0, r"^max_temperature = 700.0 K is outside the valid range \(293.15, 643.15\]"),
    ("name", "", r"^name = '': a drilling mud needs a name"),
])
def test_named_errors(field, value, message):
    with pytest.raises(ValueError, match=message):
        DrillingMud(**{**GOOD, field: value})


def test_a_quantity_is_refused():
    with pytest.raises(TypeError, match=r"^density = .* is not a real number: DrillingMud takes SI floats"):
        DrillingMud(**{**GOOD, "density": Q_(10, "lb/gal")})


def test_above_the_muds_temperature_limit():
    with pytest.raises(ValueError, match=r"^temperature T = 523.15 K \(250 degC\) is above the highest temperature "
                                         r"of the mud 'bentonite', 200 degC"):
        fluid.mud("bentonite").state_si(523.15, 20e6)
    fluid.mud("sepiolite").state_si(523.15, 20e6)  # the sepiolite mud holds there
    with pytest.raises(ValueError, match="vapour pressure"):  # the base water's limits stay
        fluid.mud("sepiolite").state_si(573.15, 1e6)


@pytest.mark.parametrize("kwargs, message", [
    (dict(yield_stress=-1.0), r"^yield_stress = -1.0 Pa must be finite and >= 0 Pa"),
    (dict(gap=0.0), r"^gap = 0.0 m must be finite and > 0 m"),
    (dict(dp=math.nan), r"^dp = nan Pa must be finite"),
])
def test_slot_law_errors(kwargs, message):
    args = dict(dp=1e6, width=W, gap=H, length=L, plastic_viscosity=0.015, yield_stress=4.788) | kwargs
    with pytest.raises(ValueError, match=message):
        fluid.bingham_slot_flow_si(**args)


def test_hanks_errors():
    with pytest.raises(ValueError, match=r"^hedstrom = -1.0 must be finite and >= 0$"):
        fluid.hanks_critical_reynolds(-1.0)
