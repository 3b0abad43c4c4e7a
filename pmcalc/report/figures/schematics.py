"""To-scale schematics of the axial piston module (paper secs. 4.1, 4.3 and 5.1), drawn from the design data.

- :func:`draw_module_section`: Figure 5, a longitudinal half-section through one module: housing,
  liner, the annular double-acting piston at mid-stroke with its extension and retraction chambers,
  the rotor with its supply bore and central exhaust manifold, the rotary-valve ports (schematic),
  and the ball transfer in the groove of the barrel cam (the harmonic drive);
- :func:`draw_modules_on_rotor`: Figures 6-7, several modules along one rotor, module k's cam turned
  by k beta / modules, each piston where its cam puts it at one rotor angle;
- :func:`draw_free_body`: Figure 11, the piston's free body, its forces of eq. (10) as arrows
  scaled to their values;
- :func:`draw_control_volume`: Figure 13, one chamber of the piston bore as the control volume of
  eqs. (16)-(25): its boundary, volume, ports and flows, the radial clearance (exaggerated) and the
  leakage paths.

Each has a ``*_summary`` giving the dimensions and values drawn (3-4 significant digits).

What is drawn from the data and what is assumed
-----------------------------------------------
Every length is in inches and to scale (equal aspect; the axes are in inches). From
``data/axial_module.toml`` (the ``design`` dict of :func:`pmcalc.axial_module.design`): the housing
diameter, the liner bore and the rotor diameter. From the module (:func:`pmcalc.axial_module.design_module`):
the stroke, the cam (ball contact) radius, the harmonics, the piston position
``module.cam.displacement(theta)``, the piston area, mass and displacement, and the forces of eq. (11).
From ``data/control_volume.toml`` (Figure 13 only): the dead volume, clearance, piston land and gland
lengths and the port area.

The data give no other dimension of the module; **for the drawing only** these are assumed
(they enter no computation):

- the liner wall, 1/8 in (the housing takes the rest of the 5/16 in radial wall the data allow the two);
- the piston land, 2 in long (``piston_length`` of ``data/control_volume.toml``, the land the leakage
  flows along; :data:`PISTON_LENGTH`);
- the ball transfer: a 3/8 in ball (the room ``cam_radius``'s reason leaves), centred at the cam radius,
  in a seat in a thin ball-carrier sleeve that the piston carries into the retraction chamber over a
  barrel-cam collar on the rotor. The sleeve is open to the chamber, so both lands keep the area
  A_p of the annulus between the liner bore and the rotor, as the model assumes;
- the cam collar: the groove's axial sweep S plus the ball and a 0.08 in shoulder each side;
- 0.08 in end clearance between the piston (and the sleeve) and the valve blocks at the ends of the
  stroke (the clearance ``dead_volume``'s reason gives), 1/2 in valve blocks;
- the rotor: a 0.1 in wall around its supply bore, and a central exhaust-manifold tube of 0.5 in outside
  and 0.4 in inside diameter (Figure 7's "centralized exhaust manifold");
- the rotary valves as one radial passage per port through each valve block, drawn in the section
  plane: the supply port open to the pressurised chamber, the exhaust port open to the other.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from matplotlib.patches import Circle, Patch, Polygon, Rectangle

from ... import forces
from ...axial_module import AxialModule, Motor
from ...axial_module import design as axial_design
from ...core.units import Q_, sigfig
from .common import SMALL, figure, legend_beside, styled

# --- the drawing's assumptions (in); see the module docstring -----------------------------------------
LINER_WALL = 0.125
PISTON_LENGTH = Q_(2.0, "in")  # data/control_volume.toml's piston_length
BALL = 0.375
SHOULDER = 0.08
END_CLEARANCE = 0.08
VALVE_BLOCK = 0.5
ROTOR_WALL = 0.1
MANIFOLD_OD, MANIFOLD_ID = 0.5, 0.4
PORT = 0.12  # width of a drawn valve passage
CLEARANCE_DRAWN = 0.05  # the radial clearance as drawn in Figure 13 (exaggerated)
ROTOR_ANGLE = Q_(75, "deg")  # Figures 6-7's default rotor angle: three modules at well spread positions

STEEL = {"housing": "#8f8f8f", "liner": "#c4c4c4", "piston": "#6f93c0", "rotor": "#b3b3b3",
         "cam": "#d8ad62", "ball": "#3a3a3a", "valve": "#a9a9a9", "tube": "#9a9a9a"}
SUPPLY, EXHAUST = "#f2a0a0", "#a6d3ee"  # fluid at supply and at exhaust pressure


def _inch(q) -> float:
    return float(q.to("in").m)


@dataclass(frozen=True)
class ModuleLayout:
    """The drawing's dimensions of one module (in), from the design and the assumptions above.

    Axial positions ``x`` are from the module's left end (the outer face of its extension-end valve
    block); radii ``r`` from the rotor axis. The piston's left face is at ``piston_x(z)``.
    """

    r_rotor: float
    r_liner: float
    r_liner_out: float
    r_housing: float
    r_cam: float
    r_collar: float
    r_sleeve: float
    r_bore: float
    stroke: float
    piston: float
    sleeve: float
    ball_offset: float
    collar_x: float
    collar: float
    valve_right: float
    length: float

    @classmethod
    def of(cls, module: AxialModule, design: dict, piston_length=PISTON_LENGTH) -> ModuleLayout:
        r_liner = _inch(design["liner_bore"].value) / 2
        r_collar = _inch(module.cam.radius) + BALL / 4
        s = _inch(module.cam.stroke)
        land = _inch(piston_length)
        # The ball sits this far from the piston's right face, so that at full stroke the piston stops
        # an end clearance short of the collar while the ball reaches the groove's far end.
        ball_offset = s + BALL / 2 + SHOULDER + END_CLEARANCE
        sleeve = ball_offset + BALL / 2 + 0.1
        collar_x = VALVE_BLOCK + END_CLEARANCE + s + land + END_CLEARANCE
        valve_right = VALVE_BLOCK + END_CLEARANCE + s + land + sleeve + END_CLEARANCE
        return cls(r_rotor=_inch(design["rotor_diameter"].value) / 2, r_liner=r_liner,
                   r_liner_out=r_liner + LINER_WALL, r_housing=_inch(design["housing_diameter"].value) / 2,
                   r_cam=_inch(module.cam.radius), r_collar=r_collar, r_sleeve=r_collar + 0.02,
                   r_bore=_inch(design["rotor_diameter"].value) / 2 - ROTOR_WALL, stroke=s, piston=land,
                   sleeve=sleeve, ball_offset=ball_offset, collar_x=collar_x, collar=s + BALL + 2 * SHOULDER,
                   valve_right=valve_right, length=valve_right + VALVE_BLOCK)

    def piston_x(self, z: float) -> float:
        """The piston's left (extension-side) face at displacement ``z`` (in)."""
        return VALVE_BLOCK + END_CLEARANCE + z


