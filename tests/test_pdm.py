"""The PDM model: calibration to the paper, energy, monotonic slip, bad input; the survey's sources."""

import math

import numpy as np
import pint
import pytest
from hypothesis import given
from hypothesis import strategies as st

from pmcalc import Q_, pdm
from pmcalc import requirements as req
from pmcalc.core.data import DataError, data_dir, load_pdm_survey, requirements_design, rocks
from pmcalc.pdm_capability import capability, capability_table, largest_bit

MOTOR = pdm.load("288-56-3")


def test_calibration_points_reproduced():
    # The two cited points lie on one line through the origin: the fit reproduces them exactly.
    assert MOTOR.torque(Q_(300, "psi")).to("ft*lbf").m == pytest.approx(345, rel=1e-12)
    assert MOTOR.torque(Q_(600, "psi")).to("ft*lbf").m == pytest.approx(690, rel=1e-12)
    assert MOTOR.stall_torque.to("ft*lbf").m == pytest.approx(690, rel=1e-12)
    assert MOTOR.torque_factor.to("ft*lbf/psi").m == pytest.approx(1.15, rel=1e-12)


def test_calibrated_efficiency_from_displacement():
    # 0.45 gal/rev = 103.95 in^3/rev; ideal T/dp = 103.95/(2 pi) in*lbf/psi = 1.3787 ft*lbf/psi
    ideal = 0.45 * 231 / (2 * np.pi) / 12
    assert MOTOR.mechanical_efficiency == pytest.approx(1.15 / ideal, rel=1e-9)
    with pytest.raises(DataError, match="outside"):
        pdm.calibrate_efficiency(Q_(0.1, "gal/rev"), [(Q_(300, "psi"), Q_(345, "ft*lbf"))])


def test_hand_computed_speed_and_powers():
    # N = (Q - C_s dp)/D = (120 - 0.02*300)/0.45 = 253.33 rpm; P_h = 120*300/1714.29 = 21.0 hp
    assert MOTOR.speed(Q_(120, "gpm"), Q_(300, "psi")).to("rpm").m == pytest.approx(253.333, rel=1e-5)
    hp = Q_(1, "hp").to("W").m
    q, dp = Q_(120, "gpm").to("m**3/s").m, Q_(300, "psi").to("Pa").m
    assert MOTOR.hydraulic_power(Q_(120, "gpm"), Q_(300, "psi")).to("hp").m == pytest.approx(q * dp / hp, rel=1e-12)
    # P_m = T N / 5252.11 = 345 * 253.33 / 5252.11
    assert MOTOR.output_power(Q_(120, "gpm"), Q_(300, "psi")).to("hp").m == pytest.approx(
        345 * 253.3333 / 5252.113, rel=1e-5)


flows = st.floats(min_value=40, max_value=120)
pressures = st.floats(min_value=0, max_value=600)


@given(q=flows, dp=pressures)
def test_output_power_never_exceeds_hydraulic(q, dp):
    p_out = MOTOR.output_power(Q_(q, "gpm"), Q_(dp, "psi")).to("W").m
    p_in = MOTOR.hydraulic_power(Q_(q, "gpm"), Q_(dp, "psi")).to("W").m
    assert p_out <= p_in * (1 + 1e-12)
    if dp > 1e-6:  # below that the hydraulic power underflows
        eff = MOTOR.efficiency(Q_(q, "gpm"), Q_(dp, "psi"))
        assert eff == pytest.approx(p_out / p_in, rel=1e-9)


def test_output_below_hydraulic_on_a_grid():
    q = Q_(np.linspace(40, 120, 17)[:, None], "gpm")
    dp = Q_(np.linspace(0, 600, 25)[None, :], "psi")
    assert np.all(MOTOR.output_power(q, dp).to("W").m <= MOTOR.hydraulic_power(q, dp).to("W").m + 1e-9)


@given(q=flows)
def test_speed_falls_monotonically_with_differential_pressure(q):
    n = MOTOR.speed(Q_(q, "gpm"), Q_(np.linspace(0, 600, 31), "psi")).to("rpm").m
    assert np.all(np.diff(n) < 0)


