"""The generated unit twins (pmcalc.core.quantities.twin): a quantity function from its SI twin and the symbol
table, its numpydoc Parameters block generated with each symbol's unit and range, bad input refused by name."""

import importlib
import inspect
import math

import numpy as np
import pytest

from pmcalc import Q_, axial_module, drillstring, kinematics, requirements, rotary, swashplate
from pmcalc.core.quantities import result, speed_result, twin, twin_property


def test_a_generated_twin_converts_calls_and_returns():
    t = requirements.bit_torque(Q_(8, "in"), Q_(44, "ksi"), Q_(0.1, "in/rev"), factor=1.5)
    si = requirements.bit_torque_si(8 * 0.0254, 44e3 * 6894.757293168361, 0.1 * 0.0254, 1.5)  # m per revolution
    assert t.units == Q_(1, "ft*lbf").units
    assert t.to("N*m").m == pytest.approx(si, rel=1e-12)
    assert t.to("in*lbf").m == pytest.approx(1.5 * 8**2 * 44e3 / 8 * 0.1, rel=1e-12)  # eq. (2) by hand


def test_the_signature_and_the_generated_docstring():
    assert str(inspect.signature(requirements.bit_torque)) == "(bit_diameter, ucs, depth_of_cut, *, factor=1.0)"
    doc = requirements.bit_torque.__doc__
    assert "Parameters\n----------\nbit_diameter : Quantity (in)\n    bit diameter (d_b), valid (0, inf) in" in doc
    assert "factor : float, default 1.0" in doc and "Returns\n-------\nQuantity (ft·lbf)" in doc
    assert doc.index("Parameters") < doc.index("References") < doc.index("Examples")
    assert requirements.bit_torque.__twin_of__ == "bit_torque_si"


def test_bad_input_names_the_parameter_its_value_and_the_range():
    with pytest.raises(ValueError, match=r"bit_diameter = -8 in is outside the valid range \(0, inf\) in"):
        requirements.bit_torque(Q_(-8, "in"), Q_(44, "ksi"), Q_(0.1, "in/rev"))
    with pytest.raises(ValueError, match=r"factor = 0.5 is outside the valid range \[1, inf\)"):
        requirements.bit_torque(Q_(8, "in"), Q_(44, "ksi"), Q_(0.1, "in/rev"), factor=0.5)
    with pytest.raises(ValueError, match=r"torque = -1 ft·lbf is outside the valid range \[0, inf\) ft·lbf"):
        requirements.largest_bit(Q_(-1, "ft*lbf"), Q_(44, "ksi"), Q_(0.1, "in/rev"))


def test_a_stub_must_name_a_converter_for_every_parameter():
    with pytest.raises(TypeError, match=r"no converter for \['ucs'\], no parameter \['rock'\]"):
        @twin(requirements.rock_bit_parameter_si, "K_rb", bit_diameter="d_b", rock="epsilon")
        def rock_bit_parameter(bit_diameter, ucs):
            """A stub."""


def test_a_method_twin_and_a_converter():
    class Bit:
        def __init__(self, d):
            self.d = d

        def torque_si(self, eps, delta):
            return requirements.bit_torque_si(self.d, eps, delta)

        def ucs(value, name):
            """Quantity (psi) or a plain number of psi"""
            return float(Q_(value, "psi").to("Pa").m) if not hasattr(value, "units") else float(value.to("Pa").m)

        @twin("torque_si", "T", ucs=ucs, depth_of_cut="delta")
        def torque(self, ucs, depth_of_cut):
            """The bit's torque."""

    t = Bit(0.2032).torque(44e3, Q_(0.1, "in/rev"))
    assert t.to("in*lbf").m == pytest.approx(35200, rel=1e-12)
    assert "ucs : Quantity (psi) or a plain number of psi" in Bit.torque.__doc__


# -- the models' twins, generated (issue 26, item 5): each equals result(its SI twin) at a hand-computed point ---
water = importlib.import_module("pmcalc.fluid.water")  # pmcalc.fluid.water is also the function


def same(quantity, expected):
    """The same unit and the same floats (not merely close: the twin is the SI core with the unit attached)."""
    assert quantity.units == expected.units
    assert np.array_equal(np.asarray(quantity.m), np.asarray(expected.m))


def test_axial_module_and_motor_twins():
    module = axial_module.design_module()
    # D = 2 m A_p S = 2 * 2 * pi/4 (2.25^2 - 1^2) in^2 * 1.3125 in per revolution
    same(module.displacement, result(module.displacement_si, "D_p"))
    assert module.displacement.to("in**3/rev").m == pytest.approx(2 * 2 * math.pi / 4 * (2.25**2 - 1) * 1.3125)
    motor = axial_module.Motor(module, 3)
    same(motor.phases, result(motor.phases_si, "theta"))
    assert str(motor.phases.units) == "degree"
    assert motor.phases.m == pytest.approx([0.0, 30.0, 60.0], abs=1e-12)  # beta / 3 = 90 deg / 3 apart


