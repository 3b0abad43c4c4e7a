"""The schematics draw the design: each runs with Agg (tests/conftest.py) and its geometry is read back."""

import math
import re

import pytest

from pmcalc import Q_, forces
from pmcalc.axial_module import Motor, design
from pmcalc.core.data import load_parameters
from pmcalc.core.units import sigfig
from pmcalc.report.figures import schematics as sf

DP, SPEED = Q_(600, "psi"), Q_(1500, "rpm")


@pytest.fixture(scope="module")
def data():
    return design()


@pytest.fixture(scope="module")
def cv():
    return load_parameters("control_volume.toml")


def inches(q) -> float:
    return float(q.to("in").m)


def patch(ax, gid):
    (found,) = [p for p in ax.patches if p.get_gid() == gid]
    return found


def text(ax, gid):
    (found,) = [t for t in ax.texts if t.get_gid() == gid]
    return found


def test_module_section_draws_the_design(module, data):
    fig = sf.draw_module_section(module, data)
    (ax,) = fig.axes
    assert ax.get_aspect() == 1.0  # to scale: equal aspect, axes in inches
    piston = patch(ax, "piston")
    # The annular piston spans the liner bore less the rotor: from the rotor's radius to the liner's.
    assert piston.get_y() == pytest.approx(inches(data["rotor_diameter"].value) / 2)
    assert piston.get_height() == pytest.approx(inches(data["liner_bore"].value - data["rotor_diameter"].value) / 2)
    assert piston.get_width() == pytest.approx(inches(sf.PISTON_LENGTH))
    housing = patch(ax, "housing")
    assert housing.get_y() + housing.get_height() == pytest.approx(inches(data["housing_diameter"].value) / 2)
    # At mid-stroke: the piston face at z = S/2 from its bottom dwell, the extension chamber that long.
    lay = sf.ModuleLayout.of(module, data)
    half = inches(module.cam.stroke) / 2
    assert piston.get_x() == pytest.approx(lay.piston_x(half))
    assert patch(ax, "extension-chamber").get_width() == pytest.approx(sf.END_CLEARANCE + half)
    ball = patch(ax, "ball")
    assert ball.center[1] == pytest.approx(inches(data["cam_radius"].value))
    assert ball.center[0] == pytest.approx(piston.get_x() + lay.piston + lay.ball_offset)
    # Extending: the supply port of the extension end and the exhaust port of the retraction end are open.
    assert patch(ax, "valve-ext-supply").get_facecolor() != patch(ax, "valve-ext-exhaust").get_facecolor()
    assert [p for p in ax.patches if p.get_gid() == "valve-ext-supply-rotor-port"]
    assert [p for p in ax.patches if p.get_gid() == "valve-ret-exhaust-rotor-port"]
    assert not [p for p in ax.patches if p.get_gid() == "valve-ext-exhaust-rotor-port"]
    summary = sf.module_section_summary(module, data)
    assert "housing ⌀2.875, liner bore ⌀2.25, rotor ⌀1" in summary
    assert "A_p = 3.191 in^2" in summary and "piston at z = 0.6562" in summary and "D = 16.75" in summary


@pytest.mark.parametrize("z_fraction", [0.0, 0.5, 1.0])
def test_the_layout_fits_over_the_whole_stroke(module, data, z_fraction):
    """Piston, sleeve and ball clear the valve blocks and the cam collar at every position; the ball stays in
    the groove's sweep."""
    lay = sf.ModuleLayout.of(module, data)
    z = z_fraction * lay.stroke
    x = lay.piston_x(z)
    assert x >= sf.VALVE_BLOCK + sf.END_CLEARANCE - 1e-12
    assert x + lay.piston + sf.END_CLEARANCE <= lay.collar_x + 1e-12
    assert x + lay.piston + lay.sleeve + sf.END_CLEARANCE <= lay.valve_right + 1e-12
    assert lay.collar_x + lay.collar <= lay.valve_right
    ball = x + lay.piston + lay.ball_offset
    assert lay.collar_x + sf.SHOULDER + sf.BALL / 2 - 1e-12 <= ball <= lay.collar_x + lay.collar - sf.SHOULDER \
        - sf.BALL / 2 + 1e-12
    # Radially: the ball inside the liner bore, the collar clear of the sleeve, the rotor inside the collar.
    assert lay.r_rotor < lay.r_cam - sf.BALL / 2 < lay.r_collar < lay.r_sleeve < lay.r_cam + sf.BALL / 2 < lay.r_liner


def test_piston_length_is_the_control_volume_data(cv):
    assert sf.PISTON_LENGTH == cv["piston_length"].value


@pytest.mark.parametrize(("modules", "theta"), [(3, 75), (2, 10), (4, 130)])
def test_modules_on_rotor_put_each_piston_at_its_cam_displacement(module, data, modules, theta):
    theta = Q_(theta, "deg")
    fig = sf.draw_modules_on_rotor(module, data, modules, theta)
    (ax,) = fig.axes
    lay = sf.ModuleLayout.of(module, data)
    phases = Motor(module, modules).phases
    assert len(phases) == modules
    for k, phase in enumerate(phases):
        z = inches(module.cam.displacement(theta - phase))
        piston = patch(ax, f"m{k}-piston")
        assert piston.get_x() == pytest.approx(k * lay.length + lay.piston_x(z))
        assert piston.get_height() == pytest.approx(lay.r_liner - lay.r_rotor)
        extending = module.cam.stroke_direction(float((theta - phase).to("rad").m)) > 0
        chamber = patch(ax, f"m{k}-extension-chamber").get_facecolor()
        assert (chamber == patch(ax, "supply-bore").get_facecolor()) == extending
    summary = sf.modules_on_rotor_summary(module, data, modules, theta)
    assert len(summary.splitlines()) == modules + 1
    assert f"module {modules}: cam turned {round(90 * (modules - 1) / modules, 6):g} deg" in summary


