"""The appendix's spec sheets and handbook charts: a table of the motors' sheets and, per motor, the chart of a PDM
handbook (torque and speed against differential pressure, a line per flow, with power and efficiency below).

The numbers come from :mod:`pmcalc.spec_sheet`; these functions only draw and print them.
"""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from ...core.units import sigfig
from ..tables import markdown
from .common import LABEL, SMALL, figure, mark_ratings, styled


def _q(x, unit: str, sig: int = 3, label: str | None = None) -> str:
    return "not given" if x is None else f"{sigfig(x.to(unit).m, sig)} {label or unit}"


def spec_rows(sheet) -> dict:
    """One motor's sheet as the table's strings (oilfield units, 3 significant digits)."""
    hot = sheet.rating_hot
    t_hot = sigfig(hot.temperature.to("degC").m)
    return {
        "type": sheet.kind,
        "OD": _q(sheet.outer_diameter, "in", 4),
        "length": _q(sheet.length, "ft"),
        "flow range": f"{sigfig(sheet.flow_min.to('gpm').m, 3)}–{sigfig(sheet.flow_max.to('gpm').m, 3)} gpm",
        "rev/gal": sigfig(sheet.rev_per_gal.to("rev/gal").m, 3),
        "rated Δp, 20 C": f"{_q(sheet.rating_cold.pressure, 'psi')} ({sheet.rating_cold.binding})",
        f"rated Δp, {t_hot} C": f"{_q(hot.pressure, 'psi')} ({hot.binding})" if hot.rated else f"none ({hot.binding})",
        "stall Δp": (f"{_q(sheet.stall_pressure, 'psi')}, {_q(sheet.stall_torque, 'ft*lbf', label='ft·lbf')}"
                     if sheet.stall_pressure is not None else "none: the rating is the limit"),
        "torque at rating": _q(sheet.torque_at_rating, "ft*lbf", label="ft·lbf"),
        "at rating: flow, speed": f"{_q(sheet.flow_at_rating, 'gpm')}, {_q(sheet.speed_at_rating, 'rpm')}",
        "power at rating": _q(sheet.power_at_rating, "hp"),
        "overall efficiency at rating": sigfig(sheet.efficiency_at_rating, 3),
        "temperature rating": _q(sheet.temperature_rating, "degC", label="C"),
    }


def spec_table(sheets: dict):
    """The motors' sheets (``sheets``: name -> :class:`pmcalc.spec_sheet.SpecSheet`) as a Markdown table, a column
    per motor and a row per quantity (five columns for four motors)."""
    frame = pd.DataFrame({name: spec_rows(s) for name, s in sheets.items()})
    frame.index.name = "quantity"
    return markdown(frame)


