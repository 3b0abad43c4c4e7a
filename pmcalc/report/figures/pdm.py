"""Figures 2 and 3 of the paper rebuilt: the PDM survey and the 288-56-3 curves (sec. 2)."""

from __future__ import annotations

import numpy as np

from ... import requirements as req
from ...core.units import Q_, sigfig
from ...pdm import PDM
from ...pdm_capability import SurveyPoint, requirement_band
from .common import SMALL, figure, legend_below, legend_beside, quiet_xlabel, styled


@styled
def draw_survey(points: list[SurveyPoint], rocks, ratio, depth_of_cut, speed):
    """Figure 2: torque and power against motor size (:func:`pmcalc.pdm_capability.survey_points`),
    with the requirement bands; (a) above (b), each the column's width."""
    fig = figure(6.4)
    ax_t, ax_p = fig.subplots(2, 1, sharex=True)
    od = Q_(np.linspace(2.0, 10.0, 60), "in")
    for rock, color in zip(rocks, ("tab:red", "tab:orange", "tab:green", "tab:purple"), strict=False):
        t_lo, t_hi, p_lo, p_hi = requirement_band(od, ratio, rock.ucs, depth_of_cut, speed)
        label = f"required, {rock.label}"
        ax_t.fill_between(od.m, t_lo.to("ft*lbf").m, t_hi.to("ft*lbf").m, color=color, alpha=0.25, label=label)
        ax_p.fill_between(od.m, p_lo.to("hp").m, p_hi.to("hp").m, color=color, alpha=0.25, label=label)
    for p in points:
        od = p.outer_diameter.to("in").m
        if p.operating_torque is not None:
            ax_t.plot(od, p.operating_torque.to("ft*lbf").m, "ks", ms=7)
        if p.stall_torque is not None:
            ax_t.plot(od, p.stall_torque.to("ft*lbf").m, "ks", mfc="none", ms=7)
        shown = p.operating_torque if p.operating_torque is not None else p.stall_torque
        # a name to the right of its point, or to its left in the right half (off the bands' ends)
        right = od > 6.0
        side = dict(xytext=(-6 if right else 6, -4), ha="right" if right else "left", va="top",
                    textcoords="offset points", fontsize=SMALL)
        ax_t.annotate(p.name, (od, shown.to("ft*lbf").m), **side)
        if p.power is not None:
            marker = "o" if p.power_from.startswith("model") else "^"
            ax_p.plot(od, p.power.to("hp").m, "k" + marker, ms=7)
            ax_p.annotate(f"{p.name}\n({p.power_from})", (od, p.power.to("hp").m), **side)
    r0, r1 = ratio.to("dimensionless").m
    quiet_xlabel(ax_t, "motor outer diameter [in]")
    ax_t.set(ylabel="torque [ft·lbf]", yscale="log",
             title=f"(a) torque: rated (filled), stall (open); required at {sigfig(depth_of_cut.to('in/rev').m)} "
                   "in/rev")
    ax_p.set(xlabel="motor outer diameter [in]", ylabel="power [hp]", yscale="log",
             title=f"(b) power; required at {sigfig(speed.to('rpm').m)} rpm")
    for ax in (ax_t, ax_p):
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(loc="lower right", title=f"bits {r0:g}-{r1:g} x motor OD")
    fig.tight_layout()
    return fig


@styled
def draw_pdm(motor: PDM, flows=None, pressures=None):
    """Figure 3: speed and torque of a PDM.

    (a) in the paper's layout: speed against differential pressure for several flow
    rates (left axis), torque against differential pressure (right axis), the
    recommended operating line dashed and the stall marked; (b) speed against flow
    rate for several differential pressures. (a) above (b), their legends beside them.
    """
    flows = flows if flows is not None else Q_(np.linspace(motor.flow_min.m, motor.flow_max.m, 5), "gpm")
    stall = motor.stall_differential_pressure.to("psi").m
    pressures = pressures if pressures is not None else Q_(np.linspace(0, stall, 5), "psi")
    dp = Q_(np.linspace(0, stall, 61), "psi")
    fig = figure(6.2)
    ax, ax_q = fig.subplots(2, 1)
    for q in np.atleast_1d(flows.to("gpm").m):
        ax.plot(dp.m, motor.speed(Q_(q, "gpm"), dp).to("rpm").m, label=f"{q:g} gpm")
    ax.set(xlabel="differential pressure [psi]", ylabel="speed [rpm]", ylim=(0, None), xlim=(0, stall * 1.05),
           title=f"(a) {motor.name}: speed (left) and torque (right)")
    ax.axvline(motor.operating_differential_pressure.to("psi").m, color="k", ls="--", lw=1)
    ax_t = ax.twinx()
    ax_t.plot(dp.m, motor.torque(dp).to("ft*lbf").m, color="k", lw=2.5)
    ax_t.plot([motor.operating_differential_pressure.m], [motor.operating_torque.to("ft*lbf").m], "ko")
    ax_t.plot([stall], [motor.stall_torque.to("ft*lbf").m], "kX", ms=9)
    ax_t.annotate("operating line (its rating)", (motor.operating_differential_pressure.m, motor.operating_torque.m),
                  xytext=(-80, 20), textcoords="offset points", fontsize=SMALL)
    ax_t.annotate("stall", (stall, motor.stall_torque.to("ft*lbf").m), xytext=(-35, -15),
                  textcoords="offset points", fontsize=SMALL)
    ax_t.set(ylabel="torque [ft·lbf]", ylim=(0, None))
    q = Q_(np.linspace(motor.flow_min.m, motor.flow_max.m, 41), "gpm")
    for p in np.atleast_1d(pressures.to("psi").m):
        ax_q.plot(q.m, motor.speed(q, Q_(p, "psi")).to("rpm").m, label=f"{p:g} psi")
    ax_q.set(xlabel="flow rate [gpm]", ylabel="speed [rpm]", title="(b) speed against flow rate", ylim=(0, None))
    for a in (ax, ax_q):
        a.grid(True, alpha=0.3)
    fig.tight_layout()
    legend_beside(ax, twins=(ax_t,), title="flow rate")
    legend_beside(ax_q, twins=(ax_t,), title="differential\npressure")
    return fig


