"""One module and a motor of modules: displacement, energy balance, friction, phasing, start-up."""

import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from scipy import integrate

from pmcalc import Q_
from pmcalc.axial_module import AxialModule, Motor, design, design_module
from pmcalc.kinematics import cam

DP = Q_(600, "psi")
LAWS = ["harmonic", "cycloidal", "polynomial345"]


@pytest.fixture(scope="module")
def module():
    return design_module()


def test_design_data_are_all_provenanced():
    d = design()
    assert d["housing_diameter"].value.to("in").m == pytest.approx(2.875)
    for p in d.values():
        assert p.status in ("cited", "assumed") and p.provenance
    swash = [k for k in d if k.startswith("swash_")]
    assert swash and all(d[k].status == "assumed" for k in swash)
    module_keys = ("liner_bore", "rotor_diameter", "cam_radius", "stroke", "harmonics", "piston_mass",
                   "friction", "differential_pressure", "rotary_speed")
    assert all(d[k].status == "assumed" and d[k].reason for k in module_keys)


def test_displacement_by_hand(module):
    # A_p = pi/4 (2.25^2 - 1^2) = 3.1907 in^2; D = 2 m A_p S = 4 * 3.1907 * 1.3125 = 16.751 in^3/rev.
    area = math.pi / 4 * (2.25**2 - 1.0**2)
    assert module.piston_area.to("in**2").m == pytest.approx(area)
    assert module.displacement.to("in**3/rev").m == pytest.approx(4 * area * 1.3125)
    # Not off by 2 pi: per revolution, the same volume is D/(2 pi) per radian.
    assert module.displacement.to("in**3/rad").m == pytest.approx(4 * area * 1.3125 / (2 * math.pi))
    # Ideal mean torque dp D/(2 pi) = 600 * 16.751 / (2 pi) in lbf = 133.3 ft lbf.
    assert module.ideal_mean_torque(DP).to("in*lbf").m == pytest.approx(600 * 4 * area * 1.3125 / (2 * math.pi))
    # The ideal flow at 200 rpm: D N.
    assert module.ideal_flow(Q_(200, "rpm")).to("in**3/min").m == pytest.approx(4 * area * 1.3125 * 200)


@pytest.mark.parametrize("law", LAWS)
@pytest.mark.parametrize("speed", [0, 200, 1500])
def test_mean_torque_without_friction_is_dp_d_over_2pi(module, law, speed):
    # Quadrature over the rise-return period; inertia does no net work at constant speed.
    m = module.with_(cam=cam(law, module.cam.stroke, module.cam.radius, module.cam.harmonics))
    mean = m.mean_torque(DP, Q_(speed, "rpm"), friction=0.0)
    assert mean.to("ft*lbf").m == pytest.approx(m.ideal_mean_torque(DP).to("ft*lbf").m, rel=1e-9)


@pytest.mark.parametrize("law", LAWS)
def test_work_of_the_axial_force_equals_work_of_the_torque(module, law):
    # Over one period without friction: integral of T dtheta = integral of F_A dz = integral of F_A v dtheta.
    m = module.with_(cam=cam(law, module.cam.stroke, module.cam.radius, 3), friction=0.0)
    dp, omega = DP.to("Pa").m, Q_(1500, "rpm").to("rad/s").m
    beta = math.pi / 3
    pts = [beta / 2, beta, 1.5 * beta]
    work_torque = integrate.quad(lambda t: float(m.torque_si(t, dp, omega)), 0, 2 * beta, points=pts)[0]
    work_force = integrate.quad(lambda t: float(m.axial_force_si(t, dp, omega) * m.cam.velocity_si(t)), 0, 2 * beta,
                                points=pts)[0]
    assert work_torque == pytest.approx(work_force, rel=1e-10)
    # And per stroke the pressure does dp A_p S.
    assert work_force == pytest.approx(2 * dp * m.piston_area_si * m.cam.stroke_si, rel=1e-9)


