"""The string's dry friction on the borehole wall: :class:`Wall` (SI) and each element's share of it."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["Wall", "wall_friction_si"]


@dataclass(frozen=True)
class Wall:
    """Dry friction of the string on the borehole wall (SI): a static torque per metre at each depth (a function
    of measured depth, N m/m), the kinetic share of it, and the speed below which it is static (rad/s). Each element
    of the string takes its own friction, the torque per metre at its midpoint times its length (so that an element
    of the collars takes the collars' friction, one of the pipe the pipe's), half at each of its nodes: a node at the
    joint of two sections takes half of each."""

    static_per_length: object
    kinetic_ratio: float
    threshold: float


def wall_friction_si(wall: Wall, h) -> np.ndarray:
    """The static wall friction (N m) at each node of a string of elements ``h`` (m, from the top): each element's
    own, its friction per metre at its midpoint times its length, half on each of its two nodes."""
    h = np.asarray(h, float)
    x = np.concatenate([[0.0], np.cumsum(h)])
    own = np.array([float(wall.static_per_length(mid)) for mid in 0.5 * (x[:-1] + x[1:])]) * h
    fs = np.zeros(h.size + 1)
    fs[:-1] += own / 2
    fs[1:] += own / 2
    return fs