def _rect(ax, x0, x1, r0, r1, color, gid=None, **kw):
    patch = Rectangle((x0, r0), x1 - x0, r1 - r0, facecolor=color, edgecolor=kw.pop("edgecolor", "0.2"),
                      lw=kw.pop("lw", 0.6), **kw)
    if gid:
        patch.set_gid(gid)
    ax.add_patch(patch)
    return patch


def _note(ax, text, xy, xytext, **kw):
    """A label with a leader line to the part at ``xy`` (data coordinates, in)."""
    return ax.annotate(text, xy=xy, xytext=xytext, fontsize=kw.pop("fontsize", SMALL), ha=kw.pop("ha", "center"),
                       va=kw.pop("va", "center"),
                       arrowprops=dict(arrowstyle="-", color="0.25", lw=0.6, shrinkA=1, shrinkB=1), **kw)


def _inch_axes(ax, xlabel="axial position [in]", ylabel="radius [in]"):
    ax.set_aspect("equal")
    ax.set(xlabel=xlabel, ylabel=ylabel)
    ax.grid(True, alpha=0.2, lw=0.5)


def _valve(ax, x0, x1, lay: ModuleLayout, supply_open: bool, at_left: bool, gid: str):
    """A valve block with its two ports (schematic): a passage from the rotor to the chamber face each.

    The open port's passage is filled with its fluid and meets the rotor's port (into the supply bore,
    or a tube down to the exhaust manifold); the shut one is dashed, its rotor port turned out of the
    section plane.
    """
    _rect(ax, x0, x1, lay.r_rotor, lay.r_liner, STEEL["valve"], gid=f"{gid}-block", hatch="////")
    face = x1 if at_left else x0  # the block's face on the chamber
    for k, (kind, open_) in enumerate((("supply", supply_open), ("exhaust", not supply_open))):
        # Passage k = 0 lies farther from the chamber and turns higher, so the two do not cross.
        xp = x0 + 0.07 + 0.2 * k if at_left else x1 - 0.07 - PORT - 0.2 * k
        r_top = lay.r_rotor + 0.16 + 0.2 * (1 - k)
        fluid = SUPPLY if kind == "supply" else EXHAUST
        far = xp if at_left else xp + PORT
        near = xp + PORT if at_left else xp
        outline = [(far, lay.r_rotor), (near, lay.r_rotor), (near, r_top - PORT), (face, r_top - PORT),
                   (face, r_top), (far, r_top)]
        ax.add_patch(Polygon(outline, closed=True, facecolor=fluid if open_ else "white", edgecolor="0.2", lw=0.6,
                             ls="-" if open_ else "--", gid=f"{gid}-{kind}", zorder=2.5))
        if open_:
            r_low = lay.r_bore if kind == "supply" else MANIFOLD_ID / 2
            _rect(ax, xp, xp + PORT, r_low, lay.r_rotor, fluid, lw=0.5, zorder=3, gid=f"{gid}-{kind}-rotor-port")


def _module(ax, lay: ModuleLayout, x: float, z: float, tag: str, extending: bool = True):
    """One module at axial offset ``x`` with its piston at displacement ``z`` (without the rotor)."""
    xp = x + lay.piston_x(z)
    x_end = x + lay.length
    # Housing and liner, the full length of the module.
    _rect(ax, x, x_end, lay.r_liner_out, lay.r_housing, STEEL["housing"], gid=f"{tag}housing")
    _rect(ax, x, x_end, lay.r_liner, lay.r_liner_out, STEEL["liner"], gid=f"{tag}liner")
    # The chambers (fluid), then the solid parts over them.
    ext, ret = (SUPPLY, EXHAUST) if extending else (EXHAUST, SUPPLY)
    _rect(ax, x + VALVE_BLOCK, xp, lay.r_rotor, lay.r_liner, ext, gid=f"{tag}extension-chamber", lw=0)
    _rect(ax, xp + lay.piston, x + lay.valve_right, lay.r_rotor, lay.r_liner, ret, gid=f"{tag}retraction-chamber",
          lw=0)
    _rect(ax, xp, xp + lay.piston, lay.r_rotor, lay.r_liner, STEEL["piston"], gid=f"{tag}piston")
    _rect(ax, xp + lay.piston, xp + lay.piston + lay.sleeve, lay.r_sleeve, lay.r_liner, STEEL["piston"],
          gid=f"{tag}sleeve")
    # The barrel cam collar on the rotor, its groove's sweep, and the ball in the groove at the section.
    xc = x + lay.collar_x
    _rect(ax, xc, xc + lay.collar, lay.r_rotor, lay.r_collar, STEEL["cam"], gid=f"{tag}cam")
    _rect(ax, xc + SHOULDER, xc + lay.collar - SHOULDER, lay.r_cam - BALL / 2, lay.r_collar, "#efd9a8", lw=0.4,
          ls=":", gid=f"{tag}groove-sweep")
    xb = xp + lay.piston + lay.ball_offset
    _rect(ax, xb - BALL / 2, xb + BALL / 2, lay.r_cam - BALL / 2, lay.r_collar, ret, lw=0.4)  # the groove
    ax.add_patch(Circle((xb, lay.r_cam), BALL / 2, facecolor=STEEL["ball"], edgecolor="k", lw=0.5, zorder=4,
                        gid=f"{tag}ball"))
    _valve(ax, x, x + VALVE_BLOCK, lay, extending, True, f"{tag}valve-ext")
    _valve(ax, x + lay.valve_right, x_end, lay, not extending, False, f"{tag}valve-ret")
    return xp, xb


