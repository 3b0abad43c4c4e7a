"""What the assumed values decide: the axial and the rotary motor's results over the plausible ranges of every
assumed design value (``data/*.toml``: ``range``), by Sobol' indices (:mod:`pmcalc.uncertainty`).

Both motors are solved by their control volumes at the design point (200 rpm, 600 psi over the 2000 psi exhaust):
the axial motor (chapters 4-5) at 20 C and at 300 C, the rotary motor of two modules (chapter 9) at 20 C. The
outputs are the mean torque and the volumetric, mechanical and overall efficiency as the ratios they are (the flow,
torque and power ratios); for the axial motor also the peak chamber pressure, the torque ripple, and the largest bit
its torque turns in Sierra White granite at 0.1 in/rev (eq. 2 solved for the bit). The inputs are every assumed
value that has a range and that the motor is built from: for the axial motor those of ``data/axial_module.toml``
and ``data/control_volume.toml``, for the rotary motor those of ``data/rotary_module.toml``,
``data/rotary_control_volume.toml`` and the valves, orifice and gas values it shares with the axial motor's
``data/control_volume.toml``. The operating point, the temperatures and the integer choices (harmonics, blades,
modules) are held.

:func:`axial_outputs` and :func:`rotary_outputs` are the functions the studies evaluate (module-level, so that a
process pool or a Dask cluster can run them); :func:`axial_parameters` and :func:`rotary_parameters` their ranges;
:func:`study` runs one.
"""

from __future__ import annotations

import hashlib
from dataclasses import fields
from functools import cache, partial

from .control_volume import MotorModel
from .control_volume import design as cv_design
from .control_volume.model import MODULE_KEYS
from .core.data import fingerprint, rocks
from .core.units import Q_
from .uncertainty import Range, replicated, sobol

__all__ = ["AXIAL_OUTPUTS", "FILES", "ROTARY_OUTPUTS", "axial_outputs", "axial_parameters", "inputs_hash",
           "rotary_outputs", "rotary_parameters", "study"]

AXIAL_OUTPUTS = ("mean torque", "flow ratio", "torque ratio", "power ratio", "peak pressure", "torque ripple",
                 "largest bit")
ROTARY_OUTPUTS = ("mean torque", "flow ratio", "torque ratio", "power ratio")
# Held in the study: the operating point, the temperatures (the study's two cases) and the integer choices.
HELD = ("differential_pressure", "rotary_speed", "exhaust_pressure", "temperature", "geothermal_temperature",
        "modules", "harmonics", "blades", "high_speed")
#: The data files each study reads (its inputs' hash covers them).
FILES = {"axial": ("axial_module.toml", "control_volume.toml", "rocks.csv"),
         "rotary": ("rotary_module.toml", "rotary_control_volume.toml", "control_volume.toml")}


def _ranged(parameters, accepted) -> dict[str, Range]:
    out = {}
    for name, p in parameters.items():
        if p.status == "assumed" and p.has_range and name in accepted and name not in HELD:
            out[name] = Range.of(p)
    return out


@cache
def axial_parameters() -> dict[str, Range]:
    """The ranges of the axial motor's assumed values (``data/axial_module.toml`` and
    ``data/control_volume.toml``) that :meth:`MotorModel.from_data` takes."""
    from .axial_module import design as axial_design
    accepted = {f.name for f in fields(MotorModel)} | set(MODULE_KEYS)
    return {**_ranged(axial_design(), accepted), **_ranged(cv_design(), accepted)}


@cache
def rotary_parameters() -> dict[str, Range]:
    """The ranges of the rotary motor's assumed values that :meth:`pmcalc.control_volume.RotaryMotorModel.from_data`
    takes:
    the module's (``data/rotary_module.toml``: its fields, and the pressure angle its lead angle is configured
    for), its control volume's (``data/rotary_control_volume.toml``) and those it shares with the axial motor
    (``data/control_volume.toml``: the valves, the orifice, the gas)."""
    from .control_volume.rotary import RotaryMotorModel
    from .control_volume.rotary import cv_design as rotary_cv_design
    from .rotary import RotaryModule
    from .rotary import design as rotary_design
    motor_values = {name for name, _ in RotaryMotorModel.from_data().values}  # the control volume's and shared ones
    accepted = {f.name for f in fields(RotaryModule)} | {"pressure_angle_tangent"} | motor_values
    shared = {k: p for k, p in cv_design().items() if k in motor_values}
    return {**_ranged(rotary_design(), accepted), **_ranged(rotary_cv_design(), accepted), **_ranged(shared, accepted)}


