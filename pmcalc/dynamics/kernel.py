"""The time step of the motor on the drillstring, compiled (numba): the string's nodes, the top drive, the
rotor with the bit, the mud line (:mod:`.mudline`: the bore a transmission line from the pumps and the standpipe to
the motor, stepped by characteristics every few of the string's steps, the motor meeting its bottom characteristic
every step).

The string is the lumped-mass element chain of :meth:`pmcalc.drillstring.Drillstring.elements_si` (node 0 at
the top drive, node N the motor's housing). Each step is the semi-implicit (symplectic) Euler step: speeds
from the torques at the start of the step, then angles from the new speeds; without damping and friction it
conserves a modified energy, so the energy stays within O(dt) of its start for ever (Hairer, Lubich and
Wanner, *Geometric Numerical Integration*, ch. IX). It is stable for dt below 2 / omega_max of the chain
(:func:`stable_step`).

Dry friction (the bit on the rock, the string on the wall) is set-valued at rest, and is stepped as such
(Moreau's time-stepping, Acary and Brogliato 2008, *Numerical Methods for Nonsmooth Dynamical Systems*): the
friction torque that would bring the body to rest within the step is applied when it is within the static
limit (the body sticks), else the limit, opposing the motion. Below the speed ``w_c`` the limit is the static
one, above it the kinetic one (the bit's falls with speed as :mod:`pmcalc.equations.bit_rock` says). No
regularising slope: the step stays explicit and stable however small the bit's inertia.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
from numba import njit

from .mudline import advance, bottom_invariant, drops, finish, line_energy, pipe_loss, schedule, section_bounds

__all__ = ["COLUMNS", "LINE_STATE", "STATE", "STATS", "BitRock", "Chain", "Clock", "Motor", "Pumps", "State",
           "TopDrive", "lookup", "pipe_loss", "run", "stable_step"]

# The columns of the recorded output.
COLUMNS = ("time", "top_speed", "housing_speed", "bit_speed", "motor_torque", "differential_pressure",
           "bit_torque", "top_torque", "bit_acceleration", "housing_acceleration", "motor_flow", "energy",
           "standpipe_pressure", "inlet_pressure", "relief_flow")
# The statistics: up to "bit_stuck_time" accumulated over the settled part; from "rating_time" on over the whole
# run: the time held at the relief pressure (the motor's rating) and the first time there (-1 if never); the stall,
# the bit at rest for at least the stall's hold time from the motor's first reaching its rating during that rest
# (its time in all and its first start, -1 if never); the touches, rests at the rating that end sooner (their count,
# their time in all and the first one's start); and the table's range: the first time the relative speed went above
# the speed grid's top and the largest it reached, the first time the differential pressure went above the pressure
# grid's top and the largest it reached (-1 and 0 if never).
STATS = ("steps", "bit_acc_sq", "bit_acc_max", "housing_acc_sq", "housing_acc_max", "reverse_time",
         "overspeed_time", "negative_dp_time", "limit_time", "rotor_stopped_time", "bit_stuck_time",
         "rating_time", "rating_first", "stalled_time", "stall_first", "touches", "touch_time", "touch_first",
         "overspeed_first", "overspeed_peak", "overpressure_first", "overpressure_peak")

#: Each column's and statistic's position by name (the kernel writes them there, :func:`pmcalc.dynamics.drill_si`
#: reads them by name): ``COL_`` or ``ST_`` and the name in capitals.
_column, _stat = COLUMNS.index, STATS.index
COL_TIME, COL_TOP_SPEED, COL_HOUSING_SPEED = _column("time"), _column("top_speed"), _column("housing_speed")
COL_BIT_SPEED, COL_MOTOR_TORQUE = _column("bit_speed"), _column("motor_torque")
COL_DIFFERENTIAL_PRESSURE, COL_BIT_TORQUE = _column("differential_pressure"), _column("bit_torque")
COL_TOP_TORQUE, COL_BIT_ACCELERATION = _column("top_torque"), _column("bit_acceleration")
COL_HOUSING_ACCELERATION, COL_MOTOR_FLOW = _column("housing_acceleration"), _column("motor_flow")
COL_ENERGY, COL_STANDPIPE_PRESSURE = _column("energy"), _column("standpipe_pressure")
COL_INLET_PRESSURE, COL_RELIEF_FLOW = _column("inlet_pressure"), _column("relief_flow")
ST_STEPS, ST_BIT_ACC_SQ, ST_BIT_ACC_MAX = _stat("steps"), _stat("bit_acc_sq"), _stat("bit_acc_max")
ST_HOUSING_ACC_SQ, ST_HOUSING_ACC_MAX = _stat("housing_acc_sq"), _stat("housing_acc_max")
ST_REVERSE_TIME, ST_OVERSPEED_TIME = _stat("reverse_time"), _stat("overspeed_time")
ST_NEGATIVE_DP_TIME, ST_LIMIT_TIME = _stat("negative_dp_time"), _stat("limit_time")
ST_ROTOR_STOPPED_TIME, ST_BIT_STUCK_TIME = _stat("rotor_stopped_time"), _stat("bit_stuck_time")
ST_RATING_TIME, ST_RATING_FIRST, ST_STALLED_TIME = _stat("rating_time"), _stat("rating_first"), _stat("stalled_time")
ST_STALL_FIRST, ST_TOUCHES, ST_TOUCH_TIME = _stat("stall_first"), _stat("touches"), _stat("touch_time")
ST_TOUCH_FIRST, ST_OVERSPEED_FIRST = _stat("touch_first"), _stat("overspeed_first")
ST_OVERSPEED_PEAK, ST_OVERPRESSURE_FIRST = _stat("overspeed_peak"), _stat("overpressure_first")
ST_OVERPRESSURE_PEAK = _stat("overpressure_peak")
#: The motor's and the top drive's state (:attr:`State.motor`): the rotor's angle and speed, the standpipe's pressure,
#: the speed controller's integral; and the mud line's (:attr:`State.line`, its rows per node): the pressure, the
#: flow and Trikha's three unsteady states.
STATE = ("rotor_angle", "rotor_speed", "standpipe_pressure", "integral")
LINE_STATE = ("p", "q", "y_1", "y_2", "y_3")
X_ROTOR_ANGLE, X_ROTOR_SPEED = STATE.index("rotor_angle"), STATE.index("rotor_speed")
X_STANDPIPE_PRESSURE, X_INTEGRAL = STATE.index("standpipe_pressure"), STATE.index("integral")
LS_P, LS_Q, LS_Y = LINE_STATE.index("p"), LINE_STATE.index("q"), LINE_STATE.index("y_1")  # LS_Y: the first of three


class Clock(NamedTuple):
    """The run's steps (:func:`run`'s first record)."""

    dt: float  # the string's step (s)
    steps: int  # how many
    every: int  # a record every this many steps
    settle: float  # the settled part's start (s): the statistics' up to "bit_stuck_time" from then on
    line_every: int  # the mud line's step, in the string's steps


class Chain(NamedTuple):
    """The string's element chain (:meth:`pmcalc.drillstring.Drillstring.elements_si`; node 0 the top drive, the last
    the motor's housing) and its friction on the wall."""

    m: np.ndarray  # each node's inertia (kg m^2)
    k: np.ndarray  # each element's torsional stiffness (N m/rad)
    c: np.ndarray  # each node's damping (N m s/rad)
    wall: np.ndarray  # each node's static friction on the wall (N m; 0: none)
    kinetic_ratio: float  # the wall's kinetic friction over its static
    wall_speed: float  # the speed below which the wall's friction is static (rad/s)


