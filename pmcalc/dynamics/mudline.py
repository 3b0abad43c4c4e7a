"""The mud in the drill string as a hydraulic transmission line, by the method of characteristics.

The drilling fluid fills the string's bore from the standpipe to the motor: a column of some 1.5 km that a wave
crosses in about a second, far too long to follow the motor's flow ripple (the axial motor's twelve pulses a
revolution are some 44 Hz) as one lumped volume. Each section of the bore (the drill pipe, the collars) is a
uniform elastic pipe of cross-section A, in which the pressure p and the flow Q obey (Wylie and Streeter,
*Fluid Transients in Systems*, 1993, ch. 2-3)

    dp/dt + (rho a^2 / A) dQ/dx = 0,        (rho / A) dQ/dt + dp/dx + J(Q) + J_u = 0,

with the wave speed from the mud's bulk modulus K and the wall's compliance (Korteweg's, for a thick wall):

    a = sqrt(K_eff / rho),    1 / K_eff = 1 / K + c_1 D / (E e),
    c_1 = (2 e / D)(1 + nu) + D (1 - nu / 2) / (D + e)

(Wylie and Streeter 1993, sec. 2.6, the thick-walled conduit anchored at its upper end: the string hangs from the
hook, and the pressure's end load stretches it; thin-walled, c_1 -> 1 - nu / 2, Korteweg's D / (E e) times it).
J(Q) is the steady friction gradient of the report's smooth-pipe laws at the local flow (:func:`pipe_loss`, the
same code the lumped model used: laminar, Blasius', McAdams'), J_u the unsteady friction of Zielke's convolution
(1968) of the flow's past accelerations with his laminar weighting function, approximated by Trikha's three
exponentials (Trikha 1975, ASME J. Fluids Eng. 97, 97-105):

    J_u = (16 mu / (D^2 A)) sum_k y_k,    dy_k/dt = -n_k (4 nu / D^2) y_k + m_k dQ/dt,
    (m_k) = (40, 8.1, 1),    (n_k) = (8000, 200, 26.4).

Zielke's function is laminar; at the report's Reynolds numbers (1e4-1e5) it is the usual first approximation of the
turbulent one (Vardy and Brown's turbulent functions fall below it at long times: their slow memory is shorter).
Trikha's three terms follow Zielke's function at moderate and long times; at short times their sum stays finite
(sum m_k = 49.1) where Zielke's grows as 1 / sqrt(tau), so that above the fastest term's rate, n_1 4 nu / D^2 =
11 1/s in the pipe and 32 1/s in the collars (2 and 5 Hz), they give less unsteady friction than Zielke's: at the
ripple's 44 Hz and its harmonics the line's damping is underestimated (the conservative side for the ripple's
reach up the line and back).

The characteristics dx/dt = +-a carry p + B Q and p - B Q, B = rho a / A the line's impedance. Each section is cut
into segments of dx = a dt_line (Courant's number one, so that the characteristics meet the nodes and the scheme is
exact without friction). The step is chosen (:func:`line_step`) so that the shortest section, the collars, takes a
whole number of segments at its own Korteweg speed exactly (the phase of the waves over it is what the motor's
ripple meets); the others' counts are rounded and their wave speeds adjusted to fit (by less than half a segment
over the section's length: 0.05 % for the pipe at the default step, :attr:`MudLine.speed_adjustment`). Friction
is integrated along each characteristic from its foot (first order, explicit: Wylie and Streeter 1993, sec. 3.2).
The ends:

- the top: the pumps deliver their flow into the standpipe's compliance C_s = V_s / K (the standpipe, hose and
  lines, ``surface_volume``), C_s dp_0/dt = Q_p - Q_0, by the trapezoid over a line step;
- the bottom: the motor, its flow from its table at its differential pressure p_N - p_exhaust, the pressure on
  the C+ characteristic p_N = C_P - B Q_N (:mod:`.kernel` solves the two together each string step).

The annulus is lumped into the exhaust pressure, the reference all pressures here are gauged from: its flow
returns to the open flow line at the surface through a cross-section four to ten times the collars' bore, so
its steady loss only raises the exhaust pressure (and the standpipe gauge) by a constant, and its impedance
(rho a / A over its larger area) is a quarter or less of the collars' bore: the motor's ripple sees the bore's
line; lumping the annulus leaves out that part of the ripple's load (the conservative side for the ripple at the
motor, as it then damps less).

The string's time step is shorter than the line's (the string's elements are stiff): the line advances every k
string steps (dt_line = k dt, the string's step shortened to fit) and the motor meets, at each string step, the C+
characteristic interpolated along the last segment at the line's latest time (the space-line interpolation of Wylie
and Streeter 1993, sec. 3.4), which at the line's own steps is the scheme's own characteristic; the wave it sends
up is its flow averaged over the line's step (:mod:`.kernel`), so that the volume through it is the line's and the
ripple above the line's resolution is averaged, not aliased. The scheme converges to first order in dt_line at
the motor (:data:`LINE_STEP`).

:func:`run_line` runs the line alone (a flow or pressure at its bottom) for the checks: the water-hammer
(Joukowsky's dp = rho a dV, its arrival after the travel time), the resonances of the line against
:meth:`MudLine.resonances` (the lossless transfer matrices of its sections, closed at the motor, the standpipe's
compliance at the top), the steady loss against :func:`pipe_loss`, and the low-frequency limit: the lumped column
of :attr:`MudLine.compliance`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np
from numba import njit
from scipy.optimize import brentq

__all__ = ["FRICTION_LAWS", "LINE_COLUMNS", "TRIKHA_M", "TRIKHA_N", "LineArrays", "MudLine", "line_step", "pipe_loss",
           "run_line", "wall_factor", "wave_speed"]

#: Trikha's (1975) approximation of Zielke's weighting function, W(tau) = sum m_k exp(-n_k tau).
TRIKHA_M = np.array([40.0, 8.1, 1.0])
TRIKHA_N = np.array([8000.0, 200.0, 26.4])
#: The line's default time step (s), at most: the motors' bit acceleration rms (the most sensitive of the measures:
#: it weighs the ripple's harmonics by their frequency squared) converges in it to first order; at 1 ms against
#: 0.4 ms, 50 gpm, 3 klbf, 30 rpm: the three-module motor 5 % low, the report's design 10 % high, the six-module motor
#: 2 % low, the rotary pair (2 klbf) 4 % and the PDM 3 % high; at 0.6 ms within 3.5 %; the means and the pressure
#: ripples within 3 % at 1 ms. 1 ms keeps 60 s of drilling some 100 times faster than real time; a study that turns
#: on the bit's rms takes ``line_step`` 0.4-0.6 ms (:func:`pmcalc.dynamics.drill`).
LINE_STEP = 1e-3
#: The steady friction's table: |Q| from 0 to this (m^3/s, 790 gpm), in this many points (linear interpolation,
#: within 3e-6 of the laws at 50 gpm, 3e-4 at 5 gpm); beyond it the laws are evaluated directly.
TABLE_FLOW = 0.05
TABLE_POINTS = 4097
#: The smooth-pipe laws of :func:`pipe_loss`, the rows of :attr:`LineArrays.per_length` (each :class:`MudLine`'s
#: field of that name per metre), read by :func:`gradient` at these rows.
FRICTION_LAWS = ("laminar", "blasius", "mcadams")
LAW_LAMINAR, LAW_BLASIUS, LAW_MCADAMS = (FRICTION_LAWS.index(name) for name in ("laminar", "blasius", "mcadams"))
#: The columns of :func:`run_line`'s record: the time, the standpipe's pressure, the bottom's pressure and flow, the
#: volumes pumped and through the bottom, the volume stored by compression in the standpipe and the bore.
LINE_COLUMNS = ("time", "standpipe_pressure", "bottom_pressure", "bottom_flow", "pumped", "through", "stored")
LC_TIME, LC_STANDPIPE_PRESSURE, LC_BOTTOM_PRESSURE, LC_BOTTOM_FLOW = (
    LINE_COLUMNS.index(name) for name in ("time", "standpipe_pressure", "bottom_pressure", "bottom_flow"))
LC_PUMPED, LC_THROUGH, LC_STORED = (LINE_COLUMNS.index(name) for name in ("pumped", "through", "stored"))


class LineArrays(NamedTuple):
    """The compiled step's arrays of a line (:meth:`MudLine.arrays`), by name; numba takes the record as one
    argument (:func:`pmcalc.dynamics.kernel.run`) and reads its fields as the arrays themselves."""

    sec: np.ndarray  # per node (from the top, 0..N): the section of its downstream segment (the last for node N)
    bp: np.ndarray  # per node: the impedance of the segment above (Pa s/m^3)
    bm: np.ndarray  # per node: the impedance of the segment below
    dx: np.ndarray  # per section: its segment's length (m)
    table: np.ndarray  # per section: its steady friction gradient (Pa/m) at |Q| = j / inv_h
    inv_h: float  # the table's points per m^3/s
    per_length: np.ndarray  # the coefficients of FRICTION_LAWS' rows per metre, per section (beyond the table)
    cu: np.ndarray  # per section: the unsteady gradient's coefficient 16 mu / (D^2 A) (Pa/m per m^3/s)
    decay: np.ndarray  # per section and Trikha's term: e_k over a line step
    gain: np.ndarray  # per section and Trikha's term: g_k over a line step
    compress: np.ndarray  # per section: A / K_eff (the energy, the stored volume)
    inertance: np.ndarray  # per section: rho / A (the energy)
    c_s: float  # the standpipe's compliance (m^3/Pa)


@njit(cache=True)
def pipe_loss(q, laminar, blasius, mcadams):
    """The friction loss (Pa) of the flow q (m**3/s) down the string's sections: each the largest of the laminar
    (64 / Re: laminar[s] q), Blasius' (0.316 Re^-1/4: blasius[s] q^1.75) and McAdams' (0.184 Re^-1/5: mcadams[s]
    q^1.8) losses; the two smooth-pipe laws cross at Re = 3e4, so the larger is Blasius' below and McAdams' above."""
    a = abs(q)
    out = 0.0
    for s in range(laminar.size):
        out += max(laminar[s] * a, blasius[s] * a**1.75, mcadams[s] * a**1.8)
    return out if q >= 0 else -out


@njit(cache=True)
def _loss_table(grid, laminar, blasius, mcadams, lengths):
    """:func:`pipe_loss` per metre of each section on a grid of flows: the steady friction gradient's table."""
    out = np.zeros((laminar.size, grid.size))
    for s in range(laminar.size):
        for j in range(grid.size):
            out[s, j] = pipe_loss(grid[j], laminar[s:s + 1], blasius[s:s + 1], mcadams[s:s + 1]) / lengths[s]
    return out


