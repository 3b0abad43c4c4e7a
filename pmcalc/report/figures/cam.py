"""Figures 8-10 of the paper rebuilt, and the preferred ratio of stroke to radius (sec. 4.2).

- :func:`draw_barrel_cam`: the barrel-cam track unrolled for 1, 2, 3 harmonics and a
  3-D view of the design cam (Figure 8);
- :func:`draw_laws`: displacement, velocity, acceleration and pressure angle of the
  harmonic, cycloidal and 3-4-5 laws against rotor angle (Figures 9-10);
- :func:`draw_preferred_ratio`: maximum pressure angle, mean torque per unit axial
  force and drive efficiency against S/r for each law and harmonic count, from
  :func:`pmcalc.cam_design.ratio_study`.

Each has a ``*_summary`` giving its key numbers (3-4 significant digits).
"""

from __future__ import annotations

import math

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from ...axial_module import AxialModule
from ...cam_design import RATIOS, PreferredRatio, RatioSweep
from ...core.units import Q_, sigfig
from ...kinematics import LAWS, CamLaw, cam, law_title
from ..tables import markdown
from .common import deg_axis, figure, legend_below, legend_beside, legend_in, styled

HARMONICS = (1, 2, 3)
_STYLE = {1: ":", 2: "-", 3: "--"}


def _theta(points: int = 721):
    return Q_(np.linspace(0, 360, points), "deg")


# --- Figure 8 -----------------------------------------------------------------------------------

@styled
def draw_barrel_cam(design_cam: CamLaw, fig=None):
    """(a) The track unrolled, z against rotor angle, for m = 1, 2, 3 (the legend under it); (b) the design cam in
    3-D."""
    from matplotlib.ticker import MaxNLocator

    fig = fig or figure(3.9)
    ax = fig.add_subplot(1, 2, 1)
    th = _theta()
    for m in HARMONICS:
        c = cam(design_cam.law, design_cam.stroke, design_cam.radius, m)
        ax.plot(th.m, c.displacement(th).to("in").m, _STYLE[m], label=f"m = {m} (beta = {c.rise_angle.m:g} deg)")
    deg_axis(ax)
    ax.set(xlabel=r"rotor angle $\theta$ [deg]", ylabel="piston displacement $z$ [in]",
           title=f"(a) track unrolled, S = {sigfig(design_cam.stroke.to('in').m)} in")

    ax3 = fig.add_subplot(1, 2, 2, projection="3d")
    r = design_cam.radius.to("in").m
    s = design_cam.stroke.to("in").m
    t = np.linspace(0, 2 * math.pi, 181)
    h = np.linspace(-0.4 * s, 1.4 * s, 2)
    T, H = np.meshgrid(t, h)
    ax3.plot_surface(r * np.cos(T), r * np.sin(T), H, color="0.8", alpha=0.35, linewidth=0)
    z = design_cam.displacement(Q_(t, "rad")).to("in").m
    width = 0.12 * s  # the groove the ball rides in, drawn as its two edges
    for dz in (-width, width):
        ax3.plot(r * np.cos(t), r * np.sin(t), z + dz, color="crimson", lw=1.5)
    ax3.plot(r * np.cos(t), r * np.sin(t), z, color="crimson", lw=0.6, ls=":")
    ax3.set(xlabel="x [in]", ylabel="y [in]", zlabel="z [in]",
            title=f"(b) barrel cam, m = {design_cam.harmonics}, r = {sigfig(r)} in")
    ax3.set_box_aspect((1, 1, 1.8 * s / (2 * r)))
    for axis in (ax3.xaxis, ax3.yaxis, ax3.zaxis):  # few ticks, so that their labels do not run together
        axis.set_major_locator(MaxNLocator(3))
    fig.tight_layout()
    legend_beside(ax, side="below", ncol=2)
    return fig


