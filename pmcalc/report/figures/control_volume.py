"""Figure 14 of the paper rebuilt and the control-volume studies (sec. 5).

- :func:`draw_figure14`: the ten panels (a-j) of a three-module motor at constant speed, from a
  :class:`pmcalc.control_volume.Run`;
- :func:`draw_valve_study`: mean torque, ripple, peak pressure and throttling loss against the
  valve parameters;
- :func:`draw_performance`: the axial motor in the PDM's Figure 3 format, at two temperatures.

The numbers come from :mod:`pmcalc.control_volume`; these functions only draw and print them.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from ...axial_module import Motor
from ...control_volume import MotorModel, Run, StudyRow
from ...control_volume.results import PORT_MACH_LIMIT
from ...core.units import Q_, sigfig
from ..tables import markdown
from .common import (
    SMALL,
    deg_axis,
    figure,
    legend_below,
    legend_beside,
    mark_ratings,
    quiet_xlabel,
    quiet_ylabel,
    styled,
)

PANELS = {
    "a": "piston displacement z [in]", "b": r"velocity $dz/d\theta$ [in/rad]",
    "c": r"acceleration $d^2z/d\theta^2$ [in/rad$^2$]", "d": r"pressure angle $\phi$ [deg]",
    "e": "chamber volumes V [in$^3$]", "f": r"$dV/d\theta$ [in$^3$/rad]", "g": "chamber pressure P [psi]",
    "h": "axial force per module $F_A$ [lbf]", "i": "supply flow Q [gpm]", "j": "rotor torque T [ft·lbf]",
}


@styled
def draw_figure14(model: MotorModel, run: Run, fig=None, follower: str = "piston"):
    """Figure 14 (a-j) against rotor angle over one revolution; modules in colour, the motor in black. ``model`` is
    any control-volume motor (the axial one; the rotary one, whose cam follower is the ``follower="ring"``). Ten
    panels in five rows fill the printed page's height: each names its quantity in its title, and one legend under
    them holds the modules, the chambers' line styles and the reference lines."""
    from matplotlib.lines import Line2D

    fig = fig or figure(7.7)
    axes = dict(zip(PANELS, fig.subplots(5, 2, sharex=True).ravel(), strict=True))
    labels = {**PANELS, "a": f"{follower} displacement z [in]"}
    th = run.theta
    c = model.module.cam
    phases = Motor(model.module, model.modules).phases
    for k, p in enumerate(phases):
        col = f"C{k}"
        local = th - p
        V_A, V_B, dV_A, dV_B = model.volumes_si(local.to("rad").m)
        axes["a"].plot(th.m, c.displacement(local).to("in").m, color=col, label=f"module {k + 1}")
        axes["b"].plot(th.m, c.velocity(local).to("in/rad").m, color=col)
        axes["c"].plot(th.m, c.acceleration(local).to("in/rad**2").m, color=col)
        axes["d"].plot(th.m, c.pressure_angle(local).to("deg").m, color=col)
        axes["e"].plot(th.m, Q_(V_A, "m**3").to("in**3").m, color=col)
        axes["e"].plot(th.m, Q_(V_B, "m**3").to("in**3").m, color=col, ls="--")
        axes["f"].plot(th.m, Q_(dV_A, "m**3").to("in**3").m, color=col)
        axes["f"].plot(th.m, Q_(dV_B, "m**3").to("in**3").m, color=col, ls="--")
        P = run.chamber_pressure.to("psi").m
        axes["g"].plot(th.m, P[2 * k], color=col)
        axes["g"].plot(th.m, P[2 * k + 1], color=col, ls="--")
        axes["h"].plot(th.m, run.module_force[k].to("lbf").m, color=col)
    axes["i"].plot(th.m, run.supply_flow.to("gpm").m, color="k")
    axes["i"].axhline(run.mean_supply_flow.to("gpm").m, color="0.4", ls=":", label="mean (quadrature)")
    axes["i"].axhline(run.ideal_flow.to("gpm").m, color="crimson", ls="--", lw=0.8, label="ideal D N")
    axes["j"].plot(th.m, run.torque.to("ft*lbf").m, color="k")
    axes["j"].axhline(run.mean_torque.to("ft*lbf").m, color="0.4", ls=":", label="mean (quadrature)")
    axes["j"].axhline(run.ideal_torque.to("ft*lbf").m, color="crimson", ls="--", lw=0.8, label=r"$\Delta p\,D/2\pi$")
    for key, ax in axes.items():
        deg_axis(ax)
        # each panel's quantity in its title, where the row's height leaves it room (the y label stays, undrawn,
        # in the figure's data)
        ax.set_title(f"({key}) {labels[key]}", loc="left", fontsize=SMALL)
        quiet_ylabel(ax, labels[key])
    for ax in (axes["i"], axes["j"]):
        ax.set_xlabel(r"rotor angle $\theta$ [deg]")
    handles, names = [], []
    for ax in (axes["a"], axes["i"], axes["j"]):
        for h, name in zip(*ax.get_legend_handles_labels(), strict=True):
            if name not in names:
                handles.append(h)
                names.append(name)
    handles += [Line2D([], [], color="0.3"), Line2D([], [], color="0.3", ls="--")]
    names += ["(e-g) solid: chamber A (extension)", "(e-g) dashed: chamber B"]
    legend_below(fig, handles, names, ncol=3)
    return fig