def wall_factor(inner_diameter: float, outer_diameter: float, poisson: float) -> float:
    """c_1 of a thick-walled conduit anchored at its upper end (Wylie and Streeter 1993, sec. 2.6):
    (2 e / D)(1 + nu) + D (1 - nu / 2) / (D + e), e the wall's thickness; 1 - nu / 2 for a thin wall."""
    D = inner_diameter
    e = (outer_diameter - inner_diameter) / 2
    return 2 * e / D * (1 + poisson) + D * (1 - poisson / 2) / (D + e)


def wave_speed(bulk_modulus: float, density: float, inner_diameter: float, outer_diameter: float,
               young_modulus: float, poisson: float) -> float:
    """The pressure wave's speed in the mud in an elastic pipe (m/s): a = sqrt(K_eff / rho),
    1 / K_eff = 1 / K + c_1 D / (E e) (Korteweg's, with the thick wall's c_1 of :func:`wall_factor`)."""
    e = (outer_diameter - inner_diameter) / 2
    c1 = wall_factor(inner_diameter, outer_diameter, poisson)
    k_eff = 1 / (1 / bulk_modulus + c1 * inner_diameter / (young_modulus * e))
    return math.sqrt(k_eff / density)


def line_step(dt: float, lengths, speeds, target: float = LINE_STEP) -> tuple[int, float, float]:
    """The line's step and the string's: (k, dt_line, dt_string) with dt_line = k dt_string, dt_line at most
    ``target`` and fitting the shortest section (``lengths``, wave ``speeds``) to a whole number of segments exactly
    (the waves' phase over it is what the motor's ripple meets: a short section's rounding would shift it), and
    dt_string = dt_line / k at most ``dt``."""
    lengths = np.asarray(lengths, float)
    speeds = np.asarray(speeds, float)
    s = int(np.argmin(lengths / speeds))
    n = max(1, int(math.ceil(lengths[s] / (speeds[s] * target))))
    dt_line = lengths[s] / (speeds[s] * n)
    k = max(1, int(math.ceil(dt_line / dt * (1 - 1e-12))))
    return k, dt_line, dt_line / k


