"""The model of a positive displacement motor (the paper's yardstick, sec. 2 and Fig. 3), in sympy.

Stated: the torque of the displacement with a mechanical efficiency, linear (laminar)
slip, the speed of the flow that does not slip, and the hydraulic power. Derived: the
output power (eq. 4 with the torque and speed substituted) and the overall efficiency.
"""

from __future__ import annotations

from functools import cache

import sympy as sp

from ..core.symbols import sym
from .registry import get


@cache
def relations() -> dict[str, sp.Eq]:
    """The PDM relations by name: torque, slip, speed, output power, hydraulic power, efficiency."""
    T, dp, D, eta_m, C_s = sym("T"), sym("Delta_p_m"), sym("D_m"), sym("eta_m"), sym("C_s")
    Q, Q_s, N_m, P_m, P_h, eta = sym("Q"), sym("Q_s"), sym("N_m"), sym("P_m"), sym("P_h"), sym("eta")
    torque = sp.Eq(T, eta_m * D * dp / (2 * sp.pi))
    slip = sp.Eq(Q_s, C_s * dp)
    speed = sp.Eq(N_m, (Q - slip.rhs) / D)
    power = get(4).coherent  # P_m = 2 pi T N_m
    hydraulic = sp.Eq(P_h, Q * dp)
    output = sp.Eq(P_m, power.rhs.subs({T: torque.rhs, N_m: speed.rhs}))
    efficiency = sp.Eq(eta, sp.simplify(output.rhs / hydraulic.rhs))
    return {"torque": torque, "slip": slip, "speed": speed, "output power": output,
            "hydraulic power": hydraulic, "efficiency": efficiency}
