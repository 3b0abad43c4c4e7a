"""The published stick-slip case, Well B of Aarsnes and Shor (2018), on the wave model of
:mod:`pmcalc.dynamics.wave` against the authors' own model (their Python port re-run, ``data/well_b.toml``) and
the paper's closed forms; the scheme's transport, energy and steady state; the lumped chain's cycle where it is
checked."""

import math

import numpy as np
import pytest

from pmcalc.dynamics import studies, wave
from pmcalc.dynamics.wall import wall_friction_si


@pytest.fixture(scope="module")
def case():
    return studies.well_b_case()


@pytest.fixture(scope="module")
def coarse():
    return studies.well_b_wave_case(cells=500)


def test_the_wave_model_reproduces_the_authors_well_b_run(case):
    ref, w = case["reference"], case["wave"]
    # the tolerance is 10 %; the scheme is theirs, so it lands within about 1 % (their run is measured over
    # 12 cycles of 150 s, this one over the 5 whole cycles of 80 s)
    for ours, theirs in ((case["period"].m, ref["period"].m), (case["index"], ref["index"]),
                         (case["sim_max"].m, ref["top_max"].m), (case["sim_min"].m, ref["top_min"].m),
                         (case["top_mean"].m, ref["top_mean"].m)):
        assert ours == pytest.approx(theirs, rel=0.10)
        assert ours == pytest.approx(theirs, rel=0.015)
    # the steady off-bottom torque: the scheme's closed form, and held by a run from steady rotation
    assert case["steady"].m == pytest.approx(ref["steady"].m, rel=0.005)
    assert w["steady_run"] == pytest.approx(ref["steady"].m, rel=0.005)
    assert w["steady_run"] == pytest.approx(w["steady"], rel=1e-4)
    assert w["cells"] == 1000 and w["inner_step"] == pytest.approx(0.01 / 12)
    assert w["cycles"] >= 5


def test_the_authors_quirks_and_the_corrected_bha(case):
    # their code's extra factor pi in the BHA's polar moment (and the BHA's waves at the pipe's speed) lengthen the
    # cycle by a third: the corrected BHA sticks and slips harder, faster (their port without the pi: 7.41 s, 2.05)
    fixed = case["wave_corrected"]
    assert fixed["period"] == pytest.approx(7.23, rel=0.02)
    assert fixed["index"] == pytest.approx(2.03, rel=0.03)
    assert fixed["period"] < 0.8 * case["period"].m and fixed["index"] > 1.25 * case["index"]
    # with the BHA's own wave speed Z / c = rho J everywhere: the steady torque is the kinetic friction and the
    # damping summed (the as-coded BHA's carries G_c / G_p more of its share)
    string, wall, rate, n = studies.well_b()
    kinetic = wall.kinetic_ratio * studies.wall_torque_si(string, wall, [500, 1600])
    damping = rate * n.to("rad/s").m * sum(s.si.density * s.si.polar_moment * s.si.length for s in string.sections)
    assert fixed["steady"] == pytest.approx(kinetic + damping, rel=2e-3)


def test_the_wave_model_converges_on_its_grid(case, coarse):
    # half the cells (5 m), the damping rate held: the cycle within 1 %, its torques within 2 %
    w = case["wave"]
    assert coarse["period"] == pytest.approx(w["period"], rel=0.01)
    assert coarse["index"] == pytest.approx(w["index"], rel=0.02)
    for key in ("top_max", "top_min", "top_mean"):
        assert coarse[key] == pytest.approx(w[key], rel=0.02)
    assert coarse["steady"] == pytest.approx(w["steady"], rel=1e-4)


def test_the_closed_forms_bound_the_cycle(case):
    # Aarsnes and Shor (2018) eq. 27: the break-off torque is the wall's static friction summed along the string;
    # eq. 30 (theirs, approximate): the cycle's least top torque tau_max (1 - 2 (1 - f_rat)). The wave model's cells
    # sum the same friction; its cycle overshoots tau_max by the string's inertia and the BHA's quirks, and its
    # least torque sits near tau_min
    assert case["tau_max"].to("kN*m").m == pytest.approx(19.53, rel=2e-3)
    w = case["wave"]["string"]
    assert float(np.sum(w.friction * w.dx)) == pytest.approx(case["tau_max"].m, rel=2e-3)
    assert case["sim_max"] > case["tau_max"] and case["sim_min"].m == pytest.approx(case["tau_min"].m, rel=0.05)


def test_the_lumped_chain_where_it_is_checked(case):
    # the chain's break-off is the sum over its elements of each one's own friction (the collars' their own), and
    # its cycle's torques lie within the closed forms' accuracy; its cycle is not the authors' (the wave model's is)
    string, wall, _, _ = studies.well_b()
    h, _, _ = string.elements_si(10.0)
    assert wall_friction_si(wall, h).sum() == pytest.approx(case["tau_max"].to("N*m").m, rel=1e-4)
    assert case["lumped_max"].m == pytest.approx(case["tau_max"].m, rel=0.12)
    assert case["lumped_min"].m == pytest.approx(case["tau_min"].m, rel=0.2)
    assert case["simulation"].stick_slip_index > 1  # the string sticks and slips


