"""Every symbol of the paper, defined once: sympy symbol, LaTeX, meaning and units.

The rows follow the paper's nomenclature table (Raymond, Part I), with the unit
the report shows (oilfield) and the coherent SI unit pmcalc computes in. The
nomenclature page of the report is generated from this table, so it is the
single place where a symbol's meaning and unit live.

Where the paper uses one letter for two things (``r_b`` is both the bit radius
and the blade's pressure centroid) the keys differ and the note says so.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import sympy as sp
from sympy.core.function import AppliedUndef
from sympy.printing.latex import LatexPrinter


@dataclass(frozen=True)
class Sym:
    """One nomenclature entry.

    ``unit`` is how the report shows the quantity; ``si`` is the coherent unit of
    the floats pmcalc computes with (a revolution counts as one unit of angle in
    per-revolution quantities, see :mod:`pmcalc.core.units`). ``low``/``high`` bound
    the physically meaningful values (exclusive unless ``*_inclusive``).
    """

    key: str
    symbol: sp.Symbol
    latex: str
    meaning: str
    unit: str
    si: str
    low: float = -math.inf
    high: float = math.inf
    low_inclusive: bool = False
    high_inclusive: bool = False
    note: str = ""
    in_paper: bool = True


_ROWS = [
    # key, latex, meaning, unit shown, SI unit, range, note
    ("a", "a", "piston acceleration per radian squared, d2z/dtheta2 (eq. 7)", "in/rad**2", "m/rad**2", "real", ""),
    ("A_0", "A_0", "orifice flow area", "in**2", "m**2", "pos", ""),
    ("A_b", "A_b", "rotary piston blade area", "in**2", "m**2", "pos", ""),
    ("A_c", "A_c", "area of a rotary piston chamber", "in**2", "m**2", "pos", ""),
    ("A_p", "A_p", "axial piston pressure area", "in**2", "m**2", "pos", ""),
    ("A_s", "A_s", "area of a sector of a circle", "in**2", "m**2", "pos", ""),
    ("A_t", "A_t", "area of all rotary piston chambers", "in**2", "m**2", "pos", ""),
    ("C_d", "C_d", "orifice discharge coefficient", "", "", "pos", ""),
    ("E_s", "E_s", "drilling specific energy", "psi", "Pa", "pos", ""),
    ("d_b", "d_b", "bit diameter", "in", "m", "pos", ""),
    ("f_p", "f_p", "rotary piston oscillation frequency", "Hz", "Hz", "pos", ""),
    ("F", "F", "load reaction at the harmonic drive", "lbf", "N", "real", ""),
    ("F_A", "F_A", "axial load applied to the harmonic drive", "lbf", "N", "real", ""),
    ("F_R", "F_R", "piston/ring load reaction at the harmonic drive", "lbf", "N", "real", ""),
    ("F_T", "F_T", "tangential force on the harmonic drive", "lbf", "N", "real", ""),
    ("F_T_HD", "F_{T,HD}", "tangential force on the harmonic drive", "lbf", "N", "real", ""),
    ("F_T_PS", "F_{T,PS}", "tangential force on the power screw", "lbf", "N", "real", ""),
    ("m", "m", "number of harmonics per revolution", "", "", "pos", ""),
    ("Mdot", r"\dot{M}", "time rate of change of mass in the control volume", "lb/s", "kg/s", "real", ""),
    ("n_b", "n_b", "number of piston blades", "", "", "pos", ""),
    ("n_c", "n_c", "number of rotary piston chambers", "", "", "pos", ""),
    ("M", "M", "fluid mass in the control volume", "lb", "kg", "pos", ""),
    ("m_p", "m_p", "mass of the piston", "lb", "kg", "pos", ""),
    ("N_m", "N_m", "rotary speed", "rpm", "rev/s", "pos",
     "eq. 3 of the paper prints N for N_m"),
    ("N", "N", "normal force on the harmonic drive and/or ball transfer", "lbf", "N", "real", ""),
    ("n", "n", "number of harmonics on the harmonic drive", "", "", "pos", ""),
    ("Delta_p", r"\Delta p", "pressure difference across the blade", "psi", "Pa", "real", ""),
    ("p_1", "p_1", "forward motion piston pressure", "psi", "Pa", "real", ""),
    ("p_2", "p_2", "backpressure on the piston", "psi", "Pa", "real", ""),
    ("P_m", "P_m", "motor power", "hp", "W", "nonneg", ""),
    ("P", "P", "fluid pressure in the control volume", "psi", "Pa", "real", ""),
    ("P_b", "P_b", "boundary pressure outside the control volume", "psi", "Pa", "real", ""),
    ("Q", "Q", "flow rate", "gpm", "m**3/s", "real", ""),
    ("r", "r", "radius of the barrel cam; radius of the harmonic drive for torque", "in", "m", "pos", ""),
    ("r_1", "r_1", "inner radius of the rotary piston chamber", "in", "m", "pos", ""),
    ("r_2", "r_2", "outer radius of the rotary piston chamber", "in", "m", "pos", ""),
    ("r_b_blade", "r_b", "radial centroid of the pressure distribution on a rotary piston blade",
     "in", "m", "pos", "the paper also uses r_b for the bit radius"),
    ("ROP", r"\mathrm{ROP}", "rate of penetration", "ft/hr", "m/s", "pos", ""),
    ("s", "s", "circular distance parameter, s = r theta", "in", "m", "real",
     "eq. 9 of the paper prints s where the stroke S is meant"),
    ("S", "S", "piston stroke", "in", "m", "pos", ""),
    ("t", "t", "time", "s", "s", "real", ""),
    ("T", "T", "torque delivered to the bit, or by a motor", "ft*lbf", "N*m", "nonneg",
     "a module's signed torque on the rotor is T_r"),
    ("t_p", "t_p", "pressure cycle period", "s", "s", "pos", ""),
    ("t_t", "t_t", "total cycle period", "s", "s", "pos", ""),
    ("T_RP", "T_{RP}", "rotary piston torque", "ft*lbf", "N*m", "real", ""),
    ("v", "v", "piston velocity per radian, dz/dtheta (eq. 6)", "in/rad", "m/rad", "real", ""),
    ("V", "V", "fluid volume in the control volume", "in**3", "m**3", "pos", ""),
    ("V_r", "V_r", "rock volume drilled in one revolution", "in**3", "m**3", "pos", ""),
    ("V_T", "V_T", "total rotary piston chamber volume", "in**3", "m**3", "pos", ""),
    ("z", "z", "piston displacement", "in", "m", "real", ""),
    ("r_b", "r_b", "bit radius", "in", "m", "pos",
     "the paper also uses r_b for the blade's pressure centroid"),
    ("r_ps", "r_{ps}", "radius of the power screw", "in", "m", "pos", ""),
    ("alpha", r"\alpha", "rotary piston stroke", "deg", "rad", "pos", ""),
    ("alpha_b", r"\alpha_b", "swash block angle", "deg", "rad", "pos", ""),
    ("beta", r"\beta", "rotor angle for piston rise to full stroke", "deg", "rad", "pos", ""),
    ("beta_f", r"\beta_f", "bulk modulus of the fluid", "psi", "Pa", "pos", ""),
    ("delta", r"\delta", "depth of cut per revolution", "in/rev", "m/rev", "pos",
     "a length per revolution: pint counts a revolution as 2 pi rad, see pmcalc.core.units"),
    ("epsilon", r"\varepsilon", "intrinsic specific energy of the rock, taken as its UCS", "psi", "Pa", "pos", ""),
    ("theta", r"\theta", "rotation angle", "deg", "rad", "real", ""),
    ("mu", r"\mu", "friction coefficient", "", "", "unit", ""),
    ("phi", r"\phi", "pressure angle", "deg", "rad", "real", ""),
    ("rho", r"\rho", "fluid density in the control volume", "lb/gal", "kg/m**3", "pos", ""),
    ("omega", r"\omega", "rotor speed", "rad/s", "rad/s", "real", ""),
    ("omega_1", r"\omega_1", "rotor speed", "rad/s", "rad/s", "real", ""),
    ("omega_2", r"\omega_2", "secondary rotor speed", "rad/s", "rad/s", "real", ""),
    ("omega_RP", r"\omega_{RP}", "rotary piston angular speed", "rad/s", "rad/s", "real", ""),
]

# Symbols this report adds to the paper's (marked in the nomenclature).
_EXTRA = [
    ("K_rb", r"K_{rb}",
     "rock-bit interaction parameter d_b^2 epsilon / 8: torque per unit depth of cut (Fig. 1a)",
     "ft*lbf/(in/rev)", "N*m/(m/rev)", "pos", "the paper writes it out as d^2 epsilon/8"),
    ("k_r", r"k_r",
     "requirement factor for bottom-hole pressure, bit wear and heterogeneous rock (1 = the paper's minimum)",
     "", "", "factor", ""),
    # Positive displacement motor model (the reference PDM, paper sec. 2 and Fig. 3)
    ("D_m", "D_m", "displacement of a PDM per output revolution", "gal/rev", "m**3/rev", "pos", ""),
    ("eta_m", r"\eta_m", "mechanical (torque) efficiency of a PDM", "", "", "eff", ""),
    ("C_s", "C_s", "slip coefficient of a PDM: leakage flow past the seal lines per unit differential pressure",
     "gpm/psi", "m**3/(s*Pa)", "nonneg", ""),
    ("Delta_p_m", r"\Delta p_m", "differential pressure across a motor or module (supply less exhaust)",
     "psi", "Pa", "nonneg", ""),
    ("Q_s", "Q_s", "slip (leakage) flow of a PDM", "gpm", "m**3/s", "nonneg", ""),
    ("P_h", "P_h", "hydraulic power delivered to a motor, Q Delta p_m", "hp", "W", "nonneg", ""),
    ("eta", r"\eta", "overall efficiency of a motor, P_m / P_h", "", "", "eff", ""),
    # The axial module (paper sec. 4) and the swash-plate motor (sec. 3): symbols used but not listed
    ("dz_ds", r"\frac{dz}{ds}", "slope of the unrolled cam track, tan(phi) (eq. 8)", "", "", "real", ""),
    ("zdot", r"\dot{z}", "piston velocity in time, dz/dt = v omega", "in/s", "m/s", "real", ""),
    ("zddot", r"\ddot{z}", "piston acceleration in time, d2z/dt2 = a omega^2 at constant speed (eq. 10)",
     "in/s**2", "m/s**2", "real", ""),
    ("u", "u", "normalised rise angle theta/beta of a cam law (Mabie and Ocvirk)", "", "", "real", ""),
    ("D_p", "D_p", "ideal displacement per revolution of a piston module or motor", "in**3/rev", "m**3/rev",
     "pos", "a volume per revolution: pint counts a revolution as 2 pi rad, see pmcalc.core.units"),
    ("T_bar", r"\bar{T}", "mean torque over a revolution", "ft*lbf", "N*m", "real", ""),
    ("n_p", "n_p", "number of pistons of a swash-plate motor", "", "", "pos", ""),
    ("R_s", "R_s", "pitch radius of the piston circle of a swash-plate motor", "in", "m", "pos", ""),
    ("d_p", "d_p", "piston bore of a swash-plate motor", "in", "m", "pos", ""),
    ("d_l", "d_l", "liner bore of an axial module (outer diameter of the annular piston)", "in", "m", "pos", ""),
    ("d_r", "d_r", "rotor diameter through an axial module (inner diameter of the annular piston)", "in", "m",
     "pos", ""),
    # The control-volume model (paper sec. 5) and water
    ("T_f", "T_f", "temperature of the water", "degC", "K", "pos", ""),
    ("mu_f", r"\mu_f", "dynamic viscosity of the water", "cP", "Pa*s", "pos", ""),
    ("p_v", "p_v", "vapour (saturation) pressure of the water", "psi", "Pa", "pos", ""),
    ("w_s", "w", "speed of sound in the water", "ft/s", "m/s", "pos", ""),
    ("P_s", "P_s", "supply pressure, absolute", "psi", "Pa", "pos", ""),
    ("P_e", "P_e", "exhaust pressure, absolute", "psi", "Pa", "pos", ""),
    ("V_0", "V_0", "dead volume of a chamber", "in**3", "m**3", "pos", ""),
    ("c_r", "c_r", "radial clearance of the unsealed piston", "in", "m", "nonneg", ""),
    ("L_l", "L_l", "length of the piston land the leakage flows along", "in", "m", "pos", ""),
    ("A_max", r"A_{max}", "largest open area of a valve port", "in**2", "m**2", "pos", ""),
    ("theta_r", r"\theta_r", "rotor angle over which a port opens or closes (its ramp)", "deg", "rad", "pos", ""),
    ("theta_a", r"\theta_a", "valve timing advance: ports switch this far before the dwell", "deg", "rad", "real",
     ""),
    ("theta_o", r"\theta_o", "valve overlap at the switch (both ports open); negative: underlap", "deg", "rad",
     "real", ""),
    ("p_cr", "p_{cr}", "pressure difference below which the orifice law turns laminar (finite slope)", "psi", "Pa",
     "pos", ""),
    ("Q_l", "Q_l", "leakage flow past the piston", "gpm", "m**3/s", "real", ""),
    ("dP_dt", r"\frac{dP}{dt}", "rate of change of the pressure in the control volume", "psi/s", "Pa/s", "real", ""),
    ("dV_dt", r"\frac{dV}{dt}", "rate of change of the control volume", "in**3/s", "m**3/s", "real", ""),
    ("drho_dt", r"\frac{d\rho}{dt}", "rate of change of the density in the control volume", "lb/gal/s",
     "kg/m**3/s", "real", ""),
    ("dP_drho", r"\frac{dP}{d\rho}", "change of pressure with density", "psi/(lb/gal)", "Pa/(kg/m**3)", "pos", ""),
    ("dP_dtheta", r"\frac{dP}{d\theta}", "change of the pressure in the control volume with rotor angle",
     "psi/rad", "Pa/rad", "real", ""),
    ("dV_dtheta", r"\frac{dV}{d\theta}", "change of the control volume with rotor angle", "in**3/rad",
     "m**3/rad", "real", ""),
    # The control volume as an expert signs it (issue 14): gap flow in every regime, the chamber's fluid
    ("e_g", r"\varepsilon_g", "eccentricity of an annular gap: the offset of its axes over the radial clearance",
     "", "", "unit", ""),
    ("W_g", "W_g", "width of an annular gap (its mean circumference)", "in", "m", "pos", ""),
    ("D_h", "D_h", "hydraulic diameter of a gap, twice its clearance", "in", "m", "pos", ""),
    ("u_g", "u_g", "mean velocity of the flow through a gap", "ft/s", "m/s", "real", ""),
    ("Re_g", r"\mathrm{Re}", "Reynolds number of a gap flow on its hydraulic diameter", "", "", "nonneg", ""),
    ("f_D", "f_D", "Darcy friction factor of a gap flow", "", "", "pos", ""),
    ("K_g", "K_g", "entrance and exit loss coefficient of a gap (velocity heads)", "", "", "nonneg", ""),
    ("X_g", "X_g", "dimensionless pressure difference of a gap, 2 rho D_h^2 dp / mu^2", "", "", "nonneg", ""),
    ("U_w", "U_w", "axial speed of the piston relative to the walls of its gap", "in/s", "m/s", "real", ""),
    ("Q_c", "Q_c", "drag (Couette) flow of a gap, carried by the moving piston", "gpm", "m**3/s", "real", ""),
    ("beta_l", r"\beta_l", "isentropic bulk modulus of the liquid water at the chamber pressure", "psi", "Pa",
     "pos", ""),
    ("K_0", "K_0", "bulk modulus of the liquid at the exhaust pressure", "psi", "Pa", "pos", ""),
    ("K_1", "K_1", "pressure derivative of the liquid's bulk modulus, dbeta_l/dP", "", "", "real", ""),
    ("v_0", "v_0", "specific volume of the liquid at the exhaust pressure", "ft**3/lb", "m**3/kg", "pos", ""),
    ("v_l", "v_l", "specific volume of the liquid", "ft**3/lb", "m**3/kg", "pos", ""),
    ("v_m", "v_m", "specific volume of a chamber's mixture of liquid, free gas and vapour", "ft**3/lb",
     "m**3/kg", "pos", ""),
    ("x_g0", "x_{g0}", "volume of free gas per volume of liquid at the exhaust pressure (cavitation nuclei)", "",
     "", "nonneg", ""),
    ("x_g", "x_g", "volume of free gas and vapour per volume of liquid in a chamber", "", "", "nonneg", ""),
    ("n_g", "n_g", "polytropic exponent of the free gas", "", "", "factor", ""),
    ("beta_m", r"\beta_m", "bulk modulus of a chamber's mixture of liquid, free gas and vapour", "psi", "Pa",
     "pos", ""),
    ("K_c", "K_c", "stiffness of the liner's volume under internal pressure (its bulk modulus)", "psi", "Pa",
     "pos", ""),
    ("beta_e", r"\beta_e", "effective bulk modulus of a chamber: mixture and liner in series", "psi", "Pa",
     "pos", ""),
    ("d_o", "d_o", "outer diameter of a liner", "in", "m", "pos", ""),
    ("E_y", "E", "Young's modulus of the liner's steel", "ksi", "Pa", "pos", ""),
    ("nu_p", r"\nu", "Poisson's ratio of the liner's steel", "", "", "unit", ""),
    ("V_g", "V_g", "volume of free gas and vapour in a chamber (the cavity)", "in**3", "m**3", "nonneg", ""),
    # The drillstring (issue 16): torsional sections above the motor
    ("L_s", "L_s", "length of a drillstring section", "ft", "m", "pos", ""),
    ("D_o", "D_o", "outer diameter of a drillstring section", "in", "m", "pos", ""),
    ("D_i", "D_i", "inner diameter of a drillstring section", "in", "m", "nonneg", ""),
    ("G_s", "G", "shear modulus of the string's steel", "ksi", "Pa", "pos", ""),
    ("rho_s", r"\rho_s", "density of the string's steel", "lb/ft**3", "kg/m**3", "pos", ""),
    ("I_b", "I_b", "mass moment of inertia lumped at the bottom of the string", "lb*ft**2", "kg*m**2", "nonneg", ""),
    ("f_n", "f_n", "natural frequency of a torsional mode", "Hz", "Hz", "pos", ""),
    ("c_t", "c_t", "viscous damping of the string's rotation per unit length (the mud)", "N*m*s/m", "N*m*s/m",
     "nonneg", ""),
    ("I_td", "I_{td}", "mass moment of inertia of the top drive", "lb*ft**2", "kg*m**2", "pos", ""),
    ("k_P", "k_P", "proportional gain of the top drive's speed controller (torque per speed error)", "N*m*s",
     "N*m*s", "nonneg", ""),
    ("k_I", "k_I", "integral gain of the top drive's speed controller (torque per angle error)", "N*m",
     "N*m", "nonneg", ""),
    ("Omega_s", r"\Omega_s", "surface (top drive) rotary speed", "rpm", "rad/s", "nonneg", ""),
    # The bit on the rock and the motor on the string (issue 16)
    ("W_b", "W", "weight on bit", "klbf", "N", "nonneg", ""),
    ("W_c", "W_c", "cutting share of the weight on bit", "klbf", "N", "nonneg", ""),
    ("W_f", "W_f", "frictional (wear flat contact) share of the weight on bit", "klbf", "N", "nonneg", ""),
    ("zeta_b", r"\zeta", "ratio of the normal to the tangential cutting force on the cutters", "", "", "pos", ""),
    ("gamma_b", r"\gamma", "bit constant: the frictional torque's lever over the bit radius", "", "", "pos", ""),
    ("mu_b", r"\mu_b", "friction coefficient of the bit's wear flats on the rock", "", "", "nonneg", ""),
    ("mu_s", r"\mu_s", "the bit's friction coefficient at rest (static)", "", "", "nonneg", ""),
    ("mu_c", r"\mu_c", "the bit's friction coefficient at speed (Coulomb)", "", "", "nonneg", ""),
    ("omega_v", r"\omega_v", "bit speed over which the bit's friction falls from static to Coulomb", "rpm",
     "rad/s", "pos", ""),
    ("T_c", "T_c", "cutting torque on the bit", "ft*lbf", "N*m", "nonneg", ""),
    ("T_fb", "T_f", "frictional torque on the bit", "ft*lbf", "N*m", "nonneg", ""),
    ("T_b", "T_b", "torque the rock puts on the bit", "ft*lbf", "N*m", "real", ""),
    ("I_r", "I_r", "mass moment of inertia of the motor's rotor with the bit", "lb*ft**2", "kg*m**2", "pos", ""),
    ("V_mud", "V_{mud}", "volume of drilling fluid between the pumps and the motor", "bbl", "m**3", "pos", ""),
    ("beta_mud", r"\beta_{mud}", "bulk modulus of the drilling fluid column", "psi", "Pa", "pos", ""),
    ("Q_p", "Q_p", "flow rate the rig's pumps deliver", "gpm", "m**3/s", "nonneg", ""),
    ("S_ss", "S_{ss}", "stick-slip index: (max - min) / (2 mean) of the bit speed", "", "", "nonneg", ""),
    # Sizing and sweeps (chapters 2-3)
    ("d_m", "d_m", "outer diameter of a motor", "in", "m", "pos", ""),
    ("k_bm", "k_{bm}", "ratio of a bit's diameter to the motor's outer diameter (the bits a motor serves)", "", "",
     "pos", ""),
    ("d_s", "d_s", "barrel diameter of a swash-plate motor", "in", "m", "pos", ""),
    ("k_s", "k_s", "length scale factor of a motor (every length times k_s)", "", "", "pos", ""),
    ("S_r", "S/r", "ratio of the stroke to the cam radius", "", "", "pos", ""),
    # The rotary piston module (paper sec. 6): symbols the block diagrams need beyond the paper's list
    ("L_b", "L_b", "axial length of a rotary piston blade", "in", "m", "pos", ""),
    ("t_b", "t_b", "thickness of a rotary piston blade", "in", "m", "pos", ""),
    ("t_v", "t_v", "thickness of a stationary vane (abutment) between rotary piston chambers", "in", "m", "pos", ""),
    ("alpha_max", r"\alpha_{max}", "largest rotary piston stroke the blades and vanes leave free", "deg", "rad",
     "pos", ""),
    ("psi", r"\psi", "rotary piston (and power screw) angle", "deg", "rad", "real", ""),
    ("F_b", "F_b", "pressure force on one rotary piston blade", "lbf", "N", "real", ""),
    ("lambda_ps", r"\lambda_{ps}", "lead (helix) angle of the power screw", "deg", "rad", "pos", ""),
    ("mu_ps", r"\mu_{ps}", "friction coefficient of the power screw", "", "", "unit", ""),
    ("eta_ps", r"\eta_{ps}", "efficiency of the power screw driving the ring", "", "", "eff", ""),
    ("eta_hd", r"\eta_{hd}", "mean efficiency of the harmonic drive driven by the ring", "", "", "eff", ""),
    ("u_ring", r"\dot z_{ring}", "axial speed of the ring", "in/s", "m/s", "real", ""),
    ("T_r", "T_r", "torque on the rotor from a module or motor, signed (negative: the module absorbs torque)",
     "ft*lbf", "N*m", "real", "eq. 15's T for one module; the sum over the modules for a motor"),
    # The rotary module's control volume and drilling mud as the power fluid (issue 18)
    ("mu_tb", r"\mu_{tb}", "friction coefficient of the thrust bearings carrying the ring's force on the rotary piston",
     "", "", "unit", ""),
    ("mu_sp", r"\mu_{sp}", "friction coefficient of the ring's anti-rotation spline", "", "", "unit", ""),
    ("eta_tb", r"\eta_{tb}", "efficiency of the rotary piston's thrust bearings", "", "", "eff", ""),
    ("eta_sp", r"\eta_{sp}", "efficiency of the ring's anti-rotation spline", "", "", "eff", ""),
    ("I_rp", "I_{RP}", "moment of inertia of the rotary piston (hub, blades, screw sleeve)", "lb*in**2", "kg*m**2",
     "pos", ""),
    ("tau_y", r"\tau_y", "yield stress (yield point) of a Bingham-plastic drilling mud", "lbf/ft**2", "Pa",
     "nonneg", "API RP 13D reports it in lbf/100 ft^2"),
    ("mu_p", r"\mu_p", "plastic viscosity of a Bingham-plastic drilling mud", "cP", "Pa*s", "pos", ""),
    ("He", r"\mathrm{He}", "Hedstrom number, rho tau_y D^2 / mu_p^2", "", "", "nonneg", ""),
    ("Re_c", r"\mathrm{Re}_c", "critical Reynolds number of a Bingham plastic (Hanks 1963)", "", "", "pos", ""),
]

_RANGES = {
    "pos": dict(low=0.0),
    "nonneg": dict(low=0.0, low_inclusive=True),
    "real": dict(),
    "unit": dict(low=0.0, high=1.0, low_inclusive=True),
    "factor": dict(low=1.0, low_inclusive=True),
    "eff": dict(low=0.0, high=1.0, high_inclusive=True),
}


def _make(row, in_paper: bool) -> Sym:
    key, tex, meaning, unit, si, kind, note = row
    assumptions = {"positive": True} if kind in ("pos", "factor", "eff") else {"real": True}
    if kind == "nonneg":
        assumptions = {"nonnegative": True}
    return Sym(key=key, symbol=sp.Symbol(key, **assumptions), latex=tex, meaning=meaning,
               unit=unit, si=si, note=note, in_paper=in_paper, **_RANGES[kind])


SYMBOLS: dict[str, Sym] = {}
for _row in _ROWS:
    SYMBOLS[_row[0]] = _make(_row, True)
for _row in _EXTRA:
    SYMBOLS[_row[0]] = _make(_row, False)

_BY_SYMBOL = {s.symbol: s for s in SYMBOLS.values()}
LATEX_NAMES = {s.symbol: s.latex for s in SYMBOLS.values()}


def sym(key: str) -> sp.Symbol:
    """The sympy symbol of nomenclature entry ``key`` (e.g. ``sym("d_b")``)."""
    return info(key).symbol


def info(key_or_symbol) -> Sym:
    """The nomenclature entry of a key or a sympy symbol."""
    if isinstance(key_or_symbol, sp.Symbol):
        try:
            return _BY_SYMBOL[key_or_symbol]
        except KeyError:
            raise KeyError(f"{key_or_symbol} is not a pmcalc symbol") from None
    try:
        return SYMBOLS[key_or_symbol]
    except KeyError:
        raise KeyError(f"no symbol {key_or_symbol!r}; known: {', '.join(SYMBOLS)}") from None


class _Printer(LatexPrinter):
    """sympy's LaTeX with Leibniz derivatives of a symbol or function: dz/dtheta, not d/dtheta z."""

    def _print_Derivative(self, expr):
        f = expr.expr
        if len(expr.variable_count) != 1 or not isinstance(f, sp.Symbol | AppliedUndef):
            return super()._print_Derivative(expr)
        v, n = expr.variable_count[0]
        name = self._print(sp.Symbol(f.func.__name__) if isinstance(f, AppliedUndef) else f)
        order = "" if n == 1 else f"^{{{n}}}"
        power = "" if n == 1 else f"^{{{n}}}"
        return rf"\frac{{d{order} {name}}}{{d {self._print(v)}{power}}}"


def latex(expr) -> str:
    r"""LaTeX of a sympy expression with the paper's symbol names.

    >>> print(latex(sp.Derivative(sym("theta"), sym("s"))))
    \frac{d \theta}{d s}
    """
    return _Printer({"symbol_names": LATEX_NAMES}).doprint(expr)


def _unit_tex(unit: str) -> str:
    if not unit:
        return "–"
    from .units import label

    return label(unit).replace("**2", "²").replace("**3", "³").replace("*", "·")


def nomenclature_markdown() -> str:
    """The report's nomenclature table (Markdown), generated from :data:`SYMBOLS`."""
    lines = [
        "| Symbol | Meaning | Shown in | Computed in (SI) | Note |",
        "|---|---|---|---|---|",
    ]
    for s in sorted(SYMBOLS.values(), key=lambda s: (s.latex.startswith("\\"), s.key.lower())):
        note = s.note + ("" if s.in_paper else (" (added by this report)" if s.note else "added by this report"))
        lines.append(
            f"| ${s.latex}$ | {s.meaning} | {_unit_tex(s.unit)} | {_unit_tex(s.si)} | {note.strip()} |"
        )
    return "\n".join(lines)