@pytest.mark.parametrize("call, message", [
    (lambda: MOTOR.torque(Q_(601, "psi")), r"differential_pressure = 601 psi is outside the valid range \[0, 600\]"),
    (lambda: MOTOR.torque(Q_(-1, "psi")), r"differential_pressure = -1 psi"),
    (lambda: MOTOR.speed(Q_(30, "gpm"), Q_(100, "psi")), r"flow_rate = 30 gpm is outside the valid range \[40, 120\]"),
    (lambda: MOTOR.speed(Q_(130, "gpm"), Q_(100, "psi")), r"flow_rate = 130 gpm"),
    (lambda: MOTOR.speed(Q_(np.nan, "gpm"), Q_(100, "psi")), r"flow_rate = nan"),
    (lambda: MOTOR.speed(Q_(5, "gpm"), Q_(600, "psi"), extrapolate=True), "would not turn"),
])
def test_bad_input(call, message):
    with pytest.raises(ValueError, match=message):
        call()


def test_extrapolation_is_explicit():
    assert MOTOR.torque(Q_(700, "psi"), extrapolate=True).to("ft*lbf").m == pytest.approx(1.15 * 700, rel=1e-12)
    with pytest.raises(ValueError):
        MOTOR.torque(Q_(-1, "psi"), extrapolate=True)
    with pytest.raises(TypeError, match="attach a unit"):
        MOTOR.torque(300)
    with pytest.raises(KeyError, match="no motor"):
        pdm.load("nope")


def test_every_survey_row_has_a_source(tmp_path):
    rows = load_pdm_survey()
    assert any(r.name == "288-56-3" for r in rows)
    for r in rows:
        assert r.source and r.location
    bad = tmp_path / "s.csv"
    header = (data_dir() / "pdm_survey.csv").read_text(encoding="utf-8").splitlines()[0] + "\n"
    bad.write_text(header + "X,3,5:6,3,,,,300,345,,,,,,\n", encoding="utf-8")
    with pytest.raises(DataError, match=r"row 2 \(X\): field 'source' is empty"):
        load_pdm_survey(bad)


def test_capability_against_hand_numbers():
    # 44 ksi, 4 in: K = 16*44000/8/12 = 7333 ft*lbf per in/rev; 345/7333 = 0.04705 in/rev
    c = capability(MOTOR, Q_(4, "in"), Q_(44, "ksi"), Q_(0.1, "in/rev"))
    assert c.depth_of_cut.to("in/rev").m == pytest.approx(345 / (16 * 44000 / 8 / 12), rel=1e-12)
    assert c.differential_pressure.to("psi").m == pytest.approx(300, rel=1e-9)
    assert not c.reaches_limit_depth
    soft = capability(MOTOR, Q_(4, "in"), Q_(10, "ksi"), Q_(0.1, "in/rev"))
    assert soft.reaches_limit_depth and soft.depth_of_cut.to("in/rev").m == pytest.approx(0.1)
    # The required torque at the motor's answer is the motor's torque at that pressure.
    t = req.bit_torque(Q_(4, "in"), Q_(44, "ksi"), c.depth_of_cut)
    assert t.to("ft*lbf").m == pytest.approx(MOTOR.torque(c.differential_pressure).to("ft*lbf").m, rel=1e-9)
    # Largest bit at 0.1 in/rev in 44 ksi: d = sqrt(8 T / (eps delta)) = sqrt(8*345*12/(44000*0.1)) in
    assert largest_bit(MOTOR, Q_(44, "ksi"), Q_(0.1, "in/rev")).to("in").m == pytest.approx(
        np.sqrt(8 * 345 * 12 / 4400), rel=1e-6)