def _rotor(ax, x0: float, x1: float, lay: ModuleLayout):
    """The rotor from x0 to x1: its wall, supply bore, exhaust-manifold tube and manifold."""
    _rect(ax, x0, x1, lay.r_bore, lay.r_rotor, STEEL["rotor"], gid="rotor")
    _rect(ax, x0, x1, MANIFOLD_OD / 2, lay.r_bore, SUPPLY, gid="supply-bore", lw=0.4)
    _rect(ax, x0, x1, MANIFOLD_ID / 2, MANIFOLD_OD / 2, STEEL["tube"], gid="manifold-tube", lw=0.4)
    _rect(ax, x0, x1, 0.0, MANIFOLD_ID / 2, EXHAUST, gid="exhaust-manifold", lw=0.4)
    ax.axhline(0, color="0.2", lw=0.8, ls=(0, (8, 3, 2, 3)))  # the rotor axis


def _flow_arrows(ax, x, lay: ModuleLayout):
    r_s = (MANIFOLD_OD / 2 + lay.r_bore) / 2
    ax.annotate("", xy=(x + 0.45, r_s), xytext=(x, r_s), arrowprops=dict(arrowstyle="-|>", color="firebrick", lw=1))
    ax.annotate("", xy=(x + 0.45, MANIFOLD_ID / 4), xytext=(x, MANIFOLD_ID / 4),
                arrowprops=dict(arrowstyle="-|>", color="steelblue", lw=1))


def _mid_stroke(module: AxialModule):
    return module.cam.rise_angle / 2


# --- Figure 5: one module ------------------------------------------------------------------------------------

@styled
def draw_module_section(module: AxialModule, design: dict, theta=None, piston_length=PISTON_LENGTH, fig=None):
    """Half-section of one module, to scale (in), the piston at ``theta`` (default: mid-stroke, extending).

    ``design`` is :func:`pmcalc.axial_module.design` (housing, liner and rotor diameters); the stroke,
    cam radius and piston position come from ``module``. The dimensions the data do not give are the
    drawing's assumptions of the module docstring.
    """
    fig = fig or figure(4.2)
    ax = fig.subplots()
    theta = _mid_stroke(module) if theta is None else theta
    lay = ModuleLayout.of(module, design, piston_length)
    z = _inch(module.cam.displacement(theta))
    extending = float(module.cam.stroke_direction(float(theta.to("rad").m))) > 0
    _rotor(ax, -0.6, lay.length + 0.6, lay)
    xp, xb = _module(ax, lay, 0.0, z, "", extending)
    _flow_arrows(ax, -0.55, lay)
    # Three rows of labels above the housing and one below the axis, each label over its part so that the leaders
    # run nearly upright and no two labels of a row meet at the column's width.
    row_1 = lay.r_housing + 0.28
    row_2, row_3, low = row_1 + 0.5, row_1 + 1.1, -0.3
    r_mid = (lay.r_rotor + lay.r_liner) / 2
    xr = xp + lay.piston + lay.sleeve  # the sleeve's end
    _note(ax, "valve block,\nrotary-valve ports", (VALVE_BLOCK / 2, lay.r_liner - 0.08), (-0.45, row_2))
    _note(ax, "extension\nchamber (p$_1$)", ((VALVE_BLOCK + xp) / 2, r_mid + 0.2), (0.55, row_3))
    _note(ax, "housing", (2.6, (lay.r_housing + lay.r_liner_out) / 2), (2.6, row_2))
    ax.text(xp + lay.piston / 2, r_mid, f"annular piston\nA$_p$ = {sigfig(module.piston_area.to('in**2').m)} in$^2$",
            ha="center", va="center", fontsize=SMALL, zorder=5)
    _note(ax, "liner", (3.1, (lay.r_liner + lay.r_liner_out) / 2), (3.3, row_1))
    _note(ax, "ball-carrier\nsleeve", (xp + lay.piston + 0.6, (lay.r_sleeve + lay.r_liner) / 2), (3.7, row_2))
    _note(ax, f"ball transfer,\n⌀{sigfig(BALL)} in", (xb, lay.r_cam + BALL / 2), (xb, row_3))
    _note(ax, "retraction\nchamber (p$_2$)", ((xr + lay.valve_right) / 2, r_mid + 0.2), (5.75, row_2))
    _note(ax, "valve block,\nrotary-valve ports", (lay.valve_right + VALVE_BLOCK / 2, lay.r_liner - 0.08),
          (lay.length + 0.03, row_3))
    _note(ax, "supply bore", (-0.35, (MANIFOLD_OD / 2 + lay.r_bore) / 2), (-0.35, low))
    _note(ax, "exhaust manifold", (1.5, MANIFOLD_ID / 4), (1.3, low))
    _note(ax, "rotor", (3.5, (lay.r_bore + lay.r_rotor) / 2), (3.0, low))
    _note(ax, f"barrel cam (harmonic drive):\ngroove swept by the ball\nover S, contact at r = {sigfig(lay.r_cam)} in",
          (lay.collar_x + 0.3, lay.r_collar - 0.1), (lay.collar_x + 1.25, low - 0.12))
    # The stroke: the piston face's travel, dimensioned just above the housing.
    x0 = lay.piston_x(0.0)
    y_s = lay.r_housing + 0.14
    ax.annotate("", xy=(x0 + lay.stroke, y_s), xytext=(x0, y_s), zorder=6,
                arrowprops=dict(arrowstyle="<|-|>", color="k", lw=0.6, shrinkA=0, shrinkB=0, mutation_scale=7))
    for xx in (x0, x0 + lay.stroke):
        ax.plot([xx, xx], [lay.r_liner, y_s + 0.05], color="k", lw=0.4, ls=":")
    ax.text(x0 + 0.66 * lay.stroke, y_s + 0.03, f"S = {sigfig(lay.stroke)} in", fontsize=SMALL, ha="center",
            va="bottom")
    _dimensions(ax, lay, lay.length + 0.85)
    ax.set_xlim(-1.3, lay.length + 2.0)
    ax.set_ylim(low - 0.55, row_3 + 0.3)
    _inch_axes(ax)
    state = "extending" if extending else "retracting"
    ax.set_title(f"One module, half-section to scale:\npiston at z = {sigfig(z)} in of S = {sigfig(lay.stroke)} in "
                 f"(theta = {sigfig(theta.to('deg').m)} deg, {state})")
    fig.tight_layout()
    _legend(ax, side="below", ncol=3)
    return fig