@dataclass(frozen=True)
class MudLine:
    """The bore's sections as a line (SI): per section its length, bore, wall, the mud's density, viscosity and bulk
    modulus, the wave speeds (exact and as fitted to whole segments), the segments; the standpipe's compliance;
    and the node arrays the compiled step takes (:meth:`arrays`)."""

    dt: float
    lengths: np.ndarray
    diameters: np.ndarray
    areas: np.ndarray
    exact_speeds: np.ndarray  # Korteweg's a of each section
    speeds: np.ndarray  # as fitted: length / (segments dt)
    segments: np.ndarray
    density: float
    viscosity: float
    bulk_modulus: float
    standpipe_compliance: float
    laminar: np.ndarray  # pipe_loss's coefficients per section
    blasius: np.ndarray
    mcadams: np.ndarray
    unsteady: bool = True

    @classmethod
    def build(cls, lengths, inner_diameters, outer_diameters, *, density, viscosity, bulk_modulus, young_modulus,
              poisson, surface_volume, laminar, blasius, mcadams, dt=LINE_STEP, unsteady=True) -> MudLine:
        """The line of sections from the top down, segments of Courant's number one at the step ``dt``."""
        L = np.asarray(lengths, float)
        D = np.asarray(inner_diameters, float)
        Do = np.asarray(outer_diameters, float)
        a = np.array([wave_speed(bulk_modulus, density, d, do, young_modulus, poisson) for d, do in zip(D, Do,
                                                                                                    strict=True)])
        n = np.maximum(1, np.round(L / (a * dt))).astype(np.int64)
        return cls(dt=float(dt), lengths=L, diameters=D, areas=math.pi / 4 * D**2, exact_speeds=a,
                   speeds=L / (n * dt), segments=n, density=float(density), viscosity=float(viscosity),
                   bulk_modulus=float(bulk_modulus), standpipe_compliance=float(surface_volume / bulk_modulus),
                   laminar=np.asarray(laminar, float), blasius=np.asarray(blasius, float),
                   mcadams=np.asarray(mcadams, float), unsteady=unsteady)

    @property
    def speed_adjustment(self) -> np.ndarray:
        """The fitted wave speeds over Korteweg's, less one, per section (the whole segments' rounding)."""
        return self.speeds / self.exact_speeds - 1

    @property
    def impedances(self) -> np.ndarray:
        """B = rho a / A of each section (Pa s/m^3): the pressure a flow change makes in a travelling wave."""
        return self.density * self.speeds / self.areas

    @property
    def effective_moduli(self) -> np.ndarray:
        """K_eff = rho a^2 of each section (Pa), with the fitted speeds."""
        return self.density * self.speeds**2

    @property
    def nodes(self) -> int:
        return int(self.segments.sum()) + 1

    @property
    def travel_time(self) -> float:
        """L / a summed over the sections (s): a wave's time from the motor to the standpipe."""
        return float(np.sum(self.segments) * self.dt)

    @property
    def compliance(self) -> float:
        """dV/dp of the whole column (m^3/Pa): the standpipe's and the bore's, sum A L / K_eff. The lumped column's
        compliance, the line's low-frequency limit."""
        return self.standpipe_compliance + float(np.sum(self.areas * self.lengths / self.effective_moduli))

    def steady_loss(self, q: float) -> float:
        """The steady friction loss of the flow q down the bore (Pa): :func:`pipe_loss` over the sections."""
        return float(pipe_loss(q, self.laminar, self.blasius, self.mcadams))

    def resonances(self, count: int = 5, closed: bool = True) -> np.ndarray:
        """The lowest ``count`` natural frequencies (Hz) of the lossless line with the standpipe's compliance at its
        top (the pumps a flow source) and its bottom closed (``closed``: the motor's flow held, a high impedance) or
        open (a held pressure): the roots of the transfer matrices' product of the sections,
        [p, Q]_top = prod [[cos kL, j B sin kL], [j sin kL / B, cos kL]] [p, Q]_bottom, k = omega / a, with
        Q_top = -j omega C_s p_top at the top. One section closed at the bottom: tan(omega L / a) =
        -omega C_s B, between the half-wave (C_s = 0, f = n a / 2L) and the quarter-wave (f = (2n - 1) a / 4L)."""
        B, a, L, C = self.impedances, self.speeds, self.lengths, self.standpipe_compliance

        def residual(f):
            w = 2 * math.pi * f
            # real form: p = P, Q = j q with P, q real
            P, q = (1.0, 0.0) if closed else (0.0, 1.0)
            for s in range(L.size - 1, -1, -1):
                c, sn = math.cos(w * L[s] / a[s]), math.sin(w * L[s] / a[s])
                P, q = c * P - B[s] * sn * q, sn * P / B[s] + c * q
            return q + w * C * P

        top = 4 * (count + 2) * float(np.max(a / (4 * L.sum())))
        grid = np.linspace(1e-6, 2 * top, 20000)
        r = np.array([residual(f) for f in grid])
        # P and q are sums of sines and cosines of f, bounded and continuous: every change of sign is a root
        roots = [brentq(residual, grid[i], grid[i + 1], xtol=1e-12) for i in np.flatnonzero(r[:-1] * r[1:] < 0)]
        return np.array(roots[:count])

    def arrays(self) -> LineArrays:
        """The compiled step's arrays (:class:`LineArrays`): per node (from the top, 0..N) the section of its downstream
        segment (the last for the bottom node), the impedance of the segment above (bp) and below (bm); per section its
        segment's length, its steady friction gradient's table (Pa/m at |Q| = j TABLE_FLOW / (TABLE_POINTS - 1)), the
        unsteady gradient's coefficient 16 mu / (D^2 A) (Pa/m per m^3/s), and Trikha's terms' decay e_k and gain g_k
        over a line step; and the area over the effective modulus and the segment's mass term rho / A (the energy)."""
        n_sec = self.lengths.size
        N = self.nodes - 1
        sec = np.zeros(N + 1, np.int64)
        i = 0
        for s in range(n_sec):
            sec[i:i + self.segments[s]] = s
            i += self.segments[s]
        sec[N] = n_sec - 1
        B = self.impedances
        bp = np.zeros(N + 1)
        bm = np.zeros(N + 1)
        bp[1:] = B[sec[:-1]]
        bm[:-1] = B[sec[:-1]]
        dx = self.speeds * self.dt
        table = _loss_table(np.linspace(0.0, TABLE_FLOW, TABLE_POINTS), self.laminar, self.blasius, self.mcadams,
                            self.lengths)
        nu = self.viscosity / self.density
        cu = 16 * self.viscosity / (self.diameters**2 * self.areas) * (1.0 if self.unsteady else 0.0)
        dtau = 4 * nu * self.dt / self.diameters**2
        x = np.outer(dtau, TRIKHA_N)
        decay = np.exp(-x)
        gain = TRIKHA_M * (1 - decay) / x  # exact for a flow changing linearly over the step
        per_length = np.stack([getattr(self, name) for name in FRICTION_LAWS]) / self.lengths
        return LineArrays(sec=sec, bp=bp, bm=bm, dx=dx, table=table, inv_h=(TABLE_POINTS - 1) / TABLE_FLOW,
                          per_length=per_length, cu=cu, decay=decay, gain=gain,
                          compress=self.areas / self.effective_moduli, inertance=self.density / self.areas,
                          c_s=self.standpipe_compliance)