def _eff(x, digits=4) -> str:
    """An efficiency, or '–' where the model reports none (braking, underfilled chambers)."""
    return "–" if x is None or x != x else sigfig(x, digits)


def figure14_summary(model: MotorModel, run: Run) -> str:
    """The key numbers of Figure 14 (3-4 significant digits)."""
    gaps = ", ".join(f"{k} Re {sigfig(v, 3)} ({run.gap_regimes[k]})" for k, v in run.gap_reynolds.items())
    losses = ", ".join(f"{k} {sigfig(v.to('hp').m, 3)}" for k, v in run.losses.items())
    return "\n".join([
        f"Figure 14 summary: {model.modules} modules, periodic steady state in {run.periods} period(s) "
        f"(cycle-to-cycle change {'below' if run.cycle_change < 1e-6 else 'ABOVE'} 1e-6 of dp); regime: {run.regime}",
        f"  chamber pressure {sigfig(run.min_pressure.to('psi').m)} to {sigfig(run.max_pressure.to('psi').m)} psi "
        f"(vapour pressure {sigfig(run.vapour_pressure.to('psi').m, 3)} psi; cavitation: "
        f"{'yes' if run.cavitation else 'no'}, largest cavity {sigfig(run.max_cavity_volume.to('in**3').m, 3)} in^3)",
        f"  gaps: {gaps}; leakage {sigfig(sum(v.to('gpm').m for v in run.leakage_flows.values()), 4)} gpm; "
        f"ports' jet Mach number {sigfig(run.port_mach, 2)} (eq. 25 incompressible: "
        f"{'yes' if run.port_mach < PORT_MACH_LIMIT else 'NO'}), cavitation number "
        f"{sigfig(run.port_cavitation_number, 2)} (choked: {'no' if run.laws['ports not choked'] else 'YES'}; "
        f"cavitating: {'yes' if run.port_cavitation else 'no'})",
        f"  mean supply flow {sigfig(run.mean_supply_flow.to('gpm').m)} gpm (ideal D N "
        f"{sigfig(run.ideal_flow.to('gpm').m)}), volumetric efficiency {_eff(run.volumetric_efficiency)}",
        f"  mean torque {sigfig(run.mean_torque.to('ft*lbf').m)} ft·lbf (dp D/2pi "
        f"{sigfig(run.ideal_torque.to('ft*lbf').m)}), ripple {sigfig(100 * run.ripple, 3)} %, "
        f"mechanical efficiency {_eff(run.mechanical_efficiency)}",
        f"  power: hydraulic {sigfig(run.hydraulic_power.to('hp').m)} hp, shaft {sigfig(run.shaft_power.to('hp').m)} "
        f"hp, overall efficiency {_eff(run.efficiency)}",
        f"  losses [hp]: {losses}; compression {sigfig(run.compression.to('hp').m, 3)}; "
        f"energy balance closes to {'better' if abs(run.energy_balance) < 1e-4 else 'WORSE'} than 1e-4 of the input",
    ])


