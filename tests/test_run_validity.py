"""Each Run's validity numbers at its own point: the quasi-static ratio by hand, its growth with speed, and the
validity table naming each number's limit."""

import math

import numpy as np
import pytest

from pmcalc import Q_
from pmcalc.control_volume import MotorModel
from pmcalc.control_volume.results import QUASI_STATIC_LIMIT


@pytest.fixture(scope="module")
def model():
    return MotorModel.from_data()


def test_the_quasi_static_ratio_by_hand():
    model = MotorModel.from_data(modules=1)  # one module: the run's supply flow is the module's own
    run = model.simulate(Q_(200, "rpm"), Q_(2600, "psi"), Q_(2000, "psi"))
    omega = 200 * 2 * math.pi / 60
    op = model.operating_point_si(omega, Q_(2600, "psi").to("Pa").m, Q_(2000, "psi").to("Pa").m)
    grid = np.linspace(0, model.period_si(), 20001)
    V = float(np.mean(model.volumes_si(grid[:-1])[0]))  # a uniform grid over one period: its mean
    q = float(np.max(run.supply_flow.to("m**3/s").m))
    tau = V / op.mean_bulk_modulus * op.rho * q / (model.si.C_d * model.si.A_max) ** 2
    assert run.quasi_static_ratio == pytest.approx(tau * omega / model.si.theta_r, rel=2e-3)
    assert run.quasi_static_ratio < QUASI_STATIC_LIMIT  # water is stiff: the chamber follows its port
    assert run.validity()["quasi-static ratio"] == (run.quasi_static_ratio, "< 0.1 (chapter 3's law)")


def test_the_quasi_static_ratio_grows_as_the_square_of_the_speed(model):
    # tau grows with the flow (the orifice's resistance), and the port opens faster: omega^2 at a fixed leakage
    slow, fast = (model.simulate(Q_(n, "rpm"), Q_(2600, "psi"), Q_(2000, "psi")).quasi_static_ratio for n in (200, 600))
    assert fast / slow == pytest.approx(9.0, rel=0.1)
