"""The motor on a drillstring (beyond the paper; its claim 6): the figures of chapter 7.

- :func:`draw_campbell`: the string's torsional natural frequencies against the motors' torque excitation lines
  (order x motor speed) and the PDM's lateral nutation line (lobes x rotor speed);
- :func:`draw_traces`: bit speed, motor torque and differential pressure against time for several motors;
- :func:`draw_maps`: stick-slip index maps over weight on bit and surface speed, stalled points marked;
- :func:`draw_stall`: a weight-on-bit step to stall and back, and the start from rest on bottom;
- :func:`draw_top_torque`: the published stick-slip case's top torque against the paper's closed forms;
- :func:`oilfield_parameters`: the chapter's data tables in oilfield units.

Every axis is in oilfield units (ft·lbf, psi, rpm, klbf, Hz). The numbers come from :mod:`pmcalc.dynamics`
(simulations and studies the chapter computes); these functions only draw them.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
from matplotlib.colors import Normalize

from ...core.units import Q_
from .common import LABEL, figure, legend_below, legend_beside, styled

COLOURS = {"axial motor, 3 modules": "#1f77b4", "axial motor, 6 modules": "#17becf",
           "report's design": "#ff7f0e", "report's design (6 modules)": "#ff7f0e",
           "rotary pair (3 harmonics)": "#2ca02c", "rotary pair": "#2ca02c", "PDM 288-56-3": "#d62728",
           "ideal motor": "0.35", "no motor": "#9467bd"}


def _colour(name: str) -> str:
    return COLOURS.get(name, "k")


def _window(sim, seconds: float):
    t = sim.time.to("s").m
    keep = t >= t[-1] - seconds
    return t[keep], keep


# --- the Campbell diagram ---------------------------------------------------------------------------------------

@styled
def draw_campbell(campbell: dict, rpm, lateral_line=None, operating=None, fig=None):
    """The string's natural frequencies (horizontal lines) against each motor's excitation lines, order x motor
    speed, over ``rpm`` (motor speed, rpm). ``lateral_line`` = (label, Hz array over ``rpm``) adds the PDM's
    nutation (a lateral excitation, dashed); ``operating`` = (lo, hi) rpm shades the operating range. The legend
    is under the axes."""
    fig = fig or figure(5.4)
    ax = fig.subplots()
    rpm = np.asarray(rpm, float)
    top = 0.0
    # motors with the same orders (three axial modules and the rotary pair: 12, 24, 36) draw the same lines: the
    # later ones dotted over the first, so that each stays visible
    styles = iter(("-", (0, (1, 2)), (0, (4, 2)), "-."))
    for name, lines in campbell["lines"].items():
        ls = next(styles, "-")
        for i, (_order, hz) in enumerate(lines):
            ax.plot(rpm, hz, color=_colour(name), ls=ls, lw=2.2 - 0.5 * i, alpha=1.0 - 0.25 * i,
                    label=f"{name}: order{'s' if len(lines) > 1 else ''} {', '.join(str(o) for o, _ in lines)}"
                    if i == 0 else None)
            top = max(top, float(np.max(hz)))
    if lateral_line is not None:
        label, hz = lateral_line
        ax.plot(rpm, hz, color=_colour("PDM 288-56-3"), ls="--", lw=1.6, label=label)
    for f in campbell["modes"]:
        ax.axhline(float(f), color="0.55", lw=0.6, zorder=0)
    if operating is not None:
        ax.axvspan(*operating, color="#ffdd88", alpha=0.35, zorder=0, label="operating range")
    ylim = (0, min(top, 1.05 * float(np.max(campbell["modes"]))))
    ax.set(xlim=(rpm[0], rpm[-1]), ylim=ylim, xlabel="motor speed (rotor on housing) [rpm]",
           ylabel="frequency [Hz]", title="torsional modes of the string (grey) and the motors' excitation")
    ax.grid(True, alpha=0.2)
    fig.tight_layout()
    legend_beside(ax, side="below", ncol=2)
    return fig


# --- drilling at steady conditions -------------------------------------------------------------------------------

@styled
def draw_traces(sims, seconds: float = 2.0, fig=None):
    """Bit speed, motor torque and differential pressure over the last ``seconds`` of each simulation; the motors'
    legend under the panels."""
    fig = fig or figure(6.8)
    axes = fig.subplots(3, 1, sharex=True)
    for sim in sims:
        t, keep = _window(sim, seconds)
        t = t - t[0]
        c = _colour(sim.motor)
        axes[0].plot(t, sim.bit_speed.to("rpm").m[keep], color=c, lw=1.0, label=sim.motor)
        axes[1].plot(t, sim.motor_torque.to("ft*lbf").m[keep], color=c, lw=1.0)
        axes[2].plot(t, sim.differential_pressure.to("psi").m[keep], color=c, lw=1.0)
    for ax, label in zip(axes, ("bit speed [rpm]", "motor torque [ft·lbf]", "differential pressure [psi]"),
                         strict=True):
        ax.set_ylabel(label)
        ax.grid(True, alpha=0.3)
    axes[-1].set_xlabel(f"time over the last {seconds:g} s [s]")
    legend_below(fig, *axes[0].get_legend_handles_labels(), ncol=3)
    return fig


# --- stick-slip maps ----------------------------------------------------------------------------------------------

@styled
def draw_maps(maps: dict, vmax: float = 1.5, fig=None):
    """Stick-slip index over weight on bit x surface speed, one panel per motor (``maps``: name -> the dict of
    :func:`pmcalc.dynamics.studies.stick_slip_map`); stalled points crossed, index >= 1 outlined; the markers'
    legend in an empty cell of the grid (under it if none is empty), off the maps."""
    n = len(maps)
    cols = 3
    rows = int(np.ceil(n / cols))
    fig = fig or figure(2.45 * rows + 0.4, layout="constrained")
    axes = np.atleast_1d(fig.subplots(rows, cols, sharex=True, sharey=True)).ravel()
    norm = Normalize(0.0, vmax)
    mesh = None
    for ax, (name, m) in zip(axes, maps.items(), strict=False):
        w = m["weight_on_bit"].to("klbf").m
        s = m["surface_speed"].to("rpm").m
        index = np.where(np.isfinite(m["index"]), m["index"], np.nan)
        mesh = ax.pcolormesh(s, w, index, norm=norm, cmap="viridis", shading="nearest")
        S, W = np.meshgrid(s, w)
        st = m["stalled"]
        ax.plot(S[st], W[st], "x", color="crimson", ms=5, label="stalled")
        slip = np.isfinite(m["index"]) & (m["index"] >= 1)
        ax.plot(S[slip], W[slip], "o", mfc="none", mec="white", ms=7, label="index >= 1")
        ax.set_title(name, fontsize=LABEL)
    handles, labels = axes[0].get_legend_handles_labels()
    for ax in axes[n:]:
        ax.set_visible(False)
    for ax in axes[::cols]:
        ax.set_ylabel("weight on bit [klbf]")
    for ax in axes[max(0, n - cols):n]:
        ax.set_xlabel("surface speed [rpm]")
        ax.xaxis.set_tick_params(labelbottom=True)
    if n < axes.size:  # the first empty cell holds the legend
        axes[n].set_visible(True)
        axes[n].axis("off")
        axes[n].legend(handles, labels, loc="center", facecolor="0.75")
    else:
        fig.legend(handles, labels, loc="outside lower center", ncol=2, facecolor="0.75")
    fig.colorbar(mesh, ax=axes[:n].tolist(), shrink=0.85, label="stick-slip index (max - min) / (2 mean)")
    return fig


# --- stall and start-up -------------------------------------------------------------------------------------------

@styled
def draw_stall(stalls, starts, fig=None):
    """(a) weight on bit, (b) motor speed, (c) differential and standpipe pressure of the weight-on-bit step for
    each simulation of ``stalls``; (d) the motor speed from rest on bottom for each of ``starts``; one legend
    under the panels."""
    fig = fig or figure(6.8)
    axes = fig.subplots(2, 2)
    (a, b), (c, d) = axes
    for sim, weights in stalls:
        col = _colour(sim.motor)
        t = sim.time.to("s").m
        a.plot(*weights, color=col, lw=1.2, label=sim.motor)
        b.plot(t, sim.motor_speed.to("rpm").m, color=col, lw=0.8)
        c.plot(t, sim.differential_pressure.to("psi").m, color=col, lw=1.0, label=f"{sim.motor}: motor dp")
        c.plot(t, sim.standpipe_pressure.to("psi").m, color=col, lw=1.0, ls="--", label=f"{sim.motor}: standpipe")
        if sim.stall_time is not None:
            b.axvline(sim.stall_time.to("s").m, color=col, ls=":", lw=1)
    for sim in starts:
        d.plot(sim.time.to("s").m, sim.motor_speed.to("rpm").m, color=_colour(sim.motor), lw=0.8, label=sim.motor)
    a.set(ylabel="weight on bit [klbf]", title="(a) the driller's weight on bit")
    b.set(ylabel="motor speed [rpm]", title="(b) motor speed (stall: dotted)")
    c.set(ylabel="pressure [psi]", xlabel="time [s]", title="(c) motor and standpipe pressure")
    d.set(ylabel="motor speed [rpm]", xlabel="time [s]", title="(d) start from rest on bottom")
    for ax in axes.ravel():
        ax.grid(True, alpha=0.3)
    legend_below(fig, ncol=3)
    return fig


# --- the published case -------------------------------------------------------------------------------------------

def _speeds_below(fig, a, b, t, bit_rpm, top_rpm):
    """The published case's lower panel, the bit's and the top drive's speeds (rpm), and the figure finished."""
    b.plot(t, bit_rpm, color="#1f77b4", lw=0.9, label="bit")
    b.plot(t, top_rpm, color="0.4", lw=0.9, label="top drive")
    b.set(ylabel="speed [rpm]", xlabel="time [s]")
    for ax in (a, b):
        ax.grid(True, alpha=0.3)
    fig.tight_layout()
    legend_beside(a)
    legend_beside(b)
    return fig