def _dimensions(ax, lay: ModuleLayout, x: float):
    """Diameters as radius dimensions from the axis, right of the drawing."""
    for k, (r, text) in enumerate(((lay.r_housing, "housing"), (lay.r_liner, "liner bore"),
                                   (lay.r_cam, "cam r"), (lay.r_rotor, "rotor"))):
        xx = x + 0.28 * k
        ax.annotate("", xy=(xx, r), xytext=(xx, 0), arrowprops=dict(arrowstyle="-|>", color="k", lw=0.5,
                                                                     shrinkA=0, shrinkB=0, mutation_scale=6))
        value = f"r = {sigfig(r)}" if text == "cam r" else f"⌀{sigfig(2 * r)}"
        ax.text(xx + 0.03, r, f"{text} {value} in", fontsize=SMALL, va="bottom", ha="left", rotation=90)


def _legend(ax, **kw):
    """The fluids' and the ports' key, under the drawing (off it)."""
    handles = [Patch(facecolor=SUPPLY, edgecolor="0.2", lw=0.4, label="fluid at supply pressure"),
               Patch(facecolor=EXHAUST, edgecolor="0.2", lw=0.4, label="fluid at exhaust pressure"),
               Patch(facecolor="white", edgecolor="0.2", ls="--", label="port shut at this angle")]
    legend_beside(ax, handles=handles, frameon=False, **kw)


def module_section_summary(module: AxialModule, design: dict, theta=None, piston_length=PISTON_LENGTH) -> str:
    """The dimensions of :func:`draw_module_section`: from the data, and assumed for the drawing."""
    theta = _mid_stroke(module) if theta is None else theta
    lay = ModuleLayout.of(module, design, piston_length)
    z = _inch(module.cam.displacement(theta))
    return "\n".join([
        f"Figure 5 summary (in): housing ⌀{sigfig(2 * lay.r_housing)}, liner bore ⌀{sigfig(2 * lay.r_liner)}, "
        f"rotor ⌀{sigfig(2 * lay.r_rotor)}; piston annulus {sigfig(lay.r_liner - lay.r_rotor)} radial, "
        f"A_p = {sigfig(module.piston_area.to('in**2').m)} in^2",
        f"  stroke S = {sigfig(lay.stroke)}, ball contact (cam) radius r = {sigfig(lay.r_cam)}, m = "
        f"{module.cam.harmonics}; piston at z = {sigfig(z)} (theta = {sigfig(theta.to('deg').m)} deg); "
        f"D = {sigfig(module.displacement.to('in**3/rev').m)} in^3/rev",
        f"  assumed for the drawing: liner wall {sigfig(LINER_WALL)}, piston land {sigfig(lay.piston)}, "
        f"ball ⌀{sigfig(BALL)} on a {sigfig(lay.sleeve)} sleeve, cam collar {sigfig(lay.collar)} long, "
        f"valve blocks {sigfig(VALVE_BLOCK)}, end clearance {sigfig(END_CLEARANCE)}; module {sigfig(lay.length)} long",
    ])


# --- Figures 6-7: modules on one rotor ----------------------------------------------------------------------

def _positions(module: AxialModule, modules: int, theta):
    """(phase, cam angle, z in in) of each module of a motor at rotor angle ``theta``."""
    phases = Motor(module, modules).phases
    return [(p, theta - p, _inch(module.cam.displacement(theta - p))) for p in phases]