def test_capability_table_covers_every_bit_and_rock():
    d = requirements_design()
    table = capability_table(MOTOR, d["bit_diameters"].value, list(rocks().values()), d["max_depth_of_cut"].value)
    assert len(table) == 25
    assert (table["operating: 0.1 in/rev?"] == "yes").sum() == 3  # 4 in bit in Berea, Arizona, Mississippi
    row = table[(table["rock"] == "44 ksi hard end") & (table["bit [in]"] == "4")].iloc[0]
    assert row["operating: doc [in/rev]"] == "0.047" and row["stall: doc [in/rev]"] == "0.0941"
    # The ROP at the operating line: 0.04705 in/rev at the speed of 120 gpm under 300 psi, 253.3 rpm.
    assert row["operating: ROP [ft/hr]"] == "59.6"  # 0.04705 * 253.33 * 5 ft/hr


def test_the_si_core_is_the_same_model():
    motor = pdm.load("288-56-3")
    dp, q = Q_(300, "psi").to("Pa").m, Q_(120, "gpm").to("m**3/s").m
    assert motor.torque_si(dp) == pytest.approx(Q_(345, "ft*lbf").to("N*m").m, rel=1e-12)
    # (120 - 0.02 * 300) gpm over 0.45 gal/rev = 253.3 rpm.
    assert motor.speed_si(q, dp) == pytest.approx(Q_(114 / 0.45, "rpm").to("rev/s").m, rel=1e-12)
    assert motor.output_power_si(q, dp) == pytest.approx(2 * math.pi * motor.torque_si(dp) * motor.speed_si(q, dp))
    assert motor.hydraulic_power_si(q, dp) == pytest.approx(q * dp)
    assert motor.efficiency_si(q, dp) == pytest.approx(motor.output_power_si(q, dp) / motor.hydraulic_power_si(q, dp))


def test_differential_pressure_passes_the_one_boundary():
    import pint

    motor = pdm.load("288-56-3")
    with pytest.raises(pint.DimensionalityError, match=r"differential_pressure \(Delta_p_m"):
        motor.torque(Q_(300, "ft*lbf"))
    with pytest.raises(ValueError, match=r"differential_pressure = 601 psi is outside the valid range \[0, 600\] psi"):
        motor.torque(Q_(601, "psi"))


def test_survey_points_say_where_the_power_comes_from():
    from pmcalc.pdm_capability import survey_points

    points = {p.name: p for p in survey_points(load_pdm_survey(), pdm.motors())}
    model = points["288-56-3"]
    assert model.power_from.startswith("model")
    # The model's power at the operating line and maximum flow: 345 ft*lbf at (120 - 0.02 * 300) / 0.45 rpm.
    assert model.power.to("hp").m == pytest.approx(
        (Q_(345, "ft*lbf") * Q_(114 / 0.45, "rpm")).to("hp").m, rel=1e-9)
    scout = next(p for n, p in points.items() if n.startswith("Scout"))
    assert scout.power_from.startswith("upper bound")
    row = next(r for r in load_pdm_survey() if r.name == scout.name)
    assert scout.power.to("hp").m == pytest.approx(
        (row.operating_torque * (row.rev_per_gal * row.flow_max)).to("hp").m, rel=1e-12)


def test_requirement_band_by_hand():
    from pmcalc.pdm_capability import requirement_band

    t_lo, t_hi, p_lo, p_hi = requirement_band(Q_(2.875, "in"), Q_([1.2, 1.65], ""), Q_(44, "ksi"),
                                              Q_(0.1, "in/rev"), Q_(150, "rpm"))
    for t, r in ((t_lo, 1.2), (t_hi, 1.65)):
        assert t.to("in*lbf").m == pytest.approx((r * 2.875) ** 2 * 44000 * 0.1 / 8, rel=1e-12)
    assert p_hi.to("hp").m == pytest.approx((t_hi * Q_(150, "rpm")).to("hp").m, rel=1e-12)
    with pytest.raises(ValueError, match="two increasing"):
        requirement_band(Q_(2.875, "in"), Q_([1.65, 1.2], ""), Q_(44, "ksi"), Q_(0.1, "in/rev"), Q_(150, "rpm"))
    with pytest.raises(pint.DimensionalityError, match="max_depth_of_cut"):
        capability(MOTOR, Q_(4, "in"), Q_(44, "ksi"), Q_(0.1, "in"))  # a bare length is refused