def study_table(rows: list[StudyRow], title: str):
    """A study's rows as a Markdown table."""
    records = [{"parameter": r.parameter, "value": f"{r.value:~.4g}" if hasattr(r.value, "units") else sigfig(r.value),
                "mean torque [ft·lbf]": sigfig(r.mean_torque.to("ft*lbf").m, 5),
                "ripple [%]": sigfig(100 * r.ripple, 3), "peak P [psi]": sigfig(r.max_pressure.to("psi").m, 4),
                "least P [psi]": sigfig(r.min_pressure.to("psi").m, 4),
                "mean flow [gpm]": sigfig(r.mean_supply_flow.to("gpm").m, 4),
                "throttling [hp]": sigfig(r.throttling.to("hp").m, 3), "efficiency": _eff(r.efficiency),
                "cavity [in³]": sigfig(r.max_cavity_volume.to("in**3").m, 3)}
               for r in rows]
    return markdown(pd.DataFrame(records), title, index=False)


@styled
def draw_valve_study(study: dict[str, list[StudyRow]], fig=None):
    """Mean torque, ripple, peak pressure and throttling loss against each valve parameter."""
    fig = fig or figure(6.6)
    axes = fig.subplots(4, len(study), sharey="row", squeeze=False)
    units = {"valve_advance": "deg", "port_area": "in**2", "valve_overlap": "deg"}
    for j, (name, rows) in enumerate(study.items()):
        x = [r.value.to(units.get(name, str(r.value.units))).m for r in rows]
        for i, (what, f) in enumerate((("mean torque [ft·lbf]", lambda r: r.mean_torque.to("ft*lbf").m),
                                       ("ripple [%]", lambda r: 100 * r.ripple),
                                       ("peak pressure [psi]", lambda r: r.max_pressure.to("psi").m),
                                       ("throttling [hp]", lambda r: r.throttling.to("hp").m))):
            axes[i, j].plot(x, [f(r) for r in rows], "o-")
            axes[i, j].grid(True, alpha=0.3)
            if j == 0:
                axes[i, j].set_ylabel(what, fontsize=SMALL)
        axes[-1, j].set_xlabel(f"{name.replace('_', ' ')} [{units.get(name, '')}]")
    fig.tight_layout()
    return fig


@styled
def draw_performance(maps: dict, pdm_motor, fig=None, name: str = "axial motor", ratings=None):
    """A control-volume motor (``name``) in the PDM's Figure 3 format at each condition: (a) speed against flow for
    several differential pressures, (b) mean torque against differential pressure; the 288-56-3 for comparison, and
    the motor's ``ratings`` (label -> :class:`pmcalc.rating.Rating`) marked on (b); (a) above (b), the legends
    beside them."""
    fig = fig or figure(6.0)
    ax, bx = fig.subplots(2, 1)
    styles = ("-", "--", ":")
    for (label, mp), ls in zip(maps.items(), styles, strict=False):
        dps = mp["differential_pressure"].to("psi").m
        for j, dp in enumerate(dps):
            ax.plot(mp["mean_supply_flow"].to("gpm").m[:, j], mp["rotary_speed"].to("rpm").m, ls=ls, color=f"C{j}",
                    label=f"{sigfig(dp)} psi, {label}")
        bx.plot(dps, mp["mean_torque"].to("ft*lbf").m.mean(axis=0), ls=ls, color="k", marker="o",
                label=f"{name}, {label}")
    q = Q_(np.linspace(pdm_motor.flow_min.m, pdm_motor.flow_max.m, 20), "gpm")
    ax.plot(q.m, pdm_motor.speed(q, pdm_motor.operating_differential_pressure).to("rpm").m, color="0.5", lw=2,
            label=f"{pdm_motor.name} at {sigfig(pdm_motor.operating_differential_pressure.to('psi').m)} psi")
    dp = Q_(np.linspace(0, pdm_motor.stall_differential_pressure.to("psi").m, 20), "psi")
    bx.plot(dp.m, pdm_motor.torque(dp).to("ft*lbf").m, color="0.5", lw=2, label=pdm_motor.name)
    ax.set(xlabel="flow rate [gpm]", ylabel="rotor speed [rpm]", title="(a) speed against flow")
    bx.set(xlabel="differential pressure [psi]", ylabel="mean torque [ft·lbf]", title="(b) torque")
    mark_ratings(bx, ratings or {}, label_prefix=f"{name} ")
    for a in (ax, bx):
        a.grid(True, alpha=0.3)
    fig.tight_layout()
    legend_beside(ax)
    legend_beside(bx)
    return fig


