"""pmcalc: the calculations of Raymond's downhole piston motor paper (Part I).

Quantities in and out (one pint registry, :data:`ureg`); equations stated and
derived by sympy (:func:`equation`); numerics lambdified from them.
"""

from .core.units import Q_, ureg
from .equations import equation

__all__ = ["Q_", "equation", "ureg"]
__version__ = "0.1.0"
