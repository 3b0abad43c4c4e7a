"""Torque figures of the piston-motor chapter (paper secs. 3 and 4.3-4.4).

- :func:`draw_swash`: Figure 4b's torque generation in a swash-plate motor, per piston and
  summed, and the ripple against the piston count (odd and even);
- :func:`draw_housing`: the torque available in a 2-7/8 in housing against the sec. 2 requirement;
- :func:`draw_contact`: Figure 12's content, F_T / F_A against pressure angle for several
  friction coefficients, with the self-locking region;
- :func:`draw_module`: the torque of one module against rotor angle, with and without
  friction and inertia;
- :func:`draw_motor`: motors of 1-4 phased modules, running and at rest (start-up).

Each has a ``*_summary`` giving its key numbers as text (3-4 significant digits).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from ... import forces
from ... import requirements as req
from ...axial_module import AxialModule, Motor, design
from ...core.data import rocks
from ...core.units import Q_, sigfig
from ...kinematics import LAWS, cam, law_title
from ...swashplate import SwashPlateMotor, design_motor, ripple_closed_form

PISTON_COUNTS = tuple(range(3, 13))
MODULES = (1, 2, 3, 4)
FRICTIONS = (0.0, 0.05, 0.1, 0.15, 0.2)


def _deg_axis(ax, top=360, step=45):
    ax.set_xlim(0, top)
    ax.set_xticks(np.arange(0, top + 1, step))
    ax.grid(True, alpha=0.3)


def _ft(q) -> str:
    return sigfig(q.to("ft*lbf").m)


def _clean(x, scale):
    """Zero the rounding residues (|x| < 1e-9 scale) that would print as -7.7e-14."""
    x = np.asarray(x, dtype=float)
    return np.where(np.abs(x) < 1e-9 * scale, 0.0, x)


# --- Figure 4b: the swash-plate motor -------------------------------------------------------------

def draw_swash(motor: SwashPlateMotor, differential_pressure, fig=None):
    """(a) torque of each piston and their sum against barrel angle; (b) ripple against piston count."""
    fig = fig or plt.figure(figsize=(11, 4.2))
    ax, bx = fig.subplots(1, 2)
    th = Q_(np.linspace(0, 360, 1441), "deg")
    each = motor.piston_torque(th, differential_pressure).to("in*lbf").m
    for i, row in enumerate(each):
        ax.plot(th.m, row, color="0.6", lw=0.8, label="each piston" if i == 0 else None)
    ax.plot(th.m, each.sum(axis=0), color="C0", lw=2, label=f"{motor.pistons} pistons (sum)")
    even = SwashPlateMotor(motor.pistons + 1, motor.pitch_radius, motor.piston_bore, motor.swash_angle)
    ax.plot(th.m, even.torque(th, differential_pressure).to("in*lbf").m, color="C1", lw=1.2,
            label=f"{even.pistons} pistons (sum)")
    _deg_axis(ax)
    ax.set(xlabel=r"barrel angle $\theta$ [deg]", ylabel="torque [in·lbf]",
           title=f"(a) torque generation at {sigfig(differential_pressure.to('psi').m)} psi")
    ax.legend(fontsize=8, loc="center right")
    counts = np.array(PISTON_COUNTS)
    ripple = [design_motor(n).stats(differential_pressure).ripple * 100 for n in counts]
    bx.bar(counts, ripple, color=["C0" if n % 2 else "C1" for n in counts])
    bx.plot(counts, [ripple_closed_form(n) * 100 for n in counts], "k_", ms=14, label="closed form")
    bx.set(xlabel="number of pistons $n_p$", ylabel="torque ripple (max - min)/mean [%]",
           title="(b) ripple: odd (blue) against even (orange) counts", xticks=counts)
    bx.legend(fontsize=8)
    bx.grid(True, axis="y", alpha=0.3)
    fig.tight_layout()
    return fig


def swash_summary(motor: SwashPlateMotor, differential_pressures) -> str:
    """Geometry, displacement, mean torque and ripple of the swash-plate motor."""
    lines = [f"Figure 4b summary: {motor.pistons} pistons of {sigfig(motor.piston_bore.to('in').m)} in bore on a "
             f"{sigfig(motor.pitch_radius.to('in').m)} in pitch radius, swash angle "
             f"{sigfig(motor.swash_angle.to('deg').m)} deg: stroke {sigfig(motor.stroke.to('in').m)} in, "
             f"D = {sigfig(motor.displacement.to('in**3/rev').m)} in^3/rev"]
    for dp in differential_pressures:
        s = motor.stats(dp)
        lines.append(f"  at {sigfig(dp.to('psi').m)} psi: mean {_ft(s.mean)} ft·lbf (dp D/2pi = "
                     f"{_ft(motor.ideal_mean_torque(dp))}), min {_ft(s.minimum)}, max {_ft(s.maximum)} ft·lbf")
    dp = differential_pressures[0]
    table = pd.DataFrame({
        "ripple [%]": [sigfig(design_motor(n).stats(dp).ripple * 100, 3) for n in PISTON_COUNTS],
        "closed form [%]": [sigfig(ripple_closed_form(n) * 100, 3) for n in PISTON_COUNTS],
        "ripples per rev": [2 * n if n % 2 else n for n in PISTON_COUNTS],
    }, index=pd.Index(PISTON_COUNTS, name="pistons"))
    return "\n".join(lines) + "\n" + table.T.to_string()


# --- the housing: why the swash plate is defeated ---------------------------------------------------

@dataclass(frozen=True)
class HousingComparison:
    """The torques that a 2-7/8 in housing offers against the bit's requirement."""

    requirement: object
    pdm: object
    swash: dict
    module: object
    modules_needed: int
    swash_pressure_needed: object
    swash_barrel_needed: object
    rows: pd.DataFrame