def test_friction_takes_work_and_never_gives_it(module):
    theta = Q_(np.linspace(0, 360, 3601), "deg")
    for speed in (Q_(0, "rpm"), Q_(1500, "rpm")):
        t0 = module.torque(theta, DP, speed, friction=0.0).m
        t = module.torque(theta, DP, speed).m
        assert np.all(t <= t0 + 1e-9)
    # The efficiency without inertia, by hand: F_A is constant over a stroke and tan(phi) = k sin(u) with
    # k = m S / (2 r) = 1.5, so the mean torque with friction over the ideal one is
    # (1/pi) int_0^pi (k sin u - mu) / (1 + mu k sin u) du / (2 k / pi).
    k, mu = 1.5, 0.05
    hand = integrate.quad(lambda u: (k * math.sin(u) - mu) / (1 + mu * k * math.sin(u)), 0, math.pi,
                          epsabs=1e-13, epsrel=1e-13)[0] / (2 * k)
    assert module.mechanical_efficiency(DP) == pytest.approx(hand, rel=1e-9)
    assert round(module.mechanical_efficiency(DP), 4) == 0.8946


def test_uniform_grid_mean_agrees_with_quadrature(module):
    stats = Motor(module, 1).stats(DP, Q_(200, "rpm"))
    quad = module.mean_torque(DP, Q_(200, "rpm"))
    assert stats.mean.to("ft*lbf").m == pytest.approx(quad.to("ft*lbf").m, rel=1e-5)


@given(law=st.sampled_from(LAWS), m=st.integers(1, 4), ratio=st.floats(0.2, 3.0), mu=st.floats(0.0, 0.2),
       dp=st.floats(50, 3000))
def test_properties_over_parameters(law, m, ratio, mu, dp):
    r = Q_(0.875, "in")
    mod = AxialModule(cam(law, r * ratio, r, m), Q_(3, "in**2"), Q_(2, "lb"), mu)
    ideal = mod.ideal_mean_torque(Q_(dp, "psi")).to("ft*lbf").m
    assert ideal == pytest.approx(dp * 2 * m * 3 * 0.875 * ratio / (2 * math.pi) / 12, rel=1e-12)
    assert mod.mean_torque(Q_(dp, "psi"), friction=0.0).to("ft*lbf").m == pytest.approx(ideal, rel=1e-8)
    with_friction = mod.mean_torque(Q_(dp, "psi")).to("ft*lbf").m
    assert with_friction <= ideal * (1 + 1e-12)
    if mu > 1e-6:
        assert with_friction < ideal


def test_phased_modules_smooth_the_torque(module):
    stats = [Motor(module, n).stats(DP, Q_(200, "rpm")) for n in (1, 2, 3, 4)]
    ripples = [s.ripple for s in stats]
    assert ripples == sorted(ripples, reverse=True)
    for n, s in enumerate(stats, start=1):
        assert s.mean.to("ft*lbf").m == pytest.approx(n * stats[0].mean.to("ft*lbf").m, rel=1e-7)
    # Frictionless harmonic: one module's torque is dp A_p (mS/2)|sin m theta|, ripple pi/2.
    ideal = Motor(module.with_(friction=0.0), 1).stats(DP)
    assert ideal.ripple == pytest.approx(math.pi / 2, rel=1e-5)
    assert Motor(module.with_(friction=0.0), 2).stats(DP).ripple == pytest.approx(
        (math.sqrt(2) - 1) / (4 / math.pi), rel=1e-4)


def test_two_cycloidal_modules_give_constant_torque(module):
    # |v| of the cycloid is (S/beta)(1 - cos 2 pi u); shifted by half a stroke the two sum to a constant.
    c = cam("cycloidal", module.cam.stroke, module.cam.radius, module.cam.harmonics)
    stats = Motor(module.with_(cam=c, friction=0.0), 2).stats(DP)
    assert stats.ripple == pytest.approx(0, abs=1e-9)


def test_start_up(module):
    one = Motor(module, 1).start_up(DP)
    assert not one.can_start and one.minimum.m < 0
    # Blocked where tan|phi| <= mu: |sin m theta| <= mu/K around each of the 2m dwells, K = mS/(2r).
    K = 2 * 1.3125 / (2 * 0.875)
    assert one.blocked.to("deg").m == pytest.approx(math.degrees(4 * math.asin(0.05 / K)), abs=0.3)
    for n in (2, 3, 4):
        s = Motor(module, n).start_up(DP)
        assert s.can_start and s.minimum.m > 0
    # Without friction a single module still cannot start at its dwells (no torque there).
    assert not Motor(module.with_(friction=0.0), 1).start_up(DP).can_start
    assert "starts from every angle" in Motor(module, 2).start_up(DP).describe()


