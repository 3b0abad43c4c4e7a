"""A positive displacement motor (PDM) model: the paper's yardstick (sec. 2, Fig. 3).

A Moineau motor turns one displacement volume D_m of fluid per output revolution.
Ideally the work of the pressure drop on that volume is the shaft work of one
revolution, D_m dp = 2 pi T; a real motor delivers a fraction eta_m of it (friction
of the rotor on the elastomer). Fluid that slips past the seal lines, more as the
differential pressure rises, does not turn the rotor:

    T   = eta_m D_m dp / (2 pi)          torque, linear in dp (a torque factor)
    Q_s = C_s dp                         slip flow, linear in dp (laminar leakage)
    N_m = (Q - Q_s) / D_m                speed
    P_m = 2 pi T N_m                     output power, eq. (4) of the paper
    P_h = Q dp                           hydraulic power
    eta = P_m / P_h                      overall efficiency (derived by sympy)

Motor parameters live in ``data/pdm_models.toml``; :func:`load` returns a motor
whose methods take and return quantities and refuse a flow or a differential
pressure outside the motor's rating unless asked to extrapolate.

References: Raymond, Part I, sec. 2 and Fig. 3; the oilfield relations
hp = T rpm / 5252 and hydraulic hp = Q dp / 1714 are eq. (4) and P_h in these units.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cache

import numpy as np
import pint

from .core.data import DataError, load_parameters, load_pdm_survey
from .core.quantities import arg, result, twin
from .core.units import Q_, sigfig
from .equations import numeric
from .equations.pdm import relations
from .equations.registry import NumericForm

__all__ = ["PDM", "RELATIONS", "load", "motors"]


RELATIONS = relations()


@cache
def _form(name: str, target: str) -> NumericForm:
    return NumericForm(RELATIONS[name], target)


# -- the quantity layer's arguments: the motor's own rating, unless asked to extrapolate -----------------------

def _differential_pressure(value, name, call):
    """Quantity (psi): differential pressure across the motor (Delta_p_m), valid [0, its stall differential
    pressure], or [0, inf) with ``extrapolate``"""
    motor = call.arguments["self"]
    stall = np.inf if call.arguments["extrapolate"] else motor.stall_differential_pressure.to("Pa").m
    return arg(value, name, "Delta_p_m", high=stall, high_inclusive=True)


def _flow_rate(value, name, call):
    """Quantity (gpm): flow rate through the motor (Q), valid [its minimum, its maximum flow], or (0, inf) with
    ``extrapolate``"""
    motor = call.arguments["self"]
    if call.arguments["extrapolate"]:
        return arg(value, name, "Q", low=0.0)
    return arg(value, name, "Q", low=motor.flow_min.to("m**3/s").m, low_inclusive=True,
               high=motor.flow_max.to("m**3/s").m, high_inclusive=True)


def _extrapolate(value, name) -> bool:
    """bool: whether to leave the motor's rating (its flow range and stall) for the symbols' own ranges"""
    if not isinstance(value, bool | np.bool_):
        raise TypeError(f"{name} = {value!r} is not a bool")
    return bool(value)


def _speed_out(n, call):
    """Quantity (rpm): output speed (N_m), refused where the slip takes all the flow"""
    if np.any(np.asarray(n) <= 0):  # the speed is the test itself: no second solve
        raise ValueError(f"motor {call.arguments['self'].name}: the slip at this differential pressure takes all "
                         f"the flow (flow_rate too low for differential_pressure): the rotor would not turn")
    return result(n, "N_m")


def _power_out(power, call):
    """Quantity (hp): shaft power (P_m), refused where the slip takes all the flow"""
    # the speed's own check: eq. (4)'s power is 0 at dp = 0 whether or not the rotor turns
    motor = call.arguments["self"]
    _speed_out(motor.speed_si(_flow_rate(call.arguments["flow_rate"], "flow_rate", call),
                              _differential_pressure(call.arguments["differential_pressure"], "differential_pressure",
                                                     call)), call)
    return result(power, "P_m")


def _efficiency_out(eta):
    """float: the overall efficiency (eta)"""
    eta = np.asarray(eta, dtype=float)
    return eta.item() if eta.ndim == 0 else eta


_RATED = dict(options=("extrapolate",), extrapolate=_extrapolate)


@dataclass(frozen=True)
class PDM:
    """A PDM: rating (flow range, operating and stall differential pressure) and model parameters.

    All attributes are quantities except ``name``, ``lobes``, ``stages`` and the
    dimensionless ``mechanical_efficiency``; ``provenance`` maps each parameter to
    its source or the reason it is assumed.
    """

    name: str
    outer_diameter: pint.Quantity
    lobes: str
    stages: float
    displacement: pint.Quantity
    mechanical_efficiency: float
    slip_coefficient: pint.Quantity
    flow_min: pint.Quantity
    flow_max: pint.Quantity
    operating_differential_pressure: pint.Quantity
    stall_differential_pressure: pint.Quantity
    provenance: dict = field(default_factory=dict, compare=False)

    def __post_init__(self):
        q_min = self.flow_min.to("gpm").m
        slip_at_stall = (self.slip_coefficient * self.stall_differential_pressure).to("gpm").m
        if q_min <= slip_at_stall:
            raise DataError(f"motor {self.name}: slip at stall ({sigfig(slip_at_stall)} gpm) is not "
                            f"below the minimum flow ({sigfig(q_min)} gpm): the motor would not turn")

    # -- SI core -----------------------------------------------------------------------------
    @property
    def parameters_si(self) -> dict:
        """D_m (m**3/rev), eta_m and C_s (m**3/(s Pa)): the model's parameters as SI floats."""
        return {"D_m": self.displacement.to("m**3/rev").m, "eta_m": self.mechanical_efficiency,
                "C_s": self.slip_coefficient.to("m**3/(s*Pa)").m}

    def torque_si(self, dp):
        """T = eta_m D_m dp / (2 pi) (N m) at dp (Pa)."""
        p = self.parameters_si
        return _form("torque", "T")(D_m=p["D_m"], eta_m=p["eta_m"], Delta_p_m=dp)

    def speed_si(self, q, dp):
        """N_m = (Q - C_s dp) / D_m (rev/s) at Q (m**3/s), dp (Pa)."""
        p = self.parameters_si
        return _form("speed", "N_m")(Q=q, C_s=p["C_s"], D_m=p["D_m"], Delta_p_m=dp)

    def output_power_si(self, q, dp):
        """P_m = 2 pi T N_m (W), eq. (4)."""
        return numeric(4, "P_m")(T=self.torque_si(dp), N_m=self.speed_si(q, dp))

    def hydraulic_power_si(self, q, dp):
        """P_h = Q dp (W)."""
        return _form("hydraulic power", "P_h")(Q=q, Delta_p_m=dp)

    def efficiency_si(self, q, dp):
        """eta = eta_m (1 - C_s dp / Q)."""
        p = self.parameters_si
        return _form("efficiency", "eta")(Q=q, C_s=p["C_s"], eta_m=p["eta_m"], Delta_p_m=dp)

    # -- the model (quantities; each a twin of its SI core, within the motor's rating) ---------------------
    @twin("torque_si", "T", differential_pressure=_differential_pressure, **_RATED)
    def torque(self, differential_pressure, *, extrapolate: bool = False):
        """Output torque at a differential pressure (ft*lbf); linear in dp through the origin."""

    @twin("speed_si", _speed_out, flow_rate=_flow_rate, differential_pressure=_differential_pressure, **_RATED)
    def speed(self, flow_rate, differential_pressure, *, extrapolate: bool = False):
        """Output speed (rpm): the flow less the slip at this dp, over the displacement."""

    @twin("output_power_si", _power_out, flow_rate=_flow_rate, differential_pressure=_differential_pressure,
          **_RATED)
    def output_power(self, flow_rate, differential_pressure, *, extrapolate: bool = False):
        """Shaft power (hp), eq. (4) with this motor's torque and speed."""

    @twin("hydraulic_power_si", "P_h", flow_rate=_flow_rate, differential_pressure=_differential_pressure, **_RATED)
    def hydraulic_power(self, flow_rate, differential_pressure, *, extrapolate: bool = False):
        """Hydraulic power delivered to the motor, Q dp (hp)."""

    @twin("efficiency_si", _efficiency_out, flow_rate=_flow_rate, differential_pressure=_differential_pressure,
          **_RATED)
    def efficiency(self, flow_rate, differential_pressure, *, extrapolate: bool = False):
        """Overall efficiency P_m / P_h = eta_m (1 - C_s dp / Q) (derived by sympy)."""

    @property
    def torque_factor(self) -> pint.Quantity:
        """Torque per unit differential pressure (ft*lbf/psi)."""
        return (self.torque(Q_(1.0, "psi"), extrapolate=True) / Q_(1.0, "psi")).to("ft*lbf/psi")

    @property
    def stall_torque(self) -> pint.Quantity:
        return self.torque(self.stall_differential_pressure)

    @property
    def operating_torque(self) -> pint.Quantity:
        return self.torque(self.operating_differential_pressure)