@styled
def draw_top_torque(case: dict, fig=None):
    """The top torque of the published stick-slip case against time, with the paper's closed-form break-off
    torque tau_max and least torque tau_min; the bit speed below; the legends beside the panels."""
    fig = fig or figure(5.0)
    a, b = fig.subplots(2, 1, sharex=True)
    sim = case["simulation"]
    t = sim.time.to("s").m
    a.plot(t, sim.top_torque.to("ft*lbf").m, color="k", lw=0.9, label="simulated top torque")
    for key, ls, label in (("tau_max", "--", "paper: tau_max (breaks the string free)"),
                           ("tau_min", ":", "paper: tau_min (least torque of the cycle)")):
        a.axhline(case[key].to("ft*lbf").m, color="crimson", ls=ls, lw=1.2, label=label)
    a.set(ylabel="top torque [ft·lbf]")
    return _speeds_below(fig, a, b, t, sim.bit_speed.to("rpm").m, sim.top_speed.to("rpm").m)


# --- the data tables ----------------------------------------------------------------------------------------------

#: The SI units of the drilling data and the oilfield units the chapter shows them in (pint's unit, the label).
OILFIELD = {"m": ("ft", "ft"), "mm": ("in", "in"), "kg": ("lb", "lbm"), "kg*m**2": ("lb*ft**2", "lbm*ft**2"),
            "GPa": ("ksi", "ksi"), "kg/m**3": ("lb/ft**3", "lbm/ft**3"), "rad/s": ("rpm", "rpm"),
            "N*m*s": ("ft*lbf*s", "ft*lbf*s"), "N*m": ("ft*lbf", "ft*lbf"), "bbl": ("oil_barrel", "bbl")}


