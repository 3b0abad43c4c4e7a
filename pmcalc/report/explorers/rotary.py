"""An ipywidgets configurator of the rotary piston module (paper sec. 6).

Harmonics, blades, stroke, lead angle, friction, flow and differential pressure in;
displacement, mean speed and torque, the efficiencies and the torque of one and two
phased modules out. Changing the harmonics or the blades resets the stroke to the packing
limit and the lead angle to the one that keeps the design's maximum pressure angle
(:meth:`pmcalc.rotary.RotaryModule.configured`); both can then be moved. A configuration
that cannot be built (blades that do not fit, a stroke past the packing limit, a lead angle
at self-locking) is reported in the readout, not raised. The figure's lines are updated in
place.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ...axial_module import Motor
from ...core.units import Q_, sigfig
from ...rotary import MotorStats, RotaryModule, design, motor_stats
from .base import Explorer, fit_limits, html_error, html_table, slider


@dataclass(frozen=True)
class RotaryResult:
    module: RotaryModule
    flow_rate: object
    differential_pressure: object
    speed: object
    torque: object
    two_modules: MotorStats


class RotaryExplorer(Explorer):
    """Widgets in, the rotary module's numbers out. ``draw=False`` skips the figure (fast tests)."""

    figsize = (10, 3.6)

    def __init__(self, draw: bool = True):
        d = design()
        base = RotaryModule.from_data()
        controls = {
            "harmonics": slider(base.harmonics, 1, 6, 1, "harmonics n", integer=True),
            "blades": slider(base.blades, 1, 6, 1, "blades n_b", integer=True),
            "stroke": slider(round(base.stroke.to("deg").m, 2), 5.0, 340.0, 0.05, "stroke alpha [deg]"),
            "lead_angle": slider(round(base.lead_angle.to("deg").m, 2), 5.0, 85.0, 0.05, "lead angle [deg]"),
            "friction": slider(float(d["friction"].value.m), 0.0, 0.3, 0.01, "friction mu"),
            "flow_rate": slider(100.0, 5.0, d["max_flow_rate"].value.to("gpm").m, 5.0, "flow rate [gpm]"),
            "differential_pressure": slider(d["differential_pressure"].value.to("psi").m, 50.0,
                                            d["max_differential_pressure"].value.to("psi").m, 50.0,
                                            "differential pressure [psi]"),
        }
        super().__init__(controls, draw)
        self._lines = {}
        if draw:
            self.ax = self.fig.subplots()
            for k in (1, 2):
                (self._lines[k],) = self.ax.plot([], [], label=f"{k} module{'s' if k > 1 else ''}")
            self.ax.axhline(0, color="0.4", lw=0.6)
            self.ax.set(xlabel="rotor angle [deg]", ylabel="rotor torque [ft·lbf]")
            self.ax.grid(True, alpha=0.3)
            self.ax.legend(fontsize=8, loc="upper right")
            self.ax.set_title("one rise-return period")
            self._note = self.ax.text(0.01, 0.97, "", transform=self.ax.transAxes, va="top", fontsize=8)
            self.fig.tight_layout()
            self.animate(*self._lines.values(), self._note)
            self._message = self.no_solution(self.ax, "no configuration: see the message")
            self.keep_on_top(self.ax.get_legend())
        self.result: RotaryResult | None = None
        self.error = ""
        self._holding = False
        self.observe(self._on_change)
        self.update()

    def _on_change(self, change):
        if self._holding:
            return
        c = self.controls
        if change["owner"] in (c["harmonics"], c["blades"]):
            try:
                m = RotaryModule.from_data(harmonics=c["harmonics"].value, blades=c["blades"].value)
            except ValueError as exc:
                self.result, self.error = None, str(exc)
                self.readout.value = self._html()
                if self._draw:
                    self.show_solution(False, self._message)
                self.refresh()
                return
            self._holding = True
            try:
                c["stroke"].value = round(m.stroke.to("deg").m, 2)
                c["lead_angle"].value = round(m.lead_angle.to("deg").m, 2)
            finally:
                self._holding = False
        self.update()

    def _module(self) -> RotaryModule:
        c = self.controls
        return RotaryModule.from_data(harmonics=c["harmonics"].value, blades=c["blades"].value,
                                      stroke=Q_(c["stroke"].value, "deg"), lead_angle=Q_(c["lead_angle"].value, "deg"),
                                      friction=c["friction"].value, screw_friction=c["friction"].value)

    def update(self):
        """Recompute from the controls, refresh the readout and the figure."""
        c = self.controls
        q, dp = Q_(c["flow_rate"].value, "gpm"), Q_(c["differential_pressure"].value, "psi")
        try:
            m = self._module()
            self.result = RotaryResult(m, q, dp, m.speed(q), m.torque(dp), motor_stats(m, 2, dp))
            self.error = ""
        except ValueError as exc:
            self.result, self.error = None, str(exc)
        self.readout.value = self._html()
        if self._draw:
            self.show_solution(self.result is not None, self._message)
            if self.result is not None:
                self._plot()
        self.refresh()

    def _plot(self):
        m, dp = self.result.module, self.result.differential_pressure
        beta = m.cam.rise_angle.to("deg").m
        th = Q_(np.linspace(0, 2 * beta, 241), "deg")
        for k, line in self._lines.items():
            line.set_data(th.m, Motor(m.ring_module, k).torque(th, dp).to("ft*lbf").m)
        if self.ax.get_xlim() != (0, 2 * beta):
            self.ax.set_xlim(0, 2 * beta)
        y = np.concatenate([line.get_ydata() for line in self._lines.values()])
        fit_limits(self.ax, float(y.min()), float(y.max()))
        self._note.set_text(f"{sigfig(dp.to('psi').m)} psi")

    def _html(self) -> str:
        if self.result is None:
            return html_error(self.error)
        r = self.result
        m = r.module
        rows = [
            ("displacement D", f"{m.displacement.to('in**3/rev').m:.2f} in&sup3;/rev"),
            ("ring stroke, phi_max", f"{m.ring_stroke.to('in').m:.3f} in, {m.max_pressure_angle.to('deg').m:.1f} deg"),
            ("mean speed", f"{r.speed.to('rpm').m:.0f} rpm at {r.flow_rate.to('gpm').m:.0f} gpm"),
            ("mean torque", f"{r.torque.to('ft*lbf').m:.1f} ft&middot;lbf at "
                            f"{r.differential_pressure.to('psi').m:.0f} psi"),
            ("efficiency", f"screw {100 * m.screw_efficiency:.1f} %, harmonic drive "
                           f"{100 * m.harmonic_drive_efficiency():.1f} %"),
            ("two modules", f"mean {r.two_modules.mean.to('ft*lbf').m:.1f}, rms {r.two_modules.rms.to('ft*lbf').m:.1f} "
                            f"ft&middot;lbf, ripple {100 * r.two_modules.ripple:.1f} %"),
        ]
        return html_table(rows)

    def summary(self) -> str:
        """The configurator's numbers as text (3-4 significant digits)."""
        if self.result is None:
            return f"no configuration: {self.error}"
        r = self.result
        m = r.module
        return (f"n = {m.harmonics}, {m.blades} blades, stroke {sigfig(m.stroke.to('deg').m, 4)} deg, lead angle "
                f"{sigfig(m.lead_angle.to('deg').m, 3)} deg, mu = {sigfig(m.friction)} -> D = "
                f"{sigfig(m.displacement.to('in**3/rev').m)} in^3/rev, {sigfig(r.speed.to('rpm').m)} rpm at "
                f"{sigfig(r.flow_rate.to('gpm').m)} gpm, {sigfig(r.torque.to('ft*lbf').m)} ft·lbf at "
                f"{sigfig(r.differential_pressure.to('psi').m)} psi; two modules: rms "
                f"{sigfig(r.two_modules.rms.to('ft*lbf').m)} ft·lbf, ripple {sigfig(100 * r.two_modules.ripple, 3)} %")
