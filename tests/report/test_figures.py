"""The figures draw what the models computed: each is drawn with Agg (tests/conftest.py) and its data read back."""

import numpy as np
import pytest

from pmcalc import Q_, cam_design, pdm
from pmcalc import requirements as req
from pmcalc.axial_module import Motor, design, phasing_study
from pmcalc.core.data import load_pdm_survey, rocks
from pmcalc.housing import Entry, housing_comparison
from pmcalc.pdm_capability import survey_points
from pmcalc.report.figures import cam as cf
from pmcalc.report.figures import nomograph as nm
from pmcalc.report.figures import pdm as pf
from pmcalc.report.figures import torque as tf
from pmcalc.swashplate import design_motor, ripple_sweep

DP, SPEED = Q_(600, "psi"), Q_(200, "rpm")


def lines(ax):
    return {line.get_label(): (line.get_xdata(), line.get_ydata()) for line in ax.get_lines()}


def test_swash_figure_plots_the_model(module):
    motor = design_motor()
    sweep = ripple_sweep(motor, tf.PISTON_COUNTS, Q_(3000, "psi"))
    fig = tf.draw_swash(motor, Q_(3000, "psi"), sweep)
    ax, bx = fig.axes
    x, y = lines(ax)["7 pistons (sum)"]
    assert y == pytest.approx(motor.torque(Q_(x, "deg"), Q_(3000, "psi")).to("in*lbf").m)
    heights = [p.get_height() for p in bx.patches]
    assert heights == pytest.approx([100 * r for r in sweep.ripple])
    assert "Figure 4b summary" in tf.swash_summary(motor, [Q_(3000, "psi")], sweep)


def test_housing_figure_plots_the_comparison(module):
    d = design()
    need = req.bit_torque(d["bit_diameter"].value, rocks()["hard_end"].ucs, d["depth_of_cut"].value)
    c = housing_comparison(Entry("requirement", "", need), module, design_motor(), pdm.load("288-56-3"), DP,
                           Q_(3000, "psi"), Q_(2, "in"), SPEED)
    fig = tf.draw_housing(c)
    widths = [p.get_width() for p in fig.axes[0].patches][::-1]
    assert widths == pytest.approx([e.torque.to("ft*lbf").m for e in (c.requirement, *c.entries)])
    table = tf.housing_table(c).data
    assert table.startswith("**Housing summary**") and "| axial module x 6 " in table and "104 %" in table


def test_preferred_ratio_figure_plots_the_study(module):
    study = cam_design.ratio_study(0.05)
    fig = cf.draw_preferred_ratio(study, module.cam)
    plotted = lines(fig.axes[2])
    x, y = plotted["harmonic (eq. 5), m = 2"]
    assert x == pytest.approx(study[("harmonic", 2)].ratios) and y == pytest.approx(study[("harmonic", 2)].efficiency)
    (design_point,) = [v for k, v in lines(fig.axes[0]).items() if k == "design"]
    assert design_point[1][0] == pytest.approx(np.degrees(np.arctan(1.5)))


def test_module_and_motor_figures_plot_the_model(module):
    fig = tf.draw_module(module, DP, SPEED, Q_(1500, "rpm"))
    x, y = lines(fig.axes[1])["ideal: no friction, no inertia"]
    assert y == pytest.approx(module.torque(Q_(x, "deg"), DP, Q_(0, "rpm"), 0.0).to("ft*lbf").m)
    fig = tf.draw_phased_motors(module, DP, SPEED, 0.15)
    x, y = lines(fig.axes[0])["3"]
    assert y == pytest.approx(Motor(module, 3).torque(Q_(x, "deg"), DP, SPEED).to("ft*lbf").m)
    table = tf.phasing_table(phasing_study(module, DP, SPEED, (1, 2), (0.05,))).data
    assert "no (7.6 deg)" in table and "| 2 " in table


def test_cam_law_summary_is_a_table_of_the_model(module):
    table = cf.laws_summary(module.cam.stroke, module.cam.radius, 2, SPEED).data
    # Harmonic: peak v = m S / 2 = 1.3125 in/rad, peak a = m^2 S / 2 = 2.625 in/rad^2.
    assert "| harmonic (eq. 5) | 1.312 " in table and "| 2.625 " in table


def test_pdm_figures_plot_the_model():
    motor = pdm.load("288-56-3")
    fig = pf.draw_pdm(motor)
    torque_axis = fig.axes[2]  # the twin axis of panel (a)
    x, y = torque_axis.get_lines()[0].get_data()
    assert y == pytest.approx(motor.torque(Q_(x, "psi")).to("ft*lbf").m)
    points = survey_points(load_pdm_survey(), pdm.motors())
    fig = pf.draw_survey(points, [rocks()["hard_end"]], Q_([1.2, 1.65], ""), Q_(0.1, "in/rev"), Q_(150, "rpm"))
    markers = [line.get_ydata()[0] for line in fig.axes[0].get_lines()]
    assert points[0].operating_torque.to("ft*lbf").m in markers


