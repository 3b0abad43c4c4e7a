"""A motor that carries its rating: each run's differential pressure over it, a law of the run, a named warning
above it."""

import warnings

import pytest

from pmcalc import Q_
from pmcalc.control_volume import MotorModel, RotaryMotorModel, ValidityWarning
from pmcalc.rating import rated, rating

PE = Q_(2000, "psi")


@pytest.fixture(scope="module")
def axial():
    return rated(MotorModel.from_data())


def test_a_rated_motor_carries_its_rating(axial):
    assert axial.rated_pressure == rating(MotorModel.from_data()).pressure
    plain = MotorModel.from_data().simulate(Q_(200, "rpm"), PE + Q_(400, "psi"), PE)
    assert plain.rating_ratio != plain.rating_ratio and "inside its rating" not in plain.laws  # NaN: not known
    run = axial.simulate(Q_(200, "rpm"), PE + Q_(400, "psi"), PE)
    assert run.rating_ratio == pytest.approx(400 / axial.rated_pressure.to("psi").m, rel=1e-12)
    assert run.laws["inside its rating"] and run.validity()["rating ratio"] == (run.rating_ratio, "<= 1 (its rating)")
    assert run.mean_torque == plain.mean_torque  # the rating changes no number of the solve


def test_above_its_rating_a_run_warns_by_name(axial):
    dp = 1.2 * axial.rated_pressure
    with pytest.warns(ValidityWarning, match=r"inside its rating: rating ratio 1\.2, valid <= 1 \(its rating\)"):
        run = axial.simulate(Q_(200, "rpm"), PE + dp, PE)
    assert not run.laws["inside its rating"]
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        axial.simulate(Q_(200, "rpm"), PE + 1.2 * axial.rated_pressure, PE, warn=False)  # asked not to warn


def test_the_rotary_motor_too():
    m = RotaryMotorModel.from_data().with_(rated_pressure=Q_(500, "psi"))
    assert m.simulate(Q_(200, "rpm"), PE + Q_(250, "psi"), PE).rating_ratio == pytest.approx(0.5, rel=1e-12)
    with pytest.raises(TypeError, match="is not a piston motor"):
        rated("288-56-3")
