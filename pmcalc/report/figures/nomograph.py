"""Figure 1 of the paper rebuilt: the nomograph of minimum torque and power (sec. 2).

Panels, labelled across then down as in the paper: (a) the rock-bit parameter
d_b^2 eps/8 against bit diameter for each rock; (b) rate of penetration against
depth of cut for each rotary speed (eq. 3); (c) torque against depth of cut
for d_b^2 eps/8 values (eq. 2); (d) power against torque for each speed
(eq. 4). Every number comes from :mod:`pmcalc.requirements`; design values
from ``data/requirements.toml`` and ``data/rocks.csv``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

from ... import requirements as req
from ...core.data import requirements_design, rocks
from ...core.units import Q_, label, sigfig
from .common import SMALL, figure, legend_below, styled

K_UNIT, T_UNIT, P_UNIT = "ft*lbf/(in/rev)", "ft*lbf", "hp"
D_UNIT, DOC_UNIT, ROP_UNIT, N_UNIT = "in", "in/rev", "ft/hr", "rpm"


@dataclass(frozen=True)
class Inputs:
    """What the nomograph is drawn for (defaults: the design data files)."""

    bit_diameters: object
    rocks: tuple
    rotary_speeds: object
    max_depth_of_cut: object
    factor: float = 1.0

    @classmethod
    def from_data(cls, factor: float | None = None) -> Inputs:
        d = requirements_design()
        return cls(
            bit_diameters=d["bit_diameters"].value,
            rocks=tuple(rocks().values()),
            rotary_speeds=d["rotary_speeds"].value,
            max_depth_of_cut=d["max_depth_of_cut"].value,
            factor=float(d["requirement_factor"].value.magnitude) if factor is None else factor,
        )


def _nice_levels(lo: float, hi: float) -> list[float]:
    """1-2-5 series values covering [lo, hi]."""
    out = []
    for exp in range(int(np.floor(np.log10(lo))), int(np.ceil(np.log10(hi))) + 1):
        for m in (1, 2, 5):
            v = m * 10.0**exp
            if v >= lo * 0.999:
                out.append(v)
            if v >= hi:
                return out
    return out


def rock_bit_table(inputs: Inputs) -> pd.DataFrame:
    """d_b^2 eps/8 [ft lbf per in/rev] for every rock (rows) and bit (columns)."""
    d = inputs.bit_diameters
    rows = {r.label: req.rock_bit_parameter(d, r.ucs).to(K_UNIT).magnitude for r in inputs.rocks}
    return pd.DataFrame(rows, index=[f"{x:g} in" for x in d.to(D_UNIT).magnitude]).T


def requirement_table(inputs: Inputs, rate_of_penetration, rotary_speed) -> pd.DataFrame:
    """Minimum torque [ft lbf] and power [hp] for every rock and bit at one ROP and speed."""
    d = inputs.bit_diameters
    records = []
    for r in inputs.rocks:
        out = req.requirement(d, r.ucs, rate_of_penetration, rotary_speed, factor=inputs.factor)
        for di, t, p in zip(d.to(D_UNIT).magnitude, out.torque.to(T_UNIT).magnitude,
                            out.power.to(P_UNIT).magnitude, strict=True):
            records.append({"rock": r.label, "bit [in]": di,
                            f"torque [{label(T_UNIT)}]": t, f"power [{label(P_UNIT)}]": p})
    return pd.DataFrame.from_records(records)


@styled
def draw(inputs: Inputs, point: req.Requirement | None = None, fig=None):
    """Draw the four panels; mark ``point`` (a :class:`Requirement`) if given."""
    fig = fig or figure(7.4)
    axes = fig.subplots(2, 2)
    ax_a, ax_b, ax_c, ax_d = axes.ravel()
    d_eval = inputs.bit_diameters.to(D_UNIT).magnitude
    d_line = Q_(np.linspace(d_eval.min() * 0.9, d_eval.max() * 1.05, 60), D_UNIT)
    doc = Q_(np.linspace(0, inputs.max_depth_of_cut.to(DOC_UNIT).magnitude, 41)[1:], DOC_UNIT)
    k_all = []
    for r in inputs.rocks:
        k = req.rock_bit_parameter(d_line, r.ucs).to(K_UNIT).magnitude
        kp = req.rock_bit_parameter(inputs.bit_diameters, r.ucs).to(K_UNIT).magnitude
        k_all.extend(kp)
        (line,) = ax_a.plot(d_line.magnitude, k, label=f"{r.label}: {sigfig(r.ucs.to('ksi').m, 3)} ksi")
        ax_a.plot(d_eval, kp, "o", color=line.get_color(), ms=4)
    ax_a.set(xlabel=f"bit diameter $d_b$ [{D_UNIT}]",
             ylabel=r"$d_b^2\varepsilon/8$ [ft·lbf per in/rev]",
             title="(a) rock-bit interaction parameter")

    for n in inputs.rotary_speeds.to(N_UNIT).magnitude:
        rop = req.rate_of_penetration(doc, Q_(n, N_UNIT)).to(ROP_UNIT).magnitude
        ax_b.plot(doc.magnitude, rop, label=f"{n:g} rpm")
    ax_b.set(xlabel=f"depth of cut $\\delta$ [{DOC_UNIT}]", ylabel=f"ROP [{ROP_UNIT}]",
             title="(b) operating conditions, eq. (3)")

    levels = _nice_levels(min(k_all), max(k_all))
    t_max = req.torque_from_parameter(Q_(max(k_all), K_UNIT), doc[-1],
                                      factor=inputs.factor).to(T_UNIT).m
    for kv in levels:
        t = req.torque_from_parameter(Q_(kv, K_UNIT), doc, factor=inputs.factor).to(T_UNIT).m
        ax_c.plot(doc.magnitude, t, color="0.35", lw=1)
        inside = np.flatnonzero(t <= 1.05 * t_max)[-1]  # label where the line leaves the axes
        ax_c.annotate(f"{kv:g}", (doc.magnitude[inside], t[inside]), fontsize=SMALL,
                      xytext=(2, -2), textcoords="offset points", va="top")
    ax_c.set(xlabel=f"depth of cut $\\delta$ [{DOC_UNIT}]", ylabel=f"torque $T$ [{label(T_UNIT)}]",
             title=r"(c) torque for $d_b^2\varepsilon/8$ values (labels), eq. (2)")
    torque = Q_(np.linspace(0, t_max, 50), T_UNIT)
    for n in inputs.rotary_speeds.to(N_UNIT).magnitude:
        ax_d.plot(torque.magnitude, req.motor_power(torque, Q_(n, N_UNIT)).to(P_UNIT).magnitude,
                  label=f"{n:g} rpm")
    ax_d.set(xlabel=f"torque $T$ [{label(T_UNIT)}]", ylabel=f"power $P_m$ [{P_UNIT}]",
             title="(d) power against torque, eq. (4)")
    for ax in axes.ravel():
        ax.grid(True, alpha=0.3)
        ax.set_xlim(left=0)
        ax.set_ylim(bottom=0)
    ax_c.set_ylim(0, 1.05 * t_max)
    # the rocks (a) and the speeds (b, d) in one legend under the panels, none over the lines
    legend_below(fig, ncol=3)
    artists = mark(axes, point) if point is not None else []
    return fig, axes, artists


def mark(axes, point: req.Requirement) -> list:
    """Draw the nomograph's path for one requirement on the four panels."""
    ax_a, ax_b, ax_c, ax_d = np.asarray(axes).ravel()
    d = point.bit_diameter.to(D_UNIT).magnitude
    k = point.rock_bit_parameter.to(K_UNIT).magnitude
    delta = point.depth_of_cut.to(DOC_UNIT).magnitude
    rop = point.rate_of_penetration.to(ROP_UNIT).magnitude
    t = point.torque.to(T_UNIT).magnitude
    p = point.power.to(P_UNIT).magnitude
    style = dict(color="crimson", lw=1.2, ls="--")
    arts = []
    for ax, (x, y) in ((ax_a, (d, k)), (ax_b, (delta, rop)), (ax_c, (delta, t)), (ax_d, (t, p))):
        arts += ax.plot([x, x], [0, y], **style) + ax.plot([0, x], [y, y], **style)
        arts += ax.plot([x], [y], "o", color="crimson", ms=7, zorder=5)
    doc = Q_(np.linspace(1e-4, ax_c.get_xlim()[1], 20), DOC_UNIT)
    t_line = req.torque_from_parameter(point.rock_bit_parameter, doc, factor=point.factor)
    arts += ax_c.plot(doc.m, t_line.to(T_UNIT).m, color="crimson", lw=1.5)
    return arts