def test_nomograph_plots_the_requirement():
    inputs = nm.Inputs.from_data()
    fig, axes, _ = nm.draw(inputs)
    rock = inputs.rocks[0]
    x, y = axes[0, 0].get_lines()[0].get_data()
    assert y == pytest.approx(req.rock_bit_parameter(Q_(x, "in"), rock.ucs).to(nm.K_UNIT).m)


def test_contact_figure_and_summary_plot_eq_14():
    from pmcalc import forces

    fig = tf.draw_contact()
    x, y = lines(fig.axes[0])["mu = 0.1"]
    assert y == pytest.approx(forces.tangential_force(Q_(1, "lbf"), Q_(x, "deg"), 0.1).to("lbf").m)
    text = tf.contact_summary()
    assert "best efficiency at [deg]" in text and "47.9" in text  # 45 + atan(0.1)/2 deg


def test_cam_figures_plot_the_laws(module):
    fig = cf.draw_barrel_cam(module.cam)
    x, y = fig.axes[0].get_lines()[1].get_data()  # m = 2
    assert y == pytest.approx(module.cam.displacement(Q_(x, "deg")).to("in").m)
    fig = cf.draw_laws(module.cam.stroke, module.cam.radius, 2)
    x, y = lines(fig.axes[3])["harmonic (eq. 5)"]
    assert y == pytest.approx(module.cam.pressure_angle(Q_(x, "deg")).to("deg").m)
    summary = cf.barrel_cam_summary(module.cam).splitlines()
    # m = 2: beta = 90 deg, 4 strokes, phi_max = atan(m S / 2 r) = atan(1.5), travel 4 S = 5.25 in.
    assert summary[4].split() == ["2", "90", "4", "56.31", "5.25"]


def test_module_and_law_tables(module):
    from pmcalc.axial_module import law_study

    cases = tf.module_cases_table(module, DP, SPEED, Q_(1500, "rpm")).data
    assert "| friction mu = 0.05 " in cases and "| 0.8946 " in cases and "| 7.6 " in cases
    laws = tf.law_table(law_study(module, DP, SPEED, (2,))).data
    assert "mu = 0.05" in laws and "| 4.74 " in laws


def test_pdm_overlay_and_summary():
    motor = pdm.load("288-56-3")
    fig, axes, _ = nm.draw(nm.Inputs.from_data())
    arts = pf.overlay(axes, motor)
    stall = [a for a in arts if getattr(a, "get_label", lambda: "")().endswith("stall: 690 ft·lbf")]
    assert stall and stall[0].get_ydata()[0] == pytest.approx(690)
    assert "torque factor 1.15 ft·lbf/psi" in pf.pdm_summary(motor)


def test_nomograph_marks_the_point():
    inputs = nm.Inputs.from_data()
    fig, axes, _ = nm.draw(inputs)
    point = req.requirement(Q_(8, "in"), Q_(44, "ksi"), Q_(60, "ft/hr"), Q_(120, "rpm"))
    arts = nm.mark(axes, point)
    dots = [a.get_ydata()[0] for a in arts if len(a.get_ydata()) == 1]
    assert pytest.approx(point.torque.to("ft*lbf").m) in dots and pytest.approx(point.power.to("hp").m) in dots


def test_rotary_figures_draw_the_model():
    from pmcalc.report.figures import rotary as rf
    from pmcalc.rotary import RotaryModule, configurations

    m = RotaryModule.from_data()
    fig = rf.draw_module(m, Q_(3, "in"))
    assert len(fig.axes) == 2
    fig = rf.draw_block_diagram(m.torque_chain(DP), "dp", "t")
    texts = [t.get_text() for t in fig.axes[0].texts]
    assert any("274.9 ft·lbf" in t for t in texts) and any("900 lbf" in t for t in texts)
    c = configurations(3)
    fig = rf.draw_speed(c, Q_(120, "gpm"), m)
    x, y = lines(fig.axes[0])["n = 2, 2 blades"]
    assert y == pytest.approx(c["n = 2, 2 blades"].speed(Q_(x, "gpm")).to("rpm").m)
    fig = rf.draw_torque(c, Q_(1500, "psi"), m, DP)
    x, y = lines(fig.axes[0])["n = 3, 3 blades"]
    assert y == pytest.approx(c["n = 3, 3 blades"].torque(Q_(x, "psi")).to("ft*lbf").m)
    assert "274.9" in rf.configurations_table(c, DP, Q_(100, "gpm")).data
