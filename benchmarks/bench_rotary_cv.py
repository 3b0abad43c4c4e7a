"""Benchmark of the rotary module's control-volume solve against the axial one in the same process (issue 18).

    .venv/bin/python benchmarks/bench_rotary_cv.py

The periodic steady state of the two-module rotary motor (its data files' design) and of the three-module axial
motor, both at 200 rpm and 600 psi over the 2000 psi exhaust, rtol 1e-6, each on water and on the bentonite mud:
the median solve time of each and the rotary's over the axial's (the issue's bound: within 2x), after one solve of
each to compile the kernels. Both run the same compiled right-hand side and Radau IIA (the rotary's extra gap and
the mud's Bingham gap law are branches of it), so the ratio measures what the rotary's chambers ask of the
integrator (the steps over a period), not a different code path.
"""

from __future__ import annotations

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parent))

from timing import median_time  # noqa: E402

from pmcalc import Q_  # noqa: E402
from pmcalc.control_volume import MotorModel  # noqa: E402
from pmcalc.control_volume.rotary import RotaryMotorModel  # noqa: E402

N, PS, PE = Q_(200, "rpm"), Q_(2600, "psi"), Q_(2000, "psi")


def main() -> None:
    for fluid in ("water", "bentonite"):
        axial, rotary = MotorModel.from_data(fluid=fluid), RotaryMotorModel.from_data(fluid=fluid)
        for m in (axial, rotary):  # compile, and the operating point's cache
            m.simulate(N, PS, PE)
        t_axial = median_time(lambda: axial.simulate(N, PS, PE), repeat=11, number=3)  # noqa: B023
        t_rotary = median_time(lambda: rotary.simulate(N, PS, PE), repeat=11, number=3)  # noqa: B023
        print(f"{fluid}: axial (3 modules) {1e3 * t_axial:.1f} ms, rotary (2 modules) {1e3 * t_rotary:.1f} ms; "
              f"rotary / axial = {t_rotary / t_axial:.2f} (bound 2)")


if __name__ == "__main__":
    main()
