"""Both motors on the same physics (issue 18): the axial and the rotary motor solved by the same control volume,
fed a flow as a drillstring feeds them, on water and on drilling mud, and the pressure each needs for a torque.

- :func:`at_flow`: the periodic state at the rotor speed where the motor draws a given flow (the pumps set the
  flow; the speed follows);
- :func:`fluid_comparison`: motors x fluids x temperatures at one flow and differential pressure, each row with
  the numbers that decide its laws (the gaps' and ports' Reynolds numbers against their critical values), and a
  mud past its data's temperature refused with the reason;
- :func:`pressure_for_torque`: the differential pressure at which a motor's mean, or its least, torque over the
  cycle reaches a requirement.

Any :class:`pmcalc.control_volume.ChamberMotor` (the axial :class:`~pmcalc.control_volume.MotorModel`, the rotary
:class:`~pmcalc.control_volume.RotaryMotorModel`) is accepted; the sweeps take any ``concurrent.futures.Executor``.
"""

from __future__ import annotations

import math
from concurrent.futures import Executor
from dataclasses import dataclass

import pint

from .control_volume import ChamberMotor, Run, SolverError
from .core.quantities import arg
from .core.units import Q_, sigfig

__all__ = ["FluidRow", "at_flow", "block_diagram_study", "fluid_comparison", "pressure_for_torque"]


def at_flow(model: ChamberMotor, flow_rate, differential_pressure, exhaust_pressure, *, rtol: float = 1e-6,
            tol: float = 1e-4, max_iter: int = 20) -> Run:
    """The periodic steady state at the speed where ``model`` draws ``flow_rate`` across ``differential_pressure``.

    The flow a motor draws is its displacement's D N / 2 pi plus a leakage that changes slowly with speed, so the
    speed is found by the fixed-slope iteration N <- N + 2 pi (Q - Q(N)) / D from the ideal speed 2 pi Q / D: each
    step removes the leakage's error to the leak's own (small) change with speed. Stops when the drawn flow is
    within ``tol`` of ``flow_rate``; raises SolverError (naming the flow) when it is not reached in ``max_iter``
    steps or the motor brakes (the flow cannot turn it against its own losses at that pressure).
    """
    q = float(arg(flow_rate, "flow_rate", "Q"))
    dp = float(arg(differential_pressure, "differential_pressure", "Delta_p_m"))
    pe = float(arg(exhaust_pressure, "exhaust_pressure", "P_e"))
    D = float(model.displacement.to("m**3/turn").m)  # the motor's, per revolution
    omega = 2 * math.pi * q / D
    run = None
    for _ in range(max_iter):
        run = model.simulate(Q_(omega, "rad/s"), Q_(pe + dp, "Pa"), Q_(pe, "Pa"), rtol=rtol, points=721, warn=False,
                             start=run)
        drawn = float(run.mean_supply_flow.to("m**3/s").m)
        if abs(drawn - q) <= tol * q:
            return run
        omega += 2 * math.pi * (q - drawn) / D
        if omega <= 0:
            break
    raise SolverError(f"flow_rate = {sigfig(Q_(q, 'm**3/s').to('gpm').m)} gpm: no speed draws it across "
                      f"{sigfig(Q_(dp, 'Pa').to('psi').m)} psi (the leakage takes it all, or {max_iter} steps did not "
                      "converge)")


@dataclass(frozen=True)
class FluidRow:
    """One motor on one fluid at one temperature, fed one flow: its run's key numbers, or why it is refused."""

    motor: str
    fluid: str
    temperature: pint.Quantity
    run: Run | None
    refused: str = ""

    @property
    def laws_hold(self) -> bool:
        """The gaps laminar where their law is the laminar one (a mud's), the ports' jets turbulent (eq. 25)."""
        r = self.run
        if r is None:
            return False
        mud = self.fluid != "water"
        gaps = all(v == "laminar" for v in r.gap_regimes.values()) if mud else True
        return gaps and r.laws["ports incompressible"] and r.laws["ports' jets turbulent"]


def _one(args):
    name, model, fluid, temperature, flow_rate, dp, pe = args
    label = fluid if isinstance(fluid, str) else fluid.name
    try:
        m = model.with_(fluid=fluid, temperature=temperature)
        return FluidRow(name, label, temperature, at_flow(m, flow_rate, dp, pe))
    except (ValueError, SolverError) as exc:
        return FluidRow(name, label, temperature, None, str(exc))


