"""The rotary module with losses and drilling mud as the power fluid (issue 18): what chapter 6's block diagram
leaves out, both motors on the same physics, and the strength checks.

- :func:`draw_block_vs_cv`: the block diagram's torque (lossless and with its screw and harmonic drive) against
  the control volume's mean and least torque, and the losses by kind, against the differential pressure;
- :func:`fluid_table`, :func:`draw_fluids`: the axial and the rotary motor on water and on mud at 20 C and 300 C;
- :func:`requirement_table`: the pressure each motor needs for the requirement's torque, mean and least;
- :func:`strength_table`: the strength checks, value against limit.

The numbers come from :mod:`pmcalc.comparison`, :mod:`pmcalc.rotary` and :mod:`pmcalc.strength`; these functions
only draw and print them.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from ...core.units import sigfig
from ..tables import markdown
from .common import SMALL, figure, legend_beside, mark_ratings, quiet_xlabel, styled


def _eff(x, digits=3) -> str:
    return "–" if x is None or x != x else sigfig(x, digits)


@styled
def draw_block_vs_cv(study: dict, requirement=None, fig=None, ratings=None):
    """(a) Torque against differential pressure: the block diagram without losses (dp D / 2 pi), with its power
    screw and harmonic drive (eta_ps eta_hd), and the control volume's mean and least torque over the cycle;
    (b) the control volume's losses by kind and its shaft power (hp); the motor's ``ratings`` (label ->
    :class:`pmcalc.rating.Rating`) marked on both; (a) above (b), the legends beside them."""
    fig = fig or figure(6.0)
    ax, bx = fig.subplots(2, 1, sharex=True)
    dp = study["differential_pressure"].to("psi").m
    ax.plot(dp, study["lossless_torque"].to("ft*lbf").m, "k--", label=r"block diagram, lossless ($\Delta p\,D/2\pi$)")
    ax.plot(dp, study["block_torque"].to("ft*lbf").m, "k-", label=r"block diagram, $\eta_{ps}\eta_{hd}$ (chapter 6)")
    ax.plot(dp, study["mean_torque"].to("ft*lbf").m, "o-", color="C0", label="control volume, mean")
    ax.plot(dp, study["min_torque"].to("ft*lbf").m, "s:", color="C0", label="control volume, least over the cycle")
    if requirement is not None:
        ax.axhline(requirement.to("ft*lbf").m, color="crimson", lw=0.8, label="requirement")
    ax.set(ylabel="rotor torque [ft·lbf]", title="(a) torque")
    quiet_xlabel(ax, "differential pressure [psi]")
    bottom = np.zeros_like(dp)
    for k, (name, q) in enumerate(study["losses"].items()):
        bx.bar(dp, q.to("hp").m, bottom=bottom, width=0.6 * np.min(np.diff(dp)) if dp.size > 1 else 50,
               color=f"C{k + 1}", label=name)
        bottom = bottom + q.to("hp").m
    bx.plot(dp, study["shaft_power"].to("hp").m, "ko-", label="shaft power")
    bx.set(xlabel="differential pressure [psi]", ylabel="power [hp]", title="(b) what the losses take")
    for a in (ax, bx):
        mark_ratings(a, ratings or {})
        a.grid(True, alpha=0.3)
    fig.tight_layout()
    legend_beside(ax)
    legend_beside(bx)
    return fig


def block_summary(study: dict) -> str:
    """The key numbers of :func:`draw_block_vs_cv` (3-4 significant digits)."""
    lines = ["dp [psi]: lossless / block diagram / control volume mean / least torque [ft·lbf]; flow drawn "
             "[gpm] (ideal D N); overall efficiency"]
    for i, dp in enumerate(study["differential_pressure"].to("psi").m):
        lines.append(f"  {sigfig(dp)}: {sigfig(study['lossless_torque'][i].to('ft*lbf').m, 4)} / "
                     f"{sigfig(study['block_torque'][i].to('ft*lbf').m, 4)} / "
                     f"{sigfig(study['mean_torque'][i].to('ft*lbf').m, 4)} / "
                     f"{sigfig(study['min_torque'][i].to('ft*lbf').m, 4)}; "
                     f"{sigfig(study['supply_flow'][i].to('gpm').m, 3)} "
                     f"({sigfig(study['ideal_flow'].to('gpm').m, 3)}); "
                     f"{_eff(study['efficiency'][i])}")
    return "\n".join(lines)


def fluid_records(rows) -> list[dict]:
    """The rows of :func:`pmcalc.comparison.fluid_comparison` as table records."""
    out = []
    for r in rows:
        rec = {"motor": r.motor, "fluid": r.fluid, "T [C]": sigfig(r.temperature.to("degC").m, 3)}
        if r.run is None:
            rec.update({"speed [rpm]": "refused", "mean torque [ft·lbf]": "–", "least torque [ft·lbf]": "–",
                        "volumetric": "–", "overall": "–",
                        "laws": "refused: beyond the mud's data" if "max_temperature" in r.refused else
                        f"refused: {r.refused[:80]}"})
        else:
            u = r.run
            rec.update({"speed [rpm]": sigfig(u.rotary_speed.to("rpm").m, 3),
                        "mean torque [ft·lbf]": sigfig(u.mean_torque.to("ft*lbf").m, 4),
                        "least torque [ft·lbf]": sigfig(u.torque.min().to("ft*lbf").m, 4),
                        "volumetric": _eff(u.volumetric_efficiency), "overall": _eff(u.efficiency),
                        "laws": ("hold" if r.laws_hold else "OUT OF RANGE") + "; gaps "
                        + "/".join(sorted(set(u.gap_regimes.values())))})
        out.append(rec)
    return out


def fluid_table(rows, flow_rate, differential_pressure):
    """Both motors on water and on mud: speed, mean and least torque, volumetric and overall efficiency."""
    title = (f"Both motors fed {sigfig(flow_rate.to('gpm').m)} gpm across {sigfig(differential_pressure.to('psi').m)} "
             "psi, on water and on drilling mud")
    return markdown(pd.DataFrame(fluid_records(rows)), title, index=False)


@styled
def draw_fluids(rows, fig=None):
    """Volumetric and overall efficiency and the rotor speed of each motor, fluid and temperature (refused: none):
    the three panels one above the other, the cases named under the last."""
    fig = fig or figure(7.4)
    axes = fig.subplots(3, 1, sharex=True)
    labels = [f"{r.motor}\n{r.fluid}, {sigfig(r.temperature.to('degC').m, 3)} C" for r in rows]
    x = np.arange(len(rows))
    colours = ["C0" if r.motor.startswith("axial") else "C3" for r in rows]
    for ax, (title, f) in zip(axes, (("(a) volumetric efficiency", lambda u: u.volumetric_efficiency),
                                     ("(b) overall efficiency", lambda u: u.efficiency),
                                     ("(c) rotor speed [rpm]", lambda u: u.rotary_speed.to("rpm").m)), strict=True):
        values = [np.nan if r.run is None or f(r.run) is None else f(r.run) for r in rows]
        ax.bar(x, values, color=colours)
        for i, r in enumerate(rows):
            if r.run is None:
                ax.text(i, 0, "refused", rotation=90, ha="center", va="bottom", fontsize=SMALL)
        ax.set_xticks(x, labels, rotation=90)
        ax.set_title(title)
        ax.grid(True, axis="y", alpha=0.3)
    fig.tight_layout()
    return fig


def requirement_table(results: dict, requirement):
    """Per motor: the differential pressure at which its mean and its least torque reach the requirement, and its
    overall efficiency there (``results``: name -> {"mean": (dp, run), "minimum": (dp, run)})."""
    records = []
    for name, res in results.items():
        rec = {"motor": name}
        for key, label in (("mean", "mean"), ("minimum", "least")):
            dp, run = res[key]
            rec[f"dp for the {label} torque [psi]"] = "not reached" if dp is None else sigfig(dp.to("psi").m, 4)
            rec[f"overall efficiency ({label})"] = "–" if run is None else _eff(run.efficiency)
        records.append(rec)
    title = f"The pressure each motor needs for {sigfig(requirement.to('ft*lbf').m)} ft·lbf"
    return markdown(pd.DataFrame(records), title, index=False)


def strength_table(checks: dict, title: str):
    """Strength checks (``checks``: label -> list of :class:`pmcalc.strength.Check`): value, limit, ratio."""
    records = []
    for label, rows in checks.items():
        for c in rows:
            records.append({"design": label, "check": c.name, "stress [ksi]": sigfig(c.value.to("ksi").m, 3),
                            "limit [ksi]": sigfig(c.limit.to("ksi").m, 3), "ratio": sigfig(c.ratio, 3),
                            "survives": "yes" if c.ok else "NO"})
    return markdown(pd.DataFrame(records), title, index=False)