@njit(cache=True, error_model="numpy")  # no zero-division checks in the loops
def gradient(q, s, table, inv_h, per_length):
    """The steady friction gradient (Pa/m) of section s at the flow q: :func:`pipe_loss` per metre, from its table."""
    a = abs(q)
    u = a * inv_h
    j = int(u)
    if j < table.shape[1] - 1:
        g = table[s, j] + (u - j) * (table[s, j + 1] - table[s, j])
    else:
        g = max(per_length[LAW_LAMINAR, s] * a, per_length[LAW_BLASIUS, s] * a**1.75,
                per_length[LAW_MCADAMS, s] * a**1.8)
    return g if q >= 0 else -g


@njit(cache=True, error_model="numpy")
def _drop(q, i, s, y, dx, table, inv_h, per_length, cu):
    """The friction drop (Pa) over a segment of section s at node i's flow and unsteady state:
    dx (J(Q) + 16 mu / (D^2 A) sum y_k)."""
    return dx[s] * (gradient(q, s, table, inv_h, per_length) + cu[s] * (y[0, i] + y[1, i] + y[2, i]))


@njit(cache=True, error_model="numpy")
def drops(q, y, sec, dx, table, inv_h, per_length, cu, fd, fu):
    """The friction drops of every node over its downstream segment into fd (the bottom node's over the segment above,
    of the same section), and over its upstream segment into fu (the same but at a joint, where the section above
    is another). Trikha's states y[k, i] take the node's downstream section."""
    N = q.size - 1
    for i in range(N + 1):
        fd[i] = _drop(q[i], i, sec[i], y, dx, table, inv_h, per_length, cu)
        fu[i] = fd[i]
    for i in range(1, N):
        if sec[i] != sec[i - 1]:
            fu[i] = _drop(q[i], i, sec[i - 1], y, dx, table, inv_h, per_length, cu)


