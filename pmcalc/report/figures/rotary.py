"""Figures 15-19 of the paper rebuilt: the rotary piston module, its block diagrams, speed and torque (sec. 6).

- :func:`draw_module`: Figure 15 to scale from the design data, (a) a section through the rotary
  piston (blades, vanes, chambers, hub, rotor), (b) the module along its axis (rotary piston, power
  screw with its helix at the lead angle, ring, harmonic drive);
- :func:`draw_block_diagram`: Figures 16 and 17, each block labelled with its gain as derived by
  sympy and its value for the configuration, and the signal between blocks;
- :func:`draw_speed` and :func:`draw_torque`: Figures 18 and 19 for the configurations, one module
  and motors of phased modules.

The numbers come from :mod:`pmcalc.rotary`; these functions only draw and print them.
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
from matplotlib.patches import Circle, FancyArrowPatch, Rectangle, Wedge

from ...core.symbols import latex
from ...core.units import Q_, fmt, sigfig
from ...rotary import Block, CheckRow, MotorStats, RotaryModule
from ..tables import markdown
from .common import SMALL, deg_axis, figure, legend_beside, mark_ratings, styled

PRESSURE, RETURN, STEEL = "#d62728", "#1f77b4", "0.55"


# --- Figure 15 ---------------------------------------------------------------------------------------------

@styled
def draw_module(module: RotaryModule, housing_diameter, fig=None):
    """Figure 15 to scale (in): (a) the rotary piston in section at mid-stroke (its parts' legend under it), (b) the
    module along its axis, its parts named above and below the housing."""
    fig = fig or figure(4.2)
    ax, bx = fig.subplots(1, 2, gridspec_kw={"width_ratios": [1, 1.6]})
    r1, r2 = module.inner_radius.to("in").m, module.outer_radius.to("in").m
    R = housing_diameter.to("in").m / 2
    n_b = module.blades
    tb, tv = module.blade_thickness.to("in").m, module.vane_thickness.to("in").m
    ax.add_patch(Circle((0, 0), R, color="0.85"))
    ax.add_patch(Circle((0, 0), r2, color="white"))
    sector = 360 / n_b
    vane_deg, blade_deg = math.degrees(tv / r1), math.degrees(tb / r1)
    stroke = module.stroke.to("deg").m
    for k in range(n_b):
        v0 = k * sector  # the vane of sector k starts here
        start = v0 + vane_deg
        blade = start + stroke / 2  # the blade at mid-stroke
        ax.add_patch(Wedge((0, 0), r2, start, blade, width=r2 - r1, color=PRESSURE, alpha=0.35,
                           label="pressure chamber" if k == 0 else None))
        ax.add_patch(Wedge((0, 0), r2, blade + blade_deg, v0 + sector, width=r2 - r1, color=RETURN, alpha=0.3,
                           label="return chamber" if k == 0 else None))
        ax.add_patch(Wedge((0, 0), r2, v0, start, width=r2 - r1, color="0.3", label="vane" if k == 0 else None))
        ax.add_patch(Wedge((0, 0), r2, blade, blade + blade_deg, width=r2 - r1, color="k",
                           label="blade" if k == 0 else None))
    ax.add_patch(Circle((0, 0), r1, color=STEEL, label="rotary piston hub"))
    ax.add_patch(Circle((0, 0), 0.5 * r1, color="0.3", label="rotor"))
    ax.set(xlim=(-1.15 * R, 1.15 * R), ylim=(-1.15 * R, 1.15 * R), aspect="equal", xlabel="in", ylabel="in",
           title=f"(a) section: {n_b} blade(s), stroke {sigfig(stroke, 3)} deg")

    # (b) along the axis: rotary piston | power screw | ring | harmonic drive, over one housing.
    L = module.blade_length.to("in").m
    r_ps, r = module.screw_radius.to("in").m, module.cam_radius.to("in").m
    S = module.ring_stroke.to("in").m
    screw_len = S + 0.8
    x0, x1 = 0.0, L
    x2 = x1 + 0.3 + screw_len
    ring_len = 0.75
    x3 = x2 + 0.3 + S + ring_len
    total = x3 + 0.4
    bx.add_patch(Rectangle((0, -R), total, 2 * R, fill=False, lw=1.5, ec="0.3"))
    bx.add_patch(Rectangle((-0.3, -0.5 * r1), total + 0.6, r1, color="0.3", alpha=0.6))
    bx.text(total + 0.35, 0, "rotor", va="center", fontsize=SMALL)
    bx.add_patch(Rectangle((x0, r1), L, r2 - r1, color=PRESSURE, alpha=0.35))
    bx.add_patch(Rectangle((x0, -r2), L, r2 - r1, color=RETURN, alpha=0.3))
    bx.text(L / 2, R + 0.08, f"rotary piston,\n{n_b} blade(s) of {sigfig(L)} in", ha="center", va="bottom",
            fontsize=SMALL)
    # The power screw's helix seen from the side: lines at the lead angle to the circumference.
    x_s = x1 + 0.3
    bx.add_patch(Rectangle((x_s, -r_ps), screw_len, 2 * r_ps, color=STEEL, alpha=0.35))
    lead = 2 * math.pi * r_ps * math.tan(module.lead_angle.to("rad").m)
    y = np.linspace(-r_ps, r_ps, 50)
    for start in np.arange(x_s - lead, x_s + screw_len, lead / 4):
        xs = start + lead * np.arccos(-y / r_ps) / (2 * math.pi)
        keep = (xs >= x_s) & (xs <= x_s + screw_len)
        bx.plot(xs[keep], y[keep], color="0.2", lw=0.8)
    lam = sigfig(module.lead_angle.to("deg").m, 3)
    bx.text(x_s + screw_len, -R - 0.08, f"power screw,\nlead angle {lam} deg", ha="right", va="top", fontsize=SMALL)
    x_r = x2 + 0.3
    bx.add_patch(Rectangle((x_r, -r2), ring_len, 2 * r2, color="k", alpha=0.7))
    bx.annotate("", (x_r + S + ring_len, r2 + 0.05), (x_r + ring_len, r2 + 0.05),
                arrowprops=dict(arrowstyle="<->", color="crimson"))
    bx.text(x_r, -R - 0.08, f"ring,\nstroke {sigfig(S, 3)} in", ha="left", va="top", fontsize=SMALL)
    # The harmonic drive: the cam track on the rotor at radius r, the ring's ball in it, seen unrolled.
    c = module.cam
    th = np.linspace(0, 2 * math.pi, 361)
    z = c.displacement_si(th) / 0.0254
    bx.plot(x_r + ring_len / 2 + z, -r + 2 * r * th / (2 * math.pi), color="crimson", lw=1.4)
    bx.text(x_r + ring_len / 2 + S / 2, R + 0.08, f"harmonic drive,\nn = {module.harmonics}", ha="center",
            va="bottom", fontsize=SMALL)
    bx.set(xlim=(-0.5, total + 1.3), ylim=(-1.75 * R, 1.75 * R), aspect="equal", xlabel="along the axis [in]",
           title=f"(b) along the axis, {sigfig(2 * R, 3)} in housing")
    fig.tight_layout()
    legend_beside(ax, side="below", ncol=2)
    return fig


# --- Figures 16-17 ---------------------------------------------------------------------------------------------

@styled
def draw_block_diagram(blocks: list[Block], input_label: str, title: str, fig=None):
    """A block diagram: the input, then each block with its gain (sympy LaTeX and value) and the signal after it.
    More than four blocks run on in a second row (the signal carried down from the first), so that each block keeps
    the width its words need at the column's width."""
    from matplotlib.path import Path

    per_row = len(blocks) if len(blocks) <= 4 else math.ceil(len(blocks) / 2)
    rows = math.ceil(len(blocks) / per_row)
    width, gap, drop = 1.0, 0.6, 1.75  # a block's width, the gap between blocks, a row's height (drawing units)
    x0 = 1.1  # the first block's left edge
    span = x0 + per_row * (width + gap) + 0.1
    scale = 6.7 / span  # the drawing's inches per unit at the column's width
    fig = fig or figure(0.45 + scale * (1.45 + (rows - 1) * drop))
    ax = fig.subplots()
    arrow = dict(arrowstyle="-|>", mutation_scale=10, color="0.2")
    ax.text(0.2, 0.62, input_label, ha="left", va="bottom", fontsize=SMALL)
    for k, b in enumerate(blocks):
        row, col = divmod(k, per_row)
        x, y = x0 + col * (width + gap), -row * drop
        if col == 0 and row > 0:  # from the row above's output: down its right end, back under it, into this row
            end, above = x0 + per_row * (width + gap) - 0.05, y + drop
            ax.add_patch(FancyArrowPatch(path=Path([(end, above + 0.5), (end, above - 0.5), (x - gap, above - 0.5),
                                                    (x - gap, y + 0.5), (x, y + 0.5)]), **arrow))
        else:
            ax.add_patch(FancyArrowPatch((x - gap, y + 0.5), (x, y + 0.5), **arrow))
        ax.add_patch(Rectangle((x, y + 0.15), width, 0.7, fill=False, lw=1.2))
        ax.text(x + width / 2, y + 0.72, b.name, ha="center", va="center", fontsize=SMALL, weight="bold")
        ax.text(x + width / 2, y + 0.5, f"${latex(b.expression)}$", ha="center", va="center", fontsize=10)
        ax.text(x + width / 2, y + 0.27, _value(b.gain), ha="center", va="center", fontsize=SMALL, color="0.25")
        ax.text(x + width + gap / 2, y + 0.06, f"${latex(_symbol(b.output_name))}$\n{_value(b.output)}",
                ha="center", va="top", fontsize=SMALL, color="crimson")
        if col == per_row - 1 or k == len(blocks) - 1:  # the row's output
            ax.add_patch(FancyArrowPatch((x + width, y + 0.5), (x + width + gap - 0.05, y + 0.5), **arrow))
    ax.set(xlim=(0, span), ylim=(-0.45 - (rows - 1) * drop, 1.0), title=title)
    ax.axis("off")
    fig.tight_layout()
    return fig


def _symbol(key):
    from ...core.symbols import sym

    return sym(key)


def _value(q) -> str:
    units = {"rad/m**3": "rad/in^3", "m/rad": "in/rad", "rad/m": "rad/in", "m**2": "in^2", "m": "in", "1/m": "1/in"}
    for si, shown in units.items():
        if q.units == Q_(1, si).units:
            return f"{sigfig(q.to(shown.replace('^', '**')).m)} {shown}"
    for shown in ("rpm", "in/s", "lbf", "ft*lbf"):
        if q.units == Q_(1, shown).units:
            return fmt(q, shown)
    return sigfig(q.to("dimensionless").m)


def chain_summary(blocks: list[Block], input_label: str) -> str:
    """A block diagram as text: each gain and the signal after it (3-4 significant digits)."""
    lines = [f"input: {input_label}"]
    for b in blocks:
        lines.append(f"  {b.name}: gain {_value(b.gain)} -> {b.output_name} = {_value(b.output)}")
    return "\n".join(lines)


# --- Figures 18-19 ---------------------------------------------------------------------------------------------

@styled
def draw_speed(configurations: dict[str, RotaryModule], max_flow, module: RotaryModule, modules=(1, 2, 3, 4),
               fig=None):
    """Figure 18: (a) mean rotor speed against flow for each configuration, one module; (b) motors of
    ``modules`` modules of ``module`` sharing the flow; (a) above (b), the legends beside them."""
    fig = fig or figure(5.4)
    ax, bx = fig.subplots(2, 1)
    q = Q_(np.linspace(0, max_flow.to("gpm").m, 61), "gpm")
    for name, m in configurations.items():
        ax.plot(q.m, m.speed(q).to("rpm").m, label=name)
    for k in modules:
        bx.plot(q.m, module.speed(q / k).to("rpm").m, label=f"{k} module{'s' if k > 1 else ''}")
    ax.set(xlabel="flow rate [gpm]", ylabel="mean rotor speed [rpm]", title="(a) one module, configurations")
    bx.set(xlabel="flow rate into the motor [gpm]", ylabel="mean rotor speed [rpm]",
           title=f"(b) motors of n = {module.harmonics}, {module.blades}-blade modules")
    for a in (ax, bx):
        a.grid(True, alpha=0.3)
        a.set_xlim(0, max_flow.to("gpm").m)
        a.set_ylim(bottom=0)
    fig.tight_layout()
    legend_beside(ax)
    legend_beside(bx)
    return fig


@styled
def draw_torque(configurations: dict[str, RotaryModule], max_differential_pressure, module: RotaryModule,
                differential_pressure, modules=(1, 2, 3, 4), fig=None, ratings=None):
    """Figure 19: (a) mean rotor torque against differential pressure for each configuration, one module, and the
    ``ratings`` (label -> :class:`pmcalc.rating.Rating`) of the rotary motor by its control volume;
    (b) the rotor torque over one rise-return period of motors of phased modules of ``module``; (a) above (b), the
    legends beside them."""
    from ...axial_module import Motor

    fig = fig or figure(5.4)
    ax, bx = fig.subplots(2, 1)
    dp = Q_(np.linspace(0, max_differential_pressure.to("psi").m, 16), "psi")
    for name, m in configurations.items():
        ax.plot(dp.m, m.torque(dp).to("ft*lbf").m, label=name)
    beta = module.cam.rise_angle.to("deg").m
    th = Q_(np.linspace(0, 2 * beta, 721), "deg")
    for k in modules:
        t = Motor(module.ring_module, k).torque(th, differential_pressure).to("ft*lbf").m
        bx.plot(th.m, t, label=f"{k} module{'s' if k > 1 else ''}")
    ax.set(xlabel="differential pressure across the blades [psi]", ylabel="mean rotor torque [ft·lbf]",
           title="(a) one module, configurations")
    mark_ratings(ax, ratings or {})
    deg_axis(bx, 2 * beta, beta / 4)
    bx.axhline(0, color="0.3", lw=0.6)
    bx.set(xlabel=r"rotor angle $\theta$ [deg] (one rise-return period)", ylabel="rotor torque [ft·lbf]",
           title=f"(b) n = {module.harmonics}, {module.blades} blades, {sigfig(differential_pressure.to('psi').m)} psi")
    for a in (ax, bx):
        a.grid(True, alpha=0.3)
    ax.set_xlim(0, max_differential_pressure.to("psi").m)
    ax.set_ylim(bottom=0)
    fig.tight_layout()
    legend_beside(ax)
    legend_beside(bx)
    return fig


def configurations_table(configurations: dict[str, RotaryModule], differential_pressure, flow_rate):
    """The configurations' geometry, displacement, efficiencies, mean speed and torque, as a Markdown table."""
    rows = []
    for name, m in configurations.items():
        rows.append({"configuration": name, "stroke [deg]": sigfig(m.stroke.to("deg").m, 4),
                     "lead angle [deg]": sigfig(m.lead_angle.to("deg").m, 3),
                     "ring stroke [in]": sigfig(m.ring_stroke.to("in").m, 3),
                     "phi_max [deg]": sigfig(m.max_pressure_angle.to("deg").m, 4),
                     "D [in^3/rev]": sigfig(m.displacement.to("in**3/rev").m, 4),
                     "eta_ps": sigfig(m.screw_efficiency, 4), "eta_hd": sigfig(m.harmonic_drive_efficiency(), 4),
                     f"speed at {sigfig(flow_rate.to('gpm').m)} gpm [rpm]": sigfig(m.speed(flow_rate).to("rpm").m, 4),
                     f"torque at {sigfig(differential_pressure.to('psi').m)} psi [ft·lbf]":
                         sigfig(m.torque(differential_pressure).to("ft*lbf").m, 4)})
    return markdown(pd.DataFrame(rows), "Rotary module configurations (one module)", index=False)


def motors_table(stats: dict[str, list[MotorStats]], differential_pressure):
    """Mean, rms torque and ripple of motors of phased modules, per configuration, as a Markdown table."""
    rows = [{"configuration": name, "modules": s.modules, "mean [ft·lbf]": sigfig(s.mean.to("ft*lbf").m, 4),
             "rms [ft·lbf]": sigfig(s.rms.to("ft*lbf").m, 4), "min [ft·lbf]": sigfig(s.minimum.to("ft*lbf").m, 4),
             "ripple [%]": sigfig(100 * s.ripple, 3)} for name, group in stats.items() for s in group]
    return markdown(pd.DataFrame(rows), f"Motors of phased modules at {sigfig(differential_pressure.to('psi').m)} psi",
                    index=False)


def check_table(rows: list[CheckRow], depth_of_cut):
    """The requirement check as a Markdown table: each motor's torque and the largest bit it turns per rock."""
    records = []
    for r in rows:
        record = {"motor": r.motor, "mean torque [ft·lbf]": sigfig(r.torque.to("ft*lbf").m, 4)}
        record.update({f"{rock} [in]": sigfig(d.to("in").m, 3) for rock, d in r.largest_bit.items()})
        records.append(record)
    return markdown(pd.DataFrame(records), f"Largest bit each motor turns at {sigfig(depth_of_cut.to('in/rev').m)} "
                                           "in/rev (eq. 2 solved for the diameter)", index=False)