def housing_comparison(module: AxialModule, swash: SwashPlateMotor, pdm_motor, differential_pressure,
                       swash_rating) -> HousingComparison:
    """Requirement (sec. 2) against the reference PDM, the swash-plate motor and axial modules."""
    d = design()
    rock = rocks()[d["rock"].value]
    need = req.bit_torque(d["bit_diameter"].value, rock.ucs, d["depth_of_cut"].value).to("ft*lbf")
    dp = differential_pressure
    pdm_t = pdm_motor.torque(dp, extrapolate=True).to("ft*lbf")
    sw = {p: swash.stats(Q_(p, "psi")).mean.to("ft*lbf") for p in sorted({dp.to("psi").m, swash_rating.to("psi").m})}
    one = module.mean_torque(dp, d["rotary_speed"].value).to("ft*lbf")
    n_needed = int(math.ceil(need.m / one.m))
    # dp D / (2 pi) = need; pint's rev = 2 pi rad supplies the 2 pi. The barrel scale whose D (as its
    # cube) meets the need at the rating.
    p_needed = (need / swash.displacement).to("psi")
    scale = (need.m / sw[swash_rating.to("psi").m].m) ** (1 / 3)
    barrel = d["swash_barrel_diameter"].value.to("in") * scale
    rows = pd.DataFrame([
        ("requirement", f"{sigfig(d['bit_diameter'].value.to('in').m)} in bit, {rock.label}, "
                        f"{sigfig(d['depth_of_cut'].value.to('in/rev').m)} in/rev", need.m),
        (f"PDM {pdm_motor.name}", f"at {sigfig(dp.to('psi').m)} psi", pdm_t.m),
        *[(f"swash plate, {swash.pistons} pistons", f"at {sigfig(p)} psi", t.m) for p, t in sw.items()],
        ("axial module x 1", f"at {sigfig(dp.to('psi').m)} psi, mu = {sigfig(module.friction)}", one.m),
        (f"axial module x {MODULES[-1]}", f"at {sigfig(dp.to('psi').m)} psi", MODULES[-1] * one.m),
        (f"axial module x {n_needed}", "to meet the requirement", n_needed * one.m),
    ], columns=["motor", "condition", "torque [ft·lbf]"])
    return HousingComparison(need, pdm_t, sw, one, n_needed, p_needed, barrel, rows)