class TopDrive(NamedTuple):
    """The top drive: held at its set speed (``stiff``) or by the PI controller on its inertia; the set speed's
    schedule (:func:`.mudline.schedule`)."""

    stiff: bool
    kp: float  # the controller's proportional gain (N m s)
    ki: float  # its integral gain (N m)
    times: np.ndarray  # s
    speeds: np.ndarray  # rad/s


class Motor(NamedTuple):
    """The motor as its table (:class:`pmcalc.dynamics.motors.MotorTable`: torque and flow on (phi, omega, dp)) and
    its relief; ``present`` False for rotary drilling (the bit on the housing's node)."""

    present: bool
    rotor_inertia: float  # the rotor's with the bit's (kg m^2)
    phi_count: int  # the uniform angle grid's points over a revolution
    omega_grid: np.ndarray  # rad/s, rising
    dp_grid: np.ndarray  # Pa, rising
    torque: np.ndarray  # N m, (phi, omega, dp)
    flow: np.ndarray  # m^3/s, (phi, omega, dp)
    relief_pressure: float  # the rating (Pa): the differential pressure is held there


class Pumps(NamedTuple):
    """The pumps' flow into the standpipe, a schedule."""

    times: np.ndarray  # s
    flows: np.ndarray  # m^3/s


class BitRock(NamedTuple):
    """The bit on the rock (:class:`pmcalc.dynamics.bit.Bit`'s torques at the weight on bit's schedule) and the
    stall's hold time."""

    times: np.ndarray  # the weight on bit's schedule (s)
    cutting: np.ndarray  # the cutting torque at each time's weight (N m)
    static: np.ndarray  # the static frictional torque (N m)
    kinetic: np.ndarray  # the kinetic frictional torque (N m)
    weakening_speed: float  # the speed over which the friction weakens (rad/s)
    stick_speed: float  # the speed below which the bit's friction is static (rad/s)
    stall_hold: float  # the bit at rest this long (s) from the motor's reaching its rating: a stall


