"""Benchmark of the requirements numerics, as ratios to a plain numpy baseline in this process.

    .venv/bin/python benchmarks/bench_requirements.py

Measures (median of repeated runs): the lambdified eq. (2) on SI arrays, the public
``bit_torque`` with its unit conversion and validation, both against the same
formula typed in plain numpy; and one update of the explorer (recompute, re-mark
the four panels, render), which must stay interactive (well under 0.1 s without render).
"""

from __future__ import annotations

import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
sys.path.insert(0, str(Path(__file__).parent))

import numpy as np  # noqa: E402
from timing import median_time  # noqa: E402

from pmcalc import Q_  # noqa: E402
from pmcalc import requirements as req  # noqa: E402
from pmcalc.equations import numeric  # noqa: E402
from pmcalc.report.explorers.requirements import RequirementsExplorer  # noqa: E402


def main(n=100_000):
    rng = np.random.default_rng(0)
    d = rng.uniform(0.1, 0.3, n)
    eps = rng.uniform(5e7, 3e8, n)
    delta = rng.uniform(1e-4, 2.5e-3, n)

    def baseline():
        return d**2 * eps * delta / 8

    f = numeric(2, "T")
    dq, eq, delq = Q_(d, "m"), Q_(eps, "Pa"), Q_(delta, "m/rev")
    assert np.allclose(f(d_b=d, epsilon=eps, delta=delta), baseline(), rtol=1e-14)
    t_base = median_time(baseline)
    t_lamb = median_time(lambda: f(d_b=d, epsilon=eps, delta=delta))
    t_public = median_time(lambda: req.bit_torque(dq, eq, delq))
    a, b, c = 0.2032, 1.503e8, 1.016e-3
    t_scalar_base = median_time(lambda: a**2 * b * c / 8, number=1000)
    t_scalar = median_time(lambda: req.bit_torque(Q_(8, "in"), Q_(21.8, "ksi"), Q_(0.04, "in/rev")),
                           number=100)

    ex = RequirementsExplorer(draw=True)
    slider = ex.controls["bit_diameter"]
    values = iter(np.tile([6.0, 10.0], 1000))
    t_update = median_time(lambda: setattr(slider, "value", next(values)), repeat=11, number=5)
    t_render = median_time(lambda: ex.fig.canvas.draw(), repeat=5, number=2)

    print(f"arrays of {n} points; plain numpy baseline d**2*eps*delta/8 = {t_base * 1e3:.3f} ms")
    print(f"lambdified eq. (2), SI floats:          {t_lamb * 1e3:.3f} ms  ratio {t_lamb / t_base:.2f}")
    print(f"pmcalc.requirements.bit_torque (pint):  {t_public * 1e3:.3f} ms  ratio {t_public / t_base:.2f}")
    print(f"scalar bit_torque: {t_scalar * 1e6:.1f} us  (ratio {t_scalar / t_scalar_base:.0f} to scalar arithmetic)")
    print(f"explorer update (recompute + re-mark): {t_update * 1e3:.2f} ms; full figure render {t_render * 1e3:.1f} ms")


if __name__ == "__main__":
    main()