@styled
def draw_modules_on_rotor(module: AxialModule, design: dict, modules: int = 3, theta=ROTOR_ANGLE,
                          piston_length=PISTON_LENGTH, fig=None):
    """``modules`` modules in series on one rotor, to scale (in), each piston at its cam's displacement at ``theta``.

    Module k's cam is turned by the phase of :attr:`pmcalc.axial_module.Motor.phases`; its piston sits
    at ``module.cam.displacement(theta - phase)``, pressurised on the side its stroke direction says.
    """
    fig = fig or figure(2.6)
    ax = fig.subplots()
    lay = ModuleLayout.of(module, design, piston_length)
    total = modules * lay.length
    _rotor(ax, -0.6, total + 0.6, lay)
    top = lay.r_housing + 0.1
    for k, (phase, angle, z) in enumerate(_positions(module, modules, theta)):
        x = k * lay.length
        extending = float(module.cam.stroke_direction(float(angle.to("rad").m))) > 0
        _module(ax, lay, x, z, f"m{k}-", extending)
        ax.text(x + lay.length / 2, top, f"module {k + 1}: cam turned {sigfig(phase.to('deg').m)} deg\n"
                f"z = {sigfig(z)} in, {'extending' if extending else 'retracting'}",
                ha="center", va="bottom", fontsize=SMALL)
    for k in range(modules + 1):  # the joints between modules (the rotor runs through)
        ax.plot([k * lay.length] * 2, [lay.r_rotor, lay.r_housing], color="k", lw=1.0)
    _flow_arrows(ax, -0.55, lay)
    _flow_arrows(ax, total + 0.1, lay)
    ax.text(-0.6, -0.1, "rotor: supply in its bore (red), exhaust in the centralized manifold (blue)\nto the end "
            "of the power section", fontsize=SMALL, va="top")
    ax.set_xlim(-0.8, total + 0.8)
    ax.set_ylim(-1.25, top + 1.3)
    _inch_axes(ax)
    beta = module.cam.rise_angle.to("deg").m
    ax.set_title(f"{modules} modules on one rotor at theta = {sigfig(theta.to('deg').m)} deg: cams turned by\n"
                 f"beta/{modules} = {sigfig(beta / modules)} deg (half-section to scale)")
    fig.tight_layout()
    _legend(ax, side="below", ncol=3)
    return fig


def modules_on_rotor_summary(module: AxialModule, design: dict, modules: int = 3, theta=ROTOR_ANGLE,
                             piston_length=PISTON_LENGTH) -> str:
    lay = ModuleLayout.of(module, design, piston_length)
    lines = [f"Figures 6-7 summary: {modules} modules of {sigfig(lay.length)} in on one rotor "
             f"({sigfig(modules * lay.length)} in), theta = {sigfig(theta.to('deg').m)} deg, "
             f"D = {sigfig(Motor(module, modules).displacement.to('in**3/rev').m)} in^3/rev"]
    for k, (phase, angle, z) in enumerate(_positions(module, modules, theta)):
        lines.append(f"  module {k + 1}: cam turned {sigfig(phase.to('deg').m)} deg, cam angle "
                     f"{sigfig(angle.to('deg').m)} deg, z = {sigfig(z)} in")
    return "\n".join(lines)


# --- Figure 11: the piston's free body -------------------------------------------------------------------------

@dataclass(frozen=True)
class _FreeBody:
    """The forces of eq. (10) on the piston at one rotor angle (lbf; signed along +z, the extension)."""

    p_1: object
    p_2: object
    pressure_1: object  # p_1 A_p, on the extension land, +z
    pressure_2: object  # p_2 A_p, on the retraction land, -z
    inertia: object  # m_p zddot
    reaction: object  # F_R of eq. (11), on the piston -z
    acceleration: object

    @classmethod
    def of(cls, module: AxialModule, differential_pressure, rotary_speed, theta) -> _FreeBody:
        # The valving of pmcalc.axial_module: dp on the land of the stroke the cam law is making.
        extending = float(module.cam.stroke_direction(float(theta.to("rad").m))) > 0
        zero = differential_pressure * 0
        p_1, p_2 = (differential_pressure, zero) if extending else (zero, differential_pressure)
        zdd = module.cam.acceleration_in_time(theta, rotary_speed)
        reaction = forces.piston_reaction(p_1, p_2, module.piston_area, module.piston_mass, zdd)
        return cls(p_1=p_1.to("psi"), p_2=p_2.to("psi"), pressure_1=(p_1 * module.piston_area).to("lbf"),
                   pressure_2=(p_2 * module.piston_area).to("lbf"), inertia=(module.piston_mass * zdd).to("lbf"),
                   reaction=reaction.to("lbf"), acceleration=zdd.to("in/s**2"))


def _scale(largest: float, length: float = 2.0) -> float:
    """A round force per inch (1, 2, 2.5 or 5 x 10^n lbf/in) that draws ``largest`` at most ``length`` in long."""
    raw = max(largest, 1e-9) / length
    decade = 10 ** math.floor(math.log10(raw))
    return next(f * decade for f in (1, 2, 2.5, 5, 10) if f * decade >= raw)