class State(NamedTuple):
    """The run's state, moved on in place by :func:`run`: the nodes' angles and speeds, the motor's and the top
    drive's (:data:`STATE`), the mud line's at its nodes (:data:`LINE_STATE` rows)."""

    theta: np.ndarray
    omega: np.ndarray
    motor: np.ndarray
    line: np.ndarray


@njit(cache=True)
def _index(grid, x):
    """The cell j of a rising grid with grid[j] <= x < grid[j + 1] and the fraction in it (clamped)."""
    n = grid.size
    if x <= grid[0]:
        return 0, 0.0
    if x >= grid[n - 1]:
        return n - 2, 1.0
    lo, hi = 0, n - 1
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if grid[mid] <= x:
            lo = mid
        else:
            hi = mid
    return lo, (x - grid[lo]) / (grid[lo + 1] - grid[lo])


@njit(cache=True)
def _index_near(grid, x, j):
    """:func:`_index`, trying the cell j first (the last step's: the table's point moves by a fraction of a cell in
    a step, so the search is mostly skipped); the same cell and fraction, the cell being unique on a rising grid (x at
    or below the grid's first point is in cell 0 at fraction 0 either way, and no cell holds x at or above its last
    point)."""
    if grid[j] <= x < grid[j + 1]:
        return j, (x - grid[j]) / (grid[j + 1] - grid[j])
    return _index(grid, x)  # another cell, or beyond the grid's ends (clamped there)


@njit(cache=True)
def lookup(table, phi_count, omega_grid, dp_grid, phi, omega, dp):
    """Trilinear interpolation of a (phi, omega, dp) table; phi periodic on a uniform grid of one revolution."""
    u = (phi % (2 * math.pi)) / (2 * math.pi) * (phi_count - 1)
    i = int(u)
    if i >= phi_count - 1:
        i = phi_count - 2
    a = u - i
    j, b = _index(omega_grid, omega)
    k, c = _index(dp_grid, dp)
    out = 0.0
    for di in range(2):
        wa = a if di else 1 - a
        for dj in range(2):
            wb = b if dj else 1 - b
            for dk in range(2):
                wc = c if dk else 1 - c
                out += wa * wb * wc * table[i + di, j + dj, k + dk]
    return out