def pdm_summary(motor: PDM) -> str:
    """Key numbers of Figure 3 (3-4 significant digits)."""
    q = [motor.flow_min, motor.flow_max]
    lines = [f"{motor.name}: torque factor {sigfig(motor.torque_factor.m)} ft·lbf/psi, "
             f"calibrated mechanical efficiency {sigfig(motor.mechanical_efficiency, 3)}, "
             f"displacement {sigfig(motor.displacement.to('gal/rev').m)} gal/rev (assumed), "
             f"slip coefficient {sigfig(motor.slip_coefficient.to('gpm/psi').m)} gpm/psi (assumed)"]
    for name, dp in (("no load", Q_(0.0, "psi")), ("operating line", motor.operating_differential_pressure),
                     ("stall", motor.stall_differential_pressure)):
        speeds = ", ".join(f"{sigfig(qq.m)} gpm: {sigfig(motor.speed(qq, dp).to('rpm').m)} rpm" for qq in q)
        power = ", ".join(f"{sigfig(motor.output_power(qq, dp).to('hp').m)}" for qq in q)
        eff = ", ".join(f"{sigfig(motor.efficiency(qq, dp), 3)}" for qq in q) if dp.m > 0 else "-"
        lines.append(f"  {name} ({sigfig(dp.to('psi').m)} psi): T = {sigfig(motor.torque(dp).to('ft*lbf').m)} "
                     f"ft·lbf; speed {speeds}; power [hp] {power}; efficiency {eff}")
    return "\n".join(lines)


@styled
def overlay(axes, motor: PDM, *, color="tab:blue"):
    """The motor's envelope on the four nomograph panels (pmcalc.report.figures.nomograph.draw's axes).

    (b) ROP lines at the motor's speed range (max flow at no load, min flow at the
    operating line); (c) its operating and stall torques; (d) its (torque, power)
    envelope between the minimum and maximum flow, from zero to stall.
    """
    ax_a, ax_b, ax_c, ax_d = np.asarray(axes).ravel()
    arts = []
    n_fast = motor.speed(motor.flow_max, Q_(0.0, "psi"))
    n_slow = motor.speed(motor.flow_min, motor.operating_differential_pressure)
    x_max = ax_b.get_xlim()[1]
    doc = Q_(np.linspace(1e-4, x_max, 20), "in/rev")
    for n, ls in ((n_fast, "-"), (n_slow, "--")):
        rop = req.rate_of_penetration(doc, n).to("ft/hr").m
        arts += ax_b.plot(doc.m, rop, color=color, ls=ls, lw=2.2, alpha=0.7,
                          label=f"{motor.name}: {sigfig(n.to('rpm').m, 3)} rpm")
    for t, ls, what in ((motor.operating_torque, "--", "operating"), (motor.stall_torque, ":", "stall")):
        arts.append(ax_c.axhline(t.to("ft*lbf").m, color=color, ls=ls, lw=2,
                                 label=f"{motor.name} {what}: {sigfig(t.to('ft*lbf').m, 3)} ft·lbf"))
    dp = Q_(np.linspace(0, motor.stall_differential_pressure.to("psi").m, 40), "psi")
    t = motor.torque(dp).to("ft*lbf").m
    p_lo = motor.output_power(motor.flow_min, dp).to("hp").m
    p_hi = motor.output_power(motor.flow_max, dp).to("hp").m
    arts.append(ax_d.fill_between(t, p_lo, p_hi, color=color, alpha=0.3, label=f"{motor.name} envelope"))
    legend_below(ax_a.figure, ncol=3)  # the nomograph's legend, with the motor's lines
    return arts