def draw_housing(comparison: HousingComparison, fig=None):
    """Horizontal bars of the torques in the comparison, the requirement as a line."""
    fig = fig or plt.figure(figsize=(9, 3.6))
    ax = fig.subplots()
    rows = comparison.rows.iloc[::-1]
    labels = [f"{m}\n{c}" for m, c in zip(rows["motor"], rows["condition"], strict=True)]
    colors = ["C2" if m.startswith("axial") else "C0" if m.startswith("swash") else "C1" if m.startswith("PDM")
              else "0.5" for m in rows["motor"]]
    ax.barh(labels, rows["torque [ft·lbf]"], color=colors)
    ax.axvline(comparison.requirement.m, color="crimson", lw=1.2, ls="--", label="requirement (sec. 2)")
    ax.set_xscale("log")
    ax.set(xlabel="mean torque [ft·lbf] (log scale)", title="Torque in a 2-7/8 in housing")
    ax.tick_params(axis="y", labelsize=7)
    ax.legend(fontsize=8, loc="lower right")
    ax.grid(True, axis="x", alpha=0.3, which="both")
    fig.tight_layout()
    return fig


def housing_summary(comparison: HousingComparison, swash_rating) -> str:
    c = comparison
    t = c.rows.copy()
    t["torque [ft·lbf]"] = t["torque [ft·lbf]"].map(sigfig)
    t["of requirement"] = [f"{sigfig(100 * float(v) / c.requirement.m, 3)} %" for v in c.rows["torque [ft·lbf]"]]
    return ("Housing summary\n" + t.to_string(index=False)
            + f"\nthe swash-plate motor meets the requirement only at {sigfig(c.swash_pressure_needed.m, 3)} psi, "
              f"or at {sigfig(swash_rating.to('psi').m)} psi with a barrel of "
              f"{sigfig(c.swash_barrel_needed.to('in').m, 3)} in (every length scaled)")


# --- Figure 12: the contact --------------------------------------------------------------------------

def draw_contact(frictions=FRICTIONS, highlight: float = 0.05, fig=None):
    """F_T / F_A (eq. 14) and the drive efficiency against pressure angle, several mu."""
    fig = fig or plt.figure(figsize=(11, 4.2))
    ax, bx = fig.subplots(1, 2)
    phi = np.linspace(0, 80, 801)
    for mu in frictions:
        ratio = forces.tangential_force(Q_(1, "lbf"), Q_(phi, "deg"), mu).to("lbf").m
        (line,) = ax.plot(phi, ratio, label=f"mu = {mu:g}")
        if mu > 0:
            eff = forces.drive_efficiency(Q_(phi[1:], "deg"), mu)
            bx.plot(phi[1:], eff, color=line.get_color(), label=f"mu = {mu:g}")
            lam = forces.friction_angle(mu).to("deg").m
            best = 45 + lam / 2
            bx.plot([best], [forces.drive_efficiency(Q_(best, "deg"), mu)], "o", color=line.get_color(), ms=4)
    lam = forces.friction_angle(highlight).to("deg").m
    for a in (ax, bx):
        a.axvspan(0, lam, color="crimson", alpha=0.15, label=f"self-locking at mu = {highlight:g}")
        a.grid(True, alpha=0.3)
        a.set_xlim(0, 80)
        a.set_xlabel(r"pressure angle $\phi$ [deg]")
    ax.axhline(0, color="0.3", lw=0.8)
    ax.set_ylim(-0.5, 5)
    ax.set(ylabel=r"$F_T / F_A$", title="(a) eq. (14): tangential over axial force")
    bx.set_ylim(-0.5, 1.0)
    bx.set(ylabel=r"$F_T(\mu)/F_T(0)$", title="(b) drive efficiency; dots at 45 deg + atan(mu)/2")
    ax.legend(fontsize=7, loc="upper left")
    fig.tight_layout()
    return fig