@njit(cache=True)
def section_bounds(sec, n_sec):
    """The interior nodes (1 to N - 1) of each section, from ``sec`` (:meth:`MudLine.arrays`): section s's are
    bounds[s] to bounds[s + 1] (the last's up to N, the bottom node being the caller's)."""
    N = sec.size - 1
    bounds = np.empty(n_sec + 1, np.int64)
    lo = 1
    for s in range(n_sec):
        bounds[s] = lo
        while lo < N and sec[lo] == s:
            lo += 1
    bounds[n_sec] = lo
    return bounds


@njit(cache=True, error_model="numpy")
def advance(p, q, y, fd, fu, sec, bounds, bp, bm, dx, table, inv_h, per_length, cu, decay, gain, c_s, pump_old,
            pump_new, dt, p_new, q_new, fd_new, fu_new):
    """One line step of the interior nodes and the top (the standpipe) from (p, q) and the drops fd, fu (of
    :func:`drops`) at the old time into (p_new, q_new), with their unsteady states y (in place) and drops (fd_new,
    fu_new); the bottom node is
    :func:`finish`'s, after the caller's end (the motor, a set flow or pressure) on :func:`bottom_invariant`.
    ``bounds`` are the sections' interior nodes (:func:`section_bounds`, found once for a run: the line's step is
    the run's inner loop, and a scan of the nodes for them each step cost as much as a pass of the scheme).

    Along C+ from node i - 1 and C- from node i + 1 (B the segments' impedances, F their friction drops at the feet):
    p_i' = C_P - B_up Q_i', p_i' = C_M + B_down Q_i', C_P = p_(i-1) + B_up Q_(i-1) - F, C_M = p_(i+1) - B_down
    Q_(i+1) + F; at a joint the two impedances differ and the flow is continuous."""
    N = p.size - 1
    # the characteristics (the stencil), then each section's unsteady states and drops (pointwise, its constants
    # fixed: the loops the compiler keeps simple)
    for i in range(1, N):
        cp = p[i - 1] + bp[i] * q[i - 1] - fd[i - 1]
        cm = p[i + 1] - bm[i] * q[i + 1] + fu[i + 1]
        qn = (cp - cm) / (bp[i] + bm[i])
        q_new[i] = qn
        p_new[i] = cp - bp[i] * qn
    top = table.shape[1] - 1.000001
    for s in range(dx.size):
        lo, hi = bounds[s], bounds[s + 1]
        _unsteady(q[lo:hi], q_new[lo:hi], y[0, lo:hi], y[1, lo:hi], y[2, lo:hi], decay[s, 0], decay[s, 1],
                  decay[s, 2], gain[s, 0], gain[s, 1], gain[s, 2], cu[s] * dx[s], fd_new[lo:hi])
        if _steady(q_new[lo:hi], dx[s], table[s], inv_h, top, fd_new[lo:hi], fu_new[lo:hi]):
            for i in range(lo, hi):  # beyond the table (rare: 790 gpm), the laws themselves
                if abs(q_new[i]) * inv_h > top:
                    fd_new[i] = _drop(q_new[i], i, s, y, dx, table, inv_h, per_length, cu)
                    fu_new[i] = fd_new[i]
        if s > 0 and lo < N:  # the joint's drop over the section above
            fu_new[lo] = _drop(q_new[lo], lo, s - 1, y, dx, table, inv_h, per_length, cu)
    # the standpipe: C_s (p' - p) / dt = (Q_p + Q_p') / 2 - (Q_0 + Q_0') / 2, with Q_0' = (p' - C_M) / B
    cm = p[1] - bm[0] * q[1] + fu[1]
    b = bm[0]
    p_new[0] = (c_s / dt * p[0] + 0.5 * (pump_old + pump_new) - 0.5 * q[0] + 0.5 * cm / b) / (c_s / dt + 0.5 / b)
    q_new[0] = (p_new[0] - cm) / b
    _node_update(0, y, q, q_new, sec, decay, gain)
    fd_new[0] = _drop(q_new[0], 0, sec[0], y, dx, table, inv_h, per_length, cu)
    fu_new[0] = fd_new[0]


