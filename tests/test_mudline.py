"""The mud line (pmcalc.dynamics.mudline): Korteweg's wave speed, the water-hammer (Joukowsky's jump and its travel
time), the line's resonances against the closed form of its ends, the steady loss against the pipe laws, the lumped
column as its low-frequency limit, mass conservation, convergence in the segment count, and the motor's pressure
ripple at the motor and at the standpipe."""

import math

import numpy as np
import pytest

from pmcalc import Q_
from pmcalc import drillstring as ds
from pmcalc.dynamics import drill, drill_si, kernel, motor, mudline
from pmcalc.dynamics.bit import bit
from pmcalc.dynamics.simulate import mud_line, mud_si, pipe_loss_coefficients

GPM = Q_(1, "gpm").to("m**3/s").m
PSI = 6894.757293168361
STRING = ds.Drillstring.from_data()
DRILL = dict(flow_rate=Q_(50, "gpm"), weight_on_bit=Q_(3, "klbf"), surface_speed=Q_(30, "rpm"))


def _constant(value):
    return (np.array([0.0]), np.array([float(value)]))


def test_the_wave_speed_is_kortewegs():
    d = ds.design()
    rho, _ = mud_si()
    K = d["mud_bulk_modulus"].value.to("Pa").m
    E = d["young_modulus"].value.to("Pa").m
    nu = E / (2 * d["shear_modulus"].value.to("Pa").m) - 1
    assert nu == pytest.approx(0.305, abs=2e-3)
    # the thin wall's limit of the thick wall's factor: 1 - nu / 2 (anchored at its upper end)
    assert mudline.wall_factor(0.1, 0.1 * (1 + 2e-6), nu) == pytest.approx(1 - nu / 2, rel=1e-5)
    line = mud_line(STRING)
    for s, a in zip(STRING.sections, line.exact_speeds, strict=True):
        D, Do = s.si.inner_diameter, s.si.outer_diameter
        e = (Do - D) / 2
        c1 = 2 * e / D * (1 + nu) + D * (1 - nu / 2) / (D + e)
        assert a == pytest.approx(math.sqrt(1 / (1 / K + c1 * D / (E * e)) / rho), rel=1e-12)
        # slower than in the unconfined mud by the wall's swelling, a few percent in the pipe, under 1 % in the collars
        assert 0.95 < a / math.sqrt(K / rho) < 1.0
    assert line.exact_speeds == pytest.approx([1387.9, 1412.3], abs=0.2)
    # the segments fit the collars (the short section, whose phase the motor's ripple meets) exactly, and the pipe
    # within half a segment in its thousand
    k, dt_line, dt = mudline.line_step(2e-4, line.lengths, line.exact_speeds)
    fitted = mud_line(STRING, dt_line)
    assert abs(fitted.speed_adjustment[1]) < 1e-12 and abs(fitted.speed_adjustment[0]) < 5e-4
    assert k * dt == pytest.approx(dt_line) and dt <= 2e-4
    assert fitted.travel_time == pytest.approx(sum(L / a for L, a in zip(line.lengths, line.exact_speeds,
                                                                          strict=True)), rel=5e-4)


@pytest.mark.parametrize("string", [ds.Drillstring(sections=STRING.sections[:1], bottom_inertia=Q_(0.08, "kg*m**2")),
                                    STRING], ids=["pipe", "pipe and collars"])
def test_the_water_hammer_is_joukowskys(string):
    # 50 gpm steady down the line, the motor's end closed at once: the pressure there jumps by rho a dV (Joukowsky),
    # and the wave reaches the standpipe after the travel time sum L / a
    line = mud_line(string)
    q0 = 50 * GPM
    start = mudline.steady_profile(line, q0, 0.0)
    t0 = 0.1
    out, _ = mudline.run_line(line, 3.0, _constant(q0), (np.array([0.0, t0, t0]), np.array([q0, q0, 0.0])),
                              start=start)
    t, top, bottom = out[:, 0], out[:, 1], out[:, 2]
    before = np.flatnonzero(t < t0 - 1e-9)[-1]
    jump = bottom[before + 1] - bottom[before]
    B = line.impedances[-1]
    assert jump == pytest.approx(line.density * line.speeds[-1] * q0 / line.areas[-1], rel=1e-2)
    assert jump == pytest.approx(B * q0, rel=1e-2)
    # the wave arrives at the standpipe after the travel time, not sooner
    rise = np.flatnonzero(np.abs(top - top[before]) > 1e-6 * jump)[0]
    assert t[rise] - t0 == pytest.approx(line.travel_time, abs=1.5 * line.dt)


