"""What fits in a housing: motors against the section 2 requirement, and what each would need (paper sec. 3).

The paper's case against the swash-plate motor downhole is one of size: in a
2-7/8 in housing its barrel, pistons and displacement are small, and a motor's
torque at a given pressure scales with its displacement, the cube of its size.
These functions size motors to a required torque:

- :func:`modules_needed`: how many axial modules of a given mean torque meet it;
- :func:`pressure_needed`: the differential pressure at which a displacement meets it,
  the ideal mean torque dp D / (2 pi) solved for dp (:func:`pmcalc.equations.axial.mean_torque_relation`);
- :func:`scaled_barrel`: a barrel diameter scaled by the cube root of the torque ratio (every
  length scaled, the displacement as the cube);
- :func:`housing_comparison`: the requirement, the reference PDM, the swash-plate motor and
  the axial modules side by side, with those three answers.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import pint

from .axial_module import AxialModule
from .core.quantities import arg, count, result
from .core.units import sigfig
from .equations import relation
from .equations.axial import mean_torque_relation
from .pdm import PDM
from .swashplate import SwashPlateMotor

__all__ = ["Entry", "HousingComparison", "housing_comparison", "modules_needed", "pressure_needed", "scaled_barrel"]


def modules_needed(required_torque, module_torque) -> int:
    """The least whole number of modules whose summed mean torque meets ``required_torque``.

    >>> from pmcalc import Q_
    >>> modules_needed(Q_(688.2, "ft*lbf"), Q_(119.3, "ft*lbf"))
    6
    """
    need = float(arg(required_torque, "required_torque", "T"))
    one = float(arg(module_torque, "module_torque", "T_r", low=0.0))
    return math.ceil(need / one)


def pressure_needed(required_torque, displacement):
    """The differential pressure at which a displacement gives ``required_torque`` ideally: 2 pi T / D (psi).

    >>> from pmcalc import Q_
    >>> round(pressure_needed(Q_(100, "in*lbf"), Q_(6.283185307, "in**3/rev")).to("psi").m, 6)
    100.0
    """
    need = arg(required_torque, "required_torque", "T")
    d = arg(displacement, "displacement", "D_p")
    return result(relation(mean_torque_relation, "p_1")(T_bar=need, D_p=d, p_2=0.0), "Delta_p_m")


def scaled_barrel(barrel_diameter, required_torque, available_torque):
    """The barrel diameter times (required / available)^(1/3): the barrel whose motor gives the required torque
    at the same pressure when every length scales (torque scales as the displacement, the cube of the size).

    >>> from pmcalc import Q_
    >>> scaled_barrel(Q_(2, "in"), Q_(8, "ft*lbf"), Q_(1, "ft*lbf")).to("in")
    <Quantity(4.0, 'inch')>
    """
    d = float(arg(barrel_diameter, "barrel_diameter", "d_s"))
    need = float(arg(required_torque, "required_torque", "T"))
    have = float(arg(available_torque, "available_torque", "T_r", low=0.0))
    return result(d * (need / have) ** (1 / 3), "d_s")


@dataclass(frozen=True)
class Entry:
    """One bar of the comparison: a motor, the condition it is taken at, its mean torque."""

    motor: str
    condition: str
    torque: pint.Quantity


@dataclass(frozen=True)
class HousingComparison:
    """The torques a housing offers against a bit's requirement, and what would meet it."""

    requirement: Entry
    entries: tuple  # of Entry: the PDM, the swash-plate motor at dp and at its rating, axial modules
    module_torque: pint.Quantity  # one axial module's mean torque
    modules_needed: int
    swash_pressure_needed: pint.Quantity  # at which the swash-plate motor meets the requirement
    swash_barrel_needed: pint.Quantity  # the barrel that meets it at the rating, every length scaled

    def share(self, entry: Entry) -> float:
        """An entry's torque as a fraction of the requirement."""
        return float(entry.torque / self.requirement.torque)


def housing_comparison(requirement: Entry, module: AxialModule, swash: SwashPlateMotor, pdm_motor: PDM,
                       differential_pressure, swash_rating, swash_barrel, rotary_speed,
                       modules_shown: int = 4) -> HousingComparison:
    """The requirement against the reference PDM, the swash-plate motor and axial modules in one housing.

    All motors at ``differential_pressure`` (the PDM extrapolated past its rating if need be), the
    swash-plate motor also at its pressure rating ``swash_rating``; the axial module's mean torque
    at ``rotary_speed`` with its friction, by quadrature. ``swash_barrel`` is the swash-plate motor's
    barrel diameter, scaled to the one that meets the requirement at the rating.
    """
    dp = differential_pressure
    at = {name: result(arg(q, name, "Delta_p_m"), "Delta_p_m")
          for name, q in (("differential_pressure", dp), ("swash_rating", swash_rating))}
    shown = count(modules_shown, "modules_shown")
    psi = f"at {sigfig(at['differential_pressure'].to('psi').m)} psi"
    one = module.mean_torque(dp, rotary_speed)
    n = modules_needed(requirement.torque, one)
    at_rating = swash.stats(swash_rating).mean
    entries = (
        Entry(f"PDM {pdm_motor.name}", psi, pdm_motor.torque(dp, extrapolate=True)),
        Entry(f"swash plate, {swash.pistons} pistons", psi, swash.stats(dp).mean),
        Entry(f"swash plate, {swash.pistons} pistons", f"at {sigfig(at['swash_rating'].to('psi').m)} psi", at_rating),
        Entry("axial module x 1", f"{psi}, mu = {sigfig(module.friction)}", one),
        Entry(f"axial module x {shown}", psi, shown * one),
        Entry(f"axial module x {n}", "to meet the requirement", n * one),
    )
    return HousingComparison(
        requirement=requirement, entries=entries, module_torque=one, modules_needed=n,
        swash_pressure_needed=pressure_needed(requirement.torque, swash.displacement),
        swash_barrel_needed=scaled_barrel(swash_barrel, requirement.torque, at_rating))
