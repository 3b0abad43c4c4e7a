"""An ipywidgets explorer of the barrel cam and the torque of a module and a motor (paper sec. 4).

Law, harmonics, stroke, cam radius, friction and speed in (and the differential
pressure and the number of modules); the maximum pressure angle, the mean torque
of one module against dp D / (2 pi), the motor's mean, minimum and ripple and the
start-up verdict out. The explorer can be driven from Python (set a control's
``value``; ``result`` is recomputed), which is how the tests check it. The figure
is drawn only once the explorer is displayed.
"""

from __future__ import annotations

from dataclasses import dataclass

import ipywidgets as w
import numpy as np

from ... import forces
from ...axial_module import AxialModule, Motor, StartUp, TorqueStats, design
from ...core.units import Q_, sigfig
from ...kinematics import LAWS, cam, law_title
from .base import LAYOUT, STYLE, Explorer, fit_limits, html_error, html_table, slider


@dataclass(frozen=True)
class CamResult:
    """What the explorer computed for its current controls."""

    module: AxialModule
    modules: int
    differential_pressure: object
    rotary_speed: object
    max_pressure_angle: object
    mean_torque: object
    ideal_mean_torque: object
    motor: TorqueStats
    start: StartUp

    @property
    def efficiency(self) -> float:
        return float(self.mean_torque / self.ideal_mean_torque)