def _peaks(x, dt, count):
    """The ``count`` lowest spectral peaks (Hz) of a record, by parabolic interpolation on a Hann window."""
    x = x - np.mean(x)
    spectrum = np.abs(np.fft.rfft(x * np.hanning(x.size)))
    f = np.fft.rfftfreq(x.size, dt)
    out = []
    i = 2
    floor = 1e-3 * spectrum.max()
    while len(out) < count and i < spectrum.size - 1:
        if spectrum[i] > spectrum[i - 1] and spectrum[i] >= spectrum[i + 1] and spectrum[i] > floor:
            a, b, c = np.log(spectrum[i - 1:i + 2])
            out.append(f[i] + 0.5 * (a - c) / (a - 2 * b + c) * (f[1] - f[0]))
        i += 1
    return np.array(out)


def _ring(line, duration, closed=True):
    """The standpipe's pressure after a short pulse of the pumps, the bottom closed (or held at zero pressure)."""
    pulse = (np.array([0.0, 0.01, 0.01]), np.array([GPM, GPM, 0.0]))
    out, _ = mudline.run_line(line, duration, pulse, _constant(0.0), bottom_is_flow=closed)
    return out[:, 1]


@pytest.mark.parametrize("closed", [True, False], ids=["motor closed", "motor open"])
def test_the_resonances_are_the_closed_forms(closed):
    # lossless (no mean flow, the unsteady friction off): the standpipe's ringing against the transfer matrices'
    # roots of the two sections with the standpipe's compliance at the top
    line = mud_line(STRING, unsteady=False)
    exact = line.resonances(5, closed=closed)
    found = _peaks(_ring(line, 200.0, closed), line.dt, 5)
    assert found == pytest.approx(exact, rel=1e-2)
    if closed:
        # the standpipe's compliance is small against the bore's: nearly the half-wave of a line closed at both ends
        half = 1 / (2 * line.travel_time)
        assert exact[0] == pytest.approx(half, rel=0.03) and exact[0] < half


def test_one_section_has_the_quarter_and_half_wave_limits():
    one = ds.Drillstring(sections=STRING.sections[:1], bottom_inertia=Q_(0.08, "kg*m**2"))
    line = mud_line(one, unsteady=False)
    L, a = line.lengths[0], line.speeds[0]
    f = line.resonances(3)
    # tan(omega L / a) = -omega C_s B, its roots
    w = 2 * math.pi * f
    assert np.tan(w * L / a) == pytest.approx(-w * line.standpipe_compliance * line.impedances[0], rel=1e-6)
    assert np.all((f > np.arange(1, 4) * a / (2 * L) - a / (4 * L)) & (f < np.arange(1, 4) * a / (2 * L)))
    stiff = mud_line(one, unsteady=False, surface_volume=1e-12)  # no standpipe: closed at both ends, half-waves
    assert stiff.resonances(3) == pytest.approx(np.arange(1, 4) * stiff.speeds[0] / (2 * L), rel=1e-6)
    soft = mud_line(one, unsteady=False, surface_volume=1e5)  # a vast standpipe: open at the top, quarter-waves
    assert soft.resonances(3) == pytest.approx((2 * np.arange(1, 4) - 1) * soft.speeds[0] / (4 * L), rel=1e-3)


