"""Leakage through the piston's clearance and the rotor's gland, laminar to turbulent.

The law is :mod:`pmcalc.equations.gap_flow`: the energy balance with entrance and exit losses and
Churchill's friction factor at the laminar-equivalent Reynolds number, in its dimensionless form
X_g = Re^2 (K_g + f_D L/D_h). The pressure difference fixes X_g = 2 rho D_h^2 dp / mu^2; the Reynolds
number that satisfies it is tabulated once per gap shape (L/D_h, K_g, eccentricity; the fluid only scales
X_g and the flow) on a uniform grid of ln X_g, with the exact slope d ln Re / d ln X_g from sympy, and read
back by cubic Hermite interpolation (error below 1e-8 here). Below Re = 500 the friction is exactly laminar
(Churchill's turbulent term is under 1e-10 of it), and the balance K_g Re^2 + (f_D Re)_lam (L/D_h) Re = X_g
is solved in closed form, so the laminar limit is exact. The flow is Q_l = W_g mu Re / (2 rho), signed
with the pressure difference; ``law="laminar"`` keeps only the laminar friction (no entrance loss), for
comparison with the textbook annulus.

A drilling mud (a Bingham plastic of plastic viscosity mu_p and yield stress tau_y) flows through a narrow gap
only where the wall shear exceeds the yield stress, dp > a = 2 tau_y L / c_r, and then with a plug in the middle
of the gap: Buckingham and Reiner's laminar slot flow Q = g dp (1 - 3/2 a/dp + 1/2 (a/dp)^3), g the Newtonian
laminar conductance at mu_p (Bird, Stewart and Lightfoot, *Transport Phenomena*, problem 2B.7; Bourgoyne et al.,
*Applied Drilling Engineering*, 1986, sec. 4.4, the slot approximation of a narrow annulus). It holds while
the gap's Reynolds number stays below Hanks' (1963) critical one at its Hedstrom number
(:func:`pmcalc.fluid.hanks_critical_reynolds`, :meth:`Gap.bingham_critical_reynolds`; Hanks' criterion is for
pipes, applied here on the gap's hydraulic diameter, an approximation): the report computes both at every
operating point. The entrance and exit loss of the ``"regimes"`` law is kept, dp = y + K_g rho u^2 / 2 with the
friction's share y through the plug flow (solved by Newton's method in the compiled kernel), so that the mud at a
vanishing yield stress is the Newtonian fluid of the same law in its laminar range; the eccentricity's Newtonian
factor (1 + 3/2 e^2) is kept as an approximation (assumed).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cache

import numpy as np
import sympy as sp

from ..core.symbols import sym
from ..equations import gap_flow as gf

#: The transition of the narrow annulus on the laminar-equivalent Reynolds number Re*: laminar below the first,
#: turbulent above the second (the band of Churchill's blend between its laminar and turbulent branches).
TRANSITION = (2000.0, 4000.0)

#: Below this Reynolds number the friction is laminar to 1e-10 and the gap law is solved in closed form.
RE_LAMINAR = 500.0
RE_TABLE_TOP = 2e6
_NODES = 1024


@cache
def _law_functions():
    """G(Re) = Re^2 (K_g + f_D L/D_h) and dG/dRe, lambdified from the sympy gap law (numpy)."""
    Re, K, ratio, e = sym("Re_g"), sym("K_g"), sp.Symbol("r", positive=True), sym("e_g")
    G = gf.dimensionless().rhs.subs(sym("f_D"), gf.friction_factor().rhs).subs(sym("L_l"), ratio * sym("D_h"))
    args = [Re, K, ratio, e]
    return sp.lambdify(args, G, "numpy"), sp.lambdify(args, sp.diff(G, Re), "numpy"), sp.lambdify(
        [e], gf.laminar_product(), "math")


@cache
def table(ratio: float, K: float, eps: float):
    """ln X_g nodes (uniform), ln Re and d ln Re / d ln X_g at them, for one gap shape (cached)."""
    G, dG, _ = _law_functions()
    re = np.geomspace(RE_LAMINAR, RE_TABLE_TOP, 40000)
    lx = np.log(G(re, K, ratio, eps))
    if np.any(np.diff(lx) <= 0):
        raise RuntimeError("gap law: X_g(Re) is not increasing")
    u = np.linspace(lx[0], lx[-1], _NODES)
    r = np.exp(np.interp(u, lx, np.log(re)))
    for _ in range(4):  # Newton on G(Re) = X
        r = r - (G(r, K, ratio, eps) - np.exp(u)) / dG(r, K, ratio, eps)
    slope = G(r, K, ratio, eps) / (r * dG(r, K, ratio, eps))
    return u, np.log(r), slope


@dataclass(frozen=True)
class Gap:
    """An annular gap: width W_g (mean circumference, m), clearance c_r (m), length L (m), eccentricity, and the
    law (``"regimes"``: laminar to turbulent with entrance and exit losses; ``"laminar"``: the textbook annulus)."""

    width: float
    clearance: float
    length: float
    eccentricity: float = 0.0
    law: str = "regimes"

    def __post_init__(self):
        if self.law not in ("regimes", "laminar"):
            raise ValueError(f"gap law = {self.law!r} is not one of 'regimes' (the design) and 'laminar'")

    @property
    def hydraulic_diameter(self) -> float:
        return 2 * self.clearance

    @property
    def loss_coefficient(self) -> float:
        return gf.K_ENTRANCE_EXIT if self.law == "regimes" else 0.0

    def constants(self, rho: float, mu: float):
        Dh = self.hydraulic_diameter
        ratio = self.length / Dh
        lam = _law_functions()[2](self.eccentricity) * ratio  # (f Re)_lam L / D_h
        return 2 * rho * Dh**2 / mu**2, self.width * mu / (2 * rho), lam, ratio

    def packed(self, rho: float, mu: float, tau_y: float = 0.0):
        """(constants, ln Re table, its slopes) of the compiled gap flow (:func:`.compiled.gap`): the constants
        packed by name (:data:`.compiled.GAP_FIELDS`: kx, kq, lam, K, u0, h, x_low, mode; for a yield stress
        ``tau_y`` > 0: the Bingham slot's conductance and yield pressure difference first)."""
        from .compiled import GAP_BINGHAM, GAP_LAMINAR, GAP_SHUT, GAP_TABLE, pack_gap

        def block(kx, kq, lam, K, mode, u0=0.0, h=1.0, xlow=0.0):
            return pack_gap(dict(kx=kx, kq=kq, lam=lam, K=K, u0=u0, h=h, xlow=xlow, mode=mode))

        if self.clearance == 0:
            return block(1.0, 0.0, 1.0, 0.0, GAP_SHUT), np.zeros(2), np.zeros(2)
        kx, kq, lam, ratio = self.constants(rho, mu)
        K = self.loss_coefficient
        if tau_y < 0:
            raise ValueError(f"yield stress tau_y = {tau_y!r} Pa is outside the valid range [0, inf)")
        if tau_y > 0:
            empty = np.zeros(2)
            threshold = 2 * tau_y * self.length / self.clearance
            loss = K * rho / (2 * (self.width * self.clearance) ** 2)  # K_g rho u^2 / 2 with u = Q / (W_g c_r)
            # the Bingham slot's conductance g, yield pressure difference a and loss in the kx, kq, lam slots
            # (compiled.GAP_G, GAP_A, GAP_LOSS)
            return block(kq * kx / lam, threshold, loss, 0.0, GAP_BINGHAM), empty, empty
        if self.law == "laminar":
            empty = np.zeros(2)
            return block(kx, kq, lam, K, GAP_LAMINAR), empty, empty
        u, lr, sl = table(ratio, K, self.eccentricity)
        return block(kx, kq, lam, K, GAP_TABLE, u0=u[0], h=u[1] - u[0], xlow=math.exp(u[0])), lr, sl

    def flow_si(self, dp, rho: float, mu: float, tau_y: float = 0.0):
        """Q_l (m**3/s) from the higher pressure, at pressure differences ``dp`` (Pa; arrays): the compiled
        solver's own :func:`.compiled.gap` at each (``tau_y``: a Bingham plastic's yield stress, Pa)."""
        from .compiled import gap_flows

        dp = np.asarray(dp, dtype=float)
        if self.clearance == 0:
            return np.zeros_like(dp)
        p, lr, sl = self.packed(rho, mu, tau_y)
        return gap_flows(p, lr, sl, np.ascontiguousarray(dp.ravel())).reshape(dp.shape)

    def reynolds_si(self, dp, rho: float, mu: float, tau_y: float = 0.0):
        """|Re| of the pressure flow at pressure differences ``dp`` (Pa; arrays): |Q_l| 2 rho / (W_g mu) (mu the
        plastic viscosity of a Bingham plastic: its Reynolds number)."""
        if self.clearance == 0:
            return np.zeros_like(np.asarray(dp, dtype=float))
        return np.abs(self.flow_si(dp, rho, mu, tau_y)) / self.constants(rho, mu)[1]

    def bingham_critical_reynolds(self, rho: float, mu: float, tau_y: float) -> float:
        """Hanks' (1963) critical Reynolds number of a Bingham plastic in this gap, at its Hedstrom number
        rho tau_y D_h^2 / mu_p^2 (:func:`pmcalc.fluid.hanks_critical_reynolds`; 2100 for a Newtonian fluid)."""
        from ..fluid import hanks_critical_reynolds, hedstrom_number_si

        return float(hanks_critical_reynolds(hedstrom_number_si(rho, tau_y, mu, self.hydraulic_diameter)))

    def scalar(self, rho: float, mu: float, tau_y: float = 0.0):
        """``f(dp) -> (Q_l, dQ_l/d dp)`` for one pressure difference (the Python right-hand side's inner loop):
        the compiled solver's :func:`.compiled.gap` on this gap's constants."""
        from .compiled import gap

        if self.clearance == 0:
            return lambda dp: (0.0, 0.0)
        p, lr, sl = self.packed(rho, mu, tau_y)
        return lambda dp: gap(p, 0, lr, sl, dp)

    def transition_reynolds(self) -> tuple[float, float]:
        """The gap's own Reynolds numbers (on D_h) at the ends of the transition band :data:`TRANSITION` of Re*."""
        per = float(self.laminar_equivalent(1.0))
        return TRANSITION[0] / per, TRANSITION[1] / per

    def laminar_equivalent(self, re):
        """Re* = 64 Re / (f_D Re)_lam, the Reynolds number the friction law reads (Jones 1976)."""
        return 64 * np.asarray(re, dtype=float) / _law_functions()[2](self.eccentricity)


def regime(re_star: float) -> str:
    """The flow regime at a laminar-equivalent Reynolds number (:data:`TRANSITION`)."""
    return "laminar" if re_star < TRANSITION[0] else ("turbulent" if re_star > TRANSITION[1] else "transitional")