class CamExplorer(Explorer):
    """Widgets in, the module and motor numbers out. ``draw=False`` skips the figure (fast tests)."""

    def __init__(self, draw: bool = True):
        d = design()
        controls = {
            "law": w.Dropdown(options=[(law_title(k), k) for k in LAWS], value=d["law"].value,
                              description="cam law", style=STYLE, layout=LAYOUT),
            "harmonics": slider(int(d["harmonics"].value.m), 1, 4, 1, "harmonics m", integer=True),
            "stroke": slider(d["stroke"].value.to("in").m, 0.25, 3.0, 0.0625, "stroke S [in]"),
            "radius": slider(d["cam_radius"].value.to("in").m, 0.4, 1.1, 0.025, "cam radius r [in]"),
            "friction": slider(d["friction"].value.m, 0.0, 0.3, 0.01, "friction mu"),
            "speed": slider(d["rotary_speed"].value.to("rpm").m, 0.0, 3000.0, 50.0, "rotary speed [rpm]"),
            "differential_pressure": slider(d["differential_pressure"].value.to("psi").m, 100.0, 3000.0, 50.0,
                                            "differential pressure [psi]"),
            "modules": slider(2, 1, 4, 1, "modules", integer=True),
        }
        self._geometry = (d["liner_bore"].value, d["rotor_diameter"].value, d["piston_mass"].value)
        super().__init__(controls, draw)
        self.axes = self.fig.subplots(2, 2).ravel() if draw else None
        if draw:
            self._make_lines()
        self.result: CamResult | None = None
        self.error = ""
        self.observe()
        self.update()

    def _module(self) -> AxialModule:
        c = self.controls
        law_cam = cam(c["law"].value, Q_(c["stroke"].value, "in"), Q_(c["radius"].value, "in"),
                      c["harmonics"].value)
        bore, rotor, mass = self._geometry
        return AxialModule.from_geometry(law_cam, bore, rotor, mass, c["friction"].value)

    def update(self):
        """Recompute from the controls, refresh the readout and the figure."""
        c = self.controls
        dp, n = Q_(c["differential_pressure"].value, "psi"), Q_(c["speed"].value, "rpm")
        try:
            module = self._module()
            motor = Motor(module, c["modules"].value)
            self.result = CamResult(
                module=module, modules=c["modules"].value, differential_pressure=dp, rotary_speed=n,
                max_pressure_angle=module.cam.max_pressure_angle, mean_torque=module.mean_torque(dp, n),
                ideal_mean_torque=module.ideal_mean_torque(dp), motor=motor.stats(dp, n), start=motor.start_up(dp))
            self.error = ""
        except ValueError as exc:  # e.g. a wedged contact: show it rather than raise in a callback
            self.result, self.error = None, str(exc)
        self.readout.value = self._html()
        if self._draw:
            self._plot()
            self.refresh()

    def _html(self) -> str:
        if self.result is None:
            return html_error(self.error)
        r = self.result
        rows = [
            ("max pressure angle", f"{r.max_pressure_angle.to('deg').m:.1f} deg"),
            ("displacement D", f"{r.module.displacement.to('in**3/rev').m:.2f} in&sup3;/rev per module"),
            ("module mean torque", f"{r.mean_torque.to('ft*lbf').m:.1f} ft&middot;lbf "
                                   f"(ideal {r.ideal_mean_torque.to('ft*lbf').m:.1f}, {100 * r.efficiency:.1f} %)"),
            (f"motor of {r.modules}", f"mean {r.motor.mean.to('ft*lbf').m:.1f}, min "
                                      f"{r.motor.minimum.to('ft*lbf').m:.1f} ft&middot;lbf, ripple "
                                      f"{100 * r.motor.ripple:.1f} %"),
            ("start-up", "starts from every angle" if r.start.can_start else
             f"cannot start from {r.start.blocked.to('deg').m:.1f} deg per revolution"),
        ]
        return html_table(rows)

    def _make_lines(self):
        """The four panels and their moving artists, made once."""
        ax_z, ax_phi, ax_t, ax_m = self.axes
        self._th = np.linspace(0, 360, 721)
        lines = {}
        (lines["z"],) = ax_z.plot([], [])
        ax_z.set(ylabel="z [in]", title="displacement")
        (lines["phi"],) = ax_phi.plot([], [])
        self._band = ax_phi.axhspan(-1, 1, color="crimson", alpha=0.2, label="self-locking")
        ax_phi.set(ylabel="phi [deg]", title="pressure angle")
        ax_phi.legend(fontsize=7, loc="upper right")
        (lines["t"],) = ax_t.plot([], [], label="with friction and inertia")
        (lines["t0"],) = ax_t.plot([], [], ls="--", label="ideal")
        ax_t.set(ylabel="torque [ft·lbf]", title="one module")
        ax_t.legend(fontsize=7, loc="upper right")
        (lines["m"],) = ax_m.plot([], [])
        ax_m.set(ylabel="torque [ft·lbf]", title="the motor")
        self._motor_label = ax_m.text(0.01, 0.97, "", transform=ax_m.transAxes, va="top", fontsize=8)
        self._no_solution = ax_z.text(0.5, 0.5, "no solution: see the message", ha="center",
                                      transform=ax_z.transAxes, visible=False)
        for ax in self.axes:
            ax.set_xlim(0, 360)
            ax.set_xticks(np.arange(0, 361, 90))
            ax.axhline(0, color="0.4", lw=0.6)
            ax.grid(True, alpha=0.3)
        for ax in self.axes[2:]:
            ax.set_xlabel("rotor angle [deg]")
        self.fig.tight_layout()
        self._lines = lines
        self.animate(*lines.values(), self._band, self._motor_label, self._no_solution)
        self.keep_on_top(ax_phi.get_legend(), ax_t.get_legend())

    def _plot(self):
        """Move the lines to the current result (the axes are redrawn only if their limits change)."""
        lines = self._lines
        self._no_solution.set_visible(self.result is None)
        for a in (*lines.values(), self._band, self._motor_label):
            a.set_visible(self.result is not None)
        if self.result is None:
            return
        r = self.result
        module, dp, n = r.module, r.differential_pressure, r.rotary_speed
        th = Q_(self._th, "deg")
        lines["z"].set_data(self._th, module.cam.displacement(th).to("in").m)
        lines["phi"].set_data(self._th, module.cam.pressure_angle(th).to("deg").m)
        lam = forces.friction_angle(module.friction).to("deg").m
        self._band.set_y(-lam)
        self._band.set_height(2 * lam)
        lines["t"].set_data(self._th, module.torque(th, dp, n).to("ft*lbf").m)
        lines["t0"].set_data(self._th, module.torque(th, dp, Q_(0, "rpm"), 0.0).to("ft*lbf").m)
        lines["m"].set_data(self._th, Motor(module, r.modules).torque(th, dp, n).to("ft*lbf").m)
        self._motor_label.set_text(f"{r.modules} module(s)")
        ax_z, ax_phi, ax_t, ax_m = self.axes
        for ax, keys in ((ax_z, ("z",)), (ax_phi, ("phi",)), (ax_t, ("t", "t0")), (ax_m, ("m",))):
            y = np.concatenate([lines[k].get_ydata() for k in keys])
            lo, hi = float(y.min()), float(y.max())
            if ax is ax_phi:
                lo, hi = min(lo, -lam), max(hi, lam)
            fit_limits(ax, min(lo, 0.0), max(hi, 0.0))

    def summary(self) -> str:
        """The explorer's numbers as text (3-4 significant digits)."""
        if self.result is None:
            return f"no solution: {self.error}"
        r = self.result
        c = r.module.cam
        return (f"{law_title(c.law)}, m = {c.harmonics}, S = {sigfig(c.stroke.to('in').m)} in, "
                f"r = {sigfig(c.radius.to('in').m)} in, mu = {sigfig(r.module.friction)}, "
                f"{sigfig(r.rotary_speed.to('rpm').m)} rpm, {sigfig(r.differential_pressure.to('psi').m)} psi -> "
                f"phi_max = {sigfig(r.max_pressure_angle.to('deg').m)} deg, module mean "
                f"{sigfig(r.mean_torque.to('ft*lbf').m)} ft·lbf ({sigfig(100 * r.efficiency, 3)} % of "
                f"dp D/2pi = {sigfig(r.ideal_mean_torque.to('ft*lbf').m)}); {r.modules} modules: mean "
                f"{sigfig(r.motor.mean.to('ft*lbf').m)}, min {sigfig(r.motor.minimum.to('ft*lbf').m)} ft·lbf, "
                f"ripple {sigfig(100 * r.motor.ripple, 3)} %; {r.start.describe()}")