def summary(inputs: Inputs, point: req.Requirement | None = None) -> str:
    """The key numbers of Figure 1 as text (3-4 significant digits), for nbval."""
    k = rock_bit_table(inputs)
    delta_max = inputs.max_depth_of_cut
    lines = [f"Figure 1 summary (requirement factor k_r = {sigfig(inputs.factor)})",
             "(a) d_b^2 eps/8 [ft·lbf per in/rev]:",
             k.map(sigfig).to_string()]
    speeds = inputs.rotary_speeds.to(N_UNIT).magnitude
    by_speed = pd.DataFrame(index=[f"{n:g} rpm" for n in speeds])
    by_speed[f"(b) ROP at delta = {sigfig(delta_max.to(DOC_UNIT).m)} in/rev [ft/hr]"] = [
        sigfig(req.rate_of_penetration(delta_max, Q_(n, N_UNIT)).to(ROP_UNIT).m) for n in speeds]
    by_speed["(d) power per 1000 ft·lbf [hp]"] = [
        sigfig(req.motor_power(Q_(1000, T_UNIT), Q_(n, N_UNIT)).to(P_UNIT).m) for n in speeds]
    t = pd.DataFrame({r.label: req.bit_torque(inputs.bit_diameters, r.ucs, delta_max,
                                              factor=inputs.factor).to(T_UNIT).m
                      for r in inputs.rocks}, index=k.columns).T
    lines += [f"(c) torque at delta = {sigfig(delta_max.to(DOC_UNIT).m)} in/rev [ft·lbf]:",
              t.map(sigfig).to_string(), by_speed.T.to_string()]
    if point is not None:
        lines.append("marked point:\n  " + describe(point).replace(" -> ", "\n  -> "))
    return "\n".join(lines)


def describe(point: req.Requirement) -> str:
    """One line with the nomograph's answer for a requirement."""
    return (f"d_b = {sigfig(point.bit_diameter.to(D_UNIT).m)} in, "
            f"UCS = {sigfig(point.ucs.to('ksi').m)} ksi, "
            f"ROP = {sigfig(point.rate_of_penetration.to(ROP_UNIT).m)} ft/hr, "
            f"N_m = {sigfig(point.rotary_speed.to(N_UNIT).m)} rpm, k_r = {sigfig(point.factor)} -> "
            f"d_b^2 eps/8 = {sigfig(point.rock_bit_parameter.to(K_UNIT).m)} ft·lbf per in/rev, "
            f"delta = {sigfig(point.depth_of_cut.to(DOC_UNIT).m)} in/rev, "
            f"T = {sigfig(point.torque.to(T_UNIT).m)} ft·lbf, "
            f"P_m = {sigfig(point.power.to(P_UNIT).m)} hp")