@styled
def draw_free_body(module: AxialModule, differential_pressure, rotary_speed, theta, design=None, fig=None):
    """The piston's free body (Figure 11) at ``theta``: p_1 A_p, p_2 A_p, m_p zddot and F_R, arrows to scale.

    The piston (land, ball-carrier sleeve, ball) is drawn in inches; each force is an arrow whose
    length in inches is its value over the force scale printed on the figure (lbf per inch). The inertia
    is drawn as d'Alembert's force, -m_p zddot, dashed. Pressures are above the exhaust. The piston's
    radii are those of ``design`` (default :func:`pmcalc.axial_module.design`).
    """
    fig = fig or figure(3.4)
    ax = fig.subplots()
    body = _FreeBody.of(module, differential_pressure, rotary_speed, theta)
    lay = ModuleLayout.of(module, axial_design() if design is None else design)
    z = _inch(module.cam.displacement(theta))
    x0, x1 = 0.0, lay.piston
    _rect(ax, x0, x1, lay.r_rotor, lay.r_liner, STEEL["piston"], gid="piston")
    _rect(ax, x1, x1 + lay.sleeve, lay.r_sleeve, lay.r_liner, STEEL["piston"], gid="sleeve")
    xb = x1 + lay.ball_offset
    ax.add_patch(Circle((xb, lay.r_cam), BALL / 2, facecolor=STEEL["ball"], edgecolor="k", lw=0.5, zorder=4))
    # Not in the free body, for reference: the bore it slides in and the barrel cam it bears on.
    for r in (lay.r_rotor, lay.r_liner):
        ax.plot([x0 - 2.4, x1 + lay.sleeve + 2.6], [r, r], color="0.6", lw=0.5, ls=":")
    xc = lay.collar_x - lay.piston_x(z)
    ax.add_patch(Rectangle((xc, lay.r_rotor), lay.collar, lay.r_collar - lay.r_rotor, fill=False, ls=":", lw=0.8,
                           edgecolor="0.45"))
    ax.axhline(0, color="0.2", lw=0.8, ls=(0, (8, 3, 2, 3)))
    values = (body.pressure_1, body.pressure_2, body.inertia, body.reaction)
    k = _scale(max(abs(f.to("lbf").m) for f in values))
    r_mid = (lay.r_rotor + lay.r_liner) / 2

    def arrow(gid, force, head, sign, y, text, color="k", dashed=False):
        """An arrow |force| / k in long, its head at ``head``, pointing along ``sign`` * force (sign: + is +z)."""
        f = force.to("lbf").m
        length = abs(f) / k
        direction = math.copysign(1.0, sign * f) if f else sign
        tail = head - direction * length
        ann = ax.annotate("", xy=(head, y), xytext=(tail, y), zorder=6,
                          arrowprops=dict(arrowstyle="-|>", color=color, lw=1.6, ls="--" if dashed else "-",
                                          shrinkA=0, shrinkB=0, mutation_scale=12))
        ann.set_gid(gid)
        if length >= 1.2:  # over the arrow; a short one's label beyond its tail
            where, ha = (head + tail) / 2, "center"
        else:
            where, ha = (tail - 0.08, "right") if direction > 0 else (tail + 0.08, "left")
        label = ax.text(where, y + (0.08 if length >= 1.2 else 0), f"{text} = {sigfig(f)} lbf", fontsize=SMALL,
                        color=color, va="bottom" if length >= 1.2 else "center", ha=ha, gid=f"{gid}-label")
        return ann, label

    arrow("p1A", body.pressure_1, x0, +1, r_mid + 0.1, r"$p_1 A_p$")
    arrow("p2A", body.pressure_2, x1, -1, r_mid - 0.2, r"$p_2 A_p$")
    # d'Alembert's force -m_p zddot at the land's centre (eq. 10's term - m_p zddot), dashed.
    arrow("inertia", body.inertia, x0 + 0.5 * lay.piston, -1, lay.r_liner + 0.22, r"$m_p\ddot z$",
          color="darkred", dashed=True)
    # The cam's reaction on the ball, at its contact with the groove's flank.
    flank = BALL / 2 if body.reaction.m >= 0 else -BALL / 2  # the groove's flank the ball bears on
    arrow("F_R", body.reaction, xb + flank, -1, lay.r_cam, r"$F_R$", color="darkgreen")
    # the force scale bar, 1 in of arrow, at the top right (clear of the notes under the piston)
    xs, ys = x1 + lay.sleeve + 0.8, lay.r_liner + 0.42
    ax.plot([xs, xs + 1.0], [ys, ys], color="k", lw=2.5, solid_capstyle="butt", gid="force-scale")
    ax.text(xs + 0.5, ys - 0.07, f"force scale: 1 in = {sigfig(k)} lbf", fontsize=SMALL, ha="center", va="top")
    _note(ax, "piston land", (x0 + 0.4, lay.r_rotor + 0.1), (x0 + 0.4, -0.3))
    _note(ax, "ball transfer on the barrel cam\n(dotted: the cam, not in the free body)",
          (xb, lay.r_cam - BALL / 2), (xb - 0.3, -0.33))
    ax.set_xlim(x0 - 2.6, x1 + lay.sleeve + 2.8)
    ax.set_ylim(-0.7, lay.r_liner + 0.6)
    _inch_axes(ax, ylabel="radius [in]")
    state = "extending" if float(module.cam.stroke_direction(float(theta.to("rad").m))) > 0 else "retracting"
    ax.set_title(f"Piston free body at theta = {sigfig(theta.to('deg').m)} deg ({state}, z = {sigfig(z)} in), "
                 f"{sigfig(differential_pressure.to('psi').m)} psi, {sigfig(rotary_speed.to('rpm').m)} rpm;\n"
                 f"eq. (10): $p_1A_p - p_2A_p - F_R - m_p\\ddot z = 0$, +z to the right")
    fig.tight_layout()
    return fig