def barrel_cam_summary(design_cam: CamLaw) -> str:
    """Rise angle and maximum pressure angle of the design track for m = 1, 2, 3."""
    rows = []
    for m in HARMONICS:
        c = cam(design_cam.law, design_cam.stroke, design_cam.radius, m)
        rows.append({"m": m, "beta [deg]": sigfig(c.rise_angle.to("deg").m),
                     "strokes/rev": c.strokes_per_revolution,
                     "max pressure angle [deg]": sigfig(c.max_pressure_angle.to("deg").m),
                     "piston travel/rev [in]": sigfig(c.travel_per_revolution.to("in").m)})
    head = (f"Figure 8 summary: {law_title(design_cam.law)} track, S = {sigfig(design_cam.stroke.to('in').m)} in, "
            f"r = {sigfig(design_cam.radius.to('in').m)} in, S/r = {sigfig(design_cam.stroke_to_radius)}")
    return head + "\n" + pd.DataFrame(rows).set_index("m").to_string()


# --- Figures 9-10 -----------------------------------------------------------------------------------

_PANELS = (("displacement", "in", "$z$ [in]"), ("velocity", "in/rad", r"$v = dz/d\theta$ [in/rad]"),
           ("acceleration", "in/rad**2", r"$a = d^2z/d\theta^2$ [in/rad$^2$]"),
           ("pressure_angle", "deg", r"pressure angle $\phi$ [deg]"))


@styled
def draw_laws(stroke, radius, harmonics, fig=None):
    """z, v, a and phi against rotor angle for the three laws at one stroke, radius and m; the laws' legend under
    the panels."""
    fig = fig or figure(6.0)
    axes = fig.subplots(2, 2, sharex=True).ravel()
    th = _theta(1441)
    for law in LAWS:
        c = cam(law, stroke, radius, harmonics)
        for ax, (what, unit, _) in zip(axes, _PANELS, strict=True):
            ax.plot(th.m, getattr(c, what)(th).to(unit).m, label=law_title(law))
    for ax, (_, _, ylabel), letter in zip(axes, _PANELS, "abcd", strict=True):
        deg_axis(ax)
        ax.set_ylabel(ylabel)
        ax.set_title(f"({letter})", loc="left")
        ax.axhline(0, color="0.4", lw=0.6)
    for ax in axes[2:]:
        ax.set_xlabel(r"rotor angle $\theta$ [deg]")
    fig.suptitle(f"S = {sigfig(stroke.to('in').m)} in, r = {sigfig(radius.to('in').m)} in, m = {harmonics}")
    legend_below(fig, *axes[0].get_legend_handles_labels(), ncol=3)
    return fig


def laws_summary(stroke, radius, harmonics, rotary_speed):
    """Peaks of v, a (per radian and in time) and phi for the three laws, as a Markdown table."""
    rows = []
    n = sigfig(rotary_speed.to("rpm").m)
    for law in LAWS:
        c = cam(law, stroke, radius, harmonics)
        rows.append({
            "law": law_title(law),
            "peak v [in/rad]": sigfig(c.peak_velocity.to("in/rad").m),
            "peak abs(a) [in/rad²]": sigfig(c.peak_acceleration.to("in/rad**2").m),
            "a at dwell [in/rad²]": sigfig(abs(c.acceleration(Q_(0, "deg")).to("in/rad**2").m) + 0.0),
            f"peak dz/dt at {n} rpm [in/s]": sigfig(c.peak_velocity_in_time(rotary_speed).to("in/s").m),
            f"peak abs(a) at {n} rpm [g]": sigfig(c.peak_acceleration_in_time(rotary_speed).to("standard_gravity").m),
            "max phi [deg]": sigfig(c.max_pressure_angle.to("deg").m),
        })
    title = (f"Figures 9-10 summary: S = {sigfig(stroke.to('in').m)} in, r = {sigfig(radius.to('in').m)} in, "
             f"m = {harmonics}")
    return markdown(pd.DataFrame(rows), title, index=False)