def fluid_comparison(motors: dict, fluids, temperatures, flow_rate, differential_pressure, exhaust_pressure,
                     executor: Executor | None = None) -> list[FluidRow]:
    """Every motor (name -> ChamberMotor) on every fluid (``"water"``, a mud's name or a DrillingMud) at every
    temperature, fed ``flow_rate`` across ``differential_pressure`` (:func:`at_flow`). A mud asked past the
    temperature its data hold for is a row with ``run = None`` and the reason in ``refused``."""
    jobs = [(name, model, fluid, t, flow_rate, differential_pressure, exhaust_pressure)
            for name, model in motors.items() for fluid in fluids for t in temperatures]
    runner = executor.map if executor is not None else map
    return list(runner(_one, jobs))


def pressure_for_torque(model: ChamberMotor, torque, rotary_speed, exhaust_pressure, *, statistic: str = "mean",
                        high=None, rtol: float = 1e-3) -> tuple[pint.Quantity, Run] | tuple[None, None]:
    """The differential pressure at which the motor's ``statistic`` ("mean" or "minimum") torque over the cycle at
    ``rotary_speed`` reaches ``torque``, by the secant method on dp (the torque is nearly linear in it), to ``rtol``
    of the torque; (None, None) when even ``high`` (default 3000 psi) does not reach it."""
    if statistic not in ("mean", "minimum"):
        raise ValueError(f"statistic = {statistic!r} is not one of 'mean' and 'minimum'")
    target = float(arg(torque, "torque", "T_bar"))
    pe = float(arg(exhaust_pressure, "exhaust_pressure", "P_e"))
    top = float(arg(Q_(3000, "psi") if high is None else high, "high", "Delta_p_m"))

    def value(dp):
        run = model.simulate(rotary_speed, Q_(pe + dp, "Pa"), Q_(pe, "Pa"), rtol=1e-6, points=721, warn=False)
        t = run.mean_torque if statistic == "mean" else run.torque.min()
        return float(t.to("N*m").m) - target, run

    x0, x1 = 0.25 * top, top
    f1, run1 = value(x1)
    if f1 < 0:
        return None, None
    f0, _ = value(x0)
    for _ in range(30):
        if abs(f1) <= rtol * target:
            return Q_(x1, "Pa").to("psi"), run1
        x2 = min(top, max(1e3, x1 - f1 * (x1 - x0) / (f1 - f0)))
        x0, f0 = x1, f1
        x1 = x2
        f1, run1 = value(x1)
    raise SolverError(f"torque = {sigfig(Q_(target, 'N*m').to('ft*lbf').m)} ft*lbf: the secant on dp did not "
                      "converge in 30 steps")


def block_diagram_study(model, rotary_speed, differential_pressures, exhaust_pressure,
                        executor: Executor | None = None) -> dict:
    """What the losses take from a rotary motor: at one speed and each differential pressure, chapter 6's block
    diagram (lossless, dp D / 2 pi and Q = D N; with its screw and harmonic drive efficiencies, eta_ps eta_hd) beside
    the control volume's mean and least torque, its drawn flow, and its losses by kind (hp). ``model`` is a
    :class:`pmcalc.control_volume.RotaryMotorModel`; ``executor`` any ``concurrent.futures.Executor``."""
    pe = float(arg(exhaust_pressure, "exhaust_pressure", "P_e"))
    dps = Q_(arg(differential_pressures, "differential_pressures", "Delta_p_m"), "Pa").to("psi").m.ravel()
    jobs = [(model, rotary_speed, float(dp), float(Q_(pe, "Pa").to("psi").m)) for dp in dps]
    runner = executor.map if executor is not None else map
    runs = list(runner(_block_point, jobs))
    omega = float(runs[0].rotary_speed.to("rad/s").m)
    block = [model.block_diagram_si(0.0, Q_(dp, "psi").to("Pa").m) for dp in dps]
    D = float(model.displacement.to("m**3/turn").m)
    return {
        "differential_pressure": Q_(dps, "psi"),
        "lossless_torque": Q_([b["torque"] for b in block], "N*m").to("ft*lbf"),
        "block_torque": Q_([b["mechanical_torque"] for b in block], "N*m").to("ft*lbf"),
        "mean_torque": Q_([r.mean_torque.to("ft*lbf").m for r in runs], "ft*lbf"),
        "min_torque": Q_([r.torque.min().to("ft*lbf").m for r in runs], "ft*lbf"),
        "ideal_flow": Q_(D * omega / (2 * math.pi), "m**3/s").to("gpm"),
        "supply_flow": Q_([r.mean_supply_flow.to("gpm").m for r in runs], "gpm"),
        "losses": {k: Q_([r.losses[k].to("hp").m for r in runs], "hp") for k in ("throttling", "leakage", "friction")},
        "shaft_power": Q_([r.shaft_power.to("hp").m for r in runs], "hp"),
        "efficiency": [r.efficiency for r in runs],
        "runs": runs,
    }


def _block_point(args):
    model, rotary_speed, dp, pe = args
    return model.simulate(rotary_speed, Q_(pe + dp, "psi"), Q_(pe, "psi"), points=721, warn=False)