def contact_summary(frictions=FRICTIONS, angles=(5, 10, 20, 30, 45, 60, 75)) -> str:
    rows = {}
    for mu in frictions:
        ratio = forces.tangential_force(Q_(1, "lbf"), Q_(list(angles), "deg"), mu).to("lbf").m
        lam = forces.friction_angle(mu).to("deg").m
        rows[f"mu = {mu:g}"] = [sigfig(lam, 3), sigfig(45 + lam / 2, 3)] + [sigfig(x, 3) for x in ratio]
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


def draw_module(module: AxialModule, differential_pressure, speed, high_speed, fig=None):
    """(a) axial force and (b) torque of one module against rotor angle."""
    fig = fig or plt.figure(figsize=(11, 4.4))
    ax, bx = fig.subplots(1, 2)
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
        _deg_axis(a)
        a.set_xlabel(r"rotor angle $\theta$ [deg]")
        a.axhline(0, color="0.3", lw=0.6)
    ax.set(ylabel="axial force on the cam $F_A$ [lbf]", title="(a) eq. (11), piston double-acting")
    bx.set(ylabel="torque $T$ [ft·lbf]", title=f"(b) eq. (15) at {sigfig(differential_pressure.to('psi').m)} psi")
    ax.legend(fontsize=8)
    top = module.torque(th, differential_pressure, high_speed, 0.0).to("ft*lbf").m.max()
    bx.set_ylim(top=1.6 * top)
    bx.legend(fontsize=7, loc="upper center", ncol=2)
    fig.tight_layout()
    return fig


def module_summary(module: AxialModule, differential_pressure, speed, high_speed) -> str:
    c = module.cam
    dp = differential_pressure
    ideal = module.ideal_mean_torque(dp)
    lines = [
        f"Module summary: {law_title(c.law)}, m = {c.harmonics}, S = {sigfig(c.stroke.to('in').m)} in, "
        f"r = {sigfig(c.radius.to('in').m)} in, A_p = {sigfig(module.piston_area.to('in**2').m)} in^2, "
        f"m_p = {sigfig(module.piston_mass.to('lb').m)} lb, at {sigfig(dp.to('psi').m)} psi",
        f"  D = 2 m A_p S = {sigfig(module.displacement.to('in**3/rev').m)} in^3/rev; dp D/(2 pi) = {_ft(ideal)} "
        f"ft·lbf; ideal flow at {sigfig(speed.to('rpm').m)} rpm {sigfig(module.ideal_flow(speed).to('gpm').m)} gpm",
        f"  peak inertia force m_p a omega^2: {sigfig(_peak_inertia(module, speed).to('lbf').m, 3)} lbf at "
        f"{sigfig(speed.to('rpm').m)} rpm, {sigfig(_peak_inertia(module, high_speed).to('lbf').m, 3)} lbf at "
        f"{sigfig(high_speed.to('rpm').m)} rpm (pressure force {sigfig((dp * module.piston_area).to('lbf').m)} lbf)",
    ]
    th = Q_(np.arange(3600) * 0.1, "deg")
    rows = []
    for label, kw in _cases(module, speed, high_speed):
        t = _clean(module.torque(th, dp, **kw).to("ft*lbf").m, ideal.to("ft*lbf").m)
        mean = module.mean_torque(dp, **kw)
        rows.append({"case": label, "mean (quadrature)": _ft(mean), "mean / (dp D/2pi)": sigfig(mean / ideal, 4),
                     "min": sigfig(t.min()), "max": sigfig(t.max()),
                     "absorbing [deg/rev]": sigfig(np.count_nonzero(t < 0) * 0.1, 3)})
    lines.append(pd.DataFrame(rows).set_index("case").to_string())
    return "\n".join(lines)


def _peak_inertia(module: AxialModule, speed):
    th = Q_(np.arange(3600) * 0.1, "deg")
    a = np.abs(module.cam.acceleration_in_time(th, speed).to("m/s**2").m).max()
    return (module.piston_mass * Q_(a, "m/s**2")).to("lbf")