def test_cam_law_twins():
    cam = kinematics.HarmonicCam(Q_(1, "in"), Q_(0.875, "in"), 2)
    same(cam.stroke, result(cam.stroke_si, "S"))
    same(cam.radius, result(cam.radius_si, "r"))
    same(cam.peak_velocity, result(cam.peak_velocity_si(), "v"))
    same(cam.peak_acceleration, result(cam.peak_acceleration_si(), "a"))
    assert (cam.stroke.to("in").m, cam.radius.to("in").m) == pytest.approx((1.0, 0.875))
    assert str(cam.stroke.units) == "inch" and str(cam.peak_velocity.units) == "inch / radian"
    # eq. (6)-(7): v = m S/2 sin(m theta), a = m^2 S/2 cos(m theta): peaks m S/2 = 1 in/rad and m^2 S/2 = 2 in/rad^2
    assert cam.peak_velocity.to("in/rad").m == pytest.approx(1.0, rel=1e-12)
    assert cam.peak_acceleration.to("in/rad**2").m == pytest.approx(2.0, rel=1e-12)


def test_rotary_module_twins():
    m = rotary.RotaryModule.from_data()  # three blades, r_1 = 0.75 in, r_2 = 1.25 in, L_b = 3 in, t_b = t_v
    r1, r2, length, t = 0.75, 1.25, 3.0, 0.1875
    alpha = 2 * math.pi / 3 - 2 * t / r1
    for name, key, value in [("stroke_limit", "alpha_max", math.degrees(alpha)),
                             ("blade_area", "A_b", (r2 - r1) * length), ("pressure_centroid", "r_b_blade", 1.0),
                             ("total_volume", "V_T", 3 * alpha * (r2**2 - r1**2) / 2 * length),
                             ("displacement", "D_p", 2 * 3 * 3 * alpha * (r2**2 - r1**2) / 2 * length),
                             ("ring_stroke", "S", 1.0)]:
        q = getattr(m, name)
        same(q, result(getattr(m, name + "_si"), key))
        assert q.m == pytest.approx(value, rel=1e-12), name  # in the symbol's display unit (deg, in, in^2, ...)
    flow = Q_(100, "gpm")
    # Q / D: 100 gpm = 23100 in^3/min over D in^3/rev
    same(m.speed(flow), speed_result(m.speed_si(flow.to("m**3/s").m)))
    assert m.speed(flow).to("rpm").m == pytest.approx(23100 / m.displacement.to("in**3/rev").m, rel=1e-12)
    assert str(m.speed(flow).units) == "revolutions_per_minute"
    same(m.torque(Q_(600, "psi")), result(m.torque_si(Q_(600, "psi").to("Pa").m), "T_bar"))
    # Pointwise over an array of pressures, with inertia at a speed: each as alone.
    both = m.torque(Q_([600, 1500], "psi"), Q_(200, "rpm"))
    omega = Q_(200, "rpm").to("rad/s").m
    same(both, result([m.torque_si(Q_(p, "psi").to("Pa").m, omega) for p in (600, 1500)], "T_bar"))
    # Without inertia the mean torque is linear in dp: eta_ps eta_hd dp D / (2 pi).
    ideal = 600 * m.displacement.to("in**3/rev").m / (2 * math.pi) / 12
    assert m.torque(Q_(600, "psi")).to("ft*lbf").m == pytest.approx(m.mechanical_efficiency() * ideal, rel=1e-9)


def test_swash_plate_motor_twins():
    motor = swashplate.SwashPlateMotor(7, Q_(0.65, "in"), Q_(0.5, "in"), Q_(18, "deg"))
    stroke, area = 2 * 0.65 * math.tan(math.radians(18)), math.pi / 4 * 0.5**2
    for name, key, value in [("stroke", "S", stroke), ("piston_area", "A_p", area),
                             ("displacement", "D_p", 7 * area * stroke)]:
        same(getattr(motor, name), result(getattr(motor, name + "_si"), key))
        assert getattr(motor, name).m == pytest.approx(value, rel=1e-12), name
    dp, th = Q_(1000, "psi"), Q_(90, "deg")
    same(motor.torque(th, dp), result(motor.torque_si(math.pi / 2, dp.to("Pa").m), "T_r"))
    same(motor.piston_torque(th, dp), result(motor.piston_torque_si(math.pi / 2, dp.to("Pa").m), "T_r"))
    # dp A R_s tan(alpha_b) sin(theta) for each piston on the pressure side (0 < theta < pi), zero on the other.
    angles = math.pi / 2 + 2 * math.pi * np.arange(7) / 7
    each = np.where(np.mod(angles, 2 * math.pi) < math.pi, 1000 * area * 0.65 * math.tan(math.radians(18))
                    * np.sin(angles), 0.0)
    assert motor.piston_torque(th, dp).to("in*lbf").m == pytest.approx(each, rel=1e-12, abs=1e-9)
    assert motor.torque(th, dp).to("in*lbf").m == pytest.approx(each.sum(), rel=1e-12)


