"""Both motors on the same physics: fed a flow, on mud, the pressure for a torque, the block diagram's limit."""

import math

import pytest

from pmcalc import Q_, comparison
from pmcalc.control_volume import MotorModel
from pmcalc.control_volume.rotary import RotaryMotorModel

PE = Q_(2000, "psi")


@pytest.fixture(scope="module")
def rotary():
    return RotaryMotorModel.from_data()


def test_a_motor_fed_a_flow_draws_it(rotary):
    run = comparison.at_flow(rotary, Q_(60, "gpm"), Q_(600, "psi"), PE)
    assert run.mean_supply_flow.to("gpm").m == pytest.approx(60, rel=1e-4)
    # the leakage takes a share of the flow: the motor turns slower than Q / D, at the speed of its leak-free share
    ideal = 60 / rotary.displacement.to("gal/turn").m  # rpm
    assert 0.6 * ideal < run.rotary_speed.to("rpm").m < 0.9 * ideal
    leak = sum(v.to("gpm").m for v in run.leakage_flows.values())
    assert run.rotary_speed.to("rpm").m == pytest.approx((60 - leak) / rotary.displacement.to("gal/turn").m,
                                                          rel=0.05)


def test_a_flow_that_cannot_turn_the_motor_is_an_error(rotary):
    with pytest.raises(comparison.SolverError, match="flow_rate = 1 gpm"):
        comparison.at_flow(rotary, Q_(1, "gpm"), Q_(600, "psi"), PE, max_iter=4)


def test_the_pressure_for_a_torque_gives_that_torque():
    axial = MotorModel.from_data()
    target = Q_(500, "ft*lbf")
    for statistic in ("mean", "minimum"):
        dp, run = comparison.pressure_for_torque(axial, target, Q_(200, "rpm"), PE, statistic=statistic)
        got = run.mean_torque if statistic == "mean" else run.torque.min()
        assert got.to("ft*lbf").m == pytest.approx(500, rel=1e-3)
        assert 600 < dp.to("psi").m < 1200
    assert comparison.pressure_for_torque(axial.with_(modules=1), Q_(5000, "ft*lbf"), Q_(200, "rpm"), PE,
                                          high=Q_(1000, "psi")) == (None, None)
    with pytest.raises(ValueError, match="statistic"):
        comparison.pressure_for_torque(axial, target, Q_(200, "rpm"), PE, statistic="median")


def test_a_mud_past_its_data_is_refused_not_solved(rotary):
    rows = comparison.fluid_comparison({"rotary": rotary}, ["bentonite"], [Q_(20, "degC"), Q_(300, "degC")],
                                       Q_(60, "gpm"), Q_(600, "psi"), PE)
    cold, hot = rows
    assert cold.run is not None and cold.laws_hold
    assert hot.run is None and "max_temperature" in hot.refused and not hot.laws_hold


def test_the_block_diagram_study_orders_the_torques(rotary):
    s = comparison.block_diagram_study(rotary, Q_(200, "rpm"), Q_([300, 900], "psi"), PE)
    D = rotary.displacement.to("m**3/turn").m
    dp = Q_([300, 900], "psi").to("Pa").m
    assert s["lossless_torque"].to("N*m").m == pytest.approx(dp * D / (2 * math.pi), rel=1e-12)
    assert all(s["lossless_torque"] > s["block_torque"])
    assert all(s["block_torque"] > s["mean_torque"])
    assert all(s["mean_torque"] > s["min_torque"])
    assert s["ideal_flow"].to("gpm").m == pytest.approx(D * 200 / 3.785411784e-3, rel=1e-9)  # m**3/rev x rpm
