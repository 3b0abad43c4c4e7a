"""The drilling fluid: water (the default, :mod:`pmcalc.fluid.water`), water-based muds
(:mod:`pmcalc.fluid.muds`) and the Bingham-plastic flow laws of a mud (:mod:`pmcalc.fluid.flow_laws`).

Everything public is importable from here (``from pmcalc.fluid import water, mud``); each submodule's docstring gives
its formulations and their validity.
"""

from .flow_laws import bingham_reynolds_si, bingham_slot_flow_si, hanks_critical_reynolds, hedstrom_number_si
from .muds import DrillingMud, fluid_state_si, mud, muds
from .water import P_MAX, T_MAX, T_MIN, Water, WaterSI, vapour_pressure, vapour_pressure_si, water, water_si

__all__ = ["P_MAX", "T_MAX", "T_MIN", "DrillingMud", "Water", "WaterSI", "bingham_reynolds_si",
           "bingham_slot_flow_si", "fluid_state_si", "hanks_critical_reynolds", "hedstrom_number_si", "mud", "muds",
           "vapour_pressure", "vapour_pressure_si", "water", "water_si"]