def performance_table(maps: dict, name: str = "axial motor", condition: str = "water", across: str = "piston"):
    """Per condition (``maps``' keys, in the column ``condition``) and operating point: speed, flow, torque, the
    three efficiencies, and the numbers that decide the laws there (the gaps' Reynolds numbers, the ports' jet Mach
    number and cavitation number, in one column to fit the printed page)."""
    records = []
    for label, mp in maps.items():
        for i, n in enumerate(mp["rotary_speed"].to("rpm").m):
            for j, dp in enumerate(mp["differential_pressure"].to("psi").m):
                records.append({condition: label, "speed [rpm]": sigfig(n), "dp [psi]": sigfig(dp),
                                "flow [gpm]": sigfig(mp["mean_supply_flow"].to("gpm").m[i, j], 3),
                                "torque [ft·lbf]": sigfig(mp["mean_torque"].to("ft*lbf").m[i, j], 4),
                                "volumetric": _eff(mp["volumetric_efficiency"][i, j], 3),
                                "mechanical": _eff(mp["mechanical_efficiency"][i, j], 3),
                                "overall": _eff(mp["efficiency"][i, j], 3),
                                f"Re {across} / gland": f"{sigfig(mp['piston_reynolds'][i, j], 2)} / "
                                                     f"{sigfig(mp['gland_reynolds'][i, j], 2)}",
                                "jet Mach / σ": f"{sigfig(mp['port_mach'][i, j], 2)} / "
                                                f"{sigfig(mp['port_cavitation_number'][i, j], 2)}"})
    return markdown(pd.DataFrame(records), f"Performance of the {name}", index=False)


@styled
def draw_gap_regimes(study: list[dict], transition: tuple[float, float], fig=None):
    """The gaps' largest Reynolds numbers against temperature with the all-regime and the laminar law, the
    transition band (on the gap's own Reynolds number), and the motor's leakage with either law: rows of
    :func:`pmcalc.control_volume.gap_study`; the Reynolds numbers above the leakage, the legends beside
    them."""
    fig = fig or figure(6.6)
    ax1, ax2 = fig.subplots(2, 1, sharex=True)
    T = [r["temperature"].to("degC").m for r in study]
    ax1.axhspan(*transition, color="0.85", label="transition band")
    for key, colour in (("piston", "C0"), ("gland", "C1")):
        ax1.plot(T, [r[f"{key}_reynolds"] for r in study], "o-", color=colour, label=f"{key}, all regimes")
        ax1.plot(T, [r[f"laminar_{key}_reynolds"] for r in study], "s--", color=colour, label=f"{key}, laminar law")
    ax1.set_yscale("log")
    ax1.set_ylabel("largest gap Reynolds number over the cycle, Re", fontsize=SMALL)
    quiet_xlabel(ax1, "water temperature (C)")
    ax1.grid(True, which="both", alpha=0.3)
    ax2.plot(T, [r["leakage"].to("gpm").m for r in study], "o-", color="C2", label="all regimes")
    ax2.plot(T, [r["laminar_leakage"].to("gpm").m for r in study], "s--", color="C3", label="laminar law")
    ax2.set_xlabel("water temperature (C)")
    ax2.set_ylabel("mean leakage of the motor (gpm)")
    ax2.grid(True, alpha=0.3)
    fig.tight_layout()
    legend_beside(ax1)
    legend_beside(ax2)
    return fig