def test_module_bad_input(module):
    c = module.cam
    with pytest.raises(ValueError, match="rotor_diameter = 2.5 in is outside the valid range"):
        AxialModule.from_geometry(c, Q_(2.25, "in"), Q_(2.5, "in"), Q_(2, "lb"), 0.05)
    with pytest.raises(ValueError, match="friction = 1.2 is outside"):
        AxialModule(c, Q_(3, "in**2"), Q_(2, "lb"), 1.2)
    with pytest.raises(ValueError, match="piston_mass = 0 lb is outside"):
        AxialModule(c, Q_(3, "in**2"), Q_(0, "lb"), 0.05)
    with pytest.raises(ValueError, match="differential_pressure = -5 psi is outside"):
        module.torque(Q_(10, "deg"), Q_(-5, "psi"))
    with pytest.raises(ValueError, match="modules = 0 is outside"):
        Motor(module, 0)
    with pytest.raises(ValueError, match="wedges the contact"):
        # A steep track, heavy friction and a piston the cam must pull back at speed.
        steep = AxialModule(cam("harmonic", Q_(4, "in"), Q_(0.3, "in"), 3), Q_(0.1, "in**2"), Q_(5, "lb"), 0.6)
        steep.mean_torque(Q_(10, "psi"), Q_(3000, "rpm"))


def test_module_torque_equals_the_harmonic_formulas_typed_in_numpy(module):
    # Independent of pmcalc's sympy chain: valving, eq. 11 with a omega^2, eq. 15 mirrored on the return.
    S, r, m = 1.3125, 0.875, 2
    A, mass, mu = math.pi / 4 * (2.25**2 - 1.0), Q_(2, "lb").to("lbf*s**2/in").m, 0.05
    dp, w = 600.0, 1500 * 2 * math.pi / 60
    th = np.radians(np.arange(0, 360, 0.25))
    sign = np.where(np.mod(th, math.pi) < math.pi / 2, 1.0, -1.0)  # rise or return of each period
    force = sign * dp * A - mass * m**2 * S / 2 * np.cos(m * th) * w**2  # lbf
    flank = np.where(force < 0, -1.0, 1.0)
    tan = flank * m * S / (2 * r) * np.sin(m * th)
    torque = flank * force * r * (tan - mu) / (1 + mu * tan) / 12  # ft lbf
    got = module.torque(Q_(np.degrees(th), "deg"), Q_(600, "psi"), Q_(1500, "rpm")).to("ft*lbf").m
    assert got == pytest.approx(torque, rel=1e-9, abs=1e-9)


def test_module_statistics_by_hand(module):
    # Mean by quadrature; the module absorbs torque where tan|phi| = k |sin u| < mu, i.e. within
    # asin(mu/k) of each dwell in u = m theta: 4 asin(mu/k) of rotor angle per revolution.
    s = module.stats(DP, Q_(200, "rpm"))
    assert s.mean.m == pytest.approx(module.mean_torque(DP, Q_(200, "rpm")).m, rel=1e-12)
    assert s.absorbing.to("deg").m == pytest.approx(math.degrees(4 * math.asin(0.05 / 1.5)), abs=0.3)
    assert module.stats(DP, friction=0.0).absorbing.m == 0
    # The ideal torque peaks at mid-stroke: dp A_p r tan(phi_max) = dp A_p m S / 2 (r cancels).
    ideal = module.stats(DP, friction=0.0)
    area = math.pi / 4 * (2.25**2 - 1.0)
    assert ideal.maximum.to("in*lbf").m == pytest.approx(600 * area * 2 * 1.3125 / 2, rel=1e-6)