def test_drillstring_twin():
    string = drillstring.Drillstring.from_data()
    same(string.natural_frequencies(3), result(string.natural_frequencies_si(3, 10.0), "f_n"))
    same(string.natural_frequencies(2, Q_(20, "ft")),
         result(string.natural_frequencies_si(2, Q_(20, "ft").to("m").m), "f_n"))
    assert str(string.natural_frequencies(1).units) == "hertz"
    # One uniform section, no bottom inertia: a free end, f_n = (n - 1/2) c / (2 L), c = sqrt(G / rho).
    pipe = string.sections[0]
    one = drillstring.Drillstring((pipe,), Q_(0, "kg*m**2"))
    c, length = pipe.si.wave_speed, pipe.si.length
    assert one.natural_frequencies(2, Q_(1, "m")).to("Hz").m == pytest.approx(
        [0.5 * c / (2 * length), 1.5 * c / (2 * length)], rel=1e-4)
    with pytest.raises(ValueError, match=r"count = 0 is outside the valid range: a positive integer"):
        string.natural_frequencies(0)
    with pytest.raises(ValueError, match=r"element_length = -1 ft is outside the valid range \(0, inf\) ft"):
        string.natural_frequencies(3, Q_(-1, "ft"))


def test_vapour_pressure_twin():
    t = Q_([100, 200], "degC")
    same(water.vapour_pressure(t), result([water.vapour_pressure_si(373.15), water.vapour_pressure_si(473.15)],
                                          "p_v"))
    same(water.vapour_pressure(Q_(100, "degC")), result(water.vapour_pressure_si(373.15), "p_v"))
    assert isinstance(water.vapour_pressure(Q_(100, "degC")).m, float)  # a scalar stays a scalar
    assert water.vapour_pressure(Q_(100, "degC")).to("kPa").m == pytest.approx(101.418, abs=1e-3)  # ITS-90
    assert water.vapour_pressure(Q_([[20, 100], [200, 300]], "degC")).shape == (2, 2)


GENERATED = [
    (axial_module.AxialModule, "displacement"), (axial_module.Motor, "phases"),
    (kinematics.CamLaw, "stroke"), (kinematics.CamLaw, "radius"), (kinematics.CamLaw, "peak_velocity"),
    (kinematics.CamLaw, "peak_acceleration"),
    *((rotary.RotaryModule, n) for n in ("blade_area", "displacement", "pressure_centroid", "ring_stroke", "speed",
                                          "stroke_limit", "torque", "total_volume")),
    *((swashplate.SwashPlateMotor, n) for n in ("displacement", "piston_area", "piston_torque", "stroke", "torque")),
    (drillstring.Drillstring, "natural_frequencies"), (water, "vapour_pressure"),
]


@pytest.mark.parametrize(("owner", "name"), GENERATED, ids=lambda x: x if isinstance(x, str) else x.__name__)
def test_each_model_twin_is_generated_with_its_numpydoc_blocks(owner, name):
    member = inspect.getattr_static(owner, name)
    function = member.fget if isinstance(member, property) else member
    assert function.__twin_of__ == name + "_si"
    doc = function.__doc__
    assert "\nReturns\n-------\nQuantity (" in doc
    if isinstance(member, property):
        assert "Parameters\n----------" not in doc  # a property has none
    else:
        assert "\nParameters\n----------\n" in doc and doc.index("Parameters") < doc.index("Returns")
        for parameter in (p for p in inspect.signature(function).parameters if p != "self"):
            assert f"\n{parameter} : " in doc
    if "Examples" in doc:
        assert doc.index("Returns") < doc.index("Examples")


def test_a_generated_property_reads_an_attribute_or_calls_a_method():
    class Piston:
        stroke_si = 0.0254  # an attribute

        def peak_velocity_si(self):  # a method without arguments
            return 0.0254

        @twin_property("stroke_si", "S")
        def stroke(self):
            """S (in)."""

        @twin_property("peak_velocity_si", "v")
        def peak_velocity(self):
            """The largest |dz/dtheta| (in/rad)."""

    assert Piston().stroke.to("in").m == pytest.approx(1.0) and Piston().peak_velocity.to("in/rad").m == 1.0
    assert Piston.stroke.__doc__ == "S (in).\n\nReturns\n-------\nQuantity (in)\n    piston stroke (S)"