@njit(cache=True)
def _cell(phi_count, omega_grid, phi, omega, j):
    """The (phi, omega) cell of a table (phi periodic on a uniform grid; omega's searched from the cell j) and the
    bilinear weights in it: (i, j, w_00, w_01, w_10, w_11), w_ab the weight of the corner (i + a, j + b)."""
    u = (phi % (2 * math.pi)) / (2 * math.pi) * (phi_count - 1)
    i = int(u)
    if i >= phi_count - 1:
        i = phi_count - 2
    a = u - i
    j, b = _index_near(omega_grid, omega, j)
    return i, j, (1 - a) * (1 - b), (1 - a) * b, a * (1 - b), a * b


@njit(cache=True)
def _at(table, i, j, w00, w01, w10, w11, dp_grid, dp, k):
    """:func:`lookup` in the cell and weights of :func:`_cell` at dp (its cell searched from k), its derivative in dp
    (the interpolant is linear in dp within a cell; 0 outside the grid, where it is held at its edge) and dp's
    cell."""
    k, c = _index_near(dp_grid, dp, k)
    out = 0.0
    slope = 0.0
    for di in range(2):
        for dj in range(2):
            w = (w10 if dj == 0 else w11) if di else (w00 if dj == 0 else w01)
            lo = table[i + di, j + dj, k]
            hi = table[i + di, j + dj, k + 1]
            out += w * (lo + c * (hi - lo))
            slope += w * (hi - lo)
    inside = dp_grid[0] < dp < dp_grid[dp_grid.size - 1]
    return out, (slope / (dp_grid[k + 1] - dp_grid[k]) if inside else 0.0), k


@njit(cache=True)
def _dry(other, inertia, speed, dt, static, kinetic, w_c):
    """Moreau's step for dry friction: the friction torque (opposing) and whether the body sticks this step."""
    needed = other + inertia * speed / dt  # the friction that stops the body within the step
    limit = static if abs(speed) < w_c else kinetic
    if abs(needed) <= limit:
        return needed, True
    return limit * (1.0 if needed > 0 else -1.0), False