def test_peak_inertia_force_by_hand(module):
    # m_p S m^2 / 2 omega^2 at the dwells of the harmonic law.
    m_p, S, w = Q_(2, "lb").to("kg").m, Q_(1.3125, "in").to("m").m, Q_(200, "rpm").to("rad/s").m
    assert module.peak_inertia_force(Q_(200, "rpm")).to("N").m == pytest.approx(m_p * S * 4 / 2 * w**2, rel=1e-9)


def test_phasing_study(module):
    from pmcalc.axial_module import phasing_study

    rows = phasing_study(module, DP, Q_(200, "rpm"), (1, 2, 3, 4), (0.05, 0.15))
    assert [r.modules for r in rows] == [1, 2, 3, 4]
    assert [r.phase_step.to("deg").m for r in rows] == pytest.approx([90, 45, 30, 22.5])
    assert [r.displacement.to("in**3/rev").m for r in rows] == pytest.approx([16.751 * n for n in (1, 2, 3, 4)],
                                                                           rel=1e-4)
    assert [r.start[0.05].can_start for r in rows] == [False, True, True, True]
    assert [r.start[0.15].can_start for r in rows] == [False, True, True, True]
    # n phased modules: n times the mean of one, the ripple falling with n.
    one = rows[0].running.mean.m
    assert [r.running.mean.m for r in rows] == pytest.approx([n * one for n in (1, 2, 3, 4)], rel=1e-9)
    ripples = [r.running.ripple for r in rows]
    assert ripples == sorted(ripples, reverse=True)


def test_law_study_two_cycloidal_modules_are_smoother(module):
    from pmcalc.axial_module import law_study

    study = law_study(module, DP, Q_(200, "rpm"), (2,))
    assert set(study) == set(LAWS)
    assert study["cycloidal"][0].running.ripple < study["polynomial345"][0].running.ripple
    assert study["polynomial345"][0].running.ripple < study["harmonic"][0].running.ripple


def test_the_boundary_names_the_parameter(module):
    import pint

    with pytest.raises(ValueError, match=r"differential_pressure = -600 psi is outside the valid range \[0, inf\) psi"):
        module.torque(Q_(0, "deg"), Q_(-600, "psi"))
    with pytest.raises(pint.DimensionalityError, match="rotary_speed"):
        module.mean_torque(DP, Q_(200, "psi"))
    with pytest.raises(ValueError, match=r"rotor_diameter = 3 in is outside the valid range \(0, 2.25\) in"):
        AxialModule.from_geometry(module.cam, Q_(2.25, "in"), Q_(3, "in"), Q_(2, "lb"), 0.05)
    with pytest.raises(TypeError, match="no design value"):
        AxialModule.from_data(strok=Q_(1, "in"))


def test_the_chapter_numbers_are_pinned(module):
    """The numbers chapter 3 prints, to their printed digits: a regression guard on the whole chain."""
    from pmcalc.axial_module import law_study, phasing_study

    rows = phasing_study(module, DP, Q_(200, "rpm"), (1, 2, 3, 4), (0.05, 0.15))
    assert [round(r.running.mean.to("ft*lbf").m, 1) for r in rows] == [119.3, 238.5, 357.8, 477.0]
    assert [round(100 * r.running.ripple, 1) for r in rows] == [163.7, 36.3, 15.7, 8.7]
    assert [round(r.running.minimum.to("ft*lbf").m, 1) for r in rows] == [-7.0, 181.3, 320.5, 449.3]
    assert [round(r.start[0.15].minimum.to("ft*lbf").m, 1) for r in rows] == [-20.9, 132.9, 247.5, 352.2]
    # The absorbing and blocked angles are counts on the 0.1 deg grid: 76 and 228 points.
    assert rows[0].running.absorbing.to("deg").m == pytest.approx(7.6, abs=1e-9)
    assert rows[0].start[0.15].blocked.to("deg").m == pytest.approx(22.8, abs=1e-9)
    laws = law_study(module, DP, Q_(200, "rpm"), (2, 3))
    assert round(100 * laws["cycloidal"][0].running.ripple, 2) == 4.74
    assert round(100 * laws["cycloidal"][1].running.ripple, 3) == 0.108
    assert round(100 * laws["polynomial345"][0].running.ripple, 1) == 16.2
