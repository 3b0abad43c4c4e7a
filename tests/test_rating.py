"""The motors' ratings (pmcalc.rating): just above the rating the binding check fails, just below every check
holds, for the axial motor of several module counts and the rotary motor at 20 C and 300 C; the PDM's rating is
its maker's, and it has none above its elastomer's limit."""

from __future__ import annotations

import pytest

from pmcalc import Q_, strength
from pmcalc.control_volume import MotorModel
from pmcalc.control_volume.rotary import RotaryMotorModel
from pmcalc.pdm import load
from pmcalc.rating import Rating, rating

EXHAUST = Q_(2000, "psi")


def _checks_at(model, dp):
    run = model.simulate(Q_(200, "rpm"), EXHAUST + dp, EXHAUST, rtol=1e-6, periodic_tol=1e-6, points=721, warn=False)
    return strength.run_checks(model, run, EXHAUST + dp, EXHAUST)


@pytest.mark.parametrize("model, temperature", [
    (MotorModel.from_data(), 20), (MotorModel.from_data(), 300), (MotorModel.from_data(modules=6), 300),
    (RotaryMotorModel.from_data(), 20), (RotaryMotorModel.from_data(), 300)])
def test_just_above_the_rating_a_check_fails_and_just_below_all_hold(model, temperature):
    r = rating(model, Q_(temperature, "degC"))
    assert isinstance(r, Rating) and r.rated
    hot = model.with_(temperature=Q_(temperature, "degC"))
    below, above = _checks_at(hot, r.pressure * (1 - 2e-3)), _checks_at(hot, r.pressure * (1 + 2e-3))
    assert strength.survives(below)
    failing = [c.name for c in above if not c.ok]
    assert failing == [r.binding]
    # at the rating the binding check is at its limit (to the periodic solve's tolerance), and holds
    assert r.checks and max(c.ratio for c in r.checks) == pytest.approx(1.0, abs=1e-4)
    assert r.speed.to("rpm").m == pytest.approx(200) and r.temperature.to("degC").m == pytest.approx(temperature)
    assert r.torque.to("ft*lbf").m > 0


def test_the_papers_axial_design_is_bound_by_its_cam_balls():
    # the 3/8 in balls bind near 488 psi at both temperatures (the M50 tracks keep their 58 HRC at 300 C), well
    # below the 600 psi the paper runs at; six modules' rotor torque binds first at 300 C (the steel's 0.80)
    cold, hot = rating(MotorModel.from_data(), Q_(20, "degC")), rating(MotorModel.from_data(), Q_(300, "degC"))
    assert cold.binding == hot.binding == "cam ball contact"
    assert cold.pressure.to("psi").m == pytest.approx(487.7, abs=0.5)
    assert hot.pressure.to("psi").m == pytest.approx(487.9, abs=0.5)
    six = rating(MotorModel.from_data(modules=6), Q_(300, "degC"))
    assert six.binding == "rotor torsion" and six.pressure < hot.pressure


def test_the_pdm_is_rated_by_its_maker_and_not_above_its_elastomer():
    pdm = load("288-56-3")
    r = rating(pdm, Q_(150, "degC"))
    assert r.pressure == pdm.operating_differential_pressure and r.checks == ()
    assert r.torque.to("ft*lbf").m == pytest.approx(pdm.torque(pdm.operating_differential_pressure).to("ft*lbf").m)
    hot = rating(pdm, Q_(200, "degC"))
    assert not hot.rated and "177 C" in hot.binding and "not rated" in str(hot)


def test_bad_input():
    with pytest.raises(TypeError, match="is not a PDM, a MotorModel or a RotaryMotorModel"):
        rating("a turbine")
    with pytest.raises(ValueError, match="rotary_speed"):
        rating(MotorModel.from_data(), rotary_speed=Q_(0, "rpm"))