def test_the_lossless_line_is_exact_at_any_segment_count():
    # Courant's number one: without friction the characteristics carry the waves exactly, so that the resonances
    # are the closed form's at a coarse step as at a fine one (within the spectrum's resolution); what the segment
    # count changes is the motor's end (the ripple's sampling: the drilling's convergence below)
    for dt in (4e-3, 1e-3):
        line = mud_line(STRING, dt, unsteady=False)
        found = _peaks(_ring(line, 200.0), line.dt, 3)
        assert found == pytest.approx(line.resonances(3), rel=1e-3)


def test_the_steady_loss_is_the_pipe_laws():
    # pumps at 50 gpm into a line open at its bottom, run until steady: the standpipe's pressure is the bore's loss
    line = mud_line(STRING)
    q = 50 * GPM
    ramp = (np.array([0.0, 2.0]), np.array([0.0, q]))
    out, (p, flow, _) = mudline.run_line(line, 120.0, ramp, _constant(0.0), bottom_is_flow=False)
    lam, bl, mc = pipe_loss_coefficients(STRING)
    loss = mudline.pipe_loss(q, lam, bl, mc)
    assert out[-1, 1] == pytest.approx(loss, rel=5e-3)
    assert np.all(np.abs(flow / q - 1) < 1e-3)
    assert line.steady_loss(q) == loss and loss / PSI == pytest.approx(128, abs=3)  # 67 psi pipe, 61 psi collars
    # the scheme's own steady profile: the table's interpolation of the laws, within 1e-5 of them
    profile, _ = mudline.steady_profile(line, q, 0.0)
    assert profile[0] == pytest.approx(loss, rel=1e-5)


def test_the_lumped_column_is_the_low_frequency_limit():
    # the pumps coming up slowly against the closed motor: the pressure everywhere is the pumped volume over the
    # column's compliance (the standpipe's and the bore's with Korteweg's wall), the lumped column of the earlier
    # model with the wall's compliance added
    line = mud_line(STRING, unsteady=False)
    q = 0.5 * GPM
    out, (p, _, _) = mudline.run_line(line, 40.0, (np.array([0.0, 40.0]), np.array([0.0, q])), _constant(0.0))
    pumped = out[-1, 4]
    assert np.mean(p) == pytest.approx(pumped / line.compliance, rel=1e-2)
    assert np.ptp(p) < 0.05 * np.mean(p)
    d = ds.design()
    lumped = (STRING.bore_volume_si + d["surface_volume"].value.to("m**3").m) / d["mud_bulk_modulus"].value.to(
        "Pa").m
    assert 1.04 < line.compliance / lumped < 1.08  # the pipe wall's swelling: some 6 % more compliance


def test_the_line_conserves_the_mud():
    # the pumps up to 50 gpm, the motor's end drawing a rippling flow: pumped = through the motor + compressed
    line = mud_line(STRING)
    q = 50 * GPM
    t = np.linspace(0, 20, 20001)
    bottom = np.where(t < 2, t / 2, 1.0) * q * (1 + 0.1 * np.sin(2 * math.pi * 44 * t))
    out, _ = mudline.run_line(line, 20.0, (np.array([0.0, 2.0]), np.array([0.0, q])), (t, bottom))
    pumped, through, stored = out[-1, 4], out[-1, 5], out[-1, 6] - out[0, 6]
    assert through + stored == pytest.approx(pumped, rel=1e-3)
    assert abs(pumped - through - stored) < 1e-4 * pumped


def test_the_drilling_means_and_rms_converge_in_the_line_step():
    S = STRING
    flow, weight, speed = 50 * GPM, Q_(3, "klbf").to("N").m, Q_(30, "rpm").to("rad/s").m
    runs = {}
    for step in (1e-3, 0.4e-3):
        out, stats, _, _ = drill_si(motor("axial motor, 3 modules"), S, bit(), flow, _constant(weight),
                                    _constant(speed), 20.0, settle=10.0, line_step=step)
        settled = out[:, kernel.COLUMNS.index("time")] >= 10
        rel = out[:, kernel.COLUMNS.index("bit_speed")] - out[:, kernel.COLUMNS.index("housing_speed")]
        runs[step] = (np.mean(rel[settled]), math.sqrt(stats["bit_acc_sq"] / stats["steps"]),
                      np.std(out[settled, kernel.COLUMNS.index("inlet_pressure")]))
    (w1, r1, p1), (w2, r2, p2) = runs[1e-3], runs[0.4e-3]
    assert w1 == pytest.approx(w2, rel=1e-3)
    assert p1 == pytest.approx(p2, rel=0.02)
    assert r1 == pytest.approx(r2, rel=0.06)  # first order: 5 % at 1 ms, 0.5 % at 0.4 ms against 0.2 ms


