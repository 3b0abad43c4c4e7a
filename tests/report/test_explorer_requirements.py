"""The requirements explorer driven from Python: controls in, recomputed numbers out."""

import pytest

from pmcalc import Q_
from pmcalc import requirements as req
from pmcalc.core.data import rocks
from pmcalc.report.explorers.requirements import RequirementsExplorer


@pytest.fixture(scope="module")
def explorer():
    return RequirementsExplorer(draw=True)


def test_defaults_are_the_worked_example(explorer):
    r = explorer.result
    assert r.torque.to("ft*lbf").m == pytest.approx(580.16, rel=1e-4)
    assert r.power.to("hp").m == pytest.approx(16.569, rel=1e-4)
    assert "580.2 ft&middot;lbf" in explorer.readout.value


def test_controls_recompute(explorer):
    c = explorer.controls
    c["bit_diameter"].value = 12.0
    c["rock"].value = "hard_end"
    c["rate_of_penetration"].value = 60.0
    c["rotary_speed"].value = 120.0
    expected = req.requirement(Q_(12, "in"), Q_(44, "ksi"), Q_(60, "ft/hr"), Q_(120, "rpm"))
    assert explorer.result.torque.m == pytest.approx(expected.torque.m)
    assert explorer.result.depth_of_cut.to("in/rev").m == pytest.approx(0.1)
    assert c["ucs"].disabled and c["ucs"].value == pytest.approx(44)
    c["factor"].value = 2.0
    assert explorer.result.power.m == pytest.approx(2 * expected.power.m)
    c["factor"].value = 1.0


def test_custom_ucs_and_limit_flag(explorer):
    c = explorer.controls
    c["rock"].value = "custom"
    assert not c["ucs"].disabled
    c["ucs"].value = 30.0
    assert explorer.result.ucs.to("ksi").m == pytest.approx(30)
    c["rate_of_penetration"].value = 150.0
    c["rotary_speed"].value = 100.0  # 0.3 in/rev
    assert "beyond the 0.1 in/rev" in explorer.readout.value
    c["rock"].value = "berea"
    assert explorer.result.ucs.to("psi").m == pytest.approx(rocks()["berea"].ucs.to("psi").m)


def test_marks_follow_the_point(explorer):
    ys = [a.get_ydata() for a in explorer._artists if len(a.get_ydata()) == 1]
    explorer.controls["bit_diameter"].value = 6.0
    ys_after = [a.get_ydata() for a in explorer._artists if len(a.get_ydata()) == 1]
    assert ys and ys_after and ys[0][0] != ys_after[0][0]
