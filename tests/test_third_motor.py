"""A third motor is a new drive and its data: a one-piston toy drive, solved by the same chamber motor."""

import dataclasses
import math

import pytest

from pmcalc import Q_
from pmcalc.axial_module import AxialModule
from pmcalc.control_volume import MotorModel
from pmcalc.control_volume.drive import ChamberDrive
from pmcalc.control_volume.model import DriveMotor
from pmcalc.control_volume.rotary import RotaryMotorModel
from pmcalc.kinematics import cam as cam_law


class OnePiston:
    """A toy chamber drive: one double-acting piston of 1 in^2 on a two-harmonic barrel cam of 1 in stroke."""

    cam = cam_law("harmonic", Q_(1, "in"), Q_(2, "in"), 2)
    swept_area_si, moving_mass_si, friction, port_count = Q_(1, "in**2").to("m**2").m, 0.5, 0.05, 1
    displacement_si = 2 * cam.harmonics * swept_area_si * cam.stroke_si

    def cam_force_si(self, th, P_A, P_B, omega):
        force = self.swept_area_si * (P_A - P_B) - self.moving_mass_si * self.cam.acceleration_si(th) * omega**2
        return force, force


N, PS, PE = Q_(100, "rpm"), Q_(2600, "psi"), Q_(2000, "psi")


def test_the_drives_satisfy_the_protocol():
    assert isinstance(OnePiston(), ChamberDrive)
    assert isinstance(MotorModel.from_data().module, AxialModule)
    assert isinstance(MotorModel.from_data().module, ChamberDrive)
    assert isinstance(RotaryMotorModel.from_data().module, ChamberDrive)
    assert not isinstance(object(), ChamberDrive)
    with pytest.raises(TypeError, match="is not a chamber drive"):
        DriveMotor.from_data(AxialModule.from_data().cam)


def test_the_toy_motor_runs():
    motor = DriveMotor.from_data(OnePiston())
    run = motor.simulate(N, PS, PE)
    assert run.regime == "motor"
    assert 0 < run.volumetric_efficiency <= 1 and 0 < run.efficiency < 1
    # the energy balance closes as the solve converges (measured: 1.2e-4 at rtol 1e-6, 1.3e-6 at 1e-8)
    assert abs(run.energy_balance) < 2e-4
    assert abs(motor.simulate(N, PS, PE, rtol=1e-8).energy_balance) < 5e-6
    # by hand: D = 2 m A S = 4 in^3/rev, the ideal torque dp D / (2 pi) = 600 * 4 / (2 pi) in*lbf = 31.8 ft*lbf;
    # friction (mu = 0.05) and the ports cost some of it, leakage none of the torque
    ideal = 600 * 4 / (2 * math.pi) / 12
    assert motor.displacement.to("in**3/rev").m == pytest.approx(4.0, rel=1e-12)
    assert run.ideal_torque.to("ft*lbf").m == pytest.approx(ideal, rel=1e-12)
    assert 0.7 * ideal < run.mean_torque.to("ft*lbf").m < ideal
    # the flow the piston swallows, D N, and the leakage on top of it
    assert run.mean_supply_flow.to("gpm").m > run.ideal_flow.to("gpm").m * 0.999
    assert run.ideal_flow.to("in**3/min").m == pytest.approx(4.0 * 100, rel=1e-12)


def test_the_toy_motor_is_built_and_changed_like_the_others():
    motor = DriveMotor.from_data(OnePiston(), modules=2, clearance=Q_(0.002, "in"))
    assert motor.modules == 2 and motor.clearance == Q_(0.002, "in")
    tighter = motor.with_(clearance=Q_(0.0005, "in"))
    assert tighter.module is motor.module and tighter.clearance == Q_(0.0005, "in")
    assert tighter.gaps()["piston"].clearance < motor.gaps()["piston"].clearance
    with pytest.raises(TypeError, match="no design value"):
        DriveMotor.from_data(OnePiston(), bore=Q_(1, "in"))


@pytest.mark.parametrize("kind", [MotorModel, RotaryMotorModel])
def test_the_motors_are_built_and_changed_the_same_way(kind):
    model = kind.from_data()
    assert dataclasses.is_dataclass(model) and kind.__dataclass_params__.frozen
    with pytest.raises(dataclasses.FrozenInstanceError):
        model.temperature = Q_(300, "degC")
    hot = model.with_(temperature=Q_(300, "degC"))
    assert hot == dataclasses.replace(model, temperature=Q_(300, "degC"))
    assert hot == kind.from_data(temperature=Q_(300, "degC"))
    assert hot.si.T_f == pytest.approx(573.15) and model.si.T_f == pytest.approx(293.15)
    # the derived geometry follows a change of the design values
    fewer = model.with_(harmonics=2)
    assert fewer.module.cam.harmonics == 2 and fewer.module is not model.module
    assert isinstance(fewer.module, ChamberDrive)


def test_the_readme_shows_the_third_motor_in_ten_lines():
    """The README's example of a third motor (run by tests/test_readme.py) is ten lines: a drive and its solve."""
    import re
    from pathlib import Path

    text = (Path(__file__).resolve().parents[1] / "README.md").read_text(encoding="utf-8")
    section = text[text.index("### A third motor"):]
    block = re.search(r"```python\n(.*?)```", section, re.S).group(1)
    lines = [line for line in block.splitlines() if line.strip()]
    assert len(lines) <= 10, f"the README's third motor takes {len(lines)} lines"
    assert "DriveMotor.from_data(" in block and "def cam_force_si" in block