def test_the_ripple_at_the_motor_and_at_the_standpipe():
    sim = drill("axial motor, 3 modules", duration=Q_(20, "s"), **DRILL)
    at_motor, at_top = sim.pressure_ripple("motor"), sim.pressure_ripple("standpipe")
    # the motor's flow ripple meets the collars' impedance; the standpipe, nearly an open end at the ripple's
    # frequency (its compliance against the pipe's impedance), sees a small part of it
    assert 10 < at_motor.to("psi").m < 40 and at_top < 0.05 * at_motor
    # below 5 Hz the standpipe carries the line's slow surges (its half-wave modes), not the motor's pulses
    assert sim.pressure_ripple("standpipe", above=Q_(0, "Hz")) > 2 * at_top
    assert sim.pressure_ripple("motor", above=Q_(0, "Hz")).m == pytest.approx(at_motor.m, rel=0.01)
    assert sim.pressure_ripple("motor", "peak-to-peak") > 2 * at_motor
    np.testing.assert_array_equal(sim.inlet_pressure.m, sim.differential_pressure.m)  # the exhaust the reference
    # the standpipe's record carries the motor's twelve pulses a revolution
    t = sim.settled(sim.time.to("s").m)
    x = sim.settled(sim.standpipe_pressure.to("psi").m)
    spectrum = np.abs(np.fft.rfft((x - x.mean()) * np.hanning(x.size)))
    f = np.fft.rfftfreq(x.size, t[1] - t[0])
    pulses = 12 * sim.mean_motor_speed.to("rpm").m / 60
    band = (f > 5)
    assert f[band][np.argmax(spectrum[band])] == pytest.approx(pulses, rel=0.03)
    with pytest.raises(ValueError, match="where = 'annulus' is not one of"):
        sim.pressure_ripple("annulus")
    with pytest.raises(ValueError, match="kind = 'mean' is not one of"):
        sim.pressure_ripple("motor", "mean")


def test_the_steady_drops_and_section_bounds_are_the_plain_formulas():
    # _steady's three passes (the table's coordinate, its look-up, the drop) against the one-pass formula, with
    # flows of both signs, at the table's ends and beyond it (flagged for the caller)
    line = mud_line(ds.Drillstring.from_data(pipe_length=Q_(900, "m")))
    sec, _, _, dx, table, inv_h, *_ = line.arrays()
    top = table.shape[1] - 1.000001
    rng = np.random.default_rng(7)
    q = np.concatenate([rng.normal(0.003, 0.002, 200), [0.0, -0.0, mudline.TABLE_FLOW * 0.999999]])
    for flows, beyond in ((q, False), (np.append(q, -1.5 * mudline.TABLE_FLOW), True)):
        fd = rng.normal(0, 100, flows.size)
        fu = np.zeros(flows.size)
        u = np.minimum(np.abs(flows) * inv_h, top)
        j = u.astype(np.int64)
        g = table[1, j] + (u - j) * (table[1, j + 1] - table[1, j])
        want = fd + dx[1] * np.copysign(g, flows)
        assert mudline._steady(flows, dx[1], table[1], inv_h, top, fd, fu) == beyond
        np.testing.assert_allclose(fd, want, rtol=1e-14, atol=1e-12)
        np.testing.assert_array_equal(fu, fd)
    # each section's interior nodes, as a scan of the nodes' sections finds them
    bounds = mudline.section_bounds(sec, dx.size)
    N = sec.size - 1
    assert bounds[0] == 1 and bounds[-1] == N
    for s in range(dx.size):
        assert np.all(sec[bounds[s]:bounds[s + 1]] == s)