def _design_point():
    d = cv_design()
    return (d["rotary_speed"].value, d["exhaust_pressure"].value + d["differential_pressure"].value,
            d["exhaust_pressure"].value)


def axial_outputs(temperature=None, **values) -> dict:
    """The axial motor of the data files with ``values`` overriding its design values, solved at the design point
    (at ``temperature``, default the design's 20 C): the outputs of :data:`AXIAL_OUTPUTS` (torque in ft*lbf,
    pressure in psi, the bit in in). The efficiencies are given as the ratios they are where they lie in (0, 1]:
    the flow ratio D N / Q_s (the volumetric efficiency; above 1 where the chambers underfill, the motor drawing
    less than it displaces), the torque ratio T / (dp D / 2 pi) (the mechanical efficiency) and the power ratio
    (the overall efficiency; negative where the motor brakes): a variance-based study needs every sample's value,
    and the study counts the samples where a ratio is not an efficiency."""
    from .requirements import largest_bit_si
    model = MotorModel.from_data(**values)
    if temperature is not None:
        model = model.with_(temperature=temperature)
    speed, supply, exhaust = _design_point()
    run = model.simulate(speed, supply, exhaust, rtol=1e-5, periodic_tol=1e-4, points=361, warn=False)
    granite = rocks()["sierra_white"].ucs.to("Pa").m
    bit = largest_bit_si(run.mean_torque.to("N*m").m, granite, Q_(0.1, "in").to("m").m)
    return {"mean torque": run.mean_torque.to("ft*lbf").m,
            "flow ratio": float(run.ideal_flow / run.mean_supply_flow),
            "torque ratio": float(run.mean_torque / run.ideal_torque),
            "power ratio": float(run.shaft_power / run.hydraulic_power),
            "peak pressure": run.max_pressure.to("psi").m, "torque ripple": run.ripple,
            "largest bit": Q_(bit, "m").to("in").m}


def rotary_outputs(**values) -> dict:
    """The rotary motor of the data files (two modules, :class:`pmcalc.control_volume.RotaryMotorModel`) with ``values``
    overriding its design values, solved by its control volume at the design point: the outputs of
    :data:`ROTARY_OUTPUTS` (torque in ft*lbf), the efficiencies as the ratios :func:`axial_outputs` gives."""
    from .control_volume.rotary import RotaryMotorModel
    model = RotaryMotorModel.from_data(**values)
    speed, supply, exhaust = _design_point()
    run = model.simulate(speed, supply, exhaust, rtol=1e-5, periodic_tol=1e-4, points=361, warn=False)
    return {"mean torque": run.mean_torque.to("ft*lbf").m,
            "flow ratio": float(run.ideal_flow / run.mean_supply_flow),
            "torque ratio": float(run.mean_torque / run.ideal_torque),
            "power ratio": float(run.shaft_power / run.hydraulic_power)}


def inputs_hash(kind: str, samples: int, seed: int, replicates: int = 1) -> str:
    """A hash of what a precomputed study depends on: the numbers of the data files it reads (their
    :func:`pmcalc.core.data.fingerprint`: a corrected reason or citation leaves the study valid, a changed value makes
    it stale), its sample count, seed and replicates."""
    h = hashlib.sha256((f"{kind}:{samples}:{seed}" + (f":{replicates}" if replicates != 1 else "")).encode())
    h.update(fingerprint(*FILES[kind]).encode())
    return h.hexdigest()[:16]


def study(kind: str, samples: int, *, temperature=None, executor=None, store=None, seed: int = 0, progress=None,
          replicates: int = 1):
    """The Sobol' study of ``kind`` ("axial", at ``temperature``, or "rotary": the control volume at 20 C) with
    ``samples`` base samples: one (:func:`pmcalc.uncertainty.sobol`, ``store`` a file) or, with ``replicates`` of two
    or more, that many of independent scrambles (:func:`pmcalc.uncertainty.replicated`, ``store`` a folder), whose
    intervals are the report's."""
    if kind == "axial":
        function, parameters = (partial(axial_outputs, temperature) if temperature is not None else axial_outputs,
                                axial_parameters())
    elif kind == "rotary":
        function, parameters = rotary_outputs, rotary_parameters()
    else:
        raise ValueError(f"kind = {kind!r} is not one of 'axial' and 'rotary'")
    if replicates == 1:
        return sobol(function, parameters, samples, executor=executor, store=store, seed=seed, progress=progress)
    return replicated(function, parameters, samples, replicates, executor=executor, store=store, seed=seed,
                      progress=progress)