@njit(cache=True, error_model="numpy", fastmath=True)
def _unsteady(q, q_new, y0, y1, y2, e0, e1, e2, g0, g1, g2, c, fd_new):
    """Trikha's states y_k' = e_k y_k + g_k (Q' - Q) of one section's nodes (slices: a loop from 0 the compiler can
    vectorise) and their unsteady drops c sum y_k' into fd_new."""
    for i in range(q.size):
        dq = q_new[i] - q[i]
        a = e0 * y0[i] + g0 * dq
        b = e1 * y1[i] + g1 * dq
        e = e2 * y2[i] + g2 * dq
        y0[i] = a
        y1[i] = b
        y2[i] = e
        fd_new[i] = c * (a + b + e)


@njit(cache=True, error_model="numpy", fastmath=True)
def _steady(q_new, d, row, inv_h, top, fd_new, fu_new):
    """The steady drops d J(Q') of one section's nodes (slices) from its table's row, added to fd_new, into fu_new
    too; True if any node's flow is beyond the table (those the caller's: flagged here, in the same pass, so that
    the caller passes over the nodes again only then).

    In three passes, fu_new holding the table's coordinate u = |Q'| / h, then J: the table's look-up (a load at a
    computed index, which the compiler does not vectorise on this machine) is a short scalar pass of its own, and
    the coordinate's and the drop's arithmetic vectorised around it; the index unsigned (u >= 0), without the
    negative index's wrap-around. The same operations on the same values as one pass."""
    n = q_new.size
    beyond = False
    for i in range(n):
        v = abs(q_new[i]) * inv_h
        beyond |= v > top
        fu_new[i] = min(v, top)
    for i in range(n):
        u = fu_new[i]
        j = np.uint64(u)
        fu_new[i] = row[j] + (u - j) * (row[j + np.uint64(1)] - row[j])
    for i in range(n):
        f = fd_new[i] + d * math.copysign(fu_new[i], q_new[i])
        fd_new[i] = f
        fu_new[i] = f
    return beyond


