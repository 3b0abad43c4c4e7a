"""The preferred ratio of stroke to cam radius (pmcalc.cam_design), against hand calculations."""

import math

import numpy as np
import pytest
from scipy import integrate

from pmcalc.cam_design import RATIOS, preferred_ratio, ratio_study, ratio_sweep


def hand_efficiency(k: float, mu: float) -> float:
    """Harmonic law, constant axial force: tan(phi) = k sin(u), u = m theta; mean of eq. (15) over the ideal."""
    with_mu = integrate.quad(lambda u: (k * math.sin(u) - mu) / (1 + mu * k * math.sin(u)), 0, math.pi,
                             epsabs=1e-13, epsrel=1e-13)[0]
    return with_mu / (2 * k)


@pytest.mark.parametrize("m", [1, 2, 3])
def test_without_friction_torque_per_force_is_m_s_over_pi_r(m):
    s = ratio_sweep("harmonic", m, 0.0)
    assert s.ideal_torque_per_force == pytest.approx(m * np.array(RATIOS) / math.pi, rel=1e-9)
    assert s.torque_per_force == pytest.approx(s.ideal_torque_per_force, rel=1e-9)
    assert s.efficiency == pytest.approx(1.0, rel=1e-9)


def test_harmonic_sweep_by_hand():
    s = ratio_sweep("harmonic", 2, 0.05)
    for x, phi, eff in zip(s.ratios, s.max_pressure_angle, s.efficiency, strict=True):
        k = 2 * x / 2  # m S / (2 r)
        assert phi == pytest.approx(math.degrees(math.atan(k)), rel=1e-12)
        assert eff == pytest.approx(hand_efficiency(k, 0.05), rel=1e-8)


def test_preferred_ratio_of_the_design():
    p = preferred_ratio("harmonic", 2, 0.05)
    assert p.ratio == 1.5
    assert p.max_pressure_angle == pytest.approx(math.degrees(math.atan(1.5)))
    assert p.efficiency == pytest.approx(hand_efficiency(1.5, 0.05), rel=1e-8)
    assert round(p.efficiency, 4) == 0.8946


def test_preferred_ratio_scales_as_one_over_m():
    # The efficiency depends on m S / r only (for the harmonic law), so the optimum S/r is 3/m.
    assert [preferred_ratio("harmonic", m, 0.05).ratio for m in (1, 2, 3)] == [3.0, 1.5, 1.0]


def test_the_smoother_laws_prefer_steeper_tracks():
    for law in ("cycloidal", "polynomial345"):
        p = preferred_ratio(law, 2, 0.05)
        assert p.ratio == 1.4 and p.efficiency < preferred_ratio("harmonic", 2, 0.05).efficiency


def test_study_and_bad_input():
    study = ratio_study(0.05)
    assert len(study) == 9 and study[("harmonic", 2)] is ratio_sweep("harmonic", 2, 0.05)
    with pytest.raises(ValueError, match="not a cam law"):
        ratio_sweep("spiral", 2, 0.05)
    with pytest.raises(ValueError, match=r"friction = 1 is outside the valid range \[0, 1\)"):
        ratio_sweep("harmonic", 2, 1.0)
    with pytest.raises(ValueError, match="harmonics = 0"):
        ratio_sweep("harmonic", 0, 0.05)
