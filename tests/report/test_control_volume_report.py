"""The control-volume figures draw the solved run; the explorer re-solves; the studies' tables are the rows."""

import numpy as np
import pytest

from pmcalc import Q_, pdm
from pmcalc import control_volume as cvm
from pmcalc.report.figures import control_volume as cf

N, PS, PE = Q_(200, "rpm"), Q_(2600, "psi"), Q_(2000, "psi")


@pytest.fixture(scope="module")
def solved():
    model = cvm.MotorModel.from_data()
    return model, model.simulate(N, PS, PE)


def test_figure14_plots_the_run(solved):
    model, run = solved
    fig = cf.draw_figure14(model, run)
    assert len(fig.axes) == 10
    g = fig.axes[6]
    x, y = g.get_lines()[0].get_data()
    assert y == pytest.approx(run.chamber_pressure.to("psi").m[0])
    x, y = fig.axes[9].get_lines()[0].get_data()
    assert y == pytest.approx(run.torque.to("ft*lbf").m)
    assert fig.axes[9].get_lines()[1].get_ydata()[0] == pytest.approx(run.mean_torque.to("ft*lbf").m)
    text = cf.figure14_summary(model, run)
    assert "periodic steady state in" in text and "energy balance closes to better than 1e-4" in text


def test_study_tables_and_performance(solved):
    model, _ = solved
    study = cvm.valve_study(model, N, PS, PE, advances=Q_([0, 2], "deg"), port_areas=Q_([0.25], "in**2"),
                            overlaps=Q_([0], "deg"))
    fig = cf.draw_valve_study(study)
    x, y = fig.axes[0].get_lines()[0].get_data()
    assert list(x) == [0, 2] and y == pytest.approx([r.mean_torque.to("ft*lbf").m for r in study["valve_advance"]])
    assert "| valve_advance | 2 deg" in cf.study_table(study["valve_advance"], "t").data
    maps = {"20 C": cvm.operating_map(model, [200.0], PE + Q_([300, 600], "psi"), PE)}
    fig = cf.draw_performance(maps, pdm.load("288-56-3"))
    x, y = fig.axes[1].get_lines()[0].get_data()
    assert y == pytest.approx(maps["20 C"]["mean_torque"].to("ft*lbf").m.mean(axis=0))
    assert "| 20 C " in cf.performance_table(maps).data


def test_explorer_resolves_and_reports_bad_input():
    from pmcalc.report.explorers.control_volume import ControlVolumeExplorer

    ex = ControlVolumeExplorer()
    first = ex.result.mean_torque.m
    ex.controls["differential_pressure"].value = 900.0
    assert ex.result.mean_torque.m > first
    x, y = ex._lines["T"].get_data()
    assert np.asarray(y) == pytest.approx(ex.result.torque.to("ft*lbf").m)
    cold = ex.result.volumetric_efficiency
    ex.controls["temperature"].value = 300.0
    assert ex.result.volumetric_efficiency < cold - 0.05  # the water thins about tenfold: leakage grows
    assert "turbulent" in ex._html()
    assert "mean torque" in ex.summary()


def test_the_gap_regime_figure_draws_the_study(solved):
    model, _ = solved
    study = cvm.gap_study(model, Q_([20, 300], "degC"), N, PS, PE)
    band = model.gaps()["piston"].transition_reynolds()
    assert band == pytest.approx((3000.0, 6000.0))  # Re* = 2/3 Re for the concentric gap
    fig = cf.draw_gap_regimes(study, band)
    ax1, ax2 = fig.axes
    lines = ax1.get_lines()
    assert list(lines[0].get_ydata()) == pytest.approx([r["piston_reynolds"] for r in study])
    assert list(lines[3].get_ydata()) == pytest.approx([r["laminar_gland_reynolds"] for r in study])
    assert list(ax2.get_lines()[1].get_ydata()) == pytest.approx([r["laminar_leakage"].to("gpm").m for r in study])