# -- loading and calibration -------------------------------------------------------------

def calibrate_efficiency(displacement, points) -> float:
    """Mechanical efficiency that fits torque points (dp, T) with T = eta_m D dp / (2 pi).

    Least squares through the origin: eta_m = 2 pi sum(T dp) / (D sum(dp^2)).
    """
    d = float(arg(displacement, "displacement", "D_m"))
    dp = np.array([float(arg(p, "differential_pressure", "Delta_p_m")) for p, _ in points])
    t = np.array([float(arg(t, "torque", "T")) for _, t in points])
    eta = 2 * np.pi * float(np.sum(t * dp)) / (d * float(np.sum(dp * dp)))
    if not 0 < eta <= 1:
        raise DataError(f"calibrated mechanical efficiency {eta:.3f} is outside (0, 1]: the assumed "
                        f"displacement {displacement:~P} is too small for the torque points")
    return eta


MODEL_KEYS = ("displacement", "slip_at_stall", "flow_min", "flow_max")


@cache
def motors() -> dict[str, PDM]:
    """Every motor of ``data/pdm_models.toml`` (entries named ``<motor>.<parameter>``).

    The cited rating (size, lobes, stages, operating and stall points) is the motor's
    row of ``data/pdm_survey.csv``; ``pdm_models.toml`` holds only what the model
    needs beyond it (displacement, flow range, slip), each with its provenance.
    """
    table = load_parameters("pdm_models.toml")
    survey = {row.name: row for row in load_pdm_survey()}
    out = {}
    for name in sorted({key.split(".", 1)[0] for key in table}):
        p = {k.split(".", 1)[1]: v for k, v in table.items() if k.startswith(name + ".")}
        missing = [k for k in MODEL_KEYS if k not in p]
        if missing:
            raise DataError(f"pdm_models.toml: motor {name!r} lacks {missing}")
        row = survey.get(name)
        rating = None if row is None else (row.operating_diff, row.operating_torque, row.stall_diff, row.stall_torque)
        if rating is None or any(v is None for v in rating):
            raise DataError(f"pdm_survey.csv: motor {name!r} needs a row with its operating and stall points")
        op_dp, op_t, stall_dp, stall_t = rating
        eta = calibrate_efficiency(p["displacement"].value, [(op_dp, op_t), (stall_dp, stall_t)])
        cited = f"{row.source}, {row.location}"
        out[name] = PDM(
            name=name, outer_diameter=row.outer_diameter, lobes=row.lobes, stages=row.stages,
            displacement=p["displacement"].value.to("gal/rev"), mechanical_efficiency=eta,
            slip_coefficient=(p["slip_at_stall"].value / stall_dp).to("gpm/psi"),
            flow_min=p["flow_min"].value.to("gpm"), flow_max=p["flow_max"].value.to("gpm"),
            operating_differential_pressure=op_dp.to("psi"), stall_differential_pressure=stall_dp.to("psi"),
            provenance={"rating": cited, **{k: v.provenance for k, v in p.items()}},
        )
    return out


def load(name: str) -> PDM:
    """The motor ``name`` from ``data/pdm_models.toml``, calibrated.

    >>> from pmcalc import Q_, pdm
    >>> motor = pdm.load("288-56-3")
    >>> round(motor.torque(Q_(300, "psi")).to("ft*lbf").m, 1)
    345.0
    """
    table = motors()
    try:
        return table[name]
    except KeyError:
        raise KeyError(f"no motor {name!r} in pdm_models.toml; known: {sorted(table)}") from None
