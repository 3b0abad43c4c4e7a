"""The paper's numbered equations, stated or derived by sympy (see :mod:`.registry`)."""

from . import axial, control_volume, requirements  # noqa: F401  (register equations 5-15, 16-25, 1-4)
from .registry import PaperEquation, Step, available, equation, get, numeric, relation

__all__ = ["PaperEquation", "Step", "available", "equation", "get", "numeric", "relation"]
