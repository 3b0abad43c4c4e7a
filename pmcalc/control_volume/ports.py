"""The rotary valves' ports: one timing object for the open areas, in arrays and for one angle.

Rotary valves keyed to the rotor connect chamber A to the supply and B to the exhaust on the rise, and the
other way round on the return. Each port's open area is a smooth function of the rotor angle: shut outside
its window, opening over the ramp theta_r after the window's start and closing over it before its end by
the C1 smoothstep x^2 (3 - 2x), so that a port opening where another closes does not leak between them
(zero lap means zero overlap). The switches are at the dwells less the advance theta_a; with overlap
theta_o each port opens half the lap before the switch and closes half the lap after it (negative:
underlap, both shut around the switch).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class PortTiming:
    """The valve timing of a module of ``harmonics`` rises per revolution (all angles in rad, area in m**2)."""

    harmonics: int
    area: float  # A_max
    ramp: float  # theta_r
    advance: float  # theta_a
    overlap: float  # theta_o

    @property
    def period(self) -> float:
        """One rise-return period, 2 beta (rad)."""
        return 2 * math.pi / self.harmonics

    def windows(self) -> tuple[tuple[float, float], tuple[float, float]]:
        """(start, end) of the rise window (supply to A, B to exhaust) and of the return window."""
        beta, adv, half = self.period / 2, self.advance, self.overlap / 2
        return (-adv - half, beta - adv + half), (beta - adv - half, self.period - adv + half)

    def window_ramp(self, start: float, end: float) -> float:
        """The ramp of a window [start, end]: theta_r, at most half the window."""
        return min(self.ramp, 0.5 * (end - start))

    def opening(self, phi, start: float, end: float) -> np.ndarray:
        """A port's opening (0..1) on [start, end] of the periodic angle ``phi`` (arrays): the compiled solver's
        own window, :func:`.compiled.opening`, at each angle."""
        from .compiled import openings

        phi = np.asarray(phi, dtype=float)
        out = openings(np.ascontiguousarray(phi.ravel()), start, end, self.window_ramp(start, end), self.period)
        return out.reshape(phi.shape)

    def areas(self, th):
        """Open areas (m**2) of the ports supply-A, exhaust-A, supply-B, exhaust-B at rotor angles ``th``."""
        phi = np.mod(np.asarray(th, dtype=float), self.period)
        (r0, r1), (t0, t1) = self.windows()
        rise = self.area * self.opening(phi, r0, r1)
        ret = self.area * self.opening(phi, t0, t1)
        return rise, ret, ret, rise

    def scalar(self):
        """``f(th) -> (rise area, return area)`` for one angle (the Python right-hand side calls it per step):
        the compiled solver's window, :func:`.compiled.opening`."""
        from .compiled import opening  # the compiled solver's own window, one definition for both paths

        period, area = self.period, self.area
        (r0, r1), (t0, t1) = self.windows()
        rr, tr = self.window_ramp(r0, r1), self.window_ramp(t0, t1)

        def areas(th):
            phi = th % period
            return area * opening(phi, r0, r1, rr, period), area * opening(phi, t0, t1, tr, period)

        return areas

    def edges(self) -> np.ndarray:
        """The valve edges and the dwells in one period (rad): the quadrature's breakpoints."""
        period = self.period
        beta = period / 2
        pts = [0.0, beta, period]
        for centre in (0.0, beta):
            for edge in (-self.advance - self.overlap / 2, -self.advance + self.overlap / 2):
                for shift in (0.0, self.ramp, -self.ramp):
                    pts.append(np.mod(centre + edge + shift, period))
        return np.unique(np.clip(pts, 0.0, period))
