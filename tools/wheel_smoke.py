"""Run every model of an installed pmcalc, from a folder outside the checkout (tests/test_wheel.py runs it in a
fresh virtual environment with the built wheel installed). Prints one line a model; exits non-zero on a failure."""

import sys
from pathlib import Path

import pmcalc
from pmcalc import Q_, equation
from pmcalc import requirements as req
from pmcalc.core import data

here = Path(pmcalc.__file__).resolve().parent
print("pmcalc", pmcalc.__version__, "from", here)
if "--installed" in sys.argv:  # the copy in the wheel, read through importlib.resources
    assert data.data_dir() == here / "data", data.data_dir()
print("data from", data.data_dir())
assert "matplotlib" not in sys.modules

print("equation 2:", equation(2))
print("rocks:", len(data.rocks()), "survey:", len(data.load_pdm_survey()), "design:", len(data.requirements_design()))
print("bit torque:", req.bit_torque(Q_(8, "in"), Q_(21.8, "ksi"), req.depth_of_cut(Q_(30, "ft/hr"), Q_(150, "rpm"))))

from pmcalc import pdm, pdm_capability  # noqa: E402

motors = pdm.motors()
first = next(iter(motors.values()))
print("pdm:", sorted(motors), pdm_capability.largest_bit(first, Q_(21.8, "ksi"), Q_(0.04, "in/rev")))

from pmcalc import axial_module, kinematics, swashplate  # noqa: E402

module = axial_module.design_module()
print("axial module:", module.mean_torque_si(600 * 6894.757, 200 * 2 * 3.141592653589793 / 60), "N m")
print("cam:", kinematics.cam("harmonic", Q_(1, "in"), Q_(2, "in"), 2))
print("swash plate:", swashplate.design_motor())

from pmcalc import cam_design, housing  # noqa: E402

print("cam design:", cam_design.preferred_ratio("harmonic", 2, 0.1))
print("housing:", housing.modules_needed(Q_(3000, "ft*lbf"), Q_(700, "ft*lbf")))

from pmcalc import rotary  # noqa: E402

print("rotary:", sorted(rotary.configurations()))

from pmcalc import fluid  # noqa: E402

print(fluid.water(Q_(300, "degC"), Q_(3000, "psi")).describe())

from pmcalc.control_volume import MotorModel  # noqa: E402

run = MotorModel.from_data(modules=3, port_area=Q_(0.5, "in**2")).simulate(Q_(200, "rpm"), Q_(2600, "psi"),
                                                                            Q_(2000, "psi"))
print("control volume:", run.mean_torque, run.volumetric_efficiency)

from pmcalc import drillstring  # noqa: E402

print("drillstring:", drillstring.Drillstring.from_data().natural_frequencies(2))
print("every model ran")
