"""Benchmark of the axial-module numerics, as ratios to a plain numpy baseline in this process.

    .venv/bin/python benchmarks/bench_axial.py

Measures (median of repeated runs): the module torque on a revolution grid in SI
floats (eqs. 9, 11, 15 lambdified) against the same harmonic formulas typed in
numpy; the public ``AxialModule.torque`` with its unit conversion; one mean torque
by quadrature; and one update of the cam explorer without and with its figure.
"""

from __future__ import annotations

import math
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
sys.path.insert(0, str(Path(__file__).parent))

import numpy as np  # noqa: E402
from timing import median_time  # noqa: E402

from pmcalc import Q_  # noqa: E402
from pmcalc.axial_module import design_module  # noqa: E402
from pmcalc.report.explorers.cam import CamExplorer  # noqa: E402


def main(n=3600):
    module = design_module()
    c = module.cam
    S, r, m, mu = c.stroke_si, c.radius_si, c.harmonics, module.friction
    A, mp = module.piston_area_si, module.piston_mass_si
    dp, omega = Q_(600, "psi").to("Pa").m, Q_(200, "rpm").to("rad/s").m
    th = np.arange(n) * 2 * math.pi / n

    def baseline():
        sign = np.where(np.mod(th, 2 * math.pi / m) < math.pi / m, 1.0, -1.0)
        force = sign * dp * A - mp * m**2 * S / 2 * np.cos(m * th) * omega**2
        s = np.where(force < 0, -1.0, 1.0)
        tan = s * m * S / (2 * r) * np.sin(m * th)
        return s * force * r * (tan - mu) / (1 + mu * tan)

    assert np.allclose(module.torque_si(th, dp, omega), baseline(), rtol=1e-12, atol=1e-12)
    t_base = median_time(baseline)
    t_si = median_time(lambda: module.torque_si(th, dp, omega))
    thq = Q_(np.degrees(th), "deg")
    t_public = median_time(lambda: module.torque(thq, Q_(600, "psi"), Q_(200, "rpm")))
    t_mean = median_time(lambda: module.mean_torque(Q_(600, "psi"), Q_(200, "rpm")), repeat=5, number=2)

    quiet = CamExplorer(draw=False)
    values = iter(np.tile([0.05, 0.1], 1000))
    t_update = median_time(lambda: setattr(quiet.controls["friction"], "value", next(values)), repeat=5, number=2)
    ex = CamExplorer(draw=True)
    t_draw = median_time(lambda: setattr(ex.controls["friction"], "value", next(values)), repeat=3, number=2)

    print(f"{n} rotor angles; plain numpy baseline of the module torque = {t_base * 1e3:.3f} ms")
    print(f"lambdified eqs. (9), (11), (15), SI floats: {t_si * 1e3:.3f} ms  ratio {t_si / t_base:.2f}")
    print(f"AxialModule.torque (pint):                {t_public * 1e3:.3f} ms  ratio {t_public / t_base:.2f}")
    print(f"mean torque by quadrature: {t_mean * 1e3:.1f} ms")
    print(f"cam explorer update: {t_update * 1e3:.0f} ms without the figure, {t_draw * 1e3:.0f} ms with it")


if __name__ == "__main__":
    main()