# nogil: a thread pool runs maps in parallel; numpy's error model: no zero-division checks (the divisors are masses,
# inertias, steps, positive), which kept the speeds' pass from being vectorised
@njit(cache=True, nogil=True, error_model="numpy")
def run(clock, chain, top, motor, pumps, mud, bit, state):
    """``clock.steps`` steps of ``clock.dt`` (:class:`Clock`) of the string ``chain`` (:class:`Chain`) under the top
    drive ``top`` (:class:`TopDrive`), its motor (:class:`Motor`) fed by the ``pumps`` (:class:`Pumps`) down the mud
    line (:class:`.mudline.LineArrays`, ``mud``), the bit on the rock (:class:`BitRock`), from ``state``
    (:class:`State`: the node angles and speeds, node 0 the top drive; [rotor angle, rotor speed, standpipe
    pressure, controller integral]; the line's [p, Q, y_1, y_2, y_3] at its nodes, :mod:`.mudline`), the line
    advancing every ``clock.line_every`` steps; records every ``clock.every`` steps (COLUMNS) and accumulates STATS
    (the settled part's from the time ``clock.settle``); the motor's differential pressure is held at its relief
    pressure, the relief at the motor passing the line's excess flow to the annulus; the bit at rest for
    ``bit.stall_hold`` seconds from the motor's reaching its rating is a stall, a shorter rest there a touch (one
    the run's end cuts short too). The state's arrays are modified in place (the final state)."""
    # the records' fields as the loop's locals, read once: the loop the same as on separate arguments
    dt, steps, every, settle, line_every = clock.dt, clock.steps, clock.every, clock.settle, clock.line_every
    m, k, c, fs, f_kin, w_c = chain.m, chain.k, chain.c, chain.wall, chain.kinetic_ratio, chain.wall_speed
    top_stiff, kp, ki, speed_times, speed_values = top.stiff, top.kp, top.ki, top.times, top.speeds
    has_motor, rotor_inertia, phi_count = motor.present, motor.rotor_inertia, motor.phi_count
    omega_grid, dp_grid, torque_table, flow_table = motor.omega_grid, motor.dp_grid, motor.torque, motor.flow
    dp_limit, pump_times, pump_values = motor.relief_pressure, pumps.times, pumps.flows
    sec, bp, bm, dx, table, inv_h = mud.sec, mud.bp, mud.bm, mud.dx, mud.table, mud.inv_h
    per_length, cu, decay, gain = mud.per_length, mud.cu, mud.decay, mud.gain
    compress, inertance, c_s = mud.compress, mud.inertance, mud.c_s
    wob_times, cut_torque, static_friction, kinetic_friction = bit.times, bit.cutting, bit.static, bit.kinetic
    omega_v, bit_w_c, stall_hold = bit.weakening_speed, bit.stick_speed, bit.stall_hold
    # the arrays moved on in place, each bound on its own (the grouped bindings above are only read): numba's
    # dead-code pass, run here for the comprehension below, does not follow an array through the tuple of an
    # unpacking of four or more names to the argument it came from, and drops a last write to it as dead (numba
    # 0.68; the aliasing numba/numba PR #7167 proposes; tests/test_named_records.py holds the final state to the
    # Python function's)
    theta = state.theta
    omega = state.omega
    motor_state = state.motor
    line = state.line
    n = m.size
    nout = steps // every + 1
    out = np.zeros((nout, len(COLUMNS)))
    stats = np.zeros(len(STATS))
    force = np.zeros(n)
    phi_r, w_r, integral = motor_state[X_ROTOR_ANGLE], motor_state[X_ROTOR_SPEED], motor_state[X_INTEGRAL]
    N = line.shape[1] - 1
    p_l = line[LS_P].copy()
    q_l = line[LS_Q].copy()
    y_l = line[LS_Y:LS_Y + 3].copy()
    p_n = p_l.copy()
    q_n = q_l.copy()
    fd = np.zeros(N + 1)
    dt_line = line_every * dt
    fd_n = np.zeros(N + 1)
    fu = np.zeros(N + 1)  # the drops over the segments above (fd's but at the joints)
    fu_n = np.zeros(N + 1)
    if has_motor:
        drops(q_l, y_l, sec, dx, table, inv_h, per_length, cu, fd, fu)
    bounds = section_bounds(sec, dx.size)
    # the loop's invariants, out of it: the elements' torques (a pass of their own, which the compiler vectorises:
    # the chain's accumulation, each node's torque waiting on the last's, does not), the nodes with wall friction
    # (the speeds' pass then has no branch), the table's cells of the last step (searched from)
    tension = np.zeros(n - 1)
    walled = np.array([i for i in range(1, n) if fs[i] > 0 and (has_motor or i < n - 1)], np.int64)
    cell_omega = 0
    cell_dp = 0
    cell_torque = 0
    dp = p_l[N]
    q_b = q_l[N]
    q_sum = 0.0  # the motor's flow summed over the line's step
    row = 0
    rating_seen = False
    stall_seen = False
    touch_seen = False
    hold_start = -1.0  # when the motor first reached its rating in the bit's current rest (-1: not in this rest)
    hold_time = 0.0
    hold_stalled = False
    over_speed_seen = False
    over_dp_seen = False
    for step in range(steps + 1):
        t = step * dt
        # -- torques at the start of the step ---------------------------------------------------------------
        # each node's: its damping, the element above's torque, less the element below's (the same sums, in the same
        # order, as accumulating element by element)
        for e in range(n - 1):
            tension[e] = k[e] * (theta[e] - theta[e + 1])
        force[0] = -c[0] * omega[0] - tension[0]
        for i in range(1, n - 1):
            force[i] = -c[i] * omega[i] + tension[i - 1] - tension[i]
        force[n - 1] = -c[n - 1] * omega[n - 1] + tension[n - 2]
        top_torque = tension[0]
        set_speed = schedule(speed_times, speed_values, t)
        wob_cut = schedule(wob_times, cut_torque, t)
        wob_static = schedule(wob_times, static_friction, t)
        wob_kin = schedule(wob_times, kinetic_friction, t)
        bit_dof_speed = w_r if has_motor else omega[n - 1]
        # the bit's kinetic limit: cutting plus the friction weakening with speed
        kin = wob_cut + wob_kin + (wob_static - wob_kin) * math.exp(-abs(bit_dof_speed) / omega_v)
        stat = wob_cut + wob_static
        motor_torque = 0.0
        q_m = 0.0
        rel = 0.0
        at_rating = False
        if has_motor:
            rel = w_r - omega[n - 1]
            phi = phi_r - theta[n - 1]
            j_line = step % line_every
            if j_line == 0 and step > 0:
                # the line's step to this time: its interior and the standpipe from its last time; the motor's end
                # below, with the characteristic from that time (theta = 1)
                q_p0 = schedule(pump_times, pump_values, t - dt_line)
                q_p1 = schedule(pump_times, pump_values, t)
                advance(p_l, q_l, y_l, fd, fu, sec, bounds, bp, bm, dx, table, inv_h, per_length, cu, decay, gain, c_s,
                        q_p0, q_p1, dt_line, p_n, q_n, fd_n, fu_n)
                theta_l = 1.0
            else:
                theta_l = j_line / line_every
            # the motor's end: p_N = C_P - B Q_N with Q_N the motor's flow at dp = p_N (over the exhaust), by
            # Newton's steps on the table's interpolant (linear in dp within a cell: two steps land on it) from the
            # last step's dp, in the table's cell of (phi, omega) found once for the step
            c_p = bottom_invariant(p_l, q_l, fd, bp, theta_l)
            b_n = bp[N]
            ci, cell_omega, w00, w01, w10, w11 = _cell(phi_count, omega_grid, phi, rel, cell_omega)
            for _ in range(2):
                q_m, slope, cell_dp = _at(flow_table, ci, cell_omega, w00, w01, w10, w11, dp_grid, dp, cell_dp)
                dp_next = (c_p - b_n * (q_m - slope * dp)) / (1.0 + b_n * slope)
                q_m += slope * (dp_next - dp)
                dp = dp_next
            q_b = q_m
            if dp >= dp_limit:  # the relief at the motor holds it at its rating, passing the rest to the annulus
                dp = dp_limit
                q_m, _, cell_dp = _at(flow_table, ci, cell_omega, w00, w01, w10, w11, dp_grid, dp, cell_dp)
                q_b = (c_p - dp) / b_n
                at_rating = True
            if step > 0:
                q_sum += q_b
            if j_line == 0 and step > 0:
                # the wave the motor sends up is its flow over the line's step, the mean of the string's steps (the
                # line's node holds it on the characteristic: p_N + B Q_N stays C_P, the wave arriving): the volume
                # through the motor is the line's, and the ripple above the line's resolution is averaged, not aliased
                q_line = q_sum / line_every
                q_sum = 0.0
                finish(c_p - b_n * q_line, q_line, p_n, q_n, q_l, y_l, fd_n, fu_n, sec, dx, table, inv_h, per_length,
                       cu, decay, gain)
                p_l, p_n = p_n, p_l
                q_l, q_n = q_n, q_l
                fd, fd_n = fd_n, fd
                fu, fu_n = fu_n, fu
            motor_torque, _, cell_torque = _at(torque_table, ci, cell_omega, w00, w01, w10, w11, dp_grid, dp,
                                               cell_torque)
            force[n - 1] -= motor_torque  # the reaction on the housing
            bit_torque, stuck = _dry(motor_torque, rotor_inertia, w_r, dt, stat, kin, bit_w_c)
            acc_bit = (motor_torque - bit_torque) / rotor_inertia
        else:  # the bit on the housing's node, with the wall's friction there
            bit_torque, stuck = _dry(force[n - 1], m[n - 1], omega[n - 1], dt, stat + fs[n - 1],
                                     kin + f_kin * fs[n - 1], bit_w_c)
            force[n - 1] -= bit_torque
            acc_bit = 0.0
        # -- the string's nodes (node 0: the top drive) -----------------------------------------------------
        w_bottom_old = omega[n - 1]
        for i in walled:
            fr, _ = _dry(force[i], m[i], omega[i], dt, fs[i], f_kin * fs[i], w_c)
            force[i] -= fr
        for i in range(1, n):
            omega[i] += dt * force[i] / m[i]
        if not has_motor:
            acc_bit = (omega[n - 1] - w_bottom_old) / dt
        acc_h = (omega[n - 1] - w_bottom_old) / dt
        if top_stiff:
            omega[0] = set_speed
        else:
            error = set_speed - omega[0]
            drive = kp * error + ki * integral
            omega[0] += dt * (drive + force[0]) / m[0]
            integral += dt * error
        if has_motor:
            w_r += dt * acc_bit
            if stuck:
                w_r = 0.0
            if at_rating:
                if t >= settle:
                    stats[ST_LIMIT_TIME] += dt
                stats[ST_RATING_TIME] += dt
                if not rating_seen:
                    rating_seen = True
                    stats[ST_RATING_FIRST] = t
            # the stall: the bit at rest and the motor at its rating during that rest, for the hold time from the
            # first time there (the leakage, varying with the housing's angle, lets the pressure dip below it
            # between); the bit starting sooner makes it a touch
            if stuck:
                if hold_start < 0 and at_rating:
                    hold_start, hold_stalled = t, False
                if hold_start >= 0:
                    hold_time = t - hold_start + dt
                    if hold_stalled:
                        stats[ST_STALLED_TIME] += dt
                    elif hold_time >= stall_hold - 0.5 * dt:
                        hold_stalled = True
                        stats[ST_STALLED_TIME] += hold_time
                        if not stall_seen:
                            stall_seen = True
                            stats[ST_STALL_FIRST] = hold_start
            elif hold_start >= 0:  # the bit turns again: a touch unless it was a stall
                if not hold_stalled:
                    stats[ST_TOUCHES] += 1
                    stats[ST_TOUCH_TIME] += hold_time
                    if not touch_seen:
                        touch_seen = True
                        stats[ST_TOUCH_FIRST] = hold_start
                hold_start = -1.0
            # the table's range (over the whole run): above its top speed or pressure it is held at its edge
            if rel > omega_grid[omega_grid.size - 1]:
                if not over_speed_seen:
                    over_speed_seen = True
                    stats[ST_OVERSPEED_FIRST] = t
                stats[ST_OVERSPEED_PEAK] = max(stats[ST_OVERSPEED_PEAK], rel)
            if dp > dp_grid[dp_grid.size - 1]:
                if not over_dp_seen:
                    over_dp_seen = True
                    stats[ST_OVERPRESSURE_FIRST] = t
                stats[ST_OVERPRESSURE_PEAK] = max(stats[ST_OVERPRESSURE_PEAK], dp)
        elif stuck:
            omega[n - 1] = 0.0
        for i in range(n):
            theta[i] += dt * omega[i]
        phi_r += dt * w_r
        # -- records ----------------------------------------------------------------------------------------
        if t >= settle:
            stats[ST_STEPS] += 1
            stats[ST_BIT_ACC_SQ] += acc_bit * acc_bit
            stats[ST_BIT_ACC_MAX] = max(stats[ST_BIT_ACC_MAX], abs(acc_bit))
            stats[ST_HOUSING_ACC_SQ] += acc_h * acc_h
            stats[ST_HOUSING_ACC_MAX] = max(stats[ST_HOUSING_ACC_MAX], abs(acc_h))
            if has_motor:
                if rel < 0:
                    stats[ST_REVERSE_TIME] += dt
                if rel > omega_grid[omega_grid.size - 1]:
                    stats[ST_OVERSPEED_TIME] += dt
                if dp < 0:
                    stats[ST_NEGATIVE_DP_TIME] += dt
                if abs(w_r - omega[n - 1]) < 1e-3 * (1.0 + abs(omega[n - 1])):
                    stats[ST_ROTOR_STOPPED_TIME] += dt
            if stuck:
                stats[ST_BIT_STUCK_TIME] += dt
        if step % every == 0:
            energy = 0.0
            for i in range(n):
                energy += 0.5 * m[i] * omega[i] ** 2
            for e in range(n - 1):
                energy += 0.5 * k[e] * (theta[e] - theta[e + 1]) ** 2
            if has_motor:
                energy += 0.5 * rotor_inertia * w_r**2 + line_energy(p_l, q_l, sec, dx, compress, inertance, c_s)
            out[row, COL_TIME] = t
            out[row, COL_TOP_SPEED] = omega[0]
            out[row, COL_HOUSING_SPEED] = omega[n - 1]
            out[row, COL_BIT_SPEED] = w_r if has_motor else omega[n - 1]
            out[row, COL_MOTOR_TORQUE] = motor_torque
            out[row, COL_DIFFERENTIAL_PRESSURE] = dp
            out[row, COL_BIT_TORQUE] = bit_torque
            out[row, COL_TOP_TORQUE] = top_torque
            out[row, COL_BIT_ACCELERATION] = acc_bit
            out[row, COL_HOUSING_ACCELERATION] = acc_h
            out[row, COL_MOTOR_FLOW] = q_m
            out[row, COL_ENERGY] = energy
            out[row, COL_STANDPIPE_PRESSURE] = p_l[0]
            out[row, COL_INLET_PRESSURE] = dp if has_motor else 0.0
            out[row, COL_RELIEF_FLOW] = q_b - q_m
            row += 1
    motor_state[X_ROTOR_ANGLE], motor_state[X_ROTOR_SPEED] = phi_r, w_r
    motor_state[X_STANDPIPE_PRESSURE], motor_state[X_INTEGRAL] = p_l[0], integral
    line[LS_P] = p_l
    line[LS_Q] = q_l
    line[LS_Y:LS_Y + 3] = y_l
    if hold_start >= 0 and not hold_stalled:  # a hold the run's end cuts short of the hold time: a touch
        stats[ST_TOUCHES] += 1
        stats[ST_TOUCH_TIME] += hold_time
        if not touch_seen:
            touch_seen = True
            stats[ST_TOUCH_FIRST] = hold_start
    if not rating_seen:
        stats[ST_RATING_FIRST] = -1.0
    if not stall_seen:
        stats[ST_STALL_FIRST] = -1.0
    if not touch_seen:
        stats[ST_TOUCH_FIRST] = -1.0
    if not over_speed_seen:
        stats[ST_OVERSPEED_FIRST] = -1.0
    if not over_dp_seen:
        stats[ST_OVERPRESSURE_FIRST] = -1.0
    return out[:row], stats


def stable_step(m, k) -> float:
    """2 / omega_max of the chain (Gershgorin's bound on its largest eigenvalue): the largest stable step."""
    m = np.asarray(m, float)
    k = np.asarray(k, float)
    row = np.zeros(m.size)
    row[:-1] += 2 * k
    row[1:] += 2 * k
    return float(2 / math.sqrt(np.max(row[1:] / m[1:])))