def free_body_summary(module: AxialModule, differential_pressure, rotary_speed, theta) -> str:
    """The forces of :func:`draw_free_body` and their balance, eq. (10)."""
    b = _FreeBody.of(module, differential_pressure, rotary_speed, theta)
    residual = b.pressure_1 - b.pressure_2 - b.reaction - b.inertia

    def lbf(q):
        return sigfig(q.to("lbf").m)

    return "\n".join([
        f"Figure 11 summary at theta = {sigfig(theta.to('deg').m)} deg, {sigfig(rotary_speed.to('rpm').m)} rpm: "
        f"p_1 = {sigfig(b.p_1.m)} psi, p_2 = {sigfig(b.p_2.m)} psi (above exhaust), A_p = "
        f"{sigfig(module.piston_area.to('in**2').m)} in^2, m_p = {sigfig(module.piston_mass.to('lb').m)} lb, "
        f"zddot = {sigfig(b.acceleration.m)} in/s^2",
        f"  p_1 A_p = {lbf(b.pressure_1)} lbf, p_2 A_p = {lbf(b.pressure_2)} lbf, m_p zddot = {lbf(b.inertia)} lbf, "
        f"F_R = {lbf(b.reaction)} lbf (eq. 11); sum of eq. 10 {sigfig(round(residual.to('lbf').m, 6) + 0.0)} lbf",
    ])


# --- Figure 13: the control volume -------------------------------------------------------------------------------

@styled
def draw_control_volume(module: AxialModule, design: dict, cv_design: dict, theta=None, fig=None):
    """The extension chamber as the control volume of eqs. (16)-(25), to scale (in) but for the clearance.

    ``cv_design`` is ``load_parameters("control_volume.toml")``: the dead volume V_0, the radial
    clearance (drawn exaggerated, its true value printed), the piston land and rotor gland lengths the
    leakage flows along, and the port area. The piston is at ``theta`` (default: mid-stroke).
    """
    fig = fig or figure(4.0)
    ax = fig.subplots()
    theta = _mid_stroke(module) if theta is None else theta
    lay = ModuleLayout.of(module, design, cv_design["piston_length"].value)
    z = _inch(module.cam.displacement(theta))
    c_true = _inch(cv_design["clearance"].value)
    gland = _inch(cv_design["gland_length"].value)
    c = CLEARANCE_DRAWN
    block = gland + 0.45  # the valve block: the gland, the rotor's exhaust port and a shoulder
    xp = block + END_CLEARANCE + z
    x_end = xp + lay.piston + 0.9
    r_in, r_out = lay.r_rotor, lay.r_liner
    r_mid = (r_in + r_out) / 2
    # Liner and housing, rotor with the exhaust manifold, the valve block, the piston (clearances drawn c).
    _rect(ax, -0.3, x_end, r_out, lay.r_liner_out, STEEL["liner"], gid="liner")
    _rect(ax, -0.3, x_end, lay.r_liner_out, lay.r_housing, STEEL["housing"], gid="housing")
    _rect(ax, -0.3, x_end, MANIFOLD_ID / 2, r_in - c, STEEL["rotor"], gid="rotor")
    _rect(ax, -0.3, x_end, 0, MANIFOLD_ID / 2, EXHAUST, gid="exhaust-manifold", lw=0.4)
    ax.axhline(0, color="0.2", lw=0.8, ls=(0, (8, 3, 2, 3)))
    _rect(ax, block, xp, r_in - c, r_out, SUPPLY, lw=0, gid="chamber")
    _rect(ax, xp + lay.piston, x_end, r_in - c, r_out, EXHAUST, lw=0, gid="other-chamber")
    _rect(ax, -0.3, block, r_in, r_out, STEEL["valve"], gid="valve-block", hatch="////")
    _rect(ax, xp, xp + lay.piston, r_in, r_out - c, STEEL["piston"], gid="piston")
    # The clearance gaps: along the liner and the rotor under the piston, the rotor gland under the block.
    gap = "#fbe3b8"
    _rect(ax, xp, xp + lay.piston, r_out - c, r_out, gap, lw=0.3, gid="clearance-liner")
    _rect(ax, xp, xp + lay.piston, r_in - c, r_in, gap, lw=0.3, gid="clearance-rotor")
    port_x = block - gland  # the rotor's exhaust port ends the gland
    _rect(ax, -0.3, port_x, r_in - c, r_in, gap, lw=0.3)
    _rect(ax, port_x, block, r_in - c, r_in, gap, lw=0.3, gid="gland")
    _rect(ax, port_x - 0.14, port_x, MANIFOLD_ID / 2, r_in - c, EXHAUST, lw=0.4, gid="exhaust-groove")
    # The ports through the valve block, and their flows (Q of eq. 25 through each, P_b beyond it).
    area = cv_design["port_area"].value.to("in**2").m
    ports = {"supply": (0.62, SUPPLY, "$Q_{in}$", f"supply port (open):\n$P_b = P_s$\n"
                                                   f"$A_0 \\leq A_{{max}}$ = {sigfig(area)} in$^2$"),
             "exhaust": (0.92, "white", "$Q_{out}$", "exhaust port\n(shut at this angle):\n$P_b = P_e$")}
    for gid, (r, color, q, text) in ports.items():
        into = gid == "supply"
        ax.add_patch(Rectangle((-0.3, r), block + 0.3, PORT, facecolor=color, edgecolor="0.2", lw=0.6,
                               ls="-" if into else "--", gid=f"{gid}-port", zorder=3))
        y = r + PORT / 2
        ax.annotate("", xy=(block + 0.3, y) if into else (-0.55, y), xytext=(-0.55, y) if into else (block + 0.3, y),
                    arrowprops=dict(arrowstyle="-|>", color="firebrick" if into else "steelblue", lw=1.4,
                                    ls="-" if into else "--"), zorder=5)
        ax.text(0.25, y + PORT / 2 + 0.03, q, fontsize=8.5, va="bottom", ha="center", zorder=6,
                bbox=dict(facecolor="white", edgecolor="none", pad=0.3))
        # beside its arrow's tail: the supply port's words down from it, the exhaust port's up
        ax.text(-0.65, y + 0.06 if into else y - 0.06, text, fontsize=SMALL, va="top" if into else "bottom",
                ha="right")
    # The control volume's boundary, dashed: the fluid between the block, the piston, the rotor and the liner.
    ax.add_patch(Rectangle((block, r_in - c), xp - block, r_out - r_in + c, fill=False, ls="--", lw=1.6,
                           edgecolor="k", zorder=6, gid="cv-boundary"))
    ax.text((block + xp) / 2, r_mid, "$P$", fontsize=12, ha="center", va="center", zorder=7)
    v0, area_p = cv_design["dead_volume"].value, module.piston_area
    volume = (v0 + area_p * module.cam.displacement(theta)).to("in**3")
    notes_y = lay.r_housing + 0.62  # the row of notes above the housing
    _note(ax, f"control volume (dashed):\n$M = \\rho V$ at $P$, $V = V_0 + A_p z$\n= {sigfig(v0.to('in**3').m)} + "
              f"{sigfig(area_p.to('in**2').m)} × {sigfig(z)} = {sigfig(volume.m)} in$^3$",
          ((block + xp) / 2, r_out - 0.05), (block - 0.5, notes_y))
    # Leakage paths.
    leak = dict(arrowstyle="-|>", color="darkorange", lw=1.3)
    for r in (r_out - c / 2, r_in - c / 2):
        ax.annotate("", xy=(xp + lay.piston + 0.3, r), xytext=(xp - 0.05, r), arrowprops=leak, zorder=6)
    ax.annotate("", xy=(port_x - 0.07, r_in - c / 2), xytext=(block + 0.05, r_in - c / 2), arrowprops=leak,
                zorder=6)
    ax.annotate("", xy=(port_x - 0.07, MANIFOLD_ID / 2 - 0.05), xytext=(port_x - 0.07, r_in - c / 2),
                arrowprops=leak, zorder=6)
    _note(ax, f"leakage $Q_l$ to the\nother chamber along\nthe land, $L_l$ = {sigfig(lay.piston)} in",
          (xp + lay.piston * 0.7, r_out - c / 2), (xp + lay.piston * 0.85, notes_y))
    _note(ax, "and along the rotor", (xp + lay.piston * 0.9, r_in - c / 2), (xp + lay.piston + 0.55, -0.3))
    _note(ax, f"leakage to the exhaust manifold\nacross the rotor gland, {sigfig(gland)} in",
          (block - gland / 2, r_in - c / 2), (block - gland / 2, -0.33))
    ax.text(xp + lay.piston / 2, r_mid, f"piston, z = {sigfig(z)} in", fontsize=SMALL, ha="center", va="center",
            zorder=7)
    ax.text((xp + lay.piston + x_end) / 2, r_mid, "other\nchamber", fontsize=SMALL, ha="center", va="center")
    # the thin bands named beside the drawing, the wide ones in them
    _note(ax, "housing", (x_end - 0.15, (lay.r_liner_out + lay.r_housing) / 2), (x_end + 0.35, lay.r_housing + 0.45),
          ha="left")
    _note(ax, "liner", (x_end - 0.3, (r_out + lay.r_liner_out) / 2), (x_end + 0.35, lay.r_housing + 0.2),
          ha="left")
    for text, r in (("rotor", (MANIFOLD_ID / 2 + r_in) / 2), ("exhaust manifold in the rotor", MANIFOLD_ID / 4)):
        ax.text(x_end - 0.05, r, text, fontsize=SMALL, ha="right", va="center")
    _note(ax, "valve block", (-0.25, r_in + 0.05), (-1.25, -0.6))
    ax.text(x_end + 0.1, r_out - c / 2 - 0.15, f"radial clearance\n$c_r$ = {sigfig(c_true)} in\n"
            f"(drawn {sigfig(c / c_true)}× larger)", fontsize=SMALL, va="center", ha="left", gid="clearance-label")
    ax.set_xlim(-2.8, x_end + 1.75)
    ax.set_ylim(-0.75, notes_y + 0.4)
    _inch_axes(ax)
    ax.set_title(f"The extension chamber as a control volume (eqs. 16-25) at theta = {sigfig(theta.to('deg').m)} "
                 f"deg;\nto scale but for the clearance")
    fig.tight_layout()
    return fig