# --- the preferred ratio of stroke to radius -----------------------------------------------------------

@styled
def draw_preferred_ratio(study: dict[tuple, RatioSweep], design_cam: CamLaw | None = None, fig=None):
    """(a) phi_max, (b) mean torque per unit force and radius, (c) drive efficiency, against S/r: three panels of a
    2 x 2 grid, the legend in the fourth.

    ``study`` is :func:`pmcalc.cam_design.ratio_study`: (law, m) -> RatioSweep.
    """
    from matplotlib.lines import Line2D

    fig = fig or figure(6.4)
    grid = fig.add_gridspec(2, 2)
    axes = [fig.add_subplot(grid[0, 0]), fig.add_subplot(grid[0, 1]), fig.add_subplot(grid[1, 0])]
    colors = dict(zip(LAWS, plt.rcParams["axes.prop_cycle"].by_key()["color"], strict=False))
    friction = next(iter(study.values())).friction
    for (law, m), t in study.items():
        kw = dict(color=colors[law], ls=_STYLE.get(m, "-"), label=f"{law_title(law)}, m = {m}")
        axes[0].plot(t.ratios, t.max_pressure_angle, **kw)
        axes[1].plot(t.ratios, t.torque_per_force, **kw)
        axes[2].plot(t.ratios, t.efficiency, **kw)
    for (law, m), t in study.items():
        if law == "harmonic":
            axes[1].plot(t.ratios, t.ideal_torque_per_force, color="0.3", lw=0.8, ls=_STYLE.get(m, "-"))
    axes[0].set(ylabel=r"maximum pressure angle $\phi_{max}$ [deg]", title="(a) pressure angle")
    axes[1].set(ylabel=r"mean torque per unit force $\bar T/(F_A r)$", title=f"(b) torque, mu = {friction:g}")
    axes[2].set(ylabel=r"drive efficiency $\bar T(\mu)/\bar T(0)$", title=f"(c) efficiency, mu = {friction:g}")
    axes[2].set_ylim(0.5, 1.0)
    for ax in axes:
        ax.set_xlabel("stroke to cam radius $S/r$")
        ax.grid(True, alpha=0.3)
        ax.set_xlim(0, RATIOS[-1])
    if design_cam is not None:
        x = design_cam.stroke_to_radius
        axes[0].plot([x], [design_cam.max_pressure_angle.to("deg").m], "o", color="crimson", label="design")
        axes[2].axvline(x, color="crimson", lw=0.8)
    handles, labels = axes[0].get_legend_handles_labels()
    handles.append(Line2D([], [], color="0.3", lw=0.8))
    labels.append("(b) without friction, mS/(pi r)")
    legend_in(fig, grid[1, 1], handles, labels)
    return fig


def preferred_ratio_summary(preferred: list[PreferredRatio], design_module: AxialModule | None = None) -> str:
    """For each law and m: the S/r of best efficiency, phi_max and the efficiency there."""
    rows = [{"law": law_title(p.law), "m": p.harmonics, "best S/r": sigfig(p.ratio),
             "phi_max there [deg]": sigfig(p.max_pressure_angle, 3), "efficiency": sigfig(p.efficiency, 3),
             "T/(F_A r) there": sigfig(p.torque_per_force, 3)} for p in preferred]
    friction = preferred[0].friction
    text = (f"Preferred ratio summary (mu = {sigfig(friction)}, no inertia, S/r in steps of 0.1)\n"
            + pd.DataFrame(rows).set_index(["law", "m"]).to_string())
    if design_module is not None:
        c = design_module.cam
        text += (f"\ndesign: {law_title(c.law)}, m = {c.harmonics}, S/r = {sigfig(c.stroke_to_radius)}, "
                 f"phi_max = {sigfig(c.max_pressure_angle.to('deg').m)} deg, efficiency = "
                 f"{sigfig(design_module.with_(friction=friction).mechanical_efficiency(Q_(1, 'psi')), 3)}")
    return text