def _rounded(quantity, unit: str, sig: int = 4):
    x = quantity.to(unit).magnitude
    return Q_(float(f"{x:.{sig}g}") if np.ndim(x) == 0 else [float(f"{v:.{sig}g}") for v in x], unit)


def oilfield_parameters(parameters: dict) -> dict:
    """The data of ``parameters`` (name -> :class:`pmcalc.core.data.Parameter`) for display in oilfield units (4
    significant digits; pint's ``bbl`` of 31.5 gallons shown as oilfield barrels of 42), their provenance as the
    data file states it; values in other units (in, psi, 1/s, s, %) as they are."""
    out = {}
    for name, p in parameters.items():
        if isinstance(p.value, str) or p.unit not in OILFIELD:
            out[name] = p
            continue
        unit, shown = OILFIELD[p.unit]
        out[name] = replace(p, value=_rounded(p.value, unit), unit=shown,
                            low=None if p.low is None else _rounded(p.low, unit),
                            high=None if p.high is None else _rounded(p.high, unit))
    return out


@styled
def draw_well_b(case: dict, fig=None):
    """The published stick-slip case on the wave model (``case`` of :func:`pmcalc.dynamics.studies.well_b_case`):
    the top drive's torque against time with the authors' model's largest and least torque and their closed
    forms tau_max and tau_min, the corrected BHA's run and the lumped chain's top torque thin behind; the bit's and
    the top drive's speeds below; the legends beside the panels."""
    fig = fig or figure(5.4)
    a, b = fig.subplots(2, 1, sharex=True)
    ftlbf = Q_(1, "N*m").to("ft*lbf").m
    rpm = Q_(1, "rad/s").to("rpm").m
    rec, fixed = case["wave"]["record"], case["wave_corrected"]["record"]
    if case.get("simulation") is not None:
        sim = case["simulation"]
        a.plot(sim.time.to("s").m, sim.top_torque.to("ft*lbf").m, color="0.75", lw=0.7, label="lumped chain")
    a.plot(fixed["time"][1:], fixed["motor_torque"][1:] * ftlbf, color="#2ca02c", lw=0.7,
           label="wave model, corrected BHA")
    a.plot(rec["time"][1:], rec["motor_torque"][1:] * ftlbf, color="k", lw=1.0, label="wave model (authors' data)")
    ref = case["reference"]
    for key, ls in (("top_max", "--"), ("top_min", "--")):
        a.axhline(ref[key].to("ft*lbf").m, color="#1f77b4", ls=ls, lw=1.0)
    a.axhline(np.nan, color="#1f77b4", ls="--", lw=1.0, label="authors' model: largest and least")
    for key, ls, label in (("tau_max", ":", "closed form: tau_max"), ("tau_min", "-.", "closed form: tau_min")):
        a.axhline(case[key].to("ft*lbf").m, color="crimson", ls=ls, lw=1.0, label=label)
    a.set(ylabel="top torque [ft·lbf]")
    return _speeds_below(fig, a, b, rec["time"], rec["bit_speed"] * rpm, rec["top_speed"] * rpm)