def test_a_pointwise_twin_calls_its_scalar_core_at_each_point():
    calls = []

    def power_si(T, N_m):  # by keyword: named for the symbols
        calls.append((type(T), type(N_m)))
        return float(T) * 2 * math.pi * float(N_m)

    @twin(power_si, "P_m", pointwise=True, torque="T", rotary_speed="N_m")
    def power(torque, rotary_speed):
        """T 2 pi N (hp)."""

    p = power(Q_([1000, 2000], "ft*lbf"), Q_(5252.113, "rpm"))
    assert p.to("hp").m == pytest.approx([1000.0, 2000.0], rel=1e-6) and len(calls) == 2
    assert isinstance(power(Q_(1000, "ft*lbf"), Q_(100, "rpm")).m, float)


# The hand-written quantity functions left in these modules, each for a reason twin cannot honestly generate:
LEFT_HAND_WRITTEN = {
    # a list of (mode, order, rpm, Hz) tuples; its SI twin takes the frequencies and a range in rev/s
    "pmcalc.drillstring.resonances",
    # a Water of seven properties, the pressure's range the vapour pressure at each temperature
    "pmcalc.fluid.water.water",
}
MODULES = ["pmcalc.axial_module", "pmcalc.kinematics", "pmcalc.pdm", "pmcalc.rotary", "pmcalc.swashplate",
           "pmcalc.drillstring", "pmcalc.fluid.water"]


def hand_written_twins(module_name):
    """Public functions, methods and properties ``name`` with a sibling ``name_si`` that twin did not build."""
    module = importlib.import_module(module_name)
    spaces = [(module_name, vars(module))] + [(f"{module_name}.{n}", vars(c)) for n, c in vars(module).items()
                                              if inspect.isclass(c) and c.__module__ == module_name]
    out = set()
    for where, space in spaces:
        for name, member in space.items():
            if name.startswith("_") or name.endswith("_si") or name + "_si" not in space:
                continue
            function = member.fget if isinstance(member, property) else member
            function = function.__func__ if isinstance(function, staticmethod | classmethod) else function
            if inspect.isfunction(function) and function.__module__ == module_name and not hasattr(
                    function, "__twin_of__"):
                out.add(f"{where}.{name}")
    return out


def test_no_hand_written_twin_is_added_back():
    found = set().union(*(hand_written_twins(m) for m in MODULES))
    assert found == LEFT_HAND_WRITTEN, f"hand-written twins: added {sorted(found - LEFT_HAND_WRITTEN)}, " \
                                       f"retired {sorted(LEFT_HAND_WRITTEN - found)}"


def test_the_pdm_twins_keep_the_motor_s_rating():
    """PDM's methods are generated with their ranges from the call (the motor's rating, unless extrapolate)."""
    from pmcalc import pdm

    motor = pdm.load("288-56-3")
    dp = Q_(500, "psi")
    q = motor.flow_min * 1.5
    assert motor.torque(dp).to("N*m").m == motor.torque_si(dp.to("Pa").m)
    assert motor.speed(q, dp).to("rev/s").m == pytest.approx(motor.speed_si(q.to("m**3/s").m, dp.to("Pa").m),
                                                             rel=1e-15)
    assert motor.efficiency(q, dp) == pytest.approx(motor.efficiency_si(q.to("m**3/s").m, dp.to("Pa").m), rel=1e-15)
    assert isinstance(motor.efficiency(q, dp), float)
    # eq. (4) on the SI core: 2 pi T N
    assert motor.output_power(q, dp).to("W").m == pytest.approx(
        2 * math.pi * motor.torque_si(dp.to("Pa").m) * motor.speed_si(q.to("m**3/s").m, dp.to("Pa").m), rel=1e-14)
    beyond = motor.stall_differential_pressure * 1.1
    with pytest.raises(ValueError, match="differential_pressure"):
        motor.torque(beyond)
    assert motor.torque(beyond, extrapolate=True).m > motor.torque(motor.stall_differential_pressure).m
    with pytest.raises(ValueError, match="flow_rate"):
        motor.speed(motor.flow_max * 1.1, dp)
    with pytest.raises(TypeError, match="extrapolate"):
        motor.torque(dp, extrapolate="yes")
    for method in (motor.torque, motor.speed, motor.output_power, motor.hydraulic_power, motor.efficiency):
        assert hasattr(method, "__twin_of__") and "Parameters" in method.__doc__
