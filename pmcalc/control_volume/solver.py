"""The periodic solve: an implicit, error-controlled integrator and the search for the periodic state.

The integrator is scipy's Radau IIA (order 5, dense output) with its 2 x 2 Newton systems solved on the
explicit inverse (:class:`SmallRadau`). The periodic steady state is reached half-period by half-period:
the return stroke mirrors the rise (cam law, valves, gaps and fluid are symmetric), so chamber A on the
return is chamber B on the rise, and the state after half a period with its chambers swapped is the next
start; periodic when it equals the current start to ``periodic_tol`` of the differential pressure.
"""

from __future__ import annotations

import math

import numpy as np
from scipy.integrate import Radau, solve_ivp
from scipy.linalg import lu_factor, lu_solve
from scipy.sparse import issparse

from ..core.units import sigfig


class SolverError(RuntimeError):
    """The integration failed or did not reach a periodic steady state."""


class SmallRadau(Radau):
    """scipy's Radau IIA (order 5, error-controlled, dense output) for a system of two states, its linear
    algebra done on the explicit 2 x 2 inverse instead of scipy.linalg's LU.

    The method, its error control and its step-size rule are scipy's; only how the real and the complex
    2 x 2 Newton systems of each step are solved changes (the explicit inverse: the same solutions to
    rounding). For a system this small the LU helpers' per-call checks cost more than the algebra. A
    singular (or non-finite) iteration matrix falls back to the LU.
    """

    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        if self.n != 2 or issparse(self.J):
            return

        def lu(A):
            self.nlu += 1
            a, b, c, d = A[0, 0], A[0, 1], A[1, 0], A[1, 1]
            det = a * d - b * c
            if det == 0 or not np.isfinite(det):
                return None, lu_factor(A)
            return np.array([[d, -b], [-c, a]]) / det, None

        def solve_lu(LU, rhs):
            inverse, factors = LU
            return inverse.dot(rhs) if factors is None else lu_solve(factors, rhs)

        self.lu, self.solve_lu = lu, solve_lu


#: The fraction of a half-period integrated from the quasi-steady pressures to find a cold start.
COLD_START_TAIL = 0.25

#: The integrator of the periodic solve (an ``OdeSolver`` class for ``solve_ivp``); the benchmark swaps in
#: scipy's ``Radau`` to measure what SmallRadau gains.
INTEGRATOR = SmallRadau


class FullPeriod:
    """The periodic solution over a whole period from its first half: on the return the chambers swap."""

    def __init__(self, half, beta):
        self.half, self.beta = half, beta
        ts = np.asarray(getattr(half, "ts", ()), dtype=float)
        #: The integrator's step boundaries over the whole period (the quadrature's breakpoints).
        self.steps = np.concatenate([ts, ts + beta]) if ts.size else None

    def sol(self, th):
        th = np.asarray(th, dtype=float)
        first = th < self.beta
        a = self.half(np.where(first, th, th - self.beta))
        return np.where(first, a, a[::-1])


def periodic(integrate, beta: float, dp: float, cold_start, periodic_tol: float, max_periods: int, y0=None,
             upper: float = math.inf):
    """Integrate half-periods of length ``beta`` until the swapped end state equals the start.

    ``integrate(t0, t1, y, dense)`` integrates the chamber pressures from ``y`` and returns (success, end state,
    the dense solution over [t0, t1] when ``dense``, a message): :func:`scipy_integrator` or
    :func:`compiled_integrator`. ``cold_start(theta)`` gives the quasi-steady chamber pressures at angle theta,
    from which the last ``COLD_START_TAIL`` of a half-period is integrated to find the start (the open ports
    wipe out the chambers' memory within a few degrees, so this lands on the periodic state to the tolerance);
    ``y0`` is a warm start instead. Returns (solution over a period, periods taken, last cycle-to-cycle change).
    """
    if y0 is not None:
        y = np.clip(np.asarray(y0, dtype=float), 1.0, upper)
    else:
        th0 = (1 - COLD_START_TAIL) * beta
        ok, end, _, _ = integrate(th0, beta, np.asarray(cold_start(th0), dtype=float), False)
        y = end[::-1].copy() if ok else np.asarray(cold_start(0.0), dtype=float)
    change = math.inf
    for k in range(1, 2 * max_periods + 1):
        ok, end, half, message = integrate(0.0, beta, y, True)
        if not ok:
            raise SolverError(f"the chamber pressures could not be integrated ({message}); check port_area, "
                              "dead_volume and the pressures")
        end = end[::-1].copy()  # swapped: the start of the next half-period
        change = float(np.max(np.abs(end - y)) / dp)
        y = end
        if change < periodic_tol:
            return FullPeriod(half, beta), (k + 1) // 2, change
    raise SolverError(f"no periodic steady state after {max_periods} periods: the chamber pressures still "
                      f"changed by {sigfig(change, 3)} of the differential pressure over the last half "
                      f"(tolerance {periodic_tol}); check port_area, valve timing and rtol")


def scipy_integrator(rhs, jac, rtol: float, atol: float):
    """The integrate step of :func:`periodic` through ``solve_ivp`` with ``INTEGRATOR`` (Python right-hand side)."""

    def integrate(t0, t1, y, dense):
        sol = solve_ivp(rhs, (t0, t1), y, method=INTEGRATOR, jac=jac, rtol=rtol, atol=atol, dense_output=dense)
        return sol.success, sol.y[:, -1], (sol.sol if dense else None), sol.message

    return integrate


def compiled_integrator(p, tabs, rtol: float, atol: float, max_steps: int = 20000):
    """The integrate step of :func:`periodic` through the compiled Radau IIA (:func:`.compiled.integrate`, the
    motor's right-hand side in :func:`pmcalc.numerics.radau.radau_iia`)."""
    from ..numerics.dense import Dense
    from . import compiled

    radau = compiled.integrator()

    def integrate(t0, t1, y, dense):
        ok, n, ts, ys, Qs, _ = radau(t0, t1, y, rtol, atol, p, tabs, max_steps)
        half = Dense(ts[:n + 1].copy(), ys[:n + 1].copy(), Qs[:n].copy()) if dense and ok else None
        message = "" if ok else (f"the step size fell below its limit or {max_steps} steps did not reach the "
                                 "half-period")
        return ok, ys[n].copy(), half, message

    return integrate