def forces_drawn(ax):
    """{gid: (signed force along +z from the arrow, label text)} and the scale (lbf per in)."""
    scale = float(re.search(r"1 in = ([\d.]+) lbf", " ".join(t.get_text() for t in ax.texts)).group(1))
    drawn = {}
    for gid in ("p1A", "p2A", "inertia", "F_R"):
        ann = text(ax, gid)
        drawn[gid] = ((ann.xy[0] - ann.xyann[0]) * scale, text(ax, f"{gid}-label").get_text())
    return drawn, scale


@pytest.mark.parametrize("theta", [20, 60, 120])
def test_free_body_arrows_are_eq_11s_forces(module, theta):
    theta = Q_(theta, "deg")
    fig = sf.draw_free_body(module, DP, SPEED, theta)
    drawn, scale = forces_drawn(fig.axes[0])
    extending = module.cam.stroke_direction(float(theta.to("rad").m)) > 0
    p_1, p_2 = (DP, Q_(0, "psi")) if extending else (Q_(0, "psi"), DP)
    zdd = module.cam.acceleration_in_time(theta, SPEED)
    F_R = forces.piston_reaction(p_1, p_2, module.piston_area, module.piston_mass, zdd).to("lbf").m
    assert F_R == pytest.approx(module.axial_force(theta, DP, SPEED).to("lbf").m)
    p1A, p2A = (p_1 * module.piston_area).to("lbf").m, (p_2 * module.piston_area).to("lbf").m
    inertia = (module.piston_mass * zdd).to("lbf").m
    # gid: (the arrow's force along +z, the value its label prints). p_1 A_p pushes in +z; p_2 A_p,
    # d'Alembert's -m_p zddot and the cam's reaction -F_R act on the piston in -z (eq. 10).
    expected = {"p1A": (p1A, p1A), "p2A": (-p2A, p2A), "inertia": (-inertia, inertia), "F_R": (-F_R, F_R)}
    for gid, (along_z, value) in expected.items():
        force, label = drawn[gid]
        assert force == pytest.approx(along_z, abs=1e-6), gid
        assert label.endswith(f"= {sigfig(value)} lbf"), (gid, label)
    # The scale is a round number of lbf per inch and draws the largest force at most 2 in long.
    assert max(abs(v) for v, _ in expected.values()) / scale <= 2.0
    mantissa = scale / 10 ** math.floor(math.log10(scale))
    assert any(mantissa == pytest.approx(f) for f in (1, 2, 2.5, 5)), scale
    summary = sf.free_body_summary(module, DP, SPEED, theta)
    assert f"F_R = {sigfig(F_R)} lbf" in summary and "sum of eq. 10 0 lbf" in summary


def test_free_body_labels_print_the_values(module):
    fig = sf.draw_free_body(module, DP, SPEED, Q_(20, "deg"))
    labels = {gid: label for gid, (_, label) in forces_drawn(fig.axes[0])[0].items()}
    # 600 psi x 3.191 in^2; m_p a omega^2 = 2 lb x 4 x 0.65625 in cos 40 deg x (157.1 rad/s)^2 / g.
    assert labels["p1A"].endswith("= 1914 lbf") and labels["p2A"].endswith("= 0 lbf")
    assert labels["inertia"].endswith("= 257 lbf") and labels["F_R"].endswith("= 1657 lbf")


def test_control_volume_prints_the_clearance_and_draws_the_chamber(module, data, cv):
    fig = sf.draw_control_volume(module, data, cv)
    (ax,) = fig.axes
    words = " ".join(t.get_text() for t in ax.texts)
    assert "$c_r$ = 0.001 in" in text(ax, "clearance-label").get_text()
    assert "drawn 50× larger" in words
    # The clearance gaps are drawn CLEARANCE_DRAWN wide, the piston between them.
    for gid in ("clearance-liner", "clearance-rotor", "gland"):
        assert patch(ax, gid).get_height() == pytest.approx(sf.CLEARANCE_DRAWN)
    assert patch(ax, "gland").get_width() == pytest.approx(inches(cv["gland_length"].value))
    assert patch(ax, "piston").get_width() == pytest.approx(inches(cv["piston_length"].value))
    # The boundary spans the chamber: end clearance plus the displacement at mid-stroke.
    half = inches(module.cam.stroke) / 2
    boundary = patch(ax, "cv-boundary")
    assert boundary.get_width() == pytest.approx(sf.END_CLEARANCE + half)
    assert boundary.get_linestyle() == "--"
    # V = V_0 + A_p z = 0.25 + 3.191 x 0.6562 in^3; the ports and the symbols of eqs. 16-25.
    assert "= 2.344 in$^3$" in words and "$V = V_0 + A_p z$" in words
    for symbol in ("$Q_{in}$", "$Q_{out}$", "$P$", "$P_b = P_s$", "$P_b = P_e$", "$Q_l$"):
        assert symbol in words, symbol
    summary = sf.control_volume_summary(module, data, cv)
    assert "c_r = 0.001 in" in summary and "= 2.344 in^3" in summary and "4.438 in^3" in summary
