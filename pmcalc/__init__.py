"""pmcalc: the calculations of Raymond's downhole piston motor paper (Part I).

Quantities in and out (one pint registry, :data:`ureg`); equations stated and
derived by sympy (:func:`equation`); numerics lambdified from them. The models are
submodules, imported on first use (``import pmcalc; pmcalc.requirements``), so that
``import pmcalc`` stays light and loads no plotting library.
"""

import importlib

from .core.units import Q_, ureg
from .equations import equation

__all__ = ["Q_", "equation", "ureg"]
__version__ = "0.1.0"

#: The submodules ``pmcalc.<name>`` gives on first use: the models (the public API) and the report's layer.
SUBMODULES = ("axial_module", "cam_design", "comparison", "control_volume", "core", "design", "drillstring",
              "dynamics", "equations", "fluid", "forces", "housing", "kinematics", "numerics", "pdm", "pdm_capability",
              "rating", "report", "requirements", "rotary", "sensitivity", "spec_sheet", "strength", "swashplate",
              "uncertainty", "verdicts")


def __getattr__(name: str):
    if name in SUBMODULES:
        return importlib.import_module(f".{name}", __name__)
    raise AttributeError(f"module 'pmcalc' has no attribute {name!r}; its submodules: {', '.join(SUBMODULES)}")


def __dir__():
    return sorted(set(globals()) | set(SUBMODULES))
