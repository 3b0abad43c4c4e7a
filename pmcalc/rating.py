"""A rating for every motor: the largest continuous differential pressure at a temperature, the check that binds
it, and the torque and speed there.

- A **piston motor** (:class:`pmcalc.control_volume.MotorModel` of any module count, or
  :class:`pmcalc.control_volume.RotaryMotorModel`) is rated by its strength (:mod:`pmcalc.strength`, the one set of
  checks): the largest differential pressure at which every check holds on the control-volume solution at the
  rated speed, its loads the peaks over the revolution (the ball's force, the rotor's torque, the chambers'
  pressure), its allowables at the temperature. The worst check's ratio grows with the pressure, so Brent's method
  finds where it reaches 1 (:func:`pmcalc.strength.max_pressure_for`), bracketed from the quasi-static estimate.
- The **PDM** is rated as its maker rates it: its maximum continuous (operating) differential pressure of
  ``data/pdm_models.toml``, at temperatures up to its elastomer's limit (``pdm_elastomer_temperature``,
  ``data/strength.toml``); above it the PDM has no rating (pressure zero, the elastomer binding).

The speed a piston motor is rated at is the design's 200 rpm (``data/control_volume.toml``) unless given; its
loads change little with speed below the ports' braking speed (the throttling lowers the peaks).

>>> from pmcalc import Q_
>>> from pmcalc.pdm import load
>>> r = rating(load("288-56-3"), Q_(20, "degC"))
>>> round(r.pressure.to("psi").m), r.binding
(300, "the maker's operating differential pressure")
>>> rating(load("288-56-3"), Q_(300, "degC")).rated
False
"""

from __future__ import annotations

from dataclasses import dataclass

import pint

from . import strength
from .control_volume import design as cv_design
from .core.quantities import arg, speed
from .core.units import Q_, sigfig
from .pdm import PDM

__all__ = ["Rating", "rated", "rating", "rating_si"]


@dataclass(frozen=True)
class Rating:
    """A motor's rating at one temperature: the largest continuous differential ``pressure`` (psi), the check that
    binds there (``binding``), the mean ``torque`` (ft*lbf) and the ``speed`` (rpm) at it, and the ``checks`` (a
    tuple of :class:`pmcalc.strength.Check`; empty for the PDM) there. ``rated`` is False where the motor cannot
    run at the temperature at all."""

    motor: str
    temperature: pint.Quantity
    pressure: pint.Quantity
    binding: str
    torque: pint.Quantity
    speed: pint.Quantity
    checks: tuple = ()

    @property
    def rated(self) -> bool:
        return self.pressure.to("psi").m > 0

    def __repr__(self) -> str:
        return f"<Rating {self}>"

    def __str__(self) -> str:
        t = sigfig(self.temperature.to("degC").m)
        if not self.rated:
            return f"{self.motor} at {t} C: not rated ({self.binding})"
        return (f"{self.motor} at {t} C: {sigfig(self.pressure.to('psi').m)} psi ({self.binding}), "
                f"{sigfig(self.torque.to('ft*lbf').m)} ft*lbf at {sigfig(self.speed.to('rpm').m)} rpm")


def _name(motor) -> str:
    if isinstance(motor, PDM):
        return f"PDM {motor.name}"
    if hasattr(motor, "rotary"):
        m = motor.rotary
        return f"rotary motor, {motor.modules} modules ({m.harmonics} harmonics, {m.blades} blades)"
    return f"axial motor, {motor.modules} modules"


def _pdm_rating(motor: PDM, temperature: pint.Quantity) -> Rating:
    limit = strength.materials()["pdm_elastomer_temperature"].value
    flow = motor.flow_max
    if temperature.to("degC").m > limit.to("degC").m:
        return Rating(_name(motor), temperature, Q_(0.0, "psi"),
                      f"elastomer above its {sigfig(limit.to('degC').m)} C limit", Q_(0.0, "ft*lbf"), Q_(0.0, "rpm"))
    dp = motor.operating_differential_pressure
    return Rating(_name(motor), temperature, dp.to("psi"), "the maker's operating differential pressure",
                  motor.torque(dp).to("ft*lbf"), motor.speed(flow, dp).to("rpm"))


