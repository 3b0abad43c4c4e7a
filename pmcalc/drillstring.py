"""The drillstring above the motor: torsional sections, a lumped bottom inertia, its natural modes.

The string is a series of steel tubes (drill pipe, then collars, from the top down), each a uniform shaft
in torsion: torque T = G J_p dtheta/dx and inertia rho J_p per unit length, J_p = pi (D_o^4 - D_i^4)/32 the
polar moment of area (Timoshenko and Young, *Vibration Problems in Engineering*, torsional vibration of
shafts). A top drive held at its speed fixes the top (for the modes, a fixed end); the motor's housing and
the bit are a lumped inertia I_b at the bottom. The shaft is discretised into two-node finite elements with
linear shape functions: element stiffness G J_p / h [[1, -1], [-1, 1]] and consistent mass
rho J_p h / 6 [[2, 1], [1, 2]] (Petyt, *Introduction to Finite Element Vibration Analysis*, ch. 3), and the
modes are the generalised eigenproblem K x = omega^2 M x.

For one uniform section the exact frequencies solve (k L) tan(k L) = rho J_p L / I_b with omega = k c,
c = sqrt(G / rho) (fixed top, inertia at the bottom); :func:`uniform_frequencies_si` gives them, and the
tests hold the elements to them as the mesh is refined.

The SI core is :meth:`Drillstring.natural_frequencies_si`; :meth:`Drillstring.natural_frequencies` takes
and returns quantities. Data: ``data/drillstring.toml``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cache, cached_property

import numpy as np
import pint
from scipy.linalg import eigh
from scipy.optimize import brentq

from .core import quantities
from .core.data import Parameter, load_parameters, with_overrides
from .core.quantities import arg, result, twin
from .core.units import Q_

__all__ = ["Drillstring", "Section", "design", "resonances", "resonances_si", "uniform_frequencies_si"]


@cache
def design() -> dict[str, Parameter]:
    """The string of ``data/drillstring.toml`` (cached)."""
    return load_parameters("drillstring.toml")


def _mode_count(value, name="count") -> int:
    """int >= 1, the number of modes"""
    return quantities.count(value, name, ", the number of modes")


def _element_length(value, name="element_length") -> float:
    """Quantity (ft) or None, the longest finite element (each section's own count, at least 4); None: 10 m"""
    return 10.0 if value is None else float(arg(value, name, "L_s"))


@dataclass(frozen=True)
class SectionSI:
    """A section's values as SI floats: length, polar moment of area, shear modulus, density."""

    length: float
    polar_moment: float
    shear_modulus: float
    density: float
    outer_diameter: float = math.nan
    inner_diameter: float = math.nan

    @property
    def wave_speed(self) -> float:
        """c = sqrt(G / rho) (m/s), the speed of torsional waves in the steel."""
        return math.sqrt(self.shear_modulus / self.density)


@dataclass(frozen=True)
class Section:
    """A uniform steel tube of the string (quantities): length, outer and inner diameter, shear modulus,
    density."""

    length: pint.Quantity
    outer_diameter: pint.Quantity
    inner_diameter: pint.Quantity
    shear_modulus: pint.Quantity
    density: pint.Quantity

    def __post_init__(self):
        _ = self.si  # validate every value once

    @cached_property
    def si(self) -> SectionSI:
        D_o = float(arg(self.outer_diameter, "outer_diameter", "D_o"))
        D_i = float(arg(self.inner_diameter, "inner_diameter", "D_i", high=D_o))
        return SectionSI(length=float(arg(self.length, "length", "L_s")),
                         polar_moment=math.pi * (D_o**4 - D_i**4) / 32,
                         shear_modulus=float(arg(self.shear_modulus, "shear_modulus", "G_s")),
                         density=float(arg(self.density, "density", "rho_s")), outer_diameter=D_o,
                         inner_diameter=D_i)


@dataclass(frozen=True)
class Drillstring:
    """Sections from the top down and the inertia lumped at the bottom (the motor's housing and the bit)."""

    sections: tuple
    bottom_inertia: pint.Quantity

    def __post_init__(self):
        if not isinstance(self.sections, tuple | list) or not self.sections or not all(
                isinstance(s, Section) for s in self.sections):
            raise ValueError(f"sections = {self.sections!r} must be one or more Section objects, from the top down")
        _ = self.bottom_inertia_si  # validate

    @cached_property
    def bottom_inertia_si(self) -> float:
        return float(arg(self.bottom_inertia, "bottom_inertia", "I_b"))

    @classmethod
    def from_data(cls, **overrides) -> Drillstring:
        """The string of ``data/drillstring.toml``: drill pipe over collars; keywords override a design value."""
        d = with_overrides(design(), overrides, "drillstring.toml")
        steel = dict(shear_modulus=d["shear_modulus"], density=d["density"])
        pipe = Section(d["pipe_length"], d["pipe_outer_diameter"], d["pipe_inner_diameter"], **steel)
        collars = Section(d["collar_length"], d["collar_outer_diameter"], d["collar_inner_diameter"], **steel)
        return cls(sections=(pipe, collars), bottom_inertia=d["bottom_inertia"])

    @property
    def length(self) -> pint.Quantity:
        return result(sum(s.si.length for s in self.sections), "L_s")

    @property
    def bore_volume_si(self) -> float:
        """The volume inside the string (m^3): the drilling fluid between the surface and the motor."""
        return sum(math.pi / 4 * s.si.inner_diameter**2 * s.si.length for s in self.sections)

    def elements_si(self, element_length: float = 10.0):
        """The string cut into elements of at most ``element_length`` metres (each section's own count, at least
        4), from the top: element lengths h (m), torsional stiffnesses G J_p / h (N m/rad), and the nodes' lumped
        inertias (kg m^2; half of each adjacent element's rho J_p h, the bottom inertia on the last node) with
        the top node first. The lumped (diagonal) mass is what an explicit time step needs."""
        if not element_length > 0:
            raise ValueError(f"element_length = {element_length!r} m is outside the valid range (0, inf) m")
        h, k, j = [], [], []
        for s in self.sections:
            n = max(4, math.ceil(s.si.length / element_length))
            h += [s.si.length / n] * n
            k += [s.si.shear_modulus * s.si.polar_moment * n / s.si.length] * n
            j += [s.si.density * s.si.polar_moment * s.si.length / n] * n
        j = np.array(j)
        m = np.zeros(len(h) + 1)
        m[:-1] += j / 2
        m[1:] += j / 2
        m[-1] += self.bottom_inertia_si
        return np.array(h), np.array(k), m

    def matrices_si(self, element_length: float = 10.0):
        """The stiffness and consistent mass matrices (N m/rad, kg m^2) of the string with its top fixed, on
        elements of at most ``element_length`` metres (each section's own count, at least 4)."""
        if not element_length > 0:
            raise ValueError(f"element_length = {element_length!r} m is outside the valid range (0, inf) m")
        sizes, stiff, inert = [], [], []
        for s in self.sections:
            n = max(4, math.ceil(s.si.length / element_length))
            h = s.si.length / n
            sizes += [h] * n
            stiff += [s.si.shear_modulus * s.si.polar_moment / h] * n
            inert += [s.si.density * s.si.polar_moment * h / 6] * n
        nodes = len(sizes) + 1
        K, M = np.zeros((nodes, nodes)), np.zeros((nodes, nodes))
        for e, (k, m) in enumerate(zip(stiff, inert, strict=True)):
            K[e:e + 2, e:e + 2] += k * np.array([[1.0, -1.0], [-1.0, 1.0]])
            M[e:e + 2, e:e + 2] += m * np.array([[2.0, 1.0], [1.0, 2.0]])
        M[-1, -1] += self.bottom_inertia_si
        return K[1:, 1:], M[1:, 1:]  # the top node held by the top drive

    def natural_frequencies_si(self, count: int = 5, element_length: float = 10.0) -> np.ndarray:
        """The lowest ``count`` torsional natural frequencies (Hz), the top held."""
        n = quantities.count(count, "count", ", the number of modes")
        K, M = self.matrices_si(element_length)
        if n > K.shape[0]:
            raise ValueError(f"count = {n} is outside the valid range [1, {K.shape[0]}] for elements of "
                             f"{element_length} m: refine the elements")
        w2 = eigh(K, M, eigvals_only=True, subset_by_index=[0, n - 1])
        return np.sqrt(w2) / (2 * math.pi)

    @twin("natural_frequencies_si", "f_n", count=_mode_count, element_length=_element_length)
    def natural_frequencies(self, count: int = 5, element_length=None) -> pint.Quantity:
        """The lowest ``count`` torsional natural frequencies (Hz) of the string, its top held.

        Examples
        --------
        >>> from pmcalc import drillstring
        >>> f = drillstring.Drillstring.from_data().natural_frequencies(3)
        >>> [round(float(x), 3) for x in f.to("Hz").m]
        [0.496, 1.501, 2.534]
        """


def uniform_frequencies_si(section: SectionSI, bottom_inertia: float, count: int = 5) -> np.ndarray:
    """The exact torsional frequencies (Hz) of one uniform shaft held at the top with an inertia at the bottom:
    the roots of (k L) tan(k L) = rho J_p L / I_b, omega = k c (Timoshenko and Young); for I_b = 0 the free end,
    k L = (n - 1/2) pi."""
    count = quantities.count(count, "count", ", the number of modes")
    if not bottom_inertia >= 0:
        raise ValueError(f"bottom_inertia = {bottom_inertia!r} kg m^2 is outside the valid range [0, inf) kg m^2")
    ratio = section.density * section.polar_moment * section.length / bottom_inertia if bottom_inertia > 0 \
        else math.inf
    roots = []
    for n in range(count):
        lo, hi = n * math.pi, (n + 0.5) * math.pi
        if math.isinf(ratio):
            roots.append(hi)
            continue
        roots.append(brentq(lambda x: x * math.sin(x) - ratio * math.cos(x), lo + 1e-12, hi - 1e-12, xtol=1e-14))
    return np.array(roots) * section.wave_speed / (2 * math.pi * section.length)


def resonances_si(frequencies, orders, low: float, high: float) -> list[tuple[int, int, float]]:
    """Where an excitation order of the motor meets a natural frequency of the string within a range of motor
    speeds (the Campbell diagram's crossings): (mode number from 1, order, motor speed in rev/s) for every
    order x speed = frequency with low <= speed <= high (rev/s, the rotor relative to its housing)."""
    if not 0 <= low <= high:
        raise ValueError(f"speeds [{low!r}, {high!r}] rev/s are outside the valid range: 0 <= low <= high")
    out = []
    for order in orders:
        order = quantities.count(order, "order", ", an excitation order per revolution")
        for mode, f in enumerate(np.asarray(frequencies, dtype=float), start=1):
            speed = f / order
            if low <= speed <= high:
                out.append((mode, order, speed))
    return sorted(out, key=lambda r: r[2])


def resonances(string: Drillstring, orders, speeds, count: int = 60, element_length=None):
    """The Campbell crossings of ``orders`` with the string's lowest ``count`` modes for motor speeds in
    ``speeds`` = (low, high) (rpm): a list of (mode, order, motor speed in rpm, frequency in Hz).

    >>> from pmcalc import Q_, drillstring
    >>> hits = drillstring.resonances(drillstring.Drillstring.from_data(), [12], Q_([1, 20], "rpm"), count=3)
    >>> [(mode, order, round(float(n.m), 2)) for mode, order, n, f in hits]
    [(1, 12, 2.48), (2, 12, 7.51), (3, 12, 12.67)]
    """
    low, high = (float(x) for x in np.asarray(quantities.speed(speeds, "speeds")) / (2 * math.pi))
    f = string.natural_frequencies(count, element_length).to("Hz").m
    return [(mode, order, Q_(n * 60, "rpm"), Q_(n * order, "Hz")) for mode, order, n in
            resonances_si(f, orders, low, high)]