@njit(cache=True, error_model="numpy")
def _node_update(i, y, q, q_new, sec, decay, gain):
    s = sec[i]
    dq = q_new[i] - q[i]
    for k in range(3):
        y[k, i] = decay[s, k] * y[k, i] + gain[s, k] * dq


@njit(cache=True, error_model="numpy")
def finish(p_bottom, q_bottom, p_new, q_new, q, y, fd_new, fu_new, sec, dx, table, inv_h, per_length, cu, decay,
           gain):
    """The bottom node's new pressure and flow (the caller's end), its unsteady state and drop."""
    N = q.size - 1
    p_new[N] = p_bottom
    q_new[N] = q_bottom
    _node_update(N, y, q, q_new, sec, decay, gain)
    fd_new[N] = _drop(q_bottom, N, sec[N], y, dx, table, inv_h, per_length, cu)
    fu_new[N] = fd_new[N]


@njit(cache=True, error_model="numpy")
def bottom_invariant(p, q, fd, bp, theta):
    """The C+ characteristic arriving at the bottom node a fraction theta of a line step after the line's latest
    time: C_P with p_N = C_P - B Q_N, its foot interpolated along the last segment (space-line interpolation)."""
    N = p.size - 1
    pr = p[N] + theta * (p[N - 1] - p[N])
    qr = q[N] + theta * (q[N - 1] - q[N])
    drop = theta * ((1 - theta) * fd[N] + theta * fd[N - 1])
    return pr + bp[N] * qr - drop


@njit(cache=True, error_model="numpy", fastmath=True)  # a diagnostic sum: reassociated, vectorised
def line_energy(p, q, sec, dx, compress, inertance, c_s):
    """The mud's energy (J): sum over the nodes (half a segment at the ends) of dx (A p^2 / (2 K_eff) +
    rho Q^2 / (2 A)), and the standpipe's C_s p_0^2 / 2."""
    N = p.size - 1
    e = 0.5 * c_s * p[0] ** 2
    lo = 0
    for s in range(dx.size):
        hi = lo
        while hi <= N and sec[hi] == s:
            hi += 1
        pp = 0.0
        qq = 0.0
        ps = p[lo:hi]
        qs = q[lo:hi]
        for i in range(ps.size):
            pp += ps[i] * ps[i]
            qq += qs[i] * qs[i]
        e += 0.5 * dx[s] * (compress[s] * pp + inertance[s] * qq)
        lo = hi
    s0, sn = sec[0], sec[N]
    e -= 0.25 * (dx[s0] * (compress[s0] * p[0] ** 2 + inertance[s0] * q[0] ** 2)
                 + dx[sn] * (compress[sn] * p[N] ** 2 + inertance[sn] * q[N] ** 2))
    return e


@njit(cache=True, error_model="numpy")
def line_storage(p, sec, dx, compress):
    """The volume (m^3) the bore's mud is compressed by, sum over the nodes of dx A p / K_eff (trapezoid)."""
    N = p.size - 1
    v = 0.0
    for i in range(N + 1):
        w = 0.5 if i == 0 or i == N else 1.0
        v += w * dx[sec[i]] * compress[sec[i]] * p[i]
    return v


@njit(cache=True)
def schedule(times, values, t):
    """A schedule's value at ``t``: piecewise linear in time, constant beyond its ends (the pumps', the drill's
    weights and speeds)."""
    if t <= times[0]:
        return values[0]
    n = times.size
    if t >= times[n - 1]:
        return values[n - 1]
    lo, hi = 0, n - 1
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if times[mid] <= t:
            lo = mid
        else:
            hi = mid
    return values[lo] + (t - times[lo]) / (times[lo + 1] - times[lo]) * (values[lo + 1] - values[lo])