def rating_si(model, omega: float, P_e: float, *, high: float | None = None) -> tuple[float, str, object]:
    """The piston motor's rating on SI floats: (dp in Pa, the binding check's name, the control-volume
    :class:`~pmcalc.control_volume.Run` at it) at the rotor speed ``omega`` (rad/s) over the exhaust ``P_e`` (Pa,
    absolute), at the model's own temperature. ``high`` (Pa) bounds the search (default 5000 psi)."""
    runs: dict[float, object] = {}

    def solve(dp: float):
        if dp not in runs:
            near = min(runs, key=lambda p: abs(p - dp)) if runs else None
            runs[dp] = model.simulate(Q_(omega, "rad/s"), Q_(P_e + dp, "Pa"), Q_(P_e, "Pa"), rtol=1e-6,
                                      periodic_tol=1e-6, points=721, warn=False,
                                      start=None if near is None else runs[near])
        return runs[dp]

    def checks(dp_q):
        dp = float(dp_q.to("Pa").m)
        return strength.run_checks(model, solve(dp), Q_(P_e + dp, "Pa"), Q_(P_e, "Pa"))

    hi = float(Q_(strength.PRESSURE_BRACKET, "psi").to("Pa").m) if high is None else float(high)
    # The bracket: from the quasi-static estimate (axial) or the design's pressure, halved and doubled until the
    # worst ratio straddles 1 (a control-volume solve is some 30 ms: a dozen solves in all).
    guess = float(cv_design()["differential_pressure"].value.to("Pa").m)
    if not hasattr(model, "rotary"):
        qs, _ = strength.max_pressure_for(lambda dp: strength.quasi_static_checks(model, dp, Q_(P_e, "Pa")),
                                          Q_(hi, "Pa"))
        guess = max(float(qs.to("Pa").m), 1e5)
    worst = lambda dp: max(c.ratio for c in checks(Q_(dp, "Pa")))  # noqa: E731
    lo, up = 0.8 * guess, 1.25 * guess
    while lo > 1e4 and worst(lo) > 1:
        lo, up = lo / 2, lo
    while up < hi and worst(up) <= 1:
        lo, up = up, min(2 * up, hi)
    dp, binding = strength.max_pressure_for(checks, Q_(min(up, hi), "Pa"), Q_(min(lo, up), "Pa"))
    dp_pa = float(dp.to("Pa").m)
    return dp_pa, binding, solve(dp_pa) if dp_pa > 0 else None


def rating(motor, temperature=None, *, rotary_speed=None, exhaust_pressure=None) -> Rating:
    """The ``motor``'s rating at ``temperature`` (a quantity; default the model's own, or 20 C for the PDM).

    ``motor`` is a :class:`pmcalc.pdm.PDM`, a :class:`pmcalc.control_volume.MotorModel` or a
    :class:`pmcalc.control_volume.RotaryMotorModel`. A piston motor is rated at ``rotary_speed`` (default the
    design's 200
    rpm) over ``exhaust_pressure`` (absolute; default the design's 2000 psi) by :func:`rating_si`; its torque is
    the control volume's mean there. Just above the rating the binding check fails; at and below it every check
    holds.
    """
    if isinstance(motor, PDM):
        t = Q_(20.0, "degC") if temperature is None else temperature
        arg(t, "temperature", "T_f", low=0.0)
        return _pdm_rating(motor, t)
    if not hasattr(motor, "simulate"):
        raise TypeError(f"motor = {motor!r} is not a PDM, a MotorModel or a RotaryMotorModel")
    model = motor if temperature is None else motor.with_(temperature=temperature)
    d = cv_design()
    omega = float(speed(d["rotary_speed"].value if rotary_speed is None else rotary_speed))
    if not omega > 0:
        raise ValueError(f"rotary_speed = {sigfig(Q_(omega, 'rad/s').to('rpm').m)} rpm is outside the valid range "
                         "(0, inf) rpm: a rating is at a running speed")
    P_e = float(arg(d["exhaust_pressure"].value if exhaust_pressure is None else exhaust_pressure,
                    "exhaust_pressure", "P_e"))
    dp, binding, run = rating_si(model, omega, P_e)
    torque = run.mean_torque.to("ft*lbf") if run is not None else Q_(0.0, "ft*lbf")
    checks = tuple(strength.run_checks(model, run, Q_(P_e + dp, "Pa"), Q_(P_e, "Pa"))) if run is not None else ()
    temp = model.value("temperature") if hasattr(model, "rotary") else model.temperature
    return Rating(_name(model), Q_(temp).to("degC"), Q_(dp, "Pa").to("psi"), binding, torque,
                  Q_(omega, "rad/s").to("rpm"), checks)


def rated(model, temperature=None, **kwargs):
    """``model`` (a piston motor) carrying its rating at ``temperature`` (:func:`rating`; ``kwargs`` as there): each
    of its runs then gives its differential pressure over the rating (``Run.rating_ratio``) and warns
    (``ValidityWarning``) above it.

    >>> from pmcalc import Q_
    >>> from pmcalc.control_volume import MotorModel
    >>> m = rated(MotorModel.from_data())
    >>> round(m.rated_pressure.to("psi").m)
    488
    >>> run = m.simulate(Q_(200, "rpm"), 0.95 * m.rated_pressure + Q_(2000, "psi"), Q_(2000, "psi"))
    >>> round(run.rating_ratio, 6), run.laws["inside its rating"]
    (0.95, True)
    """
    if not hasattr(model, "simulate"):
        raise TypeError(f"model = {model!r} is not a piston motor (a MotorModel or a RotaryMotorModel)")
    r = rating(model, temperature, **kwargs)
    return model.with_(rated_pressure=r.pressure, **({} if temperature is None else {"temperature": temperature}))