def _free(string, cfl=1.0, **kw):
    # no controller, the top drive's inertia overwhelming: the top is a held end at the start speed
    h = float(np.min(string.dx / string.c))
    args = dict(surface_speed=0.0, kinetic_ratio=0.65, static_threshold=1.5, damping_rate=0.0, top_inertia=1e30,
                kp=0.0, ki=0.0, ramp=0.0, cfl=cfl, control_step=10 * h)
    args.update(kw)
    return h, args


def test_upwinding_at_courant_one_carries_waves_exactly():
    s = wave.wave_string([(1000.0, 2.3e-5, 61e9, 7850.0, None)], 400, lambda x: 0.0)
    h, args = _free(s)
    args["control_step"] = h
    a = np.zeros(400)
    a[10] = 1.0
    r = wave.run_si(s, duration=5 * h, start=(a, np.zeros(400), 0.0, 0.0, 0.0), **args)
    assert np.flatnonzero(r.alpha).tolist() == [15] and r.alpha[15] == pytest.approx(1.0)
    # at the free bottom the wave returns with the same sign (no torque), at the held top with the opposite
    a = np.zeros(400)
    a[-1] = 1.0
    r = wave.run_si(s, duration=h, start=(a, np.zeros(400), 0.0, 0.0, 0.0), **args)
    assert r.beta[-1] == pytest.approx(1.0) and not r.alpha.any()
    b = np.zeros(400)
    b[0] = 1.0
    r = wave.run_si(s, duration=h, start=(np.zeros(400), b, 0.0, 0.0, 0.0), **args)
    assert r.alpha[0] == pytest.approx(-1.0) and not r.beta.any()


def test_the_energy_is_conserved_without_losses_and_never_gained():
    rng = np.random.default_rng(1)
    s = wave.wave_string([(1000.0, 2.3e-5, 61e9, 7850.0, None)], 400, lambda x: 0.0)
    start = (rng.normal(size=400), rng.normal(size=400), 0.0, 0.0, 0.0)
    h, args = _free(s)
    e = wave.run_si(s, duration=2000 * h, start=start, **args)["energy"]
    assert e.max() / e[0] - 1 < 1e-12 and e[-1] / e[0] == pytest.approx(1.0, rel=1e-10)  # 2.5 transits and back
    # below Courant 1 the upwinding diffuses: the energy falls, never rises; so across a change of impedance
    two = wave.wave_string([(1000.0, 2.3e-5, 61e9, 7850.0, None), (200.0, 4.7e-4, 67e9, 7850.0, None)], 400,
                           lambda x: 0.0)
    for string, cfl in ((s, 0.9), (two, 0.99)):
        h, args = _free(string, cfl=cfl)
        e = wave.run_si(string, duration=1000 * h, start=start, **args)["energy"]
        assert np.all(np.diff(e) <= 1e-12 * e[0]) and e[-1] < e[0]
    # with the wall's friction and the damping the string, set spinning and let go, comes to rest
    rub = wave.wave_string([(1000.0, 2.3e-5, 61e9, 7850.0, None)], 200, lambda x: 7.0)
    h, args = _free(rub, damping_rate=0.083, top_inertia=2900.0)
    r = wave.run_si(rub, duration=20.0, start=(np.full(200, 4.0), np.full(200, 4.0), 4.0, 0.0, 0.0), **args)
    assert np.all(np.diff(r["energy"] + 0.5 * 2900.0 * r["top_speed"] ** 2) <= 1e-9)
    assert np.abs(0.5 * (r.alpha + r.beta)).max() < 1.5 and abs(r["top_speed"][-1]) < 1.5


def test_the_cells_are_shared_by_travel_time():
    # one wave speed: the authors' share by length (908 pipe and 92 BHA cells of 2.5 m for Well B)
    w, _ = studies.well_b_wave(1000)
    assert np.allclose(w.dx, 2.5) and int(np.sum(w.depth < 2270)) == 908
    # the corrected BHA's faster waves: longer cells, the same crossing time within the rounding
    w, _ = studies.well_b_wave(1000, as_coded=False)
    t = w.dx / w.c
    assert t.max() / t.min() - 1 < 0.02
    with pytest.raises(ValueError, match="two per section"):
        wave.wave_string([(10.0, 1e-5, 61e9, 7850.0, None), (10.0, 1e-5, 61e9, 7850.0, None)], 3, lambda x: 0.0)
    assert math.isfinite(w.depth[-1]) and w.depth[-1] < 2500
