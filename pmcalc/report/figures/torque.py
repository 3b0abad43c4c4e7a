"""Torque figures of the piston-motor chapter (paper secs. 3 and 4.3-4.4).

- :func:`draw_swash`: Figure 4b's torque generation in a swash-plate motor, per piston and
  summed, and the ripple against the piston count (odd and even);
- :func:`draw_housing`: the torque available in a 2-7/8 in housing against the sec. 2 requirement;
- :func:`draw_contact`: Figure 12's content, F_T / F_A against pressure angle for several
  friction coefficients, with the self-locking region;
- :func:`draw_module`: the torque of one module against rotor angle, with and without
  friction and inertia;
- :func:`draw_phased_motors`: motors of 1-4 phased modules, running and at rest (start-up).

Each has a ``*_summary`` giving its key numbers (3-4 significant digits), as text or, when
wide, as a Markdown table. The analysis (ripple sweeps, sizing, phasing studies) is model
code: these functions take its results and only draw and print them.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from ... import forces
from ...axial_module import AxialModule, Motor, PhasingRow
from ...core.units import Q_, sigfig
from ...housing import HousingComparison
from ...kinematics import law_title
from ...swashplate import RippleSweep, SwashPlateMotor
from ..tables import markdown
from .common import deg_axis, figure, legend_below, legend_beside, quiet_xlabel, styled

PISTON_COUNTS = tuple(range(3, 13))
MODULES = (1, 2, 3, 4)
FRICTIONS = (0.0, 0.05, 0.1, 0.15, 0.2)


def _ft(q) -> str:
    return sigfig(q.to("ft*lbf").m)


# --- Figure 4b: the swash-plate motor -------------------------------------------------------------

@styled
def draw_swash(motor: SwashPlateMotor, differential_pressure, sweep: RippleSweep, fig=None):
    """(a) torque of each piston and their sum against barrel angle; (b) the ``sweep`` of ripple against count;
    (a) above (b), the legends beside them."""
    fig = fig or figure(5.4)
    ax, bx = fig.subplots(2, 1)
    th = Q_(np.linspace(0, 360, 1441), "deg")
    each = motor.piston_torque(th, differential_pressure).to("in*lbf").m
    for i, row in enumerate(each):
        ax.plot(th.m, row, color="0.6", lw=0.8, label="each piston" if i == 0 else None)
    ax.plot(th.m, each.sum(axis=0), color="C0", lw=2, label=f"{motor.pistons} pistons (sum)")
    even = motor.with_pistons(motor.pistons + 1)
    ax.plot(th.m, even.torque(th, differential_pressure).to("in*lbf").m, color="C1", lw=1.2,
            label=f"{even.pistons} pistons (sum)")
    deg_axis(ax)
    ax.set(xlabel=r"barrel angle $\theta$ [deg]", ylabel="torque [in·lbf]",
           title=f"(a) torque generation at {sigfig(differential_pressure.to('psi').m)} psi")
    counts = np.array(sweep.pistons)
    bx.bar(counts, 100 * np.array(sweep.ripple), color=["C0" if n % 2 else "C1" for n in counts])
    bx.plot(counts, 100 * np.array(sweep.closed_form), "k_", ms=14, label="closed form")
    bx.set(xlabel="number of pistons $n_p$", ylabel="torque ripple (max - min)/mean [%]",
           title="(b) ripple: odd (blue) against even (orange) counts", xticks=counts)
    bx.grid(True, axis="y", alpha=0.3)
    fig.tight_layout()
    legend_beside(ax)
    legend_beside(bx)
    return fig


def swash_summary(motor: SwashPlateMotor, differential_pressures, sweep: RippleSweep) -> str:
    """Geometry, displacement, mean torque and ripple of the swash-plate motor."""
    lines = [f"Figure 4b summary: {motor.pistons} pistons of {sigfig(motor.piston_bore.to('in').m)} in bore on a "
             f"{sigfig(motor.pitch_radius.to('in').m)} in pitch radius, swash angle "
             f"{sigfig(motor.swash_angle.to('deg').m)} deg: stroke {sigfig(motor.stroke.to('in').m)} in, "
             f"D = {sigfig(motor.displacement.to('in**3/rev').m)} in^3/rev"]
    for dp in differential_pressures:
        s = motor.stats(dp)
        lines.append(f"  at {sigfig(dp.to('psi').m)} psi: mean {_ft(s.mean)} ft·lbf (dp D/2pi = "
                     f"{_ft(motor.ideal_mean_torque(dp))}), min {_ft(s.minimum)}, max {_ft(s.maximum)} ft·lbf")
    table = pd.DataFrame({
        "ripple [%]": [sigfig(r * 100, 3) for r in sweep.ripple],
        "closed form [%]": [sigfig(r * 100, 3) for r in sweep.closed_form],
        "ripples per rev": list(sweep.ripples_per_revolution),
    }, index=pd.Index(sweep.pistons, name="pistons"))
    return "\n".join(lines) + "\n" + table.T.to_string()


# --- the housing: why the swash plate is defeated ---------------------------------------------------

@styled
def draw_housing(comparison: HousingComparison, fig=None):
    """Horizontal bars of the torques in the comparison, the requirement as a line (its legend under the axes)."""
    fig = fig or figure(4.6)
    ax = fig.subplots()
    rows = (comparison.requirement, *comparison.entries)[::-1]
    labels = [f"{e.motor}\n{e.condition}" for e in rows]
    colors = ["C2" if e.motor.startswith("axial") else "C0" if e.motor.startswith("swash") else
              "C1" if e.motor.startswith("PDM") else "0.5" for e in rows]
    ax.barh(labels, [e.torque.to("ft*lbf").m for e in rows], color=colors)
    ax.axvline(comparison.requirement.torque.to("ft*lbf").m, color="crimson", lw=1.2, ls="--",
               label="requirement (sec. 2)")
    ax.set_xscale("log")
    ax.set(xlabel="mean torque [ft·lbf] (log scale)", title="Torque in a 2-7/8 in housing")
    ax.grid(True, axis="x", alpha=0.3, which="both")
    fig.tight_layout()
    legend_beside(ax, side="below")
    return fig


def housing_table(comparison: HousingComparison):
    """The comparison as a Markdown table: torque and share of the requirement."""
    c = comparison
    rows = [{"motor": e.motor, "condition": e.condition, "torque [ft·lbf]": _ft(e.torque),
             "of requirement": f"{sigfig(100 * c.share(e), 3)} %"} for e in (c.requirement, *c.entries)]
    return markdown(pd.DataFrame(rows), "Housing summary", index=False)


# --- Figure 12: the contact --------------------------------------------------------------------------

@styled
def draw_contact(frictions=FRICTIONS, highlight: float = 0.05, fig=None):
    """F_T / F_A (eq. 14) and the drive efficiency against pressure angle, several mu: (a) above (b), one legend
    under both."""
    fig = fig or figure(5.6)
    ax, bx = fig.subplots(2, 1, sharex=True)
    phi = np.linspace(0, 80, 801)
    for mu in frictions:
        ratio = forces.tangential_force(Q_(1, "lbf"), Q_(phi, "deg"), mu).to("lbf").m
        (line,) = ax.plot(phi, ratio, label=f"mu = {mu:g}")
        if mu > 0:
            eff = forces.drive_efficiency(Q_(phi[1:], "deg"), mu)
            bx.plot(phi[1:], eff, color=line.get_color(), label=f"mu = {mu:g}")
            best = forces.best_pressure_angle(mu).to("deg").m
            bx.plot([best], [forces.drive_efficiency(Q_(best, "deg"), mu)], "o", color=line.get_color(), ms=4)
    lam = forces.friction_angle(highlight).to("deg").m
    for a in (ax, bx):
        a.axvspan(0, lam, color="crimson", alpha=0.15, label=f"self-locking at mu = {highlight:g}")
        a.grid(True, alpha=0.3)
        a.set_xlim(0, 80)
    quiet_xlabel(ax, r"pressure angle $\phi$ [deg]")
    bx.set_xlabel(r"pressure angle $\phi$ [deg]")
    ax.axhline(0, color="0.3", lw=0.8)
    ax.set_ylim(-0.5, 5)
    ax.set(ylabel=r"$F_T / F_A$", title="(a) eq. (14): tangential over axial force")
    bx.set_ylim(-0.5, 1.0)
    bx.set(ylabel=r"$F_T(\mu)/F_T(0)$", title="(b) drive efficiency; dots at 45 deg + atan(mu)/2")
    legend_below(fig, *ax.get_legend_handles_labels(), ncol=3)
    return fig


def contact_summary(frictions=FRICTIONS, angles=(5, 10, 20, 30, 45, 60, 75)) -> str:
    rows = {}
    for mu in frictions:
        ratio = forces.tangential_force(Q_(1, "lbf"), Q_(list(angles), "deg"), mu).to("lbf").m
        lam = forces.friction_angle(mu).to("deg").m
        rows[f"mu = {mu:g}"] = [sigfig(lam, 3), sigfig(forces.best_pressure_angle(mu).to("deg").m, 3)] + [
            sigfig(x, 3) for x in ratio]
    index = ["locks below [deg]", "best efficiency at [deg]"] + [f"F_T/F_A at {a} deg" for a in angles]
    return "Figure 12 summary\n" + pd.DataFrame(rows, index=index).to_string()


# --- one module ------------------------------------------------------------------------------------------

def _cases(module: AxialModule, speed, high_speed):
    return (
        ("ideal: no friction, no inertia", dict(rotary_speed=Q_(0, "rpm"), friction=0.0)),
        (f"friction mu = {module.friction:g}", dict(rotary_speed=Q_(0, "rpm"))),
        (f"inertia at {sigfig(high_speed.to('rpm').m)} rpm", dict(rotary_speed=high_speed, friction=0.0)),
        (f"friction and inertia at {sigfig(speed.to('rpm').m)} rpm", dict(rotary_speed=speed)),
        (f"friction and inertia at {sigfig(high_speed.to('rpm').m)} rpm", dict(rotary_speed=high_speed)),
    )


@styled
def draw_module(module: AxialModule, differential_pressure, speed, high_speed, fig=None):
    """(a) axial force and (b) torque of one module against rotor angle, (a) above (b), the legends beside them."""
    fig = fig or figure(5.6)
    ax, bx = fig.subplots(2, 1, sharex=True)
    th = Q_(np.linspace(0, 360, 1441), "deg")
    for w, ls in ((Q_(0, "rpm"), "-"), (speed, "--"), (high_speed, ":")):
        ax.plot(th.m, module.axial_force(th, differential_pressure, w).to("lbf").m, ls=ls,
                label=f"{sigfig(w.to('rpm').m)} rpm")
    for label, kw in _cases(module, speed, high_speed):
        bx.plot(th.m, module.torque(th, differential_pressure, **kw).to("ft*lbf").m, label=label,
                lw=1.8 if label.startswith("ideal") else 1.1)
    bx.axhline(module.ideal_mean_torque(differential_pressure).to("ft*lbf").m, color="0.3", lw=0.8, ls="-.",
               label=r"$\Delta p\,D/2\pi$")
    for a in (ax, bx):
        deg_axis(a)
        a.axhline(0, color="0.3", lw=0.6)
    quiet_xlabel(ax, r"rotor angle $\theta$ [deg]")
    bx.set_xlabel(r"rotor angle $\theta$ [deg]")
    ax.set(ylabel="axial force on the cam $F_A$ [lbf]", title="(a) eq. (11), piston double-acting")
    bx.set(ylabel="torque $T$ [ft·lbf]", title=f"(b) eq. (15) at {sigfig(differential_pressure.to('psi').m)} psi")
    fig.tight_layout()
    legend_beside(ax)
    legend_beside(bx)
    return fig


def module_summary(module: AxialModule, differential_pressure, speed, high_speed) -> str:
    """Geometry, displacement, inertia and the torque cases of one module (means by quadrature)."""
    c = module.cam
    dp = differential_pressure
    ideal = module.ideal_mean_torque(dp)
    return "\n".join([
        f"Module summary: {law_title(c.law)}, m = {c.harmonics}, S = {sigfig(c.stroke.to('in').m)} in, "
        f"r = {sigfig(c.radius.to('in').m)} in, A_p = {sigfig(module.piston_area.to('in**2').m)} in^2, "
        f"m_p = {sigfig(module.piston_mass.to('lb').m)} lb, at {sigfig(dp.to('psi').m)} psi",
        f"  D = 2 m A_p S = {sigfig(module.displacement.to('in**3/rev').m)} in^3/rev; dp D/(2 pi) = {_ft(ideal)} "
        f"ft·lbf; ideal flow at {sigfig(speed.to('rpm').m)} rpm {sigfig(module.ideal_flow(speed).to('gpm').m)} gpm",
        f"  peak inertia force m_p a omega^2: {sigfig(module.peak_inertia_force(speed).to('lbf').m, 3)} lbf at "
        f"{sigfig(speed.to('rpm').m)} rpm, {sigfig(module.peak_inertia_force(high_speed).to('lbf').m, 3)} lbf at "
        f"{sigfig(high_speed.to('rpm').m)} rpm (pressure force {sigfig(module.pressure_force(dp).to('lbf').m)} lbf)",
    ])


def module_cases_table(module: AxialModule, differential_pressure, speed, high_speed):
    """The torque of one module in each case of :func:`draw_module`: mean (quadrature), range, absorbing angle."""
    ideal = module.ideal_mean_torque(differential_pressure)
    rows = []
    for label, kw in _cases(module, speed, high_speed):
        s = module.stats(differential_pressure, **kw)
        rows.append({"case": label, "mean [ft·lbf]": _ft(s.mean), "mean / (dp D/2pi)": sigfig(s.mean / ideal, 4),
                     "min": _ft(s.minimum), "max": _ft(s.maximum),
                     "absorbing [deg/rev]": sigfig(s.absorbing.to("deg").m, 3)})
    return markdown(pd.DataFrame(rows), f"One module at {sigfig(differential_pressure.to('psi').m)} psi", index=False)


# --- motors of phased modules --------------------------------------------------------------------------

@styled
def draw_phased_motors(module: AxialModule, differential_pressure, speed, start_friction: float, modules=MODULES,
                       fig=None):
    """(a) rotor torque running at speed and (b) starting torque at rest with ``start_friction``, 1-4 modules; (a)
    above (b), the legend beside them."""
    fig = fig or figure(5.2)
    ax, bx = fig.subplots(2, 1, sharex=True, sharey=True)
    beta = module.cam.rise_angle.to("deg").m
    th = Q_(np.linspace(0, 2 * beta, 1201), "deg")
    for n in modules:
        motor = Motor(module, n)
        (line,) = ax.plot(th.m, motor.torque(th, differential_pressure, speed).to("ft*lbf").m, label=f"{n}")
        bx.plot(th.m, motor.torque(th, differential_pressure, Q_(0, "rpm"), start_friction).to("ft*lbf").m,
                color=line.get_color())
    for a in (ax, bx):
        deg_axis(a, 2 * beta, beta / 4)
        a.axhline(0, color="0.3", lw=0.8)
        a.set_ylabel("rotor torque [ft·lbf]")
    quiet_xlabel(ax, r"rotor angle $\theta$ [deg] (one rise-return period)")
    bx.set_xlabel(r"rotor angle $\theta$ [deg] (one rise-return period)")
    ax.set(
           title=f"(a) running at {sigfig(speed.to('rpm').m)} rpm, {sigfig(differential_pressure.to('psi').m)} psi, "
                 f"mu = {module.friction:g}")
    bx.set(title=f"(b) at rest: starting torque, mu = {start_friction:g}")
    fig.tight_layout()
    legend_beside(ax, title="modules")
    return fig


def phasing_table(rows: list[PhasingRow]):
    """A :func:`pmcalc.axial_module.phasing_study` as a Markdown table."""
    records = []
    for r in rows:
        s = r.running
        record = {"modules": r.modules, "phase step [deg]": sigfig(r.phase_step.to("deg").m),
                  "D [in^3/rev]": sigfig(r.displacement.to("in**3/rev").m), "mean [ft·lbf]": _ft(s.mean),
                  "min": _ft(s.minimum), "max": _ft(s.maximum), "ripple [%]": sigfig(100 * s.ripple, 3)}
        for mu, st in r.start.items():
            record[f"starts, mu = {mu:g}"] = "yes" if st.can_start else f"no ({sigfig(st.blocked.to('deg').m, 3)} deg)"
        records.append(record)
    return markdown(pd.DataFrame(records), "Motors of phased modules (mean on a uniform 3600-point periodic grid; "
                                           "no: rotor angle per revolution it cannot start from)", index=False)


def law_table(study: dict):
    """A :func:`pmcalc.axial_module.law_study` as a Markdown table: ripple and least starting torque per law."""
    records = []
    for law, rows in study.items():
        for r in rows:
            (st,) = r.start.values()
            records.append({"law": law_title(law), "modules": r.modules, "mean [ft·lbf]": _ft(r.running.mean),
                            "ripple [%]": sigfig(100 * r.running.ripple, 3), "least start [ft·lbf]": _ft(st.minimum),
                            "starts": "yes" if st.can_start else "no"})
    (mu,) = next(iter(study.values()))[0].start
    return markdown(pd.DataFrame(records), f"Cam laws in a motor (same S, r, m; mu = {mu:g})", index=False)