# --- motors of phased modules --------------------------------------------------------------------------

def draw_motor(module: AxialModule, differential_pressure, speed, start_friction: float, fig=None):
    """(a) rotor torque running at speed and (b) starting torque at rest with ``start_friction``, 1-4 modules."""
    fig = fig or plt.figure(figsize=(11, 4.4))
    ax, bx = fig.subplots(1, 2, sharey=True)
    beta = module.cam.rise_angle.to("deg").m
    th = Q_(np.linspace(0, 2 * beta, 1201), "deg")
    for n in MODULES:
        motor = Motor(module, n)
        (line,) = ax.plot(th.m, motor.torque(th, differential_pressure, speed).to("ft*lbf").m, label=f"{n}")
        bx.plot(th.m, motor.torque(th, differential_pressure, Q_(0, "rpm"), start_friction).to("ft*lbf").m,
                color=line.get_color())
    for a in (ax, bx):
        _deg_axis(a, 2 * beta, beta / 4)
        a.axhline(0, color="0.3", lw=0.8)
        a.set_xlabel(r"rotor angle $\theta$ [deg] (one rise-return period)")
    ax.set(ylabel="rotor torque [ft·lbf]",
           title=f"(a) running at {sigfig(speed.to('rpm').m)} rpm, {sigfig(differential_pressure.to('psi').m)} psi, "
                 f"mu = {module.friction:g}")
    bx.set(title=f"(b) at rest: starting torque, mu = {start_friction:g}")
    ax.legend(title="modules", fontsize=8)
    fig.tight_layout()
    return fig


def motor_table(module: AxialModule, differential_pressure, speed, frictions) -> pd.DataFrame:
    rows = []
    for n in MODULES:
        motor = Motor(module, n)
        s = motor.stats(differential_pressure, speed)
        row = {"modules": n, "phase step [deg]": sigfig(module.cam.rise_angle.to("deg").m / n),
               "D [in^3/rev]": sigfig(motor.displacement.to("in**3/rev").m), "mean [ft·lbf]": _ft(s.mean),
               "min": _ft(s.minimum), "max": _ft(s.maximum), "ripple [%]": sigfig(100 * s.ripple, 3)}
        for mu in frictions:
            st = motor.start_up(differential_pressure, mu)
            row[f"starts, mu = {mu:g}"] = "yes" if st.can_start else f"no ({sigfig(st.blocked.to('deg').m, 3)} deg)"
        rows.append(row)
    return pd.DataFrame(rows).set_index("modules")


def motor_summary(module: AxialModule, differential_pressure, speed, frictions) -> str:
    head = (f"Motor summary: {law_title(module.cam.law)} modules phased by beta/n, "
            f"{sigfig(differential_pressure.to('psi').m)} psi, {sigfig(speed.to('rpm').m)} rpm, "
            f"mu = {module.friction:g} running (mean on a uniform {3600}-point periodic grid); "
            "start-up at rest (no: rotor angle per revolution it cannot start from)")
    return head + "\n" + motor_table(module, differential_pressure, speed, frictions).to_string()


def laws_motor_summary(module: AxialModule, differential_pressure, speed) -> str:
    """Ripple and least starting torque of 1-4 modules for each cam law."""
    rows = []
    for law in LAWS:
        m = module.with_(cam=cam(law, module.cam.stroke, module.cam.radius, module.cam.harmonics))
        for n in MODULES:
            motor = Motor(m, n)
            s = motor.stats(differential_pressure, speed)
            st = motor.start_up(differential_pressure)
            rows.append({"law": law_title(law), "modules": n, "mean [ft·lbf]": _ft(s.mean),
                         "ripple [%]": sigfig(100 * s.ripple, 3), "least start [ft·lbf]": _ft(st.minimum),
                         "starts": "yes" if st.can_start else "no"})
    return ("Cam laws in a motor (same S, r, m; mu = " + f"{module.friction:g})\n"
            + pd.DataFrame(rows).set_index(["law", "modules"]).to_string())
