"""Strength: the one set of checks a motor designer makes on the axial and the rotary module, the steels cited.

The stress formulas, each with its equation and source (:mod:`pmcalc.strength.formulas`: torsion, von Mises,
Lame's thick-walled cylinder, a blade's root bending, the Hertz contact of a ball in its groove), the materials and
their allowables at temperature (:mod:`pmcalc.strength.allowables`) and the checks of each motor that the
synthesis and the ratings call (:mod:`pmcalc.strength.checks`: :class:`Check`, :func:`axial_checks`,
:func:`rotary_checks`, :func:`rotary_run_checks`, :func:`max_pressure_for`, ...). A check's ``ratio`` is below 1
exactly where the motor carries its load times the safety factor; the largest differential pressure at which every
check holds is the motor's rating (:mod:`pmcalc.rating`, on the control-volume solution's peaks).

Everything public is importable from here (``from pmcalc.strength import axial_checks``); each submodule's
docstring gives its formulas, their sources and their validity. SI core: the ``*_si`` functions (floats in Pa, m,
N, N m); the others take and give pint quantities.
"""

from .checks import PRESSURE_BRACKET as PRESSURE_BRACKET  # public, not in __all__: pmcalc.rating's bracket
from .checks import (
    Check,
    axial_checks,
    describe,
    max_pressure_for,
    quasi_static_checks,
    rotary_checks,
    rotary_run_checks,
    run_checks,
    survives,
)
from .formulas import (
    CONTACT_MODELS,
    ball_contact,
    blade_bending,
    blade_bending_si,
    hertz_elliptic_si,
    hertz_equivalent_si,
    lame_stresses,
    lame_stresses_si,
    torsion_shear,
    torsion_shear_si,
    von_mises_si,
)
from .limits import (
    SAFETY_FACTORS,
    Allowables,
    allowables,
    contact_limit_factor,
    materials,
    steel_yield_factor,
    track_hardness,
    vickers,
)
from .limits import TEMPERATURE_RANGE as TEMPERATURE_RANGE  # public, not in __all__ (as before the split)

__all__ = ["Allowables", "CONTACT_MODELS", "Check", "SAFETY_FACTORS", "allowables", "axial_checks", "ball_contact",
           "blade_bending", "blade_bending_si", "contact_limit_factor", "describe", "hertz_elliptic_si",
           "hertz_equivalent_si", "lame_stresses", "lame_stresses_si", "materials", "max_pressure_for",
           "quasi_static_checks", "rotary_checks", "rotary_run_checks", "run_checks", "steel_yield_factor",
           "survives", "torsion_shear", "torsion_shear_si", "track_hardness", "vickers", "von_mises_si"]