@njit(cache=True)
def _run_line(steps, dt, pump_times, pump_values, bottom_flow, bottom_times, bottom_values, sec, bp, bm, dx, table,
              inv_h, per_length, cu, decay, gain, compress, c_s, p, q, y):
    N = p.size - 1
    out = np.zeros((steps + 1, len(LINE_COLUMNS)))
    p_new = p.copy()
    q_new = q.copy()
    fd = np.zeros(N + 1)
    fd_new = np.zeros(N + 1)
    fu = np.zeros(N + 1)
    fu_new = np.zeros(N + 1)
    drops(q, y, sec, dx, table, inv_h, per_length, cu, fd, fu)
    bounds = section_bounds(sec, dx.size)
    pumped = 0.0
    through = 0.0
    for n in range(steps + 1):
        t = n * dt
        out[n, LC_TIME] = t
        out[n, LC_STANDPIPE_PRESSURE] = p[0]
        out[n, LC_BOTTOM_PRESSURE] = p[N]
        out[n, LC_BOTTOM_FLOW] = q[N]
        out[n, LC_PUMPED] = pumped
        out[n, LC_THROUGH] = through
        out[n, LC_STORED] = line_storage(p, sec, dx, compress) + c_s * p[0]
        if n == steps:
            break
        qp0 = schedule(pump_times, pump_values, t)
        qp1 = schedule(pump_times, pump_values, t + dt)
        advance(p, q, y, fd, fu, sec, bounds, bp, bm, dx, table, inv_h, per_length, cu, decay, gain, c_s, qp0, qp1, dt,
                p_new, q_new, fd_new, fu_new)
        cp = bottom_invariant(p, q, fd, bp, 1.0)
        b = schedule(bottom_times, bottom_values, t + dt)
        if bottom_flow:
            qb, pb = b, cp - bp[N] * b
        else:
            pb, qb = b, (cp - b) / bp[N]
        finish(pb, qb, p_new, q_new, q, y, fd_new, fu_new, sec, dx, table, inv_h, per_length, cu, decay, gain)
        pumped += 0.5 * (qp0 + qp1) * dt
        through += 0.5 * (q[N] + q_new[N]) * dt
        p, p_new = p_new, p
        q, q_new = q_new, q
        fd, fd_new = fd_new, fd
        fu, fu_new = fu_new, fu
    return out, p, q


def run_line(line: MudLine, duration: float, pump, bottom, *, bottom_is_flow: bool = True, start=None):
    """The line alone for ``duration`` seconds: the pumps' flow ``pump`` = (times, m^3/s) into the standpipe, at the
    bottom a flow (``bottom_is_flow``) or a pressure schedule ``bottom`` = (times, values); from ``start`` = (p, q)
    node arrays (default at rest). Returns the record (:data:`LINE_COLUMNS`: time, standpipe pressure, bottom
    pressure, bottom flow, volume pumped, volume through the bottom, volume stored by compression in the standpipe
    and the bore) at every line step and the final (p, q, y)."""
    a = line.arrays()
    N = line.nodes - 1
    p = np.zeros(N + 1) if start is None else np.array(start[0], float)
    q = np.zeros(N + 1) if start is None else np.array(start[1], float)
    y = np.zeros((3, N + 1))
    steps = int(round(duration / line.dt))
    out, p, q = _run_line(steps, line.dt, np.asarray(pump[0], float), np.asarray(pump[1], float), bottom_is_flow,
                          np.asarray(bottom[0], float), np.asarray(bottom[1], float), a.sec, a.bp, a.bm, a.dx,
                          a.table, a.inv_h, a.per_length, a.cu, a.decay, a.gain, a.compress, a.c_s, p, q, y)
    return out, (p, q, y)


def steady_profile(line: MudLine, flow: float, bottom_pressure: float):
    """The discrete steady state of a flow down the line to a bottom pressure: (p, q) node arrays, each node's
    pressure the one below plus the segment's friction drop (the scheme's own steady state)."""
    a = line.arrays()
    N = line.nodes - 1
    q = np.full(N + 1, float(flow))
    p = np.zeros(N + 1)
    p[N] = bottom_pressure
    for i in range(N - 1, -1, -1):
        p[i] = p[i + 1] + a.dx[a.sec[i]] * gradient(flow, a.sec[i], a.table, a.inv_h, a.per_length)
    return p, q
