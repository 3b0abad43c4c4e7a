"""An ipywidgets explorer of the control-volume model: it re-solves the periodic steady state on each change.

Speed, differential pressure, valve timing advance, port area, clearance and temperature in;
the chamber pressures of one module, the supply flow and the rotor torque of the motor out, with
the means and efficiencies. The lines are updated in place. The re-solve uses a looser solver
tolerance than the chapter (rtol 1e-5; the chapter's convergence table shows what it costs).
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from ...control_volume import MotorModel, Run, SolverError, design
from ...core.units import Q_, sigfig
from .base import Explorer, fit_limits, html_error, html_table, slider


def _pct(x) -> str:
    return "–" if x is None else f"{100 * x:.1f} %"


class ControlVolumeExplorer(Explorer):
    """Widgets in, a re-solved operating point out. ``draw=False`` skips the figure (fast tests)."""

    figsize = (11, 6.0)

    def __init__(self, model: MotorModel | None = None, draw: bool = True, rtol: float = 1e-5):
        d = design()
        self.model = model or MotorModel.from_data()
        self.rtol = rtol
        controls = {
            "rotary_speed": slider(d["rotary_speed"].value.to("rpm").m, 50.0, 600.0, 10.0, "rotary speed [rpm]"),
            "differential_pressure": slider(d["differential_pressure"].value.to("psi").m, 100.0, 1500.0, 50.0,
                                            "differential pressure [psi]"),
            "valve_advance": slider(self.model.valve_advance.to("deg").m, -6.0, 6.0, 0.5, "valve advance [deg]"),
            "port_area": slider(self.model.port_area.to("in**2").m, 0.05, 1.0, 0.05, "port area [in^2]"),
            "clearance": slider(self.model.clearance.to("in").m * 1000, 0.0, 3.0, 0.1, "clearance [0.001 in]"),
            "temperature": slider(self.model.temperature.to("degC").m, 20.0, 300.0, 10.0, "temperature [C]"),
        }
        super().__init__(controls, draw)
        self._lines = {}
        if draw:
            ax_p, ax_q, ax_t = self.fig.subplots(3, 1, sharex=True)
            self.axes = (ax_p, ax_q, ax_t)
            (self._lines["P_A"],) = ax_p.plot([], [], label="chamber A")
            (self._lines["P_B"],) = ax_p.plot([], [], ls="--", label="chamber B")
            (self._lines["Q"],) = ax_q.plot([], [], color="k")
            (self._lines["T"],) = ax_t.plot([], [], color="k")
            ax_p.set_ylabel("pressure, module 1 [psi]")
            ax_q.set_ylabel("supply flow [gpm]")
            ax_t.set(ylabel="rotor torque [ft·lbf]", xlabel="rotor angle [deg]", xlim=(0, 360))
            ax_p.legend(fontsize=7, loc="upper right")
            for ax in self.axes:
                ax.grid(True, alpha=0.3)
            self.fig.tight_layout()
            self.animate(*self._lines.values())
            self._message = self.no_solution(ax_q)
            self.keep_on_top(ax_p.get_legend())
        self.result: Run | None = None
        self.error = ""
        self.observe()
        self.update()

    def _model(self) -> MotorModel:
        c = self.controls
        return replace(self.model, valve_advance=Q_(c["valve_advance"].value, "deg"),
                       port_area=Q_(c["port_area"].value, "in**2"), clearance=Q_(c["clearance"].value / 1000, "in"),
                       temperature=Q_(c["temperature"].value, "degC"))

    def update(self):
        """Re-solve at the controls' values, refresh the readout and the lines."""
        c = self.controls
        pe = design()["exhaust_pressure"].value
        try:
            # A cold start (a quarter-period warm-up, then one verified half-period) is cheaper than a warm
            # start from the last solution for a slider step: 51 against 62 ms for 10 rpm.
            self.result = self._model().simulate(Q_(c["rotary_speed"].value, "rpm"),
                                                 pe + Q_(c["differential_pressure"].value, "psi"), pe,
                                                 rtol=self.rtol, periodic_tol=1e-4, warn=False)  # shown: BRAKE
            self.error = ""
        except (ValueError, SolverError) as exc:
            self.result, self.error = None, str(exc)
        self.readout.value = self._html()
        if self._draw:
            self.show_solution(self.result is not None, self._message)
        if self._draw and self.result is not None:
            r = self.result
            th = r.theta.to("deg").m
            P = r.chamber_pressure.to("psi").m
            self._lines["P_A"].set_data(th, P[0])
            self._lines["P_B"].set_data(th, P[1])
            self._lines["Q"].set_data(th, r.supply_flow.to("gpm").m)
            self._lines["T"].set_data(th, r.torque.to("ft*lbf").m)
            for ax, lines in zip(self.axes, (("P_A", "P_B"), ("Q",), ("T",)), strict=True):
                y = np.concatenate([self._lines[k].get_ydata() for k in lines])
                fit_limits(ax, float(y.min()), float(y.max()))
        self.refresh()

    def _html(self) -> str:
        if self.result is None:
            return html_error(self.error)
        r = self.result
        rows = [("mean torque", f"{r.mean_torque.to('ft*lbf').m:.1f} ft&middot;lbf (ripple {100 * r.ripple:.1f} %)"),
                ("mean supply flow", f"{r.mean_supply_flow.to('gpm').m:.2f} gpm"),
                ("regime", "motor" if r.regime == "motor" else "BRAKE: the ports cannot feed the chambers"),
                ("efficiency", f"volumetric {_pct(r.volumetric_efficiency)}, mechanical "
                               f"{_pct(r.mechanical_efficiency)}, overall {_pct(r.efficiency)}"),
                ("chamber pressure", f"{r.min_pressure.to('psi').m:.0f} to {r.max_pressure.to('psi').m:.0f} psi"
                                     + (f" (cavitates: up to {r.max_cavity_volume.to('in**3').m:.3f} in&sup3; of "
                                        "vapour and gas)" if r.cavitation else "")),
                ("gaps", ", ".join(f"{k} Re {v:.0f} ({r.gap_regimes[k]})" for k, v in r.gap_reynolds.items()))]
        return html_table(rows)

    def summary(self) -> str:
        if self.result is None:
            return f"no solution: {self.error}"
        r = self.result
        return (f"mean torque {sigfig(r.mean_torque.to('ft*lbf').m)} ft·lbf, ripple {sigfig(100 * r.ripple, 3)} %, "
                f"mean flow {sigfig(r.mean_supply_flow.to('gpm').m)} gpm, overall efficiency "
                f"{'–' if r.efficiency is None else sigfig(r.efficiency, 3)} ({r.regime})")