def control_volume_summary(module: AxialModule, design: dict, cv_design: dict, theta=None) -> str:
    """The dimensions and values of :func:`draw_control_volume`."""
    theta = _mid_stroke(module) if theta is None else theta
    z = module.cam.displacement(theta)
    v0, area = cv_design["dead_volume"].value, module.piston_area
    volume = (v0 + area * z).to("in**3")
    return "\n".join([
        f"Figure 13 summary at theta = {sigfig(theta.to('deg').m)} deg: V = V_0 + A_p z = "
        f"{sigfig(v0.to('in**3').m)} + {sigfig(area.to('in**2').m)} x {sigfig(z.to('in').m)} = "
        f"{sigfig(volume.m)} in^3 (from {sigfig(v0.to('in**3').m)} to "
        f"{sigfig((v0 + area * module.cam.stroke).to('in**3').m)} in^3 over the stroke)",
        f"  radial clearance c_r = {sigfig(_inch(cv_design['clearance'].value))} in (drawn "
        f"{sigfig(CLEARANCE_DRAWN)} in), piston land L_l = {sigfig(_inch(cv_design['piston_length'].value))} in, "
        f"rotor gland {sigfig(_inch(cv_design['gland_length'].value))} in, port area A_max = "
        f"{sigfig(cv_design['port_area'].value.to('in**2').m)} in^2",
    ])


__all__ = ["ModuleLayout", "control_volume_summary", "draw_control_volume", "draw_free_body",
           "draw_module_section", "draw_modules_on_rotor", "free_body_summary", "module_section_summary",
           "modules_on_rotor_summary"]