@styled
def draw_handbook_chart(data: dict, sheet, fig=None):
    """The handbook chart of one motor (``data`` of :func:`pmcalc.spec_sheet.handbook_chart_data`, ``sheet`` its
    :class:`~pmcalc.spec_sheet.SpecSheet`). Top: torque (left axis, solid) and speed (right axis, dashed) against
    differential pressure, a colour per flow; bottom: shaft power (left, solid) and overall efficiency (right,
    dashed). The rating is marked at 20 C (dashed) and 300 C (dotted, where the motor has one), the stall (the PDM's)
    as a red line; the legends sit above the panels, off the data."""
    # 6.3 in: the chart, its heading, summary and caption on one printed page
    fig = fig or figure(6.3)
    top, bottom = fig.subplots(2, 1, sharex=True)
    top_r, bottom_r = top.twinx(), bottom.twinx()
    dp = data["pressures"].to("psi").m
    colors = plt.cm.viridis(np.linspace(0.0, 0.85, len(data["flows"])))
    for k, (q, c) in enumerate(zip(data["flows"].to("gpm").m, colors, strict=True)):
        label = f"{sigfig(q, 3)} gpm"
        top.plot(dp, data["torque"].to("ft*lbf").m[k], color=c, lw=1.8, label=label)
        top_r.plot(dp, data["speed"].to("rpm").m[k], color=c, lw=1.4, ls="--")
        bottom.plot(dp, data["power"].to("hp").m[k], color=c, lw=1.8)
        bottom_r.plot(dp, data["efficiency"][k], color=c, lw=1.4, ls="--")
    ratings = {"20 C": sheet.rating_cold, f"{sigfig(sheet.rating_hot.temperature.to('degC').m)} C": sheet.rating_hot}
    for ax in (top, bottom):
        lines = mark_ratings(ax, ratings)
        if sheet.stall_pressure is not None:
            lines.append(ax.axvline(sheet.stall_pressure.to("psi").m, color="crimson", lw=1.4,
                                    label=f"stall: {sigfig(sheet.stall_pressure.to('psi').m, 3)} psi"))
        ax.grid(True, alpha=0.3)
    top.plot([], [], color="k", lw=1.8, label="torque (left)")
    top.plot([], [], color="k", lw=1.4, ls="--", label="speed (right)")
    top.legend(fontsize=SMALL, ncol=4, loc="lower left", bbox_to_anchor=(0.0, 1.02), frameon=False)
    marks = [h for h in bottom.get_lines() if not h.get_label().startswith("_")]
    bottom.plot([], [], color="k", lw=1.8, label="power (left)")
    bottom.plot([], [], color="k", lw=1.4, ls="--", label="efficiency (right)")
    bottom.legend(handles=[*marks, *bottom.get_lines()[-2:]], fontsize=SMALL, ncol=3, loc="lower left",
                  bbox_to_anchor=(0.0, 1.02), frameon=False)
    top.set_ylabel("torque [ft·lbf]")
    top_r.set_ylabel("speed [rpm]")
    bottom.set_ylabel("shaft power [hp]")
    bottom_r.set_ylabel("overall efficiency")
    bottom.set_xlabel("differential pressure [psi]")
    marks_psi = [r.pressure.to("psi").m for r in ratings.values() if r.rated]
    if sheet.stall_pressure is not None:
        marks_psi.append(sheet.stall_pressure.to("psi").m)
    top.set_xlim(0, 1.05 * max(float(np.max(dp)), *marks_psi))
    for ax in (top, top_r, bottom, bottom_r):
        ax.set_ylim(0, None)
    bottom_r.set_ylim(0, 1)
    fig.suptitle(f"{sheet.motor}: water at 20 C", fontsize=LABEL + 1)
    fig.tight_layout()
    return fig


def chart_summary(data: dict, sheet) -> str:
    """The chart's key numbers: per flow, the speed and the torque at the lowest and the highest differential
    pressure charted, and the power and efficiency at the highest (4 significant digits)."""
    dp = data["pressures"].to("psi").m
    stall = "" if sheet.stall_pressure is None else f", stall {sigfig(sheet.stall_pressure.to('psi').m, 4)} psi"
    lines = [f"{sheet.motor}: {sigfig(dp[0], 4)}-{sigfig(dp[-1], 4)} psi, rating "
             f"{sigfig(sheet.rated_pressure.to('psi').m, 4)} psi{stall}"]
    for k, q in enumerate(data["flows"].to("gpm").m):
        n, t = data["speed"].to("rpm").m[k], data["torque"].to("ft*lbf").m[k]
        p, e = data["power"].to("hp").m[k], data["efficiency"][k]
        ok = np.flatnonzero(np.isfinite(n))
        if not ok.size:
            lines.append(f"  {sigfig(q, 4)} gpm: does not run")
            continue
        a, b = ok[0], ok[-1]
        lines.append(f"  {sigfig(q, 4)} gpm: {sigfig(n[a], 4)} rpm, {sigfig(t[a], 4)} ft*lbf at {sigfig(dp[a], 4)} psi;"
                     f" {sigfig(n[b], 4)} rpm, {sigfig(t[b], 4)} ft*lbf, {sigfig(p[b], 4)} hp, efficiency "
                     f"{sigfig(e[b], 3)} at {sigfig(dp[b], 4)} psi")
    return "\n".join(lines)
