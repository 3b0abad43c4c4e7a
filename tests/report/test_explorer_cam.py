"""The cam explorer driven from Python: controls in, recomputed numbers out."""

import math

import pytest

from pmcalc import Q_
from pmcalc.axial_module import Motor, design_module
from pmcalc.report.explorers.cam import CamExplorer


@pytest.fixture(scope="module")
def explorer():
    return CamExplorer(draw=True)


def test_defaults_are_the_design_module(explorer):
    r = explorer.result
    expected = design_module()
    assert r.max_pressure_angle.to("deg").m == pytest.approx(math.degrees(math.atan(1.5)))
    assert r.mean_torque.m == pytest.approx(expected.mean_torque(Q_(600, "psi"), Q_(200, "rpm")).m)
    assert r.start.can_start and r.modules == 2
    assert "starts from every angle" in explorer.readout.value
    assert "2 modules" in explorer.summary()


def test_controls_recompute(explorer):
    c = explorer.controls
    c["law"].value = "cycloidal"
    c["harmonics"].value = 3
    c["stroke"].value = 1.0
    c["radius"].value = 0.8
    c["friction"].value = 0.0
    c["speed"].value = 1000.0
    r = explorer.result
    # Cycloidal peak v = 2 S m / pi: tan(phi_max) = 2 * 1.0 * 3 / (pi * 0.8).
    assert r.max_pressure_angle.to("deg").m == pytest.approx(math.degrees(math.atan(6 / (math.pi * 0.8))))
    # No friction: the mean is dp D/(2 pi) whatever the speed; D = 2 m A_p S.
    area = math.pi / 4 * (2.25**2 - 1.0)
    assert r.module.displacement.to("in**3/rev").m == pytest.approx(2 * 3 * area * 1.0)
    assert r.mean_torque.to("in*lbf").m == pytest.approx(600 * 6 * area / (2 * math.pi), rel=1e-9)
    assert r.efficiency == pytest.approx(1.0)
    c["modules"].value = 1
    assert not explorer.result.start.can_start  # one module never starts at its dwells
    c["modules"].value = 3
    c["differential_pressure"].value = 1200.0
    motor = Motor(explorer.result.module, 3)
    expected = motor.stats(Q_(1200, "psi"), Q_(1000, "rpm"))
    assert explorer.result.motor.ripple == pytest.approx(expected.ripple)
    assert explorer.result.motor.mean.m == pytest.approx(expected.mean.m)


def test_friction_lowers_the_torque_and_blocks_one_module(explorer):
    c = explorer.controls
    c["law"].value = "harmonic"
    c["modules"].value = 1
    c["friction"].value = 0.0
    ideal = explorer.result.mean_torque.m
    c["friction"].value = 0.2
    assert explorer.result.mean_torque.m < ideal
    assert explorer.result.start.blocked.to("deg").m > 0
    assert "cannot start" in explorer.readout.value


def test_a_wedged_contact_is_reported_not_raised(explorer):
    c = explorer.controls
    c["stroke"].value = 3.0
    c["radius"].value = 0.4
    c["harmonics"].value = 4
    c["friction"].value = 0.3
    c["speed"].value = 3000.0
    c["differential_pressure"].value = 100.0
    assert explorer.result is None
    assert "wedges the contact" in explorer.readout.value and "no solution" in explorer.summary()
    c["friction"].value = 0.05
    assert explorer.result is not None
