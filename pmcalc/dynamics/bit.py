"""The bit on the rock (:mod:`pmcalc.equations.bit_rock`: cutting at the weight on bit, friction weakening with
speed, sticking at rest): :class:`Bit` (SI floats), :func:`bit` from ``data/dynamics.toml`` on a rock of
``data/rocks.csv``, and the bit's inertia on the rotor."""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cache
from typing import NamedTuple

import sympy as sp

from ..core.data import rock as rock_by_name
from ..core.symbols import sym
from ..equations import bit_rock

__all__ = ["Bit", "BitTorques", "bit", "bit_inertia_si", "rock_strength"]


@cache
def _bit_forms():
    """The bit law's constants at a weight on bit, lambdified from :mod:`pmcalc.equations.bit_rock`."""
    args = [sym(k) for k in ("W_b", "W_f", "d_b", "epsilon", "zeta_b", "gamma_b", "mu_b")]
    torque = bit_rock.bit_torque().rhs
    friction = bit_rock.friction_torque().rhs
    cutting = sp.simplify(torque - friction)
    return (sp.lambdify(args, cutting, "math"), sp.lambdify(args, friction, "math"),
            sp.lambdify(args, bit_rock.depth_of_cut().rhs, "math"))


class BitTorques(NamedTuple):
    """The bit's law at a weight on bit (:meth:`Bit.constants_si`)."""

    cutting: float  # the cutting torque (N m)
    static: float  # the static frictional torque (N m)
    kinetic: float  # the kinetic frictional torque (N m)
    depth: float  # the depth of cut (m/rev)


@dataclass(frozen=True)
class Bit:
    """The bit on the rock (SI floats): diameter, the rock's strength (intrinsic specific energy), the cutting
    ratio zeta, the bit constant gamma, the wear flats' length, the static and kinetic friction, the speed over
    which the friction weakens and the speed below which the bit sticks."""

    diameter: float
    rock_strength: float
    cutting_ratio: float
    bit_constant: float
    wear_flat_length: float
    static_friction: float
    kinetic_friction: float
    weakening_speed: float
    stick_speed: float

    @property
    def contact_force(self) -> float:
        """W_f = sigma l d_b / 2 with sigma the rock's strength (N): the wear flats' saturated contact force."""
        return self.rock_strength * self.wear_flat_length * self.diameter / 2

    def constants_si(self, weight: float) -> BitTorques:
        """(cutting torque, static and kinetic frictional torque (N m), depth of cut (m/rev)) at a weight on bit
        (N), a :class:`BitTorques`: below the contact force the wear flats take all of it and the bit does not cut."""
        cut, fric, depth = _bit_forms()
        W_f = min(weight, self.contact_force)
        args = (weight, W_f, self.diameter, self.rock_strength, self.cutting_ratio, self.bit_constant)
        return BitTorques(cutting=cut(*args, 0.0), static=fric(*args, self.static_friction),
                          kinetic=fric(*args, self.kinetic_friction), depth=depth(*args, 0.0))

    def torque_si(self, speed: float, weight: float) -> float:
        """The bit's kinetic torque at a bit speed (rad/s) and weight (N): cutting plus the weakened friction."""
        b = self.constants_si(weight)
        return b.cutting + b.kinetic + (b.static - b.kinetic) * math.exp(-abs(speed) / self.weakening_speed)


def rock_strength(rock: str) -> float:
    """The UCS (Pa) of a rock of ``data/rocks.csv``, by key or name."""
    return float(rock_by_name(rock).ucs.to("Pa").m)


def bit(rock: str = "Sierra White granite", **overrides) -> Bit:
    """The bit of ``data/dynamics.toml`` on a rock of ``data/rocks.csv``; keywords override a value (SI)."""
    from .motors import design
    d = design()
    units = {"bit_diameter": "m", "cutting_ratio": "", "bit_constant": "", "wear_flat_length": "m",
             "static_friction": "", "kinetic_friction": "", "weakening_speed": "rad/s", "stick_speed": "rad/s"}
    v = {k: float(d[k].value.to(u).m) if u else float(d[k].value.m) for k, u in units.items()}
    v.update(overrides)
    return Bit(diameter=v["bit_diameter"], rock_strength=rock_strength(rock), cutting_ratio=v["cutting_ratio"],
               bit_constant=v["bit_constant"], wear_flat_length=v["wear_flat_length"],
               static_friction=v["static_friction"], kinetic_friction=v["kinetic_friction"],
               weakening_speed=v["weakening_speed"], stick_speed=v["stick_speed"])


def bit_inertia_si() -> float:
    """The bit's inertia (kg m^2, ``data/dynamics.toml``): without a motor it turns with the housing."""
    from .motors import design
    return float(design()["bit_inertia"].value.to("kg*m**2").m)
